/* trajlab: the message catalogue (gettext, domain "trajlab") that the
 * terminal interface and the figures share.
 *
 * The catalogue is looked up in $TRAJLAB_LOCALEDIR (tests, an uninstalled
 * build), else in the installed localedir, else in the build tree's po/
 * (only for a build that is not installed: tl_app_uninstalled). The language is chosen the gettext
 * way: LANGUAGE=ru under a UTF-8 locale, or a Russian LC_MESSAGES locale.
 */
#include <config.h>

#include "app/app.h"
#include "app/app-path.h"

#include <libintl.h>
#include <stdio.h>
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

static int ready;

static const char *catalogue_dir(void)
{
    const char *dir = getenv("TRAJLAB_LOCALEDIR");
    if (dir && dir[0])
        return dir;
    if (tl_app_uninstalled() && access(TL_LOCALEDIR "/ru/LC_MESSAGES/" DOMAIN ".mo", R_OK) != 0 &&
        access(TL_BUILDLOCALEDIR "/ru/LC_MESSAGES/" DOMAIN ".mo", R_OK) == 0)
        return TL_BUILDLOCALEDIR;
    return TL_LOCALEDIR;
}

void tl_app_lang_init(void)
{
    bindtextdomain(DOMAIN, catalogue_dir());
    bind_textdomain_codeset(DOMAIN, "UTF-8");
    ready = 1;
}

const char *tl_app_tr(const char *s)
{
    if (!ready)
        tl_app_lang_init();
    /* dgettext("") would give the catalogue's header */
    return s && s[0] ? dgettext(DOMAIN, s) : s;
}

const char *tl_app_symbol(const char *sym)
{
    char key[256];
    if (!sym || !sym[0])
        return sym;
    int n = snprintf(key, sizeof key, "%s\004%s", TL_SYMBOL_CONTEXT, sym);
    if (n < 0 || (size_t)n >= sizeof key)
        return sym;
    const char *t = tl_app_tr(key);
    return t == key || strcmp(t, key) == 0 ? sym : t;
}

const char *tl_app_say_error(const tl_error *err, char *buf, size_t len)
{
    tl_msg_say(err->msg, &err->parts, tl_app_tr, buf, len);
    return buf;
}

const char *tl_app_say_result(const tl_result *res, char *buf, size_t len)
{
    tl_msg_say(res->message, &res->message_parts, tl_app_tr, buf, len);
    return buf;
}

const char *tl_app_say_interrupted(const tl_result *res, char *buf, size_t len)
{
    if (!res->interrupted)
        snprintf(buf, len, "%s", "");
    else
        snprintf(buf, len,
                 tl_app_tr(TL_N_("Stopped at your request after %ld iterations; the best, "
                                 "number %ld, is shown.")),
                 res->interrupted_after, res->interrupted_at);
    return buf;
}

void tl_app_range_text(const tl_param_def *def, char *buf, size_t len)
{
    tl_param_range_text_in(def, tl_app_tr(def->unit), buf, len);
}

int tl_app_lang_ru(void)
{
    /* TRANSLATORS: the language code of this catalogue ("ru"); trajlab
     * takes the Russian titles of the book when it reads "ru". */
    return strcmp(tl_app_tr(TL_N_("trajlab-language")), "ru") == 0;
}

const char *tl_app_problem_title(const tl_problem *p)
{
    return tl_app_lang_ru() && p->title_ru && p->title_ru[0] ? p->title_ru : tl_app_tr(p->title);
}
