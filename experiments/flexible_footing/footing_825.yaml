# Study 3 (seed paper section 3.2, figs 7b, 8, Table 2): a flexible strip footing 0.1 m wide on
# the Table 2 bed, loaded to 825 N; the surface settlement profile against the elastic
# solution for a flexible strip on a half-plane (verification note 6), with the E_2D measured in
# study 2. footing_1650.yaml is the same at 1650 N.
#   dssi run experiments/soil_bed/table2_bed.yaml -o out/soil_bed/table2   # once
#   dssi run experiments/flexible_footing/footing_825.yaml -o out/flexible_footing/825
name: flexible-footing-825
gravity: [0, -9.81]
dt: 5.0e-5
duration: 0.8
search: {skin: 0.0006}
materials:
  # Table 2 stiffness and friction; dashpots and EPSD rolling as in study 2's biaxial test, whose
  # E_2D this study compares against (a static profile needs a static state)
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  # A chain one disk thick has no bending stiffness with point contacts: a flexible footing.
  footing:  {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd, bonded: true}
pairs:
  - {materials: [soil, boundary], k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300}
  - {materials: [soil, footing], bonded: false}
particles:
  - state: {file: ../../out/soil_bed/table2/state.csv}
  - lattice: {material: footing, group: footing, kind: rectangular, origin: [0.255, 0.35], columns: 10,
              rows: 1, radius: 0.005, spacing: 0.01, place_on: {group: soil}}
loads:
  - group: footing
    fy: {ramp: {t0: 0.2, t1: 0.4, to: -825}}   # N in total, shared by the 10 disks: uniform p
record:
  every: 0.002
  quantities: [kinetic_energy, group.footing.uy, contacts.footing.soil]
analysis:
  # the surface is read at 0.2 s, when the footing has come to rest on it (its own weight, 93.3 N,
  # has dented the surface by then): the settlement from there is 825 N's alone. E_2D = 1.6e7 Pa:
  # study 2 measured 1.50e7 (boundaries) and 1.69e7 (affine). D = 0.16 m: about 0.6 of the
  # 0.27 m depth (verification note 6, a layer with H / a >= 4).
  settlement: {group: soil, initial_time: 0.2, center: 0.3, half_width: 0.05, force: 825,
               young_2d: 1.6e7, reference: 0.16}
