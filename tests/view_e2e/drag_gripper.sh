#!/usr/bin/env bash
# Run inside an X server (xvfb-run): starts `clever view ARGS...`, waits for its window, then, as a
# person would, holds Ctrl and drags with the right mouse button (MuJoCo's perturbation of the
# selected body: start the view with --select gripper) DX pixels to the right, holds the drag for
# HOLD seconds and lets go. The view must end by itself (--quit-at-end). Exit status: the view's,
# 3 when its window did not appear within 30 s. PRESS_FIRST="h" (xdotool key names, space-separated)
# presses those keys before the drag, e.g. to show the help.
#   drag_gripper.sh START_DELAY_S DX HOLD_S -- clever view FILE.yaml ... --select gripper --quit-at-end
set -u
delay=$1 dx=$2 hold=$3
shift 3
[ "${1:-}" = "--" ] && shift
. "$(dirname "$0")/start_view.sh"
start_view drag_gripper.sh "$@"
sleep "$delay"
xdotool mousemove --window "$wid" 640 300
for k in ${PRESS_FIRST:-}; do xdotool key "$k"; done
xdotool keydown ctrl
xdotool mousedown 3
steps=20
for _ in $(seq 1 $steps); do
  xdotool mousemove_relative -- $((dx / steps)) 0
  sleep 0.03
done
sleep "$hold"
xdotool mouseup 3
xdotool keyup ctrl
wait "$pid"
