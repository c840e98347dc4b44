#include "check_tap.h"
#include "problem_test.h"
START_TEST(placeholder) { ck_assert(pt_problem("threebody") != NULL); }
END_TEST
static Suite *suite(void)
{
    Suite *s = suite_create("threebody");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, placeholder);
    suite_add_tcase(s, tc);
    return s;
}
int main(void) { return tl_check_main(suite()); }
