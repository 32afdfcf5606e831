// F/T traces with the decision thresholds and a time cursor; the result-level learning curve with 95 %
// confidence bands per policy (uPlot).
import uPlot from 'uplot';
import { channel } from './recording.js';

const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#17becf'];

function width(el) { return Math.max(200, el.clientWidth); }

export class ForceChart {
  constructor(container) {
    this.container = container;
  }

  load(rec) {
    this.container.textContent = '';
    const n = rec.header.frame_count;
    const t = Array.from(rec.times);
    const fx = new Array(n), fy = new Array(n), fz = new Array(n), mag = new Array(n);
    for (let k = 0; k < n; ++k) {
      const w = channel(rec, k, 'wrench_measured', 6);
      fx[k] = w[0]; fy[k] = w[1]; fz[k] = w[2];
      mag[k] = Math.hypot(w[0], w[1], w[2]);
    }
    const th = rec.header.thresholds;
    const line = (v) => new Array(n).fill(v);
    const series = [
      {},
      { label: 'fx', stroke: '#9bb7d4', width: 1 },
      { label: 'fy', stroke: '#c7a0d8', width: 1 },
      { label: 'fz', stroke: '#1f77b4', width: 1 },
      { label: '|f|', stroke: '#222', width: 1.5 },
    ];
    const data = [t, fx, fy, fz, mag];
    if (rec.header.task === 'wiping') {
      // The pad's force set point F_d and the contact threshold that ends an approach.
      series.push({ label: 'F_d (set point)', stroke: '#ff7f0e', dash: [6, 4], width: 1 },
        { label: 'contact threshold', stroke: '#222', dash: [6, 4], width: 1 });
      data.push(line(th.contact_force_n), line(th.contact_threshold_n));
    } else {
      // The paper's two decisions: |f| against h1 (contact), the distance to f_d against h2 (success).
      const fd = rec.header.run_header.success_wrench;
      const L = th.torque_length_m;
      const dist = new Array(n);
      for (let k = 0; k < n; ++k) {
        const w = channel(rec, k, 'wrench_measured', 6);
        let s = 0;
        for (let i = 0; i < 6; ++i) s += ((w[i] - fd[i]) / (i < 3 ? 1 : L)) ** 2;
        dist[k] = Math.sqrt(s);
      }
      series.push({ label: '|f − f_d|', stroke: '#ff7f0e', width: 1.5 },
        { label: 'h1 (contact)', stroke: '#222', dash: [6, 4], width: 1 },
        { label: 'h2 (success)', stroke: '#ff7f0e', dash: [6, 4], width: 1 });
      data.push(dist, line(th.contact_threshold_n), line(th.success_threshold_n));
    }
    const opts = {
      width: width(this.container), height: 220,
      legend: { live: false },
      scales: { x: { time: false } },
      axes: [{ label: 'trial time (s)' }, { label: 'N' }],
      series,
    };
    this.plot = new uPlot(opts, data, this.container);
    this.cursor = document.createElement('div');
    this.cursor.className = 'time-cursor';
    this.plot.over.appendChild(this.cursor);
  }

  show(t) {
    if (!this.plot) return;
    this.cursor.style.left = `${this.plot.valToPos(t, 'x')}px`;
  }
}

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
