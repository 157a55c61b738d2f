#!/usr/bin/env bash
# Installs the build into a fresh prefix and uses it as a user and as another project would
# (docs/building.md): the installed rubicon simulates an installed plan from elsewhere and writes a
# plan naming the installed robots, and a project of its own finds the package and links a library.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log"

data=$prefix/share/rubicon
for f in bin/rubicon share/rubicon/robots/tower-crane.robot.yaml share/rubicon/behaviours/tower-crane.paper.motion \
  share/rubicon/scenes/paper-panel/panel.plan.yaml share/rubicon/scenes/demo-building/building.plan.yaml \
  share/doc/rubicon/README.md share/doc/rubicon/cli.md include/rubicon/engine/units.hpp \
  lib/cmake/rubicon/rubiconConfig.cmake lib/librubicon_engine.a; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
if find "$prefix" -name '*.cpp' -o -name 'CMakeLists.txt' | grep -q .; then fail "sources were installed"; fi

# Bash completion: the installed script is what the installed program prints, where it prints one.
completion=$prefix/share/bash-completion/completions/rubicon
if "$prefix/bin/rubicon" completion bash >"$work/completion" 2>/dev/null; then
  cmp -s "$completion" "$work/completion" || fail "share/bash-completion/completions/rubicon is not what 'rubicon completion bash' prints"
elif [ -e "$completion" ]; then
  fail "a bash completion was installed by a rubicon without the completion command"
fi

# The program from the prefix, run from elsewhere: the plan finds its robots and behaviours beside it.
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$prefix/bin/rubicon" simulate "$data/scenes/paper-panel/panel.plan.yaml" -o run >"$work/simulate.log" 2>&1 ||
  { cat "$work/simulate.log" >&2; fail "the installed rubicon did not simulate the installed plan to the end"; }
# (exit 0: every task feasible)
{ [ -s run/report.json ] && [ -s run/replay.rbr ]; } || fail "the installed rubicon wrote no report or replay"

# A plan written by the installed program names the installed robot files, not the source tree's.
"$prefix/bin/rubicon" generate-building -o plan.plan.yaml --stories 1 --units 2 >/dev/null
crane=$(sed -n 's/^ *robot: "\(.*tower-crane.robot.yaml\)"$/\1/p' plan.plan.yaml | head -1)
[ -n "$crane" ] || fail "the generated plan names no crane: $(grep -m3 robot: plan.plan.yaml)"
[ "$(realpath "$crane")" = "$(realpath "$data/robots/tower-crane.robot.yaml")" ] ||
  fail "the generated plan names $crane, not the installed crane"
"$prefix/bin/rubicon" check plan.plan.yaml >"$work/check.log" 2>&1 || { cat "$work/check.log" >&2; fail "the generated plan does not check"; }

# Another project: find_package(rubicon) from the prefix, link rubicon::robots, load a shipped robot.
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  >"$work/consumer.log" 2>&1 || { cat "$work/consumer.log" >&2; fail "the consumer project did not configure"; }
cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 || { cat "$work/consumer.log" >&2; fail "the consumer project did not build"; }
out=$("$work/consumer/load_robot")
[[ "$out" == "tower-crane: "*" parts" ]] || fail "the consumer printed: $out"
echo "install test: passed ($out)"
