// Entry point: loads the server's info and map, builds the editor and the live view, switches tabs, and
// exposes the state tests read as window.__lineloc.
import {api, setToken} from './api.js';
import {Editor} from './editor.js';
import {errorText, initErrorPanel, showError} from './errors.js';
import {Live} from './live.js';
import {MapModel} from './map_model.js';

const $ = (id) => document.getElementById(id);
const model = new MapModel();
initErrorPanel();
const editor = new Editor(model);
// The live view draws the map the server serves (its visible lines come from it), not the unsaved edits.
const servedModel = new MapModel();
const live = new Live(servedModel);
editor.onSaved = () => servedModel.load(model.map);

function showTab(name) {
  $('editor').hidden = name !== 'editor';
  $('live').hidden = name !== 'live';
  $('tab-editor').setAttribute('aria-selected', String(name === 'editor'));
  $('tab-live').setAttribute('aria-selected', String(name === 'live'));
  if (name === 'live') {
    live.start();
    live.host.resize();
  } else {
    editor.host.resize();
  }
  if (location.hash !== `#${name}`) history.replaceState(null, '', `#${name}`);
}
$('tab-editor').addEventListener('click', () => showTab('editor'));
$('tab-live').addEventListener('click', () => showTab('live'));
$('token').addEventListener('change', (e) => setToken(e.target.value));

const state = {
  ready: false,
  info: null,
  mapLoaded: false
};

async function init() {
  try {
    state.info = await api.info();
    const i = state.info;
    $('server-info').textContent =
        `lineloc ${i.release} · map ${i.map_file ?? '(none)'}${i.read_only ? ' · read-only' : ''}`;
    $('token-box').hidden = !i.token_required;
    if (i.read_only)
      for (const id of ['save', 'import-file', 'set-pose-mode', 'global']) $(id).disabled = true;
  } catch (e) {
    showError(errorText(e, 'Server info'));
  }
  try {
    model.load(await api.getMap());
    servedModel.load(model.map);
    state.mapLoaded = true;
  } catch (e) {
    if (e.status !== 404) showError(errorText(e, 'Loading the map'));
    model.load(null);  // no map yet: the editor starts empty, the first save creates the file
  }
  editor.fit();
  live.fit();
  showTab(location.hash === '#live' ? 'live' : 'editor');
  state.ready = true;
}

window.__lineloc = {
  model,
  servedModel,
  editor,
  live,
  state,
  showTab
};
init();
