// The tournament page: polls /api/tournament (the newest TournamentState as
// JSON, launch/tournament/tournament_page.h) and draws the four pool
// tables, the knockout tree, the matches being played with their live
// score and clock, and for every finished match with a log a link to its
// replay (the match view of that log, started on demand by /api/replay).
'use strict';

const el = (tag, attrs = {}, text = '') => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== '') e.textContent = text;
  return e;
};

const clockText = (s) => {
  const t = Math.max(0, Math.ceil(s));
  return `${Math.floor(t / 60)}:${String(t % 60).padStart(2, '0')}`;
};

const scoreText = (m) => {
  let s = `${m.home_goals}-${m.away_goals}`;
  if (m.has_shootout) s += ` (${m.shootout_home}-${m.shootout_away} pens)`;
  return s;
};

// Opens the match view of a match: its replay (finished) or its live view
// (playing), served by a `legged view` the server starts on demand.
async function openView(kind, id) {
  const r = await fetch(`/api/${kind}?match=${encodeURIComponent(id)}`);
  const j = await r.json();
  if (!r.ok || !j.port) {
    alert(j.error || `no ${kind} view for ${id}`);
    return;
  }
  window.open(`${location.protocol}//${location.hostname}:${j.port}/`, '_blank');
}

const viewLink = (kind, id, label) => {
  const a = el('a', {href: '#', 'data-kind': kind, 'data-match': id}, label);
  a.addEventListener('click', (ev) => { ev.preventDefault(); openView(kind, id); });
  return a;
};

function matchLinks(m) {
  const span = el('span', {class: 'links'});
  if (m.status === 'finished' && m.log_path) span.append(' ', viewLink('replay', m.id, 'replay'));
  if (m.status === 'playing') span.append(' ', viewLink('live', m.id, 'watch live'));
  return span;
}

function statusText(m) {
  if (m.status === 'playing') return `playing: half ${m.half} ${clockText(m.half_remaining_s)}`;
  if (m.status === 'scheduled') return `starting on domain ${m.domain}`;
  return m.status;
}

function drawPools(state) {
  const root = document.getElementById('pools');
  root.replaceChildren();
  for (const p of state.pools) {
    const t = el('table', {class: 'pool', id: `pool-${p.name}`});
    t.append(el('caption', {}, `Pool ${p.name}${p.complete ? '' : ' (playing)'}`));
    const head = el('tr');
    for (const h of ['#', 'team', 'P', 'W', 'D', 'L', 'GF', 'GA', 'Pts']) {
      head.append(el('th', h === 'team' ? {class: 'team'} : {}, h));
    }
    t.append(head);
    p.rows.forEach((r, i) => {
      const tr = el('tr', {class: i === 2 && p.complete ? 'out' : ''});
      tr.append(el('td', {}, String(i + 1)), el('td', {class: 'team'}, r.team));
      for (const k of ['played', 'won', 'drawn', 'lost', 'goals_for', 'goals_against', 'points']) {
        tr.append(el('td', {}, String(r[k])));
      }
      t.append(tr);
    });
    root.append(t);
  }
}

function matchBox(m) {
  const box = el('div', {class: `match ${m.status}`, id: `match-${m.id}`});
  const known = m.status === 'finished' || m.status === 'playing';
  for (const [team, goals] of [[m.home, m.home_goals], [m.away, m.away_goals]]) {
    const side = el('div', {class: `side${m.winner && m.winner === team ? ' winner' : ''}`});
    side.append(el('span', {}, team || '?'), el('span', {class: 'goals'}, known ? String(goals) : ''));
    box.append(side);
  }
  const status = el('div', {class: 'status'}, `${m.id}: ${statusText(m)}`);
  if (m.has_shootout) status.textContent += ` (${m.shootout_home}-${m.shootout_away} pens)`;
  status.append(matchLinks(m));
  box.append(status);
  return box;
}

function drawBracket(state) {
  const rounds = {'quarter-final': 'round-qf', 'semi-final': 'round-sf', 'final': 'round-final',
                  'third-place play-off': 'round-third'};
  for (const id of Object.values(rounds)) {
    const r = document.getElementById(id);
    r.replaceChildren(r.firstElementChild);
  }
  for (const m of state.matches) {
    if (rounds[m.stage]) document.getElementById(rounds[m.stage]).append(matchBox(m));
  }
}

function drawMatches(state) {
  const live = document.getElementById('live');
  const pool = document.getElementById('pool-matches');
  live.replaceChildren();
  pool.replaceChildren();
  for (const m of state.matches) {
    if (m.status === 'playing' || m.status === 'scheduled') {
      const li = el('li', {class: m.status, id: `live-${m.id}`},
                    `${m.id}  ${m.home} ${m.status === 'playing' ? scoreText(m) : 'v'} ${m.away}  (${statusText(m)})`);
      li.append(matchLinks(m));
      live.append(li);
    }
    if (m.stage === 'pool') {
      const text = m.status === 'finished' || m.status === 'forfeit' ? scoreText(m) : statusText(m);
      const li = el('li', {id: `pool-match-${m.id}`}, `${m.id}  ${m.home} ${text} ${m.away}`);
      li.append(matchLinks(m));
      pool.append(li);
    }
  }
  if (!live.children.length) live.append(el('li', {}, state.finished ? 'the tournament is over' : 'none'));
}

function draw(state) {
  document.getElementById('title').textContent = state.display_name || state.name;
  const done = state.matches.filter((m) => m.status === 'finished').length;
  const played = state.matches.filter((m) => m.status !== 'forfeit').length;
  document.getElementById('progress').textContent =
      `${done}/${played} played` + (state.failed ? ` - stopped: ${state.failure}` : '');
  const champ = document.getElementById('champion');
  champ.hidden = !state.champion;
  champ.textContent = state.champion ? `champion: ${state.champion}` : '';
  drawPools(state);
  drawBracket(state);
  drawMatches(state);
}

async function poll() {
  const conn = document.getElementById('connection');
  try {
    const r = await fetch('/api/tournament', {cache: 'no-store'});
    if (r.ok) {
      const state = await r.json();
      if (state.revision) draw(state);
      conn.textContent = state.revision ? `revision ${state.revision}` : 'waiting for the referee';
    } else {
      conn.textContent = `error ${r.status}`;
    }
  } catch (e) {
    conn.textContent = 'disconnected';
  }
  setTimeout(poll, 500);
}

poll();
