#!/usr/bin/env bash
# Schedules from the command line (docs/schedules.md): a plan on an MS Project schedule simulated
# and exported as MS Project XML and CSV, the export linked back into the plan; bad schedules and
# bad exports refused (exit 2) with nothing written; the resources choosing the agents.
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

mkdir -p "$work/plans" "$work/schedules"
cp "$root/tests/data/plans/crews-on-a-schedule.plan.yaml" "$work/plans/"
cp "$root/tests/data/schedules/erection.xml" "$work/schedules/"
plan="$work/plans/crews-on-a-schedule.plan.yaml"

"$rubicon" simulate "$plan" -o "$work/run" --no-replay -q >"$work/out" 2>&1 || fail "simulate: $(cat "$work/out")"
"$rubicon" export "$work/run" --msproject "$work/out.xml" --csv "$work/out.csv" --start 2027-03-01T07:30 >"$work/out" 2>&1 ||
  fail "export: $(cat "$work/out")"
grep -q "^wrote $work/out.xml: 3 tasks from 2027-03-01T07:30$" "$work/out" || fail "export says: $(cat "$work/out")"
# G-2: after Do G-1 (2 h), a 1 h lag and Cure (3 h), 1.5 h long.
grep -qx "G-2,crew,crew-b,crew-b,,21600.000,27000.000,5400.000,2027-03-01T13:30:00,2027-03-01T15:00:00,G-1+14400.000,true," "$work/out.csv" ||
  fail "the CSV: $(cat "$work/out.csv")"
grep -q "<StartDate>2027-03-01T07:30:00</StartDate>" "$work/out.xml" || fail "the XML's start: $(head -12 "$work/out.xml")"
# The same run exported twice: the same bytes; an export replaces its own earlier file.
"$rubicon" export "$work/run" --msproject "$work/again.xml" --start 2027-03-01T07:30 -q >/dev/null 2>&1 || fail "second export"
cmp -s "$work/out.xml" "$work/again.xml" || fail "two exports of one run differ"
"$rubicon" export "$work/run" --msproject "$work/out.xml" --start 2027-03-01T07:30 -q >"$work/out" 2>&1 || fail "re-export: $(cat "$work/out")"

# In again: the export linked by its field Text1 gives the same run.
cp "$work/out.xml" "$work/schedules/erection.xml"
sed -i 's/link: {by: name, pattern: "Do {task}"}/link: {by: field, field: Text1}/' "$plan"
"$rubicon" simulate "$plan" -o "$work/run2" --no-replay -q >"$work/out" 2>&1 || fail "simulate on the export: $(cat "$work/out")"
"$rubicon" export "$work/run2" --csv "$work/out2.csv" --start 2027-03-01T07:30 -q >/dev/null 2>&1 || fail "export of run2"
cmp -s "$work/out.csv" "$work/out2.csv" || fail "the schedule in again differs: $(diff "$work/out.csv" "$work/out2.csv")"

# Resources choose the agents: the export's own assignments, read by name, give the same run.
sed -i 's/link: {by: field, field: Text1}/link: {by: field, field: Text1}, resources: {by: name}/' "$plan"
"$rubicon" simulate "$plan" -o "$work/run3" --no-replay -q >"$work/out" 2>&1 || fail "simulate with resources: $(cat "$work/out")"
"$rubicon" export "$work/run3" --csv "$work/out3.csv" --start 2027-03-01T07:30 -q >/dev/null 2>&1 || fail "export of run3"
cmp -s "$work/out.csv" "$work/out3.csv" || fail "the schedule's resources changed the run: $(diff "$work/out.csv" "$work/out3.csv")"

# Bad schedules: located, exit 2, no run folder.
bad() {  # name, xml, expected message (a grep pattern)
    printf '%s' "$2" >"$work/schedules/erection.xml"
    "$rubicon" simulate "$plan" -o "$work/bad-$1" --no-replay >"$work/out" 2>&1
    local status=$?
    [ "$status" -eq 2 ] || fail "$1: simulate exits $status, expected 2"
    [ ! -e "$work/bad-$1" ] || fail "$1: a refused plan wrote its run folder"
    grep -q "$3" "$work/out" || fail "$1: $(cat "$work/out")"
}
head='<?xml version="1.0"?>
<Project xmlns="http://schemas.microsoft.com/project"><Tasks>
'
t1='<Task><UID>1</UID><Name>G-1</Name><Duration>PT1H0M0S</Duration><ExtendedAttribute><FieldID>188743731</FieldID><Value>G-1</Value></ExtendedAttribute>'
bad missing-task "$head$t1<PredecessorLink><PredecessorUID>9</PredecessorUID></PredecessorLink></Task>
</Tasks></Project>" "erection.xml:3:149: error: task UID 1 'G-1': its predecessor UID 9 is no task of the file"
bad duration "$head<Task><UID>1</UID><Name>G-1</Name><Duration>8 hours</Duration></Task>
</Tasks></Project>" "erection.xml:3:35: error: task UID 1 'G-1': its Duration '8 hours' is not an ISO 8601 duration"
bad truncated "$head$t1" "erection.xml:3:.*: error: not well-formed XML"
t2='<Task><UID>2</UID><Name>G-2</Name><ExtendedAttribute><FieldID>188743731</FieldID><Value>G-2</Value></ExtendedAttribute><PredecessorLink><PredecessorUID>1</PredecessorUID></PredecessorLink></Task>'
bad cycle "$head$t1<PredecessorLink><PredecessorUID>2</PredecessorUID></PredecessorLink></Task>
$t2
</Tasks></Project>" "error: the schedule's links form a cycle: UID 1 -> UID 2 -> UID 1"
bad no-such-component "$head<Task><UID>1</UID><Name>G-1</Name><ExtendedAttribute><FieldID>188743731</FieldID><Value>W-9</Value></ExtendedAttribute></Task>
</Tasks></Project>" "erection.xml:3:1: error: task UID 1 'G-1': its field Text1 names 'W-9', neither a task nor a component of the plan"
resources='<Resources><Resource><UID>1</UID><Name>Gang Z</Name></Resource></Resources>'
bad unknown-resource "$head$t1</Task>
</Tasks>$resources<Assignments><Assignment><TaskUID>1</TaskUID><ResourceUID>1</ResourceUID></Assignment></Assignments></Project>" \
  "erection.xml:4:97: error: task UID 1 'G-1': it is assigned resource 'Gang Z', and the plan has no agent 'Gang Z'"

# Bad exports: nothing written.
"$rubicon" export "$work/run" --csv "$work/never.csv" --start 2027-02-30T08:00 >"$work/out" 2>&1
[ $? -eq 2 ] || fail "a bad --start should exit 2"
[ ! -e "$work/never.csv" ] || fail "a bad --start wrote the CSV"
grep -q "rubicon export: --start is a date and time YYYY-MM-DDThh:mm" "$work/out" || fail "bad --start says: $(cat "$work/out")"
"$rubicon" export "$work/run" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "export with nothing to export should exit 2"
echo "not ours" >"$work/theirs.csv"
"$rubicon" export "$work/run" --csv "$work/theirs.csv" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "export over a file of another kind should exit 2"
[ "$(cat "$work/theirs.csv")" = "not ours" ] || fail "export replaced a file of another kind"

# A run on a calendar is exported from the calendar's start, not from the default date.
"$rubicon" simulate "$root/scenes/calendar/panel-shift.plan.yaml" -o "$work/shift" --no-replay -q >"$work/out" 2>&1 ||
  fail "simulate on a calendar: $(cat "$work/out")"
"$rubicon" export "$work/shift" --csv "$work/shift.csv" >"$work/out" 2>&1 || fail "export of a run on a calendar: $(cat "$work/out")"
grep -q "^T-standing,robot,.*,0.000,.*,2027-04-30T16:50:00," "$work/shift.csv" ||
  fail "a run on a calendar starts at the calendar's start: $(head -2 "$work/shift.csv")"

[ "$failures" -eq 0 ] && echo "schedule command-line tests passed"
exit $((failures > 0))
