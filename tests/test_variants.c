/* Variant tables: the real files load and match the book's table; every
 * kind of damage is reported as file:line: column: what is wrong; cells of
 * every parameter kind; `trajlab tasks` lists the registry's presets. */
#define _POSIX_C_SOURCE 200809L /* popen */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/variants.h"
#include "problem.h"

static const tl_problem *gt(void)
{
    return tl_problem_find("groundtrack");
}

static const char *good =
    "variant,raan_deg,incl_deg,argp_deg,p_km,e,nu0_deg,s0_h\n"
    "1,120,28,30,8000,0.18,10,21\n"
    "2,30,52,180,21000,0.6,20,4\n";

static tl_status parse(const char *text, tl_variants *v, tl_error *err)
{
    return tl_variants_parse(text, strlen(text), "t.csv", gt(), v, err);
}

/* Parses text, expects failure with exactly the message want. */
static void expect_error(const char *text, const char *want)
{
    tl_variants v;
    tl_error err;
    ck_assert_int_eq(parse(text, &v, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, want);
    ck_assert_ptr_null(v.values);
}

START_TEST(installed_table_matches_the_book)
{
    tl_variants v;
    tl_error err;
    ck_assert_msg(tl_variants_load(getenv("TRAJLAB_DATA"), gt(), &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(v.count, 20);
    /* rows 7 and 20 of the table at L1465-L1485 */
    const double *r7 = tl_variant_row(&v, 7), *r20 = tl_variant_row(&v, 20);
    double want7[] = {90, 55, 120, 25000, 0.05, 70, 18, 3, 0.01};
    double want20[] = {150, 28, 75, 12000, 0.1, 50, 1.5, 3, 0.01};
    for (int k = 0; k < 9; k++) {
        TL_ASSERT_NEAR(r7[k], want7[k], 0);
        TL_ASSERT_NEAR(r20[k], want20[k], 0);
    }
    ck_assert_ptr_null(tl_variant_row(&v, 0));
    ck_assert_ptr_null(tl_variant_row(&v, 21));
    tl_variants_free(&v);
}
END_TEST

START_TEST(tolerates_crlf_bom_spaces_and_extra_columns)
{
    const char *t = "\xEF\xBB\xBFvariant, raan_deg,incl_deg,argp_deg,p_km,e,nu0_deg,s0_h,note\r\n"
                    "1,120,28,30,8000,0.18,10,21,printed\r\n\r\n";
    tl_variants v;
    tl_error err;
    ck_assert_msg(parse(t, &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(v.count, 1);
    TL_ASSERT_NEAR(tl_variant_row(&v, 1)[6], 21, 0);
    tl_variants_free(&v);
}
END_TEST

START_TEST(damage_is_reported_with_file_line_and_column)
{
    expect_error("", "t.csv:1: header: the file is empty");
    expect_error("num,raan_deg\n", "t.csv:1: num: the first column must be \"variant\"");
    expect_error("variant,raan_deg,incl_deg,argp_deg,p_km,nu0_deg,s0_h\n1,1,1,1,1,1,1\n",
                 "t.csv:1: e: missing column (parameter e)");
    char buf[512];
    snprintf(buf, sizeof buf, "%s3,1,2\n", good);
    expect_error(buf, "t.csv:4: row: 3 fields, the header has 8");
    snprintf(buf, sizeof buf, "%s4,120,28,30,8000,0.18,10,21\n", good);
    expect_error(buf, "t.csv:4: variant: \"4\" should be 3 (variants are numbered in order)");
    snprintf(buf, sizeof buf, "%s3,120,28,30,8000,0.1.8,10,21\n", good);
    expect_error(buf, "t.csv:4: e: \"0.1.8\" is not a number");
    snprintf(buf, sizeof buf, "%s3,120,28,30,8000,,10,21\n", good);
    expect_error(buf, "t.csv:4: e: \"\" is not a number");
    snprintf(buf, sizeof buf, "%s3,120,28,30,-8000,0.5,10,21\n", good);
    expect_error(buf, "t.csv:4: p_km: p = -8000 is out of range: allowed 0 < p <= 1000000 km");
    expect_error("variant,raan_deg,incl_deg,argp_deg,p_km,e,nu0_deg,s0_h\n",
                 "t.csv:1: row: no variants after the header");
    tl_variants v;
    tl_error err;
    ck_assert_int_eq(tl_variants_parse("variant\0x", 9, "t.csv", gt(), &v, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "t.csv: not a text file (NUL byte)");
}
END_TEST

START_TEST(missing_file_is_named)
{
    tl_variants v;
    tl_error err;
    ck_assert_int_eq(tl_variants_load("/nonexistent", gt(), &v, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "/nonexistent/variants/groundtrack.csv: No such file or directory");
}
END_TEST

/* Every truncation and every single-byte change of a good file must
 * either parse or fail with a message; never crash (a cheap fuzz). */
START_TEST(mutations_never_crash)
{
    size_t n = strlen(good);
    char buf[256];
    static const char bytes[] = {',', '\n', '\r', '-', 'e', '.', ' ', '9', 'x', '\0'};
    for (size_t len = 0; len <= n; len++) {
        tl_variants v;
        tl_error err;
        if (tl_variants_parse(good, len, "t.csv", gt(), &v, &err) == TL_OK)
            tl_variants_free(&v);
        else
            ck_assert(strncmp(err.msg, "t.csv", 5) == 0);
    }
    for (size_t i = 0; i < n; i++)
        for (size_t b = 0; b < sizeof bytes; b++) {
            memcpy(buf, good, n);
            buf[i] = bytes[b];
            tl_variants v;
            tl_error err;
            if (tl_variants_parse(buf, n, "t.csv", gt(), &v, &err) == TL_OK)
                tl_variants_free(&v);
            else
                ck_assert(strncmp(err.msg, "t.csv", 5) == 0);
        }
}
END_TEST

/* ---- the kinds in cells: a fixture schema like the transfer lab's ----- */

static const tl_choice kx_models[] = {{"flat", "flat Earth", 0}, {"central", "central", 1},
                                      {"j2", "with J2", 2}};
static const tl_param_def kx_params[] = {
    {"p", "radius", "p", "km", 1000.0, 7000, 6000, 50000, 0, "p_km", NULL, TL_PK_NUMBER, NULL,
     0},
    {"gmodel", "gravity model", "g", "", 1.0, 1, 0, 2, 0, "gmodel", NULL, TL_PK_CHOICE,
     kx_models, 3},
    {"drag", "drag", "D", "", 1.0, 0, 0, 1, 0, "drag", NULL, TL_PK_SWITCH, NULL, 0},
    {"dv", "impulse", "dv", "", 1.0, 0.1, 0, 1, 0, "dv1_norm", NULL, TL_PK_INTERVAL, NULL, 0},
    {"dv_hi", "impulse, upper end", "dv", "", 1.0, 0.1, 0, 1, 0, NULL, NULL,
     TL_PK_INTERVAL_END, NULL, 0},
    {"chi", "angle", "chi", "rad", 1.0, 0, -3.2, 3.2, 0, "chi1_rad", NULL, TL_PK_INTERVAL,
     NULL, 0},
    {"chi_hi", "angle, upper end", "chi", "rad", 1.0, 0, -3.2, 3.2, 0, NULL, NULL,
     TL_PK_INTERVAL_END, NULL, 0},
};
static const tl_problem kx = {.id = "kx", .params = kx_params, .nparams = 7};

static const char *kx_good = "variant,p_km,gmodel,drag,dv1_norm,chi1_rad,sweep\n"
                             "1,7500,flat,on,0.15,0..1.047197551,chi1_rad\n"
                             "2,7000,2,off,0..0.2,0,dv1_norm\n"
                             "3,8000,central,yes,0.3,-0.5,\n";

static void kx_error(const char *rows, const char *want)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s%s", kx_good, rows);
    tl_variants v;
    tl_error err;
    ck_assert_int_eq(tl_variants_parse(buf, strlen(buf), "t.csv", &kx, &v, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, want);
}

START_TEST(cells_of_every_kind)
{
    tl_variants v;
    tl_error err;
    ck_assert_msg(tl_variants_parse(kx_good, strlen(kx_good), "t.csv", &kx, &v, &err) == TL_OK,
                  "%s", err.msg);
    ck_assert_uint_eq(v.count, 3);
    const double want[3][7] = {{7500, 0, 1, 0.15, 0.15, 0, 1.047197551},
                               {7000, 2, 0, 0, 0.2, 0, 0},
                               {8000, 1, 1, 0.3, 0.3, -0.5, -0.5}};
    for (size_t r = 0; r < 3; r++)
        for (size_t k = 0; k < 7; k++)
            TL_ASSERT_NEAR(tl_variant_row(&v, r + 1)[k], want[r][k], 0);
    tl_variants_free(&v);
    kx_error("4,7000,round,off,0.1,0,dv1_norm\n",
             "t.csv:5: gmodel: gmodel = \"round\" is not one of the options: flat, central, j2");
    kx_error("4,7000,flat,maybe,0.1,0,dv1_norm\n",
             "t.csv:5: drag: drag = \"maybe\": allowed on or off (yes/no, 1/0)");
    kx_error("4,7000,flat,off,0.3..0.1,0,dv1_norm\n",
             "t.csv:5: dv1_norm: dv = 0.3..0.1: the interval's lower end is above its upper end");
    kx_error("4,7000,flat,off,0..1.5,0,dv1_norm\n",
             "t.csv:5: dv1_norm: dv_hi = 1.5 is out of range: allowed 0 <= dv_hi <= 1");
    kx_error("4,7000,flat,off,0.1,0,p_km\n",
             "t.csv:5: sweep: \"p_km\" is not the column of an interval");
    kx_error("4,7000,flat,off,0..0.1,0..1,dv1_norm\n",
             "t.csv:5: sweep: the variant sweeps dv1_norm, but chi1_rad is an interval too");
}
END_TEST

/* The lab's own file, once the transfer lab is registered: every row
 * reads, its sweep column agrees with its intervals. */
START_TEST(transfer_file_reads)
{
    const tl_problem *p = tl_problem_find("transfer");
    if (!p)
        return;
    tl_variants v;
    tl_error err;
    ck_assert_msg(tl_variants_load(getenv("TRAJLAB_DATA"), p, &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(v.count, 20);
    tl_variants_free(&v);
}
END_TEST

/* The provenance column: a note per row, "" for an empty cell, none
 * (all "") for a file without the column; the notes of the real
 * navigation file name what was reconstructed. */
START_TEST(provenance_notes_are_kept)
{
    tl_variants v;
    tl_error err;
    const char *text = "variant,raan_deg,incl_deg,argp_deg,p_km,e,nu0_deg,s0_h,provenance\n"
                       "1,120,28,30,8000,0.18,10,21, y4 reconstructed; d4 computed \n"
                       "2,30,52,180,21000,0.6,20,4,\n";
    ck_assert_int_eq(parse(text, &v, &err), TL_OK);
    ck_assert_ptr_nonnull(v.notes);
    ck_assert_str_eq(tl_variant_note(&v, 1), "y4 reconstructed; d4 computed");
    ck_assert_str_eq(tl_variant_note(&v, 2), "");
    ck_assert_ptr_null(tl_variant_note(&v, 3));
    TL_ASSERT_NEAR(tl_variant_row(&v, 2)[4], 0.6, 0);
    tl_variants_free(&v);
    ck_assert_int_eq(parse(good, &v, &err), TL_OK);
    ck_assert_ptr_null(v.notes);
    ck_assert_str_eq(tl_variant_note(&v, 1), "");
    tl_variants_free(&v);
    /* a bad row after a note: no leak, the usual message */
    expect_error("variant,raan_deg,incl_deg,argp_deg,p_km,e,nu0_deg,s0_h,provenance\n"
                 "1,120,28,30,8000,0.18,10,21,note\n"
                 "2,30,52,180,21000,x,20,4,note\n",
                 "t.csv:3: e: \"x\" is not a number");
    const tl_problem *p = tl_problem_find("navigation");
    if (!p)
        return;
    ck_assert_msg(tl_variants_load(getenv("TRAJLAB_DATA"), p, &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(v.count, 20);
    for (size_t i = 1; i <= 20; i++)
        ck_assert_msg(strlen(tl_variant_note(&v, i)) > 0, "navigation v%zu has no note", i);
    ck_assert_str_eq(tl_variant_note(&v, 1), "y4 reconstructed; d4 computed");
    ck_assert_ptr_nonnull(strstr(tl_variant_note(&v, 18), "synthesised"));
    tl_variants_free(&v);
}
END_TEST

/* ---- trajlab tasks against the registry -------------------------------- */

/* The lines of `trajlab ARGS` (stdout), up to max. */
static size_t cli_lines(const char *args, char lines[][512], size_t max)
{
    char cmd[1024];
    const char *top = getenv("top_builddir");
    snprintf(cmd, sizeof cmd, "'%s/trajlab' %s", top ? top : ".", args);
    FILE *f = popen(cmd, "r");
    ck_assert_msg(f != NULL, "cannot run %s", cmd);
    size_t n = 0;
    while (n < max && fgets(lines[n], sizeof lines[n], f))
        lines[n][strcspn(lines[n], "\n")] = '\0', n++;
    ck_assert_int_eq(pclose(f), 0);
    return n;
}

/* The line of lines that starts with the task's number and problem. */
static const char *task_line(char lines[][512], size_t n, const tl_preset *t,
                             const tl_problem *p)
{
    for (size_t i = 0; i < n; i++) {
        char id[64], prob[64];
        if (sscanf(lines[i], "%63s %63s", id, prob) == 2 && strcmp(id, t->id) == 0 &&
            strcmp(prob, p->id) == 0)
            return lines[i];
    }
    return NULL;
}

START_TEST(tasks_lists_the_registry)
{
    static char lines[400][512];
    size_t n = cli_lines("tasks", lines, 400), np, total = 0;
    const tl_problem *const *all = tl_registry(&np);
    for (size_t i = 0; i < np; i++)
        for (size_t k = 0; k < all[i]->npresets; k++, total++) {
            const tl_preset *t = &all[i]->presets[k];
            const char *line = task_line(lines, n, t, all[i]);
            ck_assert_msg(line != NULL, "trajlab tasks has no line for task %s (%s)", t->id,
                          all[i]->id);
            ck_assert_msg(strstr(line, t->title) != NULL, "task %s: \"%s\" without its title",
                          t->id, line);
        }
    ck_assert_msg(n == total, "trajlab tasks: %zu lines for %zu tasks", n, total);
    /* one problem's tasks: each with its statement */
    for (size_t i = 0; i < np; i++) {
        if (all[i]->npresets == 0)
            continue;
        char args[128];
        snprintf(args, sizeof args, "tasks %s", all[i]->id);
        size_t m = cli_lines(args, lines, 400), found = 0;
        for (size_t k = 0; k < all[i]->npresets; k++)
            for (size_t j = 0; j + 1 < m; j++) {
                char head[256];
                snprintf(head, sizeof head, "Task %s: %s", all[i]->presets[k].id,
                         all[i]->presets[k].title);
                const char *st = all[i]->presets[k].statement;
                if (strcmp(lines[j], head) == 0 &&
                    strncmp(lines[j + 1] + 2, st, strcspn(st, "\n")) == 0)
                    found++;
            }
        ck_assert_msg(found == all[i]->npresets, "trajlab tasks %s: %zu of %zu tasks with "
                      "their statements", all[i]->id, found, all[i]->npresets);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("variants");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, installed_table_matches_the_book);
    tcase_add_test(tc, tolerates_crlf_bom_spaces_and_extra_columns);
    tcase_add_test(tc, damage_is_reported_with_file_line_and_column);
    tcase_add_test(tc, missing_file_is_named);
    tcase_add_test(tc, mutations_never_crash);
    tcase_add_test(tc, cells_of_every_kind);
    tcase_add_test(tc, transfer_file_reads);
    tcase_add_test(tc, provenance_notes_are_kept);
    tcase_add_test(tc, tasks_lists_the_registry);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
