// The lab controller: one state object for what every lab shares (the preset, the overrides,
// the lanes, validation beside the field, play / pause / reset / speed, the URL) and the edit
// -> validate -> run cycle through the simulation engine. A lab only declares its runs and
// its views. No DOM here: the page passes a `view` of callbacks, so node tests drive it.

import { applyOverrides, diffPaths, getPath, withPath } from './config_edit.js';
import { formatState, readState } from './url_state.js';
import { TraceBuffer } from './trace_buffer.js';
import { copyBuffer, MAX_PINS, pinLabel, pinStyle } from './pins.js';

/** A run that takes longer than this shows a progress bar, ms. */
export const PROGRESS_AFTER_MS = 500;

/** A lab's choice groups as a list (a lab may declare one group or several). */
export function choiceGroups(lab) {
  return [lab.choices ?? []].flat();
}

/**
 * The runs of `config`: the configuration itself first (the charted run, keyed by its value of
 * the field being compared), then one run for each chosen value of each group (the ABS lanes,
 * the VSS overlays, the compared approximators), that field set to it. `optionsOf(field)`
 * lists a field's values, to tell which group a chosen value belongs to; `lane(config)` is
 * what a compared run's configuration becomes (the lab's `lane`: what the page draws of the
 * charted run alone left out).
 */
export function runsOf(config, lanes, groups, optionsOf = () => null, lane = (c) => c) {
  if (!groups.length) return [{ key: 'run', config }];
  const chosen = lanes ?? groups.flatMap((g) => g.defaults);
  // The charted run is keyed in the group being compared (the first with a chosen value).
  const compared = groups.find((g) => chosen.some((v) => optionsOf(g.field)?.includes(v))) ?? groups[0];
  const runs = [{ key: getPath(config, compared.field), config }];
  for (const g of groups) {
    const own = optionsOf(g.field);
    const here = getPath(config, g.field);
    for (const v of chosen) {
      if (v === here || (own && !own.includes(v)) || runs.some((r) => r.key === v)) continue;
      runs.push({ key: v, config: lane(withPath(config, g.field, v)) });
    }
  }
  return runs;
}

/**
 * `lab`: `{name, defaultPreset, choices?: {legend, field, defaults} or a list of them,
 * adjust?(candidate, path, value), adjusted?(path), onPreset?(name, state), lane?(config)}`;
 * the first run is the charted one.
 * `engine`: the worker client (`run`, `sweep`). `presets`, `schema`: from the wasm module.
 * `location`: `{search(), replace(query), push?(query)}` (a user's change of preset,
 * parameters, lanes or a loaded file pushes a history entry, so Back undoes it). `view`: `{config(c), error(path, msg) -> bool,
 * clearErrors(), general(text), status(state), progress(fraction | null), reset(state),
 * render(state)}`. `clock()`: ms.
 */
export function createLabController({ lab, engine, presets, schema, location, view, clock = () => performance.now() }) {
  const list = presets.filter((p) => p.config.lab === lab.name);
  const fields = schema.find((s) => s.lab === lab.name)?.fields ?? [];
  const groups = choiceGroups(lab);
  const optionsOf = (field) => fields.find((f) => f.path === field)?.options?.map((o) => o.value) ?? null;
  const choiceOptions = groups.flatMap((g) => fields.find((f) => f.path === g.field)?.options ?? []);
  const labelOf = (key) => choiceOptions.find((o) => o.value === key)?.label ?? key;
  const link = readState(location.search(), fields);
  const state = {
    lab: lab.name,
    embed: link.embed,
    present: link.present,
    panels: { ...link.panels },
    preset: list.some((p) => p.name === link.preset) ? link.preset : lab.defaultPreset,
    overrides: {},
    config: null,
    lanes: link.lanes,
    speed: lab.speeds?.includes(link.speed) ? link.speed : 1,
    playing: false,
    play: false, // the runs on screen wait for advance() (true) or run to their end (false)
    runs: [],
    skipped: [],
    running: false,
    startedAt: 0,
    progress: null,
    effective: 0,
    message: '',
    pending: [], // jobs sent, not yet answered: [{job, config, overrides, path}]
    draft: null, // the settings of the last refused edit, which the next edit builds on
    liveDraft: null, // the settings of the last live change sent, not yet answered: {config, overrides}
    job: null,
    lesson: link.lesson, // the open lesson: {id, step} (step from 1), or null
    pins: [], // kept runs: [{id, n, label, preset, overrides, key, buffers, summary, snapshot, colour, dash, cache}]
    liveChanges: [], // the live changes of the run on screen: [{path, value, t}]
  };
  let owed = 0;
  let pinCount = 0;
  let lastFrame = null;
  let lastSim = 0;

  const presetOf = (name) => list.find((p) => p.name === name);

  /** Writes the state into the URL: a new history entry when `push` (a user's change) and
   * the query changed, else in place. */
  function writeUrl(push = false) {
    const query = formatState({
      lab: state.lab,
      preset: state.preset,
      embed: state.embed,
      present: state.present,
      panels: state.panels,
      overrides: state.overrides,
      lanes: state.lanes ? state.lanes.join(',') : null,
      speed: state.speed,
      lesson: state.lesson,
    });
    if (push && location.push && query !== location.search()) location.push(query);
    else location.replace(query);
  }

  function say(text) {
    state.message = text;
    view.general([text, ...state.skipped.map((s) => s.text)].filter(Boolean).join(' '));
  }

  /** Applies a chunk of the job on screen. */
  function apply(msg) {
    for (const part of msg.parts) {
      let run = state.runs.find((r) => r.key === part.key);
      if (!run) {
        run = { key: part.key, buffers: part.traces.map((t) => new TraceBuffer(t.names)), info: null };
        state.runs.push(run);
      }
      part.traces.forEach((t, j) => run.buffers[j].append(t));
      run.summary = part.summary;
      // A run kept while its summary waited for its best fit takes the fit when it comes.
      for (const p of state.pins) {
        if (p.source === run && !part.summary?.best_fit_pending) {
          p.summary = part.summary;
          p.source = null;
        }
      }
      run.snapshot = part.snapshot;
      if (part.info !== undefined) run.info = part.info;
      run.time = part.time;
      run.tEnd = part.tEnd;
      run.finished = part.finished;
    }
    // Lanes split over two workers arrive in two streams: keep the lanes' order, and the
    // lanes either worker left out.
    if (msg.order) {
      state.runs.sort((a, b) => msg.order.indexOf(a.key) - msg.order.indexOf(b.key));
      if ((msg.skipped ?? []).length !== state.skipped.length) {
        state.skipped = msg.skipped.map((s) => ({ key: s.key, text: `${labelOf(s.key)} left out: ${s.message}` }));
        say(state.message);
      }
    }
    state.progress = msg.progress;
    if (msg.done) {
      state.running = false;
      if (state.playing) state.playing = false;
    }
    view.progress(state.running && clock() - state.startedAt > PROGRESS_AFTER_MS ? state.progress : null);
    view.render(state);
    view.status(state);
  }

  /** Sends `config` as a new job; it replaces the runs on screen once the worker accepts it. */
  function submit(config, { overrides = state.overrides, path = '', play = state.play, onReject = null, andPlay = false, note = '', push = false } = {}) {
    const entry = { config, overrides, path, play, andPlay, note, push };
    const job = engine.run(runsOf(config, state.lanes, groups, optionsOf, lab.lane), {
      play,
      chunk: (msg) => {
        const i = state.pending.indexOf(entry);
        if (i >= 0) commit(entry, i, msg);
        else if (state.job === job) apply(msg);
      },
      rejected: ({ message, field }) => {
        const i = state.pending.indexOf(entry);
        if (i >= 0) state.pending.splice(i, 1);
        // Like a form: the refused entry stays, so that a change that needs two fields (A
        // and B of a new size) can be made one field at a time.
        if (!onReject && state.pending.length === 0) state.draft = entry;
        if (onReject) onReject(message);
        else if (!view.error(field || path, message)) say(message);
        view.config(newest().config);
      },
      failed: (message) => {
        const i = state.pending.indexOf(entry);
        if (i >= 0) state.pending.splice(i, 1);
        if (state.job === job || i >= 0) {
          state.running = false;
          state.playing = false;
          view.progress(null);
          say(`The run stopped: ${message}.`);
          view.status(state);
        }
      },
    });
    entry.job = job;
    state.pending.push(entry);
    return job;
  }

  /** The newest settings: those of the last job sent, the refused draft, or those on
   * screen. */
  function newest() {
    return state.pending[state.pending.length - 1] ?? state.draft ?? state.liveDraft ?? state;
  }

  function commit(entry, index, msg) {
    // Older pending jobs are superseded by this one; newer ones may still replace it.
    for (const old of state.pending.splice(0, index + 1)) if (old !== entry) old.job.cancel();
    if (state.job && state.job !== entry.job) state.job.cancel();
    state.job = entry.job;
    state.draft = null;
    state.config = entry.config;
    state.overrides = entry.overrides;
    state.play = entry.play;
    state.playing = entry.andPlay || (state.playing && entry.play);
    state.running = !entry.play;
    state.startedAt = clock();
    state.runs = [];
    state.liveChanges = []; // the live changes of this run: [{path, value, t}]
    state.skipped = (msg.skipped ?? []).map((s) => ({ key: s.key, text: `${labelOf(s.key)} left out: ${s.message}` }));
    owed = 0;
    lastSim = 0;
    view.clearErrors();
    say(entry.note);
    writeUrl(entry.push);
    view.config(state.config);
    view.reset(state);
    apply(msg);
  }

  /** A change of field `path` to `value` (from the panel, a canvas, a lab control); `push`
   * false replaces the link's history entry instead of adding one (a drag's later moves). */
  function edit(path, value, { push = true } = {}) {
    const base = newest();
    let candidate;
    try {
      candidate = withPath(base.config, path, value);
    } catch (e) {
      view.error(path, e.message);
      return;
    }
    if (lab.adjust) candidate = lab.adjust(candidate, path, value, base.config);
    const overrides = { ...base.overrides, [path]: value };
    // Fields the lab adjusted along with the edit are kept in the link too.
    for (const p of lab.adjusted?.(path) ?? []) overrides[p] = getPath(candidate, p);
    if (live(path, candidate, overrides, push)) return;
    submit(candidate, { overrides, path, play: state.playing, andPlay: state.playing, push });
  }

  /** True while the last change is owed an answer (a run not yet begun or, stopped, not yet
   * run to its end; a live change not yet taken): a slider waits for it before it sends its
   * newest value, so that each run a drag starts is drawn whole rather than cut off. For the
   * `final` value of a drag a run under way does not count: that value replaces it at once. */
  function busy(final = false) {
    return state.pending.length > 0 || state.liveDraft !== null || (!final && state.running);
  }

  /** While the runs play, a change of a live field (the schema's `live`: a gain, the
   * disturbance, the reference) is sent to the running simulations, which take it from their
   * current state; returns false when the change needs a restart instead. A change the
   * worker refuses as needing a restart restarts; an invalid value is shown beside its field
   * and the runs play on as they were. */
  function live(path, candidate, overrides, push = true) {
    const field = fields.find((f) => f.path === path);
    const job = state.job;
    if (!field?.live || !state.playing || !state.play || !job?.retune || state.pending.length || state.draft) return false;
    const runs = runsOf(candidate, state.lanes, groups, optionsOf);
    const keys = (list) => list.map((r) => r.key).join(',');
    if (keys(runs) !== keys(runsOf(state.config, state.lanes, groups, optionsOf))) return false;
    const entry = { config: candidate, overrides };
    state.liveDraft = entry;
    job.retune(runs).then((answer) => {
      if (state.liveDraft === entry) state.liveDraft = null;
      if (state.job !== job) return; // replaced by a restart meanwhile
      if (answer.ok) {
        state.config = candidate;
        state.overrides = overrides;
        writeUrl(push);
        const t = Math.max(0, ...state.runs.map((r) => r.time ?? 0));
        state.liveChanges.push({ path, value: getPath(candidate, path), t });
        view.clearErrors();
        say(`${field.label.replace(/_/g, '')} changed at t = ${t.toFixed(3)} s, from the current state.`);
        view.config(newest().config);
        view.status(state);
      } else if (/changes only with a restart/.test(answer.message) || !answer.field) {
        submit(candidate, { overrides, path, play: true, andPlay: true, push: true });
      } else {
        if (!view.error(answer.field || path, answer.message)) say(answer.message);
        view.config(newest().config);
      }
    });
    return true;
  }

  /** Loads preset `name` with the link's `keep` overrides; `note` is shown once it runs.
   * `push`: a user's choice, which adds a history entry. */
  function loadPreset(name, keep = {}, note = '', { push = true } = {}) {
    const p = presetOf(name) ?? presetOf(lab.defaultPreset) ?? list[0];
    state.preset = p.name;
    state.draft = null;
    lab.onPreset?.(p.name, state);
    state.playing = false;
    const refused = (message) => [note, `The link's settings were not valid, so the preset is shown: ${message}`].filter(Boolean).join(' ');
    let candidate;
    try {
      candidate = applyOverrides(p.config, keep);
    } catch (e) {
      submit(p.config, { overrides: {}, play: false, note: refused(e.message), push });
      return;
    }
    submit(candidate, {
      overrides: { ...keep },
      play: false,
      note,
      push,
      onReject: (message) => submit(p.config, { overrides: {}, play: false, note: refused(message) }),
    });
  }

  /** Loads a whole configuration (from a file): kept as overrides on the preset on screen, so
   * the link carries it; one the worker refuses leaves the settings on screen as they were
   * and says why. */
  function importConfig(config, source = 'the file') {
    if (config?.lab !== lab.name) {
      say(`${source} holds ${/^[aeiou]/i.test(config?.lab ?? 'unnamed') ? 'an' : 'a'} ${config?.lab ?? 'unnamed'} configuration, not one of the ${lab.name} lab: open that lab to load it.`);
      return;
    }
    const base = presetOf(state.preset)?.config ?? state.config;
    const overrides = diffPaths(base, config);
    state.playing = false;
    submit(config, {
      overrides,
      play: false,
      note: `Loaded ${source}.`,
      push: true,
      onReject: (message) => say(`${source} was not loaded, the settings on screen are kept: ${message}`),
    });
  }

  /** Play or pause. Playing starts over from t = 0 when the runs on screen have ended. */
  function play() {
    if (state.playing) {
      state.playing = false;
      view.status(state);
      return;
    }
    const ended = !state.play || state.runs.every((r) => r.finished);
    if (ended) {
      submit(state.config, { play: true, andPlay: true });
    } else {
      state.playing = true;
      lastFrame = null;
      view.status(state);
    }
  }

  function reset() {
    state.playing = false;
    submit(state.config, { play: true });
  }

  function instant() {
    state.playing = false;
    submit(state.config, { play: false });
  }

  function cancel() {
    if (!state.job || !state.running) return;
    state.job.cancel();
    state.running = false;
    view.progress(null);
    const t = Math.max(0, ...state.runs.map((r) => r.time ?? 0));
    say(`Cancelled at t = ${t.toFixed(3)} s.`);
    view.status(state);
  }

  /** "Keep this run": pins a copy of the charted run (as far as it has run); more than
   * MAX_PINS drop the oldest. Returns the pin, or null with nothing on screen. */
  function keep() {
    const run = state.runs[0];
    if (!run || !run.buffers[0]?.length) {
      say('There is no run to keep yet.');
      return null;
    }
    pinCount += 1;
    const lane = groups.length && state.runs.length > 1 ? labelOf(run.key) : '';
    const pin = {
      id: `pin-${pinCount}`,
      n: pinCount,
      label: pinLabel(state.preset, state.overrides, lane, state.liveChanges),
      preset: state.preset,
      overrides: { ...state.overrides },
      key: run.key,
      buffers: run.buffers.map(copyBuffer),
      summary: run.summary,
      snapshot: run.snapshot,
      finished: !!run.finished,
      // Only while the summary waits for its best fit (see apply).
      source: run.summary?.best_fit_pending ? run : null,
      ...pinStyle(pinCount),
      cache: new Map(),
    };
    state.pins.push(pin);
    const dropped = state.pins.length > MAX_PINS ? state.pins.shift() : null;
    say(dropped ? `Kept run ${pin.n}; run ${dropped.n} was dropped (at most ${MAX_PINS} are kept).` : `Kept run ${pin.n}.`);
    view.pins?.(state.pins);
    view.render(state);
    return pin;
  }

  /** Removes the pin `id` (all pins with no id). */
  function unpin(id) {
    state.pins = id === undefined ? [] : state.pins.filter((p) => p.id !== id);
    view.pins?.(state.pins);
    view.render(state);
  }

  /** Opens lesson step `{id, step}` (null closes the lesson). With `write`, the URL now;
   * else with the next run's (a step's preset, which pushes one history entry for both). */
  function setLesson(lesson, { write = true } = {}) {
    state.lesson = lesson ? { id: lesson.id, step: lesson.step, ...(lesson.file ? { file: true } : {}) } : null;
    if (write) writeUrl(true);
  }

  /** Which panels are open (`{params, tune}`, kept in the link). */
  function setPanels(panels) {
    state.panels = { ...state.panels, ...panels };
    writeUrl();
  }

  /** Presentation mode on or off (kept in the link). */
  function setPresent(on) {
    state.present = !!on;
    writeUrl();
  }

  function setSpeed(speed) {
    state.speed = speed;
    writeUrl();
  }

  /** New lanes re-run the last valid settings (a refused draft stays as it is). */
  function setLanes(lanes) {
    state.lanes = lanes;
    const valid = state.pending[state.pending.length - 1] ?? state;
    submit(valid.config, { overrides: valid.overrides, push: true });
  }

  /** Called once per animation frame: asks the worker for the next slice of a played run. */
  function frame(now) {
    if (state.playing && state.job && state.play) {
      if (lastFrame !== null) owed += (state.speed * Math.min(now - lastFrame, 100)) / 1000;
      lastFrame = now;
      if (owed > 0 && state.job.advance(owed)) {
        const t = Math.max(0, ...state.runs.map((r) => r.time ?? 0));
        if (lastSim > 0 || t > 0) {
          const rate = (t - lastSim) / Math.max(owed, 1e-9);
          state.effective = 0.9 * state.effective + 0.1 * rate * state.speed;
        }
        lastSim = t;
        owed = 0;
      }
    } else {
      lastFrame = null;
    }
    if (state.running) view.progress(clock() - state.startedAt > PROGRESS_AFTER_MS ? state.progress : null);
  }

  function start() {
    const note = link.refused.length ? `Ignored link settings the ${lab.name} lab does not have: ${link.refused.join(', ')}.` : '';
    loadPreset(state.preset, link.overrides, note, { push: false });
  }

  /** Back or Forward: the state of the history entry's query, without a new entry. */
  function restore(search) {
    const l = readState(search, fields);
    state.lanes = l.lanes;
    state.speed = lab.speeds?.includes(l.speed) ? l.speed : 1;
    state.present = l.present;
    state.panels = { ...l.panels };
    state.lesson = l.lesson;
    const name = list.some((p) => p.name === l.preset) ? l.preset : lab.defaultPreset;
    loadPreset(name, l.overrides, '', { push: false });
  }

  /** The runs of the settings on screen (the lanes of a sweep). */
  const runs = () => runsOf(state.config, state.lanes, groups, optionsOf);

  return { state, fields, edit, busy, keep, unpin, setLesson, loadPreset, importConfig, restore, setPresent, setPanels, play, reset, instant, cancel, setSpeed, setLanes, frame, start, runs, presets: list };
}
