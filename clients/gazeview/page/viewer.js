// The page: one WebSocket from gazeview (frames as binary, everything else as JSON), drawn
// on canvases at the next animation frame after they change; controls call gazed through
// gazeview's /api/call.
import { drawEgomap, drawPosePlot, drawHeadPose, drawSegmentation } from './panels.js';
import { callGazed, describeError } from './calls.js';

const $ = (id) => document.getElementById(id);

// What the page knows, also read by the browser test.
const state = window.gazeview = {
  connected: false,
  frames: {},       // channel -> {bitmap, header, count}
  gaze: null, headPose: null, recognition: null, segmentation: null,
  status: null, clock: null, egomap: null, words: [], gazed: null,
  poses: [],        // [{t (ms, page clock), yaw, pitch, roll}] of the last 10 s
  events: [],
  lastError: '', lastAnswer: '',
  stats: { drawn: 0, fps: 0, latencyMs: null, latencyFrom: '' },
};

function namesOf(target) {
  return state.words.filter((w) => w.target === target).map((w) => w.word + (w.firm ? '' : '?'));
}

// ---- the socket --------------------------------------------------------------------------

let socket = null;

// Frames of a channel on their way to the page at most: a page that falls behind is sent
// the newest frame, not a queue of old ones.
const FRAMES_IN_FLIGHT = 2;

// The frames this page draws: the attention map only while it is shown.
function sendChannels() {
  const channels = ['left_eye', 'right_eye', 'mask', 'contact'];
  if ($('show_attention').checked) channels.push('attention');
  if (socket && socket.readyState === WebSocket.OPEN) {
    socket.send(JSON.stringify({ channels, frames_in_flight: FRAMES_IN_FLIGHT, frame_width: drawnWidth() }));
  }
}

// How wide the eyes are drawn on the screen, in device pixels: the bridge sends no wider.
function drawnWidth() {
  return Math.ceil($('left_eye').getBoundingClientRect().width * (window.devicePixelRatio || 1));
}

function connect() {
  socket = new WebSocket(`ws://${location.host}/live`);
  socket.binaryType = 'arraybuffer';
  socket.onopen = () => { state.connected = true; sendChannels(); };
  socket.onclose = () => { state.connected = false; setTimeout(connect, 1000); };
  const from = socket;
  socket.onmessage = (message) => {
    if (typeof message.data === 'string') onText(JSON.parse(message.data));
    else onFrame(message.data, from);
  };
}

// Decodes a frame, then acknowledges it on the socket it came by, decoded or not.
async function onFrame(buffer, from) {
  const length = new DataView(buffer).getUint32(0);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, length)));
  const type = header.channel === 'mask' ? 'image/png' : 'image/jpeg';
  let bitmap;
  try {
    bitmap = await createImageBitmap(new Blob([new Uint8Array(buffer, 4 + length)], { type }));
  } finally {
    if (from.readyState === WebSocket.OPEN) from.send(JSON.stringify({ ack: header.channel }));
  }
  const previous = state.frames[header.channel];
  const behind = previous ? previous.header.sequence - header.sequence : 0;
  if (behind > 0 && behind < 30) { bitmap.close(); return; }  // decoded after a newer one (a restart starts again at 1)
  if (previous) previous.bitmap.close();
  state.frames[header.channel] = { bitmap, header, count: (previous ? previous.count : 0) + 1 };
  dirty.add(header.channel === 'attention' ? 'left_eye' : header.channel);
  if (header.channel === 'left_eye') measureLatency(header);
}

function measureLatency(header) {
  const now = Date.now();
  const stampMs = header.stamp_ns / 1e6;
  const wallStamped = Math.abs(now - stampMs) < 3600e3;  // else the frames carry sim time
  state.stats.latencyMs = now - (wallStamped ? stampMs : header.received_ns / 1e6);
  state.stats.latencyFrom = wallStamped ? 'gazed' : 'bridge';
}

// What changed since the last animation frame: only those canvases are drawn again.
const dirty = new Set();
const overlays = new Set(['gaze', 'head_pose', 'recognition', 'words']);

function onText(m) {
  if (overlays.has(m.type)) dirty.add('left_eye');
  if (m.type === 'egomap' || m.type === 'gaze') dirty.add('egomap');
  switch (m.type) {
    case 'gaze': state.gaze = m; break;
    case 'head_pose':
      state.headPose = m;
      if (m.tracked && m.oriented && !m.held) state.poses.push({ t: performance.now(), yaw: m.yaw_deg, pitch: m.pitch_deg, roll: m.roll_deg });
      break;
    case 'recognition': state.recognition = m; break;
    case 'segmentation': state.segmentation = m; showSegmentation(m); break;
    case 'status': state.status = m.status; break;
    case 'clock': state.clock = m.clock; break;
    case 'egomap': state.egomap = m.egomap; break;
    case 'words': state.words = m.words.words || []; break;
    case 'gazed': state.gazed = m; break;
    case 'event': addEvent(m.event); onPokeEvent(m.event); break;
  }
}

function addEvent(event) {
  state.events.push(event);
  if (state.events.length > 500) state.events.shift();
  const item = document.createElement('li');
  const robot = event.time_s ? ` t=${event.time_s.toFixed(2)}s` : '';
  item.textContent = `#${event.sequence}${robot} ${event.kind}${event.object ? ' ' + event.object : ''}: ${event.detail}`;
  const list = $('events');
  list.prepend(item);
  while (list.children.length > 200) list.lastChild.remove();
}

function showSegmentation(s) {
  const stage = s.stage === 'done' ? `${s.area_px} px, box ${s.box[2]}x${s.box[3]}, mask ${s.segment_ms.toFixed(0)} ms after contact`
                                   : `${s.stage}: ${s.message}`;
  $('segmentation_line').textContent = `${s.id} ${s.action} by ${s.who}${s.arm ? ` (${s.arm} arm)` : ''}: ${stage}`;
}

// ---- drawing -------------------------------------------------------------------------------

function drawEye(channel) {
  const canvas = $(channel);
  const frame = state.frames[channel];
  if (!frame) return;
  const g = canvas.getContext('2d');
  // The frame may come smaller than the camera's (the bridge sends it as wide as it is
  // drawn); overlays are in the camera's pixels, the header's size.
  const { width, height } = frame.header;
  if (canvas.width !== frame.bitmap.width) { canvas.width = frame.bitmap.width; canvas.height = frame.bitmap.height; }
  g.setTransform(1, 0, 0, 1, 0, 0);
  g.drawImage(frame.bitmap, 0, 0);
  if (channel !== 'left_eye') return;
  g.setTransform(canvas.width / width, 0, 0, canvas.height / height, 0, 0);
  const size = width / 320;  // marks and labels keep their size on the page at any image size
  const attention = state.frames.attention;
  if ($('show_attention').checked && attention) {
    g.globalAlpha = 0.55;
    g.drawImage(attention.bitmap, 0, 0, width, height);
    g.globalAlpha = 1;
  }
  drawFixation(g, width, height, size);
  if ($('show_tracker').checked && state.gaze && state.gaze.target) drawTracker(g, size);
  if ($('show_recognition').checked && state.recognition) drawSightings(g, size);
  if ($('show_head_pose').checked && state.headPose && state.headPose.tracked) drawHeadPose(g, size, state.headPose);
}

// The fixation point: the left eye's optical axis, the image centre.
function drawFixation(g, width, height, size) {
  const x = width / 2, y = height / 2, a = 2 * size, b = 6 * size;
  g.strokeStyle = 'rgba(255,255,255,0.7)';
  g.lineWidth = size / 2;
  g.beginPath();
  g.moveTo(x - b, y); g.lineTo(x - a, y); g.moveTo(x + a, y); g.lineTo(x + b, y);
  g.moveTo(x, y - b); g.lineTo(x, y - a); g.moveTo(x, y + a); g.lineTo(x, y + b);
  g.stroke();
}

function drawTracker(g, size) {
  const { target_u: u, target_v: v, tracker_state: tracker, target } = state.gaze;
  const half = 7 * size;
  g.strokeStyle = tracker === 'tracking' ? '#40ff80' : tracker === 'slipping' ? '#ffd040' : '#ff5050';
  g.lineWidth = size;
  g.strokeRect(u - half, v - half, 2 * half, 2 * half);
  g.fillStyle = g.strokeStyle;
  g.font = `${7 * size}px system-ui`;
  g.fillText(`${target} (${tracker})`, u + half + 2 * size, v - half);
}

function drawSightings(g, size) {
  g.lineWidth = size;
  g.font = `${7 * size}px system-ui`;
  for (const s of state.recognition.sightings) {
    const [x, y, w, h] = s.box;
    g.strokeStyle = g.fillStyle = '#40c8ff';
    g.strokeRect(x, y, w, h);
    const names = namesOf(s.object);
    g.fillText(`${names.length ? names.join(', ') + ' ' : ''}${s.object} ${(s.confidence * 100).toFixed(0)}%`, x, y - 2 * size);
  }
}

function updateText() {
  const s = state.status, c = state.clock, gz = state.gaze;
  const down = state.gazed && !state.gazed.reachable;
  $('status').className = down || !state.connected ? 'down' : '';
  if (!state.connected) $('status').textContent = 'gazeview is not reachable: is it still running?';
  else if (down) $('status').textContent = `gazed is not reachable (${state.gazed.code}: ${state.gazed.message})`;
  else if (s) {
    const cameras = (s.cameras || []).map((cam) => `${cam.topic.split('/')[2]} ${Number(cam.frame_rate_hz).toFixed(1)} Hz`).join(', ');
    const modules = (s.modules || []).map((m) => `${m.name}${m.state === 'RUNNING' ? '' : ' (' + m.state.toLowerCase() + ')'}`).join(' ');
    const sim = c ? ` · sim ${c.sim_time_s.toFixed(1)} s${c.paused ? ' (paused)' : ''} ×${c.real_time_factor.toFixed(2)}` : '';
    $('status').textContent = `gazed ${s.version} · ${cameras || s.frame_rate_hz.toFixed(1) + ' Hz'}${sim} · ${modules}`;
  }
  for (const [channel, id] of [['left_eye', 'left_rate'], ['right_eye', 'right_rate']]) {
    const f = state.frames[channel];
    $(id).textContent = f ? `frame ${f.header.sequence}, ${f.count} here` : 'no frames yet';
  }
  if (gz) {
    $('gaze_line').textContent = `gaze: ${gz.mode}, azimuth ${gz.azimuth_deg.toFixed(1)}°, elevation ${gz.elevation_deg.toFixed(1)}°`;
  }
  const st = state.stats;
  const latency = st.latencyMs === null ? '' : ` · ${st.latencyMs.toFixed(0)} ms from ${st.latencyFrom}`;
  $('corner').textContent = `page ${st.fps.toFixed(1)} fps${latency}`;
}

let drawnInWindow = 0, windowStart = performance.now(), lastLeft = null, lastSlow = 0;
function render() {
  const left = state.frames.left_eye;
  if (left && left !== lastLeft) { lastLeft = left; ++state.stats.drawn; ++drawnInWindow; }
  if (dirty.has('left_eye')) drawEye('left_eye');
  if (dirty.has('right_eye')) drawEye('right_eye');
  if (dirty.has('mask') || dirty.has('contact')) drawSegmentation($('segmentation'), state.frames.contact, state.frames.mask);
  const now = performance.now();
  if (now - lastSlow >= 200) {  // the plot, the egomap and the text change slowly: 5 Hz is enough
    lastSlow = now;
    state.poses = state.poses.filter((p) => now - p.t < 10e3);
    drawPosePlot($('pose_plot'), state.poses, now);
    if (dirty.has('egomap')) drawEgomap($('egomap'), state.egomap, state.gaze, state.clock, namesOf);
    dirty.delete('egomap');
    updateText();
  }
  for (const canvas of ['left_eye', 'right_eye', 'mask', 'contact']) dirty.delete(canvas);
  if (now - windowStart >= 1000) {
    state.stats.fps = drawnInWindow * 1000 / (now - windowStart);
    drawnInWindow = 0;
    windowStart = now;
  }
  requestAnimationFrame(render);
}

// ---- controls ------------------------------------------------------------------------------

function report(promise, describe) {
  return promise.then((reply) => {
    $('error').hidden = true;
    state.lastAnswer = describe(reply);
    $('answer').textContent = state.lastAnswer;
    return reply;
  }).catch((error) => {
    state.lastError = describeError(error);
    $('error').textContent = state.lastError;
    $('error').hidden = false;
    $('answer').textContent = '';
  });
}

// A click on a recognised object selects it: Name names it rather than the fixation.
let selected = '';
function sightingAt(u, v) {
  const hit = ((state.recognition && state.recognition.sightings) || []).find(
    ({ box: [x, y, w, h] }) => u >= x && u < x + w && v >= y && v < y + h);
  return hit ? hit.object : '';
}
function selectObject(object) {
  selected = object;
  const names = object ? namesOf(object) : [];
  $('name_target').textContent = object ? `${object}${names.length ? ' (' + names.join(', ') + ')' : ''}` : 'what it fixates';
}

let pokeId = '';
// The poke this page started, followed on the event stream (segmentation.<stage>), which
// may have run ahead of the Poke call's answer.
function followPoke(op) {
  pokeId = op.id;
  $('cancel_poke').disabled = false;
  showPokeStage(op.stage, op.message);
  for (const event of state.events) onPokeEvent(event);
}

function onPokeEvent(event) {
  if (event.object !== pokeId || !event.kind.startsWith('segmentation.')) return;
  showPokeStage(event.kind.slice('segmentation.'.length).toUpperCase(), event.detail);
}

function showPokeStage(stage, message) {
  $('poke_progress').textContent = `${pokeId}: ${stage}${message ? ' — ' + message : ''}`;
  if (['DONE', 'FAILED', 'CANCELLED'].includes(stage)) $('cancel_poke').disabled = true;
}

function wireControls() {
  $('show_attention').addEventListener('change', () => { sendChannels(); dirty.add('left_eye'); });
  for (const id of ['show_tracker', 'show_recognition', 'show_head_pose']) $(id).addEventListener('change', () => dirty.add('left_eye'));
  $('left_eye').addEventListener('click', (e) => {
    const frame = state.frames.left_eye;
    if (!frame) return;
    const r = e.target.getBoundingClientRect();
    const u = (e.clientX - r.left) * frame.header.width / r.width, v = (e.clientY - r.top) * frame.header.height / r.height;
    selectObject(sightingAt(u, v));
    report(callGazed('LookAt', { pixel: { u, v } }), (g) => `looking at pixel (${u.toFixed(0)}, ${v.toFixed(0)}): ${g.mode}`);
  });
  $('poke').onclick = () => {
    if (!state.gaze) return;
    const direction = { azimuth_deg: state.gaze.azimuth_deg, elevation_deg: state.gaze.elevation_deg };
    report(callGazed('Poke', { direction, action: $('poke_action').value }), (op) => { followPoke(op); return `${op.id} started`; });
  };
  $('cancel_poke').onclick = () => report(callGazed('CancelPoke', { id: pokeId }), (op) => `${op.id}: ${op.stage}`);
  $('name').onclick = () => report(callGazed('Name', { word: $('name_word').value, ...(selected ? { object: selected } : {}) }),
    (w) => `'${w.word}' -> ${w.target}: ${w.change}, ${w.firm ? 'firm' : `${w.namings} of ${w.namings_needed} namings`}`);
  $('find').onclick = () => {
    $('answer').textContent = `finding '${$('find_word').value}'...`;
    report(callGazed('Find', { word: $('find_word').value }),
      (f) => `found '${f.word}' (${f.target}) by ${f.found_by} at azimuth ${f.azimuth_deg.toFixed(1)}°, ${f.looks} looks`);
  };
  $('sim_pause').onclick = () => report(callGazed('PauseSim', {}), (c) => `paused at ${c.sim_time_s.toFixed(2)} s`);
  $('sim_resume').onclick = () => report(callGazed('ResumeSim', {}), (c) => `resumed at ${c.sim_time_s.toFixed(2)} s`);
  $('sim_step').onclick = () => {
    const steps = Math.round(1 / 30 / (state.clock ? state.clock.step_size_s : 0.001));  // a 30 Hz camera's frame
    report(callGazed('StepSim', { steps }), (c) => `stepped to ${c.sim_time_s.toFixed(3)} s`);
  };
  $('look_person').onclick = () => report(callGazed('LookAt', { person: true }), (g) => `looking at the person: ${g.mode}`);
}

wireControls();
connect();
window.addEventListener('resize', sendChannels);  // a wider window is sent wider frames
requestAnimationFrame(render);
