// `analysis: {elastic_cell: ...}`: Young's modulus and Poisson's ratio of the sample in a
// periodic cell, from the cell's strains and stresses between initial_time and the end.
#include "runner/study/study.hpp"

#include <cmath>

#include "runner/analysis/elastic.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct ElasticCellSpec {
  double initial_time = 0;
  std::optional<std::uint16_t> hexagonal_sample;  // compare with the lattice formulas of its material
  std::optional<double> paper_young, paper_poisson;
};

std::vector<StudyResult> results_of(const ElasticCellSpec& s, const StudyInputs& in) {
  const World& w = in.world;
  const CellState& cell = w.cell();
  const Snapshot& before = snapshot_at(in.snapshots, s.initial_time, in.world);
  // tension positive for the solve: the cell's stress is compression positive
  const double dsx = -(cell.stress[0] - before.cell_stress[0]), dsy = -(cell.stress[3] - before.cell_stress[1]);
  const double ex = cell.length[0] / before.cell_length[0] - 1, ey = cell.length[1] / before.cell_length[1] - 1;
  const auto c = analysis::plane_elastic_constants(dsx, dsy, ex, ey);
  std::optional<double> e_hex, nu_hex;
  if (s.hexagonal_sample) {
    const auto members = w.groups().of(*s.hexagonal_sample);
    const Particles& p = w.particles();
    const ContactParams& cp = w.pairs()(p.material[members.front()], p.material[members.front()]);
    if (cp.model[contact::kNormal] == contact::IndexOf<contact::NormalModels, contact::LinearNormal>::value) {
      const double k_n = cp.get<contact::LinearNormal>().k_n, k_t = cp.get<contact::LinearTangential>().k_t;
      e_hex = analysis::hexagonal_young(k_n, k_t, w.scene().thickness);
      nu_hex = analysis::hexagonal_poisson(k_n, k_t);
    }
  }
  return {{"young_modulus", "Pa", c.young, s.paper_young, e_hex},
          {"poisson_ratio", "-", c.poisson, s.paper_poisson, nu_hex},
          {"cell_strain_x", "-", ex, std::nullopt, std::nullopt},
          {"cell_strain_y", "-", ey, std::nullopt, std::nullopt},
          {"cell_stress_change_y", "Pa", -dsy, std::nullopt, std::nullopt}};
}

}  // namespace

std::optional<Study> read_elastic_cell(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  ElasticCellSpec e;
  e.initial_time = r.time_in_run(n, p, "initial_time");
  const PeriodicCell& cell = r.spec().scene.periodic;
  if (!(cell.periodic[0] && cell.periodic[1])) in_.error(n, p, "needs a cell periodic on both axes (periodic: {x: ..., y: ...})");
  if (auto cmp = in_.text(n, p, "compare")) {
    if (*cmp != "hexagonal") in_.error(n["compare"], join(p, "compare"), "expected hexagonal (the lattice formulas)");
    else if (auto g = r.named_group(n, p, "sample")) e.hexagonal_sample = *g;
  }
  e.paper_young = in_.number(n, p, "paper_young");
  e.paper_poisson = in_.number(n, p, "paper_poisson");
  return make_study(e, results_of, {e.initial_time});
}

}  // namespace dssi::runner
