# Study 2's biaxial test (biaxial.yaml) in a closed box of flat walls: the sample of
# biaxial_flat_sample.yaml between a fixed floor, two side walls pushed by their servos with
# 14,850 N (50 kPa x 0.297 m, biaxial.yaml's loads) and a platen that spans the whole box (its
# ends past the side walls: no gap for a grain to escape through, the cause of the fine
# samples' unrest in biaxial.yaml), pushed with 14,000 N (50 kPa x 0.28 m), then 140 N less
# (0.5 kPa: the periodic cell showed 5 kPa beyond the elastic range) from 1.5 to 1.6 s, after a
# hold in which the platen comes to rest. No gravity; smooth walls. E and nu from the platen's
# and the side walls' displacements after 1.5 s, as biaxial.yaml measures them.
# The increment takes load off: the servos bring the sample to 50 kPa along its virgin
# compression, without overshoot, so 140 N more continues that plastic path (friction
# dissipated 48 % of its work: E 1.96e6, nu 0.63), and 140 N less is answered elastically (1 %:
# E 7.95e6, nu 0.36). (poisson_convergence/README.md, "The flat-walled box".)
#   dssi run experiments/elastic/biaxial_flat_sample.yaml -o out/elastic/flat_sample
#   dssi run experiments/elastic/biaxial_flat.yaml -o out/elastic/flat_biaxial
# (Side walls held by a pressure instead of a force let the whole sample slide sideways: their
# pushes differ.)
name: elastic-biaxial-flat
gravity: [0, 0]
dt: 5.0e-5
duration: 2.0
search: {skin: 0.0006}
materials:
  soil:     {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1, rolling: epsd}
  boundary: {density: 12105, k_n: 1.8e7, k_t: 3.8e6, c_n: 800, c_t: 300, mu_t: 0.1, mu_r: 0.1}
pairs:
  # smooth walls and platen: no friction, no rolling resistance against the sample
  - {materials: [boundary, soil], k_t: 0, mu_t: 0, mu_r: 0}
particles:
  - state: {file: ../../out/elastic/flat_sample/state.csv}
walls:
  - {name: floor, material: boundary, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: boundary, segment: {from: [0, 0], to: [0, 0.6]},
     servo: {force: {ramp: {t0: 0, t1: 0.05, to: 14850}}, direction: [1, 0], max_speed: 0.05}}
  - {name: right, material: boundary, segment: {from: [0.28, 0], to: [0.28, 0.6]},
     servo: {force: {ramp: {t0: 0, t1: 0.05, to: 14850}}, direction: [-1, 0], max_speed: 0.05}}
  - {name: platen, material: boundary, segment: {from: [-0.02, 0.305], to: [0.30, 0.305]},
     servo: {force: [{ramp: {t0: 0, t1: 0.05, to: 14000}}, {ramp: {t0: 1.5, t1: 1.6, to: -140}}],
             direction: [0, -1], max_speed: 0.05}}
record:
  every: 0.002
  quantities: [kinetic_energy, kinetic_energy_rattlers, contacts, wall.platen.uy, wall.platen.fy, wall.left.ux,
               wall.right.ux, wall.left.pressure]
analysis:
  elastic: {sample: soil, initial_time: 1.5, force: -140, top: platen, left: left, right: right,
            paper_young: 1.04e8, paper_poisson: 0.305}
