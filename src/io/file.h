/* trajlab: reading the files a user or the data pack names (tables, variant
 * files, the session file, coastlines): regular files only, bounded.
 *
 * A FIFO would block, a device (/dev/zero, /dev/tty) or a symlink to one
 * might never end, a directory reads as an error only on some systems: the
 * file is opened without blocking (O_NONBLOCK) and its fstat must say
 * "regular file" before the first byte is read, so no name can make a
 * reader hang or grow without limit. Every reader has its own size limit,
 * stated in the message that refuses a larger file. */
#ifndef TL_FILE_H
#define TL_FILE_H

#include <stddef.h>
#include <stdio.h>

#include "engine/status.h"

/* Whole-file readers' limit when they have no better one. */
#define TL_FILE_MAX_DEFAULT ((size_t)64 << 20)

/* Opens path for reading if it is a regular file (following symlinks) of
 * at most max bytes. NULL with err set ("PATH: not a regular file (a
 * FIFO)", "PATH: N bytes, more than the limit of M bytes", the system's
 * reason) otherwise. The caller reads at most max bytes: a file that grows
 * meanwhile is its business (tl_file_read checks it). */
FILE *tl_file_open(const char *path, size_t max, tl_error *err);

/* Reads the whole regular file at path (at most max bytes) into a
 * NUL-terminated buffer (caller frees); NULL with err set. */
char *tl_file_read(const char *path, size_t max, size_t *len, tl_error *err);

/* The same with TL_FILE_MAX_DEFAULT (the variant files' reader). */
char *tl_read_file(const char *path, size_t *len, tl_error *err);

#endif
