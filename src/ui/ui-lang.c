/* trajlab ui: the language of the interface. */
#include "ui/ui-impl.h"

const char *ui_tr(const char *s)
{
    return s;
}
