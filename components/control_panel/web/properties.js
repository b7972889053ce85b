// The robot's properties (#robot): the estimate's position, bearing, velocity, acceleration,
// movement, destination, estimator and uncertainty, the engine power, the battery and the
// true pose; the rows of a quiet source stay visible but dimmed (class stale).
//
// Redrawn only when what it shows changed: the states' times change with every state.

import { byId, setText } from './dom.js';
import { isNumber, fixed, formatNumber, movementStateName, changeKey } from './util.js';
import { isQuiet } from './freshness.js';

const NOT_SHOWN = new Set(['utime']);

let rows = null;          // the #robot rows, each with data-row = its source
let drawnKey = null;

function formatUncertainty(u) {
  if (!u) return 'none published';
  const cm = (m2) => (isNumber(m2) && m2 >= 0 ? formatNumber(Math.sqrt(m2) * 100, 1) : '—');
  let text = `σ x ${cm(u.xx)} cm, y ${cm(u.yy)} cm`;
  if (isNumber(u.bearing_sd_deg)) text += `, bearing ${formatNumber(u.bearing_sd_deg, 1)}°`;
  if (isNumber(u.velocity_sd_mps)) text += `, speed ${formatNumber(u.velocity_sd_mps * 100, 1)} cm/s`;
  return text;
}

function formatTruth(truth, estimate) {
  if (!truth || !isNumber(truth.x)) return 'no simulator';
  let text = `${formatNumber(truth.x, 3)}, ${fixed(truth.y, 3)} m, ${fixed(truth.bearing_deg, 1)}°`;
  if (estimate && isNumber(estimate.x)) {
    text += ` (estimate off by ${formatNumber(Math.hypot(estimate.x - truth.x, estimate.y - truth.y) * 100, 1)} cm)`;
  }
  return text;
}

export function drawProperties(state) {
  if (!rows) rows = [...document.querySelectorAll('#robot tr[data-row]')];
  const stale = rows.map((row) => isQuiet(state, row.dataset.row));
  const key = changeKey([state.estimate, state.power, state.battery, state.truth, stale], NOT_SHOWN);
  if (key === drawnKey) return;

  const e = state.estimate;
  setText(byId('prop-x'), e ? `${fixed(e.x, 3)} m` : '—');
  setText(byId('prop-y'), e ? `${fixed(e.y, 3)} m` : '—');
  setText(byId('prop-bearing'), e ? `${fixed(e.bearing_deg, 1)}°` : '—');
  setText(byId('prop-velocity'), e ? `${fixed(e.velocity, 3)} m/s` : '—');
  setText(byId('prop-acceleration'), e ? `${fixed(e.acceleration, 3)} m/s²` : '—');
  setText(byId('prop-state'), e ? movementStateName(e.movement_state) : '—');
  setText(byId('prop-destination'), !e ? '—' : e.destination
    ? `${fixed(e.destination.x, 2)}, ${fixed(e.destination.y, 2)} m` : 'none');
  setText(byId('prop-estimator'), e && e.estimator ? String(e.estimator) : '—');
  let uncertainty = e ? formatUncertainty(e.uncertainty) : '—';
  if (e && (e.late_samples_used || e.late_samples_dropped)) {
    uncertainty += `; late samples ${e.late_samples_used || 0} used, ${e.late_samples_dropped || 0} dropped`;
  }
  setText(byId('prop-uncertainty'), uncertainty);

  const p = state.power;
  setText(byId('prop-power'), p ? `left ${p.left} %, right ${p.right} %` : '—');
  const b = state.battery;
  setText(byId('prop-battery'), b ? `${fixed(b.volts, 2)} V${b.source ? ` (${b.source})` : ''}` : '—');
  setText(byId('prop-truth'), formatTruth(state.truth, e));

  // Last values of a quiet source stay visible but dimmed: they are not current.
  rows.forEach((row, i) => row.classList.toggle('stale', stale[i]));
  drawnKey = key;
}
