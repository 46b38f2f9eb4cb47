# The scene of size_ratio.yaml at ratio 1: 4,000 disks of 4 mm rained into a box.
name: size-ratio
gravity: [0, -9.81]
accuracy: 0.5             # dt = half the critical step (the same for every ratio: the smallest disk sets it)
steps: 1000
search: {skin: 0.0004}
materials:
  grain: {density: 2500, k_n: 1.0e6, c_n: 20, k_t: 2.857e5, c_t: 10, mu_t: 0.4}
particles:
  - box: {material: grain, group: box, lower: [-0.001, -0.001], upper: [0.36, 0.72], radius: 0.001, fixed: true}
  - random: {material: grain, group: grains, lower: [0, 0], upper: [0.355, 0.355], count: 4000,
             diameter: [0.004, 0.004], seed: 1}
record: {every: 0.01, quantities: [kinetic_energy, contacts]}
