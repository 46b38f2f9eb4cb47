#include "runner/state_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "runner/atomic_file.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner {

std::string state_text(const World& w, const std::vector<StateSection>& extra) {
  const Particles& p = w.particles();
  const Scene& s = w.scene();
  const auto contacts = w.saved_contacts();
  const auto bonds = w.saved_bonds();
  const auto wall_contacts = w.saved_wall_contacts();
  const CellState& cell = w.cell();
  const int axes = int(cell.periodic[0]) + int(cell.periodic[1]);
  std::string materials;
  for (const auto& m : s.materials) materials += (materials.empty() ? "" : ",") + m.name;
  std::string out = fmt::format("# dssi state 2\n# time {} thickness {}\n", w.time(), s.thickness);
  out += fmt::format("# counts particles {} contacts {} bonds {} walls {} cell {}", p.size(), contacts.size(),
                     bonds.size(), wall_contacts.size(), axes);
  for (const auto& e : extra) out += fmt::format(" {} {}", e.name, e.rows.size());
  out += "\n";
  out += "# materials " + materials + "\n";
  out += "particles\nmaterial,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia\n";
  // by the scene's numbers, as contacts, bonds and wall contacts are (World::ids)
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = w.index_of(id);
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", s.materials[p.material[i]].name,
                       s.groups[p.group[i]], int(p.fixed[i]), p.x[i], p.y[i], p.theta[i], p.vx[i],
                       p.vy[i], p.omega[i], p.radius[i], p.mass[i], p.inertia[i]);
  }
  out += "contacts\ni,j,tangential,rolling\n";
  for (const auto& c : contacts) out += fmt::format("{},{},{},{}\n", c.i, c.j, c.tangential, c.rolling);
  out += "bonds\ni,j,rest_gap,tangential,rolling\n";
  for (const auto& b : bonds) out += fmt::format("{},{},{},{},{}\n", b.i, b.j, b.rest_gap, b.tangential, b.rolling);
  out += "walls\nwall,i,tangential,rolling\n";
  for (const auto& c : wall_contacts) out += fmt::format("{},{},{},{}\n", c.wall, c.i, c.tangential, c.rolling);
  out += "cell\naxis,centre,length,strain_rate,servo_response\n";
  for (int a = 0; a < 2; ++a)
    if (cell.periodic[a])
      out += fmt::format("{},{},{},{},{}\n", a == 0 ? "x" : "y", cell.centre[a], cell.length[a], cell.strain_rate[a],
                         cell.servo_response[a]);
  for (const auto& e : extra) {
    out += e.name + "\n" + e.columns + "\n";
    for (const auto& r : e.rows) out += r + "\n";
  }
  out += "end\n";
  return out;
}

void write_state(const std::filesystem::path& path, const World& w) { write_file_atomically(path, state_text(w)); }

namespace {

double num(std::string_view s, const std::string& where) {
  if (auto v = parse_number(s)) return *v;
  throw std::runtime_error(where + ": expected a finite number, got '" + std::string(s) + "'");
}

// A particle index of the state: a whole number below its particle count.
std::uint32_t index(std::string_view s, std::size_t particles, const std::string& where) {
  const auto v = parse_number(s);
  if (!v || *v < 0 || *v != std::floor(*v))
    throw std::runtime_error(where + ": expected a particle index, got '" + std::string(s) + "'");
  if (*v >= static_cast<double>(particles))
    throw std::runtime_error(fmt::format("{}: particle index {} is out of range (the state has {} particles)", where, s, particles));
  return static_cast<std::uint32_t>(*v);
}

constexpr const char* kSections[] = {"particles", "contacts", "bonds", "walls", "cell"};

struct Counts {
  std::size_t particles = 0, contacts = 0, bonds = 0, walls = 0, cell = 0;
  std::map<std::string, std::size_t> extra;  // a checkpoint's own sections
};

Counts read_counts(const std::string& line, const std::string& where) {
  std::istringstream ss(line);
  std::string hash, word, key;
  ss >> hash >> word;
  Counts c;
  std::size_t* slot[] = {&c.particles, &c.contacts, &c.bonds, &c.walls, &c.cell};
  for (std::size_t k = 0; k < 5; ++k) {
    std::string value;
    if (!(ss >> key >> value) || key != kSections[k])
      throw std::runtime_error(where + ": expected '# counts particles N contacts N bonds N walls N cell N'");
    *slot[k] = static_cast<std::size_t>(index(value, SIZE_MAX, where));
  }
  for (std::string value; ss >> key >> value;) c.extra[key] = static_cast<std::size_t>(index(value, SIZE_MAX, where));
  return c;
}

}  // namespace

LoadedState read_state(const std::filesystem::path& path, std::map<std::string, StateRows>* extra) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the state file");
  LoadedState st;
  std::string line, section;
  int n = 0, version = 0;
  bool header_seen = false, ended = false;
  std::optional<Counts> counts;
  std::vector<std::string> materials;  // the writing scene's, version 2
  std::vector<std::string> seen;       // sections in the order met
  std::map<std::string, std::size_t> rows;
  std::string last_where = path.string() + ":1";
  while (std::getline(in, line)) {
    ++n;
    const std::string where = fmt::format("{}:{}", path.string(), n);
    last_where = where;
    if (ended) throw std::runtime_error(where + ": text after the closing 'end' line");
    if (n == 1) {
      if (line == "# dssi state 2") version = 2;
      else if (line == "# dssi state 1") version = 1;
      else throw std::runtime_error(where + ": not a dssi state file (its first line is not '# dssi state 2' or '# dssi state 1')");
      continue;
    }
    if (line.rfind("# time", 0) == 0) {
      std::istringstream ss(line);
      std::string hash, tkey, tval, thk, thv;
      ss >> hash >> tkey >> tval >> thk >> thv;
      st.thickness = num(thv, where);
      continue;
    }
    if (version == 2 && line.rfind("# counts", 0) == 0) {
      counts = read_counts(line, where);
      continue;
    }
    if (version == 2 && line.rfind("# materials ", 0) == 0) {
      for (auto m : split_cells(std::string_view(line).substr(12))) materials.emplace_back(m);
      continue;
    }
    if (version == 2 && line == "end") {
      ended = true;
      continue;
    }
    const bool extra_section = counts && counts->extra.count(line) > 0;
    if (extra_section || std::find(std::begin(kSections), std::end(kSections), line) != std::end(kSections)) {
      if (std::find(seen.begin(), seen.end(), line) != seen.end()) throw std::runtime_error(where + ": a second '" + line + "' section");
      section = line;
      seen.push_back(line);
      header_seen = false;
      continue;
    }
    if (section.empty())
      throw std::runtime_error(where + ": data before a section name (particles, contacts, bonds, walls, cell)");
    if (!header_seen) {  // the column names
      header_seen = true;
      continue;
    }
    ++rows[section];
    const auto f = split_cells(line);
    if (counts && counts->extra.count(section)) {  // a checkpoint's: kept as text for its reader
      if (extra) (*extra)[section].push_back({where, std::vector<std::string>(f.begin(), f.end())});
      continue;
    }
    const std::size_t np = st.particles.size();
    if (section == "particles") {
      if (f.size() != 12) throw std::runtime_error(where + ": a particle needs 12 fields");
      if (!materials.empty() && std::find(materials.begin(), materials.end(), f[0]) == materials.end())
        throw std::runtime_error(where + ": material '" + std::string(f[0]) + "' is not among the state's materials");
      if (f[2] != "0" && f[2] != "1") throw std::runtime_error(where + ": fixed is 0 or 1, got '" + std::string(f[2]) + "'");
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
      if (!(p.radius > 0) || !(p.mass > 0) || !(p.inertia > 0))
        throw std::runtime_error(where + ": a particle's radius, mass and inertia must be positive");
      st.particles.push_back(p);
    } else if (section == "contacts" || section == "bonds") {
      const bool bond = section == "bonds";
      if (f.size() != (bond ? 5u : 4u)) throw std::runtime_error(where + (bond ? ": a bond needs 5 fields" : ": a contact needs 4 fields"));
      const auto i = index(f[0], np, where), j = index(f[1], np, where);
      if (i == j) throw std::runtime_error(fmt::format("{}: a {} of particle {} with itself", where, bond ? "bond" : "contact", i));
      if (bond) st.bonds.push_back({i, j, num(f[2], where), num(f[3], where), num(f[4], where)});
      else st.contacts.push_back({i, j, num(f[2], where), num(f[3], where)});
    } else if (section == "walls") {
      if (f.size() != 4) throw std::runtime_error(where + ": a wall contact needs 4 fields");
      st.walls.push_back({std::string(f[0]), index(f[1], np, where), num(f[2], where), num(f[3], where)});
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
    }
  }
  if (n == 0) throw std::runtime_error(path.string() + ": the state file is empty");
  if (version == 1) {
    // no counts and no closing line: a file cut short cannot be told from a whole one
    st.warnings.push_back(path.string() + ": a version 1 state file (no counts, no closing line): read as it is, "
                          "though a file cut short would not be noticed; a run with `save_state: true` writes version 2");
    if (st.particles.empty()) throw std::runtime_error(last_where + ": the state has no particles");
    return st;
  }
  // version 2 proves itself whole: every section, the counts its header states, the closing line
  if (!counts) throw std::runtime_error(path.string() + ":2: the '# counts ...' line is missing");
  for (const char* sec : kSections)
    if (std::find(seen.begin(), seen.end(), sec) == seen.end())
      throw std::runtime_error(fmt::format("{}: the '{}' section is missing (the file ends at line {})", last_where, sec, n));
  const std::pair<const char*, std::size_t> expected[] = {{"particles", counts->particles}, {"contacts", counts->contacts},
                                                          {"bonds", counts->bonds}, {"walls", counts->walls}, {"cell", counts->cell}};
  for (const auto& [sec, want] : counts->extra)
    if (rows[sec] != want)
      throw std::runtime_error(fmt::format("{}: the '{}' section has {} rows, the header says {}: the file is not whole",
                                           last_where, sec, rows[sec], want));
  for (const auto& [sec, want] : expected)
    if (rows[sec] != want)
      throw std::runtime_error(fmt::format("{}: the '{}' section has {} rows, the header says {}: the file is not whole",
                                           last_where, sec, rows[sec], want));
  if (!ended) throw std::runtime_error(fmt::format("{}: no closing 'end' line: the file was cut short", last_where));
  return st;
}

}  // namespace dssi::runner
