#pragma once
// Kinematics of one contact between disks i and j, shared by every slot.
// n points from i to j; t = (-n_y, n_x) is n turned a quarter counter-clockwise.
// v_n, v_t are the velocity of j's contact point relative to i's along n and t.
namespace dssi::contact {

struct Kinematics {
  double nx, ny;         // unit normal, i -> j
  double distance;       // centre distance
  double v_n, v_t;       // relative contact-point velocity (j minus i)
  double omega_rel;      // omega_i - omega_j, the relative rolling rate (Ai et al. 2011)
  double r_eff;          // R* = r_i r_j / (r_i + r_j), the rolling radius R_r
};

// Velocity of a disk surface point at offset r * e from its centre: v + omega z x (r e).
// For i the point is at +r_i n, for j at -r_j n, so the spin terms enter v_t as
// -(omega_i r_i + omega_j r_j).
// spin_i = omega_i r_i, which a kernel that visits all of i's pairs computes once.
inline Kinematics kinematics(double dx, double dy, double d, double dvx, double dvy,
                             double omega_i, double omega_j, double r_i, double r_j, double spin_i) {
  Kinematics k;
  k.distance = d;
  k.nx = dx / d;
  k.ny = dy / d;
  k.v_n = dvx * k.nx + dvy * k.ny;
  k.v_t = -dvx * k.ny + dvy * k.nx - (spin_i + omega_j * r_j);
  k.omega_rel = omega_i - omega_j;
  k.r_eff = r_i * r_j / (r_i + r_j);
  return k;
}
inline Kinematics kinematics(double dx, double dy, double d, double dvx, double dvy,
                             double omega_i, double omega_j, double r_i, double r_j) {
  return kinematics(dx, dy, d, dvx, dvy, omega_i, omega_j, r_i, r_j, omega_i * r_i);
}

}  // namespace dssi::contact
