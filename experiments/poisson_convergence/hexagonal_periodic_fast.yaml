# The fast variant of hexagonal_periodic.yaml (tools/reproduce.py --fast, and CI): n = 6, 12, 24.
name: poisson-convergence-hexagonal-periodic-fast
scene: ../elastic/hexagonal_periodic.yaml
axes:
  n: {values: [6, 12, 24]}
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
