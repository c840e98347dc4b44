/* The readers of user files (issue 14): the roll-table reader converts the
 * units its header names and refuses unknown ones, a duplicated column and
 * what is not a regular file; it stops at the first error (a huge file is
 * not read whole). The same checks hold for every reader: the variant
 * files, the coastlines, the shared whole-file reader. */
#include "check_tap.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/app.h"
#include "engine/constants.h"
#include "io/file.h"
#include "io/table.h"
#include "io/units.h"
#include "io/variants.h"
#include "problem.h"
#include "render/render.h"

static const tl_column roll_cols[2] = {
    {"t", "time t", "s", 1.0},
    {"roll", "roll angle γ", "deg", TL_DEG2RAD},
};

static tl_status parse(const char *text, tl_table *t, tl_error *err)
{
    return tl_table_parse(text, strlen(text), "r.csv", roll_cols, 2, t, err);
}

static void expect_error(const char *text, const char *want)
{
    tl_table t;
    tl_error err;
    ck_assert_int_eq(parse(text, &t, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, want);
    ck_assert_ptr_null(t.data);
}

/* A fresh directory under TMPDIR for this test's files. */
static char tmpdir[256];
static void make_tmp(void)
{
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/readers.XXXXXX", base && base[0] ? base : "/tmp");
    ck_assert_ptr_nonnull(mkdtemp(tmpdir));
}

static void drop_tmp(void)
{
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    ck_assert_int_eq(system(cmd), 0);
}

static void path_in(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/%s", tmpdir, name);
}

START_TEST(header_units_are_converted)
{
    tl_table a, b;
    tl_error err;
    /* 1.5 min = 90 s, 0.5 h = 1800 s; 0.25 rad and 30 deg in radians */
    ck_assert_msg(parse("t [min],roll [rad]\n1.5,0.25\n30,-1\n", &a, &err) == TL_OK, "%s",
                  err.msg);
    TL_ASSERT_NEAR(a.data[0], 90.0, 0);
    TL_ASSERT_NEAR(a.data[1], 0.25, 0);
    TL_ASSERT_NEAR(a.data[2], 1800.0, 0);
    TL_ASSERT_NEAR(a.data[3], -1.0, 0);
    tl_table_free(&a);
    ck_assert_msg(parse("roll [deg], t [h]\n30,0.5\n", &b, &err) == TL_OK, "%s", err.msg);
    TL_ASSERT_NEAR(b.data[0], 1800.0, 0);
    TL_ASSERT_NEAR(b.data[1], TL_PI / 6, 1e-15);
    tl_table_free(&b);
    /* no unit: the column's shown one */
    ck_assert(parse("t,roll\n2,180\n", &b, &err) == TL_OK);
    TL_ASSERT_NEAR(b.data[0], 2.0, 0);
    TL_ASSERT_NEAR(b.data[1], TL_PI, 1e-15);
    tl_table_free(&b);
}
END_TEST

START_TEST(unknown_and_foreign_units_are_refused_by_name)
{
    expect_error("t [fortnight],roll\n0,1\n",
                 "r.csv:1: \"t [fortnight]\": unknown unit (the column takes s, min, h)");
    expect_error("t,roll [grad]\n0,1\n",
                 "r.csv:1: \"roll [grad]\": unknown unit (the column takes deg, rad)");
    expect_error("t [km],roll\n0,1\n",
                 "r.csv:1: \"t [km]\": a unit of length (the column takes s, min, h)");
}
END_TEST

/* One source of truth: the unit a problem shows its table column in has
 * the SI value the units table gives it, so "t [s]" and "t" read alike. */
START_TEST(problem_table_units_are_in_the_units_table)
{
    size_t n, nu;
    const tl_problem *const *all = tl_registry(&n);
    const tl_unit *u = tl_units(&nu);
    ck_assert_uint_gt(nu, 0);
    for (size_t i = 0; i < nu; i++) /* a name means one unit */
        ck_assert_ptr_eq(tl_unit_find(u[i].name), &u[i]);
    for (size_t i = 0; i < n; i++)
        for (size_t c = 0; c < all[i]->ntable_cols; c++) {
            const tl_column *col = &all[i]->table_cols[c];
            const tl_unit *f = tl_unit_find(col->unit);
            ck_assert_msg(f != NULL, "%s: %s [%s] is not in the units table", all[i]->id,
                          col->name, col->unit);
            TL_ASSERT_NEAR(f->si, col->scale, 1e-15 * col->scale);
        }
    TL_ASSERT_NEAR(tl_unit_find("min")->si, 60, 0);
    TL_ASSERT_NEAR(tl_unit_find("h")->si, 3600, 0);
    TL_ASSERT_NEAR(tl_unit_find("km")->si, 1000, 0);
    TL_ASSERT_NEAR(tl_unit_find("deg")->si * 180, TL_PI, 1e-15);
}
END_TEST

START_TEST(duplicated_column_is_refused)
{
    expect_error("t,roll,t\n0,1,5\n", "r.csv:1: t: column appears twice");
    expect_error("t [s],roll,roll [rad]\n0,1,2\n", "r.csv:1: roll: column appears twice");
}
END_TEST

START_TEST(bom_is_accepted)
{
    tl_table t;
    tl_error err;
    ck_assert_msg(parse("\xEF\xBB\xBFt [s],roll [deg]\r\n0,90\r\n", &t, &err) == TL_OK, "%s",
                  err.msg);
    ck_assert_uint_eq(t.nrows, 1);
    TL_ASSERT_NEAR(t.data[1], TL_PI / 2, 1e-15);
    tl_table_free(&t);
}
END_TEST

START_TEST(first_error_stops_the_reading)
{
    /* the bad row 3 is named, not the NUL byte that follows it */
    static const char text[] = "t,roll\n0,1\nx,2\n\0\n";
    tl_table t;
    tl_error err;
    ck_assert_int_eq(tl_table_parse(text, sizeof text - 1, "r.csv", roll_cols, 2, &t, &err),
                     TL_EINVAL);
    ck_assert_str_eq(err.msg, "r.csv:3: t: \"x\" is not a number");
}
END_TEST

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    ck_assert_int_eq(fclose(f), 0);
}

/* Each of these must be refused at once: the test's timeout (4 s) fails a
 * reader that blocks on the FIFO or reads /dev/zero without end. */
static void expect_refused(const char *path, const char *kind)
{
    tl_table t;
    tl_error err;
    char want[512];
    snprintf(want, sizeof want, "%s: not a regular file (%s)", path, kind);
    ck_assert_int_eq(tl_table_load(path, roll_cols, 2, &t, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, want);
    size_t len;
    ck_assert_ptr_null(tl_read_file(path, &len, &err));
    ck_assert_str_eq(err.msg, want);
    tl_polylines pl;
    ck_assert_int_ne(tl_polylines_load(path, &pl, &err), TL_OK);
    ck_assert_msg(strstr(err.msg, want) != NULL, "%s", err.msg);
}

START_TEST(only_regular_files_are_read)
{
    char fifo[512], link[512], good[512];
    make_tmp();
    path_in(fifo, sizeof fifo, "fifo.csv");
    path_in(link, sizeof link, "zero.csv");
    path_in(good, sizeof good, "good.csv");
    ck_assert_int_eq(mkfifo(fifo, 0600), 0);
    ck_assert_int_eq(symlink("/dev/zero", link), 0);
    expect_refused(fifo, "a FIFO");
    expect_refused(link, "a character device");
    expect_refused("/dev/zero", "a character device");
    expect_refused(tmpdir, "a directory");
    /* a symlink to a regular file is its file */
    write_file(good, "t,roll\n0,1\n");
    char glink[512];
    path_in(glink, sizeof glink, "good-link.csv");
    ck_assert_int_eq(symlink(good, glink), 0);
    tl_table t;
    tl_error err;
    ck_assert_msg(tl_table_load(glink, roll_cols, 2, &t, &err) == TL_OK, "%s", err.msg);
    tl_table_free(&t);
    /* a variant file that is a FIFO */
    char vdir[512], vfile[600];
    path_in(vdir, sizeof vdir, "variants");
    ck_assert_int_eq(mkdir(vdir, 0700), 0);
    snprintf(vfile, sizeof vfile, "%s/groundtrack.csv", vdir);
    ck_assert_int_eq(mkfifo(vfile, 0600), 0);
    tl_variants v;
    ck_assert_int_eq(tl_variants_load(tmpdir, tl_problem_find("groundtrack"), &v, &err),
                     TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "not a regular file (a FIFO)") != NULL, "%s", err.msg);
    drop_tmp();
}
END_TEST

START_TEST(whole_file_reader_states_its_limit)
{
    char p[512];
    make_tmp();
    path_in(p, sizeof p, "eleven");
    write_file(p, "0123456789\n");
    size_t len;
    tl_error err;
    char want[600];
    ck_assert_ptr_null(tl_file_read(p, 10, &len, &err));
    snprintf(want, sizeof want, "%s: 11 bytes, more than the limit of 10 bytes", p);
    ck_assert_str_eq(err.msg, want);
    char *text = tl_file_read(p, 11, &len, &err);
    ck_assert_ptr_nonnull(text);
    ck_assert_uint_eq(len, 11);
    free(text);
    drop_tmp();
}
END_TEST

/* 100,001 rows and then a gigabyte (a sparse hole: NUL bytes): a reader
 * that read the file whole would take the gigabyte (and then call it not
 * a text table); this one stops at the row limit. */
START_TEST(row_limit_stops_before_the_rest_is_read)
{
    char p[512];
    make_tmp();
    path_in(p, sizeof p, "huge.csv");
    FILE *f = fopen(p, "wb");
    ck_assert_ptr_nonnull(f);
    fputs("t,roll\n", f);
    for (int i = 0; i <= TL_TABLE_MAX_ROWS; i++)
        fprintf(f, "%d,0\n", i);
    ck_assert_int_eq(fclose(f), 0);
    ck_assert_int_eq(truncate(p, (off_t)1 << 30), 0);
    tl_table t;
    tl_error err;
    char want[600];
    ck_assert_int_eq(tl_table_load(p, roll_cols, 2, &t, &err), TL_EINVAL);
    snprintf(want, sizeof want, "%s:%d: row: more than %d rows", p, TL_TABLE_MAX_ROWS + 2,
             TL_TABLE_MAX_ROWS);
    ck_assert_str_eq(err.msg, want);
    unlink(p);
    drop_tmp();
}
END_TEST

START_TEST(size_limit_is_stated)
{
    char p[512];
    make_tmp();
    path_in(p, sizeof p, "comments.csv");
    FILE *f = fopen(p, "wb");
    ck_assert_ptr_nonnull(f);
    char line[1024];
    memset(line, 'x', sizeof line);
    line[0] = '#';
    line[sizeof line - 1] = '\n';
    for (size_t n = 0; n <= TL_TABLE_MAX_BYTES; n += sizeof line)
        fwrite(line, 1, sizeof line, f);
    ck_assert_int_eq(fclose(f), 0);
    tl_table t;
    tl_error err;
    char want[600];
    ck_assert_int_eq(tl_table_load(p, roll_cols, 2, &t, &err), TL_EINVAL);
    snprintf(want, sizeof want, "%s: more than the limit of %zu bytes", p,
             (size_t)TL_TABLE_MAX_BYTES);
    ck_assert_str_eq(err.msg, want);
    unlink(p);
    /* a line without end is refused at its limit */
    char *big = malloc(TL_TABLE_LINE_MAX + 10);
    memset(big, '1', TL_TABLE_LINE_MAX + 9);
    memcpy(big, "t,roll\n", 7);
    big[TL_TABLE_LINE_MAX + 9] = '\0';
    ck_assert_int_eq(parse(big, &t, &err), TL_EINVAL);
    snprintf(want, sizeof want, "r.csv:2: a line longer than %d bytes", TL_TABLE_LINE_MAX);
    ck_assert_str_eq(err.msg, want);
    free(big);
    drop_tmp();
}
END_TEST

/* The export's check for files made from other values reads the params
 * file it finds: a FIFO of that name must not block it (it is listed as a
 * file to replace, not read). */
START_TEST(export_check_does_not_block_on_a_fifo)
{
    const tl_problem *p = tl_problem_find("groundtrack");
    double shown[TL_MAX_PARAMS];
    tl_error err;
    tl_result r;
    make_tmp();
    ck_assert(tl_app_values(p, NULL, 0, shown, &err) == TL_OK);
    tl_result_init(&r);
    ck_assert_msg(tl_problem_run(p, shown, NULL, &r) == TL_OK, "%s", r.message);
    char fifo[600];
    snprintf(fifo, sizeof fifo, "%s/groundtrack-custom-params.csv", tmpdir);
    ck_assert_int_eq(mkfifo(fifo, 0600), 0);
    tl_app_origin o = {0};
    tl_export_list *list = malloc(sizeof *list);
    ck_assert_ptr_nonnull(list);
    ck_assert_msg(tl_app_export_conflicts(p, &r, &o, shown, NULL, tmpdir, list, &err) == TL_OK,
                  "%s", err.msg);
    ck_assert_uint_eq(list->count, 1);
    ck_assert_str_eq(list->paths[0], fifo);
    free(list);
    tl_result_free(&r);
    drop_tmp();
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("readers");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 10);
    tcase_add_test(tc, header_units_are_converted);
    tcase_add_test(tc, unknown_and_foreign_units_are_refused_by_name);
    tcase_add_test(tc, problem_table_units_are_in_the_units_table);
    tcase_add_test(tc, duplicated_column_is_refused);
    tcase_add_test(tc, bom_is_accepted);
    tcase_add_test(tc, first_error_stops_the_reading);
    tcase_add_test(tc, only_regular_files_are_read);
    tcase_add_test(tc, whole_file_reader_states_its_limit);
    tcase_add_test(tc, row_limit_stops_before_the_rest_is_read);
    tcase_add_test(tc, size_limit_is_stated);
    tcase_add_test(tc, export_check_does_not_block_on_a_fifo);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
