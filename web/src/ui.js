// DOM overlays: HUD figures, the matched-frame overlay, notices, the click hint and the error panel.
const $ = (id) => document.getElementById(id);

export function createUi() {
  const hud = $('hud'), frameBox = $('frame'), notice = $('notice'), hint = $('hint'), panel = $('errors'), loading = $('loading');
  let hintTimer = 0;
  const errors = [];
  return {
    errors,
    loading(text) { loading.textContent = text; loading.hidden = !text; },
    hud(rows) { hud.innerHTML = rows.map(([k, v]) => `<div><span>${k}</span><b>${v}</b></div>`).join(''); },
    frame(text, visible) { frameBox.hidden = !visible; frameBox.textContent = text; },
    notice(text) { notice.hidden = !text; notice.textContent = text || ''; },
    hint(text, x, y) {
      hint.textContent = text; hint.hidden = false;
      hint.style.left = `${x}px`; hint.style.top = `${y}px`;
      clearTimeout(hintTimer); hintTimer = setTimeout(() => { hint.hidden = true; }, 1600);
    },
    // A readable error on the page (never a blank canvas): title + message, kept in errors[].
    error(title, err) {
      const message = String(err && err.message ? err.message : err);
      errors.push(`${title}: ${message}`);
      const item = document.createElement('div');
      item.className = 'error';
      item.innerHTML = '<strong></strong><p></p>';
      item.querySelector('strong').textContent = title;
      item.querySelector('p').textContent = message;
      panel.appendChild(item);
      panel.hidden = false;
      console.warn(`mmrl: ${title}: ${message}`);  // a warning: the page handles it and keeps running
    },
  };
}
