// The page of one lab: the toolbar, the lane choices, the schema-built panel, the progress
// bar, the status line and the error line, wired to the lab controller; the lab itself only
// adds its views. Rendering happens once per animation frame, after the controller's frame.
import { fieldOfMessage } from './config_edit.js';
import { buildPanel, el } from './form.js';
import { choiceGroups, createLabController } from './lab_controller.js';
import { PALETTE } from './charts.js';
import { mountTunePanel } from './tune/panel.js';
import { download, fileName, readConfigFile, traceCsv } from './export.js';
import { setIconLabel } from './icons.js';
import { mountLessonPanel } from './lessons/panel.js';
import { mountTheoryPanel } from './theory/panel.js';

/** A preset's human name: its description without the lab's prefix, capitalised. */
export function humanName(p) {
  const text = String(p.description ?? p.name).replace(/^[A-Za-z ]+ lab(, |: )/, '');
  return text ? text[0].toUpperCase() + text.slice(1) : p.name;
}

/** Checkboxes with colour swatches (the ABS lanes, the VSS overlays); `onChange(kinds)`. */
function makeChoices({ legend, options, colours, selected, onChange }) {
  const box = el('fieldset', { className: 'lanes lane-group' }, el('legend', { textContent: legend }));
  const boxes = new Map();
  const chosen = () => options.map((o) => o.value).filter((k) => boxes.get(k).checked);
  for (const o of options) {
    const input = el('input', { type: 'checkbox', value: o.value, checked: selected.includes(o.value) });
    input.addEventListener('change', () => onChange(chosen()));
    boxes.set(o.value, input);
    const swatch = el('span', { className: 'swatch' });
    swatch.style.background = colours[o.value];
    box.append(el('label', { className: 'lane-choice' }, input, swatch, o.label));
  }
  return { box, chosen, set(kinds) { for (const [k, input] of boxes) input.checked = kinds.includes(k); } };
}

/**
 * Mounts `lab` in `root`. The lab declares `{name, defaultPreset, speeds, choices?: {legend,
 * field, defaults}, adjust?, onPreset?, mount(ctx) -> {render(state), reset(state),
 * status(state), config?, error?, clearErrors?}}`; `ctx` has `{results, side, extra,
 * controller, engine, fields, options, colours}`.
 */
export function mountLab(root, { lab, engine, presets, schema, tuningSpecs = {}, lessons = [], labs = schema }) {
  const toolbarButton = (id, text) => el('button', { id, type: 'button', textContent: text });
  const presetSelect = el('select', { id: 'preset', title: 'preset' });
  const playBtn = toolbarButton('play', 'Play');
  setIconLabel(playBtn, 'play', 'Play');
  const resetBtn = toolbarButton('reset', 'Reset');
  setIconLabel(resetBtn, 'reset', 'Reset');
  const instantBtn = toolbarButton('instant', 'Instant');
  const speedSelect = el('select', { id: 'speed', title: 'playback speed, times real time' });
  for (const s of lab.speeds) speedSelect.append(el('option', { value: String(s), textContent: `×${s}` }));
  speedSelect.value = '1';
  const status = el('span', { id: 'status', className: 'status' });
  const bar = el('progress', { id: 'progress', max: 1, value: 0 });
  const cancelBtn = toolbarButton('cancel', 'Cancel');
  const progressBox = el('span', { className: 'progress-box', hidden: true }, bar, cancelBtn);
  const extra = el('span', { className: 'toolbar-extra' });
  const csvBtn = toolbarButton('export-csv', 'Save CSV');
  csvBtn.title = 'the charted run\'s trace as CSV (the columns of smclab run --csv)';
  const jsonBtn = toolbarButton('export-json', 'Save JSON');
  jsonBtn.title = 'the configuration on screen as JSON (smclab run takes it)';
  const fileInput = el('input', { type: 'file', accept: '.json,application/json', id: 'import-file', hidden: true });
  const loadBtn = toolbarButton('import-json', 'Load JSON');
  loadBtn.title = 'load a configuration from a JSON file (or drop one on the page)';
  const presentBtn = toolbarButton('present', 'Present');
  presentBtn.title = 'presentation mode: larger type, the charts on one screen, fullscreen (again to leave)';
  const linkBtn = toolbarButton('copy-link', 'Copy link');
  linkBtn.title = 'copy the link to this run: preset, settings, lanes and speed';
  const keepBtn = toolbarButton('keep-run', 'Keep this run');
  keepBtn.title = 'pin the charted run as a faded overlay on the charts, to compare the next runs with it (key K)';
  const files = el('span', { className: 'toolbar-files' }, keepBtn, csvBtn, jsonBtn, loadBtn, fileInput, linkBtn, presentBtn);
  const presetLabel = el('label', {}, 'Preset ', presetSelect);
  const toolbar = el('div', { className: 'toolbar' }, presetLabel, playBtn, resetBtn,
    instantBtn, el('label', {}, 'Speed ', speedSelect), extra, files, status, progressBox);
  const description = el('p', { id: 'preset-description', className: 'description' });
  // The status line: the page's one live region (polite), for notices and errors alike.
  const generalError = el('p', { className: 'general-error', id: 'config-error', role: 'status' });
  const side = el('div', { className: 'panel-col' });
  const panelHost = el('aside', { className: 'panel', id: 'params' });
  const results = el('div', { className: 'results', id: 'results', tabIndex: -1 });
  results.setAttribute('aria-label', 'charts and results');
  // The panel folds away (on a phone or in an iframe the charts come first, the panel after).
  const sideBox = el('details', { className: 'panel-details', id: 'panel-details', open: true },
    el('summary', { textContent: 'Parameters' }), side);
  // Embedded (the site's header hidden), the lab keeps a heading of its own.
  const embedTitle = el('h1', { className: 'embed-title', textContent: `SMC Lab: ${schema.find((s) => s.lab === lab.name)?.title ?? lab.name}` });
  const labRoot = el('div', { className: `lab ${lab.name}` }, embedTitle, toolbar, description, generalError,
    el('div', { className: 'lab-body' }, sideBox, results));
  root.append(labRoot);

  const fields = schema.find((s) => s.lab === lab.name).fields;
  const groups = choiceGroups(lab);
  const optionsOfGroup = (g) => fields.find((f) => f.path === g.field)?.options ?? [];
  const options = groups.flatMap(optionsOfGroup);
  const colours = Object.fromEntries(options.map((o, i) => [o.value, PALETTE[i % PALETTE.length]]));
  let dirty = true;
  let viewState = null;

  let controller = null;
  let panel = null;
  let choices = [];
  const view = {
    config(config) {
      panel.refresh(config);
      presetSelect.value = controller.state.preset;
      speedSelect.value = String(controller.state.speed);
      description.textContent = controller.presets.find((p) => p.name === controller.state.preset)?.description ?? '';
      for (const c of choices) c.set(controller.state.lanes ?? groups.flatMap((g) => g.defaults));
      views.config?.(config);
    },
    error(path, message) {
      const target = fieldOfMessage(message, panel.paths) ?? path;
      const shown = panel.setError(target, message) || (views.error?.(target, message) ?? false);
      // Beside its field, and said in the status line (the one live region).
      if (shown) generalError.textContent = `Not applied: ${message}`;
      return shown;
    },
    clearErrors() {
      panel.clearErrors();
      views.clearErrors?.();
    },
    general(text) { generalError.textContent = text; },
    status() { dirty = true; },
    progress(fraction) {
      progressBox.hidden = fraction === null;
      if (fraction !== null) bar.value = fraction;
    },
    reset(state) { views.reset(state); dirty = true; },
    pins(pins) { renderPins(pins); },
    render(state) { viewState = state; dirty = true; },
  };

  controller = createLabController({
    lab,
    engine,
    presets,
    schema,
    view,
    location: {
      search: () => window.location.search,
      replace: (q) => window.history.replaceState(null, '', q),
      push: (q) => window.history.pushState(null, '', q),
    },
  });
  // The presets under their groups (from Rust), each by a human name: its description
  // without the lab's prefix; the machine name stays in the URL and the tooltip.
  const groupsOf = new Map();
  for (const p of controller.presets) {
    const key = p.group ?? '';
    if (!groupsOf.has(key)) {
      const g = el('optgroup', { label: key || 'Presets' });
      groupsOf.set(key, g);
      presetSelect.append(g);
    }
    groupsOf.get(key).append(el('option', { value: p.name, textContent: humanName(p), title: `${p.name}: ${p.description}` }));
  }
  // One box per group; together they give the lanes (each value names its own group).
  const chosenAll = () => choices.flatMap((c) => c.chosen());
  choices = groups.map((g) => makeChoices({
    legend: g.legend,
    options: optionsOfGroup(g),
    colours,
    selected: controller.state.lanes ?? groups.flatMap((x) => x.defaults),
    onChange: () => controller.setLanes(chosenAll()),
  }));
  for (const c of choices) side.append(c.box);
  side.append(panelHost);
  panel = buildPanel(panelHost, fields, (path, value, opts) => controller.edit(path, value, opts), {
    busy: (final) => controller.busy(final),
    more: !!controller.state.panels.more,
    onMore: (open) => { if (open !== !!controller.state.panels.more) controller.setPanels({ more: open }); },
  });
  const views = lab.mount({ results, side, panelHost, extra, controller, engine, fields, options, colours });
  const tune = mountTunePanel(results, { controller, engine, specs: tuningSpecs, fields });
  let theory = null; // the theory panel, mounted with the page's other panels below
  // The open panels ride in the link.
  const showPanels = () => {
    sideBox.open = controller.state.panels.params;
    panel.setMore(!!controller.state.panels.more);
    if (tune) tune.box.open = controller.state.panels.tune;
    if (theory) theory.box.open = !!controller.state.panels.theory;
  };
  showPanels();
  sideBox.addEventListener('toggle', () => controller.setPanels({ params: sideBox.open }));
  tune?.box.addEventListener('toggle', () => controller.setPanels({ tune: tune.box.open }));

  csvBtn.addEventListener('click', () => {
    const run = controller.state.runs[0];
    if (run) download(fileName(controller.state.preset, 'csv'), traceCsv(run.buffers[0]), 'text/csv');
  });
  jsonBtn.addEventListener('click', () => {
    download(fileName(controller.state.preset, 'json'), `${JSON.stringify(controller.state.config, null, 2)}\n`, 'application/json');
  });
  const importFile = async (file) => {
    const { config, error } = await readConfigFile(file);
    if (error) view.general(error);
    // A lesson file (a course author's): the lesson panel reads it.
    else if (Array.isArray(config.steps) && typeof config.id === 'string') lessonPanel.load(config, file.name);
    else controller.importConfig(config, file.name);
  };
  loadBtn.addEventListener('click', () => fileInput.click());
  linkBtn.addEventListener('click', async () => {
    const url = window.location.href;
    // A lesson loaded from a file does not ride in a link: the link says so.
    const note = controller.state.lesson?.file ? ` It names the lesson ${controller.state.lesson.id}, loaded from a file, which a link cannot carry: send the lesson's file with it.` : '';
    try {
      await navigator.clipboard.writeText(url);
      view.general(`Link copied: ${url}${note}`);
    } catch {
      // No clipboard (an insecure origin, a refused permission): show it to copy by hand.
      window.prompt('Copy this link:', url);
    }
  });
  /** Presentation mode: the page's class (type and layout), the panel folded, fullscreen
   * when the browser allows it. */
  const present = (on, { fullscreen = false } = {}) => {
    document.body.classList.toggle('present', on);
    presentBtn.setAttribute('aria-pressed', String(on));
    presentBtn.textContent = on ? 'Leave presentation' : 'Present';
    if (on) sideBox.open = false;
    if (fullscreen && on && !document.fullscreenElement) document.documentElement.requestFullscreen?.().catch(() => {});
    if (!on && document.fullscreenElement) document.exitFullscreen?.().catch(() => {});
    dirty = true;
    window.dispatchEvent(new Event('resize'));
  };
  presentBtn.addEventListener('click', () => {
    const on = !controller.state.present;
    controller.setPresent(on);
    present(on, { fullscreen: true });
  });
  window.addEventListener('popstate', () => {
    // A field keeps what is typed in it while it has the focus; Back replaces every value.
    document.activeElement?.blur?.();
    view.clearErrors();
    controller.restore(window.location.search);
    lessonPanel.redraw();
    showPanels();
    present(controller.state.present);
  });
  fileInput.addEventListener('change', () => {
    if (fileInput.files[0]) importFile(fileInput.files[0]);
    fileInput.value = '';
  });
  labRoot.addEventListener('dragover', (ev) => { if (ev.dataTransfer?.types?.includes('Files')) ev.preventDefault(); });
  labRoot.addEventListener('drop', (ev) => {
    const file = ev.dataTransfer?.files?.[0];
    if (!file) return;
    ev.preventDefault();
    importFile(file);
  });
  // Page-level keys, unless a field has the focus: Space plays or pauses, R resets, I runs
  // to the end at once, K keeps the run.
  window.addEventListener('keydown', (ev) => {
    if (ev.ctrlKey || ev.metaKey || ev.altKey || ev.repeat) return;
    const t = ev.target;
    // Typing goes to the field; on a button, a slider or a fold the letters still work (Space
    // is the control's own).
    const typing = t && (t.isContentEditable || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || (t.tagName === 'INPUT' && t.type !== 'range' && t.type !== 'checkbox'));
    if (typing) return;
    const own = t && (['BUTTON', 'SUMMARY', 'A'].includes(t.tagName) || t.tagName === 'INPUT');
    const key = ev.key.toLowerCase();
    if (key === ' ' && own) return;
    if (key === ' ') controller.play();
    else if (key === 'r') controller.reset();
    else if (key === 'i') controller.instant();
    else if (key === 'k') controller.keep();
    else return;
    ev.preventDefault();
  });
  keepBtn.addEventListener('click', () => controller.keep());
  playBtn.addEventListener('click', () => controller.play());
  resetBtn.addEventListener('click', () => controller.reset());
  instantBtn.addEventListener('click', () => controller.instant());
  cancelBtn.addEventListener('click', () => controller.cancel());
  speedSelect.addEventListener('change', () => controller.setSpeed(Number(speedSelect.value)));
  presetSelect.addEventListener('change', () => { view.clearErrors(); controller.loadPreset(presetSelect.value); });
  window.addEventListener('resize', () => { dirty = true; });

  let firstStep = null; // the first step above the charts, below
  // It gives way to an open lesson (the lesson panel says when it draws) and to embed mode.
  const showFirstStep = () => { if (firstStep) firstStep.hidden = !lessonPanel.el.hidden || controller.state.embed; };
  const lessonPanel = mountLessonPanel({ results, toolbar, after: presetLabel, controller, engine, lessons, lab: lab.name,
    labs: labs.map((s) => ({ lab: s.lab, title: s.title })),
    presets: controller.presets, say: (text) => view.general(text),
    onDraw: () => showFirstStep() });
  const viewError = el('p', { className: 'view-error', id: 'view-error', hidden: true });
  // The kept runs: each with its style, its settings and a button that removes it.
  const pinList = el('ul', { className: 'pins', id: 'pins', hidden: true });
  pinList.setAttribute('aria-label', 'kept runs');
  // The theory of the lab, closed unless the link opens it.
  const theoryHost = el('div', { className: 'theory-host' });
  theory = mountTheoryPanel(theoryHost, { content: lab.theory, panelHost, sideBox, open: controller.state.panels.theory,
    onToggle: (open) => { if (open !== controller.state.panels.theory) controller.setPanels({ theory: open }); } });
  // The first step (the schema's): what the lab shows, in a sentence, and a button that
  // opens the lesson to begin with; shown while no lesson is open.
  const first = schema.find((s) => s.lab === lab.name).first_step;
  const startBtn = el('button', { type: 'button', id: 'first-step-start', className: 'first-step-start', textContent: first.action });
  startBtn.addEventListener('click', () => lessonPanel.start(first.lesson));
  firstStep = el('section', { id: 'first-step', className: 'first-step' },
    el('p', { className: 'first-step-intro', textContent: first.intro }), startBtn);
  firstStep.setAttribute('aria-label', 'where to begin');
  showFirstStep();
  results.prepend(firstStep, viewError, lessonPanel.el, theoryHost, pinList);
  function renderPins(pins) {
    pinList.hidden = pins.length === 0;
    pinList.replaceChildren(...pins.map((p) => {
      const swatch = el('span', { className: 'pin-swatch' });
      swatch.style.borderTopColor = p.colour;
      swatch.style.borderTopStyle = p.dash.length ? 'dashed' : 'solid';
      const remove = el('button', { type: 'button', className: 'pin-remove', textContent: '×', title: `remove kept run ${p.n}` });
      remove.setAttribute('aria-label', `remove kept run ${p.n}`);
      remove.addEventListener('click', () => controller.unpin(p.id));
      const item = el('li', { className: 'pin' }, swatch, el('span', { className: 'pin-label', textContent: `Kept ${p.n}${p.finished ? '' : ' (part)'}: ${p.label}` }), remove);
      item.dataset.pin = p.id;
      return item;
    }));
    if (pins.length > 1) {
      const all = el('button', { type: 'button', className: 'pin-clear', textContent: 'Remove all' });
      all.addEventListener('click', () => controller.unpin());
      pinList.append(el('li', { className: 'pin' }, all));
    }
  }

  /** Draws the lab's views; a view that throws is reported above them, and the page's frames
   * (play, the other views, the controls) go on. */
  function render(state) {
    try {
      views.render(state);
      viewError.hidden = true;
    } catch (e) {
      console.error('view', e); // for the console and the tests: a failure is a bug
      viewError.textContent = `A view could not be drawn: ${e?.message ?? e}. The simulation goes on; the views try again with the next data.`;
      viewError.hidden = false;
    }
  }

  let playedFrames = 0; // frames rendered while playing, to let the speed settle
  function frame(now) {
    // The next frame first, so that nothing below can stop the page's frames.
    requestAnimationFrame(frame);
    controller.frame(now);
    if (dirty && viewState) {
      dirty = false;
      render(viewState);
      const s = controller.state;
      lessonPanel.update(s);
      // Playing slower than asked (after a second to settle) is said plainly.
      playedFrames = s.playing ? playedFrames + 1 : 0;
      const behind = s.playing && playedFrames > 60 && s.effective < 0.8 * s.speed;
      labRoot.dataset.behind = behind ? '1' : '0';
      status.textContent = views.status(s) + (s.playing ? ` · running at ×${s.effective.toPrecision(2)}` : '')
        + (behind ? ` (falls behind ×${s.speed}: the simulation cannot go faster on this machine)` : '');
      if (s.playing) setIconLabel(playBtn, 'pause', 'Pause');
      else setIconLabel(playBtn, 'play', 'Play');
      // For tests and embedding pages: what the runs on screen are doing.
      labRoot.dataset.run = s.running ? 'running' : s.playing ? 'playing' : s.runs.length && s.runs.every((r) => r.finished) ? 'done' : 'ready';
    }
  }
  controller.start();
  if (controller.state.present) present(true);
  requestAnimationFrame(frame);
  return controller;
}
