// The scn report page: reads the data embedded by `scn report` and draws everything.
// Nothing is fetched: the page's Content-Security-Policy is default-src 'none'.
import { renderVerdict } from './verdict.js';
import { renderPlots, cursor } from './plots.js';
import { renderGraph } from './graph.js';
import { Replay, wireControls } from './scene.js';
import { seconds } from './common.js';
import { runSelfTest } from './selftest.js';

const violations = [];
document.addEventListener('securitypolicyviolation', (e) => violations.push(`${e.violatedDirective} ${e.blockedURI}`));

function main() {
  const started = performance.now();
  const data = JSON.parse(document.getElementById('scn-data').textContent);
  const phases = { parse: performance.now() - started };
  const mark = (name) => { phases[name] = performance.now() - started; };
  const s = data.summary;
  const stats = s.statistics || {};
  document.getElementById('run').textContent =
    `${s.end_reason || ''} at t = ${seconds(s.end_time)}` + (s.ok === false ? ` — FAILED: ${s.error || ''}` : '') +
    ` · ${data.samples} samples` + (stats.integrator ? ` · ${stats.integrator}, ${stats.integrator_steps} steps` : '') +
    (data.timing && data.timing.wall_seconds ? ` · ${data.timing.wall_seconds.toFixed(1)} s wall` : '');
  renderVerdict(document.getElementById('verdict-table'), data);
  const charts = renderPlots(document.getElementById('plots'), document.getElementById('gantt'),
    document.getElementById('events-note'), data);
  mark('plots');
  renderGraph(document.getElementById('graph'), document.getElementById('legend'), data);
  mark('graph');
  let replay = null;
  try {
    replay = new Replay(document.getElementById('scene'), data);
    wireControls(replay, data, charts, cursor);
    if (!data.model) document.getElementById('scene-note').textContent = 'no model.json: bodies drawn as markers, wires left out';
  } catch (e) {
    document.getElementById('scene-note').textContent = `3D view unavailable: ${e.message}`;
  }
  mark('scene');
  window.scnReport = { phases, data, charts, replay, violations, render_ms: performance.now() - started };
  // After the charts' first layout (uPlot sizes its canvases in a later task).
  if (location.hash === '#selftest') setTimeout(() => runSelfTest(window.scnReport), 500);
}

main();
