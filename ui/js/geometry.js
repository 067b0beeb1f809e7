// Small plane-geometry helpers in map metres.
export function closestOnSegment(px, py, x1, y1, x2, y2) {
  const dx = x2 - x1;
  const dy = y2 - y1;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - x1) * dx + (py - y1) * dy) / l2)) : 0;
  const x = x1 + t * dx;
  const y = y1 + t * dy;
  return {x, y, t, d: Math.hypot(px - x, py - y)};
}

// The polygon's edges as [x1, y1, x2, y2] with their index (edge k runs from point k to point k+1).
export function* polygonEdges(points) {
  for (let k = 0; k < points.length; k++) {
    const a = points[k];
    const b = points[(k + 1) % points.length];
    yield [k, a[0], a[1], b[0], b[1]];
  }
}

export function pointInPolygon(x, y, points) {
  let inside = false;
  for (let i = 0, j = points.length - 1; i < points.length; j = i++) {
    const [xi, yi] = points[i];
    const [xj, yj] = points[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

// Least-squares similarity (scale, rotation, shift; no shear) taking points `from` to points `to`, for >= 2
// pairs, in complex form: to = a * from + b. Returns {a: [re, im], b: [re, im], rms} or null.
export function fitSimilarity(from, to) {
  const n = from.length;
  if (n < 2 || to.length !== n) return null;
  let fx = 0, fy = 0, tx = 0, ty = 0;
  for (let i = 0; i < n; i++) {
    fx += from[i][0];
    fy += from[i][1];
    tx += to[i][0];
    ty += to[i][1];
  }
  fx /= n;
  fy /= n;
  tx /= n;
  ty /= n;
  let re = 0, im = 0, den = 0;
  for (let i = 0; i < n; i++) {
    const ux = from[i][0] - fx, uy = from[i][1] - fy;
    const vx = to[i][0] - tx, vy = to[i][1] - ty;
    re += vx * ux + vy * uy;  // (v * conj(u)).re
    im += vy * ux - vx * uy;  // (v * conj(u)).im
    den += ux * ux + uy * uy;
  }
  if (!(den > 0)) return null;
  const a = [re / den, im / den];
  const b = [tx - (a[0] * fx - a[1] * fy), ty - (a[0] * fy + a[1] * fx)];
  let err = 0;
  for (let i = 0; i < n; i++) {
    const [x, y] = applySimilarity({a, b}, from[i]);
    err += (x - to[i][0]) ** 2 + (y - to[i][1]) ** 2;
  }
  return {a, b, rms: Math.sqrt(err / n)};
}

export function applySimilarity(t, [x, y]) {
  return [t.a[0] * x - t.a[1] * y + t.b[0], t.a[1] * x + t.a[0] * y + t.b[1]];
}
