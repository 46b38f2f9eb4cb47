# The contact-search skin against cost (issue 5): the 10,000-disk benchmark bed, 2,000 steps, at
# skins from 0 (a new list every step, as the paper does) to 0.4 of the mean diameter. The skin
# changes which pairs are listed, never which touch, so every result must be the same.
#   dssi matrix run experiments/bench/skin.yaml -o out/bench_skin --jobs 1 --threads 1
name: bench-skin
scene: settled.yaml
set:
  record: {every: 0.002, quantities: [kinetic_energy, contacts]}
  analysis: {mean: {quantity: kinetic_energy, from: 0.018, to: 0.02, name: kinetic_energy_end}}
axes:
  skin: {path: search.skin, values: [0, 0.0005, 0.001, 0.002, 0.004]}
tables:
  - {name: skin, x: skin, y: [search_time_s, forces_time_s, update_time_s, contact_list_builds, kinetic_energy_end]}
