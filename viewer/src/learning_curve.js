// A result's learning curve: mean attempts per insertion with 95 % confidence bands per group (uPlot).
import uPlot from 'uplot';
import { width } from './charts.js';

const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#17becf'];

/// Mean attempts per insertion with the 95 % band, one colour per group (policy), from summary.json.
export function learningCurve(container, summary) {
  container.textContent = '';
  const groups = summary.groups || [];
  if (groups.length === 0) return null;
  const n = Math.max(...groups.map((g) => g.curve.mean_attempts.length));
  const x = Array.from({ length: n }, (_, i) => i);
  const data = [x], series = [{}], bands = [];
  groups.forEach((g, i) => {
    const color = COLORS[i % COLORS.length];
    const pad = (a) => x.map((k) => (k < a.length ? a[k] : null));
    const base = series.length;
    data.push(pad(g.curve.mean_attempts), pad(g.curve.ci95.map((c) => c[1])), pad(g.curve.ci95.map((c) => c[0])));
    series.push({ label: g.name, stroke: color, width: 2 },
      { label: `${g.name} 95 % hi`, stroke: color + '55', width: 0.5 },
      { label: `${g.name} 95 % lo`, stroke: color + '55', width: 0.5 });
    bands.push({ series: [base + 1, base + 2], fill: color + '30' });
  });
  if (summary.paper && summary.paper.checkpoints) {
    const p = x.map(() => null);
    summary.paper.checkpoints.forEach((c, i) => { if (c < n) p[c] = summary.paper.mean_attempts[i]; });
    data.push(p);
    series.push({ label: 'paper (Table II)', stroke: '#000', width: 0, points: { show: true, size: 7, fill: '#000' } });
  }
  return new uPlot({
    width: width(container), height: 260, bands, scales: { x: { time: false } },
    axes: [{ label: 'insertion' }, { label: 'attempts (mean, 95 % CI)' }], series,
  }, data, container);
}
