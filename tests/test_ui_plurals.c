/* Messages with a count agree with it (issue 14: "Drop your 1 edited
 * values"), in English (one, many) and in Russian with its three forms
 * (1, 21: значение; 2-4, 22: значения; 5-20, 11-14: значений), read from
 * the build tree's catalogue through the interface's P_(). The truth is
 * the grammar of each language, written out here per number.
 */
#include "check_tap.h"
#include "l10n_util.h"

#include <stdio.h>
#include <string.h>

#include "ui/ui-impl.h"

static const char *say(const char *one, const char *many, size_t n)
{
    static char buf[512];
    snprintf(buf, sizeof buf, P_(one, many, n), n);
    return buf;
}

START_TEST(english_counts)
{
    ck_assert_str_eq(say("%zu row", "%zu rows", 1), "1 row");
    ck_assert_str_eq(say("%zu row", "%zu rows", 2), "2 rows");
    ck_assert_str_eq(say(", %zu edited value", ", %zu edited values", 1), ", 1 edited value");
}
END_TEST

START_TEST(russian_counts)
{
    l10n_use_build_catalogue();
    ui_lang_init();
    ck_assert(ui_lang_ru());
    static const struct {
        size_t n;
        const char *rows, *edits;
    } want[] = {
        {1, "1 строка", ", изменено 1 значение"},   {2, "2 строки", ", изменено 2 значения"},
        {4, "4 строки", ", изменено 4 значения"},   {5, "5 строк", ", изменено 5 значений"},
        {11, "11 строк", ", изменено 11 значений"}, {14, "14 строк", ", изменено 14 значений"},
        {21, "21 строка", ", изменено 21 значение"}, {22, "22 строки", ", изменено 22 значения"},
        {100, "100 строк", ", изменено 100 значений"},
    };
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        ck_assert_str_eq(say("%zu row", "%zu rows", want[i].n), want[i].rows);
        ck_assert_str_eq(say(", %zu edited value", ", %zu edited values", want[i].n),
                         want[i].edits);
    }
    /* the questions before dropping edits take the form of their number */
    ck_assert_ptr_nonnull(strstr(say("Drop your %zu edited value and take task %s?",
                                     "Drop your %zu edited values and take task %s?", 1),
                                 "1 изменённое значение"));
    ck_assert_ptr_nonnull(strstr(say("Drop your %zu edited value and take variant %zu?",
                                     "Drop your %zu edited values and take variant %zu?", 3),
                                 "3 изменённых значения"));
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("ui_plurals");
    TCase *tc = tcase_create("ui_plurals");
    tcase_add_test(tc, english_counts);
    tcase_add_test(tc, russian_counts);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
