#pragma once
// Geometric generators of disk sets: positions and radii only. The scene file assigns
// material, group, mass and inertia.
#include <cstdint>
#include <string>
#include <vector>

namespace dssi::runner {

struct DiskGeom {
  double x, y, r;
};

// `count` disks from (x, y) along the unit direction (dx, dy), centre spacing `spacing`.
std::vector<DiskGeom> make_row(double x, double y, double dx, double dy, int count, double radius,
                               double spacing);

// `columns` x `rows` disks from `origin` (the first centre). Hexagonal: odd rows shifted by half
// the spacing, rows sqrt(3)/2 spacing apart. radius_jitter scales each radius by a uniform
// factor in [1 - jitter, 1], seeded, so a jittered lattice never overlaps.
// shift_first_row starts the alternation with a shifted row, so that a lattice can be built from
// several generators, one per group of rows.
std::vector<DiskGeom> make_lattice(bool hexagonal, double x0, double y0, int columns, int rows,
                                   double radius, double spacing, double radius_jitter,
                                   std::uint64_t seed, bool shift_first_row = false);

// Touching disks of radius r along the bottom, left and right sides of the box [lower, upper]
// (and the top unless open_top): the inner faces of the disks lie on the box's sides.
std::vector<DiskGeom> make_box(double x0, double y0, double x1, double y1, double radius,
                               bool open_top);

// `count` non-overlapping disks with diameters uniform in [d_min, d_max], placed largest first at
// uniformly random positions inside [x0, x1] x [y0, y1] (up to 2000 tries each). On failure,
// `why` says how many fitted.
std::vector<DiskGeom> make_random_packing(double x0, double y0, double x1, double y1, int count,
                                          double d_min, double d_max, std::uint64_t seed,
                                          std::string& why);

}  // namespace dssi::runner
