#pragma once
// Flat walls: line segments and half-planes that bound the disks with the same contact law as a
// pair of disks (normal, tangential, rolling), their own material, and a prescribed velocity.
//
// A wall is infinitely heavy: it is moved, not integrated, and it enters neither the cell grid
// (so a long wall does not widen the search cells) nor the contact list. Each step every free
// particle is tested against every wall; walls are few, and the test is a dot product.
//
// Geometry of one wall-disk contact, with the wall as disk i of radius 0 at the closest point
// c: n points from c to the disk's centre, the overlap is r - |x - c|, the rolling radius is r
// (the limit of R* for a flat partner) and m_eff, I_eff are the disk's own.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/contact/state.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"
#include "engine/time_function.hpp"

namespace dssi {

// A force servo: the wall advances along `direction` (unit, into the sample) at
//   v = clamp(gain (target - P), -max_speed, max_speed),   gain = alpha / (K dt + C),
// where P is the particles' push on the wall against `direction`, and K and C are the sums over
// the wall's contacts of their normal stiffness and dashpot (n k_n and n c_n for n linear
// contacts; a Hertz contact counts the stiffness the critical step takes).
// Where the wall's contacts are the only compliance, P_n = K u_n + C v_{n-1}, so the error
// e = P - target obeys e_{n+1} = (1 - alpha) e_n + beta e_{n-1}, beta = alpha C / (K dt + C):
// without dashpots it falls by (1 - alpha) every step (a time constant of dt / -ln(1 - alpha)),
// and for 0 < alpha <= 1, 0 <= beta < alpha both roots lie inside the unit circle (Jury). A
// dashpot counted as stiffness alone would not be: the gain would send the wall back and forth
// between contact and none. A softer sample behind the contacts slows the servo by the ratio of
// its stiffness to K. Touching nothing, the wall keeps the gain of its last contacts, and before
// its first contact it advances at max_speed.
struct WallServo {
  bool on = false;
  // What the target is: a push (N, for the slab); a stress on a segment's whole length, a rigid
  // platen's nominal area (push = stress x length x thickness); or a pressure on the wall's
  // loaded length, a membrane's, which bears only where it touches (push = pressure x
  // WallSet::loaded_length x thickness).
  enum class Target { force, stress, pressure };
  Target kind = Target::force;
  TimeFunction target;
  double dx = 0, dy = -1;      // direction of advance (unit)
  double max_speed = 0;        // m/s
  double alpha = 0.5;          // 0 < alpha <= 1
};

struct Wall {
  enum class Kind { segment, half_plane };
  std::string name;
  Kind kind = Kind::segment;
  std::uint16_t material = 0;
  // segment: its ends. half_plane: a point on its face and the unit normal pointing out of the
  // solid, into the space the disks occupy (a disk behind the face is pushed out along it).
  double ax = 0, ay = 0, bx = 0, by = 0;
  double nx = 0, ny = 1;
  double vx = 0, vy = 0;  // prescribed velocity, m/s (set by the servo each step where it has one)
  WallServo servo;
};

// Length of a segment (0 for a half-plane).
double wall_length(const Wall& w);
// The wall's normal (a segment's left normal, a half-plane's own).
void wall_normal(const Wall& w, double& nx, double& ny);

// The walls of a world and what they carry between steps.
struct WallSet {
  std::vector<Wall> walls;
  // history per (wall, particle), row-major: walls.size() x particles
  std::vector<double> tangential, rolling;
  // force the particles put on each wall this step (N, for the slab), and the wall's
  // displacement since the start
  std::vector<double> fx, fy, ux, uy;
  // the loaded length: the extent along the wall of the disks touching it this step (0 when
  // none), over which a stress is taken, as a membrane's pressure acts where it bears
  std::vector<double> loaded_length;
  // servo walls: K dt + C of this step's contacts, and the last nonzero one (the servo's gain)
  std::vector<double> stiffness, servo_stiffness;
  std::vector<double> partial;    // the per-block sums, kept between steps
  [[nodiscard]] bool empty() const { return walls.empty(); }
};

// Whether the disk (x, y, r) touches wall w.
bool touches(const Wall& w, double x, double y, double r);

// The contact of disk (x, y, r) with wall w, if they touch.
struct WallHit {
  double nx, ny, overlap;  // n from the wall's closest point to the centre
  double along;            // the centre's coordinate along the wall (m from its first end)
};
bool wall_touch(const Wall& w, double x, double y, double r, WallHit& hit);
// That contact's state for the pair law, particle i as disk j and the wall as disk i.
contact::ContactState wall_contact_state(const Wall& w, const Particles& p, std::size_t i, const WallHit& hit, double dt);

// Checks the walls' geometry and makes their state; throws SceneError naming the wall.
WallSet make_walls(std::vector<Wall> walls, std::size_t particles, std::size_t materials);

// Adds every wall's force and torque on the particles to p.fx, p.fy, p.torque (after the contact
// pass) and sums the reactions into the walls' fx, fy in a fixed order: the same bits for any
// thread count.
void wall_contact_forces(Particles& p, const PairTable& table, WallSet& walls, double dt, int threads);

// The normal stress the particles put on wall k this step, |F . n| / (L thickness) (Pa): over a
// segment's length L, or with `loaded` over its loaded length (0 when nothing touches it).
double wall_stress(const WallSet& walls, std::size_t k, double thickness, bool loaded);

// Sets each servo wall's velocity from this step's reaction and its target at t, then moves
// every wall by its velocity over one step.
void advance_walls(WallSet& walls, double t, double dt, double thickness);

}  // namespace dssi
