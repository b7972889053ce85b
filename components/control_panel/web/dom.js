// Helpers for the DOM: look elements up, make SVG elements, and write attributes and text
// only when they change.
//
// States arrive up to 30 a second and most of them change little: a DOM write costs style,
// layout and paint even when it writes the value that is already there, so every writer here
// compares first.

const SVG_NS = 'http://www.w3.org/2000/svg';

export const byId = (id) => document.getElementById(id);

export function svgElement(tag, attrs = {}) {
  const el = document.createElementNS(SVG_NS, tag);
  setAttrs(el, attrs);
  return el;
}

// Writes only what changed: most frames change nothing, and DOM writes cost layout.
export function setAttrs(el, attrs) {
  for (const [name, value] of Object.entries(attrs)) {
    const text = String(value);
    if (el.getAttribute(name) !== text) el.setAttribute(name, text);
  }
}

export function setText(el, text) {
  if (el && el.textContent !== text) el.textContent = text;
}

// Setting an attribute to the value it has still counts as a change (and a mutation).
export function setHidden(el, hidden) {
  if (el.hidden !== hidden) el.hidden = hidden;
}

// Returns true when it wrote.
export function setHtml(el, html) {
  // Compared with what we wrote last (not el.innerHTML, which the browser normalises).
  if (el.dataset.rendered === html) return false;
  el.innerHTML = html;
  el.dataset.rendered = html;
  return true;
}

// Adds el to layer when show, removes it otherwise: markers of things that are not there
// (no truth, no destination) are absent rather than hidden.
export function attachWhen(show, el, layer) {
  if (show && el.parentNode !== layer) layer.appendChild(el);
  if (!show && el.parentNode) el.remove();
}

// Puts el at position index of parent unless it already is there (moving a node that has
// focus or is under the pointer would spoil a click).
export function placeChild(parent, el, index) {
  if (parent.children[index] !== el) parent.insertBefore(el, parent.children[index] || null);
}
