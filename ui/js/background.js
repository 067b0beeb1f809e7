// A background image (a scanned plan) under the map, placed by reference points: each pairs a pixel of the
// image with its map coordinates, and >= 2 pairs fit a similarity (least squares) from the image to the map.
// Image pixels (u, v) have v going down, the map's y goes up, so the fit works on (u, -v).
import {applySimilarity, fitSimilarity} from './geometry.js';

export class Background {
  constructor(onChange) {
    this.image = null;
    this.name = '';
    this.opacity = 0.6;
    this.transform = null;  // {a, b} on (u, -v)
    this.refs = [];         // {u, v, x, y} with x, y NaN until given
    this.fit = null;
    this.onChange = onChange;
  }

  async load(file, view) {
    const url = URL.createObjectURL(file);
    const img = new Image();
    img.src = url;
    await img.decode();
    this.image = img;
    this.name = file.name;
    this.refs = [];
    this.fit = null;
    // Until reference points place it: centred in the view, 80% of the view's width.
    const s = (0.8 * view.width) / view.scale / img.naturalWidth;
    const [cx, cy] = [view.cx, view.cy];
    this.transform = {a: [s, 0], b: [cx - (s * img.naturalWidth) / 2, cy + (s * img.naturalHeight) / 2]};
    this.onChange();
  }

  imageToMap(u, v) {
    return applySimilarity(this.transform, [u, -v]);
  }

  mapToImage(x, y) {
    const [ar, ai] = this.transform.a;
    const d = ar * ar + ai * ai;
    const px = x - this.transform.b[0];
    const py = y - this.transform.b[1];
    // (px + i py) / (ar + i ai)
    const u = (px * ar + py * ai) / d;
    const w = (py * ar - px * ai) / d;
    return [u, -w];
  }

  contains(x, y) {
    if (!this.image) return false;
    const [u, v] = this.mapToImage(x, y);
    return u >= 0 && v >= 0 && u <= this.image.naturalWidth && v <= this.image.naturalHeight;
  }

  addRef(u, v) {
    this.refs.push({u, v, x: NaN, y: NaN});
    this.onChange();
    return this.refs.length - 1;
  }

  setRefMap(i, x, y) {
    this.refs[i].x = x;
    this.refs[i].y = y;
    this.refit();
  }

  removeRef(i) {
    this.refs.splice(i, 1);
    this.refit();
  }

  clearRefs() {
    this.refs = [];
    this.fit = null;
    this.onChange();
  }

  refit() {
    const done = this.refs.filter((r) => Number.isFinite(r.x) && Number.isFinite(r.y));
    const fit = fitSimilarity(done.map((r) => [r.u, -r.v]), done.map((r) => [r.x, r.y]));
    if (fit) {
      this.fit = {...fit, points: done.length, metresPerPixel: Math.hypot(fit.a[0], fit.a[1])};
      this.transform = {a: fit.a, b: fit.b};
    } else {
      this.fit = null;
    }
    this.onChange();
  }

  draw(ctx, view, dpr) {
    if (!this.image || this.opacity <= 0) return;
    view.apply(ctx, dpr);
    const [ar, ai] = this.transform.a;
    // map = a * (u, -v) + b: the matrix [[ar, ai], [ai, -ar]] on (u, v), then + b.
    ctx.transform(ar, ai, ai, -ar, this.transform.b[0], this.transform.b[1]);
    ctx.globalAlpha = this.opacity;
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(this.image, 0, 0);
    ctx.globalAlpha = 1;
  }
}
