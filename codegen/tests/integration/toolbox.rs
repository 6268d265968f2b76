//! Agreement with Peter Corke's Robotics Toolbox for Python (version recorded in
//! the fixture): pose, Jacobian, Jdot*qdot, inverse dynamics with and without a
//! tip wrench, and M(q), for the robots of robots/, on random states.
//!
//! The fixture is made by `fixtures/make_toolbox_fixture.py` (see its header);
//! this test only reads the JSON, so CI needs no Python.

use serde_json::Value;
use symdyn::recursions::kinematics::kinematics;
use symdyn::recursions::{Vec3, Wrench, unified};

fn floats(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(floats).collect(),
        Value::Number(x) => vec![x.as_f64().unwrap()],
        other => panic!("not a number: {other}"),
    }
}

const REL: f64 = 1e-9;

#[test]
fn matches_robotics_toolbox_for_python() {
    let path = super::helpers::workspace_root().join("codegen/tests/fixtures/toolbox.json");
    let fixture: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cases = fixture["cases"].as_array().unwrap();
    let names: Vec<&str> = cases.iter().map(|c| c["robot"].as_str().unwrap()).collect();
    for required in ["puma560", "stanford"] {
        assert!(names.contains(&required), "fixture lacks {required}");
    }
    for case in cases {
        let name = case["robot"].as_str().unwrap();
        let robot = super::helpers::load(&super::helpers::workspace_root().join(case["file"].as_str().unwrap()));
        let model = super::helpers::numeric(&robot);
        for (k, s) in case["states"].as_array().unwrap().iter().enumerate() {
            let what = |x: &str| format!("{name} state {k}: {x} ({})", fixture["toolbox"]);
            let (q, qd, qdd) = (floats(&s["q"]), floats(&s["qd"]), floats(&s["qdd"]));
            let u = unified::unified(&model, &q, &qd, &qdd, None);
            super::helpers::assert_close(
                &u.pose.position.to_array(),
                &floats(&s["position"]),
                REL,
                1e-9,
                &what("position"),
            );
            super::helpers::assert_close(
                &u.pose.rotation.rows().concat(),
                &floats(&s["rotation"]),
                REL,
                1e-9,
                &what("rotation"),
            );
            super::helpers::assert_close(
                &u.jacobian.rows().concat(),
                &floats(&s["jacobian"]),
                REL,
                1e-9,
                &what("jacobian"),
            );
            super::helpers::assert_close(&u.jdot_qdot, &floats(&s["jdot_qdot"]), REL, 1e-9, &what("jdot_qdot"));
            super::helpers::assert_close(&u.tau, &floats(&s["tau"]), REL, 1e-9, &what("tau"));
            super::helpers::assert_close(
                &u.mass_matrix.concat(),
                &floats(&s["mass_matrix"]),
                REL,
                1e-9,
                &what("mass_matrix"),
            );

            // The toolbox's fext is the wrench in the last link frame at its
            // origin; ours is in world coordinates at the tool point.
            let fext = floats(&s["fext_last_link"]);
            let last = *kinematics(&model, &q).frames.last().unwrap();
            let force = last.rotation.mul_vec(Vec3::new(fext[0], fext[1], fext[2]));
            let moment = last.rotation.mul_vec(Vec3::new(fext[3], fext[4], fext[5]))
                + (last.position - u.pose.position).cross(force);
            let wrench = Wrench { force, moment };
            let tau = unified::inverse_dynamics(&model, &q, &qd, &qdd, Some(&wrench));
            super::helpers::assert_close(&tau, &floats(&s["tau_with_fext"]), REL, 1e-9, &what("tau with fext"));
        }
    }
}
