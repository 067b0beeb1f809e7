// Hit tests for the editor: which shape, vertex or edge is under a map point, within a screen tolerance.
import {closestOnSegment, pointInPolygon, polygonEdges} from './geometry.js';

export function hitVertex(model, sel, x, y, tol) {
  if (!sel) return null;
  const pts =
      sel.kind === 'polygons' ? model.polygons[sel.index].points : segmentPoints(model.segments[sel.index]);
  let best = null;
  pts.forEach((q, k) => {
    const d = Math.hypot(q[0] - x, q[1] - y);
    if (d < tol && (!best || d < best.d)) best = {vertex: k, d};
  });
  return best;
}

export function segmentPoints(s) {
  return [[s[0], s[1]], [s[2], s[3]]];
}

// The nearest segment or polygon edge within tol: {kind, index, edge, x, y} (the closest point on it).
export function hitEdge(model, x, y, tol) {
  let best = null;
  const box = (ax, ay, bx, by) => Math.min(ax, bx) - tol > x || Math.max(ax, bx) + tol < x ||
      Math.min(ay, by) - tol > y || Math.max(ay, by) + tol < y;
  model.segments.forEach((s, i) => {
    if (box(s[0], s[1], s[2], s[3])) return;
    const c = closestOnSegment(x, y, s[0], s[1], s[2], s[3]);
    if (c.d < tol && (!best || c.d < best.d))
      best = {kind: 'segments', index: i, edge: 0, x: c.x, y: c.y, d: c.d};
  });
  model.polygons.forEach((p, i) => {
    for (const [k, ax, ay, bx, by] of polygonEdges(p.points)) {
      if (box(ax, ay, bx, by)) continue;
      const c = closestOnSegment(x, y, ax, ay, bx, by);
      if (c.d < tol && (!best || c.d < best.d))
        best = {kind: 'polygons', index: i, edge: k, x: c.x, y: c.y, d: c.d};
    }
  });
  return best;
}

// A shape under the point: an edge within tol, else the innermost polygon containing it.
export function hitShape(model, x, y, tol) {
  const e = hitEdge(model, x, y, tol);
  if (e) return {kind: e.kind, index: e.index};
  let best = null;
  model.polygons.forEach((p, i) => {
    if (!pointInPolygon(x, y, p.points)) return;
    const a = Math.abs(area(p.points));
    if (!best || a < best.a) best = {kind: 'polygons', index: i, a};
  });
  return best ? {kind: best.kind, index: best.index} : null;
}

export function area(points) {
  let s = 0;
  for (let i = 0, j = points.length - 1; i < points.length; j = i++)
    s += (points[j][0] + points[i][0]) * (points[j][1] - points[i][1]);
  return s / 2;
}

export function shapeBounds(model, sel) {
  const pts =
      sel.kind === 'polygons' ? model.polygons[sel.index].points : segmentPoints(model.segments[sel.index]);
  const xs = pts.map((q) => q[0]).filter(Number.isFinite);
  const ys = pts.map((q) => q[1]).filter(Number.isFinite);
  if (!xs.length || !ys.length) return null;
  return {minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys)};
}
