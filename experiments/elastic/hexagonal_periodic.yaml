# Study 2's bonded hexagonal lattice (elastic/hexagonal_fast.yaml: k_t / k_n = 0.25) in a cell
# periodic on both axes instead of a patch with free sides: 24 x 24 disks, the cell 0.24 m wide.
# Its servo holds sigma_xx at 0 and raises sigma_yy to 1 kPa (ramped over 0.05 s, then held
# while the dashpots settle it; a strain of 7.5e-4, whose nonlinearity moves E and nu by about as
# much): a uniaxial stress, as on the patch, but with no surface layer,
# so E and nu must be the lattice's (verification note 5) at any size: nu_2D = 0.2308,
# E_2D = 1.3323e6 Pa.
name: elastic-hexagonal-periodic
# A lattice barely moves, so one contact list serves the run: the skin is 0.2 r.
search: {skin: 0.001}
dt: 5.0e-5
duration: 0.15
materials:
  lattice: {density: 2500, k_n: 1.0e6, c_n: 300, k_t: 2.5e5, c_t: 150, mu_t: 0.5, bonded: true}
particles:
  - lattice: {material: lattice, group: sample, kind: hexagonal, origin: [0.0025, 0.0043301270189221932],
              columns: 24, rows: 24, radius: 0.005, spacing: 0.01}
periodic:
  x: {from: 0, to: 0.24, stress: 0, max_strain_rate: 1}
  y: {from: 0, to: 0.20784609690826528, stress: {ramp: {t0: 0, t1: 0.05, to: 1000}}, max_strain_rate: 1}
record:
  every: 1.0e-3
  quantities: [kinetic_energy, bonds, cell.ex, cell.ey, cell.sxx, cell.syy]
analysis:
  elastic_cell: {initial_time: 0.0, sample: sample, compare: hexagonal}
