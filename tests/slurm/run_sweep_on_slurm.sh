#!/usr/bin/env bash
# A 4-variant sweep end to end through a real one-node Slurm (a job array submitted with sbatch,
# waited for, collected) and through GNU parallel, each compared with the local mode's results.
#   tests/slurm/run_sweep_on_slurm.sh PATH/TO/clever
# Exit 0 pass, 1 fail, 77 skip (not root, or Slurm cannot start here: the reason is printed).
set -uo pipefail
exe=$(realpath "${1:?usage: run_sweep_on_slurm.sh PATH/TO/clever}")
src=$(cd "$(dirname "$0")/../.." && pwd)
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "not root: starting munged, slurmctld and slurmd needs root"

started=0
if ! { command -v sinfo > /dev/null && timeout 5 sinfo -h -o %T 2> /dev/null | grep -qx idle; }; then
  if ! "$src/.ci/slurm-up"; then
    skip "a one-node Slurm could not start on this machine (.ci/slurm-up failed, output above)"
  fi
  started=1
fi
work=$(mktemp -d /tmp/clever_slurm_sweep.XXXXXX)
cleanup() {
  [ $started -eq 1 ] && "$src/.ci/slurm-down"
  [ "${KEEP:-0}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT

cat > "$work/base.yaml" <<YAML
model: $src/models/clever.xml
duration_s: 1
seed: 3
sensors: {ft: {noise_force_N: 0.5}}
operator:
  segments:
    - {start_s: 0.2, duration_s: 0.6, frame: platform, shape: constant, force_N: [0, 10, 0]}
YAML
cat > "$work/sweep.yaml" <<YAML
base: base.yaml
metrics: [operator_max_force_N, user_max_force_N, tcp_displacement_m]
parameters:
  - {key: operator.segments.0.force_N.1, values: [5, 15]}
  - {key: sensors.ft.noise_force_N, values: [0, 1]}
YAML
strip() { sed 's/,[^,]*$//' "$1"; }  # results.csv without wall_time_s, its last column

echo "== local"
"$exe" sweep "$work/sweep.yaml" --jobs 2 --out "$work/local" || fail "local sweep failed"

echo "== slurm"
"$exe" sweep "$work/sweep.yaml" --emit slurm --jobs 2 --out "$work/slurm" || fail "--emit slurm"
script="$work/slurm/sweep.sbatch"
sbatch --test-only "$script" || fail "sbatch --test-only rejected $script"
t0=$(date +%s.%N)
jobid=$(sbatch --wait --parsable "$script")
rc=$?
t1=$(date +%s.%N)
echo "job $jobid finished with status $rc in $(awk "BEGIN {print $t1 - $t0}") s"
for i in 0 1 2 3; do
  log="$work/slurm/slurm/${jobid}_$i.out"
  [ -f "$log" ] || fail "no task log $log"
  grep -q "variant_000$i: exit 0" "$log" || { cat "$log"; fail "task $i did not exit 0"; }
done
[ $rc -eq 0 ] || fail "sbatch --wait returned $rc"
"$exe" sweep collect "$work/slurm" || fail "collect of the Slurm sweep"
diff <(strip "$work/local/results.csv") <(strip "$work/slurm/results.csv") ||
  fail "Slurm results differ from the local ones"
echo "Slurm results identical to local"

echo "== GNU parallel"
if ! command -v parallel > /dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends parallel > /dev/null ||
    fail "apt-get install parallel failed"
fi
"$exe" sweep "$work/sweep.yaml" --emit parallel --out "$work/par" || fail "--emit parallel"
parallel --will-cite --jobs 2 < "$work/par/jobs.txt" || fail "parallel returned $?"
"$exe" sweep collect "$work/par" || fail "collect of the parallel sweep"
diff <(strip "$work/local/results.csv") <(strip "$work/par/results.csv") ||
  fail "GNU parallel results differ from the local ones"
echo "GNU parallel results identical to local"
echo "PASS"
