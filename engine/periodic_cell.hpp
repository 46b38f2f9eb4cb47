#pragma once
// A periodic cell: the scene repeats along x, y or both with the cell's lengths, and a periodic
// axis may be strained, at a prescribed rate or by a stress servo (docs/physics.md, "Periodic
// cell").
//
// Homogeneous deformation, fluctuation velocities. Each step the cell is rescaled about its
// centre and every particle with it: x <- c + (x - c) L_{n+1} / L_n. The particles' velocities
// are their motion relative to this streaming field (YADE's homoDeform = position, LAMMPS's
// `fix deform remap x`), so the kinetic energy is that of the fluctuations, and a contact's
// relative velocity is v_j - v_i + rate (.) b, b its branch vector: the dashpots and the
// tangential springs see the cell's strain as they would a particle's motion. The terms the
// streaming field adds to Newton's law (-m rate v and -m d(rate)/dt (x - c), SLLOD's) are left
// out: they matter only where the strain rate is comparable to the sample's own frequencies.
//
// Images. The contact list keeps, per pair, which image of j i touches (-1, 0, +1 cell lengths
// per axis). A particle is wrapped the step it leaves the cell, and the images of its pairs are
// renumbered with it, so where a particle is never depends on when the list was built: a run
// resumed from a saved state (which builds its list anew) stays bit-identical to the straight
// one.
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/contact_list.hpp"
#include "engine/particles.hpp"
#include "engine/time_function.hpp"

namespace dssi {

// How one periodic axis changes its length.
struct CellAxisControl {
  enum class Kind { fixed, strain_rate, stress };
  Kind kind = Kind::fixed;
  // strain_rate: d(ln L)/dt as a function of time, evaluated at t_{n+1/2} (1/s)
  TimeFunction strain_rate;
  // stress: the target normal stress on this axis as a function of time, compression positive
  // (Pa), held by the servo of control_cell, capped at max_strain_rate
  TimeFunction target;
  double max_strain_rate = 0;
  double alpha = 0.5;
};

// The cell a scene asks for.
struct PeriodicCell {
  bool periodic[2] = {false, false};
  double lower[2] = {0, 0}, upper[2] = {0, 0};  // the cell at the start, on its periodic axes
  CellAxisControl control[2];
  [[nodiscard]] bool any() const { return periodic[0] || periodic[1]; }
  [[nodiscard]] bool deforms() const {
    return (periodic[0] && control[0].kind != CellAxisControl::Kind::fixed) ||
           (periodic[1] && control[1].kind != CellAxisControl::Kind::fixed);
  }
};

// The cell as it evolves, and what the force pass measured in it this step.
struct CellState {
  bool periodic[2] = {false, false};
  double centre[2] = {0, 0};
  double length[2] = {0, 0};         // the current lengths (only periodic axes are used)
  double length0[2] = {0, 0};        // at the start of the run, for the strain
  double length_built[2] = {0, 0};   // when the contact list was built, for the skin criterion
  double strain_rate[2] = {0, 0};    // d(ln L)/dt over the last step: the kernel's streaming field
  // Love-Weber stress of the contacts, sigma_ab = (1/V) sum f_a b_b (f the force on j, b the
  // branch from i to j's image, V = Lx Ly thickness), compression positive as everywhere in
  // dssi: xx, xy, yx, yy
  double stress[4] = {0, 0, 0, 0};
  // per axis: K dt + C, the affine stiffness and dashpot of the contacts this step (see
  // control_cell), and the last nonzero value (the servo's gain)
  double response[2] = {0, 0}, servo_response[2] = {0, 0};
  // particles: how many cell lengths each has been wrapped by (unwrapped x = x + image L)
  std::vector<std::int32_t> image_x, image_y;
  [[nodiscard]] bool any() const { return periodic[0] || periodic[1]; }
  [[nodiscard]] double lower(int axis) const { return centre[axis] - 0.5 * length[axis]; }
  // The engineering strain of an axis since the start: L / L0 - 1.
  [[nodiscard]] double strain(int axis) const { return length[axis] / length0[axis] - 1; }
};

// The per-pair sums of the periodic force pass: stress numerators and the servo's response.
inline constexpr std::size_t kCellSums = 8;  // f_x b_x, f_x b_y, f_y b_x, f_y b_y, Kx, Ky, Cx, Cy

// Moves a particle coordinate by whole cell lengths into [lower, lower + L), counting them.
inline void wrap_coordinate(double lower, double length, double& x, std::int32_t& image) {
  const double shift = std::floor((x - lower) / length);
  if (shift == 0) return;
  x -= shift * length;
  image += static_cast<std::int32_t>(shift);
  // rounding may leave x a hair outside (x = lower + L): the next step wraps it back
}

// Where particle i would be had it never been wrapped (its x itself outside a periodic cell).
inline double unwrapped_x(const CellState& c, const Particles& p, std::size_t i) {
  return c.image_x.empty() ? p.x[i] : p.x[i] + c.image_x[i] * c.length[0];
}
inline double unwrapped_y(const CellState& c, const Particles& p, std::size_t i) {
  return c.image_y.empty() ? p.y[i] : p.y[i] + c.image_y[i] * c.length[1];
}

// Checks the cell a scene asks for and makes its state; throws SceneError naming the key.
CellState make_cell_state(const PeriodicCell& spec, std::size_t particles);

// Wraps every particle into the cell, counting its images, and returns the wrap for the search
// grid; throws SceneError when an axis is shorter than 3 search cells. Before a list is built.
GridWrap wrap_particles(CellState& cell, Particles& p, double search_cell, int threads);

// Wraps the particles that left the cell this step, with their built positions, and renumbers
// the images of their listed pairs so that every branch vector stays what it was.
void wrap_crossings(CellState& cell, Particles& p, ContactList& list, int threads);

// Reduces the force pass's per-block sums, in block order, and the bonds' (add_bond_cell_sums)
// to the cell's stress and response. On an axis that is not periodic the "volume" takes 1 m for
// its length.
void measure_cell(CellState& cell, const ContactList& list, const double* bond_sums, double thickness, double dt);

// Each axis's strain rate over the coming step [t, t + dt]: 0, prescribed, or the servo's
//   rate = clamp(alpha (sigma - target) / (K dt + C), -max_strain_rate, max_strain_rate)
// with sigma compression positive and K, C the affine response of measure_cell. For an affine
// strain the stress moves by -K dt rate - C rate, so without dashpots the error falls by
// (1 - alpha) per step, with them as the flat wall's servo (engine/wall.hpp). Before its first
// contact (no gain yet) the axis moves at max_strain_rate towards its target, and not at all at
// a zero target.
void control_cell(const PeriodicCell& spec, CellState& cell, double t, double dt);

// Strains the cell by its rate over one step: every particle (fixed ones too) and the list's
// built positions are mapped x <- c + (x - c)(1 + rate dt), and the lengths with them.
void deform_cell(CellState& cell, Particles& p, ContactList& list, double dt, int threads);

// The largest displacement since the list was built (built positions mapped with the cell) that
// keeps it complete: half of skin - (1 - s_min)(d_max + skin), over s_max, s = L / L_built.
// A listed pair was within d_max + skin; an unlisted one, mapped by s >= s_min, stays farther
// than s_min (d_max + skin), and two displacements of e each close it by 2 e at most.
double cell_skin_margin(const CellState& cell, double skin, double max_diameter);

}  // namespace dssi
