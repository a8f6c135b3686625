// The README's screenshot of the page at 1600x900: the GGX teapots with their own shader open
// in the editor, its BRDF panel (polar lobes and albedo) under the view, check's verdict on it.
//   node web/test/screenshot.mjs BUILD_WEB_DIR OUT.png
import path from 'node:path';
import os from 'node:os';
import fs from 'node:fs';
import { launch, serve } from './harness.mjs';

const [webDir, out] = process.argv.slice(2);
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-shot-'));
const { server, base } = await serve(webDir);
const browser = await launch(path.join(tmp, 'profile'));
const page = await browser.newPage();
await page.setViewport({ width: 1600, height: 900 });
await page.goto(`${base}?scene=examples/ggx.json&time=0.8`);
await page.waitForFunction(() => window.shadelab && document.querySelector('#panel .lil-gui') &&
  window.shadelab.brdf.report);
await page.evaluate(() => { window.shadelab.state.playing = false; });
await page.click('#check');  // the menu guessed brdf for ggx.frag
await new Promise((r) => setTimeout(r, 1500));
await page.screenshot({ path: out });
await browser.close();
server.close();
fs.rmSync(tmp, { recursive: true, force: true });
