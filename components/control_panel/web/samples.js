// The sample history behind the trails and the plots: the states' samples (10 a second)
// over the last minute, filled from /api/history when the page opens and when the stream
// comes back, so that a page just opened (or back from a lost connection) has no gap.
//
// version goes up with every change, loads with every history fetched: the trails and the
// plots each redraw when version moved on since they last drew, at a pace of their own (and
// at once after a load, which may fill a whole minute).

import { HISTORY_MS, SAMPLE_GAP_MS, isNumber } from './util.js';

export const sampleHistory = { samples: [], version: 0, loads: 0 };

export function newestSampleTime() {
  const s = sampleHistory.samples;
  return s.length ? s[s.length - 1].t_ms : -Infinity;
}

// True when the data stopped between these two samples: lines are not drawn across.
export function isGap(previous, sample) {
  return !previous || sample.t_ms - previous.t_ms > SAMPLE_GAP_MS;
}

// A state's sample; the states come faster than the samples, so most are the one we have.
export function appendSample(sample) {
  if (!sample || !isNumber(sample.t_ms)) return;
  const newest = newestSampleTime();
  if (sample.t_ms < newest - HISTORY_MS) sampleHistory.samples = [];   // the server's clock went back
  else if (sample.t_ms <= newest) return;                         // the same sample again (states come faster)
  sampleHistory.samples.push(sample);
  dropOldSamples(sample.t_ms);
  sampleHistory.version++;
}

function dropOldSamples(nowMs) {
  const s = sampleHistory.samples;
  let first = 0;
  while (first < s.length && s[first].t_ms < nowMs - HISTORY_MS) first++;
  if (first > 0) s.splice(0, first);
}

// Accepts a bare array or {"samples": [...]}: the doc does not fix the envelope.
function samplesOf(answer) {
  if (Array.isArray(answer)) return answer;
  if (answer && Array.isArray(answer.samples)) return answer.samples;
  if (answer && Array.isArray(answer.history)) return answer.history;
  return [];
}

// Fetches /api/history and merges it in front of the live samples; onLoaded() after.
export async function loadHistory(onLoaded) {
  try {
    const response = await fetch('/api/history', { cache: 'no-store' });
    if (!response.ok) return;
    const loaded = samplesOf(await response.json())
      .filter((s) => s && isNumber(s.t_ms))
      .sort((a, b) => a.t_ms - b.t_ms);
    if (!loaded.length) return;
    // Keep the live samples that came after the history was made.
    const lastLoaded = loaded[loaded.length - 1].t_ms;
    const newer = sampleHistory.samples.filter((s) => s.t_ms > lastLoaded);
    sampleHistory.samples = loaded.concat(newer);
    dropOldSamples(newestSampleTime());
    sampleHistory.version++;
    sampleHistory.loads++;
    onLoaded();
  } catch (e) {
    console.warn('control panel: no history', e);
  }
}
