#!/usr/bin/env bash
# Benchmark of how rubicon's cost grows with the size of the building (docs/performance.md, "Cost
# by building size"): for each number of stories, `rubicon generate-building --stories N`, then
# `rubicon simulate` and `rubicon check` of that plan, each RUNS times. Prints a Markdown table:
# tasks, rejected tasks, committed steps, the replay's size, and for simulate and check the
# median wall time and the peak resident memory (the largest of the runs). Rejected tasks and
# their dependants move nothing, so a plan with many is cheaper than its size says. Needs GNU time
# (/usr/bin/time, Debian's `time` package).
#   tests/benchmarks/building_scaling.sh [STORIES...]      (default: 1 5 20)
#   RUNS=3 RUBICON=build/bin/rubicon tests/benchmarks/building_scaling.sh 1 5 10 20
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
rubicon=${RUBICON:-$root/build/bin/rubicon}
runs=${RUNS:-1}
stories=("$@")
[ ${#stories[@]} -gt 0 ] || stories=(1 5 20)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# "median wall, max RSS in MB" of the time files given.
summarise() {
  # (GNU time puts "Command exited with non-zero status 1" first when tasks were rejected.)
  for f in "$@"; do tail -1 "$f"; done | sort -n -k1 | awk '{ wall[NR] = $1; if ($2 > rss) rss = $2 }
    END { printf "%.2f s | %.0f MB", wall[int((NR + 1) / 2)], rss / 1024 }'
}
# A number from the totals of a report.json.
total() { awk -v key="\"$2\":" '/"totals"/ { on = 1 } on && $1 == key { gsub(",", "", $2); print $2; exit }' "$1"; }

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; rubicon $rubicon; $runs run(s) each"
echo
echo "| stories | tasks (robot) | rejected | committed steps | replay | simulate: wall | peak memory | check: wall | peak memory |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in "${stories[@]}"; do
  plan="$work/building-$n.plan.yaml"
  generated=$("$rubicon" generate-building -o "$plan" --stories "$n")
  robot=$(echo "$generated" | sed -n 's/.*; \([0-9]*\) robot tasks.*/\1/p')
  for i in $(seq "$runs"); do
    rm -rf "$work/out"
    status=0
    /usr/bin/time -f "%e %M" -o "$work/sim.$n.$i" "$rubicon" simulate "$plan" -o "$work/out" -q >/dev/null || status=$?
    [ "$status" -le 1 ] || { echo "rubicon simulate failed ($status) at $n stories"; exit 1; }
    status=0
    /usr/bin/time -f "%e %M" -o "$work/check.$n.$i" "$rubicon" check "$plan" -q >/dev/null || status=$?
    [ "$status" -le 1 ] || { echo "rubicon check failed ($status) at $n stories"; exit 1; }
  done
  report="$work/out/report.json"
  replay=$(du -m "$work/out/replay.rbr" | cut -f1)
  printf "| %s | %s (%s) | %s | %s | %s MB | %s | %s |\n" "$n" "$(total "$report" tasks)" "$robot" "$(total "$report" rejected)" \
    "$(total "$report" steps)" "$replay" "$(summarise "$work"/sim."$n".*)" "$(summarise "$work"/check."$n".*)"
done
