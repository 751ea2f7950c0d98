// Shared pieces of the view's browser tests: starting `legged` commands
// and reading the URL they print, a headless Chromium (Debian's chromium,
// driven by puppeteer-core), the match log, and the field's scale computed
// here from configs/field.yaml and the page's SVG box, independently of
// the page's own drawing code.
'use strict';

const { spawn } = require('child_process');
const fs = require('fs');
const path = require('path');
const MODULES = path.resolve(process.env.LEGGED_BROWSER_NODE_MODULES || 'node_modules');
if (!fs.existsSync(path.join(MODULES, 'puppeteer-core'))) {
  console.error(`FAIL: puppeteer-core is not installed in ${MODULES} (./run test installs tests/browser with npm ci)`);
  process.exit(1);
}
const puppeteer = require(path.join(MODULES, 'puppeteer-core'));

const BIN = process.env.LEGGED_BIN_DIR;
const SOURCE = process.env.LEGGED_SOURCE_DIR;
const OUT = process.env.LEGGED_TEST_OUT || fs.mkdtempSync('/tmp/legged-browser-');
fs.mkdirSync(OUT, { recursive: true });
// The view shows the field plus this margin on every side (docs/viewer.md).
const VIEW_MARGIN_M = 0.3;

function fail(message) {
  throw new Error(message);
}

// Starts `legged args...`; resolves when `pattern` appears on its stderr
// with the match, keeps the process for stop().
function startLegged(args, pattern, timeoutMs = 30000) {
  const child = spawn(path.join(BIN, 'legged'), args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  let stdout = '';
  child.stdout.on('data', (d) => { stdout += d; });
  const ready = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`legged ${args.join(' ')}: no "${pattern}" in ${timeoutMs} ms; stderr: ${stderr}`)), timeoutMs);
    child.stderr.on('data', (d) => {
      stderr += d;
      const m = stderr.match(pattern);
      if (m) { clearTimeout(timer); resolve(m); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`legged ${args.join(' ')} exited ${code}: ${stderr}`)); });
  });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal, stdout, stderr })));
  return { child, ready, exited, stderr: () => stderr, stdout: () => stdout };
}

function runLegged(args, timeoutMs = 120000) {
  const p = startLegged(args, /\x00never/, timeoutMs);
  p.ready.catch(() => {});
  return p.exited;
}

async function launchBrowser() {
  return puppeteer.launch({
    executablePath: process.env.LEGGED_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--no-default-browser-check',
           '--disable-background-networking', '--disable-component-update', '--disable-extensions',
           '--disable-sync', '--metrics-recording-only', '--disable-default-apps',
           '--proxy-server=direct://', '--proxy-bypass-list=*', '--no-pings', '--dns-prefetch-disable',
           // Nothing may leave the machine: no media-router discovery (SSDP, mDNS), no name lookups.
           '--disable-features=MediaRouter,DialMediaRouteProvider,OptimizationHints,Translate',
           '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
           '--webrtc-ip-handling-policy=disable_non_proxied_udp', '--disable-breakpad', '--disable-domain-reliability',
           '--disable-client-side-phishing-detection'],
  });
}

async function openPage(browser, url) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 820 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url, { waitUntil: 'load' });
  page.errors = errors;
  return page;
}

// Every record of a JSON-lines match log, by kind.
function readLog(file) {
  const out = { truth: new Map(), game: [], events: [], status: [], meta: null };
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    if (!line) continue;
    const r = JSON.parse(line);
    if (r.kind === 'truth') out.truth.set(r.tick, r);
    else if (r.kind === 'game_state') out.game.push(r.game);
    else if (r.kind === 'event') out.events.push(r);
    else if (r.kind === 'robot_status') out.status.push(r);
    else if (r.kind === 'meta') out.meta = r;
  }
  return out;
}

// The GameState in force at `tick` (the newest logged at or before it).
function gameAt(log, tick) {
  let g = null;
  for (const x of log.game) if (x.tick <= tick) g = x;
  return g;
}

// The newest status of robot `id` whose belief tick is at or before `tick`.
function statusAt(log, id, tick) {
  let s = null;
  for (const x of log.status) if (x.id === id && x.tick <= tick && (!s || x.tick >= s.tick)) s = x;
  return s;
}

// length_m and width_m of configs/field.yaml.
function fieldSize() {
  const text = fs.readFileSync(path.join(SOURCE, 'configs', 'field.yaml'), 'utf8');
  const value = (key) => {
    const m = text.match(new RegExp(`^${key}:\\s*([0-9.]+)`, 'm'));
    if (!m) fail(`configs/field.yaml: no ${key}`);
    return Number(m[1]);
  };
  return { length_m: value('length_m'), width_m: value('width_m') };
}

// Screen position of a field point from the SVG's box on screen: the view
// spans the field plus VIEW_MARGIN_M, kept in proportion and centred.
function fieldToScreen(svgBox, field, x, y) {
  const wM = field.length_m + 2 * VIEW_MARGIN_M;
  const hM = field.width_m + 2 * VIEW_MARGIN_M;
  const scale = Math.min(svgBox.width / wM, svgBox.height / hM);
  const left = svgBox.x + (svgBox.width - wM * scale) / 2;
  const top = svgBox.y + (svgBox.height - hM * scale) / 2;
  return { x: left + (x + field.length_m / 2 + VIEW_MARGIN_M) * scale, y: top + (field.width_m / 2 + VIEW_MARGIN_M - y) * scale };
}

// Centres on screen of the SVG box, every robot body, the ball, and every
// belief body and belief ball, as drawn now. Runs in the page.
function readDrawn() {
  const centre = (e) => { const b = e.getBoundingClientRect(); return { x: b.x + b.width / 2, y: b.y + b.height / 2 }; };
  const svg = document.getElementById('field').getBoundingClientRect();
  const robots = {};
  for (const g of document.querySelectorAll('#truth-layer g.robot')) robots[g.dataset.id] = centre(g.querySelector('.robot-body'));
  const beliefs = {};
  for (const g of document.querySelectorAll('#belief-layer g.belief')) {
    beliefs[g.dataset.id] = Object.assign(centre(g.querySelector('.belief-body')), { tick: Number(g.dataset.tick) });
  }
  const beliefBalls = {};
  for (const c of document.querySelectorAll('#belief-layer circle.belief-ball')) beliefBalls[c.dataset.id] = centre(c);
  const ball = document.getElementById('ball');
  return {
    svg: { x: svg.x, y: svg.y, width: svg.width, height: svg.height },
    robots, beliefs, beliefBalls,
    ball: ball ? centre(ball) : null,
    tick: Number(document.body.dataset.tick),
  };
}

// What the scoreboard shows. Runs in the page.
function readBoard() {
  return {
    tick: Number(document.getElementById('tick').dataset.tick),
    score: document.getElementById('score').textContent,
    clock: document.getElementById('clock').textContent,
    clockS: Number(document.getElementById('clock').dataset.clockS),
    state: document.getElementById('state').textContent,
    half: document.getElementById('half').textContent,
  };
}

async function drawnPositions(page) { return page.evaluate(`(${readDrawn})()`); }
async function scoreboard(page) { return page.evaluate(`(${readBoard})()`); }

// The drawing and the scoreboard read in one task of the page, so both are
// of the same drawn frame (the page draws a frame in one task).
async function frameSample(page) { return page.evaluate(`({ drawn: (${readDrawn})(), board: (${readBoard})() })`); }

function clockText(s) {
  const whole = Math.max(0, Math.floor(s + 1e-6));
  return `${Math.floor(whole / 60)}:${String(whole % 60).padStart(2, '0')}`;
}

function distance(a, b) { return Math.hypot(a.x - b.x, a.y - b.y); }

// Every drawn robot and the ball within `tolPx` of where `truth` puts them.
function checkTruthDrawn(drawn, truth, field, tolPx, what) {
  for (const r of truth.robots) {
    const want = fieldToScreen(drawn.svg, field, r.x_m, r.y_m);
    const got = drawn.robots[r.id];
    if (!got) fail(`${what}: robot ${r.id} is not drawn`);
    if (distance(got, want) > tolPx) fail(`${what}: robot ${r.id} drawn at ${JSON.stringify(got)}, truth at ${JSON.stringify(want)}`);
  }
  const want = fieldToScreen(drawn.svg, field, truth.ball[0], truth.ball[1]);
  if (!drawn.ball || distance(drawn.ball, want) > tolPx) fail(`${what}: ball drawn at ${JSON.stringify(drawn.ball)}, truth at ${JSON.stringify(want)}`);
}

async function waitFor(page, fn, arg, timeoutMs, what) {
  try {
    await page.waitForFunction(fn, { timeout: timeoutMs, polling: 20 }, arg);
  } catch (e) {
    fail(`${what}: not within ${timeoutMs} ms`);
  }
}

module.exports = {
  OUT, BIN, SOURCE, startLegged, runLegged, launchBrowser, openPage, readLog, gameAt, statusAt, fieldSize,
  fieldToScreen, drawnPositions, scoreboard, frameSample, clockText, checkTruthDrawn, waitFor, fail, distance,
};
