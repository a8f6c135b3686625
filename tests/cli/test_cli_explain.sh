#!/usr/bin/env bash
# The explain commands as a user meets them: probe, check, --watch and --nan-map, the exercises;
# and the installed binary. Usage: test_cli_explain.sh path/to/shadelab
source "$(dirname "$0")/cli_lib.sh" "$1"

# probe: the pixel's values are what render and trace write there (PPM: read without a decoder).
if "$bin" probe diffuse --pixel 40,30 --size 64x36 --spp 4 --json >"$tmp/probe.json" 2>"$tmp/err" &&
  "$bin" render diffuse --size 64x36 -o "$tmp/probe-r.ppm" >/dev/null 2>&1 &&
  "$bin" trace diffuse --size 64x36 --spp 4 --quiet -o "$tmp/probe-t.ppm" >/dev/null 2>&1 &&
  python3 -c '
import json, sys
def pixel(path, x, y):
    data = open(path, "rb").read()
    parts = data.split(maxsplit=4)
    w = int(parts[1])
    body = parts[4]
    i = (y * w + x) * 3
    return list(body[i:i + 3])
p = json.load(open(sys.argv[1]))
assert p["hit"] and p["node"] == "floor", p
for key in ("position", "normal", "lights", "raster", "tracer", "flip"):
    assert key in p, key
l = p["lights"][0]
for key in ("L", "distance", "n_dot_l", "attenuation", "diffuse", "specular"):
    assert key in l, key
assert 0 < l["n_dot_l"] <= 1 and abs(l["attenuation"] - 1 / l["distance"] ** 2) < 1e-6
assert p["raster"]["srgb"] == pixel(sys.argv[2], 40, 30), (p["raster"], pixel(sys.argv[2], 40, 30))
assert p["tracer"]["srgb"] == pixel(sys.argv[3], 40, 30), (p["tracer"], pixel(sys.argv[3], 40, 30))
' "$tmp/probe.json" "$tmp/probe-r.ppm" "$tmp/probe-t.ppm"; then
  ok
else
  bad "probe --json: $(cat "$tmp/err") $(head -c 300 "$tmp/probe.json")"
fi
expect_error "probe outside the picture" "--pixel 64,3: outside the 64x36 picture" probe diffuse --pixel 64,3 --size 64x36
expect_error "probe with a malformed pixel" "--pixel '3;4': expected X,Y" probe diffuse --pixel "3;4" --size 64x36

# The tracer runs a custom material's own shader: probe on the toon teapot gives its band in both
# columns, each light's brdf from the shader itself, and what the shader writes as the tracer's
# value; a hook reading what only the rasterizer has is named once with its line; a shader with
# its own main() and no trace_as is one line, exit 2.
if "$bin" probe "$root/examples/toon.json" --pixel 48,30 --size 96x54 --spp 1 --json \
    >"$tmp/toon.json" 2>"$tmp/err" &&
  python3 -c '
import json, sys
p = json.load(open(sys.argv[1]))
assert p["hit"] and p["node"] == "teapot" and p["own_shader"], p
l = p["lights"][0]
assert l["brdf"] is not None and max(l["brdf"]) > 1.0, l
raster, tracer = p["raster"]["srgb"], p["tracer"]["srgb"]
assert all(abs(a - b) <= 3 for a, b in zip(raster, tracer)), (raster, tracer)
assert all(abs(a - b) < 0.01 for a, b in zip(p["direct"], p["tracer"]["linear"])), p
' "$tmp/toon.json"; then
  ok
else
  bad "probe of a toon pixel: $(cat "$tmp/err") $(head -c 400 "$tmp/toon.json")"
fi
sed -e 's|"fragment": "toon.frag"|"fragment": "'"$tmp"'/coord.frag"|' "$root/examples/toon.json" \
  >"$tmp/coord.json"
printf '#version 330 core\n#define SHADELAB_OUTPUT_HOOK\n#include "common/entry.glsl"\nvec3 brdf(Surface s, LightSample l) { return s.albedo * l.color; }\nvec4 shade(Surface s, vec3 lit) {\n  return vec4(lit * fract(gl_FragCoord.x * 0.1), 1.0);\n}\n' \
  >"$tmp/coord.frag"
if "$bin" trace "$tmp/coord.json" --size 32x18 --spp 1 --quiet -o "$tmp/coord.png" \
    >/dev/null 2>"$tmp/err" && grep -q "coord.frag:6: shade() reads gl_FragCoord" "$tmp/err" &&
  [ "$(grep -c gl_FragCoord "$tmp/err")" -eq 1 ]; then
  ok
else
  bad "trace of a hook reading gl_FragCoord: $(cat "$tmp/err")"
fi
sed -e 's|"fragment": "toon.frag"|"fragment": "'"$root"'/examples/dialects/slide27.frag"|' \
  "$root/examples/toon.json" >"$tmp/own-main.json"
expect_error "trace of a shader with its own main() and no trace_as" \
  "this one has its own main()" \
  trace "$tmp/own-main.json" --size 32x18 --spp 1 --quiet -o "$tmp/own-main.png"

# check: a shipped shader holds every property (exit 0); slide 27 as printed (L.length()) fails
# the floor, naming the component count (exit 1); a shader that does not compile, a missing
# file, an unknown technique: one line, exit 2.
if "$bin" check "$root/shaders/phong.frag" --vertex "$root/shaders/surface.vert" --as phong \
  --size 32 >"$tmp/out" 2>"$tmp/err" && grep -q "^pass falloff" "$tmp/out" &&
  grep -q "12 of 12 properties hold as phong" "$tmp/out"; then
  ok
else
  bad "check of the shipped phong: $(cat "$tmp/err") $(tail -3 "$tmp/out")"
fi
sed 's/float dist = length(L);/float dist = L.length();/' "$root/examples/dialects/slide27.frag" \
  >"$tmp/slide27.frag"
"$bin" check "$tmp/slide27.frag" --as diffuse --size 32 --json >"$tmp/check.json" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 1 ] && python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
assert r["passed"] is False and r["as"] == "diffuse", r
floor = r["properties"][0]
assert floor["name"] == "falloff" and floor["status"] == "failed", floor
assert "L.length()" in floor["mistake"] and "worst at" in floor["where"], floor
assert all(p["status"] == "not judged" for p in r["properties"][1:] if "falloff" in p.get("mistake", "")), r
' "$tmp/check.json"; then
  ok
else
  bad "check of slide 27 as printed: exit $rc $(cat "$tmp/err") $(head -c 400 "$tmp/check.json")"
fi
printf '#version 330 core\nout vec4 c;\nvoid main() { c = ; }\n' >"$tmp/broken.frag"
# The driver's message, as render gives it: the file's name, then its file:line errors.
"$bin" check "$tmp/broken.frag" --as phong --size 32 >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 2 ] && grep -q "broken.frag: does not compile" "$tmp/err" &&
  grep -q "broken.frag:3: error" "$tmp/err"; then ok; else bad "check of a broken shader: exit $rc $(cat "$tmp/err")"; fi
# An endless loop is found before any draw that could hang a GPU: the one property that fails.
printf '#version 330 core\n#include "common/entry.glsl"\nuniform float never;\nvec3 brdf(Surface s, LightSample l) {\n  float x = 0.0;\n  while (never < 1.0) x += 1.0;\n  return vec3(x);\n}\n' >"$tmp/loop.frag"
"$bin" check "$tmp/loop.frag" --as phong --size 32 >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 1 ] && grep -q "^FAIL loops-end: every loop ends" "$tmp/out" &&
  grep -q "an endless loop: [0-9]* pixels ran more than 50000" "$tmp/out"; then ok; else bad "check of an endless loop: $rc $(cat "$tmp/out")"; fi
expect_error "check of a missing shader" "nothere.frag: no such shader file" check "$tmp/nothere.frag" --as phong
expect_error "check as an unknown technique" "--as 'gouraud': expected diffuse, phong" check "$tmp/slide27.frag" --as gouraud

# --watch: the expression's range on stdout, its false-color map written; the probe's value at
# its pixel; a malformed watch, a file that is not there, an expression that does not compile
# at that line: exit 2. --nan-map counts.
line=$(grep -n "float dist = length(L);" "$root/shaders/diffuse.frag" | cut -d: -f1)
if "$bin" render diffuse --size 64x36 --watch "$root/shaders/diffuse.frag:$line:dist" \
  -o "$tmp/watch.png" >"$tmp/out" 2>"$tmp/err" && is_png "$tmp/watch.png" &&
  grep -q "diffuse.frag:$line: dist (float): [0-9.]* \.\. [0-9.]* over [0-9]* pixels; NaN 0, Inf 0" "$tmp/out"; then
  ok
else
  bad "render --watch: $(cat "$tmp/err") $(cat "$tmp/out")"
fi
if "$bin" probe diffuse --pixel 40,30 --size 64x36 --spp 1 --json \
  --watch "$root/shaders/diffuse.frag:$line:dist" >"$tmp/pw.json" 2>"$tmp/err" && python3 -c '
import json, math, sys
p = json.load(open(sys.argv[1]))
light = [0, 10, 0]  # where the diffuse scene has its light
d = math.dist(p["position"], light)
w = p["watch"]
assert w["ran"] and abs(w["value"][0] - d) < 2e-3 * d, (w, d)
' "$tmp/pw.json"; then ok; else bad "probe --watch: $(cat "$tmp/err") $(tail -c 300 "$tmp/pw.json")"; fi
expect_error "a watch without a line" "expected FILE:LINE:EXPR" render diffuse --watch "dist" -o "$tmp/w.png"
expect_error "a watch of a missing file" "no such shader file" render diffuse --watch "$tmp/none.frag:3:x" -o "$tmp/w.png"
"$bin" render diffuse --size 32x18 --watch "$root/shaders/diffuse.frag:$line:nothing" -o "$tmp/w.png" >/dev/null 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 2 ] && grep -q "diffuse.frag:$line: error: .nothing' undeclared" "$tmp/err"; then ok; else bad "a watch that does not compile: $rc $(cat "$tmp/err")"; fi
if "$bin" render diffuse --size 32x18 --nan-map -o "$tmp/nan.png" >"$tmp/out" 2>"$tmp/err" &&
  grep -q "^NaN 0 pixels (magenta), infinite 0 (orange), negative 0 (cyan)" "$tmp/out" && is_png "$tmp/nan.png"; then
  ok
else
  bad "render --nan-map: $(cat "$tmp/err") $(cat "$tmp/out")"
fi

# Exercises: each starter compiles and renders, `check --lecture` fails it, and the lecture's
# lines written in place of its TODOs (as a student would) make it pass, property by property.
exercise() {  # exercise TECHNIQUE VERTEX(0/1) SED-SCRIPT-FOR-THE-FRAG [SED-SCRIPT-FOR-THE-VERT]
  local t="$1" vert="$2" d="$tmp/ex-$1"
  mkdir -p "$d"
  local vargs=()
  [ "$vert" -eq 1 ] && vargs=(--vertex "$d/mine.vert")
  if ! "$bin" new-shader "$d/mine" --exercise "$t" >"$tmp/out" 2>"$tmp/err" ||
    ! "$bin" render "$d/mine.json" --size 32x18 -o "$d/mine.png" >/dev/null 2>"$tmp/err"; then
    bad "exercise $t: the starter does not render: $(cat "$tmp/err")"; return
  fi
  "$bin" check "$d/mine.frag" "${vargs[@]}" --as "$t" --lecture --size 32 >"$tmp/out" 2>&1
  [ $? -eq 1 ] && grep -q "^FAIL" "$tmp/out" || { bad "exercise $t: the starter passes check"; return; }
  sed -i "$3" "$d/mine.frag"
  [ -n "${4:-}" ] && sed -i "$4" "$d/mine.vert"
  if "$bin" check "$d/mine.frag" "${vargs[@]}" --as "$t" --lecture --size 32 >"$tmp/out" 2>&1; then
    ok
  else
    bad "exercise $t: solved, check still fails: $(grep -A1 FAIL "$tmp/out")"
  fi
}
exercise diffuse 1 's|  vec3 L = vec3(0.0, 1.0, 0.0);|  vec3 L = lightPos - worldPos.xyz;|
s|  float dist = 1.0;|  float dist = length(L); L = normalize(L);|
s|  float attenuation = 1.0;|  float attenuation = 1.0 / (dist * dist);|
s|  vec3 N = vec3(0.0, 1.0, 0.0);|  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);|
s|  float cosine = 1.0;|  float cosine = max(0.0, dot(N, L));|' \
  's|  worldPos = vec4(vPosition, 1.0);|  worldPos = toWorld * vec4(vPosition, 1.0);|
s|  normal = vec4(vNormal, 0.0);|  normal = vec4(normalToWorld * vNormal, 0.0);|'
exercise phong 0 's|  vec3 diffuse = vec3(0.0);|  vec3 diffuse = s.albedo * l.color * max(0.0, dot(s.normal, l.L));|
s|  vec3 R = s.normal;|  vec3 R = reflect(-l.L, s.normal);|
s|  vec3 specular = vec3(0.0);|  vec3 specular = dot(s.normal, l.L) > 0.0 ? specularColor * l.specular * pow(max(0.0, dot(R, s.view)), shininess) : vec3(0.0);|'
exercise normalmap 0 's|  vec3 n = vec3(0.0, 0.0, 1.0);|  vec3 n = texel * 255.0 / 127.5 - 1.0; if (NORMAL_TWO_CHANNELS) n.z = sqrt(max(0.0, 1.0 - dot(n.xy, n.xy))); if (NORMAL_GREEN_DOWN) n.y = -n.y; n.xy *= normalStrength;|
s|  s.normal = s.normal + 0.0 \* n;|  vec3 m = normalize(n.x * s.tangent + n.y * s.bitangent + n.z * frontNormal(s)); s.normal = s.frontFacing ? m : -m;|'
exercise envmap 0 's|  vec3 R = s.normal;|  vec3 R = reflect(-s.view, s.normal); if (transmission > 0.0) lit = mix(lit, sky(refract(-s.view, s.normal, 1.0 / ior)), transmission);|
s|  float F = 0.0;|  float F = fresnel != 0 ? reflectivity + (1.0 - reflectivity) * pow(1.0 - max(0.0, dot(s.normal, s.view)), 5.0) : reflectivity;|'
exercise fur 1 's|    // TODO (slide 58): no strand reaches this shell here: discard the fragment.|    if (strand <= h) discard;|
s|  vec3 albedo = texture(pixels, uv).rgb \* materialColor;|  vec3 albedo = texture(pixels, uv).rgb * materialColor * mix(rootShade, 1.0, h);|' \
  's|  int past = 0;|  int past = min(shell / lagShells, SHADELAB_FUR_HISTORY - 1);|
s|  worldPos = toWorld \* vec4(vPosition, 1.0);|  worldPos = toWorld * vec4(vPosition + float(shell) * shellOffset * vNormal, 1.0);|
s|  // TODO (slide 60): gravity bends the tips most and the roots not at all: furGravity \* h^2.|  worldPos.xyz += furGravity * h * h;|'
expect_error "an unknown exercise" "--exercise 'hair': expected one of diffuse, phong, normalmap, envmap, fur" new-shader "$tmp/nope" --exercise hair
# A fur material may name shaders of its own; a "vertex" alone is an error.
printf '{"shadelab": 1, "materials": {"f": {"technique": "fur", "vertex": "x.vert"}}, "meshes": {"m": {"shape": "sphere"}}, "nodes": [{"name": "n", "mesh": "m", "material": "f"}]}' >"$tmp/furvert.json"
expect_error "fur vertex without fragment" "names its \"fragment\" too" render "$tmp/furvert.json" -o "$tmp/x.png"

# `cmake --install` gives a binary that runs from anywhere.
if cmake --install "$(dirname "$bin")/.." --prefix "$tmp/prefix" >/dev/null 2>&1 &&
  (cd / && "$tmp/prefix/bin/shadelab" render diffuse -o "$tmp/installed.png" --size 32x18 >/dev/null 2>&1); then
  ok
else
  bad "installed binary did not render"
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
