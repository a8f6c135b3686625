// The web build in headless Chromium (Debian's, on SwiftShader), against the desktop renderer:
// every raster scene and the example scene files load with no console or GL error, and the
// canvas is within a calibrated FLIP of `shadelab render` at the same size and time; the URL's
// Params reach the picture; a broken shader edit shows its error at its line and keeps the
// picture, a good one changes it; the panel lists the scene's Params; both fallbacks (clip
// distances by discard, an 8-bit target) still draw the scene; a drag orbits the camera; an OBJ
// and a scene file dropped on the view are taken; each dialect's example (slide 27, LearnOpenGL,
// a Shadertoy file, passes over a scene, GLSL Sandbox, three.js, Shadertoy's JSON, the shader-toy
// extension) against the desktop; a screen shader dropped runs; the
// editor opens a scene's own shader; #files= carries edits; the canvas follows the window; the
// pointer is iMouse; a watched expression, the NaN map, the probe, the live reference and check
// agree with the desktop's.
//   node web/test/browser.mjs BUILD_WEB_DIR SHADELAB_BINARY
// Run by ctest (web_tests) after scripts/web; exits 1 on any failure, 2 on bad arguments.
import { execFileSync } from 'node:child_process';
import zlib from 'node:zlib';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium, launch, serve } from './harness.mjs';
import { explainTests } from './explain.mjs';
import { brdfTests } from './brdf.mjs';
import { recordTests } from './record.mjs';
import { dialectTests } from './dialects.mjs';

const [webDir, shadelab] = process.argv.slice(2);
if (!webDir || !shadelab || !fs.existsSync(path.join(webDir, 'shadelab.wasm'))) {
  console.error(`usage: browser.mjs BUILD_WEB_DIR SHADELAB_BINARY (${webDir || '?'}/shadelab.wasm ` +
    'is missing: scripts/web builds it)');
  process.exit(2);
}
if (!fs.existsSync(chromium)) {
  console.error(`${chromium} is missing (scripts/bootstrap installs Debian's chromium)`);
  process.exit(2);
}
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-web-'));
const size = '320x180', time = '0.5';

// FLIP against the desktop's llvmpipe, measured on SwiftShader (Chromium 156), and each scene's
// bound: about 1.5 times that — room for another GPU's filtering — and still far below what a
// broken shader does (the good edit below, half the light, moves diffuse by 0.28; a Param set in
// the URL moves phong by 0.32). The differences are the two rasterizers' texture filtering, most
// of it on the wooden floor; envmap shows the least floor.
const kFlipBound = 0.025;  // for the checks that compare pictures other than a scene's own
const scenes = {
  diffuse: 0.025,      // measured 0.0162
  scenegraph: 0.025,   // 0.0156
  phong: 0.025,        // 0.0160
  envmap: 0.012,       // 0.0065
  mirror: 0.025,       // 0.0166
  normalmap: 0.025,    // 0.0157
  fur: 0.025,          // 0.0163
  'examples/toon.json': 0.025,     // 0.0161
  'examples/slide23.json': 0.02,   // 0.0128
  'examples/scene-w.json': 0.013,  // 0.0083; "output": "display" on WebGL2
  // The dialects, by the names the menu shows (?scene= takes them).
  'examples/dialects/slide27.json': 0.032,       // 0.0217
  'examples/dialects/learnopengl.json': 0.032,   // 0.0215
  'examples/dialects/shadertoy.glsl': 0.01,      // 0.0009: no textures
  'examples/dialects/passes.json': 0.025,        // 0.0156
  'examples/dialects/glslviewer.json': 0.01,     // 0.0063: no textures
  'examples/dialects/glslviewer-buffers.frag': 0.01,  // 0.0001
  'examples/dialects/sandbox.frag': 0.008,            // 0.0048: fwidth's rings
  'examples/dialects/three.json': 0.018,              // 0.0117
  'examples/dialects/shadertoy-life.json': 0.005,     // 0.0000
  'examples/dialects/shadertoy-cube.json': 0.008,     // 0.0037: Cube A on WebGL2
  'examples/dialects/shader-toy/image.glsl': 0.005,   // 0.0000
};

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
}

const { server, base } = await serve(webDir);
const browser = await launch(path.join(tmp, 'profile'));

// Opens the page with `query`, waits for shadelab:done; what the console said, and the page.
async function open(query) {
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => {
    const text = m.text();
    // WebGL reports its errors as warnings ("WebGL: INVALID_OPERATION", "GL_INVALID_...").
    if (m.type() === 'error' || (m.type() === 'warn' && /WebGL: |GL_INVALID|GL ERROR/.test(text)))
      problems.push(text);
  });
  page.on('pageerror', (e) => problems.push(String(e)));
  await page.goto(`${base}?${query}`);
  await page.waitForFunction(() => document.title.startsWith('shadelab:'), { timeout: 90000 });
  const title = await page.title();
  if (title !== 'shadelab:done') problems.push(`title ${title}`);
  return { page, problems };
}

async function canvasPng(page, file, id = 'canvas') {
  const data = await page.evaluate((i) => document.getElementById(i).toDataURL('image/png'), id);
  fs.writeFileSync(file, Buffer.from(data.split(',')[1], 'base64'));
  return file;
}

function desktop(scene, sets, file) {
  const args = ['render', scene, '--size', size, '--time', time, '-o', file];
  for (const s of sets) args.push('--set', s);
  execFileSync(shadelab, args, { stdio: ['ignore', 'ignore', 'inherit'] });
  return file;
}

function flip(a, b) {
  const out = execFileSync(shadelab, ['compare', a, b, '--json'], { encoding: 'utf8' });
  return JSON.parse(out).flip_mean;
}

const source = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const stem = (s) => s.replace(/.*\//, '').replace(/\.json$/, '');

// Every raster scene and the example scene files, against the desktop.
for (const [scene, bound] of Object.entries(scenes)) {
  // One frame where a pass reads its last (feedback), as the desktop's render draws one.
  const frames = /passes\.json|buffers\.frag|sandbox|life|shader-toy/.test(scene) ? 1 : 2;
  const { page, problems } = await open(`scene=${scene}&frames=${frames}&time=${time}&panel=0&size=${size}`);
  check(problems.length === 0, `${scene}: no console or GL error${problems.length ? ': ' + problems.join(' | ') : ''}`);
  const web = await canvasPng(page, path.join(tmp, `${stem(scene)}.web.png`));
  await page.close();
  const desk = desktop(scene.startsWith('examples/') ? path.join(source, scene) : scene, [],
    path.join(tmp, `${stem(scene)}.desktop.png`));
  const f = flip(desk, web);
  check(f <= bound, `${scene}: FLIP ${f.toFixed(4)} against the desktop (bound ${bound})`);
}

// The URL's Params reach the picture: the same Params on the desktop agree, the defaults do not.
{
  const sets = ['light0.pos=-2,5,1', 'exposure=1.6'];
  const query = sets.map((s) => `set=${encodeURIComponent(s.replace('=', ':'))}`).join('&');
  const { page, problems } = await open(`scene=phong&${query}&frames=2&time=${time}&panel=0&size=${size}`);
  check(problems.length === 0, `phong with set=: no console or GL error ${problems.join(' | ')}`);
  const web = await canvasPng(page, path.join(tmp, 'phong-set.web.png'));
  await page.close();
  const same = flip(desktop('phong', sets, path.join(tmp, 'phong-set.desktop.png')), web);
  const other = flip(path.join(tmp, 'phong.desktop.png'), web);
  check(same <= kFlipBound, `phong with set=: FLIP ${same.toFixed(4)} against the desktop with --set`);
  check(other > kFlipBound, `phong with set=: FLIP ${other.toFixed(4)} against the defaults (above the bound)`);
}

// The fallbacks: without WEBGL_clip_cull_distance the shaders discard behind the mirror; without
// float color buffers the linear target is RGBA8 (clamped before the post pass).
for (const [without, bound] of [['WEBGL_clip_cull_distance', kFlipBound],
  ['EXT_color_buffer_float,EXT_color_buffer_half_float', 0.04]]) {
  const { page, problems } = await open(
    `scene=mirror&without=${without}&frames=2&time=${time}&panel=0&size=${size}`);
  check(problems.length === 0, `mirror without ${without}: no console or GL error ${problems.join(' | ')}`);
  const f = flip(path.join(tmp, 'mirror.desktop.png'),
    await canvasPng(page, path.join(tmp, `mirror-${without.slice(0, 8)}.web.png`)));
  await page.close();
  check(f <= bound, `mirror without ${without}: FLIP ${f.toFixed(4)} against the desktop (bound ${bound})`);
}

// The panel and the editor: a broken edit is refused with its line and the picture stays; a
// good edit changes it; the panel shows the scene's Params.
{
  const { page, problems } = await open(`scene=diffuse&frames=1&time=${time}&size=${size}`);
  check(problems.length === 0, `diffuse with the panel: no console error ${problems.join(' | ')}`);
  const labels = await page.$$eval('#panel .lil-gui .name', (nodes) => nodes.map((n) => n.textContent));
  check(labels.includes('exposure') && labels.includes('fov'),
    `the panel lists the Params (${labels.length} controls: exposure, camera's fov, ...)`);
  const before = await canvasPng(page, path.join(tmp, 'edit-before.png'));
  const file = '/shadelab/shaders/diffuse.frag';
  const result = await page.evaluate((f) => {
    const s = window.shadelab;
    s.state.file = f;
    const text = new TextDecoder().decode(s.state.module.FS.readFile(f));
    const lines = text.split('\n');
    const at = lines.findIndex((l) => l.includes('float attenuation'));
    lines[at] = '  float attenuation = 1.0 / (dst * dist);  // a misspelt name';
    const error = s.applyEdit(lines.join('\n'));
    s.api.frame(0.5);
    return { error, line: at + 1, shown: document.getElementById('errors').textContent, original: text };
  }, file);
  const lines = result.error.split('\n');
  check(lines.some((l) => l.startsWith(`${file}:${result.line}:`) && l.includes('dst')),
    `a broken edit is refused at its line (${result.line}): ${lines.slice(0, 2).join(' / ')}`);
  check(result.shown === result.error, 'the error is shown on the page');
  const kept = flip(before, await canvasPng(page, path.join(tmp, 'edit-broken.png')));
  check(kept === 0, `the last good program keeps drawing (FLIP ${kept})`);
  const good = await page.evaluate((original) => {
    const s = window.shadelab;
    const error = s.applyEdit(original.replace('float attenuation = 1.0 / (dist * dist);',
      'float attenuation = 0.5 / (dist * dist);'));
    s.api.frame(0.5);
    return { error, shown: document.getElementById('errors').textContent };
  }, result.original);
  check(good.error === '' && good.shown === '', 'a good edit builds and clears the error');
  const changed = flip(before, await canvasPng(page, path.join(tmp, 'edit-good.png')));
  check(changed > kFlipBound, `the good edit (half the light) changes the picture: FLIP ${changed.toFixed(4)}`);
  await page.close();
}

// Drag-and-drop and the orbit camera, as a user does them (the page's own event handlers): an
// OBJ dropped replaces the scene's mesh, a scene file dropped is loaded, a drag turns the camera.
{
  const { page, problems } = await open(`scene=diffuse&frames=1&time=${time}&size=${size}`);
  const before = await canvasPng(page, path.join(tmp, 'drop-before.png'));
  const drop = (name, text) => page.evaluate(async (n, t) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t], n));
    const errors = () => document.getElementById('errors').textContent, was = errors();
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true }));
    // Loaded (the scene or the mesh is the file) or refused (the errors change), however busy the machine.
    const done = () => window.shadelab.state.scene === `/uploads/${n}` || errors() !== was ||
      (window.shadelab.api.params().find((p) => p.name === 'mesh') || {}).value === `/uploads/${n}`;
    await new Promise((r) => setTimeout(r, 300));
    for (let i = 0; i < 200 && !done(); ++i) await new Promise((r) => setTimeout(r, 50));
    window.shadelab.api.frame(0.5);
    return { mesh: (window.shadelab.api.params().find((p) => p.name === 'mesh') || {}).value,
      error: document.getElementById('errors').textContent, scene: window.shadelab.state.scene };
  }, name, text);
  const eye = () => page.evaluate(() => window.shadelab.api.params().find((p) => p.name === 'camera.eye').value);
  const eyeBefore = await eye();
  const box = await (await page.$('#canvas')).boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4, { steps: 4 });
  await page.mouse.up();
  const eyeAfter = await eye();
  const radius = (e, t) => Math.hypot(...e.map((v, i) => v - t[i]));
  const target = await page.evaluate(() => window.shadelab.api.params().find((p) => p.name === 'camera.target').value);
  check(JSON.stringify(eyeAfter) !== JSON.stringify(eyeBefore) &&
    Math.abs(radius(eyeAfter, target) - radius(eyeBefore, target)) < 1e-3,
    `a drag orbits the camera about its target (eye ${eyeBefore.map((v) => v.toFixed(2))} -> ` +
    `${eyeAfter.map((v) => v.toFixed(2))}, same distance)`);
  const obj = 'v -2 0 -2\nv 2 0 -2\nv 0 3 0\nvn 0 0 1\nf 1//1 2//1 3//1\n';
  const dropped = await drop('tri.obj', obj);
  check(dropped.mesh === '/uploads/tri.obj' && dropped.error === '',
    `an OBJ dropped becomes the mesh (${dropped.mesh}${dropped.error ? ': ' + dropped.error : ''})`);
  const triangle = flip(before, await canvasPng(page, path.join(tmp, 'drop-obj.png')));
  check(triangle > kFlipBound, `the dropped triangle replaces the teapot: FLIP ${triangle.toFixed(4)}`);
  const sceneFile = fs.readFileSync(path.join(source, 'examples/slide23.json'), 'utf8');
  const loaded = await drop('mine.json', sceneFile);
  check(loaded.scene === '/uploads/mine.json' && loaded.error === '',
    `a scene file dropped is loaded (${loaded.scene}${loaded.error ? ': ' + loaded.error : ''})`);
  // The scene file edited on the page is loaded again: a good edit moves the picture, a broken
  // one is refused with its place and the last good scene keeps drawing.
  const fileBefore = await canvasPng(page, path.join(tmp, 'scenefile-before.png'));
  const edit = (text) => page.evaluate((t) => {
    const s = window.shadelab;
    const files = s.api.files();
    s.state.file = files[0];
    const error = s.applyEdit(t);
    s.api.frame(0.5);
    return { error, first: files[0] };
  }, text);
  const broken = await edit(sceneFile.replace('"lights"', '"lihgts"'));
  check(broken.first === '/uploads/mine.json' && broken.error.includes('mine.json') &&
    broken.error.includes('lihgts'), `a broken scene-file edit is refused: ${broken.error.split('\n')[0]}`);
  const keptScene = flip(fileBefore, await canvasPng(page, path.join(tmp, 'scenefile-broken.png')));
  check(keptScene === 0, `the last good scene keeps drawing (FLIP ${keptScene})`);
  const dimmer = await edit(sceneFile.replace('"color": [10, 10, 8]', '"color": [4, 4, 3]'));
  const reloaded = flip(fileBefore, await canvasPng(page, path.join(tmp, 'scenefile-good.png')));
  check(dimmer.error === '' && reloaded > kFlipBound,
    `a good scene-file edit (a dimmer light) is loaded again: FLIP ${reloaded.toFixed(4)}`);
  check(problems.length === 0, `drop and orbit: no console error ${problems.join(' | ')}`);
  await page.close();
}

// #files=: the edited files in the URL's hash (base64url of raw DEFLATE of {path: text}) are
// what the page draws, and the link button writes them back the same way.
{
  const file = '/shadelab/shaders/diffuse.frag';
  const original = fs.readFileSync(path.join(source, 'shaders/diffuse.frag'), 'utf8');
  const halved = original.replace('float attenuation = 1.0 / (dist * dist);', 'float attenuation = 0.5 / (dist * dist);');
  check(halved !== original, 'the edit for #files= applies to diffuse.frag');
  const hash = zlib.deflateRawSync(Buffer.from(JSON.stringify({ [file]: halved }))).toString('base64url');
  const { page, problems } = await open(`scene=diffuse&frames=2&time=${time}&size=${size}#files=${hash}`);
  check(problems.length === 0, `#files=: no console error ${problems.join(' | ')}`);
  const shared = flip(path.join(tmp, 'diffuse.desktop.png'), await canvasPng(page, path.join(tmp, 'files.web.png')));
  check(shared > kFlipBound, `#files= draws the shared shader (half the light): FLIP ${shared.toFixed(4)}`);
  await page.click('#link');
  await page.waitForFunction(() => location.hash.startsWith('#files='));
  const written = await page.evaluate(() => location.hash.slice(7));
  const back = JSON.parse(zlib.inflateRawSync(Buffer.from(written, 'base64url')).toString('utf8'));
  check(back[file] === halved, 'the link button writes the edited file into #files= (raw DEFLATE, base64url)');
  await page.close();
  const broken = await open(`scene=diffuse&frames=1&size=${size}#files=AAAA`);
  check(broken.problems.some((p) => p.includes('#files=')), 'a #files= that is not DEFLATE is one clear error');
  await broken.page.close();
}

// A Shadertoy file dropped runs as the scene; the editor opens it (a scene's own shader first:
// toon.frag for the toon scene); the pointer held over the canvas is iMouse, from the bottom left.
{
  const { page, problems } = await open(`scene=examples/toon.json&frames=1&time=${time}&size=${size}`);
  const opened = await page.evaluate(() => window.shadelab.state.file);
  check(opened.endsWith('/toon.frag'), `the editor opens the scene's own shader (${opened})`);
  const toy = 'void mainImage(out vec4 c, in vec2 p) { c = vec4(iMouse.xy / 255.0, iMouse.z > 0.0 ? 1.0 : 0.0, 1.0); }\n';
  const dropped = await page.evaluate(async (t) => {
    const dt = new DataTransfer();
    const n = 'toy.glsl';
    dt.items.add(new File([t], n));
    const errors = () => document.getElementById('errors').textContent, was = errors();
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true }));
    // Loaded (the scene or the mesh is the file) or refused (the errors change), however busy the machine.
    const done = () => window.shadelab.state.scene === `/uploads/${n}` || errors() !== was ||
      (window.shadelab.api.params().find((p) => p.name === 'mesh') || {}).value === `/uploads/${n}`;
    await new Promise((r) => setTimeout(r, 300));
    for (let i = 0; i < 200 && !done(); ++i) await new Promise((r) => setTimeout(r, 50));
    return { scene: window.shadelab.state.scene, file: window.shadelab.state.file,
      error: document.getElementById('errors').textContent };
  }, toy);
  check(dropped.scene === '/uploads/toy.glsl' && dropped.error === '' && dropped.file === '/uploads/toy.glsl',
    `a dropped Shadertoy file is the scene, open in the editor (${dropped.scene}, ${dropped.file}${dropped.error ? ': ' + dropped.error : ''})`);
  const box = await (await page.$('#canvas')).boundingBox();
  await page.mouse.move(box.x + box.width * 0.25 + 0.5, box.y + box.height * 0.75 + 0.5);
  await page.mouse.down();
  const pixel = await page.evaluate(() => {
    const s = window.shadelab;
    s.api.pointer(s.state.pointer.x, s.state.pointer.y, s.state.pointer.down);
    s.api.frame(0.5);
    const c = document.createElement('canvas');
    [c.width, c.height] = [1, 1];
    c.getContext('2d').drawImage(document.getElementById('canvas'), 0, 0, 1, 1, 0, 0, 1, 1);
    return [...c.getContext('2d').getImageData(0, 0, 1, 1).data];
  });
  await page.mouse.up();
  const [w, h] = size.split('x').map(Number);
  check(Math.abs(pixel[0] - w / 4) <= 1 && Math.abs(pixel[1] - h / 4) <= 1 && pixel[2] === 255,
    `the pointer held at (${w / 4}, ${h / 4}) from the bottom left is iMouse (${pixel.slice(0, 3)})`);
  check(problems.length === 0, `drop a shader, iMouse: no console error ${problems.join(' | ')}`);
  await page.close();
}

// Without size=, the canvas follows the window.
{
  const { page, problems } = await open(`scene=diffuse&frames=1&panel=0`);
  const sizes = async () => page.evaluate(() => [document.getElementById('canvas').width,
    document.getElementById('view').clientWidth * (window.devicePixelRatio || 1)]);
  await page.setViewport({ width: 900, height: 600 });
  await page.waitForFunction(() => document.getElementById('canvas').width === Math.floor(document.getElementById('view').clientWidth * (window.devicePixelRatio || 1)));
  const wide = await sizes();
  await page.setViewport({ width: 500, height: 400 });
  await page.waitForFunction((before) => document.getElementById('canvas').width !== before, {}, wide[0]);
  const narrow = await sizes();
  check(narrow[0] < wide[0] && narrow[0] === Math.floor(narrow[1]),
    `the canvas follows the window (${wide[0]} px wide, then ${narrow[0]})`);
  check(problems.length === 0, `following the window: no console error ${problems.join(' | ')}`);
  await page.close();
}

await explainTests({ open, canvasPng, desktop, flip, check, tmp, shadelab, source, size, time });
await brdfTests({ open, check, shadelab, source });
await recordTests({ open, check });
await dialectTests({ open, canvasPng, desktop, flip, check, tmp, source, size });

await browser.close();
server.close();
fs.rmSync(tmp, { recursive: true, force: true });
if (failures) {
  console.error(`web tests: ${failures} failed`);
  process.exit(1);
}
console.log('web tests: all passed');
