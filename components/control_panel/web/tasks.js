// The fleet's section (#fleet, shown once the state has a fleet): #fleet-robots, a row per
// robot with its traffic state, its node and goal, its current task and its battery; the
// dispatcher's counts and #task-table, every task with a Cancel button on the open ones; and
// #task-form, which adds a task (POST /api/task), its pickup and dropoff chosen from the lane
// graph's stations (#task-stations) or typed. A click on a robot's row filters the table to it
// and highlights it, on the arena too (fleet-selection.js); #task-filter-all clears that.

import { byId, setHtml, setHidden, setText } from './dom.js';
import { escapeHtml, fixed, changeKey } from './util.js';
import { freshnessSpan } from './freshness.js';
import { postControl } from './messages.js';
import { selectedRobot, toggleRobot } from './fleet-selection.js';

const NOT_SHOWN = new Set(['heard_ms', 'age_ms', 'utime', 'estimate', 'truth', 'planned_route', 'sources',
  'submitted_utime', 'updated_utime', 'deadline_utime']);
const list = (v) => (Array.isArray(v) ? v : []);

let drawnKey = null;

function trafficText(traffic) {
  if (!traffic) return '—';
  if (traffic.state === 'held') return `held by ${traffic.held_by || '?'} (${fixed(traffic.held_s, 1)} s)`;
  if (traffic.state === 'failed') return `failed${traffic.message ? `: ${traffic.message}` : ''}`;
  return traffic.state;
}

function batteryText(battery) {
  if (!battery) return '—';
  const volts = battery.volts === null || battery.volts === undefined ? 'no reading' : `${fixed(battery.volts, 2)} V`;
  if (!battery.charging) return volts;
  return `${volts}, charging${battery.charger ? ` at ${battery.charger}` : ''}`;
}

function taskText(task) {
  return task ? `#${task.id} ${task.state}: ${task.pickup} → ${task.dropoff}` : '—';
}

function robotRow(robot, selected) {
  const name = String(robot.name);
  const traffic = robot.traffic;
  const where = traffic ? `${traffic.node || '—'}${traffic.goal ? ` → ${traffic.goal}` : ''}` : '—';
  return `<tr class="fleet-robot-row${name === selected ? ' selected' : ''}" data-robot="${escapeHtml(name)}"
      data-state="${escapeHtml(traffic ? traffic.state : 'unknown')}" tabindex="0"
      aria-selected="${name === selected}">
    <td class="name">${escapeHtml(name)}</td>
    <td class="traffic-state">${escapeHtml(trafficText(traffic))}</td>
    <td class="where">${escapeHtml(where)}</td>
    <td class="current-task">${escapeHtml(taskText(robot.task))}</td>
    <td class="battery${robot.battery && robot.battery.charging ? ' charging' : ''}">${escapeHtml(batteryText(robot.battery))}</td>
  </tr>`;
}

function deadlineText(task) {
  if (task.late) return 'late';
  return task.deadline_left_s === null || task.deadline_left_s === undefined ? '—' : `${fixed(task.deadline_left_s, 0)} s`;
}

function taskRow(task, selected) {
  const robot = String(task.robot || '');
  return `<tr class="task${task.open ? ' open' : ''}${task.late ? ' late' : ''}${robot && robot === selected ? ' selected' : ''}"
      data-task-id="${escapeHtml(task.id)}" data-robot="${escapeHtml(robot)}" data-state="${escapeHtml(task.state)}">
    <td class="num">${escapeHtml(task.id)}</td>
    <td class="state">${escapeHtml(task.state)}</td>
    <td>${escapeHtml(robot || '—')}</td>
    <td>${escapeHtml(task.pickup)}</td>
    <td>${escapeHtml(task.dropoff)}</td>
    <td class="num">${escapeHtml(fixed(task.held_s, 1))}</td>
    <td class="deadline">${escapeHtml(deadlineText(task))}</td>
    <td class="detail">${escapeHtml(task.detail)}</td>
    <td>${task.open ? `<button type="button" class="cancel-task danger" data-task-id="${escapeHtml(task.id)}">Cancel</button>` : ''}</td>
  </tr>`;
}

function countsText(counts, shown, all) {
  if (!counts) return 'no dispatcher heard: start one beside traffic, with diddy-dbwriter (docs/tasks.md)';
  const filter = shown === all ? '' : `; ${shown} of ${all} shown`;
  return `${counts.open} open, ${counts.submitted} submitted, ${counts.delivered} delivered, ${counts.late} late, ` +
    `${counts.cancelled} cancelled${filter}`;
}

function statusHtml(fleet) {
  const parts = [];
  if (fleet.traffic) parts.push(`traffic ${escapeHtml(fleet.traffic.traffic)} ${freshnessSpan('fleet:traffic', fleet.traffic)}`);
  const d = fleet.dispatcher;
  if (d) {
    parts.push(`dispatcher ${escapeHtml(d.dispatcher)} ${freshnessSpan('fleet:dispatcher', d)}` +
      (d.ready ? '' : ` <span class="problem">not ready: ${escapeHtml(d.message)}</span>`));
  }
  if (fleet.lanes && fleet.lanes.problem) parts.push(`<span class="problem">${escapeHtml(fleet.lanes.problem)}</span>`);
  return parts.join(' · ');
}

function drawStations(lanes) {
  const stations = list(lanes && lanes.places).filter((p) => p.kind === 'station').map((p) => String(p.name));
  setHtml(byId('task-stations'), stations.map((s) => `<option value="${escapeHtml(s)}"></option>`).join(''));
}

export function drawTasks(state) {
  const fleet = state.fleet;
  const section = byId('fleet');
  setHidden(section, !fleet);
  if (!fleet) return;
  const selected = selectedRobot();
  const key = changeKey([fleet, selected], NOT_SHOWN);
  if (key === drawnKey) return;
  const robots = list(fleet.robots);
  const tasks = list(fleet.tasks);
  const shown = selected ? tasks.filter((t) => t.robot === selected) : tasks;
  setHtml(byId('fleet-status'), statusHtml(fleet));
  setHtml(byId('fleet-robots'), robots.length
    ? robots.map((r) => robotRow(r, selected)).join('')
    : '<tr><td colspan="5" class="empty">no robot named by traffic or the dispatcher yet</td></tr>');
  setHtml(byId('task-table'), shown.length
    ? shown.map((t) => taskRow(t, selected)).join('')
    : `<tr><td colspan="9" class="empty">${selected ? `no task of ${escapeHtml(selected)}` : 'no task'}</td></tr>`);
  setText(byId('task-counts'), countsText(fleet.counts, shown.length, tasks.length));
  const filter = byId('task-filter');
  filter.dataset.robot = selected;
  setText(byId('task-filter-robot'), selected ? `tasks of ${selected}` : 'all tasks');
  byId('task-filter-all').setAttribute('aria-pressed', String(!selected));
  drawStations(fleet.lanes);
  drawnKey = key;
}

function taskBody() {
  const body = { action: 'add', pickup: byId('task-pickup').value.trim(), dropoff: byId('task-dropoff').value.trim() };
  const deadline = byId('task-deadline').value.trim();
  if (deadline !== '') body.deadline_s = Number(deadline);
  return body;
}

export function initTasks() {
  byId('fleet-robots').addEventListener('click', (event) => {
    const row = event.target.closest('tr.fleet-robot-row');
    if (row) toggleRobot(row.dataset.robot);
  });
  byId('fleet-robots').addEventListener('keydown', (event) => {
    const row = event.target.closest('tr.fleet-robot-row');
    if (row && (event.key === 'Enter' || event.key === ' ')) {
      event.preventDefault();
      toggleRobot(row.dataset.robot);
    }
  });
  byId('task-filter-all').addEventListener('click', () => toggleRobot(''));
  byId('task-table').addEventListener('click', (event) => {
    const button = event.target.closest('button.cancel-task');
    if (!button) return;
    const id = Number(button.dataset.taskId);
    postControl('/api/task', { action: 'cancel', task_id: id }, `cancel task ${id}`);
  });
  byId('task-form').addEventListener('submit', async (event) => {
    event.preventDefault();
    const body = taskBody();
    const button = byId('task-add');
    button.disabled = true;
    try {
      await postControl('/api/task', body, `task ${body.pickup || '?'} → ${body.dropoff || '?'}`);
    } finally {
      button.disabled = false;
    }
  });
}
