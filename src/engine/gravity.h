/* trajlab: gravity models of section 1.3: the central field (1.18)-(1.19),
 * the inverse-square law with height (1.54), the ellipsoidal Earth with the
 * zonal terms mu2, mu4 (1.22)-(1.23), the centrifugal terms (1.24) and the
 * Coriolis acceleration (1.25).  SI units, angles in rad. */
#ifndef TL_GRAVITY_H
#define TL_GRAVITY_H

/* Coefficients of (1.22)-(1.23): mu0 (m^3/s^2), mu2 (m^5/s^2), mu4 (m^7/s^2). */
typedef struct tl_gravity_field {
    double mu0, mu2, mu4;
} tl_gravity_field;

/* The book's values (L472): mu0 = 3.9860243e14, mu2 = -1.7562911e25,
 * mu4 = 1.5482768e36. */
tl_gravity_field tl_gravity_field_book(void);

/* (1.18) g = -mu r / |r|^3, m/s^2 (r != 0). */
void tl_grav_central(const double r[3], double mu, double g[3]);

/* (1.18) |g| = mu / r^2, m/s^2. */
double tl_grav_central_mag(double r, double mu);

/* (1.19) potential of the central field, -mu/r, J/kg. */
double tl_grav_central_potential(double r, double mu);

/* (1.54) g = g0 (R / (R + h))^2, m/s^2, h the height in m. */
double tl_grav_height(double h);

/* (1.22) g_r (along the radius) and g_omega (along the Earth's axis) at
 * radius r (m) and geocentric latitude phi given as sin phi: the
 * acceleration is g = g_r r/|r| + g_omega e_z (as used in (1.37)). */
void tl_grav_ellipsoid(const tl_gravity_field *f, double r, double sin_lat,
                       double *g_r, double *g_omega);

/* (1.23) potential Pi = -mu0/r - (mu2/r^3) P2 - (mu4/r^5) P4, J/kg. */
double tl_grav_potential(const tl_gravity_field *f, double r, double sin_lat);

/* (1.22) as a vector in the Earth-centred frame (absolute or Earth-fixed,
 * both have z along the axis): g = g_r r/|r| + g_omega e_z, m/s^2. */
void tl_grav_ellipsoid_vec(const tl_gravity_field *f, const double r[3],
                           double g[3]);

/* (1.24) g'_r = g_r + omega^2 r, g'_omega = g_omega - omega^2 r sin phi:
 * gravity plus the centrifugal acceleration of a frame rotating at omega
 * (rad/s; TL_OMEGA_EARTH for the Earth-fixed frame). */
void tl_grav_rotating(const tl_gravity_field *f, double omega, double r,
                      double sin_lat, double *g_r, double *g_omega);

/* (1.25) Coriolis acceleration w_k = 2 (omega x V_rel), omega = [0; 0; omega]
 * (rad/s), V_rel in the rotating frame (m/s).  It enters the equations of
 * motion in the rotating frame with a minus sign, as in (1.39). */
void tl_coriolis(double omega, const double v_rel[3], double w[3]);

#endif
