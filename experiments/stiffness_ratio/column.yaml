# The fast stiffness-ratio job (fast.yaml sets the ratio): a column of three 1 kg disks of
# radius 0.05 m on a fixed base disk, all bonded so that every contact acts in tension and
# compression (the foundation's contacts in the paper are bonded; here the soil's are too, which
# keeps the column linear when it swings about its static state). Soil disk on the base
# (k_1 = k_s), a two-disk foundation on the soil disk (k_2 = k_s, as the rigid-foundation scene
# sets its foundation-soil pair) and the foundation's own contact (k_3 = ratio k_s). Released
# touching under gravity, the column oscillates about its static state: a 3-degree-of-freedom
# chain whose damped eigenvalues and static settlement tests/test_matrix.cpp computes.
name: stiffness-column
gravity: [0, -9.81]
dt: 1.0e-4
duration: 4.0
materials:
  soil:       {density: 1000, k_n: 1.0e4, c_n: 20.0, bonded: true}
  foundation: {density: 1000, k_n: 2.0e5, c_n: 20.0, bonded: true}
pairs:
  - {materials: [soil, foundation], k_n: 1.0e4, c_n: 20.0}
particles:
  - disk: {material: soil, group: base, x: 0, y: 0, radius: 0.05, fixed: true}
  - disk: {material: soil, group: soil, x: 0, y: 0.1, radius: 0.05, mass: 1.0}
  - disk: {material: foundation, group: foundation, x: 0, y: 0.2, radius: 0.05, mass: 1.0}
  - disk: {material: foundation, group: foundation, x: 0, y: 0.3, radius: 0.05, mass: 1.0}
record:
  every: 5.0e-4
  quantities: [group.foundation.uy, group.soil.uy]
analysis:
  natural_frequency: {quantity: group.foundation.uy, from: 0.0, to: 4.0}
  # the static settlement, read through the decayed oscillation (exp(-zeta_1 w_1 t) ~ 4 % at 2 s)
  mean: {quantity: group.foundation.uy, from: 2.0, to: 4.0, name: settlement}
