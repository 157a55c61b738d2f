#!/usr/bin/env bash
# The command line as a new user meets it: help, mistakes and their suggestions, progress on
# long work (on a terminal and in a log), and the bash completion (docs/cli.md).
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# Runs rubicon with the arguments given; its status in $status, what it printed in $work/out.
run() {
  "$rubicon" "$@" >"$work/out" 2>&1
  status=$?
}

# A typo'd command: the nearest one, exit 2.
run simulat "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/x"
[ "$status" -eq 2 ] || fail "a typo'd command exits $status, expected 2"
grep -qx "rubicon: unknown command 'simulat'; did you mean 'simulate'?" "$work/out" || fail "typo'd command says: $(cat "$work/out")"
! grep -q "A subcommand is required" "$work/out" || fail "typo'd command still says a subcommand is required"
# ... nothing near: the list of commands.
run frobnicate
[ "$status" -eq 2 ] || fail "an unknown command exits $status, expected 2"
grep -q "rubicon: unknown command 'frobnicate'; the commands are validate, steps, simulate, .* or completion" "$work/out" ||
  fail "unknown command says: $(cat "$work/out")"
# ... no command at all.
run
[ "$status" -eq 2 ] || fail "no command exits $status, expected 2"
grep -q "rubicon: no command given; the commands are validate, steps, simulate" "$work/out" || fail "no command says: $(cat "$work/out")"

# A typo'd option of the command given (long, with a value, and global), exit 2.
run simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/x" --vidoe "$work/x.mp4"
[ "$status" -eq 2 ] || fail "a typo'd option exits $status, expected 2"
grep -qx "rubicon simulate: unknown option '--vidoe'; did you mean '--video'?" "$work/out" || fail "typo'd option says: $(cat "$work/out")"
grep -qx "run 'rubicon help simulate' for its options" "$work/out" || fail "typo'd option does not point to help: $(cat "$work/out")"
[ ! -e "$work/x" ] || fail "a bad command line wrote its output"
run render "$work" --camera=follow --gird-spacing=2
grep -qx "rubicon render: unknown option '--gird-spacing'; did you mean '--grid-spacing'?" "$work/out" || fail "option=value typo says: $(cat "$work/out")"
run check "$root/scenes/paper-panel/panel.plan.yaml" --quite
grep -qx "rubicon check: unknown option '--quite'; did you mean '--quiet'?" "$work/out" || fail "global option typo says: $(cat "$work/out")"
run --quite
[ "$status" -eq 2 ] || fail "a typo'd global option without a command exits $status, expected 2"
grep -qx "rubicon: unknown option '--quite'; did you mean '--quiet'?" "$work/out" || fail "global option typo without a command says: $(cat "$work/out")"
run audit "$work" --zzzzzzzzz
[ "$status" -eq 2 ] || fail "an unknown option exits $status, expected 2"
grep -qx "rubicon audit: unknown option '--zzzzzzzzz'" "$work/out" || fail "unknown option says: $(cat "$work/out")"
# ... a bad value of an option with choices: the choices, or the nearest.
run render "$work" --video "$work/x.mp4" --camera overveiw
[ "$status" -eq 2 ] || fail "a bad --camera exits $status, expected 2"
grep -q "rubicon render: --camera: 'overveiw' is not one of its choices; did you mean 'overview'?" "$work/out" || fail "bad --camera says: $(cat "$work/out")"
run render "$work" --video "$work/x.mp4" --gl vulkan
grep -q "rubicon render: --gl: 'vulkan' is not one of its choices; expected auto, osmesa or egl" "$work/out" || fail "bad --gl says: $(cat "$work/out")"

# rubicon help: the commands; rubicon help CMD: its options, as --help prints them.
run help
[ "$status" -eq 0 ] || fail "rubicon help exits $status"
for c in validate steps simulate check compare generate-building render export view report explain audit help completion; do
  grep -q "^  $c  *[a-z]" "$work/out" || fail "rubicon help does not list $c: $(cat "$work/out")"
done
run help simulate
[ "$status" -eq 0 ] || fail "rubicon help simulate exits $status"
cp "$work/out" "$work/help-simulate"
"$rubicon" simulate --help >"$work/out" 2>&1
cmp -s "$work/out" "$work/help-simulate" || fail "rubicon help simulate and simulate --help differ"
grep -q -- "--video" "$work/help-simulate" || fail "help simulate lists no --video: $(cat "$work/help-simulate")"
run help simulat
[ "$status" -eq 2 ] || fail "help of a typo'd command exits $status, expected 2"
grep -qx "rubicon help: unknown command 'simulat'; did you mean 'simulate'?" "$work/out" || fail "help simulat says: $(cat "$work/out")"

# Usage names the program, not the path it was started by.
for c in "" simulate render; do
  "$rubicon" $c --help >"$work/out" 2>&1
  grep -q "^Usage: rubicon\b" "$work/out" || fail "usage of '$c': $(grep Usage "$work/out")"
  ! grep -q "$rubicon" "$work/out" || fail "usage of '$c' shows the program's path"
done

# Every command's help is readable: enums list their choices, flags show no {false}.
for c in "" validate steps simulate check compare generate-building render export view report explain audit help completion; do
  "$rubicon" $c --help >"$work/out" 2>&1 || fail "rubicon $c --help exits non-zero"
  ! grep -q -e "ENUM:" -e "value in {" -e "{false}" -e "{true}" -e "->" "$work/out" || fail "garbled help of '$c': $(grep -e ENUM -e '{false}' -e '->' "$work/out")"
done
"$rubicon" render --help >"$work/out" 2>&1
grep -q -- "--camera {overview,operator,follow}=overview" "$work/out" || fail "render --camera help: $(grep -- --camera "$work/out")"
grep -q -- "--gl {auto,osmesa,egl}=auto" "$work/out" || fail "render --gl help: $(grep -- --gl "$work/out")"
grep -q -- "--no-grid  *no grid on the ground" "$work/out" || fail "render --no-grid help: $(grep -- --no-grid "$work/out")"
grep -q -- "--preset {ultrafast,superfast,veryfast,faster,fast,medium,slow,slower,veryslow,placebo}=veryfast" "$work/out" ||
  fail "render --preset help: $(grep -- --preset "$work/out")"
"$rubicon" generate-building --help >"$work/out" 2>&1
grep -q -- "--order {farthest-first,along-the-building}=farthest-first" "$work/out" || fail "--order help: $(grep -- --order "$work/out")"
# ... and the choices still work, in any case; --no-grid still switches the grid off.
"$rubicon" -q generate-building -o "$work/a.plan.yaml" --order ALONG-the-building >"$work/out" 2>&1 || fail "--order along-the-building: $(cat "$work/out")"
"$rubicon" -q generate-building -o "$work/b.plan.yaml" >/dev/null 2>&1
! cmp -s "$work/a.plan.yaml" "$work/b.plan.yaml" || fail "--order along-the-building made the default plan"

"$rubicon" -q simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/run" >/dev/null 2>&1 || fail "simulate the panel"
small=(--width 64 --height 36)
"$rubicon" -q render "$work/run" --overview "${small[@]}" >/dev/null 2>&1 && cp "$work/run/stills/overview.png" "$work/grid.png"
"$rubicon" -q render "$work/run" --overview "${small[@]}" --no-grid >/dev/null 2>&1 || fail "render --no-grid"
! cmp -s "$work/run/stills/overview.png" "$work/grid.png" || fail "--no-grid drew the grid"
"$rubicon" -q render "$work/run" --stills T-panel "${small[@]}" >/dev/null 2>&1 && cp "$work/run/stills/T-panel-0-start.png" "$work/start.png"
"$rubicon" -q render "$work/run" --stills T-panel "${small[@]}" --camera OPERATOR >/dev/null 2>&1 || fail "render --camera OPERATOR"
! cmp -s "$work/run/stills/T-panel-0-start.png" "$work/start.png" || fail "--camera operator drew the overview camera"

# Progress when standard error is not a terminal: a line every interval, with elapsed time and
# an estimate, and a last one; on standard error only.
RUBICON_PROGRESS_SECONDS=0.2 "$rubicon" render "$work/run" --video "$work/a.mp4" --width 320 --height 180 --speed 30 >"$work/stdout" 2>"$work/stderr" ||
  fail "render --video: $(cat "$work/stderr")"
grep -Eq "^progress: [0-9]+/[0-9]+ frames  [0-9]+:[0-9]{2} elapsed, about [0-9]+:[0-9]{2} left$" "$work/stderr" ||
  fail "no progress line on standard error: $(cat "$work/stderr")"
grep -Eq "^progress: ([0-9]+)/\1 frames  done in [0-9]+:[0-9]{2}$" "$work/stderr" || fail "no last progress line: $(cat "$work/stderr")"
! grep -Ev "^progress: " "$work/stderr" | grep -q . || fail "standard error has other lines: $(cat "$work/stderr")"
! grep -q "progress" "$work/stdout" || fail "progress on standard output: $(cat "$work/stdout")"
# ... simulate's tasks likewise, and its outputs are the same bytes as a run without progress.
"$rubicon" -q generate-building -o "$work/small.plan.yaml" --stories 1 --units 2 >/dev/null 2>&1 || fail "generate a small building"
RUBICON_PROGRESS_SECONDS=0.1 "$rubicon" simulate "$work/small.plan.yaml" -o "$work/small" >"$work/stdout" 2>"$work/stderr" ||
  fail "simulate the small building: $(cat "$work/stderr")"
grep -Eq "^progress: [0-9]+/[0-9]+ tasks  process time [0-9.]+ h  [0-9]+:[0-9]{2} elapsed" "$work/stderr" || fail "simulate prints no progress line: $(cat "$work/stderr")"
grep -Eq "^progress: ([0-9]+)/\1 tasks  process time [0-9.]+ h  done in [0-9]+:[0-9]{2}$" "$work/stderr" || fail "simulate's last progress line: $(cat "$work/stderr")"
! grep -q "progress" "$work/stdout" || fail "simulate's progress on standard output: $(cat "$work/stdout")"
"$rubicon" -q simulate "$work/small.plan.yaml" -o "$work/small-quiet" >/dev/null 2>&1
for f in report.json timeline.csv summary.txt replay.rbr; do cmp -s "$work/small/$f" "$work/small-quiet/$f" || fail "progress changed $f"; done
# ... the audit's hours, the last line when all are audited.
RUBICON_PROGRESS_SECONDS=0.1 "$rubicon" audit "$work/small" --resolution 25 >"$work/stdout" 2>"$work/stderr" || fail "audit the small building: $(cat "$work/stderr")"
grep -Eq "^progress: [0-9]+/[0-9]+ h of process time audited  [0-9]+:[0-9]{2} elapsed" "$work/stderr" || fail "audit prints no progress line: $(cat "$work/stderr")"
grep -Eq "^progress: ([0-9]+)/\1 h of process time audited  done in [0-9]+:[0-9]{2}$" "$work/stderr" || fail "audit's last progress line: $(cat "$work/stderr")"
# ... never with --quiet, and the default interval (5 s) prints nothing for a short run.
RUBICON_PROGRESS_SECONDS=0.2 "$rubicon" -q render "$work/run" --video "$work/b.mp4" --width 320 --height 180 --speed 30 >/dev/null 2>"$work/stderr"
[ ! -s "$work/stderr" ] || fail "--quiet still prints progress: $(cat "$work/stderr")"
cmp -s "$work/a.mp4" "$work/b.mp4" || fail "progress changed the video"
# ... an interval that is not one is reported, and the default used.
RUBICON_PROGRESS_SECONDS=soon "$rubicon" render "$work/run" --video "$work/d.mp4" "${small[@]}" >/dev/null 2>"$work/stderr" ||
  fail "render with a bad RUBICON_PROGRESS_SECONDS: $(cat "$work/stderr")"
grep -qx "rubicon: RUBICON_PROGRESS_SECONDS is 'soon', not a number of seconds from 0.1 to 3600; a progress line every 5 s instead" "$work/stderr" ||
  fail "a bad RUBICON_PROGRESS_SECONDS says: $(cat "$work/stderr")"

# On a terminal: a bar with the time taken, and the next line on a line of its own.
if command -v script >/dev/null; then
  TERM=dumb script -qec "\"$rubicon\" render \"$work/run\" --video \"$work/c.mp4\" --width 320 --height 180 --speed 30" /dev/null >"$work/tty" 2>&1
  grep -aq $'\r\[##############################\] \([0-9]*\)/\\1 frames  [0-9]*:[0-9][0-9]' "$work/tty" || fail "no whole bar with its time: $(cat -A "$work/tty" | tail -c 300)"
  grep -a "wrote " "$work/tty" | tr -d '\r' | grep -qv "^wrote " && fail "the bar and the next line share a line: $(cat -A "$work/tty" | tail -c 300)"
  grep -a "wrote " "$work/tty" | tr -d '\r' | grep -q "^wrote $work/c.mp4" || fail "render says: $(cat -A "$work/tty" | tail -c 300)"
  # ... on a terminal narrower than the bar, every redraw fits in one row (a wrapped line would
  # be redrawn from its last row on, leaving the rest on the screen), the count kept.
  TERM=dumb script -qec "stty cols 40; \"$rubicon\" render \"$work/run\" --video \"$work/e.mp4\" --width 320 --height 180 --speed 30" /dev/null >"$work/narrow" 2>&1
  widest=$(grep -av "wrote " "$work/narrow" | tr '\r' '\n' | sed 's/\x1b\[K//g' | awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }')
  [ "$widest" -le 39 ] || fail "a bar $widest characters wide on a terminal of 40 columns: $(cat -A "$work/narrow" | tail -c 300)"
  grep -aq $'\r\([0-9]*\)/\\1 frames  [0-9]*:[0-9][0-9]' "$work/narrow" || fail "the narrow bar lost its count: $(cat -A "$work/narrow" | tail -c 300)"
else
  fail "script (bsdutils) is not installed"
fi

# Bash completion: commands, options, the choices of an option, the commands after help, files.
"$rubicon" completion bash >"$work/rubicon.bash" || fail "completion bash exits non-zero"
complete_words() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _rubicon; printf "%s\n" "${COMPREPLY[@]}"' _ "$work/rubicon.bash" "$@" 2>&1
}
[ "$(complete_words rubicon simul)" = "simulate" ] || fail "completion of 'simul': $(complete_words rubicon simul)"
[ "$(complete_words rubicon -q gen)" = "generate-building" ] || fail "completion of '-q gen': $(complete_words rubicon -q gen)"
[ "$(complete_words rubicon render run --cam)" = "--camera" ] || fail "completion of --cam: $(complete_words rubicon render run --cam)"
[ "$(complete_words rubicon render run --camera '' | tr '\n' ' ')" = "overview operator follow " ] ||
  fail "completion of --camera's values: $(complete_words rubicon render run --camera '')"
[ "$(complete_words rubicon generate-building --order a)" = "along-the-building" ] || fail "completion of --order: $(complete_words rubicon generate-building --order a)"
[ "$(complete_words rubicon render run --preset very | tr '\n' ' ')" = "veryfast veryslow " ] ||
  fail "completion of --preset: $(complete_words rubicon render run --preset very)"
[ "$(complete_words rubicon help sim)" = "simulate" ] || fail "completion after help: $(complete_words rubicon help sim)"
[ "$(complete_words rubicon completion '')" = "bash" ] || fail "completion of completion: $(complete_words rubicon completion '')"
complete_words rubicon simulate --j | grep -qx -- "--json" || fail "completion of simulate --j: $(complete_words rubicon simulate --j)"
complete_words rubicon simulate --q | grep -qx -- "--quiet" || fail "global options after a command: $(complete_words rubicon simulate --q)"
touch "$work/my plan.plan.yaml"
[ "$(complete_words rubicon simulate "$work/my")" = "$work/my plan.plan.yaml" ] || fail "completion of a file: $(complete_words rubicon simulate "$work/my")"
[ "$(complete_words rubicon simulate x -o "$work/my")" = "$work/my plan.plan.yaml" ] || fail "completion of -o's file: $(complete_words rubicon simulate x -o "$work/my")"
run completion zsh
[ "$status" -eq 2 ] || fail "completion zsh exits $status, expected 2"

[ "$failures" -eq 0 ] && echo "all usage tests passed"
[ "$failures" -eq 0 ]
