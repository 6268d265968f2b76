//! The control cycle's pieces against independent references: the
//! orientation error against the axis and angle it is built from and against
//! Luh's cross-product form, its rate against finite differences; the solve
//! against nalgebra's LU and its pseudo-inverse; the cycle's closed-loop
//! identity `J qdd + Jdot qd = rdd_adj` without simulating; the forward
//! dynamics against the inverse dynamics; the RK4 step's order; and the
//! `symdyn rac` command against the library.

use nalgebra::{DMatrix, DVector};
use symdyn::control::Task;
use symdyn::control::integrate::rk4;
use symdyn::control::rac::{Gains, Target, cycle, orientation_error};
use symdyn::control::solve::{Damping, solve};
use symdyn::control::solve_sized;
use symdyn::recursions::forward::forward_dynamics;
use symdyn::recursions::jacobian::{Jacobian, Rates};
use symdyn::recursions::kinematics::kinematics;
use symdyn::recursions::{Mat3, Vec3, Wrench, luh};

use super::helpers::{Rng, all_robots, assert_close, load, numeric, random_state, workspace_root};

/// Rodrigues: the rotation by `phi` about the unit axis `k`.
fn axis_angle(k: [f64; 3], phi: f64) -> Mat3<f64> {
    let (s, c) = phi.sin_cos();
    let v = 1.0 - c;
    let [x, y, z] = k;
    Mat3::from_rows([
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
        [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
        [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
    ])
}

fn unit(rng: &mut Rng) -> [f64; 3] {
    loop {
        let v = rng.vec(3, -1.0, 1.0);
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 && n <= 1.0 {
            return [v[0] / n, v[1] / n, v[2] / n];
        }
    }
}

fn random_rotation(rng: &mut Rng) -> Mat3<f64> {
    axis_angle(unit(rng), rng.uniform(0.0, std::f64::consts::PI))
}

#[test]
fn the_orientation_error_is_sin_phi_times_the_axis_from_current_to_desired() {
    let mut rng = Rng::new(10);
    for _ in 0..1000 {
        let current = random_rotation(&mut rng);
        let (k, phi) = (unit(&mut rng), rng.uniform(0.0, std::f64::consts::PI));
        let desired = axis_angle(k, phi).mul_mat(&current);
        let e = orientation_error(&desired, &current).to_array();
        let want = k.map(|x| phi.sin() * x);
        assert_close(&e, &want, 1e-12, 1e-12, "e_o(Rot(k, phi) R, R)");
        // Luh's form: 1/2 (n x n_d + o x o_d + a x a_d), columns n, o, a.
        let cols = |m: &Mat3<f64>| {
            let r = m.rows();
            [0, 1, 2].map(|c| Vec3::new(r[0][c], r[1][c], r[2][c]))
        };
        let (c, d) = (cols(&current), cols(&desired));
        let luh = (0..3).fold(Vec3::zero(), |s, i| s + c[i].cross(d[i])) * 0.5;
        assert_close(&e, &luh.to_array(), 1e-12, 1e-12, "Luh's cross-product form");
    }
}

#[test]
fn the_orientation_error_moves_as_minus_l_omega() {
    // d/dt e_o(R_d, R) = -L omega with R' = S(omega) R and
    // L = -1/2 (S(n_d) S(n) + S(o_d) S(o) + S(a_d) S(a)) (CONTROL.md 1.4),
    // against central differences of e_o along R(t) = Rot(omega, t) R.
    let mut rng = Rng::new(11);
    let skew = |v: Vec3<f64>| Mat3::from_rows([[0.0, -v.z, v.y], [v.z, 0.0, -v.x], [-v.y, v.x, 0.0]]);
    for _ in 0..200 {
        let (current, desired) = (random_rotation(&mut rng), random_rotation(&mut rng));
        let w = Vec3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
        let speed = w.dot(w).sqrt();
        let axis = [w.x / speed, w.y / speed, w.z / speed];
        let h = 1e-6;
        let at = |t: f64| orientation_error(&desired, &axis_angle(axis, speed * t).mul_mat(&current)).to_array();
        let (plus, minus) = (at(h), at(-h));
        let rate: Vec<f64> = (0..3).map(|i| (plus[i] - minus[i]) / (2.0 * h)).collect();
        let cols = |m: &Mat3<f64>| {
            let r = m.rows();
            [0, 1, 2].map(|c| Vec3::new(r[0][c], r[1][c], r[2][c]))
        };
        let (c, d) = (cols(&current), cols(&desired));
        let mut l = [[0.0; 3]; 3];
        for i in 0..3 {
            let p = skew(d[i]).mul_mat(&skew(c[i])).rows();
            for r in 0..3 {
                for k in 0..3 {
                    l[r][k] -= 0.5 * p[r][k];
                }
            }
        }
        let want = Mat3::from_rows(l).mul_vec(w) * -1.0;
        assert_close(&rate, &want.to_array(), 1e-6, 1e-6, "d/dt e_o");
    }
}

fn dmatrix(j: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(j.len(), j[0].len(), |r, c| j[r][c])
}

#[test]
fn the_solve_matches_nalgebra_square_wide_and_damped() {
    let mut rng = Rng::new(12);
    for n in 1..=8 {
        for m in 1..=n.min(6) {
            for _ in 0..50 {
                let j: Vec<Vec<f64>> = (0..m).map(|_| rng.vec(n, -1.0, 1.0)).collect();
                let b = rng.vec(m, -3.0, 3.0);
                let (jm, bm) = (dmatrix(&j), DVector::from_vec(b.clone()));
                let gram = &jm * jm.transpose();
                let w = gram.determinant().max(0.0).sqrt();
                let what = format!("{m} x {n}");
                // Plain: the unique solution (square), the minimum-norm one (wide).
                let (x, got_w, k2) = solve_sized(&j, &b, &Damping::NONE).unwrap();
                assert_close(&[got_w], &[w], 1e-9, 1e-12, &format!("{what}: manipulability"));
                assert_eq!(k2, 0.0);
                if w < 1e-3 {
                    continue; // too close to singular for a tight comparison
                }
                let want = if m == n {
                    jm.clone().lu().solve(&bm).unwrap()
                } else {
                    jm.transpose() * gram.clone().cholesky().unwrap().solve(&bm)
                };
                assert_close(&x, want.as_slice(), 1e-8, 1e-8, &format!("{what}: plain"));
                // Damped, with w below w0: J^T (J J^T + k^2 I)^-1 b, k^2 = k0 (1 - w/w0)^2.
                let damping = Damping { w0: 2.0 * w, k0: 0.05 };
                let (x, _, k2) = solve_sized(&j, &b, &damping).unwrap();
                assert_close(&[k2], &[0.05 * 0.25], 1e-9, 1e-15, &format!("{what}: k^2"));
                let shifted = gram + DMatrix::identity(m, m) * k2;
                let want = jm.transpose() * shifted.cholesky().unwrap().solve(&bm);
                assert_close(&x, want.as_slice(), 1e-8, 1e-8, &format!("{what}: damped"));
            }
        }
    }
}

#[test]
fn a_singular_jacobian_gives_non_finite_values_undamped_and_bounded_ones_damped() {
    // Two equal rows: J J^T is singular, and so is the square J.
    let j = [[1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [0.0, 1.0, -1.0]];
    let b = [1.0, 2.0, 0.5];
    let plain = solve(&j, &b, &Damping::NONE);
    assert_eq!(plain.manipulability, 0.0);
    assert!(plain.x.iter().any(|x| !x.is_finite()), "{:?}", plain.x);
    let damped = solve(&j, &b, &Damping::DEFAULT);
    assert_eq!(damped.damping, Damping::DEFAULT.k0);
    assert!(
        damped.x.iter().all(|x| x.is_finite() && x.abs() < 100.0),
        "{:?}",
        damped.x
    );
    let wide = solve(
        &[[1.0, 2.0, 3.0, 4.0], [2.0, 4.0, 6.0, 8.0]],
        &[1.0, 1.0],
        &Damping::DEFAULT,
    );
    assert!(wide.x.iter().all(|x| x.is_finite()), "{:?}", wide.x);
    assert!(wide.damping > 0.0);
}

/// A target and gains for a random state of `robot`.
fn random_target(rng: &mut Rng, position: Vec3<f64>, rotation: Mat3<f64>) -> (Target<f64>, Gains<f64>) {
    let six = |rng: &mut Rng, lo, hi| -> [f64; 6] {
        let v = rng.vec(6, lo, hi);
        std::array::from_fn(|k| v[k])
    };
    let offset = axis_angle(unit(rng), rng.uniform(0.0, 0.5));
    let target = Target {
        position: position + Vec3::new(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)),
        rotation: offset.mul_mat(&rotation),
        velocity: six(rng, -1.0, 1.0),
        acceleration: six(rng, -5.0, 5.0),
    };
    let gains = Gains {
        k1: six(rng, 5.0, 40.0),
        k2: six(rng, 20.0, 400.0),
    };
    (target, gains)
}

#[test]
fn the_cycle_gives_the_adjusted_acceleration_and_the_torques_that_produce_it() {
    // Without simulating: on the task rows J qdd + Jdot qd = rdd_adj (square
    // and wide tasks, away from the damping), the torques are Luh's inverse
    // dynamics at that qdd, and the forward dynamics of those torques gives qdd back.
    let mut rng = Rng::new(13);
    for (name, robot) in all_robots() {
        let Some(task) = Task::of_robot(&robot) else { continue };
        let model = numeric(&robot);
        for _ in 0..50 {
            let (q, qd, _) = random_state(&mut rng, &robot);
            let tool = kinematics(&model, &q).tool;
            let (target, gains) = random_target(&mut rng, tool.position, tool.rotation);
            let w = rng.vec(6, -10.0, 10.0);
            let wrench = Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]]);
            let c = cycle(&model, &task, &Damping::NONE, &q, &qd, &wrench, &target, &gains).unwrap();
            if c.manipulability < 1e-3 {
                continue;
            }
            let kin = kinematics(&model, &q);
            let jac = Jacobian::from_kinematics(&model, &kin);
            let rates = Rates::new(&jac, &qd);
            let (rows, jdq) = (jac.rows(), rates.jdot_qdot());
            let got: Vec<f64> = task
                .rows()
                .iter()
                .map(|&r| (0..q.len()).map(|i| rows[r][i] * c.qdd[i]).sum::<f64>() + jdq[r])
                .collect();
            let want: Vec<f64> = task.rows().iter().map(|&r| c.acceleration[r]).collect();
            assert_close(&got, &want, 1e-7, 1e-7, &format!("{name}: J qdd + Jdot qd"));
            // The error and the adjusted acceleration as (7.4), (7.9)-(7.10) say.
            let v = rates.tip_velocity();
            let p = kin.tool.position;
            let e_o = orientation_error(&target.rotation, &kin.tool.rotation);
            let e = [
                target.position.x - p.x,
                target.position.y - p.y,
                target.position.z - p.z,
                e_o.x,
                e_o.y,
                e_o.z,
            ];
            assert_close(&c.error, &e, 1e-12, 1e-12, &format!("{name}: error"));
            let adj: Vec<f64> = (0..6)
                .map(|k| target.acceleration[k] + gains.k1[k] * (target.velocity[k] - v[k]) + gains.k2[k] * e[k])
                .collect();
            assert_close(&c.acceleration, &adj, 1e-12, 1e-12, &format!("{name}: rdd_adj"));
            let tau = luh::inverse_dynamics(&model, &q, &qd, &c.qdd, Some(&wrench));
            assert_close(&c.tau, &tau, 1e-9, 1e-9, &format!("{name}: torques"));
            let qdd = forward_dynamics(&model, &q, &qd, &c.tau, Some(&wrench));
            assert_close(&qdd, &c.qdd, 1e-6, 1e-6, &format!("{name}: forward dynamics"));
        }
    }
}

#[test]
fn forward_dynamics_inverts_the_inverse_dynamics() {
    let mut rng = Rng::new(14);
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        for _ in 0..20 {
            let (q, qd, qdd) = random_state(&mut rng, &robot);
            let w = rng.vec(6, -10.0, 10.0);
            let wrench = Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]]);
            let tau = luh::inverse_dynamics(&model, &q, &qd, &qdd, Some(&wrench));
            let back = forward_dynamics(&model, &q, &qd, &tau, Some(&wrench));
            assert_close(&back, &qdd, 1e-6, 1e-6, &format!("{name}: FD(ID(qdd)) = qdd"));
        }
    }
}

#[test]
fn rk4_is_fourth_order() {
    // x'' = -x from (1, 0): the error at t = 1 falls 16-fold when h halves.
    let error = |h: f64| {
        let mut x = vec![1.0, 0.0];
        let steps = (1.0 / h).round() as usize;
        for k in 0..steps {
            x = rk4(&mut |_, s: &[f64]| vec![s[1], -s[0]], k as f64 * h, &x, h);
        }
        (x[0] - 1f64.cos()).abs()
    };
    let (coarse, fine) = (error(0.1), error(0.05));
    let ratio = coarse / fine;
    assert!(
        (14.0..18.0).contains(&ratio),
        "error ratio {ratio} (errors {coarse:e}, {fine:e})"
    );
}

fn symdyn(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(args)
        .current_dir(workspace_root())
        .output()
        .unwrap()
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-rac-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn rac_prints_the_library_cycle_for_every_state() {
    let mut rng = Rng::new(15);
    for file in ["puma560", "panda", "planar3"] {
        let robot = load(&workspace_root().join(format!("robots/{file}.yaml")));
        let model = numeric(&robot);
        let task = Task::of_robot(&robot).unwrap();
        let mut inputs = Vec::new();
        let mut expected = Vec::new();
        for k in 0..20 {
            let (q, qd, _) = random_state(&mut rng, &robot);
            let tool = kinematics(&model, &q).tool;
            let (target, gains) = random_target(&mut rng, tool.position, tool.rotation);
            let w = rng.vec(6, -10.0, 10.0);
            let wrench = (k % 2 == 0).then(|| [w[0], w[1], w[2], w[3], w[4], w[5]]);
            let mut input = serde_json::json!({
                "q": q, "qd": qd,
                "target": {
                    "position": target.position.to_array(),
                    "rotation": target.rotation.rows(),
                    "velocity": target.velocity,
                    "acceleration": target.acceleration,
                },
                "gains": {"k1": gains.k1, "k2": gains.k2},
            });
            if let Some(w) = wrench {
                input["wrench"] = serde_json::json!(w);
            }
            inputs.push(input);
            let c = cycle(
                &model,
                &task,
                &Damping::DEFAULT,
                &q,
                &qd,
                &Wrench::from_array(wrench.unwrap_or([0.0; 6])),
                &target,
                &gains,
            )
            .unwrap();
            expected.push(serde_json::json!({
                "error": c.error, "acceleration": c.acceleration, "qdd": c.qdd, "tau": c.tau,
                "manipulability": c.manipulability, "damping": c.damping,
            }));
        }
        let path = temp_file(&format!("{file}.json"), &serde_json::to_string_pretty(&inputs).unwrap());
        let out = symdyn(&[
            "rac",
            &format!("robots/{file}.yaml"),
            "--states",
            path.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let got: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        // JSON round-trips f64 exactly: the same numbers, bit for bit.
        assert_eq!(got, serde_json::Value::Array(expected), "{file}");
    }
}

const GOOD_STATE: &str = r#"{"q": [0.1, -0.5, 0.3, 0.2, 0.4, -0.1], "qd": [0, 0, 0, 0, 0, 0],
  "target": {"position": [0.4, 0.1, 0.3],
             "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
             "velocity": [0, 0, 0, 0, 0, 0], "acceleration": [0, 0, 0, 0, 0, 0]},
  "gains": {"k1": [20, 20, 20, 20, 20, 20], "k2": [100, 100, 100, 100, 100, 100]}}"#;

/// Runs `symdyn rac` on the PUMA 560 with `states`; the failure's stderr (no stdout).
fn rac_error(states: &str) -> String {
    let path = temp_file("bad_states.json", states);
    let out = symdyn(&["rac", "robots/puma560.yaml", "--states", path.to_str().unwrap()]);
    assert!(!out.status.success(), "accepted: {states}");
    assert!(out.stdout.is_empty(), "no half-written output");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn rac_reports_bad_states_at_their_place() {
    let good = GOOD_STATE;
    // A second state whose rotation is not orthonormal: line 6 of the file, its column.
    let skewed = good.replace("[0, 0, 1]]", "[0, 0, 1.001]]");
    let err = rac_error(&format!("[{good},\n{skewed}]"));
    assert!(
        err.contains(
            "bad_states.json:8:26: error: states[1].target.rotation: not a rotation matrix: max |R R^T - I| = 2.001e-3"
        ),
        "{err}"
    );
    // A reflection is orthonormal but not a rotation.
    let mirrored = good.replace("[0, 0, 1]]", "[0, 0, -1]]");
    let err = rac_error(&format!("[{mirrored}]"));
    assert!(
        err.contains("states[0].target.rotation: not a rotation matrix"),
        "{err}"
    );
    assert!(err.contains("det R = -1.000000"), "{err}");
    // q of the wrong length, located.
    let short = good.replace("\"q\": [0.1, -0.5, 0.3, 0.2, 0.4, -0.1]", "\"q\": [0.1, -0.5]");
    let err = rac_error(&format!("[{short}]"));
    assert!(
        err.contains("bad_states.json:1:8: error: states[0].q: 2 numbers given; the robot has 6 joints"),
        "{err}"
    );
    // A target vector of the wrong length: serde's message, at the closing bracket.
    let err = rac_error(&format!(
        "[{}]",
        good.replace("\"position\": [0.4, 0.1, 0.3]", "\"position\": [0.4, 0.1]")
    ));
    assert!(
        err.contains(
            "bad_states.json:2:35: error: invalid length 2, expected an array of length 3; expected a JSON array"
        ),
        "{err}"
    );
    // NaN is not JSON; a missing field and an unknown one are named.
    let err = rac_error(&format!("[{}]", good.replace("0.4, 0.1, 0.3", "NaN, 0.1, 0.3")));
    assert!(err.contains("bad_states.json:2:27: error: "), "{err}");
    let err = rac_error(&format!("[{}]", good.replace("\"gains\"", "\"gain\"")));
    assert!(err.contains("unknown field `gain`"), "{err}");
}

#[test]
fn rac_needs_a_task_for_a_small_arm_and_takes_one_from_the_command_line() {
    // planar2's file names [x, y]; --task overrides; a task larger than the arm is refused.
    let state = r#"[{"q": [0.3, 0.8], "qd": [0, 0],
      "target": {"position": [1.2, 0.9, 0], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                 "velocity": [0, 0, 0, 0, 0, 0], "acceleration": [0, 0, 0, 0, 0, 0]},
      "gains": {"k1": [20, 20, 20, 20, 20, 20], "k2": [100, 100, 100, 100, 100, 100]}}]"#;
    let path = temp_file("planar.json", state);
    let run = |extra: &[&str]| {
        let mut args = vec!["rac", "robots/planar2.yaml", "--states", path.to_str().unwrap()];
        args.extend_from_slice(extra);
        symdyn(&args)
    };
    let default = run(&[]);
    assert!(default.status.success(), "{}", String::from_utf8_lossy(&default.stderr));
    let same = run(&["--task", "x,y"]);
    assert_eq!(default.stdout, same.stdout);
    let other = run(&["--task", "x,rz"]);
    assert!(other.status.success());
    assert_ne!(default.stdout, other.stdout);
    let too_many = run(&["--task", "x,y,z"]);
    assert!(!too_many.status.success() && too_many.stdout.is_empty());
    let err = String::from_utf8_lossy(&too_many.stderr);
    assert!(err.contains("--task: 3 components for an arm with 2 joints"), "{err}");
    let unknown = run(&["--task", "x,w"]);
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("unknown task component `w`"));
}
