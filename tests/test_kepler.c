/* Unit tests of src/engine/kepler.c against independent truth: Kepler's
 * equation substituted back, exact pairs, published textbook examples,
 * the identities (2.43) and the turn continuity of (2.42). */
#include "check_tap.h"

#include "constants.h"
#include "kepler.h"

static double kepler_residual(double E, double e, double M)
{
    return E - e * sin(E) - M;
}

START_TEST(test_newton_substitution)
{
    /* e from 0 to 0.99, M over several turns both ways. */
    for (int ie = 0; ie <= 99; ie++) {
        double e = 0.01 * ie;
        for (int im = -40; im <= 40; im++) {
            double M = 0.37 * im;
            double E = 0.0;
            int it = -1;
            ck_assert_int_eq(tl_kepler_solve(M, e, M, TL_KEPLER_NEWTON, &E, &it), TL_OK);
            ck_assert_int_ge(it, 1);
            ck_assert_int_le(it, 100);
            TL_ASSERT_NEAR(kepler_residual(E, e, M), 0.0, 1e-12);
        }
    }
}
END_TEST

START_TEST(test_newton_any_guess)
{
    /* The safeguarded Newton converges from poor starting values. */
    const double guesses[] = {-50.0, -3.0, 0.0, 1e-9, 3.0, 50.0};
    for (size_t g = 0; g < sizeof guesses / sizeof guesses[0]; g++) {
        for (int im = -6; im <= 6; im++) {
            double M = 0.5 * im, E;
            ck_assert_int_eq(tl_kepler_solve(M, 0.99, guesses[g], TL_KEPLER_NEWTON, &E, NULL), TL_OK);
            TL_ASSERT_NEAR(kepler_residual(E, 0.99, M), 0.0, 1e-12);
        }
    }
}
END_TEST

START_TEST(test_exact_pairs)
{
    double E;
    /* e = 0: E = M. */
    for (int im = -10; im <= 10; im++) {
        ck_assert_int_eq(tl_kepler_solve(0.3 * im, 0.0, 0.3 * im, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
        TL_ASSERT_NEAR(E, 0.3 * im, 1e-15);
    }
    for (int ie = 0; ie < 10; ie++) {
        double e = 0.1 * ie + 0.05;
        /* E = pi at M = pi; E = pi/2 at M = pi/2 - e; E = 0 at M = 0. */
        ck_assert_int_eq(tl_kepler_solve(TL_PI, e, TL_PI, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
        TL_ASSERT_NEAR(E, TL_PI, 1e-12);
        ck_assert_int_eq(tl_kepler_solve(TL_PI / 2 - e, e, 0.0, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
        TL_ASSERT_NEAR(E, TL_PI / 2, 1e-12);
        ck_assert_int_eq(tl_kepler_solve(0.0, e, 0.0, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
        TL_ASSERT_NEAR(E, 0.0, 1e-12);
        /* One more turn adds 2 pi. */
        ck_assert_int_eq(tl_kepler_solve(TL_PI / 2 - e + 4 * TL_PI, e, 0.0, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
        TL_ASSERT_NEAR(E, TL_PI / 2 + 4 * TL_PI, 1e-11);
    }
}
END_TEST

START_TEST(test_textbook_examples)
{
    double E;
    /* Vallado, Fundamentals of Astrodynamics and Applications, Example 2-1:
     * M = 235.4 deg, e = 0.4 gives E = 220.512074767522 deg. */
    ck_assert_int_eq(tl_kepler_solve(235.4 * TL_DEG2RAD, 0.4, 235.4 * TL_DEG2RAD, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
    TL_ASSERT_NEAR(E * TL_RAD2DEG, 220.512074767522, 1e-9);
    /* Curtis, Orbital Mechanics for Engineering Students, Example 3.2:
     * e = 0.37255, M = 3.6029 rad gives E = 3.4794 rad (printed to 4 decimals). */
    ck_assert_int_eq(tl_kepler_solve(3.6029, 0.37255, 3.6029, TL_KEPLER_NEWTON, &E, NULL), TL_OK);
    TL_ASSERT_NEAR(E, 3.4794, 5e-5);
}
END_TEST

START_TEST(test_book_method)
{
    /* Stopping at |dE| < tol makes the residual of (2.46) smaller than
     * e * tol < tol, since the next step would be that residual. */
    for (int ie = 0; ie <= 99; ie += 3) {
        double e = 0.01 * ie, Eprev = 0.0;
        for (int k = 0; k <= 300; k++) { /* LAB 2: t_k = k 0.01 T over 3 T */
            double M = TL_TWO_PI * 0.01 * k, E;
            int it = 0;
            ck_assert_int_eq(tl_kepler_solve(M, e, Eprev, TL_KEPLER_BOOK, &E, &it), TL_OK);
            ck_assert_int_ge(it, 1);
            TL_ASSERT_NEAR(kepler_residual(E, e, M), 0.0, 1e-3);
            Eprev = E;
        }
    }
}
END_TEST

START_TEST(test_book_step_epoch)
{
    /* (2.46) with an epoch E0 != 0: residual below the tolerance. */
    const double e = 0.6, E0 = 0.7, tol = 1e-10;
    for (int k = 0; k < 50; k++) {
        double nt = 0.2 * k, E;
        int it;
        ck_assert_int_eq(tl_kepler_book_step(nt, e, E0, E0, tol, &E, &it), TL_OK);
        double res = E - E0 - e * (sin(E) - sin(E0)) - nt;
        TL_ASSERT_NEAR(res, 0.0, tol);
    }
}
END_TEST

START_TEST(test_invalid)
{
    double E = 0.0;
    ck_assert_int_eq(tl_kepler_solve(1.0, 1.0, 1.0, TL_KEPLER_NEWTON, &E, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_kepler_solve(1.0, -0.1, 1.0, TL_KEPLER_NEWTON, &E, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_kepler_solve(NAN, 0.1, 1.0, TL_KEPLER_NEWTON, &E, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_kepler_solve(1.0, NAN, 1.0, TL_KEPLER_BOOK, &E, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_kepler_solve(1.0, 0.1, 1.0, TL_KEPLER_NEWTON, NULL, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_kepler_book_step(1.0, 0.1, 0.0, 1.0, 0.0, &E, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_kepler_book_step(1.0, 0.1, 0.0, 1.0, -1.0, &E, NULL), TL_EINVAL);
    /* e -> 1 near perigee: the contraction factor is ~1, 100000 steps are too few. */
    ck_assert_int_eq(tl_kepler_book_step(0.0, 0.999999, 0.0, 1.0, 1e-12, &E, NULL), TL_ENOCONV);
    ck_assert(isnan(tl_true_from_eccentric(1.0, 1.0)));
    ck_assert(isnan(tl_period(-1.0, TL_MU_EARTH)));
}
END_TEST

START_TEST(test_anomalies_2_43)
{
    /* (2.42) agrees with (2.43) and the inverse is a round trip. */
    for (int ie = 0; ie <= 99; ie += 7) {
        double e = 0.01 * ie;
        for (int k = -100; k <= 100; k++) {
            double E = 0.0731 * k;
            double eta = tl_true_from_eccentric(E, e);
            double den = 1.0 - e * cos(E);
            TL_ASSERT_NEAR(cos(eta), (cos(E) - e) / den, 1e-13);
            TL_ASSERT_NEAR(sin(eta), sqrt(1.0 - e * e) * sin(E) / den, 1e-13);
            TL_ASSERT_NEAR(tl_eccentric_from_true(eta, e), E, 1e-12);
            /* Same number of turns as E: |eta - E| < pi. */
            ck_assert(fabs(eta - E) < TL_PI);
        }
    }
}
END_TEST

START_TEST(test_anomalies_turns)
{
    /* f(E + 2 pi k) = f(E) + 2 pi k, also across E = pi where tg(E/2)
     * is infinite, and at the apsides eta = E. */
    const double Es[] = {-3.0, -TL_PI, 0.0, 1.0, 3.1415, TL_PI, 3.1417, 6.0};
    for (size_t i = 0; i < sizeof Es / sizeof Es[0]; i++) {
        for (int k = -5; k <= 5; k++) {
            double e = 0.7, s = TL_TWO_PI * k;
            TL_ASSERT_NEAR(tl_true_from_eccentric(Es[i] + s, e), tl_true_from_eccentric(Es[i], e) + s, 1e-12);
            TL_ASSERT_NEAR(tl_eccentric_from_true(Es[i] + s, e), tl_eccentric_from_true(Es[i], e) + s, 1e-12);
        }
    }
    TL_ASSERT_NEAR(tl_true_from_eccentric(TL_PI, 0.9), TL_PI, 1e-12);
    TL_ASSERT_NEAR(tl_true_from_eccentric(3 * TL_PI, 0.9), 3 * TL_PI, 1e-12);
    TL_ASSERT_NEAR(tl_true_from_eccentric(-TL_PI, 0.9), -TL_PI, 1e-12);
    /* Continuity: a small step in E gives a small step in eta near pi. */
    double a = tl_true_from_eccentric(TL_PI - 1e-9, 0.5), b = tl_true_from_eccentric(TL_PI + 1e-9, 0.5);
    ck_assert(fabs(b - a) < 1e-8);
}
END_TEST

START_TEST(test_period)
{
    /* Geostationary radius 42164.2 km gives the sidereal day 86164.09 s
     * (inventory Part 3, row 16). */
    TL_ASSERT_NEAR(tl_period(42164.2e3, TL_MU_EARTH), 86164.09, 5.0);
    double a = 7000e3;
    TL_ASSERT_NEAR(tl_period(a, TL_MU_EARTH) * tl_mean_motion(a, TL_MU_EARTH), TL_TWO_PI, 1e-12);
    /* Kepler's third law: T^2 / a^3 = 4 pi^2 / mu. */
    double T = tl_period(a, TL_MU_EARTH);
    TL_ASSERT_NEAR(T * T / (a * a * a), 4 * TL_PI * TL_PI / TL_MU_EARTH, 1e-25);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("kepler");
    TCase *tc = tcase_create("kepler");
    tcase_add_test(tc, test_newton_substitution);
    tcase_add_test(tc, test_newton_any_guess);
    tcase_add_test(tc, test_exact_pairs);
    tcase_add_test(tc, test_textbook_examples);
    tcase_add_test(tc, test_book_method);
    tcase_add_test(tc, test_book_step_epoch);
    tcase_add_test(tc, test_invalid);
    tcase_add_test(tc, test_anomalies_2_43);
    tcase_add_test(tc, test_anomalies_turns);
    tcase_add_test(tc, test_period);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
