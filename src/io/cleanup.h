/* trajlab: the temporary files and directories that a signal must not
 * leave behind.
 *
 * A writer registers each temporary path while it exists (an atomic
 * write's temporary file, an export's staging directory and the files
 * staged in it) and drops it once the path is renamed or removed. After
 * tl_cleanup_catch_signals(), SIGINT, SIGTERM and SIGHUP remove every
 * registered path (files first, then directories) and then end the
 * process by the same signal with its default action, so that the exit
 * status still says which signal it was. The registry is a fixed table
 * of copies, read by the handler with async-signal-safe calls only
 * (unlink, rmdir, raise). */
#ifndef TL_CLEANUP_H
#define TL_CLEANUP_H

enum { TL_CLEANUP_FILE = 1, TL_CLEANUP_DIR = 2 };

/* Registers path (a TL_CLEANUP_FILE or a TL_CLEANUP_DIR, removed only
 * when empty); returns its slot, or -1 when the path is too long or the
 * table is full (the path is then left to the writer alone). */
int tl_cleanup_add(const char *path, int kind);
/* Forgets the slot (-1 is ignored). */
void tl_cleanup_drop(int slot);
/* Removes every registered path now and forgets it. */
void tl_cleanup_run(void);
/* Installs the handler for SIGINT, SIGTERM and SIGHUP (the batch
 * commands; the interface has its own, which ends its loop and saves). */
void tl_cleanup_catch_signals(void);

#endif
