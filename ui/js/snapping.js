// Snapping of a cursor position (map metres) to the map's endpoints and vertices, and to right angles
// relative to the previous edge being drawn. The tolerance is in screen pixels, so it feels the same at any
// zoom.
const TOLERANCE_PX = 9;

export function snapPoint(
    model, view, x, y, {vertices = true, rightAngle = false, chain = [], exclude = null} = {}) {
  const tol = TOLERANCE_PX / view.scale;
  if (vertices) {
    let best = null;
    let bestD = tol;
    const vb = view.visibleBox();
    const consider = (px, py, what) => {
      const d = Math.hypot(px - x, py - y);
      if (d < bestD) {
        bestD = d;
        best = {x: px, y: py, snapped: what};
      }
    };
    model.segments.forEach((s, i) => {
      if (exclude && exclude.kind === 'segments' && exclude.index === i) return;
      consider(s[0], s[1], 'endpoint');
      consider(s[2], s[3], 'endpoint');
    });
    model.polygons.forEach((p, i) => {
      if (exclude && exclude.kind === 'polygons' && exclude.index === i) return;
      const q0 = p.points[0];
      if (!q0 || Math.abs(q0[0] - x) > vb.maxX - vb.minX) return;  // far away: skip its vertices cheaply
      for (const q of p.points) consider(q[0], q[1], 'vertex');
    });
    for (const q of chain) consider(q[0], q[1], 'vertex');
    if (best) return best;
  }
  if (rightAngle && chain.length >= 2) {
    // Square to the previous edge: project the new edge onto the previous edge's direction and its normal,
    // and keep the component that is nearest to a right angle when it is within ~8 degrees.
    const [ax, ay] = chain[chain.length - 2];
    const [bx, by] = chain[chain.length - 1];
    const ux = bx - ax, uy = by - ay;
    const ul = Math.hypot(ux, uy);
    const dx = x - bx, dy = y - by;
    const dl = Math.hypot(dx, dy);
    if (ul > 0 && dl > 0) {
      const cos = (ux * dx + uy * dy) / (ul * dl);
      if (Math.abs(cos) < 0.14) {
        const nx = -uy / ul, ny = ux / ul;
        const along = dx * nx + dy * ny;
        return {x: bx + along * nx, y: by + along * ny, snapped: 'right angle'};
      }
      if (Math.abs(cos) > 0.99) {
        const along = (dx * ux + dy * uy) / ul;
        return {x: bx + (along * ux) / ul, y: by + (along * uy) / ul, snapped: 'straight'};
      }
    }
  }
  return {x, y, snapped: null};
}
