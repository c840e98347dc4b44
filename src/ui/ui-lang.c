/* trajlab ui: the language of the interface (gettext, domain "trajlab").
 *
 * English is the default. The Russian catalogue (po/ru.po) is chosen the
 * gettext way: LANGUAGE=ru (it works under C.UTF-8, no ru_RU locale is
 * needed) or a Russian LC_MESSAGES locale; tl_ui_set_lang() sets LANGUAGE
 * for a command-line option. Under a non-UTF-8 locale such as C gettext
 * ignores LANGUAGE, so the interface stays English there. The catalogue is
 * looked up in $TRAJLAB_LOCALEDIR (tests, an uninstalled build), else in
 * the installed localedir.
 */
#include <config.h>

#include "ui/ui.h"
#include "ui/ui-impl.h"

#include <libintl.h>
#include <stdlib.h>
#include <string.h>

#include <unistd.h>

#ifndef TL_BUILDLOCALEDIR
#define TL_BUILDLOCALEDIR "po"
#endif
#ifndef TL_LOCALEDIR
#define TL_LOCALEDIR "/usr/local/share/locale"
#endif

#define DOMAIN "trajlab"

/* TRANSLATORS: the language code of this catalogue ("ru"); the interface
 * takes the Russian titles of the book when it reads "ru". */
#define MARKER N_("trajlab-language")

static int ready, russian;

void tl_ui_set_lang(const char *lang)
{
    if (lang && lang[0])
        setenv("LANGUAGE", lang, 1);
}

/* $TRAJLAB_LOCALEDIR, else the installed catalogue, else (a build that
 * is not installed: README's first command) the one in the build tree. */
static const char *catalogue_dir(void)
{
    const char *dir = getenv("TRAJLAB_LOCALEDIR");
    if (dir && dir[0])
        return dir;
    if (access(TL_LOCALEDIR "/ru/LC_MESSAGES/" DOMAIN ".mo", R_OK) != 0 &&
        access(TL_BUILDLOCALEDIR "/ru/LC_MESSAGES/" DOMAIN ".mo", R_OK) == 0)
        return TL_BUILDLOCALEDIR;
    return TL_LOCALEDIR;
}

void ui_lang_init(void)
{
    bindtextdomain(DOMAIN, catalogue_dir());
    bind_textdomain_codeset(DOMAIN, "UTF-8");
    ready = 1;
    russian = strcmp(dgettext(DOMAIN, MARKER), "ru") == 0;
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
