// The verdict table from summary.json's `verdict` (docs/report.md), or "no checks declared".
import { el, fmt, seconds } from './common.js';

export function renderVerdict(root, data) {
  const v = data.verdict;
  root.textContent = '';
  if (!v || !Array.isArray(v.checks) || v.checks.length === 0) {
    root.appendChild(el('p', { id: 'no-checks' }, 'no checks declared'));
  } else {
    const status = v.status || (v.checks.some(c => c.status === 'FAIL') ? 'FAIL' : v.checks.some(c => c.status === 'WARN') ? 'WARN' : 'PASS');
    root.appendChild(el('p', { class: status, id: 'verdict-status' }, `Verdict: ${status}`));
    const t = el('table', { class: 'verdict' });
    const head = el('tr');
    for (const h of ['check', 'subject', 'value', 'limit', 'unit', 'margin', 'time of worst', 'status']) head.appendChild(el('th', {}, h));
    t.appendChild(head);
    for (const c of v.checks) {
      const tr = el('tr', { class: c.status || '' });
      tr.appendChild(el('td', {}, c.name ?? ''));
      tr.appendChild(el('td', {}, c.subject ?? ''));
      tr.appendChild(el('td', { class: 'num' }, fmt(c.value)));
      tr.appendChild(el('td', { class: 'num' }, fmt(c.limit)));
      tr.appendChild(el('td', {}, c.unit ?? ''));
      tr.appendChild(el('td', { class: 'num' }, typeof c.margin === 'number' ? `${(100 * c.margin).toFixed(1)} %` : '–'));
      tr.appendChild(el('td', { class: 'num' }, seconds(c.time_of_worst)));
      tr.appendChild(el('td', {}, c.status ?? ''));
      t.appendChild(tr);
    }
    root.appendChild(t);
  }
  const w = (v && Array.isArray(v.warnings)) ? v.warnings : [];
  if (w.length) {
    root.appendChild(el('h3', {}, `Warnings (${w.length})`));
    const ul = el('ul', { id: 'warnings' });
    for (const x of w) ul.appendChild(el('li', { class: 'WARN' }, `${x.time !== undefined ? seconds(x.time) + ': ' : ''}${x.subject ? x.subject + ': ' : ''}${x.message ?? x.kind ?? ''}`));
    root.appendChild(ul);
  }
}
