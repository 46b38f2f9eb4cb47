#include "runner/state_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runner/atomic_file.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner {

void write_state(const std::filesystem::path& path, const World& w) {
  const Particles& p = w.particles();
  const Scene& s = w.scene();
  std::string out = fmt::format("# dssi state 1\n# time {} thickness {}\nparticles\n", w.time(), s.thickness);
  out += "material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", s.materials[p.material[i]].name,
                       s.groups[p.group[i]], int(p.fixed[i]), p.x[i], p.y[i], p.theta[i], p.vx[i],
                       p.vy[i], p.omega[i], p.radius[i], p.mass[i], p.inertia[i]);
  out += "contacts\ni,j,tangential,rolling\n";
  for (const auto& c : w.saved_contacts()) out += fmt::format("{},{},{},{}\n", c.i, c.j, c.tangential, c.rolling);
  out += "bonds\ni,j,rest_gap,tangential,rolling\n";
  for (const auto& b : w.saved_bonds())
    out += fmt::format("{},{},{},{},{}\n", b.i, b.j, b.rest_gap, b.tangential, b.rolling);
  // only where the scene has walls, so that a state without them stays as it was
  if (!w.walls().empty()) {
    out += "walls\nwall,i,tangential,rolling\n";
    for (const auto& c : w.saved_wall_contacts()) out += fmt::format("{},{},{},{}\n", c.wall, c.i, c.tangential, c.rolling);
  }
  const CellState& cell = w.cell();
  if (cell.any()) {
    out += "cell\naxis,centre,length,strain_rate,servo_response\n";
    for (int a = 0; a < 2; ++a)
      if (cell.periodic[a])
        out += fmt::format("{},{},{},{},{}\n", a == 0 ? "x" : "y", cell.centre[a], cell.length[a], cell.strain_rate[a],
                           cell.servo_response[a]);
  }
  write_file_atomically(path, out);
}

namespace {

double num(std::string_view s, const std::string& where) {
  if (auto v = parse_number(s)) return *v;
  throw std::runtime_error(where + ": expected a number, got '" + std::string(s) + "'");
}

}  // namespace

LoadedState read_state(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the state file");
  LoadedState st;
  std::string line, section;
  int n = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = fmt::format("{}:{}", path.string(), n);
    if (n == 1) {
      if (line != "# dssi state 1") throw std::runtime_error(where + ": not a dssi state file (version 1)");
      continue;
    }
    if (line.rfind("# time", 0) == 0) {
      std::istringstream ss(line);
      std::string hash, tkey, tval, thk, thv;
      ss >> hash >> tkey >> tval >> thk >> thv;
      st.thickness = num(thv, where);
      continue;
    }
    if (line == "particles" || line == "contacts" || line == "bonds" || line == "walls" || line == "cell") {
      section = line;
      header_seen = false;
      continue;
    }
    if (!header_seen) {  // the column names
      header_seen = true;
      continue;
    }
    const auto f = split_cells(line);
    if (section == "particles") {
      if (f.size() != 12) throw std::runtime_error(where + ": a particle needs 12 fields");
      ParticleSpec p;
      st.materials.emplace_back(f[0]);
      st.groups.emplace_back(f[1]);
      p.fixed = f[2] == "1";
      p.x = num(f[3], where);
      p.y = num(f[4], where);
      p.theta = num(f[5], where);
      p.vx = num(f[6], where);
      p.vy = num(f[7], where);
      p.omega = num(f[8], where);
      p.radius = num(f[9], where);
      p.mass = num(f[10], where);
      p.inertia = num(f[11], where);
      st.particles.push_back(p);
    } else if (section == "contacts") {
      if (f.size() != 4) throw std::runtime_error(where + ": a contact needs 4 fields");
      st.contacts.push_back({static_cast<std::uint32_t>(num(f[0], where)), static_cast<std::uint32_t>(num(f[1], where)),
                             num(f[2], where), num(f[3], where)});
    } else if (section == "bonds") {
      if (f.size() != 5) throw std::runtime_error(where + ": a bond needs 5 fields");
      st.bonds.push_back({static_cast<std::uint32_t>(num(f[0], where)), static_cast<std::uint32_t>(num(f[1], where)),
                          num(f[2], where), num(f[3], where), num(f[4], where)});
    } else if (section == "walls") {
      if (f.size() != 4) throw std::runtime_error(where + ": a wall contact needs 4 fields");
      st.walls.push_back({std::string(f[0]), static_cast<std::uint32_t>(num(f[1], where)), num(f[2], where), num(f[3], where)});
    } else if (section == "cell") {
      if (f.size() != 5 || (f[0] != "x" && f[0] != "y")) throw std::runtime_error(where + ": a cell axis needs 5 fields, the first x or y");
      if (!st.cell) st.cell.emplace();
      const int a = f[0] == "x" ? 0 : 1;
      CellState& c = *st.cell;
      c.periodic[a] = true;
      c.centre[a] = num(f[1], where);
      c.length[a] = c.length0[a] = c.length_built[a] = num(f[2], where);
      c.strain_rate[a] = num(f[3], where);
      c.servo_response[a] = num(f[4], where);
      if (!(c.length[a] > 0)) throw std::runtime_error(where + ": the cell's length must be positive");
    } else {
      throw std::runtime_error(where + ": data before a section name (particles, contacts, bonds, walls, cell)");
    }
  }
  return st;
}

}  // namespace dssi::runner
