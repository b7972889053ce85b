// Hosts and components (#hosts): one section per host (pid, clock, problem), with a table of
// its components (state, version, isolation, error, problem, warning) and their Start, Stop,
// Reload, Isolate and Uninstall buttons, which send the host request and show the host's
// reply in #message. A row shows only the buttons of its component's "actions", the verbs
// the host's life-cycle allows in its state (component_actions.hpp): no Start on an ACTIVE
// component, no Stop on a RESOLVED one, Isolate only in-process, none on the panel's own row.
//
// Sections and rows are made once and updated in place, so that the buttons stay put (and
// clickable) while the states stream in; and nothing is visited when no host changed.

import { byId, setAttrs, setText, setHidden, placeChild } from './dom.js';
import { isNumber, escapeHtml, componentStateName, changeKey } from './util.js';
import { postControl } from './messages.js';

const VERBS = ['start', 'stop', 'reload', 'isolate', 'uninstall'];
const VERB_TITLES = {   // what a button does where its name does not say it all (diddy-ctl's help)
  isolate: 'reload it into a child host the host supervises (its crash then kills only the child)',
};
const NOT_SHOWN = new Set(['age_ms', 'heard_ms']);   // the freshness markers' (freshness.js)

const hostViews = new Map();   // host name -> {section, tbody, rows: Map component name -> tr}
let drawnKey = null;

function createHostView(name) {
  const section = document.createElement('section');
  section.className = 'host';
  section.dataset.host = name;
  section.innerHTML = `
    <h3><span class="host-name"></span>
      <span class="freshness quiet never" data-source="${escapeHtml(`host:${name}`)}">no data yet</span></h3>
    <p class="host-info"><span class="pid"></span><span class="clock"></span></p>
    <p class="problem host-problem" hidden></p>
    <div class="table-scroll">
      <table class="components">
        <thead><tr><th>component</th><th>state</th><th>version</th><th>notes</th><th>actions</th></tr></thead>
        <tbody></tbody>
      </table>
    </div>
    <p class="empty no-components" hidden>no components</p>`;
  section.querySelector('.host-name').textContent = name;
  return { section, tbody: section.querySelector('tbody'), rows: new Map() };
}

function verbButton(verb) {
  const title = VERB_TITLES[verb] ? ` title="${escapeHtml(VERB_TITLES[verb])}"` : '';
  return `<button type="button" data-verb="${verb}"${title}>${verb[0].toUpperCase()}${verb.slice(1)}</button>`;
}

function createComponentRow(hostName, componentName) {
  const tr = document.createElement('tr');
  tr.className = 'component';
  tr.dataset.host = hostName;
  tr.dataset.component = componentName;
  tr.innerHTML = `
    <td class="name"></td><td class="state"></td><td class="version"></td>
    <td class="notes"><span class="isolation"></span><span class="error"></span><span class="problem"></span><span class="warning"></span></td>
    <td class="actions">${VERBS.map(verbButton).join('')}<span class="self"></span></td>`;
  tr.querySelector('.name').textContent = componentName;
  return tr;
}

// "isolated (pid 4431) · restarts 2"; "" for a component in the host's own process.
function isolationText(component) {
  if (!component.isolated) return '';
  const child = isNumber(component.child_pid) && component.child_pid > 0
    ? `isolated (pid ${component.child_pid})` : 'isolated (no child host runs now)';
  return isNumber(component.restarts) && component.restarts > 0 ? `${child} · restarts ${component.restarts}` : child;
}

function updateComponentRow(tr, component) {
  const state = componentStateName(component.state);
  const stateCell = tr.querySelector('.state');
  setText(stateCell, state);
  setAttrs(stateCell, { 'data-state': state });
  setAttrs(tr.querySelector('.name'), { title: component.path || '' });
  setText(tr.querySelector('.version'), component.version || '');
  setText(tr.querySelector('.isolation'), isolationText(component));
  // A button not offered is invisible but keeps its place: the next one must not slide under
  // a second click when the state changes after the first.
  const actions = new Set(Array.isArray(component.actions) ? component.actions : []);
  for (const button of tr.querySelectorAll('button[data-verb]')) {
    button.classList.toggle('unneeded', !actions.has(button.dataset.verb));
  }
  tr.classList.toggle('panel-itself', !!component.panel_itself);   // no buttons at all: its note instead
  setText(tr.querySelector('.self'), component.panel_itself ? 'this panel: diddy-ctl stops or reloads it' : '');
  setText(tr.querySelector('.error'), component.error ? `error: ${component.error}` : '');
  setText(tr.querySelector('.problem'), component.problem ? `problem: ${component.problem}` : '');
  setText(tr.querySelector('.warning'), component.warning ? `warning: ${component.warning}` : '');
}

function renderHostComponents(view, host) {
  const components = Array.isArray(host.components) ? host.components : [];
  const seen = new Set();
  components.forEach((component, i) => {
    const name = String(component.name);
    seen.add(name);
    let tr = view.rows.get(name);
    if (!tr) {
      tr = createComponentRow(host.name, name);
      view.rows.set(name, tr);
    }
    updateComponentRow(tr, component);
    placeChild(view.tbody, tr, i);
  });
  for (const [name, tr] of view.rows) {
    if (!seen.has(name)) { tr.remove(); view.rows.delete(name); }
  }
  setHidden(view.section.querySelector('.no-components'), components.length > 0);
}

function renderHost(view, host) {
  const s = view.section;
  setText(s.querySelector('.pid'), isNumber(host.pid) ? `pid ${host.pid}` : '');
  setText(s.querySelector('.clock'), host.sim_time ? ' · simulated time' : ' · wall clock');
  const problem = s.querySelector('.host-problem');
  setText(problem, host.problem ? `problem: ${host.problem}` : '');
  setHidden(problem, !host.problem);
  s.classList.toggle('stale', !!host.quiet);
  renderHostComponents(view, host);
}

// Returns true when it drew (and may have added freshness markers).
export function renderHosts(state) {
  const hosts = Array.isArray(state.hosts) ? state.hosts : [];
  const key = changeKey(hosts, NOT_SHOWN);
  if (key === drawnKey) return false;
  const container = byId('hosts');
  const seen = new Set();
  hosts.forEach((host, i) => {
    const name = String(host.name);
    seen.add(name);
    let view = hostViews.get(name);
    if (!view) {
      view = createHostView(name);
      hostViews.set(name, view);
    }
    renderHost(view, host);
    placeChild(container, view.section, i);
  });
  for (const [name, view] of hostViews) {
    if (!seen.has(name)) { view.section.remove(); hostViews.delete(name); }
  }
  let empty = container.querySelector(':scope > .empty');
  if (!hosts.length && !empty) {
    empty = document.createElement('p');
    empty.className = 'empty';
    empty.textContent = 'no host on the bus';
    container.appendChild(empty);
  } else if (hosts.length && empty) {
    empty.remove();
  }
  drawnKey = key;
  return true;
}

async function onComponentButton(event) {
  const button = event.target.closest('button[data-verb]');
  if (!button) return;
  const row = button.closest('tr.component');
  const { host, component } = row.dataset;
  const verb = button.dataset.verb;
  button.disabled = true;   // one request at a time per button; the row itself stays
  try {
    await postControl('/api/host', { host, verb, component }, `${verb} ${component} on ${host}`);
  } finally {
    button.disabled = false;
  }
}

export function initHosts() {
  byId('hosts').addEventListener('click', onComponentButton);
}
