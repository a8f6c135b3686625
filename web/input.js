// The page's input: the orbit camera and Shadertoy's iMouse from the pointer, the keyboard as
// Shadertoy's shaders read it.
import { canvas, state, api } from './page.js';

// The viewer's orbit camera (scene/orbit.h, through shadelab_orbit): a drag turns it about its
// target, the wheel and a pinch zoom (each notch 10% closer); `moved` after each move.
export function orbit(moved) {
  const pointers = new Map();
  // Shadertoy's iMouse: the canvas pixel under the pointer, from the bottom left.
  const at = (e) => {
    const r = canvas.getBoundingClientRect();
    state.pointer.x = Math.floor((e.clientX - r.left) / r.width * canvas.width);
    state.pointer.y = Math.floor(canvas.height - (e.clientY - r.top) / r.height * canvas.height);
  };
  canvas.addEventListener('pointerdown', (e) => {
    if (e.shiftKey) return;  // a probe (explaining)
    if (e.button === 0) { at(e); state.pointer.down = true; }
    pointers.set(e.pointerId, [e.clientX, e.clientY]);
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!pointers.has(e.pointerId)) return;
    if (state.pointer.down) at(e);
    const [px, py] = pointers.get(e.pointerId);
    if (pointers.size === 2) {  // pinch: the distance between the two fingers zooms
      const other = [...pointers.entries()].find(([id]) => id !== e.pointerId)[1];
      const before = Math.hypot(px - other[0], py - other[1]);
      const after = Math.hypot(e.clientX - other[0], e.clientY - other[1]);
      if (before > 0 && after > 0) api.orbit(0, 0, Math.log(before / after) / Math.log(0.9));
    } else {
      api.orbit(e.clientX - px, e.clientY - py, 0);
    }
    pointers.set(e.pointerId, [e.clientX, e.clientY]);
    moved();
  });
  const end = (e) => { pointers.delete(e.pointerId); if (e.button === 0) state.pointer.down = false; };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    api.orbit(0, 0, -e.deltaY / 100);  // a notch is 100 pixels of delta in Chromium
    moved();
  }, { passive: false });
}

// The keys by their JavaScript key code (Shadertoy's keyboard, scene/keyboard.h): a key going
// down over the page counts unless it is typed into the editor or the panel; one coming up
// always does, and leaving the page lets every key go.
export function listenKeys() {
  const typing = (e) => {
    const t = e.target;
    return t && (t.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(t.tagName));
  };
  window.addEventListener('keydown', (e) => { if (!e.repeat && !typing(e)) api.key(e.keyCode, true); });
  window.addEventListener('keyup', (e) => api.key(e.keyCode, false));
  window.addEventListener('blur', () => { for (let k = 0; k < 256; ++k) api.key(k, false); });
}
