#!/usr/bin/env bash
# Runs `rubicon render`, `rubicon export` and `simulate --video` as a user would: what they write,
# what they print, and that a failure exits 2 and leaves no file behind or changed.
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
small=(--width 320 --height 180)

"$rubicon" -q simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/run" >/dev/null 2>&1 || fail "simulate the panel"
makespan=$(sed -n 's/.*"makespan_s": *\([0-9.]*\).*/\1/p' "$work/run/report.json")

# A video at 60 s a second and 30 fps: one frame per 2 s of the run, and the last at its end.
"$rubicon" render "$work/run" --video "$work/panel.mp4" "${small[@]}" --speed 60 >"$work/out" 2>&1 || fail "render --video: $(cat "$work/out")"
expected=$(awk -v t="$makespan" 'BEGIN { printf "%d", int(t * 30 / 60 + 1e-9) + 1 }')
grep -q "wrote $work/panel.mp4: $expected frames at 30 fps, 320x180" "$work/out" || fail "render --video says: $(cat "$work/out"), expected $expected frames"
[ "$(head -c 8 "$work/panel.mp4" | tail -c 4)" = "ftyp" ] || fail "the video is not MP4"
[ -z "$(ls -A "$work" | grep partial)" ] || fail "a staged file is left: $(ls -A "$work")"
# ... the same bytes again.
"$rubicon" -q render "$work/run" --video "$work/again.mp4" "${small[@]}" --speed 60 >/dev/null 2>&1
cmp -s "$work/panel.mp4" "$work/again.mp4" || fail "two renders of the same run differ"

# Stills of each phase of the panel's task and the overview, in RUN/stills.
"$rubicon" render "$work/run" --stills T-panel "${small[@]}" >"$work/out" 2>&1 || fail "render --stills: $(cat "$work/out")"
for f in T-panel-0-start.png overview.png; do
  [ "$(head -c 4 "$work/run/stills/$f" | tail -c 3)" = "PNG" ] || fail "no PNG $f: $(ls "$work/run/stills")"
done
[ "$(ls "$work/run/stills" | grep -c '^T-panel-')" -ge 4 ] || fail "too few stills: $(ls "$work/run/stills")"

# Nothing asked for, an unknown task, odd sizes, a check report: exit 2 and no file.
"$rubicon" render "$work/run" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "render with nothing to make should exit 2"
grep -q "nothing to make" "$work/out" || fail "render with nothing to make says: $(cat "$work/out")"
"$rubicon" render "$work/run" --video "$work/none.mp4" --from-task T-nobody >"$work/out" 2>&1
[ $? -eq 2 ] || fail "an unknown task should exit 2"
grep -q "report.json: error: the run has no task 'T-nobody'" "$work/out" || fail "unknown task message: $(cat "$work/out")"
[ ! -e "$work/none.mp4" ] || fail "a failed render wrote its video"
cp "$work/panel.mp4" "$work/kept.mp4"
"$rubicon" render "$work/run" --video "$work/kept.mp4" --width 321 --height 180 >"$work/out" 2>&1
[ $? -eq 2 ] || fail "an odd width should exit 2"
grep -q "must be even" "$work/out" || fail "odd width message: $(cat "$work/out")"
cmp -s "$work/panel.mp4" "$work/kept.mp4" || fail "a failed render changed the video that was there"
mkdir "$work/checked"
"$rubicon" check "$root/scenes/paper-panel/panel.plan.yaml" --json >"$work/checked/report.json" 2>/dev/null
: >"$work/checked/replay.rbr"
"$rubicon" render "$work/checked" --overview >"$work/out" 2>&1
[ $? -eq 2 ] || fail "a check report should exit 2"
grep -q "checked: error: not a complete rubicon run" "$work/out" || fail "check report message: $(cat "$work/out")"
[ ! -e "$work/checked/stills" ] || fail "a failed render made its stills folder"

# simulate --video renders after simulating.
"$rubicon" -q simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/run2" --video "$work/run2/panel.mp4" --speed 600 >/dev/null 2>&1 ||
  fail "simulate --video"
[ -s "$work/run2/panel.mp4" ] || fail "simulate --video wrote no video"
# ... and --report and --viewer write the HTML report and the viewer beside the outputs.
"$rubicon" -q simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/run4" --report --viewer >/dev/null 2>&1 || fail "simulate --report --viewer"
grep -q "paper-panel" "$work/run4/report.html" 2>/dev/null || fail "simulate --report wrote no report.html"
[ -s "$work/run4/viewer/index.html" ] || fail "simulate --viewer wrote no viewer"
"$rubicon" simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/run3" --video "$work/x.mp4" --no-replay >"$work/out" 2>&1
[ $? -eq 2 ] || fail "--video with --no-replay should exit 2"

# export: a binary glTF (magic "glTF", version 2); a folder that is not a run: exit 2, no file.
"$rubicon" export "$work/run" --gltf "$work/panel.glb" >"$work/out" 2>&1 || fail "export: $(cat "$work/out")"
[ "$(head -c 4 "$work/panel.glb")" = "glTF" ] || fail "the export is not binary glTF"
grep -q "^wrote $work/panel.glb: .* nodes" "$work/out" || fail "export says: $(cat "$work/out")"
mkdir "$work/empty"
"$rubicon" export "$work/empty" --gltf "$work/empty.glb" >"$work/out" 2>&1
[ $? -eq 2 ] || fail "export of an empty folder should exit 2"
grep -q "empty: error: not a complete rubicon run: it has no rubicon-manifest.json" "$work/out" || fail "export of an empty folder says: $(cat "$work/out")"
[ ! -e "$work/empty.glb" ] || fail "a failed export wrote its file"

# OSMesa (with Mesa's llvmpipe and LLVM) and FFmpeg are opened by the commands that draw, when
# they draw: simulate without --video never loads them, render --overview (a PNG) does.
LD_DEBUG=files "$rubicon" -q simulate "$root/scenes/paper-panel/panel.plan.yaml" -o "$work/run5" >/dev/null 2>"$work/libs" ||
  fail "simulate under LD_DEBUG"
for lib in libOSMesa libavcodec libavformat libswscale; do
  grep -q "file=$lib" "$work/libs" && fail "simulate loaded $lib: $(grep "file=$lib" "$work/libs" | head -1)"
done
LD_DEBUG=files RUBICON_GL=osmesa "$rubicon" -q render "$work/run5" --overview "${small[@]}" >/dev/null 2>"$work/libs" ||
  fail "render --overview under LD_DEBUG"
for lib in libOSMesa.so.8 libavcodec.so.59; do
  grep -q "file=$lib .*dynamically loaded" "$work/libs" || fail "render --overview did not open $lib"
done

if [ "$failures" -gt 0 ]; then
  echo "$failures render command-line checks failed"
  exit 1
fi
echo "all render command-line checks passed"
