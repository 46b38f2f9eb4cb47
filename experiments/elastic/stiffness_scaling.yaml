# E_2D of the Table 3 soil (k_n = 9e5, k_t = 1.9e5 N/m: 0.05 of Table 2's), measured rather than
# scaled: study 2's biaxial test run at both stiffnesses, with the stresses scaled with the
# stiffness (so that the overlaps, relative to the grains, are the same) and the dashpots with
# its square root (the same damping ratios). A linear-contact assembly of one fabric has
# E_2D proportional to k_n; the sample settled at each stiffness has its own fabric, so the ratio
# E_2D / k_n of the two rows tests the scaling that studies 4 and 5 use. The softer sample's
# own periods are sqrt(1 / scale) longer (same masses), and so are the test's times; gravity
# during the settling scales with the stiffness.
#   dssi matrix run experiments/elastic/stiffness_scaling.yaml -o out/elastic_scaling
name: elastic-stiffness-scaling
scene: biaxial.yaml
needs:
  sample:
    scene: biaxial_sample.yaml
    derive:
      materials.soil.k_n: "1.8e7 * scale"
      materials.soil.k_t: "3.8e6 * scale"
      materials.soil.c_n: "800 * sqrt(scale)"
      materials.soil.c_t: "300 * sqrt(scale)"
      materials.boundary.c_n: "800 * sqrt(scale)"
      materials.boundary.c_t: "300 * sqrt(scale)"
      # the overburden scales too: settled under full gravity, the soft sample's base would hold
      # 28 kPa against a confinement of 2.5 kPa, and spring apart when the test removes gravity
      gravity[1]: "-9.81 * scale"
      duration: "3.0 / sqrt(scale)"
      stop.after: "0.3 / sqrt(scale)"
axes:
  scale: {values: [0.05, 1]}
derive:
  particles[0].state.file: sample.state
  materials.soil.k_n: {expr: "1.8e7 * scale", name: k_n}
  materials.soil.k_t: "3.8e6 * scale"
  materials.soil.c_n: "800 * sqrt(scale)"
  materials.soil.c_t: "300 * sqrt(scale)"
  materials.boundary.c_n: "800 * sqrt(scale)"
  materials.boundary.c_t: "300 * sqrt(scale)"
  loads[0].fx.ramp.to: "14850 * scale"
  loads[1].fx.ramp.to: "-14850 * scale"
  loads[2].fy[0].ramp.to: "-14000 * scale"
  loads[2].fy[1].ramp.to: "-1400 * scale"
  analysis.elastic.force: {expr: "1400 * scale", name: force}
  loads[0].fx.ramp.t1: "0.05 / sqrt(scale)"
  loads[1].fx.ramp.t1: "0.05 / sqrt(scale)"
  loads[2].fy[0].ramp.t1: "0.05 / sqrt(scale)"
  loads[2].fy[1].ramp.t0: "0.4 / sqrt(scale)"
  loads[2].fy[1].ramp.t1: "0.5 / sqrt(scale)"
  duration: "0.8 / sqrt(scale)"
  analysis.elastic.initial_time: "0.4 / sqrt(scale)"
tables:
  - {name: scaling, x: scale, y: [young_modulus, young_modulus_affine, poisson_ratio, poisson_ratio_affine]}
