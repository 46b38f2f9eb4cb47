# Fast variant of the parameter matrices (run in the test suite): the foundation's mass from 0.1
# to 10 times the column's in column.yaml. As in mass.yaml the frequency falls with the mass and
# never exceeds the column's own quarter-wave mode.
#   dssi matrix run experiments/rigid_foundation/parameters/column_fast.yaml -o out/parameters/column
name: foundation-column-fast
scene: column.yaml
axes:
  mass_factor: {values: [0.1, 0.3, 1, 3, 10]}
derive:
  particles[2].disk.mass: {expr: "12 * mass_factor", name: foundation_mass}
tables:
  - {name: mass, x: mass_factor, y: [natural_frequency_fft, natural_frequency_zero_crossings]}
