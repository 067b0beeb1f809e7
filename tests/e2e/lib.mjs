// Shared helpers of the end-to-end tests: headless Debian chromium through playwright-core, the server
// run.sh started (LINELOC_UI_URL), the repository's folders and the shared data.
import {spawn} from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {chromium} from 'playwright-core';

export const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const shared = process.env.LINELOC_SHARED || path.join(repo, '../shared/data');
export const uiUrl = process.env.LINELOC_UI_URL;
export const mapFile = process.env.LINELOC_UI_MAP;
export const buildDir = process.env.LINELOC_BUILD_DIR || path.join(repo, 'build');
export const VIEWPORT = {
  width: 1280,
  height: 800
};

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-dev-shm-usage'],
  });
}

// A page on the UI, ready (info and map loaded); uncaught page errors fail the test at close.
export async function openUi(browser, url = uiUrl, hash = '') {
  const page = await browser.newPage({viewport: VIEWPORT});
  page.pageErrors = [];
  page.on('pageerror', (e) => page.pageErrors.push(e.message));
  await page.goto(url + hash);
  await waitReady(page);
  return page;
}

export async function waitReady(page) {
  await page.waitForFunction(() => window.__lineloc && window.__lineloc.state.ready, null, {timeout: 20000});
  await nextFrames(page, 2);
}

export async function nextFrames(page, n = 1) {
  await page.evaluate(
      (k) => new Promise((done) => {
        const step = () => (--k <= 0 ? done() : requestAnimationFrame(step));
        requestAnimationFrame(step);
      }),
      n);
}

// Page coordinates of a map point in the editor's (or live view's) canvas.
export async function mapToPage(page, x, y, which = 'editor') {
  return page.evaluate(([x, y, which]) => {
    const host = window.__lineloc[which].host;
    const r = host.canvas.getBoundingClientRect();
    const [sx, sy] = host.view.toScreen(x, y);
    return [r.left + sx, r.top + sy];
  }, [x, y, which]);
}

export async function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => {
      const {port} = s.address();
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

// Starts a process and resolves once a line of its output matches `ready` (with the match), or rejects
// when it exits first or after timeoutMs. Output goes to logFile.
export function startProcess(cmd, args, {ready, timeoutMs = 30000, logFile}) {
  const child = spawn(cmd, args, {stdio: ['ignore', 'pipe', 'pipe']});
  const log = logFile ? fs.createWriteStream(logFile) : null;
  return new Promise((resolve, reject) => {
    let text = '';
    let done = false;
    const timer = setTimeout(
        () => finish(
            new Error(`${path.basename(cmd)}: not ready after ${timeoutMs} ms:\n${text.slice(-2000)}`)),
        timeoutMs);
    const finish = (err, match) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      if (err) {
        child.kill('SIGKILL');
        reject(err);
      } else
        resolve({child, match});
    };
    const onData = (d) => {
      log?.write(d);
      text += d.toString();
      const m = ready ? ready.exec(text) : null;
      if (m) finish(null, m);
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on(
        'exit', (code) => finish(new Error(`${path.basename(cmd)} exited ${code}:\n${text.slice(-2000)}`)));
    if (!ready) finish(null, null);
  });
}

export async function stopProcess(child, signal = 'SIGTERM') {
  if (!child || child.exitCode !== null || child.signalCode !== null) return;
  const exited = new Promise((r) => child.once('exit', r));
  child.kill(signal);
  const t = setTimeout(() => child.kill('SIGKILL'), 5000);
  await exited;
  clearTimeout(t);
}

export function percentile(values, p) {
  const v = [...values].sort((a, b) => a - b);
  if (!v.length) return NaN;
  const k = Math.min(v.length - 1, Math.max(0, Math.ceil((p / 100) * v.length) - 1));
  return v[k];
}
