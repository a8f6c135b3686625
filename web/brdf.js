// The BRDF panel beside the scene: the polar plot and the albedo curve of the brdf open in the
// editor (a .brdf file, or a shader on the surface entry point), at the scene's Params and its
// material's colors, redrawn as a Param moves or an edit is applied, as `shadelab brdf` computes
// them (src/page/brdf.cpp: the driver evaluates the shader itself).
import { api, state } from './page.js';

export const brdf = { report: null, file: null };
const box = document.getElementById('brdf');
const plot = document.getElementById('brdf-plot');
const text = document.getElementById('brdf-text');

// Whether the file is a brdf the lab can plot: a .brdf, or it includes common/entry.glsl.
export function isBrdfFile(path) {
  if (!path) return false;
  if (/\.brdf$/.test(path)) return true;
  if (!/\.(frag|glsl|fs)$/.test(path)) return false;
  const FS = state.module.FS;
  return FS.analyzePath(path).exists && /#include\s+"common\/entry\.glsl"/.test(FS.readFile(path, { encoding: 'utf8' }));
}

function summary(r) {
  const at = (t) => r.albedo.find((a) => a.theta === t);
  const albedo = [0, 60, 80].map((t) => at(t)).filter((a) => a)
    .map((a) => `${a.theta}°: ${a.rgb.map((c) => c.toFixed(3)).join(' ')}`).join('   ');
  const properties = r.properties.map((p) => `${p.status === 'passed' ? 'pass' : 'FAIL'} ${p.name}`).join('  ');
  return `albedo ${albedo}\n${properties}\nreciprocity ${Number(r.reciprocity.max_rel).toPrecision(2)}, ${r.samples} evaluations`;
}

// Measures and draws the open file's brdf now (hidden where the file has none).
export function drawBrdf() {
  clearTimeout(timer);
  brdf.file = state.file;
  if (!isBrdfFile(state.file)) {
    box.hidden = true;
    brdf.report = null;
    return null;
  }
  box.hidden = false;
  const size = Math.max(128, Math.min(256, Math.floor((box.clientWidth || 512) / 2)));
  const started = performance.now();
  const r = api.brdf(state.file, size);
  brdf.report = r;
  brdf.ms = performance.now() - started;
  if (r.error) {
    text.textContent = r.error;
    return r;
  }
  [plot.width, plot.height] = [r.width, r.height];
  const at = api.image();
  const bytes = state.module.HEAPU8.slice(at, at + r.width * r.height * 4);
  plot.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(bytes.buffer), r.width, r.height), 0, 0);
  text.textContent = summary(r);
  return r;
}

// A moment after the last change (a slider sends many): the panel follows without stalling it.
let timer = 0;
export function scheduleBrdf() {
  clearTimeout(timer);
  timer = setTimeout(drawBrdf, 150);
}
