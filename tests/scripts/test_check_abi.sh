#!/usr/bin/env bash
# scripts/check-abi passes this tree and fails a copy with a second copy of an ABI fact planted.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$root/scripts/check-abi" "$root" || fail "the tree itself writes an ABI fact twice"
fresh() { rm -rf "$tmp/t" && mkdir -p "$tmp/t" && cp -r "$root/src" "$root/bench" "$root/shaders" "$tmp/t/"; }
fresh
"$root/scripts/check-abi" "$tmp/t" || fail "an unchanged copy should pass"

# Each plant: a file, a line appended, the message expected.
plant() {
  fresh
  printf '%s\n' "$2" >>"$tmp/t/$1"
  set +e
  out="$("$root/scripts/check-abi" "$tmp/t" 2>&1)"
  rc=$?
  set -e
  [ "$rc" -eq 1 ] || fail "$1 with '$2': exit $rc, expected 1"
  grep -q "^$1:[0-9]*: $3" <<<"$out" || fail "$1 with '$2': the message does not say '$3': $out"
}
plant shaders/common/lights.glsl "#define MAX_LIGHTS 8" "a limit"
plant src/scene/material.h "inline constexpr int kMaxLights = 8;" "a limit as a number"
plant shaders/fur.vert "uniform mat4 pastToWorld[20];" "the fur history's length"
plant shaders/common/shadows.glsl "  if (lights[i].type == 2) return 1.0;" "a light type as a number"
plant shaders/mirror.frag "  if (mirrorMode == 1) return vec4(1.0);" "a mirror mode as a number"
plant src/raster/renderer.cpp '  {"normalMap", 3},' "a sampler unit as a number"
plant bench/raw_reference.cpp "  glActiveTexture(GL_TEXTURE3);" "a texture unit as a number"
plant shaders/surface.vert "layout(location = 3) in vec4 vTangent;" "an attribute location"
plant shaders/common/blocks.glsl "layout(std140) uniform ViewBlock {" "a uniform block declared"
# A variant's name as a string in C++ (not shadelab::variant::...), and a misspelt one tested.
plant src/raster/techniques.cpp '  flag("SHADELAB_SPECULAR", 1);' "the variant SHADELAB_SPECULAR as a string"
printf '#ifdef SHADELAB_SPECULR\n#endif\n' >"$tmp/misspelt"
plant shaders/common/lights.glsl "$(cat "$tmp/misspelt")" "SHADELAB_SPECULR is tested, but no variant"
echo "check-abi: passes the tree, fails every planted second copy"
