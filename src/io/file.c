#include "io/file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *kind_of(mode_t m)
{
    if (S_ISDIR(m))
        return TL_N_("a directory");
    if (S_ISFIFO(m))
        return TL_N_("a FIFO");
    if (S_ISCHR(m))
        return TL_N_("a character device");
    if (S_ISBLK(m))
        return TL_N_("a block device");
    if (S_ISSOCK(m))
        return TL_N_("a socket");
    return TL_N_("not a plain file");
}

FILE *tl_file_open(const char *path, size_t max, tl_error *err)
{
    /* O_NONBLOCK: opening a FIFO without a writer must not wait for one */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        tl_error_set(err, TL_EINVAL, "%s: %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        tl_error_set(err, TL_EINVAL, "%s: %s", path, strerror(errno));
        close(fd);
        return NULL;
    }
    if (!S_ISREG(st.st_mode)) {
        tl_error_set(err, TL_EINVAL, "%s: not a regular file (%s)", path, kind_of(st.st_mode));
        close(fd);
        return NULL;
    }
    if ((unsigned long long)st.st_size > (unsigned long long)max) {
        tl_error_set(err, TL_EINVAL, "%s: %lld bytes, more than the limit of %zu bytes", path,
                     (long long)st.st_size, max);
        close(fd);
        return NULL;
    }
    int fl = fcntl(fd, F_GETFL);
    FILE *f = fl == -1 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) == -1 ? NULL : fdopen(fd, "rb");
    if (!f) {
        tl_error_set(err, TL_EINVAL, "%s: %s", path, strerror(errno));
        close(fd);
    }
    return f;
}

char *tl_file_read(const char *path, size_t max, size_t *len, tl_error *err)
{
    FILE *f = tl_file_open(path, max, err);
    if (!f)
        return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    int big = 0;
    while (buf) {
        n += fread(buf + n, 1, cap - n - 1, f);
        if (ferror(f) || feof(f))
            break;
        if (n > max) { /* it grew after the open */
            big = 1;
            break;
        }
        char *g = realloc(buf, cap * 2);
        if (!g) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = g;
        cap *= 2;
    }
    big = big || n > max;
    int bad = !buf || ferror(f) || big;
    int e = errno;
    fclose(f);
    if (bad) {
        if (big)
            tl_error_set(err, TL_EINVAL, "%s: more than the limit of %zu bytes", path, max);
        else if (!buf)
            tl_error_set(err, TL_ENOMEM, "%s: out of memory", path);
        else
            tl_error_set(err, TL_EINVAL, "%s: %s", path, strerror(e));
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

char *tl_read_file(const char *path, size_t *len, tl_error *err)
{
    return tl_file_read(path, TL_FILE_MAX_DEFAULT, len, err);
}
