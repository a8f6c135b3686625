// shadelab in the browser: the wasm module (src/page/) draws into the canvas; this is the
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
import { url, canvas, formatValue, menuName, state, api, parseSize, fatal, showError } from './page.js';
import { hidePicture, stepReference, showReference, runCheck, probe, explaining, refreshExplain, explain } from './explain.js';
import { brdf, drawBrdf, scheduleBrdf } from './brdf.js';
import { layout } from './layout.js';
import { recordButton, recording } from './record.js';
import { orbit, listenKeys } from './input.js';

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
  const shader = (f) => /\.(frag|glsl|fs|brdf)$/.test(f);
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
  scheduleBrdf();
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
  recordButton(canvas, () => state.scene);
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
  listenKeys();
  if (url.get('panel') !== '0') {
    layout(url.has('size') ? size[0] : 0);
    buildPanel();
    buildEditor();
    controls();
    orbit(() => { state.params = api.params(); refreshPanel(); });
    dropping();
    explaining();
  }
  if (!url.has('size')) followWindow();
  if (frames > 0) {  // deterministic: N frames at the fixed time, then done (no animation loop)
    for (let i = 0; i < frames; ++i) api.frame(state.time);
    const errors = api.glErrors();
    if (errors) console.error(`shadelab: GL errors: ${errors}`);
    window.shadelab = { api, state, applyEdit, pack, unpack, explain, showReference, stepReference, runCheck, brdf, drawBrdf, recording };
    document.title = 'shadelab:done';
    console.log('shadelab:done');
    return;
  }
  window.shadelab = { api, state, applyEdit, pack, unpack, explain, showReference, stepReference, runCheck, brdf, drawBrdf, recording };
  const slider = document.getElementById('time'), clock = document.getElementById('clock');
  let last = performance.now();
  const tick = (now) => {
    if (state.playing) state.time += (now - last) / 1000;
    last = now;
    slider.value = String(state.time % 10);
    clock.textContent = `${state.time.toFixed(2)} s`;
    api.pointer(state.pointer.x, state.pointer.y, state.pointer.down);
    api.frame(state.time, state.playing);  // playing: the fur trails what is on screen
    if (explain.shown === 'reference' || explain.shown === 'flip') stepReference();
    const errors = api.glErrors();
    if (errors) console.error(`shadelab: GL errors: ${errors}`);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

main().catch((e) => fatal(String(e && e.stack || e)));
