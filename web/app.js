// shadelab in the browser: the wasm module (src/web/main.cpp) draws into the canvas; this is the
// page around it — the Params panel (lil-gui), the shader editor (CodeMirror 6), the orbit
// camera, drag-and-drop, the URL of the view, PNG download and the deterministic test mode.
// URL: ?scene=phong (or a name the menu shows: examples/toon.json)&set=light0.pos:2,6,1
//      &set=exposure:1.5&time=0.5&size=640x360 (without: the canvas follows the window)&msaa=4
//      &frames=N (draw N frames at `time`, then document.title = "shadelab:done") &panel=0
//      &without=WEBGL_clip_cull_distance,EXT_color_buffer_float (the fallbacks)
//      #files=BASE64URL (raw DEFLATE of a JSON object {path: text}: the edited files, which the
//      link button writes, as Shadertoy shares a shader by its URL)
import GUI from 'lil-gui';
import { createEditor } from './editor.js';

const url = new URLSearchParams(location.search);
const canvas = document.getElementById('canvas');
const errorsBox = document.getElementById('errors');

function parseSize(text) {
  const m = /^(\d+)x(\d+)$/.exec(text || '');
  if (!m) return null;
  const w = Number(m[1]), h = Number(m[2]);
  return w >= 1 && h >= 1 && w <= 8192 && h <= 8192 ? [w, h] : null;
}

function fatal(message) {
  console.error('shadelab: ' + message);
  errorsBox.textContent = message;
  document.title = 'shadelab:error';
}

// The scene menu's names (examples/toon.json) are the files under /shadelab.
const sceneFile = (name) => (/^examples\//.test(name) ? `/shadelab/${name}` : name);
const menuName = (name) => name.replace(/^\/shadelab\//, '');

const state = {
  module: null,
  scene: sceneFile(url.get('scene') || 'diffuse'),
  time: url.has('time') ? Number(url.get('time')) : 0,
  playing: !url.has('time') && !url.has('frames'),
  params: [],
  gui: null,
  editor: null,
  file: null,
  edited: {},  // path -> text of every edit that took: what the link shares
  pointer: { x: 0, y: 0, down: false },  // over the canvas, its pixels from the bottom left
};

function call(name, returns, types, args) {
  return state.module.ccall(name, returns, types, args);
}
const api = {
  init: (w, h, msaa, without) =>
    call('shadelab_init', 'number', ['number', 'number', 'number', 'string'], [w, h, msaa, without]),
  error: () => call('shadelab_error', 'string', [], []),
  warnings: () => JSON.parse(call('shadelab_warnings', 'string', [], [])),
  info: () => JSON.parse(call('shadelab_info', 'string', [], [])),
  scenes: () => JSON.parse(call('shadelab_scenes', 'string', [], [])),
  load: (scene, t) => call('shadelab_load', 'number', ['string', 'number'], [scene, t]),
  set: (assignment, t, rebuild) =>
    call('shadelab_set', 'number', ['string', 'number', 'number'], [assignment, t, rebuild ? 1 : 0]),
  params: () => JSON.parse(call('shadelab_params', 'string', [], [])),
  frame: (t) => call('shadelab_frame', null, ['number'], [t]),
  resize: (w, h) => call('shadelab_resize', 'number', ['number', 'number'], [w, h]),
  files: () => JSON.parse(call('shadelab_files', 'string', [], [])),
  editFile: (path, text, t) =>
    call('shadelab_edit_file', 'string', ['string', 'string', 'number'], [path, text, t]),
  orbit: (dx, dy, zoom) => call('shadelab_orbit', null, ['number', 'number', 'number'], [dx, dy, zoom]),
  pointer: (x, y, down) => call('shadelab_pointer', null, ['number', 'number', 'number'], [x, y, down ? 1 : 0]),
  glErrors: () => call('shadelab_gl_errors', 'string', [], []),
  watch: (spec, t) => JSON.parse(call('shadelab_watch', 'string', ['string', 'number'], [spec, t])),
  watchAt: (x, y) => JSON.parse(call('shadelab_watch_at', 'string', ['number', 'number'], [x, y])),
  watchClear: () => call('shadelab_watch_clear', null, [], []),
  nanMap: (t) => JSON.parse(call('shadelab_nan_map', 'string', ['number'], [t])),
  image: () => call('shadelab_image', 'number', [], []),
  referenceStep: (t, seconds) =>
    JSON.parse(call('shadelab_reference_step', 'string', ['number', 'number'], [t, seconds])),
  referenceFlip: () => JSON.parse(call('shadelab_reference_flip', 'string', [], [])),
  check: (fragment, vertex, technique) =>
    JSON.parse(call('shadelab_check', 'string', ['string', 'string', 'string'], [fragment, vertex, technique])),
  probe: (x, y, t, spp) =>
    JSON.parse(call('shadelab_probe', 'string', ['number', 'number', 'number', 'number'], [x, y, t, spp])),
};

// A Param's value as `--set` writes it.
function formatValue(p, v) {
  if (Array.isArray(v)) return v.map((x) => +x.toFixed(6)).join(',');
  if (typeof v === 'number') return String(p.type === 'int' ? Math.round(v) : +v.toFixed(6));
  return String(v);
}

// An error, or else the scene's warnings (a custom shader's unfed uniforms among them).
function showError(message) {
  errorsBox.textContent = message || api.warnings().map((w) => `warning: ${w}`).join('\n');
}

// Sets one Param; camera Params only move the view (the scene is posed from them every frame),
// the others rebuild the scene. On failure the control goes back to the value in effect.
function setParam(name, value) {
  const p = state.params.find((q) => q.name === name);
  const ok = api.set(`${name}=${formatValue(p, value)}`, state.time, !name.startsWith('camera.'));
  if (!ok) showError(api.error());
  else showError('');
  state.params = api.params();
  if (!ok) refreshPanel();
  else refreshExplain();
  return ok;
}

// --- the Params panel -------------------------------------------------------------------------
function buildPanel() {
  if (state.gui) state.gui.destroy();
  const gui = new GUI({ container: document.getElementById('panel'), title: state.scene });
  state.gui = gui;
  const folders = new Map();
  const folderOf = (name) => {
    const dot = name.indexOf('.');
    if (dot < 0) return gui;
    const group = name.slice(0, dot);
    if (!folders.has(group)) folders.set(group, gui.addFolder(group).close());
    return folders.get(group);
  };
  state.bindings = {};
  for (const p of state.params) {
    const parent = folderOf(p.name);
    const label = p.name.includes('.') ? p.name.slice(p.name.indexOf('.') + 1) : p.name;
    const holder = {};
    let controller;
    if (p.type === 'vec3' || (p.type === 'color' && p.max > 1)) {
      const sub = parent.addFolder(label).close();
      ['x', 'y', 'z'].forEach((axis, i) => {
        holder[axis] = p.value[i];
        sub.add(holder, axis, p.min, p.max).onFinishChange(() =>
          setParam(p.name, [holder.x, holder.y, holder.z]));
      });
      sub.domElement.title = p.description;
      state.bindings[p.name] = { holder, controllers: sub.controllers, vec: true };
      continue;
    }
    if (p.type === 'color') {
      holder.v = { r: p.value[0], g: p.value[1], b: p.value[2] };
      controller = parent.addColor(holder, 'v').onFinishChange((c) => setParam(p.name, [c.r, c.g, c.b]));
    } else if (p.type === 'choice') {
      holder.v = p.value;
      controller = parent.add(holder, 'v', p.choices).onChange((v) => setParam(p.name, v));
    } else if (p.type === 'int' || p.type === 'float') {
      holder.v = p.value;
      controller = parent.add(holder, 'v', p.min, p.max, p.type === 'int' ? 1 : (p.max - p.min) / 1000)
        .onFinishChange((v) => setParam(p.name, v));
    } else {  // bool, path
      holder.v = p.value;
      controller = parent.add(holder, 'v').onFinishChange((v) => setParam(p.name, v));
    }
    controller.name(label);
    controller.domElement.title = p.description;
    state.bindings[p.name] = { holder, controllers: [controller] };
  }
}

// The panel's controls from the Params in effect (after a refused value, or the orbit camera).
function refreshPanel() {
  for (const p of state.params) {
    const b = state.bindings && state.bindings[p.name];
    if (!b) continue;
    if (b.vec) ['x', 'y', 'z'].forEach((axis, i) => { b.holder[axis] = p.value[i]; });
    else if (p.type === 'color') b.holder.v = { r: p.value[0], g: p.value[1], b: p.value[2] };
    else b.holder.v = p.value;
    b.controllers.forEach((c) => c.updateDisplay());
  }
}

// --- the shader editor ------------------------------------------------------------------------
function readFile(path) {
  return new TextDecoder().decode(state.module.FS.readFile(path));
}

function buildEditor() {
  const files = api.files();
  const select = document.getElementById('file');
  select.replaceChildren(...files.map((f) => new Option(f.replace('/shadelab/', ''), f)));
  // The scene's own shader first: a custom material's or a screen shader's (its own file, not
  // one of the lab's), else its technique's (phong.frag), not the passes every scene has.
  const shader = (f) => /\.(frag|glsl|fs)$/.test(f);
  const mine = (f) => shader(f) && !f.startsWith('/shadelab/shaders/');
  const own = (f) => /\.frag$/.test(f) && !/\/(post|sky|shadow[a-z_]*|screen|resolve)\.frag$/.test(f);
  if (!files.includes(state.file))
    state.file = files.find(mine) || files.find((f) => f.endsWith(`/${state.scene}.frag`)) ||
      files.find(own) || files[0];
  select.value = state.file;
  select.onchange = () => { state.file = select.value; state.editor.setText(readFile(state.file)); };
  if (!state.editor) {
    state.editor = createEditor(document.getElementById('editor'), readFile(state.file), applyEdit);
    document.getElementById('apply').onclick = () => applyEdit(state.editor.text());
  } else {
    state.editor.setText(readFile(state.file));
  }
}

// "path:line: message" lines (src/base/shader_source.h's translated logs) as diagnostics.
function diagnostics(message, path) {
  const found = [];
  for (const line of message.split('\n')) {
    const m = /^(.*?):(\d+): (.*)$/.exec(line);
    if (m && m[1] === path) found.push({ line: Number(m[2]), message: m[3] });
  }
  return found;
}

// A shader saved rebuilds the programs; the scene file saved loads the scene again (its Params
// keep their values), the panel following it.
function applyEdit(text) {
  const error = api.editFile(state.file, text, state.time);
  showError(error);
  state.editor.setDiagnostics(error ? diagnostics(error, state.file) : []);
  if (error) console.warn('shadelab: edit refused; the last good scene and programs keep drawing:\n' + error);
  else state.edited[state.file] = text;
  if (error) return error;
  if (state.file.endsWith('.json')) { state.params = api.params(); buildPanel(); }
  refreshExplain();
  return error;
}

// --- explain a picture: the watch and the NaN map ----------------------------------------------
// `--watch` and `--nan-map` on the page (src/raster/watch.h): the map is drawn over the canvas
// (#overlay) until "picture"; the pointer over it shows the watched value at its pixel.
const overlay = document.getElementById('overlay');
const explainBox = document.getElementById('explain');
const explain = { watch: null, shown: null, hover: '', lines: [], probe: [], last: null };

// The watch field as `--watch` takes it; "LINE:EXPR" watches the file open in the editor, a
// FILE as the menu names it (shaders/diffuse.frag) is the page's /shadelab/shaders/diffuse.frag.
function watchSpec(text) {
  text = text.trim();
  if (/^\d+:/.test(text)) return `${state.file}:${text}`;
  const file = text.slice(0, text.indexOf(':'));
  if (!file.startsWith('/') && state.module.FS.analyzePath(`/shadelab/${file}`).exists)
    return `/shadelab/${text}`;
  return text;
}

function showExplain() {
  explainBox.textContent = [...explain.lines, explain.hover, ...explain.probe].filter((l) => l).join('\n');
}

// The last map the module made (shadelab_image) over the canvas.
function showOverlay(width, height) {
  const at = api.image();
  const bytes = state.module.HEAPU8.slice(at, at + width * height * 4);
  [overlay.width, overlay.height] = [width, height];
  overlay.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(bytes.buffer), width, height), 0, 0);
  overlay.style.width = `${canvas.clientWidth}px`;
  overlay.style.height = `${canvas.clientHeight}px`;
  overlay.hidden = false;
}

function hidePicture() {
  overlay.hidden = true;
  explain.shown = null;
}

// The watch's range: a scalar's ramp (watchImage's colors) from min to max; a vector's
// components each over its own range as red, green, blue.
function legend(r) {
  const n = (v) => (typeof v === 'number' ? +v.toPrecision(6) : v);
  if (r.arity <= 1) return `ramp: ${n(r.min[0])} (dark blue) .. ${n(r.max[0])} (yellow); NaN magenta, Inf orange, gray checker: the line did not run`;
  return ['red', 'green', 'blue'].slice(0, Math.min(3, r.arity))
    .map((c, i) => `${c}: ${n(r.min[i])} .. ${n(r.max[i])}`).join(', ') + '; NaN magenta, Inf orange';
}

function runWatch(text) {
  if (!text.trim()) { api.watchClear(); explain.watch = null; hidePicture(); explain.lines = []; showExplain(); return null; }
  const spec = watchSpec(text);
  const r = api.watch(spec, state.time);
  if (r.error) { explain.lines = [r.error]; showExplain(); return r; }
  explain.watch = spec;
  explain.shown = 'watch';
  explain.lines = [`${r.summary} (t = ${state.time.toFixed(2)} s)`, legend(r)];
  showOverlay(r.width, r.height);
  showExplain();
  return r;
}

function runNanMap() {
  explain.hover = '';
  const r = api.nanMap(state.time);
  if (r.error) { explain.lines = [r.error]; showExplain(); return r; }
  explain.shown = 'nan';
  explain.lines = [`NaN map (t = ${state.time.toFixed(2)} s): ${r.nans} NaN (magenta), ${r.infinities} Inf ` +
    `(orange), ${r.negatives} negative (cyan)${explain.watch ? ', the watched value\'s too' : ''}`];
  showOverlay(r.width, r.height);
  showExplain();
  return r;
}

// The canvas pixel under the pointer, from the top left (as `probe --pixel` counts).
function pixelAt(e) {
  const r = canvas.getBoundingClientRect();
  return [Math.floor((e.clientX - r.left) / r.width * canvas.width),
    Math.floor((e.clientY - r.top) / r.height * canvas.height)];
}

// The live reference (the viewer's R): the tracer refines the view between frames, for about
// 30 ms a frame (shadelab_reference_step), starting over when the view changes; "FLIP" shows
// the raster against it. Both stay on the overlay until "picture".
function stepReference(seconds = 0.03) {
  const r = api.referenceStep(state.time, seconds);
  if (r.error) { explain.lines = [`reference: ${r.error}`]; showExplain(); return r; }
  const progress = r.spp === 0 ? `tracing the first pass: ${r.rows} of ${r.height} rows`
    : `${r.spp} spp`;
  explain.lines = [`reference: ${progress}, ${(r.rays_per_second * 1e-6).toFixed(2)} M rays/s ` +
    '(the tracer over its BVH, on the page\'s thread)'];
  if (explain.shown === 'reference' && r.changed) showOverlay(canvas.width, canvas.height);
  if (explain.shown === 'flip' && (r.changed || !explain.flip) && r.spp > 0) {
    explain.flip = api.referenceFlip();
    if (!explain.flip.error) showOverlay(canvas.width, canvas.height);
  }
  if (explain.shown === 'flip')
    explain.lines.push(!explain.flip ? 'FLIP: after the first pass'
      : explain.flip.error || `FLIP ${explain.flip.flip_mean.toFixed(4)} (the raster against the reference at ${explain.flip.spp} spp)`);
  if (r.restarted && !r.changed && explain.shown === 'reference') overlay.hidden = true;  // the last view's
  showExplain();
  return r;
}

function showReference(kind, seconds = 0.03) {
  explain.shown = kind;
  explain.hover = '';
  explain.flip = null;
  overlay.hidden = true;
  return stepReference(seconds);
}

// `check FILE --as TECHNIQUE` on the page: the physics properties against the file open in the
// editor (a .vert in place of the lab's vertex stage, the technique's own fragment stage).
function runCheck(technique) {
  if (!/\.(frag|glsl|fs|vert)$/.test(state.file)) {
    explain.check = { error: `check takes a shader (.frag, .glsl, .fs or .vert); the editor has ${state.file} open` };
    explain.lines = [explain.check.error];
    showExplain();
    return explain.check;
  }
  const vertex = /\.vert$/.test(state.file);
  const r = api.check(vertex ? '' : state.file, vertex ? state.file : '', technique);
  explain.check = r;
  explain.lines = r.error ? [r.error] : r.lines;
  explain.hover = '';
  showExplain();
  return r;
}

// The technique a file's name says (phong.frag, my_normalmap.frag), else the one chosen.
function checkTechniqueFor(file, chosen) {
  const name = file.replace(/.*\//, '');
  return ['blinn-phong', 'normalmap', 'envmap', 'diffuse', 'phong', 'fur'].find((t) => name.includes(t)) || chosen;
}

// `probe --pixel X,Y` on the page: the pixel's terms, the page's value there beside the tracer's
// (16 spp, as `probe`'s default) and FLIP there, the watch's value while a watch is on.
function probe(x, y) {
  const r = api.probe(x, y, state.time, 16);
  explain.last = r;
  explain.probe = r.error ? [r.error] : r.lines;
  showExplain();
  return r;
}

function explaining() {
  const field = document.getElementById('watch');
  document.getElementById('watch-go').onclick = () => runWatch(field.value);
  field.addEventListener('keydown', (e) => { if (e.key === 'Enter') runWatch(field.value); });
  document.getElementById('nan').onclick = () => runNanMap();
  document.getElementById('picture').onclick = () => {
    hidePicture();
    explain.hover = '';
    explain.lines = [];
    showExplain();
  };
  const as = document.getElementById('check-as');
  document.getElementById('check').onclick = () => runCheck(as.value);
  document.getElementById('file').addEventListener('change', () => { as.value = checkTechniqueFor(state.file, as.value); });
  as.value = checkTechniqueFor(state.file || '', as.value);
  document.getElementById('reference').onclick = () => showReference('reference');
  document.getElementById('flip').onclick = () => showReference('flip');
  // Shift+click, or P over the canvas, probes the pixel (as P does in the viewer).
  let over = null;
  canvas.addEventListener('pointerdown', (e) => { if (e.shiftKey && e.button === 0) probe(...pixelAt(e)); });
  canvas.addEventListener('keydown', (e) => { if ((e.key === 'p' || e.key === 'P') && over) probe(...over); });
  canvas.addEventListener('pointerleave', () => { over = null; });
  canvas.addEventListener('pointermove', (e) => {
    over = pixelAt(e);
    if (explain.shown !== 'watch' || overlay.hidden) return;
    const [x, y] = over;
    const v = api.watchAt(x, y);
    explain.hover = !v ? '' : v.ran ? `pixel ${x},${y}: ${v.value.join(', ')}` : `pixel ${x},${y}: the line did not run`;
    showExplain();
  });
}

// After an edit or a Param change the map shown is made again (the watch first: the NaN map
// marks its values too); the reference starts over by itself.
function refreshExplain() {
  if (explain.shown === 'reference' || explain.shown === 'flip') return;
  if (explain.shown === 'watch') return runWatch(explain.watch);
  if (explain.watch && api.watch(explain.watch, state.time).error) { api.watchClear(); explain.watch = null; }
  if (explain.shown === 'nan') runNanMap();
}

// --- the orbit camera -------------------------------------------------------------------------
// The viewer's orbit camera (scene/orbit.h, through shadelab_orbit): a drag turns it about its
// target, the wheel and a pinch zoom (each notch 10% closer).
function orbit() {
  const pointers = new Map();
  const moved = () => { state.params = api.params(); refreshPanel(); };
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

// --- files dropped on the view ----------------------------------------------------------------
// All files of one drop go to /uploads (an OBJ with its .mtl and textures); then a scene file
// or a screen shader (.glsl, .frag, .fs: Shadertoy's or glslViewer's) is loaded, a model
// replaces the scene's mesh, an image becomes its first texture Param.
function dropping() {
  const view = document.getElementById('view');
  view.addEventListener('dragover', (e) => { e.preventDefault(); view.classList.add('dragging'); });
  view.addEventListener('dragleave', () => view.classList.remove('dragging'));
  view.addEventListener('drop', async (e) => {
    e.preventDefault();
    view.classList.remove('dragging');
    const FS = state.module.FS;
    try { FS.mkdir('/uploads'); } catch (_) { /* there already */ }
    const names = [];
    for (const file of e.dataTransfer.files) {
      FS.writeFile('/uploads/' + file.name, new Uint8Array(await file.arrayBuffer()));
      names.push('/uploads/' + file.name);
    }
    const scene = names.find((n) => /\.json$/i.test(n));
    const model = names.find((n) => /\.(obj|gltf|glb)$/i.test(n));
    const image = names.find((n) => /\.(png|jpe?g|hdr|bmp|tga)$/i.test(n));
    const shader = names.find((n) => /\.(glsl|frag|fs)$/i.test(n));
    if (scene) return selectScene(scene);
    if (shader) return selectScene(shader);
    if (model) return setParam('mesh', model) && buildPanel();
    const texture = state.params.find((p) => p.type === 'path' && /texture/.test(p.name));
    if (image && texture) return setParam(texture.name, image) && buildPanel();
    showError('drop an OBJ, glTF/GLB, scene file (.json), screen shader (.glsl, .frag) or image');
  });
}

// --- the view's URL and the picture -----------------------------------------------------------
function viewUrl() {
  const q = new URLSearchParams();
  q.set('scene', menuName(state.scene));
  for (const p of state.params)
    if (JSON.stringify(p.value) !== JSON.stringify(p.default))
      q.append('set', `${p.name}:${formatValue(p, p.value)}`);
  q.set('time', state.time.toFixed(2));
  if (url.has('size')) q.set('size', `${canvas.width}x${canvas.height}`);
  return `${location.origin}${location.pathname}?${q.toString()}`;
}

// base64url of raw DEFLATE (RFC 1951) and back, with the browser's own (de)compressor.
async function pack(object) {
  const stream = new Blob([JSON.stringify(object)]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  const bytes = new Uint8Array(await new Response(stream).arrayBuffer());
  let text = '';
  for (const b of bytes) text += String.fromCharCode(b);
  return btoa(text).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}
async function unpack(text) {
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
  return JSON.parse(await new Response(stream).text());
}

// #files=: the shared files written where they were edited (the lab's shaders, examples, or
// files dropped in /uploads) before the scene is loaded.
async function sharedFiles() {
  const m = /^#files=([A-Za-z0-9_-]+)$/.exec(location.hash);
  if (!m) return null;
  let files;
  try { files = await unpack(m[1]); } catch (e) { return `#files=: not base64url of raw-DEFLATE JSON (${e.message})`; }
  if (!files || typeof files !== 'object' || Array.isArray(files)) return '#files=: expected a JSON object {path: text}';
  const FS = state.module.FS;
  for (const [file, text] of Object.entries(files)) {
    if (!/^\/(shadelab|uploads)\/[^\0]+$/.test(file) || file.includes('/../') || typeof text !== 'string')
      return `#files=: "${file}": expected a path under /shadelab or /uploads with its text`;
    let dir = '';
    for (const part of file.split('/').slice(1, -1)) {
      dir += '/' + part;
      try { FS.mkdir(dir); } catch (_) { /* there already */ }
    }
    FS.writeFile(file, text);
    state.edited[file] = text;
  }
  return null;
}

// Without size=, the canvas takes the room the page gives it, in device pixels.
function followWindow() {
  const view = document.getElementById('view');
  const fit = () => {
    const ratio = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.floor(view.clientWidth * ratio));
    const height = Math.max(1, Math.floor(Math.min(view.clientWidth * 9 / 16, window.innerHeight - 80) * ratio));
    if (width === canvas.width && height === canvas.height) return;
    [canvas.width, canvas.height] = [width, height];
    canvas.style.width = `${width / ratio}px`;
    if (!api.resize(width, height)) showError(api.error());
  };
  new ResizeObserver(fit).observe(view);
  fit();
}

function selectScene(name) {
  if (!api.load(name, state.time)) { showError(api.error()); return false; }
  state.scene = name;
  state.params = api.params();
  hidePicture();  // the map was the last scene's
  buildPanel();
  buildEditor();
  showError('');
  return true;
}

// The example scene files, and the screen shaders no scene file of their folder names (a
// Shadertoy or glslViewer file, not the passes of examples/dialects/passes.json).
function exampleScenes(dir) {
  const FS = state.module.FS;
  const out = [], shaders = [];
  let named = '';
  for (const f of FS.readdir(dir).filter((n) => n !== '.' && n !== '..').sort()) {
    const file = `${dir}/${f}`;
    if (FS.isDir(FS.stat(file).mode)) { if (f !== 'models') out.push(...exampleScenes(file)); continue; }
    if (/\.json$/.test(f)) { out.push(file); named += readFile(file); }
    if (/\.(glsl|frag)$/.test(f) && /\bmainImage\s*\(|\bu_resolution\b/.test(readFile(file))) shaders.push(file);
  }
  return out.concat(shaders.filter((s) => !named.includes(`"${s.replace(/.*\//, '')}"`)));
}

function controls() {
  const select = document.getElementById('scene');
  select.replaceChildren(...api.scenes().map((s) => new Option(s.name, s.name)),
    ...exampleScenes('/shadelab/examples').map((f) => new Option(menuName(f), f)));
  select.value = state.scene;
  select.onchange = () => selectScene(select.value);
  const play = document.getElementById('play'), slider = document.getElementById('time');
  play.textContent = state.playing ? 'pause' : 'play';
  play.onclick = () => { state.playing = !state.playing; play.textContent = state.playing ? 'pause' : 'play'; };
  slider.oninput = () => { state.playing = false; play.textContent = 'play'; state.time = Number(slider.value); };
  document.getElementById('png').onclick = () => canvas.toBlob((blob) => {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `${state.scene.replace(/.*\//, '').replace(/\.json$/, '')}.png`;
    a.click();
  }, 'image/png');
  document.getElementById('link').onclick = async () => {
    let link = viewUrl();
    if (Object.keys(state.edited).length) link += '#files=' + await pack(state.edited);
    history.replaceState(null, '', link);
    navigator.clipboard?.writeText(link).catch(() => {});
  };
}

async function main() {
  const size = url.has('size') ? parseSize(url.get('size')) : [640, 360];  // until it follows
  if (!size) return fatal(`size=${url.get('size')}: expected WIDTHxHEIGHT, each 1 to 8192`);
  [canvas.width, canvas.height] = size;
  if (url.get('panel') === '0') document.body.classList.add('no-panel');
  state.module = await createShadelab({
    canvas,
    print: (text) => console.log(text),
    printErr: (text) => (/^shadelab: warning/.test(text) ? console.warn(text) : console.error(text)),
  });
  // without=WEBGL_clip_cull_distance,EXT_color_buffer_float: the fallbacks, as on a browser
  // without those extensions.
  if (!api.init(size[0], size[1], Number(url.get('msaa') || 0), url.get('without') || ''))
    return fatal(api.error());
  const shared = await sharedFiles();
  if (shared) return fatal(shared);
  if (!api.load(state.scene, state.time)) return fatal(api.error());
  for (const s of url.getAll('set')) {
    const assignment = s.replace(':', '=');
    if (!api.set(assignment, state.time, true)) return fatal(`set=${s}: ${api.error()}`);
  }
  state.params = api.params();
  const info = api.info();
  console.log(`shadelab: ${info.renderer} | ${info.version} | ${info.msaa} samples | float targets ` +
    `${info.float_targets} | clip distances ${info.clip_distances ? 'extension' : 'by discard'}`);

  const frames = url.has('frames') ? Number(url.get('frames')) : 0;
  if (url.get('panel') !== '0') {
    buildPanel();
    buildEditor();
    controls();
    orbit();
    dropping();
    explaining();
  }
  if (!url.has('size')) followWindow();
  if (frames > 0) {  // deterministic: N frames at the fixed time, then done (no animation loop)
    for (let i = 0; i < frames; ++i) api.frame(state.time);
    const errors = api.glErrors();
    if (errors) console.error(`shadelab: GL errors: ${errors}`);
    window.shadelab = { api, state, applyEdit, pack, unpack, explain, showReference, stepReference, runCheck };
    document.title = 'shadelab:done';
    console.log('shadelab:done');
    return;
  }
  window.shadelab = { api, state, applyEdit, pack, unpack, explain, showReference, stepReference, runCheck };
  const slider = document.getElementById('time'), clock = document.getElementById('clock');
  let last = performance.now();
  const tick = (now) => {
    if (state.playing) state.time += (now - last) / 1000;
    last = now;
    slider.value = String(state.time % 10);
    clock.textContent = `${state.time.toFixed(2)} s`;
    api.pointer(state.pointer.x, state.pointer.y, state.pointer.down);
    api.frame(state.time);
    if (explain.shown === 'reference' || explain.shown === 'flip') stepReference();
    const errors = api.glErrors();
    if (errors) console.error(`shadelab: GL errors: ${errors}`);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

main().catch((e) => fatal(String(e && e.stack || e)));
