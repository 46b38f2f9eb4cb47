# The hexagonal counterpart of random.yaml: study 2's bonded lattice patch (elastic/
# hexagonal_fast.yaml, 0.24 m wide) with n = 10 to 141 disks a row (100 to 19,881 disks), whose
# nu and E must converge to the lattice formulas (nu = 0.2308, E = 1.3323e6 Pa) as 1/n. A
# lattice has no randomness, so there are no seeds. The disks shrink as 1/n in the same patch;
# the dashpots stay (their damping ratio grows as n, which keeps the patch's own modes as
# damped as at n = 24), and dt follows the damped critical step, 2 (sqrt(1 + z^2) - z) / w.
#   dssi matrix run experiments/poisson_convergence/hexagonal.yaml -o out/poisson_hexagonal
name: poisson-convergence-hexagonal
scene: ../elastic/hexagonal_fast.yaml
axes:
  n: {values: [10, 17, 32, 55, 100, 141]}
derive:
  particles[0].lattice.columns: n
  particles[0].lattice.radius: "0.12 / n"
  particles[0].lattice.spacing: "0.24 / n"
  particles[1].lattice.columns: n
  particles[1].lattice.rows: "n - 2"
  particles[1].lattice.radius: "0.12 / n"
  particles[1].lattice.spacing: "0.24 / n"
  particles[1].lattice.origin[1]: "0.24 / n * sqrt(3) / 2"
  particles[2].lattice.columns: n
  particles[2].lattice.radius: "0.12 / n"
  particles[2].lattice.spacing: "0.24 / n"
  particles[2].lattice.origin[1]: "(n - 1) * 0.24 / n * sqrt(3) / 2"
  # z0 = 0.3385 is the contact damping ratio at n = 24 (c_n = 300, m = 0.196 kg, k_n = 1e6)
  search.skin: "0.024 / n"   # 0.2 r, as in the base scene
  dt: "0.9 * 5.0e-5 * (24 / n) * (sqrt(1 + (0.3385 * n / 24)^2) - 0.3385 * n / 24) / (sqrt(1 + 0.3385^2) - 0.3385)"
tables:
  - name: convergence
    x: particles
    y: [poisson_ratio_affine, young_modulus_affine, poisson_ratio, young_modulus, poisson_ratio_analytic, young_modulus_analytic]
    stabilise: {y: poisson_ratio_affine, tolerance: 0.02}
