#!/usr/bin/env bash
# scripts/check-size passes this tree and fails a copy with a planted 401-line file, then with a
# planted 61-line function (and not with a 60-line one, nor with the allow-listed teapot table).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$root/scripts/check-size" "$root" || fail "the tree itself is over the limits"

cp -r "$root/src" "$tmp/"
"$root/scripts/check-size" "$tmp" || fail "an unchanged copy (not a git checkout) should pass"

# A function of N lines: its signature, N - 2 statements, its closing brace.
function_of() {
  echo "int planted$1() {"
  for ((i = 0; i < $1 - 2; ++i)); do echo "  int v$i = $i;"; done
  echo "  return 0; }"
}
expect_fail() {  # what, the message expected
  set +e
  out="$("$root/scripts/check-size" "$tmp" 2>&1)"
  rc=$?
  set -e
  [ "$rc" -eq 1 ] || fail "$1: exit $rc, expected 1"
  grep -q -- "$2" <<<"$out" || fail "$1: the message does not say '$2': $out"
}

function_of 60 >"$tmp/src/base/planted.cpp"
"$root/scripts/check-size" "$tmp" || fail "a 60-line function is within the limit"
function_of 61 >"$tmp/src/base/planted.cpp"
expect_fail "a 61-line function" "src/base/planted.cpp:1: planted61 is 61 lines, over the 60-line"
# Braces in a string or a comment do not end it: the parser's extent, not a brace count.
{ echo "int plantedQuoted() {"; echo '  const char* s = "}";  // }'
  for ((i = 0; i < 58; ++i)); do echo "  int v$i = $i;"; done; echo "  return 0; }"; } \
  >"$tmp/src/base/planted.cpp"
expect_fail "a 61-line function with a brace in a string" "plantedQuoted is 61 lines"
rm "$tmp/src/base/planted.cpp"

# A GLSL function (the shaders are read as C).
mkdir -p "$tmp/shaders"
function_of 61 | sed 's/^int planted61() {/float shade() {/' >"$tmp/shaders/planted.glsl"
expect_fail "a 61-line GLSL function" "shaders/planted.glsl:1: shade is 61 lines"
rm -r "$tmp/shaders"

seq 400 | sed 's/^/\/\/ /' >"$tmp/src/base/planted.h"
"$root/scripts/check-size" "$tmp" || fail "a 400-line file is within the limit"
seq 401 | sed 's/^/\/\/ /' >"$tmp/src/base/planted.h"
expect_fail "a 401-line file" "src/base/planted.h:1: 401 lines, over the 400-line limit"
rm "$tmp/src/base/planted.h"

# The one allow-listed table may be long; the same lines anywhere else may not.
cat "$root/src/scene/teapot_data.h" "$root/src/scene/teapot_data.h" >"$tmp/src/scene/teapot_data.h"
"$root/scripts/check-size" "$tmp" || fail "the allow-listed teapot table was held to the limit"
cp "$tmp/src/scene/teapot_data.h" "$tmp/src/scene/teapot_copy.h"
expect_fail "a long copy of the table" "src/scene/teapot_copy.h:1:"
echo "check-size: passes the tree, fails the planted 401-line file and 61-line functions"
