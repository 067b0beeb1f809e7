// The edited map (map v1 as JSON: segments [[x1,y1,x2,y2]], polygons [{points, height?, id?}]) and its
// undo/redo history. Every edit is a command: a list of primitive operations (set / insert / remove one
// segment or polygon) that can be applied backwards, so undo costs what the edit cost, even on a large map.
const clone = (v) => JSON.parse(JSON.stringify(v));

export class MapModel {
  constructor() {
    this.map = {lineloc_map: 1, segments: [], polygons: []};
    this.undoStack = [];
    this.redoStack = [];
    this.version = 0;  // bumped on every change; renderers rebuild their caches when it moves
    this.listeners = [];
  }

  onChange(fn) {
    this.listeners.push(fn);
  }

  changed() {
    this.version++;
    for (const fn of this.listeners) fn();
  }

  // Replaces the whole map without history (loading from the server).
  load(map) {
    this.map = normalise(map);
    this.undoStack = [];
    this.redoStack = [];
    this.changed();
  }

  // Replaces the whole map as one undoable edit (import).
  replace(map) {
    this.run([{op: 'whole', value: normalise(map)}]);
  }

  get segments() {
    return this.map.segments;
  }

  get polygons() {
    return this.map.polygons;
  }

  setPolygon(i, poly) {
    this.run([{op: 'set', kind: 'polygons', index: i, value: poly}]);
  }

  setSegment(i, seg) {
    this.run([{op: 'set', kind: 'segments', index: i, value: seg}]);
  }

  addPolygon(poly) {
    this.run([{op: 'insert', kind: 'polygons', index: this.map.polygons.length, value: poly}]);
  }

  addSegment(seg) {
    this.run([{op: 'insert', kind: 'segments', index: this.map.segments.length, value: seg}]);
  }

  remove(kind, i) {
    this.run([{op: 'remove', kind, index: i}]);
  }

  // A segment split at a point becomes two: the first replaces it, the second follows it.
  splitSegment(i, x, y) {
    const [x1, y1, x2, y2] = this.map.segments[i];
    this.run([
      {op: 'set', kind: 'segments', index: i, value: [x1, y1, x, y]},
      {op: 'insert', kind: 'segments', index: i + 1, value: [x, y, x2, y2]},
    ]);
  }

  // Applies a list of operations as one history step.
  run(ops) {
    const done = ops.map((o) => this.apply(o));
    this.undoStack.push(done);
    if (this.undoStack.length > 500) this.undoStack.shift();
    this.redoStack = [];
    this.changed();
  }

  // Applies one operation and returns it with what it replaced, so it can be reverted.
  apply(o) {
    if (o.op === 'whole') {
      const old = this.map;
      this.map = o.value;
      return {...o, old};
    }
    const list = this.map[o.kind];
    if (o.op === 'set') {
      const old = list[o.index];
      list[o.index] = o.value;
      return {...o, old};
    }
    if (o.op === 'insert') {
      list.splice(o.index, 0, o.value);
      return o;
    }
    const [old] = list.splice(o.index, 1);
    return {...o, old};
  }

  revert(o) {
    if (o.op === 'whole')
      this.map = o.old;
    else if (o.op === 'set')
      this.map[o.kind][o.index] = o.old;
    else if (o.op === 'insert')
      this.map[o.kind].splice(o.index, 1);
    else
      this.map[o.kind].splice(o.index, 0, o.old);
  }

  undo() {
    const step = this.undoStack.pop();
    if (!step) return false;
    for (let k = step.length - 1; k >= 0; k--) this.revert(step[k]);
    this.redoStack.push(step);
    this.changed();
    return true;
  }

  redo() {
    const step = this.redoStack.pop();
    if (!step) return false;
    for (const o of step) this.apply(o);
    this.undoStack.push(step);
    this.changed();
    return true;
  }

  // Map v1 text for PUT /api/map: JSON. A non-finite number (a NaN typed into a field) cannot be JSON
  // (JSON.stringify would silently make it null), so then the text is YAML flow instead, with .nan / .inf,
  // which the server's map parser reads and refuses with a message naming the element. The leading
  // comment makes the server read it as YAML.
  toText() {
    let nonFinite = false;
    const text = JSON.stringify(this.map, (k, v) => {
      if (typeof v !== 'number' || Number.isFinite(v)) return v;
      nonFinite = true;
      return `@@${v}@@`;
    });
    if (!nonFinite) return text;
    const flow = text.replace(/"@@NaN@@"/g, '.nan')
                     .replace(/"@@Infinity@@"/g, '.inf')
                     .replace(/"@@-Infinity@@"/g, '-.inf');
    return `# lineloc map v1 (YAML flow: it holds a non-finite number)\n${flow}`;
  }

  bounds() {
    const b = {minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity};
    const add = (x, y) => {
      if (x < b.minX) b.minX = x;
      if (x > b.maxX) b.maxX = x;
      if (y < b.minY) b.minY = y;
      if (y > b.maxY) b.maxY = y;
    };
    for (const s of this.map.segments) {
      add(s[0], s[1]);
      add(s[2], s[3]);
    }
    for (const p of this.map.polygons)
      for (const q of p.points) add(q[0], q[1]);
    return b.maxX >= b.minX ? b : null;
  }
}

function normalise(map) {
  const m = clone(map || {});
  m.lineloc_map = m.lineloc_map || 1;
  m.segments = m.segments || [];
  m.polygons = m.polygons || [];
  return m;
}

export {clone};
