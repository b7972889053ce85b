// The event stream: an EventSource on /api/events that brings the states, reopened when the
// browser gives up on it or when it goes silent, with the banner "connection to the panel
// lost since ..." (and the page dimmed) while it is down. What a state does is the caller's
// (panel.js): this module only keeps the connection.

import { byId, setText } from './dom.js';
import { clockTime } from './util.js';

const STREAM_STALL_MS = 4000;    // the server sends at least twice a second: silence this long is a lost stream
const STREAM_RETRY_MS = 2000;    // reopening after the browser gave up on the stream
const WATCH_EVERY_MS = 1000;

const stream = {
  source: null,
  lastEventAt: 0,       // performance.now() of the last state event
  lostSince: null,      // Date.now() when the connection was lost; null while connected
  retryTimer: null,
  onState: () => {},    // (state) for every state event
  onBack: () => {},     // () when a lost stream is back
};

// Opens the stream and watches it: onState(state) for every state, onBack() when the
// connection is back after it was lost.
export function startStream({ onState, onBack }) {
  stream.onState = onState;
  stream.onBack = onBack;
  openStream();
  setInterval(watchStream, WATCH_EVERY_MS);
}

function openStream() {
  if (stream.source) stream.source.close();
  const source = new EventSource('/api/events');
  stream.source = source;
  stream.lastEventAt = performance.now();
  source.addEventListener('state', onStateEvent);
  source.addEventListener('error', () => onStreamError(source));
}

function onStateEvent(event) {
  let state;
  try {
    state = JSON.parse(event.data);
  } catch (e) {
    console.warn('control panel: a state event that is not JSON', e);
    return;
  }
  stream.lastEventAt = performance.now();
  if (stream.lostSince !== null) onStreamBack();
  stream.onState(state);
}

function onStreamError(source) {
  if (source !== stream.source) return;   // an old stream we already replaced
  markStreamLost();
  // The browser retries by itself after a network error (CONNECTING), but gives up for good
  // on an HTTP error such as 503 (too many browsers) or a non-stream answer (CLOSED).
  if (source.readyState === EventSource.CLOSED) scheduleStreamRetry();
}

function scheduleStreamRetry() {
  if (stream.retryTimer !== null) return;
  stream.retryTimer = setTimeout(() => {
    stream.retryTimer = null;
    openStream();
  }, STREAM_RETRY_MS);
}

// A connection that stays open but says nothing (a phone waking up, a Wi-Fi that dropped
// without a reset) never fires 'error': the watchdog notices the silence.
function watchStream() {
  if (performance.now() - stream.lastEventAt > STREAM_STALL_MS) {
    markStreamLost();
    openStream();
  }
}

function markStreamLost() {
  if (stream.lostSince === null) stream.lostSince = Date.now();
  const banner = byId('connection-banner');
  setText(banner, `connection to the panel lost since ${clockTime(stream.lostSince)}, retrying`);
  banner.hidden = false;
  document.body.classList.add('disconnected');
}

function onStreamBack() {
  stream.lostSince = null;
  byId('connection-banner').hidden = true;
  document.body.classList.remove('disconnected');
  stream.onBack();
}
