# Sourced by drag_gripper.sh and press_keys.sh: start_view SCRIPT_NAME COMMAND... starts the view in
# the background (its pid in $pid) and waits for its window (its id in $wid); exits 3, the view
# stopped, when no window appeared within 30 s.
start_view() {
  local name=$1
  shift
  "$@" &
  pid=$!
  if ! wid=$(timeout 30 xdotool search --sync --onlyvisible --name "clever view"); then
    echo "$name: no 'clever view' window within 30 s" >&2
    kill "$pid" 2>/dev/null
    wait "$pid"
    exit 3
  fi
  wid=$(echo "$wid" | head -n 1)
}
