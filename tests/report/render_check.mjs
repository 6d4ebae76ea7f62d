// Opens an arclmi report.html in headless Chromium through the DevTools protocol (over a pipe, so
// no port and no extra package), waits until every Plotly figure has rendered, records every
// console error, uncaught exception, failed load and network request, checks each plot's DOM, and
// saves a screenshot. Prints one JSON object on stdout; exit 0 if the page is clean, 1 if not,
// 2 if the browser could not be driven.
//
//   node render_check.mjs CHROMIUM REPORT.html SCREENSHOT.png [TIMEOUT_MS] [full]
// (`full`: the screenshot is the whole page, not the first 1400x1000 pixels; `#id`: the
// viewport scrolled to that element)
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [chromium, htmlPath, pngPath, timeoutArg, fullPage] = process.argv.slice(2);
if (!chromium || !htmlPath || !pngPath) {
  console.error('usage: node render_check.mjs CHROMIUM REPORT.html SCREENSHOT.png [TIMEOUT_MS]');
  process.exit(2);
}
const timeoutMs = Number(timeoutArg || 240000);  // generous: CI runs tests in parallel on 2 cores
const width = 1400;
const height = 1000;

const userDir = mkdtempSync(join(tmpdir(), 'arclmi-chromium-'));
// The flags keep a headless browser from calling out (the machine has no network) and give it a
// software WebGL so the 3-D flight path can draw without a GPU.
const args = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--disable-default-apps', '--disable-extensions', '--mute-audio', '--hide-scrollbars',
  '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
  `--user-data-dir=${userDir}`, `--window-size=${width},${height}`,
  '--remote-debugging-pipe', 'about:blank',
];
const browser = spawn(chromium, args, { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
let browserStderr = '';
browser.stderr.on('data', (d) => { browserStderr = (browserStderr + d).slice(-4000); });

const result = {
  url: pathToFileURL(resolve(htmlPath)).href,
  rendered: null, plotError: null, plots: [], consoleErrors: [], consoleWarnings: [],
  exceptions: [], failedLoads: [], requests: [], screenshot: null,
};

let nextId = 1;
const pending = new Map();
const listeners = [];
let buffer = '';
browser.stdio[4].on('data', (chunk) => {
  buffer += chunk.toString('utf8');
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const msg = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (msg.id !== undefined && pending.has(msg.id)) {
      const { ok, fail } = pending.get(msg.id);
      pending.delete(msg.id);
      if (msg.error) fail(new Error(`${msg.error.message} (${msg.error.code})`)); else ok(msg.result);
    } else if (msg.method) {
      for (const l of listeners) l(msg);
    }
  }
});

function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  const msg = { id, method, params };
  if (sessionId) msg.sessionId = sessionId;
  browser.stdio[3].write(JSON.stringify(msg) + '\0');
  return new Promise((ok, fail) => pending.set(id, { ok, fail }));
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const textOf = (args) => (args || []).map((a) => (a.value !== undefined ? String(a.value) : a.description || a.type)).join(' ');

async function main() {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  listeners.push((m) => {
    if (m.sessionId !== sessionId) return;
    const p = m.params;
    if (m.method === 'Runtime.consoleAPICalled') {
      if (p.type === 'error' || p.type === 'assert') result.consoleErrors.push(textOf(p.args));
      else if (p.type === 'warning') result.consoleWarnings.push(textOf(p.args));
    } else if (m.method === 'Runtime.exceptionThrown') {
      const d = p.exceptionDetails;
      result.exceptions.push(`${d.text} ${d.exception ? d.exception.description || '' : ''} at ${d.url || ''}:${d.lineNumber}`);
    } else if (m.method === 'Log.entryAdded') {
      if (p.entry.level === 'error') result.consoleErrors.push(`${p.entry.source}: ${p.entry.text} ${p.entry.url || ''}`);
      else if (p.entry.level === 'warning') result.consoleWarnings.push(`${p.entry.source}: ${p.entry.text}`);
    } else if (m.method === 'Network.requestWillBeSent') {
      const u = p.request.url;
      if (!u.startsWith('file:') && !u.startsWith('data:') && !u.startsWith('blob:') && u !== 'about:blank') {
        result.requests.push(u);
      }
    } else if (m.method === 'Network.loadingFailed') {
      result.failedLoads.push(`${p.errorText} (request ${p.requestId})`);
    }
  });
  await send('Runtime.enable', {}, sessionId);
  await send('Log.enable', {}, sessionId);
  await send('Network.enable', {}, sessionId);
  await send('Page.enable', {}, sessionId);
  await send('Emulation.setDeviceMetricsOverride',
    { width, height, deviceScaleFactor: 1, mobile: false }, sessionId);
  await send('Page.navigate', { url: result.url }, sessionId);

  const evaluate = async (expression) => {
    const r = await send('Runtime.evaluate', { expression, returnByValue: true }, sessionId);
    return r.result.value;
  };
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const state = await evaluate(`({rendered: document.documentElement.getAttribute('data-plots-rendered'),
                                     error: document.documentElement.getAttribute('data-plot-error')})`);
    if (state && (state.rendered !== null || state.error !== null)) {
      result.rendered = state.rendered === null ? null : Number(state.rendered);
      result.plotError = state.error;
      break;
    }
    if (Date.now() > deadline) { result.plotError = `timed out after ${timeoutMs} ms`; break; }
    await sleep(200);
  }
  await sleep(800);  // let WebGL draw its first frame before the screenshot
  // What Plotly drew from, per trace (after it decoded the typed arrays): the number of points,
  // the first and last (x, y), and the largest finite y with its x.
  const samples = `((t) => {
      const x = t.x || [], y = t.y || [], n = Math.min(x.length, y.length);
      let k = -1;
      for (let i = 0; i < n; ++i) if (Number.isFinite(y[i]) && (k < 0 || y[i] > y[k])) k = i;
      return {name: t.name, type: t.type, n, typed: ArrayBuffer.isView(y),
              x0: x[0], y0: y[0], xLast: x[n - 1], yLast: y[n - 1],
              yMax: k < 0 ? null : y[k], xAtMax: k < 0 ? null : x[k]};
    })`;
  result.plots = await evaluate(`Array.from(document.querySelectorAll('div.plot')).map((d) => ({
      samples: Array.isArray(d._fullData) ? d._fullData.map(${samples}) : [],
      id: d.id,
      plotly: d.classList.contains('js-plotly-plot'),
      traces: Array.isArray(d.data) ? d.data.length : 0,
      svgs: d.querySelectorAll('svg.main-svg').length,
      lines: d.querySelectorAll('path.js-line').length,
      canvases: d.querySelectorAll('canvas').length,
      scene: !!(d._fullLayout && d._fullLayout.scene && d._fullLayout.scene._scene),
      noWebgl: /WebGL is not supported/i.test(d.textContent || ''),
      heightPx: d.getBoundingClientRect().height,
    }))`);
  result.title = await evaluate('document.title');
  const shotParams = { format: 'png' };
  if (fullPage && fullPage.startsWith('#')) {  // a viewport shot scrolled to an element
    await evaluate(`document.querySelector('${fullPage}').scrollIntoView(); 0`);
    await sleep(300);
  } else if (fullPage === 'full') {
    const h = await evaluate('document.documentElement.scrollHeight');
    shotParams.clip = { x: 0, y: 0, width, height: h, scale: 1 };
    shotParams.captureBeyondViewport = true;
  }
  const shot = await send('Page.captureScreenshot', shotParams, sessionId);
  writeFileSync(pngPath, Buffer.from(shot.data, 'base64'));
  result.screenshot = resolve(pngPath);
  await send('Browser.close').catch(() => {});
}

let code = 2;
const watchdog = setTimeout(() => {
  result.plotError = result.plotError || 'the browser did not answer';
  finish(2);
}, timeoutMs + 30000);

function finish(c) {
  clearTimeout(watchdog);
  try { browser.kill('SIGKILL'); } catch (e) { /* already gone */ }
  try { rmSync(userDir, { recursive: true, force: true }); } catch (e) { /* best effort */ }
  if (c === 2) result.browserStderr = browserStderr;
  process.stdout.write(JSON.stringify(result, null, 1) + '\n');
  process.exit(c);
}

browser.on('error', (e) => { result.plotError = `cannot start ${chromium}: ${e.message}`; finish(2); });
main().then(() => {
  const clean = result.consoleErrors.length === 0 && result.exceptions.length === 0 &&
    result.failedLoads.length === 0 && result.requests.length === 0 && result.plotError === null &&
    result.rendered !== null;
  code = clean ? 0 : 1;
  finish(code);
}, (e) => {
  result.plotError = `DevTools protocol: ${e.message}`;
  finish(2);
});
