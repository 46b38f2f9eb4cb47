# A surcharge on study 3's bed before the strip is placed: a flat plate across the box pressed
# to 20 kPa (above the 1650 N strip's 16.5 kPa), held, and lifted off; saved for footing scenes.
# Tried as a way to make the strip's first loading elastic: it does not (README.md).
#   dssi run experiments/soil_bed/table2_bed.yaml -o out/soil_bed/table2     # once
#   dssi run experiments/flexible_footing/consolidated_bed.yaml -o out/flexible_footing/consolidated
name: consolidated-bed
gravity: [0, -9.81]
dt: 5.0e-5
duration: 1.2
search: {skin: 0.0006}
save_state: true
materials:
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
pairs:
  - {materials: [soil, boundary], k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300}
particles:
  - state: {file: ../../out/soil_bed/table2/state.csv}
walls:
  - {name: plate, material: boundary, segment: {from: [-0.01, 0.29], to: [0.61, 0.29]},
     servo: {stress: [{ramp: {t0: 0.05, t1: 0.3, to: 20000}}, {ramp: {t0: 0.6, t1: 0.9, to: -20000}}],
             direction: [0, -1], max_speed: 0.2}}
record:
  every: 0.005
  quantities: [kinetic_energy, wall.plate.uy, wall.plate.stress, group.soil.height]
