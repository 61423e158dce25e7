// The Tune panel's form: the genes (a field of the lab's schema, its bounds, log scale), the
// cost's weights, the changes made for the tuning runs, and the algorithm's settings. The form
// is drawn from the spec itself (the built-in spec, serialised by Rust with every default)
// and from the lab's schema, so no field of the spec is written out here; the wasm module
// validates what it gives.
import { el } from '../form.js';

/** The schema fields a gene can be: the real-valued ones. */
const geneFields = (fields) => fields.filter((f) => f.kind === 'number');

const words = (key) => key.replace(/_/g, ' ');

/** An input for a spec entry at `path` (`genes.0.min`, `cost.energy_weight`). */
function entry(path, value, props = {}) {
  const input = el('input', { type: 'text', spellcheck: false, value: String(value), ...props });
  input.dataset.spec = path;
  input.inputMode = 'decimal';
  return input;
}

/** A number read from `input`, or an error naming `path`. */
function read(input, path, { integer = false } = {}) {
  const t = input.value.trim();
  const v = Number(t);
  if (t === '' || !Number.isFinite(v)) return { error: `${path} must be a number, got "${input.value.slice(0, 40)}"`, field: path };
  if (integer && (!Number.isInteger(v) || v < 0)) return { error: `${path} must be a whole number >= 0, got ${t}`, field: path };
  return { value: v };
}

/** Builds the form of `spec` in `host` (replacing what was there). */
export function specForm(host, spec, fields) {
  const candidates = geneFields(fields);
  const genesBody = el('tbody');
  const genes = [];
  const cost = [];
  const set = [];
  const settings = [];

  function geneRow(g) {
    const pathSelect = el('select', { title: 'the configuration field this gene sets' });
    const known = candidates.some((f) => f.path === g.path);
    for (const f of known ? candidates : [{ path: g.path, label: g.path, unit: '' }, ...candidates]) {
      pathSelect.append(el('option', { value: f.path, textContent: `${f.label}${f.unit ? ` [${f.unit}]` : ''} · ${f.path}` }));
    }
    pathSelect.value = g.path;
    const remove = el('button', { type: 'button', textContent: '✕', title: 'remove this gene', className: 'icon' });
    const row = { g, pathSelect, min: entry('', g.min, { size: 7 }), max: entry('', g.max, { size: 7 }), log: el('input', { type: 'checkbox', checked: !!g.log }), remove };
    const tr = el('tr', {}, el('td', {}, pathSelect), el('td', {}, row.min), el('td', {}, row.max), el('td', {}, row.log), el('td', {}, remove));
    row.tr = tr;
    remove.addEventListener('click', () => {
      genes.splice(genes.indexOf(row), 1);
      tr.remove();
      renumber();
    });
    genes.push(row);
    genesBody.append(tr);
    renumber();
  }

  function renumber() {
    genes.forEach((r, i) => {
      r.pathSelect.dataset.spec = `genes.${i}.path`;
      r.min.dataset.spec = `genes.${i}.min`;
      r.max.dataset.spec = `genes.${i}.max`;
      // Each entry of the table named for a screen reader: the gene and the column.
      r.pathSelect.setAttribute('aria-label', `gene ${i + 1}: field`);
      r.min.setAttribute('aria-label', `gene ${i + 1}: least value`);
      r.max.setAttribute('aria-label', `gene ${i + 1}: largest value`);
      r.log.setAttribute('aria-label', `gene ${i + 1}: on a log scale`);
      r.remove.setAttribute('aria-label', `remove gene ${i + 1}`);
    });
  }

  const addBtn = el('button', { type: 'button', textContent: '+ gene', id: 'tune-add-gene' });
  addBtn.addEventListener('click', () => {
    const f = candidates.find((c) => !genes.some((r) => r.pathSelect.value === c.path)) ?? candidates[0];
    if (!f) return;
    const lo = f.min ?? 0;
    geneRow({ path: f.path, min: lo, max: f.max ?? lo + 1, log: false });
  });
  for (const g of spec.genes) geneRow(g);

  const costBox = el('fieldset', {}, el('legend', { textContent: `Cost: ${words(spec.cost.kind)}` }));
  for (const [key, value] of Object.entries(spec.cost)) {
    if (key === 'kind') continue;
    const list = Array.isArray(value);
    const input = entry(`cost.${key}`, list ? value.join(', ') : value, { size: list ? 28 : 9 });
    cost.push({ key, input, list, strings: list && (value.length === 0 ? key !== 'seeds' : typeof value[0] === 'string') });
    costBox.append(el('label', { className: 'tune-entry' }, `${words(key)} `, input));
  }

  const setBox = el('fieldset', {}, el('legend', { textContent: 'Changes for the tuning runs' }));
  for (const [path, value] of Object.entries(spec.set ?? {})) {
    const input = entry(`set.${path}`, JSON.stringify(value), { size: 9 });
    set.push({ path, input });
    setBox.append(el('label', { className: 'tune-entry' }, `${path} = `, input));
  }
  if (!set.length) setBox.append(el('span', { className: 'hint', textContent: 'none: the runs are those of the base' }));

  const methodSelect = el('select', { title: 'ga: the genetic algorithm; differential_evolution: best/1/bin; cma_es: the covariance matrix adaptation evolution strategy; random: uniform random search with as many evaluations, the baseline' });
  methodSelect.dataset.spec = 'method';
  const methods = [['ga', 'genetic algorithm'], ['differential_evolution', 'differential evolution'], ['cma_es', 'CMA-ES'], ['random', 'random search']];
  for (const [m, text] of methods) methodSelect.append(el('option', { value: m, textContent: text }));
  methodSelect.value = spec.method ?? 'ga';
  const settingsBox = el('fieldset', {}, el('legend', { textContent: 'Algorithm' }), el('label', { className: 'tune-entry' }, 'method ', methodSelect));
  for (const key of ['population', 'generations', 'elites', 'seed']) {
    const input = entry(key, spec[key], { size: 6 });
    input.id = `tune-${key}`;
    settings.push({ key, input });
    settingsBox.append(el('label', { className: 'tune-entry' }, `${key} `, input));
  }

  host.replaceChildren(
    el('fieldset', {}, el('legend', { textContent: 'Genes' }),
      // The table scrolls inside its box on a narrow screen (by keyboard too).
      el('div', { className: 'tune-genes-scroll', tabIndex: 0, ariaLabel: 'genes (scrolls sideways when narrow)' },
        el('table', { className: 'tune-genes', id: 'tune-genes' },
          el('thead', {}, el('tr', {}, ...['field', 'min', 'max', 'log'].map((t) => el('th', { textContent: t })), el('th', {}, el('span', { className: 'sr-only', textContent: 'remove' })))), genesBody)),
      addBtn),
    costBox, setBox, settingsBox);

  /** The spec the form describes, or `{error, field}` for an entry that is not a number. */
  function specOf() {
    const out = { base: spec.base, set: {}, genes: [], cost: { kind: spec.cost.kind }, method: methodSelect.value };
    for (const r of genes) {
      const lo = read(r.min, r.min.dataset.spec);
      if (lo.error) return lo;
      const hi = read(r.max, r.max.dataset.spec);
      if (hi.error) return hi;
      out.genes.push({ path: r.pathSelect.value, min: lo.value, max: hi.value, log: r.log.checked });
    }
    for (const c of cost) {
      const path = `cost.${c.key}`;
      if (c.list) {
        const items = c.input.value.split(',').map((s) => s.trim()).filter(Boolean);
        if (c.strings) out.cost[c.key] = items;
        else {
          const values = items.map(Number);
          if (values.some((v) => !Number.isInteger(v) || v < 0)) return { error: `${path} must list whole numbers, got "${c.input.value.slice(0, 40)}"`, field: path };
          out.cost[c.key] = values;
        }
      } else {
        const v = read(c.input, path);
        if (v.error) return v;
        out.cost[c.key] = v.value;
      }
    }
    for (const s of set) {
      try {
        out.set[s.path] = JSON.parse(s.input.value);
      } catch {
        return { error: `set.${s.path} is not valid JSON: "${s.input.value.slice(0, 40)}"`, field: `set.${s.path}` };
      }
    }
    for (const s of settings) {
      const v = read(s.input, s.key, { integer: true });
      if (v.error) return v;
      out[s.key] = v.value;
    }
    return out;
  }

  const inputs = () => [...host.querySelectorAll('[data-spec]')];
  return {
    spec: specOf,
    /** Marks the entry a message names (`genes.1.max`, or `genes.1` for its row); false when
     * no entry shows it. */
    setError(field, message) {
      const exact = inputs().find((i) => i.dataset.spec === field);
      const near = exact ?? inputs().find((i) => field && i.dataset.spec.startsWith(`${field}.`));
      if (!near) return false;
      near.classList.add('invalid');
      near.title = message;
      near.closest('fieldset')?.querySelector('.tune-error')?.remove();
      near.closest('fieldset')?.append(el('p', { className: 'tune-error', textContent: message }));
      return true;
    },
    clearErrors() {
      for (const i of inputs()) i.classList.remove('invalid');
      for (const p of host.querySelectorAll('.tune-error')) p.remove();
    },
  };
}
