// The `lineloc ui` HTTP API (see issue 6): JSON in, JSON out; errors are {"error": ..., "element"?, "line"?}.
export class ApiError extends Error {
  constructor(status, body) {
    super((body && body.error) || `HTTP ${status}`);
    this.status = status;
    this.body = body || {};
  }
}

let token = new URLSearchParams(location.search).get('token') || '';
export function setToken(t) {
  token = t.trim();
}

async function request(method, path, body, contentType) {
  const headers = {};
  if (token) headers['X-Lineloc-Token'] = token;
  if (contentType) headers['Content-Type'] = contentType;
  const response = await fetch(path, {method, headers, body});
  const text = await response.text();
  let parsed = null;
  try {
    parsed = text ? JSON.parse(text) : null;
  } catch {
    parsed = {error: text.slice(0, 300) || `HTTP ${response.status}`};
  }
  if (!response.ok) throw new ApiError(response.status, parsed);
  return parsed;
}

export const api = {
  info: () => request('GET', '/api/info'),
  getMap: () => request('GET', '/api/map'),
  putMap: (mapText) => request('PUT', '/api/map', mapText, 'application/json'),
  importFile: (bytes) => request('POST', '/api/import', bytes, 'application/octet-stream'),
  visible: (x, y, range) => request('GET', `/api/visible?x=${x}&y=${y}${range ? `&range=${range}` : ''}`),
  setPose: (pose) => request('POST', '/api/set_pose', JSON.stringify(pose), 'application/json'),
  global: () => request('POST', '/api/global'),
};
