#!/usr/bin/env bash
# scripts/check-layers passes this tree and fails a copy with one planted upward include.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$root/scripts/check-layers" "$root" || fail "the tree itself has an upward include"

cp -r "$root/src" "$root/bench" "$tmp/"
"$root/scripts/check-layers" "$tmp" || fail "an unchanged copy should pass"

# scene/ (below raster/) reaching up into the rasterizer.
sed -i '0,/#include "scene\/mesh.h"/s//#include "scene\/mesh.h"\n#include "raster\/renderer.h"/' \
  "$tmp/src/scene/scene.h"
grep -q '#include "raster/renderer.h"' "$tmp/src/scene/scene.h" || fail "the plant did not take"
set +e
out="$("$root/scripts/check-layers" "$tmp" 2>&1)"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a planted upward include: exit $rc, expected 1"
# A here-string, not `echo | grep -q`: grep -q exits at the first match, and under pipefail the
# echo that then writes into the closed pipe fails the test now and then (seen once under load).
grep -q 'src/scene/scene.h:[0-9]*: scene/ includes raster/' <<<"$out" ||
  fail "the message does not name the file, line and layers: $out"

# bench/'s library reaching into app/.
cp -r "$root/bench" "$tmp/bench2" && rm -rf "$tmp/bench" && mv "$tmp/bench2" "$tmp/bench"
sed -i 's/^#include "scene\/scene.h"/#include "scene\/scene.h"\n#include "app\/app.h"/' \
  "$tmp/bench/raw_reference.h"
sed -i '/#include "raster\/renderer.h"/d' "$tmp/src/scene/scene.h"
set +e
"$root/scripts/check-layers" "$tmp" >/dev/null 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "bench/ including app/: exit $rc, expected 1"
echo "check-layers: passes the tree, fails both planted includes"
