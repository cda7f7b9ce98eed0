#!/usr/bin/env bash
# `pip install .` offline into a fresh virtual environment (with the system's numpy and pandas), reusing
# the build directory's CMake tree, then the package imported and a shipped scenario run from the
# installed copy, away from the source tree.
#   pip_install_test.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
src=$1 build=$2 python=$3
tmp=$(mktemp -d /tmp/clever_pip_XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$python" -m venv --system-site-packages "$tmp/venv"
cd "$src"
CLEVER_BUILD_DIR="$build" "$tmp/venv/bin/pip" install --no-build-isolation --no-index --quiet .
rm -rf "$src/python/clever.egg-info"
cd "$tmp"
"$tmp/venv/bin/python" - <<'PY'
import clever
assert "/venv/" in clever.__file__, clever.__file__  # the installed copy, not the source tree's
s = clever.load(clever.scenario_path("demo_push"), set=["duration_s=1", "expect=[]"])
r = clever.run(s)
assert r.summary["complete"], r.summary["failure"]
assert len(r.trajectory["t"]) == 5, len(r.trajectory["t"])  # 4 Hz over 1 s and the row at 0
print("pip install: clever imported from", clever.__file__, "ran demo_push for 1 s:", len(r.trajectory["t"]), "rows")
PY
