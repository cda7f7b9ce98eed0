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
"$@" &
pid=$!
if ! wid=$(timeout 30 xdotool search --sync --onlyvisible --name "clever view"); then
  echo "press_keys.sh: no 'clever view' window within 30 s" >&2
  kill "$pid" 2>/dev/null
  wait "$pid"
  exit 3
fi
wid=$(echo "$wid" | head -n 1)
xdotool mousemove --window "$wid" 400 300
sleep "$delay"
for k in "${keys[@]}"; do
  case "$k" in
    sleep:*) sleep "${k#sleep:}" ;;
    *) xdotool key "$k"; sleep 0.15 ;;
  esac
done
wait "$pid"
