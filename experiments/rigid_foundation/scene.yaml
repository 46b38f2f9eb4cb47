# Study 4 (seed paper section 4, fig. 9, Table 3): a rigid foundation 20 times stiffer than the
# soil, ramped to 1650 N and held; its free vibration gives the natural frequency (paper: 9.6 Hz).
# Needs the settled bed first:
#   dssi run experiments/soil_bed/table3_bed.yaml -o out/soil_bed/table3
#   dssi run experiments/rigid_foundation/scene.yaml -o out/rigid_foundation
# Choices are in README.md beside this file.
name: rigid-foundation
thickness: 1.0
gravity: [0, -9.81]
dt: 3.0e-5
duration: 1.5
search: {skin: 0.0006}
materials:
  soil:       {density: 12105, k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: constant}
  boundary:   {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: constant}
  foundation: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: constant, bonded: true}
pairs:
  - {materials: [soil, boundary], k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54}
  - {materials: [soil, foundation], k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54, bonded: false}
particles:
  - state: {file: ../../out/soil_bed/table3/state.csv}
  # 10 x 3 bonded disks of 10 mm: a block 0.1 m wide, centred on the bed, resting on its surface
  - lattice: {material: foundation, group: foundation, kind: rectangular, origin: [0.255, 0.3],
              columns: 10, rows: 3, radius: 0.005, spacing: 0.01, place_on: {group: soil}}
loads:
  - group: foundation
    fy: {ramp: {t0: 0.05, t1: 0.1, to: -1650}}   # N, total; a fast ramp leaves it vibrating
record:
  every: 5.0e-4
  quantities: [kinetic_energy, group.foundation.uy, group.foundation.vy, contacts.foundation.soil]
analysis:
  # the window opens after the foundation has punched into the soft bed (about 0.25 s)
  # min_frequency: the loaded bed creeps and slips (type A rolling resistance), which can
  # outweigh the ringing in the spectrum; below 4 Hz a spline trend takes it out
  # (docs/physics.md, "Reading a natural frequency off a loaded bed")
  natural_frequency: {quantity: group.foundation.uy, from: 0.3, to: 1.5, min_frequency: 4, paper: 9.6}
  # fig. 11: the top layer under the rigid foundation, against the flexible-strip solution of the
  # same load (1650 N + the foundation's 279.6 N). E_2D = 6.9e5 Pa: the Table 3 soil's own
  # modulus, measured by study 2's biaxial test at this stiffness (experiments/elastic/
  # stiffness_scaling.yaml: 6.76e5 from the walls, 7.09e5 from the affine fit).
  settlement: {group: soil, initial_time: 0.0, center: 0.3, half_width: 0.05, force: 1929.6,
               young_2d: 6.9e5, reference: 0.16}
vtk: {every: 0.05, contacts: true}
