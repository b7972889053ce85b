// diddy's control panel: the browser side of control_panel.so. This module starts the page
// and wires its parts: the states from the stream go to every part, at most once a frame.
//
// The contract (HTTP API, the state's JSON, the DOM hooks tests drive) is
// docs/control-panel.md. Plain ES2020 modules, no libraries and no build step: the page's
// files are built into the .so as they are (components/control_panel/CMakeLists.txt lists
// them) and must work without the internet, also on a phone.
//
// The parts, one module each: util.js and dom.js (helpers), token.js, messages.js (control
// requests and #message), stream.js (the event stream and its banner), samples.js (the
// history behind trails and plots), arena.js, trails.js, arena-click.js, route.js,
// destination-form.js, plots.js, properties.js, hosts.js, install.js, sections.js
// (writers, adaptation, hardware), freshness.js ("no data since ..."), panel-info.js, and in
// the arena world-map.js (the map or costmap), obstacles.js and obstacle-drop.js (the
// simulator's obstacles), ranges.js (the range cones), planned-route.js; a fleet's robots in
// fleet.js, its tasks in tasks.js, the robot they are filtered to in fleet-selection.js.

import { initArena, drawArena } from './arena.js';
import { initArenaClick } from './arena-click.js';
import { drawTrails } from './trails.js';
import { drawWorldMap } from './world-map.js';
import { drawObstacles, initObstacles } from './obstacles.js';
import { initObstacleDrop } from './obstacle-drop.js';
import { drawRanges } from './ranges.js';
import { drawPlannedRoute } from './planned-route.js';
import { drawFleet, initFleet } from './fleet.js';
import { drawTasks, initTasks } from './tasks.js';
import { onSelectionChange } from './fleet-selection.js';
import { initDestinationForm } from './destination-form.js';
import { initPlots, drawPlots } from './plots.js';
import { drawProperties } from './properties.js';
import { initHosts, renderHosts } from './hosts.js';
import { initInstallForm, updateInstallHosts, loadLibraries } from './install.js';
import { renderSections } from './sections.js';
import { updateFreshnessMarkers } from './freshness.js';
import { drawPanelInfo } from './panel-info.js';
import { appendSample, loadHistory } from './samples.js';
import { setRequestTimeout } from './messages.js';
import { startStream } from './stream.js';

// ---------------------------------------------------------------------------------------
// The frame loop: states arrive up to 30 a second; the newest is drawn once per frame, and
// each part skips what did not change since it drew. A frame costs the browser even when
// nothing changes: a state that changes nothing shown (only its times and ages, or numbers
// by less than 0.0001) asks for none, but a frame comes at least every FRAME_EVERY_MS, for
// those small changes, for the plots' scrolling and for the trails.
// ---------------------------------------------------------------------------------------

const FRAME_EVERY_MS = 250;
const NOT_SHOWN_AT_ONCE = new Set(['server_time_ms', 'sample', 'utime', 'heard_ms', 'age_ms']);

let latestState = null;
let latestKey = null;
let frameRequested = false;
let frameDrawnAt = -Infinity;

// What of a state the page shows (the freshness markers follow quiet), numbers rounded.
function shownKey(state) {
  return JSON.stringify(state, (name, v) => {
    if (NOT_SHOWN_AT_ONCE.has(name)) return undefined;
    return typeof v === 'number' ? Math.round(v * 1e4) : v;
  });
}

function ingestState(state) {
  latestState = state;
  setRequestTimeout(state?.panel?.request_timeout_ms);
  appendSample(state.sample);
  const key = shownKey(state);
  if (key !== latestKey || performance.now() - frameDrawnAt >= FRAME_EVERY_MS) scheduleFrame();
  latestKey = key;
}

function scheduleFrame() {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(drawFrame);
}

// Each part on its own: a field the page does not expect spoils that part only.
function drawPart(name, draw, state) {
  try {
    return draw(state);
  } catch (e) {
    console.error(`control panel: drawing ${name} failed`, e);
    return true;   // it may have drawn half: the markers are checked again
  }
}

function drawFrame() {
  frameRequested = false;
  frameDrawnAt = performance.now();
  const state = latestState;
  if (!state) return;
  drawPart('the arena', drawArena, state);
  drawPart('the map', drawWorldMap, state);
  drawPart('the obstacles', drawObstacles, state);
  drawPart('the planned route', drawPlannedRoute, state);
  drawPart('the range sensors', drawRanges, state);
  drawPart('the fleet', drawFleet, state);
  drawPart('the tasks', drawTasks, state);
  drawPart('the trails', drawTrails, state);
  drawPart('the plots', drawPlots, state);
  drawPart('the properties', drawProperties, state);
  const hostsDrawn = drawPart('the hosts', renderHosts, state);
  drawPart('the install form', (s) => updateInstallHosts(s.hosts, s.panel), state);
  const sectionsDrawn = drawPart('the sections', renderSections, state);
  drawPart('the freshness markers', (s) => updateFreshnessMarkers(s, hostsDrawn || sectionsDrawn), state);
  drawPart('the panel info', drawPanelInfo, state);
}

// ---------------------------------------------------------------------------------------
// Start
// ---------------------------------------------------------------------------------------

async function loadInitialState() {
  try {
    const response = await fetch('/api/state', { cache: 'no-store' });
    if (response.ok && !latestState) ingestState(await response.json());
  } catch (e) { /* the stream will bring it, or the banner will say why not */ }
}

function start() {
  initArena();
  initArenaClick();
  initObstacles();
  initObstacleDrop();
  initPlots();
  initDestinationForm();
  initHosts();
  initInstallForm();
  initFleet();
  initTasks();
  onSelectionChange(scheduleFrame);

  loadInitialState();
  loadHistory(scheduleFrame);
  loadLibraries();
  startStream({
    onState: ingestState,
    // Fill the trails' gap, and the panel may have been reloaded with other libraries.
    onBack: () => { loadHistory(scheduleFrame); loadLibraries(); },
  });
}

start();
