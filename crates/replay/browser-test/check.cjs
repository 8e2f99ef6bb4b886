// Opens a replay page in headless Chromium (the system's, through puppeteer-core) and checks it:
// no console error, no page error and no network request; the slider ends at the episode length;
// `#t=SECONDS` opens paused at that time; screenshots at t = 0 and t = 5 differ where the robot is;
// every colour of the robot's geoms shows in the frame; → steps, ↑ speeds up, space plays. Exit status 0 when all hold, 1 otherwise.
//
// usage: node check.cjs PAGE.html --duration SECONDS [--shots DIR]
//   PUPPETEER_DIR: folder whose node_modules holds puppeteer-core; CHROMIUM: the browser binary.
'use strict';
const fs = require('fs');
const path = require('path');
const zlib = require('zlib');
const puppeteer = require(path.join(path.resolve(process.env.PUPPETEER_DIR || '.'), 'node_modules', 'puppeteer-core'));

const args = process.argv.slice(2);
const page = path.resolve(args[0]);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const duration = Number(opt('--duration'));
const shots = opt('--shots');
const VIEW = { width: 960, height: 640 };
// A pixel counts as changed above this per-channel difference, a box as changed above this share.
const CHANGED_LEVEL = 24, CHANGED_SHARE = 0.02;
// Pixels of one geom colour that must show in the robot's box.
const MIN_COLOUR_PIXELS = 20;

// A minimal PNG decoder for Chromium's screenshots (8-bit RGB or RGBA, not interlaced).
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('unsupported PNG (bit depth or interlace)');
      channels = { 2: 3, 6: 4 }[data[9]];
      if (!channels) throw new Error('unsupported PNG colour type ' + data[9]);
    } else if (type === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, out = Buffer.alloc(width * height * 3);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)], line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? line[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][f];
      line[i] = (line[i] + pred) & 255;
    }
    for (let x = 0; x < width; x++) for (let k = 0; k < 3; k++) out[3 * (y * width + x) + k] = line[x * channels + k];
    prev = line;
  }
  return { width, height, rgb: out };
}

function clampBox(b, img) {
  const x0 = Math.max(0, Math.floor(b.x0)), y0 = Math.max(0, Math.floor(b.y0));
  const x1 = Math.min(img.width - 1, Math.ceil(b.x1)), y1 = Math.min(img.height - 1, Math.ceil(b.y1));
  return { x0, y0, x1, y1 };
}

function union(a, b) {
  return { x0: Math.min(a.x0, b.x0), y0: Math.min(a.y0, b.y0), x1: Math.max(a.x1, b.x1), y1: Math.max(a.y1, b.y1) };
}

function changedShare(a, b, box) {
  let n = 0, changed = 0;
  for (let y = box.y0; y <= box.y1; y++) {
    for (let x = box.x0; x <= box.x1; x++) {
      const i = 3 * (y * a.width + x);
      n++;
      if (Math.max(Math.abs(a.rgb[i] - b.rgb[i]), Math.abs(a.rgb[i + 1] - b.rgb[i + 1]), Math.abs(a.rgb[i + 2] - b.rgb[i + 2])) > CHANGED_LEVEL) changed++;
    }
  }
  return n ? changed / n : 0;
}

// Pixels in `box` that are a lit or shaded version of colour c: p ≈ k·c with k in [0.4, 1.8].
function colourPixels(img, box, c) {
  const cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  let n = 0;
  for (let y = box.y0; y <= box.y1; y++) {
    for (let x = box.x0; x <= box.x1; x++) {
      const i = 3 * (y * img.width + x), p = [img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]];
      const k = (p[0] * c[0] + p[1] * c[1] + p[2] * c[2]) / Math.max(cc, 1);
      const d = Math.hypot(p[0] - k * c[0], p[1] - k * c[1], p[2] - k * c[2]);
      if (k >= 0.4 && k <= 1.8 && d <= 14) n++;
    }
  }
  return n;
}

const failures = [];
async function main() {
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-sandbox',
      `--window-size=${VIEW.width},${VIEW.height}`],
  });
  try {
    const tab = await browser.newPage();
    await tab.setViewport({ ...VIEW, deviceScaleFactor: 1 });
    const url = 'file://' + page;
    tab.on('console', (m) => { if (m.type() === 'error') failures.push('console error: ' + m.text()); });
    tab.on('pageerror', (e) => failures.push('page error: ' + e.message));
    tab.on('request', (r) => { if (r.url().split('#')[0] !== url) failures.push('network request: ' + r.url()); });
    await tab.goto(url + '#t=0', { waitUntil: 'load' });
    await tab.waitForFunction(() => window.hexapodReplay && window.hexapodReplay.renders > 2, { timeout: 60000 });
    const sliderMax = await tab.$eval('#slider', (s) => Number(s.max));
    if (!(Math.abs(sliderMax - duration) < 1e-6)) failures.push(`slider ends at ${sliderMax} s, the episode lasts ${duration} s`);
    const shoot = async (t) => {
      await tab.evaluate((t) => { location.hash = 't=' + t; }, t);
      await tab.waitForFunction((t) => Math.abs(window.hexapodReplay.time - t) < 1e-9 && !window.hexapodReplay.playing, { timeout: 10000 }, t);
      const n = await tab.evaluate(() => window.hexapodReplay.renders);
      await tab.waitForFunction((n) => window.hexapodReplay.renders >= n + 2, { timeout: 30000 }, n);
      const png = await tab.screenshot({ type: 'png' });
      if (shots) fs.writeFileSync(path.join(shots, `t${t}.png`), png);
      return { img: decodePng(png), boxes: await tab.evaluate(() => window.hexapodReplay.robotBoxes()) };
    };
    const a = await shoot(0), b = await shoot(5);
    const colours = await tab.evaluate(() => window.hexapodReplay.colours);
    // Keyboard as in video players: → one control step, ↑ faster, space plays.
    const dt = await tab.evaluate(() => JSON.parse(document.getElementById('replay-data').textContent).dt);
    await tab.keyboard.press('ArrowRight');
    const stepped = await tab.evaluate(() => window.hexapodReplay.time);
    if (Math.abs(stepped - (5 + dt)) > 1e-9) failures.push(`→ moved to ${stepped} s, expected ${5 + dt} s`);
    await tab.keyboard.press('ArrowUp');
    const speed = await tab.$eval('#speed', (e) => e.value);
    if (speed !== '2') failures.push(`↑ set the speed to ${speed}×, expected 2×`);
    await tab.keyboard.press(' ');
    if (!(await tab.evaluate(() => window.hexapodReplay.playing))) failures.push('space did not start playback');
    for (let r = 0; r < a.boxes.length; r++) {
      const ba = clampBox(a.boxes[r], a.img), bb = clampBox(b.boxes[r], b.img);
      const share = changedShare(a.img, b.img, union(ba, bb));
      console.log(`${a.boxes[r].run}: ${(100 * share).toFixed(1)} % of the robot's box changed between t = 0 and t = 5`);
      if (share < CHANGED_SHARE) failures.push(`${a.boxes[r].run}: frames at t = 0 and t = 5 do not differ where the robot is (${(100 * share).toFixed(2)} %)`);
      for (const [img, box, t] of [[a.img, ba, 0], [b.img, bb, 5]]) {
        for (const c of colours) {
          const n = colourPixels(img, box, c);
          if (n < MIN_COLOUR_PIXELS) failures.push(`${a.boxes[r].run} at t = ${t}: robot colour rgb(${c}) shows on ${n} pixels`);
        }
      }
    }
  } finally {
    await browser.close();
  }
  for (const f of failures) console.log('FAIL ' + f);
  console.log(failures.length ? `replay check: ${failures.length} failure(s) in ${page}` : `replay check: ok (${page})`);
  process.exit(failures.length ? 1 : 0);
}

main().catch((e) => {
  for (const f of failures) console.log('FAIL ' + f);
  console.log('FAIL ' + e.message);
  process.exit(1);
});
