// The plots: the last 60 s of velocity, bearing error (the bearing to the destination minus
// the robot's) and distance to go, as small SVG line plots from the sample history, each
// with its newest value in its caption.
//
// The plots are redrawn together, when a sample came or time moved on so that old data
// scrolls out: at most every PLOT_EVERY_MS while the newest values change (a few times a
// second is plenty for a minute of data), and at most every SCROLL_EVERY_MS while they stay
// (the robot stands: the lines only scroll, about 4 px a second).
// The y axis has at most three labels (its ends and 0), none of them "-0", and never two
// so close that they overlap.

import { byId, svgElement, setAttrs, setText } from './dom.js';
import { HISTORY_MS, isNumber, formatNumber } from './util.js';
import { sampleHistory, newestSampleTime, isGap } from './samples.js';

const PLOT_EVERY_MS = 250;
const SCROLL_EVERY_MS = 1000;
const PLOT_W = 300, PLOT_H = 78;
const PLOT_BOX = { left: 38, right: PLOT_W - 6, top: 6, bottom: PLOT_H - 15 };
const LABEL_GAP = 9;    // px between two labels' baselines: the labels' font size (9 px)

const PLOTS = [
  { id: 'plot-velocity', key: 'velocity', unit: 'm/s', digits: 3, minSpan: 0.1 },
  { id: 'plot-bearing-error', key: 'bearing_error_deg', unit: '°', digits: 1, minSpan: 10, symmetric: true, limit: 180 },
  { id: 'plot-distance', key: 'distance_m', unit: 'm', digits: 2, minSpan: 1 },
];

const drawn = { at: -Infinity, version: -1, nowMs: -Infinity, newest: '' };

// 1, 2, 2.5, 5 times a power of ten, at least v.
function niceCeil(v) {
  if (!(v > 0)) return 1;
  const power = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * power >= v * (1 - 1e-9)) return m * power;
  return 10 * power;
}

// The y range: always including 0, never narrower than minSpan, ends on nice numbers.
// Values that the caption would show as 0 count as 0 (an estimate at rest jitters around
// it), and so do those of a sign whose extent is within 2 % of the other's. When the data
// has both signs the smaller side gets at least a quarter of the plot, so that 0 and that
// end are labelled apart.
function plotRange(values, plot) {
  const tiny = 0.5 * 10 ** -plot.digits;
  let lo = 0, hi = 0;
  for (const v of values) {
    if (v < -tiny && v < lo) lo = v;
    if (v > tiny && v > hi) hi = v;
  }
  if (plot.symmetric) {
    let m = niceCeil(Math.max(-lo, hi, plot.minSpan));
    if (plot.limit) m = Math.min(m, plot.limit);
    return { lo: -m, hi: m };
  }
  // A side within 2 % of the other is within a pixel of 0: drawn at 0, it needs no room.
  if (-lo < hi * 0.02) lo = 0;
  if (hi < -lo * 0.02) hi = 0;
  if (lo === 0) return { lo: 0, hi: niceCeil(Math.max(hi, plot.minSpan)) };
  if (hi === 0) return { lo: -niceCeil(Math.max(-lo, plot.minSpan)), hi: 0 };
  let below = niceCeil(-lo), above = niceCeil(Math.max(hi, plot.minSpan / 2));
  below = Math.max(below, niceCeil(above / 3));
  above = Math.max(above, niceCeil(below / 3));
  return { lo: -below, hi: above };
}

function initPlot(plot) {
  const svg = byId(plot.id);
  setAttrs(svg, { viewBox: `0 0 ${PLOT_W} ${PLOT_H}`, preserveAspectRatio: 'xMidYMid meet', role: 'img' });
  const { left, right, top, bottom } = PLOT_BOX;
  svg.appendChild(svgElement('rect', { class: 'frame', x: left, y: top, width: right - left, height: bottom - top }));
  plot.zero = svg.appendChild(svgElement('line', { class: 'zero', x1: left, x2: right }));
  plot.line = svg.appendChild(svgElement('path', { class: 'data', d: '' }));
  plot.hiLabel = svg.appendChild(svgElement('text', { x: left - 3, y: top + 7, 'text-anchor': 'end' }));
  plot.loLabel = svg.appendChild(svgElement('text', { x: left - 3, y: bottom, 'text-anchor': 'end' }));
  plot.zeroLabel = svg.appendChild(svgElement('text', { x: left - 3, 'text-anchor': 'end' }));
  const xLabels = [[left, 'start', '-60 s'], [(left + right) / 2, 'middle', '-30 s'], [right, 'end', 'now']];
  for (const [x, anchor, text] of xLabels) {
    svg.appendChild(svgElement('text', { x, y: PLOT_H - 3, 'text-anchor': anchor, class: 'time' })).textContent = text;
  }
  plot.now = byId(`${plot.id}-now`);
}

export function initPlots() {
  PLOTS.forEach(initPlot);
}

// An axis value with as few decimals as show it (0.25, not 0.3; 0.1, not 0.10), at most 3.
function axisValue(v, plot) {
  let digits = 0;
  while (digits < 3 && Math.abs(v - Number(v.toFixed(digits))) > Math.abs(v) * 1e-6) digits++;
  return `${formatNumber(v, digits)}${plot.unit === '°' ? '°' : ''}`;
}

function drawPlot(plot, samples, nowMs) {
  const { left, right, top, bottom } = PLOT_BOX;
  const values = samples.map((s) => s[plot.key]).filter(isNumber);
  const { lo, hi } = plotRange(values, plot);
  const xOf = (t) => left + (t - (nowMs - HISTORY_MS)) / HISTORY_MS * (right - left);
  const yOf = (v) => bottom - (Math.min(Math.max(v, lo), hi) - lo) / (hi - lo) * (bottom - top);

  let d = '', pen = 'M', previous = null;
  for (const s of samples) {
    const v = s[plot.key];
    if (isGap(previous, s)) pen = 'M';
    previous = s;
    if (!isNumber(v) || s.t_ms < nowMs - HISTORY_MS) { pen = 'M'; continue; }
    d += `${pen}${xOf(s.t_ms).toFixed(1)} ${yOf(v).toFixed(1)}`;
    pen = 'L';
  }
  setAttrs(plot.line, { d });

  // The labels' baselines: hi at top + 7, lo at bottom, 0 just below its line.
  const zeroY = yOf(0);
  const zeroLabelY = zeroY + 3;
  const zeroInside = lo < 0 && hi > 0;
  const zeroLabelled = zeroInside && zeroLabelY - (top + 7) >= LABEL_GAP && bottom - zeroLabelY >= LABEL_GAP;
  setAttrs(plot.zero, { y1: zeroY.toFixed(1), y2: zeroY.toFixed(1), visibility: zeroInside ? 'visible' : 'hidden' });
  setAttrs(plot.zeroLabel, { y: zeroLabelY.toFixed(1), visibility: zeroLabelled ? 'visible' : 'hidden' });
  setText(plot.zeroLabel, axisValue(0, plot));
  setText(plot.hiLabel, axisValue(hi, plot));
  setText(plot.loLabel, axisValue(lo, plot));

  const newest = samples.length ? samples[samples.length - 1][plot.key] : null;
  setText(plot.now, isNumber(newest) ? `${formatNumber(newest, plot.digits)}${plot.unit === '°' ? '' : ' '}${plot.unit}` : '—');
}

// The newest sample's values as the captions show them (and whether a history was loaded since).
function newestValues(samples) {
  const s = samples[samples.length - 1];
  if (!s) return '';
  return `${sampleHistory.loads} ${PLOTS.map((p) => (isNumber(s[p.key]) ? formatNumber(s[p.key], p.digits) : '')).join(' ')}`;
}

export function drawPlots(state) {
  const nowMs = Math.max(isNumber(state.server_time_ms) ? state.server_time_ms : -Infinity, newestSampleTime());
  if (!isNumber(nowMs)) return;
  if (sampleHistory.version === drawn.version && nowMs === drawn.nowMs) return;
  const samples = sampleHistory.samples;
  const newest = newestValues(samples);
  const since = performance.now() - drawn.at;
  if (since < PLOT_EVERY_MS || (newest === drawn.newest && since < SCROLL_EVERY_MS)) return;
  for (const plot of PLOTS) drawPlot(plot, samples, nowMs);
  drawn.at = performance.now();
  drawn.version = sampleHistory.version;
  drawn.nowMs = nowMs;
  drawn.newest = newest;
}
