// The page's explain tools in headless Chromium against the desktop's (browser.mjs runs them):
// the watch and the NaN map, the probe, the live reference, check.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

export async function explainTests({ open, canvasPng, desktop, flip, check, tmp, shadelab, source, size, time }) {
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

// The live reference and the probe on a custom material (toon.frag): the page's tracer hands its
// hits to the material's own shader through WebGL2 (raster/pass_records.h), so its first pass is
// the desktop's `trace --spp 1` of the toon teapot, bands and all; a Phong stand-in is not. The
// probe there gives each light's brdf from the shader and the band in both columns; a second
// probe after a camera move keeps the world built (Tracer::rebind).
{
  const small = '160x90', scene = 'examples/toon.json';
  const { page, problems } = await open(`scene=${scene}&frames=1&time=${time}&size=${small}`);
  const first = await page.evaluate(() => {
    for (let r = window.shadelab.showReference('reference', 0), i = 0; i < 200; ++i) {
      if (r.error || r.spp >= 1) return r;
      r = window.shadelab.stepReference(0);
    }
    return null;
  });
  check(first && first.spp === 1, `the toon reference's first pass (${JSON.stringify(first)})`);
  const web = await canvasPng(page, path.join(tmp, 'toon-reference.web.png'), 'overlay');
  const trace = (sceneFile, out) => {
    execFileSync(shadelab, ['trace', sceneFile, '--size', small, '--time', time, '--spp', '1', '-o', out],
      { stdio: ['ignore', 'ignore', 'pipe'] });
    return out;
  };
  const own = flip(trace(path.join(source, scene), path.join(tmp, 'toon-reference.desktop.png')), web);
  const phongScene = path.join(tmp, 'toon-as-phong.json');  // what a Phong stand-in would trace
  fs.writeFileSync(phongScene, fs.readFileSync(path.join(source, scene), 'utf8')
    .replaceAll('"technique": "custom", "fragment": "toon.frag"', '"technique": "phong"'));
  const phong = flip(trace(phongScene, path.join(tmp, 'toon-as-phong.png')), web);
  check(own <= 0.005 && phong > 4 * Math.max(own, 0.005),
    `the page traces the toon teapot with toon.frag: FLIP ${own.toFixed(5)} to the desktop's trace, ${phong.toFixed(4)} to a Phong trace`);
  const probed = await page.evaluate(async () => {
    const s = window.shadelab;
    const a = s.api.probe(80, 50, s.state.time, 1);
    s.api.orbit(30, 0, 0);
    const t0 = performance.now();
    const b = s.api.probe(80, 50, s.state.time, 1);
    const ms = performance.now() - t0;
    // An edit halves the brdf: the probe's programs are made again.
    const text = new TextDecoder().decode(s.state.module.FS.readFile(s.state.file));
    const error = await s.applyEdit(text.replace('vec3 brdf(Surface s, LightSample l) {',
      'vec3 toonBrdf(Surface s, LightSample l) {') +
      '\nvec3 brdf(Surface s, LightSample l) { return 0.5 * toonBrdf(s, l); }\n');
    const c = s.api.probe(80, 50, s.state.time, 1);
    return { a, b, c, ms, error, file: s.state.file };
  });
  const a = probed.a;
  check(a && !a.error && a.hit && a.own_shader && a.lights[0].brdf && Math.max(...a.lights[0].brdf) > 0 &&
    a.raster.srgb.every((v, k) => Math.abs(v - a.tracer.srgb[k]) <= 4) && probed.b.own_shader,
    `the page's probe on the toon teapot: the brdf from toon.frag, the band in both columns (${a && JSON.stringify(a.error || { brdf: a.lights[0].brdf, raster: a.raster.srgb, tracer: a.tracer.srgb })}; after a camera move ${probed.ms.toFixed(0)} ms)`);
  const { b, c } = probed;
  check(!probed.error && probed.file.endsWith('toon.frag') && c.own_shader &&
    c.lights[0].brdf.every((v, k) => Math.abs(v - 0.5 * b.lights[0].brdf[k]) <= 1e-4 * b.lights[0].brdf[k]),
    `an edit of toon.frag reaches the probe's brdf (${JSON.stringify(b.lights[0].brdf)} -> ${JSON.stringify(c.error || probed.error || c.lights[0].brdf)})`);
  check(problems.length === 0, `the toon reference: no console error ${problems.join(' | ')}`);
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
}
