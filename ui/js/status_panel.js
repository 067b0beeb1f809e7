// The driver status panel of the live view, from the daemon's STATUS lines and the server's UI lines.
const $ = (id) => document.getElementById(id);

export function showDaemon(state, detail) {
  const el = $('daemon-state');
  el.innerHTML = '';
  el.append('daemon: ');
  const s = document.createElement('span');
  s.className = `state-${state}`;
  s.dataset.testid = 'daemon-connection';
  s.textContent = state;
  el.append(s);
  if (detail) el.append(` (${detail})`);
}

export function showStatus(status) {
  const body = $('driver-table').querySelector('tbody');
  body.textContent = '';
  for (const d of status.drivers || []) {
    const tr = document.createElement('tr');
    tr.dataset.testid = `driver-${d.name}`;
    tr.title = d.detail || '';
    // Errors and drops share a column so the table fits the 310 px panel at 1280x800.
    const cells = [d.name, d.state, fmt(d.rate_hz, 1), d.frames, `${count(d.errors)} / ${count(d.drops)}`];
    cells.forEach((v, k) => {
      const td = document.createElement('td');
      td.textContent = v === undefined || v === null ? '-' : String(v);
      if (k === 4) {
        td.title = `${count(d.errors)} errors, ${count(d.drops)} dropped frames`;
        td.dataset.testid = `driver-faults-${d.name}`;
      }
      if (k === 1) {
        td.className = `state-${d.state}`;
        td.dataset.testid = `driver-state-${d.name}`;
      }
      tr.appendChild(td);
    });
    body.appendChild(tr);
  }
  $('live-scans').textContent = `profile ${status.profile ?? '-'}, state ${status.state ?? '-'}, scans ${
                                    status.scans ?? '-'} (abandoned ${status.scans_abandoned ?? 0}), ` +
      `last scan ${fmt(status.last_scan_duration_s, 2)} s, ${
                                    status.converged ? 'converged' : 'not converged'}`;
}

function count(v) {
  return v === undefined || v === null ? '-' : String(v);
}

function fmt(v, digits) {
  return typeof v === 'number' && Number.isFinite(v) ? v.toFixed(digits) : '-';
}
