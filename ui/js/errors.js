// The visible error panel: every server or client error the user must see goes here.
const panel = () => document.getElementById('error-panel');

export function showError(message) {
  document.getElementById('error-text').textContent = message;
  panel().hidden = false;
}

export function clearError() {
  panel().hidden = true;
  document.getElementById('error-text').textContent = '';
}

export function errorText(e, what) {
  const body = e && e.body ? e.body : {};
  let text = `${what}: ${e.message}`;
  if (body.element) text += ` [${body.element}]`;
  if (body.line) text += ` (line ${body.line})`;
  return text;
}

export function initErrorPanel() {
  document.getElementById('error-close').addEventListener('click', clearError);
}
