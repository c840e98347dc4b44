#!/bin/sh
# The one extraction of trajlab's messages, for `make update-po` and
# tests/test_po.sh:
#
#   po/extract.sh SRCDIR DESCRIPTORS.c OUT.pot
#
# xgettext over every C file under SRCDIR/src and DESCRIPTORS.c (written
# by tools/descriptor-strings: the problems' static words as N_() lines).
# The keywords: the interface's _ and N_, NC_ (a context: the figures'
# legend texts, TL_LEGEND_CONTEXT; the parameters' symbols; the choice
# options' names), P_ (the interface's plurals), TL_N_ (string arguments the
# edges translate), the engine's error formats (tl_error_set, tl_error_add,
# tl_result_fail), the command line's (cli_fail) and the text outputs
# (tl_result_set_text). XGETTEXT may name the program (configure's).
set -eu
[ $# -eq 3 ] || { echo "usage: po/extract.sh SRCDIR DESCRIPTORS.c OUT.pot" >&2; exit 2; }
srcdir=$1 descr=$2 out=$3
XGETTEXT=${XGETTEXT:-xgettext}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# paths relative to the source tree and the descriptor file's directory,
# so the references read src/... and descriptor-strings.c
(cd "$srcdir" && find src -name '*.c' | LC_ALL=C sort) >"$tmp/files"
basename "$descr" >>"$tmp/files"
"$XGETTEXT" --from-code=UTF-8 --language=C --no-wrap --sort-output --add-location=file \
    --add-comments=TL: --package-name=trajlab --copyright-holder='the trajlab authors' \
    --msgid-bugs-address='the trajlab authors' \
    --keyword=_ --keyword=N_ --keyword=NC_:1c,2 --keyword=P_:1,2 --keyword=TL_N_ --keyword=tl_error_set:3 --keyword=tl_error_add:2 \
    --keyword=tl_result_fail:3 --keyword=tl_result_note:2 --keyword=cli_fail:2 --keyword=tl_result_set_text:3 \
    --directory="$srcdir" --directory="$(dirname "$descr")" \
    -f "$tmp/files" -o "$tmp/out.pot"
mv "$tmp/out.pot" "$out"
