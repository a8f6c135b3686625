#!/usr/bin/env bash
# bench trace as a user meets it: rays per second by kind, the BVH beside Embree, the brdfs'
# GLSL on the tracer's hits (--custom) and the live reference (--live).
# Usage: test_cli_trace.sh path/to/shadelab
source "$(dirname "$0")/cli_lib.sh" "$1"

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
# --custom and --live: the same scene through its brdfs' GLSL on the hits (every hit shaded
# there, the same camera rays), and the live reference on the same view.
if "$bin" bench trace phong --size 32x18 --spp 2 --runs 1 --custom --live --live-seconds 0.3 \
  --json >"$tmp/bc.json" 2>&1 && python3 -c '
import json, sys
rows = {r["scene"]: r for r in json.load(open(sys.argv[1]))}
cpp, glsl, live = rows["phong"], rows["phong glsl"], rows["phong live"]
assert cpp["shaded_hits"] == 0 and 0 < glsl["shaded_hits"] <= glsl["camera_rays"], rows
assert glsl["camera_rays"] == cpp["camera_rays"] and glsl["rays_per_s"] > 0, rows
assert live["spp"] >= 1 and live["rays_per_s"] > 0, rows
' "$tmp/bc.json"; then
  ok
else
  bad "bench trace --custom --live --json: $(cat "$tmp/bc.json")"
fi
expect_success "bench trace, a table" bench trace envmap --size 32x18 --spp 1 --runs 1
if grep -q "M shadow/s" "$tmp/out" && grep -q "^envmap " "$tmp/out"; then ok; else bad "bench trace table: $(cat "$tmp/out")"; fi
expect_error "bench trace --runs 0" "--runs 0" bench trace phong --runs 0

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
