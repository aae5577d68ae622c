// The panels drawn from what gazed knows: the egomap, the head-pose plot, flat-track's head
// on the left eye and the last poke's mask on its contact frame.

// The egomap as an azimuth/elevation grid (thesis figures 8-10, 8-11): azimuth +90° (left)
// to -90° (right), elevation -60° to +60°; entries fade over a minute since last seen.
export function drawEgomap(canvas, egomap, gaze, clock, namesOf) {
  const g = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height;
  const x = (az) => (90 - az) / 180 * W, y = (el) => (60 - el) / 120 * H;
  g.fillStyle = '#000'; g.fillRect(0, 0, W, H);
  g.strokeStyle = '#26303a'; g.lineWidth = 1;
  g.fillStyle = '#56626e'; g.font = '10px system-ui';
  for (let az = -90; az <= 90; az += 15) {
    g.beginPath(); g.moveTo(x(az), 0); g.lineTo(x(az), H); g.stroke();
    if (az % 45 === 0) g.fillText(`${az}°`, x(az) + 2, H - 3);
  }
  for (let el = -60; el <= 60; el += 15) {
    g.beginPath(); g.moveTo(0, y(el)); g.lineTo(W, y(el)); g.stroke();
    if (el % 30 === 0 && Math.abs(el) < 60) g.fillText(`${el}°`, 2, y(el) - 2);
  }
  const now = clock ? clock.sim_time_s : 0;
  for (const e of (egomap && egomap.entries) || []) {
    const age = Math.max(0, now - e.seen_s);
    const alpha = Math.max(0.25, 1 - age / 60);
    g.globalAlpha = alpha;
    g.strokeStyle = g.fillStyle = e.target === 'person' ? '#ffb060' : '#40c8ff';
    g.beginPath(); g.arc(x(e.azimuth_deg), y(e.elevation_deg), 6, 0, 2 * Math.PI);
    if (e.present) g.fill(); else g.stroke();
    const names = namesOf(e.target);
    g.font = '11px system-ui';
    g.fillText(`${names.length ? names.join(', ') : e.target}${e.present ? '' : ' (gone)'} ${age.toFixed(0)} s`,
      x(e.azimuth_deg) + 9, y(e.elevation_deg) + 4);
  }
  g.globalAlpha = 1;
  if (gaze) {
    g.strokeStyle = '#ffffff'; g.lineWidth = 2;
    const gx = x(gaze.azimuth_deg), gy = y(gaze.elevation_deg);
    g.beginPath(); g.moveTo(gx - 8, gy); g.lineTo(gx + 8, gy); g.moveTo(gx, gy - 8); g.lineTo(gx, gy + 8); g.stroke();
  }
}

// Yaw, pitch and roll of the last 10 s, ±60°, newest at the right.
export function drawPosePlot(canvas, poses, now) {
  const g = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height;
  g.fillStyle = '#000'; g.fillRect(0, 0, W, H);
  g.strokeStyle = '#26303a';
  for (const deg of [-30, 0, 30]) { const yy = H / 2 - deg / 60 * H / 2; g.beginPath(); g.moveTo(0, yy); g.lineTo(W, yy); g.stroke(); }
  for (const [key, colour] of [['yaw', '#ff7070'], ['pitch', '#70e070'], ['roll', '#70a0ff']]) {
    g.strokeStyle = colour; g.lineWidth = 1.5; g.beginPath();
    poses.forEach((p, i) => {
      const px = W - (now - p.t) / 10e3 * W, py = H / 2 - Math.max(-60, Math.min(60, p[key])) / 60 * H / 2;
      if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
    });
    g.stroke();
  }
  if (!poses.length) { g.fillStyle = '#56626e'; g.font = '12px system-ui'; g.fillText('no oriented head pose in the last 10 s', 8, 16); }
}

// flat-track's head outline (an ellipse of its half-width `scale`, turned by theta), the points the
// tracker follows (flat-track's mesh coloured by the side of the face each node is on, fig. 8-19; or
// the landmarks), and its axes R = Ry(yaw) Rx(pitch) Rz(roll) projected on the image (coordinates in
// image px): x red, y green, z (out of the face) blue.
const kSideColours = { '-1': '#60c8ff', '0': '#d0d0d0', '1': '#ff70c8' };
export function drawHeadPose(g, size, pose) {
  const cx = pose.x, cy = pose.y, r = pose.scale;
  g.strokeStyle = pose.oriented ? '#ffb060' : '#a08060';
  g.lineWidth = size;
  g.beginPath(); g.ellipse(cx, cy, r, r * 1.3, pose.theta, 0, 2 * Math.PI); g.stroke();
  for (const [u, v, side] of pose.points || []) {
    g.fillStyle = kSideColours[side] || kSideColours['0'];
    g.fillRect(u - size, v - size, 2 * size, 2 * size);
  }
  if (!pose.oriented) return;
  const rad = Math.PI / 180;
  const [cy_, sy] = [Math.cos(pose.yaw_deg * rad), Math.sin(pose.yaw_deg * rad)];
  const [cp, sp] = [Math.cos(pose.pitch_deg * rad), Math.sin(pose.pitch_deg * rad)];
  const [cr, sr] = [Math.cos(pose.roll_deg * rad), Math.sin(pose.roll_deg * rad)];
  const R = [  // Ry * Rx * Rz, rows
    [cy_ * cr + sy * sp * sr, -cy_ * sr + sy * sp * cr, sy * cp],
    [cp * sr, cp * cr, -sp],
    [-sy * cr + cy_ * sp * sr, sy * sr + cy_ * sp * cr, cy_ * cp],
  ];
  // The face looks along -z of the camera: its "out of the face" axis is R's third column, negated.
  const axes = [[R[0][0], R[1][0], '#ff7070'], [R[0][1], R[1][1], '#70e070'], [-R[0][2], -R[1][2], '#70a0ff']];
  for (const [ax, ay, colour] of axes) {
    g.strokeStyle = colour; g.beginPath(); g.moveTo(cx, cy); g.lineTo(cx + ax * r, cy + ay * r); g.stroke();
  }
  g.fillStyle = '#ffb060'; g.font = `${6 * size}px system-ui`;
  g.fillText(`yaw ${pose.yaw_deg.toFixed(0)}° pitch ${pose.pitch_deg.toFixed(0)}° roll ${pose.roll_deg.toFixed(0)}°`,
    cx - r, cy - r * 1.3 - 6);
}

// The last poke's mask in green, outlined, over the left-eye frame nearest its contact; redrawn only
// when either changes.
let drawnMask = null, drawnContact = null;
export function drawSegmentation(canvas, contact, mask) {
  const g = canvas.getContext('2d');
  if (!mask || (mask === drawnMask && contact === drawnContact)) return;
  drawnMask = mask;
  drawnContact = contact;
  canvas.width = mask.header.width; canvas.height = mask.header.height;
  if (contact) g.drawImage(contact.bitmap, 0, 0, canvas.width, canvas.height);
  else { g.fillStyle = '#000'; g.fillRect(0, 0, canvas.width, canvas.height); }
  const layer = new OffscreenCanvas(canvas.width, canvas.height);
  const lg = layer.getContext('2d');
  lg.drawImage(mask.bitmap, 0, 0);
  const pixels = lg.getImageData(0, 0, canvas.width, canvas.height);
  for (let i = 0; i < pixels.data.length; i += 4) {
    const on = pixels.data[i] > 127;
    pixels.data[i] = 40; pixels.data[i + 1] = 255; pixels.data[i + 2] = 120; pixels.data[i + 3] = on ? 130 : 0;
  }
  lg.putImageData(pixels, 0, 0);
  g.drawImage(layer, 0, 0);
}
