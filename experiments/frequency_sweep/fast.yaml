# Fast variant of the frequency sweep (run in the test suite): a single disk on one contact
# spring, forced at fractions of the natural frequency measured by a prerequisite run.
#   dssi matrix run experiments/frequency_sweep/fast.yaml -o out/frequency_sweep_fast
# Each job records the analytic steady amplitude of a linear oscillator beside the measured one.
name: frequency-sweep-fast
scene: disk_forced.yaml
needs:
  fn: {scene: disk_free.yaml}
axes:
  ratio: {values: [0.5, 0.8, 1.0, 1.25, 2.0]}
derive:
  loads[0].fy.sine.frequency: {expr: "ratio * fn.natural_frequency_fft", name: frequency}
  analysis.steady_response.frequency: "scene.loads[0].fy.sine.frequency"
  # the window: 8 whole forcing periods after the transient
  analysis.steady_response.to: "0.6 + 8 / scene.loads[0].fy.sine.frequency"
  duration: "0.61 + 8 / scene.loads[0].fy.sine.frequency"
  # k = 1e4 N/m, m = 1 kg, zeta = 0.1, F0 = 1 N
  analysis.steady_response.analytic: "1e-4 / sqrt((1 - (scene.loads[0].fy.sine.frequency / 15.915494309189533)^2)^2 + (0.2 * scene.loads[0].fy.sine.frequency / 15.915494309189533)^2)"
tables:
  - {name: response, x: ratio, y: [frequency, steady_amplitude, steady_amplitude_analytic], peak: steady_amplitude}
