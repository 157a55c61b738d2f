#!/usr/bin/env bash
# The C++ sources follow .clang-format (clang-format 14, Debian's): a change that does not is
# refused here, with the files at fault. To format: clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -u
root=$1
cd "$root" || exit 2
if ! command -v clang-format >/dev/null; then
  echo "FAIL: clang-format is not installed: run .ci/setup as root (.ci/packages.txt lists it)"
  exit 1
fi
if [ -d .git ] || git rev-parse --git-dir >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
else
  mapfile -t files < <(find engine text robots behaviours scenes render io interchange cli tests -name '*.cpp' -o -name '*.hpp' | sort)
fi
[ "${#files[@]}" -gt 100 ] || { echo "FAIL: found only ${#files[@]} sources"; exit 1; }
if ! clang-format --dry-run --Werror "${files[@]}" 2>"${TMPDIR:-/tmp}/rubicon-format.$$"; then
  grep -o '^[^:]*:[0-9]*:[0-9]*: error' "${TMPDIR:-/tmp}/rubicon-format.$$" | cut -d: -f1 | sort -u | sed 's/^/not formatted: /'
  rm -f "${TMPDIR:-/tmp}/rubicon-format.$$"
  echo "FAIL: run clang-format -i on the files above"
  exit 1
fi
rm -f "${TMPDIR:-/tmp}/rubicon-format.$$"
echo "all ${#files[@]} C++ sources follow .clang-format"
