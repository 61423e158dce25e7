// The lesson panel: a picker of the lessons (data files compiled into the wasm module, or a
// course author's file loaded on the page) and the open lesson's step: its question to
// predict, the run, what to look for, and its goal checked from the run's summary by the
// module's checkGoal (the CLI's `smclab lesson` check). The lesson and step ride in the link.
import { el } from '../form.js';
import { applyOverrides, diffPaths } from '../config_edit.js';
import { fmt } from '../format.js';


const show = (v) => (typeof v === 'string' ? v : JSON.stringify(v));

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
export function mountLessonPanel({ results, toolbar, after, controller, engine, lessons, lab, labs = [], presets, say }) {
  const all = [...lessons];
  const picker = el('select', { id: 'lesson', title: 'guided lessons: a preset, a question, the run, a goal' });
  const label = el('label', { className: 'lesson-picker' }, 'Lesson ', picker);
  after.after(label);
  const panel = el('section', { id: 'lesson-panel', className: 'lesson', hidden: true });
  panel.setAttribute('aria-label', 'lesson');
  let checked = null; // the run whose goal was last checked
  let seen = false; // the step's run has ended once: show what to look for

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
    controller.setLesson({ id, step: n }, { write: !load });
    checked = null;
    seen = false;
    if (load) controller.loadPreset(step.preset, { ...(step.set ?? {}), ...extra }, `${lesson.title}, step ${n} of ${lesson.steps.length}.`);
    draw();
  }

  function close() {
    controller.setLesson(null);
    draw();
  }

  const status = el('p', { className: 'goal-status', id: 'goal-status' });
  status.setAttribute('aria-live', 'polite');

  function draw() {
    const c = current();
    picker.value = c?.lesson.id ?? '';
    panel.hidden = !c;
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
    const parts = [
      el('div', { className: 'lesson-head' }, el('h2', { textContent: `Lesson: ${lesson.title}` }), closeBtn),
      el('p', { className: 'lesson-topic', textContent: lesson.topic }),
    ];
    if (lesson.intro && n === 1) parts.push(el('p', { className: 'lesson-intro', textContent: lesson.intro }));
    parts.push(steps, el('h3', { textContent: `Step ${n} of ${lesson.steps.length}: ${step.title}` }));
    if (step.predict) {
      parts.push(el('p', { className: 'lesson-predict' }, el('strong', { textContent: 'Predict. ' }), step.predict),
        el('textarea', { className: 'lesson-guess', rows: 2, placeholder: 'Your prediction (it stays on this page)' }));
    }
    parts.push(el('p', {}, runBtn));
    const look = el('p', { className: 'lesson-look', id: 'lesson-look', hidden: !seen }, el('strong', { textContent: 'Look for. ' }), step.look ?? '');
    if (step.look) parts.push(look);
    if (step.goal) {
      parts.push(el('div', { className: 'lesson-goal' }, el('p', {}, el('strong', { textContent: 'Goal. ' }), step.goal.text), status));
      status.textContent = 'The goal is checked when the run ends.';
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
    parts.push(el('nav', { className: 'lesson-nav' }, prev, next));
    panel.replaceChildren(...parts);
  }

  /** Called with each frame's state: when the charted run has ended, shows what to look for
   * and checks the step's goal (once a run). */
  function update(state) {
    const c = current();
    if (!c) return;
    const run = state.runs[0];
    if (!run || !run.finished || state.pending.length || run === checked) return;
    checked = run;
    if (!seen) {
      seen = true;
      const look = panel.querySelector('#lesson-look');
      if (look) look.hidden = false;
    }
    const { step } = c;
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
      status.textContent = goalText(report);
      status.classList.toggle('met', report.met);
      panel.dataset.goal = report.met ? 'met' : 'unmet';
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
    fillPicker();
    if (lesson.lab !== lab) {
      say(`${source} is a lesson of the ${lesson.lab} lab: open that lab to load it.`);
      return;
    }
    say(`Loaded the lesson ${lesson.title} from ${source} (a link cannot carry a loaded lesson).`);
    open(lesson.id, 1);
  }

  picker.addEventListener('change', () => {
    if (picker.value) open(picker.value, 1);
    else close();
  });
  fillPicker();
  const first = controller.state.lesson;
  if (first && !all.some((l) => l.id === first.id && l.lab === lab)) {
    say(`There is no lesson ${first.id} in the ${lab} lab.`);
    controller.setLesson(null, { write: false });
  }
  draw();
  return { el: panel, update, load, redraw: draw, start: (id) => open(id, 1) };
}
