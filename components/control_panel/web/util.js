// Helpers without the DOM: numbers, times and names as the page writes them.
//
// Every number the page shows goes through formatNumber, so that a value that rounds to
// zero reads "0.000" and never "-0.000" (an estimate at rest jitters around zero), and so
// that such a text does not flicker between the two with every update.

export const HISTORY_MS = 60000;      // trails and plots keep the last minute
export const SAMPLE_GAP_MS = 1000;    // samples come 10 a second: a longer gap is missing data, drawn as a gap

const COMPONENT_STATES = ['', 'INSTALLED', 'RESOLVED', 'STARTING', 'ACTIVE', 'STOPPING', 'UNINSTALLED', 'FAILED'];
const MOVEMENT_STATES = ['STOPPED', 'FORWARD', 'BREAKING', 'ROTATE_LEFT', 'ROTATE_RIGHT', 'REVERSE'];

export function isNumber(v) {
  return typeof v === 'number' && Number.isFinite(v);
}

// v.toFixed(digits) without a negative zero: "-0.000" becomes "0.000".
export function formatNumber(v, digits) {
  const text = v.toFixed(digits);
  return text.charCodeAt(0) === 45 && /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

// A number for the page, or "—" when there is none.
export function fixed(v, digits) {
  return isNumber(v) ? formatNumber(v, digits) : '—';
}

// Local wall-clock time as HH:MM:SS (24 h), whatever the browser's locale would print.
export function clockTime(ms) {
  const d = new Date(ms);
  const two = (n) => String(n).padStart(2, '0');
  return `${two(d.getHours())}:${two(d.getMinutes())}:${two(d.getSeconds())}`;
}

export function escapeHtml(text) {
  return String(text ?? '').replace(/[&<>"']/g,
    (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}

export function basename(path) {
  return String(path).split('/').pop();
}

export function componentStateName(state) {
  return typeof state === 'number' ? (COMPONENT_STATES[state] || String(state)) : String(state ?? '');
}

export function movementStateName(state) {
  return typeof state === 'number' ? (MOVEMENT_STATES[state] || String(state)) : String(state ?? '—');
}

// A cheap text that changes when value changes, leaving out the fields named in skip (the
// ages and timestamps that change with every update but not what a part draws): a part
// whose key is the one it drew last has nothing to do.
export function changeKey(value, skip) {
  return JSON.stringify(value, (name, v) => (skip.has(name) ? undefined : v)) ?? '';
}
