#!/usr/bin/env node
// Opens a replay page (export replay) in headless Chromium through the DevTools protocol on a pipe
// (plain Node: no packages) and checks it as a user would see it:
//   - no JavaScript error, no network request (the page must work offline from disk);
//   - the page sets window.ringtossReady;
//   - seeked to the release, the page's thrown object and hand are where C++ put them
//     (ringtoss.data.check), and a screenshot shows the thrown object's green at the points the
//     page's own camera projection gives for it; seeked to t = 0 those pixels are not green;
//   - the frame rate while playing (measured in the page) is at least --min-fps;
//   - the file is at most --max-mb.
// usage: node replay_check.js --chromium PATH --page FILE.html --screenshot OUT.png [--min-fps 30] [--max-mb 5]
//        [--shot-at T_S:FILE.png]   (also a screenshot at plan time T_S, e.g. for the docs)
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const zlib = require('zlib');

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  if (i < 0 || i + 1 >= process.argv.length) {
    if (fallback === undefined) throw new Error('missing option ' + name);
    return fallback;
  }
  return process.argv[i + 1];
}
const chromium = option('--chromium');
const page = path.resolve(option('--page'));
const screenshot = option('--screenshot');
const minFps = Number(option('--min-fps', '30'));
const maxMb = Number(option('--max-mb', '5'));
const width = 1280, height = 720;

const failures = [];
function check(ok, message) {
  if (!ok) failures.push(message);
  console.log((ok ? 'ok: ' : 'FAIL: ') + message);
}

// --- PNG decoding (8-bit RGB or RGBA, not interlaced: what Chromium writes) ---
function decodePng(buffer) {
  let pos = 8, w = 0, h = 0, channels = 0;
  const idat = [];
  while (pos < buffer.length) {
    const length = buffer.readUInt32BE(pos);
    const type = buffer.toString('latin1', pos + 4, pos + 8);
    const data = buffer.subarray(pos + 8, pos + 8 + length);
    if (type === 'IHDR') {
      w = data.readUInt32BE(0); h = data.readUInt32BE(4);
      const depth = data[8], color = data[9], interlace = data[12];
      if (depth !== 8 || (color !== 2 && color !== 6) || interlace !== 0) throw new Error('unsupported PNG');
      channels = color === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(data);
    }
    pos += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = w * channels;
  const out = Buffer.alloc(h * stride);
  for (let y = 0; y < h; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 0xff;
    }
  }
  return { width: w, height: h, pixel(x, y) {
    const i = y * stride + x * channels;
    return [out[i], out[i + 1], out[i + 2]];
  } };
}
// The page's colour for the thrown object, shaded: green well above red and blue.
function isThrownGreen([r, g, b]) { return g > 90 && g > r + 40 && g > b + 40; }
// Green anywhere in the 5x5 pixels around a point (the point is on the tube's centre line).
function greenNear(image, p) {
  const x0 = Math.round(p.x), y0 = Math.round(p.y);
  for (let dy = -2; dy <= 2; ++dy) {
    for (let dx = -2; dx <= 2; ++dx) {
      const x = x0 + dx, y = y0 + dy;
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && isThrownGreen(image.pixel(x, y))) return true;
    }
  }
  return false;
}

// --- DevTools protocol over --remote-debugging-pipe (fd 3: to Chromium, fd 4: from it) ---
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'ringtoss-chromium-'));
const browser = spawn(chromium, [
  '--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
  '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--disable-extensions', '--mute-audio', '--hide-scrollbars', '--user-data-dir=' + profile,
  '--window-size=' + width + ',' + height, '--remote-debugging-pipe', 'about:blank',
], { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
let stderr = '';
browser.stderr.on('data', (d) => { stderr += d; });
const toBrowser = browser.stdio[3], fromBrowser = browser.stdio[4];
let nextId = 1, inbox = '';
const pending = new Map(), listeners = [];
fromBrowser.on('data', (chunk) => {
  inbox += chunk.toString('utf8');
  let end;
  while ((end = inbox.indexOf('\0')) >= 0) {
    const message = JSON.parse(inbox.slice(0, end));
    inbox = inbox.slice(end + 1);
    if (message.id && pending.has(message.id)) {
      const { resolve, reject, method } = pending.get(message.id);
      pending.delete(message.id);
      if (message.error) reject(new Error(method + ': ' + message.error.message));
      else resolve(message.result);
    } else if (message.method) {
      listeners.forEach((l) => l(message));
    }
  }
});
function send(method, params = {}, sessionId) {
  const id = nextId++;
  const message = { id, method, params };
  if (sessionId) message.sessionId = sessionId;
  toBrowser.write(JSON.stringify(message) + '\0');
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject, method }));
}
function waitFor(predicate, ms, what) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('timed out waiting for ' + what)), ms);
    listeners.push((m) => { if (predicate(m)) { clearTimeout(timer); resolve(m); } });
  });
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const bytes = fs.statSync(page).size;
  check(bytes <= maxMb * 1e6, 'file size ' + (bytes / 1e6).toFixed(2) + ' MB <= ' + maxMb + ' MB');

  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  const call = (method, params) => send(method, params, sessionId);
  const errors = [], requests = [];
  listeners.push((m) => {
    if (m.sessionId !== sessionId) return;
    if (m.method === 'Runtime.exceptionThrown') {
      const d = m.params.exceptionDetails;
      errors.push('exception: ' + ((d.exception && d.exception.description) || d.text));
    } else if (m.method === 'Runtime.consoleAPICalled' && (m.params.type === 'error' || m.params.type === 'assert')) {
      errors.push('console.error: ' + m.params.args.map((a) => a.value || a.description).join(' '));
    } else if (m.method === 'Log.entryAdded' && m.params.entry.level === 'error') {
      errors.push('log: ' + m.params.entry.text);
    } else if (m.method === 'Network.requestWillBeSent') {
      const url = m.params.request.url;
      if (!/^(file|data|about|blob):/.test(url)) requests.push(url);
    }
  });
  await call('Runtime.enable');
  await call('Log.enable');
  await call('Network.enable');
  await call('Page.enable');
  await call('Emulation.setDeviceMetricsOverride', { width, height, deviceScaleFactor: 1, mobile: false });
  const loaded = waitFor((m) => m.sessionId === sessionId && m.method === 'Page.loadEventFired', 30000, 'the page load');
  await call('Page.navigate', { url: 'file://' + page });
  await loaded;
  const evaluate = async (expression) => {
    const r = await call('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true });
    if (r.exceptionDetails) throw new Error('evaluating ' + expression.slice(0, 60) + ': ' + r.exceptionDetails.text);
    return r.result.value;
  };
  let ready = false;
  for (let i = 0; i < 300 && !ready; ++i) {
    const state = await evaluate('({ ready: window.ringtossReady === true, error: window.ringtossError || null })');
    if (state.error) throw new Error('the page failed: ' + state.error);
    ready = state.ready;
    if (!ready) await sleep(100);
  }
  check(ready, 'the page set window.ringtossReady');
  if (!ready) return;
  const nextFrames = 'new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true))))';

  // At the release: positions against C++'s, then the pixels.
  const at = await evaluate(`(() => {
    const r = window.ringtoss, t = r.data.timeline.release;
    const shown = r.seek(t);
    return { t, shown, check: r.data.check, thrown: r.thrownPosition(), hand: r.linkPosition(r.data.check.hand_link),
             points: r.thrownPoints().map((p) => r.project(p)), mode: r.data.mode, game: r.data.game };
  })()`);
  const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  console.log('page: ' + at.game + ', ' + at.mode + ', release at ' + at.t + ' s');
  check(Math.abs(at.shown - at.check.t) < 1e-9, 'the release frame is kept exactly (t = ' + at.check.t + ' s)');
  check(distance(at.thrown, at.check.thrown) < 2e-5,
        'thrown object at the release: page ' + at.thrown.map((v) => v.toFixed(5)) + ' vs C++ ' + at.check.thrown);
  check(at.hand && distance(at.hand, at.check.hand) < 1e-4,
        'hand link ' + at.check.hand_link + ' from the page\'s kinematics: ' + (at.hand || []).map((v) => v.toFixed(5)) +
        ' vs C++ ' + at.check.hand);
  await evaluate(nextFrames);
  const releaseShot = Buffer.from((await call('Page.captureScreenshot', { format: 'png' })).data, 'base64');
  fs.writeFileSync(screenshot, releaseShot);
  const releaseImage = decodePng(releaseShot);
  const inView = at.points.filter((p) => p.x >= 0 && p.y >= 0 && p.x < releaseImage.width && p.y < releaseImage.height);
  const green = inView.filter((p) => greenNear(releaseImage, p)).length;
  check(inView.length === at.points.length, 'the thrown object is in view at the release (' + inView.length + ' of ' +
        at.points.length + ' points)');
  check(green >= Math.ceil(0.6 * at.points.length),
        'screenshot at the release: thrown-object green at ' + green + ' of ' + at.points.length + ' projected points (' +
        screenshot + ')');

  // At t = 0 the object is elsewhere: the same pixels must not be green.
  await evaluate('window.ringtoss.seek(0)');
  await evaluate(nextFrames);
  const startImage = decodePng(Buffer.from((await call('Page.captureScreenshot', { format: 'png' })).data, 'base64'));
  const stillGreen = inView.filter((p) => greenNear(startImage, p)).length;
  check(stillGreen <= Math.floor(0.2 * at.points.length), 'at t = 0 those pixels are not green (' + stillGreen + ' are)');

  const extra = option('--shot-at', '');
  if (extra) {
    const colon = extra.indexOf(':');
    await evaluate('window.ringtoss.seek(' + Number(extra.slice(0, colon)) + ')');
    await evaluate(nextFrames);
    fs.writeFileSync(extra.slice(colon + 1), Buffer.from((await call('Page.captureScreenshot', { format: 'png' })).data, 'base64'));
  }

  // Software WebGL shares the machine's cores with whatever else runs: the best of up to three
  // 3-second windows.
  let fps = 0;
  for (let i = 0; i < 3 && fps < minFps; ++i) fps = Math.max(fps, await evaluate('window.ringtoss.measureFps(3000)'));
  console.log('frame rate while playing: ' + fps.toFixed(1) + ' frames per second (headless Chromium, ' + width + 'x' +
              height + ', software WebGL)');
  check(fps >= minFps, 'frame rate ' + fps.toFixed(1) + ' >= ' + minFps + ' fps');

  await sleep(100);
  check(errors.length === 0, 'no JavaScript errors' + (errors.length ? ': ' + errors.join('; ') : ''));
  check(requests.length === 0, 'no network requests' + (requests.length ? ': ' + requests.join(', ') : ''));
}

const deadline = setTimeout(() => { failures.push('timed out after 90 s'); finish(); }, 90000);
function finish() {
  clearTimeout(deadline);
  send('Browser.close').catch(() => {});
  setTimeout(() => {
    browser.kill('SIGKILL');
    fs.rmSync(profile, { recursive: true, force: true });
    if (failures.length) {
      console.log(failures.length + ' check(s) failed');
      if (stderr) console.log('chromium stderr (last lines):\n' + stderr.split('\n').slice(-15).join('\n'));
    }
    process.exit(failures.length ? 1 : 0);
  }, 300);
}
browser.on('error', (e) => { failures.push('cannot start ' + chromium + ': ' + e.message); finish(); });
main().then(finish, (e) => { failures.push(e.message); finish(); });
