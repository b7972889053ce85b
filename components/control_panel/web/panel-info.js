// The header's line about the panel (#panel-info: its instance, its host, whether this page
// may control) and the token hint (#token-hint), shown when control needs a token that this
// page does not have.

import { byId, setText, setHidden } from './dom.js';
import { token, TOKEN_ADVICE } from './token.js';

export function drawPanelInfo(state) {
  const p = state.panel || {};
  const control = p.token_required ? (token ? 'control with the token' : 'watching only: control needs the token') : 'watching and control';
  setText(byId('panel-info'), `${p.instance || 'control panel'} on ${p.host || '?'} · ${control}`);
  const hint = byId('token-hint');
  setHidden(hint, !(p.token_required && !token));
  setText(hint, TOKEN_ADVICE);
}
