// The map editor: tools (select/move, pan, segment, polygon, split, delete, reference point), snapping,
// undo/redo, the selection's coordinate field, the background image and the server round trips (save,
// import) with errors shown in the panel and at the element the server names.
import {api} from './api.js';
import {Background} from './background.js';
import {CanvasHost} from './canvas_host.js';
import {hitEdge, hitShape, hitVertex, segmentPoints, shapeBounds} from './editor_hits.js';
import {clearError, errorText, showError} from './errors.js';
import {MapRenderer} from './map_renderer.js';
import {snapPoint} from './snapping.js';
import {drawScaleBar} from './view.js';

const $ = (id) => document.getElementById(id);
const TOL_PX = 7;
// Map files keep millimetres: new points are rounded to them, and the coordinate field shows them.
const mm = (v) => (Number.isFinite(v) ? +v.toFixed(3) : v);

export class Editor {
  constructor(model) {
    this.model = model;
    this.renderer = new MapRenderer(model);
    this.background = new Background(() => this.backgroundChanged());
    this.host = new CanvasHost(
        $('editor-canvas'), (ctx, view, dpr, interacting) => this.draw(ctx, view, dpr, interacting));
    this.host.panAllowed = () => this.tool === 'pan';
    this.host.onCursor = (p) => this.cursorMoved(p);
    this.host.onFirstSize = () => this.fit();
    this.tool = 'select';
    this.selection = null;     // {kind, index, vertex?}
    this.errorElement = null;  // {kind, index} the server refused
    this.chain = [];           // points of the segment / polygon being drawn
    this.cursor = null;        // snapped cursor, map metres
    this.drag = null;          // {mode: 'move'|'vertex', start, current}
    this.pickRef = -1;         // reference point whose map coordinates the next click gives
    this.readOnly = false;
    model.onChange(() => this.modelChanged());
    this.bindUi();
    this.setTool('select');
  }

  get view() {
    return this.host.view;
  }

  bindUi() {
    document.querySelectorAll('#tools button')
        .forEach((b) => b.addEventListener('click', () => this.setTool(b.dataset.tool)));
    $('undo').addEventListener('click', () => this.model.undo());
    $('redo').addEventListener('click', () => this.model.redo());
    $('save').addEventListener('click', () => this.save());
    $('fit').addEventListener('click', () => this.fit());
    $('import-file')
        .addEventListener(
            'change',
            (e) =>
                e.target.files[0] && this.importFile(e.target.files[0]).finally(() => (e.target.value = '')));
    $('coords-apply').addEventListener('click', () => this.applyCoords());
    $('bg-file').addEventListener(
        'change',
        (e) => e.target.files[0] &&
            this.background.load(e.target.files[0], this.view).then(() => this.setTool('reference')));
    $('bg-opacity').addEventListener('input', (e) => {
      this.background.opacity = +e.target.value;
      this.host.requestRender();
    });
    $('bg-clear-refs').addEventListener('click', () => this.background.clearRefs());
    const c = this.host.canvas;
    c.addEventListener('pointerdown', (e) => this.pointerDown(e));
    c.addEventListener('pointermove', (e) => this.pointerMove(e));
    c.addEventListener('pointerup', (e) => this.pointerUp(e));
    c.addEventListener('dblclick', () => this.tool === 'polygon' && this.closePolygon());
    window.addEventListener('keydown', (e) => this.keyDown(e));
    window.addEventListener('keyup', (e) => {
      if (e.code === 'Space') this.host.spaceHeld = false;
    });
  }

  setTool(tool) {
    this.tool = tool;
    this.chain = [];
    this.pickRef = -1;
    document.querySelectorAll('#tools button')
        .forEach((b) => b.classList.toggle('active', b.dataset.tool === tool));
    this.host.canvas.style.cursor = tool === 'pan' ? 'grab' : tool === 'select' ? 'default' : 'crosshair';
    this.host.requestRender();
  }

  fit() {
    const b = this.model.bounds();
    if (b)
      this.view.fit(b);
    else
      this.view.fit({minX: -50, minY: -50, maxX: 50, maxY: 50});
    this.host.requestRender();
  }

  // ---- pointer and keys ----
  mapPoint(e) {
    const [sx, sy] = this.host.eventPoint(e);
    return this.view.toMap(sx, sy);
  }

  snapped(x, y, exclude = null) {
    const p = !$('snap').checked ?
        {x, y, snapped: null} :
        snapPoint(
            this.model, this.view, x, y,
            {vertices: true, rightAngle: $('snap-right').checked, chain: this.chain, exclude});
    if (p.snapped === 'vertex' || p.snapped === 'endpoint') return p;  // exactly the existing point
    return {...p, x: mm(p.x), y: mm(p.y)};
  }

  cursorMoved([x, y]) {
    $('cursor-xy').textContent = `x ${x.toFixed(2)} m, y ${y.toFixed(2)} m`;
  }

  pointerDown(e) {
    if (e.button !== 0) return;
    this.host.canvas.focus();
    const [x, y] = this.mapPoint(e);
    const tol = TOL_PX / this.view.scale;
    if (this.pickRef >= 0) {
      const p = this.snapped(x, y);
      this.background.setRefMap(this.pickRef, p.x, p.y);
      this.pickRef = -1;
      return;
    }
    if (this.tool === 'select') {
      const v = hitVertex(this.model, this.selection, x, y, tol);
      if (v) {
        this.selection = {...this.selection, vertex: v.vertex};
        this.drag = {mode: 'vertex', start: [x, y], current: [x, y]};
      } else {
        const hit = hitShape(this.model, x, y, tol);
        this.selection = hit;
        this.drag = hit ? {mode: 'move', start: [x, y], current: [x, y]} : null;
      }
      if (this.drag) this.host.canvas.setPointerCapture(e.pointerId);
      this.selectionChanged();
    } else if (this.tool === 'segment') {
      const p = this.snapped(x, y);
      if (!this.chain.length)
        this.chain = [[p.x, p.y]];
      else {
        const [a] = this.chain;
        if (a[0] !== p.x || a[1] !== p.y) this.commit(() => this.model.addSegment([a[0], a[1], p.x, p.y]));
        this.chain = [];
      }
    } else if (this.tool === 'polygon') {
      const p = this.snapped(x, y);
      const first = this.chain[0];
      if (first && this.chain.length >= 3 && Math.hypot(first[0] - p.x, first[1] - p.y) < tol)
        this.closePolygon();
      else
        this.chain.push([p.x, p.y]);
    } else if (this.tool === 'split') {
      const h = hitEdge(this.model, x, y, tol);
      if (h) this.split(h);
    } else if (this.tool === 'delete') {
      const h = hitShape(this.model, x, y, tol);
      if (h) this.commit(() => this.model.remove(h.kind, h.index));
    } else if (this.tool === 'reference') {
      if (!this.background.image) return showError('Reference point: load a background image first');
      if (!this.background.contains(x, y)) return showError('Reference point: click on the background image');
      const [u, v] = this.background.mapToImage(x, y);
      this.background.addRef(u, v);
    }
    this.host.requestRender();
  }

  pointerMove(e) {
    const [x, y] = this.mapPoint(e);
    if (this.drag) {
      const p = this.drag.mode === 'vertex' ? this.snapped(x, y, this.selection) : {x, y};
      this.drag.current = [p.x, p.y];
    }
    this.cursor =
        this.tool === 'segment' || this.tool === 'polygon' || this.pickRef >= 0 ? this.snapped(x, y) : {x, y};
    this.host.requestRender();
  }

  pointerUp() {
    const d = this.drag;
    this.drag = null;
    if (!d || !this.selection) return;
    const dx = d.current[0] - d.start[0];
    const dy = d.current[1] - d.start[1];
    if (dx === 0 && dy === 0) return;
    const next = this.movedShape(d);
    const {kind, index} = this.selection;
    this.commit(
        () =>
            (kind === 'polygons' ? this.model.setPolygon(index, next) : this.model.setSegment(index, next)));
  }

  // The selected shape as the drag would leave it.
  movedShape(d) {
    const {kind, index, vertex} = this.selection;
    const dx = d.current[0] - d.start[0];
    const dy = d.current[1] - d.start[1];
    const pts =
        kind === 'polygons' ? this.model.polygons[index].points : segmentPoints(this.model.segments[index]);
    const moved = pts.map(
        (q, k) =>
            (d.mode === 'move' ? [q[0] + dx, q[1] + dy] :
                 k === vertex  ? [d.current[0], d.current[1]] :
                                 [q[0], q[1]]));
    if (kind === 'polygons') return {...this.model.polygons[index], points: moved};
    return [moved[0][0], moved[0][1], moved[1][0], moved[1][1]];
  }

  keyDown(e) {
    if ($('editor').hidden) return;
    const inField = /INPUT|TEXTAREA|SELECT/.test(document.activeElement?.tagName || '');
    if (inField) return;
    const ctrl = e.ctrlKey || e.metaKey;
    if (ctrl && e.key.toLowerCase() === 'z' && !e.shiftKey) {
      e.preventDefault();
      this.model.undo();
    } else if (ctrl && (e.key.toLowerCase() === 'y' || (e.key.toLowerCase() === 'z' && e.shiftKey))) {
      e.preventDefault();
      this.model.redo();
    } else if (e.code === 'Space') {
      this.host.spaceHeld = true;
      e.preventDefault();
    } else if (e.key === 'Escape') {
      this.chain = [];
      this.pickRef = -1;
      this.host.requestRender();
    } else if (e.key === 'Enter' && this.tool === 'polygon') {
      this.closePolygon();
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      this.deleteSelection();
    } else if (!ctrl) {
      const tool = {s: 'select', p: 'pan', l: 'segment', g: 'polygon', x: 'split'}[e.key.toLowerCase()];
      if (tool) this.setTool(tool);
    }
  }

  // ---- edits ----
  commit(edit) {
    clearError();
    this.errorElement = null;
    edit();
  }

  closePolygon() {
    if (this.chain.length < 3)
      return showError(`Polygon: ${this.chain.length} points; a polygon needs at least 3`);
    const points = this.chain;
    this.chain = [];
    this.commit(() => this.model.addPolygon({points}));
    this.selection = {kind: 'polygons', index: this.model.polygons.length - 1};
    this.selectionChanged();
  }

  split(h) {
    if (h.kind === 'segments')
      this.commit(() => this.model.splitSegment(h.index, h.x, h.y));
    else {
      const p = this.model.polygons[h.index];
      const points = p.points.slice();
      points.splice(h.edge + 1, 0, [h.x, h.y]);
      this.commit(() => this.model.setPolygon(h.index, {...p, points}));
    }
  }

  // Delete: the selected vertex of a polygon (the server judges what is left), else the selected shape.
  deleteSelection() {
    const s = this.selection;
    if (!s) return;
    if (s.kind === 'polygons' && s.vertex !== undefined) {
      const p = this.model.polygons[s.index];
      const points = p.points.filter((_, k) => k !== s.vertex);
      this.commit(() => this.model.setPolygon(s.index, {...p, points}));
      this.selection = {kind: s.kind, index: s.index};
    } else {
      this.commit(() => this.model.remove(s.kind, s.index));
      this.selection = null;
    }
    this.selectionChanged();
  }

  applyCoords() {
    const s = this.selection;
    if (!s) return showError('Points: select a shape first');
    const lines = $('coords').value.split('\n').map((l) => l.trim()).filter(Boolean);
    const points = [];
    for (const [n, line] of lines.entries()) {
      const parts = line.split(/[\s,;]+/);
      const nums = parts.map(Number);
      if (parts.length !== 2 || parts.some((t, k) => Number.isNaN(nums[k]) && t.toLowerCase() !== 'nan')) {
        return showError(`Points, line ${n + 1}: "${line}" is not two numbers "x y"`);
      }
      points.push(nums);
    }
    if (s.kind === 'segments') {
      if (points.length !== 2) return showError(`Points: a segment has 2 points, got ${points.length}`);
      this.commit(() => this.model.setSegment(s.index, [...points[0], ...points[1]]));
    } else {
      this.commit(() => this.model.setPolygon(s.index, {...this.model.polygons[s.index], points}));
    }
  }

  // ---- server ----
  async save() {
    try {
      const r = await api.putMap(this.model.toText());
      if (this.onSaved) this.onSaved();
      clearError();
      this.errorElement = null;
      $('editor-message').textContent =
          `saved: ${r.polygons} polygons, ${r.segments} segments${r.warning ? ` (${r.warning})` : ''}`;
      this.host.requestRender();
      return r;
    } catch (e) {
      this.showServerError(e, 'Save refused');
      return null;
    }
  }

  async importFile(file) {
    $('import-summary').textContent = `importing ${file.name}...`;
    try {
      const r = await api.importFile(await file.arrayBuffer());
      clearError();
      this.selection = null;
      this.model.replace(r.map);
      this.fit();
      const c = r.counts;
      $('import-summary').textContent = `imported ${file.name}: ${c.buildings} buildings, ${c.rings} rings, ${
          c.segments} segments; skipped ${c.skipped_outside_bbox} outside the bbox, ${
          c.skipped_unsupported} unsupported, ${c.skipped_invalid} invalid (not saved yet)`;
      this.lastImport = r.counts;
      return r.counts;
    } catch (e) {
      $('import-summary').textContent = '';
      this.showServerError(e, `Import of ${file.name} refused`);
      return null;
    }
  }

  // The message in the panel, and the element it names selected, highlighted and centred.
  showServerError(e, what) {
    showError(errorText(e, what));
    const m = /^(polygons|segments)\[(\d+)\]/.exec((e.body && e.body.element) || '');
    if (m && this.model[m[1]][+m[2]]) {
      this.errorElement = {kind: m[1], index: +m[2]};
      this.selection = {...this.errorElement};
      this.selectionChanged();
      const b = shapeBounds(this.model, this.errorElement);
      if (b) {
        this.view.centreOn((b.minX + b.maxX) / 2, (b.minY + b.maxY) / 2);
        const size = Math.max(b.maxX - b.minX, b.maxY - b.minY, 1);
        this.view.scale = Math.min(this.view.width, this.view.height) / (size * 3);
      }
    }
    this.host.requestRender();
  }

  // ---- state shown beside the canvas ----
  modelChanged() {
    const s = this.selection;
    if (s && !this.model[s.kind][s.index]) this.selection = null;
    if (this.errorElement && !this.model[this.errorElement.kind][this.errorElement.index])
      this.errorElement = null;
    $('undo').disabled = !this.model.undoStack.length;
    $('redo').disabled = !this.model.redoStack.length;
    $('map-summary').textContent = `${this.model.polygons.length} polygons, ${
        this.model.segments.length} segments${this.model.undoStack.length ? ' (edited)' : ''}`;
    this.selectionChanged();
    this.host.requestRender();
  }

  selectionChanged() {
    const s = this.selection;
    if (!s) {
      $('selection-info').textContent = 'nothing selected';
      $('coords').value = '';
      return;
    }
    const pts = s.kind === 'polygons' ? this.model.polygons[s.index].points :
                                        segmentPoints(this.model.segments[s.index]);
    const id = s.kind === 'polygons' && this.model.polygons[s.index].id ?
        ` (${this.model.polygons[s.index].id})` :
        '';
    $('selection-info').textContent = `${s.kind}[${s.index}]${id}: ${pts.length} points${
        s.vertex !== undefined ? `, vertex ${s.vertex}` : ''}`;
    $('coords').value = pts.map((q) => `${mm(q[0])} ${mm(q[1])}`).join('\n');
  }

  backgroundChanged() {
    const list = $('ref-list');
    list.textContent = '';
    this.background.refs.forEach((r, i) => {
      const li = document.createElement('li');
      li.dataset.testid = `ref-${i}`;
      li.innerHTML = `px ${r.u.toFixed(0)},${r.v.toFixed(0)} &rarr; x <input data-testid="ref-x-${
          i}"> y <input data-testid="ref-y-${i}"> <button data-testid="ref-pick-${
          i}" title="click the point on the map">pick</button> <button data-testid="ref-del-${
          i}">&times;</button>`;
      const [xi, yi, pick, del] = li.querySelectorAll('input, button');
      if (Number.isFinite(r.x)) xi.value = r.x;
      if (Number.isFinite(r.y)) yi.value = r.y;
      const set = () => {
        if (xi.value.trim() === '' || yi.value.trim() === '') return;
        const x = Number(xi.value), y = Number(yi.value);
        if (!Number.isFinite(x) || !Number.isFinite(y))
          return showError(`Reference point ${i + 1}: map coordinates must be numbers`);
        this.background.setRefMap(i, x, y);
      };
      xi.addEventListener('change', set);
      yi.addEventListener('change', set);
      pick.addEventListener('click', () => (this.pickRef = i));
      del.addEventListener('click', () => this.background.removeRef(i));
      list.appendChild(li);
    });
    const f = this.background.fit;
    $('bg-fit-info').textContent = !this.background.image ?
        '' :
        f ?
        `placed by ${f.points} points: ${f.metresPerPixel.toPrecision(4)} m/px, rms ${f.rms.toFixed(3)} m` :
        'place it by 2 or more reference points';
    this.host.requestRender();
  }

  // ---- drawing ----
  draw(ctx, view, dpr, interacting) {
    this.background.draw(ctx, view, dpr);
    if (this.renderer.draw(ctx, view, dpr, interacting)) this.host.requestRender();  // layer in progress
    view.apply(ctx, dpr);
    const px = 1 / view.scale;
    const strokeShape = (sel, color, width) => {
      const pts = sel.kind === 'polygons' ? this.model.polygons[sel.index].points :
                                            segmentPoints(this.model.segments[sel.index]);
      ctx.beginPath();
      pts.forEach((q, k) => (k ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
      if (sel.kind === 'polygons') ctx.closePath();
      ctx.strokeStyle = color;
      ctx.lineWidth = width * px;
      ctx.stroke();
      return pts;
    };
    if (this.selection) {
      const pts = strokeShape(this.selection, '#ff8c00', 3);
      ctx.fillStyle = '#ff8c00';
      pts.forEach((q, k) => {
        const r = (k === this.selection.vertex ? 5 : 3) * px;
        ctx.fillRect(q[0] - r, q[1] - r, 2 * r, 2 * r);
      });
      if (this.drag) {
        const moved = this.movedShape(this.drag);
        const mpts = this.selection.kind === 'polygons' ? moved.points : segmentPoints(moved);
        ctx.beginPath();
        mpts.forEach((q, k) => (k ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
        if (this.selection.kind === 'polygons') ctx.closePath();
        ctx.setLineDash([6 * px, 4 * px]);
        ctx.strokeStyle = '#d2451e';
        ctx.lineWidth = 2 * px;
        ctx.stroke();
        ctx.setLineDash([]);
      }
    }
    if (this.errorElement)
      strokeShape(this.errorElement, '#e01b1b', 4);  // over the selection: the reason it is selected
    if (this.chain.length) {
      ctx.beginPath();
      this.chain.forEach((q, k) => (k ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
      if (this.cursor) ctx.lineTo(this.cursor.x, this.cursor.y);
      ctx.strokeStyle = '#0a9d58';
      ctx.lineWidth = 2 * px;
      ctx.stroke();
      ctx.fillStyle = '#0a9d58';
      for (const q of this.chain) ctx.fillRect(q[0] - 3 * px, q[1] - 3 * px, 6 * px, 6 * px);
    }
    if (this.cursor && this.cursor.snapped &&
        (this.chain.length || this.tool === 'segment' || this.tool === 'polygon')) {
      ctx.beginPath();
      ctx.arc(this.cursor.x, this.cursor.y, 6 * px, 0, 2 * Math.PI);
      ctx.strokeStyle = '#0a9d58';
      ctx.lineWidth = 1.5 * px;
      ctx.stroke();
    }
    if (this.background.image) {
      this.background.refs.forEach((r, i) => {
        const [x, y] = this.background.imageToMap(r.u, r.v);
        ctx.strokeStyle = '#c2185b';
        ctx.lineWidth = 2 * px;
        ctx.beginPath();
        ctx.moveTo(x - 8 * px, y);
        ctx.lineTo(x + 8 * px, y);
        ctx.moveTo(x, y - 8 * px);
        ctx.lineTo(x, y + 8 * px);
        ctx.stroke();
        ctx.save();
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        const [sx, sy] = view.toScreen(x, y);
        ctx.fillStyle = '#c2185b';
        ctx.font = `${12 * dpr}px system-ui`;
        ctx.fillText(String(i + 1), (sx + 6) * dpr, (sy - 6) * dpr);
        ctx.restore();
      });
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    drawScaleBar($('scale-bar'), view.scale);
  }
}
