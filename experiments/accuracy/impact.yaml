# An elastic head-on impact of two equal disks (no damping, no gravity): all the kinetic energy
# must come back. What does not is the leapfrog's error, which shrinks as (w h)^2. Run at any dt
# by the matrix dt.yaml; alone: dssi run impact.yaml -o out/impact
name: elastic-impact
dt: 1.0e-5
duration: 0.004
materials:
  disk: {density: 2500, k_n: 1.0e6}
particles:
  - disk: {material: disk, group: left, x: -0.00525, y: 0, radius: 0.005, vx: 0.5}
  - disk: {material: disk, group: right, x: 0.00525, y: 0, radius: 0.005, vx: -0.5}
record:
  every: 1.0e-5
  quantities: [kinetic_energy]
analysis:
  # 1/2 m v^2 of both disks before: m = 2500 pi 0.005^2 = 0.19635 kg at 0.5 m/s
  mean: {quantity: kinetic_energy, from: 0.0035, to: 0.004, name: kinetic_energy_after, analytic: 0.04908738521234052}
