#include "check_tap.h"
#include "problem_test.h"
START_TEST(x) { ck_assert_ptr_nonnull(pt_problem("phasing")); }
END_TEST
static Suite *suite(void) { Suite *s = suite_create("phasing"); TCase *tc = tcase_create("core"); tcase_add_test(tc, x); suite_add_tcase(s, tc); return s; }
int main(void) { return tl_check_main(suite()); }
