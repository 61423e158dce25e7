//! The `smclab` command line: presets, runs with --set, CSV traces, errors on stderr.

use std::process::Command;

fn smclab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_smclab"))
        .args(args)
        .output()
        .expect("runs")
}

#[test]
fn presets_one_line_each() {
    let out = smclab(&["presets"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let names: Vec<&str> = text
        .lines()
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(names[..3], ["example1", "example2", "pendulum"]);
    // The three first, the tracking lab's 15 further presets; 7 surfaces x 7 controllers x 2
    // vehicle forms, 7 surfaces x 2 laws with the predictor, one named for its realistic
    // sensors and one with ideal ones, the split road twice, MathWorks twice, six laws under
    // a 10 % model mismatch; 3 VSS plants x 4 laws and the two-input plant with 2; the vehicle
    // test bed's 8 manoeuvres, the split-friction stop with ABS, the sine with dwell with ESC
    // and the snow step with ESC.
    assert_eq!(names.len(), 3 + 15 + 98 + 14 + 2 + 4 + 6 + 12 + 2 + 8 + 3);
    for n in [
        "vss-dc-motor-gao",
        "abs-dry-smc",
        "abs-snow-id-2axle",
        "dry-to-ice",
        "mathworks-absbrake-off",
    ] {
        assert!(names.contains(&n), "{n} missing");
    }
}

#[test]
fn abs_table_prints_every_surface_and_controller() {
    let bad = smclab(&["abs-table", "--sensors", "perfect"]);
    assert_eq!(bad.status.code(), Some(2));
    let out = smclab(&["abs-table", "--sensors", "ideal"]);
    assert!(out.status.success());
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 49);
    for r in rows {
        for k in [
            "surface",
            "controller",
            "stopping_distance_m",
            "ideal_distance_m",
            "ratio_to_ideal",
            "delay_s",
            "predictor",
        ] {
            assert!(r.get(k).is_some(), "{k} missing in {r}");
        }
        assert_eq!(r["delay_s"], 0.005);
        assert_eq!(r["predictor"], false);
    }
}

/// The `id` row's ratio to ideal on each surface of `smclab abs-table --predictor` with the
/// sensors `sensors`, after checking the table's shape.
fn predicted_id_ratios(sensors: &str) -> Vec<(String, f64)> {
    let out = smclab(&["abs-table", "--predictor", "--sensors", sensors]);
    assert!(out.status.success());
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows.len(), 49);
    for r in &rows {
        assert_eq!(r["delay_s"], 0.05);
        let slip_law =
            ["fuzzy", "smc", "search", "id"].contains(&r["controller"].as_str().unwrap());
        assert_eq!(r["predictor"], slip_law, "{r}");
    }
    rows.iter()
        .filter(|r| r["controller"] == "id")
        .map(|r| {
            let s = r["surface"].as_str().unwrap().to_string();
            (s, r["ratio_to_ideal"].as_f64().unwrap())
        })
        .collect()
}

#[test]
fn abs_table_with_the_predictor_reports_the_50_ms_targets() {
    // Issue 24, item 1: at T_d = 50 ms surface identification behind the prediction, with the
    // anticipating start, stops within 5 % of ideal on dry and wet asphalt and snow on the
    // true state (1.049, 1.035, 1.019; the dead time alone bounds dry asphalt at 1.041) and
    // within 6 % with realistic sensors (1.054, 1.046, 1.022). Before: 1.066 / 1.041 / 1.013
    // and 1.080 / 1.051 / 1.023.
    for (sensors, limit) in [("ideal", 1.05), ("realistic", 1.06)] {
        let ratios = predicted_id_ratios(sensors);
        for surface in ["asphalt_dry", "asphalt_wet", "snow"] {
            let r = ratios.iter().find(|(s, _)| s == surface).unwrap().1;
            assert!(r < limit, "{sensors} {surface}: {r}");
        }
    }
}

#[test]
fn run_prints_the_summary_as_one_json_object() {
    let out = smclab(&[
        "run",
        "example1",
        "--set",
        "t_end=0.5",
        "--set",
        "controller.gamma_f=2000",
        "--set",
        "reference.levels=[1,-1,0.5]",
        "--set",
        "disturbance.kind=\"none\"",
        "--set",
        "integrator.method=rk4",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "max_abs_e",
        "max_abs_e_after_0_5s",
        "rms_e",
        "max_abs_u",
        "control_energy",
        "max_abs_sigma",
        "envelope_violations",
        "envelope_min_margin",
        "theta_f_final",
        "theta_g_final",
        "steps",
        "sim_time_s",
        "diverged_at_s",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["steps"], 25_000);
    assert!(v["diverged_at_s"].is_null());
}

#[test]
fn csv_trace_has_a_header_and_every_nth_row() {
    let path = std::env::temp_dir().join(format!("smclab-cli-{}.csv", std::process::id()));
    let p = path.to_str().unwrap();
    let out = smclab(&[
        "run",
        "example2",
        "--set",
        "t_end=0.1",
        "--every",
        "500",
        "--csv",
        p,
    ]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_file(&path).ok();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("t,x,x_dot,x_d,e,sigma,u,k_s,eta,bound,param_error,theta_f1"));
    assert!(header.ends_with("theta_g12"));
    // 5000 steps, every 500th recorded: rows at steps 0, 500, ..., 4500, plus the final state.
    assert_eq!(lines.count(), 11);
}

#[test]
fn bad_input_exits_non_zero_with_the_message() {
    let out = smclab(&["run", "example1", "--set", "controller.gamma_f=-3"]);
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("controller.gamma_f must be > 0, got -3"),
        "{err}"
    );
    assert!(out.stdout.is_empty());

    let out = smclab(&["run", "nope"]);
    assert!(!out.status.success());
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("neither a preset"));

    let out = smclab(&["run", "example1", "--set", "controller.nothing.deeper=1"]);
    assert!(!out.status.success());
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("controller.nothing is not a field"));
}

#[test]
fn config_file_round_trip() {
    let out = smclab(&["run", "pendulum", "--config"]);
    assert!(out.status.success());
    let path = std::env::temp_dir().join(format!("smclab-cfg-{}.json", std::process::id()));
    std::fs::write(&path, &out.stdout).unwrap();
    let p = path.to_str().unwrap();
    let a = smclab(&["run", p, "--set", "t_end=0.2"]);
    let b = smclab(&["run", "pendulum", "--set", "t_end=0.2"]);
    std::fs::remove_file(&path).ok();
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn every_subcommand_has_help() {
    for sub in [
        "presets",
        "run",
        "schema",
        "abs-table",
        "sweep",
        "tune",
        "batch",
        "lessons",
        "lesson",
    ] {
        let out = smclab(&[sub, "--help"]);
        assert!(out.status.success(), "{sub} --help");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            text.contains(&format!("Usage: smclab {sub}")),
            "{sub}: {text}"
        );
    }
    let out = smclab(&["--help"]);
    let top = String::from_utf8(out.stdout).unwrap();
    assert!(top.contains("Exit codes: 0 completed, 2 bad input, 3 diverged, 4 stopped at a limit"));
    // Each subcommand has its own description in the list, and only its own.
    for (sub, starts) in [
        ("tune", "Tune a configuration"),
        ("abs-table", "Stopping distance and ratio to ideal"),
        ("lessons", "List the lessons"),
        ("lesson", "Check a lesson's goals"),
    ] {
        let line = top
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{sub} ")))
            .unwrap_or_else(|| panic!("{sub} is not listed: {top}"));
        assert!(
            line.split_once(sub)
                .unwrap()
                .1
                .trim_start()
                .starts_with(starts),
            "{line}"
        );
    }
    let out = smclab(&["frobnicate"]);
    assert_eq!(out.status.code(), Some(2), "a usage error exits 2");
}

#[test]
fn schema_lists_every_lab_or_one() {
    let out = smclab(&["schema"]);
    assert!(out.status.success());
    let all: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(all.as_array().unwrap().len(), 4);
    let out = smclab(&["schema", "vehicle"]);
    let vehicle: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(vehicle["lab"], "vehicle");
    let out = smclab(&["schema", "vss"]);
    let vss: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let q = vss["fields"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["path"] == "controller.q")
        .unwrap();
    assert_eq!(q["used_when"][0][0]["one_of"][0], "gao");
    // Issue 28: the slider, the key knob and the first step reach the CLI's schema too.
    assert_eq!(
        q["slider"],
        serde_json::json!({"min": 0.1, "max": 100.0, "log": true})
    );
    assert_eq!(q["key"], true);
    assert_eq!(vss["first_step"]["lesson"], "vss-equivalent-control");
    assert_eq!(smclab(&["schema", "nope"]).status.code(), Some(2));
    let out = smclab(&["presets", "--lab", "vss", "--json"]);
    let list: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(list.as_array().unwrap().len(), 14);
}

#[test]
fn the_eps_sweep_trades_error_for_gain() {
    let out = smclab(&[
        "sweep",
        "example1",
        "--scale",
        "controller.eps1,controller.eps2",
        "--factors",
        "0.25,1,4",
        "--set",
        "t_end=1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let get = |i: usize, k: &str| rows[i]["summary"][k].as_f64().unwrap();
    assert_eq!(rows.as_array().unwrap().len(), 3);
    assert!(get(0, "max_abs_e_after_0_5s") < get(1, "max_abs_e_after_0_5s"));
    assert!(get(1, "max_abs_e_after_0_5s") < get(2, "max_abs_e_after_0_5s"));
    assert!(get(0, "max_k_s") > get(1, "max_k_s") && get(1, "max_k_s") > get(2, "max_k_s"));
    let bad = smclab(&[
        "sweep",
        "example1",
        "--scale",
        "controller.eps1",
        "--factors",
        "-1",
    ]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn tune_gives_the_same_result_on_1_and_4_threads() {
    let run = |threads: &str| {
        let out = smclab(&[
            "tune",
            "tune-example1-gains",
            "--set",
            "population=6",
            "--set",
            "generations=2",
            "--threads",
            threads,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let progress = String::from_utf8(out.stderr).unwrap();
        assert_eq!(
            progress
                .lines()
                .filter(|l| l.starts_with("generation "))
                .count(),
            3
        );
        out.stdout
    };
    let one = run("1");
    assert_eq!(one, run("4"));
    let r: serde_json::Value = serde_json::from_slice(&one).unwrap();
    for k in ["best_genes", "best_cost", "best_config", "history", "seed"] {
        assert!(r.get(k).is_some(), "{k} missing");
    }
    assert_eq!(r["history"].as_array().unwrap().len(), 3);
    assert!(r["best_genes"]["controller.gamma_f"].is_number());
    // Named errors exit 2.
    let bad = smclab(&["tune", "tune-sphere-4d", "--set", "population=1"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("population must be in [2, 10000]"));
    let bad = smclab(&["tune", "no-such-spec"]);
    assert_eq!(bad.status.code(), Some(2));
    let bad = smclab(&["tune", "tune-sphere-4d", "--threads", "0"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn labs_lists_the_registry_as_the_wasm_modules_labs_does() {
    let out = smclab(&["labs"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text.lines().collect::<Vec<_>>(),
        [
            "tracking  Tracking lab",
            "abs       ABS lab",
            "vss       Discrete VSS lab",
            "vehicle   Vehicle test bed"
        ]
    );
    let json: serde_json::Value =
        serde_json::from_slice(&smclab(&["labs", "--json"]).stdout).unwrap();
    assert_eq!(
        json[1],
        serde_json::json!({"lab": "abs", "title": "ABS lab", "carried": true})
    );
    assert_eq!(json.as_array().unwrap().len(), 4);
}

#[test]
fn lessons_list_and_a_goal_is_checked_with_set_or_the_solution() {
    let out = smclab(&["lessons", "--lab", "vss"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.lines().count() >= 3 && text.lines().all(|l| l.contains(" vss ")),
        "{text}"
    );
    let json: serde_json::Value =
        serde_json::from_slice(&smclab(&["lessons", "--json"]).stdout).unwrap();
    assert!(json.as_array().unwrap().len() >= 9);
    // The step as it starts: the goal not met, exit 5.
    let out = smclab(&["lesson", "vss-gao-band", "--step", "1"]);
    assert_eq!(out.status.code(), Some(5));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r[0]["met"], false);
    assert_eq!(r[0]["conditions"][0]["key"], "band_halfwidth_measured");
    // A student's change that reaches it, and one outside the allowed fields.
    let out = smclab(&[
        "lesson",
        "vss-gao-band",
        "--step",
        "1",
        "--set",
        "controller.eps=0.03",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let out = smclab(&[
        "lesson",
        "vss-gao-band",
        "--step",
        "1",
        "--set",
        "controller.eps=0.03",
        "--set",
        "period=0.005",
    ]);
    assert_eq!(out.status.code(), Some(5));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r[0]["outside"], serde_json::json!(["period"]));
    // The lesson's own solutions.
    assert_eq!(
        smclab(&["lesson", "vss-gao-band", "--solution"])
            .status
            .code(),
        Some(0)
    );
    // Bad input exits 2 and names the rule.
    let out = smclab(&["lesson", "vss-gao-band", "--step", "9"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--step must be at most 2, got 9"));
    let out = smclab(&["lesson", "no-such-lesson"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is neither a lesson"));
}

#[test]
fn live_changes_take_effect_mid_run_from_the_current_state() {
    let plain: serde_json::Value =
        serde_json::from_slice(&smclab(&["run", "example2"]).stdout).unwrap();
    let out = smclab(&[
        "run",
        "example2",
        "--live",
        "5:disturbance.kind=none",
        "--live",
        "2:controller.gamma_f=1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let live: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_ne!(live["rms_e"], plain["rms_e"]);
    // A change at t = 0 is the same run as the setting from the start, but for the envelope's
    // origin, which is also 0.
    let at0: serde_json::Value = serde_json::from_slice(
        &smclab(&["run", "example1", "--live", "0:controller.gamma_f=100"]).stdout,
    )
    .unwrap();
    let set: serde_json::Value = serde_json::from_slice(
        &smclab(&["run", "example1", "--set", "controller.gamma_f=100"]).stdout,
    )
    .unwrap();
    assert_eq!(at0["rms_e"], set["rms_e"]);
    for (bad, says) in [
        ("2:plant.j=0.5", "plant.j changes only with a restart"),
        ("x:controller.mu=3", "--live takes T:PATH=VALUE"),
        ("inf:controller.mu=3", "--live takes T:PATH=VALUE"),
        ("2:controller.mu", "--live takes T:PATH=VALUE"),
        ("2:controller.mu=-3", "controller.mu must be > 0"),
    ] {
        let out = smclab(&["run", "example1", "--live", bad]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(says),
            "{bad}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn the_integrator_is_a_field_of_the_run() {
    let out = smclab(&[
        "run",
        "example2",
        "--set",
        "integrator.method=dormand_prince",
        "--set",
        "integrator.rtol=1e-6",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let steps = s["steps"].as_u64().unwrap();
    assert!(steps > 1_000 && steps < 50_000, "{steps}");
    assert!(s["rejected_steps"].as_u64().unwrap() > 0);
    assert!(s["smallest_step_s"].as_f64().unwrap() > 0.0);
    let bad = smclab(&["run", "abs-dry-smc", "--set", "integrator.atol=-1"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("integrator.atol must be in"));
}

#[test]
fn csv_continuous_writes_the_vss_companion_and_refuses_a_run_without_one() {
    // Issue 24, item 12.
    let dir = std::env::temp_dir().join(format!("smclab-csv-cont-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (main, cont) = (dir.join("main.csv"), dir.join("cont.csv"));
    let out = smclab(&[
        "run",
        "vss-double-integrator-eq",
        "--csv",
        main.to_str().unwrap(),
        "--csv-continuous",
        cont.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&cont).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,eq_x1,eq_x2,eq_sigma,sw_x1,sw_x2,sw_sigma"
    );
    // 400 periods of 20 substeps, and the row at t = 0.
    assert_eq!(lines.count(), 400 * 20 + 1);
    assert!(std::fs::read_to_string(&main)
        .unwrap()
        .starts_with("k,t,x1,x2,sigma"));
    // Left out (S B_c = 0) or off: refused before the run, with exit 2 and the reason.
    for set in ["surface.s=[1,0]", "continuous.enabled=false"] {
        let out = smclab(&[
            "run",
            "vss-double-integrator-eq",
            "--set",
            set,
            "--csv-continuous",
            cont.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(2), "{set}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("no continuous trace"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 25, item 7: numbers in messages in exponent form when long, the step cap's message
/// with the steps and the time that fits, and a controller period past the run refused.
#[test]
fn messages_say_the_steps_that_fit_and_keep_huge_numbers_short() {
    let err = |args: &[&str]| {
        let out = smclab(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        String::from_utf8(out.stderr).unwrap()
    };
    assert_eq!(
        err(&["run", "example1", "--set", "t_end=1000.1"]).trim(),
        "smclab: dt must give at most 50000000 integration steps (t_end/dt), got 50005000; \
         t_end at most 1000 s fits at dt = 0.00002 s"
    );
    assert_eq!(
        err(&["run", "abs-dry-smc", "--set", "controller_period=1e300"]).trim(),
        "smclab: controller_period must be at most t_max (120 s), got 1e300: the controller \
         would never act"
    );
    assert_eq!(
        err(&["run", "example1", "--set", "controller.gamma_f=-1e300"]).trim(),
        "smclab: controller.gamma_f must be > 0, got -1e300"
    );
    assert_eq!(
        err(&["run", "abs-dry-smc", "--set", "dt=1e300"]).trim(),
        "smclab: dt must be in [0.000001, 0.001], got 1e300"
    );
}
