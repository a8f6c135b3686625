#!/usr/bin/env bash
# The BRDF lab as a user meets it: `brdf FILE` (the sheet, --json) and `check FILE --as brdf`, on
# BRDF Explorer's files and entry-point shaders, and their bad input.
# Usage: test_cli_brdf.sh path/to/shadelab
source "$(dirname "$0")/cli_lib.sh" "$1"
data="$root/tests/data/brdf"

# --json: the issue's fields with their types; Lambert at reflectance 0.6 has albedo 0.6 at every
# angle the JSON promises, is reciprocal, finite and non-negative.
if "$bin" brdf "$data/lambert.brdf" --set reflectance=0.6 --json >"$tmp/lambert.json" 2>"$tmp/err" &&
  python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
thetas = [a["theta"] for a in d["albedo"]]
for t in (0, 15, 30, 45, 60, 75, 85):
    assert t in thetas, (t, thetas)
for a in d["albedo"]:
    assert len(a["rgb"]) == 3 and all(abs(c / 0.6 - 1) < 0.005 for c in a["rgb"]), a
    assert a["converged"] and a["error"] <= 0.005, a
r = d["reciprocity"]
assert isinstance(r["max_rel"], float) and r["max_rel"] < 1e-3, r
assert len(r["worst"]["L"]) == 3 and len(r["worst"]["V"]) == 3, r
assert isinstance(d["min"], float) and d["min"] >= 0, d["min"]
assert d["nonfinite"] == 0 and isinstance(d["samples"], int) and d["samples"] > 100000, d
assert "reflectance=0.6" in d["params"], d["params"]
assert [p["name"] for p in d["properties"]] == ["finite", "non-negative", "horizon", "reciprocal", "energy"]
' "$tmp/lambert.json"; then ok; else bad "brdf --json: $(cat "$tmp/err") $(head -c 400 "$tmp/lambert.json")"; fi

# The sheet: a PNG of three views a row, two rows, at --size.
if "$bin" brdf "$root/examples/ggx.frag" --size 128 --spp 1 -o "$tmp/ggx.png" >"$tmp/out" 2>"$tmp/err" &&
  is_png "$tmp/ggx.png" && python3 -c '
import struct, sys
w, h = struct.unpack(">II", open(sys.argv[1], "rb").read()[16:24])
assert (w, h) == (3 * 128 + 4 * 14, 84 + 2 * (128 + 16 + 14) + 14), (w, h)
' "$tmp/ggx.png" && grep -q "pass energy" "$tmp/out"; then ok; else bad "brdf -o: $(cat "$tmp/err")"; fi

# check --as brdf: the GGX example holds all five (exit 0); the toon shader is not physical
# (exit 1), and --json names each property's worst pair and carries the brdf's figures.
expect_success "check ggx.frag --as brdf" check "$root/examples/ggx.frag" --as brdf
# A path relative to where it is run, as a student types it.
if (cd "$root" && "$bin" check examples/ggx.brdf --as brdf >"$tmp/out" 2>"$tmp/err") &&
  grep -q "9 of 9 properties hold as brdf" "$tmp/out"; then ok; else bad "check a relative .brdf: $(cat "$tmp/err")"; fi
"$bin" check "$root/examples/toon.frag" --as brdf --json >"$tmp/toon.json" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 1 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["as"] == "brdf" and not d["passed"], d
by = {p["name"]: p for p in d["properties"]}
assert by["reciprocal"]["status"] == "failed" and len(by["reciprocal"]["worst"]["L"]) == 3, by
assert by["reciprocal"]["value"] > 1e-3 and by["finite"]["status"] == "passed", by
assert len(d["details"]["albedo"]) >= 7, d["details"]
' "$tmp/toon.json"; then ok; else bad "check toon --as brdf: exit $rc, $(cat "$tmp/err")"; fi

# The .brdf parser's warnings reach the user: a '#' line in the shader is BRDF Explorer's comment.
printf 'analytic\n::begin shader\n# lambert\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(0.3); }\n::end shader\n' >"$tmp/hash.brdf"
if "$bin" brdf "$tmp/hash.brdf" --json >"$tmp/out" 2>"$tmp/err" &&
  grep -q "hash.brdf:3: a '#' line in the shader section is a comment" "$tmp/err"; then ok; else bad "a .brdf's warning: $(cat "$tmp/err")"; fi

# Bad input: one line, exit 2.
expect_error "brdf of no file" "nope.brdf: no such file" brdf "$tmp/nope.brdf" --json
expect_error "brdf of a shader without brdf()" "not on the surface entry point" brdf "$root/shaders/diffuse.frag" --json
expect_error "brdf --size out of range" "--size 20: expected 128 to 1024" brdf "$data/lambert.brdf" --size 20
printf 'analytic\n::begin parameters\nfloat k 0 1\n::end parameters\n' >"$tmp/short.brdf"
expect_error "a .brdf parameter without its default" "short.brdf:3:" brdf "$tmp/short.brdf" --json
printf 'analytic\n::begin parameters\nvec2 k 0 1 0.5\n::end parameters\n' >"$tmp/type.brdf"
expect_error "a .brdf parameter of an unknown type" "type.brdf:3: unknown parameter type 'vec2'" brdf "$tmp/type.brdf" --json
printf 'analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(1.0); }\n' >"$tmp/open.brdf"
expect_error "a .brdf section without its ::end" "open.brdf:2: ::begin shader has no ::end shader" check "$tmp/open.brdf" --as brdf
printf 'analytic\n::begin shader\nvec3 f(vec3 L) { return L; }\n::end shader\n' >"$tmp/nobrdf.brdf"
expect_error "a .brdf without BRDF()" "nobrdf.brdf:2: the shader section defines no vec3 BRDF" brdf "$tmp/nobrdf.brdf" --json
if "$bin" brdf "$tmp/nobrdf.brdf" --json 2>&1 | grep -q "brdf-lab.json"; then bad "the lab's own scene leaks into a .brdf's error"; else ok; fi
printf 'analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return oops; }\n::end shader\n' >"$tmp/broken.brdf"
expect_error "a .brdf that does not compile" "broken.brdf:3:" check "$tmp/broken.brdf" --as brdf
expect_error "check --as brdf with a vertex shader" "--vertex: a brdf has no vertex stage" check "$data/lambert.brdf" --as brdf --vertex "$root/shaders/surface.vert"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
