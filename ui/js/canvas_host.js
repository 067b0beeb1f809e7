// One map canvas: its View, device-pixel sizing, a render loop driven by requestAnimationFrame (a frame only
// when something changed), wheel zoom about the cursor and panning with the middle button, with space held,
// or whenever `panAllowed()` says the current tool pans. While a drag or a wheel burst is going on the
// frame is marked `interacting`, so expensive layers may reuse their last bitmap.
import {View} from './view.js';

export class CanvasHost {
  constructor(canvas, draw) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.view = new View();
    this.draw = draw;
    this.dpr = window.devicePixelRatio || 1;
    this.pending = false;
    this.dragging = null;  // {x, y} while panning
    this.wheelUntil = 0;
    this.spaceHeld = false;
    this.panAllowed = () => false;
    this.onCursor = () => {};
    this.frameTimes = [];  // ms spent in draw() for the last frames, for tests and the HUD
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
    canvas.addEventListener('wheel', (e) => this.wheel(e), {passive: false});
    canvas.addEventListener('pointerdown', (e) => this.panStart(e));
    canvas.addEventListener('pointermove', (e) => this.panMove(e));
    canvas.addEventListener('pointerup', (e) => this.panEnd(e));
    canvas.addEventListener('pointercancel', (e) => this.panEnd(e));
    canvas.addEventListener('auxclick', (e) => e.preventDefault());
  }

  get interacting() {
    return this.dragging !== null || performance.now() < this.wheelUntil;
  }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    if (r.width < 1 || r.height < 1) return;
    this.dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(r.width * this.dpr);
    this.canvas.height = Math.round(r.height * this.dpr);
    const first = this.view.width <= 1;
    this.view.resize(r.width, r.height);
    if (first && this.onFirstSize) this.onFirstSize();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => this.frame());
  }

  frame() {
    this.pending = false;
    const t0 = performance.now();
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.draw(ctx, this.view, this.dpr, this.interacting);
    this.frameTimes.push(performance.now() - t0);
    if (this.frameTimes.length > 240) this.frameTimes.shift();
    if (!this.interacting && this.wasInteracting)
      this.requestRender();  // the full-quality frame after a drag
    this.wasInteracting = this.interacting;
  }

  eventPoint(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  wheel(e) {
    e.preventDefault();
    const [sx, sy] = this.eventPoint(e);
    const step = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    this.view.zoomAt(sx, sy, Math.exp(-step * 0.0015));
    this.wheelUntil = performance.now() + 150;
    setTimeout(() => this.requestRender(), 170);
    this.requestRender();
  }

  // Returns true when this press starts a pan (the tools then ignore it).
  panStart(e) {
    if (!(e.button === 1 || (e.button === 0 && (this.spaceHeld || this.panAllowed())))) return false;
    e.preventDefault();
    e.stopImmediatePropagation();
    this.canvas.setPointerCapture(e.pointerId);
    this.dragging = this.eventPoint(e);
    return true;
  }

  panMove(e) {
    const p = this.eventPoint(e);
    this.onCursor(this.view.toMap(p[0], p[1]));
    if (!this.dragging) return;
    e.stopImmediatePropagation();
    this.view.panPixels(p[0] - this.dragging[0], p[1] - this.dragging[1]);
    this.dragging = p;
    this.requestRender();
  }

  panEnd(e) {
    if (!this.dragging) return;
    e.stopImmediatePropagation();
    this.dragging = null;
    this.requestRender();
  }
}
