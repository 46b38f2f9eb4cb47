#include "runner/quantity.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "engine/stability.hpp"

namespace dssi::runner {

namespace {
constexpr std::string_view kCellFields[] = {"lx", "ly", "ex", "ey", "sxx", "syy", "sxy"};
constexpr std::string_view kEnergyFields[] = {"kinetic", "elastic",   "bonds", "normal_damping", "tangential_damping",
                                              "friction", "rolling",  "bond_breakage", "dissipated", "gravity",
                                              "loads",   "motion",    "walls", "work",           "total"};

double energy_field(const EnergyBalance& e, std::size_t field) {
  const double values[] = {e.kinetic,  e.elastic_contacts, e.elastic_bonds, e.normal_damping, e.tangential_damping,
                           e.friction, e.rolling,          e.bond_breakage, e.dissipated(),   e.gravity,
                           e.loads,    e.motion,           e.walls,         e.work(),         e.total()};
  static_assert(std::size(values) == std::size(kEnergyFields));
  return values[field];
}
}  // namespace

std::optional<Quantity> parse_quantity(const std::string& name, const NameIds& groups, std::size_t particles,
                                     std::string& why, std::span<const Wall> walls, const PeriodicCell& cell) {
  static const std::map<std::string, Field> fields = {
      {"x", Field::x}, {"y", Field::y}, {"vx", Field::vx}, {"vy", Field::vy},
      {"omega", Field::omega}, {"theta", Field::theta}, {"ux", Field::ux}, {"uy", Field::uy},
      {"fx", Field::fx}, {"fy", Field::fy}, {"torque", Field::torque},
      {"height", Field::height}, {"width", Field::width}};
  Quantity q;
  q.column = name;
  if (name == "kinetic_energy") q.kind = Quantity::Kind::kinetic_energy;
  else if (name == "kinetic_energy_rattlers") q.kind = Quantity::Kind::kinetic_energy_rattlers;
  else if (name == "potential_energy") q.kind = Quantity::Kind::potential_energy;
  else if (name == "contacts") q.kind = Quantity::Kind::contacts;
  else if (name == "bonds") q.kind = Quantity::Kind::bonds;
  else if (name == "max_overlap") q.kind = Quantity::Kind::max_overlap;
  else if (name.rfind("contacts.", 0) == 0) {
    // contacts.<group a>.<group b>: closed contacts between the two groups
    const std::string rest = name.substr(9);
    const auto dot = rest.find('.');
    const auto a = groups.find(rest.substr(0, dot));
    const auto b = dot == std::string::npos ? groups.end() : groups.find(rest.substr(dot + 1));
    if (a == groups.end() || b == groups.end()) {
      why = "contacts.<group>.<group> names two particle groups; '" + name + "' does not";
      return std::nullopt;
    }
    q.kind = Quantity::Kind::contacts_between;
    q.index = a->second;
    q.index2 = b->second;
  } else if (name.rfind("energy.", 0) == 0) {
    const std::string tail = name.substr(7);
    const auto f = std::find(std::begin(kEnergyFields), std::end(kEnergyFields), tail);
    if (f == std::end(kEnergyFields)) {
      why = "the energy ledger's fields are kinetic elastic bonds (stored), normal_damping tangential_damping friction rolling "
            "bond_breakage dissipated (dissipated), gravity loads motion walls work (work done) and total; not '" + tail + "'";
      return std::nullopt;
    }
    if (cell.deforms()) {
      why = "the energy ledger does not count the work of a deforming periodic cell: record energy.* in open scenes or fixed cells";
      return std::nullopt;
    }
    q.kind = Quantity::Kind::energy;
    q.index = static_cast<std::size_t>(f - std::begin(kEnergyFields));
  } else if (name.rfind("cell.", 0) == 0) {
    const std::string tail = name.substr(5);
    const auto f = std::find(std::begin(kCellFields), std::end(kCellFields), tail);
    if (f == std::end(kCellFields)) {
      why = "the cell's fields are lx ly (its lengths), ex ey (its strains L / L0 - 1) and sxx syy sxy (its stress); not '" + tail + "'";
      return std::nullopt;
    }
    q.kind = Quantity::Kind::cell;
    q.index = static_cast<std::size_t>(f - std::begin(kCellFields));
    const bool axis_ok = q.index >= 4 ? cell.periodic[0] && cell.periodic[1] : cell.periodic[q.index % 2];
    if (!axis_ok) {
      why = q.index >= 4 ? "the cell's stress needs a cell periodic on both axes (periodic: {x: ..., y: ...})"
                         : std::string("the scene's cell is not periodic along ") + (q.index % 2 == 0 ? "x" : "y");
      return std::nullopt;
    }
  } else if (name.rfind("wall.", 0) == 0) {
    // wall.<name>.<fx|fy|ux|uy>
    const auto b = name.rfind('.');
    const std::string wall = b > 5 ? name.substr(5, b - 5) : "", tail = name.substr(b + 1);
    const auto it = std::find_if(walls.begin(), walls.end(), [&](const Wall& w) { return w.name == wall; });
    if (it == walls.end()) {
      why = "no wall named '" + wall + "'";
      return std::nullopt;
    }
    static const std::map<std::string, Field> wall_fields = {{"fx", Field::fx},         {"fy", Field::fy},
                                                             {"ux", Field::ux},         {"uy", Field::uy},
                                                             {"stress", Field::stress}, {"pressure", Field::pressure}};
    const auto f = wall_fields.find(tail);
    if (f == wall_fields.end()) {
      why = "a wall's fields are fx fy (the particles' force on it), ux uy (its displacement), pressure (over its loaded length) and, for a segment, stress (over its length); not '" + tail + "'";
      return std::nullopt;
    }
    if (f->second == Field::stress && it->kind != Wall::Kind::segment) {
      why = "wall '" + wall + "' is a plane: it has no length, so no stress (record its pressure, or fx, fy)";
      return std::nullopt;
    }
    q.kind = Quantity::Kind::wall;
    q.index = static_cast<std::size_t>(it - walls.begin());
    q.field = f->second;
  } else {
    // group.<name>.<field> or particle.<index>.<field>
    const auto a = name.find('.'), b = name.rfind('.');
    const std::string head = name.substr(0, a);
    const std::string mid = a != std::string::npos && b > a ? name.substr(a + 1, b - a - 1) : "";
    const std::string tail = b != std::string::npos ? name.substr(b + 1) : "";
    const auto f = fields.find(tail);
    if ((head != "group" && head != "particle") || mid.empty() || f == fields.end()) {
      why = std::string("unknown quantity '") + name + "' (kinetic_energy, kinetic_energy_rattlers, potential_energy, contacts, bonds, max_overlap, energy.<field>, "
                          "contacts.<group>.<group>, group.<name>.<field>, particle.<index>.<field>, wall.<name>.<field>; fields: x y vx vy omega theta ux uy fx fy torque, "
                          "and for groups height width)";
      return std::nullopt;
    }
    q.field = f->second;
    if (head == "particle" && (q.field == Field::height || q.field == Field::width)) {
      why = "height and width are fields of a group, not of a particle";
      return std::nullopt;
    }
    if (head == "group") {
      q.kind = Quantity::Kind::group;
      auto it = groups.find(mid);
      if (it == groups.end()) {
        why = "no particle group named '" + mid + "'";
        return std::nullopt;
      }
      q.index = it->second;
    } else {
      q.kind = Quantity::Kind::particle;
      char* end = nullptr;
      const unsigned long long idx = std::strtoull(mid.c_str(), &end, 10);
      if (*end != '\0' || idx >= particles) {
        why = "particle index '" + mid + "' is not between 0 and " +
                                std::to_string(particles - 1);
        return std::nullopt;
      }
      q.index = static_cast<std::size_t>(idx);
    }
  }
  return q;
}


namespace {

double field_of(const Particles& p, const CellState& cell, std::size_t i, Field f) {
  switch (f) {
    case Field::x: return p.x[i];
    case Field::y: return p.y[i];
    case Field::vx: return p.vx[i];
    case Field::vy: return p.vy[i];
    case Field::omega: return p.omega[i];
    case Field::theta: return p.theta[i];
    case Field::ux: return unwrapped_x(cell, p, i) - p.x0[i];
    case Field::uy: return unwrapped_y(cell, p, i) - p.y0[i];
    case Field::fx: return p.fx[i];
    case Field::fy: return p.fy[i];
    case Field::torque: return p.torque[i];
    case Field::height:
    case Field::width: return 0;  // group extents, computed over the group below
    case Field::stress:
    case Field::pressure: return 0;  // walls only
  }
  return 0;
}

// Extent of a group along y (height) or x (width), from the disks' outer edges.
double extent(const Particles& p, std::span<const std::uint32_t> members, Field f) {
  if (members.empty()) return 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (auto i : members) {
    const double c = f == Field::height ? p.y[i] : p.x[i];
    lo = std::min(lo, c - p.radius[i]);
    hi = std::max(hi, c + p.radius[i]);
  }
  return hi - lo;
}

bool is_resultant(Field f) { return f == Field::fx || f == Field::fy || f == Field::torque; }

}  // namespace

namespace {
template <class Keep>
std::size_t count_touching(const World& w, Keep keep) {
  std::size_t n = 0;
  for_each_touching(w.particles(), w.contacts(), [&](std::uint32_t i, std::uint32_t j, std::uint32_t, double) {
    n += keep(i, j) ? 1 : 0;
  });
  return n;
}
}  // namespace

std::size_t touching_contacts(const World& w) {
  return count_touching(w, [](std::uint32_t, std::uint32_t) { return true; });
}

std::size_t touching_contacts_between(const World& w, std::size_t a, std::size_t b) {
  const auto& g = w.particles().group;
  return count_touching(w, [&](std::uint32_t i, std::uint32_t j) {
    return (g[i] == a && g[j] == b) || (g[i] == b && g[j] == a);
  });
}

double evaluate(const Quantity& q, const World& w) {
  const Particles& p = w.particles();
  switch (q.kind) {
    case Quantity::Kind::kinetic_energy:
      return kinetic_energy(p);
    case Quantity::Kind::kinetic_energy_rattlers:
      return rattler_kinetic_energy(w);
    case Quantity::Kind::potential_energy: {
      const Gravity g = w.scene().gravity;
      double e = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.fixed[i]) e -= p.mass[i] * (g.x * p.x[i] + g.y * p.y[i]);
      return e;
    }
    case Quantity::Kind::contacts: return static_cast<double>(touching_contacts(w));
    case Quantity::Kind::bonds: return static_cast<double>(w.bonds().size());
    // the blow-up watch's measure: deepest overlap over its pair's pass-through depth
    case Quantity::Kind::max_overlap: return deepest_overlap(p, w.contacts()).ratio;
    case Quantity::Kind::contacts_between:
      return static_cast<double>(touching_contacts_between(w, q.index, q.index2));
    case Quantity::Kind::particle: return field_of(p, w.cell(), w.index_of(q.index), q.field);  // q.index: the scene's
    // before the first step the books are not open: nan, which pandas reads as missing
    case Quantity::Kind::energy:
      return w.energy_started() ? energy_field(w.energy(), q.index) : std::numeric_limits<double>::quiet_NaN();
    case Quantity::Kind::cell: {
      const CellState& c = w.cell();
      switch (q.index) {
        case 0: return c.length[0];
        case 1: return c.length[1];
        case 2: return c.strain(0);
        case 3: return c.strain(1);
        case 4: return c.stress[0];
        case 5: return c.stress[3];
        default: return 0.5 * (c.stress[1] + c.stress[2]);
      }
    }
    case Quantity::Kind::wall: {
      const WallSet& ws = w.walls();
      switch (q.field) {
        case Field::fx: return ws.fx[q.index];
        case Field::fy: return ws.fy[q.index];
        case Field::ux: return ws.ux[q.index];
        case Field::stress: return wall_stress(ws, q.index, w.scene().thickness, false);
        case Field::pressure: return wall_stress(ws, q.index, w.scene().thickness, true);
        default: return ws.uy[q.index];
      }
    }
    case Quantity::Kind::group: {
      const auto m = w.groups().of(q.index);
      if (q.field == Field::height || q.field == Field::width) return extent(p, m, q.field);
      double s = 0;
      for (auto i : m) s += field_of(p, w.cell(), i, q.field);
      return is_resultant(q.field) || m.empty() ? s : s / static_cast<double>(m.size());
    }
  }
  return 0;
}

}  // namespace dssi::runner
