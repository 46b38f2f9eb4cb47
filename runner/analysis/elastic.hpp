#pragma once
// In-plane elastic constants of a 2D disk assembly (seed paper eqs 9-10, study 2).
#include <vector>

namespace dssi::analysis {

struct ElasticConstants {
  double stress = 0;          // sigma_z = F_ext / A, compression positive (Pa)
  double vertical_strain = 0; // (D_i - D_f) / D_i, compression positive
  double lateral_strain = 0;  // (L_f - L_i) / L_i, expansion positive
  double young = 0;           // E = sigma_z / vertical strain
  double poisson = 0;         // nu = lateral / vertical strain
  double shear = 0;           // G = E / (2 (1 + nu))
};

// Eqs 9-10: F_ext the vertical load on the top layer (N), A = L_i * thickness the area it acts
// on, D the sample height and L its width, initial and final.
ElasticConstants elastic_from_sample(double force, double area, double d_initial, double d_final,
                                     double l_initial, double l_final);

// E and nu of an isotropic 2D (plane) solid from one stress and strain increment, tension
// positive: e_x = (s_x - nu s_y) / E, e_y = (s_y - nu s_x) / E, solved for E and nu.
struct PlaneConstants {
  double young = 0, poisson = 0;
};
PlaneConstants plane_elastic_constants(double ds_x, double ds_y, double e_x, double e_y);

// Affine fit of a displacement field: the displacement gradient H (u = H x + c) minimising the
// squared misfit over the given particles; strains are e_xx = H00, e_yy = H11.
struct DisplacementGradient {
  double h[2][2] = {{0, 0}, {0, 0}};
};
DisplacementGradient fit_displacement_gradient(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& ux,
                                               const std::vector<double>& uy);

// Regular hexagonal packing of equal disks (verification note 5): 2D in-plane constants.
double hexagonal_poisson(double k_n, double k_t);
double hexagonal_young(double k_n, double k_t, double thickness);

}  // namespace dssi::analysis
