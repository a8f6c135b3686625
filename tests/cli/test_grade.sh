#!/usr/bin/env bash
# `shadelab grade` over a class that has a bit of everything: a good shader, a wrong one, one
# that does not compile, an endless loop, an include, a texture and a model's material library
# that leave their folder, a scene file, a link out of its folder. Every row must be right, the batch must finish, and the
# report must open in Chromium (web/test/report.mjs). On softpipe, where an endless loop never
# ends, the loop guard must find it before it can hang, and the time limit stop a slow shader.
# Usage: test_grade.sh path/to/shadelab
source "$(dirname "$0")/cli_lib.sh" "$1"

class="$tmp/class"
mkdir -p "$class"/{alice,bob,carol,dave,eve,frank,gina,hal,ivan}
cp "$root/shaders/phong.frag" "$class/alice/phong.frag"
cat >"$class/bob/phong.frag" <<'GLSL'
#version 330 core
// Phong with the light vector turned round.
#include "common/entry.glsl"
vec3 brdf(Surface s, LightSample l) {
  return phongTerm(s.normal, -l.L, s.view, s.albedo, l.color, l.specular);
}
GLSL
printf '#version 330 core\nout vec4 c;\nvoid main() { c = ; }\n' >"$class/carol/phong.frag"
cat >"$class/dave/phong.frag" <<'GLSL'
#version 330 core
#include "common/entry.glsl"
uniform float never;  // 0: the loop below never ends
vec3 brdf(Surface s, LightSample l) {
  float x = 0.0;
  for (int i = 0; never < 1.0; ++i) x += 1.0;
  return vec3(x);
}
GLSL
echo "// not the student's" >"$tmp/secret.glsl"
printf '#version 330 core\n#include "../../secret.glsl"\n#include "common/entry.glsl"\n#include "common/phong_brdf.glsl"\n' \
  >"$class/eve/phong.frag"
cat >"$class/frank/scene.json" <<'JSON'
{"shadelab": 1, "textures": {"t": {"file": "../../secret.png"}},
 "materials": {"m": {"technique": "diffuse", "texture": "t"}},
 "meshes": {"p": {"shape": "plane"}}, "nodes": [{"mesh": "p", "material": "m"}]}
JSON
"$bin" export phong -o "$class/gina/scene.json" >/dev/null 2>&1 || bad "export phong"
ln -s "$tmp/secret.glsl" "$class/hal/phong.frag"
# A model whose material library lies outside: the loader would carry on without it.
printf 'newmtl m\nKd 1 0 0\n' >"$tmp/secret.mtl"
printf 'mtllib ../../secret.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$class/ivan/tri.obj"
echo '{"shadelab": 1, "nodes": [{"name": "t", "model": "tri.obj"}]}' >"$class/ivan/scene.json"

"$bin" grade phong "$class"/* --as phong --size 96x54 --jobs 2 -o "$tmp/report" >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] || bad "grade exit $rc: $(cat "$tmp/err")"
python3 - "$tmp/report" <<'PY' || bad "grades.csv / grades.json"
import csv, json, sys
report = sys.argv[1]
rows = {r["submission"]: r for r in csv.DictReader(open(report + "/grades.csv"))}
assert list(csv.reader(open(report + "/grades.csv")))[0] == \
    ["submission", "passed", "flip", "psnr", "ssim", "failed_properties", "error"]
want = {
    "alice": ("yes", ""), "gina": ("yes", ""),
    "bob": ("no", ""), "carol": ("no", "does not compile"),
    "dave": ("no", "an endless loop"), "eve": ("no", "outside the submission's folder"),
    "frank": ("no", "leaves the folder"), "hal": ("no", "a link out of the submission's folder"),
    "ivan": ("no", "secret.mtl: outside the submission's folder"),
}
assert sorted(rows) == sorted(want), sorted(rows)
for name, (passed, error) in want.items():
    r = rows[name]
    assert r["passed"] == passed, (name, r)
    assert error in r["error"] and (error or not r["error"]), (name, r)
assert float(rows["alice"]["flip"]) == 0.0 and rows["alice"]["failed_properties"] == ""
assert float(rows["bob"]["flip"]) > 0.1 and "falloff" in rows["bob"]["failed_properties"], rows["bob"]
assert "\n" not in open(report + "/grades.csv").read().split("\n", 1)[1].replace("\n", "", len(rows) - 1).rstrip("\n")
graded = json.load(open(report + "/grades.json"))
assert len(graded["submissions"]) == 9 and graded["as"] == "phong"
bob = next(s for s in graded["submissions"] if s["submission"] == "bob")
assert any(p["status"] == "failed" and p["mistake"] for p in bob["properties"]), bob
PY
if command -v node >/dev/null && [ -d "$root/web/node_modules/puppeteer-core" ]; then
  node "$root/web/test/report.mjs" "$tmp/report" 9 || bad "the report in Chromium"
else
  bad "node or web/node_modules missing (scripts/bootstrap installs them)"
fi

# softpipe runs an endless loop for ever: the guard finds it before any draw that could hang
# (as on a GPU), and a shader that merely takes too long is stopped by the time limit while the
# rest is graded.
mkdir -p "$tmp/slow/kim"
cat >"$tmp/slow/kim/phong.frag" <<'GLSL'
#version 330 core
#include "common/entry.glsl"
vec3 brdf(Surface s, LightSample l) {
  float x = 0.5;
  for (int i = 0; i < 40000; ++i) x = fract(x * 3.7 + 0.1);  // ends, slowly
  return vec3(x);
}
GLSL
GALLIUM_DRIVER=softpipe "$bin" grade phong "$class/alice" "$class/dave" "$tmp/slow/kim" --as phong \
  --size 96x54 --time-limit 4 -o "$tmp/soft" >"$tmp/out" 2>"$tmp/err"
if ! python3 - "$tmp/soft" <<'PY'; then bad "softpipe: $(cat "$tmp/err")"; fi
import csv, sys
rows = {r["submission"]: r for r in csv.DictReader(open(sys.argv[1] + "/grades.csv"))}
assert rows["alice"]["passed"] == "yes", rows
assert "an endless loop" in rows["dave"]["error"], rows
assert "did not finish within 4 s" in rows["kim"]["error"], rows
PY

# --frames: the reference and every submission drawn as `render --frames` draws them, the last
# frame graded. The reference is render's picture byte for byte (and not frame 0's), and the
# shipped shader, drawn the same way, matches it exactly; --trace traces that last frame (at
# 11 / 4 s), not the scene as built.
mkdir -p "$tmp/seqclass/lee"
cp "$root/shaders/diffuse.frag" "$tmp/seqclass/lee/diffuse.frag"
"$bin" grade diffuse "$tmp/seqclass/lee" --as diffuse --size 96x54 --frames 12 --fps 4 --trace \
  -o "$tmp/seq" >"$tmp/out" 2>"$tmp/err" || bad "grade --frames: $(cat "$tmp/err")"
"$bin" render diffuse --size 96x54 --frames 12 --fps 4 -o "$tmp/last.png" >/dev/null 2>&1
"$bin" render diffuse --size 96x54 -o "$tmp/first.png" >/dev/null 2>&1
"$bin" trace diffuse --size 96x54 --time 2.75 --spp 16 -o "$tmp/last-trace.png" >/dev/null 2>&1
"$bin" compare "$tmp/last-trace.png" "$tmp/last.png" --json >"$tmp/last-trace.json" 2>&1
python3 -c '
import json, sys
row = {r["submission"]: r for r in json.load(open(sys.argv[1]))["submissions"]}["lee"]
want = json.load(open(sys.argv[2]))["flip_mean"]
assert abs(row["flip_trace"] - want) <= 1e-6, (row["flip_trace"], want)
' "$tmp/seq/grades.json" "$tmp/last-trace.json" ||
  bad "grade --frames --trace: flip_trace is not the last frame traced against it"
if cmp -s "$tmp/seq/reference.png" "$tmp/last.png" && ! cmp -s "$tmp/last.png" "$tmp/first.png" &&
  python3 -c '
import csv, sys
rows = {r["submission"]: r for r in csv.DictReader(open(sys.argv[1]))}
assert rows["lee"]["passed"] == "yes" and float(rows["lee"]["flip"]) == 0.0, rows
' "$tmp/seq/grades.csv"; then :; else
  bad "grade --frames: the reference is not render --frames' last frame, or lee's differs"
fi
"$bin" grade phong "$class/alice" --frames 0 -o "$tmp/r4" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "\-\-frames 0" "$tmp/err" || bad "grade --frames 0: $(cat "$tmp/err")"

# Bad input: one line, exit 2.
"$bin" grade phong "$tmp/nothere" -o "$tmp/r2" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "a submission is a folder" "$tmp/err" ||
  bad "grade of a missing folder: $(cat "$tmp/err")"
"$bin" grade phong "$class/alice" "$class/alice" -o "$tmp/r3" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "a second submission named 'alice'" "$tmp/err" || bad "two alices: $(cat "$tmp/err")"

echo "grade: $failed failed"
[ "$failed" -eq 0 ]
