# The natural frequency of study 4's fast variant (one disk on one contact spring, 15.9155 Hz)
# against dt as a fraction of the critical step; see dt.yaml.
#   dssi matrix run experiments/accuracy/dt_frequency.yaml -o out/accuracy_dt_frequency
name: accuracy-dt-frequency
scene: ../natural_frequency/single_disk.yaml
set:
  dt: null
axes:
  fraction: {path: accuracy, values: [0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9]}
tables:
  - {name: frequency, x: fraction, y: [natural_frequency_zero_crossings, natural_frequency_fft, natural_frequency_fft_analytic, steps]}
