# Prerequisite of the fast frequency sweep (fast.yaml): free vibration of one 1 kg disk on a
# single contact spring (k_n = 1e4 N/m, c_n = 20 N s/m: zeta = c / (2 sqrt(k m)) = 0.1) under
# gravity, started at half its static overlap. Undamped f = sqrt(k / m) / (2 pi) = 15.9155 Hz;
# the damped oscillation, which the FFT measures, is at f sqrt(1 - zeta^2) = 15.8357 Hz.
name: disk-free-vibration
gravity: [0, -9.81]
dt: 1.0e-4
duration: 1.0
materials:
  spring: {density: 1000, k_n: 1.0e4, c_n: 20.0}
particles:
  - disk: {material: spring, group: base, x: 0, y: 0, radius: 0.05, fixed: true}
  - disk: {material: spring, group: foundation, x: 0, y: 0.0995095, radius: 0.05, mass: 1.0}
record:
  every: 5.0e-4
  quantities: [group.foundation.uy]
analysis:
  natural_frequency: {quantity: group.foundation.uy, from: 0.0, to: 1.0, analytic: 15.8357}
