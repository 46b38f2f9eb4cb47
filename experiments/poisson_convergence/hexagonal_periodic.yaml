# The periodic counterpart of hexagonal.yaml: study 2's bonded lattice in a cell periodic on both
# axes (elastic/hexagonal_periodic.yaml), n x n disks for n = 6 to 140 in the same 0.24 m cell
# (36 to 19,600 disks). With no surface layer, nu and E must equal the lattice formulas at every
# size (issue 12's target: within 0.5 %); the patch of hexagonal.yaml converges to them as 1/n.
# dt follows the damped critical step as in hexagonal.yaml.
#   dssi matrix run experiments/poisson_convergence/hexagonal_periodic.yaml -o out/poisson_hexagonal_periodic
name: poisson-convergence-hexagonal-periodic
scene: ../elastic/hexagonal_periodic.yaml
axes:
  n: {values: [6, 12, 24, 48, 96, 140]}
derive:
  particles[0].lattice.columns: n
  particles[0].lattice.rows: n
  particles[0].lattice.radius: "0.12 / n"
  particles[0].lattice.spacing: "0.24 / n"
  particles[0].lattice.origin[0]: "0.06 / n"
  particles[0].lattice.origin[1]: "0.12 / n * sqrt(3) / 2"
  search.skin: "0.024 / n"   # 0.2 r, as in the base scene
  dt: "0.9 * 5.0e-5 * (24 / n) * (sqrt(1 + (0.3385 * n / 24)^2) - 0.3385 * n / 24) / (sqrt(1 + 0.3385^2) - 0.3385)"
tables:
  - name: convergence
    x: particles
    y: [poisson_ratio, young_modulus, poisson_ratio_analytic, young_modulus_analytic]
