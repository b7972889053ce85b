// The trails in the arena: the estimate's and the true pose's path over the last minute,
// from the sample history, with a gap wherever a sample has no position (no truth yet, say)
// and wherever samples are missing.
//
// A trail is one <path> of up to 600 points, and redrawing it repaints the whole arena: it
// is rebuilt only when the history changed, at most every TRAIL_EVERY_MS while the robot
// moves (the markers themselves move with every state), and at most every TAIL_EVERY_MS
// while it stands, when only the trail's old end shortens.

import { byId, setAttrs } from './dom.js';
import { isNumber } from './util.js';
import { sampleHistory, isGap } from './samples.js';

const TRAIL_EVERY_MS = 200;
const TAIL_EVERY_MS = 1000;

let drawnVersion = -1;
let drawnAt = -Infinity;
let drawnHead = '';   // the newest positions drawn

function trailPath(samples, xKey, yKey) {
  let d = '', pen = 'M', previous = null;
  for (const s of samples) {
    const x = s[xKey], y = s[yKey];
    if (isGap(previous, s)) pen = 'M';
    previous = s;
    if (isNumber(x) && isNumber(y)) {
      d += `${pen}${x.toFixed(3)} ${y.toFixed(3)}`;
      pen = 'L';
    } else {
      pen = 'M';
    }
  }
  return d;
}

// The newest sample's positions as drawn (to the millimetre): the same while the robot
// stands, unless a history was loaded since.
function headOf(samples) {
  const s = samples[samples.length - 1];
  const mm = (v) => (isNumber(v) ? v.toFixed(3) : '');
  return s ? `${sampleHistory.loads} ${mm(s.x)} ${mm(s.y)} ${mm(s.truth_x)} ${mm(s.truth_y)}` : '';
}

export function drawTrails() {
  if (sampleHistory.version === drawnVersion) return;
  const samples = sampleHistory.samples;
  const head = headOf(samples);
  const since = performance.now() - drawnAt;
  if (since < TRAIL_EVERY_MS || (head === drawnHead && since < TAIL_EVERY_MS)) return;
  setAttrs(byId('trail-estimate'), { d: trailPath(samples, 'x', 'y') });
  setAttrs(byId('trail-truth'), { d: trailPath(samples, 'truth_x', 'truth_y') });
  drawnVersion = sampleHistory.version;
  drawnAt = performance.now();
  drawnHead = head;
}
