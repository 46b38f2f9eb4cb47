# Study 1 (seed paper section 3.1, figs 3-4, Table 1): the barrier test after Li et al. 2005.
# Grains settle for 2 s in a box; then its floor rises at 0.01 m/s until t = 17 s, pushing the
# grains over the rim of the box's low right wall (the barrier). The grains left inside form a
# free surface from the left wall down to the rim, inclined at the angle of repose (paper: 21 deg).
# Choices in README.md.
#   dssi run experiments/barrier/scene.yaml -o out/barrier
name: barrier
gravity: [0, -9.81]
dt: 6.0e-5               # Table 1
duration: 17.0
search: {skin: 0.0008}
# grains that fall past the catch floor are frozen where they leave this box: one grain in free
# fall would otherwise trigger a contact search every step (it made the run 20 times slower)
domain: {lower: [-20, -0.3], upper: [20, 20]}   # only "below the catch floor" is gone for good
materials:
  domain:   {density: 2456, k_n: 1.02e6, k_t: 5.09e4, c_n: 173.4, c_t: 27.7, mu_t: 0.4, mu_r: 0.1, rolling: constant}
  boundary: {density: 1056, k_n: 6.5e7, k_t: 3.3e7, c_n: 1069, c_t: 1, mu_t: 0.4, mu_r: 0.1, rolling: constant}
  barrier:  {density: 1056, k_n: 6.5e7, k_t: 3.3e7, c_n: 1069, c_t: 1, mu_t: 0.4, mu_r: 0.1, rolling: constant}
pairs:
  # grains against the walls and the floor take the grains' (the compliant side's) parameters
  - {materials: [domain, boundary], k_n: 1.02e6, k_t: 5.09e4, c_n: 173.4, c_t: 27.7}
  - {materials: [domain, barrier], k_n: 1.02e6, k_t: 5.09e4, c_n: 173.4, c_t: 27.7}
particles:
  # the box: inner width 0.3 m (x from 0 to 0.3); left wall 0.5 m high, right wall (the barrier)
  # up to y = 0.15; walls of D_b = 2.5 mm fixed disks
  - row: {material: boundary, group: left_wall, start: [-0.00125, 0.00125], direction: [0, 1], count: 200,
          radius: 0.00125, fixed: true}
  - row: {material: barrier, group: barrier, start: [0.30125, 0.00125], direction: [0, 1], count: 60,
          radius: 0.00125, fixed: true}
  # the floor: D_b disks driven as one rigid piston (v_x = 0, omega = 0, v_y prescribed)
  - row: {material: boundary, group: floor, start: [0.00125, -0.00125], count: 120, radius: 0.00125}
  # a catch floor outside the box for the grains that spill over the barrier
  - row: {material: boundary, group: catch, start: [0.305, -0.25], count: 160, radius: 0.00125, fixed: true}
  # 1,150 grains settle to about 0.135 m, below the rim (a few may topple over it while settling)
  - random: {material: domain, group: grains, lower: [0.0005, 0.0005], upper: [0.2995, 0.24], count: 1150,
             diameter: [0.005, 0.007], seed: 5}
motion:
  - group: floor
    vx: 0
    omega: 0
    vy: {ramp: {t0: 2.0, t1: 2.01, to: 0.01}}   # at rest for the 2 s accommodation, then 0.01 m/s
record:
  every: 0.05
  quantities: [kinetic_energy, contacts, group.floor.uy, group.grains.height]
analysis:
  # the grains inside the box, heights above the barrier's rim (top disk centre 0.14875 + r)
  repose: {group: grains, bin_width: 0.012, base: 0.15, x_range: [0, 0.3], paper: 21}
vtk: {every: 0.5}
