#include "io/atomic.h"

#include <errno.h>
#include <fcntl.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "io/cleanup.h"

/* The longest file name most file systems allow (NAME_MAX). */
#define NAME_BYTES 255

int tl_tmp_name(const char *path, char *buf, size_t len)
{
    static const char tail[] = ".trajlab-XXXXXX.tmp";
    static atomic_uint_fast64_t counter; /* the batch's threads name files at once */
    const char *slash = strrchr(path, '/');
    size_t dirlen = slash ? (size_t)(slash - path) + 1 : 0;
    const char *name = path + dirlen;
    size_t n = strlen(name);
    if (n > NAME_BYTES - 1 - (sizeof tail - 1)) {
        n = NAME_BYTES - 1 - (sizeof tail - 1);
        while (n > 0 && ((unsigned char)name[n] & 0xC0) == 0x80)
            n--;
    }
    if (n == 0 || dirlen + 1 + n + sizeof tail > len) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(buf, path, dirlen);
    buf[dirlen] = '.';
    memcpy(buf + dirlen + 1, name, n);
    memcpy(buf + dirlen + 1 + n, tail, sizeof tail);
    /* six base-36 letters from the process, the clock and a counter: an
     * O_EXCL create retries on the rare name that exists */
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t h = ((uint64_t)getpid() << 32) ^ (uint64_t)ts.tv_nsec ^
                 ((uint64_t)ts.tv_sec << 20) ^ ((atomic_fetch_add(&counter, 1) + 1) * 0x9E3779B97F4A7C15u);
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9u;
    h ^= h >> 32;
    char *x = buf + dirlen + 1 + n + 9;
    for (int i = 0; i < 6; i++, h /= 36)
        x[i] = "0123456789abcdefghijklmnopqrstuvwxyz"[h % 36];
    return 0;
}

int tl_atomic_open(tl_atomic *a, const char *path)
{
    memset(a, 0, sizeof *a);
    a->slot = -1;
    size_t n = strlen(path);
    if (n == 0) {
        errno = ENOENT;
        return -1;
    }
    if (n >= sizeof a->path) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(a->path, path, n + 1);
    int fd = -1;
    for (int tries = 0; tries < 100 && fd < 0; tries++) {
        if (tl_tmp_name(path, a->tmp, sizeof a->tmp) != 0)
            return -1;
        /* 0666 & ~umask: a figure or table is an ordinary file */
        fd = open(a->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd < 0 && errno != EEXIST)
            return -1;
    }
    if (fd < 0)
        return -1;
    a->slot = tl_cleanup_add(a->tmp, TL_CLEANUP_FILE);
    if (!(a->fp = fdopen(fd, "wb"))) {
        int e = errno;
        close(fd);
        unlink(a->tmp);
        tl_cleanup_drop(a->slot);
        a->slot = -1;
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
    if (!bad && rename(a->tmp, a->path) == 0) {
        tl_cleanup_drop(a->slot);
        a->slot = -1;
        return 0;
    }
    if (!bad)
        e = errno;
    unlink(a->tmp);
    tl_cleanup_drop(a->slot);
    a->slot = -1;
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
    tl_cleanup_drop(a->slot);
    a->slot = -1;
}
int tl_mkdir_p(const char *dir)
{
    char buf[4096];
    size_t n = strlen(dir);
    if (n == 0 || n >= sizeof buf) {
        errno = n == 0 ? ENOENT : ENAMETOOLONG;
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
