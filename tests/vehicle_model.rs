//! The vehicle test bed against independent references (issue 29): the single-track model's
//! closed form, CommonRoad's vehicle models (traces stored under tests/reference/vehicle/ with
//! the script that made them), and the energy of a coasting car.

use smclab::vehicle::body::ix;
use smclab::vehicle::car::G;
use smclab::vehicle::catalogue;
use smclab::vehicle::single_track::SingleTrack;
use smclab::vehicle::tyre::TyreConfig;
use smclab::vehicle::{VehicleConfig, VehicleSim};

fn run(c: &VehicleConfig) -> VehicleSim {
    let mut sim = VehicleSim::from_model(c.build().expect("valid"));
    while !sim.finished() {
        sim.step();
    }
    sim
}

fn column<'a>(sim: &'a VehicleSim, name: &str) -> &'a [f64] {
    sim.trace().column_by_name(name).expect(name)
}

#[test]
fn linear_tyres_without_load_transfer_turn_as_the_single_track_closed_form() {
    // Per-load cornering stiffnesses (front, rear): neutral, understeering, oversteering.
    let cars = [(21.92, 21.92), (15.0, 25.0), (24.0, 19.0)];
    let mut worst: f64 = 0.0;
    for (cf, cr) in cars {
        for kmh in [40.0, 60.0, 80.0, 100.0] {
            let mut c = catalogue::step_steer_linear();
            c.car.tyre = TyreConfig::linear(cf, cr, 22.303);
            c.manoeuvre.speed_kmh = kmh;
            c.manoeuvre.road_wheel_angle = 0.01;
            c.manoeuvre.t_end = 8.0;
            let car = &c.car;
            let [fz_f, fz_r] = car.static_axle_loads();
            let st = SingleTrack {
                mass: car.mass,
                a: car.a,
                b: car.b,
                c_f: cf * fz_f,
                c_r: cr * fz_r,
            };
            if let Some(v) = st.characteristic_speed() {
                if st.understeer_gradient() < 0.0 && kmh / 3.6 > 0.8 * v {
                    continue; // near the critical speed the steady state is not steady
                }
            }
            let sim = run(&c);
            let s = sim.summary();
            let v = sim.run().s[ix::VX];
            let want = st.steady(v, 0.01);
            let r = s.steady_yaw_rate.expect("a steady turn");
            let beta = s.steady_sideslip.expect("a steady turn");
            let er = (r / want.yaw_rate - 1.0).abs();
            let eb = (beta - want.sideslip).abs() / want.yaw_rate.abs().max(1e-9) / (car.b / v);
            // Reached: 7.1e-4 on r, 8.4e-4 on beta (over the grid).
            assert!(
                er < 0.005,
                "{cf}/{cr} at {kmh}: r {r} against {}",
                want.yaw_rate
            );
            // beta passes through zero with speed: measured against its scale b r / v.
            assert!(
                eb < 0.005,
                "{cf}/{cr} at {kmh}: beta {beta} against {}",
                want.sideslip
            );
            worst = worst.max(er).max(eb);
        }
    }
    assert!(worst > 0.0);
}

/// A stored CommonRoad trace: rows of (t, x, y, psi, r, beta, v).
fn reference(name: &str) -> Vec<[f64; 7]> {
    let path = format!(
        "{}/tests/reference/vehicle/{name}.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect(&path);
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4], v[5], v[6]]
        })
        .collect()
}

/// The lab's yaw rate at the reference's times (linear between rows) and the RMS of the
/// difference over the reference's peak |r|.
fn yaw_rate_error(sim: &VehicleSim, rows: &[[f64; 7]]) -> f64 {
    let (t, r) = (column(sim, "t"), column(sim, "r"));
    let mut sum = 0.0;
    let mut peak: f64 = 0.0;
    for row in rows {
        let k = t.partition_point(|&x| x < row[0]).clamp(1, t.len() - 1);
        let w = (row[0] - t[k - 1]) / (t[k] - t[k - 1]);
        let ours = r[k - 1] + w * (r[k] - r[k - 1]);
        sum += (ours - row[4]).powi(2);
        peak = peak.max(row[4].abs());
    }
    (sum / rows.len() as f64).sqrt() / peak
}

#[test]
fn the_step_steer_matches_commonroads_single_track_and_multi_body_models() {
    let mf = run(&catalogue::step_steer());
    let linear = run(&catalogue::step_steer_linear());
    let st = reference("step_steer_st");
    let mb = reference("step_steer_mb");
    let r_mf = mf.summary().steady_yaw_rate.unwrap();
    let r_lin = linear.summary().steady_yaw_rate.unwrap();
    let (r_st, r_mb) = (st.last().unwrap()[4], mb.last().unwrap()[4]);
    // REFERENCES §6: ST 0.323 rad/s, MB 0.324.
    assert!((r_st - 0.323).abs() < 5e-4 && (r_mb - 0.324).abs() < 5e-4);
    // Steady yaw rate within 2 % (reached: linear against ST 0.13 %, the cos(delta) = 0.99875 of
    // the turned front wheels that the single-track model leaves out; magic formula against MB
    // 1.4 %).
    assert!((r_lin / r_st - 1.0).abs() < 0.02, "{r_lin} {r_st}");
    assert!((r_mf / r_mb - 1.0).abs() < 0.02, "{r_mf} {r_mb}");
    assert!((r_lin / r_st - 1.0).abs() < 2e-3, "{r_lin} {r_st}");
    // The traces' shape: RMS of the yaw-rate difference over the peak (reached: 0.25 % and
    // 1.5 %).
    let e_lin = yaw_rate_error(&linear, &st);
    let e_mf = yaw_rate_error(&mf, &mb);
    assert!(e_lin < 0.005, "{e_lin}");
    assert!(e_mf < 0.03, "{e_mf}");
}

#[test]
fn the_sine_with_dwell_follows_commonroads_models() {
    let mut c = catalogue::sine_with_dwell();
    c.car = Default::default(); // CommonRoad's own steering-rate limit, 0.4 rad/s
    c.manoeuvre.series = false;
    c.manoeuvre.a_deg = Some(16.5);
    c.manoeuvre.amplitude_deg = Some((0.05_f64 * c.car.steering_ratio).to_degrees());
    c.manoeuvre.after_s = 4.5 - 0.5 - 1.0 / 0.7 - 0.5;
    let mf = run(&c);
    let mut lc = c.clone();
    lc.car.tyre = TyreConfig::linear(21.92, 21.92, 22.303);
    lc.car.load_transfer = false;
    let linear = run(&lc);
    let e_lin = yaw_rate_error(&linear, &reference("sine_with_dwell_st"));
    let e_mf = yaw_rate_error(&mf, &reference("sine_with_dwell_mb"));
    // RMS of the yaw-rate difference over the peak. Reached: linear against ST 1.2 %, magic
    // formula against MB 0.8 %.
    assert!(e_lin < 0.025, "{e_lin}");
    assert!(e_mf < 0.02, "{e_mf}");
}

#[test]
fn a_coasting_car_only_loses_kinetic_energy() {
    for tyre in [
        TyreConfig::default(),
        TyreConfig::linear(21.92, 18.0, 22.303),
    ] {
        let mut c = catalogue::sine_with_dwell();
        c.car.tyre = tyre.clone();
        c.manoeuvre.series = false;
        c.manoeuvre.a_deg = Some(16.5);
        c.manoeuvre.amplitude_deg = Some(120.0);
        c.manoeuvre.at_s = 0.0; // no drive at all: the throttle is off from the start
        let model = c.build().unwrap();
        let body = model.body.clone();
        let mut sim = VehicleSim::from_model(model);
        let mut last = body.kinetic_energy(&sim.run().s);
        let mut steps = 0;
        while !sim.finished() {
            sim.step();
            let e = body.kinetic_energy(&sim.run().s);
            assert!(
                e <= last * (1.0 + 1e-12),
                "{:?}: energy rose at t = {}: {last} -> {e}",
                tyre.kind,
                sim.time()
            );
            last = e;
            steps += 1;
        }
        assert!(steps > 500);
        let start = 0.5 * c.car.mass * (80.0_f64 / 3.6).powi(2);
        assert!(
            last < start * 0.99,
            "the tyres dissipate: {last} of {start}"
        );
    }
}

#[test]
fn load_transfer_moves_load_forward_in_braking_and_outward_in_a_turn() {
    let sim = run(&catalogue::brake_in_turn());
    let (fz_fl, fz_rl, fz_fr) = (
        column(&sim, "fz_fl"),
        column(&sim, "fz_rl"),
        column(&sim, "fz_fr"),
    );
    let t = column(&sim, "t");
    let turning = t.iter().position(|&x| x > 2.5).unwrap();
    // A left turn: the right wheels carry more.
    assert!(fz_fr[turning] > fz_fl[turning] + 500.0);
    let braking = t.iter().position(|&x| x > 4.0).unwrap();
    let total_front = fz_fl[braking] + fz_fr[braking];
    let [static_f, _] = sim.model().body.car.static_axle_loads();
    assert!(total_front > static_f + 300.0, "{total_front} {static_f}");
    assert!(fz_rl[braking] < fz_rl[0]);
    let _ = G;
}

#[test]
fn a_relaxation_length_delays_the_side_force_but_not_the_steady_turn() {
    let base = catalogue::step_steer();
    let mut relaxed = base.clone();
    relaxed.car.relaxation_length = 0.5;
    let (a, b) = (run(&base), run(&relaxed));
    let at = |sim: &VehicleSim, time: f64| {
        let t = column(sim, "t");
        column(sim, "r")[t.iter().position(|&x| x >= time).unwrap()]
    };
    // Early in the step the relaxed tyre has built less force: a smaller yaw rate.
    assert!(
        at(&b, 0.65) < 0.9 * at(&a, 0.65),
        "{} {}",
        at(&b, 0.65),
        at(&a, 0.65)
    );
    let (ra, rb) = (
        a.summary().steady_yaw_rate.unwrap(),
        b.summary().steady_yaw_rate.unwrap(),
    );
    assert!((ra / rb - 1.0).abs() < 1e-3, "{ra} {rb}");
}

#[test]
fn the_brakes_act_through_the_abs_labs_delay_and_lag() {
    let mut c = catalogue::brake_in_turn();
    c.record_every = 1;
    let sim = run(&c);
    let (t, p, pedal) = (
        column(&sim, "t"),
        column(&sim, "p_fl"),
        column(&sim, "pedal"),
    );
    let start = c.manoeuvre.at_s;
    let delay = c.car.brake_delay;
    let first_pedal = t[pedal.iter().position(|&x| x > 0.0).unwrap()];
    let first_pressure = t[p.iter().position(|&x| x > 0.0).unwrap()];
    // The pedal's ramp leaves zero one step after it starts.
    assert!((first_pedal - start - c.dt).abs() <= 1e-9, "{first_pedal}");
    // The pressure starts a transport delay after the pedal (to a step).
    assert!(
        (first_pressure - first_pedal - delay).abs() <= 2.0 * c.dt + 1e-12,
        "{first_pressure} {first_pedal}"
    );
    // Then it follows the pedal's ramp through the lag, to the pedal's 40 bar.
    let settled = p[t
        .iter()
        .position(|&x| x >= start + c.manoeuvre.pedal_ramp_s + delay + 5.0 * c.car.brake_lag)
        .unwrap()];
    assert!((settled - c.manoeuvre.pedal_bar).abs() < 0.1, "{settled}");
}
