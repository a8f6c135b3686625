// The page's panes: the view (canvas, explain bar, BRDF panel), the Params and the editor side by
// side over the window's height, each gutter between them dragged to resize its left pane (the
// widths kept in localStorage for the next visit). `canvasWidth`: the canvas's width where the
// URL fixes it (size=), which the view's pane then never squeezes (pixels stay the canvas's).
const kKey = 'shadelab.panes';

export function layout(canvasWidth = 0) {
  const main = document.querySelector('main');
  if (canvasWidth) main.style.setProperty('--left-min', `${canvasWidth + 20}px`);
  let saved = {};
  try { saved = JSON.parse(localStorage.getItem(kKey) || '{}'); } catch (_) { saved = {}; }
  for (const [name, width] of Object.entries(saved)) main.style.setProperty(name, width);
  for (const gutter of document.querySelectorAll('.gutter')) {
    const pane = document.getElementById(gutter.dataset.pane);
    const variable = `--${gutter.dataset.pane}-width`;
    gutter.addEventListener('pointerdown', (down) => {
      gutter.setPointerCapture(down.pointerId);
      const start = down.clientX, width = pane.getBoundingClientRect().width;
      const move = (e) => {
        const w = Math.max(200, Math.min(window.innerWidth - 560, width + e.clientX - start));
        main.style.setProperty(variable, `${Math.round(w)}px`);
      };
      const up = () => {
        gutter.removeEventListener('pointermove', move);
        saved[variable] = main.style.getPropertyValue(variable);
        try { localStorage.setItem(kKey, JSON.stringify(saved)); } catch (_) { /* private mode */ }
      };
      gutter.addEventListener('pointermove', move);
      gutter.addEventListener('pointerup', up, { once: true });
    });
  }
}
