# The fast variant of seeds.yaml (tools/reproduce.py --fast, and CI): the same chain on a bed of
# 1,000 grains in a box 0.3 m wide (about 0.17 m deep), the foundation centred on it. Its
# numbers are its own (a shallower layer vibrates faster); they are compared with this
# variant's recorded mean and spread, not with the full study's.
name: small-excitation-seeds-fast
scene: scene.yaml
needs:
  bed:
    scene: ../soil_bed/table3_bed.yaml
    set:
      particles[0].box.upper: [0.3, 0.4]
      particles[1].random.upper: [0.2995, 0.3]
      particles[1].random.count: 1000
    derive:
      particles[1].random.seed: seed
set:
  vtk: null
  particles[1].lattice.origin[0]: 0.105
axes:
  seed: {values: [1, 2, 3, 4, 5]}
derive:
  particles[0].state.file: bed.state
tables:
  - {name: steady, x: seed, y: [steady_frequency, steady_amplitude, steady_phase]}
