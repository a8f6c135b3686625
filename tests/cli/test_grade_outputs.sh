#!/usr/bin/env bash
# `grade` where a course keeps its grades: a class of five scored by a rubric (the shipped shader,
# 1/d, back faces lit from the wrong side, one that does not compile, a normal not renormalized
# with partial credit), every score
# derived here from the row's statuses and FLIP, not read back; JUnit XML valid against the
# schema CI systems read (tests/data/junit/junit.xsd, with xmllint) and holding each check,
# Gradescope's results.json with the fields and types its specification names, and bad rubrics.
# Usage: test_grade_outputs.sh path/to/shadelab path/to/clip_frame
source "$(dirname "$0")/cli_lib.sh" "$1"
frame="$(realpath "$2")"  # tests/tools/clip_frame: a clip decoded

class="$tmp/class"
mkdir -p "$class"/{ann,ben,cat,dan,eli}
cp "$root/shaders/diffuse.frag" "$class/ann/diffuse.frag"
sed 's|float attenuation = 1.0 / (dist \* dist);|float attenuation = 1.0 / dist;|' \
  "$root/shaders/diffuse.frag" >"$class/ben/diffuse.frag"
sed 's|vec3 N = normalize(normal.xyz) \* (gl_FrontFacing ? 1.0 : -1.0);|vec3 N = normalize(normal.xyz);|' \
  "$root/shaders/diffuse.frag" >"$class/cat/diffuse.frag"
printf '#version 330 core\nout vec4 c;\nvoid main() { c = ; }\n' >"$class/dan/diffuse.frag"
sed 's|vec3 N = normalize(normal.xyz) \* (gl_FrontFacing ? 1.0 : -1.0);|vec3 N = normal.xyz * (gl_FrontFacing ? 1.0 : -1.0);|' \
  "$root/shaders/diffuse.frag" >"$class/eli/diffuse.frag"
for s in ben cat eli; do cmp -s "$root/shaders/diffuse.frag" "$class/$s/diffuse.frag" && bad "the bug did not apply to $s"; done
rubric="$root/examples/rubrics/diffuse.json"
"$bin" grade diffuse "$class"/* --as diffuse --size 96x54 --rubric "$rubric" -o "$tmp/report" \
  --junit "$tmp/junit.xml" >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && python3 - "$tmp/report" "$rubric" <<'PY'; then ok; else bad "grade --rubric: exit $rc, $(cat "$tmp/err")"; fi
import csv, json, sys
report, rubric = sys.argv[1], json.load(open(sys.argv[2]))
rows = {r["submission"]: r for r in json.load(open(report + "/grades.json"))["submissions"]}
top = rubric["submitted"] + max(f["points"] for f in rubric["flip"]) + sum(
    p if isinstance(p, (int, float)) else p["points"] for p in rubric["properties"].values())
def expected(row):
    score = rubric["submitted"]
    flips = [f["points"] for f in rubric["flip"] if "flip" in row and row["flip"] <= f["below"]]
    score += max(flips) if flips else 0
    checked = {p["name"]: p for p in row.get("properties", [])}
    for name, p in rubric["properties"].items():
        points = p if isinstance(p, (int, float)) else p["points"]
        c = checked.get(name)
        if c and c["status"] == "passed":
            score += points
        elif c and c["status"] == "failed" and isinstance(p, dict) and p.get("partial"):
            score += round(points * max(0.0, 1 - c["off"] / c["compared"]) * 100) / 100
    if "error" in row:
        score = min(score, rubric["cap"])
    return round(score * 100) / 100
for name, r in rows.items():
    assert abs(r["score"] - expected(r)) < 1e-9 and r["max"] == top, (name, r["score"], expected(r), r["max"], top)
assert rows["ann"]["score"] == top, rows["ann"]
assert rows["ben"]["score"] < top - 3 and "falloff" in rows["ben"]["failed"], rows["ben"]
assert rows["cat"]["score"] < top and "back-faces" in rows["cat"]["failed"], rows["cat"]
assert rows["dan"]["score"] == rubric["cap"] and "error" in rows["dan"], rows["dan"]
assert rows["eli"]["failed"] == ["unit-normal"], rows["eli"]
partial = next(i for i in rows["eli"]["items"] if i["name"] == "unit-normal")
assert 0 < partial["points"] < partial["max"] and "partial" in partial["output"], partial
assert len({rows[n]["score"] for n in rows}) == 4, {n: rows[n]["score"] for n in rows}
items = {i["name"]: i for i in rows["ben"]["items"]}
assert items["falloff"]["points"] == 0 and items["falloff"]["max"] == 3 and items["falloff"]["output"], items
lines = {r["submission"]: r for r in csv.DictReader(open(report + "/grades.csv"))}
assert all(float(lines[n]["score"]) == rows[n]["score"] and float(lines[n]["max"]) == top for n in rows), lines
page = open(report + "/index.html").read()
assert "Scored by the rubric: mean" in page and f"{rows['ann']['score']:g} / {top:g}" in page
PY
# The report and each student's feedback page in Chromium: the plots' marks, the links, the
# pictures, the failed properties with their sentences and pictures, the marked compiler line.
if command -v node >/dev/null && [ -d "$root/web/node_modules/puppeteer-core" ]; then
  node "$root/web/test/report.mjs" "$tmp/report" 5 >"$tmp/chromium" 2>&1 || bad "the report in Chromium: $(cat "$tmp/chromium")"
  node "$root/web/test/feedback.mjs" "$tmp/report" >"$tmp/chromium" 2>&1 && ok || bad "the feedback pages in Chromium: $(cat "$tmp/chromium")"
else
  bad "node or web/node_modules missing (scripts/bootstrap installs them)"
fi

if xmllint --noout --schema "$root/tests/data/junit/junit.xsd" "$tmp/junit.xml" 2>"$tmp/xmlerr" &&
  python3 - "$tmp/junit.xml" <<'PY'; then ok; else bad "JUnit: $(cat "$tmp/xmlerr")"; fi
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
suites = {s.get("name"): s for s in root.findall("testsuite")}
assert sorted(suites) == ["ann", "ben", "cat", "dan", "eli"], sorted(suites)
def case(s, n): return next(c for c in suites[s].findall("testcase") if c.get("name") == n)
assert all(len(c) == 0 for c in suites["ann"].findall("testcase")), "ann passes every case"
f = case("ben", "falloff").find("failure")
assert f is not None and "1/d" in f.get("message") or "distance" in f.get("message"), ET.tostring(case("ben", "falloff"))
assert case("ben", "spot").find("skipped") is not None
assert case("dan", "picture").find("error") is not None and "compile" in case("dan", "picture").find("error").get("message")
assert int(root.get("tests")) == sum(len(s.findall("testcase")) for s in suites.values())
assert int(root.get("failures")) == sum(1 for s in suites.values() for c in s.findall("testcase") if c.find("failure") is not None)
props = {p.get("name"): p.get("value") for p in suites["ann"].find("properties")}
assert float(props["score"]) == float(props["max"]), props
PY

# Gradescope: one submission's results.json, the fields its specification names with their types.
if "$bin" grade diffuse "$class/ben" --as diffuse --size 96x54 --rubric "$rubric" -o "$tmp/gs" \
    --gradescope "$tmp/results.json" >"$tmp/out" 2>"$tmp/err" && python3 - "$tmp/results.json" <<'PY'; then ok; else bad "--gradescope: $(cat "$tmp/err")"; fi
import json, sys
r = json.load(open(sys.argv[1]))
assert isinstance(r["score"], (int, float)) and isinstance(r["execution_time"], (int, float)), r
assert r["output_format"] in ("text", "html", "simple_format", "md", "ansi") and isinstance(r["output"], str)
assert r["visibility"] in ("hidden", "after_due_date", "after_published", "visible") and r["stdout_visibility"] == "hidden"
assert r["tests"] and all(isinstance(t["name"], str) and isinstance(t["score"], (int, float)) and
                          isinstance(t["max_score"], (int, float)) and isinstance(t["output"], str) and
                          t["status"] in ("passed", "failed") and t["visibility"] == "visible" for t in r["tests"]), r["tests"]
assert abs(sum(t["score"] for t in r["tests"]) - r["score"]) < 1e-9
falloff = next(t for t in r["tests"] if t["name"] == "falloff")
assert falloff["score"] == 0 and falloff["max_score"] == 3 and falloff["status"] == "failed"
PY
# grade --as brdf: each submission's brdf in the reference's custom materials, judged by its
# picture and by check --as brdf: the GGX example passes; with its specular term left without
# N.L it fails reciprocal and energy; BRDF Explorer's Lambert (a .brdf) holds the physics but
# draws white where the reference is colored.
mkdir -p "$tmp/bclass/good" "$tmp/bclass/nocos" "$tmp/bclass/lambert"
cp "$root/examples/ggx.frag" "$tmp/bclass/good/"
sed 's|  return PI \* NL \* (diffuse \* l.color + specular \* l.specular);|  return PI * (NL * diffuse * l.color + specular * l.specular);|' \
  "$root/examples/ggx.frag" >"$tmp/bclass/nocos/ggx.frag"
cp "$root/tests/data/brdf/lambert.brdf" "$tmp/bclass/lambert/"
if "$bin" grade "$root/examples/ggx.json" "$tmp/bclass/good" "$tmp/bclass/nocos" "$tmp/bclass/lambert" \
    --as brdf --size 96x54 -o "$tmp/breport" >"$tmp/out" 2>"$tmp/err" || [ $? -eq 1 ]; then
  if python3 -c '
import json, sys
rows = {r["submission"]: r for r in json.load(open(sys.argv[1]))["submissions"]}
assert rows["good"]["passed"] and rows["good"]["failed"] == [], rows["good"]
assert [p["name"] for p in rows["good"]["properties"]] == ["finite", "non-negative", "horizon", "reciprocal", "energy", "falloff", "spot", "directional", "shadow"]
assert not rows["nocos"]["passed"] and rows["nocos"]["failed"] == ["reciprocal", "energy"], rows["nocos"]
assert not rows["lambert"]["passed"] and rows["lambert"]["failed"] == [] and rows["lambert"]["flip"] > 0.3, rows["lambert"]
' "$tmp/breport/grades.json"; then ok; else bad "grade --as brdf: $(cat "$tmp/out")"; fi
else
  bad "grade --as brdf: exit $? ($(cat "$tmp/err"))"
fi

# grade --frames N: each submission's frames as a clip on its feedback page (WebM, in order).
if "$bin" grade diffuse "$class/ann" --as diffuse --size 96x54 --frames 8 --fps 24 -o "$tmp/frames" \
    >"$tmp/out" 2>"$tmp/err" && "$frame" "$tmp/frames/ann/clip.webm" | grep -q "^frames 8 fps 24 codec vp9" &&
  grep -q '<video id="clip" src="clip.webm"' "$tmp/frames/ann/feedback.html"; then ok; else bad "grade --frames' clip: $(cat "$tmp/err")"; fi

expect_error "--gradescope with two submissions" "--gradescope writes one submission's results.json" \
  grade diffuse "$class/ann" "$class/ben" --as diffuse --gradescope "$tmp/x.json" -o "$tmp/r2"
printf '{"shadelab_rubric": 1, "properties": {"falloff": "three"}}' >"$tmp/bad.json"
expect_error "a rubric's points not a number" "bad.json: properties.falloff: expected points" \
  grade diffuse "$class/ann" --as diffuse --rubric "$tmp/bad.json" -o "$tmp/r3"
printf '{"shadelab_rubric": 1, "flip": [{"below": 0, "points": 2}]}' >"$tmp/flip.json"
expect_error "a rubric's FLIP threshold of 0" "flip.json: flip[0].below: expected a mean FLIP above 0" \
  grade diffuse "$class/ann" --as diffuse --rubric "$tmp/flip.json" -o "$tmp/r4"
printf '{"shadelab_rubric": 1, "pionts": 2}' >"$tmp/key.json"
expect_error "a rubric's unknown key" "key.json: pionts: unknown key" \
  grade diffuse "$class/ann" --as diffuse --rubric "$tmp/key.json" -o "$tmp/r5"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
