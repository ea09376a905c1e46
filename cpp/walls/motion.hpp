// Wall groups and their prescribed rigid motion. A sloshing tank, a rolling tank or a piston is a
// wall group whose particles follow a translation d(t) plus a rotation theta(t) about a pivot:
//   x = p0 + d + R(theta) (x_ref - p0),   v = d' + omega x r,   a = d'' + alpha x r + omega x (omega x r),
// r = R(theta) (x_ref - p0). Velocity and acceleration are analytic, consistent with the position,
// so the Adami wall (thesis eq 58-59) gets each wall particle's own acceleration a_w.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pcbench {

/// Translation, rotation and their first two time derivatives of one wall group at one time.
struct RigidKinematics {
  double dx = 0, dy = 0, theta = 0;     ///< displacement of the pivot (m), rotation (rad, counter-clockwise)
  double vx = 0, vy = 0, omega = 0;     ///< d', theta'
  double ax = 0, ay = 0, alpha = 0;     ///< d'', theta''
  double cos_theta = 1, sin_theta = 0;  ///< of theta, once per group and time (not per particle)
};

/// Smooth start over `ramp_time`: R(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (tau = t / ramp_time),
/// so the motion, its velocity and its acceleration all start from zero continuously.
inline void ramp_factor(double t, double ramp_time, double& r, double& dr, double& ddr) {
  if (ramp_time <= 0.0 || t >= ramp_time) { r = 1.0; dr = 0.0; ddr = 0.0; return; }
  if (t <= 0.0) { r = 0.0; dr = 0.0; ddr = 0.0; return; }
  const double u = t / ramp_time, u2 = u * u;
  r = u2 * u * (10.0 - 15.0 * u + 6.0 * u2);
  dr = u2 * (30.0 - 60.0 * u + 30.0 * u2) / ramp_time;
  ddr = u * (60.0 - 180.0 * u + 120.0 * u2) / (ramp_time * ramp_time);
}

/// f(t) = R(t) A (sin(w t + phi) - sin(phi)) on each of x, y and theta: starts at zero
/// displacement; R is the optional ramp (ramp_factor).
struct HarmonicMotion {
  double amp_x = 0, amp_y = 0, amp_theta = 0;  ///< m, m, rad
  double omega = 0, phase = 0;                 ///< rad/s, rad
  double ramp_time = 0;                        ///< s; 0 = no ramp

  void add_to(double t, RigidKinematics& k) const {
    double r, dr, ddr;
    ramp_factor(t, ramp_time, r, dr, ddr);
    const double s = std::sin(omega * t + phase), c = std::cos(omega * t + phase);
    const double f = r * (s - std::sin(phase));
    const double df = dr * (s - std::sin(phase)) + r * omega * c;
    const double ddf = ddr * (s - std::sin(phase)) + 2.0 * dr * omega * c - r * omega * omega * s;
    k.dx += amp_x * f; k.vx += amp_x * df; k.ax += amp_x * ddf;
    k.dy += amp_y * f; k.vy += amp_y * df; k.ay += amp_y * ddf;
    k.theta += amp_theta * f; k.omega += amp_theta * df; k.alpha += amp_theta * ddf;
  }
};

/// A measured record of (x, y, theta) against time as piecewise cubics (a C2 interpolating spline
/// built in Python): on [t_k, t_k+1], f = c0 u^3 + c1 u^2 + c2 u + c3 with u = t - t_k; the
/// coefficients of interval k are c[4 k .. 4 k + 3] (highest power first). Before the first
/// sample the first value holds, after the last the last value (at rest).
struct TabulatedMotion {
  std::vector<double> t, cx, cy, ctheta;

  void add_to(double time, RigidKinematics& k) const {
    const std::size_t n = t.size();
    if (n < 2) return;
    if (time <= t.front()) { add_value(0, 0.0, k, false); return; }
    if (time >= t.back()) { add_value(n - 2, t[n - 1] - t[n - 2], k, false); return; }
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
    add_value(std::min(i, n - 2), time - t[std::min(i, n - 2)], k, true);
  }

 private:
  static void channel(const std::vector<double>& c, std::size_t i, double u, bool moving, double& f,
                      double& df, double& ddf) {
    if (c.empty()) { f = df = ddf = 0.0; return; }
    const double* q = &c[4 * i];
    f = ((q[0] * u + q[1]) * u + q[2]) * u + q[3];
    df = moving ? (3.0 * q[0] * u + 2.0 * q[1]) * u + q[2] : 0.0;
    ddf = moving ? 6.0 * q[0] * u + 2.0 * q[1] : 0.0;
  }
  void add_value(std::size_t i, double u, RigidKinematics& k, bool moving) const {
    double f, df, ddf;
    channel(cx, i, u, moving, f, df, ddf); k.dx += f; k.vx += df; k.ax += ddf;
    channel(cy, i, u, moving, f, df, ddf); k.dy += f; k.vy += df; k.ay += ddf;
    channel(ctheta, i, u, moving, f, df, ddf); k.theta += f; k.omega += df; k.alpha += ddf;
  }
};

/// Rigid motion of a wall group: the sum of its harmonic and tabulated parts, about a pivot
/// given at its t = 0 position (the pivot translates with d(t)).
struct WallMotion {
  double pivot_x = 0, pivot_y = 0;
  std::vector<HarmonicMotion> harmonics;
  std::vector<TabulatedMotion> tables;

  bool moving() const {
    for (const auto& h : harmonics)
      if ((h.amp_x != 0 || h.amp_y != 0 || h.amp_theta != 0) && h.omega != 0) return true;
    for (const auto& tb : tables)
      if (tb.t.size() >= 2) return true;
    return false;
  }

  RigidKinematics at(double t) const {
    RigidKinematics k;
    for (const auto& h : harmonics) h.add_to(t, k);
    for (const auto& tb : tables) tb.add_to(t, k);
    k.cos_theta = std::cos(k.theta);
    k.sin_theta = std::sin(k.theta);
    return k;
  }
};

/// Position, velocity and acceleration of the material point with reference position (xr, yr).
struct PointMotion {
  double x, y, vx, vy, ax, ay;
};

inline PointMotion point_motion(const WallMotion& m, const RigidKinematics& k, double xr, double yr) {
  const double c = k.cos_theta, s = k.sin_theta;
  const double r0x = xr - m.pivot_x, r0y = yr - m.pivot_y;
  const double rx = c * r0x - s * r0y, ry = s * r0x + c * r0y;  // r = R(theta) r0
  const double w2 = k.omega * k.omega;
  return {m.pivot_x + k.dx + rx, m.pivot_y + k.dy + ry,
          k.vx - k.omega * ry, k.vy + k.omega * rx,                              // d' + omega x r
          k.ax - k.alpha * ry - w2 * rx, k.ay + k.alpha * rx - w2 * ry};         // d'' + alpha x r - omega^2 r
}

struct WallGroup {
  std::string name;
  WallMotion motion;
  // collision model (thesis eq 35): activation range a*dp (0 = off for this group), restitution b
  double collision_a = 0.0, collision_b = 0.0;
  // false: eq 35 as for two equal masses, the wall particle's half discarded (the thesis; the
  // fluid particle keeps at most the normal velocity's reversal times (1 + b)/2 - 1 <= 0, so even
  // b = 1 takes its normal kinetic energy); true: the wall as a body of infinite mass,
  // v_i' = v_i - (1 + b) (v_iw . e) e, which reflects the normal velocity with restitution b
  bool collision_rigid = false;
  // Adami wall (thesis eq 59): whether this group's particles keep a negative extrapolated
  // pressure where the method allows it (SPHParams::wall_tension); off for fixed walls whose dry
  // particles above the water line would otherwise pull the surface (a flume's bed, end wall, sponge)
  bool tension = true;
};

}  // namespace pcbench
