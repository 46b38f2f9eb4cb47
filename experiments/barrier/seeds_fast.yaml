# The fast variant of seeds.yaml (tools/reproduce.py --fast, and CI): the floor rises three times
# faster (0.03 m/s for 5 s, the same 0.15 m), so a run is 7 s instead of 17 s. A faster piston is
# a less quasi-static test: the angle is this variant's own, compared with its recorded mean and
# spread.
name: barrier-seeds-fast
scene: scene.yaml
set:
  vtk: null
  duration: 7.0
  motion[0].vy.ramp.to: 0.03
axes:
  seed: {path: "particles[4].random.seed", values: [1, 2, 3, 4, 5]}
tables:
  - {name: repose, x: seed, y: [repose_angle, repose_left, repose_right]}
