# Study 5 (seed paper section 4, fig. 12): the rigid foundation of study 4 under a sinusoidal
# force of amplitude 165 kgf (1618 N) at one fifth of its natural frequency: uplift, flight as a
# rigid body, and partial re-contact, detected from the number of closed foundation-soil
# contacts. Choices in README.md.
#   dssi run experiments/soil_bed/table3_bed.yaml -o out/soil_bed/table3   # once
#   dssi run experiments/large_excitation/scene.yaml -o out/large_excitation
name: large-excitation
thickness: 1.0
gravity: [0, -9.81]
dt: 3.0e-5
duration: 2.2
search: {skin: 0.0006}
materials:
  soil:       {density: 12105, k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: constant}
  boundary:   {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: constant}
  # four times the soil's density: a foundation of 114 kg whose weight (1120 N) is 0.69 of the
  # force's amplitude, so that it hops and lands as in fig. 12 instead of flying 2 m (README.md)
  foundation: {density: 48420, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: constant, bonded: true}
pairs:
  - {materials: [soil, boundary], k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54}
  - {materials: [soil, foundation], k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54, bonded: false}
particles:
  - state: {file: ../../out/soil_bed/table3/state.csv}
  # 10 x 3 bonded disks of 10 mm: a block 0.1 m wide, centred on the bed, resting on its surface
  - lattice: {material: foundation, group: foundation, kind: rectangular, origin: [0.255, 0.3],
              columns: 10, rows: 3, radius: 0.005, spacing: 0.01, place_on: {group: soil}}
loads:
  # f = 7.9 Hz / 5 = 1.58 Hz (study 4's measured f_n), starting downward at t = 0.2 s once the
  # foundation rests on the soil under its own weight; no static load (see README.md)
  - group: foundation
    fy: {sine: {amplitude: -1618, frequency: 1.58, start: 0.2}}
record:
  every: 5.0e-4
  quantities: [kinetic_energy, max_overlap, group.foundation.uy, group.foundation.y, group.foundation.theta,
               contacts.foundation.soil, group.foundation.fy]
analysis:
  uplift: {quantity: contacts.foundation.soil, reference_time: 0.2}
vtk: {every: 0.02, contacts: true}
