// `shadelab grade`'s report opened from disk in headless Chromium: one row per submission with
// its grade, the pictures load, the class's plots have their marks, each row links its feedback
// page, and a click on a column's head sorts the rows by it.
//   node web/test/report.mjs REPORT_DIR EXPECTED_ROWS
// Run by tests/cli/test_grade.sh; exits 1 on any failure, 2 on bad arguments.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium, launch } from './harness.mjs';

const [report, expected] = process.argv.slice(2);
if (!report || !fs.existsSync(path.join(report, 'index.html')) || !expected) {
  console.error('usage: report.mjs REPORT_DIR EXPECTED_ROWS (index.html missing?)');
  process.exit(2);
}
if (!fs.existsSync(chromium)) {
  console.error(`${chromium} is missing (scripts/bootstrap installs Debian's chromium)`);
  process.exit(2);
}
let failures = 0;
const check = (ok, what) => { if (!ok) { failures++; console.log(`FAIL: ${what}`); } };

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-report-'));
const browser = await launch(profile);
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('file://' + path.resolve(report, 'index.html'), { waitUntil: 'load' });
  const rows = await page.$$eval('#grades tbody tr', (trs) => trs.map((tr) =>
    [...tr.cells].map((c) => c.textContent.trim())));
  check(rows.length === Number(expected), `${rows.length} rows, expected ${expected}`);
  const grades = JSON.parse(fs.readFileSync(path.join(report, 'grades.json'), 'utf8'));
  for (const s of grades.submissions) {
    const row = rows.find((r) => r[0] === s.submission);
    check(row && row[1] === (s.passed ? 'yes' : 'no'), `${s.submission}'s row says ${row && row[1]}`);
  }
  // Every picture the page shows was written and loads.
  const broken = await page.$$eval('img', (imgs) =>
    imgs.filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.getAttribute('src')));
  check(broken.length === 0, `pictures that do not load: ${broken.join(', ')}`);
  // The class at a glance: each plot has its marks (a bar a bin or property), the pass rates one
  // bar a property checked; with a rubric, the scores' histogram too.
  const plots = await page.$$eval('svg.plot', (svgs) => Object.fromEntries(svgs.map((g) =>
    [g.id, g.querySelectorAll('rect.bar').length])));
  check(plots['flip-plot'] === 20, `the FLIP distribution's bins: ${JSON.stringify(plots)}`);
  const checked = new Set(grades.submissions.flatMap((s) => (s.properties || []).map((p) => p.name)));
  check(plots['pass-plot'] === checked.size, `a pass-rate bar a property (${checked.size}): ${JSON.stringify(plots)}`);
  const scored = grades.submissions.some((s) => 'score' in s);
  check(!scored || plots['score-plot'] === 10, `the scores' histogram: ${JSON.stringify(plots)}`);
  const marked = await page.$$eval('#flip-plot rect.bar', (bars) =>
    bars.reduce((n, b) => n + Number(b.querySelector('title').textContent.split(': ').pop()), 0));
  check(marked === grades.submissions.filter((s) => typeof s.flip === 'number').length,
    `the FLIP bins count every graded submission (${marked})`);
  // Each row links its feedback page, written beside its pictures.
  const links = await page.$$eval('#grades tbody tr td:first-child a', (as) => as.map((a) => a.getAttribute('href')));
  check(links.length === rows.length && links.every((l) => fs.existsSync(path.join(report, decodeURIComponent(l)))),
    `every row links its feedback.html: ${links.join(', ')}`);
  // Sorting by FLIP, up then down: numbers in order, the ungraded (no FLIP) last going up.
  const column = 1 + (await page.$$eval('#grades thead th', (ths) => ths.map((t) => t.textContent))).indexOf('FLIP');
  const flips = async () => page.$$eval('#grades tbody tr', (trs, c) =>
    trs.map((tr) => tr.cells[c - 1].textContent.trim()), column);
  await page.click(`#grades th:nth-child(${column})`);
  const up = await flips();
  const numbers = up.filter((f) => f !== '').map(Number);
  check(numbers.every((f, i) => i === 0 || numbers[i - 1] <= f), `FLIP up: ${up}`);
  check(up.slice(0, numbers.length).every((f) => f !== ''), `ungraded rows first going up: ${up}`);
  await page.click(`#grades th:nth-child(${column})`);
  const down = (await flips()).filter((f) => f !== '').map(Number);
  check(down.every((f, i) => i === 0 || down[i - 1] >= f), `FLIP down: ${down}`);
  await page.click('#grades th:nth-child(1)');
  const names = await page.$$eval('#grades tbody tr', (trs) => trs.map((tr) => tr.cells[0].textContent));
  check(names.join() === [...names].sort((a, b) => a.localeCompare(b)).join(), `by name: ${names}`);
  check(errors.length === 0, `page errors: ${errors.join('; ')}`);
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(failures ? `${failures} failures` : 'report: all passed');
process.exit(failures ? 1 : 0);
