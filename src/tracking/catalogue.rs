//! The tracking lab's presets as the page lists them: name, group and one line on what each
//! shows, with the report's equation numbers; the configurations are in [`super::presets`].

use super::presets::*;
use super::TrackingConfig;
use crate::lab::Preset;

const EXAMPLES: &str = "The report's examples";
const APPROX: &str = "Neural and self-organising approximators";
const LIMITED: &str = "Limited actuator authority";
const ESTIMATED: &str = "Sliding-mode state estimation";
const THEOREMS: &str = "Parameter convergence and the theorems";

/// Every tracking preset, in the order the page lists them.
pub fn all() -> Vec<Preset<TrackingConfig>> {
    let p = Preset::new;
    vec![
        p(
            "example1",
            EXAMPLES,
            "Tracking lab, report Example 1: controller I (27), (33) on the electric drive (51), g = 100 known, eta = 0",
            example1(),
        ),
        p(
            "example2",
            EXAMPLES,
            "Tracking lab, report Example 2: controller II (44), (50), f and g unknown, random disturbance |eta| <= 100",
            example2(),
        ),
        p(
            "pendulum",
            EXAMPLES,
            "Tracking lab: controller II (44) on the inverted pendulum, unknown state-dependent g(x), x_d = (pi/30) sin t",
            pendulum(),
        ),
        p(
            "example1-rbf",
            APPROX,
            "Tracking lab: Example 1 with a 12-unit Gaussian RBF network in place of the fuzzy system, same projection (14)-(16) and laws (25), (27)",
            example1_rbf(),
        ),
        p(
            "example2-rbf",
            APPROX,
            "Tracking lab: Example 2 with a 12-unit Gaussian RBF network for f and g, controller II (44), (48)",
            example2_rbf(),
        ),
        p(
            "example2-self-organising",
            APPROX,
            "Tracking lab: Example 2 with a self-organising RBF network that adds a unit where the state is far from every centre and |e| is large",
            example2_self_organising(),
        ),
        p(
            "convergence-rich",
            THEOREMS,
            "Tracking lab: Example 1 on a persistently exciting reference (three sines): theta_f converges towards the best fit theta*",
            convergence_rich(),
        ),
        p(
            "convergence-poor",
            THEOREMS,
            "Tracking lab: Example 1 on a slow sine: good tracking, but theta_f stays far from theta*",
            convergence_poor(),
        ),
        p(
            "theorem-ii",
            THEOREMS,
            "Tracking lab, Theorem 1(ii): f exactly theta_true^T xi, eta = 0, so e -> 0",
            theorem_ii(),
        ),
        p(
            "envelope-tight",
            THEOREMS,
            "Tracking lab: Example 1 from 0.5 rad off with large eps1, eps2: sigma decays at mu and the bound (31) is nearly tight",
            envelope_tight(),
        ),
        p(
            "example1-limited-off",
            LIMITED,
            "Tracking lab: Example 1 with |u| <= 6 (report section 6), the laws as written: the parameters wind up towards their bounds",
            example1_limited_off(),
        ),
        p(
            "example1-limited-freeze",
            LIMITED,
            "Tracking lab: Example 1 with |u| <= 6, adaptation frozen while the command is beyond the limit",
            example1_limited_freeze(),
        ),
        p(
            "example1-limited-modified",
            LIMITED,
            "Tracking lab: Example 1 with |u| <= 6, adaptation on the modified sliding variable sigma - chi",
            example1_limited_modified(),
        ),
        p(
            "pendulum-limited-off",
            LIMITED,
            "Tracking lab: the pendulum with |u| <= 4 against the 84 its start asks for, the laws as written: the parameters wind up during the transient and track worse after it",
            pendulum_limited_off(),
        ),
        p(
            "pendulum-limited-freeze",
            LIMITED,
            "Tracking lab: the pendulum with |u| <= 4, adaptation frozen while saturated: the error after the transient falls to about a quarter",
            pendulum_limited_freeze(),
        ),
        p(
            "pendulum-limited-modified",
            LIMITED,
            "Tracking lab: the pendulum with |u| <= 4, adaptation on the modified sliding variable sigma - chi: the error after the transient falls by more than half",
            pendulum_limited_modified(),
        ),
        p(
            "example1-estimated",
            ESTIMATED,
            "Tracking lab: Example 1 measuring only the position (a noisy 1e-4 rad encoder at 10 kHz), x' from Levant's differentiator",
            example1_estimated(),
        ),
        p(
            "example2-estimated",
            ESTIMATED,
            "Tracking lab: Example 2 measuring only the position, x' from Levant's differentiator",
            example2_estimated(),
        ),
    ]
}
