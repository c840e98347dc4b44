/* trajlab: files written whole or not at all.
 *
 * tl_atomic_open() creates a temporary file beside the target, named
 * ".NAME.trajlab-XXXXXX.tmp" (hidden, and recognisably trajlab's); the
 * data become visible under the target name only at tl_atomic_commit(),
 * by rename(2), after a successful flush and fsync. tl_atomic_abort()
 * removes the temporary file. While it exists the temporary file is in
 * the signal registry (io/cleanup.h): SIGINT, SIGTERM and SIGHUP remove
 * it. A crash (SIGKILL, power loss) leaves at most such a ".tmp" file. */
#ifndef TL_ATOMIC_H
#define TL_ATOMIC_H

#include <stdio.h>

typedef struct tl_atomic {
    FILE *fp;
    char path[4096];
    char tmp[4096];
    int slot; /* in the signal registry, or -1 */
} tl_atomic;

/* Returns 0 and a writable a->fp, or -1 with errno set. */
int tl_atomic_open(tl_atomic *a, const char *path);
/* Flushes, syncs and renames; on any failure removes the temporary file
 * and returns -1 with errno set. */
int tl_atomic_commit(tl_atomic *a);
void tl_atomic_abort(tl_atomic *a);

/* Creates dir and its parents (mode 0777 & umask); 0 on success. */
int tl_mkdir_p(const char *dir);

/* The name of a new temporary file or directory beside path into
 * buf[len]: path's directory, then ".NAME.trajlab-XXXXXX.tmp", with NAME
 * path's last component (shortened, at a character's boundary, to keep
 * the name within 255 bytes) and XXXXXX six letters or digits, different
 * at every call. 0, or -1 with errno ENAMETOOLONG. */
int tl_tmp_name(const char *path, char *buf, size_t len);

#endif
