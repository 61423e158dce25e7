// The lesson panel: a picker of the lessons (data files compiled into the wasm module, or a
// course author's file loaded on the page) and the open lesson's step: its question to
// predict, the run, what to look for, and its goal checked from the run's summary by the
// module's checkGoal (the CLI's `smclab lesson` check). The lesson and step ride in the link.
// A step with a question runs only once the student has committed a prediction, which is
// shown beside the result; the predictions, results and goals make the lesson's record, which
// can be saved as JSON and printed (issue 28, item 3).
import { el } from '../form.js';
import { applyOverrides, diffPaths } from '../config_edit.js';
import { fmt } from '../format.js';
import { download } from '../export.js';


const show = (v) => (typeof v === 'string' ? v : JSON.stringify(v));

/** How a run that did not complete ended, in words (`the run diverged at t = 0.016 s: x
 * left its range`), or null when it completed. */
export function endedEarly(outcome) {
  switch (outcome?.status) {
    case 'diverged':
      return `the run diverged at t = ${fmt(outcome.at_s)} s: ${outcome.variable} left its range`;
    case 'step_past_stability_limit':
      return `the run stopped at t = ${fmt(outcome.at_s)} s: the step left ${outcome.method}'s stability limit (|λ| dt = ${fmt(outcome.lambda_dt)} against ${fmt(outcome.limit)})`;
    case 'stopped_at_limit':
      return `the run stopped at t = ${fmt(outcome.at_s)} s, at its ${outcome.limit}`;
    default:
      return null;
  }
}

/** The goal's report in words: what is missing, or that it is reached. */
export function goalText(report) {
  if (report.met) return 'Goal reached.';
  const missing = report.conditions.filter((c) => !c.met).map((c) => (c.value === null || c.value === undefined
    ? `${c.label} was not reached`
    : `${c.label} is ${fmt(c.value)}, it must be ${c.op} ${fmt(c.target)}`));
  if (report.outside.length) missing.push(`this goal allows no change of ${report.outside.join(', ')}`);
  return `Not yet: ${missing.join('; ')}.`;
}

/**
 * Mounts the picker in `toolbar` (after `after`); the page places the panel (`el`).
 * `lessons`: every lab's, listed under `labs` (the module's `{lab, title}`); `presets`: this
 * lab's. Returns `{el, update(state), load(lesson), redraw()}`.
 */
export function mountLessonPanel({ results, toolbar, after, controller, engine, lessons, lab, labs = [], presets, say, onDraw = null }) {
  const all = [...lessons];
  const picker = el('select', { id: 'lesson', title: 'guided lessons: a preset, a question, the run, a goal' });
  const label = el('label', { className: 'lesson-picker' }, 'Lesson ', picker);
  after.after(label);
  const panel = el('section', { id: 'lesson-panel', className: 'lesson', hidden: true });
  panel.setAttribute('aria-label', 'lesson');
  let checked = null; // the run whose goal was last checked
  let startupNote = null; // what the link's lesson needs said, once the first run is on screen
  let seen = false; // the step's run has ended once: show what to look for
  const fromFile = new Set(); // ids of the lessons loaded from a file on this page
  // The record of each lesson opened on this page: {lesson, title, lab, source, steps: [{step,
  // title, question, prediction, predicted_at, result, goal}]}.
  const records = new Map();
  const recordOf = (lesson) => {
    if (!records.has(lesson.id)) {
      records.set(lesson.id, { lesson: lesson.id, title: lesson.title, lab: lesson.lab, source: fromFile.has(lesson.id) ? 'file' : 'built-in', opened_at: new Date().toISOString(), steps: [] });
    }
    return records.get(lesson.id);
  };
  const entryOf = (lesson, n) => {
    const r = recordOf(lesson);
    const s = lesson.steps[n - 1];
    let e = r.steps.find((x) => x.step === n);
    if (!e) {
      e = { step: n, title: s.title, question: s.predict ?? null, prediction: null, predicted_at: null, result: null, goal: null };
      r.steps.push(e);
      r.steps.sort((a, b) => a.step - b.step);
    }
    return e;
  };
  const committed = (lesson, n) => !lesson.steps[n - 1].predict || records.get(lesson.id)?.steps.find((x) => x.step === n)?.prediction != null;

  function fillPicker() {
    picker.replaceChildren(el('option', { value: '', textContent: 'none' }));
    // The lessons under their labs' titles, in the module's order of labs.
    for (const { lab: key, title: name } of labs) {
      const mine = all.filter((l) => l.lab === key);
      if (!mine.length) continue;
      const g = el('optgroup', { label: name });
      for (const l of mine) g.append(el('option', { value: l.id, textContent: l.title, title: l.topic }));
      picker.append(g);
    }
    picker.value = controller.state.lesson?.id ?? '';
  }

  const current = () => {
    const open = controller.state.lesson;
    const lesson = open && all.find((l) => l.id === open.id && l.lab === lab);
    return lesson ? { lesson, n: Math.min(open.step, lesson.steps.length), step: lesson.steps[Math.min(open.step, lesson.steps.length) - 1] } : null;
  };

  /** Opens step `n` of lesson `id`; with `load`, runs the step's preset and settings. */
  function open(id, n, { load = true, extra = {} } = {}) {
    const lesson = all.find((l) => l.id === id);
    if (!lesson) return;
    if (lesson.lab !== lab) {
      // Another lab's lesson: that lab's page, on the lesson.
      window.location.assign(`?lab=${lesson.lab}&lesson=${lesson.id}&step=${n}`);
      return;
    }
    const step = lesson.steps[n - 1];
    // A question first: the step's run waits for the student's prediction (a solution, asked
    // for, does not).
    const waits = load && !committed(lesson, n) && !Object.keys(extra).length;
    controller.setLesson({ id, step: n, ...(fromFile.has(id) ? { file: true } : {}) }, { write: !load || waits });
    checked = null;
    seen = false;
    if (load && !waits) controller.loadPreset(step.preset, { ...(step.set ?? {}), ...extra }, `${lesson.title}, step ${n} of ${lesson.steps.length}.`);
    draw();
  }

  /** Commits the prediction `text` for step `n` of `lesson` and runs the step. */
  function commit(lesson, n, text) {
    const e = entryOf(lesson, n);
    e.prediction = text;
    e.predicted_at = new Date().toISOString();
    open(lesson.id, n);
  }

  /** The record of `lesson` as a JSON text. */
  const recordJson = (lesson) => `${JSON.stringify(recordOf(lesson), null, 2)}\n`;

  /** Prints the record of `lesson`: a page of its own, the rest of the page hidden. */
  function printRecord(lesson) {
    const r = recordOf(lesson);
    const sheet = el('section', { id: 'lesson-record' },
      el('h1', { textContent: `Lesson record: ${r.title}` }),
      el('p', { textContent: `${r.lab} lab, ${r.source === 'file' ? 'a lesson loaded from a file' : 'a built-in lesson'} (${r.lesson}); opened ${r.opened_at}, printed ${new Date().toISOString()}.` }),
      ...r.steps.map((s) => el('div', { className: 'record-step' },
        el('h2', { textContent: `Step ${s.step}: ${s.title}` }),
        ...(s.question ? [el('p', { textContent: `Question: ${s.question}` }), el('p', { textContent: `Prediction: ${s.prediction ?? '(none made)'}` })] : []),
        el('p', { textContent: `Result: ${s.result ? s.result.text : '(not run)'}` }),
        ...(s.goal ? [el('p', { textContent: `Goal: ${s.goal.text} ${s.goal.met ? 'Met.' : 'Not met.'} ${s.goal.report}` })] : []))));
    document.querySelector('#lesson-record')?.remove();
    document.body.append(sheet);
    document.body.classList.add('print-record');
    const done = () => {
      document.body.classList.remove('print-record');
      sheet.remove();
      window.removeEventListener('afterprint', done);
    };
    window.addEventListener('afterprint', done);
    window.print();
  }

  function close() {
    controller.setLesson(null);
    draw();
  }

  const status = el('p', { className: 'goal-status', id: 'goal-status' });

  function draw() {
    const c = current();
    picker.value = c?.lesson.id ?? '';
    panel.hidden = !c;
    onDraw?.(!!c);
    if (!c) {
      panel.replaceChildren();
      return;
    }
    const { lesson, n, step } = c;
    const closeBtn = el('button', { type: 'button', className: 'lesson-close', textContent: '×', title: 'close the lesson' });
    closeBtn.setAttribute('aria-label', 'close the lesson');
    closeBtn.addEventListener('click', close);
    const steps = el('ol', { className: 'lesson-steps' }, ...lesson.steps.map((s, i) => {
      const b = el('button', { type: 'button', textContent: s.title, className: i + 1 === n ? 'current' : '' });
      if (i + 1 === n) b.setAttribute('aria-current', 'step');
      b.addEventListener('click', () => open(lesson.id, i + 1));
      return el('li', {}, b);
    }));
    const runBtn = el('button', { type: 'button', id: 'lesson-run', textContent: 'Run this step' });
    runBtn.title = `load ${step.preset}${Object.keys(step.set ?? {}).length ? ' with the step\'s settings' : ''} and run it`;
    runBtn.addEventListener('click', () => open(lesson.id, n));
    const mine = records.get(lesson.id)?.steps.find((x) => x.step === n);
    const parts = [
      el('div', { className: 'lesson-head' }, el('h2', { textContent: `Lesson: ${lesson.title}` }), closeBtn),
      el('p', { className: 'lesson-topic', textContent: lesson.topic }),
    ];
    if (lesson.intro && n === 1) parts.push(el('p', { className: 'lesson-intro', textContent: lesson.intro }));
    parts.push(steps, el('h3', { textContent: `Step ${n} of ${lesson.steps.length}: ${step.title}` }));
    if (step.predict && !committed(lesson, n)) {
      // Predict, then commit, then run: the run waits for the prediction.
      const guess = el('textarea', { className: 'lesson-guess', id: 'lesson-guess', rows: 2, placeholder: 'Your prediction, before the run (it stays on this page, in the lesson record)' });
      guess.setAttribute('aria-label', 'your prediction');
      const commitBtn = el('button', { type: 'button', id: 'lesson-commit', textContent: 'Commit my prediction and run', disabled: true });
      guess.addEventListener('input', () => { commitBtn.disabled = guess.value.trim() === ''; });
      commitBtn.addEventListener('click', () => { if (guess.value.trim()) commit(lesson, n, guess.value.trim()); });
      parts.push(el('p', { className: 'lesson-predict' }, el('strong', { textContent: 'Predict. ' }), step.predict), guess,
        el('p', {}, commitBtn, el('span', { className: 'lesson-wait', textContent: ' The step runs once you have committed a prediction.' })));
    } else {
      if (step.predict) parts.push(el('p', { className: 'lesson-predict' }, el('strong', { textContent: 'Predict. ' }), step.predict));
      parts.push(el('p', {}, runBtn));
    }
    // The prediction beside the result, once the step has run.
    const yours = el('p', { className: 'lesson-yours', id: 'lesson-yours', hidden: !seen || !mine?.prediction },
      el('strong', { textContent: 'You predicted. ' }), mine?.prediction ?? '');
    parts.push(yours);
    const look = el('p', { className: 'lesson-look', id: 'lesson-look', hidden: !seen }, el('strong', { textContent: 'Look for. ' }), step.look ?? '');
    if (step.look) parts.push(look);
    if (step.goal) {
      parts.push(el('div', { className: 'lesson-goal' }, el('p', {}, el('strong', { textContent: 'Goal. ' }), step.goal.text), status));
      status.textContent = committed(lesson, n) ? 'The goal is checked when the run ends.' : 'The goal is checked once you have predicted and the step has run.';
      panel.dataset.goal = 'pending';
      if (Object.keys(step.solution ?? {}).length) {
        const apply = el('button', { type: 'button', id: 'lesson-solution', textContent: 'Apply this solution' });
        apply.addEventListener('click', () => open(lesson.id, n, { extra: step.solution }));
        parts.push(el('details', { className: 'lesson-solution' }, el('summary', { textContent: 'A solution' }),
          el('p', { textContent: Object.entries(step.solution).map(([p, v]) => `${p} = ${show(v)}`).join(', ') }), apply));
      }
    } else {
      delete panel.dataset.goal;
    }
    const prev = el('button', { type: 'button', id: 'lesson-prev', textContent: '‹ Previous step', disabled: n === 1 });
    prev.addEventListener('click', () => open(lesson.id, n - 1));
    const next = el('button', { type: 'button', id: 'lesson-next', textContent: 'Next step ›', disabled: n === lesson.steps.length });
    next.addEventListener('click', () => open(lesson.id, n + 1));
    const save = el('button', { type: 'button', id: 'lesson-save-record', textContent: 'Save record (JSON)' });
    save.title = 'the predictions, results and goals of this lesson on this page, as JSON';
    save.addEventListener('click', () => download(`lesson-record-${lesson.id}.json`, recordJson(lesson), 'application/json'));
    const print = el('button', { type: 'button', id: 'lesson-print-record', textContent: 'Print record' });
    print.addEventListener('click', () => printRecord(lesson));
    parts.push(el('nav', { className: 'lesson-nav' }, prev, next), el('p', { className: 'lesson-record-tools' }, save, print));
    panel.replaceChildren(...parts);
  }

  /** Called with each frame's state: when the charted run has ended, shows what to look for
   * and checks the step's goal (once a run). */
  function update(state) {
    if (startupNote && state.runs[0]?.finished && !state.pending.length) {
      say(startupNote);
      startupNote = null;
    }
    const c = current();
    if (!c) return;
    const run = state.runs[0];
    // A summary still waiting for its best fit (drawn first) is judged once the fit is in.
    if (!run || !run.finished || run.summary?.best_fit_pending || state.pending.length || run === checked) return;
    // A step with a question shows what to look for, and is judged, once the prediction is
    // in and the step has run.
    if (!committed(c.lesson, c.n)) return;
    checked = run;
    if (!seen) {
      seen = true;
      const look = panel.querySelector('#lesson-look');
      if (look) look.hidden = false;
      const yours = panel.querySelector('#lesson-yours');
      if (yours && yours.lastChild?.textContent) yours.hidden = false;
    }
    const { step, lesson, n } = c;
    // A run that left its model says so on the goal line, by name and time.
    const ended = endedEarly(run.summary?.outcome);
    const e = entryOf(lesson, n);
    e.result = { text: ended ?? 'the run completed', outcome: run.summary?.outcome ?? null, preset: state.preset, changed: diffPaths(presets.find((p) => p.name === state.preset)?.config ?? {}, state.config) };
    if (!step.goal) return;
    const preset = presets.find((p) => p.name === step.preset);
    if (state.preset !== step.preset || !preset) {
      status.textContent = `This goal is checked on the preset ${step.preset}: press Run this step.`;
      panel.dataset.goal = 'pending';
      return;
    }
    const changed = Object.keys(diffPaths(applyOverrides(preset.config, step.set ?? {}), state.config));
    engine.call('checkGoal', step.goal, run.summary, changed).then((report) => {
      if (checked !== run) return;
      status.textContent = [ended ? `${ended[0].toUpperCase()}${ended.slice(1)}.` : '', goalText(report)].filter(Boolean).join(' ');
      status.classList.toggle('met', report.met);
      panel.dataset.goal = report.met ? 'met' : 'unmet';
      e.goal = { text: step.goal.text, met: report.met, report: goalText(report) };
      // Said in the status line, the page's one live region.
      say(`Lesson goal: ${status.textContent}`);
    }, (e) => {
      status.textContent = `The goal could not be checked: ${e.message}`;
      panel.dataset.goal = 'pending';
    });
  }

  /** A course author's lesson (a file loaded on the page): validated by the module, then
   * listed and opened (this page only: a link cannot carry it). */
  async function load(obj, source) {
    let lesson;
    try {
      lesson = await engine.call('readLesson', obj);
    } catch (e) {
      say(`${source} is not a valid lesson: ${e.message}`);
      return;
    }
    const i = all.findIndex((l) => l.id === lesson.id);
    if (i >= 0) all[i] = lesson;
    else all.push(lesson);
    fromFile.add(lesson.id);
    fillPicker();
    if (lesson.lab !== lab) {
      say(`${source} is a lesson of the ${lesson.lab} lab: open that lab to load it.`);
      return;
    }
    say(`Loaded the lesson ${lesson.title} from ${source} (a link cannot carry a loaded lesson).`);
    // A link that named this lesson opens at its step.
    const n = awaited?.id === lesson.id ? Math.min(awaited.step, lesson.steps.length) : 1;
    awaited = null;
    open(lesson.id, n);
  }

  picker.addEventListener('change', () => {
    if (picker.value) open(picker.value, 1);
    else close();
  });
  fillPicker();
  const first = controller.state.lesson;
  let awaited = null; // a link's lesson loaded from a file: it opens when that file is loaded
  if (first && !all.some((l) => l.id === first.id && l.lab === lab)) {
    if (first.file) {
      awaited = first;
      startupNote = `This link names the lesson ${first.id}, step ${first.step}, which was loaded from a file: a link cannot carry a lesson from a file. Load that file (Load JSON, or drop it on the page) and it opens at this step.`;
    } else {
      startupNote = `There is no lesson ${first.id} in the ${lab} lab.`;
    }
    controller.setLesson(null, { write: false });
  }
  draw();
  return {
    el: panel,
    update,
    load,
    redraw: draw,
    start: (id) => open(id, 1),
    /** The record of the open lesson (predictions, results, goals), or null. */
    record: () => { const c = current(); return c ? recordOf(c.lesson) : null; },
  };
}
