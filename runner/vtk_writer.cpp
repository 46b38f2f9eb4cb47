#include "runner/vtk_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "engine/forces.hpp"
#include "runner/atomic_file.hpp"

namespace dssi::runner {
namespace {

template <class Fn>
void data_array(std::string& s, const char* type, const char* name, int components, std::size_t n, Fn&& value) {
  s += fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n", type, name, components);
  for (std::size_t i = 0; i < n; ++i) {
    s += value(i);
    s += (i + 1) % 4 == 0 ? '\n' : ' ';
  }
  s += "\n</DataArray>\n";
}

std::string header() {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
}

}  // namespace

VtkWriter::VtkWriter(std::filesystem::path dir, bool contacts) : dir_(std::move(dir)), contacts_(contacts) {
  std::filesystem::create_directories(dir_ / "vtk");
}

void VtkWriter::write_frame(const World& w) {
  const Particles& p = w.particles();
  const std::size_t n = p.size();
  const std::size_t frame = particle_frames_.size();
  // z < 2 marks a rattler, whose kinetic energy no contact damps (how a sample that will not
  // settle is taken apart)
  const std::vector<std::uint32_t> coordination = coordination_numbers(w);
  // points by the scene's numbers (World::ids), whatever order the engine keeps them in: point
  // `id` is particle index_of(id)
  std::string s = header();
  s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n<Points>\n", n, n);
  data_array(s, "Float64", "position", 3, n, [&](auto id) { const std::size_t i = w.index_of(id); return fmt::format("{} {} 0", p.x[i], p.y[i]); });
  s += "</Points>\n<Verts>\n";
  data_array(s, "Int64", "connectivity", 1, n, [](auto i) { return std::to_string(i); });
  data_array(s, "Int64", "offsets", 1, n, [](auto i) { return std::to_string(i + 1); });
  s += "</Verts>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(s, "Float64", "radius", 1, n, [&](auto id) { const std::size_t i = w.index_of(id); return fmt::format("{}", p.radius[i]); });
  data_array(s, "Float64", "velocity", 3, n, [&](auto id) { const std::size_t i = w.index_of(id); return fmt::format("{} {} 0", p.vx[i], p.vy[i]); });
  // with a periodic cell's wraps undone: the positions are in the cell, the displacements not
  const CellState& cell = w.cell();
  data_array(s, "Float64", "displacement", 3, n, [&](auto id) { const std::size_t i = w.index_of(id);
    return fmt::format("{} {} 0", unwrapped_x(cell, p, i) - p.x0[i], unwrapped_y(cell, p, i) - p.y0[i]);
  });
  data_array(s, "Float64", "omega", 1, n, [&](auto id) { const std::size_t i = w.index_of(id); return fmt::format("{}", p.omega[i]); });
  data_array(s, "Float64", "force", 3, n, [&](auto id) { const std::size_t i = w.index_of(id); return fmt::format("{} {} 0", p.fx[i], p.fy[i]); });
  // per particle and unit thickness, as the recorded kinetic_energy (0 for fixed particles)
  data_array(s, "Float64", "kinetic_energy_translational", 1, n, [&](auto id) { const std::size_t i = w.index_of(id);
    return fmt::format("{}", p.fixed[i] ? 0.0 : 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]));
  });
  data_array(s, "Float64", "kinetic_energy_rotational", 1, n, [&](auto id) { const std::size_t i = w.index_of(id);
    return fmt::format("{}", p.fixed[i] ? 0.0 : 0.5 * p.inertia[i] * p.omega[i] * p.omega[i]);
  });
  data_array(s, "Int32", "coordination", 1, n, [&](auto id) { const std::size_t i = w.index_of(id); return std::to_string(coordination[i]); });
  data_array(s, "Int32", "material", 1, n, [&](auto id) { const std::size_t i = w.index_of(id); return std::to_string(p.material[i]); });
  data_array(s, "Int32", "group", 1, n, [&](auto id) { const std::size_t i = w.index_of(id); return std::to_string(p.group[i]); });
  data_array(s, "Int32", "fixed", 1, n, [&](auto id) { const std::size_t i = w.index_of(id); return std::to_string(p.fixed[i]); });
  s += "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  const std::string name = fmt::format("vtk/particles_{:06d}.vtp", frame);
  write_file_atomically(dir_ / name, s);
  particle_frames_.emplace_back(w.time(), name);

  if (!contacts_) return;
  // touching contacts (by geometry, as the recorder counts them) and bonds, as lines between the
  // centres with the magnitude of their force: the contacts' evaluated at the frame's state, the
  // bonds' of the last step (0 before the first)
  const ContactList& l = w.contacts();
  const std::vector<double> contact_force = contact_force_magnitudes(p, w.pairs(), l, w.dt());
  const BondList& b = w.bonds();
  std::vector<std::uint32_t> a, c;
  std::vector<double> force;
  std::vector<int> bonded;
  for_each_touching(p, l, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, double) {
    // a contact across a periodic cell's seam would be drawn across the whole cell: left out
    if (l.periodic() && (l.image_x[k] != 0 || l.image_y[k] != 0)) return;
    a.push_back(w.id_of(i));
    c.push_back(w.id_of(j));
    force.push_back(contact_force[k]);
    bonded.push_back(0);
  });
  for (std::size_t k = 0; k < b.size(); ++k) {
    a.push_back(w.id_of(b.i[k]));
    c.push_back(w.id_of(b.j[k]));
    force.push_back(std::hypot(b.fj_x[k], b.fj_y[k]));
    bonded.push_back(1);
  }
  const std::size_t m = a.size();
  std::string t = header();
  t += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfLines=\"{}\">\n<Points>\n", n, m);
  data_array(t, "Float64", "position", 3, n, [&](auto id) { const std::size_t i = w.index_of(id); return fmt::format("{} {} 0", p.x[i], p.y[i]); });
  t += "</Points>\n<Lines>\n";
  // a flat list of 2 m point ids, two per line
  data_array(t, "Int64", "connectivity", 1, m, [&](auto k) { return fmt::format("{} {}", a[k], c[k]); });
  data_array(t, "Int64", "offsets", 1, m, [](auto k) { return std::to_string(2 * (k + 1)); });
  t += "</Lines>\n<CellData Scalars=\"force\">\n";
  data_array(t, "Float64", "force", 1, m, [&](auto k) { return fmt::format("{}", force[k]); });
  data_array(t, "Int32", "bonded", 1, m, [&](auto k) { return std::to_string(bonded[k]); });
  t += "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  const std::string cname = fmt::format("vtk/contacts_{:06d}.vtp", frame);
  write_file_atomically(dir_ / cname, t);
  contact_frames_.emplace_back(w.time(), cname);
}

void VtkWriter::write_indexes() const {
  write_index("particles", particle_frames_);
  if (contacts_) write_index("contacts", contact_frames_);
}

void VtkWriter::write_index(const std::string& stem, const std::vector<std::pair<double, std::string>>& frames) const {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : frames) s += fmt::format("<DataSet timestep=\"{}\" file=\"{}\"/>\n", t, file);
  s += "</Collection>\n</VTKFile>\n";
  write_file_atomically(dir_ / (stem + ".pvd"), s);
}

}  // namespace dssi::runner
