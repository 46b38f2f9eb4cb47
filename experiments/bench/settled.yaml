# The benchmark bed (issue 5): the settled 10,000-disk bed of ../shared/reference/lammps
# (settled_10k.dump.gz, converted to settled_10k.csv), the contact law of its physics2d.in deck:
# k_n 1e6 N/m, k_t 2/7 k_n, mu 0.4, dt 1e-5 s, skin 0.002 m, 2500 kg/m^3 x 1 m. LAMMPS damps per
# unit effective mass (gamma_n = 1375.2 1/s); here c_n = gamma_n m_eff of two mean disks
# (0.098175 kg): 135.0 N s/m, c_t = c_n / 2. LAMMPS is periodic in x over a floor plane; here the
# bed stands on a floor of fixed 10 mm disks between two walls of them, set 0.5 mm clear of the
# periodic bed's outermost disks. tools/bench.py makes the
# variants (100,000 and 1,000,000 disks by tile_x; friction only; frictionless) from this file.
name: bench-settled
gravity: [0, -9.81]
dt: 1.0e-5
steps: 2000
search: {skin: 0.002}
materials:
  grain: {density: 2500, k_n: 1.0e6, c_n: 135.0, k_t: 285714.2857142857, c_t: 67.5, mu_t: 0.4,
          mu_r: 0.1, rolling: epsd}
  wall: {density: 2500, k_n: 1.0e6, c_n: 135.0, k_t: 285714.2857142857, c_t: 67.5, mu_t: 0.4,
         mu_r: 0.1, rolling: epsd}
particles:
  - row: {material: wall, group: floor, start: [0.005, -0.005], count: 125, radius: 0.005, fixed: true}
  - row: {material: wall, group: left, start: [-0.0105, 0.005], direction: [0, 1], count: 100, radius: 0.005, fixed: true}
  - row: {material: wall, group: right, start: [1.2605, 0.005], direction: [0, 1], count: 100, radius: 0.005, fixed: true}
  - disks: {material: grain, group: bed, file: settled_10k.csv}
record:
  every: 1.0e-3
  quantities: [kinetic_energy, contacts]
