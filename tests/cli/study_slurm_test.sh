#!/usr/bin/env bash
# `rubicon study --slurm` on a real Slurm (docs/studies.md, "On Slurm"): a one-machine cluster of
# Debian's slurm-wlm and munge started here (slurm_cluster.sh), the example study through it byte
# for byte as the local run makes it, --no-wait and --collect, an array task's missing variants
# reported by variant and resubmitted alone, and a controller that does not answer. The daemons are
# stopped by their pids at the end, also on failure. Skipped (exit 77, with the reason) only where
# the daemons cannot start.
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# shellcheck source=tests/cli/slurm_cluster.sh
source "$(dirname "${BASH_SOURCE[0]}")/slurm_cluster.sh"
trap 'slurm_cluster_stop; keep_reports; rm -rf "$work"' EXIT
study=$root/scenes/study-example/crane-and-crew.study.yaml
export RUBICON_SLURM_POLL_SECONDS=0.5

if ! slurm_cluster_start "$work/cluster"; then
  echo "SKIPPED: the one-machine Slurm cluster cannot start here: $slurm_cluster_why"
  exit 77
fi

"$rubicon" study "$study" -o "$work/local" -q >"$work/out" 2>&1 || fail "the local run: $(cat "$work/out")"

# Through Slurm, in 3 array tasks: the same table and page as the local run.
"$rubicon" study "$study" -o "$work/slurm" --slurm --array-size 3 --partition debug --time-limit 5 --sbatch-arg=--job-name=rubicon-test \
  >"$work/out" 2>&1 || fail "the Slurm run: $(cat "$work/out")"
grep -qE "^submitted job [0-9]+: 8 variants in 3 array tasks" "$work/out" || fail "the Slurm run says: $(cat "$work/out")"
for file in study.csv study.json study.html; do
  cmp -s "$work/local/$file" "$work/slurm/$file" || fail "$file from Slurm differs from the local run's"
done
[ "$(ls "$work/slurm/slurm"/task-*.log | wc -l)" -eq 3 ] || fail "not 3 array tasks' logs: $(ls "$work/slurm/slurm")"

# --no-wait, then --collect; an array task's variant gone: reported by variant and task, exit 1;
# --slurm again submits only it.
# Submitted held (sbatch --hold), so that it is still queued, whatever the machine's speed, when
# the same folder is submitted again; released after.
"$rubicon" study "$study" -o "$work/later" --slurm --array-size 2 --no-wait --sbatch-arg=--hold >"$work/out" 2>&1 ||
  fail "--no-wait: $(cat "$work/out")"
grep -qF "rubicon study --collect $work/later" "$work/out" || fail "--no-wait says: $(cat "$work/out")"
[ ! -e "$work/later/study.csv" ] || fail "--no-wait wrote the table before the job ended"
job=$(cat "$work/later/slurm/job-id")
# While it is queued, a second submission of the same folder is refused.
squeue -h -j "$job" 2>/dev/null | grep -q . || fail "the held job $job is not in the queue"
"$rubicon" study "$study" -o "$work/later" --slurm >"$work/out" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "a second submission while the job is queued: exit $status, expected 2"
grep -qF "job $job of '$work/later' is still queued or running" "$work/out" || fail "a second submission says: $(cat "$work/out")"
scontrol release "$job" || fail "scontrol release $job"
for _ in $(seq 120); do squeue -h -j "$job" 2>/dev/null | grep -q . || break; sleep 0.5; done
"$rubicon" study --collect "$work/later" -q >"$work/out" 2>&1 || fail "--collect: $(cat "$work/out")"
cmp -s "$work/local/study.csv" "$work/later/study.csv" || fail "--collect's table differs from the local run's"
rm "$work/later/variants/v000003.json" "$work/later/study.csv"
"$rubicon" study --collect "$work/later" >"$work/out" 2>&1
status=$?
[ "$status" -eq 1 ] || fail "--collect with a variant missing: exit $status, expected 1"
grep -qF "array task 1 (its log: $work/later/slurm/task-1.log) left 1 variant without a result: v000003" "$work/out" ||
  fail "--collect with a variant missing says: $(cat "$work/out")"
[ ! -e "$work/later/study.csv" ] || fail "a table was written with a variant missing"
"$rubicon" study "$study" -o "$work/later" --slurm >"$work/out" 2>&1 || fail "the resubmission: $(cat "$work/out")"
grep -qE "^submitted job [0-9]+: 1 variant in 1 array task" "$work/out" || fail "the resubmission says: $(cat "$work/out")"
cmp -s "$work/local/study.csv" "$work/later/study.csv" || fail "the resubmission's table differs from the local run's"

# The controller stopped: a clear message, exit 2, nothing written.
slurm_cluster_stop
"$rubicon" study "$study" -o "$work/down" --slurm >"$work/out" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "controller down: exit $status, expected 2"
grep -qF "Slurm is not reachable: its controller does not answer" "$work/out" || fail "controller down says: $(cat "$work/out")"
[ ! -e "$work/down" ] || fail "controller down: a results folder was written"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "study Slurm tests passed"
