// The arena: svg#arena in metres, origin bottom-left, y up. #world flips y, so everything in
// it is drawn in metres directly; the labels outside it use y = -metres. It draws the grid
// for the arena's bounds, the robot's markers (estimate, true pose, the 2σ ellipse), the
// destination and the queued waypoints, and the arena's overlay while there is no current
// estimate. The trails are trails.js's, the clicks arena-click.js's; the map, the obstacles,
// the range cones and the planned route are drawn by their own modules in #world's layers.

import { byId, svgElement, setAttrs, setText, setHidden, attachWhen } from './dom.js';
import { isNumber, formatNumber, changeKey } from './util.js';
import { freshnessOf, sourceInfo } from './freshness.js';

const DEFAULT_ARENA = { minX: 0, minY: 0, maxX: 10, maxY: 10 };

const arena = {
  svg: null, world: null,
  boundsKey: '',
  bounds: DEFAULT_ARENA,
  markerSize: 0.25,
  estimate: null, truth: null, ellipse: null, destination: null,
  waypoints: [],
  drawnKey: null,
};

// The bounds drawn, in metres: where a destination may be set.
export function arenaBounds() {
  return arena.bounds;
}

// A point on the screen (clientX, clientY) in metres: the inverse of #world's screen
// transform undoes the viewBox scaling, the letterboxing and the y flip in one go.
export function arenaPointAt(clientX, clientY) {
  const ctm = arena.world && arena.world.getScreenCTM();
  if (!ctm) return null;
  const p = new DOMPoint(clientX, clientY).matrixTransform(ctm.inverse());
  return { x: p.x, y: p.y };
}

function arenaBoundsOf(state) {
  const a = state && state.arena;
  if (!a) return DEFAULT_ARENA;
  const b = {
    minX: isNumber(a.min_x) ? a.min_x : 0, minY: isNumber(a.min_y) ? a.min_y : 0,
    maxX: isNumber(a.max_x) ? a.max_x : 10, maxY: isNumber(a.max_y) ? a.max_y : 10,
  };
  return b.maxX > b.minX && b.maxY > b.minY ? b : DEFAULT_ARENA;
}

// A robot shape pointing north (+y) at the origin, size r metres from centre to nose. Its
// bounding box is centred on the origin, so that the marker's box is centred on the pose.
// Also a fleet's robots' (fleet.js).
export function robotShapePoints(r) {
  const p = [[0, r], [0.75 * r, -r], [0, -0.55 * r], [-0.75 * r, -r]];
  return p.map(([x, y]) => `${x.toFixed(4)},${y.toFixed(4)}`).join(' ');
}

function createArenaMarkers() {
  arena.estimate = svgElement('g', { id: 'robot-estimate', class: 'robot estimate' });
  arena.estimate.appendChild(svgElement('polygon', { class: 'body' }));
  arena.truth = svgElement('g', { id: 'robot-truth', class: 'robot truth' });
  arena.truth.appendChild(svgElement('polygon', { class: 'body' }));
  arena.ellipse = svgElement('ellipse', { id: 'uncertainty-ellipse', class: 'ellipse' });
  arena.destination = svgElement('g', { id: 'destination', class: 'destination' });
  arena.destination.appendChild(svgElement('circle', { class: 'ring' }));
  arena.destination.appendChild(svgElement('path', { class: 'cross' }));
}

function gridStep(span) {
  for (const step of [0.5, 1, 2, 5, 10, 20, 50, 100]) if (span / step <= 16) return step;
  return 200;
}

// Grid, labels, viewBox and marker sizes: only when the arena's bounds change.
function layoutArena(bounds) {
  const key = `${bounds.minX},${bounds.minY},${bounds.maxX},${bounds.maxY}`;
  if (key === arena.boundsKey) return;
  arena.boundsKey = key;
  arena.bounds = bounds;

  const w = bounds.maxX - bounds.minX, h = bounds.maxY - bounds.minY;
  const span = Math.max(w, h);
  const font = span * 0.035;
  const padLeft = font * 2.4, padBottom = font * 1.8, padOther = font * 0.7;
  const viewBox = [bounds.minX - padLeft, -(bounds.maxY + padOther), w + padLeft + padOther, h + padOther + padBottom]
    .map((v) => +v.toFixed(4));
  setAttrs(arena.svg, { viewBox: viewBox.join(' ') });
  // The element takes the arena's shape, so that a long arena is not drawn small in a square.
  arena.svg.style.aspectRatio = `${viewBox[2]} / ${viewBox[3]}`;
  setAttrs(byId('arena-floor'), { x: bounds.minX, y: bounds.minY, width: w, height: h });

  const step = gridStep(span);
  const decimals = step < 1 ? 1 : 0;
  const lines = [];
  const labels = byId('arena-labels');
  labels.replaceChildren();
  labels.setAttribute('font-size', font.toFixed(4));
  for (let x = Math.ceil(bounds.minX / step) * step; x <= bounds.maxX + 1e-9; x += step) {
    lines.push(`M${x} ${bounds.minY}V${bounds.maxY}`);
    labels.appendChild(svgElement('text', { x, y: -bounds.minY + font * 1.2, 'text-anchor': 'middle' }))
      .textContent = formatNumber(x, decimals);
  }
  for (let y = Math.ceil(bounds.minY / step) * step; y <= bounds.maxY + 1e-9; y += step) {
    lines.push(`M${bounds.minX} ${y}H${bounds.maxX}`);
    labels.appendChild(svgElement('text', { x: bounds.minX - font * 0.4, y: -y + font * 0.35, 'text-anchor': 'end' }))
      .textContent = formatNumber(y, decimals);
  }
  const grid = byId('arena-grid');
  grid.replaceChildren(svgElement('path', { class: 'grid', d: lines.join('') }));

  // Markers scale with the arena so that they stay visible on a phone.
  const r = Math.max(0.12, span * 0.025);
  arena.markerSize = r;
  for (const robot of [arena.estimate, arena.truth]) {
    setAttrs(robot.querySelector('.body'), { points: robotShapePoints(r) });
  }
  setAttrs(arena.destination.querySelector('.ring'), { r: r * 0.8 });
  setAttrs(arena.destination.querySelector('.cross'),
    { d: `M${-r * 0.55} ${-r * 0.55}L${r * 0.55} ${r * 0.55}M${-r * 0.55} ${r * 0.55}L${r * 0.55} ${-r * 0.55}` });
  for (const wp of arena.waypoints) sizeWaypoint(wp);
}

// The pose as a transform: compass bearing (0 = north = +y, 90 = east = +x) is clockwise;
// in the y-up world a positive SVG rotation is counter-clockwise, hence the minus.
export function poseTransform(x, y, bearingDeg) {
  return `translate(${x.toFixed(4)} ${y.toFixed(4)}) rotate(${(-bearingDeg).toFixed(2)})`;
}

function drawRobotMarker(el, layer, pose) {
  const show = !!pose && isNumber(pose.x) && isNumber(pose.y);
  attachWhen(show, el, layer);
  if (!show) return;
  const bearing = isNumber(pose.bearing_deg) ? pose.bearing_deg : 0;
  setAttrs(el, {
    transform: poseTransform(pose.x, pose.y, bearing),
    'data-x': pose.x, 'data-y': pose.y, 'data-bearing': bearing,
  });
}

// The 2-sigma ellipse of the position covariance [[xx, xy], [xy, yy]]: its axes are the
// eigenvectors, its half-axes twice the square roots of the eigenvalues.
function ellipseOf(cov) {
  if (!cov || !isNumber(cov.xx) || !isNumber(cov.yy)) return null;
  const xy = isNumber(cov.xy) ? cov.xy : 0;
  const mean = (cov.xx + cov.yy) / 2;
  const radius = Math.hypot((cov.xx - cov.yy) / 2, xy);
  const major = mean + radius, minor = Math.max(mean - radius, 0);
  if (!(major >= 0)) return null;
  const angleDeg = 0.5 * Math.atan2(2 * xy, cov.xx - cov.yy) * 180 / Math.PI;   // from +x, counter-clockwise
  return { rx: 2 * Math.sqrt(major), ry: 2 * Math.sqrt(minor), angleDeg };
}

function drawEllipse(estimate) {
  const e = estimate && isNumber(estimate.x) ? ellipseOf(estimate.uncertainty) : null;
  attachWhen(!!e, arena.ellipse, byId('layer-ellipse'));
  if (!e) return;
  setAttrs(arena.ellipse, {
    cx: 0, cy: 0, rx: e.rx.toPrecision(4), ry: e.ry.toPrecision(4),
    transform: `translate(${estimate.x.toFixed(4)} ${estimate.y.toFixed(4)}) rotate(${e.angleDeg.toFixed(2)})`,
  });
}

function drawDestination(estimate) {
  const d = estimate && estimate.destination;
  const show = !!d && isNumber(d.x) && isNumber(d.y);
  attachWhen(show, arena.destination, byId('layer-destination'));
  if (!show) return;
  setAttrs(arena.destination, {
    transform: `translate(${d.x.toFixed(4)} ${d.y.toFixed(4)})`, 'data-x': d.x, 'data-y': d.y,
  });
}

function createWaypoint() {
  const g = svgElement('g', { class: 'waypoint' });
  g.appendChild(svgElement('circle'));
  g.appendChild(svgElement('text', { 'text-anchor': 'middle', transform: 'scale(1,-1)' }));
  sizeWaypoint(g);
  return g;
}

function sizeWaypoint(g) {
  const r = arena.markerSize * 0.6;
  setAttrs(g.querySelector('circle'), { r });
  setAttrs(g.querySelector('text'), { y: r * 0.4, 'font-size': (r * 1.3).toFixed(4) });
}

// One .waypoint per point of the route (its first is the destination), numbered; the
// elements are reused, only the surplus is removed.
function drawRoute(estimate, route) {
  const points = (Array.isArray(route) ? route : []).filter((p) => p && isNumber(p.x) && isNumber(p.y));
  const layer = byId('waypoints');
  while (arena.waypoints.length < points.length) arena.waypoints.push(layer.appendChild(createWaypoint()));
  while (arena.waypoints.length > points.length) arena.waypoints.pop().remove();
  points.forEach((p, i) => {
    const g = arena.waypoints[i];
    setAttrs(g, { transform: `translate(${p.x.toFixed(4)} ${p.y.toFixed(4)})`, 'data-x': p.x, 'data-y': p.y, 'data-index': i + 1 });
    setText(g.querySelector('text'), String(i + 1));
  });
  const line = points.slice();
  if (line.length && estimate && isNumber(estimate.x)) line.unshift(estimate);
  setAttrs(byId('route-line'), { points: line.map((p) => `${p.x.toFixed(3)},${p.y.toFixed(3)}`).join(' ') });
}

function drawArenaOverlay(state, estimateFreshness) {
  const overlay = byId('arena-overlay');
  const f = estimateFreshness;
  const show = !state.fleet && (f.quiet || !state.estimate);   // a fleet's robots are drawn by fleet.js
  setHidden(overlay, !show);
  if (show) setText(overlay, state.estimate ? f.text : `${f.text}: waiting for the pathfinder's estimate`);
}

// What the arena draws of the estimate: its other fields (velocity, the movement, the
// times) change with every state without moving anything here.
const NOT_DRAWN = new Set(['utime', 'velocity', 'acceleration', 'movement_state', 'estimator',
  'late_samples_used', 'late_samples_dropped', 'bearing_sd_deg', 'velocity_sd_mps']);

export function drawArena(state) {
  const estimateFreshness = freshnessOf(sourceInfo(state, 'estimate'));
  const truthFreshness = freshnessOf(sourceInfo(state, 'truth'));
  const key = changeKey([state.arena, state.estimate, state.truth, state.route,
    estimateFreshness.text, truthFreshness.quiet, !!state.fleet], NOT_DRAWN);
  if (key === arena.drawnKey) return;

  layoutArena(arenaBoundsOf(state));
  const estimate = state.estimate;
  drawRobotMarker(arena.estimate, byId('layer-estimate'), estimate);
  drawRobotMarker(arena.truth, byId('layer-truth'), state.truth);
  arena.estimate.classList.toggle('stale', estimateFreshness.quiet);
  arena.truth.classList.toggle('stale', truthFreshness.quiet);
  drawEllipse(estimate);
  drawDestination(estimate);
  drawRoute(estimate, state.route);
  drawArenaOverlay(state, estimateFreshness);
  arena.drawnKey = key;   // only once drawn: a part that failed is tried again
}

export function initArena() {
  arena.svg = byId('arena');
  arena.world = byId('world');
  createArenaMarkers();
  layoutArena(DEFAULT_ARENA);
}
