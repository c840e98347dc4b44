#include "check_tap.h"
#include "problem_test.h"
START_TEST(test_dummy) { ck_assert(1); }
END_TEST
int main(void)
{
    Suite *s = suite_create("lunar");
    TCase *tc = tcase_create("lunar");
    tcase_add_test(tc, test_dummy);
    suite_add_tcase(s, tc);
    return tl_check_main(s);
}
