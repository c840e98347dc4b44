/* trajlab: the main coordinate systems of section 1.2 and the
 * transformations between them, (1.3)-(1.12), and the geocentric latitude
 * and longitude of a position (2.54).
 *
 * Angles in rad, lengths in m.  A matrix A "from frame 1 to frame 2"
 * maps the components of a vector in frame 1 to its components in frame 2
 * (v2 = A v1), so the columns of A are the axes of frame 1 in frame 2,
 * as in the book's (1.1).  Matrices as in vecmat.h.
 */
#ifndef TL_FRAMES_H
#define TL_FRAMES_H

#include "status.h"

/* (1.3) Earth-fixed (relative) geocentric -> absolute geocentric
 * equatorial, for the Greenwich sidereal angle theta = omega_e S (rad). */
void tl_rel2abs(double theta, double A[3][3]);

/* (1.4) topocentric horizontal (x north, y up, z east) at geocentric
 * latitude lat and longitude lon -> Earth-fixed geocentric, A_m2. */
void tl_topo2geo(double lat, double lon, double A[3][3]);

/* (1.4) r2 = r_P + A_m2 r_m: Earth-fixed position of a point given in the
 * topocentric frame at P (geocentric radius r_p, latitude lat, longitude lon). */
void tl_topo2geo_pos(double r_p, double lat, double lon, const double r_m[3],
                     double r2[3]);

/* (1.5) launch frame (x along the launch azimuth psi, y up) at lat, lon ->
 * Earth-fixed geocentric: A_cz = A_m2 A_cm. */
void tl_launch2geo(double lat, double lon, double psi, double A[3][3]);

/* (1.6) initial-launch (inertial) frame -> absolute geocentric: (1.5) with
 * the longitude replaced by delta = lon + theta, theta the sidereal angle
 * at the launch time. */
void tl_ilaunch2abs(double lat, double lon, double psi, double theta,
                    double A[3][3]);

/* (1.7)-(1.8) initial-launch -> body frame from yaw psi, pitch vartheta
 * and roll gamma: A = A_gamma A_vartheta A_psi. */
void tl_ilaunch2body(double psi, double vartheta, double gamma, double A[3][3]);

/* (1.12) velocity (wind) frame -> body frame from the angle of attack
 * alpha and the sideslip beta: A = A_alpha A_beta. */
void tl_vel2body(double alpha, double beta, double A[3][3]);

/* (1.10) body angular velocity omega = (omega_x, omega_y, omega_z), rad/s,
 * from the Euler angles vartheta, gamma and their rates
 * rates = (dpsi/dt, dvartheta/dt, dgamma/dt). */
void tl_euler_rates_to_omega(double vartheta, double gamma, const double rates[3],
                             double omega[3]);

/* (1.11) the Euler-angle rates (dpsi/dt, dvartheta/dt, dgamma/dt) from the
 * body angular velocity.  TL_EINFEASIBLE when |cos vartheta| < 1e-12 (the
 * yaw and roll axes coincide). */
tl_status tl_omega_to_euler_rates(double vartheta, double gamma,
                                  const double omega[3], double rates[3]);

/* (2.54) geocentric latitude lat in [-pi/2, pi/2] and longitude lon in
 * (-pi, pi] of a position in the Earth-fixed frame (0, 0 at the origin). */
void tl_latlon_from_xyz(const double xyz[3], double *lat, double *lon);

#endif
