// The page: one WebSocket (/ws/match), one drawing path for live and
// replay frames (docs/viewer.md: the wire frame), the replay's timeline
// and keyboard, the camera panel. What is drawn is also on the page's
// elements as data attributes (tick, score, clock, state, positions), so
// a test reads what a person sees.
'use strict';

(() => {
  const TICK_S = 0.04;
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
  const $ = (id) => document.getElementById(id);
  let mode = null;
  let timeline = null;
  let lastFrame = null;
  let cameraRobot = null;
  const view = { framesDrawn: 0, drawnTick: null, cameraArrivals: [] };  // arrivals: {tick, ms}
  window.leggedView = view;

  // Replay play clock: the page owns it and asks the server for the tick.
  const replay = { playing: false, speed: 1, tick: 0, wanted: 0, pending: false, lastT: null };

  const ws = new WebSocket(`ws://${location.host}/ws/match`);
  ws.onopen = () => { $('connection').textContent = 'connected'; };
  ws.onclose = () => { $('connection').textContent = 'disconnected'; document.body.dataset.connection = 'closed'; };
  ws.onmessage = (ev) => {
    const m = JSON.parse(ev.data);
    if (m.kind === 'hello') onHello(m);
    else if (m.kind === 'frame') onFrame(m);
    else if (m.kind === 'camera') onCamera(m);
  };
  // DOM writes only when the value changes: unchanged text costs no layout.
  function setText(e, text) { if (e.textContent !== text) e.textContent = text; }
  function setData(e, key, value) { const v = String(value); if (e.dataset[key] !== v) e.dataset[key] = v; }

  function send(obj) { if (ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(obj)); }

  function onHello(m) {
    mode = m.mode;
    document.body.dataset.mode = mode;
    LeggedField.setField(m.field);
    if (mode === 'replay') setupTimeline(m.timeline);
    // A link may ask for the beliefs (?beliefs=1) and a robot's camera (?camera=ID).
    const query = new URLSearchParams(location.search);
    if (query.get('beliefs') === '1') $('toggle-belief').checked = true;
    if (mode === 'live') send({ beliefs: $('toggle-belief').checked });
    const camera = Number.parseInt(query.get('camera'), 10);
    if (mode === 'live' && camera >= 0 && camera < 6 && cameraRobot === null) selectCamera(camera);
    if (lastFrame) draw(lastFrame);
  }

  function clockText(s) {
    const whole = Math.max(0, Math.floor(s + 1e-6));
    return `${Math.floor(whole / 60)}:${String(whole % 60).padStart(2, '0')}`;
  }

  function onFrame(f) {
    lastFrame = f;
    if (mode === 'replay') {
      replay.pending = false;
      replay.tick = f.tick;
      if (replay.wanted !== f.tick) requestTick(replay.wanted);
    }
    scheduleDraw();
  }

  // Frames are drawn at most once per animation frame: a burst of frames
  // costs one drawing of the newest.
  let drawScheduled = false;
  function scheduleDraw() {
    if (drawScheduled) return;
    drawScheduled = true;
    requestAnimationFrame(() => { drawScheduled = false; if (lastFrame) draw(lastFrame); });
  }

  function draw(f) {
    if (!mode) return;
    const g = f.game;
    if (g) {
      const red = g.teams[0], blue = g.teams[1];
      setText($('team-red'), red.name);
      setText($('team-blue'), blue.name);
      setText($('score'), `${red.score} - ${blue.score}`);
      setData($('score'), 'red', red.score);
      setData($('score'), 'blue', blue.score);
      setText($('half'), `half ${g.half}`);
      setData($('half'), 'half', g.half);
      setText($('state'), g.state);
      setData($('state'), 'state', g.state);
      if ($('paused').hidden === g.paused) $('paused').hidden = !g.paused;
    }
    setText($('clock'), clockText(f.clock_s));
    setData($('clock'), 'clockS', f.clock_s.toFixed(2));
    setText($('tick'), `tick ${f.tick}`);
    setData($('tick'), 'tick', f.tick);
    LeggedField.drawTruth(f.truth, g, selectCamera);
    LeggedField.drawBeliefs(f.statuses, $('toggle-belief').checked);
    drawRobotTable(f);
    drawEvents(f.events);
    if (mode === 'replay' && $('scrub').value !== String(f.tick)) $('scrub').value = f.tick;
    view.framesDrawn += 1;
    view.drawnTick = f.tick;
    setData(document.body, 'tick', f.tick);
  }

  function drawRobotTable(f) {
    const body = document.querySelector('#robots tbody');
    if (body.children.length !== 6) {
      body.replaceChildren();
      for (let id = 0; id < 6; ++id) {
        const tr = document.createElement('tr');
        tr.dataset.id = id;
        tr.innerHTML = `<td>${LeggedField.robotName(id)}</td><td class="st"></td><td class="sk"></td><td class="cf"></td>`;
        tr.addEventListener('click', () => selectCamera(id));
        body.appendChild(tr);
      }
    }
    for (let id = 0; id < 6; ++id) {
      const tr = body.children[id];
      const truth = f.truth ? f.truth.robots.find((r) => r.id === id) : null;
      const team = f.game ? f.game.teams[id < 3 ? 0 : 1] : null;
      const penalized = team ? !!team.penalized[id % 3] : false;
      const active = truth ? truth.active : true;
      setText(tr.querySelector('.st'), penalized ? 'penalized' : (active ? 'playing' : 'inactive'));
      if (tr.classList.contains('inactive') === active) tr.classList.toggle('inactive', !active);
      if (tr.classList.contains('selected') !== (cameraRobot === id)) tr.classList.toggle('selected', cameraRobot === id);
      const s = f.statuses[id];
      setText(tr.querySelector('.sk'), s ? s.skill : '');
      setText(tr.querySelector('.cf'), s ? Number(s.belief.confidence).toFixed(0) : '');
    }
  }

  let eventsKey = '';
  function drawEvents(events) {
    const key = events.length ? `${events.length}|${JSON.stringify(events[events.length - 1])}` : '';
    if (key === eventsKey) return;
    eventsKey = key;
    const list = $('events');
    list.replaceChildren();
    for (let i = events.length - 1; i >= 0; --i) {
      const e = events[i];
      const li = document.createElement('li');
      li.className = e.type;
      li.dataset.tick = e.tick;
      li.textContent = `${clockTick(e.tick)} ${e.type}${e.detail ? ': ' + e.detail : ''}`;
      list.appendChild(li);
    }
  }
  function clockTick(t) { return `[${t}]`; }

  // The camera panel: the robot's classified image, blobs and objects.
  function selectCamera(id) {
    if (mode !== 'live') {
      $('camera-hint').textContent = 'Camera views are shown live only (a log holds no camera frames).';
      return;
    }
    cameraRobot = cameraRobot === id ? null : id;
    send({ camera: cameraRobot });
    $('camera').hidden = cameraRobot === null;
    $('camera-hint').hidden = cameraRobot !== null;
    $('camera').dataset.robot = cameraRobot === null ? '' : cameraRobot;
    if (cameraRobot !== null) $('camera-robot').textContent = LeggedField.robotName(cameraRobot);
  }
  $('camera-close').addEventListener('click', () => { if (cameraRobot !== null) selectCamera(cameraRobot); });

  function onCamera(m) {
    if (m.robot !== cameraRobot) return;
    const img = $('camera-img');
    const info = $('camera-info');
    $('camera').dataset.tick = m.tick;
    view.cameraArrivals.push({ tick: m.tick, ms: performance.now() });
    if (view.cameraArrivals.length > 500) view.cameraArrivals.shift();
    if (m.error) { info.textContent = `tick ${m.tick}: ${m.error}`; return; }
    img.src = 'data:image/png;base64,' + m.png;
    $('camera').dataset.mode = m.mode;
    $('camera').dataset.blobs = m.blobs.length;
    info.textContent = `tick ${m.tick}, ${m.mode} camera ${m.width_px}x${m.height_px}, ${m.blobs.length} blobs` +
      (m.mode === 'blobs' ? ' (blob camera: no image, the blobs are drawn)' : '');
    const ul = $('camera-objects');
    ul.replaceChildren();
    for (const o of m.objects) {
      const li = document.createElement('li');
      li.textContent = `${o.what}: ${o.distance_m.toFixed(2)} m, ${(o.bearing_rad * 180 / Math.PI).toFixed(0)} deg, ` +
        `confidence ${o.confidence.toFixed(0)}`;
      ul.appendChild(li);
    }
  }

  $('toggle-belief').addEventListener('change', () => {
    send({ beliefs: $('toggle-belief').checked });
    if (lastFrame) draw(lastFrame);
  });
  // A frame in the background tab (no animation frames) is still drawn.
  setInterval(() => { if (drawScheduled && document.hidden && lastFrame) { drawScheduled = false; draw(lastFrame); } }, 250);

  // ---- replay timeline ----
  function setupTimeline(t) {
    timeline = t;
    $('timeline').hidden = false;
    const scrub = $('scrub');
    scrub.min = t.first_tick;
    scrub.max = t.last_tick;
    scrub.value = t.first_tick;
    replay.tick = replay.wanted = t.first_tick;
    const marks = $('marks');
    marks.replaceChildren();
    const span = Math.max(1, t.last_tick - t.first_tick);
    for (const e of t.events) {
      const s = document.createElement('span');
      s.className = e.type;
      s.style.left = `${(100 * (e.tick - t.first_tick)) / span}%`;
      s.title = `${e.tick} ${e.type}`;
      marks.appendChild(s);
    }
    scrub.addEventListener('input', () => { pause(); seek(Number(scrub.value)); });
    $('play').addEventListener('click', togglePlay);
    $('speed').addEventListener('change', () => { replay.speed = Number($('speed').value); });
    $('next-event').addEventListener('click', () => jumpEvent(+1, null));
    $('prev-event').addEventListener('click', () => jumpEvent(-1, null));
    $('next-goal').addEventListener('click', () => jumpEvent(+1, 'goal'));
    $('prev-goal').addEventListener('click', () => jumpEvent(-1, 'goal'));
    document.addEventListener('keydown', onKey);
    requestAnimationFrame(playStep);
  }

  function requestTick(t) {
    replay.wanted = t;
    if (replay.pending) return;  // one request in flight; the answer asks for the newest wanted tick
    replay.pending = true;
    send({ seek: t });
  }
  function seek(t) {
    t = Math.round(Math.max(timeline.first_tick, Math.min(timeline.last_tick, t)));
    replay.clockTick = t;
    requestTick(t);
  }
  function pause() { replay.playing = false; $('play').textContent = 'play'; document.body.dataset.playing = 'false'; }
  function togglePlay() {
    replay.playing = !replay.playing;
    $('play').textContent = replay.playing ? 'pause' : 'play';
    document.body.dataset.playing = String(replay.playing);
    replay.lastT = null;
    if (replay.clockTick === undefined) replay.clockTick = replay.tick;
  }
  function playStep(now) {
    if (replay.playing) {
      if (replay.lastT !== null) {
        replay.clockTick += ((now - replay.lastT) / 1000) * replay.speed / TICK_S;
        if (replay.clockTick >= timeline.last_tick) { replay.clockTick = timeline.last_tick; pause(); }
        requestTick(Math.round(replay.clockTick));
      }
      replay.lastT = now;
    }
    requestAnimationFrame(playStep);
  }
  function jumpEvent(dir, type) {
    const here = replay.wanted;
    const events = timeline.events.filter((e) => !type || e.type === type);
    const target = dir > 0 ? events.find((e) => e.tick > here)
                           : [...events].reverse().find((e) => e.tick < here);
    if (target) { pause(); seek(target.tick); }
  }
  function setSpeed(step) {
    const i = Math.max(0, Math.min(SPEEDS.length - 1, SPEEDS.indexOf(replay.speed) + step));
    replay.speed = SPEEDS[i];
    $('speed').value = String(SPEEDS[i]);
  }
  function onKey(e) {
    if (e.target && e.target.tagName === 'SELECT') return;
    const step = e.shiftKey ? Math.round(1 / TICK_S) : 1;
    switch (e.key) {
      case ' ': togglePlay(); break;
      case 'ArrowRight': pause(); seek(replay.wanted + step); break;
      case 'ArrowLeft': pause(); seek(replay.wanted - step); break;
      case 'ArrowUp': setSpeed(+1); break;
      case 'ArrowDown': setSpeed(-1); break;
      case 'n': jumpEvent(+1, null); break;
      case 'p': jumpEvent(-1, null); break;
      case 'g': jumpEvent(+1, 'goal'); break;
      case 'G': jumpEvent(-1, 'goal'); break;
      default: return;
    }
    e.preventDefault();
  }
})();
