// Issue 6, acceptance 3: a map edit the server refuses (a polygon reduced to 2 points, a NaN typed into a
// coordinate) is shown in the error panel with the server's reason, the element it names is highlighted and
// centred, and the file on disk does not change.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import {after, before, test} from 'node:test';

import {launch, mapFile, mapToPage, nextFrames, openUi} from './lib.mjs';

let browser;
before(async () => (browser = await launch()));
after(async () => browser?.close());

// Selects polygons[index] by clicking its first edge, as a user would.
async function selectPolygon(page, index) {
  const edge = await page.evaluate((i) => {
    const {editor, model} = window.__lineloc;
    const pts = model.polygons[i].points;
    const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
    editor.view.fit(
        {minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys)}, 0.25);
    editor.host.requestRender();
    return [(pts[0][0] + pts[1][0]) / 2, (pts[0][1] + pts[1][1]) / 2];
  }, index);
  await nextFrames(page, 2);
  await page.click('[data-testid=tool-select]');
  const [px, py] = await mapToPage(page, ...edge);
  await page.mouse.click(px, py);
  assert.match(await page.textContent('[data-testid=selection-info]'), new RegExp(`^polygons\\[${index}\\]`));
}

async function refusedSave(page, index, coordsText, reason) {
  const disk = mapFile && fs.existsSync(mapFile) ? fs.readFileSync(mapFile) : null;
  await selectPolygon(page, index);
  await page.fill('[data-testid=coords]', coordsText);
  await page.click('[data-testid=coords-apply]');
  // Look elsewhere first, so centring on the element is visible.
  await page.evaluate(() => window.__lineloc.editor.fit());
  await page.click('[data-testid=save]');
  await page.waitForSelector('[data-testid=error-panel]:not([hidden])');
  const text = await page.textContent('[data-testid=error-text]');
  console.log(`refused: ${text}`);
  assert.match(text, /^Save refused: /);
  assert.match(text, new RegExp(`polygons\\[${index}\\]`), 'the message names the element');
  assert.match(text, reason);
  const at = await page.evaluate(() => {
    const {editor, model} = window.__lineloc;
    const e = editor.errorElement;
    const pts = model.polygons[e.index].points.filter((q) => q.every(Number.isFinite));
    const cx = pts.reduce((s, q) => s + q[0], 0) / pts.length,
          cy = pts.reduce((s, q) => s + q[1], 0) / pts.length;
    const [sx, sy] = editor.view.toScreen(cx, cy);
    return {e, sx, sy, w: editor.view.width, h: editor.view.height};
  });
  assert.deepEqual(at.e, {kind: 'polygons', index}, 'the named element is highlighted');
  assert.ok(
      Math.abs(at.sx - at.w / 2) < at.w / 4 && Math.abs(at.sy - at.h / 2) < at.h / 4,
      `centred: ${JSON.stringify(at)}`);
  if (disk) assert.ok(fs.readFileSync(mapFile).equals(disk), 'the map file did not change');
  // Undo the bad edit: the map is as the server has it, and the error goes at the next good save.
  await page.click('[data-testid=undo]');
}

test('a polygon reduced to 2 points is refused by the server', async () => {
  const page = await openUi(browser);
  await refusedSave(page, 7, '10 10\n20 10', /point/i);
  assert.deepEqual(page.pageErrors, []);
  await page.close();
});

test('a NaN typed into a coordinate is refused by the server', async () => {
  const page = await openUi(browser);
  const coords = await page.evaluate(() => window.__lineloc.model.polygons[4].points.map((q) => q.join(' ')));
  coords[1] = `NaN ${coords[1].split(' ')[1]}`;
  await refusedSave(page, 4, coords.join('\n'), /finite|nan|number/i);
  assert.deepEqual(page.pageErrors, []);
  await page.close();
});
