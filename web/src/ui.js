// DOM overlays: HUD figures, the matched-frame overlay, notices, the click hint and the error cards.
// Notices (a fallback taken, a context lost) and errors are cards a person can dismiss.
const $ = (id) => document.getElementById(id);

function card(className, title, message, onClose) {
  const item = document.createElement('div');
  item.className = className;
  item.innerHTML = '<button class="close" aria-label="dismiss" title="dismiss">×</button><strong></strong><p></p>';
  item.querySelector('strong').textContent = title;
  item.querySelector('p').textContent = message;
  item.querySelector('.close').addEventListener('click', () => { item.remove(); onClose?.(); });
  return item;
}

export function createUi() {
  const hud = $('hud'), frameBox = $('frame'), notices = $('notices'), hint = $('hint'), panel = $('errors'), loading = $('loading');
  let hintTimer = 0, hudKeys = '', hudValues = [];
  const errors = [];
  const shown = new Map();  // notice key -> card
  const refresh = () => { panel.hidden = !panel.children.length; notices.hidden = !notices.children.length; };
  return {
    errors,
    notices: () => [...shown.entries()].map(([key, el]) => ({ key, text: el.querySelector('p').textContent })),
    loading(text) { loading.textContent = text; loading.hidden = !text; },
    // Rows of [label, value]: the same labels as before only change the values that changed (rebuilding
    // the HUD's HTML every frame costs a crowd frame's main-thread budget).
    hud(rows) {
      const keys = rows.map(([k]) => k).join('\n');
      if (keys !== hudKeys) {
        hudKeys = keys;
        hud.innerHTML = rows.map(([k]) => `<div><span>${k}</span><b></b></div>`).join('');
        hudValues = [...hud.querySelectorAll('b')];
      }
      rows.forEach(([, v], i) => { if (hudValues[i].textContent !== v) hudValues[i].textContent = v; });
    },
    frame(text, visible) {
      if (frameBox.hidden !== !visible) frameBox.hidden = !visible;
      if (frameBox.textContent !== text) frameBox.textContent = text;
    },
    // One card per key (a fallback says once what took over); an empty text removes it.
    notice(key, text, title = 'Note') {
      shown.get(key)?.remove();
      shown.delete(key);
      if (text) {
        const el = card('notice', title, text, () => { shown.delete(key); refresh(); });
        el.dataset.key = key;
        shown.set(key, el);
        notices.appendChild(el);
      }
      refresh();
    },
    hint(text, x, y) {
      hint.textContent = text; hint.hidden = false;
      hint.style.left = `${x}px`; hint.style.top = `${y}px`;
      clearTimeout(hintTimer); hintTimer = setTimeout(() => { hint.hidden = true; }, 1600);
    },
    // A readable error on the page (never a blank canvas): title + message, kept in errors[].
    error(title, err) {
      const message = String(err && err.message ? err.message : err);
      errors.push(`${title}: ${message}`);
      panel.appendChild(card('error', title, message, refresh));
      refresh();
      console.warn(`mmrl: ${title}: ${message}`);  // a warning: the page handles it and keeps running
    },
  };
}
