// The route requests: goto, append and cancel on /api/route, for the arena's clicks and the
// destination form alike; a point outside the arena is refused here, with the arena's
// bounds in the message, before anything is sent.

import { postControl } from './messages.js';
import { arenaBounds } from './arena.js';
import { formatNumber } from './util.js';

// null when (x, y) is inside the arena, else what to tell the person.
export function outsideArenaMessage(x, y) {
  const b = arenaBounds();
  if (x >= b.minX && x <= b.maxX && y >= b.minY && y <= b.maxY) return null;
  return `(${formatNumber(x, 2)}, ${formatNumber(y, 2)}) is outside the arena ` +
    `(x ${b.minX} to ${b.maxX} m, y ${b.minY} to ${b.maxY} m): not sent`;
}

// action: goto or append.
export function sendRoute(action, x, y) {
  return postControl('/api/route', { action, x, y }, `${action} (${formatNumber(x, 2)}, ${formatNumber(y, 2)})`);
}

export function cancelRoute() {
  return postControl('/api/route', { action: 'cancel' }, 'cancel the route');
}
