// The read-only sections: whiteboard writers (#dbwriters), self-adaptation (#adaptation)
// and hardware drivers (#hardware), one card per item. They have no controls, so each is
// written as HTML text; a section's text is built only when its items changed, and written
// to the DOM only when the text changed.

import { byId, setHtml } from './dom.js';
import { isNumber, escapeHtml, fixed, formatNumber, changeKey } from './util.js';
import { freshnessSpan } from './freshness.js';

const NOT_SHOWN = new Set(['age_ms']);

function yesNo(v) {
  return v ? 'yes' : 'no';
}

function definitionList(pairs) {
  return `<dl>${pairs.map(([k, v]) => `<dt>${escapeHtml(k)}</dt><dd>${v}</dd>`).join('')}</dl>`;
}

function dbwriterHtml(w) {
  const name = String(w.name);
  return `<article class="card${w.quiet ? ' stale' : ''}" data-dbwriter="${escapeHtml(name)}">
    <h3>${escapeHtml(name)}${w.stopping ? ' <span class="warn">stopping</span>' : ''} ${freshnessSpan(`dbwriter:${name}`, w)}</h3>
    ${definitionList([
      ['database', `<span class="path">${escapeHtml(w.database)}</span>`],
      ['measurements', escapeHtml(w.measurements)],
      ['rate', `${escapeHtml(fixed(w.rate, 1))} /s`],
      ['lost', `<span class="${w.lost_total ? 'warn' : ''}">${escapeHtml(w.lost_total)}</span>`],
      ['dropped', `<span class="${w.dropped ? 'warn' : ''}">${escapeHtml(w.dropped)}</span>`],
    ])}
  </article>`;
}

function rulesHtml(rules) {
  if (!rules.length) return '<p class="empty">no rules configured: idle (docs/adaptation.md)</p>';
  const rows = rules.map((r) => `<tr><td>${escapeHtml(r.rule)}</td>
    <td class="rule-state" data-state="${escapeHtml(r.state)}">${escapeHtml(r.state)}</td>
    <td class="num">${escapeHtml(r.fired)}</td><td>${escapeHtml(r.detail)}</td></tr>`).join('');
  return `<div class="table-scroll"><table class="rules">
    <thead><tr><th>rule</th><th>state</th><th>fired</th><th>detail</th></tr></thead><tbody>${rows}</tbody></table></div>`;
}

function recentHtml(recent) {
  if (!recent.length) return '<p class="empty">no decisions yet</p>';
  // The status lists them oldest first; the newest matters most.
  const items = recent.slice().reverse().map((d) => `<li class="${d.ok ? 'ok' : 'error'}">
    <b>${escapeHtml(d.rule)}</b>: ${escapeHtml(d.observed)} → ${escapeHtml(d.action)}
    (${d.ok ? 'ok' : 'failed'}${d.message ? `: ${escapeHtml(d.message)}` : ''})</li>`).join('');
  return `<ol class="decisions">${items}</ol>`;
}

function adaptationHtml(a) {
  const instance = String(a.instance);
  return `<article class="card${a.quiet ? ' stale' : ''}" data-adaptation="${escapeHtml(instance)}">
    <h3>${escapeHtml(instance)}${a.host ? ` on ${escapeHtml(a.host)}` : ''} ${freshnessSpan(`adaptation:${instance}`, a)}</h3>
    ${definitionList([
      ['mode', escapeHtml(a.mode || '(no modes)')],
      ['dry run', yesNo(a.dry_run)],
      ['busy', yesNo(a.busy)],
      ['problem', a.problem ? `<span class="problem">${escapeHtml(a.problem)}</span>` : 'none'],
    ])}
    <h4>Rules</h4>${rulesHtml(Array.isArray(a.rules) ? a.rules : [])}
    <h4>Recent decisions</h4>${recentHtml(Array.isArray(a.recent) ? a.recent : [])}
  </article>`;
}

function hardwareHtml(h) {
  const instance = String(h.instance);
  const battery = isNumber(h.battery_volts) && h.battery_volts >= 0 ? `${formatNumber(h.battery_volts, 2)} V` : 'no monitor';
  return `<article class="card${h.quiet ? ' stale' : ''}" data-hardware="${escapeHtml(instance)}">
    <h3>${escapeHtml(instance)} ${freshnessSpan(`hardware:${instance}`, h)}</h3>
    ${definitionList([
      ['device', escapeHtml(h.device)],
      ['bus', `<span class="path">${escapeHtml(h.bus)}</span>`],
      ['connected', h.connected ? 'yes' : '<span class="error">no</span>'],
      ['last error', h.last_error ? `<span class="error">${escapeHtml(h.last_error)}</span>` : 'none'],
      ['faults', h.faults ? `<span class="error">${escapeHtml(h.faults)}</span>` : 'none'],
      ['battery', escapeHtml(battery)],
      ['deadman', h.deadman_tripped ? '<span class="warn">tripped</span>' : 'ok'],
    ])}
  </article>`;
}

const SECTIONS = [
  { id: 'dbwriters', field: 'dbwriters', itemHtml: dbwriterHtml, emptyText: 'no whiteboard writer on the bus' },
  { id: 'adaptation', field: 'adaptation', itemHtml: adaptationHtml, emptyText: 'no adaptation component on the bus' },
  { id: 'hardware', field: 'hardware', itemHtml: hardwareHtml, emptyText: 'no hardware driver on the bus' },
].map((s) => ({ ...s, drawnKey: null }));

// Returns true when it wrote to the DOM (and may have added freshness markers).
function renderSection(section, items) {
  const list = Array.isArray(items) ? items : [];
  const key = changeKey(list, NOT_SHOWN);
  if (key === section.drawnKey) return false;
  const body = byId(section.id).querySelector('.section-body');
  const wrote = setHtml(body, list.length
    ? list.map(section.itemHtml).join('') : `<p class="empty">${escapeHtml(section.emptyText)}</p>`);
  section.drawnKey = key;
  return wrote;
}

export function renderSections(state) {
  let wrote = false;
  for (const section of SECTIONS) {
    try {
      if (renderSection(section, state[section.field])) wrote = true;
    } catch (e) {
      console.error(`control panel: drawing #${section.id} failed`, e);
    }
  }
  return wrote;
}
