// The web build in headless Chromium (Debian's, on SwiftShader), against the desktop renderer:
// every raster scene and the example scene files load with no console or GL error, and the
// canvas is within a calibrated FLIP of `shadelab render` at the same size and time; the URL's
// Params reach the picture; a broken shader edit shows its error at its line and keeps the
// picture, a good one changes it; the panel lists the scene's Params; both fallbacks (clip
// distances by discard, an 8-bit target) still draw the scene; a drag orbits the camera; an OBJ
// and a scene file dropped on the view are taken; each dialect's example (slide 27, LearnOpenGL,
// a Shadertoy file, passes over a scene) against the desktop; a screen shader dropped runs; the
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
  const frames = /passes\.json|buffers\.frag/.test(scene) ? 1 : 2;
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
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true }));
    await new Promise((r) => setTimeout(r, 300));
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
    dt.items.add(new File([t], 'toy.glsl'));
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true }));
    await new Promise((r) => setTimeout(r, 300));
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

// Explain on the page, the watch and the NaN map (src/raster/watch.h through shadelab_watch): a
// watched expression's value under the pointer is the desktop probe's watch at that pixel (the
// driver computes both); its false-color map is the desktop's `render --watch` map; an
// expression that does not compile is refused at its line; a planted normalize(normal.xyz * 0.0)
// is NaN in every pixel the watch reaches and the NaN map marks them; the shipped shader has none.
{
  const { page, problems } = await open(`scene=diffuse&frames=1&time=${time}&size=${size}`);
  const lines = fs.readFileSync(path.join(source, 'shaders/diffuse.frag'), 'utf8').split('\n');
  const distLine = lines.findIndex((l) => /float dist = /.test(l)) + 1;
  const normalLine = lines.findIndex((l) => /vec3 N = normalize\(normal/.test(l)) + 1;
  check(distLine > 0 && normalLine > 0, `diffuse.frag has the watched lines (${distLine}, ${normalLine})`);
  const watch = `shaders/diffuse.frag:${distLine}:dist`;
  await page.type('#watch', watch);
  await page.click('#watch-go');
  const explained = () => page.evaluate(() => document.getElementById('explain').textContent);
  const summary = (await explained()).split('\n')[0];
  check(/diffuse\.frag:\d+: dist \(float\): [0-9.]+ \.\. [0-9.]+ over \d+ pixels; NaN 0, Inf 0/.test(summary),
    `the watch's range is shown: ${summary}`);
  const desk = path.join(tmp, 'watch.desktop.png');
  const printed = execFileSync(shadelab, ['render', 'diffuse', '--size', size, '--time', time,
    '--watch', watch, '-o', desk], { cwd: source, encoding: 'utf8' });
  const mapFlip = flip(desk, await canvasPng(page, path.join(tmp, 'watch.web.png'), 'overlay'));
  check(mapFlip <= 0.03, `the page's watch map is the desktop's (FLIP ${mapFlip.toFixed(4)}; desktop: ${printed.trim().split('\n').pop()})`);
  const box = await (await page.$('#canvas')).boundingBox();
  for (const [x, y] of [[160, 150], [40, 170], [280, 140], [165, 95]]) {
    await page.mouse.move(box.x + x + 0.5, box.y + y + 0.5);
    const hover = (await explained()).split('\n').pop();
    const probe = JSON.parse(execFileSync(shadelab, ['probe', 'diffuse', '--pixel', `${x},${y}`,
      '--size', size, '--time', time, '--watch', watch, '--json'], { cwd: source, encoding: 'utf8' }));
    const m = /^pixel (\d+),(\d+): ([-0-9.e]+)$/.exec(hover);
    const value = m && Number(m[3]), want = probe.watch.value[0];
    check(m && Number(m[1]) === x && Number(m[2]) === y && Math.abs(value - want) <= 2e-3 * Math.abs(want),
      `the watched dist under the pointer at ${x},${y} is the desktop probe's (${hover}; desktop ${want})`);
  }
  const bad = await page.evaluate((l) => {
    document.getElementById('watch').value = `${l}:nosuchname`;
    document.getElementById('watch-go').click();
    return document.getElementById('explain').textContent;
  }, distLine);
  check(bad.includes(`diffuse.frag:${distLine}`) && bad.includes('nosuchname'),
    `an expression that does not compile is refused at its line: ${bad.split('\n')[0]}`);
  // The planted NaN: the normal of a zero vector (not a constant one, which ANGLE folds to 0).
  const click = (id) => page.evaluate((i) => {
    document.getElementById(i).click();
    return document.getElementById('explain').textContent.split('\n')[0];
  }, id);
  const watchFor = (text) => page.evaluate((t) => { document.getElementById('watch').value = t; }, text);
  const original = await page.evaluate(() => {
    const s = window.shadelab;
    return new TextDecoder().decode(s.state.module.FS.readFile(s.state.file));
  });
  const edit = (text) => page.evaluate((t) => window.shadelab.applyEdit(t), text);
  const editError = await edit(original.replace('vec3 N = normalize(normal.xyz)', 'vec3 N = normalize(normal.xyz * 0.0)'));
  await watchFor(`${normalLine}:N`);
  const watched = await click('watch-go');
  const reached = Number((/over (\d+) pixels/.exec(watched) || [])[1]);
  check(editError === '' && reached > 0 && watched.includes(`NaN ${reached},`),
    `a planted normalize(normal.xyz * 0.0) is NaN wherever the watch of N reaches (${watched})`);
  const count = (text, what) => Number((new RegExp(`(\\d+) ${what}`).exec(text) || [])[1]);
  const marked = await click('nan');
  check(count(marked, 'NaN') >= reached, `the NaN map marks them: ${marked}`);
  // The shipped shader again: the NaN map marks a watched value that is NaN where the color is
  // not, and without the watch it finds nothing.
  await edit(original);
  await watchFor(`${distLine}:sqrt(-dist)`);
  const negative = Number((/over (\d+) pixels/.exec(await click('watch-go')) || [])[1]);
  const onlyWatched = await click('nan');
  await watchFor('');
  await click('watch-go');
  const clean = await click('nan');
  check(count(clean, 'NaN') === 0 && count(clean, 'Inf') === 0 && count(clean, 'negative') === 0,
    `the shipped shader's NaN map is clean (${clean})`);
  check(negative > 0 && count(onlyWatched, 'NaN') === negative,
    `a watched sqrt(-dist) is marked NaN in all its ${negative} pixels: ${onlyWatched}`);
  check(problems.length === 0, `watch and NaN map: no console error ${problems.join(' | ')}`);
  await page.close();
}

// The probe on the page (Shift+click, or P, through shadelab_probe): the terms of a floor pixel
// and of the teapot are the desktop probe's (the page's tracer over its BVH, the desktop's over
// Embree), N.L and 1/d^2 their formulas, the direct light their sum; the page's tracer value is
// the desktop's, its raster value the page's own picture there; P probes the pixel under the
// pointer; with a watch on, the probe gives the watched value there.
{
  const { page, problems } = await open(`scene=diffuse&frames=1&time=${time}&size=${size}`);
  const box = await (await page.$('#canvas')).boundingBox();
  const near = (a, b, tol) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(b));
  const nearAll = (a, b, tol) => a.length === b.length && a.every((v, i) => near(v, b[i], tol));
  for (const [x, y] of [[160, 150], [165, 95]]) {
    await page.keyboard.down('Shift');
    await page.mouse.click(box.x + x + 0.5, box.y + y + 0.5);
    await page.keyboard.up('Shift');
    const web = await page.evaluate(() => window.shadelab.explain.last);
    const desk = JSON.parse(execFileSync(shadelab, ['probe', 'diffuse', '--pixel', `${x},${y}`,
      '--size', size, '--time', time, '--json'], { encoding: 'utf8' }));
    check(web && !web.error && web.pixel[0] === x && web.pixel[1] === y && web.node === desk.node &&
      web.technique === desk.technique, `probe ${x},${y}: Shift+click probes ${web && web.node} (${web && web.technique}), as the desktop (${desk.node})`);
    if (!web || web.error) continue;
    const [wl, dl] = [web.lights[0], desk.lights[0]];
    check(nearAll(web.position, desk.position, 1e-4) && nearAll(web.normal, desk.normal, 1e-4) &&
      web.lights.length === desk.lights.length && near(wl.n_dot_l, dl.n_dot_l, 1e-4) &&
      near(wl.attenuation, dl.attenuation, 1e-4) && nearAll(wl.diffuse, dl.diffuse, 1e-3),
      `probe ${x},${y}: position, normal, N.L ${wl.n_dot_l.toFixed(4)}, 1/d^2 ${wl.attenuation.toFixed(5)} and the diffuse term are the desktop's`);
    const dot = web.normal.reduce((s, v, i) => s + v * wl.L[i], 0);
    const sum = web.lights.reduce((acc, l) => acc.map((v, i) => v + l.diffuse[i] + l.specular[i]), web.ambient);
    check(near(wl.n_dot_l, dot, 1e-5) && near(wl.attenuation, 1 / (wl.distance * wl.distance), 1e-5) &&
      nearAll(web.direct, sum, 1e-5), `probe ${x},${y}: N.L is N.L, 1/d^2 is 1/distance^2, the direct light is their sum`);
    check(nearAll(web.tracer.linear, desk.tracer.linear, 0.01) &&
      web.tracer.srgb.every((v, i) => Math.abs(v - desk.tracer.srgb[i]) <= 1),
      `probe ${x},${y}: the page's tracer ${web.tracer.srgb} is the desktop's ${desk.tracer.srgb}`);
    const shown = await page.evaluate((px, py) => {
      const c = document.createElement('canvas');
      [c.width, c.height] = [1, 1];
      c.getContext('2d').drawImage(document.getElementById('canvas'), px, py, 1, 1, 0, 0, 1, 1);
      return [...c.getContext('2d').getImageData(0, 0, 1, 1).data].slice(0, 3);
    }, x, y);
    check(web.raster.srgb.every((v, i) => Math.abs(v - shown[i]) <= 1) &&
      web.raster.srgb.every((v, i) => Math.abs(v - desk.raster.srgb[i]) <= 12) && web.flip >= 0 && web.flip <= 1,
      `probe ${x},${y}: the raster value ${web.raster.srgb} is the page's picture there (${shown}; desktop ${desk.raster.srgb}), FLIP ${web.flip.toFixed(4)} (desktop ${desk.flip.toFixed(4)})`);
  }
  const spec = `shaders/diffuse.frag:${fs.readFileSync(path.join(source, 'shaders/diffuse.frag'), 'utf8')
    .split('\n').findIndex((l) => /float dist = /.test(l)) + 1}:dist`;
  await page.type('#watch', spec);
  await page.click('#watch-go');
  await page.focus('#canvas');
  await page.mouse.move(box.x + 40.5, box.y + 170.5);
  const started = Date.now();
  await page.keyboard.press('p');
  const elapsed = Date.now() - started;
  const withWatch = await page.evaluate(() => ({ last: window.shadelab.explain.last, at: window.shadelab.api.watchAt(40, 170),
    text: document.getElementById('explain').textContent }));
  const l = withWatch.last;
  check(l && l.pixel[0] === 40 && l.pixel[1] === 170 && l.watch && l.watch.ran &&
    l.watch.value[0] === withWatch.at.value[0] && withWatch.text.includes('watch dist = '),
    `P probes the pixel under the pointer with the watched dist there (${l && l.watch && l.watch.value}; ${elapsed} ms)`);
  check(problems.length === 0, `the probe: no console error ${problems.join(' | ')}`);
  await page.close();
}

// The live reference on the page ("reference", "FLIP"; trace/stepped.h between frames): its first
// pass is the desktop's `trace --spp 1` (the page's tracer over its BVH, the desktop's over
// Embree), it refines pass by pass, starts over when the camera moves, and "FLIP" shows the
// raster against it.
{
  const small = '160x90';
  const { page, problems } = await open(`scene=phong&frames=1&time=${time}&size=${small}`);
  const first = await page.evaluate(() => {
    for (let r = window.shadelab.showReference('reference', 0), i = 0; i < 200; ++i) {
      if (r.error || r.spp >= 1) return r;
      r = window.shadelab.stepReference(0);  // a band of rows a call
    }
    return null;
  });
  check(first && first.spp === 1, `the reference's first pass (${JSON.stringify(first)})`);
  const desk = path.join(tmp, 'reference.desktop.png');
  execFileSync(shadelab, ['trace', 'phong', '--size', small, '--time', time, '--spp', '1', '-o', desk],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  const pass0 = flip(desk, await canvasPng(page, path.join(tmp, 'reference.web.png'), 'overlay'));
  check(pass0 <= 0.005, `the page's first pass is the desktop's trace --spp 1: FLIP ${pass0.toFixed(5)}`);
  const more = await page.evaluate(() => {
    let r;
    for (let i = 0; i < 400; ++i) if ((r = window.shadelab.stepReference(0.02)).spp >= 3) break;
    window.shadelab.api.orbit(40, 0, 0);
    const moved = window.shadelab.stepReference(0.0);
    return { spp: r.spp, moved, text: document.getElementById('explain').textContent };
  });
  check(more.spp >= 3 && more.moved.restarted && more.moved.spp === 0,
    `it refines (${more.spp} spp: ${more.text}) and starts over when the camera moves (${JSON.stringify(more.moved)})`);
  await page.click('#reference');
  const button = await page.evaluate(() => ({ shown: window.shadelab.explain.shown,
    hidden: document.getElementById('overlay').hidden }));
  check(button.shown === 'reference' && !button.hidden, `the reference button shows it (${JSON.stringify(button)})`);
  await page.click('#flip');
  const heat = await page.evaluate(() => {
    for (let i = 0; i < 200; ++i) {
      window.shadelab.stepReference(0.02);
      const f = window.shadelab.explain.flip;
      if (f && !f.error) return { f, text: document.getElementById('explain').textContent };
    }
    return null;
  });
  check(heat && heat.f.flip_mean > 0 && heat.f.flip_mean < 0.2 && heat.text.includes('FLIP 0.'),
    `FLIP of the raster against the reference is shown: ${heat && heat.text.split('\n').pop()}`);
  check(problems.length === 0, `the live reference: no console error ${problems.join(' | ')}`);
  await page.close();
}

// check on the page (check/check.h on the page's WebGL2 and its BVH tracer): the shipped
// diffuse.frag holds every property, as the desktop's check says; slide 27 with 1/d in place of
// 1/d^2 fails falloff with the desktop's sentence; a shader that does not compile is refused
// with its line.
{
  const { page, problems } = await open(`scene=diffuse&frames=1&time=${time}&size=${size}`);
  const statuses = (r) => r.properties.map((p) => `${p.name}:${p.status}`).join(' ');
  const started = Date.now();
  const good = await page.evaluate(() => {
    document.getElementById('check').click();
    return { r: window.shadelab.explain.check, as: document.getElementById('check-as').value };
  });
  const ms = Date.now() - started;
  const desk = JSON.parse(execFileSync(shadelab, ['check', 'shaders/diffuse.frag', '--as', 'diffuse', '--json'],
    { cwd: source, encoding: 'utf8' }));
  check(good.as === 'diffuse' && good.r.passed && good.r.as === 'diffuse' && statuses(good.r) === statuses(desk),
    `check on the page: the shipped diffuse.frag holds as on the desktop (${statuses(good.r)}; ${ms} ms)`);
  const original = fs.readFileSync(path.join(source, 'shaders/diffuse.frag'), 'utf8');
  const bug = original.replace('float attenuation = 1.0 / (dist * dist);', 'float attenuation = 1.0 / dist;');
  check(bug !== original, 'the 1/d bug applies to diffuse.frag');
  const bugFile = path.join(tmp, 'one-over-d.frag');
  fs.writeFileSync(bugFile, bug);
  let deskBug;
  try {
    deskBug = JSON.parse(execFileSync(shadelab, ['check', bugFile, '--as', 'diffuse', '--json'],
      { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).toString());
  } catch (e) {
    deskBug = JSON.parse(e.stdout.toString());  // exit 1: a property failed
  } finally {
    fs.rmSync(bugFile, { force: true });
  }
  const webBug = await page.evaluate((t) => {
    const s = window.shadelab;
    const error = s.applyEdit(t);
    document.getElementById('check').click();
    return { error, r: s.explain.check, text: document.getElementById('explain').textContent };
  }, bug);
  const falloff = (r) => r.properties.find((p) => p.name === 'falloff');
  check(webBug.error === '' && !webBug.r.passed && falloff(webBug.r).status === 'failed' &&
    falloff(webBug.r).mistake === falloff(deskBug).mistake && webBug.text.includes('FAIL falloff'),
    `check on the page: 1/d fails falloff as on the desktop: "${falloff(webBug.r).mistake}"`);
  const broken = await page.evaluate((t) => {
    const s = window.shadelab;
    const file = '/uploads/broken.frag';
    try { s.state.module.FS.mkdir('/uploads'); } catch (_) { /* there already */ }
    s.state.module.FS.writeFile(file, t);
    const r = s.api.check(file, '', 'diffuse');
    s.applyEdit(s.state.module.FS.readFile(s.state.file, { encoding: 'utf8' }));
    return r;
  }, original.replace('float attenuation = 1.0 / (dist * dist);', 'float attenuation = 1.0 / (dst * dist);'));
  check(broken.error && /broken\.frag:\d+:.*dst/.test(broken.error),
    `check on the page: a shader that does not compile is refused at its line (${(broken.error || '').split('\n').slice(0, 2).join(' / ')})`);
  check(problems.length === 0, `check on the page: no console error ${problems.join(' | ')}`);
  await page.close();
}

await browser.close();
server.close();
fs.rmSync(tmp, { recursive: true, force: true });
if (failures) {
  console.error(`web tests: ${failures} failed`);
  process.exit(1);
}
console.log('web tests: all passed');
