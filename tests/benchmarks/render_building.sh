#!/usr/bin/env bash
# Benchmark of `rubicon render --video` on the 40-unit demonstration building at 1280x720:
# rendering and encoding together, as a user runs it, over a stretch of the run with most of the
# building up (the tasks from TASKS_FROM to TASKS_TO in the plan's order). Prints frames, wall
# time and frames a second, the median of RUNS runs. Needs GNU time (Debian's `time` package).
#   tests/benchmarks/render_building.sh [RUNS] [extra render options, e.g. --fast or --preset ultrafast]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=${1:-3}
shift || true
rubicon=${RUBICON:-$root/build/bin/rubicon}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$rubicon" -q simulate "$root/scenes/demo-building/building.plan.yaml" -o "$work/run" >/dev/null
# Task ids by position in report.json: a stretch of the upper floors.
ids=$(grep -o '"id": *"T-[^"]*"' "$work/run/report.json" | sed 's/.*"\(T-[^"]*\)"/\1/')
from=$(echo "$ids" | sed -n "${TASKS_FROM:-560}p")
to=$(echo "$ids" | sed -n "${TASKS_TO:-620}p")
for i in $(seq "$runs"); do
  /usr/bin/time -f "%e %M" -o "$work/time.$i" "$rubicon" render "$work/run" --video "$work/v$i.mp4" --from-task "$from" --to-task "$to" \
    "$@" >"$work/out.$i"
done
frames=$(sed -n 's/.*: \([0-9]*\) frames at.*/\1/p' "$work/out.1")
echo "rendering $from .. $to: $frames frames at 1280x720 ($*)"
cat "$work"/time.* | sort -n -k1 | awk -v n="$runs" -v f="$frames" '{ wall[NR] = $1; if ($2 > rss) rss = $2 }
  END { m = wall[int((n + 1) / 2)]; printf "wall time: median %.2f s (min %.2f, max %.2f) over %d runs: %.1f frames a second\npeak memory: %.0f MB\n",
        m, wall[1], wall[n], n, f / m, rss / 1024 }'
cmp -s "$work/v1.mp4" "$work/v$runs.mp4" && echo "video identical across runs" || echo "video DIFFERS across runs"
