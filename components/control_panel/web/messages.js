// Control requests and #message: every button, click and form of the page POSTs through
// postControl, which sends the token, waits for the answer and puts the reply (class ok or
// error) or the refusal, said so that a person knows what to do, in #message.

import { byId } from './dom.js';
import { token, TOKEN_ADVICE } from './token.js';

let requestTimeoutMs = 3000;   // the panel's request_timeout_ms, from the state

// The state's panel.request_timeout_ms, when it has one.
export function setRequestTimeout(ms) {
  if (typeof ms === 'number' && Number.isFinite(ms)) requestTimeoutMs = ms;
}

export function showMessage(text, kind) {
  const el = byId('message');
  el.className = kind;            // exactly one of ok, error, pending
  el.textContent = text;
}

async function readAnswer(response) {
  const text = await response.text();
  try {
    const json = JSON.parse(text);
    if (json && typeof json === 'object') return json;
  } catch (e) { /* not JSON: a proxy's page or a crash; show its text */ }
  return { ok: false, message: text.trim() || response.statusText };
}

function describeRefusal(status, message) {
  switch (status) {
    case 400: return `refused: ${message}`;
    case 403: return `refused without the right token (403): ${message} ${TOKEN_ADVICE}`;
    case 504: return `no answer in time (504): ${message}`;
    default:  return `HTTP ${status}: ${message}`;
  }
}

// POSTs a control request and puts the answer (or the refusal) in #message.
// what names the action for the message, e.g. "goto (2.50, 3.50)".
export async function postControl(path, body, what) {
  showMessage(`${what}: sending…`, 'pending');
  const headers = { 'Content-Type': 'application/json' };
  if (token) headers['X-Diddy-Token'] = token;
  // The server gives up after request_timeout_ms (504); this only catches a dead connection.
  const timeoutMs = requestTimeoutMs + 5000;
  const abort = new AbortController();
  const timer = setTimeout(() => abort.abort(), timeoutMs);
  try {
    const response = await fetch(path, {
      method: 'POST', headers, body: JSON.stringify(body), signal: abort.signal, cache: 'no-store',
    });
    const answer = await readAnswer(response);
    const message = String(answer.message ?? '');
    if (response.ok) {
      showMessage(`${what}: ${message || (answer.ok ? 'done' : 'failed')}`, answer.ok ? 'ok' : 'error');
    } else {
      showMessage(`${what}: ${describeRefusal(response.status, message)}`, 'error');
    }
    return answer;
  } catch (e) {
    const why = e.name === 'AbortError' ? `no answer within ${timeoutMs / 1000} s` : 'the panel is not reachable';
    showMessage(`${what}: ${why}`, 'error');
    return null;
  } finally {
    clearTimeout(timer);
  }
}
