// Issue 6, acceptance 2: importing OpenStreetMap data through the UI (POST /api/import) loads the buildings
// into the editor, the summary shows the import's counts, and the polygons on screen are the rings it made.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, test} from 'node:test';

import {launch, nextFrames, openUi, shared} from './lib.mjs';

const OSM = path.join(shared, 'osm/unmsm_campus_lima.osm');
let browser;
before(async () => (browser = await launch()));
after(async () => browser?.close());

test('import the UNMSM campus OSM file', {skip: !fs.existsSync(OSM) && `${OSM} is absent`}, async () => {
  const page = await openUi(browser);
  const served = await page.evaluate(() => window.__lineloc.model.polygons.length);
  await page.setInputFiles('[data-testid=import-file]', OSM);
  await page.waitForFunction(
      () => /imported|^$/.test(document.getElementById('import-summary').textContent) &&
          !/importing/.test(document.getElementById('import-summary').textContent),
      null, {timeout: 60000});
  assert.equal(
      await page.isVisible('[data-testid=error-panel]'), false, await page.textContent('#error-text'));
  const counts = await page.evaluate(() => window.__lineloc.editor.lastImport);
  assert.ok(counts && counts.buildings > 100, `counts ${JSON.stringify(counts)}`);
  await nextFrames(page, 3);
  const shown = await page.evaluate(() => ({
                                      polygons: window.__lineloc.model.polygons.length,
                                      segments: window.__lineloc.model.segments.length,
                                      drawn: window.__lineloc.editor.renderer.lastDrawnPolygons,
                                      summary: document.getElementById('import-summary').textContent,
                                    }));
  console.log(`import: ${JSON.stringify(counts)}; on screen ${shown.drawn} polygons`);
  assert.equal(shown.polygons, counts.rings, 'one polygon per imported ring');
  assert.equal(shown.segments, counts.segments);
  assert.equal(shown.drawn, counts.rings, 'after the fit every polygon is drawn on screen');
  assert.match(shown.summary, new RegExp(`${counts.buildings} buildings, ${counts.rings} rings`));
  // The import is one undoable edit.
  await page.click('[data-testid=undo]');
  assert.equal(
      await page.evaluate(() => window.__lineloc.model.polygons.length), served,
      'undo restores the served map');
  assert.deepEqual(page.pageErrors, []);
  await page.close();
});
