#include "runner/analysis/elastic.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace dssi::analysis {

ElasticConstants elastic_from_sample(double force, double area, double d_initial, double d_final,
                                     double l_initial, double l_final) {
  ElasticConstants c;
  c.stress = force / area;
  c.vertical_strain = (d_initial - d_final) / d_initial;
  c.lateral_strain = (l_final - l_initial) / l_initial;
  c.young = c.stress / c.vertical_strain;
  c.poisson = c.lateral_strain / c.vertical_strain;
  c.shear = c.young / (2 * (1 + c.poisson));
  return c;
}

DisplacementGradient fit_displacement_gradient(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& ux,
                                               const std::vector<double>& uy) {
  const std::size_t n = x.size();
  if (n < 3) throw std::invalid_argument("an affine fit needs at least 3 particles");
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd bx(n), by(n);
  for (std::size_t i = 0; i < n; ++i) {
    a(i, 0) = x[i];
    a(i, 1) = y[i];
    a(i, 2) = 1;
    bx(i) = ux[i];
    by(i) = uy[i];
  }
  const auto qr = a.colPivHouseholderQr();
  const Eigen::VectorXd cx = qr.solve(bx), cy = qr.solve(by);
  DisplacementGradient g;
  g.h[0][0] = cx(0);
  g.h[0][1] = cx(1);
  g.h[1][0] = cy(0);
  g.h[1][1] = cy(1);
  return g;
}

double hexagonal_poisson(double k_n, double k_t) { return (k_n - k_t) / (3 * k_n + k_t); }

PlaneConstants plane_elastic_constants(double ds_x, double ds_y, double e_x, double e_y) {
  // [e_x  s_y] [E ]   [s_x]
  // [e_y  s_x] [nu] = [s_y]
  const double det = e_x * ds_x - ds_y * e_y;
  if (det == 0) return {NAN, NAN};
  return {(ds_x * ds_x - ds_y * ds_y) / det, (e_x * ds_y - e_y * ds_x) / det};
}

double hexagonal_young(double k_n, double k_t, double thickness) {
  return 2 * std::sqrt(3.0) * k_n * (k_n + k_t) / (3 * k_n + k_t) / thickness;
}

}  // namespace dssi::analysis
