// Explaining a picture on the page (the explain bar under the canvas): the watch and the NaN
// map over the canvas, the probe, the live reference and its FLIP map, check.
import { canvas, state, api } from './page.js';
import { isBrdfFile, scheduleBrdf } from './brdf.js';

// `--watch` and `--nan-map` on the page (src/raster/watch.h): the map is drawn over the canvas
// (#overlay) until "picture"; the pointer over it shows the watched value at its pixel.
const overlay = document.getElementById('overlay');
const explainBox = document.getElementById('explain');
export const explain = { watch: null, shown: null, hover: '', lines: [], probe: [], last: null };

// The watch field as `--watch` takes it; "LINE:EXPR" watches the file open in the editor, a
// FILE as the menu names it (shaders/diffuse.frag) is the page's /shadelab/shaders/diffuse.frag.
export function watchSpec(text) {
  text = text.trim();
  if (/^\d+:/.test(text)) return `${state.file}:${text}`;
  const file = text.slice(0, text.indexOf(':'));
  if (!file.startsWith('/') && state.module.FS.analyzePath(`/shadelab/${file}`).exists)
    return `/shadelab/${text}`;
  return text;
}

export function showExplain() {
  explainBox.textContent = [...explain.lines, explain.hover, ...explain.probe].filter((l) => l).join('\n');
}

// The last map the module made (shadelab_image) over the canvas.
export function showOverlay(width, height) {
  const at = api.image();
  const bytes = state.module.HEAPU8.slice(at, at + width * height * 4);
  [overlay.width, overlay.height] = [width, height];
  overlay.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(bytes.buffer), width, height), 0, 0);
  overlay.style.width = `${canvas.clientWidth}px`;
  overlay.style.height = `${canvas.clientHeight}px`;
  overlay.hidden = false;
}

export function hidePicture() {
  overlay.hidden = true;
  explain.shown = null;
}

// The watch's range: a scalar's ramp (watchImage's colors) from min to max; a vector's
// components each over its own range as red, green, blue.
export function legend(r) {
  const n = (v) => (typeof v === 'number' ? +v.toPrecision(6) : v);
  if (r.arity <= 1) return `ramp: ${n(r.min[0])} (dark blue) .. ${n(r.max[0])} (yellow); NaN magenta, Inf orange, gray checker: the line did not run`;
  return ['red', 'green', 'blue'].slice(0, Math.min(3, r.arity))
    .map((c, i) => `${c}: ${n(r.min[i])} .. ${n(r.max[i])}`).join(', ') + '; NaN magenta, Inf orange';
}

export function runWatch(text) {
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

export function runNanMap() {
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
export function pixelAt(e) {
  const r = canvas.getBoundingClientRect();
  return [Math.floor((e.clientX - r.left) / r.width * canvas.width),
    Math.floor((e.clientY - r.top) / r.height * canvas.height)];
}

// The live reference (the viewer's R): the tracer refines the view between frames, for about
// 30 ms a frame (shadelab_reference_step), starting over when the view changes; "FLIP" shows
// the raster against it. Both stay on the overlay until "picture".
export function stepReference(seconds = 0.03) {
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

export function showReference(kind, seconds = 0.03) {
  explain.shown = kind;
  explain.hover = '';
  explain.flip = null;
  overlay.hidden = true;
  return stepReference(seconds);
}

// `check FILE --as TECHNIQUE` on the page: the physics properties against the file open in the
// editor (a .vert in place of the lab's vertex stage, the technique's own fragment stage).
export function runCheck(technique) {
  if (!/\.(frag|glsl|fs|vert|brdf)$/.test(state.file) || (/\.brdf$/.test(state.file) && technique !== 'brdf')) {
    explain.check = { error: `check takes a shader (.frag, .glsl, .fs or .vert; a .brdf as brdf); the editor has ${state.file} open` };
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

// The technique a file's name says (phong.frag, my_normalmap.frag), else brdf for a brdf of its
// own (a .brdf, or a shader on the surface entry point: toon.frag), else the one chosen.
export function checkTechniqueFor(file, chosen) {
  const name = file.replace(/.*\//, '');
  const named = ['blinn-phong', 'normalmap', 'envmap', 'diffuse', 'phong', 'fur'].find((t) => name.includes(t));
  return named || (isBrdfFile(file) ? 'brdf' : chosen);
}

// `probe --pixel X,Y` on the page: the pixel's terms, the page's value there beside the tracer's
// (16 spp, as `probe`'s default) and FLIP there, the watch's value while a watch is on.
export function probe(x, y) {
  const r = api.probe(x, y, state.time, 16);
  explain.last = r;
  explain.probe = r.error ? [r.error] : r.lines;
  showExplain();
  return r;
}

export function explaining() {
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
  document.getElementById('file').addEventListener('change', () => {
    as.value = checkTechniqueFor(state.file, as.value);
    scheduleBrdf();
  });
  as.value = checkTechniqueFor(state.file || '', as.value);
  scheduleBrdf();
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
export function refreshExplain() {
  scheduleBrdf();
  if (explain.shown === 'reference' || explain.shown === 'flip') return;
  if (explain.shown === 'watch') return runWatch(explain.watch);
  if (explain.watch && api.watch(explain.watch, state.time).error) { api.watchClear(); explain.watch = null; }
  if (explain.shown === 'nan') runNanMap();
}

