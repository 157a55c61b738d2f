#!/usr/bin/env bash
# `rubicon import ifc` as a user runs it (docs/import.md, "IFC"): a model to a plan and its mesh
# folder, which validate and simulate; the same bytes twice; bad models and side files, each a
# located error, exit 2, nothing written (neither the plan nor the mesh folder).
# shellcheck source=tests/cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
models=$root/tests/data/ifc

"$rubicon" import ifc "$models/kinds.ifc" -o "$work/a/kinds.plan.yaml" >"$work/out" 2>&1 || fail "import of kinds.ifc: $(cat "$work/out")"
grep -qx "wrote $work/a/kinds.plan.yaml and $work/a/kinds.meshes/: 8 lift units (1 assembly, 1 beam, 1 column, 1 footing, 1 member, 1 slab, 1 stair, 1 wall) and their crane tasks on 2 storeys" \
  "$work/out" || fail "import says: $(cat "$work/out")"
grep -q "warning: #240 IfcMember .* 'M1': no material of a known density" "$work/out" || fail "no warning for M1's material: $(cat "$work/out")"
[ -f "$work/a/kinds.meshes/W1.obj" ] && [ -f "$work/a/kinds.meshes/rubicon-manifest.json" ] || fail "no mesh folder: $(ls -R "$work/a")"
"$rubicon" validate "$work/a/kinds.plan.yaml" >"$work/out" 2>&1 || fail "validate of the imported plan: $(cat "$work/out")"
# Again, elsewhere: the same bytes; and over its own plan and meshes, which it may replace.
"$rubicon" import ifc "$models/kinds.ifc" -o "$work/b/kinds.plan.yaml" -q >/dev/null 2>&1 || fail "second import"
"$rubicon" import ifc "$models/kinds.ifc" -o "$work/b/kinds.plan.yaml" -q >"$work/out" 2>&1 || fail "an import over its own plan is refused: $(cat "$work/out")"
diff -r "$work/a" "$work/b" >/dev/null || fail "two imports of the same model differ"

# The Duplex's beams and stairs (its slabs and brick walls are past any tower crane's chart):
# imported with the party wall that is only surfaces left out, and built with nothing rejected.
cp "$models/beams-and-stairs.ifc-site.yaml" "$work/duplex.site.yaml"
"$rubicon" import ifc "$models/duplex.ifc" --site "$work/duplex.site.yaml" --allow-partial -o "$work/d/duplex.plan.yaml" >"$work/out" 2>&1 ||
  fail "import of the Duplex: $(cat "$work/out")"
grep -q "10 lift units (8 beam, 2 stair)" "$work/out" || fail "Duplex import says: $(cat "$work/out")"
"$rubicon" simulate "$work/d/duplex.plan.yaml" -o "$work/d/run" -q >"$work/out" 2>&1 || fail "simulate of the Duplex subset: $(cat "$work/out")"
grep -q "^rejected: 0 of 10 tasks" "$work/d/run/summary.txt" || fail "Duplex summary: $(cat "$work/d/run/summary.txt")"

echo "a plan of mine" >"$work/mine.plan.yaml"
# bad NAME MODEL EXPECTED [OPTIONS...]: exit 2, the message, no plan, no mesh folder; a plan that is not the import's is not replaced.
bad() {
  local name=$1 model=$2 expected=$3
  shift 3
  "$rubicon" import ifc "$model" -o "$work/$name.plan.yaml" "$@" >"$work/out" 2>&1
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2: $(cat "$work/out")"
  grep -qF -- "$expected" "$work/out" || fail "$name: message: $(cat "$work/out")"
  [ ! -e "$work/$name.plan.yaml" ] && [ ! -e "$work/$name.meshes" ] || fail "$name: something was written: $(ls "$work")"
}
: >"$work/empty.ifc"
bad empty "$work/empty.ifc" "empty.ifc:1:1: error: the file is empty"
head -c 2000 "$models/kinds.ifc" >"$work/cut.ifc"
bad cut "$work/cut.ifc" "error: the file is cut short"
sed "s/('IFC4')/('IFC4X3_ADD2')/" "$models/kinds.ifc" >"$work/x3.ifc"
bad x3 "$work/x3.ifc" "x3.ifc:5:15: error: the schema IFC4X3_ADD2 is not read"
grep -v "IFCPROJECT" "$models/kinds.ifc" >"$work/np.ifc"
bad np "$work/np.ifc" "error: the model has no IfcProject"
bad open "$models/open-surface.ifc" "open-surface.ifc:38:1: error: #116 IfcSlab 0000000000000000000116 'Open slab': its body is not a closed solid"
printf 'include: [walls]\n' >"$work/bad.site.yaml"
bad side "$models/kinds.ifc" "bad.site.yaml:1:11: error: 'include': 'walls' is not a kind of lift unit" --site "$work/bad.site.yaml"
bad units "$models/kinds.ifc" "--units is for import csv" --units mm
"$rubicon" import ifc "$models/kinds.ifc" -o "$work/mine.plan.yaml" >"$work/out" 2>&1
[ $? -eq 2 ] && grep -q "mine.plan.yaml" "$work/out" && grep -q "a plan of mine" "$work/mine.plan.yaml" || fail "replaced a plan that is not the import's: $(cat "$work/out")"
[ ! -e "$work/mine.meshes" ] || fail "a refused import left its mesh folder"
# With --allow-partial the rest is imported and the one left out is named.
"$rubicon" import ifc "$models/open-surface.ifc" --allow-partial -o "$work/p.plan.yaml" >"$work/out" 2>&1 || fail "--allow-partial: $(cat "$work/out")"
grep -q "warning: #116 IfcSlab .*left out (--allow-partial)" "$work/out" && grep -q "1 lift units (1 wall)" "$work/out" || fail "--allow-partial says: $(cat "$work/out")"
"$rubicon" import csv "$models/kinds.ifc" -o "$work/c.plan.yaml" >"$work/out" 2>&1
[ $? -eq 2 ] && grep -q "import csv needs --base" "$work/out" || fail "import csv without --base: $(cat "$work/out")"

"$rubicon" help import >"$work/out" 2>&1 || fail "help import"
grep -q -- "--allow-partial" "$work/out" && grep -q -- "--site" "$work/out" || fail "help import lists no --site/--allow-partial: $(cat "$work/out")"
"$rubicon" completion bash | grep -q -- "--allow-partial" || fail "the completion does not know import ifc's options"

[ "$failures" -eq 0 ] && echo "ifc import tests passed"
exit $((failures > 0))
