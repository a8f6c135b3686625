// The second wave of foreign shaders on the page (browser.mjs runs it): Shadertoy's own JSON
// dropped on the view runs as the scene, as the desktop draws it; a #version 410 core file is one
// line naming the version (WebGL2 has GLSL ES 3.00 only); GLSL Sandbox's #extension first line
// compiles; the page's keys reach #iKeyboard.
import fs from 'node:fs';
import path from 'node:path';

// Drops `text` as a file named `name` on the view; the scene, the editor's file and the errors.
async function drop(page, name, text) {
  return page.evaluate(async (n, t) => {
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
    return { scene: window.shadelab.state.scene, error: document.getElementById('errors').textContent };
  }, name, text);
}

export async function dialectTests({ open, canvasPng, desktop, flip, check, tmp, source, size }) {
  const { page, problems } = await open(`scene=diffuse&frames=1&time=0.5&size=${size}`);
  const life = fs.readFileSync(path.join(source, 'examples/dialects/shadertoy-life.json'), 'utf8');
  const dropped = await drop(page, 'life.json', life);
  check(dropped.scene === '/uploads/life.json' && dropped.error === '',
    `Shadertoy's JSON dropped is the scene (${dropped.scene}${dropped.error ? ': ' + dropped.error : ''})`);
  const f = flip(desktop(path.join(source, 'examples/dialects/shadertoy-life.json'), [],
    path.join(tmp, 'life.desktop.png')), await canvasPng(page, path.join(tmp, 'life.web.png')));
  check(f <= 0.01, `the dropped Shadertoy JSON against the desktop: FLIP ${f.toFixed(4)}`);
  const v410 = '#version 410 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n';
  const refused = await drop(page, 'bonzo.frag', v410);
  check(refused.error.includes("bonzo.frag:1: '#version 410 core' is desktop OpenGL 4.1's; WebGL2 compiles GLSL 3.30 and ES 3.00") &&
    !refused.error.trim().includes('\n'),
    `a #version 410 core file is one line on the page: ${refused.error.split('\n')[0]}`);
  const sandbox = '#extension GL_OES_standard_derivatives : enable\n\nprecision highp float;\n' +
    'uniform float time;\nuniform vec2 resolution;\n' +
    'void main(void) { gl_FragColor = vec4(gl_FragCoord.xy / resolution, fwidth(time), 1.0); }\n';
  const ran = await drop(page, 'sandbox.frag', sandbox);
  check(ran.scene === '/uploads/sandbox.frag' && ran.error === '',
    `GLSL Sandbox's #extension line compiles on the page (${ran.error || 'no error'})`);
  // A volume input is a sampler3D on WebGL2 too (grey here: its file is not beside the drop).
  const volume = JSON.stringify({ Shader: { info: { name: 'volume' }, renderpass: [{ type: 'image',
    inputs: [{ id: 39, src: '/media/a/noise.bin', ctype: 'volume', channel: 0,
      sampler: { filter: 'mipmap', wrap: 'repeat', vflip: 'true', srgb: 'false' } }],
    code: 'void mainImage(out vec4 c, in vec2 p) { c = vec4(texture(iChannel0, vec3(p / 64.0, 0.5)).rrr, 1.0); }\n' }] } });
  const cloud = await drop(page, 'volume.json', volume);
  const onlyWarnings = cloud.error.split('\n').filter((l) => l.trim()).every((l) => l.startsWith('warning:'));
  check(cloud.scene === '/uploads/volume.json' && onlyWarnings && cloud.error.includes('drawn neutral grey'),
    `a Shadertoy volume input compiles on the page, grey without its file (${cloud.error})`);
  // The page's keys are the shader-toy extension's #iKeyboard (Shadertoy's keyboard channel
  // holds the same rows): held while down, toggled by the press.
  const keys = '#iKeyboard\nvoid mainImage(out vec4 c, in vec2 p) {\n' +
    '  c = vec4(isKeyDown(Key_A) ? 1.0 : 0.0, isKeyToggled(Key_A) ? 1.0 : 0.0, isKeyDown(Key_B) ? 1.0 : 0.0, 1.0);\n}\n';
  const typed = await drop(page, 'keys.glsl', keys);
  const pixel = () => page.evaluate(() => {
    window.shadelab.api.frame(0.5);
    const c = document.createElement('canvas');
    [c.width, c.height] = [1, 1];
    c.getContext('2d').drawImage(document.getElementById('canvas'), 0, 0, 1, 1, 0, 0, 1, 1);
    return [...c.getContext('2d').getImageData(0, 0, 1, 1).data].slice(0, 3);
  });
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.down('KeyA');
  const held = await pixel();
  await page.keyboard.up('KeyA');
  const released = await pixel();
  check(typed.error === '' && held.join() === '255,255,0' && released.join() === '0,255,0',
    `the page's keys are #iKeyboard's: A held ${held}, let go ${released}${typed.error ? ': ' + typed.error : ''}`);
  check(problems.filter((p) => !/410/.test(p)).length === 0,
    `dialects: no console error ${problems.join(' | ')}`);
  await page.close();
}
