// In-page checks run when the page is opened with #selftest (tests/report): the result is
// written as JSON into <pre id="selftest"> for `chromium --dump-dom`.
function rect(e) {
  if (!e) return null;
  const r = e.getBoundingClientRect();
  return { x: r.left + window.scrollX, y: r.top + window.scrollY, w: r.width, h: r.height };
}

function canvasPixels(replay) {
  replay.render();
  const gl = replay.renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

export function runSelfTest(r) {
  const out = { ok: true, errors: [] };
  try {
    const canvas = document.querySelector('#scene canvas');
    out.scene = rect(canvas);
    out.plots = [...document.querySelectorAll('#plots .chart canvas')].map(rect);
    out.gantt = rect(document.querySelector('#gantt canvas'));
    out.graph = rect(document.getElementById('actor-graph'));
    out.graph_nodes = document.querySelectorAll('#actor-graph .node').length;
    out.graph_edges = document.querySelectorAll('#actor-graph .edge').length;
    out.verdict_rows = document.querySelectorAll('table.verdict tr').length;
    out.no_checks = !!document.getElementById('no-checks');
    if (r.replay) {
      const slider = document.getElementById('slider');
      const moving = Object.keys(r.data.replay.bodies);
      slider.value = slider.min;
      slider.dispatchEvent(new Event('input'));
      const before = Object.fromEntries(moving.map(n => [n, r.replay.bodyPosition(n)]));
      const pxBefore = canvasPixels(r.replay);
      slider.value = slider.max;
      slider.dispatchEvent(new Event('input'));
      const after = Object.fromEntries(moving.map(n => [n, r.replay.bodyPosition(n)]));
      const pxAfter = canvasPixels(r.replay);
      let changed = 0;
      for (let i = 0; i < pxBefore.length; i += 4) {
        if (pxBefore[i] !== pxAfter[i] || pxBefore[i + 1] !== pxAfter[i + 1] || pxBefore[i + 2] !== pxAfter[i + 2]) changed++;
      }
      out.bodies_before = before;
      out.bodies_after = after;
      out.pixels_changed = changed;
      const d = r.data.replay;
      out.replay_end_expected = Object.fromEntries(moving.map(n => [n, d.bodies[n].slice(d.bodies[n].length - 6, d.bodies[n].length - 3)]));
      out.replay_start_expected = Object.fromEntries(moving.map(n => [n, d.bodies[n].slice(0, 3)]));
      slider.value = slider.min;
      slider.dispatchEvent(new Event('input'));
    } else {
      out.errors.push('no 3D replay');
    }
  } catch (e) {
    out.ok = false;
    out.errors.push(String(e && e.stack || e));
  }
  out.render_ms = r.render_ms;
  out.phases_ms = r.phases;
  out.resources = performance.getEntriesByType('resource').map(e => e.name);
  out.csp_violations = r.violations;
  const pre = document.getElementById('selftest');
  pre.textContent = JSON.stringify(out);
  pre.hidden = false;
}
