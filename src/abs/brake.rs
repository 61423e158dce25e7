//! The brake actuator: command -> transport delay `T_d` -> first-order lag `tau` -> pressure
//! limits and rate limits -> torque `K_b P`. The report found the delay "severely impacts"
//! the controllers' performance (section 3).

use std::collections::VecDeque;

/// What a controller asks of the modulator at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// A brake pressure, bar: `P' = (p - P) / tau`, within the rate limits.
    Pressure(f64),
    /// A pressure rate, bar/s, through the valves: the lagged rate `q' = (r - q) / tau`,
    /// `P' = q`. Apply, hold and release (Figure 4's modes) are rates `+apply`, 0, `-release`.
    Rate(f64),
}

/// Actuator parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct BrakeParams {
    /// Hydraulic lag `tau`, s.
    pub lag: f64,
    /// Largest pressure, bar.
    pub p_max: f64,
    /// Largest rates of rise and fall of the pressure, bar/s, on the pressure path.
    pub rate_limit: Option<[f64; 2]>,
}

/// The transport delay: a ring buffer of the commands of the last `T_d / dt` steps.
#[derive(Clone, Debug)]
pub struct DelayLine {
    buffer: VecDeque<Command>,
    len: usize,
}

impl DelayLine {
    /// A delay of `steps` integration steps, initially full of `initial`.
    pub fn new(steps: usize, initial: Command) -> Self {
        Self {
            buffer: std::iter::repeat_n(initial, steps).collect(),
            len: steps,
        }
    }

    /// Pushes this step's command and returns the one from `steps` steps ago (the same one
    /// when there is no delay).
    pub fn push(&mut self, command: Command) -> Command {
        if self.len == 0 {
            return command;
        }
        self.buffer.push_back(command);
        self.buffer.pop_front().unwrap_or(command)
    }
}

/// The state derivative `(P', q')` of one wheel's actuator under the delayed command, with
/// the pressure kept in `[0, upper]` (`upper`: the lower of `P_max` and the driver's demand,
/// which ABS may only lower).
#[inline]
pub fn derivative(params: &BrakeParams, command: Command, p: f64, q: f64, upper: f64) -> [f64; 2] {
    let [mut dp, dq] = derivative_free(params, command, p, q, upper);
    if (p <= 0.0 && dp < 0.0) || (p >= upper && dp > 0.0) {
        dp = 0.0;
    }
    [dp, dq]
}

/// [`derivative`] without the pressure's limits: the error-controlled integration meets them
/// as events, and holds a pressure at a limit as a mode of the step.
#[inline]
pub fn derivative_free(
    params: &BrakeParams,
    command: Command,
    p: f64,
    q: f64,
    upper: f64,
) -> [f64; 2] {
    let tau = params.lag;
    match command {
        Command::Pressure(target) => {
            let mut dp = (target.clamp(0.0, upper) - p) / tau;
            if let Some([rise, fall]) = params.rate_limit {
                dp = dp.clamp(-fall, rise);
            }
            [dp, -q / tau]
        }
        Command::Rate(r) => [q, (r - q) / tau],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> BrakeParams {
        BrakeParams {
            lag: 0.01,
            p_max: 200.0,
            rate_limit: None,
        }
    }

    #[test]
    fn delay_line_returns_commands_late() {
        let mut d = DelayLine::new(3, Command::Pressure(0.0));
        let out: Vec<Command> = (1..=5)
            .map(|k| d.push(Command::Pressure(k as f64)))
            .collect();
        assert_eq!(out[..3], [Command::Pressure(0.0); 3]);
        assert_eq!(out[3], Command::Pressure(1.0));
        assert_eq!(out[4], Command::Pressure(2.0));
        let mut none = DelayLine::new(0, Command::Rate(0.0));
        assert_eq!(none.push(Command::Rate(7.0)), Command::Rate(7.0));
    }

    #[test]
    fn first_order_lag_and_limits() {
        let p = params();
        assert_eq!(
            derivative(&p, Command::Pressure(100.0), 0.0, 0.0, 200.0)[0],
            10_000.0
        );
        // The demand above `upper` is cut to it.
        assert_eq!(
            derivative(&p, Command::Pressure(300.0), 100.0, 0.0, 150.0)[0],
            5_000.0
        );
        let limited = BrakeParams {
            rate_limit: Some([1000.0, 2000.0]),
            ..p.clone()
        };
        assert_eq!(
            derivative(&limited, Command::Pressure(100.0), 0.0, 0.0, 200.0)[0],
            1000.0
        );
        assert_eq!(
            derivative(&limited, Command::Pressure(0.0), 100.0, 0.0, 200.0)[0],
            -2000.0
        );
        // The valve path integrates the lagged rate and stops at the bounds.
        assert_eq!(
            derivative(&p, Command::Rate(500.0), 50.0, 100.0, 200.0),
            [100.0, 40_000.0]
        );
        assert_eq!(
            derivative(&p, Command::Rate(-500.0), 0.0, -100.0, 200.0)[0],
            0.0
        );
        assert_eq!(
            derivative(&p, Command::Rate(500.0), 150.0, 100.0, 150.0)[0],
            0.0
        );
    }
}
