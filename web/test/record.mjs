// The page's record button in headless Chromium (browser.mjs runs it): the canvas, drawn frame
// by frame as the teapot spins, becomes a WebM clip through the browser's MediaRecorder, named
// after the scene.
export async function recordTests({ open, check }) {
  const { page, problems } = await open('scene=examples/toon.json&size=160x90&frames=1');
  await page.click('#record');
  const label = await page.evaluate(async () => {
    const s = window.shadelab;
    for (let i = 0; i < 45; ++i) {  // the page's frames, as its animation loop draws them
      s.api.frame(0.5 + i / 30, true);
      await new Promise((done) => requestAnimationFrame(done));
    }
    return document.getElementById('record').textContent;
  });
  await page.click('#record');
  await page.waitForFunction(() => window.shadelab.recording.last, { timeout: 10000 });
  const last = await page.evaluate(() => window.shadelab.recording.last);
  check(label === 'stop' && last.size > 1000 && /^video\/webm/.test(last.type) && last.name === 'toon.webm',
    `the record button makes a WebM clip of the canvas (${JSON.stringify(last)})`);
  check(problems.length === 0, `recording: no console error ${problems.join(' | ')}`);
  await page.close();
}
