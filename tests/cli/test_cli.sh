#!/usr/bin/env bash
# The command line as a user meets it: exit codes, one-line errors, nothing half-written.
# Usage: test_cli.sh path/to/shadelab
set -u
bin="$(realpath "$1")"
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error NAME FRAGMENT ARGS...: exit code 2, exactly one line on stderr containing FRAGMENT.
expect_error() {
  local name="$1" fragment="$2"
  shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$? lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -ne 2 ]; then bad "$name: exit code $rc, expected 2 ($(cat "$tmp/err"))"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines lines on stderr, expected 1:"; cat "$tmp/err"; return; fi
  if ! grep -qF -- "$fragment" "$tmp/err"; then bad "$name: stderr lacks '$fragment': $(cat "$tmp/err")"; return; fi
  ok
}

expect_success() {
  local name="$1"
  shift
  if "$bin" "$@" >"$tmp/out" 2>"$tmp/err"; then ok; else bad "$name: exit $? ($(cat "$tmp/err"))"; fi
}

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }

# Help on every command.
for cmd in "" "list" "render" "view" "export" "info"; do
  # shellcheck disable=SC2086
  if "$bin" $cmd --help >"$tmp/out" 2>&1 && grep -q "Usage" "$tmp/out"; then ok; else bad "--help for '$cmd'"; fi
done

# list names every scene and its parameters.
if "$bin" list >"$tmp/out" && grep -q '^diffuse' "$tmp/out" && grep -q '^scenegraph' "$tmp/out" &&
  grep -q 'exposure' "$tmp/out" && grep -q 'mesh' "$tmp/out"; then ok; else bad "list"; fi

if "$bin" list scenegraph >"$tmp/out" && ! grep -q '^diffuse' "$tmp/out" && grep -q 'target.radius' "$tmp/out"; then
  ok
else
  bad "list scenegraph"
fi
if "$bin" list phong >"$tmp/out" && grep -q 'light7.specular' "$tmp/out" && grep -q 'specular.model' "$tmp/out" &&
  "$bin" list mirror >"$tmp/out" && grep -q 'mirror.method' "$tmp/out" && grep -q 'sky.file' "$tmp/out"; then
  ok
else
  bad "list phong / mirror: new parameters missing"
fi
expect_error "list of an unknown scene" "unknown scene 'nope'" list nope

# A real render, small; from another working directory, so the shaders are found by the binary.
(cd "$tmp" && "$bin" render diffuse -o d.png --size 64x36 --time 0.5 >/dev/null 2>"$tmp/err")
if [ -f "$tmp/d.png" ] && is_png "$tmp/d.png"; then ok; else bad "render diffuse: $(cat "$tmp/err")"; fi
expect_success "ppm output" render diffuse -o "$tmp/d.ppm" --size 32x18 --msaa 1
if [ "$(head -c 2 "$tmp/d.ppm")" = "P6" ]; then ok; else bad "ppm header"; fi
for model in box.gltf box.glb; do
  expect_success "render with $model" render normalmap -o "$tmp/box.png" --size 32x18 \
    --set "mesh=$root/tests/data/gltf/$model"
  expect_success "trace with $model" trace phong -o "$tmp/box.png" --size 32x18 --spp 1 \
    --set "mesh=$root/tests/data/gltf/$model"
done
cp "$root"/tests/data/gltf/* "$tmp/"
sed 's/box.bin/nothere.bin/' "$root/tests/data/gltf/box.gltf" >"$tmp/nobin.gltf"
expect_error "glTF without its .bin" "cannot find 'nothere.bin'" render diffuse -o "$tmp/x.png" \
  --set "mesh=$tmp/nobin.gltf"
sed 's/"count": 24/"count": 2400/' "$root/tests/data/gltf/box.gltf" >"$tmp/long.gltf"
expect_error "glTF accessor past its view" "2400 elements at byte 0 need" render diffuse \
  -o "$tmp/x.png" --set "mesh=$tmp/long.gltf"
head -c 100 "$root/tests/data/gltf/box.glb" >"$tmp/cut.glb"
expect_error "truncated GLB" "GLB: header says" render diffuse -o "$tmp/x.png" \
  --set "mesh=$tmp/cut.glb"
expect_success "render with an OBJ mesh" render diffuse -o "$tmp/cube.png" --size 32x18 --set "mesh=$root/tests/data/obj/cube.obj"
expect_success "--set before the scene name" render --set exposure=2 --set spin=0 diffuse -o "$tmp/s.png" --size 32x18
expect_success "render --all" render --all -o "$tmp/all" --size 64x36
for f in diffuse.png scenegraph.png phong.png envmap.png mirror.png normalmap.png fur.png contact-sheet.png; do
  if is_png "$tmp/all/$f"; then ok; else bad "render --all did not write $f"; fi
done
if ls "$tmp" "$tmp/all" | grep -q '\.tmp\.'; then bad "temporary files left behind"; else ok; fi

# The lecture's other techniques, with their Params.
expect_success "phong, Blinn-Phong, 8 lights" render phong -o "$tmp/p.png" --size 64x36 --set specular.model=blinn-phong \
  --set light7.on=true --set shape=sphere
expect_success "mirror by render-to-texture" render mirror -o "$tmp/m.png" --size 64x36 --set mirror.method=texture \
  --set mirror.placement=wall
for f in px nx py ny pz nz; do
  "$bin" render diffuse -o "$tmp/face_$f.png" --size 16x16 --msaa 1 --set "camera.fov=0.$((RANDOM % 9 + 1))" >/dev/null 2>&1
done
expect_success "a sky from six faces" render envmap -o "$tmp/e.png" --size 64x32 --set "sky.file=$tmp/face_*.png"
expect_success "a sky from a panorama" render envmap -o "$tmp/e2.png" --size 64x36 --set "sky.file=$tmp/e.png" \
  --set teapot.finish=fresnel --set sphere.ior=1.33
expect_error "sky not 2:1" "expected a 2:1 equirectangular panorama" render envmap -o "$tmp/x.png" --set "sky.file=$tmp/d.png"
expect_error "sky face missing" "$tmp/nosuch_px.png" render mirror -o "$tmp/x.png" --set "sky.file=$tmp/nosuch_*.png"
expect_error "sun direction zero" "sky.sun: must not be the zero vector" render envmap -o "$tmp/x.png" --set sky.sun=0,0,0
expect_error "unknown mirror method" "mirror.method" render mirror -o "$tmp/x.png" --set mirror.method=magic
expect_success "normal map from a file, 2 channels, DirectX green, debug view" render normalmap -o "$tmp/n.png" \
  --size 64x36 --set "normalmap.file=$tmp/face_px.png" --set normalmap.channels=2 --set normalmap.green=directx \
  --set debug=tangents
"$bin" render diffuse -o "$tmp/gray.pgm" --size 16x16 --msaa 1 >/dev/null 2>&1
expect_error "gray normal map" "has 1 channel(s); expected RGB" render normalmap -o "$tmp/x.png" --set "normalmap.file=$tmp/gray.pgm"
expect_error "missing normal map" "normalmap.file: $tmp/none.png" render normalmap -o "$tmp/x.png" --set "normalmap.file=$tmp/none.png"
expect_success "fur: sphere, 12 shells, no lag, separate params" render fur -o "$tmp/f.png" --size 64x36 --set shape=sphere \
  --set fur.shells=12 --set fur.lag=0 --set fur.gravity=0.3 --set fur.density=0.9 --set fur.thickness=2
expect_error "too many shells" "fur.shells" render fur -o "$tmp/x.png" --set fur.shells=65

# render --timings: the phases of the wall time, on stderr.
if "$bin" render diffuse -o "$tmp/t.png" --size 64x36 --timings 2>"$tmp/t.err" >/dev/null &&
  grep -q "ms  GL context" "$tmp/t.err" && grep -q "ms  diffuse: image written" "$tmp/t.err"; then
  ok
else
  bad "render --timings: $(cat "$tmp/t.err")"
fi

# bench: a table, or JSON with every figure.
expect_success "bench" bench diffuse fur --frames 2 --size 64x36 --set fur.shells=4
if "$bin" bench phong --frames 2 --size 64x36 --json >"$tmp/b.json" 2>&1 && python3 -c '
import json, sys
b = json.load(open(sys.argv[1]))
s = b["scenes"][0]
assert b["renderer"] and s["name"] == "phong" and s["first_frame_ms"] > 0, b
assert s["frame_ms"]["median"] > 0 and s["draw_calls"] == 5 and s["samples_passed"] > 0, s
assert s["peak_rss_mb"] > 0
' "$tmp/b.json"; then
  ok
else
  bad "bench --json: $(cat "$tmp/b.json")"
fi
# A scene named with a quote and a backslash: still JSON (the names are escaped).
cp "$root/examples/slide23.json" "$tmp/we\"i\\rd.json"
if "$bin" bench "$tmp/we\"i\\rd.json" --frames 1 --size 32x18 --json >"$tmp/q.json" 2>&1 && python3 -c '
import json, sys
assert json.load(open(sys.argv[1]))["scenes"][0]["name"].endswith("we\"i\\rd.json")
' "$tmp/q.json"; then
  ok
else
  bad "bench --json of a scene named with a quote: $(cat "$tmp/q.json")"
fi
if "$bin" bench phong envmap fur --frames 2 --size 64x36 --vs-raw --fur-sweep --json \
  --set fur.shells=4 >"$tmp/r.json" 2>&1 && python3 -c '
import json, sys
b = json.load(open(sys.argv[1]))
raw = b["vs_raw"]
assert [r["scene"] for r in raw] == ["phong"], raw  # the raw reference covers phong, not envmap or fur
assert raw[0]["raw_ms"] > 0 and raw[0]["framework_ms"] > 0 and raw[0]["raw_cpu_ms"] > 0
assert raw[0]["compared"] and raw[0]["flip"] <= 0.01 and raw[0]["ratio"] > 0
assert all(s["thread_cpu_ms"]["median"] > 0 for s in b["scenes"])
sweep = b["fur_sweep"]
assert [(p["size"], p["shells"]) for p in sweep[:5]] == [([32, 18], n) for n in (8, 16, 30, 60)] + [([64, 36], 8)]
assert len(sweep) == 12 and sweep[-1]["size"] == [96, 54]
assert all(p["ms"] > 0 and p["shells_multisampled_ms"] > 0 and p["plain_ms"] > 0 and 0 <= p["flip"] < 0.05 for p in sweep)
fur = b["fur_methods"]
assert fur["ms"] > 0 and 0 <= fur["flip"] < 0.05 and 0 <= fur["shells_multisampled_flip"] < 0.05, fur
' "$tmp/r.json"; then
  ok
else
  bad "bench --vs-raw --fur-sweep --json: $(cat "$tmp/r.json")"
fi
# --passes: each pass's time, in render()'s order, summing to about the frame (each pass ends with
# a glFinish); the mirror scene's mirrors pass is real work, the diffuse scene's has none; fur's
# shells are drawn after the resolve.
if "$bin" bench diffuse mirror fur --frames 2 --size 64x36 --passes --json >"$tmp/p.json" 2>&1 &&
  python3 -c '
import json, sys
b = json.load(open(sys.argv[1]))
order = ["shadows", "clear", "mirrors", "opaque", "sky", "fur", "debug", "resolve", "post"]
fur_order = ["shadows", "clear", "mirrors", "opaque", "sky", "fur", "resolve", "fur shells", "debug"]
for s in b["scenes"]:
    p = s["passes_ms"]
    # diffuse draws straight into the sRGB8 output: no post pass; a stencil mirror needs the
    # linear target and the post pass
    expected = {"mirror": order, "diffuse": order[:-1], "fur": fur_order}[s["name"]]
    assert list(p) == expected, (s["name"], list(p))
    assert all(v >= 0 for v in p.values()) and p["opaque"] > 0, p
    assert s["name"] != "mirror" or p["post"] > 0, p
    assert 0.5 * s["passes_frame_ms"] <= sum(p.values()) <= 1.05 * s["passes_frame_ms"], s
mirror = [s for s in b["scenes"] if s["name"] == "mirror"][0]["passes_ms"]
diffuse = [s for s in b["scenes"] if s["name"] == "diffuse"][0]["passes_ms"]
assert mirror["mirrors"] > 2 * diffuse["mirrors"], (mirror, diffuse)
' "$tmp/p.json"; then
  ok
else
  bad "bench --passes --json: $(cat "$tmp/p.json")"
fi
# bench trace: rays per second per scene, camera and shadow rays counted apart.
if "$bin" bench trace phong diffuse --size 32x18 --spp 2 --runs 1 --shadows --json >"$tmp/bt.json" \
  2>&1 && python3 -c '
import json, sys
rows = json.load(open(sys.argv[1]))
assert [r["scene"] for r in rows] == ["phong", "diffuse"], rows
for r in rows:
    assert r["camera_rays"] == 32 * 18 * 2 and r["shadows"], r
    assert r["shadow_rays"] > 0 and r["rays"] >= r["camera_rays"] + r["shadow_rays"], r
    assert r["rays_per_s"] > r["camera_rays_per_s"] > 0 and r["trace_s"] > 0, r
# phong lights with three lights, diffuse with one: more shadow rays a camera ray
assert rows[0]["shadow_rays"] > 2 * rows[1]["shadow_rays"], rows
' "$tmp/bt.json"; then
  ok
else
  bad "bench trace --json: $(cat "$tmp/bt.json")"
fi
# --bvh: the same rays through the lab's BVH (the web build's intersector), said so.
if "$bin" bench trace phong --size 32x18 --spp 2 --runs 1 --shadows --bvh --json >"$tmp/bb.json" \
  2>&1 && python3 -c '
import json, sys
embree, bvh = json.load(open(sys.argv[1]))[0], json.load(open(sys.argv[2]))[0]
assert embree["intersector"] == "embree" and bvh["intersector"] == "bvh", (embree, bvh)
assert bvh["camera_rays"] == embree["camera_rays"], (embree, bvh)
assert abs(bvh["shadow_rays"] - embree["shadow_rays"]) <= embree["shadow_rays"] // 100, (embree, bvh)
' "$tmp/bt.json" "$tmp/bb.json"; then
  ok
else
  bad "bench trace --bvh --json: $(cat "$tmp/bb.json")"
fi
expect_success "bench trace, a table" bench trace envmap --size 32x18 --spp 1 --runs 1
if grep -q "M shadow/s" "$tmp/out" && grep -q "^envmap " "$tmp/out"; then ok; else bad "bench trace table: $(cat "$tmp/out")"; fi
expect_error "bench trace --runs 0" "--runs 0" bench trace phong --runs 0
# --vs-floor: the floor program times the scenes it draws, and says why it skips the others.
if "$bin" bench phong mirror --frames 2 --size 64x36 --vs-floor --set mirror.method=texture \
  --json >"$tmp/f.json" 2>&1 &&
  python3 -c '
import json, sys
b = json.load(open(sys.argv[1]))
floor = b["vs_floor"]
assert [r["scene"] for r in floor] == ["phong"], floor
assert floor[0]["floor_ms"] > 0 and floor[0]["compared"] and floor[0]["flip"] <= 0.01
' "$tmp/f.json" &&
  "$bin" bench mirror --frames 1 --size 64x36 --vs-floor --set mirror.method=texture 2>&1 |
  grep -q "mirror: no floor program (its mirror is drawn by the texture method)"; then
  ok
else
  bad "bench --vs-floor: $(cat "$tmp/f.json")"
fi
# A Param the raw reference does not follow (a spot light) makes another picture: not compared.
if "$bin" bench phong --frames 1 --size 64x36 --msaa 1 --vs-raw --set light0.type=spot \
  >"$tmp/spot.txt" 2>&1 && grep -q "draws another picture with these settings (FLIP .*): not compared" "$tmp/spot.txt"; then
  ok
else
  bad "bench --vs-raw with a spot: $(cat "$tmp/spot.txt")"
fi
expect_error "bench an unknown scene" "unknown scene 'nope'" bench nope
expect_error "bench zero frames" "--frames 0" bench diffuse --frames 0

# trace, compare and golf.
expect_success "trace" trace phong -o "$tmp/t.png" --size 48x27 --spp 2 --quiet --set shadows=true
if is_png "$tmp/t.png"; then ok; else bad "trace wrote no PNG"; fi
expect_success "compare a scene" compare mirror -o "$tmp/cmp.png" --size 48x27 --spp 2 --quiet
if is_png "$tmp/cmp.png"; then ok; else bad "compare <scene> wrote no sheet"; fi
expect_error "trace an unknown scene" "unknown scene 'nope'" trace nope --quiet
expect_error "trace bad spp" "--spp 0" trace phong -o "$tmp/x.png" --spp 0 --quiet
"$bin" compare "$tmp/d.png" "$tmp/d.png" >"$tmp/out" 2>&1 && grep -q "FLIP mean 0.0000 max 0.0000 | PSNR inf | SSIM 1.0000" "$tmp/out" && ok || bad "compare identical: $(cat "$tmp/out")"
expect_success "compare with a heat map" compare "$tmp/p.png" "$tmp/n.png" -o "$tmp/heat.png"
if is_png "$tmp/heat.png"; then ok; else bad "compare -o wrote no heat map"; fi
expect_error "compare different sizes" "images differ in size" compare "$tmp/d.png" "$tmp/e.png"
expect_error "compare a missing file" "$tmp/none.png" compare "$tmp/d.png" "$tmp/none.png"
if [ "$("$bin" golf | md5sum | cut -d' ' -f1)" = "bc4e44414a7cba9de7030e5887b7a51a" ]; then ok; else bad "golf output differs from the slide's program"; fi
expect_success "golf at another size" golf --size 160 -o "$tmp/golf.pgm"
expect_error "golf size zero" "--size 0" golf --size 0

# The viewer without a display: one clear line, exit code 2 (the window itself: window_tests).
DISPLAY= WAYLAND_DISPLAY= expect_error "view without a display" "no display" view diffuse
DISPLAY= WAYLAND_DISPLAY= expect_error "view: the message suggests the headless way" "shadelab render" view diffuse
expect_error "view of an unknown scene" "unknown scene 'nope'" view nope
expect_error "view --screenshot without --frames" "--screenshot needs --frames" view diffuse --screenshot "$tmp/v.png"

# Bad input: one line on stderr, exit code 2.
expect_error "unknown scene" "unknown scene 'nope'" render nope -o "$tmp/x.png"
expect_error "no scene" "name a scene" render -o "$tmp/x.png"
expect_error "bad size text" "expected WIDTHxHEIGHT" render diffuse -o "$tmp/x.png" --size big
expect_error "zero size" "each side must be 1 to 16384" render diffuse -o "$tmp/x.png" --size 0x10
expect_error "huge size" "each side must be 1 to 16384" render diffuse -o "$tmp/x.png" --size 20000x10
expect_error "bad msaa" "--msaa 3" render diffuse -o "$tmp/x.png" --msaa 3
expect_error "nan time" "--time" render diffuse -o "$tmp/x.png" --time nan
expect_error "unknown parameter" "unknown parameter 'nope'" render diffuse -o "$tmp/x.png" --set nope=1
expect_error "out of range" "outside the range" render diffuse -o "$tmp/x.png" --set exposure=-1
expect_error "malformed set" "expected name=value" render diffuse -o "$tmp/x.png" --set exposure
expect_error "unreadable mesh" "/no/such/mesh.obj" render diffuse -o "$tmp/x.png" --set mesh=/no/such/mesh.obj
expect_error "broken mesh" "index-past-end.obj:4: vertex index 4 is past the end" render diffuse -o "$tmp/x.png" \
  --set "mesh=$root/tests/data/obj/index-past-end.obj"
expect_error "broken texture" "huge-header.png" render diffuse -o "$tmp/x.png" \
  --set "floor.texture=$root/tests/data/png/huge-header.png"
expect_error "missing output folder" "does not exist" render diffuse -o "$tmp/none/x.png"
: >"$tmp/afile"
expect_error "output under a file" "does not exist" render diffuse -o "$tmp/afile/x.png"
expect_error "output is a folder" "is a folder" render diffuse -o "$tmp"
expect_error "unknown image type" "unknown image type" render diffuse -o "$tmp/x.tiff"
expect_error "all without -o" "pass -o DIR" render --all
expect_error "all into a file" "is a file, expected a folder" render --all -o "$tmp/afile"
expect_error "camera on its target" "eye and target are the same point" render diffuse -o "$tmp/x.png" \
  --set camera.eye=1,2,3 --set camera.target=1,2,3
expect_error "camera up along the view" "up points along the view direction" render diffuse -o "$tmp/x.png" \
  --set camera.eye=0,5,0 --set camera.target=0,0,0
expect_error "bad param in --all names the scene" "diffuse: parameter 'exposure'" render --all -o "$tmp/never" \
  --set exposure=-1
expect_error "unknown option" "see --help" render diffuse --bogus
expect_error "no command" "see --help"
expect_error "bad shader dir" "not a shader folder" render diffuse -o "$tmp/x.png" --shader-dir "$tmp"
if [ -e "$tmp/x.png" ] || [ -e "$tmp/x.tiff" ] || [ -e "$tmp/never" ]; then
  bad "a failed render left an output file or folder"
else
  ok
fi

# Scene files: every command takes FILE.json; --set reaches its Params; bad files are one line.
ex="$root/examples"
expect_success "render a scene file" render "$ex/toon.json" -o "$tmp/toon.png" --size 64x36 --set bands=2
is_png "$tmp/toon.png" && ok || bad "render toon.json wrote no PNG"
expect_success "list a scene file" list "$ex/toon.json"
grep -q "^    bands  *int  *= 4" "$tmp/out" && ok || bad "list toon.json lacks the annotated Param 'bands': $(cat "$tmp/out")"
expect_success "trace a scene file" trace "$ex/toon.json" -o "$tmp/toon-t.png" --size 32x18 --spp 1 --quiet
expect_success "bench a scene file" bench "$ex/slide23.json" --size 32x18 --frames 2
expect_success "compare two scene files" compare "$ex/toon.json" "$ex/toon.json" --size 64x36 -o "$tmp/same.png"
grep -q "FLIP mean 0.0000" "$tmp/out" && ok || bad "a file against itself: $(cat "$tmp/out")"
"$bin" compare "$ex/toon.json" "$ex/slide23.json" --size 64x36 -o "$tmp/diff.png" --fail-above 0.01 \
  --json >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q '"failed":true' "$tmp/out" && ok || bad "--fail-above: exit $rc, $(cat "$tmp/out")"
expect_success "compare --trace a scene file" compare --trace "$ex/toon.json" --size 32x18 --spp 1 \
  --quiet -o "$tmp/vs-trace.png"
printf '{"nodes": [], "camra": {}}' >"$tmp/typo.json"
expect_error "unknown key in a scene file" 'unknown key "camra" (did you mean "camera"?)' \
  render "$tmp/typo.json" -o "$tmp/never.png"
printf '{"nodes": [\n  {"name": "a",}\n]}' >"$tmp/syntax.json"
expect_error "syntax error in a scene file" "syntax.json:2:16: malformed JSON" render "$tmp/syntax.json" -o "$tmp/never.png"
expect_error "missing scene file" "missing.json" render "$tmp/missing.json" -o "$tmp/never.png"
expect_error "scene file Param out of range" "bands" render "$ex/toon.json" -o "$tmp/never.png" --set bands=99
[ ! -e "$tmp/never.png" ] && ok || bad "a failed scene-file render left an image"
(cd "$tmp" && "$bin" new-shader starter >"$tmp/out" 2>"$tmp/err") && ok || bad "new-shader: $(cat "$tmp/err")"
expect_success "the starter renders" render "$tmp/starter.json" -o "$tmp/starter.png" --size 64x36
expect_error "new-shader keeps what exists" "exists" new-shader "$tmp/starter"

# A model with a missing material library renders, with one warning naming it.
if "$bin" render diffuse -o "$tmp/nomtl.png" --size 64x36 --set "mesh=$root/tests/data/obj/missing-mtl.obj" 2>"$tmp/err" >/dev/null &&
  grep -qF "material library 'does-not-exist.mtl' not found" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 1 ] && is_png "$tmp/nomtl.png"; then
  ok
else
  bad "missing .mtl: $(cat "$tmp/err")"
fi

# info: what a model holds, without rendering; its warnings listed; a bad file is one line.
if "$bin" info "$root/tests/data/gltf/box.gltf" >"$tmp/out" 2>"$tmp/err" &&
  grep -qF "1 (12 triangles, 24 vertices)" "$tmp/out" && grep -qF "image 1 (normals.png)" "$tmp/out" &&
  grep -qF "warnings    0" "$tmp/out"; then ok; else bad "info box.gltf: $(cat "$tmp/out" "$tmp/err")"; fi
if "$bin" info "$root/tests/data/obj/missing-mtl.obj" >"$tmp/out" 2>"$tmp/err" &&
  grep -qF "warnings    1" "$tmp/out" && grep -qF "does-not-exist.mtl' not found" "$tmp/out"; then
  ok
else
  bad "info missing-mtl.obj: $(cat "$tmp/out" "$tmp/err")"
fi
# Models with what people's files have: vertex colors, emission, map options, transforms, alpha.
if "$bin" info "$root/tests/data/obj/features.obj" >"$tmp/out" 2>"$tmp/err" &&
  grep -qF "materials   1 (1 emissive, 1 normal-mapped)" "$tmp/out" &&
  grep -qF "colors      1 of the meshes have vertex colors" "$tmp/out" &&
  grep -qF "warnings    1" "$tmp/out" && grep -qF "d 0.75 (or Tr 0.25)" "$tmp/out" &&
  "$bin" render phong -o "$tmp/features-obj.png" --size 64x36 --set "mesh=$root/tests/data/obj/features.obj" 2>"$tmp/err" >/dev/null &&
  [ "$(wc -l <"$tmp/err")" -eq 1 ] && is_png "$tmp/features-obj.png"; then
  ok
else
  bad "features.obj: $(cat "$tmp/out" "$tmp/err")"
fi
if "$bin" info "$root/tests/data/gltf/features.gltf" >"$tmp/out" 2>"$tmp/err" &&
  grep -qF "materials   1 (1 emissive, 1 normal-mapped)" "$tmp/out" &&
  grep -qF "extensions  KHR_texture_transform, KHR_materials_emissive_strength" "$tmp/out" &&
  grep -qF "alphaMode MASK" "$tmp/out" && grep -qF "normalTexture reads other UVs" "$tmp/out" &&
  "$bin" trace phong -o "$tmp/features-gltf.png" --size 32x18 --spp 1 --set "mesh=$root/tests/data/gltf/features.gltf" 2>"$tmp/err" >/dev/null &&
  is_png "$tmp/features-gltf.png"; then
  ok
else
  bad "features.gltf: $(cat "$tmp/out" "$tmp/err")"
fi
expect_error "info on a bad model" "index-past-end.obj:4: vertex index 4 is past the end" info "$root/tests/data/obj/index-past-end.obj"

# export: a built-in scene as a file that renders the same bytes; bad input is one line, no file.
mkdir -p "$tmp/exported"
expect_success "export phong" export phong -o "$tmp/exported/phong.json" --set count=2 --set orbit=0.4
expect_success "render the built-in" render phong -o "$tmp/exported/a.png" --size 96x54 --time 1.5 --set count=2 --set orbit=0.4
expect_success "render its export" render "$tmp/exported/phong.json" -o "$tmp/exported/b.png" --size 96x54 --time 1.5
cmp -s "$tmp/exported/a.png" "$tmp/exported/b.png" && ok || bad "the exported phong draws another picture"
expect_success "export --set on the file's declared Param" render "$tmp/exported/phong.json" -o "$tmp/exported/c.png" --size 96x54 --set orbit=2
expect_error "export an unknown scene" "unknown scene" export nosuch -o "$tmp/exported/x.json"
expect_error "export to a non-json name" "expected a .json file name" export phong -o "$tmp/exported/x.png"
expect_error "export into a missing folder" "does not exist" export phong -o "$tmp/nowhere/x.json"
expect_error "export a model's mesh" "mesh comes from a model file" export diffuse -o "$tmp/exported/m.json" --set "mesh=$root/tests/data/obj/cube.obj"
[ ! -e "$tmp/exported/m.json" ] && [ ! -e "$tmp/exported/x.json" ] && ok || bad "a failed export left a file"

# A custom shader's uniform that nothing feeds: a warning naming file:line, --strict an error; a
# binding to no system value: one line naming the place.
mkdir -p "$tmp/unfed"
printf '#version 330\nin vec4 worldPos;\nuniform vec3 lightPosition;\nout vec4 c;\nvoid main() { c = vec4(lightPosition - worldPos.xyz, 1.0); }\n' >"$tmp/unfed/u.frag"
cat >"$tmp/unfed/u.json" <<'JSON'
{"shadelab": 1, "lights": [{"position": [0, 3, 0]}],
 "materials": {"m": {"technique": "custom", "fragment": "u.frag"}},
 "meshes": {"floor": {"shape": "plane"}}, "nodes": [{"name": "f", "mesh": "floor", "material": "m"}]}
JSON
"$bin" render "$tmp/unfed/u.json" --size 16x16 -o "$tmp/unfed/u.png" >/dev/null 2>"$tmp/err" &&
  grep -qF "u.frag:3: uniform 'lightPosition' is never set: did you mean lightPos?" "$tmp/err" && ok ||
  bad "an unfed uniform's warning: $(cat "$tmp/err")"
expect_error "an unfed uniform under --strict" "u.frag:3: uniform 'lightPosition' is never set" render "$tmp/unfed/u.json" --size 16x16 -o "$tmp/unfed/s.png" --strict
[ ! -e "$tmp/unfed/s.png" ] && ok || bad "--strict left a picture"
sed 's/"fragment": "u.frag"/"fragment": "u.frag", "bind": {"lightPosition": "light0.positon"}/' "$tmp/unfed/u.json" >"$tmp/unfed/b.json"
expect_error "a binding to no system value" "'light0.positon' is not a system value: did you mean light0.position?" render "$tmp/unfed/b.json" --size 16x16 -o "$tmp/unfed/b.png"

# A Shadertoy shader given as the scene; --frames with a pattern writes each frame.
printf 'void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, float(iFrame) / 255.0, 1.0); }\n' >"$tmp/unfed/toy.glsl"
expect_success "render a Shadertoy shader" render "$tmp/unfed/toy.glsl" --size 16x8 -o "$tmp/unfed/toy.png"
is_png "$tmp/unfed/toy.png" && ok || bad "render toy.glsl wrote no PNG"
expect_success "render --frames with a pattern" render "$tmp/unfed/toy.glsl" --size 8x8 --frames 3 -o "$tmp/unfed/f_%03d.png"
[ -f "$tmp/unfed/f_000.png" ] && [ -f "$tmp/unfed/f_002.png" ] && [ ! -e "$tmp/unfed/f_003.png" ] && ok || bad "--frames 3 did not write f_000..f_002"
expect_error "a frame pattern with two %" "a frame pattern has one %d" render "$tmp/unfed/toy.glsl" --frames 2 -o "$tmp/unfed/%d_%d.png"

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
