#!/usr/bin/env bash
# Times whole runs with a 640x480, 30 fps video against the same runs without one, and reports each
# as a multiple of real time (the "with rendering" line of `clever run`) and the machine's load.
# The issue's targets: draft at least 3x real time, high at least 0.7x.
#   bench/video_speed.sh [PATH/TO/clever]
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
exe=${1:-$src/build/tools/clever}
work=$(mktemp -d /tmp/clever_video_speed.XXXXXX)
trap 'rm -rf "$work"' EXIT
load() { cut -d' ' -f1-3 /proc/loadavg; }

echo "cores: $(nproc); load: $(load)"
run() {  # name scenario extra-args...
  local name=$1 scenario=$2
  shift 2
  local plain
  plain=$("$exe" run "$src/scenarios/$scenario" --out "$work/$name-plain" --no-video --no-plot |
    sed -n 's/.* s simulated in \([0-9.]*\) s (\([0-9.]*\)x real time)/\2/p')
  local line
  line=$("$exe" run "$src/scenarios/$scenario" --out "$work/$name" --no-plot --size 640x480 --fps 30 \
    --video "$work/$name.mp4" "$@" | grep "with rendering")
  printf '%-34s without video %6.2fx real time | %s | load %s\n' "$name" "$plain" \
    "$(echo "$line" | sed 's/^ *with rendering: //')" "$(load)"
}
run demo_push_draft demo_push.yaml --quality draft
run demo_push_high demo_push.yaml --quality high
run zigzag_shunting_top_draft zigzag_shunting.yaml --quality draft --camera top
