#include "io/csv.h"

#include <stdio.h>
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

char tl_csv_sep(int ru)
{
    return ru ? ';' : ',';
}

char *tl_csv_number(double v, int ru, char *buf, size_t len)
{
    snprintf(buf, len, "%.10g", v);
    if (ru) /* the C locale's printf writes the one decimal point */
        for (char *c = buf; *c; c++)
            if (*c == '.')
                *c = ',';
    return buf;
}

int tl_csv_needs_quotes(const char *s, int ru)
{
    return strpbrk(s, ru ? ";\"\r\n" : ",\"\r\n") != NULL;
}
