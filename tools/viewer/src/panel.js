// The side panel of the viewer: designs, views, the disassembly player, the reconfiguration
// between designs, the picked part's cut-list row and uses, and the colours of the parts.

import * as T from './timeline.js';

const $ = (id) => document.getElementById(id);

function el(tag, props = {}, children = []) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  for (const c of children) e.append(c);
  return e;
}

function swatch(colour) {
  const s = el('span', { className: 'swatch' });
  s.style.background = colour;
  return s;
}

const directionWords = { '+z': '+z (up)', '-z': '-z (down)' };

export class Panel {
  constructor(data, actions, state) {
    this.data = data;
    this.actions = actions;
    this.state = state;
    $('title').textContent = data.name;
    const n = data.designs.length;
    $('subtitle').textContent = `${data.parts.length} common parts, ${n} design${n === 1 ? '' : 's'}`;
    data.designs.forEach((d, i) => {
      $('designs').append(el('button', { textContent: d.name, onclick: () => actions.setDesign(i) }));
    });
    for (const b of $('modes').querySelectorAll('button')) b.onclick = () => actions.setMode(b.dataset.mode);
    $('explode').oninput = (e) => actions.explode(Number(e.target.value));
    $('play').onclick = () => actions.play();
    $('restart').onclick = () => actions.seek(0);
    $('back').onclick = () => actions.step(-1);
    $('forward').onclick = () => actions.step(1);
    $('speed').onchange = (e) => actions.speed(Number(e.target.value));
    $('scrub').oninput = (e) => actions.seek(Number(e.target.value) * T.duration(data.designs[state.design]));
    data.parts.forEach((p, i) => {
      $('legend').append(el('button', { onclick: () => actions.pick(i), title: `pick ${p.id}` }, [swatch(p.colour), p.id]), ' ');
    });
    this.update();
  }

  update() {
    const { data, state } = this;
    const d = data.designs[state.design];
    [...$('designs').children].forEach((b, i) => b.classList.toggle('on', i === state.design));
    for (const b of $('modes').querySelectorAll('button')) b.classList.toggle('on', b.dataset.mode === state.mode);
    const keys = d.placements.filter((p) => p.key).map((p) => p.name);
    $('design-info').replaceChildren(
      `${d.placements.length} parts, ${d.joints} joint${d.joints === 1 ? '' : 's'}, `,
      el('span', { className: 'key', textContent: keys.length ? `key${keys.length > 1 ? 's' : ''} ${keys.join(', ')}` : 'no key' }),
      d.interlocking ? ', interlocking.' : ', not interlocking.');
    $('explode-controls').hidden = state.mode !== 'exploded';
    $('player').hidden = state.mode !== 'disassembly';
    $('play').textContent = state.playing ? 'Pause' : 'Play';
    const end = T.duration(d);
    $('scrub').value = end > 0 ? String(state.time / end) : '0';
    $('step-label').textContent = this.stepWords(d);
    const tr = state.transition;
    $('caption').textContent = tr ? `${data.designs[tr.from].name} into ${d.name}: each part to its place`
      : state.mode === 'parts' ? 'The common set of parts' : `${d.name}: ${state.mode === 'disassembly' ? 'taking it apart' : state.mode}`;
    $('targets').replaceChildren(...data.designs.map((other, i) => el('button', {
      textContent: other.name, disabled: i === state.design, onclick: () => this.actions.reconfigure(i),
    })));
  }

  stepWords(d) {
    const k = T.stepAt(d, this.state.time);
    if (d.steps.length === 0) return 'Nothing to take apart.';
    const name = (i) => d.placements[i].name;
    if (k >= d.steps.length) return `All ${d.steps.length} steps done: every part is off.${d.complete ? '' : ' (The plan leaves some parts together.)'}`;
    const s = d.steps[k];
    const what = s.placements.length > 1 ? `the group ${s.placements.map(name).join(', ')}` : name(s.placements[0]);
    const key = s.placements.some((i) => d.placements[i].key) ? ' (key)' : '';
    const later = s.placements.length > 1 ? '; it comes apart after the rest' : '';
    return `Step ${k + 1} of ${d.steps.length}: ${what}${key} out along ${directionWords[s.direction] || s.direction}${later}.`;
  }

  // The picked part: its cut-list row and every placement of it in every design.
  showPart(index) {
    const box = $('part-info');
    box.classList.toggle('muted', index === null);
    if (index === null) {
      box.textContent = 'Click a part to see its cut-list row and where else it is used.';
      return;
    }
    const p = this.data.parts[index];
    const rows = [];
    if (p.cutlist) {
      p.cutlist.columns.forEach((c, i) => rows.push([c, p.cutlist.row[i] ?? '']));
    } else {
      rows.push(['id', p.id], ['pieces', String(p.qty)], ['size (mm)', p.size.join(' x ')]);
    }
    const table = el('table', {}, rows.map(([k, v]) => el('tr', {}, [el('th', { textContent: k }), el('td', { textContent: v })])));
    const uses = el('ul', {}, p.used.map((u) => el('li', {}, [
      el('b', { textContent: u.design }), `: ${u.placement} in ${u.cage}`, u.key ? el('span', { className: 'key', textContent: ' (key)' }) : '',
    ])));
    const here = this.data.designs[this.state.design].name;
    const elsewhere = p.used.filter((u) => u.design !== here).length;
    box.replaceChildren(
      el('p', {}, [swatch(p.colour), el('b', { textContent: p.id }), p.cutlist ? ' - cut list row' : ' - no cut list in this run']),
      table,
      el('p', { textContent: `Used ${p.used.length} time${p.used.length === 1 ? '' : 's'}${elsewhere ? `, ${elsewhere} in other designs` : ''}:` }),
      uses);
  }

  // Which part goes where when design `from` becomes `to`.
  showMoves(from, to, plan) {
    const a = this.data.designs[from];
    const b = this.data.designs[to];
    const part = (design, i) => this.data.parts[design.placements[i].part];
    const items = plan.pairs.map(([i, j]) => el('li', {}, [swatch(part(b, j).colour),
      `${a.placements[i].name} ${a.placements[i].cage} -> ${b.placements[j].name} ${b.placements[j].cage}: ${T.moveWords(a, b, i, j)}`]));
    for (const i of plan.leaving) items.push(el('li', {}, [swatch(part(a, i).colour), `${a.placements[i].name}: set aside (${b.name} does not use it)`]));
    for (const j of plan.coming) items.push(el('li', {}, [swatch(part(b, j).colour), `${b.placements[j].name}: taken from the set`]));
    $('moves').replaceChildren(el('p', { textContent: `${a.name} into ${b.name}:` }), el('ol', {}, items));
  }
}
