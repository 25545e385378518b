// Time histories (uPlot, one chart per quantity) and the actions' Gantt bars beneath, all on
// one time axis: zooming one chart zooms all; events are dashed vertical marks.
import uPlot from 'uplot';
import { SERIES_COLOURS, el, outcomeColour, timeUnit, fmt } from './common.js';

function eventTimes(data) {
  // Starts and ends of actions (WAIT→ACT, →END) and any other non-running transition.
  const set = new Set();
  for (const e of data.events) if (e.to === 'ACT' || e.to === 'END' || e.from === 'READY') set.add(e.t);
  return [...set].sort((a, b) => a - b);
}

// The replay's time, drawn as a red line in every chart (set by the 3D view's slider).
export const cursor = { t: null };

function markEvents(times, tu) {
  return (u) => {
    if (cursor.t !== null) {
      const x = Math.round(u.valToPos(cursor.t * tu.factor, 'x', true)) + 0.5;
      u.ctx.save();
      u.ctx.strokeStyle = 'rgba(211,47,47,0.8)';
      u.ctx.lineWidth = 1.5;
      u.ctx.beginPath(); u.ctx.moveTo(x, u.bbox.top); u.ctx.lineTo(x, u.bbox.top + u.bbox.height); u.ctx.stroke();
      u.ctx.restore();
    }
    const ctx = u.ctx, { top, height } = u.bbox;
    ctx.save();
    ctx.strokeStyle = 'rgba(120,120,120,0.55)';
    ctx.setLineDash([4, 4]);
    ctx.lineWidth = 1;
    for (const t of times) {
      const x = Math.round(u.valToPos(t * tu.factor, 'x', true)) + 0.5;
      if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
      ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
    }
    ctx.restore();
  };
}

export function renderPlots(root, ganttRoot, noteRoot, data) {
  const tu = timeUnit(data.t1);
  const width = Math.max(400, root.clientWidth - 2);
  const times = eventTimes(data);
  const charts = [];
  let syncing = false;
  const syncScales = (u, key) => {
    if (key !== 'x' || syncing) return;
    syncing = true;
    const { min, max } = u.scales.x;
    for (const o of charts) if (o !== u) o.setScale('x', { min, max });
    syncing = false;
  };
  const xRange = [data.t0 * tu.factor, data.t1 * tu.factor];
  for (const c of data.charts) {
    const box = el('div', { class: 'chart', 'data-chart': c.id });
    root.appendChild(box);
    if (!c.y.length) { box.appendChild(el('div', { class: 'note' }, `${c.title}: ${c.note || 'nothing to plot'}`)); continue; }
    const t = c.t.map(x => x * tu.factor);
    const series = [{ label: `time [${tu.name}]` }];
    c.labels.forEach((l, i) => series.push({ label: l, stroke: SERIES_COLOURS[i % SERIES_COLOURS.length], width: 1.5,
      value: (u, v) => v === null ? '–' : `${fmt(v, 5)} ${c.unit}` }));
    const opts = {
      title: `${c.title} [${c.unit}]` + (c.note ? ` (${c.note})` : ''), width, height: 190,
      cursor: { sync: { key: 'scn' } }, scales: { x: { time: false, range: xRange } },
      axes: [{ label: `time [${tu.name}]`, size: 40 }, { size: 64 }], series,
      hooks: { draw: [markEvents(times, tu)], setScale: [syncScales] },
    };
    charts.push(new uPlot(opts, [t, ...c.y], box));
  }
  renderGantt(ganttRoot, data, width, tu, times, charts, syncScales, xRange);
  const shown = data.charts.reduce((n, c) => n + c.t.length, 0);
  noteRoot.textContent = `${data.samples} samples; plotted ${shown} points (min and max per pixel column kept). ` +
    `${data.events_total} actor transitions in events.jsonl, ${data.events_kept} outside the Δt steps of running actions` +
    (data.events_marked < data.events_kept ? `, the first ${data.events_marked} marked` : '') + '.';
  return charts;
}

function renderGantt(root, data, width, tu, times, charts, syncScales, xRange) {
  const actions = data.summary.actions || [];
  const rowH = 22, n = Math.max(actions.length, 1);
  const end = data.summary.end_time ?? data.t1;
  const draw = (u) => {
    const ctx = u.ctx;
    ctx.save();
    ctx.font = `${Math.round(11 * devicePixelRatio)}px system-ui, sans-serif`;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    actions.forEach((a, i) => {
      const y0 = u.valToPos(n - i - 0.15, 'y', true), y1 = u.valToPos(n - i - 0.85, 'y', true);
      const midY = (y0 + y1) / 2;
      if (a.start === null || a.start === undefined) {
        ctx.fillStyle = '#888';
        ctx.fillText(`${a.id}: ${a.outcome}`, u.bbox.left + 4, midY);
        return;
      }
      const s = u.valToPos(a.start * tu.factor, 'x', true);
      const e = u.valToPos(((a.end ?? end)) * tu.factor, 'x', true);
      ctx.fillStyle = outcomeColour(a.outcome);
      ctx.fillRect(s, y0, Math.max(e - s, 2), y1 - y0);
      ctx.fillStyle = '#111';
      const label = `${a.id} ${a.title || ''}`;
      ctx.fillText(label, Math.min(Math.max(s, u.bbox.left) + 4, u.bbox.left + u.bbox.width - ctx.measureText(label).width), midY);
    });
    ctx.restore();
    markEvents(times, tu)(u);
  };
  const opts = {
    width, height: 40 + rowH * n, cursor: { sync: { key: 'scn' }, points: { show: false } }, legend: { show: false },
    scales: { x: { time: false, range: xRange }, y: { range: [0, n] } },
    axes: [{ label: `time [${tu.name}]`, size: 40 }, { size: 64, values: () => [], grid: { show: false }, ticks: { show: false } }],
    series: [{}, { show: false }], hooks: { draw: [draw], setScale: [syncScales] },
  };
  charts.push(new uPlot(opts, [[xRange[0], xRange[1]], [null, null]], root));
}
