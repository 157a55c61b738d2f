# Sourced by the command-line tests (tests/cli/*.sh): their two arguments (the rubicon program and
# the source tree), a scratch folder $work removed at exit, and fail(), which counts failures.
# Before $work goes, each report.json rubicon wrote there (one with its manifest beside it) is kept
# in $RUBICON_TEST_REPORTS, where ctest's schema_test_outputs checks it against the report schema.
set -u
rubicon=$1
root=$2
work=$(mktemp -d)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
keep_reports() {
  [ -n "${RUBICON_TEST_REPORTS:-}" ] || return 0
  local kept report relative
  kept=$RUBICON_TEST_REPORTS/$(basename "$0" .sh)
  while IFS= read -r -d '' report; do
    [ -f "$(dirname "$report")/rubicon-manifest.json" ] || continue
    relative=${report#"$work"/}
    mkdir -p "$kept/$(dirname "$relative")"
    cp "$report" "$(dirname "$report")/rubicon-manifest.json" "$kept/$(dirname "$relative")/"
  done < <(find "$work" -name '.rubicon-*' -prune -o -name report.json -print0)
}
trap 'keep_reports; rm -rf "$work"' EXIT
