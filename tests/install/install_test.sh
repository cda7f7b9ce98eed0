#!/usr/bin/env bash
# ctest `install`: installs the build tree into a temporary prefix and uses only that prefix.
#   install_test.sh SOURCE_DIR BUILD_DIR [CMAKE]
# 1. `cmake --install BUILD --prefix TMP/prefix`; the layout the README describes is there.
# 2. No installed file names the source or build tree (`grep -a` over the whole prefix, binaries included).
# 3. With the source and build trees hidden (an empty tmpfs mounted over them in a private mount namespace,
#    when `unshare` may do that; else left in place, and step 2 is the proof), from another directory: the
#    installed `clever` runs a shipped scenario from PREFIX/share/clever (its model found there, its plots drawn
#    by the installed plot script), and a consumer project (tests/install/consumer, copied out first) configures
#    with find_package(clever), links clever::control, builds and runs.
set -euo pipefail
src=$(realpath "$1")
build=$(realpath "$2")
cmake=${3:-cmake}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
case "$prefix/" in "$src"/* | "$build"/*)
  echo "FAIL: the temporary prefix $prefix is inside the source or build tree (set TMPDIR)"
  exit 1
  ;;
esac
fail() {
  echo "FAIL: $*"
  exit 1
}

"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" || {
  cat "$work/install.log"
  fail "cmake --install $build --prefix $prefix"
}
for f in bin/clever share/clever/models/clever.xml share/clever/models/scenes/factory_hall.xml \
  share/clever/scenarios/demo_push.yaml share/clever/sweeps share/clever/tools/plot share/clever/tools/plot-kappa \
  include/clever/build_info.h include/clever/core/data_root.h include/clever/control/intention.h; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
config=$(find "$prefix" -name cleverConfig.cmake)
[ -n "$config" ] || fail "no cleverConfig.cmake under $prefix"
[ -e "$(dirname "$config")/cleverConfigVersion.cmake" ] || fail "no cleverConfigVersion.cmake next to $config"
[ -e "$(dirname "$config")/../../libclever_control.a" ] || fail "no libclever_control.a in $(dirname "$config")/../.."
echo "installed $(find "$prefix" -type f | wc -l) files into $prefix"

if leaks=$(grep -rlaF -e "$src" -e "$build" "$prefix"); then
  echo "$leaks"
  fail "the files above name the source tree $src or the build tree $build"
fi
echo "no installed file names $src or $build"

cp -r "$src/tests/install/consumer" "$work/consumer"
plot=--plot
if ! /usr/bin/python3 -c "import matplotlib, numpy" 2> /dev/null; then
  plot=--no-plot
  echo "note: no matplotlib: the run draws no plots, so the installed plot script is not exercised"
fi

cat > "$work/use_installed.sh" << SCRIPT
set -euo pipefail
if [ "\${HIDE:-0}" = 1 ]; then
  mount -t tmpfs -o size=1m tmpfs "$src"
  [ -e "$build/CMakeCache.txt" ] && mount -t tmpfs -o size=1m tmpfs "$build"
  [ ! -e "$src/models" ] && [ ! -e "$build/CMakeCache.txt" ] || { echo "FAIL: cannot hide $src"; exit 1; }
  echo "source tree $src and build tree $build hidden"
fi
cd "$work"
unset CLEVER_DATA_DIR CLEVER_PLOT_SWEEP
"$prefix/bin/clever" --version
"$prefix/bin/clever" run "$prefix/share/clever/scenarios/demo_push.yaml" --set duration_s=2 --set "expect=[]" \
  --no-video $plot --quiet --out run
[ -s run/trajectory.csv ] || { echo "FAIL: no run/trajectory.csv"; exit 1; }
grep -qF '"model": "$prefix/share/clever/' run/summary.json ||
  { echo "FAIL: the run's model is not from $prefix/share/clever:"; grep '"model"' run/summary.json; exit 1; }
if [ "$plot" = --plot ]; then
  [ -s run/plot_xy.png ] || { echo "FAIL: no run/plot_xy.png"; exit 1; }
fi
echo "installed clever ran share/clever/scenarios/demo_push.yaml (2 s) from \$PWD"
"$cmake" -S consumer -B consumer-build -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > consumer.log ||
  { cat consumer.log; echo "FAIL: configuring the consumer"; exit 1; }
"$cmake" --build consumer-build >> consumer.log 2>&1 || { cat consumer.log; echo "FAIL: building the consumer"; exit 1; }
consumer-build/consumer
SCRIPT

if unshare --mount --propagation private true 2> /dev/null; then
  HIDE=1 unshare --mount --propagation private bash "$work/use_installed.sh"
elif unshare --user --map-root-user --mount true 2> /dev/null; then
  HIDE=1 unshare --user --map-root-user --mount bash "$work/use_installed.sh"
else
  echo "note: unshare --mount is not permitted here: the source tree stays reachable (the grep above is the proof)"
  bash "$work/use_installed.sh"
fi
echo "install test passed"
