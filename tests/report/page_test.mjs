// The report page in headless Chromium: a short run of the Table 3 arm is reported, then
//  - the screenshot is not blank and the 3D canvas and the plots have drawn pixels;
//  - scripted in the page (#selftest), moving the slider moves the bodies to the poses of
//    the replay's last frame and changes the canvas;
//  - the page makes no network request (in-page resource list, CSP violations, Chromium's
//    own net log);
//  - the verdict table shows summary.json's `verdict`, or "no checks declared".
// Usage: node page_test.mjs <scn> <source dir> <work dir>. Exit 77: skipped.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';

const [scn, src, work] = process.argv.slice(2);
const chromium = ['chromium', 'chromium-browser'].map(c => spawnSync('sh', ['-c', `command -v ${c}`]).stdout.toString().trim()).find(Boolean);
if (!chromium) {
  console.log('SKIPPED: chromium is not installed (bash scripts/setup.sh installs it)');
  process.exit(77);
}
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const W = 1400, H = 1300;
// The browser's own background traffic (updates, spelling dictionaries, accounts) is switched
// off, so that every request left in the net log would be the page's.
const QUIET = ['--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-default-apps',
  '--no-first-run', '--disable-client-side-phishing-detection', '--disable-domain-reliability',
  '--disable-features=SpellCheck,Translate,OptimizationHints,MediaRouter,AutofillServerCommunication,CertificateTransparencyComponentUpdater'];

function runChromium(url, extra) {
  const r = spawnSync(chromium, ['--headless', '--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
    '--hide-scrollbars', ...QUIET, '--force-device-scale-factor=1', `--window-size=${W},${H}`, '--virtual-time-budget=8000',
    `--user-data-dir=${path.join(work, 'profile')}`, ...extra, url], { timeout: 240000, maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`chromium failed (${r.status}): ${r.stderr}`);
  return r.stdout.toString();
}

function selftest(html, netlog) {
  const dom = runChromium(`file://${html}#selftest`, ['--dump-dom', `--log-net-log=${netlog}`, '--net-log-capture-mode=Default']);
  const m = dom.match(/<pre id="selftest"[^>]*>([^<]*)<\/pre>/);
  assert.ok(m, 'the page wrote no self-test result');
  const txt = m[1].replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
  return { result: JSON.parse(txt), dom };
}

// PNG (8-bit RGB or RGBA, not interlaced) → {width, height, channels, pixels}.
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, type = 0, depth = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), kind = buf.toString('ascii', pos + 4, pos + 8), data = buf.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') { width = data.readUInt32BE(0); height = data.readUInt32BE(4); depth = data[8]; type = data[9]; }
    if (kind === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  assert.equal(depth, 8);
  const ch = type === 6 ? 4 : type === 2 ? 3 : 0;
  assert.ok(ch, `PNG colour type ${type}`);
  const raw = zlib.inflateSync(Buffer.concat(idat)), stride = width * ch, out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= ch ? out[y * stride + x - ch] : 0, b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= ch && y > 0 ? out[(y - 1) * stride + x - ch] : 0;
      let v = line[x];
      if (f === 1) v += a; else if (f === 2) v += b; else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) { const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c); v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, ch, pixels: out };
}

function regionStats(img, r) {
  const colours = new Set();
  let nonWhite = 0, blueish = 0, n = 0;
  for (let y = Math.max(0, Math.floor(r.y)); y < Math.min(img.height, r.y + r.h); y++) {
    for (let x = Math.max(0, Math.floor(r.x)); x < Math.min(img.width, r.x + r.w); x++) {
      const i = (y * img.width + x) * img.ch, R = img.pixels[i], G = img.pixels[i + 1], B = img.pixels[i + 2];
      colours.add((R << 16) | (G << 8) | B);
      if (R < 235 || G < 235 || B < 235) nonWhite++;
      if (B > R + 60 && B > G + 20) blueish++;  // the first series' colour, #1f77b4
      n++;
    }
  }
  return { colours: colours.size, nonWhite, blueish, n };
}

const results = path.join(work, 'r');
execFileSync(scn, ['run', path.join(src, 'examples/two_link_arm.scn'), '-o', results, '--until', '10 min', '--record', '1 s', '-q'], { stdio: 'pipe' });
const html = path.join(work, 'report.html');
execFileSync(scn, ['report', results, '--scenario', path.join(src, 'examples/two_link_arm.scn'), '-o', html]);
const page = fs.readFileSync(html, 'utf8');

test('the page is one file with nothing to fetch', () => {
  assert.match(page, /http-equiv="Content-Security-Policy" content="default-src 'none'/);
  assert.doesNotMatch(page, /<script[^>]+src=/);
  assert.doesNotMatch(page, /<link[^>]+href=/);
});

const net = path.join(work, 'netlog.json');
const { result: st } = selftest(html, net);

test('scripted in the page, moving the slider moves the bodies', () => {
  assert.deepEqual(st.errors, []);
  for (const body of ['Link1', 'Link2', 'Block']) {
    const [b, a] = [st.bodies_before[body], st.bodies_after[body]];
    assert.ok(b && a, `${body} is in the replay`);
    st.replay_start_expected[body].forEach((x, i) => assert.ok(Math.abs(b[i] - x) < 1e-9, `${body} starts at the first frame`));
    st.replay_end_expected[body].forEach((x, i) => assert.ok(Math.abs(a[i] - x) < 1e-9, `${body} ends at the last frame`));
  }
  // J1 turns by luff_rate × 10 min = 1 deg about the pivot 2 m up: Link2's origin (the elbow,
  // 20 m out) moves by about 20 m × 1 deg = 0.35 m.
  const d = Math.hypot(...st.bodies_after.Link2.map((x, i) => x - st.bodies_before.Link2[i]));
  assert.ok(d > 0.2 && d < 0.5, `the elbow moved ${d} m`);
  assert.ok(st.pixels_changed > 50, `${st.pixels_changed} canvas pixels changed`);
});

// Requests in a net log made for a page (not the browser's own: those have the initiator
// 'not an origin'), other than file: and data: URLs.
function pageRequests(netlog) {
  const text = fs.readFileSync(netlog, 'utf8').trim();
  let log;
  try { log = JSON.parse(text); } catch { log = JSON.parse(text.replace(/,$/, '') + ']}'); }
  const start = log.constants.logEventTypes.URL_REQUEST_START_JOB;
  return log.events.filter(e => e.type === start && e.params && typeof e.params.url === 'string')
    .filter(e => e.params.initiator !== 'not an origin' || String(e.params.network_isolation_key || '').includes('file://'))
    .map(e => e.params.url).filter(u => !/^(file|data|blob|about):/.test(u));
}

test('the page makes no network request', () => {
  assert.deepEqual(st.resources, []);
  assert.deepEqual(st.csp_violations, []);
  assert.deepEqual(pageRequests(net), [], 'requests made for the page');
  // The same check sees a page that does fetch something.
  const leak = path.join(work, 'leak.html'), leakLog = path.join(work, 'leak-netlog.json');
  fs.writeFileSync(leak, '<!DOCTYPE html><img src="http://example.invalid/x.png">');
  runChromium(`file://${leak}`, ['--dump-dom', `--log-net-log=${leakLog}`]);
  assert.deepEqual(pageRequests(leakLog), ['http://example.invalid/x.png']);
});

test('the actor graph has the scenario\'s triggers', () => {
  // 6 actions, 2 time atoms (A1, A2 at 0 min), 2 `&` collectors (A3, A6) = 10 nodes;
  // edges: 2 time, A1/A2 → &, & → A3, A3 → A4, A3 → A5, A4/A5 → &, & → A6 = 10.
  assert.equal(st.graph_nodes, 10);
  assert.equal(st.graph_edges, 10);
  assert.ok(st.no_checks, 'no verdict: "no checks declared"');
  assert.match(page, /no checks declared/);
});

test('the screenshot shows the canvas and the plots', () => {
  const png = path.join(work, 'report.png');
  runChromium(`file://${html}`, [`--screenshot=${png}`]);
  const img = decodePng(fs.readFileSync(png));
  assert.equal(img.width, W);
  const all = regionStats(img, { x: 0, y: 0, w: img.width, h: img.height });
  assert.ok(all.colours > 200, `the screenshot has ${all.colours} colours`);
  const scene = regionStats(img, st.scene);
  assert.ok(scene.colours > 50 && scene.nonWhite > 0.01 * scene.n, `3D canvas: ${JSON.stringify(scene)}`);
  assert.ok(st.plots.length >= 3, `${st.plots.length} plots`);
  for (const r of st.plots.filter(r => r.y + r.h < H)) {
    const s = regionStats(img, r);
    assert.ok(s.blueish > 100, `plot at y=${r.y}: ${JSON.stringify(s)}`);
  }
  const gantt = regionStats(img, st.gantt);
  assert.ok(gantt.nonWhite > 500, `Gantt: ${JSON.stringify(gantt)}`);
});

test('the verdict table shows summary.json\'s verdict', () => {
  const sum = JSON.parse(fs.readFileSync(path.join(results, 'summary.json'), 'utf8'));
  sum.verdict = { status: 'FAIL', checks: [
    { name: 'hook load', subject: 'W1', value: 4.9e5, limit: 4e5, unit: 'N', margin: -0.225, time_of_worst: 5.0, status: 'FAIL' },
    { name: 'tilt', subject: 'Block', value: 0.5, limit: 2, unit: 'deg', margin: 0.75, time_of_worst: 3.0, status: 'PASS' }],
    warnings: [{ kind: 'slack', subject: 'W1', time: 1.0, message: 'wire went slack' }] };
  fs.writeFileSync(path.join(results, 'summary.json'), JSON.stringify(sum));
  const html2 = path.join(work, 'verdict.html');
  execFileSync(scn, ['report', results, '--scenario', path.join(src, 'examples/two_link_arm.scn'), '-o', html2]);
  const { result, dom } = selftest(html2, path.join(work, 'netlog2.json'));
  assert.equal(result.verdict_rows, 3);
  assert.equal(result.no_checks, false);
  assert.match(dom, /<tr class="FAIL"><td>hook load<\/td><td>W1<\/td>/);
  assert.match(dom, /-22\.5 %/);
  assert.match(dom, /wire went slack/);
});
