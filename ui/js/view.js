// The map <-> screen transform of one canvas: map metres (x east, y north) to CSS pixels (y down).
// screen = ((x - cx) * scale + w/2, (cy - y) * scale + h/2).
export class View {
  constructor() {
    this.cx = 0;
    this.cy = 0;
    this.scale = 1;  // CSS pixels per metre
    this.width = 1;
    this.height = 1;
  }

  resize(width, height) {
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
  }

  toScreen(x, y) {
    return [(x - this.cx) * this.scale + this.width / 2, (this.cy - y) * this.scale + this.height / 2];
  }

  toMap(sx, sy) {
    return [(sx - this.width / 2) / this.scale + this.cx, this.cy - (sy - this.height / 2) / this.scale];
  }

  panPixels(dx, dy) {
    this.cx -= dx / this.scale;
    this.cy += dy / this.scale;
  }

  // Zooms by `factor` keeping the map point under the screen point (sx, sy) fixed.
  zoomAt(sx, sy, factor) {
    const [mx, my] = this.toMap(sx, sy);
    this.scale = Math.min(2000, Math.max(1e-4, this.scale * factor));
    const [nx, ny] = this.toMap(sx, sy);
    this.cx += mx - nx;
    this.cy += my - ny;
  }

  fit(box, margin = 0.06) {
    if (!box || !(box.maxX >= box.minX)) return;
    const w = Math.max(box.maxX - box.minX, 1);
    const h = Math.max(box.maxY - box.minY, 1);
    this.cx = (box.minX + box.maxX) / 2;
    this.cy = (box.minY + box.maxY) / 2;
    this.scale = Math.min(this.width / w, this.height / h) * (1 - 2 * margin);
  }

  centreOn(x, y) {
    this.cx = x;
    this.cy = y;
  }

  // The canvas transform for drawing in map coordinates (device pixels = CSS pixels * dpr).
  apply(ctx, dpr) {
    const s = this.scale * dpr;
    ctx.setTransform(
        s, 0, 0, -s, (this.width / 2 - this.cx * this.scale) * dpr,
        (this.height / 2 + this.cy * this.scale) * dpr);
  }

  visibleBox() {
    const [x0, y0] = this.toMap(0, this.height);
    const [x1, y1] = this.toMap(this.width, 0);
    return {minX: x0, minY: y0, maxX: x1, maxY: y1};
  }

  copy() {
    const v = new View();
    Object.assign(v, this);
    return v;
  }

  equals(o) {
    return o && o.cx === this.cx && o.cy === this.cy && o.scale === this.scale && o.width === this.width &&
        o.height === this.height;
  }
}

// Draws a scale bar (a round length of about 100 px) into a small canvas.
export function drawScaleBar(canvas, scale) {
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const target = 100 / scale;
  const p = Math.pow(10, Math.floor(Math.log10(target)));
  const len = [1, 2, 5, 10].map((k) => k * p).filter((l) => l <= target).pop() || p;
  const px = len * scale;
  ctx.strokeStyle = '#222';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(4, 16);
  ctx.lineTo(4 + px, 16);
  ctx.moveTo(4, 11);
  ctx.lineTo(4, 20);
  ctx.moveTo(4 + px, 11);
  ctx.lineTo(4 + px, 20);
  ctx.stroke();
  ctx.fillStyle = '#222';
  ctx.font = '11px system-ui';
  ctx.fillText(len >= 1000 ? `${len / 1000} km` : `${+ len.toPrecision(3)} m`, 8 + px, 19);
}
