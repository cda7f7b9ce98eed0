#!/usr/bin/env bash
# Run inside an X server (xvfb-run): starts `clever view ARGS...`, waits for its window, waits
# START_DELAY_S, then presses the keys (xdotool key names; "sleep:S" waits S seconds) in turn, and
# waits for the view to end. Exit status: the view's, 3 when its window did not appear within 30 s.
#   press_keys.sh START_DELAY_S KEY... -- clever view FILE.yaml ...
set -u
delay=$1
shift
keys=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  keys+=("$1")
  shift
done
shift
. "$(dirname "$0")/start_view.sh"
start_view press_keys.sh "$@"
xdotool mousemove --window "$wid" 400 300
sleep "$delay"
for k in "${keys[@]}"; do
  case "$k" in
    sleep:*) sleep "${k#sleep:}" ;;
    *) xdotool key "$k"; sleep 0.15 ;;
  esac
done
wait "$pid"
