# Fast variant of study 4: one foundation disk of 1 kg on a single contact spring of
# k_n = 1e4 N/m (a fixed disk below it), under gravity. It starts with half its static overlap,
# so it oscillates about the static position with amplitude m g / (2 k_n) and stays in
# compression throughout. Expected: f = sqrt(k_n / m) / (2 pi) = 15.9155 Hz (verification note 7;
# the leapfrog shift (omega dt)^2 / 24 = 4e-6 and the damping shift zeta^2 / 2 = 5e-5 are
# negligible here).
name: single-disk-on-spring
gravity: [0, -9.81]
dt: 1.0e-4
duration: 2.0
materials:
  # C_n for zeta = 0.01 on m_eff = 1 kg: 2 * 0.01 * sqrt(1e4 * 1) = 2
  spring: {density: 1000, k_n: 1.0e4, c_n: 2.0}
particles:
  - disk: {material: spring, group: base, x: 0, y: 0, radius: 0.05, fixed: true}
  # top of the base at y = 0.05; disk of radius 0.05 centred at 0.1 - overlap, overlap =
  # m g / (2 k_n) = 4.905e-4 m
  - disk: {material: spring, group: foundation, x: 0, y: 0.0995095, radius: 0.05, mass: 1.0}
record:
  every: 1.0e-3
  quantities: [group.foundation.uy]
analysis:
  natural_frequency: {quantity: group.foundation.uy, from: 0.0, to: 2.0, analytic: 15.9155}
