#!/usr/bin/env bash
# Does spatial order pay, and does the stored order of a bed still matter with it? Runs, with
# `search.order` input and spatial (engine/spatial_order.hpp), alternating every variant within
# each repetition so that machine noise hits them alike:
#   - the benchmark bed of tools/bench.py (the shared settled 10,000 disks, stored in spatial
#     order), full physics and frictionless, as stored and with its rows shuffled;
#   - the Table 2 and Table 3 beds of the studies (experiments/soil_bed, made by the random:
#     generator, stored in placement order), their first 3,000 steps.
# Prints the median particle-steps per second (stepping time) of each, the share of listed
# pairs that cross force-pass blocks, and the ratios.
#   tools/bench_order.sh [repeats=5] [threads=2]      # DSSI=path/to/dssi to use another build
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
threads=${2:-2}
dssi=${DSSI:-./build/release/dssi}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 tools/bench.py --scenes-only "$work/bench" --sizes 10k >/dev/null
python3 - "$work" <<'PY'
import random, sys, pathlib
w = pathlib.Path(sys.argv[1])
lines = pathlib.Path("experiments/bench/settled_10k.csv").read_text().splitlines()
rows = lines[1:]
random.Random(1).shuffle(rows)
(w / "shuffled_10k.csv").write_text("\n".join([lines[0]] + rows) + "\n")
for physics in ("full", "frictionless"):
    text = (w / "bench" / f"10k_{physics}.yaml").read_text()
    for stored in ("stored", "shuffled"):
        t = text if stored == "stored" else text.replace(str(pathlib.Path("experiments/bench/settled_10k.csv").resolve()),
                                                         str(w / "shuffled_10k.csv"))
        assert stored == "stored" or t != text
        for order in ("input", "spatial"):
            (w / f"bench_{physics}_{stored}_{order}.yaml").write_text(
                t.replace("search: {skin: 0.002}", f"search: {{skin: 0.002, order: {order}}}"))
for bed in ("table2", "table3"):
    text = pathlib.Path(f"experiments/soil_bed/{bed}_bed.yaml").read_text()
    text = text.replace("duration: 3.0", "steps: 3000").replace("save_state: true", "save_state: false")
    for order in ("input", "spatial"):
        t = text.replace("search: {skin: 0.0006}", f"search: {{skin: 0.0006, order: {order}}}")
        assert t != text
        (w / f"{bed}_generated_{order}.yaml").write_text(t)
PY
variants=$(cd "$work" && ls bench_*.yaml table*.yaml | sed 's/\.yaml$//')
for r in $(seq 1 "$reps"); do
  for v in $variants; do
    "$dssi" run "$work/$v.yaml" -o "$work/out" -t "$threads" --fixed-threads >/dev/null 2>&1
    python3 -c "
import json; s = json.load(open('$work/out/summary.json'))
print('$v', s['particle_steps_per_second'], s['cross_block_pairs'] / max(s['listed_pairs'], 1))" >>"$work/rates"
  done
done
python3 - "$work/rates" "$threads" <<'PY'
import statistics, sys
rates, cross = {}, {}
for line in open(sys.argv[1]):
    v, rate, c = line.split()
    rates.setdefault(v, []).append(float(rate))
    cross[v] = float(c)
med = {k: statistics.median(x) for k, x in rates.items()}
print(f"threads={sys.argv[2]}, runs per variant={len(next(iter(rates.values())))}; median M particle-steps/s, pairs crossing blocks")
for v in sorted(med):
    print(f"  {v:34s} {med[v] / 1e6:7.2f}   {100 * cross[v]:5.1f} %")
print("ratios")
for physics in ("full", "frictionless"):
    ref = med[f"bench_{physics}_stored_input"]
    for v in ("stored_spatial", "shuffled_input", "shuffled_spatial"):
        print(f"  bench {physics:13s} {v:17s} / stored input   {med[f'bench_{physics}_{v}'] / ref:.2f}x")
for bed in ("table2", "table3"):
    print(f"  {bed} generated       spatial / input          {med[f'{bed}_generated_spatial'] / med[f'{bed}_generated_input']:.2f}x")
PY
