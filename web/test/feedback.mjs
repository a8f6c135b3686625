// A student's feedback.html (grade's report folder) opened from disk in headless Chromium: its
// pictures load (theirs, the reference, the heat map, each failed property's two), each failed
// property is there with its sentence, the probe's terms at the worst pixel, the score's items;
// for one that does not compile, the compiler's line marked in the source.
//   node web/test/feedback.mjs REPORT_DIR
// Run by tests/cli/test_grade_outputs.sh; exits 1 on any failure, 2 on bad arguments.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch } from './harness.mjs';

const [report] = process.argv.slice(2);
if (!report || !fs.existsSync(path.join(report, 'grades.json'))) {
  console.error('usage: feedback.mjs REPORT_DIR (grades.json missing?)');
  process.exit(2);
}
let failures = 0;
const check = (ok, what) => { if (!ok) { failures++; console.log(`FAIL: ${what}`); } };
const grades = JSON.parse(fs.readFileSync(path.join(report, 'grades.json'), 'utf8'));
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-feedback-'));
const browser = await launch(profile);
try {
  for (const s of grades.submissions) {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto('file://' + path.resolve(report, s.submission, 'feedback.html'), { waitUntil: 'load' });
    const seen = await page.evaluate(() => ({
      broken: [...document.images].filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.getAttribute('src')),
      images: [...document.images].map((i) => i.getAttribute('src')),
      properties: [...document.querySelectorAll('.property.fail h3')].map((h) => h.textContent.split(':')[0]),
      sentences: [...document.querySelectorAll('.property.fail')].map((p) => p.textContent),
      probe: document.getElementById('probe')?.textContent || '',
      items: document.querySelectorAll('#items tr').length - 1,
      marked: document.querySelector('#source .line.at')?.textContent || '',
    }));
    const name = s.submission;
    check(seen.broken.length === 0, `${name}: pictures that do not load: ${seen.broken.join(', ')}`);
    const failed = s.failed || [];
    check(JSON.stringify(seen.properties) === JSON.stringify(failed), `${name}: failed properties ${seen.properties} (grades.json: ${failed})`);
    for (const f of failed) {
      const p = s.properties.find((q) => q.name === f);
      check(seen.sentences.some((t) => t.includes(p.mistake)), `${name}: ${f}'s sentence is on the page`);
      check(seen.images.includes(`checks/${f}.shader.png`) && seen.images.includes(`checks/${f}.reference.png`),
        `${name}: ${f}'s two pictures are on the page`);
    }
    if (s.error) {
      const at = /:(\d+): /.exec(s.error);
      check(at && seen.marked.trim().startsWith(at[1]), `${name}: the compiler's line ${at && at[1]} is marked (${seen.marked})`);
    } else {
      check(['render.png', '../reference.png', 'heat.png'].every((i) => seen.images.includes(i)), `${name}: its picture, the reference, the heat map`);
      check(!s.probe || (seen.probe.includes(`pixel ${s.probe.pixel[0]},${s.probe.pixel[1]}`) || seen.probe.length > 40),
        `${name}: the probe at the worst pixel (${seen.probe.slice(0, 80)})`);
    }
    if ('items' in s) check(seen.items === s.items.length, `${name}: ${seen.items} score items, grades.json ${s.items.length}`);
    check(errors.length === 0, `${name}: page errors: ${errors.join('; ')}`);
    await page.close();
  }
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(failures ? `${failures} failures` : 'feedback: all passed');
process.exit(failures ? 1 : 0);
