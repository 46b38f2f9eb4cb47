# Study 2, phase 2: E and nu of the random Table 2 soil sample (seed paper fig. 5, eqs 9-10;
# paper: E = 1.04e8 Pa, nu = 0.305), measured in a biaxial test. The settled sample of phase 1
# keeps its bottom; its fixed side walls are replaced by rigid walls of bonded disks, free to move
# along x only, each pushed inward by a confining stress sigma_3 = 50 kPa; a bonded platen, free
# along y only, carries sigma_3 on the top. At t = 0.4 s the platen load rises by
# delta sigma_1 = 5 kPa (10 %: well inside the yield surface of a mu_t = 0.1 assembly, whose
# sigma_1 / sigma_3 at failure is about 1.9). Gravity is off in this phase so that the stress is
# uniform: under gravity the base carries 28 kPa more than the top, and a first try with
# sigma_3 = 20 kPa under gravity failed at the base as soon as the increment came. E = delta sigma_1 / delta eps_1, nu = delta eps_3 / delta eps_1, with
# the strains from the sample's heights and widths (eqs 9-10) and from the affine fit.
#   dssi run experiments/elastic/biaxial_sample.yaml -o out/elastic/sample   # once
#   dssi run experiments/elastic/biaxial.yaml -o out/elastic/biaxial
# A cohesionless sample has no unconfined strength: without the confining walls it would slump
# (mu_t = 0.1), which is why the paper's figure shows boundaries around it.
name: elastic-biaxial
# The rows of wall disks take the place of the sample's own side walls (dropped), and touch the
# grains that leaned on those: by up to 0.4 mm, which is over 0.1 of the small grains' radius at
# 10,000 grains and more (poisson_convergence/random.yaml). As every recorded run had them.
allow_initial_overlap: true
gravity: [0, 0]
dt: 5.0e-5
duration: 0.8
search: {skin: 0.0006}
materials:
  # Table 2 stiffness and friction; dashpots as in phase 1 (zeta about 0.23) so that the static
  # state after the increment is reached within the run (E and nu are static properties).
  # Rolling resistance as EPSD with the paper's mu_r: with the constant torque (type A), which
  # cannot hold a static moment, the loaded sample creeps (the platen sank a further 0.23 mm
  # between 0.5 and 0.8 s, against 0.001 mm with EPSD), and there is no static state to measure.
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1}
  wall:     {density: 12105, k_n: 1.8e7, k_t: 1.8e7, c_n: 800, c_t: 300, mu_t: 0.1, bonded: true}
pairs:
  # smooth walls and platen: no friction, no rolling resistance against the sample
  - {materials: [wall, soil], k_t: 0, mu_t: 0, mu_r: 0, bonded: false}
  - {materials: [wall, boundary], k_t: 0, mu_t: 0, mu_r: 0, bonded: false}
particles:
  - state: {file: ../../out/elastic/sample/state.csv, drop_groups: [left, right]}
  - row: {material: wall, group: left_wall, start: [-0.005, 0.005], direction: [0, 1], count: 36, radius: 0.005}
  - row: {material: wall, group: right_wall, start: [0.285, 0.005], direction: [0, 1], count: 36, radius: 0.005}
  - lattice: {material: wall, group: platen, kind: rectangular, origin: [0.01, 0.31], columns: 27, rows: 1,
              radius: 0.005, spacing: 0.01, place_on: {group: soil}}
motion:
  - {group: left_wall, vy: 0, omega: 0}
  - {group: right_wall, vy: 0, omega: 0}
  - {group: platen, vx: 0, omega: 0}
loads:
  - {group: left_wall, fx: {ramp: {t0: 0, t1: 0.05, to: 14850}}}    # 50 kPa x 0.297 m
  - {group: right_wall, fx: {ramp: {t0: 0, t1: 0.05, to: -14850}}}
  - {group: platen, fy: [{ramp: {t0: 0, t1: 0.05, to: -14000}},      # 50 kPa x 0.28 m
                         {ramp: {t0: 0.4, t1: 0.5, to: -1400}}]}     # + 5 kPa x 0.28 m
record:
  every: 0.002
  quantities: [kinetic_energy, contacts, group.soil.height, group.soil.width, group.left_wall.ux,
               group.right_wall.ux, group.platen.uy]
analysis:
  # strains from the platen and walls, as a biaxial test measures them
  elastic: {sample: soil, initial_time: 0.4, force: 1400, top: platen, left: left_wall, right: right_wall,
            paper_young: 1.04e8, paper_poisson: 0.305}
