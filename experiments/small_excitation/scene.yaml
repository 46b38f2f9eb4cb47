# Study 6 (seed paper section 4, fig. 13): the rigid foundation of study 4, at rest under its
# 1650 N load, excited from t = 0.4 s by a small sinusoid at 1.92 Hz sized for a foundation
# amplitude of about 1 % of the soil diameter (75 um): a transient, then steady vibration at the
# forcing frequency. Choices in README.md.
#   dssi run experiments/soil_bed/table3_bed.yaml -o out/soil_bed/table3   # once
#   dssi run experiments/small_excitation/scene.yaml -o out/small_excitation
name: small-excitation
thickness: 1.0
gravity: [0, -9.81]
dt: 3.0e-5
duration: 3.5
search: {skin: 0.0006}
materials:
  soil:       {density: 12105, k_n: 9.0e5, k_t: 1.9e5, c_n: 50, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary:   {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  foundation: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 500, c_t: 54, mu_t: 0.1, mu_r: 0.1, rolling: epsd, bonded: true}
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
    fy:
      # the service load, ramped slowly (0.3 s, about 2.4 natural periods) so as to leave little
      # free vibration behind
      - {ramp: {t0: 0.05, t1: 0.35, to: -1650}}
      # sized from a first run: 5 N gave 11 um at 1.92 Hz, a dynamic stiffness of 4.5e5 N/m (the
      # soil under the foundation vibrates with it: f_n = 7.9 Hz means ~180 kg, not the
      # foundation's 28.5 kg), so 75 um needs 34 N
      - {sine: {amplitude: 34.0, frequency: 1.92, start: 0.4}}
record:
  every: 5.0e-4
  quantities: [kinetic_energy, group.foundation.uy, contacts.foundation.soil]
analysis:
  steady_response: {quantity: group.foundation.uy, frequency: 1.92, from: 1.5, to: 3.5, phase_origin: 0.4}
