# Frequency sweep of the rigid foundation of study 4 (Table 3 soil bed, 1650 N service load):
# a small sinusoid (34 N, as study 6) at 0.1 to 3 times the natural frequency that a
# prerequisite run of study 4 measures on the same bed. Reports the steady amplitude against
# the excitation frequency and its resonance peak.
#   dssi matrix run experiments/frequency_sweep/matrix.yaml -o out/frequency_sweep
# The bed settles once (prerequisite `bed`), f_n is measured once (prerequisite `fn`), and every
# job starts from the same bed.
name: frequency-sweep
scene: ../small_excitation/scene.yaml
needs:
  bed:
    scene: ../soil_bed/table3_bed.yaml
    derive:
      particles[1].random.seed: seed
  fn:
    scene: ../rigid_foundation/scene.yaml
    set:
      vtk: null              # no VTK frames
      # the swept scene's rolling model (study 6: EPSD), so that f_n is that of the same system
      materials.soil.rolling: epsd
      materials.boundary.rolling: epsd
      materials.foundation.rolling: epsd
    derive:
      particles[0].state.file: bed.state
axes:
  ratio: {values: [0.1, 0.2, 0.3, 0.5, 0.7, 0.85, 1.0, 1.15, 1.3, 1.5, 2.0, 3.0]}
  seed: {values: [1, 2, 3]}            # three beds (settled from three random packings)
derive:
  particles[0].state.file: bed.state
  loads[0].fy[1].sine.frequency: {expr: "ratio * fn.natural_frequency_fft", name: frequency}
  analysis.steady_response.frequency: "scene.loads[0].fy[1].sine.frequency"
  # the sine starts at 0.4 s; the window opens at 1.5 s and spans 4 forcing periods, at least 2 s
  analysis.steady_response.to: "1.5 + max(2, 4 / scene.loads[0].fy[1].sine.frequency)"
  duration: "1.51 + max(2, 4 / scene.loads[0].fy[1].sine.frequency)"
tables:
  - {name: response, x: ratio, y: [frequency, steady_amplitude, steady_frequency], peak: steady_amplitude}
