// What the browser tests and the screenshot share: build/web served on 127.0.0.1, and Debian's
// Chromium headless on SwiftShader (its WebGL2 without a GPU), through puppeteer-core.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const chromium = '/usr/bin/chromium';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
  '.css': 'text/css', '.data': 'application/octet-stream' };

// Serves `dir` on a free port; resolves to { server, base } (base: the page's address).
export async function serve(dir) {
  const server = http.createServer((req, res) => {
    const rel = path.normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
    const file = path.join(dir, rel);
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(data);
    });
  }).listen(0, '127.0.0.1');
  await new Promise((resolve) => server.on('listening', resolve));
  return { server, base: `http://127.0.0.1:${server.address().port}/index.html` };
}

export function launch(profileDir) {
  return puppeteer.launch({
    executablePath: chromium,
    headless: 'new',
    userDataDir: profileDir,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--no-first-run'],
  });
}
