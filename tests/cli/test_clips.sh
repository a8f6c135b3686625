#!/usr/bin/env bash
# Clips (`render SCENE --frames N --fps F -o clip.mp4|clip.webm|clip.gif`, base/clip.h): decoded
# back with the same libraries (clip_frame), a clip has N frames of the picture's size (a GIF's
# rate in its hundredths of a second), and its
# frame k is `render --time T+k/F` within the codec's loss: PSNR at least 35 dB for H.264, 33
# for VP9, and exact for a GIF whose frames have few colors. The progress bar shows on a
# terminal and nowhere else. Usage: test_clips.sh path/to/shadelab path/to/clip_frame
source "$(dirname "$0")/cli_lib.sh" "$1"
frame="$(realpath "$2")"
scene="$root/examples/toon.json"  # the teapot spins (fast: spin=4): every frame differs

psnr() {  # psnr A.png B.png
  "$bin" compare "$1" "$2" --json | python3 -c 'import json, sys; p = json.load(sys.stdin)["psnr_db"]; print(1000 if p is None else p)'
}

for ext in mp4 webm gif; do
  if "$bin" render "$scene" --set spin=4 --frames 12 --fps 24 --time 0.5 --size 160x90 -o "$tmp/c.$ext" \
      >"$tmp/out" 2>"$tmp/err" && "$frame" "$tmp/c.$ext" >"$tmp/info" &&
    grep -q "^frames 12 fps $([ $ext = gif ] && echo '[0-9.]*' || echo 24) codec $(case $ext in mp4) echo h264;; webm) echo vp9;; gif) echo gif;; esac) size 160x90$" "$tmp/info" &&
    [ ! -e "$tmp/c.$ext.part" ]; then ok; else bad "$ext: $(cat "$tmp/err") $(cat "$tmp/info")"; fi
done

# Every length keeps its last frame (MP4's edit list cut one off where a packet had no duration).
for n in 10 13; do
  "$bin" render "$scene" --frames $n --fps 24 --size 64x36 -o "$tmp/len.mp4" >/dev/null 2>&1
  if "$frame" "$tmp/len.mp4" | grep -q "^frames $n "; then ok; else bad "$n frames: $("$frame" "$tmp/len.mp4")"; fi
done

# Frame k against render --time 0.5 + k/24, for H.264 and VP9: within the codec's loss, and
# nearer its own time than the next frame's (the frames in order, none dropped or doubled).
for k in 0 1 5 6 10 11; do
  t=$(python3 -c "print(0.5 + $k / 24)")
  "$bin" render "$scene" --set spin=4 --time "$t" --size 160x90 -o "$tmp/r$k.png" >/dev/null
done
for k in 0 5 10; do
  for ext in mp4 webm; do
    "$frame" "$tmp/c.$ext" "$k" "$tmp/$ext$k.png" >/dev/null || bad "frame $k of $ext"
    own=$(psnr "$tmp/$ext$k.png" "$tmp/r$k.png") next=$(psnr "$tmp/$ext$k.png" "$tmp/r$((k + 1)).png")
    floor=$([ $ext = mp4 ] && echo 35 || echo 33)
    echo "$ext frame $k: PSNR $own dB against its time, $next against the next frame's"
    if python3 -c "import sys; sys.exit(0 if $own >= $floor and $own > $next + 1 else 1)"; then ok
    else bad "$ext frame $k: PSNR $own dB against render at its time (at least $floor), $next at the next"; fi
  done
done

# A GIF of few colors is exact: a screen shader of flat bands that move with iTime.
cat >"$tmp/bands.glsl" <<'GLSL'
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float band = floor(fract(fragCoord.x / 64.0 + iTime) * 4.0);
  fragColor = vec4(band / 3.0, 0.25, 1.0 - band / 3.0, 1.0);
}
GLSL
"$bin" render "$tmp/bands.glsl" --frames 6 --fps 10 --size 96x32 -o "$tmp/bands.gif" >/dev/null 2>"$tmp/err" || bad "bands.gif: $(cat "$tmp/err")"
exact=0
for k in 0 3 5; do
  t=$(python3 -c "print($k / 10)")
  "$bin" render "$tmp/bands.glsl" --time "$t" --size 96x32 -o "$tmp/b$k.png" >/dev/null
  "$frame" "$tmp/bands.gif" "$k" "$tmp/g$k.png" >/dev/null
  [ "$(psnr "$tmp/g$k.png" "$tmp/b$k.png")" = 1000 ] && exact=$((exact + 1))
done
if [ "$exact" -eq 3 ]; then ok; else bad "the few-color GIF is exact in $exact of 3 frames"; fi

# An odd size is padded by a row and a column (4:2:0 takes even sizes); a GIF keeps it.
if "$bin" render "$scene" --frames 2 --size 161x91 -o "$tmp/odd.mp4" >/dev/null 2>"$tmp/err" &&
  "$frame" "$tmp/odd.mp4" | grep -q "size 162x92$"; then ok; else bad "odd size: $(cat "$tmp/err")"; fi

expect_error "a clip type the lab does not write" "unknown image type '.avi'" render "$scene" --frames 2 -o "$tmp/c.avi"
expect_error "a clip into a missing folder" "folder '$tmp/none' does not exist" render "$scene" --frames 2 -o "$tmp/none/c.mp4"
expect_error "render --all into a clip" "render --all writes images into a folder, not a clip" render --all --frames 2 -o "$tmp/all.mp4"

# The viewer's recording (--record, as V does by hand): every frame shown, the picture without
# the panel; at a fixed --time each is the headless render (the scripted screenshot).
if command -v xvfb-run >/dev/null; then
  if xvfb-run -a "$bin" view "$scene" --size 160x90 --time 0.5 --frames 10 --record "$tmp/view.mp4" \
      --screenshot "$tmp/view.png" >"$tmp/out" 2>"$tmp/err" &&
    "$frame" "$tmp/view.mp4" 9 "$tmp/view9.png" | grep -q "^frames 10 fps 60 codec h264 size 160x90$"; then
    p=$(psnr "$tmp/view9.png" "$tmp/view.png")
    if python3 -c "import sys; sys.exit(0 if $p >= 35 else 1)"; then ok; else bad "the viewer's recording: PSNR $p dB against its screenshot"; fi
  else
    bad "view --record: $(cat "$tmp/err")"
  fi
  expect_error "view --record of an image" "--record $tmp/x.png: expected a .mp4, .webm or .gif clip" view "$scene" --frames 1 --record "$tmp/x.png"
else
  bad "xvfb-run is missing (scripts/bootstrap installs xvfb)"
fi

# The progress bar: on a terminal (script's pty) it shows the frames; in a pipe, nothing.
if command -v script >/dev/null; then
  script -qec "$bin render $scene --frames 40 --size 32x18 -o $tmp/p.gif" /dev/null >"$tmp/tty" 2>&1
  if grep -q "render \[#*" "$tmp/tty" && grep -q "40/40" "$tmp/tty"; then ok; else bad "no progress bar on a terminal: $(cat -v "$tmp/tty" | head -c 300)"; fi
else
  bad "script (util-linux) is missing"
fi
"$bin" render "$scene" --frames 40 --size 32x18 -o "$tmp/q.gif" >/dev/null 2>"$tmp/err"
if [ ! -s "$tmp/err" ]; then ok; else bad "a progress bar where stderr is not a terminal: $(cat -v "$tmp/err" | head -c 200)"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
