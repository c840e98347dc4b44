/* trajlab tests: run a Check suite and report in TAP, so the automake
 * harness (and CI) counts every test case. */
#ifndef TL_CHECK_TAP_H
#define TL_CHECK_TAP_H

#include <check.h>
#include <math.h>
#include <stdlib.h>

static inline int tl_check_main(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_set_tap(sr, "-");
    srunner_run_all(sr, CK_SILENT);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

/* |got - want| <= tol, printing both in full on failure. */
#define TL_ASSERT_NEAR(got, want, tol)                                         \
    do {                                                                       \
        double tl_g_ = (got), tl_w_ = (want), tl_t_ = (tol);                   \
        ck_assert_msg(fabs(tl_g_ - tl_w_) <= tl_t_,                            \
                      "%s: wanted %.17g, got %.17g (diff %.3g, tol %.3g)",     \
                      #got, tl_w_, tl_g_, tl_g_ - tl_w_, tl_t_);               \
    } while (0)

#endif
