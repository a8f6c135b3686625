// The README's screenshot of the page, a pixel probed: node web/test/screenshot.mjs BUILD_WEB_DIR OUT.png
import path from 'node:path';
import os from 'node:os';
import fs from 'node:fs';
import { launch, serve } from './harness.mjs';

const [webDir, out] = process.argv.slice(2);
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-shot-'));
const { server, base } = await serve(webDir);
const browser = await launch(path.join(tmp, 'profile'));
const page = await browser.newPage();
await page.setViewport({ width: 1280, height: 800 });
await page.goto(`${base}?scene=phong&time=0.8&size=640x360`);
await page.waitForFunction(() => window.shadelab && document.querySelector('#panel .lil-gui'));
await page.evaluate(() => document.querySelectorAll('#panel .lil-gui .lil-gui .title')[0].click());
// A pixel of the teapot probed (Shift+click): its terms beside the tracer's value under the canvas.
const box = await (await page.$('#canvas')).boundingBox();
await page.keyboard.down('Shift');
await page.mouse.click(box.x + 300, box.y + 170);
await page.keyboard.up('Shift');
await new Promise((r) => setTimeout(r, 1500));
await page.screenshot({ path: out });
await browser.close();
server.close();
fs.rmSync(tmp, { recursive: true, force: true });
