// F/T traces with the task's decision thresholds and a time cursor (uPlot).
import uPlot from 'uplot';
import { channel } from './recording.js';

/// A chart's width in its panel (at least 200 px, for a panel not laid out yet).
export function width(el) { return Math.max(200, el.clientWidth); }

export class ForceChart {
  constructor(container) {
    this.container = container;
  }

  /// `module`: the trial's task module (tasks/*.js), which adds its own series.
  load(rec, module) {
    this.module = module;
    this.container.textContent = '';
    const n = rec.header.frame_count;
    const t = Array.from(rec.times);
    const fx = new Array(n), fy = new Array(n), fz = new Array(n), mag = new Array(n);
    for (let k = 0; k < n; ++k) {
      const w = channel(rec, k, 'wrench_measured', 6);
      fx[k] = w[0]; fy[k] = w[1]; fz[k] = w[2];
      mag[k] = Math.hypot(w[0], w[1], w[2]);
    }
    const series = [
      {},
      { label: 'fx', stroke: '#9bb7d4', width: 1 },
      { label: 'fy', stroke: '#c7a0d8', width: 1 },
      { label: 'fz', stroke: '#1f77b4', width: 1 },
      { label: '|f|', stroke: '#222', width: 1.5 },
    ];
    const data = [t, fx, fy, fz, mag];
    // The task's decision quantities and thresholds (a series of values, or a constant line).
    for (const extra of this.module.forceSeries(rec, n, (k) => channel(rec, k, 'wrench_measured', 6))) {
      series.push(extra.series);
      data.push(extra.values ?? new Array(n).fill(extra.value));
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
