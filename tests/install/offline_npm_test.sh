#!/usr/bin/env bash
# The viewer's npm packages offline (cmake/npm_ci.cmake, docs/building.md): with the registry out of
# reach, npm's cache that the build filled is enough; an empty cache stops with a message that says
# what to run once online. Usage: offline_npm_test.sh SOURCE_DIR
set -euo pipefail
source=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "offline npm test: $*" >&2; exit 1; }
# The registry out of reach: every request goes through a proxy on port 9 (discard), where nothing
# listens, so it is refused at once. (The registry's address stays the same: npm's cache is keyed by it.)
export npm_config_proxy=http://127.0.0.1:9/ npm_config_https_proxy=http://127.0.0.1:9/ npm_config_fetch_retries=0

install_packages() {  # FOLDER [npm cache]: cmake/npm_ci.cmake in a folder with the viewer's package files
  mkdir -p "$1"
  cp "$source/render/viewer/package.json" "$source/render/viewer/package-lock.json" "$1"
  (cd "$1" && ${2:+env npm_config_cache="$2"} cmake -DNPM=npm -DBUILD_DIR=the-build -P "$source/cmake/npm_ci.cmake")
}

install_packages "$work/cached" >"$work/cached.log" 2>&1 || { cat "$work/cached.log" >&2; fail "npm's cache did not do without the registry"; }
[ -f "$work/cached/node_modules/three/package.json" ] || fail "no three.js in node_modules from the cache"

if install_packages "$work/uncached" "$work/empty-cache" >"$work/uncached.log" 2>&1; then
  fail "npm ci succeeded with an empty cache and no registry"
fi
message=$(tr -s ' \n' ' ' <"$work/uncached.log")
for words in "npm registry cannot be reached" "Once online, run \`cmake --build the-build --target viewer_npm_packages\`"; do
  [[ "$message" == *"$words"* ]] || fail "the message does not say \"$words\": $message"
done
echo "offline npm test: passed"
