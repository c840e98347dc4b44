#include "io/cleanup.h"

#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

/* An export stages at most TL_EXPORT_MAX (40) files and, while it moves
 * them in, as many backups of the files they replace; an atomic write
 * holds one temporary file at a time; a batch (app-batch.c) runs one
 * export a thread, and a thread a processor. A path that finds no free
 * slot is written all the same, only not removed on a signal. */
#define SLOTS 512
#define SLOT_PATH 4096
#define CLAIMED (-1) /* a thread is writing the path: not the handler's yet */

typedef struct tmp_slot {
    atomic_int kind; /* 0: free; lock-free, so the handler may read it */
    char path[SLOT_PATH];
} tmp_slot;

static tmp_slot slots[SLOTS];

int tl_cleanup_add(const char *path, int kind)
{
    size_t n = strlen(path);
    if (n >= SLOT_PATH)
        return -1;
    for (int i = 0; i < SLOTS; i++) {
        int free_kind = 0;
        /* the batch's threads add at once: a slot is claimed, then filled */
        if (!atomic_compare_exchange_strong(&slots[i].kind, &free_kind, CLAIMED))
            continue;
        memcpy(slots[i].path, path, n + 1);
        /* the handler must never see the kind before the whole path */
        atomic_store(&slots[i].kind, kind);
        return i;
    }
    return -1;
}

void tl_cleanup_drop(int k)
{
    if (k < 0 || k >= SLOTS)
        return;
    atomic_store(&slots[k].kind, 0);
}

/* Async-signal-safe: unlink and rmdir only. */
static void remove_all(void)
{
    for (int i = SLOTS - 1; i >= 0; i--)
        if (atomic_load(&slots[i].kind) == TL_CLEANUP_FILE)
            unlink(slots[i].path);
    for (int i = SLOTS - 1; i >= 0; i--)
        if (atomic_load(&slots[i].kind) == TL_CLEANUP_DIR)
            rmdir(slots[i].path);
}

void tl_cleanup_run(void)
{
    remove_all();
    for (int i = 0; i < SLOTS; i++)
        tl_cleanup_drop(i);
}

/* The default action back (also when someone reinstalled this handler
 * with signal(), which does not reset it); the signal is blocked while
 * this runs, so the raise takes effect when it returns. */
static void on_signal(int sig)
{
    remove_all();
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    raise(sig);
}

void tl_cleanup_catch_signals(void)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaddset(&sa.sa_mask, sigs[i]);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        /* a signal ignored by the caller (nohup) stays ignored */
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue;
        sigaction(sigs[i], &sa, NULL);
    }
}
