# The fast frequency sweep's job (fast.yaml sets the frequency): the disk of disk_free.yaml,
# resting at its static overlap m g / k = 9.81e-4 m, driven by F0 sin(2 pi f t) with F0 = 1 N.
# At resonance the amplitude F0 / (2 zeta k) = 5e-4 m stays below the static overlap, so the
# contact never opens and the disk is a linear damped oscillator: the steady amplitude is
#   X = (F0 / k) / sqrt((1 - r^2)^2 + (2 zeta r)^2),  r = f / f_n.
# The transient of the sudden start decays as exp(-zeta w_n t): e^-6 = 0.25 % by t = 0.6 s, when
# the analysis window opens.
name: disk-forced
gravity: [0, -9.81]
dt: 1.0e-4
duration: 1.6
materials:
  spring: {density: 1000, k_n: 1.0e4, c_n: 20.0}
particles:
  - disk: {material: spring, group: base, x: 0, y: 0, radius: 0.05, fixed: true}
  - disk: {material: spring, group: foundation, x: 0, y: 0.099019, radius: 0.05, mass: 1.0}
loads:
  - {group: foundation, fy: {sine: {amplitude: 1.0, frequency: 10.0, start: 0.0}}}
record:
  every: 2.5e-4
  quantities: [group.foundation.uy]
analysis:
  steady_response: {quantity: group.foundation.uy, frequency: 10.0, from: 0.6, to: 1.6}
