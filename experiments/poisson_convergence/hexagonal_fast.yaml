# The fast variant of hexagonal.yaml (tools/reproduce.py --fast, and CI): the three smallest
# patches (100, 289 and 1,024 disks). A lattice has no randomness: one realisation each.
name: poisson-convergence-hexagonal-fast
scene: ../elastic/hexagonal_fast.yaml
axes:
  n: {values: [10, 17, 32]}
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
  search.skin: "0.024 / n"   # 0.2 r, as in the base scene
  dt: "0.9 * 5.0e-5 * (24 / n) * (sqrt(1 + (0.3385 * n / 24)^2) - 0.3385 * n / 24) / (sqrt(1 + 0.3385^2) - 0.3385)"
tables:
  - name: convergence
    x: particles
    y: [poisson_ratio_affine, young_modulus_affine, poisson_ratio, young_modulus, poisson_ratio_analytic, young_modulus_analytic]
