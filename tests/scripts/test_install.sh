#!/usr/bin/env bash
# The installed framework: install the build into a temporary prefix, build examples/my-app from
# a copy outside the source tree against that prefix only, run it headless, and hold its picture
# to the built-in diffuse technique (the app's own shader computes the same equation), to its
# reference image, and a broken copy of its shader to failing. Then the .deb and its contents.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in bin/shadelab lib/libshadelab_raster.a lib/libshadelab_trace.a \
  include/shadelab/raster/renderer.h include/shadelab/scene/material.h \
  share/shadelab/shaders/common/blocks.glsl lib/cmake/shadelab/shadelabConfig.cmake \
  lib/pkgconfig/shadelab.pc; do
  [ -e "$tmp/prefix/$f" ] || fail "the install lacks $f"
done
for f in import/gltf_container.h trace/world.h; do
  [ ! -e "$tmp/prefix/include/shadelab/$f" ] || fail "internal header $f was installed"
done

cp -r "$src/examples/my-app" "$tmp/my-app"
cmake -S "$tmp/my-app" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/build" -j 2 >/dev/null
! grep -rq "$src" "$tmp/build/CMakeCache.txt" "$tmp/build/CMakeFiles/my-app.dir/flags.make" ||
  fail "the app's build refers to the source tree"

app="$tmp/build/my-app"
shadelab="$tmp/prefix/bin/shadelab"
"$app" --headless "$tmp/mine.png" --time 1
"$app" --headless "$tmp/builtin.png" --time 1 --builtin
flip() { "$shadelab" compare "$1" "$2" | sed -n 's/^FLIP mean \([0-9.]*\).*/\1/p'; }
# The app's shader is slide 27's equation summed over the lights (one here): the built-in diffuse
# technique's picture (identical on llvmpipe; other compilers may round differently).
f="$(flip "$tmp/builtin.png" "$tmp/mine.png")"
awk -v f="$f" 'BEGIN { exit !(f <= 0.002) }' || fail "app shader vs built-in diffuse: FLIP $f > 0.002"
f="$(flip "$src/tests/golden/my-app.png" "$tmp/mine.png")"
awk -v f="$f" 'BEGIN { exit !(f <= 0.01) }' || fail "app vs tests/golden/my-app.png: FLIP $f > 0.01"

# A scene file through the installed package (shadelab::scenefile): the app draws what
# `shadelab render` draws for it, posed by the file's own animation.
"$app" --headless "$tmp/file.png" --time 1.5 --scene "$src/examples/toon.json"
"$shadelab" render "$src/examples/toon.json" -o "$tmp/file-ref.png" --size 640x360 --time 1.5 >/dev/null
cmp -s "$tmp/file.png" "$tmp/file-ref.png" || fail "my-app --scene draws another picture than shadelab render"
for f in include/shadelab/scenefile/scene_file.h include/shadelab/builtin/scene_spec.h \
  include/shadelab/common/abi.h lib/libshadelab_scenefile.a; do
  [ -e "$tmp/prefix/$f" ] || fail "the install lacks $f"
done
[ ! -e "$tmp/prefix/include/shadelab/scenefile/values.h" ] || fail "the format's internals were installed"

# The same app through pkg-config, for builds without CMake.
export PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig"
g++ -std=c++20 "$tmp/my-app/main.cpp" -o "$tmp/pc-app" \
  -DSHADELAB_SHADER_DIR="\"$(pkg-config --variable=shaderdir shadelab)\"" \
  -DMY_SHADER_DIR="\"$tmp/my-app/shaders\"" $(pkg-config --cflags --libs shadelab)
"$tmp/pc-app" --headless "$tmp/pc.png" --time 1
cmp -s "$tmp/pc.png" "$tmp/mine.png" || fail "built through pkg-config, the app draws another picture"

# Teeth: the student who cancels the falloff (the entry point's 1/d^2) must fail the comparison.
sed -i 's/ \* l.color;/ * l.color * l.d2;/' "$tmp/my-app/shaders/lambert.frag"
grep -q 'l.color \* l.d2' "$tmp/my-app/shaders/lambert.frag" || fail "the mutant did not take"
"$app" --headless "$tmp/broken.png" --time 1
f="$(flip "$tmp/builtin.png" "$tmp/broken.png")"
awk -v f="$f" 'BEGIN { exit !(f > 0.05) }' || fail "a shader without 1/d^2 passed: FLIP $f"

# A bad shader is one clear error, exit 2.
echo "void main() { oops }" >>"$tmp/my-app/shaders/lambert.frag"
set +e
err="$("$app" --headless "$tmp/bad.png" 2>&1)"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "lambert.frag:" <<<"$err" || fail "a broken shader: exit $rc, '$err'"

# The .deb: the tool and the framework, depending on Debian's packages.
(cd "$build" && cpack -G DEB -B "$tmp/deb" >/dev/null)
deb="$(ls "$tmp"/deb/shadelab_*.deb)"
contents="$(dpkg-deb --contents "$deb")"
for f in usr/bin/shadelab usr/lib/libshadelab_raster.a usr/include/shadelab/raster/renderer.h \
  usr/share/shadelab/shaders/common/blocks.glsl usr/lib/cmake/shadelab/shadelabConfig.cmake; do
  grep -q "\./$f\$" <<<"$contents" || fail "the .deb lacks $f"
done
info="$(dpkg-deb --info "$deb")"  # whole, not piped into grep -q: pipefail and SIGPIPE
grep -q "Depends:.*libembree-dev" <<<"$info" || fail "the .deb names no dependencies"
echo "install: the package builds my-app, whose picture is right; the .deb holds all of it"
