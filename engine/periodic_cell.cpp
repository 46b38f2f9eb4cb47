#include "engine/periodic_cell.hpp"

#include <algorithm>
#include <string>

#include "engine/parallel.hpp"
#include "engine/scene_error.hpp"

namespace dssi {

CellState make_cell_state(const PeriodicCell& spec, std::size_t particles) {
  CellState c;
  static const char* const axis_name[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    c.periodic[a] = spec.periodic[a];
    if (!spec.periodic[a]) continue;
    const std::string key = std::string("periodic.") + axis_name[a];
    if (!(spec.upper[a] > spec.lower[a])) throw SceneError("the periodic cell's upper bound must lie above its lower one", key);
    c.centre[a] = 0.5 * (spec.lower[a] + spec.upper[a]);
    c.length[a] = c.length0[a] = c.length_built[a] = spec.upper[a] - spec.lower[a];
    const CellAxisControl& k = spec.control[a];
    if (k.kind == CellAxisControl::Kind::stress) {
      if (!(spec.periodic[0] && spec.periodic[1]))
        throw SceneError("a stress servo needs a cell periodic on both axes (its stress is over the cell's area)", key);
      if (!(k.max_strain_rate > 0)) throw SceneError("the servo's max_strain_rate must be positive", key + ".max_strain_rate");
      if (!(k.alpha > 0 && k.alpha <= 1)) throw SceneError("the servo's gain_factor must be in (0, 1]", key + ".gain_factor");
    }
  }
  if (c.any()) {
    c.image_x.assign(particles, 0);
    c.image_y.assign(particles, 0);
  }
  return c;
}

GridWrap wrap_particles(CellState& c, Particles& p, double search_cell, int threads) {
  GridWrap wrap;
  static const char* const axis_key[2] = {"periodic.x", "periodic.y"};
  for (int a = 0; a < 2; ++a) {
    if (!c.periodic[a]) continue;
    if (!(c.length[a] >= 3 * search_cell))
      throw SceneError("the periodic cell is " + std::to_string(c.length[a]) + " m long, less than 3 search cells (" +
                           std::to_string(3 * search_cell) + " m: 3 x (largest diameter + skin)); an image would touch a disk twice",
                       axis_key[a]);
    wrap.axis[a] = true;
    wrap.lower[a] = c.lower(a);
    wrap.length[a] = c.length[a];
  }
  const std::size_t n = p.size();
  parallel_for(n, threads, [&](std::size_t i) {
    if (wrap.axis[0]) wrap_coordinate(wrap.lower[0], wrap.length[0], p.x[i], c.image_x[i]);
    if (wrap.axis[1]) wrap_coordinate(wrap.lower[1], wrap.length[1], p.y[i], c.image_y[i]);
  });
  return wrap;
}

void wrap_crossings(CellState& c, Particles& p, ContactList& list, int threads) {
  const std::size_t n = p.size();
  const double lo[2] = {c.lower(0), c.lower(1)}, hi[2] = {lo[0] + c.length[0], lo[1] + c.length[1]};
  const bool wx = c.periodic[0], wy = c.periodic[1];
  auto outside = [&](std::size_t i) {
    return (wx && !(p.x[i] >= lo[0] && p.x[i] < hi[0])) || (wy && !(p.y[i] >= lo[1] && p.y[i] < hi[1]));
  };
  int crossed = 0;
  if (run_parallel(n, threads)) {
#pragma omp parallel for schedule(static) reduction(| : crossed) num_threads(thread_count(threads))
    for (std::size_t i = 0; i < n; ++i) crossed |= outside(i) ? 1 : 0;
  } else {
    for (std::size_t i = 0; i < n; ++i) crossed |= outside(i) ? 1 : 0;
  }
  if (!crossed) return;
  // rare: a particle or two a step, done in index order
  for (std::size_t i = 0; i < n; ++i) {
    if (!outside(i)) continue;
    std::int32_t sx = 0, sy = 0;
    if (wx) {
      const double x_before = p.x[i];
      wrap_coordinate(lo[0], c.length[0], p.x[i], sx);
      list.x_built[i] += p.x[i] - x_before;
      c.image_x[i] += sx;
    }
    if (wy) {
      const double y_before = p.y[i];
      wrap_coordinate(lo[1], c.length[1], p.y[i], sy);
      list.y_built[i] += p.y[i] - y_before;
      c.image_y[i] += sy;
    }
    // i moved by -s L: as a pair's i its partner's image moves by -s, as a partner by +s
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      list.image_x[k] = static_cast<std::int8_t>(list.image_x[k] - sx);
      list.image_y[k] = static_cast<std::int8_t>(list.image_y[k] - sy);
    }
    for (std::uint32_t k = list.as_partner_offset[i]; k < list.as_partner_offset[i + 1]; ++k) {
      const std::uint32_t pair = list.as_partner[k];
      list.image_x[pair] = static_cast<std::int8_t>(list.image_x[pair] + sx);
      list.image_y[pair] = static_cast<std::int8_t>(list.image_y[pair] + sy);
    }
  }
}

void measure_cell(CellState& c, const ContactList& list, const double* bond_sums, double thickness, double dt) {
  double sums[kCellSums] = {};
  const std::size_t blocks = list.cell_sums.size() / kCellSums;
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t k = 0; k < kCellSums; ++k) sums[k] += list.cell_sums[kCellSums * b + k];
  for (std::size_t k = 0; k < kCellSums; ++k) sums[k] += bond_sums[k];
  const double volume = (c.periodic[0] ? c.length[0] : 1.0) * (c.periodic[1] ? c.length[1] : 1.0) * thickness;
  for (int k = 0; k < 4; ++k) c.stress[k] = sums[k] / volume;
  for (int a = 0; a < 2; ++a) {
    c.response[a] = (sums[4 + a] * dt + sums[6 + a]) / volume;
    if (c.response[a] > 0) c.servo_response[a] = c.response[a];
  }
}

void control_cell(const PeriodicCell& spec, CellState& c, double t, double dt) {
  for (int a = 0; a < 2; ++a) {
    if (!c.periodic[a]) continue;
    const CellAxisControl& k = spec.control[a];
    switch (k.kind) {
      case CellAxisControl::Kind::fixed: c.strain_rate[a] = 0; break;
      case CellAxisControl::Kind::strain_rate: c.strain_rate[a] = k.strain_rate(t + 0.5 * dt); break;
      case CellAxisControl::Kind::stress: {
        // compression positive: too little compression (sigma < target) shrinks the cell
        const double sigma = a == 0 ? c.stress[0] : c.stress[3];
        const double response = c.servo_response[a];
        const double error = sigma - k.target(t);
        // touching nothing yet (no gain): close or open at the cap towards the target
        const double rate = response > 0 ? k.alpha * error / response : (error > 0 ? 1.0 : error < 0 ? -1.0 : 0.0) * k.max_strain_rate;
        c.strain_rate[a] = std::clamp(rate, -k.max_strain_rate, k.max_strain_rate);
        break;
      }
    }
  }
}

void deform_cell(CellState& c, Particles& p, ContactList& list, double dt, int threads) {
  double scale[2] = {1, 1};
  for (int a = 0; a < 2; ++a)
    if (c.periodic[a]) scale[a] = 1 + c.strain_rate[a] * dt;
  if (scale[0] == 1 && scale[1] == 1) return;
  const double cx = c.centre[0], cy = c.centre[1], sx = scale[0], sy = scale[1];
  const std::size_t n = p.size();
  // every particle moves with the cell, fixed ones too: their velocity is relative to it
  parallel_for(n, threads, [&](std::size_t i) {
    p.x[i] = cx + (p.x[i] - cx) * sx;
    p.y[i] = cy + (p.y[i] - cy) * sy;
    list.x_built[i] = cx + (list.x_built[i] - cx) * sx;
    list.y_built[i] = cy + (list.y_built[i] - cy) * sy;
  });
  for (int a = 0; a < 2; ++a) c.length[a] *= scale[a];
}

double cell_skin_margin(const CellState& c, double skin, double max_diameter) {
  double s_min = 1, s_max = 1;
  for (int a = 0; a < 2; ++a) {
    if (!c.periodic[a]) continue;
    const double s = c.length[a] / c.length_built[a];
    s_min = std::min(s_min, s);
    s_max = std::max(s_max, s);
  }
  return 0.5 * (skin - (1 - s_min) * (max_diameter + skin)) / s_max;
}

}  // namespace dssi
