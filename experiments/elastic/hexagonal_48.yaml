# The 48 x 48 member of the convergence series (hexagonal_fast_12 and hexagonal_fast are 12 and
# 24); not in the test suite (about 10 s). Otherwise the same patch:
# Fast variant of study 2 on a regular lattice: a bonded hexagonal patch of 24 x 24 equal disks
# (k_t / k_n = 0.25), no gravity, on a frictionless base (its bottom row held at v_y = 0, free
# along x) and loaded by 200 N on its top row (ramped in 0.05 s, then held while the dashpots
# settle it). The patch is free at its sides, so the load is a uniaxial stress. (Two opposite dead
# loads on a free patch are unstable to rigid rotation: the couple they form feeds any tilt.) Bonds make every contact act in tension and
# compression: the patch is a linear spring network, and its constants must be the lattice's
# (verification note 5): nu_2D = (k_n - k_t) / (3 k_n + k_t) = 0.2308,
# E_2D = 2 sqrt(3) k_n (k_n + k_t) / (3 k_n + k_t) / t = 1.3323e6 Pa.
name: elastic-hexagonal-48
# A lattice barely moves, so one contact list serves the run: the skin is 0.2 r.
search: {skin: 0.001}
dt: 5.0e-5
duration: 3.0
materials:
  lattice: {density: 2500, k_n: 1.0e6, c_n: 300, k_t: 2.5e5, c_t: 150, mu_t: 0.5, bonded: true}
particles:
  - lattice: {material: lattice, group: bottom, kind: hexagonal, origin: [0, 0], columns: 48, rows: 1,
              radius: 0.005, spacing: 0.01}
  - lattice: {material: lattice, group: sample, kind: hexagonal, origin: [0, 0.0086602540378443865],
              columns: 48, rows: 46, radius: 0.005, spacing: 0.01, shift_first_row: true}
  - lattice: {material: lattice, group: top, kind: hexagonal, origin: [0, 0.40703193977868616],
              columns: 48, rows: 1, radius: 0.005, spacing: 0.01, shift_first_row: true}
loads:
  - {group: top, fy: {ramp: {t0: 0.0, t1: 0.05, to: -200}}}
motion:
  - {group: bottom, vy: 0}
record:
  every: 1.0e-3
  quantities: [kinetic_energy, bonds, group.sample.height, group.sample.width]
analysis:
  elastic: {sample: sample, initial_time: 0.0, force: 200, compare: hexagonal}
