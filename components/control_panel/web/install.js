// The install form under the hosts: a host from the state and a library (.so) from
// /api/libraries, which the panel checks against the same list; Install sends the host
// request. The lists are rebuilt only when they change, keeping what was chosen. The library
// list depends on the hosts (their directories; in a simulation no drivers or fakes, and
// #install-note says so): it is fetched again when the hosts or their clocks change.

import { byId } from './dom.js';
import { basename } from './util.js';
import { postControl, showMessage } from './messages.js';

let installHostsKey = null;

// The host list from the state's hosts; the panel's own host chosen first.
export function updateInstallHosts(hosts, panel) {
  const list = Array.isArray(hosts) ? hosts : [];
  const names = list.map((h) => String(h.name));
  const key = list.map((h) => `${h.name} ${!!h.sim_time}`).join('\n');
  if (key === installHostsKey) return;
  const first = installHostsKey === null;
  installHostsKey = key;
  if (!first) loadLibraries();
  const select = byId('install-host');
  const previous = select.value || (panel && panel.host) || '';
  select.replaceChildren(...names.map((n) => new Option(n, n)));
  if (names.includes(previous)) select.value = previous;
  if (!names.length) select.appendChild(new Option('no host', '', true, true)).disabled = true;
}

export async function loadLibraries() {
  try {
    const response = await fetch('/api/libraries', { cache: 'no-store' });
    if (!response.ok) return;
    const answer = await response.json();
    fillLibraries(Array.isArray(answer.libraries) ? answer.libraries : []);
    const note = byId('install-note');
    note.textContent = typeof answer.left_out === 'string' ? answer.left_out : '';
    note.hidden = !note.textContent;
  } catch (e) {
    console.warn('control panel: no library list', e);
  }
}

function fillLibraries(paths) {
  const select = byId('install-path');
  const previous = select.value;
  const options = paths.map((path) => {
    const option = new Option(`${basename(path)} (${path.slice(0, path.length - basename(path).length)})`, path);
    option.title = path;
    return option;
  });
  select.replaceChildren(...options);
  if (paths.includes(previous)) select.value = previous;
  if (!paths.length) select.appendChild(new Option('no .so files found', '', true, true)).disabled = true;
}

function onInstall(event) {
  event.preventDefault();
  const host = byId('install-host').value;
  const path = byId('install-path').value;
  if (!host || !path) {
    showMessage('install: choose a host and a library first', 'error');
    return;
  }
  postControl('/api/host', { host, verb: 'install', path }, `install ${basename(path)} on ${host}`);
}

export function initInstallForm() {
  byId('install-form').addEventListener('submit', onInstall);
  fillLibraries([]);
  updateInstallHosts([], null);
}
