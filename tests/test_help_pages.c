/* The theory pages (share/help/<id>.<lang>.txt, app-help.h): every
 * registered problem has both, each with the four parts under their
 * fixed headings, citing an equation of the problem's own section (the
 * sections' equation ranges below are read off the book's inventory,
 * /work/shared/spec/seed-inventory.md PART 1, not from the pages), no
 * equation number the book does not have, the same equations in both
 * languages, lines of at most 76 columns, valid UTF-8; and the reader's
 * fallback to English with its note. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/app-help.h"
#include "app/app.h"
#include "check_tap.h"
#include "engine/problem.h"
#include "l10n_util.h"

static const char *const heads_en[4] = {"What is computed", "Equations", "Symbols",
                                        "What to look at"};
static const char *const heads_ru[4] = {"Что рассчитывается", "Уравнения", "Обозначения",
                                        "На что смотреть"};

/* The equations of each section of the book: (ch.lo)-(ch.hi). */
static const struct {
    const char *sec;
    int ch, lo, hi;
} sections[] = {
    {"1.1", 1, 1, 2},     {"1.2", 1, 3, 15},    {"1.3", 1, 16, 34},   {"1.4", 1, 35, 44},
    {"1.5", 1, 45, 67},   {"1.6", 1, 68, 76},   {"2.1", 2, 1, 19},    {"2.2", 2, 20, 35},
    {"2.3", 2, 36, 49},   {"2.4", 2, 50, 54},   {"2.5", 2, 55, 63},   {"2.6", 2, 64, 65},
    {"2.7", 2, 66, 85},   {"3.1", 3, 1, 1},     {"3.2", 3, 2, 15},    {"3.3", 3, 16, 24},
    {"3.4", 3, 25, 41},   {"3.5", 3, 42, 56},   {"3.6", 3, 57, 70},   {"3.7", 3, 71, 75},
    {"3.9", 3, 76, 80},   {"4.1", 4, 1, 3},     {"4.2", 4, 4, 11},    {"4.3", 4, 12, 27},
    {"4.4", 4, 28, 35},   {"5.1", 5, 1, 25},    {"5.2", 5, 26, 40},   {"5.3", 5, 41, 44},
    {"5.4", 5, 45, 56},   {"5.5", 5, 57, 59},   {"5.6", 5, 60, 78},   {"5.7", 5, 79, 91},
    {"5.8", 5, 92, 106},  {"5.9", 5, 107, 114}, {"5.10", 5, 115, 125},
};
#define NSECTIONS (sizeof sections / sizeof sections[0])
/* The last equation of each chapter. */
static const int chapter_last[6] = {0, 76, 85, 80, 35, 125};

static char *read_page(const char *id, const char *lang, size_t *n)
{
    char path[4096];
    tl_app_help_path(id, lang, path, sizeof path);
    FILE *f = fopen(path, "rb");
    ck_assert_msg(f != NULL, "%s: no page %s", id, path);
    char *buf = malloc(1 << 20);
    ck_assert(buf != NULL);
    *n = fread(buf, 1, (1 << 20) - 1, f);
    buf[*n] = '\0';
    fclose(f);
    return buf;
}

static int section_index(const char *sec)
{
    for (size_t i = 0; i < NSECTIONS; i++)
        if (strcmp(sections[i].sec, sec) == 0)
            return (int)i;
    return -1;
}

/* The equation numbers "(c.k)" cited in s, as c * 1000 + k, into out. */
static size_t cited(const char *s, int *out, size_t max)
{
    size_t n = 0;
    for (const char *p = strchr(s, '('); p; p = strchr(p + 1, '(')) {
        int c, k, len = 0;
        if (sscanf(p, "(%1d.%d)%n", &c, &k, &len) == 2 && len > 0 && n < max)
            out[n++] = c * 1000 + k;
    }
    return n;
}

static void check_page(const tl_problem *p, const char *lang, const char *const *heads,
                       int *eqs, size_t *neqs)
{
    size_t n;
    char *page = read_page(p->id, lang, &n);
    ck_assert_msg(tl_app_utf8_valid(page, n), "%s.%s: not valid UTF-8", p->id, lang);
    ck_assert_msg(n > 0 && page[n - 1] == '\n', "%s.%s: no final newline", p->id, lang);
    /* the first line names the problem */
    ck_assert_msg(strncmp(page, p->id, strlen(p->id)) == 0 && page[strlen(p->id)] == ':',
                  "%s.%s: the first line does not start with \"%s:\"", p->id, lang, p->id);
    int at[4] = {-1, -1, -1, -1}, line = 0, body[4] = {0};
    int part = -1;
    for (char *s = page, *nl; *s; s = nl + 1, line++) {
        nl = strchr(s, '\n');
        ck_assert(nl != NULL);
        size_t len = (size_t)(nl - s);
        size_t cols = tl_app_text_columns(s, len);
        ck_assert_msg(cols <= 76, "%s.%s:%d: %zu columns (at most 76)", p->id, lang, line + 1,
                      cols);
        ck_assert_msg(len == 0 || s[len - 1] != ' ', "%s.%s:%d: trailing space", p->id, lang,
                      line + 1);
        for (size_t i = 0; i < len; i++)
            ck_assert_msg(s[i] != '\t' && s[i] != '\r', "%s.%s:%d: a tab or CR", p->id, lang,
                          line + 1);
        int h = -1;
        for (int k = 0; k < 4; k++)
            if (len == strlen(heads[k]) && memcmp(s, heads[k], len) == 0)
                h = k;
        if (h >= 0) {
            ck_assert_msg(at[h] < 0, "%s.%s: heading \"%s\" twice", p->id, lang, heads[h]);
            at[h] = line;
            part = h;
        } else if (part >= 0 && len > 0) {
            body[part]++;
        }
    }
    for (int k = 0; k < 4; k++) {
        ck_assert_msg(at[k] >= 0, "%s.%s: no heading \"%s\"", p->id, lang, heads[k]);
        ck_assert_msg(k == 0 || at[k] > at[k - 1], "%s.%s: \"%s\" out of order", p->id, lang,
                      heads[k]);
        ck_assert_msg(body[k] >= 2, "%s.%s: the part \"%s\" is (nearly) empty", p->id, lang,
                      heads[k]);
    }
    *neqs = cited(page, eqs, 400);
    free(page);
}

START_TEST(every_problem_has_both_pages)
{
    size_t np;
    const tl_problem *const *all = tl_registry(&np);
    ck_assert_uint_gt(np, 0);
    for (size_t i = 0; i < np; i++) {
        const tl_problem *p = all[i];
        int en[400], ru[400];
        size_t nen, nru;
        check_page(p, "en", heads_en, en, &nen);
        check_page(p, "ru", heads_ru, ru, &nru);
        /* the section(s) of the problem: "4.3" or "1.1-1.2" */
        char first[16], last[16];
        const char *dash = strchr(p->section, '-');
        snprintf(first, sizeof first, "%.*s", dash ? (int)(dash - p->section) : 15, p->section);
        snprintf(last, sizeof last, "%s", dash ? dash + 1 : p->section);
        int a = section_index(first), b = section_index(last);
        ck_assert_msg(a >= 0 && b >= a, "%s: unknown section %s", p->id, p->section);
        int own = 0;
        for (size_t k = 0; k < nen; k++) {
            int c = en[k] / 1000, e = en[k] % 1000;
            ck_assert_msg(c >= 1 && c <= 5 && e >= 1 && e <= chapter_last[c],
                          "%s.en: (%d.%d) is not an equation of the book", p->id, c, e);
            for (int s = a; s <= b; s++)
                own |= c == sections[s].ch && e >= sections[s].lo && e <= sections[s].hi;
        }
        ck_assert_msg(own, "%s.en: no equation of section %s cited", p->id, p->section);
        /* both languages cite the same equations */
        for (size_t k = 0; k < nen; k++) {
            int found = 0;
            for (size_t j = 0; j < nru && !found; j++)
                found = ru[j] == en[k];
            ck_assert_msg(found, "%s: (%d.%d) in the English page, not in the Russian", p->id,
                          en[k] / 1000, en[k] % 1000);
        }
        for (size_t j = 0; j < nru; j++) {
            int found = 0;
            for (size_t k = 0; k < nen && !found; k++)
                found = ru[j] == en[k];
            ck_assert_msg(found, "%s: (%d.%d) in the Russian page, not in the English", p->id,
                          ru[j] / 1000, ru[j] % 1000);
        }
    }
}
END_TEST

START_TEST(utf8_and_columns)
{
    ck_assert(tl_app_utf8_valid("abc", 3));
    ck_assert(tl_app_utf8_valid("\xCF\x91\xCC\x87", 4)); /* ϑ̇ */
    ck_assert(tl_app_utf8_valid("\xF0\x9F\x98\x80", 4));
    ck_assert(!tl_app_utf8_valid("\xC0\x80", 2));         /* overlong NUL */
    ck_assert(!tl_app_utf8_valid("\xE0\x80\xAF", 3));     /* overlong '/' */
    ck_assert(!tl_app_utf8_valid("\xED\xA0\x80", 3));     /* a surrogate */
    ck_assert(!tl_app_utf8_valid("\xF4\x90\x80\x80", 4)); /* above U+10FFFF */
    ck_assert(!tl_app_utf8_valid("\xD0", 1));             /* cut short */
    ck_assert(!tl_app_utf8_valid("\x80", 1));             /* a stray continuation */
    ck_assert_uint_eq(tl_app_text_columns("abc", 3), 3);
    ck_assert_uint_eq(tl_app_text_columns("\xCF\x91\xCC\x87", 4), 1); /* ϑ̇: one cell */
    ck_assert_uint_eq(tl_app_text_columns("\xD0\xB0\xD0\xB1\xD0\xB2", 6), 3); /* абв */
}
END_TEST

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert(f != NULL);
    fputs(text, f);
    ck_assert_int_eq(fclose(f), 0);
}

/* Under Russian, a page without its Russian version is the English one
 * after the translated note; a Russian page is taken as it is; a page of
 * neither language is an error naming the path; a page that is not
 * UTF-8 is refused. */
START_TEST(fallback_to_english)
{
    char dir[] = "/tmp/tl-help-XXXXXX", sub[64], path[128];
    ck_assert(mkdtemp(dir) != NULL);
    snprintf(sub, sizeof sub, "%s/help", dir);
    ck_assert_int_eq(mkdir(sub, 0700), 0);
    snprintf(path, sizeof path, "%s/only.en.txt", sub);
    write_file(path, "only: English\nline 2");
    snprintf(path, sizeof path, "%s/both.en.txt", sub);
    write_file(path, "both: English\n");
    snprintf(path, sizeof path, "%s/both.ru.txt", sub);
    write_file(path, "both: \xD0\xBF\xD0\xBE-\xD1\x80\xD1\x83\xD1\x81\xD1\x81\xD0\xBA\xD0\xB8\n");
    snprintf(path, sizeof path, "%s/bad.ru.txt", sub);
    write_file(path, "bad: \xC0\x80\n");
    setenv("TRAJLAB_DATA", dir, 1);
    l10n_use_build_catalogue();
    ck_assert_msg(tl_app_lang_ru(), "the build tree's Russian catalogue is not in use");

    char *text = NULL;
    tl_error err;
    ck_assert_int_eq(tl_app_help_page("only", &text, &err), TL_OK);
    const char *note = tl_app_tr("(This page has not been translated yet: it is shown in "
                                 "English.)");
    ck_assert_msg(strncmp(note, "(This", 5) != 0, "the note has no Russian translation");
    size_t k = strlen(note);
    ck_assert_msg(strncmp(text, note, k) == 0 && strcmp(text + k, "\n\nonly: English\nline 2\n")
                      == 0, "fallback page: got \"%s\"", text);
    free(text);

    ck_assert_int_eq(tl_app_help_page("both", &text, &err), TL_OK);
    ck_assert_str_eq(text, "both: \xD0\xBF\xD0\xBE-\xD1\x80\xD1\x83\xD1\x81\xD1\x81\xD0\xBA"
                           "\xD0\xB8\n");
    free(text);

    ck_assert_int_eq(tl_app_help_page("bad", &text, &err), TL_EINVAL);
    ck_assert(text == NULL);
    ck_assert_int_ne(tl_app_help_page("none", &text, &err), TL_OK);
    ck_assert_msg(strstr(err.msg, "none.en.txt") != NULL, "the error names the path: %s",
                  err.msg);
    ck_assert(text == NULL);

    /* under English the Russian page is not read */
    setenv("LANGUAGE", "en", 1);
    setlocale(LC_ALL, ""); /* gettext reads LANGUAGE anew after this */
    tl_app_lang_init();
    ck_assert(!tl_app_lang_ru());
    ck_assert_int_eq(tl_app_help_page("both", &text, &err), TL_OK);
    ck_assert_str_eq(text, "both: English\n");
    free(text);

    const char *files[] = {"only.en.txt", "both.en.txt", "both.ru.txt", "bad.ru.txt"};
    for (size_t i = 0; i < 4; i++) {
        snprintf(path, sizeof path, "%s/%s", sub, files[i]);
        unlink(path);
    }
    rmdir(sub);
    rmdir(dir);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("help_pages");
    TCase *tc = tcase_create("pages");
    tcase_add_test(tc, every_problem_has_both_pages);
    tcase_add_test(tc, utf8_and_columns);
    tcase_add_test(tc, fallback_to_english);
    suite_add_tcase(s, tc);
    return tl_check_main(s);
}
