#!/bin/bash
# The friction kernel's trials (docs/performance.md, "Where the friction kernel's time goes").
# Builds REV, and REV with each patch of tools/friction_trials/, in a worktree of its own; says
# which keep the bits (the friction bed's series, kinetic energy to 17 digits, against REV's);
# then times each against REV on one thread with tools/ab.sh, REPS pairs each, and prints a table.
#
#   tools/friction_trials.sh REPS [REV [PATCH...]]     # all patches against HEAD: about 25 min
#                                                      # of building, then 2 x REPS runs a patch
# REPS 0 builds and checks the bits only; REUSE=1 times the builds already in WORK (so that the
# builds can run beside other work and the timing alone on a quiet machine).
# WORK (default /tmp/dssi_friction_trials): the worktree, the builds, the scene.
# SCENE (default: the 10,000-disk friction bed of tools/bench.py --scenes-only).
#
# A patch either keeps the bits (a candidate change: its ratio is what it would gain) or leaves a
# piece of the physics out (an attribution: another trajectory, so its time measures a different
# motion as well as the code it drops).
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 REPS [REV [PATCH...]]" >&2
  exit 2
fi
reps=$1
rev=${2:-HEAD}
shift $(($# < 2 ? $# : 2))
root=$(cd "$(dirname "$0")/.." && pwd)
work=${WORK:-/tmp/dssi_friction_trials}
if [ $# -gt 0 ]; then patches=("$@"); else patches=("$root"/tools/friction_trials/*.patch); fi
mkdir -p "$work/bin"
if [ -z "${SCENE:-}" ]; then
  python3 "$root/tools/bench.py" --scenes-only "$work/scenes" --sizes 10k --physics friction >/dev/null
  SCENE=$work/scenes/10k_friction.yaml
fi
names=()
for p in "${patches[@]}"; do names+=("$(basename "$p" .patch)"); done

if [ "${REUSE:-0}" != 1 ]; then
  tree=$work/tree
  sha=$(git -C "$root" rev-parse "$rev")
  [ -d "$tree" ] || git -C "$root" worktree add -q --detach "$tree" "$sha"
  git -C "$tree" checkout -q . && git -C "$tree" checkout -q --detach "$sha"
  (cd "$tree" && cmake --preset release >"$work/configure.log" 2>&1) || { tail -20 "$work/configure.log"; exit 1; }
  build() {  # $1: the name of the build in $work/bin
    if ! cmake --build "$tree/build/release" -j"$(nproc)" --target dssi >"$work/build.log" 2>&1; then
      tail -20 "$work/build.log"
      git -C "$tree" checkout -q .
      exit 1
    fi
    cp "$tree/build/release/dssi" "$work/bin/$1"
  }
  echo "building $rev ($sha) and ${#patches[@]} trials in $work" >&2
  build base
  for k in "${!patches[@]}"; do
    git -C "$tree" checkout -q .
    if ! git -C "$tree" apply "${patches[$k]}"; then
      echo "${names[$k]}: does not apply at $rev, skipped" >&2
      rm -f "$work/bin/${names[$k]}"
      continue
    fi
    build "${names[$k]}"
  done
  git -C "$tree" checkout -q .
fi

series() {  # $1: build name -> the md5 of its series on SCENE
  "$work/bin/$1" run "$SCENE" -o "$work/run_$1" -t 1 --fixed-threads >/dev/null 2>&1
  md5sum <"$work/run_$1/series.csv" | cut -c1-32
}
base_sum=$(series base)
declare -A bits
for name in "${names[@]}"; do
  [ -x "$work/bin/$name" ] || continue
  if [ "$(series "$name")" = "$base_sum" ]; then bits[$name]="same bits"; else bits[$name]="other trajectory"; fi
  echo "$name: ${bits[$name]}" >&2
done
[ "$reps" -gt 0 ] || exit 0

echo "| trial | bits | forces, us a step (base -> trial) | whole step (trial / base) |"
echo "|---|---|---|---|"
for name in "${names[@]}"; do
  [ -x "$work/bin/$name" ] || continue
  out=$(ARGS="-t 1 --fixed-threads" "$root/tools/ab.sh" "$work/bin/base" "$work/bin/$name" "$SCENE" 1 "$reps" 2>&1)
  fa=$(sed -n 's/^median phases A: .*forces \([0-9]*\) us.*/\1/p' <<<"$out")
  fb=$(sed -n 's/^median phases B: .*forces \([0-9]*\) us.*/\1/p' <<<"$out")
  ratio=$(sed -n 's/.*B \/ A = \([0-9.]*\)$/\1/p' <<<"$out")
  echo "| $name | ${bits[$name]} | $fa -> $fb | ${ratio}x |"
done
