#include "io/atomic.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The umask, read once: reading it means setting it, and the batches of
 * app-batch.c write files from several threads, where a umask(0) of one
 * between the two calls of another would leave the mask at 0. */
static pthread_once_t umask_once = PTHREAD_ONCE_INIT;
static mode_t umask_value;

static void read_umask(void)
{
    umask_value = umask(0);
    umask(umask_value);
}

static mode_t process_umask(void)
{
    pthread_once(&umask_once, read_umask);
    return umask_value;
}

int tl_atomic_open(tl_atomic *a, const char *path)
{
    memset(a, 0, sizeof *a);
    size_t n = strlen(path);
    if (n == 0 || n + 8 >= sizeof a->tmp) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(a->path, path, n + 1);
    memcpy(a->tmp, path, n);
    memcpy(a->tmp + n, ".XXXXXX", 8);
    int fd = mkstemp(a->tmp);
    if (fd < 0)
        return -1;
    /* mkstemp makes 0600; a figure or table is an ordinary file */
    if (fchmod(fd, 0666 & ~process_umask()) != 0 || !(a->fp = fdopen(fd, "wb"))) {
        int e = errno;
        close(fd);
        unlink(a->tmp);
        errno = e;
        return -1;
    }
    return 0;
}

int tl_atomic_commit(tl_atomic *a)
{
    int bad = ferror(a->fp) != 0;
    bad |= fflush(a->fp) != 0;
    bad |= fsync(fileno(a->fp)) != 0;
    int e = errno;
    bad |= fclose(a->fp) != 0;
    a->fp = NULL;
    if (!bad && rename(a->tmp, a->path) == 0)
        return 0;
    if (!bad)
        e = errno;
    unlink(a->tmp);
    errno = e ? e : EIO;
    return -1;
}

void tl_atomic_abort(tl_atomic *a)
{
    if (a->fp) {
        fclose(a->fp);
        a->fp = NULL;
    }
    unlink(a->tmp);
}

int tl_mkdir_p(const char *dir)
{
    char buf[4096];
    size_t n = strlen(dir);
    if (n == 0 || n >= sizeof buf) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(buf, dir, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return -1;
        buf[i] = c;
    }
    struct stat st;
    if (stat(dir, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}
