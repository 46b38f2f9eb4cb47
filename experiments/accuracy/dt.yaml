# Speed against accuracy: dt as a fraction of the critical step (the `accuracy:` key; presets
# fast = 0.7, balanced = 0.35, accurate = 0.1), for an elastic impact (energy returned) and a
# disk on a spring (natural frequency against sqrt(k / m) / (2 pi)). Steps, hence cost, go as
# 1 / fraction; errors as fraction^2.
#   dssi matrix run experiments/accuracy/dt.yaml -o out/accuracy_dt
name: accuracy-dt
scene: impact.yaml
set:
  dt: null
axes:
  fraction: {path: accuracy, values: [0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9]}
tables:
  - {name: impact, x: fraction, y: [kinetic_energy_after, kinetic_energy_after_analytic, steps]}
