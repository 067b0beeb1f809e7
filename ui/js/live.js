// The live view: the server's event stream (GET /api/live: the daemon's VERSION, POSE, STATUS, PARTICLES
// and GRID lines, and UI lines about the daemon connection) drawn over the map: particles, the pose with its
// 2-sigma covariance ellipse, the trajectory, the lines visible from the estimate and the last local grid.
// Set pose: press at the position and drag towards the heading.
import {api} from './api.js';
import {CanvasHost} from './canvas_host.js';
import {clearError, errorText, showError} from './errors.js';
import {MapRenderer} from './map_renderer.js';
import {showDaemon, showStatus} from './status_panel.js';

const $ = (id) => document.getElementById(id);
const MAX_TRAJECTORY = 20000;
const JUMP_M = 0.5;  // a trajectory step longer than this (at ~100 POSEs per second) is a correction

export class Live {
  constructor(model) {
    this.model = model;
    this.renderer = new MapRenderer(model);
    this.renderer.style = {stroke: '#56657a', fill: 'rgba(86,101,122,0.08)', segment: '#56657a', width: 1.2};
    this.host = new CanvasHost(
        $('live-canvas'), (ctx, view, dpr, interacting) => this.draw(ctx, view, dpr, interacting));
    this.host.onFirstSize = () => this.fit();
    this.host.onCursor = ([x, y]) =>
        ($('live-cursor-xy').textContent = `x ${x.toFixed(2)} m, y ${y.toFixed(2)} m`);
    this.pose = null;
    this.trajectory = [];
    this.particles = null;
    this.grid = null;  // {msg, image}
    this.visible = [];
    this.visibleAt = 0;
    this.visibleBusy = false;
    this.status = null;
    this.scanPoses = 0;  // POSEs after a scan's correction (source "scan")
    this.events = {POSE: 0, STATUS: 0, PARTICLES: 0, GRID: 0, VERSION: 0, UI: 0};
    this.setPoseMode = false;
    this.poseDrag = null;
    this.source = null;
    model.onChange(() => this.host.requestRender());
    this.bindUi();
  }

  bindUi() {
    $('set-pose-mode').addEventListener('click', () => {
      this.setPoseMode = !this.setPoseMode;
      $('set-pose-mode').classList.toggle('active', this.setPoseMode);
    });
    $('global').addEventListener('click', () => this.call(() => api.global(), 'Global localization'));
    for (const id of ['show-grid', 'show-particles', 'follow'])
      $(id).addEventListener('change', () => this.host.requestRender());
    const c = this.host.canvas;
    this.host.panAllowed = () => !this.setPoseMode;
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 || !this.setPoseMode) return;
      c.setPointerCapture(e.pointerId);
      const p = this.host.view.toMap(...this.host.eventPoint(e));
      this.poseDrag = {start: p, end: p};
    });
    c.addEventListener('pointermove', (e) => {
      if (!this.poseDrag) return;
      this.poseDrag.end = this.host.view.toMap(...this.host.eventPoint(e));
      this.host.requestRender();
    });
    c.addEventListener('pointerup', () => this.finishSetPose());
  }

  fit() {
    const b = this.model.bounds();
    if (b) this.host.view.fit(b);
    this.host.requestRender();
  }

  async finishSetPose() {
    const d = this.poseDrag;
    this.poseDrag = null;
    if (!d) return;
    const [x, y] = d.start;
    const dx = d.end[0] - x, dy = d.end[1] - y;
    const body = {x, y};
    // A drag shorter than ~10 px gives no heading: the daemon spreads theta.
    if (Math.hypot(dx, dy) * this.host.view.scale > 10) body.theta = Math.atan2(dy, dx);
    await this.call(() => api.setPose(body), 'Set pose');
    this.host.requestRender();
  }

  async call(fn, what) {
    try {
      await fn();
      clearError();
    } catch (e) {
      showError(errorText(e, what));
    }
  }

  start() {
    if (this.source) return;
    this.source = new EventSource('/api/live');
    $('live-connection').textContent = 'connecting...';
    this.source.onopen = () => ($('live-connection').textContent = 'stream open');
    this.source.onerror = () => ($('live-connection').textContent = 'stream lost, retrying');
    this.source.onmessage = (e) => {
      let m;
      try {
        m = JSON.parse(e.data);
      } catch {
        return;
      }
      this.handle(m);
    };
  }

  handle(m) {
    if (m.class in this.events) this.events[m.class]++;
    if (m.class === 'POSE') {
      this.pose = m;
      if (m.source === 'scan') this.scanPoses++;
      const last = this.trajectory[this.trajectory.length - 1];
      if (!last || Math.hypot(last[0] - m.x, last[1] - m.y) > 0.02) this.trajectory.push([m.x, m.y]);
      if (this.trajectory.length > MAX_TRAJECTORY)
        this.trajectory.splice(0, this.trajectory.length - MAX_TRAJECTORY);
      $('live-pose').textContent = `pose x ${m.x.toFixed(2)} y ${m.y.toFixed(2)} theta ${
          ((m.theta * 180) / Math.PI).toFixed(1)} deg (${m.source}${m.converged ? ', converged' : ''})`;
      if ($('follow').checked) this.follow();
      this.maybeFetchVisible();
    } else if (m.class === 'STATUS') {
      this.status = m;
      showStatus(m);
    } else if (m.class === 'UI') {
      showDaemon(m.daemon, m.detail);
      if (m.daemon !== 'connected') {
        this.status = null;  // the last STATUS is stale now: no driver is shown as ok
        showStatus({drivers: []});
      }
    } else if (m.class === 'VERSION') {
      showDaemon('connected', `release ${m.release}, protocol ${m.proto_major}.${m.proto_minor}`);
    } else if (m.class === 'PARTICLES') {
      this.particles = m;
    } else if (m.class === 'GRID') {
      const image = new Image();
      image.onload = () => {
        this.grid = {msg: m, image: tintGrid(image)};
        this.host.requestRender();
      };
      image.src = `data:image/png;base64,${m.png}`;
    }
    this.host.requestRender();
  }

  // Keeps the pose in the middle half of the view.
  follow() {
    const v = this.host.view;
    const [sx, sy] = v.toScreen(this.pose.x, this.pose.y);
    if (sx < v.width / 4 || sx > (3 * v.width) / 4 || sy < v.height / 4 || sy > (3 * v.height) / 4)
      v.centreOn(this.pose.x, this.pose.y);
  }

  // The visible lines from the current estimate, at most twice a second, one request at a time.
  async maybeFetchVisible() {
    const now = performance.now();
    if (this.visibleBusy || now - this.visibleAt < 500 || !this.pose) return;
    this.visibleBusy = true;
    this.visibleAt = now;
    try {
      const r = await api.visible(this.pose.x.toFixed(3), this.pose.y.toFixed(3));
      this.visible = r.segments || [];
    } catch {
      this.visible = [];  // no map served, or the estimate is outside it: nothing to draw
    } finally {
      this.visibleBusy = false;
    }
  }

  draw(ctx, view, dpr, interacting) {
    if (this.renderer.draw(ctx, view, dpr, interacting)) this.host.requestRender();  // layer in progress
    view.apply(ctx, dpr);
    const px = 1 / view.scale;
    if (this.grid && $('show-grid').checked) {
      const {msg, image} = this.grid;
      ctx.save();
      ctx.translate(msg.pose.x, msg.pose.y);
      ctx.rotate(msg.pose.theta);
      // Pixel (col, row) covers robot-frame (OX + col*C .. , OY - row*C ..): x forward, rows going -y.
      ctx.transform(msg.cell, 0, 0, -msg.cell, msg.origin[0], msg.origin[1]);
      ctx.globalAlpha = 0.85;
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(image, 0, 0, msg.width, msg.height);
      ctx.restore();
    }
    if (this.visible.length) {
      ctx.beginPath();
      for (const s of this.visible) {
        ctx.moveTo(s[0], s[1]);
        ctx.lineTo(s[2], s[3]);
      }
      ctx.strokeStyle = '#f2a900';
      ctx.lineWidth = 3 * px;
      ctx.stroke();
    }
    const p = this.particles;
    if (p && $('show-particles').checked) {
      ctx.fillStyle = 'rgba(200,30,30,0.6)';
      const r = Math.max(1.2 * px, 0.05);
      for (let i = 0; i < p.x.length; i++) ctx.fillRect(p.x[i] - r, p.y[i] - r, 2 * r, 2 * r);
    }
    if (this.trajectory.length > 1) this.drawTrajectory(ctx, px);  // over the particles: always readable
    if (this.pose) this.drawPose(ctx, this.pose, px);
    if (this.poseDrag) {
      const [x, y] = this.poseDrag.start;
      const [ex, ey] = this.poseDrag.end;
      ctx.strokeStyle = '#8e24aa';
      ctx.lineWidth = 2 * px;
      ctx.beginPath();
      ctx.arc(x, y, 6 * px, 0, 2 * Math.PI);
      ctx.moveTo(x, y);
      ctx.lineTo(ex, ey);
      ctx.stroke();
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }

  // The path so far: a blue line on a white halo (it crosses walls, the grid and the particles), its start
  // marked by a ring. A step longer than JUMP_M is a correction of the estimate (a scan), not driven: dashed.
  drawTrajectory(ctx, px) {
    const t = this.trajectory;
    const driven = new Path2D(), jumps = new Path2D();
    driven.moveTo(t[0][0], t[0][1]);
    for (let k = 1; k < t.length; k++) {
      const [x0, y0] = t[k - 1], [x, y] = t[k];
      if (Math.hypot(x - x0, y - y0) > JUMP_M) {
        jumps.moveTo(x0, y0);
        jumps.lineTo(x, y);
        driven.moveTo(x, y);
      } else {
        driven.lineTo(x, y);
      }
    }
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    ctx.strokeStyle = 'rgba(255,255,255,0.9)';
    ctx.lineWidth = 6 * px;
    ctx.stroke(driven);
    ctx.strokeStyle = '#1565c0';
    ctx.lineWidth = 3 * px;
    ctx.stroke(driven);
    ctx.setLineDash([4 * px, 4 * px]);
    ctx.lineWidth = 1.5 * px;
    ctx.stroke(jumps);
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.arc(t[0][0], t[0][1], 5 * px, 0, 2 * Math.PI);
    ctx.fillStyle = '#fff';
    ctx.fill();
    ctx.lineWidth = 2 * px;
    ctx.stroke();
  }

  drawPose(ctx, m, px) {
    const cov = m.cov || [];
    const [a, b, d] = [cov[0], cov[1], cov[4]];
    if ([a, b, d].every(Number.isFinite)) {
      // 2-sigma ellipse of the x, y block: eigenvalues l1 >= l2, major axis at angle phi.
      const tr = (a + d) / 2;
      const det = Math.sqrt(Math.max(0, ((a - d) / 2) ** 2 + b * b));
      const l1 = Math.max(0, tr + det), l2 = Math.max(0, tr - det);
      const phi = 0.5 * Math.atan2(2 * b, a - d);
      ctx.beginPath();
      ctx.ellipse(m.x, m.y, 2 * Math.sqrt(l1), 2 * Math.sqrt(l2), phi, 0, 2 * Math.PI);
      ctx.fillStyle = 'rgba(21,101,192,0.15)';
      ctx.fill();
      ctx.strokeStyle = '#1565c0';
      ctx.lineWidth = 1.5 * px;
      ctx.stroke();
    }
    const s = Math.max(10 * px, 0.8);  // the marker: at least 10 px, at least robot-sized
    const c = Math.cos(m.theta), n = Math.sin(m.theta);
    ctx.beginPath();
    ctx.moveTo(m.x + c * 1.6 * s, m.y + n * 1.6 * s);
    ctx.lineTo(m.x - c * s - n * 0.8 * s, m.y - n * s + c * 0.8 * s);
    ctx.lineTo(m.x - c * 0.5 * s, m.y - n * 0.5 * s);
    ctx.lineTo(m.x - c * s + n * 0.8 * s, m.y - n * s - c * 0.8 * s);
    ctx.closePath();
    ctx.fillStyle = m.converged ? '#0d47a1' : '#e65100';
    ctx.fill();
  }
}

// The grid's grey levels (smoothed votes / max) as the alpha of one colour, so the map shows through where
// there are no votes.
function tintGrid(image) {
  const c = document.createElement('canvas');
  c.width = image.naturalWidth;
  c.height = image.naturalHeight;
  const g = c.getContext('2d');
  g.drawImage(image, 0, 0);
  const px = g.getImageData(0, 0, c.width, c.height);
  const d = px.data;
  for (let k = 0; k < d.length; k += 4) {
    const v = d[k];
    d[k] = 0;
    d[k + 1] = 150;
    d[k + 2] = 70;
    d[k + 3] = v;
  }
  g.putImageData(px, 0, 0);
  return c;
}
