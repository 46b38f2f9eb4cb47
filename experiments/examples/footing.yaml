# A small soil-structure scene: a polydisperse soil bed settles under gravity in a box of fixed
# boundary disks, while a bonded strip footing resting on it is loaded by a ramp to 400 N
# (per 1 m of thickness) and held. 1,850 disks, 30,000 steps: a few seconds on 2 cores. No disk
# starts inside another (the lattice clears the box's disks, the footing the lattice's top row).
name: footing-demo
thickness: 1.0            # m; masses are density * pi r^2 * thickness
gravity: [0, -9.81]       # m/s^2
dt: 2.0e-5                # s (the critical step is printed in the log and summary.json)
duration: 0.6             # s
search:
  skin: 0.0008            # m: contact list rebuilt after a particle moved skin/2

materials:
  soil:   {density: 2650, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: constant}
  wall:   {density: 2650, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4, mu_r: 0.1}
  footing: {density: 2650, k_n: 2.0e7, c_n: 200, k_t: 5.0e6, c_t: 50, mu_t: 0.4, mu_r: 0.1, bonded: true}

pairs:                    # footing-soil contacts: soil stiffness, compression-only
  - materials: [footing, soil]
    k_n: 1.0e6
    k_t: 2.5e5
    c_n: 30
    c_t: 10
    bonded: false

particles:
  - box:     {material: wall, group: walls, lower: [0, 0], upper: [0.52, 0.4], radius: 0.00125}
  - lattice: {material: soil, group: soil, kind: hexagonal, origin: [0.0075, 0.0075],
              columns: 59, rows: 22, radius: 0.0042, spacing: 0.0086, radius_jitter: 0.2, seed: 7}
  - lattice: {material: footing, group: footing, kind: rectangular, origin: [0.2215, 0.1735],
              columns: 10, rows: 2, radius: 0.004, spacing: 0.008}

loads:
  - group: footing
    fy: {ramp: {t0: 0.3, t1: 0.4, to: -400}}   # N, total on the footing

record:
  every: 0.002            # s
  quantities: [kinetic_energy, contacts, bonds, group.footing.uy, group.footing.fy, group.soil.uy]
vtk: {every: 0.05, contacts: true}
