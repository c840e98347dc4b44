/* trajlab ui: the language of the interface (gettext, domain "trajlab").
 *
 * English is the default. The Russian catalogue (po/ru.po) is chosen the
 * gettext way: LANGUAGE=ru (it works under C.UTF-8, no ru_RU locale is
 * needed) or a Russian LC_MESSAGES locale; tl_app_set_lang()
 * (src/app/app-lang-set.c) sets LANGUAGE for a command-line option.
 * Under a non-UTF-8 locale such as C gettext ignores LANGUAGE, so the
 * interface stays English there. The catalogue is
 * bound by tl_app_lang_init() (src/app/app-lang.c, shared with the
 * figures): $TRAJLAB_LOCALEDIR (tests, an uninstalled build), else the
 * installed localedir, else the build tree's po/.
 */
#include <config.h>

#include "ui/ui-impl.h"

#include <libintl.h>
#include <string.h>

#include "app/app.h"

#define DOMAIN "trajlab"

static int ready, russian;

void ui_lang_init(void)
{
    tl_app_lang_init(); /* src/app/app-lang.c: one binding for all */
    ready = 1;
    russian = tl_app_lang_ru();
}

int ui_lang_ru(void)
{
    return russian;
}

const char *ui_tr(const char *s)
{
    /* dgettext("") would give the catalogue's header */
    return ready && s && s[0] ? dgettext(DOMAIN, s) : s;
}

const char *ui_ntr(const char *one, const char *many, unsigned long n)
{
    return ready ? dngettext(DOMAIN, one, many, n) : n == 1 ? one : many;
}
