#!/usr/bin/env bash
# `rubicon study` as a user runs it here (docs/studies.md): the shipped example study on one and on
# two workers, byte for byte; a rerun that does only what is missing; a seeded sample; and bad
# studies: each a located error or a clear message, exit 2, nothing written or overwritten.
# (The Slurm runs are in study_slurm_test.sh.)
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
example=$root/scenes/study-example
base=$example/building.plan.yaml

# The shipped study, on one worker and on two: the same bytes.
"$rubicon" study "$example/crane-and-crew.study.yaml" -o "$work/one" -j 1 >"$work/out" 2>&1 || fail "the example study: $(cat "$work/out")"
grep -qx "wrote $work/one: study.csv, study.json, study.html (8 variants)" "$work/out" || fail "the example says: $(cat "$work/out")"
"$rubicon" study "$example/crane-and-crew.study.yaml" -o "$work/two" -j 2 -q >"$work/out" 2>&1 || fail "the example on 2 workers: $(cat "$work/out")"
for file in study.csv study.json study.html; do
  cmp -s "$work/one/$file" "$work/two/$file" || fail "$file differs between -j 1 and -j 2"
done
[ "$(wc -l <"$work/one/study.csv")" -eq 9 ] || fail "study.csv has not a row per variant: $(cat "$work/one/study.csv")"
head -1 "$work/one/study.csv" | grep -qx 'variant,crane_rate,crew,connect,makespan_s,cost,rejected,waits_s,utilisation,totals.cost_by_agent.crane-1' ||
  fail "study.csv's header: $(head -1 "$work/one/study.csv")"
# The axes change what they say: the crane's rate its cost, the connecting time the makespan.
python3 - "$work/one/study.json" <<'PY' || fail "study.json's figures do not follow the axes"
import json, sys
rows = {r["variant"]: r for r in json.load(open(sys.argv[1]))["variants"]}
f = lambda v, k: rows[v]["figures"][k]
assert f("v000000", "totals.cost_by_agent.crane-1") < f("v000004", "totals.cost_by_agent.crane-1"), "crane rate"
assert f("v000000", "makespan_s") < f("v000001", "makespan_s"), "connect time"
assert f("v000000", "cost") < f("v000002", "cost"), "crew size"
assert all(f(v, "rejected") == 0 for v in rows)
PY
grep -q '<svg id="pareto"' "$work/one/study.html" || fail "study.html has no makespan-against-cost chart"
grep -q '<circle class="front"' "$work/one/study.html" || fail "study.html marks no Pareto front"
grep -q '<table class="effect">' "$work/one/study.html" || fail "study.html shows no axis's effect"

# Resumable: a variant's result gone, a rerun does only it, and the table is the same.
rm "$work/one/variants/v000005.json"
"$rubicon" study "$example/crane-and-crew.study.yaml" -o "$work/one" -j 2 >"$work/out" 2>&1 || fail "the rerun: $(cat "$work/out")"
grep -q "^7 of 8 variants have a result already in $work/one; running the other 1$" "$work/out" || fail "the rerun says: $(cat "$work/out")"
cmp -s "$work/one/study.csv" "$work/two/study.csv" || fail "the rerun's table differs"
# Everything there: nothing to simulate, the table written again.
"$rubicon" study "$example/crane-and-crew.study.yaml" -o "$work/one" -q >"$work/out" 2>&1 || fail "a rerun with nothing to do: $(cat "$work/out")"

# Sequences: an axis whose values are whole plans (the generator's two orders).
"$rubicon" study "$example/sequence.study.yaml" -o "$work/sequence" -q >"$work/out" 2>&1 || fail "the sequence study: $(cat "$work/out")"
python3 - "$work/sequence/study.json" <<'PY' || fail "the sequence study's table: $(cat "$work/sequence/study.csv")"
import json, sys
rows = json.load(open(sys.argv[1]))["variants"]
assert [r["values"]["sequence"] for r in rows] == ["building.plan.yaml"] * 2 + ["building-along.plan.yaml"] * 2
assert rows[0]["figures"]["makespan_s"] != rows[2]["figures"]["makespan_s"]
PY

# Stopped (SIGINT) midway: the variants that ended are kept whole, no table, exit 130; a rerun
# does the rest and gives the table a run without a stop gives.
cat >"$work/long.study.yaml" <<STUDY
study: long
base: $base
axes:
  - {path: agents.crew-a.crew, values: [3, 4, 5]}
  - {path: tasks.*.align, values: [1 min, 2 min, 3 min]}
collect: [makespan]
STUDY
"$rubicon" study "$work/long.study.yaml" -o "$work/long" -j 1 -q >"$work/out" 2>&1 &
pid=$!
for _ in $(seq 300); do [ "$(ls "$work/long/variants" 2>/dev/null | grep -c '^v')" -ge 2 ] && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
status=$?
[ "$status" -eq 130 ] || fail "a stopped study: exit $status, expected 130: $(cat "$work/out")"
grep -q "the variants that ended are kept in $work/long/variants, and a rerun does only the rest" "$work/out" || fail "a stopped study says: $(cat "$work/out")"
[ ! -e "$work/long/study.csv" ] || fail "a stopped study wrote its table"
kept=$(ls "$work/long/variants" | grep -c '^v')
[ "$kept" -ge 2 ] && [ "$kept" -lt 9 ] || fail "a stopped study kept $kept variants"
[ -z "$(ls -A "$work/long/variants" | grep -v '^v0')" ] || fail "a stopped study left partial files: $(ls -A "$work/long/variants")"
"$rubicon" study "$work/long.study.yaml" -o "$work/long" -j 2 >"$work/out" 2>&1 || fail "the study after a stop: $(cat "$work/out")"
grep -q "^$kept of 9 variants have a result already" "$work/out" || fail "the study after a stop says: $(cat "$work/out")"
"$rubicon" study "$work/long.study.yaml" -o "$work/long-whole" -j 2 -q >/dev/null 2>&1 || fail "the study without a stop"
cmp -s "$work/long/study.csv" "$work/long-whole/study.csv" || fail "the table after a stop differs from one without"

# A seeded sample: the same variants every time, as many as asked, from the grid.
cat >"$work/sample.study.yaml" <<STUDY
study: sample
base: $base
axes:
  - {path: agents.crew-a.crew, values: [3, 4, 5, 6]}
  - {path: tasks.*.align, values: [1 min, 2 min, 3 min]}
sample: {count: 3, seed: 11}
collect: [makespan, tasks]
STUDY
"$rubicon" study "$work/sample.study.yaml" -o "$work/sample" -q >"$work/out" 2>&1 || fail "the sample: $(cat "$work/out")"
[ "$(wc -l <"$work/sample/study.csv")" -eq 4 ] || fail "a sample of 3 has not 3 rows: $(cat "$work/sample/study.csv")"
[ "$(ls "$work/sample/variants" | wc -l)" -eq 3 ] || fail "a sample of 3 ran $(ls "$work/sample/variants" | wc -l)"
"$rubicon" study "$work/sample.study.yaml" -o "$work/sample2" -q >/dev/null 2>&1 || fail "the sample again"
cmp -s "$work/sample/study.csv" "$work/sample2/study.csv" || fail "the same seed drew another sample"

# --print-variant: the plan a variant is, for `rubicon validate` or to read its errors against.
"$rubicon" study "$example/crane-and-crew.study.yaml" --print-variant 3 >"$work/v3.plan.yaml" 2>"$work/out" || fail "--print-variant: $(cat "$work/out")"
grep -A1 '^  crew-a:' "$work/v3.plan.yaml" | grep -q 'crew: 6' || fail "variant 3's crew is not 6"

# A results folder from another study: refused, nothing changed.
sed 's/crew, values: \[3, 4, 5, 6\]/crew, values: [3, 4]/' "$work/sample.study.yaml" >"$work/other.study.yaml"
cp -r "$work/sample" "$work/sample.before"
"$rubicon" study "$work/other.study.yaml" -o "$work/sample" >"$work/out" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "another study's folder: exit $status, expected 2"
grep -qF "holds the results of another study ('sample', from $work/sample.study.yaml)" "$work/out" || fail "another study's folder: $(cat "$work/out")"
diff -r "$work/sample" "$work/sample.before" >/dev/null || fail "another study's folder was changed"
# A folder that is not a study's: refused.
mkdir -p "$work/mine" && echo "my notes" >"$work/mine/notes.txt"
"$rubicon" study "$work/sample.study.yaml" -o "$work/mine" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "a folder of mine: not exit 2"
grep -qF "is not empty and was not written by rubicon (it has no study-id.json)" "$work/out" || fail "a folder of mine: $(cat "$work/out")"
[ "$(ls "$work/mine")" = notes.txt ] || fail "a folder of mine was written into"
# With --force, beside what is there; and never over another study's, even so.
cp -r "$work/mine" "$work/mine-forced"
"$rubicon" study "$work/sample.study.yaml" -o "$work/mine-forced" --force -q >"$work/out" 2>&1 || fail "--force into a folder of mine: $(cat "$work/out")"
[ "$(cat "$work/mine-forced/notes.txt")" = "my notes" ] && [ -f "$work/mine-forced/study.csv" ] || fail "--force into a folder of mine: $(ls "$work/mine-forced")"
"$rubicon" study "$work/other.study.yaml" -o "$work/sample" --force >"$work/out" 2>&1
[ $? -eq 2 ] || fail "another study's folder with --force: not exit 2"
diff -r "$work/sample" "$work/sample.before" >/dev/null || fail "another study's folder was changed with --force"
# The table's files are checked before any work: one that is the study file itself is refused.
mkdir -p "$work/linked" && ln "$work/sample.study.yaml" "$work/linked/study.csv"
"$rubicon" study "$work/sample.study.yaml" -o "$work/linked" --force >"$work/out" 2>&1
[ $? -eq 2 ] || fail "a table that is the study file: not exit 2"
grep -qF "is an input of this command" "$work/out" || fail "a table that is the study file: $(cat "$work/out")"
[ ! -e "$work/linked/variants" ] || fail "a table that is the study file: variants were run first"
cmp -s "$work/linked/study.csv" "$work/sample.study.yaml" || fail "the study file was changed"
# Not a folder.
"$rubicon" study "$work/sample.study.yaml" -o /dev/null >"$work/out" 2>&1
[ $? -eq 2 ] || fail "-o /dev/null: not exit 2"
grep -qF "the results folder (-o) '/dev/null' is a character device; it is written as a folder" "$work/out" || fail "-o /dev/null: $(cat "$work/out")"

# bad NAME STUDY EXPECTED: exit 2, the message, no results folder.
bad() {
  local name=$1 expected=$3
  printf '%s\n' "$2" >"$work/$name.study.yaml"
  "$rubicon" study "$work/$name.study.yaml" -o "$work/$name.out" >"$work/out" 2>&1
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2: $(cat "$work/out")"
  grep -qF -- "$expected" "$work/out" || fail "$name: message: $(cat "$work/out")"
  [ ! -e "$work/$name.out" ] || fail "$name: a results folder was written"
}
head="study: bad
base: $base"
bad no-field "$head
axes:
  - path: agents.crane-1.hourly_costs
    values: [1000]" "no-field.study.yaml:4:11: error: the base plan has no field 'hourly_costs' in agents.crane-1; did you mean 'hourly_cost'?"
bad no-agent "$head
axes:
  - {path: agents.crane1.placement, values: [\"translate(0, 0, 0)\"]}" \
  "no-agent.study.yaml:4:12: error: the base plan has no field 'crane1' in agents; did you mean 'crane-1'?"
bad no-task "$head
axes:
  - {path: tasks.T-W-F1-U01-back.connect, values: [1 min]}" "the base plan has no 'T-W-F1-U01-back' in tasks (its elements are named by their id); did you mean 'T-W-F1-U01-back-a'?"
bad star "$head
axes:
  - {path: tasks.*.conect, values: [1 min]}" "'*' in axis 'tasks.*.conect' matches nothing: no entry of tasks has conect; did you mean 'connect'?"
# A value of the wrong unit: told at the value in the study file, by the plan loader.
bad unit "$head
axes:
  - path: tasks.*.connect
    values: [3 min, 5 m]" "unit.study.yaml:5:21: error: 'connect' must be a time, but 'm' is a unit of length"
grep -q "unit.study.yaml:5:21: error: .*(in variant v000001: tasks.\*.connect = 5 m)" "$work/out" || fail "unit: $(cat "$work/out")"
bad empty-axis "$head
axes:
  - {path: agents.crew-a.crew, values: []}" "empty-axis.study.yaml:4:40: error: the axis 'agents.crew-a.crew' has no values: the grid is empty"
bad no-axes "$head
axes: []" "no-axes.study.yaml:3:1: error: the study has no axes: the grid is empty"
bad big-sample "$head
axes:
  - {path: agents.crew-a.crew, values: [3, 4]}
sample: {count: 3, seed: 1}" "big-sample.study.yaml:5:17: error: a sample of 3 is larger than the grid of 2 variants"
bad figure "$head
axes:
  - {path: agents.crew-a.crew, values: [3, 4]}
collect: [makespan, costs]" "figure.study.yaml:5:21: error: unknown figure 'costs'; did you mean 'cost'?"
bad twice "$head
axes:
  - {path: agents.crew-a.crew, values: [3, 3]}" "twice.study.yaml:4:44: error: the value '3' is given twice on axis 'agents.crew-a.crew'"
bad no-base "study: bad
base: nowhere.plan.yaml
axes:
  - {path: agents.crew-a.crew, values: [3]}" "no-base.study.yaml:2:7: error: the base plan '$work/nowhere.plan.yaml': no such file"

bad two-bases "$head
axes:
  - {path: base, values: [$base]}" "the study has a 'base' and an axis 'base': give the plans on the axis alone"
bad no-base-at-all "study: bad
axes:
  - {path: agents.crew-a.crew, values: [3]}" "no-base-at-all.study.yaml:1:1: error: the study needs a base plan: 'base: PLAN', or an axis whose path is 'base'"

# Slurm not reachable: a clear message and what to run, exit 2, nothing written.
mkdir -p "$work/bin" && ln -s "$(command -v python3)" "$work/bin/python3"
PATH=$work/bin "$rubicon" study "$example/crane-and-crew.study.yaml" -o "$work/slurm-out" --slurm >"$work/out" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "no sbatch: exit $status, expected 2"
grep -qF "Slurm is not reachable: 'sbatch' is not on PATH" "$work/out" || fail "no sbatch: $(cat "$work/out")"
[ ! -e "$work/slurm-out" ] || fail "no sbatch: a results folder was written"
# --collect of a folder that is not a study's.
"$rubicon" study --collect "$work/mine" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "--collect of a folder of mine: not exit 2"

# The command in help and in bash completion.
"$rubicon" help >"$work/out" 2>&1
grep -q "^  study  *[a-z]" "$work/out" || fail "rubicon help does not list study"
"$rubicon" help study >"$work/out" 2>&1 || fail "rubicon help study exits non-zero"
for option in --out --jobs --collect --slice --print-variant --slurm --no-wait --partition --time-limit --array-size --sbatch-arg; do
  grep -q -- "$option" "$work/out" || fail "help study lists no $option"
done
"$rubicon" completion bash >"$work/out" 2>&1
grep -q -- "--slurm --no-wait --partition --time-limit --array-size --sbatch-arg" "$work/out" || fail "completion does not know study's options"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "study tests passed"
