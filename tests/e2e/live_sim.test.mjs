// Issue 6, live view: linelocd in the sim profile (its own socket and state folder in a scratch folder, as
// tests/integration/sim_route.sh runs it) and a `lineloc ui --socket` on it; the page's live view must show
// the daemon connected, the simulated drivers ok and the pose marker moving (the robot drives its route).
// Then a set-pose drag goes through to the daemon. Screenshot: docs/ui_live.png.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {after, before, test} from 'node:test';

import {freePort, launch, mapToPage, nextFrames, openUi, repo, startProcess, stopProcess, VIEWPORT} from './lib.mjs';

const linelocd = process.env.LINELOCD;
const lineloc = process.env.LINELOC;
let browser, daemon, server, work;

before(async () => {
  if (!linelocd || !lineloc) return;
  work = fs.mkdtempSync(path.join(os.tmpdir(), 'lineloc-e2e-live.'));
  const profile =
      fs.readFileSync(path.join(repo, 'config/sim.yaml'), 'utf8').replace(/^ {2}scans: .*/m, '  scans: 40');
  fs.writeFileSync(path.join(work, 'sim.yaml'), profile);
  fs.mkdirSync(path.join(work, 'state'));
  fs.copyFileSync(path.join(repo, 'config/maps/campus.yaml'), path.join(work, 'campus.yaml'));
  const sock = path.join(work, 'l.sock');
  daemon = (await startProcess(
                linelocd,
                [
                  '--config', path.join(work, 'sim.yaml'), '--socket', sock, '--state-dir',
                  path.join(work, 'state')
                ],
                {logFile: path.join(work, 'daemon.log')}))
               .child;
  const port = await freePort();
  const started = await startProcess(
      lineloc,
      [
        'ui', '--socket', sock, '--map', path.join(work, 'campus.yaml'), '--bind', '127.0.0.1', '--port',
        String(port)
      ],
      {ready: /lineloc ui: (http:\/\/\S+)/, logFile: path.join(work, 'ui.log')});
  server = {child: started.child, url: started.match[1]};
  browser = await launch();
});

after(async () => {
  await browser?.close();
  await stopProcess(server?.child);
  await stopProcess(daemon);
  if (work && !process.env.KEEP)
    fs.rmSync(work, {recursive: true, force: true});
  else if (work)
    console.log(`live: kept ${work}`);
});

test(
    'live view: pose marker moves, simulated drivers ok',
    {skip: (!linelocd || !lineloc) && 'LINELOCD / LINELOC not given', timeout: 420000}, async () => {
      const page = await openUi(browser, server.url, '#live');
      await page.waitForSelector('[data-testid=daemon-connection].state-connected', {timeout: 30000});
      // Every simulated driver ok (they start degraded until their first data).
      await page.waitForFunction(() => {
        const s = window.__lineloc.live.status;
        return s && s.drivers.length >= 3 && s.drivers.every((d) => d.state === 'ok');
      }, null, {timeout: 90000, polling: 500});
      const drivers =
          await page.evaluate(() => window.__lineloc.live.status.drivers.map((d) => `${d.name}:${d.state}`));
      console.log(`live: drivers ${drivers.join(' ')}`);
      for (const d of await page.locator('#driver-table tbody tr td:nth-child(2)').allTextContents())
        assert.equal(d, 'ok');
      // The pose marker moves: a POSE, then a later one at least half a metre away (the robot drives).
      await page.waitForFunction(
          () => window.__lineloc.live.pose !== null, null, {timeout: 120000, polling: 500});
      const first =
          await page.evaluate(() => ({x: window.__lineloc.live.pose.x, y: window.__lineloc.live.pose.y}));
      await page.waitForFunction((f) => {
        const p = window.__lineloc.live.pose;
        return Math.hypot(p.x - f.x, p.y - f.y) > 0.5;
      }, first, {timeout: 120000, polling: 500});
      const live = await page.evaluate(() => {
        const l = window.__lineloc.live;
        return {pose: l.pose, events: l.events, trajectory: l.trajectory.length};
      });
      console.log(`live: pose moved from (${first.x.toFixed(2)}, ${first.y.toFixed(2)}) to (${
          live.pose.x.toFixed(2)}, ${live.pose.y.toFixed(2)}); events ${JSON.stringify(live.events)}`);
      assert.ok(live.trajectory >= 2, 'the trajectory is drawn');
      assert.match(await page.textContent('[data-testid=live-pose]'), /^pose x /);
      // For the screenshot, the first scan's correction if it comes within a minute (with protocol 1.1,
      // particles and a local grid come with it); not a condition of the test.
      await page
          .waitForFunction(() => window.__lineloc.live.scanPoses > 0, null, {timeout: 60000, polling: 500})
          .catch(() => console.log('live: no scan pose within 60 s'));
      // The trajectory so far, once the robot has driven a few metres since the estimate's last correction
      // (5 m between its scan stands; a step over 0.5 m is a correction, not driven).
      await page.waitForFunction(() => {
        const t = window.__lineloc.live.trajectory;
        let len = 0;
        for (let k = 1; k < t.length; k++) {
          const d = Math.hypot(t[k][0] - t[k - 1][0], t[k][1] - t[k - 1][1]);
          len = d <= 0.5 ? len + d : 0;
        }
        return len >= 3;
      }, null, {timeout: 150000, polling: 500});
      // Frame the trajectory and the robot's surroundings for the screenshot (follow off: the view stays).
      await page.click('[data-testid=follow]');
      await page.evaluate(() => {
        const {live} = window.__lineloc;
        const pts = [...live.trajectory, [live.pose.x, live.pose.y]];
        const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
        const cx = (Math.min(...xs) + Math.max(...xs)) / 2, cy = (Math.min(...ys) + Math.max(...ys)) / 2;
        const half = Math.max(
            25, (Math.max(...xs) - Math.min(...xs)) / 2 + 10, (Math.max(...ys) - Math.min(...ys)) / 2 + 10);
        live.host.view.fit({minX: cx - half, maxX: cx + half, minY: cy - half, maxY: cy + half}, 0);
        live.host.requestRender();
      });
      await page.waitForTimeout(1500);  // a visible-lines answer and, with protocol 1.1, particles and a grid
      await nextFrames(page, 2);
      await page.screenshot({path: path.join(repo, 'docs/ui_live.png'), clip: {x: 0, y: 0, ...VIEWPORT}});
      // The trajectory line is visible: along its driven steps, every 0.25 m, away from the start ring and
      // the pose marker, the screen shows its blue.
      const seen = await page.evaluate(() => {
        const {live} = window.__lineloc;
        const {host} = live;
        const t = live.trajectory;
        let points = 0, blue = 0;
        for (let k = 1; k < t.length; k++) {
          const [x0, y0] = t[k - 1], [x1, y1] = t[k];
          const d = Math.hypot(x1 - x0, y1 - y0);
          if (d > 0.5) continue;
          for (let u = 0; u < d; u += 0.25) {
            const x = x0 + ((x1 - x0) * u) / d, y = y0 + ((y1 - y0) * u) / d;
            if (Math.hypot(x - live.pose.x, y - live.pose.y) < 1.5 ||
                Math.hypot(x - t[0][0], y - t[0][1]) < 0.6)
              continue;
            const [sx, sy] = host.view.toScreen(x, y);
            const [r, g, b] =
                host.ctx.getImageData(Math.round(sx * host.dpr), Math.round(sy * host.dpr), 1, 1).data;
            points++;
            if (b > 140 && r < 90 && g < 140) blue++;
          }
        }
        return {points, blue};
      });
      console.log(`live: trajectory ${JSON.stringify(seen)} (samples every 0.25 m along it, blue on screen)`);
      assert.ok(
          seen.points >= 5 && seen.blue >= 0.6 * seen.points, `trajectory visible: ${JSON.stringify(seen)}`);
      // The driver table fits its panel (no column cut off at 1280x800).
      const fit = await page.evaluate(() => {
        const t = document.getElementById('driver-table'), side = t.closest('aside');
        return {
          table: t.getBoundingClientRect().right,
          panel: side.getBoundingClientRect().right,
          scroll: side.scrollWidth - side.clientWidth
        };
      });
      assert.ok(
          fit.table <= fit.panel && fit.scroll <= 0, `driver table fits its panel: ${JSON.stringify(fit)}`);

      // Set pose by a drag (press = position, drag = heading): forwarded to the daemon, no error (follow is
      // off: the view stays still while dragging).
      await page.click('[data-testid=set-pose-mode]');
      const p = await page.evaluate(() => window.__lineloc.live.pose);
      const [ax, ay] = await mapToPage(page, p.x, p.y, 'live');
      const answer = page.waitForResponse((r) => r.url().endsWith('/api/set_pose'));
      await page.mouse.move(ax, ay);
      await page.mouse.down();
      await page.mouse.move(ax + 40, ay, {steps: 4});
      await page.mouse.up();
      const r = await answer;
      const body = JSON.parse(r.request().postData());
      assert.equal(r.status(), 200, await r.text());
      assert.ok(
          Math.abs(body.theta) < 0.05 && Math.hypot(body.x - p.x, body.y - p.y) < 1,
          `set_pose ${JSON.stringify(body)}`);
      assert.equal(await page.isVisible('[data-testid=error-panel]'), false);
      assert.deepEqual(page.pageErrors, []);
      await page.close();
    });
