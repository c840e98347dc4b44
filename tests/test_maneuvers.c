/* Unit tests of src/engine/maneuvers.c against independent truth: speeds
 * from vis-viva written out here, impulses as differences of 3-D velocity
 * vectors, the book's printed 15.58 and 0.536 (L1584-L1586), the roots of
 * the cubics derived by hand (solved here in closed form by Viète's
 * trigonometric method), the literature's 11.94, brute-force scans for
 * the optima, and central differences for the derivatives. */
#include "check_tap.h"

#include "constants.h"
#include "maneuvers.h"

#define MU TL_MU_EARTH
#define DEG TL_DEG2RAD

/* Vis-viva V = sqrt(mu (2/r - 1/a)), written out independently of conics.c. */
static double visviva(double r, double a)
{
    return sqrt(MU * (2.0 / r - 1.0 / a));
}

/* The largest real root of t^3 + b t^2 + c t + d = 0 with three real roots,
 * by Viète's trigonometric method. */
static double cubic_largest_root(double b, double c, double d)
{
    double p = c - b * b / 3.0, q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d;
    double m = 2.0 * sqrt(-p / 3.0);
    double phi = acos(3.0 * q / (p * m)) / 3.0;
    return m * cos(phi) - b / 3.0;
}

/* The root of t^3 + b t^2 + c t + d = 0 in [lo, hi] by Newton from the
 * middle (the polynomial is monotone there in the use below). */
static double cubic_root_newton(double b, double c, double d, double lo, double hi)
{
    double t = 0.5 * (lo + hi);
    for (int k = 0; k < 100; k++)
        t -= (((t + b) * t + c) * t + d) / ((3.0 * t + 2.0 * b) * t + c);
    ck_assert(t >= lo && t <= hi);
    return t;
}

START_TEST(hohmann_against_visviva)
{
    const double rn[] = {6571e3, 7000e3, 42164e3};
    const double rbar[] = {1.0, 1.5, 6.418, 15.58, 60.0};
    for (size_t i = 0; i < 3; i++)
        for (size_t j = 0; j < 5; j++) {
            double r1 = rn[i], r2 = rn[i] * rbar[j], a = 0.5 * (r1 + r2);
            double v1 = visviva(r1, r1), v2 = visviva(r2, r2);
            double want1 = visviva(r1, a) - v1, want2 = v2 - visviva(r2, a);
            double d1, d2, sum = tl_hohmann_dv(r1, r2, MU, &d1, &d2);
            TL_ASSERT_NEAR(d1, want1, 1e-9);
            TL_ASSERT_NEAR(d2, want2, 1e-9);
            TL_ASSERT_NEAR(sum, want1 + want2, 1e-9);
            /* (2.58)-(2.59): the normalised cost */
            TL_ASSERT_NEAR(tl_hohmann_du(rbar[j]), sum / v1, 1e-13);
            /* lowering: the same impulses, braking */
            double l1, l2;
            TL_ASSERT_NEAR(tl_hohmann_dv(r2, r1, MU, &l1, &l2), sum, 1e-9);
            TL_ASSERT_NEAR(l1, want2, 1e-9);
            /* (2.47) the half period of the transfer ellipse */
            TL_ASSERT_NEAR(tl_hohmann_time(r1, r2, MU), TL_PI * sqrt(a * a * a / MU), 1e-6);
        }
    TL_ASSERT_NEAR(tl_hohmann_du(1.0), 0.0, 0.0);
    ck_assert(isnan(tl_hohmann_dv(-1.0, 7e6, MU, NULL, NULL)));
}
END_TEST

START_TEST(coaxial_against_visviva)
{
    /* initial ellipse (7000, 9000) km, final (12000, 30000) km: from the
     * initial perigee along (7000, 30000) to the final apogee */
    double rpn = 7000e3, ran = 9000e3, rpk = 12000e3, rak = 30000e3;
    double want1 = visviva(rpn, 0.5 * (rpn + rak)) - visviva(rpn, 0.5 * (rpn + ran));
    double want2 = visviva(rak, 0.5 * (rpk + rak)) - visviva(rak, 0.5 * (rpn + rak));
    double d1, d2;
    double sum = tl_coaxial_transfer_dv(rpn, ran, rpk, rak, MU, &d1, &d2);
    TL_ASSERT_NEAR(d1, want1, 1e-9);
    TL_ASSERT_NEAR(d2, want2, 1e-9);
    TL_ASSERT_NEAR(sum, want1 + want2, 1e-9);
    /* circles: (2.57) */
    TL_ASSERT_NEAR(tl_coaxial_transfer_dv(rpn, rpn, rak, rak, MU, NULL, NULL),
                   tl_hohmann_dv(rpn, rak, MU, NULL, NULL), 1e-9);
}
END_TEST

START_TEST(hohmann_maximum_book_and_cubic)
{
    double r, du;
    ck_assert_int_eq(tl_hohmann_du_max(&r, &du), TL_OK);
    /* the book's printed values, to the printed precision (L1584-L1586) */
    TL_ASSERT_NEAR(r, 15.58, 0.005);
    TL_ASSERT_NEAR(du, 0.536, 0.0005);
    /* d(2.59)/dr̄ = 0 squared by hand: r̄^3 - 15 r̄^2 - 9 r̄ - 1 = 0 */
    double root = cubic_largest_root(-15.0, -9.0, -1.0);
    TL_ASSERT_NEAR(root, 15.581718738763, 1e-11);
    TL_ASSERT_NEAR(r, root, 1e-11);
    /* (2.59) written out at the root */
    double want = sqrt(2 * root / (1 + root)) - 1 + (1 - sqrt(2 / (1 + root))) / sqrt(root);
    TL_ASSERT_NEAR(du, want, 1e-15);
    /* it is the maximum: a scan finds nothing higher */
    for (int k = 0; k <= 10000; k++)
        ck_assert(tl_hohmann_du(1.0 + 0.01 * k) <= du + 1e-15);
    TL_ASSERT_NEAR(tl_hohmann_du_limit(), 0.414, 0.0005);
    TL_ASSERT_NEAR(tl_hohmann_du(1e12), sqrt(2.0) - 1.0, 1e-6);
}
END_TEST

START_TEST(bielliptic_against_visviva)
{
    double rn = 6571e3;
    const double pairs[][2] = {{2.0, 3.0}, {11.94, 100.0}, {20.0, 20.0}, {15.0, 40.0}};
    for (size_t i = 0; i < 4; i++) {
        double rk = rn * pairs[i][0], ra = rn * pairs[i][1];
        double a1 = 0.5 * (rn + ra), a2 = 0.5 * (rk + ra);
        double w[3] = {visviva(rn, a1) - visviva(rn, rn), visviva(ra, a2) - visviva(ra, a1),
                       visviva(rk, a2) - visviva(rk, rk)};
        double dv[3];
        double sum = tl_bielliptic_dv(rn, rk, ra, MU, dv);
        for (int k = 0; k < 3; k++)
            TL_ASSERT_NEAR(dv[k], w[k], 1e-9);
        TL_ASSERT_NEAR(sum, w[0] + w[1] + w[2], 1e-9);
        /* (2.60) normalised by V_кр(r_н) */
        TL_ASSERT_NEAR(tl_bielliptic_du(pairs[i][0], pairs[i][1]), sum / visviva(rn, rn),
                       1e-13);
        double t = TL_PI * (sqrt(a1 * a1 * a1 / MU) + sqrt(a2 * a2 * a2 / MU));
        TL_ASSERT_NEAR(tl_bielliptic_time(rn, rk, ra, MU), t, 1e-6);
    }
    /* r̄_a = r̄: the Hohmann transfer; r̄_a < r̄ refused */
    TL_ASSERT_NEAR(tl_bielliptic_du(7.0, 7.0), tl_hohmann_du(7.0), 1e-15);
    ck_assert(isnan(tl_bielliptic_du(7.0, 6.0)));
    ck_assert(isnan(tl_bielliptic_dv(rn, 7 * rn, 6 * rn, MU, NULL)));
    /* the limit r̄_a -> ∞ */
    TL_ASSERT_NEAR(tl_bielliptic_du(9.0, 1e14), tl_bielliptic_du_inf(9.0), 1e-6);
}
END_TEST

START_TEST(derivatives_against_differences)
{
    for (double r = 1.5; r < 80; r *= 1.7) {
        double h = 1e-5 * r;
        double fd = (tl_hohmann_du(r + h) - tl_hohmann_du(r - h)) / (2 * h);
        TL_ASSERT_NEAR(tl_hohmann_du_deriv(r), fd, 1e-9);
        for (double a = r * 1.01; a < 400; a *= 2.3) {
            double ha = 1e-5 * a;
            double fa = (tl_bielliptic_du(r, a + ha) - tl_bielliptic_du(r, a - ha)) / (2 * ha);
            TL_ASSERT_NEAR(tl_bielliptic_du_deriv_a(r, a), fa, 1e-9);
        }
    }
    for (double r = 0.3; r < 20; r *= 2.1)
        for (double x = 0.05; x < 1.0; x += 0.2) {
            double di = 1.2, h = 1e-6;
            double fd = (tl_noncoplanar_du(r, di, x + h, NULL, NULL)
                         - tl_noncoplanar_du(r, di, x - h, NULL, NULL)) / (2 * h);
            TL_ASSERT_NEAR(tl_noncoplanar_du_deriv(r, di, x), fd, 1e-8);
        }
}
END_TEST

START_TEST(bielliptic_thresholds)
{
    /* (a) the bi-parabolic limit beats Hohmann above 11.94 (Vallado,
     * Escobal: 11.94). By hand, with s = sqrt r̄, equating (2.59) and the
     * limit and squaring gives s^3 - (1 + 2√2) s^2 + s + 1 = 0. */
    double r;
    ck_assert_int_eq(tl_bielliptic_inf_threshold(&r), TL_OK);
    TL_ASSERT_NEAR(r, 11.94, 0.005);
    double s = cubic_root_newton(-(1.0 + 2.0 * sqrt(2.0)), 1.0, 1.0, 3.0, 4.0);
    TL_ASSERT_NEAR(r, s * s, 1e-11);
    TL_ASSERT_NEAR(r, 11.938765472646, 1e-10);
    /* the two costs really are equal there, by vis-viva: out to infinity
     * from r_н (parabolic less circular) and back from infinity to r_к */
    double rn = 1.0e7, rk = r * rn;
    double vpar_n = sqrt(2 * MU / rn), vpar_k = sqrt(2 * MU / rk);
    double biparabolic = vpar_n - visviva(rn, rn) + vpar_k - visviva(rk, rk);
    TL_ASSERT_NEAR(biparabolic / visviva(rn, rn), tl_hohmann_du(r), 1e-12);

    /* (b) any bi-elliptic beats Hohmann above the maximum of (2.59) */
    double rb;
    ck_assert_int_eq(tl_bielliptic_any_threshold(&rb), TL_OK);
    TL_ASSERT_NEAR(rb, cubic_largest_root(-15.0, -9.0, -1.0), 1e-10);
    /* and it does: just above it, every r̄_a tried is cheaper; just below,
     * an apocentre close beyond r̄ is dearer */
    for (double a = 1.001; a < 1e4; a *= 1.5) {
        ck_assert(tl_bielliptic_du(rb * 1.001, rb * 1.001 * a) < tl_hohmann_du(rb * 1.001));
    }
    ck_assert(tl_bielliptic_du(rb * 0.99, rb * 0.99 * 1.01) > tl_hohmann_du(rb * 0.99));

    /* (c) the crossing for a given r̄_a: equal costs, the sides right */
    const double as[] = {20.0, 60.0, 100.0, 1e4};
    double prev = INFINITY;
    for (size_t i = 0; i < 4; i++) {
        double c;
        ck_assert_int_eq(tl_bielliptic_crossing(as[i], &c), TL_OK);
        TL_ASSERT_NEAR(tl_bielliptic_du(c, as[i]), tl_hohmann_du(c), 1e-13);
        ck_assert(tl_bielliptic_du(c * 0.99, as[i]) > tl_hohmann_du(c * 0.99));
        ck_assert(tl_bielliptic_du(c * 1.01, as[i]) < tl_hohmann_du(c * 1.01));
        /* between the two thresholds, falling towards (a) as r̄_a grows */
        ck_assert(c > r && c < rb && c < prev);
        prev = c;
    }
    /* no bi-elliptic with r̄_a below 15.58 beats Hohmann */
    double c;
    ck_assert_int_eq(tl_bielliptic_crossing(15.0, &c), TL_EINFEASIBLE);
    ck_assert(isnan(c));
}
END_TEST

/* The plane change as velocity vectors: the line of nodes is the x axis;
 * the initial orbit is the xy plane, the transfer plane turned by di1 and
 * the final one by di about x. Returns the two impulses |V' - V|. */
static void vector_impulses(double rn, double rk, double di, double di1, double *d1,
                            double *d2)
{
    double vc_n = visviva(rn, rn), vc_k = visviva(rk, rk), a = 0.5 * (rn + rk);
    double vp = visviva(rn, a), va = visviva(rk, a);
    /* at (rn, 0, 0) moving along +y turned about x */
    double before1[3] = {0, vc_n, 0}, after1[3] = {0, vp * cos(di1), vp * sin(di1)};
    /* half a revolution later at (-rk, 0, 0), the velocity reversed */
    double before2[3] = {0, -va * cos(di1), -va * sin(di1)};
    double after2[3] = {0, -vc_k * cos(di), -vc_k * sin(di)};
    *d1 = hypot(hypot(after1[0] - before1[0], after1[1] - before1[1]), after1[2] - before1[2]);
    *d2 = hypot(hypot(after2[0] - before2[0], after2[1] - before2[1]), after2[2] - before2[2]);
}

START_TEST(noncoplanar_against_vectors)
{
    const double rn[] = {6971e3, 7000e3, 20000e3};
    const double rk[] = {42164e3, 7000e3, 9000e3};
    for (size_t i = 0; i < 3; i++)
        for (double di = 0; di <= 180.0; di += 22.5)
            for (double f = 0; f <= 1.0; f += 0.25) {
                double d1, d2, g1, g2;
                vector_impulses(rn[i], rk[i], di * DEG, f * di * DEG, &d1, &d2);
                double sum = tl_noncoplanar_dv(rn[i], rk[i], di * DEG, f * di * DEG, MU, &g1,
                                               &g2);
                TL_ASSERT_NEAR(g1, d1, 1e-8);
                TL_ASSERT_NEAR(g2, d2, 1e-8);
                TL_ASSERT_NEAR(sum, d1 + d2, 1e-8);
                double u1, u2, vc = visviva(rn[i], rn[i]);
                TL_ASSERT_NEAR(tl_noncoplanar_du(rk[i] / rn[i], di * DEG, f * di * DEG, &u1,
                                                 &u2),
                               (d1 + d2) / vc, 1e-12);
                TL_ASSERT_NEAR(u1, d1 / vc, 1e-12);
                TL_ASSERT_NEAR(u2, d2 / vc, 1e-12);
            }
    /* no plane change: Hohmann (2.59) */
    TL_ASSERT_NEAR(tl_noncoplanar_du(6.0, 0, 0, NULL, NULL), tl_hohmann_du(6.0), 1e-14);
}
END_TEST

/* The least (2.64) over [0, di] by brute force: a scan, then two zooms. */
static double scan_best_split(double rbar, double di)
{
    double lo = 0, hi = di, best = 0;
    for (int pass = 0; pass < 3; pass++) {
        double fbest = INFINITY, step = (hi - lo) / 20000;
        for (int k = 0; k <= 20000; k++) {
            double x = lo + step * k, f = tl_noncoplanar_du(rbar, di, x, NULL, NULL);
            if (f < fbest) {
                fbest = f;
                best = x;
            }
        }
        lo = fmax(0, best - 2 * step);
        hi = fmin(di, best + 2 * step);
    }
    return best;
}

START_TEST(best_split_against_scan)
{
    const double rbar[] = {42164.0 / 6971.0, 2.0, 1.3, 10.0, 0.5, 1.02};
    const double di[] = {51.7, 28.5, 90.0, 10.0, 60.0, 40.0};
    for (size_t i = 0; i < 6; i++) {
        double x, du;
        int interior, it;
        ck_assert_int_eq(tl_noncoplanar_best_split(rbar[i], di[i] * DEG, &x, &du, &interior,
                                                   &it), TL_OK);
        double want = scan_best_split(rbar[i], di[i] * DEG);
        ck_assert_msg(fabs(x - want) <= 1e-4 * DEG, "r̄ = %g, Δi = %g: Δi1 %.9g, scan %.9g deg",
                      rbar[i], di[i], x / DEG, want / DEG);
        /* no lower than the scan, to the rounding of (2.64) near its flat minimum */
        double fscan = tl_noncoplanar_du(rbar[i], di[i] * DEG, want, NULL, NULL);
        ck_assert_msg(du <= fscan + 1e-13, "r̄ = %g: Δu %.17g, scan %.17g (Δi1 %.9g, %.9g)",
                      rbar[i], du, fscan, x / DEG, want / DEG);
        ck_assert_int_le(it, 200);
        if (interior)
            TL_ASSERT_NEAR(tl_noncoplanar_du_deriv(rbar[i], di[i] * DEG, x), 0, 1e-9);
    }
    /* r̄ = 1: a single impulse at either end is best (the cost is concave) */
    double x, du;
    int interior;
    ck_assert_int_eq(tl_noncoplanar_best_split(1.0, 40 * DEG, &x, &du, &interior, NULL), TL_OK);
    ck_assert_int_eq(interior, 0);
    TL_ASSERT_NEAR(du, 2 * sin(20 * DEG), 1e-14);
    ck_assert_int_eq(tl_noncoplanar_best_split(2.0, 181 * DEG, &x, &du, &interior, NULL),
                     TL_EINVAL);
    ck_assert_int_eq(tl_noncoplanar_best_split(-2.0, 10 * DEG, &x, &du, &interior, NULL),
                     TL_EINVAL);
}
END_TEST

START_TEST(three_impulse_against_visviva)
{
    double rn = 6971e3, rk = 42164e3, ra = 150000e3, di = 51.7 * DEG;
    double a1 = 0.5 * (rn + ra), a2 = 0.5 * (rk + ra);
    double va1 = visviva(ra, a1), va2 = visviva(ra, a2);
    double w[3] = {visviva(rn, a1) - visviva(rn, rn),
                   sqrt(va1 * va1 + va2 * va2 - 2 * va1 * va2 * cos(di)),
                   visviva(rk, a2) - visviva(rk, rk)};
    double dv[3];
    double sum = tl_threeimpulse_dv(rn, rk, ra, di, MU, dv);
    for (int k = 0; k < 3; k++)
        TL_ASSERT_NEAR(dv[k], w[k], 1e-8);
    TL_ASSERT_NEAR(sum, w[0] + w[1] + w[2], 1e-8);
    /* coplanar: the bi-elliptic transfer */
    TL_ASSERT_NEAR(tl_threeimpulse_dv(rn, rk, ra, 0, MU, NULL),
                   tl_bielliptic_dv(rn, rk, ra, MU, NULL), 1e-8);
    ck_assert(isnan(tl_threeimpulse_dv(rn, rk, rk * 0.5, di, MU, NULL)));
}
END_TEST

/* The orbit normal e_z turned by i about x, then by Ω about z (2.50). */
static void normal_of(double raan, double i, double n[3])
{
    double m[3] = {0, -sin(i), cos(i)};
    n[0] = cos(raan) * m[0] - sin(raan) * m[1];
    n[1] = sin(raan) * m[0] + cos(raan) * m[1];
    n[2] = m[2];
}

START_TEST(plane_angle_against_normals)
{
    for (double o1 = 0; o1 < 360; o1 += 47)
        for (double i1 = 0; i1 <= 180; i1 += 30)
            for (double o2 = 5; o2 < 360; o2 += 61)
                for (double i2 = 0; i2 <= 180; i2 += 45) {
                    double n1[3], n2[3];
                    normal_of(o1 * DEG, i1 * DEG, n1);
                    normal_of(o2 * DEG, i2 * DEG, n2);
                    double c = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
                    double got = tl_plane_angle(o1 * DEG, i1 * DEG, o2 * DEG, i2 * DEG);
                    TL_ASSERT_NEAR(cos(got), c, 1e-14);
                    ck_assert(got >= 0 && got <= TL_PI);
                }
    /* the same node: the difference of the inclinations */
    TL_ASSERT_NEAR(tl_plane_angle(1.0, 51.7 * DEG, 1.0, 0), 51.7 * DEG, 1e-14);
}
END_TEST

START_TEST(capture_against_scan)
{
    const double vinf[] = {1000.0, 3000.0, 5000.0};
    for (size_t i = 0; i < 3; i++) {
        double best = 0, fbest = INFINITY;
        for (int k = 1; k <= 200000; k++) {
            double r = 6.4e6 * exp(k * 1e-4 * log(10.0) / 4.0); /* 6400 km .. 6.4e9 km */
            /* the pericentre speed from the energy integral, less circular */
            double f = sqrt(2 * (0.5 * vinf[i] * vinf[i] + MU / r)) - sqrt(MU / r);
            if (f < fbest) {
                fbest = f;
                best = r;
            }
        }
        double r = tl_capture_best_radius(vinf[i], MU);
        TL_ASSERT_NEAR(r / best, 1.0, 1e-4);
        TL_ASSERT_NEAR(tl_capture_dv(r, vinf[i], MU), fbest, 1e-6);
        TL_ASSERT_NEAR(tl_capture_dv(r, vinf[i], MU), vinf[i] / sqrt(2.0), 1e-9);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("maneuvers");
    TCase *tc = tcase_create("maneuvers");
    tcase_add_test(tc, hohmann_against_visviva);
    tcase_add_test(tc, coaxial_against_visviva);
    tcase_add_test(tc, hohmann_maximum_book_and_cubic);
    tcase_add_test(tc, bielliptic_against_visviva);
    tcase_add_test(tc, derivatives_against_differences);
    tcase_add_test(tc, bielliptic_thresholds);
    tcase_add_test(tc, noncoplanar_against_vectors);
    tcase_add_test(tc, best_split_against_scan);
    tcase_add_test(tc, three_impulse_against_visviva);
    tcase_add_test(tc, plane_angle_against_normals);
    tcase_add_test(tc, capture_against_scan);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
