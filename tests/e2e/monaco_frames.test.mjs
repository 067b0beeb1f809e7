// Issue 6, acceptance 3: the editor pans and zooms a city (Monaco, ~23k polygons) in under 33 ms per frame
// in headless chromium, every frame (the gate is the 95th percentile; the maximum is reported). The Monaco
// extract is imported through the UI, then ~60 frames of real input (a middle-button drag, then wheel steps)
// are timed, and the frames until the map is back at full quality: each frame's work, from the animation
// frame callback to the canvas flushed (a 1-pixel read forces the raster), including the slices of the
// progressive full rendering. The figures go to build/e2e/frame_times.json.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, test} from 'node:test';

import {buildDir, launch, nextFrames, openUi, percentile, shared} from './lib.mjs';

const PBF = path.join(shared, 'osm/monaco.osm.pbf');
let browser;
before(async () => (browser = await launch()));
after(async () => browser?.close());

test(
    'Monaco pans and zooms under 33 ms per frame (p95)', {skip: !fs.existsSync(PBF) && `${PBF} is absent`},
    async () => {
      const page = await openUi(browser);
      await page.setInputFiles('[data-testid=import-file]', PBF);
      await page.waitForFunction(
          () => /^imported/.test(document.getElementById('import-summary').textContent), null,
          {timeout: 120000});
      const size = await page.evaluate(
          () => ({
            polygons: window.__lineloc.model.polygons.length,
            points: window.__lineloc.model.polygons.reduce((s, p) => s + p.points.length, 0),
          }));
      assert.ok(size.polygons > 10000, `Monaco imported: ${JSON.stringify(size)}`);
      // Zoom to the city's buildings (the extract's bbox is mostly sea and France), then time the frames.
      await page.evaluate(() => {
        const {editor} = window.__lineloc;
        editor.view.fit({minX: -1500, maxX: 1500, minY: -1200, maxY: 1200});
        editor.host.requestRender();
      });
      await nextFrames(page, 3);
      const full = await page.evaluate(() => {
        // The full rendering (after a drag ends, or when the map changes), for the record.
        const {editor} = window.__lineloc;
        const times = [];
        for (let k = 0; k < 5; k++) {
          const t0 = performance.now();
          editor.renderer.renderLayer(editor.view, editor.host.dpr);
          editor.renderer.layer.getContext('2d').getImageData(0, 0, 1, 1);
          times.push(performance.now() - t0);
        }
        return times.sort((a, b) => a - b)[2];
      });
      await page.evaluate(() => {
        const host = window.__lineloc.editor.host;
        const frame = host.frame.bind(host);
        host.samples = [];
        host.frame = () => {
          const t0 = performance.now();
          frame();
          host.ctx.getImageData(0, 0, 1, 1);
          host.samples.push({start: t0, ms: performance.now() - t0});
        };
      });
      const box = await page.locator('[data-testid=editor-canvas]').boundingBox();
      const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down({button: 'middle'});
      for (let k = 0; k < 30; k++) {
        await page.mouse.move(cx + 12 * Math.sin(k / 5) * 10, cy + 6 * k);
        await nextFrames(page, 1);
      }
      await page.mouse.up({button: 'middle'});
      for (let k = 0; k < 30; k++) {
        await page.mouse.wheel(0, k < 15 ? -120 : 120);
        await nextFrames(page, 1);
      }
      // The wheel burst ends: the full rendering of the final view arrives, in slices, within a few frames.
      await page.waitForFunction(() => {
        const {editor} = window.__lineloc;
        return !editor.host.interacting && !editor.renderer.job &&
            editor.view.equals(editor.renderer.layerView);
      }, null, {timeout: 10000, polling: 'raf'});
      await nextFrames(page, 2);
      const settled = await page.evaluate(() => {
        const {editor} = window.__lineloc;
        return {
          fresh: editor.view.equals(editor.renderer.layerView),
          drawn: editor.renderer.lastDrawnPolygons
        };
      });
      const samples = await page.evaluate(() => window.__lineloc.editor.host.samples);
      const ms = samples.map((s) => s.ms);
      const intervals = samples.slice(1).map((s, k) => s.start - samples[k].start).filter((d) => d < 200);
      const result = {
        map: {file: 'monaco.osm.pbf', ...size},
        viewport: '1280x800',
        frames: ms.length,
        frame_ms: {median: percentile(ms, 50), p95: percentile(ms, 95), max: Math.max(...ms)},
        polygons_drawn_at_rest: settled.drawn,
        interval_ms: {median: percentile(intervals, 50), p95: percentile(intervals, 95)},
        full_render_ms: full,
        chromium: browser.version(),
        note:
            'frame_ms: work per frame during the drag and wheel zoom and until the final view is fully rendered (last complete layer shifted/scaled, a ~8 ms slice of the progressive rendering of the new view, overlays), raster forced; full_render_ms: one full rendering of the map layer at the first view, done at once',
      };
      console.log(
          `monaco: ${result.frames} frames, median ${result.frame_ms.median.toFixed(2)} ms, p95 ${
              result.frame_ms.p95.toFixed(2)} ms, max ${result.frame_ms.max.toFixed(2)} ms, ` +
          `interval median ${result.interval_ms.median.toFixed(1)} ms; full render ${full.toFixed(1)} ms`);
      fs.mkdirSync(path.join(buildDir, 'e2e'), {recursive: true});
      fs.writeFileSync(path.join(buildDir, 'e2e/frame_times.json'), JSON.stringify(result, null, 2) + '\n');
      assert.ok(ms.length >= 55, `about 60 frames were drawn (${ms.length})`);
      assert.ok(
          result.frame_ms.p95 < 33,
          `p95 frame ${result.frame_ms.p95.toFixed(2)} ms >= 33 ms (max ${
              result.frame_ms.max.toFixed(2)} ms)`);
      assert.ok(
          settled.fresh && settled.drawn > 0,
          `at rest the map is fully rendered: ${JSON.stringify(settled)}`);
      assert.deepEqual(page.pageErrors, []);
      await page.close();
    });
