//! The command line as a user runs it: `symdyn eval` and `symdyn table`.

use std::process::Command;

use serde_json::Value;

fn symdyn(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(args)
        .current_dir(super::helpers::workspace_root())
        .output()
        .unwrap()
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn eval_prints_every_output_of_every_state_with_the_contract_keys() {
    let states = r#"[
        {"q": [0.1, -0.2, 0.3, 0.4, -0.5, 0.6], "qd": [1, 2, 3, -1, -2, -3], "qdd": [0.5, 0, 0, 0, 0, -0.5]},
        {"q": [0, 0, 0, 0, 0, 0], "qd": [0, 0, 0, 0, 0, 0], "qdd": [0, 0, 0, 0, 0, 0],
         "wrench": [1, 2, 3, 0.1, 0.2, 0.3]}
    ]"#;
    let path = temp_file("states.json", states);
    let out = symdyn(&["eval", "robots/puma560.yaml", "--states", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let results = json.as_array().unwrap();
    assert_eq!(results.len(), 2);
    let robot = super::helpers::load(&super::helpers::workspace_root().join("robots/puma560.yaml"));
    let model = super::helpers::numeric(&robot);
    let inputs: Value = serde_json::from_str(states).unwrap();
    for (r, input) in results.iter().zip(inputs.as_array().unwrap()) {
        let keys: Vec<&str> = r.as_object().unwrap().keys().map(String::as_str).collect();
        let mut sorted = keys.clone();
        sorted.sort();
        assert_eq!(
            sorted,
            [
                "jacobian",
                "jdot_qdot",
                "mass_matrix",
                "position",
                "rotation",
                "tau",
                "velocity"
            ]
        );
        assert_eq!(r["rotation"].as_array().unwrap().len(), 3);
        assert_eq!(r["jacobian"].as_array().unwrap().len(), 6);
        assert_eq!(r["jacobian"][0].as_array().unwrap().len(), 6);
        assert_eq!(r["mass_matrix"].as_array().unwrap().len(), 6);
        // The printed numbers are the library's numbers (JSON round-trips f64 exactly).
        let numbers = |key: &str| -> Vec<f64> {
            input[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        let wrench = input.get("wrench").map(|_| {
            let w = numbers("wrench");
            symdyn::recursions::Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]])
        });
        let u = symdyn::recursions::unified::unified(
            &model,
            &numbers("q"),
            &numbers("qd"),
            &numbers("qdd"),
            wrench.as_ref(),
        );
        let expected = serde_json::json!({
            "position": u.pose.position.to_array(),
            "rotation": u.pose.rotation.rows(),
            "jacobian": u.jacobian.rows(),
            "velocity": u.velocity,
            "jdot_qdot": u.jdot_qdot,
            "tau": u.tau,
            "mass_matrix": u.mass_matrix,
        });
        assert_eq!(r, &expected);
    }
}

#[test]
fn eval_reports_a_state_of_the_wrong_length() {
    let path = temp_file(
        "short.json",
        r#"[{"q": [0, 0], "qd": [0, 0, 0, 0, 0, 0], "qdd": [0, 0, 0, 0, 0, 0]}]"#,
    );
    let out = symdyn(&["eval", "robots/puma560.yaml", "--states", path.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(out.stdout.is_empty(), "no half-written output");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("error: states[0].q: 2 numbers given; the robot has 6 joints"),
        "{err}"
    );
}

#[test]
fn eval_reports_bad_json_with_its_position() {
    let path = temp_file("bad.json", "[{\"q\": [0, 0, 0, 0, 0, 0],\n \"qd\": oops}]");
    let out = symdyn(&["eval", "robots/puma560.yaml", "--states", path.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.json:2:8: error: "), "{err}");
}

#[test]
fn a_bad_robot_file_fails_with_the_located_message_and_no_output() {
    let path = temp_file("bad_robot.yaml", "name: arm\nconvention: standard\njoints: []\n");
    let out = symdyn(&["table", path.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad_robot.yaml:3:9: error: joints: the joint list is empty"),
        "{err}"
    );
}

#[test]
fn table_runs_on_the_default_robots() {
    let out = symdyn(&["table"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("puma560") && text.contains("stanford"), "{text}");
}

#[test]
fn frames_lists_every_candidate_with_the_choices() {
    let out = symdyn(&["frames", "robots/puma560.yaml", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let candidates = json["candidates"].as_array().unwrap();
    assert!(candidates.len() >= 6, "{}", candidates.len());
    let choices: Vec<&str> = json["choices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c[0].as_str().unwrap())
        .collect();
    assert_eq!(
        choices,
        [
            "optimal_folded",
            "optimal_runtime",
            "thesis",
            "dh",
            "craig",
            "as_written"
        ]
    );
    // The optimal choice has the fewest operations of all.
    let total = |c: &Value| c["module_folded"]["mul"].as_u64().unwrap() + c["module_folded"]["add"].as_u64().unwrap();
    let optimal = json["choices"][0][1].as_u64().unwrap() as usize;
    let best = candidates.iter().map(total).min().unwrap();
    assert!(total(&candidates[optimal]) <= best + candidates[optimal]["module_folded"]["neg"].as_u64().unwrap());
    let md = symdyn(&["frames", "robots/puma560.yaml"]);
    let text = String::from_utf8_lossy(&md.stdout);
    assert!(
        text.contains(
            "| 1 | I I I I I I; parallel 2-3 backward | [0 0 0] [0 * 0] [* 0 0] [* * 0] [0 0 0] [0 0 0] | 8 |"
        ),
        "{text}"
    );
}

#[test]
fn table_json_and_markdown_carry_the_same_numbers() {
    let json = symdyn(&["table", "--json"]);
    assert!(json.status.success(), "{}", String::from_utf8_lossy(&json.stderr));
    let md = symdyn(&["table"]);
    assert!(md.status.success());
    // (That the Markdown is a function of the JSON alone is a unit test of the tables.)
    let tables: Value = serde_json::from_slice(&json.stdout).unwrap();
    let robots = tables["robots"].as_array().unwrap();
    assert_eq!(robots.len(), 2);
    // Spot check: the PUMA's folded inverse dynamics row shows the JSON's numbers.
    let id = robots[0]["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["function"] == "inverse_dynamics")
        .unwrap();
    let folded = &id["folded"];
    let row = format!(
        "| `inverse_dynamics` | {} | {} | {} | {} |",
        folded["mul"], folded["add"], folded["neg"], folded["trig"]
    );
    assert!(String::from_utf8_lossy(&md.stdout).contains(&row), "{row}");
}

#[test]
fn eval_gives_the_same_numbers_in_every_frame_assignment() {
    let path = temp_file(
        "frames_states.json",
        r#"[{"q": [0.1, -0.2, 0.3, 0.4, -0.5, 0.6], "qd": [1, 2, 3, -1, -2, -3], "qdd": [0.5, 0, 0, 0, 0, -0.5], "wrench": [1, 2, 3, 0.1, 0.2, 0.3]}]"#,
    );
    let run = |frames: &str| {
        let out = symdyn(&[
            "eval",
            "robots/stanford.yaml",
            "--states",
            path.to_str().unwrap(),
            "--frames",
            frames,
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        fn numbers(v: &Value, out: &mut Vec<f64>) {
            match v {
                Value::Array(a) => a.iter().for_each(|x| numbers(x, out)),
                Value::Object(m) => m.values().for_each(|x| numbers(x, out)),
                Value::Number(x) => out.push(x.as_f64().unwrap()),
                _ => {}
            }
        }
        let mut n = Vec::new();
        numbers(&v, &mut n);
        n
    };
    let reference = run("as_written");
    for frames in ["optimal", "thesis", "dh", "craig"] {
        super::helpers::assert_close(&run(frames), &reference, 1e-10, 1e-9, frames);
    }
}
