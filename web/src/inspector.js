// Why a frame was chosen: the query of the last search next to the matched frame's features (27 numbers,
// normalized, per block), the cost per feature block, and the next best candidates (drawn as ghosts).
const BLOCKS = [
  ['left foot pos', 0, 3], ['right foot pos', 3, 3], ['left foot vel', 6, 3], ['right foot vel', 9, 3],
  ['hip vel', 12, 3], ['trajectory pos', 15, 6], ['trajectory dir', 21, 6]];
const GHOST_COLORS = ['#8fd0ff', '#b0e0a0', '#ffd08f', '#e0a0e0'];

export function createInspector(el) {
  return {
    show(on) { el.hidden = !on; },
    // info: Character.inspect() or Crowd.inspect(); feature: the matched frame's 27 numbers; blocks: its
    // cost per block; who: whose search (the crowd member's, '' for the character).
    set(info, feature, frame, blocks, who = '') {
      const q = info.query, total = blocks.reduce((a, b) => a + b, 0) || 1;
      const bar = (v, color) => `<i style="width:${Math.min(100, Math.abs(v) * 25).toFixed(0)}%;background:${color}"></i>`;
      let html = `<h3>Inspector — ${who}frame ${frame}</h3><table><tr><th>block</th><th>query | matched</th><th>cost</th></tr>`;
      BLOCKS.forEach(([name, begin, n], b) => {
        const cells = [];
        for (let d = begin; d < begin + n; d++) cells.push(`<span class="pair">${bar(q[d], '#4f7cc4')}${bar(feature[d], '#e8553a')}</span>`);
        html += `<tr><td>${name}</td><td class="bars">${cells.join('')}</td><td>${blocks[b].toFixed(3)} <small>${(100 * blocks[b] / total).toFixed(0)}%</small></td></tr>`;
      });
      html += '</table><h3>Next best (ghosts)</h3><ol>';
      info.candidates.forEach((c, k) => {
        const dot = k ? `<b style="color:${GHOST_COLORS[(k - 1) % 4]}">●</b>` : '<b>▶</b>';
        html += `<li>${dot} frame ${c.frame}: cost ${c.cost.toFixed(3)}</li>`;
      });
      el.innerHTML = `${html}</ol>`;
    },
  };
}
