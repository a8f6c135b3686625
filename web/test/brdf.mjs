// The page's BRDF panel, check's `brdf` and the page's layout in headless Chromium (browser.mjs
// runs them): the panel's albedo is the desktop `brdf --json`'s at the same Params and colors and
// follows a Param; check guesses brdf for an entry-point shader and judges it as the desktop's
// `check --as brdf`; at 1280x720 and 1920x1080 nothing is cut off, the editor has 80 columns at
// 1920, and a gutter dragged resizes the panes.
import { execFileSync } from 'node:child_process';

function desktopJson(shadelab, source, args) {
  try {
    return JSON.parse(execFileSync(shadelab, args, { cwd: source, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }));
  } catch (e) {
    return JSON.parse(e.stdout.toString());  // exit 1: a property failed
  }
}

export async function brdfTests({ open, check, shadelab, source }) {
// The panel: examples/ggx.json opens ggx.frag, whose albedo at the colors of the scene's first
// material that runs it (the floor's: white, a texture aside) and the roughness Param is the
// desktop's (the page's grid is coarser: 1 %); a Param moved redraws it with another albedo.
{
  const { page, problems } = await open('scene=examples/ggx.json&frames=1&time=0');
  const shown = await page.evaluate(() => {
    const s = window.shadelab;
    const r = s.drawBrdf();
    return { r, file: s.state.file, hidden: document.getElementById('brdf').hidden,
      text: document.getElementById('brdf-text').textContent, ms: s.brdf.ms };
  });
  const desk = desktopJson(shadelab, source, ['brdf', 'examples/ggx.frag', '--json',
    '--set', 'material.color=1,1,1', '--set', 'material.specular=0,0,0', '--set', 'roughness=0.35']);
  const at = (r, t) => r.albedo.find((a) => a.theta === t);
  const close = [0, 60, 80].every((t) => at(shown.r, t) && at(shown.r, t).rgb.every((c, i) =>
    Math.abs(c - at(desk, t).rgb[i]) <= 0.01 * Math.max(at(desk, t).rgb[i], 0.01)));
  check(!shown.hidden && !shown.r.error && shown.file.endsWith('/ggx.frag') && close &&
    shown.r.properties.every((p) => p.status === 'passed') && /pass energy/.test(shown.text),
    `the BRDF panel plots ggx.frag with the desktop's albedo (page ${JSON.stringify(shown.r.error || at(shown.r, 0).rgb)}, desktop ${JSON.stringify(at(desk, 0).rgb)}; ${shown.ms && shown.ms.toFixed(0)} ms)`);
  const moved = await page.evaluate(() => {
    const s = window.shadelab;
    const plot = () => document.getElementById('brdf-plot').getContext('2d').getImageData(0, 0, 512, 256).data.join(',');
    const before = plot();
    s.api.set('roughness=0.9', 0, true);
    const r = s.drawBrdf();
    return { r, changed: plot() !== before };
  });
  check(!moved.r.error && moved.changed && at(moved.r, 0).rgb[0] < at(shown.r, 0).rgb[0] - 0.02,
    `a Param moved redraws the panel (albedo at 0 degrees ${at(shown.r, 0).rgb[0].toFixed(3)} -> ${moved.r.error || at(moved.r, 0).rgb[0].toFixed(3)})`);
  check(problems.length === 0, `the BRDF panel: no console error ${problems.join(' | ')}`);
  await page.close();
}

// check's menu guesses brdf for toon.frag (on the surface entry point, its name no technique's),
// and the page's check --as brdf gives the desktop's statuses; a lab shader keeps its technique.
{
  const { page, problems } = await open('scene=examples/toon.json&frames=1&time=0');
  const r = await page.evaluate(() => {
    const as = document.getElementById('check-as');
    const guessed = as.value;
    document.getElementById('check').click();
    return { guessed, r: window.shadelab.explain.check, text: document.getElementById('explain').textContent };
  });
  const desk = desktopJson(shadelab, source, ['check', 'examples/toon.frag', '--as', 'brdf', '--json']);
  const statuses = (x) => x.properties.map((p) => `${p.name}:${p.status}`).join(' ');
  check(r.guessed === 'brdf' && !r.r.error && r.r.as === 'brdf' && statuses(r.r) === statuses(desk) &&
    /FAIL reciprocal/.test(r.text),
    `check on the page guesses brdf for toon.frag and judges it as the desktop does (${r.guessed}: ${r.r.error || statuses(r.r)})`);
  check(problems.length === 0, `check as brdf: no console error ${problems.join(' | ')}`);
  await page.close();
}

// A .brdf on a material (examples/brdf-file.json): the editor opens it, the panel plots it and
// check guesses brdf; an edit leaning on an implicit int -> float, which BRDF Explorer's 4.10
// and desktop GLSL take and GLSL ES does not, is refused with one line naming its line.
{
  const { page, problems } = await open('scene=examples/brdf-file.json&frames=1&time=0');
  const r = await page.evaluate(() => {
    const s = window.shadelab;
    const report = s.drawBrdf();
    const text = s.state.module.FS.readFile(s.state.file, { encoding: 'utf8' });
    const bad = text.replace('float c = 1.0 - clamp(cosine, 0.0, 1.0);', 'float c = 1 - clamp(cosine, 0.0, 1.0);');
    const line = text.split('\n').findIndex((l) => l.includes('float c = 1.0 - clamp')) + 1;
    const error = s.applyEdit(bad);
    s.applyEdit(text);
    return { file: s.state.file, report, as: document.getElementById('check-as').value, error, line };
  });
  const lines = (r.error || '').split('\n').filter((l) => l.includes(`ggx.brdf:${r.line}:`));
  check(r.file.endsWith('/ggx.brdf') && !r.report.error && r.report.properties.every((p) => p.status === 'passed') &&
    r.as === 'brdf', `the page opens a material's .brdf, plots it and checks it as brdf (${r.file}: ${r.report.error || 'plotted'}; ${r.as})`);
  check(lines.length === 1 && /converts no int to float/.test(lines[0]),
    `an implicit int -> float in a .brdf is one line at its line on the page: ${lines.join(" / ") || r.error}`);
  check(problems.length === 0 || problems.every((p) => /edit refused|does not compile|ggx\.brdf/.test(p)),
    `a .brdf on the page: no other console error ${problems.join(' | ')}`);
  await page.close();
}

// The layout: at 1280x720 and 1920x1080 no pane leaves the window and the page does not scroll
// sideways; at 1920 the editor shows at least 80 columns; dragging the first gutter left widens
// the editor.
{
  const { page, problems } = await open('scene=examples/ggx.json&frames=1&time=0');
  const measure = () => page.evaluate(() => {
    const rect = (id) => document.getElementById(id).getBoundingClientRect();
    const scroller = document.querySelector('#editor .cm-scroller');
    const gutters = document.querySelector('#editor .cm-gutters');
    const probe = document.createElement('span');
    probe.textContent = 'x'.repeat(40);
    document.querySelector('#editor .cm-line').appendChild(probe);
    const char = probe.getBoundingClientRect().width / 40;
    probe.remove();
    const panes = ['left', 'panel', 'side', 'canvas', 'brdf'].map((id) => [id, rect(id)]);
    return {
      columns: Math.floor((scroller.clientWidth - gutters.getBoundingClientRect().width) / char),
      inside: panes.filter(([, r]) => r.left < -0.5 || r.right > innerWidth + 0.5).map(([id]) => id),
      header: document.querySelector('header').getBoundingClientRect().bottom <= innerHeight,
      scroll: document.documentElement.scrollWidth - innerWidth,
      editor: rect('editor').width, bottom: rect('side').bottom - innerHeight,
    };
  });
  const sizes = {};
  for (const [w, h] of [[1280, 720], [1920, 1080]]) {
    await page.setViewport({ width: w, height: h });
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    const m = await measure();
    sizes[w] = m;
    check(m.inside.length === 0 && m.scroll <= 0 && m.header && m.bottom <= 0.5,
      `at ${w}x${h} nothing is cut off (outside: ${m.inside.join(' ') || 'none'}; ${m.scroll} px sideways; editor ${m.editor.toFixed(0)} px, ${m.columns} columns)`);
  }
  check(sizes[1920].columns >= 80, `the editor shows ${sizes[1920].columns} columns at 1920 (at least 80)`);
  const gutter = await (await page.$('.gutter[data-pane="left"]')).boundingBox();
  await page.mouse.move(gutter.x + 3, gutter.y + 100);
  await page.mouse.down();
  await page.mouse.move(gutter.x - 200, gutter.y + 100, { steps: 4 });
  await page.mouse.up();
  const dragged = await measure();
  check(dragged.editor > sizes[1920].editor + 150 && dragged.inside.length === 0,
    `dragging the gutter widens the editor (${sizes[1920].editor.toFixed(0)} -> ${dragged.editor.toFixed(0)} px)`);
  await page.evaluate(() => localStorage.clear());
  check(problems.length === 0, `the layout: no console error ${problems.join(' | ')}`);
  await page.close();
}
}
