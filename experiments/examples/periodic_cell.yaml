# A periodic cell, the quickest way to a sample without walls: 300 grains placed at random in a
# 0.2 m square that repeats along x and y, squeezed to 20 kPa on both axes by the cell's servo,
# then held until they rest. Open out/periodic/particles.pvd in ParaView (positions are inside
# the cell; the displacement field undoes the wraps), or plot series.csv:
#   ./build/release/dssi run experiments/examples/periodic_cell.yaml -o out/periodic
name: periodic-demo
dt: 2.0e-5
duration: 0.6
search: {skin: 0.0006}
materials:
  soil: {density: 2650, k_n: 1.0e7, c_n: 300, k_t: 2.5e6, c_t: 100, mu_t: 0.3, mu_r: 0.1, rolling: epsd}
particles:
  - random: {material: soil, lower: [0, 0], upper: [0.2, 0.2], count: 300, diameter: [0.006, 0.01], seed: 1}
periodic:                 # axes given are periodic over [from, to)
  x: {from: 0, to: 0.2, stress: {ramp: {t0: 0, t1: 0.2, to: 2.0e4}}, max_strain_rate: 1}
  y: {from: 0, to: 0.2, stress: {ramp: {t0: 0, t1: 0.2, to: 2.0e4}}, max_strain_rate: 1}
  # or strain_rate: f(t) (1/s), or neither: the axis keeps its length
stop: {kinetic_energy_below: 1.0e-6, after: 0.3, without_rattlers: true}
vtk: {every: 0.05}
record:
  every: 0.005
  quantities: [kinetic_energy, kinetic_energy_rattlers, contacts, cell.lx, cell.ly, cell.sxx, cell.syy]
