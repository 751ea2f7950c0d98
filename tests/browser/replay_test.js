// The replay in a real headless Chromium: `legged view LOG` of a match
// played here (in process, seed 2, 2 x 40 s, one goal). At the ticks the
// test scrubs to, the page must show that tick's score, clock, half and
// state and draw the robots and the ball where the log's truth puts them;
// the keyboard and the event buttons move the timeline; the belief toggle
// draws a second marker for every robot where its RobotStatus says.
'use strict';

const path = require('path');
const fs = require('fs');
const h = require('./harness');

const TOL_PX = 3;

async function scrubTo(page, tick) {
  await page.$eval('#scrub', (e, t) => { e.value = String(t); e.dispatchEvent(new Event('input')); }, tick);
  await h.waitFor(page, (t) => document.body.dataset.tick === String(t), tick, 5000, `scrub to tick ${tick}`);
}

// The page at its tick shows what the log says of that tick.
async function checkTick(page, log, field, what) {
  const board = await h.scoreboard(page);
  const tick = board.tick;
  const truth = log.truth.get(tick);
  if (!truth) h.fail(`${what}: the log has no truth for tick ${tick}`);
  const game = h.gameAt(log, tick);
  const score = `${game.teams[0].score} - ${game.teams[1].score}`;
  if (board.score !== score) h.fail(`${what}: tick ${tick} shows score "${board.score}", the log "${score}"`);
  if (board.state !== game.state) h.fail(`${what}: tick ${tick} shows state "${board.state}", the log "${game.state}"`);
  if (board.half !== `half ${game.half}`) h.fail(`${what}: tick ${tick} shows "${board.half}", the log half ${game.half}`);
  h.checkTruthDrawn(await h.drawnPositions(page), truth, field, TOL_PX, `${what} (tick ${tick})`);
  return { board, game, truth };
}

async function main() {
  const log = path.join(h.OUT, 'replay-seed2.jsonl');
  const played = await h.runLegged(['match', '--in-process', '--half', '40', '--seed', '2', '--camera', 'blobs', '--quiet',
                                    '--result', path.join(h.OUT, 'replay-seed2.json'), '--log', log]);
  if (played.code !== 0) h.fail(`the match to replay failed (${played.code}): ${played.stderr}`);
  const L = h.readLog(log);
  const field = h.fieldSize();
  const ticks = [...L.truth.keys()].sort((a, b) => a - b);
  const first = ticks[0], last = ticks[ticks.length - 1];
  const goals = L.events.filter((e) => e.type === 'goal');
  if (goals.length === 0) h.fail('the replayed match has no goal to jump to');

  const view = h.startLegged(['view', log, '--view-port', '0'], /at (http:\/\/127\.0\.0\.1:\d+\/)/);
  const url = (await view.ready)[1];
  const browser = await h.launchBrowser();
  try {
    const page = await h.openPage(browser, url);
    await h.waitFor(page, (t) => document.body.dataset.mode === 'replay' && document.body.dataset.tick === String(t),
                    first, 10000, 'the first frame of the replay');
    await checkTick(page, L, field, 'the first frame');

    // Scrubbing to tick N shows tick N: mid play of each half, just after the goal, the last tick.
    const playing = L.game.find((g) => g.state === 'playing');
    const n1 = playing.tick + 100;
    const nextChange = L.game.find((g) => g.tick > playing.tick);
    if (nextChange && nextChange.tick <= n1) h.fail('the test wants 100 ticks of play without a GameState change');
    await scrubTo(page, n1);
    const at1 = await checkTick(page, L, field, 'scrubbed into the first half');
    const wantClock = playing.half_remaining_s - 100 * 0.04;
    if (Math.abs(at1.board.clockS - wantClock) > 0.02 || at1.board.clock !== h.clockText(wantClock)) {
      h.fail(`tick ${n1}: clock shows ${at1.board.clock} (${at1.board.clockS} s), the log says ${wantClock.toFixed(2)} s`);
    }
    for (const t of [goals[0].tick + 1, Math.floor((first + last) * 0.75), last, playing.tick]) {
      await scrubTo(page, t);
      const at = await checkTick(page, L, field, `scrubbed to ${t}`);
      const g = h.gameAt(L, t);
      if (t === g.tick && Math.abs(at.board.clockS - g.half_remaining_s) > 0.02) {
        h.fail(`tick ${t}: clock ${at.board.clockS} s, the GameState of that tick ${g.half_remaining_s} s`);
      }
    }

    // The score after the goal is the goal's.
    await scrubTo(page, goals[0].tick - 1);
    const before = (await h.scoreboard(page)).score;
    await page.click('#next-goal');
    await h.waitFor(page, (t) => document.body.dataset.tick === String(t), goals[0].tick, 5000, 'next goal');
    const after = await checkTick(page, L, field, 'at the goal');
    if (after.board.score === before) h.fail(`the goal at tick ${goals[0].tick} did not change the score shown (${before})`);

    // Keyboard: right one tick, shift+right one second, left back, n/p events.
    await page.keyboard.press('ArrowRight');
    await h.waitFor(page, (t) => document.body.dataset.tick === String(t), goals[0].tick + 1, 3000, 'ArrowRight');
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.up('Shift');
    await h.waitFor(page, (t) => document.body.dataset.tick === String(t), goals[0].tick + 26, 3000, 'shift+ArrowRight');
    await page.keyboard.press('ArrowLeft');
    await h.waitFor(page, (t) => document.body.dataset.tick === String(t), goals[0].tick + 25, 3000, 'ArrowLeft');
    const nextEvent = L.events.find((e) => e.tick > goals[0].tick + 25);
    if (nextEvent) {
      await page.keyboard.press('n');
      await h.waitFor(page, (t) => document.body.dataset.tick === String(t), nextEvent.tick, 3000, 'n (next event)');
      await page.keyboard.press('p');
      const prev = [...L.events].reverse().find((e) => e.tick < nextEvent.tick);
      await h.waitFor(page, (t) => document.body.dataset.tick === String(t), prev.tick, 3000, 'p (previous event)');
    }

    // Play: space starts at 1x; 16x (four times up) runs sixteen times as fast.
    await scrubTo(page, n1);
    await page.keyboard.press('Space');
    await new Promise((r) => setTimeout(r, 1000));
    await page.keyboard.press('Space');
    const played1 = (await h.scoreboard(page)).tick - n1;
    if (played1 < 12 || played1 > 40) h.fail(`1 s of play at 1x advanced ${played1} ticks, not about 25`);
    await checkTick(page, L, field, 'after playing at 1x');
    for (let i = 0; i < 4; ++i) await page.keyboard.press('ArrowUp');
    const speed = await page.$eval('#speed', (e) => e.value);
    if (speed !== '16') h.fail(`four times up gives speed ${speed}, not 16`);
    const from = (await h.scoreboard(page)).tick;
    await page.keyboard.press('Space');
    await new Promise((r) => setTimeout(r, 1000));
    await page.keyboard.press('Space');
    await new Promise((r) => setTimeout(r, 200));
    const played16 = (await h.scoreboard(page)).tick - from;
    if (played16 < 200 || played16 > 600) h.fail(`1 s of play at 16x advanced ${played16} ticks, not about 400`);
    await checkTick(page, L, field, 'after playing at 16x');

    // Beliefs: a second marker per robot, where the RobotStatus in force says.
    if (L.status.length === 0) h.fail('the log has no robot_status records to draw beliefs from');
    const tb = Math.floor((first + last) / 3);
    await scrubTo(page, tb);
    const noBeliefs = await h.drawnPositions(page);
    if (Object.keys(noBeliefs.beliefs).length !== 0) h.fail('beliefs are drawn with the toggle off');
    await page.click('#toggle-belief');
    await h.waitFor(page, () => document.querySelectorAll('#belief-layer g.belief').length === 6, null, 3000, 'six beliefs');
    const drawn = await h.drawnPositions(page);
    for (let id = 0; id < 6; ++id) {
      const s = h.statusAt(L, id, tb);
      if (!s) h.fail(`robot ${id} has no status at or before tick ${tb} in the log`);
      const want = h.fieldToScreen(drawn.svg, field, s.belief.x_m, s.belief.y_m);
      if (!drawn.beliefs[id] || h.distance(drawn.beliefs[id], want) > TOL_PX) {
        h.fail(`robot ${id}'s belief drawn at ${JSON.stringify(drawn.beliefs[id])}, its status says ${JSON.stringify(want)}`);
      }
      if (s.ball_known) {
        const wb = h.fieldToScreen(drawn.svg, field, s.ball[0], s.ball[1]);
        if (!drawn.beliefBalls[id] || h.distance(drawn.beliefBalls[id], wb) > TOL_PX) h.fail(`robot ${id}'s ball belief misplaced`);
      }
    }
    const shot = path.join(h.OUT, 'viewer-replay.png');
    await page.screenshot({ path: shot });
    if (process.env.LEGGED_VIEW_SCREENSHOT) fs.copyFileSync(shot, process.env.LEGGED_VIEW_SCREENSHOT);
    if (page.errors.length) h.fail(`the page reported errors: ${page.errors.join('; ')}`);
    console.log(`replay: ok (ticks ${first}..${last}, goal at ${goals[0].tick}, screenshot ${shot})`);
  } finally {
    await browser.close();
    view.child.kill('SIGTERM');
    await view.exited;
  }
}

main().catch((e) => { console.error(`FAIL replay: ${e.message}`); process.exit(1); });
