//! The WebAssembly binding: a thin wrapper over the Rust core, compiled for `wasm32` only.
//!
//! Configurations come in as JS objects (through serde-wasm-bindgen, into the same JSON path
//! the CLI uses), traces go out as `Float64Array` copies, errors are thrown as JS `Error`s with
//! the validation message. Nothing here panics on bad input.

use js_sys::{Float64Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::abs::AbsConfig;
use crate::lab::LabConfig;
use crate::run::LabRun;

/// Installs a panic hook that writes the panic message to the console, so a bug shows up as
/// a readable message (the page shows it too) instead of a bare `unreachable`.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&JsValue::from_str(&format!("smclab panicked: {info}")));
    }));
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

fn parse(config: JsValue) -> Result<LabConfig, JsError> {
    let value: serde_json::Value = serde_wasm_bindgen::from_value(config)
        .map_err(|e| JsError::new(&format!("configuration is not a plain object: {e}")))?;
    LabConfig::from_value(value).map_err(|e| JsError::new(&e.to_string()))
}

/// Every preset as `{name, description, config}`.
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&crate::presets::all())
}

/// Checks a configuration; throws the validation message when it is not valid.
#[wasm_bindgen]
pub fn validate(config: JsValue) -> Result<(), JsError> {
    parse(config)?
        .validate()
        .map_err(|e| JsError::new(&e.to_string()))
}

fn parse_abs(config: JsValue) -> Result<AbsConfig, JsError> {
    match parse(config)? {
        LabConfig::Abs(c) => Ok(c),
        _ => Err(JsError::new("lab must be \"abs\" for this function")),
    }
}

/// ABS lab: the stopping distance (m, NaN when not stopped) for each brake delay (s).
#[wasm_bindgen(js_name = absDelaySweep)]
pub fn abs_delay_sweep(config: JsValue, delays: Vec<f64>) -> Result<Float64Array, JsError> {
    let c = parse_abs(config)?;
    crate::abs::sweep::delay_sweep(&c, &delays)
        .map(|d| copy(&d))
        .map_err(|e| JsError::new(&e.to_string()))
}

/// ABS lab: the road's segments with their friction tables and the ideal distance:
/// `{segments: [{from_m, name, slip, mu, peak_slip, peak_mu}], ideal_distance_m}`.
#[wasm_bindgen(js_name = absRoad)]
pub fn abs_road(config: JsValue) -> Result<JsValue, JsError> {
    let c = parse_abs(config)?;
    let sim = crate::abs::AbsSim::new(&c).map_err(|e| JsError::new(&e.to_string()))?;
    #[derive(Serialize)]
    struct View {
        segments: Vec<crate::abs::road::SegmentView>,
        ideal_distance_m: f64,
    }
    to_js(&View {
        segments: sim.road().views(),
        ideal_distance_m: sim.ideal_distance(),
    })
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
    pub fn new(config: JsValue) -> Result<Simulation, JsError> {
        LabRun::new(&parse(config)?)
            .map(|inner| Simulation { inner })
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// Steps until simulated time has grown by `seconds` or the run ends; returns the steps.
    pub fn advance(&mut self, seconds: f64) -> f64 {
        self.inner.advance(seconds) as f64
    }

    /// Runs to the end at once.
    pub fn run(&mut self) {
        self.inner.run();
    }

    /// The lab of this run (`tracking`, `abs`).
    pub fn lab(&self) -> String {
        match &self.inner {
            LabRun::Tracking(_) => "tracking".into(),
            LabRun::Abs(_) => "abs".into(),
            LabRun::Vss(_) => "vss".into(),
        }
    }

    /// True when the run is over (the tracking lab's `t_end` or divergence, the ABS lab's stop
    /// or `t_max`).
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

    /// The summary metrics so far, as a plain object.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.summary())
    }

    /// ABS lab: the position (m) and speed (m/s) now, `[x, v]`; empty for other labs.
    #[wasm_bindgen(js_name = positionSpeed)]
    pub fn position_speed(&self) -> Float64Array {
        match &self.inner {
            LabRun::Abs(s) => {
                let (x, v) = s.position_speed();
                copy(&[x, v])
            }
            _ => copy(&[]),
        }
    }

    /// The current `theta_f` and `theta_g`.
    #[wasm_bindgen(js_name = thetaF)]
    pub fn theta_f(&self) -> Float64Array {
        match &self.inner {
            LabRun::Tracking(s) => copy(s.theta_f()),
            _ => copy(&[]),
        }
    }

    /// The current `theta_g` (empty unless controller II).
    #[wasm_bindgen(js_name = thetaG)]
    pub fn theta_g(&self) -> Float64Array {
        match &self.inner {
            LabRun::Tracking(s) => copy(s.theta_g()),
            _ => copy(&[]),
        }
    }

    /// The true `f`, `g` and their fuzzy estimates along `x'` at the current `x`:
    /// `{x, xDot, fTrue, fHat, gTrue, gHat}` with `Float64Array` fields.
    #[wasm_bindgen(js_name = learnedCurve)]
    pub fn learned_curve(&mut self, points: usize) -> Result<Object, JsError> {
        let LabRun::Tracking(sim) = &mut self.inner else {
            return Err(JsError::new("learnedCurve is for the tracking lab"));
        };
        let c = sim.learned_curve(points);
        let o = Object::new();
        let set = |k: &str, v: JsValue| Reflect::set(&o, &JsValue::from_str(k), &v).map(|_| ());
        let fail = |_| JsError::new("could not build the learned-curve object");
        set("x", JsValue::from_f64(c.x)).map_err(fail)?;
        set("xDot", copy(&c.x_dot).into()).map_err(fail)?;
        set("fTrue", copy(&c.f_true).into()).map_err(fail)?;
        set("fHat", copy(&c.f_hat).into()).map_err(fail)?;
        set("gTrue", copy(&c.g_true).into()).map_err(fail)?;
        set("gHat", copy(&c.g_hat).into()).map_err(fail)?;
        Ok(o)
    }
}
