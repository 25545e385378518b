// Shared helpers of the report page.
export const OUTCOME_COLOURS = {
  'done': '#2e7d32', 'interrupted': '#ef6c00', 'running': '#1565c0', 'never started': '#9e9e9e', 'failed': '#c62828',
};
export const SERIES_COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf'];

export function outcomeColour(o) { return OUTCOME_COLOURS[o] || '#616161'; }

export function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

// Time unit for the axes: s, min or h, from the run's length.
export function timeUnit(t1) {
  if (t1 > 3 * 3600) return { name: 'h', factor: 1 / 3600 };
  if (t1 > 600) return { name: 'min', factor: 1 / 60 };
  return { name: 's', factor: 1 };
}

export function fmt(x, digits = 4) {
  if (x === null || x === undefined || Number.isNaN(x)) return '–';
  if (typeof x !== 'number') return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a >= 1e6 || a < 1e-3)) return x.toExponential(digits - 1);
  return Number(x.toPrecision(digits)).toString();
}

export function seconds(t) {
  if (t === null || t === undefined) return '–';
  if (t >= 3600) return `${(t / 3600).toFixed(2)} h`;
  if (t >= 60) return `${(t / 60).toFixed(1)} min`;
  return `${t.toFixed(2)} s`;
}
