#!/usr/bin/env bash
# Tracking accuracy on the synthetic presets: generates each drive, replays it through a server on
# a free loopback port, scores the tracks against the ground truth and prints a Markdown table.
# Usage: scripts/measure-tracking.sh [SEEDS (1 2 3)] [DURATION s (60)]; needs a build in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-"1 2 3"}
duration=${2:-60}
bin=build/bin
work=$(mktemp -d)
"$bin/surround-server" --listen 127.0.0.1:0 >"$work/server.out" 2>/dev/null &
pid=$!
trap 'kill $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 100); do
  address=$(sed -n 's/^listening on //p' "$work/server.out")
  [[ -n "$address" ]] && break
  sleep 0.1
done
echo "| preset | seeds | frames | position RMSE [m] | MOTP [m] | MOTA | recall | precision | ID switches | fragmentations |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for preset in free-flow dense merge urban; do
  for seed in $seeds; do
    "$bin/surround-sim" --preset "$preset" --seed "$seed" --duration "$duration" --no-camera --out "$work/$preset-$seed" 2>/dev/null >/dev/null
    "$bin/surround-replay" --server "$address" --drive "$work/$preset-$seed" --out "$work/$preset-$seed.jsonl" --quiet
    "$bin/surround-eval-tracking" --results "$work/$preset-$seed.jsonl" --drive "$work/$preset-$seed" \
      --out "$work/$preset-$seed.json" >/dev/null
  done
  python3 - "$preset" "$seeds" "$work" <<'PY'
import json, sys
preset, seeds, work = sys.argv[1], sys.argv[2].split(), sys.argv[3]
ms = [json.load(open(f"{work}/{preset}-{s}.json")) for s in seeds]
matches = sum(m["matches"] for m in ms)
rmse = (sum(m["position_rmse_m"] ** 2 * m["matches"] for m in ms) / matches) ** 0.5
motp = sum(m["motp_m"] * m["matches"] for m in ms) / matches
gt = sum(m["ground_truth_count"] for m in ms)
miss = sum(m["misses"] for m in ms); fp = sum(m["false_positives"] for m in ms)
ids = sum(m["identity_switches"] for m in ms); frag = sum(m["fragmentations"] for m in ms)
mota = 1 - (miss + fp + ids) / gt
print(f"| {preset} | {' '.join(seeds)} | {sum(m['frames'] for m in ms)} | {rmse:.3f} | {motp:.3f} | {mota:.3f} | "
      f"{matches / gt:.3f} | {matches / (matches + fp):.3f} | {ids} | {frag} |")
PY
done
