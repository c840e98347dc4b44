#include "io/csv.h"

#include <string.h>

char *tl_csv_trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}

int tl_csv_split(char *line, char **f)
{
    int n = 0;
    for (;;) {
        if (n == TL_CSV_MAX_FIELDS)
            return -1;
        char *c = strchr(line, ',');
        if (c)
            *c = '\0';
        f[n++] = tl_csv_trim(line);
        if (!c)
            return n;
        line = c + 1;
    }
}
