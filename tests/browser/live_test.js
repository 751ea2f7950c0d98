// The live view in a real headless Chromium, over real DDS: a match of the
// eight processes (seed 3, 2 x 30 s, blob camera) played with --view and
// --log while a page watches it and another client never reads. The page
// must follow the match (its drawn tick advances and ends on the match's
// last tick), draw at each sampled tick that tick's score, state, clock,
// robots and ball as the log's truth has them, draw the beliefs where the
// robots' statuses put them, and show a clicked robot's camera at least 5
// times a second; the match must not be slowed by the stalled client (its
// wall time against the same match watched by the page alone, played just
// before: the page's own drawing shares the machine's cores with the match
// in both).
'use strict';

const fs = require('fs');
const path = require('path');
const h = require('./harness');
const { stalledClient } = require('./stalled_client');

const TOL_PX = 3;
// Ticks at the match's end whose best-effort truths a starved view may miss (0.2 s).
const LAST_TRUTHS_LOST = 5;
const HALF_S = '30';
const domainBase = 100 + (process.pid % 12) * 10;

function matchArgs(domain, name) {
  return ['match', '--half', HALF_S, '--seed', '3', '--camera', 'blobs', '--quiet', '--domain', String(domain),
          '--result', path.join(h.OUT, `${name}.json`)];
}

function rxQueueBytes(localPort, remotePort) {
  // /proc/net/tcp: the stalled socket's receive queue (what it never read).
  const hex = (p) => p.toString(16).toUpperCase().padStart(4, '0');
  for (const line of fs.readFileSync('/proc/net/tcp', 'utf8').split('\n').slice(1)) {
    const f = line.trim().split(/\s+/);
    if (f.length < 5) continue;
    if (f[1].endsWith(':' + hex(localPort)) && f[2].endsWith(':' + hex(remotePort))) return parseInt(f[4].split(':')[1], 16);
  }
  return -1;
}

async function main() {
  const browser = await h.launchBrowser();
  try {
    await watched(browser);
  } finally {
    await browser.close();
  }
}

// The same match watched by the page alone: the reference wall time.
async function referenceWall(browser) {
  const ref = h.startLegged([...matchArgs(domainBase + 1, 'live-reference'), '--view', '--view-port', '0'],
                            /watch it at (http:\/\/127\.0\.0\.1:(\d+)\/)/);
  const [, url] = await ref.ready;
  const page = await h.openPage(browser, url);
  const result = await ref.exited;
  await page.close();
  if (result.code !== 0) h.fail(`the reference match failed (${result.code}): ${result.stderr}`);
  return JSON.parse(fs.readFileSync(path.join(h.OUT, 'live-reference.json'), 'utf8')).wall_s;
}

async function watched(browser) {
  const refWall = await referenceWall(browser);
  const log = path.join(h.OUT, 'live.jsonl');
  const match = h.startLegged([...matchArgs(domainBase + 2, 'live'), '--view', '--view-port', '0', '--log', log],
                              /watch it at (http:\/\/127\.0\.0\.1:(\d+)\/)/);
  const [, url, port] = await match.ready;
  const stalled = await stalledClient(Number(port), '/ws/match', { camera: 1 });  // the page's robot: the same work, only never read
  const snapshots = [];
  let cameraArrivals = [];
  let finalTick = null;
  let finalState = null;
  let stalledRx = -1;
  try {
    const page = await h.openPage(browser, url);
    await h.waitFor(page, () => document.body.dataset.mode === 'live' && Number(document.body.dataset.tick) >= 0, null,
                    20000, 'the first live frame');
    await page.click('#toggle-belief');
    // The camera of red-2 (wire 1): click its marker on the field.
    const red2 = '#truth-layer g.robot[data-id="1"] .robot-body';
    await h.waitFor(page, (sel) => document.querySelector(sel) !== null, red2, 20000, 'red-2 drawn');
    await page.click(red2);
    const t0 = Date.now();
    const shot = path.join(h.OUT, 'viewer-live.png');
    let shotTaken = false;
    let done = false;
    match.exited.then(() => { done = true; });
    while (!done) {
      const sample = await h.frameSample(page);
      if (sample.drawn.tick !== sample.board.tick) h.fail(`one frame of the page shows ticks ${sample.drawn.tick} and ${sample.board.tick}`);
      snapshots.push(sample);
      const board = sample.board;
      if (board.state === 'finished') break;
      if (!shotTaken && board.tick > 450) {
        shotTaken = true;  // mid-match, beliefs on, the camera panel open
        await page.screenshot({ path: shot });
        if (process.env.LEGGED_VIEW_LIVE_SCREENSHOT) fs.copyFileSync(shot, process.env.LEGGED_VIEW_LIVE_SCREENSHOT);
      }
      await new Promise((r) => setTimeout(r, 100));

      if (stalledRx < 0 || stalledRx < 65536) stalledRx = Math.max(stalledRx, rxQueueBytes(stalled.localPort, Number(port)));
    }
    cameraArrivals = await page.evaluate(() => window.leggedView.cameraArrivals.slice());
    const camera = await page.evaluate(() => ({
      mode: document.getElementById('camera').dataset.mode,
      robot: document.getElementById('camera').dataset.robot,
      width: document.getElementById('camera-img').naturalWidth,
    }));
    await match.exited;  // the final frame is sent before the launcher ends; the page draws it when it can
    await h.waitFor(page, () => document.getElementById('state').textContent === 'finished', null, 10000, 'the match shown finished');
    await new Promise((r) => setTimeout(r, 200));
    ({ finalTick, finalState } = await page.evaluate(() => ({ finalTick: Number(document.body.dataset.tick), finalState: document.getElementById('state').textContent })));
    if (page.errors.length) h.fail(`the page reported errors: ${page.errors.join('; ')}`);

    await match.exited;
    const result = await match.exited;
    if (result.code !== 0) h.fail(`the watched match failed (${result.code}): ${result.stderr}`);
    const L = h.readLog(log);
    const field = h.fieldSize();
    const lastTick = Math.max(...L.truth.keys());
    const finalGame = L.game.length ? L.game[L.game.length - 1] : null;

    // Followed the match to its end.
    if (snapshots.length < 8) h.fail(`only ${snapshots.length} live samples of the page`);
    const drawnTicks = snapshots.map((s) => s.board.tick);
    for (let i = 1; i < drawnTicks.length; ++i) {
      if (drawnTicks[i] < drawnTicks[i - 1]) h.fail(`the page went back from tick ${drawnTicks[i - 1]} to ${drawnTicks[i]}`);
    }
    // The view's threads run at nice 19 and take what the match leaves, so on a
    // busy machine the page may show a tick more than once; it must still
    // draw many ticks of the match.
    if (new Set(drawnTicks).size < 10) h.fail(`the page's tick hardly moved: ${drawnTicks.join(',')}`);
    // WorldTruth is best effort (configs/dds/loopback.xml) and the view's
    // threads run at nice 19, so on a busy machine the world's last truths
    // can be lost as it exits; the page then ends on the newest it heard.
    if (finalTick < lastTick - LAST_TRUTHS_LOST) h.fail(`the page ended on tick ${finalTick}, the match on ${lastTick}`);
    if (finalState !== 'finished') h.fail(`the page ended in state "${finalState}", not finished`);

    // Every sample shows its tick as the log has it.
    let checkedClock = 0, checkedBeliefs = 0, drawnBeliefs = 0, noGame = 0;
    for (const { drawn, board } of snapshots) {
      const truth = L.truth.get(board.tick);
      if (!truth) h.fail(`the page drew tick ${board.tick}, which the log has no truth for`);
      h.checkTruthDrawn(drawn, truth, field, TOL_PX, `live tick ${board.tick}`);
      // When the truths stop before the referee's last GameState (the world's
      // last truths did not reach the view), the view shows the final GameState
      // over the newest truth it heard (LatestState::release_waiting): the
      // match's last frame may be finished a few ticks before the log's is.
      const released = board.state === 'finished' && board.tick >= lastTick - LAST_TRUTHS_LOST && finalGame &&
        finalGame.state === 'finished';
      const g = released ? finalGame : h.gameAt(L, board.tick);
      if (!g) continue;
      if (board.state === '-') {  // the view had not yet heard a GameState of this tick or before
        ++noGame;
        continue;
      }
      const score = `${g.teams[0].score} - ${g.teams[1].score}`;
      if (board.score !== score) h.fail(`live tick ${board.tick}: score "${board.score}", the log "${score}"`);
      if (board.state !== g.state) h.fail(`live tick ${board.tick}: state "${board.state}", the log "${g.state}"`);
      if (board.half !== `half ${g.half}`) h.fail(`live tick ${board.tick}: "${board.half}", the log half ${g.half}`);
      const goalSince = L.events.some((e) => e.type === 'goal' && e.tick >= g.tick && e.tick <= board.tick);
      if (g.state === 'playing' && !g.paused && !goalSince) {
        const want = Math.max(0, g.half_remaining_s - (board.tick - g.tick) * 0.04);
        if (Math.abs(board.clockS - want) > 0.05) h.fail(`live tick ${board.tick}: clock ${board.clockS} s, the log ${want.toFixed(2)} s`);
        ++checkedClock;
      }
      for (const [id, at] of Object.entries(drawn.beliefs)) {
        ++drawnBeliefs;
        // The status the page drew (its tick is on the marker), where the log has it.
        const s = L.status.find((x) => x.id === Number(id) && x.tick === at.tick);
        if (!s) continue;
        const want = h.fieldToScreen(drawn.svg, field, s.belief.x_m, s.belief.y_m);
        if (h.distance(at, want) > TOL_PX) h.fail(`live tick ${board.tick}: robot ${id}'s belief of tick ${at.tick} misplaced`);
        ++checkedBeliefs;
      }
    }
    if (noGame > snapshots.length / 4) h.fail(`${noGame} of ${snapshots.length} live samples showed no game state`);
    if (checkedClock === 0) h.fail('no live sample in plain play to check the clock on');
    if (drawnBeliefs === 0) h.fail('no belief was drawn with the toggle on');
    if (L.status.length > 0 && checkedBeliefs === 0) h.fail('no drawn belief could be found in the log');

    // The camera of the clicked robot, at least 5 frames a second.
    if (camera.robot !== '1' || camera.mode !== 'blobs' || !(camera.width > 0)) {
      h.fail(`camera panel: robot ${camera.robot}, mode ${camera.mode}, image width ${camera.width}`);
    }
    // Views of distinct ticks, from the first to the last that came while the match played.
    const views = cameraArrivals.filter((a, i) => i === 0 || a.tick !== cameraArrivals[i - 1].tick);
    if (views.length < 6) h.fail(`only ${views.length} camera views while the match played`);
    const cameraHz = (views.length - 1) / ((views[views.length - 1].ms - views[0].ms) / 1000);
    if (cameraHz < 5) h.fail(`the camera view was refreshed ${cameraHz.toFixed(1)} times a second (at least 5 wanted)`);

    // The stalled client stalled, and the match was not slowed by it.
    const wall = JSON.parse(fs.readFileSync(path.join(h.OUT, 'live.json'), 'utf8')).wall_s;
    if (stalledRx < 65536) h.fail(`the stalled client's receive queue held only ${stalledRx} bytes: it never stalled`);
    if (wall > refWall * 1.5 + 2) h.fail(`with a stalled client the match took ${wall.toFixed(1)} s, without it ${refWall.toFixed(1)} s`);
    console.log(`live: ok (${snapshots.length} samples, ${noGame} before the first game state, ticks ${drawnTicks[0]}..${finalTick}, ${views.length} camera views at ${cameraHz.toFixed(1)} a second, ` +
                ` ${checkedBeliefs} of ${drawnBeliefs} beliefs checked against the log, stalled client holding ${stalledRx} bytes, wall ${wall.toFixed(1)} s vs ${refWall.toFixed(1)} s without the stalled client)`);
  } finally {
    stalled.destroy();
    match.child.kill('SIGTERM');
    await match.exited;
  }
}

main().catch((e) => { console.error(`FAIL live: ${e.message}`); process.exit(1); });
