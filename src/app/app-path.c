#define _XOPEN_SOURCE 700 /* realpath */
#include <config.h>

#include "app/app-path.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef TL_BUILDDIR
#define TL_BUILDDIR "."
#endif

tl_status tl_app_expand_home(const char *path, char *out, size_t len, tl_error *err)
{
    int n;
    if (path[0] == '~' && (path[1] == '\0' || path[1] == '/')) {
        const char *home = getenv("HOME");
        if (!home || !home[0])
            return tl_error_set(err, TL_EINVAL, "%s: HOME is not set, so ~ means nothing",
                                path);
        /* "~" alone is HOME; "~/x" with a HOME of "/" is "/x", not "//x" */
        size_t h = strlen(home);
        while (h > 1 && home[h - 1] == '/')
            h--;
        n = snprintf(out, len, "%.*s%s", (int)h, home, h == 1 && path[1] ? path + 2 : path + 1);
    } else {
        n = snprintf(out, len, "%s", path);
    }
    if (n < 0 || (size_t)n >= len)
        return tl_error_set(err, TL_EINVAL, "%s: the path is too long (at most %zu bytes)", path,
                            len - 1);
    return TL_OK;
}

int tl_app_uninstalled(void)
{
    char exe[4096], dir[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0 || !realpath(TL_BUILDDIR, dir))
        return 0; /* not known: as installed, which never reads the tree */
    exe[n] = '\0';
    size_t k = strlen(dir);
    return strncmp(exe, dir, k) == 0 && exe[k] == '/';
}
