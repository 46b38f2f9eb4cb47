# The fast variant of matrix.yaml (tools/reproduce.py --fast, and CI): five frequencies around
# resonance on three beds of 1,000 grains in a box 0.3 m wide, the foundation centred on it.
# Compared with this variant's own recorded mean and spread.
name: frequency-sweep-fast
scene: ../small_excitation/scene.yaml
needs:
  bed:
    scene: ../soil_bed/table3_bed.yaml
    set:
      particles[0].box.upper: [0.3, 0.4]
      particles[1].random.upper: [0.2995, 0.3]
      particles[1].random.count: 1000
    derive:
      particles[1].random.seed: seed
  fn:
    scene: ../rigid_foundation/scene.yaml
    set:
      vtk: null
      particles[1].lattice.origin[0]: 0.105
      analysis.settlement: null
      materials.soil.rolling: epsd
      materials.boundary.rolling: epsd
      materials.foundation.rolling: epsd
    derive:
      particles[0].state.file: bed.state
set:
  particles[1].lattice.origin[0]: 0.105
axes:
  ratio: {values: [0.5, 0.85, 1.0, 1.15, 2.0]}
  seed: {values: [1, 2, 3]}
derive:
  particles[0].state.file: bed.state
  loads[0].fy[1].sine.frequency: {expr: "ratio * fn.natural_frequency_fft", name: frequency}
  analysis.steady_response.frequency: "scene.loads[0].fy[1].sine.frequency"
  analysis.steady_response.to: "1.5 + max(2, 4 / scene.loads[0].fy[1].sine.frequency)"
  duration: "1.51 + max(2, 4 / scene.loads[0].fy[1].sine.frequency)"
tables:
  - {name: response, x: ratio, y: [frequency, steady_amplitude, steady_frequency], peak: steady_amplitude}
