/* trajlab: paths the user types (the interface's export directory and
 * table file, the CLI's --out and --table). */
#ifndef TL_APP_PATH_H
#define TL_APP_PATH_H

#include <stddef.h>

#include "engine/status.h"

/* path with a leading "~" or "~/" replaced by $HOME, as a shell expands
 * it (a quoted "~", "--out=~/x" and the interface's fields reach trajlab
 * unexpanded); any other path, "~user" included, is copied as it is.
 * TL_EINVAL when HOME is unset or empty, or the result does not fit len. */
tl_status tl_app_expand_home(const char *path, char *out, size_t len, tl_error *err);

/* Whether this program is the one in the build tree it was built in
 * (build/trajlab, the tests): only such a program may fall back on the
 * source tree's data and the build tree's catalogue. An installed one, or
 * one whose own path is not known, reads only its prefix (or
 * TRAJLAB_DATA, TRAJLAB_LOCALEDIR). */
int tl_app_uninstalled(void);

#endif
