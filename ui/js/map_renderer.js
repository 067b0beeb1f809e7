// Draws a map's walls fast enough for a city (Monaco: ~23k polygons, ~250k points) at 30+ frames per second:
// the shapes are built once per map version into Path2D objects in map coordinates, bucketed by a spatial
// grid so a zoomed-in view strokes only the buckets it sees, and drawn with one setTransform per frame.
// Zoomed out, each bucket is stroked from a simplified copy (vertices closer than about a pixel to the last
// kept one dropped; levels of 2^k metres, built on first use), so a whole city costs what the screen shows.
// A full rendering of a city view still takes longer than a frame, so a view change is rendered into a back
// layer a few buckets per frame (a time budget per frame, the raster forced inside it) while the last
// complete layer is drawn scaled and shifted; the back layer replaces it once complete. A changed map is
// rendered at once, so an edit shows in the very next frame.
const GRID = 48;         // buckets per side of the map's extent
const LOD_PIXELS = 0.7;  // the simplification tolerance, in screen pixels
const SLICE_MS = 8;      // the map layer's share of a frame while a view is rendered progressively

function simplifiedPath(polys, tol) {
  const path = new Path2D();
  for (const pts of polys) {
    let [lx, ly] = pts[0];
    path.moveTo(lx, ly);
    let kept = 1;
    for (let k = 1; k < pts.length; k++) {
      const [x, y] = pts[k];
      if (Math.abs(x - lx) < tol && Math.abs(y - ly) < tol) continue;
      path.lineTo(x, y);
      lx = x;
      ly = y;
      kept++;
    }
    if (kept === 1) path.lineTo(lx + tol * 0.5, ly);  // smaller than a pixel: a dot
    path.closePath();
  }
  return path;
}

export class MapRenderer {
  constructor(model) {
    this.model = model;
    this.builtVersion = -1;
    this.buckets = [];
    this.layer = document.createElement('canvas');  // the last complete rendering, of layerView
    this.layerView = null;
    this.layerVersion = -1;
    this.back = document.createElement('canvas');  // the rendering in progress, of job.view
    this.job = null;  // {view, dpr, cells, next, drawn, ctx}: what is left of the rendering in progress
    // Measured rendering speed (map points per ms, raster included) per level of detail and fill, which
    // sizes the next slice; a level not measured yet gets the slowest speed seen (or a first guess).
    this.pointsPerMs = new Map();
    this.lastDrawnPolygons = 0;  // polygons in the buckets stroked by the last full rendering, for tests
    this.style = {stroke: '#1f4f8a', fill: 'rgba(31,79,138,0.10)', segment: '#7a2d9c', width: 1.4};
  }

  build() {
    const {polygons, segments} = this.model.map;
    const box = this.model.bounds() || {minX: 0, minY: 0, maxX: 1, maxY: 1};
    const w = Math.max(box.maxX - box.minX, 1e-6) / GRID;
    const h = Math.max(box.maxY - box.minY, 1e-6) / GRID;
    const cells = new Map();
    const cellOf = (x, y) => {
      const i = Math.min(GRID - 1, Math.max(0, Math.floor((x - box.minX) / w)));
      const j = Math.min(GRID - 1, Math.max(0, Math.floor((y - box.minY) / h)));
      const key = j * GRID + i;
      let c = cells.get(key);
      if (!c) {
        c = {
          path: new Path2D(),
          segs: new Path2D(),
          rings: [],
          lod: new Map(),
          minX: Infinity,
          minY: Infinity,
          maxX: -Infinity,
          maxY: -Infinity,
          polygons: 0,
          segments: 0,
          points: 0
        };
        cells.set(key, c);
      }
      return c;
    };
    const grow = (c, x, y) => {
      if (x < c.minX) c.minX = x;
      if (x > c.maxX) c.maxX = x;
      if (y < c.minY) c.minY = y;
      if (y > c.maxY) c.maxY = y;
    };
    for (const p of polygons) {
      const pts = p.points;
      if (!pts.length) continue;
      const c = cellOf(pts[0][0], pts[0][1]);
      c.path.moveTo(pts[0][0], pts[0][1]);
      for (let k = 1; k < pts.length; k++) c.path.lineTo(pts[k][0], pts[k][1]);
      c.path.closePath();
      c.rings.push(pts);
      for (const q of pts) grow(c, q[0], q[1]);
      c.polygons++;
      c.points += pts.length;
    }
    for (const s of segments) {
      const c = cellOf((s[0] + s[2]) / 2, (s[1] + s[3]) / 2);
      c.segs.moveTo(s[0], s[1]);
      c.segs.lineTo(s[2], s[3]);
      grow(c, s[0], s[1]);
      grow(c, s[2], s[3]);
      c.segments++;
      c.points += 2;
    }
    this.buckets = [...cells.values()];
    this.builtVersion = this.model.version;
  }

  // Renders the whole map for `view` into the layer at once (the expensive path: a changed map, tests).
  renderLayer(view, dpr) {
    this.startJob(view, dpr);
    this.runJob(Infinity);
  }

  // Starts rendering `view` into the back layer: clears it and lists the buckets the view sees.
  startJob(view, dpr) {
    if (this.builtVersion !== this.model.version) this.build();
    const W = Math.round(view.width * dpr);
    const H = Math.round(view.height * dpr);
    if (this.back.width !== W || this.back.height !== H) {
      this.back.width = W;
      this.back.height = H;
    }
    const ctx = this.back.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, W, H);
    const vb = view.visibleBox();
    const cells = this.buckets.filter(
        (c) => !(c.maxX < vb.minX || c.minX > vb.maxX || c.maxY < vb.minY || c.minY > vb.maxY));
    // Walls first, then the segments over all of them (two passes, as one list).
    const steps = [
      ...cells.filter((c) => c.polygons).map((c) => ({c, walls: true})),
      ...cells.filter((c) => c.segments).map((c) => ({c, walls: false}))
    ];
    this.job = {view: view.copy(), dpr, version: this.model.version, steps, next: 0, drawn: 0, ctx};
  }

  // Strokes the job's next buckets for about `budgetMs` (estimated from the measured speed, the raster
  // forced so the cost falls inside the budget); swaps the back layer in when the job is complete.
  runJob(budgetMs) {
    const job = this.job;
    const {ctx, view} = job;
    const t0 = performance.now();
    const fill = view.scale > 1;  // filling a whole city costs more than it shows
    const level = Math.floor(Math.log2(LOD_PIXELS / view.scale));
    const tol = level >= -3 ? 2 ** level : 0;  // full detail below 1/8 m
    const speedKey = `${tol}${fill ? 'f' : ''}`;
    const speed = this.pointsPerMs.get(speedKey) ?? Math.min(1000, ...this.pointsPerMs.values());
    const quota = budgetMs === Infinity ? Infinity : Math.max(1, speed * budgetMs);
    job.view.apply(ctx, job.dpr);
    ctx.lineWidth = this.style.width / view.scale;
    ctx.lineJoin = 'round';
    ctx.fillStyle = this.style.fill;
    let points = 0;
    // The raster comes at the flush below; the JS side (recording, a simplified level built on first use) is
    // timed as it goes and may use at most half the budget.
    const jsDeadline = t0 + budgetMs / 2;
    while (job.next < job.steps.length && points < quota && performance.now() < jsDeadline) {
      const {c, walls} = job.steps[job.next++];
      points += c.points;
      if (!walls) {
        ctx.strokeStyle = this.style.segment;
        ctx.stroke(c.segs);
        continue;
      }
      let path = c.path;
      if (tol > 0) {
        path = c.lod.get(tol);
        if (!path) c.lod.set(tol, (path = simplifiedPath(c.rings, tol)));
      }
      ctx.strokeStyle = this.style.stroke;
      if (fill) ctx.fill(path, 'evenodd');
      ctx.stroke(path);
      job.drawn += c.polygons;
    }
    ctx.getImageData(0, 0, 1, 1);  // the raster now, not in some later frame
    const ms = performance.now() - t0;
    if (points > 2000 && ms > 0.5) this.pointsPerMs.set(speedKey, points / ms);
    if (job.next < job.steps.length) return;
    [this.layer, this.back] = [this.back, this.layer];
    this.layerView = job.view;
    this.layerVersion = job.version;
    this.lastDrawnPolygons = job.drawn;
    this.job = null;
  }

  // Draws the map into ctx (device pixels, identity transform). `interacting`: the view is being dragged
  // or zoomed, so the last layer stands in while it fits. Returns true while a rendering is in progress
  // (the caller asks for another frame).
  draw(ctx, view, dpr, interacting) {
    if (this.layerVersion !== this.model.version || (this.job && this.job.version !== this.model.version))
      this.renderLayer(view, dpr);  // the map changed: its new state at once
    else if (!this.job && !view.equals(this.layerView) && !(interacting && this.layerFits(view)))
      this.startJob(view, dpr);
    else if (this.job && !interacting && view.equals(this.layerView))
      this.job = null;  // back where the layer was rendered
    else if (this.job && !interacting && !view.equals(this.job.view))
      this.startJob(view, dpr);  // the view settled elsewhere: render that one
    if (this.job) this.runJob(SLICE_MS);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (view.equals(this.layerView)) {
      ctx.drawImage(this.layer, 0, 0);
    } else {
      // The layer was rendered for layerView: map it to the current view (scale and shift only).
      const {k, ox, oy} = this.layerPlacement(view);
      ctx.drawImage(this.layer, ox * dpr, oy * dpr, this.layer.width * k, this.layer.height * k);
    }
    return this.job !== null;
  }

  // Where the last layer lands in `view` (CSS pixels) and at what scale.
  layerPlacement(view) {
    const lv = this.layerView;
    const [ox, oy] = view.toScreen(lv.cx - lv.width / 2 / lv.scale, lv.cy + lv.height / 2 / lv.scale);
    return {k: view.scale / lv.scale, ox, oy};
  }

  // The last layer may stand in during a drag while it covers most of the view and is not blurred by more
  // than 2x zoom; past that one full rendering brings the edges and the detail back.
  layerFits(view) {
    const lv = this.layerView;
    if (!lv || lv.width !== view.width || lv.height !== view.height) return false;
    const {k, ox, oy} = this.layerPlacement(view);
    if (k > 2 || k < 0.5) return false;
    const w = Math.max(0, Math.min(view.width, ox + view.width * k) - Math.max(0, ox));
    const h = Math.max(0, Math.min(view.height, oy + view.height * k) - Math.max(0, oy));
    return (w * h) / (view.width * view.height) > 0.75;
  }
}
