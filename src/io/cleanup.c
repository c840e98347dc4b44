#include "io/cleanup.h"

#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

/* An export stages at most TL_EXPORT_MAX (40) files and, while it moves
 * them in, as many backups of the files they replace; an atomic write
 * holds one temporary file at a time. */
#define SLOTS 96
#define SLOT_PATH 4096

typedef struct tmp_slot {
    volatile sig_atomic_t kind; /* 0: free */
    char path[SLOT_PATH];
} tmp_slot;

static tmp_slot slots[SLOTS];

int tl_cleanup_add(const char *path, int kind)
{
    size_t n = strlen(path);
    if (n >= SLOT_PATH)
        return -1;
    for (int i = 0; i < SLOTS; i++) {
        if (slots[i].kind)
            continue;
        memcpy(slots[i].path, path, n + 1);
        /* the handler must never see the kind before the whole path */
        atomic_signal_fence(memory_order_seq_cst);
        slots[i].kind = kind;
        return i;
    }
    return -1;
}

void tl_cleanup_drop(int k)
{
    if (k < 0 || k >= SLOTS)
        return;
    slots[k].kind = 0;
    atomic_signal_fence(memory_order_seq_cst);
}

/* Async-signal-safe: unlink and rmdir only. */
static void remove_all(void)
{
    for (int i = SLOTS - 1; i >= 0; i--)
        if (slots[i].kind == TL_CLEANUP_FILE)
            unlink(slots[i].path);
    for (int i = SLOTS - 1; i >= 0; i--)
        if (slots[i].kind == TL_CLEANUP_DIR)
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
