//! Closed-loop simulations of the shipped scenarios (`symdyn::simulate`)
//! against CONTROL.md 6.2-6.4 and Appendix C, whose numbers were computed
//! independently (scipy scripts `ch3_sim.py`, `ch5_sim.py`, `ch6_sim.py`
//! of the control specification) from the thesis's equations; and the
//! designed property of every ideal-response-III law: with simultaneous
//! measurement and exact models, master and slave reproduce direct
//! manipulation to round-off.

use symdyn::ScenarioSpec;
use symdyn::simulate::{Run, generic_controller, simulate};

fn scenario(name: &str) -> ScenarioSpec {
    let path = format!("{}/../robots/scenarios/{name}.yaml", env!("CARGO_MANIFEST_DIR"));
    ScenarioSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn run(name: &str) -> Run {
    let spec = scenario(name);
    let mut law = generic_controller(&spec);
    let run = simulate(&spec, &mut law, &mut |_, _| {}).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(run.stopped.is_none(), "{name}: {:?}", run.stopped);
    assert_eq!(run.rows.len(), spec.steps() + 1, "{name}");
    run
}

/// Asserts that `value` rounds to the printed reference `expected`: it lies
/// within half a unit of the last printed digit (plus 1e-5 of the value, for
/// a reference printed from a number on the rounding boundary: 6.274998
/// against a printed 6.28).
fn assert_rounds_to(value: f64, expected: &str, what: &str) {
    let decimals = expected.split_once('.').map_or(0, |(_, d)| d.len() as i32);
    let unit = 10f64.powi(-decimals);
    let reference: f64 = expected.parse().unwrap();
    assert!(
        (value - reference).abs() <= 0.5 * unit * (1.0 + 1e-9) + 1e-5 * reference.abs(),
        "{what}: computed {value} does not round to the reference {expected}"
    );
}

/// Asserts agreement to `digits` significant digits: `|value - reference|`
/// at most one unit of the last of them (the references are rounded too).
fn assert_digits(value: f64, reference: f64, digits: i32, what: &str) {
    let unit = 10f64.powi(reference.abs().log10().floor() as i32 - (digits - 1));
    assert!(
        (value - reference).abs() <= unit,
        "{what}: computed {value} does not agree with {reference} to {digits} digits"
    );
}

/// `max |a - b|` over the samples with `t >= from`.
fn max_difference(run: &Run, a: &str, b: &str, from: f64) -> f64 {
    let (t, a, b) = (run.column("t").unwrap(), run.column(a).unwrap(), run.column(b).unwrap());
    (0..t.len())
        .filter(|&k| t[k] >= from - 1e-9)
        .map(|k| (a[k] - b[k]).abs())
        .fold(0.0, f64::max)
}

/// The value of column `name` at the sample nearest `t`.
fn at(run: &Run, name: &str, t: f64) -> f64 {
    let times = run.column("t").unwrap();
    let k = (0..times.len())
        .min_by(|&i, &j| (times[i] - t).abs().total_cmp(&(times[j] - t).abs()))
        .unwrap();
    run.column(name).unwrap()[k]
}

#[test]
fn chapter3_maxima_reproduce_control_6_2() {
    // case, mode: max|x_m - x_s| mm, max|f_m - f_s| N, max|x_m - x_d| mm, max x_m mm, max f_m N,
    // max|tau_m| N, max|tau_s| N (CONTROL.md 6.2's table).
    let table = [
        (
            "ch3_case1_m0",
            ["0.0000", "0.0000", "0.0000", "95.567", "8.8633", "7.738", "12.296"],
        ),
        (
            "ch3_case2_m0",
            ["56.744", "2.1318", "52.372", "125.55", "9.4376", "13.956", "13.147"],
        ),
        (
            "ch3_case3_m0",
            ["6.583", "2.8656", "38.838", "84.98", "8.9212", "8.486", "8.896"],
        ),
        (
            "ch3_case1_m1",
            ["0.1848", "0.0427", "0.6376", "95.813", "8.8873", "7.824", "12.345"],
        ),
        (
            "ch3_case2_m1",
            ["56.873", "2.0832", "52.416", "125.57", "9.4673", "14.012", "13.212"],
        ),
        (
            "ch3_case3_m1",
            ["6.601", "2.8600", "38.945", "85.10", "8.9317", "8.520", "8.924"],
        ),
    ];
    for (name, expected) in table {
        let s = run(name).summary;
        let computed = [
            s.max_position_error[0] * 1e3,
            s.max_force_error[0],
            s.max_deviation_from_direct[0] * 1e3,
            s.max_x_master[0] * 1e3,
            s.max_f_master[0],
            s.max_tau_master[0],
            s.max_tau_slave[0],
        ];
        let what = ["e", "df", "x_m - x_d", "x_m", "f_m", "tau_m", "tau_s"];
        for k in 0..7 {
            assert_rounds_to(computed[k], expected[k], &format!("{name} {}", what[k]));
        }
        // Direct manipulation (the first row of the table).
        assert_rounds_to(s.max_x_direct[0] * 1e3, "95.567", &format!("{name} direct x"));
        assert_rounds_to(s.max_f_direct[0], "8.8633", &format!("{name} direct f"));
    }
}

#[test]
fn chapter3_samples_reproduce_appendix_c() {
    // t: x_m, x_s [mm]; f_m, f_s, tau_m, tau_s [N] (M1: after the update at t_k).
    let samples: [(&str, f64, [&str; 6]); 12] = [
        (
            "ch3_case1_m0",
            0.25,
            ["20.8853", "20.8853", "7.53507", "7.53507", "-4.02740", "11.04274"],
        ),
        (
            "ch3_case1_m0",
            0.5,
            ["93.4563", "93.4563", "1.50390", "1.50390", "-6.78085", "-3.77305"],
        ),
        (
            "ch3_case1_m0",
            1.0,
            ["37.6341", "37.6341", "0.88104", "0.88104", "-2.71958", "-0.95750"],
        ),
        (
            "ch3_case1_m0",
            1.999,
            ["69.2748", "69.2748", "1.37037", "1.37037", "-5.01621", "-2.27548"],
        ),
        (
            "ch3_case2_m0",
            0.5,
            ["114.1145", "85.5729", "1.38460", "2.77664", "-6.25673", "-1.22173"],
        ),
        (
            "ch3_case2_m0",
            1.999,
            ["110.8576", "105.0889", "1.78128", "3.10852", "-6.42663", "-1.86942"],
        ),
        (
            "ch3_case3_m0",
            0.5,
            ["75.7289", "71.5558", "0.39747", "3.09988", "-3.26954", "0.32243"],
        ),
        (
            "ch3_case3_m0",
            1.999,
            ["70.1352", "65.5874", "0.44071", "2.90117", "-3.01365", "0.42157"],
        ),
        (
            "ch3_case1_m1",
            0.5,
            ["93.5974", "93.7063", "1.49003", "1.49479", "-6.75135", "-3.80621"],
        ),
        (
            "ch3_case1_m1",
            1.999,
            ["69.4828", "69.6134", "1.36512", "1.35602", "-4.99840", "-2.32140"],
        ),
        (
            "ch3_case2_m1",
            0.5,
            ["114.0768", "85.7785", "1.36288", "2.71063", "-6.18322", "-1.34546"],
        ),
        (
            "ch3_case3_m1",
            0.5,
            ["75.7294", "71.6253", "0.38800", "3.08821", "-3.24189", "0.29803"],
        ),
    ];
    let mut last: Option<(&str, Run)> = None;
    for (name, t, expected) in samples {
        if last.as_ref().is_none_or(|(n, _)| *n != name) {
            last = Some((name, run(name)));
        }
        let r = &last.as_ref().unwrap().1;
        let columns = ["x_m_x", "x_s_x", "f_m_x", "f_s_x", "tau_m_1", "tau_s_1"];
        for (c, e) in columns.iter().zip(expected) {
            let scale = if c.starts_with('x') { 1e3 } else { 1.0 };
            assert_rounds_to(at(r, c, t) * scale, e, &format!("{name} {c} at t = {t}"));
        }
    }
}

#[test]
fn chapter5_reproduces_control_6_3() {
    // law, model: max|e| mm (x, y), max|f_m - f_s| N (x, y), from t = 0.1 s: e mm, df N (x, y),
    // max|x_s - x_d| mm, max|tau| N m (CONTROL.md 6.3's table; "-" cells left out).
    type Row = (
        &'static str,
        [&'static str; 4],
        Option<[&'static str; 4]>,
        Option<[&'static str; 2]>,
    );
    let table: [Row; 8] = [
        ("ch5_task_error_m0", ["0.48", "0.71", "0.043", "0.017"], None, None),
        (
            "ch5_task_exact_m1",
            ["1.23", "0.10", "2.14", "0.46"],
            Some(["1.22", "0.10", "0.26", "0.05"]),
            Some(["5.35", "13.99"]),
        ),
        (
            "ch5_task_error_m1",
            ["1.75", "0.76", "2.37", "0.45"],
            Some(["1.75", "0.76", "0.22", "0.05"]),
            Some(["5.86", "13.74"]),
        ),
        (
            "ch5_task_error_m1_1ms",
            ["0.59", "0.72", "2.37", "0.45"],
            Some(["0.59", "0.72", "0.028", "0.014"]),
            None,
        ),
        (
            "ch5_isomorphic_error_m0",
            ["0.49", "0.70", "0.018", "0.034"],
            None,
            None,
        ),
        (
            "ch5_isomorphic_exact_m1",
            ["3.47", "0.08", "2.05", "0.67"],
            Some(["3.47", "0.08", "0.11", "0.08"]),
            Some(["6.28", "14.24"]),
        ),
        (
            "ch5_isomorphic_error_m1",
            ["4.16", "0.74", "1.82", "0.66"],
            Some(["4.16", "0.74", "0.22", "0.06"]),
            Some(["7.25", "13.83"]),
        ),
        (
            "ch5_isomorphic_error_m1_1ms",
            ["0.79", "0.71", "1.40", "0.66"],
            Some(["0.79", "0.71", "0.015", "0.030"]),
            None,
        ),
    ];
    for (name, full, late, rest) in table {
        let r = run(name);
        let e = |c: &str, from: f64| max_difference(&r, &format!("x_m_{c}"), &format!("x_s_{c}"), from) * 1e3;
        let df = |c: &str, from: f64| max_difference(&r, &format!("f_m_{c}"), &format!("f_s_{c}"), from);
        let computed = [e("x", 0.0), e("y", 0.0), df("x", 0.0), df("y", 0.0)];
        for k in 0..4 {
            assert_rounds_to(computed[k], full[k], &format!("{name} full-run column {k}"));
        }
        if let Some(late) = late {
            let computed = [e("x", 0.1), e("y", 0.1), df("x", 0.1), df("y", 0.1)];
            for k in 0..4 {
                assert_rounds_to(computed[k], late[k], &format!("{name} t >= 0.1 column {k}"));
            }
        }
        if let Some([deviation, tau]) = rest {
            let d = max_difference(&r, "x_s_x", "x_d_x", 0.0).max(max_difference(&r, "x_s_y", "x_d_y", 0.0));
            assert_rounds_to(d * 1e3, deviation, &format!("{name} max |x_s - x_d|"));
            let s = &r.summary;
            let t = s
                .max_tau_master
                .iter()
                .chain(&s.max_tau_slave)
                .fold(0.0f64, |m, v| m.max(*v));
            assert_rounds_to(t, tau, &format!("{name} max |tau|"));
        }
    }
}

#[test]
fn chapter5_samples_reproduce_appendix_c() {
    // Slave tip minus (1, 1) [m] and f_s [N]; direct and M0 with exact models, either law.
    let direct = [
        (0.5, ["-0.01102", "0.05300", "-10.1074", "0.1624"]),
        (1.0, ["-0.01109", "0.11678", "-10.2087", "0.0654"]),
        (1.99, ["-0.00995", "0.07807", "-10.0339", "-0.0627"]),
    ];
    for name in ["ch5_task_exact_m0", "ch5_isomorphic_exact_m0"] {
        let r = run(name);
        for (t, expected) in direct {
            for (prefix, what) in [("x_s", "slave"), ("x_d", "direct")] {
                assert_rounds_to(
                    at(&r, &format!("{prefix}_x"), t),
                    expected[0],
                    &format!("{name} {what} x({t})"),
                );
                assert_rounds_to(
                    at(&r, &format!("{prefix}_y"), t),
                    expected[1],
                    &format!("{name} {what} y({t})"),
                );
            }
            for (prefix, what) in [("f_s", "slave"), ("f_d", "direct")] {
                assert_rounds_to(
                    at(&r, &format!("{prefix}_x"), t),
                    expected[2],
                    &format!("{name} {what} fx({t})"),
                );
                assert_rounds_to(
                    at(&r, &format!("{prefix}_y"), t),
                    expected[3],
                    &format!("{name} {what} fy({t})"),
                );
            }
        }
    }
    for (name, expected) in [
        ("ch5_task_error_m1", ["-0.01138", "0.12131", "-10.2081", "0.0751"]),
        ("ch5_isomorphic_error_m1", ["-0.01126", "0.12077", "-10.2171", "0.0823"]),
    ] {
        let r = run(name);
        let columns = ["x_s_x", "x_s_y", "f_s_x", "f_s_y"];
        for (c, e) in columns.iter().zip(expected) {
            assert_rounds_to(at(&r, c, 1.0), e, &format!("{name} {c}(1.0)"));
        }
    }
}

#[test]
fn chapter6_analog_reproduces_control_6_4_to_two_digits() {
    // scheme: task 1 max|e| mm, max|df| N, max f_m N; task 2 max|e| mm; task 3 max|e| mm, max|df| N.
    // Task 2's force maxima are impact transients of the assumed contact model (CONTROL.md 6.4:
    // "do not use them as pass criteria"): not compared.
    let table = [
        ("sps", [2.82, 9.10, 9.10, 5.49, 3.47, 12.6]),
        ("fr", [5.10, 8.00, 8.00, 4.69, 3.01, 4.31]),
        ("frs", [5.47, 6.61, 6.57, 4.57, 2.83, 2.99]),
        ("kappa_0", [0.015, 9.44, 9.44, 0.094, 0.009, 12.8]),
        ("kappa_0_5", [0.014, 8.70, 8.70, 0.118, 0.012, 4.40]),
        ("kappa_0_8", [0.004, 3.56, 3.56, 0.163, 0.012, 1.56]),
    ];
    for (scheme, expected) in table {
        let t1 = run(&format!("ch6_task1_{scheme}")).summary;
        let t2 = run(&format!("ch6_task2_{scheme}")).summary;
        let t3 = run(&format!("ch6_task3_{scheme}")).summary;
        let computed = [
            t1.max_position_error[0] * 1e3,
            t1.max_force_error[0],
            t1.max_f_master[0],
            t2.max_position_error[0] * 1e3,
            t3.max_position_error[0] * 1e3,
            t3.max_force_error[0],
        ];
        for k in 0..6 {
            // The table prints 0.004 .. 0.015 with one or two digits.
            let digits = if expected[k] < 0.01 { 1 } else { 2 };
            assert_digits(computed[k], expected[k], digits, &format!("{scheme} column {k}"));
        }
    }
}

#[test]
fn ideal_response_iii_with_simultaneous_measurement_is_direct_manipulation() {
    // Every ideal-III law, exact models, M0: x_m = x_s = x_d and f_m = f_s = f_d to round-off,
    // relative to the motion's and the force's size.
    for name in ["ch3_case1_m0", "ch5_task_exact_m0", "ch5_isomorphic_exact_m0"] {
        let r = run(name);
        let s = &r.summary;
        let x_size = s.max_x_direct.iter().fold(0.0f64, |m, v| m.max(*v));
        let f_size = s.max_f_direct.iter().fold(0.0f64, |m, v| m.max(*v));
        for c in ["x", "y"].iter().take(s.max_x_direct.len()) {
            for (a, b) in [("x_m", "x_s"), ("x_m", "x_d"), ("x_s", "x_d")] {
                let d = max_difference(&r, &format!("{a}_{c}"), &format!("{b}_{c}"), 0.0);
                assert!(d < 1e-9 * x_size, "{name}: max |{a} - {b}| ({c}) = {d:e}");
            }
            for (a, b) in [("f_m", "f_s"), ("f_m", "f_d")] {
                let d = max_difference(&r, &format!("{a}_{c}"), &format!("{b}_{c}"), 0.0);
                assert!(d < 1e-9 * f_size, "{name}: max |{a} - {b}| ({c}) = {d:e}");
            }
        }
    }
}

#[test]
fn halving_the_rk4_step_changes_the_maxima_below_1e_4() {
    // CONTROL.md 6.1: the integration error is far below the effects measured.
    for name in ["ch3_case2_m1", "ch5_task_error_m1"] {
        let spec = scenario(name);
        let mut finer = spec.clone();
        finer.substeps *= 2;
        let a = {
            let mut law = generic_controller(&spec);
            simulate(&spec, &mut law, &mut |_, _| {}).unwrap().summary
        };
        let b = {
            let mut law = generic_controller(&finer);
            simulate(&finer, &mut law, &mut |_, _| {}).unwrap().summary
        };
        for (x, y) in a.max_position_error.iter().zip(&b.max_position_error) {
            assert!((x - y).abs() <= 1e-4 * x.abs().max(1e-12), "{name}: {x} against {y}");
        }
        for (x, y) in a.max_tau_slave.iter().zip(&b.max_tau_slave) {
            assert!((x - y).abs() <= 1e-4 * x.abs(), "{name}: {x} against {y}");
        }
    }
}

// ------------------------------------------------------------------------------------------
// The command line: `symdyn simulate` and `symdyn analyze`.

fn symdyn(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(args)
        .current_dir(super::helpers::workspace_root())
        .output()
        .unwrap()
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-simulate-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn shipped_scenarios() -> Vec<String> {
    let dir = super::helpers::workspace_root().join("robots/scenarios");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

fn assert_svg(path: &std::path::Path) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let start = text.trim_start();
    assert!(
        start.starts_with("<svg") || start.starts_with("<?xml"),
        "{}",
        path.display()
    );
    assert!(
        text.trim_end().ends_with("</svg>"),
        "{}: not a whole SVG",
        path.display()
    );
}

fn assert_png(path: &std::path::Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
        "{}: no PNG signature",
        path.display()
    );
    assert_eq!(&bytes[12..16], b"IHDR", "{}", path.display());
    let width = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert!(width >= 600 && height >= 300, "{}: {width} x {height}", path.display());
    assert!(
        bytes.ends_with(&[0xAE, 0x42, 0x60, 0x82]),
        "{}: no IEND",
        path.display()
    );
}

#[test]
fn every_shipped_scenario_runs_and_writes_its_trace_summary_and_plots() {
    let names = shipped_scenarios();
    assert!(names.len() >= 35, "{names:?}");
    let out = temp_dir("all");
    let files: Vec<String> = names.iter().map(|n| format!("robots/scenarios/{n}.yaml")).collect();
    let mut args = vec!["simulate"];
    args.extend(files.iter().map(String::as_str));
    args.extend(["--out", out.to_str().unwrap()]);
    let o = symdyn(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for name in &names {
        let dir = out.join(name);
        let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
        let mut lines = trace.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(header[0], "t");
        for prefix in [
            "q_m_1", "q_s_1", "x_m_", "x_s_", "f_m_", "f_s_", "tau_m_1", "tau_s_1", "x_d_", "f_d_",
        ] {
            assert!(
                header.iter().any(|h| h.starts_with(prefix)),
                "{name}: no {prefix} column"
            );
        }
        let spec = scenario(name);
        assert_eq!(lines.clone().count(), spec.steps() + 1, "{name}: rows");
        for line in lines {
            assert_eq!(line.split(',').count(), header.len());
            assert!(
                line.split(',').all(|v| v.parse::<f64>().is_ok_and(f64::is_finite)),
                "{name}: {line}"
            );
        }
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
        for key in [
            "max_position_error",
            "max_force_error",
            "max_deviation_from_direct",
            "max_tau_master",
            "max_tau_slave",
            "max_x_master",
            "max_f_master",
            "steps",
        ] {
            assert!(summary.get(key).is_some(), "{name}: no `{key}` in summary.json");
        }
        assert_eq!(summary["steps"], spec.steps());
        assert_eq!(
            summary["max_tau_master"].as_array().unwrap().len(),
            spec.pair.master.dof()
        );
        assert_eq!(
            summary["max_position_error"].as_array().unwrap().len(),
            spec.pair.task.len()
        );
        assert_svg(&dir.join(format!("{name}.svg")));
        assert_png(&dir.join(format!("{name}.png")));
    }
    assert_svg(&out.join("comparison.svg"));
    assert_png(&out.join("comparison.png"));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn simulate_without_a_scenario_lists_the_shipped_ones_and_without_out_says_so() {
    let o = symdyn(&["simulate"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for name in shipped_scenarios() {
        assert!(text.contains(&format!("{name}.yaml")), "{name} not listed:\n{text}");
    }
    let o = symdyn(&["simulate", "robots/scenarios/ch3_case1_m1.yaml"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out DIR"));
}

/// A scenario file in a temporary directory naming a shipped pair by its absolute path.
fn temp_scenario(dir: &std::path::Path, pair: &str, rest: &str) -> std::path::PathBuf {
    let root = super::helpers::workspace_root();
    let text = format!("pair: {}\n{rest}", root.join("robots/pairs").join(pair).display());
    let path = dir.join("scenario.yaml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn an_unstable_run_stops_saying_when_and_why_and_keeps_the_trace_so_far() {
    // The 6-DOF pair with left-limit sensors and a slave free to turn: each sample multiplies the
    // wrists' acceleration error by more than 1 (the sampled algebraic loop through the law's
    // intervenient mass, heavier than the wrists), whatever the sampling period.
    let dir = temp_dir("unstable");
    let path = temp_scenario(
        &dir,
        "puma560_stanford.yaml",
        "operator: { mass: [1, 1, 1, 0.05, 0.05, 0.05], damping: [20, 20, 20, 1, 1, 1], \
         stiffness: [200, 200, 200, 5, 5, 5] }\n\
         input: { kind: raised_cosine, amplitude: [2, 1, 1.5, 0.1, 0.1, 0.1], frequency: 1 }\n\
         environment: { damping: [5, 5, 5, 0, 0, 0], stiffness: [100, 100, 100, 0, 0, 0] }\n\
         duration: 0.5\nsampling: 0.001\nsubsteps: 4\nmeasurement: left_limit\n\
         start: { master: [0, 80, 15, 85, 50, 75], slave: [161.232606245, 91.697114469, 0.809399890, \
         -6.888760671, -68.977134225, -13.480456618] }\n",
    );
    let out = dir.join("out");
    let o = symdyn(&["simulate", path.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "expected the run to diverge");
    assert!(
        stderr.contains("stopped at t = ") && stderr.contains("diverged"),
        "{stderr}"
    );
    let trace = std::fs::read_to_string(out.join("trace.csv")).unwrap();
    let rows = trace.lines().count() - 1;
    assert!((1..501).contains(&rows), "{rows} rows");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_force_law_with_a_massless_operator_and_no_object_cannot_run() {
    // CONTROL.md 6.1: ideal response III with Z_L = 0 and a massless operator is not causal.
    let dir = temp_dir("massless");
    let path = temp_scenario(
        &dir,
        "slider1_ideal_iii.yaml",
        "operator: { mass: 0.0, damping: 2.0, stiffness: 10.0 }\n\
         input: { kind: raised_cosine, amplitude: 5, frequency: 2 }\n\
         duration: 1.0\nsampling: 0.001\nmeasurement: left_limit\n",
    );
    let out = dir.join("out");
    let o = symdyn(&["simulate", path.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(stderr.contains("cannot run") && stderr.contains("massless"), "{stderr}");
    assert!(
        !out.join("trace.csv").exists(),
        "no output for a scenario that cannot run"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn analyze_reads_the_pairs_law_as_the_analysis_modules_gains_and_reports_the_contract_keys() {
    use symdyn::analysis::{Arms, GeneralLaw, IntervenientParams};
    // Case 1 is (3.17)-(3.18) with k1 = 20, k2 = 100 on the 2 kg, 0.2 N s/m arms; case 3 the
    // intervenient law (3.22)-(3.23): both written out by the analysis module's formulas.
    let arms = Arms::equal(2.0, 0.2);
    let cases = [
        (
            "ch3_case1_m0",
            GeneralLaw::ideal_response_iii(&arms, 20.0, 100.0, 0.0, 0.0),
            Some("III"),
        ),
        (
            "ch3_case3_m0",
            GeneralLaw::intervenient(
                &arms,
                &IntervenientParams {
                    k1: 20.0,
                    k2: 100.0,
                    m_hat: 2.0,
                    b_hat: 1.0,
                    c_hat: 0.0,
                    lambda: 0.1,
                    k_mf: 0.0,
                    k_sf: 0.0,
                },
            ),
            None,
        ),
    ];
    for (name, law, ideal) in cases {
        let o = symdyn(&["analyze", &format!("robots/scenarios/{name}.yaml"), "--json"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        for key in [
            "conditions",
            "ideal_response",
            "j_p",
            "j_f",
            "j_p_relative",
            "j_f_relative",
            "stable",
            "max_singular_value",
            "at_frequency",
            "passive",
        ] {
            assert!(r.get(key).is_some(), "{name}: no `{key}`");
        }
        assert_eq!(r["ideal_response"].as_str(), ideal, "{name}");
        assert_eq!(
            r["passive"], true,
            "{name}: (3.17)-(3.18) and (3.22)-(3.23) are passive (CONTROL.md 4.6-4.7)"
        );
        let expected = [
            law.k_mpm,
            law.kd_mpm,
            law.kdd_mpm,
            law.k_mfm,
            law.k_mps,
            law.kd_mps,
            law.kdd_mps,
            law.k_mfs,
            law.k_spm,
            law.kd_spm,
            law.kdd_spm,
            law.k_sfm,
            law.k_sps,
            law.kd_sps,
            law.kdd_sps,
            law.k_sfs,
        ];
        let names = symdyn::control::bilateral::GENERAL_GAIN_NAMES;
        for (n, e) in names.iter().zip(expected) {
            let g = r["gains"][n].as_f64().unwrap();
            assert!((g - e).abs() <= 1e-9 * (1.0 + e.abs()), "{name} {n}: {g} against {e}");
        }
    }
    let o = symdyn(&["analyze", "robots/scenarios/ch5_task_exact_m0.yaml"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("1-DOF"));
    let dir = temp_dir("analyze");
    let o = symdyn(&[
        "analyze",
        "robots/scenarios/ch3_case2_m0.yaml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_svg(&dir.join("ch3_case2_m0_analysis.svg"));
    assert_png(&dir.join("ch3_case2_m0_analysis.png"));
    let _ = std::fs::remove_dir_all(&dir);
}
