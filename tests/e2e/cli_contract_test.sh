#!/usr/bin/env bash
# The command-line contract of the Surround tools, checked against the built binaries:
# a drive generated, replayed through a server, watched live by two HUDs, rendered offline,
# and every tool refusing bad arguments with a one-line error and a non-zero exit.
set -uo pipefail
bin=${1:?usage: cli_contract_test.sh BUILD_BIN_DIR}
work=$(mktemp -d)
server_pid=""
cleanup() { [[ -n "$server_pid" ]] && kill "$server_pid" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
failures=0
passes=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}
# expect_error NAME PATTERN CMD...: non-zero exit and a one-line stderr matching PATTERN
expect_error() {
  local name=$1 pattern=$2; shift 2
  local err
  err=$("$@" 2>&1 >/dev/null)
  local rc=$?
  if [[ $rc -eq 0 ]]; then echo "FAIL: $name: exit 0"; failures=$((failures + 1)); return; fi
  if [[ $(printf '%s\n' "$err" | wc -l) -ne 1 ]]; then echo "FAIL: $name: not one line: $err"; failures=$((failures + 1)); return; fi
  if ! grep -qE -- "$pattern" <<<"$err"; then echo "FAIL: $name: '$err' lacks /$pattern/"; failures=$((failures + 1)); return; fi
  passes=$((passes + 1))
}

# --help everywhere
for tool in surround-server surround-sim surround-replay surround-hud surround-eval-tracking; do
  check "$tool --help" "$bin/$tool" --help >/dev/null
done
check "server --help lists --listen" grep -q -- "--listen" <("$bin/surround-server" --help)

# bad arguments
expect_error "server unknown flag" "unknown option" "$bin/surround-server" --bogus
expect_error "server bad threads" "--threads" "$bin/surround-server" --threads 0
expect_error "sim unknown preset" "free-flow" "$bin/surround-sim" --preset nope --seed 1 --duration 1 --out "$work/x"
expect_error "sim bad duration" "duration" "$bin/surround-sim" --preset free-flow --seed 1 --duration -3 --out "$work/x"
expect_error "replay missing drive" "--drive" "$bin/surround-replay" --server 127.0.0.1:1 --out "$work/r.jsonl"
expect_error "replay unreadable drive" "drive" "$bin/surround-replay" --server 127.0.0.1:1 --drive "$work/none" --out "$work/r.jsonl"
expect_error "hud no mode" "either" "$bin/surround-hud" --out "$work/h.mp4"
expect_error "eval missing results" "results" "$bin/surround-eval-tracking" --drive "$work/none"

# a drive
check "sim writes a drive" "$bin/surround-sim" --preset urban --seed 4 --duration 3 --out "$work/drive" 2>/dev/null
check "drive has drive.json" test -s "$work/drive/drive.json"
expect_error "sim refuses to overwrite" "drive" "$bin/surround-sim" --preset urban --seed 4 --duration 3 --out "$work/drive"
expect_error "replay unreachable server" "cannot reach" "$bin/surround-replay" --server 127.0.0.1:1 --drive "$work/drive" \
  --out "$work/r.jsonl" --connect-timeout 1

# a server on a free port
"$bin/surround-server" --listen 127.0.0.1:0 >"$work/server.out" 2>"$work/server.err" &
server_pid=$!
address=""
for _ in $(seq 1 100); do
  address=$(sed -n 's/^listening on //p' "$work/server.out" | head -n 1)
  [[ -n "$address" ]] && break
  sleep 0.1
done
check "server prints listening on HOST:PORT" grep -qE '^127\.0\.0\.1:[0-9]+$' <<<"$address"

# two HUDs watch one live session while it is replayed at the recorded rate
"$bin/surround-hud" --server "$address" --session cli --wait 20 --out "$work/live1.mp4" --quiet &
hud1=$!
"$bin/surround-hud" --server "$address" --session cli --wait 20 --out "$work/live2.mp4" --quiet &
hud2=$!
check "replay exits 0" "$bin/surround-replay" --server "$address" --drive "$work/drive" --out "$work/results.jsonl" \
  --mot-out "$work/tracks.txt" --session-id cli --rate recorded --quiet
frames=$(wc -l <"$work/drive/camera/frames.jsonl")
check "one result line per frame" test "$(wc -l <"$work/results.jsonl")" -eq "$frames"
check "MOTChallenge file written" test -s "$work/tracks.txt"
check "MOT lines have 10 columns" awk -F, 'NF != 10 { exit 1 }' "$work/tracks.txt"
check "hud 1 exits 0" wait "$hud1"
check "hud 2 exits 0" wait "$hud2"
check "hud 1 wrote a video" test -s "$work/live1.mp4"
check "hud 2 wrote a video" test -s "$work/live2.mp4"

# offline HUD and evaluation
check "offline hud" "$bin/surround-hud" --results "$work/results.jsonl" --drive "$work/drive" --out "$work/off.mp4" --quiet
check "offline video written" test -s "$work/off.mp4"
check "eval writes json" "$bin/surround-eval-tracking" --results "$work/results.jsonl" --drive "$work/drive" --out "$work/m.json"
check "eval json has rmse" grep -q position_rmse_m "$work/m.json"
printf 'not json\n' >"$work/bad.jsonl"
expect_error "hud bad results file" "line 1" "$bin/surround-hud" --results "$work/bad.jsonl" --drive "$work/drive" --out "$work/b.mp4"

# clean stop on SIGTERM
kill -TERM "$server_pid"
wait "$server_pid"
rc=$?
server_pid=""
check "server exits 0 on SIGTERM" test "$rc" -eq 0
check "server said it stopped" grep -q stopped "$work/server.err"

echo "$passes passed, $failures failed"
[[ $failures -eq 0 ]]
