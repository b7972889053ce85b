// The destination form under the arena: x and y in metres; Travel sets the destination,
// Append adds a waypoint, Cancel route drops the route. Numbers that are missing or outside
// the arena are refused in #message without sending anything.

import { byId } from './dom.js';
import { isNumber } from './util.js';
import { showMessage } from './messages.js';
import { outsideArenaMessage, sendRoute, cancelRoute } from './route.js';

function formDestination(action) {
  const x = byId('dest-x').valueAsNumber, y = byId('dest-y').valueAsNumber;
  if (!isNumber(x) || !isNumber(y)) {
    showMessage(`${action}: enter x and y in metres`, 'error');
    return null;
  }
  const outside = outsideArenaMessage(x, y);
  if (outside) {
    showMessage(`${action}: ${outside}`, 'error');
    return null;
  }
  return { x, y };
}

function sendFormDestination(action) {
  const d = formDestination(action);
  if (d) sendRoute(action, d.x, d.y);
}

export function initDestinationForm() {
  byId('destination-form').addEventListener('submit', (e) => {
    e.preventDefault();
    sendFormDestination('goto');
  });
  byId('append').addEventListener('click', () => sendFormDestination('append'));
  byId('cancel').addEventListener('click', () => cancelRoute());
}
