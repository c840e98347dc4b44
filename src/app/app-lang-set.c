/* trajlab: the language chosen on the command line (--lang en|ru), for
 * the interface, the CLI's text and the figures alike.
 *
 * gettext picks the catalogue from LANGUAGE (it works under C.UTF-8, no
 * ru_RU locale is needed); under a non-UTF-8 locale such as C it ignores
 * LANGUAGE, so the output stays English there. Kept apart from
 * app-lang.c, which only reads the choice. */
#include <config.h>

#include "app/app.h"

#include <stdlib.h>

void tl_app_set_lang(const char *lang)
{
    if (lang && lang[0])
        setenv("LANGUAGE", lang, 1);
}
