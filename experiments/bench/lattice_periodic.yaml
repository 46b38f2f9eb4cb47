# Benchmark of the periodic cell's cost (tools/bench_periodic.sh), the preparation: 20,000 disks
# of the bench bed's soil in a hexagonal lattice of touching disks, drifting at 0.2 m/s (so that
# disks wrap across the seams), squeezed to 2 kPa by the servo of a cell periodic on both axes,
# and saved. The script then runs three variants from the saved state for 2,000 steps each: the
# lattice with free edges (the open kernels), the cell held at its size, and the cell under its
# servo; all three have the same three contacts per disk.
name: bench-lattice-periodic
dt: 1.0e-5
steps: 2000
search: {skin: 0.002}
save_state: true
materials:
  soil: {density: 2500, k_n: 1.0e6, c_n: 50, k_t: 2.857e5, c_t: 25, mu_t: 0.4, mu_r: 0.1, rolling: constant}
particles:
  - lattice: {material: soil, group: bed, kind: hexagonal, origin: [0.0025, 0.004330127018922193], columns: 200,
              rows: 100, radius: 0.005, spacing: 0.01, vx: 0.2}
periodic:
  x: {from: 0, to: 2.0, stress: 2.0e3, max_strain_rate: 0.5}
  y: {from: 0, to: 0.8660254037844386, stress: 2.0e3, max_strain_rate: 0.5}
record: {every: 0.01, quantities: [kinetic_energy, contacts, cell.sxx]}
