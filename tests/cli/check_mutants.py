#!/usr/bin/env python3
"""Does `shadelab check` catch the bugs students make? For each technique it takes, `check`
must pass the shipped shader as a student would hand it in (a copy of the technique's files),
and fail every one-line bug of tests/mutants/shader_bugs.json that applies to the technique,
naming a property; a bug in a file the technique's program does not include does not apply.
Where a bug sits in code the technique's program includes but never runs, or runs only where
`check` has no business (a mirror's reflected view), NOT_APPLICABLE says so with the reason,
and `check` must pass it: the list cannot hide a miss.

  check_mutants.py SHADELAB [--driver llvmpipe|softpipe] [--first]

--first: each bug against the first technique it applies to (a quicker pass, for softpipe).
Exit 1 on any shipped shader failing, any applicable bug passing, or a listed one failing.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHADERS = os.path.join(ROOT, "shaders")
# The technique -> its files, as a student copies them.
TECHNIQUES = {
    "diffuse": ("diffuse.frag", "diffuse.vert"),
    "phong": ("phong.frag", "surface.vert"),
    "blinn-phong": ("phong.frag", "surface.vert"),
    "normalmap": ("normalmap.frag", "surface.vert"),
    "envmap": ("envmap.frag", "surface.vert"),
    "fur": ("fur.frag", "fur.vert"),
}
FRAME = ("tangent = vec4(m * t.xyz,", "determinant(m) < 0.0 ? -t.w : t.w",
         "s.bitangent = s.handedness * cross(N, s.tangent);",
         "return s.frontFacing ? mapped : -mapped;",
         "vec3 T = tangent.xyz - N * dot(N, tangent.xyz);")
LIGHT_LOOP = ("L /= dist;", "normalize(L + V)", "specularColor * specularTerm(N, L, V)",
              "d2 = dist * dist;", "L = lights[i].position - P;", "vec3 R = reflect(-V, N);",
              "L = -lights[i].direction;", "spotCone(i, -L)",
              "if (NdotL <= 0.0) return vec3(0.0);")


def not_applicable(bug, technique):
    """Why a bug in an included file cannot change the technique's picture, or None."""
    text = bug["from"]
    if "shadowToLightWorld" in text or "gl_ClipDistance" in text:
        return "only a mirror's reflected view sets it to anything but the identity"
    if text in FRAME and technique != "normalmap":
        return "the tangent frame is read by a normal map alone"
    if bug["file"] == "common/lights.glsl" and technique == "diffuse" and text in LIGHT_LOOP:
        return "diffuse.frag computes its own light (slide 27); the light loop is the entry point's"
    if text == "if (NdotL <= 0.0) return vec3(0.0);" and technique == "fur":
        return "fur.frag calls phong(), which skips a light behind the surface before phongTerm"
    if text == "normalize(L + V)" and technique != "blinn-phong":
        return "Blinn-Phong's half vector; the others take Phong's R"
    if text == "vec3 R = reflect(-V, N);" and technique == "blinn-phong":
        return "Phong's R; Blinn-Phong takes the half vector"
    return None


def closure(folder, name, seen):
    if name in seen:
        return seen
    seen.add(name)
    text = open(os.path.join(folder, name)).read()
    for inc in re.findall(r'#include "([^"]+)"', text):
        beside = os.path.normpath(os.path.join(os.path.dirname(name), inc))
        closure(folder, beside if os.path.exists(os.path.join(folder, beside)) else inc, seen)
    return seen


def run_check(binary, folder, technique, env):
    frag, vert = TECHNIQUES[technique]
    p = subprocess.run([binary, "check", os.path.join(folder, frag), "--vertex",
                        os.path.join(folder, vert), "--as", technique, "--size", "48", "--json"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                       timeout=300)
    report = json.loads(p.stdout) if p.returncode in (0, 1) and p.stdout else None
    return p.returncode, report, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--driver", default="llvmpipe", choices=["llvmpipe", "softpipe"])
    ap.add_argument("--first", action="store_true")
    args = ap.parse_args()
    env = dict(os.environ)
    if args.driver == "softpipe":
        env.update(GALLIUM_DRIVER="softpipe", LIBGL_ALWAYS_SOFTWARE="1")
    bugs = json.load(open(os.path.join(ROOT, "tests/mutants/shader_bugs.json")))["bugs"]
    includes = {t: closure(SHADERS, f, set()) | closure(SHADERS, v, set())
                for t, (f, v) in TECHNIQUES.items()}
    problems, caught, skipped = [], 0, 0
    work = tempfile.mkdtemp(prefix="shadelab-check-mutants.")
    try:
        shipped = os.path.join(work, "shipped")
        shutil.copytree(SHADERS, shipped)
        for t in TECHNIQUES:
            rc, report, err = run_check(args.binary, shipped, t, env)
            if rc != 0:
                failed = [p["name"] for p in (report or {}).get("properties", [])
                          if p["status"] != "passed"]
                problems.append(f"shipped {t}: exit {rc} {failed} {err.strip()}")
        for i, bug in enumerate(bugs):
            techniques = [t for t in TECHNIQUES if bug["file"] in includes[t]]
            if args.first:
                techniques = [t for t in techniques if not not_applicable(bug, t)][:1]
            if not techniques:
                continue
            folder = os.path.join(work, f"bug{i}")
            shutil.copytree(SHADERS, folder)
            path = os.path.join(folder, bug["file"])
            text = open(path).read()
            assert text.count(bug["from"]) == 1, bug
            open(path, "w").write(text.replace(bug["from"], bug["to"]))
            for t in techniques:
                rc, report, err = run_check(args.binary, folder, t, env)
                why = not_applicable(bug, t)
                what = f"{t}: {bug['file']}: {bug['from']!r} -> {bug['to']!r}"
                if why:
                    skipped += 1
                    if rc != 0:
                        problems.append(f"listed as not applicable ({why}) but check exits {rc}: "
                                        f"{what}")
                    continue
                if rc != 1:
                    problems.append(f"not caught (exit {rc}) {what} {err.strip()[:300]}")
                    continue
                failed = [p for p in report["properties"] if p["status"] == "failed"]
                if not failed or not failed[0].get("mistake"):
                    problems.append(f"caught without a named mistake: {what}")
                    continue
                caught += 1
                print(f"caught {what}\n    {failed[0]['name']}: {failed[0]['mistake']}")
            shutil.rmtree(folder)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for p in problems:
        print("PROBLEM", p)
    print(f"{caught} caught, {skipped} not applicable, {len(problems)} problems ({args.driver})")
    return 1 if problems or caught == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
