#!/usr/bin/env bash
# `rubicon import csv` as a user runs it (docs/import.md): the shipped example's round trip
# (CSV -> plan -> validate -> simulate), the same bytes twice, and bad tables: each a located
# error, exit 2, nothing written (no new file; an existing plan unchanged).
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
example=$root/scenes/import-example

# The round trip: the plan validates, and is built with nothing rejected (exit 0).
"$rubicon" import csv "$example/components.csv" --base "$example/base.plan.yaml" --delivery-areas "$example/delivery-areas.csv" \
  -o "$work/plans/building.plan.yaml" >"$work/out" 2>&1 || fail "import of the example: $(cat "$work/out")"
grep -qx "wrote $work/plans/building.plan.yaml: 28 components and their tasks on 4 floors" "$work/out" || fail "import says: $(cat "$work/out")"
# Written in another folder than the example, it names the robot files from there.
"$rubicon" validate "$work/plans/building.plan.yaml" >"$work/out" 2>&1 || fail "validate of the imported plan: $(cat "$work/out")"
"$rubicon" simulate "$work/plans/building.plan.yaml" -o "$work/run" -q >"$work/out" 2>&1 || fail "simulate of the imported plan: $(cat "$work/out")"
grep -q "^rejected: 0 of 32 tasks" "$work/run/summary.txt" || fail "imported plan's summary: $(cat "$work/run/summary.txt")"
# The same inputs, the same bytes (the plans are in folders of the same depth); again over its own
# earlier plan, which it may replace.
"$rubicon" import csv "$example/components.csv" --base "$example/base.plan.yaml" --delivery-areas "$example/delivery-areas.csv" \
  -o "$work/plans2/again.plan.yaml" -q >/dev/null 2>&1 || fail "second import"
"$rubicon" import csv "$example/components.csv" --base "$example/base.plan.yaml" --delivery-areas "$example/delivery-areas.csv" \
  -o "$work/plans2/again.plan.yaml" -q >/dev/null 2>&1 || fail "an import over its own plan is refused"
cmp -s "$work/plans/building.plan.yaml" "$work/plans2/again.plan.yaml" || fail "two imports of the same table differ"

# A base plan of our own, its paths absolute, for the bad tables.
sed "s#\.\./\.\./#$root/#" "$example/base.plan.yaml" >"$work/base.plan.yaml"
header='id,kind,floor,size_x_m,size_y_m,size_z_m,mass_t,x_m,y_m,z_m,delivery,after'
good='A,wall_panel,1,1,0.2,1,1,10,-8,0.7,"translate(3, -20, 1.7)",'
printf '%s\n%s\n' "$header" "$good" >"$work/good.csv"
"$rubicon" import csv "$work/good.csv" --base "$work/base.plan.yaml" -o "$work/good.plan.yaml" -q >"$work/out" 2>&1 ||
  fail "a one-row table: $(cat "$work/out")"
"$rubicon" validate "$work/good.plan.yaml" >/dev/null 2>&1 || fail "the one-row plan does not validate"

echo "a plan of mine" >"$work/mine.plan.yaml"
cp "$work/mine.plan.yaml" "$work/mine.before"
# bad NAME TABLE EXPECTED: exit 2, the message, no new plan, and the user's plan as it was.
bad() {
  local name=$1 table=$2 expected=$3
  printf '%s' "$table" >"$work/$name.csv"
  "$rubicon" import csv "$work/$name.csv" --base "$work/base.plan.yaml" -o "$work/$name.plan.yaml" >"$work/out" 2>&1
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2"
  grep -qF -- "$expected" "$work/out" || fail "$name: message: $(cat "$work/out")"
  [ ! -e "$work/$name.plan.yaml" ] || fail "$name: a plan was written"
  "$rubicon" import csv "$work/$name.csv" --base "$work/base.plan.yaml" -o "$work/mine.plan.yaml" --force >/dev/null 2>&1
  cmp -s "$work/mine.plan.yaml" "$work/mine.before" || fail "$name: the existing plan was changed"
}
bad missing-column "id,kind,floor,size_x_m,size_y_m,size_z_m,x_m,y_m,z_m,delivery
A,wall,1,1,1,1,10,-8,0.7,\"translate(3, -20, 1.7)\"
" "missing-column.csv:1:1: error: a column is missing: the header names none for the mass: 'mass' or 'density'"
bad unit "${header/mass_t/mass_m}
$good
" "unit.csv:1:42: error: the unit 'm' is a length, but column 'mass' holds a mass (kg, t)"
bad duplicate "$header
$good
${good/10,-8/12,-8}
" "duplicate.csv:3:1: error: row 3: duplicate component id 'A' (row 2 has it already)"
bad number "$header
${good/,10,-8,/,10 m,-8,}
" "number.csv:2:26: error: row 2, column 'x': '10 m' is not a number; expected a length as a plain number (its unit is in the header)"
bad predecessor "$header
${good}B
" "predecessor.csv:2:61: error: row 2, column 'after': unknown component or task 'B'"
bad cycle "$header
${good}B
B${good:1}A
" "cycle.csv:3:61: error: row 3, column 'after': a cycle of predecessors: 'A' (row 2), which comes after 'B' (row 3), which comes after 'A'"
bad quote "$header
${good/translate(3, -20, 1.7)\"/translate(3, -20, 1.7)}
" "quote.csv:2:36: error: this quoted field is never closed"
bad transform "$header
${good/1.7)/1.7) * rotat_z(9)}
" "transform.csv:2:62: error: unknown transform 'rotat_z'"

# The task and mesh columns (docs/import.md, "Tasks"): a wall staged on a laydown area and grouted,
# a y-up mesh in millimetres held at its top; the plan validates and is built with nothing rejected.
printf 'name,x_m,y_m,z_m,yaw_deg\ntruck-1,3,-20,1.2,\nlaydown,12,-10,0,0\n' >"$work/areas.csv"
# A box of 1000 x 1000 x 200 mm, its height along the file's y, its frame at its base.
{
  for v in "-500 0 -100" "-500 0 100" "-500 1000 -100" "-500 1000 100" "500 0 -100" "500 0 100" "500 1000 -100" "500 1000 100"; do echo "v $v"; done
  printf 'f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n'
} >"$work/box.obj"
cat >"$work/tasks.csv" <<'CSV'
id,kind,floor,size_x_m,size_y_m,size_z_m,mesh,mesh_units,mesh_scale,mesh_up,mass_t,x_m,y_m,z_m,delivery,stage,stage_hold,task_hold,work,work_duration_min
A,wall_panel,1,1,0.2,1,,,,,1,10,-8,0.5,truck-1,laydown,"translate(0, 0, 1.5)",,grout,30
M,bracket,1,,,,box.obj,mm,1,y,0.4,12,-8,0,"translate(3, -20, 1.2)",,,"translate(0, 0, 1)",,
CSV
"$rubicon" import csv "$work/tasks.csv" --base "$work/base.plan.yaml" --delivery-areas "$work/areas.csv" -o "$work/tasks.plan.yaml" -q \
  >"$work/out" 2>&1 || fail "import of the task columns: $(cat "$work/out")"
for line in '  - id: T-A-stage' '    place: "translate(12, -10, 0.5)"' '    hold: "translate(0, 0, 1.5)"' \
  '    final: false' '    after: [T-A-stage]' '  - id: T-A-grout' '    duration: 30 min' '    after: [T-A]' \
  '    mesh: {file: "box.obj", units: "mm", scale: 1, up: y}' '    hold: "translate(0, 0, 1)"'; do
  grep -qxF -- "$line" "$work/tasks.plan.yaml" || fail "the task columns' plan has no line '$line': $(cat "$work/tasks.plan.yaml")"
done
"$rubicon" validate "$work/tasks.plan.yaml" >"$work/out" 2>&1 || fail "validate of the task columns' plan: $(cat "$work/out")"
"$rubicon" simulate "$work/tasks.plan.yaml" -o "$work/tasks-run" -q >"$work/out" 2>&1 || fail "simulate of the task columns' plan: $(cat "$work/out")"
grep -q "^rejected: 0 of 4 tasks" "$work/tasks-run/summary.txt" || fail "the task columns' summary: $(cat "$work/tasks-run/summary.txt")"
# Their bad cells.
bad stage "${header},stage
${good},dock
" "stage.csv:2:62: error: row 2, column 'stage': 'dock' names a delivery area, but none are given (--delivery-areas FILE)"
bad stage-robot "${header},stage,stage_robot
${good},\"translate(12, -10, 0.5)\",crane-9
" "stage-robot.csv:2:88: error: row 2, column 'stage_robot': the base plan has no robot 'crane-9'; did you mean 'crane-1'?"
bad task-hold "${header},task_hold
${good},\"translat(0, 0, 1)\"
" "task-hold.csv:2:63: error: unknown transform 'translat'"
bad work "${header},work
${good},grout
" "work.csv:2:62: error: row 2, column 'work': crew work needs its duration in 'work_duration'"
bad mesh-up "id,kind,floor,mesh,mesh_up,mass_t,x_m,y_m,z_m,delivery
M,bracket,1,box.obj,x,1,12,-8,0,\"translate(3, -20, 1.2)\"
" "mesh-up.csv:2:21: error: row 2, column 'mesh_up': 'x' is not an up axis; expected 'y' or 'z'"

# A plan that is not one import wrote is not replaced without --force.
"$rubicon" import csv "$work/good.csv" --base "$work/base.plan.yaml" -o "$work/mine.plan.yaml" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "import over a file of the user's is not refused"
cmp -s "$work/mine.plan.yaml" "$work/mine.before" || fail "import changed a file of the user's"
# The table is an input: never written over, not even with --force.
"$rubicon" import csv "$work/good.csv" --base "$work/base.plan.yaml" -o "$work/good.csv" --force >"$work/out" 2>&1
[ $? -eq 2 ] || fail "import over its own table is not refused"
# --units states bare columns' units once; one it does not know is an error.
printf 'id,kind,floor,size_x,size_y,size_z,mass,x,y,z,delivery\nA,w,1,1000,200,1000,1,10000,-8000,700,"translate(3, -20, 1.7)"\n' >"$work/mm.csv"
"$rubicon" import csv "$work/mm.csv" --base "$work/base.plan.yaml" -o "$work/mm.plan.yaml" --units mm,t -q >"$work/out" 2>&1 || fail "--units mm,t: $(cat "$work/out")"
grep -q 'placement: "translate(10, -8, 0.7)"' "$work/mm.plan.yaml" || fail "--units mm: $(cat "$work/mm.plan.yaml")"
grep -q 'mass: 1 t' "$work/mm.plan.yaml" || fail "--units t: $(cat "$work/mm.plan.yaml")"
"$rubicon" import csv "$work/mm.csv" --base "$work/base.plan.yaml" -o "$work/mm2.plan.yaml" --units mm,furlong >"$work/out" 2>&1
[ $? -eq 2 ] && grep -q "rubicon import: --units: 'furlong' is not a unit" "$work/out" || fail "--units furlong: $(cat "$work/out")"
[ ! -e "$work/mm2.plan.yaml" ] || fail "--units furlong wrote a plan"

# help and the completion know the command.
"$rubicon" help import >"$work/out" 2>&1 || fail "help import"
grep -q -- "--delivery-areas" "$work/out" || fail "help import lists no --delivery-areas: $(cat "$work/out")"
"$rubicon" completion bash | grep -q -- "--delivery-areas" || fail "the completion does not know import's options"

[ "$failures" -eq 0 ] && echo "import tests passed"
exit $((failures > 0))
