//! The WebAssembly binding: a thin wrapper over the shell, compiled for `wasm32` only.
//!
//! Configurations come in as JS objects (read with the bounds of [`crate::shell::json_in`]:
//! nesting, finite numbers), traces go out as `Float64Array` copies, errors are thrown as JS
//! `Error`s whose message names the field, the value and the rule, with the field's path in
//! their `field` property. Nothing here panics on bad input.

use js_sys::{Float64Array, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::error::ConfigError;
use crate::shell::{json_in, LabConfig, LabRun};

/// Installs a panic hook that writes the panic message to the console, so a bug shows up as
/// a readable message (the page shows it too) instead of a bare `unreachable`.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&JsValue::from_str(&format!("smclab panicked: {info}")));
    }));
}

/// A JS `Error` with the message and a `field` property.
fn error(e: ConfigError) -> JsValue {
    let js = js_sys::Error::new(&e.to_string());
    let _ = Reflect::set(&js, &"field".into(), &JsValue::from_str(&e.field));
    js.into()
}

fn plain(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// `value` as a plain JS value, through a JSON value: every type's serialiser is then compiled
/// for `serde_json`'s value alone (the CLI's and the summaries' path), and only the JSON value's
/// for the JS serialiser, instead of each type twice.
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let value = serde_json::to_value(value).map_err(|e| plain(&e.to_string()))?;
    value_to_js(&value)
}

#[inline(never)]
fn value_to_js(value: &serde_json::Value) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| plain(&e.to_string()))
}

fn parse(config: JsValue) -> Result<LabConfig, JsValue> {
    count_road(&config)?;
    let value = json_in::read(serde_wasm_bindgen::Deserializer::from(config))
        .map_err(|e| error(e.or_message("configuration is not a plain object")))?;
    LabConfig::from_value(value).map_err(error)
}

/// An ABS road longer than [`crate::abs::config::MAX_SEGMENTS`] is refused before any of it is
/// read (reading 10^6 segments object by object took minutes).
fn count_road(config: &JsValue) -> Result<(), JsValue> {
    if !config.is_object() {
        return Ok(());
    }
    let road = Reflect::get(config, &"road".into()).map_err(|e| unreadable(&e))?;
    if !js_sys::Array::is_array(&road) {
        return Ok(());
    }
    let n = Reflect::get(&road, &"length".into())
        .map_err(|e| unreadable(&e))?
        .as_f64()
        .unwrap_or(0.0);
    let max = crate::abs::config::MAX_SEGMENTS;
    if n > max as f64 {
        return Err(error(ConfigError::new(
            "road",
            format!("must list 1 to {max} segments, got {n}"),
        )));
    }
    Ok(())
}

/// A thrown JS value (a getter's or a Proxy's) as our error.
fn unreadable(e: &JsValue) -> JsValue {
    let message = e
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| "a value that is not an Error".to_string());
    plain(&format!(
        "configuration cannot be read: {}",
        crate::error::cut(message, 200)
    ))
}

/// `config` as plain data, through `JSON.stringify`, which runs its getters and Proxy traps
/// inside JS and reports what they throw as an error. A method that borrows its object
/// (`retune`) must read its argument so: an exception thrown through the wasm frames would
/// skip the release of the borrow, and every later call on the object would fail with
/// "recursive use of an object detected".
fn parse_plain(config: &JsValue) -> Result<LabConfig, JsValue> {
    let text = js_sys::JSON::stringify(config).map_err(|e| unreadable(&e))?;
    let text = text
        .as_string()
        .ok_or_else(|| plain("configuration is not a plain object"))?;
    let value = json_in::from_text(&text).map_err(error)?;
    LabConfig::from_value(value).map_err(error)
}

/// A JS array (or `Float64Array`) of numbers, read index by index with `Reflect` (a throwing
/// getter is an error, not an exception through wasm); `what` names it in the errors.
fn numbers(v: &JsValue, what: &str) -> Result<Vec<f64>, JsValue> {
    if let Some(a) = v.dyn_ref::<Float64Array>() {
        return Ok(a.to_vec());
    }
    list(v, what, "numbers", |x| x.as_f64().filter(|x| !x.is_nan()))
}

/// A JS array of strings (see [`numbers`]).
fn strings(v: &JsValue, what: &str) -> Result<Vec<String>, JsValue> {
    list(v, what, "strings", |x| x.as_string())
}

/// Most elements of an array argument.
const MAX_ARGUMENT_LEN: f64 = 1e6;

fn list<T>(
    v: &JsValue,
    what: &str,
    of: &str,
    read: impl Fn(&JsValue) -> Option<T>,
) -> Result<Vec<T>, JsValue> {
    let wrong = |got: String| plain(&format!("{what} must be an array of {of}, got {got}"));
    if !js_sys::Array::is_array(v) {
        return Err(wrong(type_of(v)));
    }
    let n = Reflect::get(v, &"length".into())
        .map_err(|e| unreadable(&e))?
        .as_f64()
        .unwrap_or(0.0);
    if n > MAX_ARGUMENT_LEN {
        return Err(plain(&format!(
            "{what} must have at most {MAX_ARGUMENT_LEN:e} elements, got {n:e}"
        )));
    }
    (0..n as u32)
        .map(|i| {
            let x = Reflect::get_u32(v, i).map_err(|e| unreadable(&e))?;
            read(&x).ok_or_else(|| wrong(format!("{} at index {i}", type_of(&x))))
        })
        .collect()
}

/// `typeof v`, with `null` and arrays named.
fn type_of(v: &JsValue) -> String {
    if v.is_null() {
        "null".to_string()
    } else if js_sys::Array::is_array(v) {
        "an array".to_string()
    } else {
        v.js_typeof().as_string().unwrap_or_default()
    }
}

/// Every preset as `{name, description, config}`.
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsValue> {
    to_js(&crate::shell::presets::all())
}

/// Every lab of the registry as `[{lab, title, carried}]`, in the order of the page's tabs:
/// `carried` is false for a lab this build of the module leaves out (the page's module of one
/// lab lists the others to link to their pages, whose modules carry them).
#[wasm_bindgen]
pub fn labs() -> Result<JsValue, JsValue> {
    to_js(&crate::shell::schema::REGISTERED)
}

/// The form schema of lab `lab` (`tracking`, `abs`, `vss`), or of every lab when it is
/// undefined: `{lab, title, fields: [{path, label, unit, kind, min?, max?, options?,
/// used_when?, group?, help?}]}`.
#[wasm_bindgen]
pub fn schema(lab: JsValue) -> Result<JsValue, JsValue> {
    let lab = match lab.as_string() {
        Some(name) => Some(name),
        None if lab.is_undefined() || lab.is_null() => None,
        None => {
            return Err(plain(&format!(
                "lab must be one of {} (or left out for every lab), got {}",
                crate::shell::schema::LABS.join(", "),
                type_of(&lab)
            )))
        }
    };
    match lab {
        None => to_js(&crate::shell::schema::all()),
        Some(name) => match crate::shell::schema::lab(&name) {
            Some(s) => to_js(&s),
            None => Err(plain(&format!(
                "lab must be one of {}, got {}",
                crate::shell::schema::LABS.join(", "),
                crate::error::cut(name, 40)
            ))),
        },
    }
}

/// The built-in lessons (docs/lessons.md): `[{id, lab, title, topic, intro, steps: [{title,
/// preset, set, predict, look, goal?, solution?}]}]`.
#[wasm_bindgen]
pub fn lessons() -> Result<JsValue, JsValue> {
    to_js(&crate::lesson::builtin::all())
}

/// Reads and validates a lesson (a course author's file); throws a named error.
#[wasm_bindgen(js_name = readLesson)]
pub fn read_lesson(lesson: JsValue) -> Result<JsValue, JsValue> {
    let value = json_in::read(serde_wasm_bindgen::Deserializer::from(lesson))
        .map_err(|e| error(e.or_message("a lesson is not a plain object")))?;
    to_js(&crate::lesson::Lesson::from_value(value).map_err(error)?)
}

/// A goal checked on a run's summary, with `changed` the paths changed from the step's
/// settings: `{met, conditions: [{key, value, op, target, met}], outside}`.
#[wasm_bindgen(js_name = checkGoal)]
pub fn check_goal(goal: JsValue, summary: JsValue, changed: JsValue) -> Result<JsValue, JsValue> {
    let changed = strings(&changed, "changed")?;
    let read = |v: JsValue, what: &str| {
        json_in::read(serde_wasm_bindgen::Deserializer::from(v))
            .map_err(|e| error(e.or_message(what)))
    };
    let goal: crate::lesson::Goal =
        crate::shell::config::deserialize(read(goal, "a goal is not a plain object")?)
            .map_err(error)?;
    goal.validate("goal").map_err(error)?;
    let summary = read(summary, "a summary is not a plain object")?;
    to_js(&goal.check(&summary, &changed))
}

/// With `on`, a tracking run whose best fit (assumption (21)'s check) is not cached starts
/// without it: its summary says `best_fit_pending` until `complete()`. The page's worker
/// draws the run first.
#[wasm_bindgen(js_name = deferFits)]
pub fn defer_fits(on: bool) {
    crate::tracking::defer_fits(on);
}

/// Checks a configuration; throws the validation message when it is not valid.
#[wasm_bindgen]
pub fn validate(config: JsValue) -> Result<(), JsValue> {
    parse(config)?.validate().map_err(error)
}

/// A run of any lab, stepped from JS.
#[wasm_bindgen]
pub struct Simulation {
    inner: LabRun,
}

fn copy(data: &[f64]) -> Float64Array {
    let out = Float64Array::new_with_length(data.len() as u32);
    out.copy_from(data);
    out
}

#[wasm_bindgen]
impl Simulation {
    /// Validates `config` (a JS object) and sets up the run; throws on a bad configuration.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue) -> Result<Simulation, JsValue> {
        LabRun::new(&parse(config)?)
            .map(|inner| Simulation { inner })
            .map_err(error)
    }

    /// Takes `config`'s settings from the current state on, without a restart (a gain, the
    /// disturbance, the reference: the schema's `live` fields); throws the named error, the
    /// run as it was, for a field that needs a restart or an invalid value.
    pub fn retune(&mut self, config: JsValue) -> Result<(), JsValue> {
        self.inner
            .retune(&parse_plain(&config)?)
            .map(|_| ())
            .map_err(error)
    }

    /// Steps until simulated time has grown by `seconds` or the run ends; returns the steps.
    pub fn advance(&mut self, seconds: f64) -> f64 {
        self.inner.advance(seconds) as f64
    }

    /// Takes up to `n` steps; returns how many (a worker slices a long run with it).
    pub fn steps(&mut self, n: f64) -> f64 {
        self.inner.steps(n.max(0.0) as u64) as f64
    }

    /// Runs to the end at once.
    pub fn run(&mut self) {
        self.inner.run();
    }

    /// The lab of this run (`tracking`, `abs`, `vss`).
    pub fn lab(&self) -> String {
        self.inner.lab().into()
    }

    /// True when the run is over.
    pub fn finished(&self) -> bool {
        self.inner.finished()
    }

    /// Current simulated time, s.
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Final time of the run, s.
    #[wasm_bindgen(js_name = tEnd)]
    pub fn t_end(&self) -> f64 {
        self.inner.t_end()
    }

    /// The simulated time one step covers, s (`dt`; the VSS lab's sampling period).
    #[wasm_bindgen(js_name = stepSeconds)]
    pub fn step_seconds(&self) -> f64 {
        self.inner.step_seconds()
    }

    /// Trace column names.
    pub fn columns(&self) -> Vec<String> {
        self.inner.trace().names().to_vec()
    }

    /// Number of recorded trace rows.
    pub fn rows(&self) -> usize {
        self.inner.trace().len()
    }

    /// Rows `from..` of column `index`, copied into a new `Float64Array` (empty when out of
    /// range).
    pub fn column(&self, index: usize, from: usize) -> Float64Array {
        let col = self.inner.trace().column(index).unwrap_or(&[]);
        copy(col.get(from..).unwrap_or(&[]))
    }

    /// Number of traces (2 for the VSS lab with its continuous runs, else 1).
    #[wasm_bindgen(js_name = traceCount)]
    pub fn trace_count(&self) -> usize {
        self.inner.traces().len()
    }

    /// Column names of trace `j`.
    #[wasm_bindgen(js_name = traceColumns)]
    pub fn trace_columns(&self, j: usize) -> Vec<String> {
        self.inner
            .traces()
            .get(j)
            .map_or_else(Vec::new, |t| t.names().to_vec())
    }

    /// Rows of trace `j`.
    #[wasm_bindgen(js_name = traceRows)]
    pub fn trace_rows(&self, j: usize) -> usize {
        self.inner.traces().get(j).map_or(0, |t| t.len())
    }

    /// Rows `from..` of column `index` of trace `j`, copied (empty when out of range).
    #[wasm_bindgen(js_name = traceColumn)]
    pub fn trace_column(&self, j: usize, index: usize, from: usize) -> Float64Array {
        let traces = self.inner.traces();
        let col = traces.get(j).and_then(|t| t.column(index)).unwrap_or(&[]);
        copy(col.get(from..).unwrap_or(&[]))
    }

    /// The summary metrics so far, as a plain object, with the run's `outcome` in it.
    pub fn summary(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.summary())
    }

    /// Computes what the summary was left to wait for (the tracking lab's best fit after
    /// `deferFits(true)`); true when there was something, and the summary has it now.
    pub fn complete(&mut self) -> bool {
        self.inner.complete()
    }

    /// True while the summary waits for `complete()` (a best fit put off by `deferFits`).
    pub fn pending(&self) -> bool {
        self.inner.pending()
    }

    /// How the run ended: `{status: "running" | "completed" | "diverged" |
    /// "stopped_at_limit", at_s?, variable?, limit?}`.
    pub fn outcome(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.outcome())
    }

    /// What the page draws beside the trace now (the tracking lab's learned functions, the
    /// ABS car's position), or null.
    pub fn snapshot(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.snapshot())
    }

    /// What does not change during the run (the ABS lab's road and ideal distance), or null.
    pub fn info(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.info())
    }
}

/// The built-in tuning specs as `{name: spec}` (docs/tuning.md).
#[wasm_bindgen(js_name = tuningSpecs)]
pub fn tuning_specs() -> Result<JsValue, JsValue> {
    let specs: serde_json::Map<String, serde_json::Value> = crate::tune::builtin::NAMES
        .iter()
        .filter_map(|n| {
            let spec = crate::tune::builtin::find(n)?;
            Some((n.to_string(), serde_json::to_value(spec).ok()?))
        })
        .collect();
    to_js(&specs)
}

/// A tuning driven from JS: `ask()` gives the generation's unit genes, the page's workers
/// compute `cost()` of each (every worker holding its own `Tuner` of the same spec), `tell()`
/// takes the costs in order. The result is the CLI's for the same spec and seed.
#[wasm_bindgen]
pub struct Tuner {
    tuning: crate::tune::Tuning,
    optimiser: crate::tune::Optimiser,
}

#[wasm_bindgen]
impl Tuner {
    /// Validates `spec` (a tuning spec object); throws the named error when it is not valid.
    #[wasm_bindgen(constructor)]
    pub fn new(spec: JsValue) -> Result<Tuner, JsValue> {
        let value = json_in::read(serde_wasm_bindgen::Deserializer::from(spec))
            .map_err(|e| error(e.or_message("the tuning spec is not a plain object")))?;
        let spec: crate::tune::TuningSpec =
            crate::shell::config::deserialize(value).map_err(error)?;
        let tuning = crate::tune::Tuning::new(spec).map_err(error)?;
        let optimiser = tuning.optimiser();
        Ok(Tuner { tuning, optimiser })
    }

    /// Genes per individual.
    pub fn genes(&self) -> usize {
        self.tuning.spec().genes.len()
    }

    /// The individuals to evaluate next, row after row (`genes()` values each, in [0, 1]);
    /// empty when the tuning is done.
    pub fn ask(&self) -> Float64Array {
        let flat: Vec<f64> = self
            .optimiser
            .ask()
            .map(|pop| pop.concat())
            .unwrap_or_default();
        Float64Array::from(flat.as_slice())
    }

    /// True when every generation has been told.
    pub fn done(&self) -> bool {
        self.optimiser.ask().is_none()
    }

    /// The cost of one individual's unit genes (infinite for genes that do not validate).
    pub fn cost(&self, unit: JsValue) -> Result<f64, JsValue> {
        let unit = numbers(&unit, "unit")?;
        if unit.len() != self.genes() {
            return Ok(f64::INFINITY);
        }
        Ok(self.tuning.cost(&unit))
    }

    /// Takes the costs of the last `ask()`, in order; returns the generation's record
    /// `{generation, best, mean, evaluations}`. Throws when the tuning is done.
    pub fn tell(&mut self, costs: JsValue) -> Result<JsValue, JsValue> {
        let costs = numbers(&costs, "costs")?;
        if self.done() {
            return Err(plain("the tuning is done: nothing was asked"));
        }
        let asked = self.optimiser.ask().map_or(0, |p| p.len());
        if costs.len() != asked {
            return Err(plain(&format!(
                "costs must hold one cost for each of the {asked} individuals asked, got {}",
                costs.len()
            )));
        }
        to_js(&self.optimiser.tell(&costs))
    }

    /// The best genes by path, their cost, the best configuration, the base's cost and the
    /// history so far (the CLI's output).
    pub fn result(&self) -> Result<JsValue, JsValue> {
        to_js(&self.tuning.result(&self.optimiser.result()))
    }

    /// The values (not unit coordinates) of unit genes `unit`.
    pub fn values(&self, unit: JsValue) -> Result<Vec<f64>, JsValue> {
        let unit = numbers(&unit, "unit")?;
        if unit.len() != self.genes() {
            return Err(plain(&format!(
                "unit must hold {} genes, got {}",
                self.genes(),
                unit.len()
            )));
        }
        Ok(self.tuning.values(&unit))
    }
}
