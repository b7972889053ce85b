// A fleet on the arena (the state's fleet, docs/control-panel.md): each robot of traffic's
// fleet at its estimated pose, its true pose hollow, its name, its planned route
// (DIDDY_ROUTE/NAME) or else a dashed line to its traffic goal when that is a place of the lane
// graph; and the lane graph's places (stations, chargers, parking). A click on a robot
// filters the task list to it (fleet-selection.js); it sets no destination. Without a fleet
// nothing is drawn.

import { byId, svgElement, setAttrs, setText, attachWhen, placeChild } from './dom.js';
import { isNumber, changeKey } from './util.js';
import { arenaBounds, robotShapePoints, poseTransform } from './arena.js';
import { selectedRobot, toggleRobot } from './fleet-selection.js';

const NOT_DRAWN = new Set(['utime', 'velocity', 'acceleration', 'movement_state', 'estimator', 'late_samples_used',
  'late_samples_dropped', 'uncertainty', 'destination', 'heard_ms', 'age_ms', 'held_s', 'move_id', 'message',
  'task', 'battery', 'detail']);

let drawnKey = null;
let placesKey = null;

const list = (v) => (Array.isArray(v) ? v : []);
const hasPose = (p) => !!p && isNumber(p.x) && isNumber(p.y);
const points = (line) => line.map((p) => `${p.x.toFixed(3)},${p.y.toFixed(3)}`).join(' ');

// Each robot's elements, kept from frame to frame: a marker replaced under the pointer between
// the press and the release would lose the click.
const drawn = new Map();   // name: {g, route, truth, estimate, label}

function robotElements(name) {
  let e = drawn.get(name);
  if (e) return e;
  const markerOf = (className) => {
    const g = svgElement('g', { class: className });
    g.appendChild(svgElement('polygon', { class: 'body' }));
    return g;
  };
  e = {
    g: svgElement('g', { class: 'fleet-robot', 'data-robot': name }),
    route: svgElement('polyline', { class: 'fleet-route' }),
    truth: markerOf('fleet-truth'),
    estimate: markerOf('fleet-estimate'),
    label: svgElement('text', { class: 'fleet-name', 'text-anchor': 'middle', transform: 'scale(1,-1)' }),
  };
  drawn.set(name, e);
  return e;
}

function placeMarker(el, pose, r) {
  const bearing = isNumber(pose.bearing_deg) ? pose.bearing_deg : 0;
  setAttrs(el, { 'data-x': pose.x, 'data-y': pose.y, 'data-bearing': bearing, transform: poseTransform(pose.x, pose.y, bearing) });
  setAttrs(el.firstChild, { points: robotShapePoints(r) });
}

function drawRobot(robot, places, r, font) {
  const name = String(robot.name);
  const traffic = robot.traffic || {};
  const e = robotElements(name);
  setAttrs(e.g, { 'data-state': traffic.state || 'unknown', 'data-held-by': traffic.held_by || '' });
  e.g.classList.toggle('selected', name === selectedRobot());
  e.g.classList.toggle('stale', !robot.sources?.estimate || !!robot.sources.estimate.quiet);

  const route = robot.planned_route;
  const routePoints = route && route.state !== 'NONE' ? list(route.points).filter(hasPose) : [];
  const goal = places.get(traffic.goal || '');
  const line = routePoints.length >= 2 ? routePoints : goal && hasPose(robot.estimate) ? [robot.estimate, goal] : [];
  attachWhen(line.length > 0, e.route, e.g);
  if (line.length) {
    const toGoal = routePoints.length < 2;
    setAttrs(e.route, { points: points(line), 'data-points': line.length, 'data-state': toGoal ? 'GOAL' : route.state });
    e.route.classList.toggle('to-goal', toGoal);
    e.route.classList.toggle('blocked', !toGoal && route.state === 'BLOCKED');
  }
  attachWhen(hasPose(robot.truth), e.truth, e.g);
  if (hasPose(robot.truth)) placeMarker(e.truth, robot.truth, r);
  attachWhen(hasPose(robot.estimate), e.estimate, e.g);
  if (hasPose(robot.estimate)) placeMarker(e.estimate, robot.estimate, r);
  const where = hasPose(robot.estimate) ? robot.estimate : hasPose(robot.truth) ? robot.truth : null;
  attachWhen(!!where, e.label, e.g);
  if (where) {
    setAttrs(e.label, { x: where.x.toFixed(4), y: (-(where.y + r * 1.4)).toFixed(4), 'font-size': font.toFixed(4) });
    setText(e.label, traffic.state === 'held' || traffic.state === 'failed' ? `${name} (${traffic.state})` : name);
  }
  // In drawing order, whichever came last: the route under the markers, the name on top.
  [e.route, e.truth, e.estimate, e.label].filter((el) => el.parentNode === e.g).forEach((el, i) => placeChild(e.g, el, i));
  return e.g;
}

function drawPlaces(lanes, font) {
  const places = list(lanes && lanes.places).filter(hasPose);
  const key = changeKey([places, font], new Set());
  if (key === placesKey) return;
  placesKey = key;
  const layer = byId('layer-stations');
  const s = font * 0.45;
  layer.replaceChildren(...places.map((p) => {
    const g = svgElement('g', { class: `place ${p.kind}`, 'data-name': p.name, 'data-kind': p.kind,
      transform: `translate(${p.x.toFixed(4)} ${p.y.toFixed(4)})` });
    g.appendChild(svgElement('rect', { x: -s, y: -s, width: 2 * s, height: 2 * s }));
    const label = svgElement('text', { x: s * 1.4, y: s, transform: 'scale(1,-1)', 'font-size': (font * 0.55).toFixed(4) });
    label.textContent = p.name;
    g.appendChild(label);
    return g;
  }));
}

export function drawFleet(state) {
  const fleet = state.fleet;
  const b = arenaBounds();
  const span = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  const r = Math.max(0.12, span * 0.02), font = span * 0.022;
  const key = changeKey([fleet ? [fleet.robots, fleet.lanes] : null, selectedRobot(), b], NOT_DRAWN);
  if (key === drawnKey) return;
  document.body.classList.toggle('fleet', !!fleet);
  drawPlaces(fleet && fleet.lanes, font);
  const places = new Map(list(fleet && fleet.lanes && fleet.lanes.places).filter(hasPose).map((p) => [p.name, p]));
  const robots = list(fleet && fleet.robots).filter((robot) => robot && robot.name);
  const layer = byId('layer-fleet');
  robots.forEach((robot, i) => placeChild(layer, drawRobot(robot, places, r, font), i));
  const names = new Set(robots.map((robot) => String(robot.name)));
  for (const [name, e] of drawn) {
    if (names.has(name)) continue;
    e.g.remove();
    drawn.delete(name);
  }
  drawnKey = key;
}

export function initFleet() {
  // A click on a robot selects it; stopped here, it sets no destination (arena-click.js).
  byId('layer-fleet').addEventListener('click', (event) => {
    const robot = event.target.closest('.fleet-robot');
    if (!robot) return;
    event.stopPropagation();
    toggleRobot(robot.dataset.robot);
  });
}
