#!/usr/bin/env bash
# The main job on its built-in default: installs what is missing, builds, starts a server on a free
# loopback port, generates the synthetic drive, replays it through the server, and writes
#   out/results.jsonl   one PerceptionResult per frame (docs/results_format.md)
#   out/tracks.mot.txt  the tracks in MOTChallenge format
#   out/hud.mp4         the HUD video
#   out/tracking.json   tracking accuracy against the drive's ground truth
# Options (environment): PRESET (free-flow), SEED (1), DURATION [s] (20), OUT (out).
# VIDEO=clip.mp4 runs your own dashcam video (.mp4/.avi) instead of the synthetic drive (no ground
# truth, so no tracking.json); SPEED [m/s] gives its ego speed if known, CAMERA a calibration file.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${PRESET:-free-flow}
seed=${SEED:-1}
duration=${DURATION:-20}
out=${OUT:-out}

./scripts/install-deps.sh
echo "demo: building (first build takes a few minutes)"
./scripts/build.sh
bin=build/bin
mkdir -p "$out"

log="$out/server.log"
"$bin/surround-server" --listen 127.0.0.1:0 >"$out/server.stdout" 2>"$log" &
server_pid=$!
trap 'kill "$server_pid" 2>/dev/null || true' EXIT
address=""
for _ in $(seq 1 100); do
  address=$(sed -n 's/^listening on //p' "$out/server.stdout" | head -n 1)
  [[ -n "$address" ]] && break
  kill -0 "$server_pid" 2>/dev/null || { echo "demo: the server failed to start:" >&2; cat "$log" >&2; exit 1; }
  sleep 0.1
done
[[ -n "$address" ]] || { echo "demo: the server did not report its address" >&2; exit 1; }
echo "demo: server listening on $address"

rm -rf "$out/drive"
if [[ -n "${VIDEO:-}" ]]; then
  echo "demo: importing $VIDEO as a drive"
  import=(--video "$VIDEO" --out "$out/drive")
  [[ -n "${SPEED:-}" ]] && import+=(--speed "$SPEED")
  [[ -n "${CAMERA:-}" ]] && import+=(--camera "$CAMERA")
  "$bin/surround-import-video" "${import[@]}"
else
  echo "demo: generating the synthetic drive ($preset, seed $seed, $duration s)"
  "$bin/surround-sim" --preset "$preset" --seed "$seed" --duration "$duration" --out "$out/drive"
fi

echo "demo: replaying it through the server"
"$bin/surround-replay" --server "$address" --drive "$out/drive" --out "$out/results.jsonl" \
  --mot-out "$out/tracks.mot.txt" --session-id demo

echo "demo: rendering the HUD"
if [[ -n "${VIDEO:-}" ]]; then
  rm -f "$out/tracking.json"
  "$bin/surround-hud" --results "$out/results.jsonl" --drive "$out/drive" --out "$out/hud.mp4"
else
  "$bin/surround-hud" --results "$out/results.jsonl" --drive "$out/drive" --out "$out/hud.mp4" --truth
  "$bin/surround-eval-tracking" --results "$out/results.jsonl" --drive "$out/drive" --out "$out/tracking.json"
fi

kill -TERM "$server_pid"
wait "$server_pid" || true
trap - EXIT
echo
echo "demo: done. Results:"
echo "  $out/results.jsonl   per-frame results (JSON lines)"
echo "  $out/tracks.mot.txt  tracks (MOTChallenge)"
echo "  $out/hud.mp4         HUD video"
[[ -z "${VIDEO:-}" ]] && echo "  $out/tracking.json   tracking accuracy vs ground truth"
true
