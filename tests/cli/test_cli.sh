#!/usr/bin/env bash
# The command line as a user meets it: exit codes, one-line errors, nothing half-written. The
# explain commands' (probe, check, --watch, exercises): test_cli_explain.sh; bench trace's:
# test_cli_trace.sh.
# Usage: test_cli.sh path/to/shadelab
source "$(dirname "$0")/cli_lib.sh" "$1"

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

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
