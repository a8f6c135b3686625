// The page's shared part (web/app.js, web/explain.js): the URL, the canvas, the state of the
// page and the module's calls (src/page/'s shadelab_* functions).
export const url = new URLSearchParams(location.search);
export const canvas = document.getElementById('canvas');
export const errorsBox = document.getElementById('errors');

export function parseSize(text) {
  const m = /^(\d+)x(\d+)$/.exec(text || '');
  if (!m) return null;
  const w = Number(m[1]), h = Number(m[2]);
  return w >= 1 && h >= 1 && w <= 8192 && h <= 8192 ? [w, h] : null;
}

export function fatal(message) {
  console.error('shadelab: ' + message);
  errorsBox.textContent = message;
  document.title = 'shadelab:error';
}

// The scene menu's names (examples/toon.json) are the files under /shadelab.
export const sceneFile = (name) => (/^examples\//.test(name) ? `/shadelab/${name}` : name);
export const menuName = (name) => name.replace(/^\/shadelab\//, '');

export const state = {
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

export function call(name, returns, types, args) {
  return state.module.ccall(name, returns, types, args);
}
export const api = {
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
  frame: (t, live) => call('shadelab_frame', null, ['number', 'number'], [t, live ? 1 : 0]),
  resize: (w, h) => call('shadelab_resize', 'number', ['number', 'number'], [w, h]),
  files: () => JSON.parse(call('shadelab_files', 'string', [], [])),
  editFile: (path, text, t) =>
    call('shadelab_edit_file', 'string', ['string', 'string', 'number'], [path, text, t]),
  orbit: (dx, dy, zoom) => call('shadelab_orbit', null, ['number', 'number', 'number'], [dx, dy, zoom]),
  pointer: (x, y, down) => call('shadelab_pointer', null, ['number', 'number', 'number'], [x, y, down ? 1 : 0]),
  key: (code, down) => call('shadelab_key', null, ['number', 'number'], [code, down ? 1 : 0]),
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
  brdf: (file, size) => JSON.parse(call('shadelab_brdf', 'string', ['string', 'number'], [file, size])),
  probe: (x, y, t, spp) =>
    JSON.parse(call('shadelab_probe', 'string', ['number', 'number', 'number', 'number'], [x, y, t, spp])),
};

// An error, or else the scene's warnings (a custom shader's unfed uniforms among them).
export function showError(message) {
  errorsBox.textContent = message || api.warnings().map((w) => `warning: ${w}`).join('\n');
}

// A Param's value as `--set` writes it.
export function formatValue(p, v) {
  if (Array.isArray(v)) return v.map((x) => +x.toFixed(6)).join(',');
  if (typeof v === 'number') return String(p.type === 'int' ? Math.round(v) : +v.toFixed(6));
  return String(v);
}
