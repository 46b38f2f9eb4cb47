# Cost of contact search against the size ratio (issue 5): 4,000 disks rained into a square box,
# diameters uniform in [4 mm, ratio x 4 mm], the box sized for the same area fraction (45 %). The
# cells are as wide as the largest disk, so at a size ratio of 10 a cell holds up to ~100 small
# disks and every small disk checks 9 of them.
#   dssi matrix run experiments/bench/size_ratio.yaml -o out/size_ratio --jobs 1 --threads 1
name: bench-size-ratio
scene: size_ratio_scene.yaml
axes:
  ratio: {values: [1, 2, 3, 5, 10]}
derive:
  # side of the square: sqrt(N pi/4 E[d^2] / 0.45), E[d^2] = (a^2 + a b + b^2) / 3
  particles[1].random.diameter[1]: "0.004 * ratio"
  particles[1].random.upper[0]: {expr: "sqrt(4000 * 0.7853981633974483 * (0.004^2 * (1 + ratio + ratio^2) / 3) / 0.45)", name: side}
  particles[1].random.upper[1]: "scene.particles[1].random.upper[0]"
  particles[0].box.upper[0]: "scene.particles[1].random.upper[0] + 0.001"
  particles[0].box.upper[1]: "2 * scene.particles[1].random.upper[0]"
tables:
  - {name: cost, x: ratio, y: [search_time_s, forces_time_s, update_time_s, contact_list_builds]}
