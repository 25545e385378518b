// The actor graph: actions (coloured by outcome), their trigger edges through `&`/`|`
// collectors and time atoms, guards and the actions they interrupt; laid out by dagre.
import dagre from '@dagrejs/dagre';
import { OUTCOME_COLOURS, outcomeColour, seconds } from './common.js';

const SVG = 'http://www.w3.org/2000/svg';
function svg(tag, attrs = {}, text) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export function buildGraph(data) {
  const g = new dagre.graphlib.Graph({ multigraph: true });
  g.setGraph({ rankdir: 'TB', nodesep: 16, ranksep: 28, marginx: 8, marginy: 8 });
  g.setDefaultEdgeLabel(() => ({}));
  const results = new Map((data.summary.actions || []).map(a => [a.id, a]));
  const model = data.model;
  const actions = model && Array.isArray(model.actions) ? model.actions : (data.summary.actions || []);
  for (const a of actions) {
    const r = results.get(a.id) || {};
    const lines = [a.id, a.title || r.title || '', r.outcome || 'not run',
      r.start !== null && r.start !== undefined ? `${seconds(r.start)} .. ${r.end !== null && r.end !== undefined ? seconds(r.end) : '…'}` : ''];
    g.setNode(a.id, { kind: 'action', lines: lines.filter(Boolean), width: 150, height: 16 + 13 * lines.filter(Boolean).length,
      fill: outcomeColour(r.outcome) });
  }
  let k = 0, edges = 0;
  const link = (from, to, attrs = {}) => { g.setEdge(from, to, attrs, `e${edges++}`); };
  const addTrigger = (t, target) => {
    if (!t) return;
    if (t.kind === 'time') {
      const id = `t${k++}`;
      g.setNode(id, { kind: 'time', lines: [`at ${seconds(t.time)}`], width: 64, height: 22 });
      link(id, target);
    } else if (t.kind === 'action' || t.kind === 'guard') {
      if (!g.hasNode(t.ref)) g.setNode(t.ref, { kind: t.kind, lines: [t.ref], width: 70, height: 26, fill: '#fff' });
      link(t.ref, target);
    } else {
      const id = `c${k++}`;
      g.setNode(id, { kind: 'collector', lines: [t.kind === 'all' ? '&' : '|'], width: 22, height: 22 });
      for (const a of t.args || []) addTrigger(a, id);
      link(id, target);
    }
  };
  if (model && Array.isArray(model.actions)) {
    for (const a of model.actions) addTrigger(a.trigger, a.id);
    for (const gd of model.guards || []) {
      if (!g.hasNode(gd.id)) g.setNode(gd.id, { kind: 'guard', lines: [gd.id], width: 70, height: 26 });
      g.node(gd.id).kind = 'guard';
      g.node(gd.id).lines = [gd.id, gd.hold ? `hold ${seconds(gd.hold)}` : 'guard'];
      g.node(gd.id).height = 40;
      for (const a of gd.interrupts || []) link(gd.id, a, { interrupt: true });
    }
  }
  dagre.layout(g);
  return g;
}

export function renderGraph(root, legend, data) {
  root.textContent = '';
  const g = buildGraph(data);
  const gr = g.graph();
  const W = Math.ceil(gr.width), H = Math.ceil(gr.height);
  const s = svg('svg', { viewBox: `0 0 ${W} ${H}`, width: W, height: H, id: 'actor-graph' });
  s.style.maxWidth = '100%';
  s.style.height = 'auto';
  const defs = svg('defs');
  const marker = svg('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: 'auto-start-reverse' });
  marker.appendChild(svg('path', { d: 'M0,0 L10,5 L0,10 z', fill: '#555' }));
  defs.appendChild(marker);
  s.appendChild(defs);
  for (const e of g.edges()) {
    const ed = g.edge(e);
    const d = ed.points.map((p, i) => `${i ? 'L' : 'M'}${p.x.toFixed(1)},${p.y.toFixed(1)}`).join(' ');
    s.appendChild(svg('path', { d, fill: 'none', stroke: ed.interrupt ? '#c62828' : '#555', 'stroke-width': 1.2,
      'stroke-dasharray': ed.interrupt ? '5 3' : 'none', 'marker-end': 'url(#arrow)', class: 'edge' }));
  }
  for (const id of g.nodes()) {
    const n = g.node(id);
    const x = n.x - n.width / 2, y = n.y - n.height / 2;
    const grp = svg('g', { class: `node ${n.kind}`, 'data-id': id });
    if (n.kind === 'action') {
      grp.appendChild(svg('rect', { x, y, width: n.width, height: n.height, rx: 6, fill: n.fill, 'fill-opacity': 0.18, stroke: n.fill, 'stroke-width': 2 }));
    } else if (n.kind === 'collector') {
      grp.appendChild(svg('rect', { x, y, width: n.width, height: n.height, fill: '#222' }));
    } else if (n.kind === 'guard') {
      grp.appendChild(svg('polygon', { points: `${n.x},${y} ${x + n.width},${n.y} ${n.x},${y + n.height} ${x},${n.y}`, fill: '#fff3e0', stroke: '#ef6c00' }));
    } else {
      grp.appendChild(svg('rect', { x, y, width: n.width, height: n.height, rx: 11, fill: '#f5f5f5', stroke: '#999' }));
    }
    n.lines.forEach((l, i) => grp.appendChild(svg('text', {
      x: n.x, y: n.y + (i - (n.lines.length - 1) / 2) * 13 + 4, 'text-anchor': 'middle',
      fill: n.kind === 'collector' ? '#fff' : '#111', 'font-weight': i === 0 ? 600 : 400,
    }, l)));
    s.appendChild(grp);
  }
  root.appendChild(s);
  legend.textContent = '';
  for (const [name, c] of Object.entries(OUTCOME_COLOURS)) {
    const sp = document.createElement('span');
    const i = document.createElement('i');
    i.style.background = c;
    sp.append(i, name);
    legend.appendChild(sp);
  }
  if (!data.model) legend.append(' (no model.json: trigger edges unknown)');
  return g;
}
