#!/usr/bin/env bash
# `clever view` under Xvfb on the factory-hall scene: whether the live loop holds real time. Runs the
# scenarios below for SECONDS simulated seconds each in a window (nobody touching: the scripted
# operator kept, so the robot moves as the scenario says) and prints the view's own report: frames
# drawn per second of running wall time and the real-time factor (simulated / wall seconds, whole
# one-second windows), with the machine's load. Real time is held when the factor is 1.00 and no
# catch-up (the simulation more than 0.2 s behind the clock) happened.
#   bench/view_speed.sh [SECONDS] [PATH/TO/clever]
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-20}
exe=${2:-$src/build/tools/clever}
command -v xvfb-run >/dev/null || { echo "view_speed.sh: xvfb-run not installed (Debian xvfb, xauth)" >&2; exit 2; }
work=$(mktemp -d /tmp/clever_view_speed.XXXXXX)
trap 'rm -rf "$work"' EXIT
load() { cut -d' ' -f1-3 /proc/loadavg; }

echo "cores: $(nproc); load: $(load); $seconds s simulated per run"
run() {  # name scenario extra-args...
  local name=$1 scenario=$2
  shift 2
  local line
  line=$(xvfb-run -a -s "-screen 0 1920x1080x24" "$exe" view "$src/scenarios/$scenario" \
    --set duration_s="$seconds" --no-expect --operator keep --quit-at-end --out "$work/$name" "$@" 2>"$work/$name.log" |
    grep "frames/s; real-time factor")
  printf '%-30s %s | load %s\n' "$name" "$(echo "$line" | sed 's/^ *view: //; s/ (\/tmp.*//')" "$(load)"
}
run demo_push_1280x800_draft demo_push.yaml --size 1280x800 --quality draft
run demo_push_640x480_draft demo_push.yaml --size 640x480 --quality draft
run demo_push_1280x800_high demo_push.yaml --size 1280x800 --quality high
run zigzag_shunting_top_1280x800 zigzag_shunting.yaml --size 1280x800 --camera top
