// The panel's token: read from ?token= once and kept for the tab (sessionStorage), so that
// the link the panel logs needs opening only once; messages.js sends it with every control
// request. A panel on loopback needs none.

const TOKEN_KEY = 'diddy-control-panel-token';

export const TOKEN_ADVICE = 'Control needs the panel\'s token: open the link with ?token=… that the panel ' +
  'logs when it starts ("control panel on http://…/?token=…"), with the robot\'s address.';

function readToken() {
  const fromUrl = new URLSearchParams(location.search).get('token');
  try {
    if (fromUrl) sessionStorage.setItem(TOKEN_KEY, fromUrl);
    return fromUrl || sessionStorage.getItem(TOKEN_KEY);
  } catch (e) {
    return fromUrl;   // storage refused (private mode): the token lives as long as the page
  }
}

export const token = readToken();
