# A granular column collapse: 10,000 disks in a column 1 m wide and 2.2 m tall, released at t = 0
# into a box 6 m wide; the heap spreads over about 2 m within 2 s. A flow that mixes the engine's
# spatial order (by its end 40 % of the listed pairs cross force-pass blocks, against 10 % when
# sorted): tools/bench_reorder.sh times it at several search.reorder_every.
#   dssi run experiments/bench/collapse.yaml -o out/collapse
name: collapse
gravity: [0, -9.81]
dt: 2.0e-5
duration: 2.0
search: {skin: 0.002}
materials:
  soil: {density: 2500, k_n: 1.0e6, c_n: 50, k_t: 2.857e5, c_t: 25, mu_t: 0.4, mu_r: 0.1, rolling: constant}
particles:
  - box: {material: soil, group: walls, lower: [0, 0], upper: [6.0, 2.4], radius: 0.005}
  - random: {material: soil, group: grains, lower: [0.011, 0.011], upper: [1.0, 2.2], count: 10000,
             diameter: [0.008, 0.012], seed: 7}
record: {every: 0.05, quantities: [kinetic_energy, contacts]}
