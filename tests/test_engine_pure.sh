#!/bin/sh
# The engine is pure: its libraries call no I/O, no environment, no clock,
# no random numbers and never end the process (ARCHITECTURE: no exit() or
# abort() below main). Checked on the symbols the objects import, for
# every library of ENGINE_LIBS (Makefile.am passes its list; the fuzz
# targets and the tests link the same).
. "$top_srcdir/tests/tap.sh"
[ -n "${ENGINE_LIBS:-}" ] || { t_not_ok "ENGINE_LIBS names the engine's libraries" "empty: run me from make check"; t_done; exit 1; }
forbidden='^(fopen|fdopen|freopen|fclose|fread|fwrite|fprintf|printf|vprintf|vfprintf|puts|fputs|fputc|putc|putchar|perror|getenv|setenv|exit|_exit|abort|__assert_fail|system|remove|rename|open|close|read|write|unlink|time|clock|clock_gettime|gettimeofday|rand|srand|random)$'
for lib in $ENGINE_LIBS; do
    bad=$(nm -u "$top_builddir/$lib" 2>/dev/null | awk '{ print $2 }' | grep -E "$forbidden" | sort -u | tr '\n' ' ')
    if [ ! -f "$top_builddir/$lib" ]; then t_not_ok "$lib exists" "not built"
    elif [ -z "$bad" ]; then t_ok "$lib does no I/O and never exits"
    else t_not_ok "$lib does no I/O and never exits" "imports: $bad"; fi
done
t_done
