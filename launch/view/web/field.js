// Draws the field, the ball, the robots and their beliefs in the SVG, to
// scale: the view spans the field plus field.view_margin_m on every side,
// at PX_PER_M units per metre of the SVG's viewBox, +x to the right (the
// yellow goal), +y up. Every drawn object carries its field position in
// data-x-m / data-y-m, and its centre is the centre of its circle.
'use strict';

const LeggedField = (() => {
  const PX_PER_M = 200;
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const CLASS_COLOURS = {
    pink: '#ff66cc', yellow: '#ffd700', blue: '#2a6bff', orange: '#ff8c00', white: '#ffffff',
    green: '#2e8b3a', red: '#e03030', dark_blue: '#1030a0', black: '#000000',
  };
  const ROBOT_RADIUS_M = 0.09;
  let field = null;
  let svg, fieldLayer, truthLayer, beliefLayer;

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG_NS, name);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }

  function toPx(x, y) {
    const m = field.view_margin_m;
    return [(x + field.length_m / 2 + m) * PX_PER_M, (field.width_m / 2 + m - y) * PX_PER_M];
  }

  function rectM(x0, y0, x1, y1, attrs, parent) {
    const [ax, ay] = toPx(Math.min(x0, x1), Math.max(y0, y1));
    const [bx, by] = toPx(Math.max(x0, x1), Math.min(y0, y1));
    return el('rect', Object.assign({ x: ax, y: ay, width: bx - ax, height: by - ay }, attrs), parent);
  }

  function teamColour(id) { return id < 3 ? '#e03030' : '#2a6bff'; }
  function robotName(id) { return (id < 3 ? 'red-' : 'blue-') + ((id % 3) + 1); }

  function setField(f) {
    field = f;
    svg = document.getElementById('field');
    fieldLayer = document.getElementById('field-layer');
    truthLayer = document.getElementById('truth-layer');
    beliefLayer = document.getElementById('belief-layer');
    const w = (f.length_m + 2 * f.view_margin_m) * PX_PER_M;
    const h = (f.width_m + 2 * f.view_margin_m) * PX_PER_M;
    svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
    svg.dataset.pxPerM = PX_PER_M;
    fieldLayer.replaceChildren();
    const L = f.length_m / 2, W = f.width_m / 2;
    // Goals behind the goal lines: yellow at +x, blue at -x.
    rectM(L, -f.goal_width_m / 2, L + f.goal_depth_m, f.goal_width_m / 2,
          { fill: CLASS_COLOURS.yellow, id: 'goal-yellow' }, fieldLayer);
    rectM(-L - f.goal_depth_m, -f.goal_width_m / 2, -L, f.goal_width_m / 2,
          { fill: CLASS_COLOURS.blue, id: 'goal-blue' }, fieldLayer);
    // The carpet inside the walls (the border polygon, goal mouths open).
    const pts = f.border.map(([x, y]) => toPx(x, y).join(',')).join(' ');
    el('polygon', { points: pts, fill: '#2e8b3a', stroke: 'none', id: 'carpet' }, fieldLayer);
    el('polyline', { points: pts, fill: 'none', stroke: '#f4f4f4', 'stroke-width': 8, id: 'walls' }, fieldLayer);
    // Lines: the centre line, the centre spot, the penalty areas.
    const [cx0, cy0] = toPx(0, W), [cx1, cy1] = toPx(0, -W);
    el('line', { x1: cx0, y1: cy0, x2: cx1, y2: cy1, stroke: '#fff', 'stroke-width': 4, id: 'centre-line' }, fieldLayer);
    const [sx, sy] = toPx(0, 0);
    el('circle', { cx: sx, cy: sy, r: 6, fill: '#fff' }, fieldLayer);
    for (const side of [1, -1]) {
      rectM(side * L, -f.penalty_width_m / 2, side * (L - f.penalty_depth_m), f.penalty_width_m / 2,
            { fill: 'none', stroke: '#fff', 'stroke-width': 4, class: 'penalty-area' }, fieldLayer);
    }
    // Beacons outside the border: top colour outside, bottom colour inside.
    for (const b of f.beacons) {
      const [bx, by] = toPx(b.x_m, b.y_m);
      const r = f.beacon_diameter_m / 2 * PX_PER_M;
      el('circle', { cx: bx, cy: by, r: r, fill: CLASS_COLOURS[b.top] || '#ccc', class: 'beacon',
                     'data-name': b.name, 'data-x-m': b.x_m, 'data-y-m': b.y_m }, fieldLayer);
      el('circle', { cx: bx, cy: by, r: r / 2, fill: CLASS_COLOURS[b.bottom] || '#ccc' }, fieldLayer);
    }
    truthLayer.replaceChildren();
    beliefLayer.replaceChildren();
  }

  // A robot marker (body circle, heading line, number) in `layer`, reused by id.
  function marker(layer, cls, id, onClick) {
    let g = layer.querySelector(`g.${cls}[data-id="${id}"]`);
    if (g) return g;
    g = el('g', { class: cls, 'data-id': id }, layer);
    const r = ROBOT_RADIUS_M * PX_PER_M;
    el('circle', { r: r, class: cls + '-body', cx: 0, cy: 0 }, g);
    el('line', { class: cls + '-heading', 'stroke-width': 5, stroke: '#fff', x1: 0, y1: 0, x2: r * 1.6, y2: 0 }, g);
    if (cls === 'robot') {
      const t = el('text', { 'text-anchor': 'middle', 'dominant-baseline': 'central' }, g);
      t.textContent = String((id % 3) + 1);
      if (onClick) g.addEventListener('click', () => onClick(id));
    }
    return g;
  }

  function set(e, name, value) {
    const v = String(value);
    if (e.getAttribute(name) !== v) e.setAttribute(name, v);
  }

  function place(g, cls, x, y, heading) {
    const [px, py] = toPx(x, y);
    const body = g.querySelector(`.${cls}-body`);
    set(body, 'cx', px);
    set(body, 'cy', py);
    const line = g.querySelector(`.${cls}-heading`);
    const r = ROBOT_RADIUS_M * PX_PER_M * 1.6;
    set(line, 'x1', px);
    set(line, 'y1', py);
    set(line, 'x2', px + r * Math.cos(heading));
    set(line, 'y2', py - r * Math.sin(heading));
    const text = g.querySelector('text');
    if (text) { set(text, 'x', px); set(text, 'y', py); }
    set(g, 'data-x-m', x);
    set(g, 'data-y-m', y);
    set(g, 'data-heading-rad', heading);
  }

  function drawTruth(truth, game, onRobotClick) {
    if (!field) return;
    if (!truth) return;
    for (const r of truth.robots) {
      const g = marker(truthLayer, 'robot', r.id, onRobotClick);
      set(g.querySelector('.robot-body'), 'fill', teamColour(r.id));
      place(g, 'robot', r.x_m, r.y_m, r.heading_rad);
      const team = game && game.teams ? game.teams[r.id < 3 ? 0 : 1] : null;
      const penalized = team ? !!team.penalized[r.id % 3] : false;
      if (g.classList.contains('inactive') === r.active) g.classList.toggle('inactive', !r.active);
      if (g.classList.contains('penalized') !== penalized) g.classList.toggle('penalized', penalized);
      set(g, 'data-active', r.active);
      set(g, 'data-penalized', penalized);
    }
    let ball = document.getElementById('ball');
    if (!ball) {
      ball = el('circle', { id: 'ball', r: field.ball_diameter_m / 2 * PX_PER_M, fill: CLASS_COLOURS.orange,
                            stroke: '#000', 'stroke-width': 2 }, truthLayer);
    }
    const [bx, by] = toPx(truth.ball[0], truth.ball[1]);
    set(ball, 'cx', bx);
    set(ball, 'cy', by);
    set(ball, 'data-x-m', truth.ball[0]);
    set(ball, 'data-y-m', truth.ball[1]);
  }

  // Each robot's belief (pose, confidence as opacity, its ball) when shown.
  function drawBeliefs(statuses, show) {
    if (!field) return;
    if (!show) { if (beliefLayer.firstChild) beliefLayer.replaceChildren(); return; }
    for (let id = 0; id < statuses.length; ++id) {
      const s = statuses[id];
      let g = beliefLayer.querySelector(`g.belief[data-id="${id}"]`);
      let ballMark = beliefLayer.querySelector(`circle.belief-ball[data-id="${id}"]`);
      if (!s) { if (g) g.remove(); if (ballMark) ballMark.remove(); continue; }
      g = marker(beliefLayer, 'belief', id);
      set(g.querySelector('.belief-body'), 'stroke', teamColour(id));
      place(g, 'belief', s.belief.x_m, s.belief.y_m, s.belief.heading_rad);
      const conf = Math.max(0, Math.min(1, s.belief.confidence > 1 ? s.belief.confidence / 1000 : s.belief.confidence));
      set(g, 'opacity', (0.35 + 0.65 * conf).toFixed(2));
      set(g, 'data-confidence', s.belief.confidence);
      set(g, 'data-tick', s.tick);
      if (s.ball_known) {
        if (!ballMark) {
          ballMark = el('circle', { class: 'belief-ball', 'data-id': id, r: field.ball_diameter_m / 2 * PX_PER_M,
                                    fill: 'none', stroke: teamColour(id), 'stroke-width': 3 }, beliefLayer);
        }
        const [px, py] = toPx(s.ball[0], s.ball[1]);
        set(ballMark, 'cx', px);
        set(ballMark, 'cy', py);
        set(ballMark, 'data-x-m', s.ball[0]);
        set(ballMark, 'data-y-m', s.ball[1]);
      } else if (ballMark) {
        ballMark.remove();
      }
    }
  }

  return { setField, drawTruth, drawBeliefs, robotName, PX_PER_M };
})();
