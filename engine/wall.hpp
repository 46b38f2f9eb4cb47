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

#include "engine/materials.hpp"
#include "engine/particles.hpp"

namespace dssi {

struct Wall {
  enum class Kind { segment, half_plane };
  std::string name;
  Kind kind = Kind::segment;
  std::uint16_t material = 0;
  // segment: its ends. half_plane: a point on its face and the unit normal pointing out of the
  // solid, into the space the disks occupy (a disk behind the face is pushed out along it).
  double ax = 0, ay = 0, bx = 0, by = 0;
  double nx = 0, ny = 1;
  double vx = 0, vy = 0;  // prescribed velocity, m/s
};

// The walls of a world and what they carry between steps.
struct WallSet {
  std::vector<Wall> walls;
  // history per (wall, particle), row-major: walls.size() x particles
  std::vector<double> tangential, rolling;
  // force the particles put on each wall this step (N per unit thickness), and the wall's
  // displacement since the start
  std::vector<double> fx, fy, ux, uy;
  std::vector<double> partial;  // the reactions' per-block sums, kept between steps
  [[nodiscard]] bool empty() const { return walls.empty(); }
};

// Whether the disk (x, y, r) touches wall w.
bool touches(const Wall& w, double x, double y, double r);

// Checks the walls' geometry and makes their state; throws SceneError naming the wall.
WallSet make_walls(std::vector<Wall> walls, std::size_t particles, std::size_t materials);

// Adds every wall's force and torque on the particles to p.fx, p.fy, p.torque (after the contact
// pass) and sums the reactions into the walls' fx, fy in a fixed order: the same bits for any
// thread count.
void wall_contact_forces(Particles& p, const PairTable& table, WallSet& walls, double dt, int threads);

// Moves each wall by its velocity over one step.
void advance_walls(WallSet& walls, double dt);

}  // namespace dssi
