/* Unit tests of src/engine/conics.c against independent truth: the
 * integrals of motion, vis-viva, apsides, the book's printed speeds, and
 * state-vector round trips. */
#include "check_tap.h"

#include <string.h>

#include "conics.h"
#include "constants.h"
#include "kepler.h"
#include "vecmat.h"

static const double MU = TL_MU_EARTH;

START_TEST(test_cosmic_speeds)
{
    /* L1160: V1 = 7910 m/s at R = 6371 km; L1170: V2 = 11180 m/s (rounded
     * from 11186). */
    TL_ASSERT_NEAR(tl_v_circular(TL_R_EARTH, MU), 7910.0, 1.0);
    TL_ASSERT_NEAR(tl_v_parabolic(TL_R_EARTH, MU), 11180.0, 10.0);
    TL_ASSERT_NEAR(tl_v_parabolic(7e6, MU), sqrt(2.0) * tl_v_circular(7e6, MU), 1e-9);
    /* Circular orbit: the energy is -mu/(2r) and the parabolic one 0. */
    double r = 7e6;
    TL_ASSERT_NEAR(tl_energy(r, tl_v_circular(r, MU), MU), -MU / (2 * r), 1e-6);
    TL_ASSERT_NEAR(tl_energy(r, tl_v_parabolic(r, MU), MU), 0.0, 1e-6);
}
END_TEST

START_TEST(test_conic_from_rvtheta)
{
    /* (2.15)-(2.18) against p = C^2/mu and e = sqrt(1 + 2 h C^2/mu^2). */
    for (int k = 0; k < 20; k++) {
        double r = 6.6e6 + 1e6 * k, v = 5000.0 + 300.0 * k, th = -0.5 + 0.05 * k;
        double p, e, C = tl_area_constant(r, v, th), h = tl_energy(r, v, MU);
        tl_conic_from_rvtheta(r, v, th, MU, &p, &e);
        TL_ASSERT_NEAR(p, C * C / MU, 1e-6);
        TL_ASSERT_NEAR(e, sqrt(1.0 + 2.0 * h * C * C / (MU * MU)), 1e-12);
        /* (2.16) gives back r at the true anomaly with (2.48) theta. */
        double eta = atan2(p / r * tan(th), p / r - 1.0); /* e sin, e cos */
        TL_ASSERT_NEAR(tl_conic_radius(p, e, eta), r, 1e-6);
        TL_ASSERT_NEAR(tl_flight_path_angle(e, eta), th, 1e-12);
    }
    double p, e;
    tl_conic_from_rvtheta(7e6, tl_v_circular(7e6, MU), 0.0, MU, &p, &e);
    TL_ASSERT_NEAR(e, 0.0, 1e-7);
    TL_ASSERT_NEAR(p, 7e6, 1e-6);
}
END_TEST

START_TEST(test_apsides)
{
    const double p = 8000e3, e = 0.18; /* LAB 2 variant 1 */
    double rp = tl_periapsis(p, e), ra = tl_apoapsis(p, e), a = tl_ellipse_a(p, e);
    /* inventory LAB 2 table: r_pi = 6779.7 km, r_a = 9756.1 km, a = 8267.9 km. */
    TL_ASSERT_NEAR(rp, 6779.7e3, 100.0);
    TL_ASSERT_NEAR(ra, 9756.1e3, 100.0);
    TL_ASSERT_NEAR(a, 8267.9e3, 100.0);
    TL_ASSERT_NEAR(a, 0.5 * (ra + rp), 1e-6);                        /* (2.24) */
    TL_ASSERT_NEAR(rp, a * (1.0 - e), 1e-6);                         /* (2.37) */
    TL_ASSERT_NEAR(tl_ellipse_b(a, e), sqrt(ra * rp), 1e-6);         /* b^2 = r_a r_pi */
    double e2, p2;
    tl_ellipse_from_apsides(ra, rp, &e2, &p2);                       /* (2.26) */
    TL_ASSERT_NEAR(e2, e, 1e-15);
    TL_ASSERT_NEAR(p2, p, 1e-6);
    TL_ASSERT_NEAR(tl_conic_radius(p, e, 0.0), rp, 1e-6);
    TL_ASSERT_NEAR(tl_conic_radius(p, e, TL_PI), ra, 1e-6);
    ck_assert(isinf(tl_apoapsis(p, 1.0)));
    ck_assert(isinf(tl_ellipse_a(p, 1.5)));
    /* T of variant 1: 7481.7 s (inventory LAB 2 table). */
    TL_ASSERT_NEAR(tl_period(a, MU), 7481.7, 0.5);
}
END_TEST

START_TEST(test_apsis_speeds)
{
    const double ra = 40000e3, rp = 7000e3;
    double va, vp, va2, vp2, e, p;
    tl_v_apsides(ra, rp, MU, &va, &vp);
    tl_ellipse_from_apsides(ra, rp, &e, &p);
    tl_v_apsides_pe(p, e, MU, &va2, &vp2);
    TL_ASSERT_NEAR(va, va2, 1e-9);
    TL_ASSERT_NEAR(vp, vp2, 1e-9);
    double a = 0.5 * (ra + rp);
    TL_ASSERT_NEAR(vp, tl_v_visviva(rp, a, MU), 1e-9);
    TL_ASSERT_NEAR(va, tl_v_visviva(ra, a, MU), 1e-9);
    TL_ASSERT_NEAR(va * ra, vp * rp, 1e-3); /* area integral at the apsides */
}
END_TEST

START_TEST(test_radial_transverse)
{
    const double p = 12000e3, e = 0.5;
    for (int k = 0; k < 36; k++) {
        double eta = k * 10.0 * TL_DEG2RAD, vr, vt, r = tl_conic_radius(p, e, eta);
        tl_v_radial_transverse(p, e, eta, MU, &vr, &vt);
        TL_ASSERT_NEAR(tan(tl_flight_path_angle(e, eta)) * vt, vr, 1e-9); /* (2.48) */
        TL_ASSERT_NEAR(r * vt, sqrt(MU * p), 1e-3);                       /* C = r V_t */
        TL_ASSERT_NEAR(sqrt(vr * vr + vt * vt), tl_v_visviva(r, tl_ellipse_a(p, e), MU), 1e-8);
    }
}
END_TEST

START_TEST(test_hyperbola)
{
    const double p = 20000e3, e = 1.8, rp = tl_periapsis(p, e);
    double a = tl_hyperbola_a(p, e), b = tl_hyperbola_b(a, e);
    TL_ASSERT_NEAR(tl_hyperbola_rp(a, e), rp, 1e-6);      /* (2.33) = (2.20) */
    TL_ASSERT_NEAR(a * (e * e - 1.0), b * b / a, 1e-3);    /* (2.35) */
    TL_ASSERT_NEAR(sqrt(1.0 + (b / a) * (b / a)), e, 1e-14); /* (2.34) */
    /* (2.29)-(2.30): energy mu/(2a), V^2 = V_par^2 + V_inf^2 at any r. */
    double vp = sqrt(MU / p) * (1.0 + e), h = tl_energy(rp, vp, MU);
    TL_ASSERT_NEAR(h, MU / (2.0 * a), 1e-6);
    double vinf = tl_v_infinity(h);
    TL_ASSERT_NEAR(vp * vp, tl_v_parabolic(rp, MU) * tl_v_parabolic(rp, MU) + vinf * vinf, 1e-4);
    /* C = d V_inf with the impact parameter d = b (L1232). */
    TL_ASSERT_NEAR(b * vinf, sqrt(MU * p), 1e-2);
    ck_assert(isnan(tl_v_infinity(-1.0)));
}
END_TEST

static void check_integrals(const tl_elements *el, const double r[3], const double v[3])
{
    /* Energy (2.2) and area constant (2.3) of the state equal the conic's:
     * h = -mu (1 - e^2)/(2 p), |C| = sqrt(mu p). */
    double C[3];
    tl_vcross(r, v, C);
    TL_ASSERT_NEAR(tl_energy(tl_vnorm(r), tl_vnorm(v), MU), -MU * (1.0 - el->e * el->e) / (2.0 * el->p),
                   1e-8 * MU / el->p);
    TL_ASSERT_NEAR(tl_vnorm(C), sqrt(MU * el->p), 1e-12 * sqrt(MU * el->p));
    TL_ASSERT_NEAR(C[2] / tl_vnorm(C), cos(el->i), 1e-13);
}

static double angle_diff(double a, double b)
{
    return remainder(a - b, TL_TWO_PI);
}

START_TEST(test_elements_round_trip)
{
    tl_error err;
    for (int ie = 0; ie < 5; ie++)
        for (int ii = 0; ii < 5; ii++)
            for (int k = 0; k < 12; k++) {
                tl_elements el = {9000e3 + 5000e3 * ie, 0.05 + 0.22 * ie, 0.1 + 0.7 * ii,
                                  0.5 * k, 1.0 + 0.4 * k, 0.3 + 0.5 * k}, back;
                el.raan = fmod(el.raan, TL_TWO_PI);
                double r[3], v[3], r2[3], v2[3];
                ck_assert_int_eq(tl_elements_to_state(&el, MU, r, v, &err), TL_OK);
                check_integrals(&el, r, v);
                ck_assert_int_eq(tl_state_to_elements(r, v, MU, &back, &err), TL_OK);
                TL_ASSERT_NEAR(back.p, el.p, 1e-8 * el.p);
                TL_ASSERT_NEAR(back.e, el.e, 1e-12);
                TL_ASSERT_NEAR(back.i, el.i, 1e-12);
                TL_ASSERT_NEAR(angle_diff(back.raan, el.raan), 0.0, 1e-12);
                TL_ASSERT_NEAR(angle_diff(back.argp, el.argp), 0.0, 1e-10);
                TL_ASSERT_NEAR(angle_diff(back.eta, el.eta), 0.0, 1e-10);
                ck_assert(back.raan >= 0 && back.raan < TL_TWO_PI);
                ck_assert(back.argp >= 0 && back.argp < TL_TWO_PI);
                ck_assert(back.eta >= 0 && back.eta < TL_TWO_PI);
                /* and the state back again */
                ck_assert_int_eq(tl_elements_to_state(&back, MU, r2, v2, &err), TL_OK);
                for (int j = 0; j < 3; j++) {
                    TL_ASSERT_NEAR(r2[j], r[j], 1e-13 * tl_vnorm(r));
                    TL_ASSERT_NEAR(v2[j], v[j], 1e-12 * tl_vnorm(v));
                }
            }
}
END_TEST

START_TEST(test_conservation_along_orbit)
{
    /* Two points of the same orbit: same energy, same C vector, and the
     * vis-viva speed. */
    tl_elements el = {15000e3, 0.6, 1.0, 2.0, 3.0, 0.0};
    double r0[3], v0[3], C0[3];
    ck_assert_int_eq(tl_elements_to_state(&el, MU, r0, v0, NULL), TL_OK);
    tl_vcross(r0, v0, C0);
    double h0 = tl_energy(tl_vnorm(r0), tl_vnorm(v0), MU), a = tl_ellipse_a(el.p, el.e);
    for (int k = 1; k < 36; k++) {
        el.eta = k * 10.0 * TL_DEG2RAD;
        double r[3], v[3], C[3];
        ck_assert_int_eq(tl_elements_to_state(&el, MU, r, v, NULL), TL_OK);
        tl_vcross(r, v, C);
        TL_ASSERT_NEAR(tl_energy(tl_vnorm(r), tl_vnorm(v), MU), h0, 1e-8 * fabs(h0));
        for (int j = 0; j < 3; j++)
            TL_ASSERT_NEAR(C[j], C0[j], 1e-12 * tl_vnorm(C0));
        TL_ASSERT_NEAR(tl_vnorm(v), tl_v_visviva(tl_vnorm(r), a, MU), 1e-8);
    }
}
END_TEST

START_TEST(test_task_2_8)
{
    /* Task 2.8 (L1364): r = [8000 km; 0; 0], V = [0; 3938; 6829] m/s.
     * r is perpendicular to V, so this is an apsis on the node line:
     * Omega = 0, omega = 0 or pi, i = atan(6829/3938), p = r^2 V^2 / mu,
     * e = |nu - 1| with nu = V^2 r / mu. */
    const double r[3] = {8000e3, 0, 0}, v[3] = {0, 3938.0, 6829.0};
    tl_elements el;
    ck_assert_int_eq(tl_state_to_elements(r, v, MU, &el, NULL), TL_OK);
    double V2 = 3938.0 * 3938.0 + 6829.0 * 6829.0, nu = V2 * 8000e3 / MU;
    TL_ASSERT_NEAR(el.i, atan2(6829.0, 3938.0), 1e-14);
    TL_ASSERT_NEAR(el.raan, 0.0, 1e-14);
    TL_ASSERT_NEAR(el.p, 8000e3 * 8000e3 * V2 / MU, 1e-6);
    TL_ASSERT_NEAR(el.e, fabs(nu - 1.0), 1e-13);
    ck_assert(nu > 1.0); /* the point is the perigee */
    TL_ASSERT_NEAR(angle_diff(el.argp, 0.0), 0.0, 1e-12);
    TL_ASSERT_NEAR(angle_diff(el.eta, 0.0), 0.0, 1e-12);
}
END_TEST

START_TEST(test_degenerate_orbits)
{
    tl_error err;
    double r[3], v[3];
    /* Circular equatorial: raan = argp = 0, eta = the longitude. */
    tl_elements el = {7000e3, 0.0, 0.0, 0.0, 0.0, 1.2}, back;
    ck_assert_int_eq(tl_elements_to_state(&el, MU, r, v, &err), TL_OK);
    ck_assert_int_eq(tl_state_to_elements(r, v, MU, &back, &err), TL_OK);
    TL_ASSERT_NEAR(back.e, 0.0, 1e-13);
    TL_ASSERT_NEAR(back.raan, 0.0, 0.0);
    TL_ASSERT_NEAR(back.argp, 0.0, 0.0);
    TL_ASSERT_NEAR(back.eta, atan2(r[1], r[0]), 1e-12);
    /* Retrograde equatorial, eccentric. */
    tl_elements rel = {9000e3, 0.3, TL_PI, 0.0, 0.7, 0.4};
    ck_assert_int_eq(tl_elements_to_state(&rel, MU, r, v, &err), TL_OK);
    ck_assert_int_eq(tl_state_to_elements(r, v, MU, &back, &err), TL_OK);
    TL_ASSERT_NEAR(back.i, TL_PI, 1e-12);
    TL_ASSERT_NEAR(angle_diff(back.argp, 0.7), 0.0, 1e-10);
    TL_ASSERT_NEAR(angle_diff(back.eta, 0.4), 0.0, 1e-10);
    /* Hyperbolic state round trip. */
    tl_elements hyp = {20000e3, 1.8, 0.9, 1.0, 2.0, 0.5};
    ck_assert_int_eq(tl_elements_to_state(&hyp, MU, r, v, &err), TL_OK);
    ck_assert(tl_energy(tl_vnorm(r), tl_vnorm(v), MU) > 0.0);
    ck_assert_int_eq(tl_state_to_elements(r, v, MU, &back, &err), TL_OK);
    TL_ASSERT_NEAR(back.e, 1.8, 1e-12);
    TL_ASSERT_NEAR(angle_diff(back.eta, 0.5), 0.0, 1e-10);
}
END_TEST

START_TEST(test_invalid)
{
    tl_error err;
    double r[3], v[3];
    tl_elements el = {-1.0, 0.1, 0.5, 0, 0, 0};
    ck_assert_int_eq(tl_elements_to_state(&el, MU, r, v, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "p = -1"));
    el.p = 7e6;
    el.i = 4.0;
    ck_assert_int_eq(tl_elements_to_state(&el, MU, r, v, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "inclination"));
    el.i = 0.5;
    el.e = 2.0;
    el.eta = 2.5; /* 1 + 2 cos 2.5 < 0: beyond the asymptote */
    ck_assert_int_eq(tl_elements_to_state(&el, MU, r, v, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "asymptote"));
    const double rr[3] = {7e6, 0, 0}, radial[3] = {1000, 0, 0}, z[3] = {0, 0, 0};
    tl_elements out;
    ck_assert_int_eq(tl_state_to_elements(rr, radial, MU, &out, &err), TL_EINFEASIBLE);
    ck_assert_ptr_nonnull(strstr(err.msg, "rectilinear"));
    ck_assert_int_eq(tl_state_to_elements(z, radial, MU, &out, &err), TL_EINFEASIBLE);
    ck_assert_int_eq(tl_state_to_elements(rr, radial, 0.0, &out, &err), TL_EINVAL);
}
END_TEST

START_TEST(test_apsis_speeds_to_conic)
{
    /* (2.40) inverted, against (2.40) itself over a grid of conics */
    for (int k = 0; k < 12; k++) {
        double p = 6.6e6 + 3e6 * k, e = 0.08 * k, va, vp, p2, e2;
        tl_v_apsides_pe(p, e, MU, &va, &vp);
        tl_conic_from_apsis_speeds(va, vp, MU, &p2, &e2);
        TL_ASSERT_NEAR(p2, p, 1e-6);
        TL_ASSERT_NEAR(e2, e, 1e-14);
    }
}
END_TEST

START_TEST(test_effective_radius)
{
    /* task 2.7: the hyperbola with the impact parameter b = r_eff has
     * r_pi = R: a = mu/V_inf^2, e = sqrt(1 + (b/a)^2) (2.34), r_pi = a (e - 1) */
    for (int k = 1; k <= 10; k++) {
        double vinf = 1000.0 * k, R = TL_R_EARTH, b = tl_effective_radius(R, vinf, MU);
        double a = MU / (vinf * vinf), e = sqrt(1 + (b / a) * (b / a));
        TL_ASSERT_NEAR(tl_hyperbola_rp(a, e), R, 1e-6);
        TL_ASSERT_NEAR(tl_hyperbola_b(a, e), b, 1e-6);
    }
}
END_TEST

START_TEST(test_synodic_period)
{
    double Te = 86164.0;
    TL_ASSERT_NEAR(tl_synodic_period(Te / 2, Te), Te, 1e-9);     /* gains a turn a day */
    TL_ASSERT_NEAR(tl_synodic_period(2 * Te, Te), 2 * Te, 1e-9); /* loses half a turn */
    TL_ASSERT_NEAR(tl_synodic_period(Te / 2, -Te), Te / 3, 1e-9); /* retrograde */
    ck_assert(isinf(tl_synodic_period(Te, Te)));
}
END_TEST

START_TEST(test_arc_angle_above)
{
    /* (2.16) at the ends of the arc gives back r_c; none outside (r_pi, r_a) */
    double p = 7e6, e = 0.3;
    for (int k = 1; k < 10; k++) {
        double rc = tl_periapsis(p, e) + (tl_apoapsis(p, e) - tl_periapsis(p, e)) * k / 10.0;
        double ang = tl_arc_angle_above(p, e, rc);
        TL_ASSERT_NEAR(tl_conic_radius(p, e, TL_PI - 0.5 * ang), rc, 1e-6);
        TL_ASSERT_NEAR(tl_conic_radius(p, e, TL_PI + 0.5 * ang), rc, 1e-6);
    }
    ck_assert(isnan(tl_arc_angle_above(p, e, 0.9 * tl_periapsis(p, e))));
    ck_assert(isnan(tl_arc_angle_above(p, e, 1.1 * tl_apoapsis(p, e))));
    ck_assert(isnan(tl_arc_angle_above(p, 1.2, 2 * p)));
    ck_assert(isnan(tl_arc_angle_above(p, 0.0, p)));
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("conics");
    TCase *tc = tcase_create("conics");
    tcase_add_test(tc, test_cosmic_speeds);
    tcase_add_test(tc, test_conic_from_rvtheta);
    tcase_add_test(tc, test_apsides);
    tcase_add_test(tc, test_apsis_speeds);
    tcase_add_test(tc, test_radial_transverse);
    tcase_add_test(tc, test_hyperbola);
    tcase_add_test(tc, test_elements_round_trip);
    tcase_add_test(tc, test_conservation_along_orbit);
    tcase_add_test(tc, test_task_2_8);
    tcase_add_test(tc, test_degenerate_orbits);
    tcase_add_test(tc, test_invalid);
    tcase_add_test(tc, test_apsis_speeds_to_conic);
    tcase_add_test(tc, test_effective_radius);
    tcase_add_test(tc, test_synodic_period);
    tcase_add_test(tc, test_arc_angle_above);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
