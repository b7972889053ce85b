// Freshness: whether a source (the estimate, the true pose, the engine power, the battery,
// each host, writer, adaptation and driver, a fleet's traffic and dispatcher) is heard. Every [data-source=NAME] element says
// "live" (class live), "no data yet" (classes quiet never) or, with class quiet, "no data
// since HH:MM:SS", so that the last values of a source gone quiet are never shown as if they
// were current. Without class live a marker is drawn neutral (panel.css), as the markup's
// "no data yet" is before the first state.

import { escapeHtml, clockTime, isNumber } from './util.js';
import { setText } from './dom.js';

const list = (v) => (Array.isArray(v) ? v : []);

// The {heard_ms, quiet} of a source by its data-source name.
export function sourceInfo(state, name) {
  const find = (items, key, value) => list(items).find((item) => String(item[key]) === value);
  const colon = name.indexOf(':');
  if (colon < 0) return state.sources ? state.sources[name] : undefined;
  const kind = name.slice(0, colon), id = name.slice(colon + 1);
  if (kind === 'host') return find(state.hosts, 'name', id);
  if (kind === 'dbwriter') return find(state.dbwriters, 'name', id);
  if (kind === 'adaptation') return find(state.adaptation, 'instance', id);
  if (kind === 'hardware') return find(state.hardware, 'instance', id);
  if (kind === 'fleet') return state.fleet ? state.fleet[id] || undefined : undefined;   // traffic, dispatcher
  return undefined;
}

// Never heard: "no data yet" (also quiet: nothing current to show). Quiet: since when.
export function freshnessOf(info) {
  const heard = info && isNumber(info.heard_ms) && info.heard_ms > 0;
  if (!heard) return { text: 'no data yet', quiet: true, never: true };
  if (info.quiet) return { text: `no data since ${clockTime(info.heard_ms)}`, quiet: true, never: false };
  return { text: 'live', quiet: false, never: false };
}

// Whether the source of that data-source name is quiet (or never heard).
export function isQuiet(state, name) {
  return freshnessOf(sourceInfo(state, name)).quiet;
}

// The marker as HTML, for the sections that are written as HTML text.
export function freshnessSpan(sourceName, info) {
  const f = freshnessOf(info);
  return `<span class="freshness${f.quiet ? ' quiet' : ' live'}${f.never ? ' never' : ''}" ` +
    `data-source="${escapeHtml(sourceName)}">${escapeHtml(f.text)}</span>`;
}

// What every marker would say: the same key, the same markers. The ages change with every
// state, what the markers say only when a source goes quiet or comes back.
function freshnessKey(state) {
  const parts = [];
  const add = (name, info) => parts.push(name, freshnessOf(info).text);
  for (const [name, info] of Object.entries(state.sources || {})) add(name, info);
  for (const h of list(state.hosts)) add(`host:${h.name}`, h);
  for (const w of list(state.dbwriters)) add(`dbwriter:${w.name}`, w);
  for (const a of list(state.adaptation)) add(`adaptation:${a.instance}`, a);
  for (const h of list(state.hardware)) add(`hardware:${h.instance}`, h);
  for (const name of ['traffic', 'dispatcher']) if (state.fleet) add(`fleet:${name}`, state.fleet[name]);
  return parts.join('\n');
}

let drawnKey = null;

// Updates every [data-source] element; domChanged: markers may have been added since (a new
// host), so they are all visited even when the key is the same.
export function updateFreshnessMarkers(state, domChanged) {
  const key = freshnessKey(state);
  if (key === drawnKey && !domChanged) return;
  drawnKey = key;
  for (const el of document.querySelectorAll('[data-source]')) {
    const f = freshnessOf(sourceInfo(state, el.dataset.source));
    setText(el, f.text);
    el.classList.toggle('quiet', f.quiet);
    el.classList.toggle('never', f.never);
    el.classList.toggle('live', !f.quiet);
  }
}
