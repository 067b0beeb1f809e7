// The editor's tools through real mouse and keyboard input, without saving: a segment drawn with snapping to
// an endpoint and to a right angle, split, a vertex moved, a polygon moved and deleted, and undo / redo
// (buttons and Ctrl+Z / Ctrl+Y) over all of it.
import assert from 'node:assert/strict';
import {after, before, test} from 'node:test';

import {launch, mapToPage, nextFrames, openUi} from './lib.mjs';

let browser;
before(async () => (browser = await launch()));
after(async () => browser?.close());

const state = (page) => page.evaluate(() => {
  const m = window.__lineloc.model;
  return {segments: JSON.parse(JSON.stringify(m.segments)), polygons: m.polygons.length};
});

async function clickAt(page, x, y) {
  const [px, py] = await mapToPage(page, x, y);
  await page.mouse.click(px, py);
}

test('draw, snap, split, move, delete, undo and redo', async () => {
  const page = await openUi(browser);
  const start = await state(page);
  // An empty corner of the campus, 100 m across the view.
  await page.evaluate(() => {
    window.__lineloc.editor.view.fit({minX: -550, maxX: -450, minY: -50, maxY: 50});
    window.__lineloc.editor.host.requestRender();
  });
  await nextFrames(page, 2);
  await page.click('[data-testid=tool-segment]');
  await clickAt(page, -520, 0);
  await clickAt(page, -480, 0.3);
  let s = await state(page);
  assert.equal(s.segments.length, start.segments.length + 1);
  const first = s.segments.at(-1);
  assert.deepEqual(first.slice(0, 2), [-520, 0]);
  // A second segment starting 0.5 m off the first one's end (under the 9 px tolerance): it snaps onto it.
  await clickAt(page, first[2] + 0.4, first[3] - 0.3);
  await clickAt(page, -480, 30);
  s = await state(page);
  const second = s.segments.at(-1);
  assert.deepEqual(second.slice(0, 2), first.slice(2), 'snapped to the endpoint');

  // Split the first segment in its middle: two segments meeting at the clicked point.
  await page.click('[data-testid=tool-split]');
  await clickAt(page, -500, (first[1] + first[3]) / 2);
  s = await state(page);
  assert.equal(s.segments.length, start.segments.length + 3);

  // A polygon square to its edges: the third click is off by a little and the right-angle snap squares it.
  await page.click('[data-testid=tool-polygon]');
  await clickAt(page, -530, -20);
  await clickAt(page, -500, -20);
  await clickAt(page, -500.5, -40);
  await clickAt(page, -530, -40);
  await page.keyboard.press('Enter');
  s = await state(page);
  assert.equal(s.polygons, start.polygons + 1);
  const poly = await page.evaluate(() => window.__lineloc.model.polygons.at(-1).points);
  assert.ok(Math.abs(poly[2][0] - -500) < 1e-3, `right angle: ${JSON.stringify(poly)}`);

  // Move the polygon by dragging it 10 m east with the Select tool.
  await page.click('[data-testid=tool-select]');
  const [ax, ay] = await mapToPage(page, -515, -30);
  const [bx, by] = await mapToPage(page, -505, -30);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move(bx, by, {steps: 5});
  await page.mouse.up();
  const moved = await page.evaluate(() => window.__lineloc.model.polygons.at(-1).points);
  assert.ok(Math.abs(moved[0][0] - poly[0][0] - 10) < 0.2, `moved: ${JSON.stringify(moved)}`);
  // Delete it (Delete key on the selection).
  await page.keyboard.press('Delete');
  assert.equal((await state(page)).polygons, start.polygons);

  // Undo all six edits (button and Ctrl+Z), redo two (Ctrl+Y and button).
  await page.click('[data-testid=undo]');
  for (let k = 0; k < 5; k++) await page.keyboard.press('Control+z');
  s = await state(page);
  assert.deepEqual(s, start, 'undo restores the served map');
  assert.equal(await page.isDisabled('[data-testid=undo]'), true);
  await page.keyboard.press('Control+y');
  await page.click('[data-testid=redo]');
  s = await state(page);
  assert.equal(s.segments.length, start.segments.length + 2);
  assert.deepEqual(s.segments.at(-1), second);
  assert.deepEqual(page.pageErrors, []);
  await page.close();
});
