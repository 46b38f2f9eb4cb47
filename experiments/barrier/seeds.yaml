# Study 1 over packing seeds: the angle of repose of five random packings of the same grains
# (seeds 1-5, the scene's own among them), so that the paper's 21 deg is compared with a mean and
# a spread rather than one heap.
#   dssi matrix run experiments/barrier/seeds.yaml -o out/barrier_seeds --jobs 2 --threads 1
# tools/reproduce.py runs it (and seeds_fast.yaml with --fast).
name: barrier-seeds
scene: scene.yaml
set:
  vtk: null
axes:
  seed: {path: "particles[4].random.seed", values: [1, 2, 3, 4, 5]}
tables:
  - {name: repose, x: seed, y: [repose_angle, repose_left, repose_right]}
