// The viewer in a real browser (Debian's chromium, headless, driven by puppeteer-core), on OUT
// folders written by rif: for every OUT and every design, the page loads from file:// with no
// console error, the scene holds one mesh per placement of result.json (by name), the
// disassembly moves each placement along result.json's direction at its step and ends with
// every part gone, played through the page's own Play button; the exploded view, the common
// parts, picking (the cut-list row of fabrication/cutlist.csv) and the switch into another
// design work; a screenshot per design is saved and is not blank.
// With --rif PATH, the first OUT is also opened as `rif view OUT --serve` serves it.
//   node browser_test.mjs [--chromium PATH] [--screenshots DIR] [--rif PATH] OUT...
// Prints one line per check and "N passed, N failed"; exits 1 on any failure.

import puppeteer from 'puppeteer-core';
import { PNG } from 'pngjs';
import { readFileSync, mkdirSync, writeFileSync, existsSync, mkdtempSync, rmSync } from 'node:fs';
import { join, basename, resolve } from 'node:path';
import { tmpdir } from 'node:os';
import { spawn } from 'node:child_process';

const args = process.argv.slice(2);
let chromium = '/usr/bin/chromium';
let shots = null;
let rif = null;
const outs = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--chromium') chromium = args[++i];
  else if (args[i] === '--screenshots') shots = args[++i];
  else if (args[i] === '--rif') rif = args[++i];
  else outs.push(resolve(args[i]));
}
if (outs.length === 0) {
  console.error('usage: node browser_test.mjs [--chromium PATH] [--screenshots DIR] OUT...');
  process.exit(2);
}
if (!existsSync(chromium)) {
  console.error(`browser_test: no Chromium at ${chromium} (tools/setup.sh installs Debian's chromium)`);
  process.exit(1);
}

let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) passed += 1;
  else failed += 1;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  return ok;
}

const directions = { '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1] };

// A screenshot is blank when almost every pixel has the background's colour, or it has few colours.
function blankness(png) {
  const img = PNG.sync.read(png);
  const counts = new Map();
  for (let i = 0; i < img.data.length; i += 4) {
    const c = (img.data[i] << 16) | (img.data[i + 1] << 8) | img.data[i + 2];
    counts.set(c, (counts.get(c) || 0) + 1);
  }
  const pixels = img.width * img.height;
  const background = Math.max(...counts.values());
  return { colours: counts.size, covered: 1 - background / pixels };
}

// RFC 4180, enough for rif's cut list.
function csvRows(text) {
  const rows = [];
  let row = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; ++i; } else if (c === '"') quoted = false; else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; } else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; } else if (c !== '\r') field += c;
  }
  if (field || row.length) { row.push(field); rows.push(row); }
  return rows;
}

async function checkOut(browser, out) {
  const result = JSON.parse(readFileSync(join(out, 'result.json'), 'utf8'));
  const name = basename(out);
  const page = await browser.newPage();
  await page.setViewport({ width: 1024, height: 640 });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  page.on('request', (r) => { if (!r.url().startsWith('file://') && !r.url().startsWith('data:')) errors.push(`network request: ${r.url()}`); });
  await page.goto(`file://${join(out, 'viewer', 'index.html')}`, { waitUntil: 'load' });
  await page.waitForFunction('window.rifViewer && window.rifViewer.ready', { timeout: 30000 });
  check(true, `${name}: the page loads from file://`);
  const designs = await page.evaluate(() => rifViewer.designs());
  check(JSON.stringify(designs) === JSON.stringify(result.designs.map((d) => d.name)), `${name}: the designs of result.json`);

  for (const d of result.designs) {
    await page.evaluate((n) => rifViewer.setDesign(n), d.name);
    const placements = d.placements.map((p) => p.name);
    const count = await page.evaluate(() => rifViewer.placedMeshCount());
    const meshes = await page.evaluate(() => rifViewer.meshes());
    check(count === placements.length && JSON.stringify(meshes.map((m) => m.name)) === JSON.stringify(placements),
      `${name}/${d.name}: one mesh per placed part (${count} for ${placements.length}: ${placements.join(' ')})`);
    check(meshes.every((m, i) => m.part === d.placements[i].part), `${name}/${d.name}: each mesh is its placement's part`);
    await page.evaluate(() => rifViewer.renderNow());
    const png = await page.screenshot({ clip: { x: 340, y: 0, width: 684, height: 640 } });
    if (shots) {
      mkdirSync(shots, { recursive: true });
      writeFileSync(join(shots, `${name}_${d.name}.png`), png);
    }
    const b = blankness(png);
    check(b.covered > 0.05 && b.colours > 50, `${name}/${d.name}: the screenshot is not blank (${(b.covered * 100).toFixed(0)}% drawn, ${b.colours} colours)`);

    // Each step: the placements result.json names move along its direction, no other moves.
    await page.evaluate(() => rifViewer.setMode('disassembly'));
    const start = await page.evaluate(() => rifViewer.meshes());
    let before = start;
    let along = true;
    let only = true;
    for (let k = 0; k < d.disassembly.length; ++k) {
      await page.evaluate(() => rifViewer.step(1));
      const after = await page.evaluate(() => rifViewer.meshes());
      const moving = new Set(d.disassembly[k].parts);
      const u = directions[d.disassembly[k].direction];
      after.forEach((m, i) => {
        const delta = m.position.map((v, a) => v - before[i].position[a]);
        const travel = delta[0] * u[0] + delta[1] * u[1] + delta[2] * u[2];
        const aside = Math.hypot(delta[0] - travel * u[0], delta[1] - travel * u[1], delta[2] - travel * u[2]);
        if (moving.has(m.name)) along = along && travel > 1 && aside < 1e-3;
        else only = only && Math.hypot(...delta) < 1e-6;
      });
      before = after;
    }
    check(along, `${name}/${d.name}: each of the ${d.disassembly.length} moves goes along its direction`);
    check(only, `${name}/${d.name}: nothing else moves at a step`);

    // Played with the page's own buttons, fast: it ends with every part gone.
    await page.evaluate(() => { rifViewer.seek(0); rifViewer.setSpeed(40); });
    const ended = await page.evaluate(() => rifViewer.state().ended);
    await page.click('#play');
    await page.waitForFunction((e) => rifViewer.state().ended > e, { timeout: 20000 }, ended);
    const last = await page.evaluate(() => rifViewer.meshes());
    const complete = d.disassembly_status === 'disassembled';
    check(!complete || last.every((m) => !m.visible), `${name}/${d.name}: the animation ends with every part gone (${last.filter((m) => m.visible).length} left)`);
    await page.click('#restart');
    const back = await page.evaluate(() => rifViewer.meshes());
    check(back.every((m, i) => m.visible && Math.hypot(...m.position.map((v, a) => v - start[i].position[a])) < 1e-6),
      `${name}/${d.name}: Start puts every part back`);

    await page.evaluate(() => rifViewer.setMode('exploded'));
    const exploded = await page.evaluate(() => rifViewer.meshes());
    check(exploded.some((m, i) => Math.hypot(...m.position.map((v, a) => v - start[i].position[a])) > 1), `${name}/${d.name}: the exploded view spreads the parts`);
    await page.evaluate(() => rifViewer.setMode('assembled'));
  }

  // Picking a placed part with the mouse shows its cut-list row.
  const first = result.designs[0];
  await page.evaluate((n) => { rifViewer.setDesign(n); rifViewer.setMode('assembled'); }, first.name);
  const cutlist = existsSync(join(out, 'fabrication', 'cutlist.csv')) ? csvRows(readFileSync(join(out, 'fabrication', 'cutlist.csv'), 'utf8')) : [];
  let clicked = false;
  for (const p of first.placements) {
    const [x, y] = await page.evaluate((n) => rifViewer.screenPoint(n), p.name);
    await page.mouse.click(x, y);
    const info = await page.$eval('#part-info', (e) => e.innerText);
    const row = cutlist.find((r) => r[0] === p.part);
    if (info.includes(p.part) && (!row || row.every((v) => info.includes(v)))) {
      clicked = true;
      check(true, `${name}: a click on ${p.name} shows its part ${p.part} with its cut-list row (${row ? row.join(',') : 'none'})`);
      break;
    }
  }
  if (!clicked) check(false, `${name}: a click on a part shows its cut-list row`);
  // Where else a part is used: every placement of it in every design.
  const part = result.parts[0].id;
  const info = await page.evaluate((p) => rifViewer.pick(p), part);
  const uses = result.designs.flatMap((d) => d.placements.filter((p) => p.part === part).map((p) => `${d.name}`));
  check(uses.every((u) => info.includes(u)) && info.includes(`Used ${uses.length} time`), `${name}: ${part} lists where it is used (${uses.length} placements)`);

  // The common parts side by side.
  await page.evaluate(() => rifViewer.setMode('parts'));
  const shown = await page.evaluate(() => { let n = 0; document.querySelectorAll('.label').forEach((l) => { n += l.style.display !== 'none' && l.closest('#view') ? 1 : 0; }); return n; });
  check(shown >= result.parts.length, `${name}: the common parts are laid out with their names (${shown} labels for ${result.parts.length} parts)`);

  // Switching designs moves the parts into the next design.
  if (result.designs.length > 1) {
    const to = result.designs[1];
    await page.evaluate((a) => { rifViewer.setDesign(a); rifViewer.setMode('assembled'); }, result.designs[0].name);
    await page.evaluate((n) => rifViewer.setDesign(n, { animate: true }), to.name);
    await page.waitForFunction(() => !rifViewer.state().transition, { timeout: 20000 });
    const meshes = await page.evaluate(() => rifViewer.meshes());
    const moves = await page.$$eval('#moves li', (items) => items.map((i) => i.innerText));
    check(meshes.length === to.placements.length && meshes.every((m) => m.visible), `${name}: the switch into ${to.name} ends with its ${to.placements.length} parts in place`);
    check(moves.length >= to.placements.length, `${name}: the switch lists where each part goes (${moves.length} lines)`);
    const keyLabels = await page.$$eval('#view .label.key', (ls) => ls.filter((l) => l.style.display !== 'none').map((l) => l.textContent));
    const keys = to.placements.filter((p) => to.keys.includes(p.name)).map((p) => `key ${p.name}`);
    check(JSON.stringify(keyLabels.sort()) === JSON.stringify(keys.sort()), `${name}: ${to.name}'s keys are marked, and only they (${keyLabels.join(', ')})`);
    if (shots) writeFileSync(join(shots, `${name}_switch.png`), await page.screenshot());
  }
  check(errors.length === 0, `${name}: no console error${errors.length ? `: ${errors.join(' | ')}` : ''}`);
  await page.close();
}

// `rif view OUT --serve`: the page over HTTP from 127.0.0.1, as a user would open it.
async function checkServed(browser, out) {
  const server = spawn(rif, ['view', out, '--serve', '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const url = await new Promise((done, fail) => {
      let text = '';
      server.stdout.on('data', (d) => { text += d; if (text.includes('\n')) done(text.trim()); });
      server.on('exit', (code) => fail(new Error(`rif view exited ${code}`)));
    });
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction('window.rifViewer && window.rifViewer.ready', { timeout: 30000 });
    const result = JSON.parse(readFileSync(join(out, 'result.json'), 'utf8'));
    const count = await page.evaluate(() => rifViewer.placedMeshCount());
    check(url.startsWith('http://127.0.0.1:') && count === result.designs[0].placements.length && errors.length === 0,
      `${basename(out)}: served by rif view --serve at ${url}, ${count} meshes, no console error`);
    await page.close();
  } finally {
    server.kill('SIGTERM');
  }
}

const profile = mkdtempSync(join(tmpdir(), 'rif-chromium-'));
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  userDataDir: profile,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader'],
});
try {
  for (const out of outs) {
    try {
      await checkOut(browser, out);
    } catch (e) {
      check(false, `${basename(out)}: ${e.message}`);
    }
  }
  if (rif) {
    try {
      await checkServed(browser, outs[0]);
    } catch (e) {
      check(false, `rif view --serve: ${e.message}`);
    }
  }
} finally {
  await browser.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
