#!/usr/bin/env bash
# Runs the rubicon command as a user would and checks exit statuses, messages and outputs.
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# --version names the program and its version (the project's, from CMakeLists.txt) and exits 0.
"$rubicon" --version >"$work/out" 2>&1 || fail "--version exits non-zero: $(cat "$work/out")"
grep -qx "rubicon [0-9]*\.[0-9]*\.[0-9]*" "$work/out" || fail "--version says: $(cat "$work/out")"

# validate: good files pass, a bad one is located and exits 2.
"$rubicon" validate "$root"/robots/*.robot.yaml >"$work/out" 2>&1 || fail "validate of the shipped robots: $(cat "$work/out")"
cat >"$work/bad.robot.yaml" <<'YAML'
robot: bad
tool:
  parameters:
    z: {initial: 60, step: 0.5, min: 0, max: 50}
parts:
  hook: {box: [1, 1, 1]}
YAML
"$rubicon" validate "$work/bad.robot.yaml" >"$work/out" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "validate of a bad file exits $status, expected 2"
grep -q "bad.robot.yaml:4:18: error: initial value of tool.z (60 m) is outside its limits \[0 m, 50 m\]" "$work/out" ||
  fail "validate message: $(cat "$work/out")"
grep -q "^    4 |     z: {initial: 60" "$work/out" || fail "validate quotes the line: $(cat "$work/out")"

# validate: behaviour scripts are bound to the robot given with them.
"$rubicon" validate "$root"/robots/tower-crane.robot.yaml "$root"/behaviours/tower-crane.paper.motion >"$work/out" 2>&1 ||
  fail "validate of the paper script: $(cat "$work/out")"
grep -q "tower-crane.paper.motion: ok (for robot 'tower-crane')" "$work/out" || fail "script not bound: $(cat "$work/out")"
printf 'chain { move_to(z, max(z, 30 + goal(w))) };\nchain { move_to(x 1) };\n' >"$work/tower-crane.bad.motion"
"$rubicon" validate "$root"/robots/tower-crane.robot.yaml "$work/tower-crane.bad.motion" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "a bad script should exit 2"
grep -q "tower-crane.bad.motion:2:19: error: expected ',' after the parameter, found '1'" "$work/out" ||
  fail "script syntax message: $(cat "$work/out")"
"$rubicon" validate --robot "$root"/robots/tower-crane.robot.yaml "$work/tower-crane.bad.motion" >/dev/null 2>&1
[ $? -eq 2 ] || fail "--robot should bind too"

# steps: the engine demo writes its two files and exits 0.
"$rubicon" steps "$root/scenes/engine-demo/steps.yaml" -o "$work/demo" >"$work/out" 2>&1 || fail "steps demo: $(cat "$work/out")"
[ -s "$work/demo/steps.csv" ] && [ -s "$work/demo/summary.txt" ] || fail "steps demo outputs missing"
[ -z "$(ls -A "$work/demo" | grep -v -e steps.csv -e summary.txt -e rubicon-manifest.json)" ] || fail "steps demo left other files: $(ls -A "$work/demo")"
grep -q "^refused: 3$" "$work/demo/summary.txt" || fail "steps summary: $(cat "$work/demo/summary.txt")"
"$rubicon" steps "$root/scenes/engine-demo/steps.yaml" -o "$work/demo2" -q >/dev/null 2>&1
cmp -s "$work/demo/steps.csv" "$work/demo2/steps.csv" || fail "two runs of the same script differ"

# A bad script writes nothing, not even the output folder.
printf 'robots: {}\nsteps: [{robot: nobody, step: +x}]\n' >"$work/bad.steps.yaml"
"$rubicon" steps "$work/bad.steps.yaml" -o "$work/nothing" >"$work/out" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "bad step script exits $status, expected 2"
[ ! -e "$work/nothing" ] || fail "a failed run created its output folder"
grep -q "bad.steps.yaml:2:17: error: unknown robot 'nobody'; none are declared" "$work/out" || fail "bad script message: $(cat "$work/out")"

# simulate: the paper's panel writes its four files, all tasks feasible (exit 0).
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/panel" >"$work/out" 2>&1 || fail "simulate panel: $(cat "$work/out")"
for f in report.json timeline.csv summary.txt replay.rbr; do [ -s "$work/panel/$f" ] || fail "simulate did not write $f"; done
[ -z "$(ls -A "$work/panel" | grep -v -e report.json -e timeline.csv -e summary.txt -e replay.rbr -e rubicon-manifest.json)" ] ||
  fail "simulate left other files: $(ls -A "$work/panel")"
grep -q "^makespan: " "$work/out" || fail "simulate prints no summary: $(cat "$work/out")"
grep -q "^rejected: 0 of 2 tasks" "$work/out" || fail "simulate summary: $(cat "$work/out")"
# ... the same bytes every time; --json prints the report itself.
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/panel2" --json >"$work/panel.json" 2>/dev/null ||
  fail "simulate --json"
for f in report.json timeline.csv replay.rbr; do cmp -s "$work/panel/$f" "$work/panel2/$f" || fail "two simulations differ in $f"; done
cmp -s "$work/panel.json" "$work/panel/report.json" || fail "--json prints something other than report.json"
# ... --quiet prints the summary only.
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/panel3" -q >"$work/out" 2>&1
! grep -q "^wrote " "$work/out" || fail "--quiet still says what it wrote"

# --trace: trace.jsonl besides, and every other output the same bytes (the run id too).
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/traced" --trace -q >"$work/out" 2>&1 ||
  fail "simulate --trace: $(cat "$work/out")"
for f in report.json timeline.csv summary.txt replay.rbr; do cmp -s "$work/panel/$f" "$work/traced/$f" || fail "--trace changed $f"; done
head -1 "$work/traced/trace.jsonl" | grep -qx '{"format":"rubicon trace 1","plan":"paper-panel"}' || fail "trace header: $(head -1 "$work/traced/trace.jsonl")"
tail -1 "$work/traced/trace.jsonl" | grep -q '^{"event":"end","run_id":"[0-9a-f]*"}$' || fail "trace end: $(tail -1 "$work/traced/trace.jsonl")"
# explain: the worked trace of docs/motion-language.md, line for line.
"$rubicon" explain "$work/traced" T-panel >"$work/explained" 2>&1 || fail "explain: $(cat "$work/explained")"
sed -n '/<!-- worked trace: begin -->/,/<!-- worked trace: end -->/p' "$root/docs/motion-language.md" | sed '1,2d;$d' | sed '$d' >"$work/worked"
[ -s "$work/worked" ] || fail "docs/motion-language.md has no worked trace between its markers"
diff "$work/worked" "$work/explained" >"$work/diff" || fail "explain differs from the worked trace of docs/motion-language.md: $(cat "$work/diff")"
# ... a task the run does not have: exit 2, the nearest id suggested; a run without a trace; a
# trace cut short (the manifest's hash catches it); nothing written in any case.
"$rubicon" explain "$work/traced" T-panle >"$work/out" 2>&1
[ $? -eq 2 ] || fail "explain of an unknown task should exit 2"
grep -q "the run has no task 'T-panle' (did you mean 'T-panel'?)" "$work/out" || fail "explain unknown task: $(cat "$work/out")"
"$rubicon" explain "$work/panel" T-panel >"$work/out" 2>&1
[ $? -eq 2 ] || fail "explain of a run without a trace should exit 2"
grep -q "trace.jsonl: error: this run was simulated without --trace" "$work/out" || fail "explain without trace: $(cat "$work/out")"
cp -r "$work/traced" "$work/cut-trace"
head -c 5000 "$work/traced/trace.jsonl" >"$work/cut-trace/trace.jsonl"
"$rubicon" explain "$work/cut-trace" T-panel >"$work/out" 2>&1
[ $? -eq 2 ] || fail "explain of a cut trace should exit 2: $(cat "$work/out")"
grep -q "trace.jsonl" "$work/out" || fail "explain of a cut trace names the file: $(cat "$work/out")"
[ "$(ls -A "$work/cut-trace" | sort | tr '\n' ' ')" = "replay.rbr report.json rubicon-manifest.json summary.txt timeline.csv trace.jsonl " ] ||
  fail "explain wrote into the run: $(ls -A "$work/cut-trace")"
"$rubicon" explain "$work/nowhere" T-panel >"$work/out" 2>&1
[ $? -eq 2 ] || fail "explain of a missing folder should exit 2"

# Rejected tasks: exit 1, and the summary names each with its reason.
"$rubicon" simulate "$root/scenes/infeasible/predecessor-rejected.plan.yaml" -o "$work/rejected" >"$work/out" 2>&1
status=$?
[ "$status" -eq 1 ] || fail "a plan with rejected tasks exits $status, expected 1"
grep -q "T-east: out_of_reach: the placement of 'W-east' is out of reach" "$work/out" || fail "rejection summary: $(cat "$work/out")"
grep -q "T-span: predecessor_rejected: it comes after 'T-east'" "$work/out" || fail "rejection summary: $(cat "$work/out")"
[ -s "$work/rejected/report.json" ] || fail "a plan with rejected tasks still writes its report"

# check: fast feasibility, exit 1 with rejections, 0 without; --json is a report.
"$rubicon" check "$root/scenes/infeasible/over-capacity.plan.yaml" >"$work/out" 2>&1
[ $? -eq 1 ] || fail "check of the over-capacity plan should exit 1"
grep -q "T-heavy: over_capacity:" "$work/out" || fail "check message: $(cat "$work/out")"
"$rubicon" check "$root/scenes/paper-panel/panel.plan.yaml" --json >"$work/check.json" 2>&1 || fail "check of the panel: $(cat "$work/check.json")"
grep -q '"mode": "check"' "$work/check.json" || fail "check --json: $(head -5 "$work/check.json")"

# A bad plan: located error, exit 2, nothing written.
sed 's/hold: "translate(0, 0, 1.35)"/hould: "translate(0, 0, 1.35)"/' "$root/scenes/paper-panel/panel.plan.yaml" >"$work/bad.plan.yaml"
sed -i "s|\.\./\.\./|$root/|g" "$work/bad.plan.yaml"
"$rubicon" simulate "$work/bad.plan.yaml" -o "$work/nothing" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "a bad plan should exit 2"
[ ! -e "$work/nothing" ] || fail "a bad plan created its output folder"
grep -q "bad.plan.yaml:[0-9]*:[0-9]*: error: unknown key 'hould'" "$work/out" || fail "bad plan message: $(cat "$work/out")"
"$rubicon" validate "$work/bad.plan.yaml" >/dev/null 2>&1
[ $? -eq 2 ] || fail "validate of a bad plan should exit 2"
"$rubicon" validate "$root/scenes/paper-panel/panel.plan.yaml" >"$work/out" 2>&1 || fail "validate of the panel plan: $(cat "$work/out")"
grep -q "task plan 'paper-panel'" "$work/out" || fail "validate plan note: $(cat "$work/out")"
# ... and an output folder that exists keeps what it had when the run fails.
mkdir -p "$work/keep" && echo old >"$work/keep/report.json"
"$rubicon" simulate "$work/bad.plan.yaml" -o "$work/keep" >/dev/null 2>&1
[ "$(cat "$work/keep/report.json")" = old ] || fail "a failed run touched an existing report"
[ -z "$(ls -A "$work/keep" | grep -v report.json)" ] || fail "a failed run left files: $(ls -A "$work/keep")"

# compare: a table of the plans, and the same as CSV.
"$rubicon" compare "$root/scenes/paper-panel/panel.plan.yaml" "$root/scenes/infeasible/placement-occupied.plan.yaml" \
  --csv "$work/compare.csv" >"$work/out" 2>&1
[ $? -eq 1 ] || fail "compare with a rejected task should exit 1"
grep -q "^paper-panel " "$work/out" || fail "compare table: $(cat "$work/out")"
[ "$(wc -l <"$work/compare.csv")" -eq 3 ] || fail "compare CSV: $(cat "$work/compare.csv")"
grep -q "^placement-occupied,.*,2,1$" "$work/compare.csv" || fail "compare CSV row: $(cat "$work/compare.csv")"

# Usage errors exit 2 too.
"$rubicon" >/dev/null 2>&1
[ $? -eq 2 ] || fail "no subcommand should exit 2"
"$rubicon" validate "$work/does-not-exist.yaml" >/dev/null 2>&1
[ $? -eq 2 ] || fail "a missing file should exit 2"

# view: the viewer of a run, in RUN/viewer; the same bytes each time; simulate --viewer writes it too.
"$rubicon" view "$work/panel" >"$work/out" 2>&1 || fail "view of the panel: $(cat "$work/out")"
for f in index.html viewer.js viewer.css data.js; do [ -s "$work/panel/viewer/$f" ] || fail "view did not write viewer/$f"; done
grep -q "^open $work/panel/viewer/index.html in a browser" "$work/out" || fail "view does not say what to open: $(cat "$work/out")"
[ -z "$(ls -A "$work/panel" | grep '^\.')" ] || fail "view left hidden files: $(ls -A "$work/panel")"
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/panel-viewer" --viewer -q >/dev/null 2>&1 || fail "simulate --viewer"
for f in index.html viewer.js viewer.css data.js; do
  cmp -s "$work/panel/viewer/$f" "$work/panel-viewer/viewer/$f" || fail "view and simulate --viewer differ in $f"
done
"$rubicon" view "$work/panel" -o "$work/elsewhere" -q >"$work/out" 2>&1 || fail "view -o: $(cat "$work/out")"
[ -s "$work/elsewhere/data.js" ] && [ ! -s "$work/out" ] || fail "view -o -q: $(cat "$work/out")"
# ... with rejected tasks the viewer is still written and simulate still exits 1.
"$rubicon" simulate "$root/scenes/infeasible/predecessor-rejected.plan.yaml" -o "$work/rejected-viewer" --viewer -q >/dev/null 2>&1
[ $? -eq 1 ] || fail "simulate --viewer with rejected tasks should exit 1"
[ -s "$work/rejected-viewer/viewer/data.js" ] || fail "simulate --viewer with rejected tasks wrote no viewer"
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/nothing" --viewer --no-replay >"$work/out" 2>&1
[ $? -eq 2 ] || fail "--viewer with --no-replay should exit 2"
grep -q "needs the replay" "$work/out" || fail "--viewer --no-replay message: $(cat "$work/out")"
# ... a folder that is not a run: located, exit 2, nothing written.
mkdir -p "$work/not-a-run"
"$rubicon" view "$work/not-a-run" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "view of a folder without a run should exit 2"
grep -q "not-a-run: error: not a complete rubicon run: it has no rubicon-manifest.json" "$work/out" ||
  fail "view of a folder without a run: $(cat "$work/out")"
[ -z "$(ls -A "$work/not-a-run")" ] || fail "a failed view left files: $(ls -A "$work/not-a-run")"
# A run simulated with --no-replay has no replay to view.
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/no-replay" --no-replay -q >/dev/null 2>&1 || fail "--no-replay"
"$rubicon" view "$work/no-replay" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "view of a run without its replay should exit 2"
grep -q "replay.rbr: error: this run was simulated with --no-replay" "$work/out" || fail "view without a replay: $(cat "$work/out")"
[ -z "$(ls -A "$work/no-replay" | grep -v -e report.json -e timeline.csv -e summary.txt -e rubicon-manifest.json)" ] ||
  fail "a failed view left files: $(ls -A "$work/no-replay")"
"$rubicon" view "$work/does-not-exist" >/dev/null 2>&1
[ $? -eq 2 ] || fail "view of a missing folder should exit 2"

# audit: the panel's run as its replay shows it, clean (exit 0); --json is one object; it writes nothing.
ls -A "$work/panel" >"$work/before"
"$rubicon" audit "$work/panel" >"$work/out" 2>&1 || fail "audit of the panel: $(cat "$work/out")"
grep -q "^no penetration deeper than 5 mm (resolution 2.5 mm): [0-9,]* samples" "$work/out" || fail "audit summary: $(cat "$work/out")"
"$rubicon" audit "$work/panel" --json --tolerance 2 --resolution 5 >"$work/audit.json" 2>&1 || fail "audit --json: $(cat "$work/audit.json")"
grep -q '"clean": true' "$work/audit.json" && grep -q '"tolerance_mm": 2' "$work/audit.json" || fail "audit --json: $(cat "$work/audit.json")"
ls -A "$work/panel" | cmp -s - "$work/before" || fail "audit wrote into the run folder: $(ls -A "$work/panel")"
# ... a folder that is not a run, a replay cut short, a bad setting: located, exit 2, nothing written.
"$rubicon" audit "$work/not-a-run" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "audit of a folder without a run should exit 2"
grep -q "not-a-run: error: not a complete rubicon run" "$work/out" || fail "audit of a folder without a run: $(cat "$work/out")"
[ -z "$(ls -A "$work/not-a-run")" ] || fail "a failed audit left files: $(ls -A "$work/not-a-run")"
"$rubicon" audit "$work/no-replay" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "audit of a run without its replay should exit 2"
grep -q "replay.rbr: error: this run was simulated with --no-replay" "$work/out" || fail "audit without a replay: $(cat "$work/out")"
cp -r "$work/panel" "$work/cut" && rm -rf "$work/cut/viewer"
head -c 5000 "$work/panel/replay.rbr" >"$work/cut/replay.rbr"
"$rubicon" audit "$work/cut" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "audit of a truncated replay should exit 2"
grep -q "cut/replay.rbr: error: this is not the replay.rbr of run [0-9a-f]*: its bytes differ" "$work/out" || fail "audit of a truncated replay: $(cat "$work/out")"
"$rubicon" audit "$work/panel" --resolution 0 >"$work/out" 2>&1
[ $? -eq 2 ] || fail "audit --resolution 0 should exit 2"
grep -q "rubicon audit: --resolution 0 mm" "$work/out" || fail "audit --resolution 0: $(cat "$work/out")"

# report: RUN/report.html, or -o FILE; every task in it; the rejected ones with their reasons.
"$rubicon" report "$work/panel" >"$work/out" 2>&1 || fail "report of the panel: $(cat "$work/out")"
grep -q "^wrote $work/panel/report.html" "$work/out" || fail "report does not say what it wrote: $(cat "$work/out")"
grep -q 'id="task-T-panel"' "$work/panel/report.html" || fail "the report has no row for T-panel"
"$rubicon" report "$work/rejected" -o "$work/rejected.html" -q >/dev/null 2>&1 || fail "report -o"
grep -q "it comes after &#39;T-east&#39;, which was rejected" "$work/rejected.html" || fail "the report does not give the rejection's reason"
"$rubicon" report "$work/no-replay" -o "$work/no-replay/x.html" >/dev/null 2>&1 || fail "report needs no replay"
# A report.json from another run, or changed since: refused, naming it.
cp "$work/rejected/report.json" "$work/no-replay/report.json"
"$rubicon" report "$work/no-replay" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "report of a folder mixing two runs should exit 2"
grep -q "no-replay/report.json: error: this is not the report.json of run [0-9a-f]*: its bytes differ" "$work/out" ||
  fail "report of a mixed folder: $(cat "$work/out")"
[ ! -e "$work/no-replay/report.html" ] || fail "a failed report wrote its file"

# generate-building reads the robot files it lays the building out for: the default demo is the
# shipped plan byte for byte; a robot file it cannot read is a located error, exit 2, nothing
# written; --crane names a crane of the user's own, which the plan then names.
mkdir -p "$work/gen"
"$rubicon" generate-building -o "$work/gen/b.plan.yaml" -q >"$work/out" 2>&1 || fail "generate-building: $(cat "$work/out")"
# (The two name the shipped folders from different places: compare all but that.)
sed -E 's#"\.\./\.\./(robots|behaviours)/#"ROOT/\1/#' "$root/scenes/demo-building/building.plan.yaml" >"$work/gen/shipped.plan.yaml"
sed -E 's#"[^"]*/(robots|behaviours)/#"ROOT/\1/#' "$work/gen/b.plan.yaml" >"$work/gen/b-rooted.plan.yaml"
cmp -s "$work/gen/b-rooted.plan.yaml" "$work/gen/shipped.plan.yaml" || fail "generate-building differs from the shipped plan"
"$rubicon" generate-building -o "$work/gen/missing.plan.yaml" --crane "$work/gen/no-such.robot.yaml" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "generate-building with a missing crane file should exit 2"
[ ! -e "$work/gen/missing.plan.yaml" ] || fail "generate-building with a missing crane file wrote its plan"
grep -q "no-such.robot.yaml" "$work/out" || fail "missing crane file message: $(cat "$work/out")"
sed 's/^  max: 16 t$/  max: 16 q/' "$root/robots/tower-crane.robot.yaml" >"$work/gen/bad-crane.robot.yaml"
"$rubicon" generate-building -o "$work/gen/bad.plan.yaml" --crane "$work/gen/bad-crane.robot.yaml" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "generate-building with an invalid crane file should exit 2: $(cat "$work/out")"
[ ! -e "$work/gen/bad.plan.yaml" ] || fail "generate-building with an invalid crane file wrote its plan"
grep -q "bad-crane.robot.yaml:[0-9]*:[0-9]*: error:" "$work/out" || fail "invalid crane file message: $(cat "$work/out")"
"$rubicon" generate-building -o "$work/gen/tow.plan.yaml" --crane "$root/robots/tow-motor.robot.yaml" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "generate-building with a forklift for a crane should exit 2"
grep -q "tow-motor.robot.yaml:[0-9]*:[0-9]*: error: robot file .* which the building generator needs of a tower crane" "$work/out" || fail "not-a-crane message: $(cat "$work/out")"
cp "$root/robots/tower-crane.robot.yaml" "$work/gen/my-crane.robot.yaml"
"$rubicon" generate-building -o "$work/gen/mine.plan.yaml" -q --crane "$work/gen/my-crane.robot.yaml" >"$work/out" 2>&1 ||
  fail "generate-building --crane: $(cat "$work/out")"
grep -q 'robot: "my-crane.robot.yaml"' "$work/gen/mine.plan.yaml" || fail "--crane not named in the plan: $(grep robot: "$work/gen/mine.plan.yaml")"
"$rubicon" check "$work/gen/mine.plan.yaml" >"$work/out" 2>&1 || fail "check of the plan for my crane: $(tail -3 "$work/out")"

if [ "$failures" -gt 0 ]; then
  echo "$failures command-line checks failed"
  exit 1
fi
echo "all command-line checks passed"
