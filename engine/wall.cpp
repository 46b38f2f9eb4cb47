#include "engine/wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/contact/law.hpp"
#include "engine/parallel.hpp"
#include "engine/scene_error.hpp"

namespace dssi {
namespace {

// Reactions are summed per block of this many particles, then over the blocks in order: a
// fixed tree, so the wall's force does not depend on how the particles were split over threads.
constexpr std::size_t kReactionBlock = 1024;

}  // namespace

bool wall_touch(const Wall& w, double x, double y, double r, WallHit& hit) {
  if (w.kind == Wall::Kind::half_plane) {
    const double s = (x - w.ax) * w.nx + (y - w.ay) * w.ny;  // signed distance from the face
    if (s >= r) return false;
    hit = {w.nx, w.ny, r - s, -(x - w.ax) * w.ny + (y - w.ay) * w.nx};
    return true;
  }
  const double ex = w.bx - w.ax, ey = w.by - w.ay;
  const double t = std::clamp(((x - w.ax) * ex + (y - w.ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  const double dx = x - (w.ax + t * ex), dy = y - (w.ay + t * ey);
  const double d2 = dx * dx + dy * dy;
  if (d2 >= r * r) return false;
  const double d = std::sqrt(d2);
  const double len = std::hypot(ex, ey);
  if (d == 0) {
    // the centre on the segment itself: push along the segment's left normal
    hit = {-ey / len, ex / len, r, t * len};
    return true;
  }
  hit = {dx / d, dy / d, r - d, t * len};
  return true;
}

contact::ContactState wall_contact_state(const Wall& w, const Particles& p, std::size_t i, const WallHit& hit, double dt) {
  contact::ContactState s;
  // the wall as disk i of radius 0 at the closest point (n is already a unit vector)
  s.k = contact::kinematics(hit.nx, hit.ny, 1.0, p.vx[i] - w.vx, p.vy[i] - w.vy, 0.0, p.omega[i], 0.0, p.radius[i]);
  s.k.distance = p.radius[i] - hit.overlap;
  s.k.r_eff = p.radius[i];
  s.overlap = hit.overlap;
  s.dt = dt;
  s.m_eff = p.mass[i];
  s.inertia_eff = p.inertia[i];
  return s;
}

double wall_length(const Wall& w) {
  return w.kind == Wall::Kind::segment ? std::hypot(w.bx - w.ax, w.by - w.ay) : 0.0;
}

void wall_normal(const Wall& w, double& nx, double& ny) {
  if (w.kind == Wall::Kind::half_plane) {
    nx = w.nx;
    ny = w.ny;
    return;
  }
  const double len = wall_length(w);
  nx = -(w.by - w.ay) / len;
  ny = (w.bx - w.ax) / len;
}

double wall_stress(const WallSet& set, std::size_t k, double thickness, bool loaded_length) {
  const double loaded = loaded_length ? set.loaded_length[k] : wall_length(set.walls[k]);
  if (!(loaded > 0)) return 0;
  double nx, ny;
  wall_normal(set.walls[k], nx, ny);
  return std::abs(set.fx[k] * nx + set.fy[k] * ny) / (loaded * thickness);
}

bool touches(const Wall& w, double x, double y, double r) {
  WallHit hit;
  return wall_touch(w, x, y, r, hit);
}

WallSet make_walls(std::vector<Wall> walls, std::size_t particles, std::size_t materials) {
  WallSet set;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall& w = walls[k];
    const std::string key = "walls[" + std::to_string(k) + "]";
    if (w.material >= materials) throw SceneError("wall '" + w.name + "': material id out of range", key + ".material");
    if (w.kind == Wall::Kind::segment) {
      if (!(std::hypot(w.bx - w.ax, w.by - w.ay) > 0)) throw SceneError("wall '" + w.name + "': the segment has no length", key);
    } else {
      const double len = std::hypot(w.nx, w.ny);
      if (!(len > 0)) throw SceneError("wall '" + w.name + "': the normal is zero", key + ".normal");
      w.nx /= len;
      w.ny /= len;
    }
    if (w.servo.on) {
      const double len = std::hypot(w.servo.dx, w.servo.dy);
      if (!(len > 0)) throw SceneError("wall '" + w.name + "': the servo's direction is zero", key + ".servo.direction");
      if (!(w.servo.max_speed > 0)) throw SceneError("wall '" + w.name + "': the servo's max_speed must be positive", key + ".servo.max_speed");
      if (!(w.servo.alpha > 0 && w.servo.alpha <= 1))
        throw SceneError("wall '" + w.name + "': the servo's gain_factor must be in (0, 1]", key + ".servo.gain_factor");
      w.servo.dx /= len;
      w.servo.dy /= len;
    }
  }
  set.walls = std::move(walls);
  const std::size_t m = set.walls.size();
  set.tangential.assign(m * particles, 0.0);
  set.rolling.assign(m * particles, 0.0);
  set.fx.assign(m, 0.0);
  set.fy.assign(m, 0.0);
  set.ux.assign(m, 0.0);
  set.uy.assign(m, 0.0);
  set.stiffness.assign(m, 0.0);
  set.servo_stiffness.assign(m, 0.0);
  set.loaded_length.assign(m, 0.0);
  return set;
}

void wall_contact_forces(Particles& p, const PairTable& table, WallSet& set, double dt, int threads) {
  using Law = contact::GenericLaw;
  const std::size_t n = p.size(), m = set.walls.size();
  const std::size_t blocks = (n + kReactionBlock - 1) / kReactionBlock;
  // [block][wall][fx, fy, stiffness, lowest and highest extent along the wall]
  constexpr std::size_t kSums = 5;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<double>& partial = set.partial;
  partial.assign(kSums * m * blocks, 0.0);
  for (std::size_t e = 0; e < m * blocks; ++e) {
    partial[kSums * e + 3] = kNone;
    partial[kSums * e + 4] = -kNone;
  }
  parallel_for(blocks, threads, [&](std::size_t b) {
    double* reaction = &partial[kSums * m * b];
    for (std::size_t i = b * kReactionBlock; i < std::min(n, (b + 1) * kReactionBlock); ++i) {
      if (p.fixed[i]) continue;
      for (std::size_t k = 0; k < m; ++k) {
        const Wall& w = set.walls[k];
        double* xi = &set.tangential[k * n + i];
        double* rot = &set.rolling[k * n + i];
        WallHit hit;
        if (!wall_touch(w, p.x[i], p.y[i], p.radius[i], hit)) {
          *xi = *rot = 0;
          continue;
        }
        const contact::ContactState s = wall_contact_state(w, p, i, hit, dt);
        const ContactParams& params = table(w.material, p.material[i]);
        const contact::PairForce f = contact::touching_contact<Law>(params, s, xi, rot);
        const double fx = f.f_n * s.k.nx - f.f_t * s.k.ny;
        const double fy = f.f_n * s.k.ny + f.f_t * s.k.nx;
        p.fx[i] += fx;
        p.fy[i] += fy;
        p.torque[i] += -p.radius[i] * f.f_t - f.m_roll;
        double* sums = reaction + kSums * k;
        sums[0] -= fx;
        sums[1] -= fy;
        sums[3] = std::min(sums[3], hit.along - p.radius[i]);
        sums[4] = std::max(sums[4], hit.along + p.radius[i]);
        if (w.servo.on)
          sums[2] += contact::visit<contact::NormalModels>(params.runs[contact::kNormal], [&]<class M>() {
            // K dt + C: the stiffness and the dashpot 2 zeta sqrt(k m) the model reports
            const contact::StiffnessBound model = M::bound(params.get<M>(), p.radius[i], p.mass[i]);
            return model.stiffness * dt + 2 * model.damping_ratio * std::sqrt(model.stiffness * p.mass[i]);
          });
      }
    }
  }, n);
  for (std::size_t k = 0; k < m; ++k) {
    double fx = 0, fy = 0, stiffness = 0, lo = kNone, hi = -kNone;
    for (std::size_t b = 0; b < blocks; ++b) {
      const double* sums = &partial[kSums * (m * b + k)];
      fx += sums[0];
      fy += sums[1];
      stiffness += sums[2];
      lo = std::min(lo, sums[3]);
      hi = std::max(hi, sums[4]);
    }
    set.fx[k] = fx;
    set.fy[k] = fy;
    set.stiffness[k] = stiffness;
    // a segment bears only over its own length
    const Wall& w = set.walls[k];
    if (w.kind == Wall::Kind::segment) {
      lo = std::max(lo, 0.0);
      hi = std::min(hi, wall_length(w));
    }
    set.loaded_length[k] = hi > lo ? hi - lo : 0.0;
  }
}

void advance_walls(WallSet& set, double t, double dt, double thickness) {
  for (std::size_t k = 0; k < set.walls.size(); ++k) {
    Wall& w = set.walls[k];
    if (w.servo.on) {
      const WallServo& s = w.servo;
      const double push = -(set.fx[k] * s.dx + set.fy[k] * s.dy);
      if (set.stiffness[k] > 0) set.servo_stiffness[k] = set.stiffness[k];
      const double response = set.servo_stiffness[k];  // K dt + C
      double target = s.target(t);
      if (s.kind == WallServo::Target::stress) target *= wall_length(w) * thickness;
      if (s.kind == WallServo::Target::pressure) target *= set.loaded_length[k] * thickness;
      const double speed = response > 0 ? std::clamp(s.alpha / response * (target - push), -s.max_speed, s.max_speed) : s.max_speed;
      w.vx = speed * s.dx;
      w.vy = speed * s.dy;
    }
    const double dx = w.vx * dt, dy = w.vy * dt;
    w.ax += dx;
    w.ay += dy;
    w.bx += dx;
    w.by += dy;
    set.ux[k] += dx;
    set.uy[k] += dy;
  }
}

}  // namespace dssi
