/* trajlab: the theory pages ("theory at hand"): one plain-text page per
 * problem and language, share/help/<id>.<lang>.txt under tl_datadir(),
 * the one source of each page. `trajlab help ID` prints it; F1 on the
 * interface's problem screen shows it. */
#ifndef TL_APP_HELP_H
#define TL_APP_HELP_H

#include <stddef.h>

#include "engine/status.h"

/* The path of the page of problem id in language lang ("en", "ru"). */
void tl_app_help_path(const char *id, const char *lang, char *buf, size_t len);

/* The page of problem id in the catalogue's language (tl_app_lang_ru):
 * the Russian page under Russian, else the English one. A missing
 * Russian page falls back to the English one, preceded by a translated
 * note line and an empty line. *text is allocated (free it) and ends
 * with a newline. TL_EIO (the path in err) when no page can be read;
 * TL_EINVAL when the page is not valid UTF-8. */
tl_status tl_app_help_page(const char *id, char **text, tl_error *err);

/* Whether s (n bytes) is valid UTF-8 (no overlong forms, surrogates or
 * code points above U+10FFFF). */
int tl_app_utf8_valid(const char *s, size_t n);

/* The columns a line of UTF-8 text takes on a terminal: one per code
 * point, none for combining marks (the dot of ϑ̇). */
size_t tl_app_text_columns(const char *s, size_t n);

#endif
