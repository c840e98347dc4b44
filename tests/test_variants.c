/* Variant tables: the real files load and match the book's table; every
 * kind of damage is reported as file:line: column: what is wrong. */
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

static Suite *suite(void)
{
    Suite *s = suite_create("variants");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, installed_table_matches_the_book);
    tcase_add_test(tc, tolerates_crlf_bom_spaces_and_extra_columns);
    tcase_add_test(tc, damage_is_reported_with_file_line_and_column);
    tcase_add_test(tc, missing_file_is_named);
    tcase_add_test(tc, mutations_never_crash);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
