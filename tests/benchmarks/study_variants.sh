#!/usr/bin/env bash
# Benchmark of `rubicon study` (docs/performance.md, "Studies"): a study of the 40-unit demonstration
# building (scenes/demo-building) of VARIANTS variants (12 by default: the crane's rate x the
# erection crew's size x connecting time), run here with -j 1 and -j 2 and through a one-machine
# Slurm cluster (tests/cli/slurm_cluster.sh, root only, 2 CPUs: two array tasks at a time), each
# as variants per minute of wall time; the scheduler's overhead per array task, from an array of
# tasks that do nothing; and whether the tables are the same bytes. Needs GNU time (/usr/bin/time).
#   tests/benchmarks/study_variants.sh [ARRAY_TASKS]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
rubicon=${RUBICON:-$root/build/bin/rubicon}
tasks=${1:-6}
work=$(mktemp -d)
# shellcheck source=tests/cli/slurm_cluster.sh
source "$root/tests/cli/slurm_cluster.sh"
trap 'slurm_cluster_stop; rm -rf "$work"' EXIT
cat >"$work/demo.study.yaml" <<STUDY
study: demo-building-bench
base: $root/scenes/demo-building/building.plan.yaml
axes:
  - {path: agents.crane-1.hourly_cost, name: crane_rate, values: [22000, 25000]}
  - {path: agents.crew-a.crew, name: crew, values: [4, 5, 6]}
  - {path: tasks.*.connect, name: connect, values: [3 min, 4 min]}
collect: [makespan, cost, rejected, waits, utilisation]
STUDY
variants=12
seconds() { date +%s.%N; }
rate() { awk -v n="$variants" -v s="$1" 'BEGIN { printf "%.1f variants/min (%.1f s for %d)", n * 60 / s, s, n }'; }

# CPU time as well as wall time: on a machine shared with other work the wall time says how
# loaded it was, the CPU time what a variant costs.
for jobs in 1 2; do
  start=$(seconds)
  /usr/bin/time -f "%U %S" -o "$work/cpu.$jobs" "$rubicon" study "$work/demo.study.yaml" -o "$work/j$jobs" -j "$jobs" -q
  echo "here, -j $jobs: $(rate "$(awk -v a="$start" -v b="$(seconds)" 'BEGIN { print b - a }')"),"\
    "$(awk -v n="$variants" '{ printf "%.2f s of CPU a variant", ($1 + $2) / n }' "$work/cpu.$jobs")"
done
echo "load average when done: $(cut -d' ' -f1-3 /proc/loadavg)"
cmp -s "$work/j1/study.csv" "$work/j2/study.csv" && echo "study.csv identical for -j 1 and -j 2" || echo "study.csv DIFFERS between -j 1 and -j 2"

if ! slurm_cluster_start "$work/cluster" 2; then
  echo "Slurm: not measured: $slurm_cluster_why"
  exit 0
fi
export RUBICON_SLURM_POLL_SECONDS=0.5
start=$(seconds)
"$rubicon" study "$work/demo.study.yaml" -o "$work/slurm" --slurm --array-size "$tasks" -q
echo "Slurm, $tasks array tasks on one 2-CPU node: $(rate "$(awk -v a="$start" -v b="$(seconds)" 'BEGIN { print b - a }')")"
cmp -s "$work/j1/study.csv" "$work/slurm/study.csv" && echo "study.csv identical here and through Slurm" || echo "study.csv DIFFERS through Slurm"
# The scheduler alone: an array of tasks that do nothing, submitted to the end of the last.
for empty in 8 32; do
  start=$(seconds)
  job=$(sbatch --parsable --array=0-$((empty - 1)) -o /dev/null --wrap true)
  while squeue -h -j "$job" 2>/dev/null | grep -q .; do sleep 0.2; done
  awk -v a="$start" -v b="$(seconds)" -v n="$empty" 'BEGIN { printf "Slurm overhead: %d empty array tasks in %.1f s, %.2f s a task (2 at a time)\n", n, b - a, (b - a) / n }'
done
