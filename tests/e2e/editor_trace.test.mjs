// Issue 6, acceptance 1: a person traces a building over a scanned plan. The test draws the plan itself (a
// PNG with a building outline and two marked reference points), loads it as the background, places it by
// the two reference points typed in, draws the polygon over the outline with the Polygon tool, saves, reloads
// and finds the building in the UI's state and in the pixels the canvas shows. Screenshot:
// docs/ui_editor.png.
import assert from 'node:assert/strict';
import path from 'node:path';
import {after, before, test} from 'node:test';

import {launch, mapToPage, nextFrames, openUi, repo, uiUrl, VIEWPORT, waitReady} from './lib.mjs';

// The plan: 400 x 300 px at 0.2 m/px, its pixel (200, 150) at map (-500, 0), an empty part of the campus.
const M_PER_PX = 0.2;
const pxToMap = ([u, v]) => [-500 + (u - 200) * M_PER_PX, 0 - (v - 150) * M_PER_PX];
const REFS = [[50, 50], [350, 250]];
const BUILDING_PX = [[100, 80], [300, 80], [300, 220], [100, 220]];

let browser;
before(async () => (browser = await launch()));
after(async () => browser?.close());

async function makePlan(page) {
  const b64 = await page.evaluate(([refs, building]) => {
    const c = document.createElement('canvas');
    c.width = 400;
    c.height = 300;
    const g = c.getContext('2d');
    g.fillStyle = '#f6f0dc';
    g.fillRect(0, 0, 400, 300);
    g.strokeStyle = '#d8cfb0';
    for (let k = 0; k <= 400; k += 25) g.strokeRect(k, 0, 0, 300), g.strokeRect(0, k, 400, 0);
    g.strokeStyle = '#111';
    g.lineWidth = 3;
    g.beginPath();
    building.forEach(([u, v], k) => (k ? g.lineTo(u, v) : g.moveTo(u, v)));
    g.closePath();
    g.stroke();
    g.strokeStyle = '#c00';
    g.lineWidth = 2;
    for (const [u, v] of refs) g.strokeRect(u - 6, v - 6, 12, 12);
    return c.toDataURL('image/png').split(',')[1];
  }, [REFS, BUILDING_PX]);
  return Buffer.from(b64, 'base64');
}

test('trace a building over a background image, save, reload, find it', async () => {
  const page = await openUi(browser);
  const before = await page.evaluate(() => window.__lineloc.model.polygons.length);
  assert.ok(before > 100, `the campus map is served (${before} polygons)`);

  await page.setInputFiles(
      '[data-testid=bg-file]', {name: 'plan.png', mimeType: 'image/png', buffer: await makePlan(page)});
  await page.waitForFunction(() => window.__lineloc.editor.background.image !== null);
  // Reference points: click the marked pixel on the image (where the image is now), type its map coordinates.
  for (const [i, [u, v]] of REFS.entries()) {
    const [x, y] =
        await page.evaluate(([u, v]) => window.__lineloc.editor.background.imageToMap(u, v), [u, v]);
    const [px, py] = await mapToPage(page, x, y);
    await page.mouse.click(px, py);
    const [mx, my] = pxToMap([u, v]);
    await page.fill(`[data-testid=ref-x-${i}]`, String(mx));
    await page.fill(`[data-testid=ref-y-${i}]`, String(my));
    await page.press(`[data-testid=ref-y-${i}]`, 'Enter');
  }
  await page.waitForFunction(() => window.__lineloc.editor.background.fit !== null);
  const fit = await page.evaluate(() => window.__lineloc.editor.background.fit);
  assert.ok(Math.abs(fit.metresPerPixel - M_PER_PX) < 1e-3 && fit.rms < 0.05, `fit ${JSON.stringify(fit)}`);

  // Look at the plan, as a person would after placing it; then draw over its outline.
  await page.evaluate(() => {
    window.__lineloc.editor.view.fit({minX: -530, maxX: -470, minY: -25, maxY: 25});
    window.__lineloc.editor.host.requestRender();
  });
  await nextFrames(page, 2);
  await page.click('[data-testid=tool-polygon]');
  for (const corner of BUILDING_PX) {
    const [x, y] =
        await page.evaluate(([u, v]) => window.__lineloc.editor.background.imageToMap(u, v), corner);
    const [px, py] = await mapToPage(page, x, y);
    await page.mouse.click(px, py);
  }
  await page.keyboard.press('Enter');
  const drawn = await page.evaluate(() => window.__lineloc.model.polygons.length);
  assert.equal(drawn, before + 1, 'the polygon was added');
  await page.click('[data-testid=save]');
  await page.waitForFunction(() => /saved/.test(document.getElementById('editor-message').textContent));
  assert.equal(await page.isVisible('[data-testid=error-panel]'), false, 'no error after saving');

  // The screenshot for the README: the traced building on its plan, the campus around it.
  await page.evaluate(() => {
    window.__lineloc.editor.view.fit({minX: -640, maxX: -360, minY: -90, maxY: 90});
    window.__lineloc.editor.host.requestRender();
  });
  await nextFrames(page, 3);
  await page.screenshot({path: path.join(repo, 'docs/ui_editor.png'), clip: {x: 0, y: 0, ...VIEWPORT}});

  await page.reload();
  await waitReady(page);
  const found = await page.evaluate((want) => {
    const close = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 0.1;
    const polys = window.__lineloc.model.polygons;
    const i = polys.findIndex(
        (p) => p.points.length === want.length && want.every((w) => p.points.some((q) => close(q, w))));
    return {i, count: polys.length};
  }, BUILDING_PX.map(pxToMap));
  assert.equal(found.count, before + 1, 'the saved map has the new building');
  assert.ok(found.i >= 0, 'the building is in the reloaded map at the traced coordinates');

  // Visually: the canvas shows the building's walls (the map stroke colour) at its edge midpoints, and not
  // in its middle.
  await page.evaluate(() => {
    window.__lineloc.editor.view.fit({minX: -560, maxX: -440, minY: -45, maxY: 45});
    window.__lineloc.editor.host.requestRender();
  });
  await nextFrames(page, 3);
  const corners = BUILDING_PX.map(pxToMap);
  const probes = corners.map((c, k) => {
    const d = corners[(k + 1) % corners.length];
    return [(c[0] + d[0]) / 2, (c[1] + d[1]) / 2];
  });
  const pixels = await page.evaluate((pts) => {
    const host = window.__lineloc.editor.host;
    const g = host.canvas.getContext('2d');
    return pts.map(([x, y]) => {
      const [sx, sy] = host.view.toScreen(x, y);
      return Array.from(
          g.getImageData(Math.round(sx * host.dpr) - 1, Math.round(sy * host.dpr) - 1, 3, 3).data);
    });
  }, [...probes, [-500, 0]]);
  const dark = (rgba) => {
    for (let k = 0; k < rgba.length; k += 4)
      if (rgba[k + 3] > 120 && rgba[k] + rgba[k + 1] + rgba[k + 2] < 450) return true;
    return false;
  };
  probes.forEach((_, k) => assert.ok(dark(pixels[k]), `wall ${k} is drawn: ${pixels[k].slice(0, 4)}`));
  assert.ok(!dark(pixels[probes.length]), 'the inside is not a wall');
  assert.deepEqual(page.pageErrors, []);
  await page.close();
});
