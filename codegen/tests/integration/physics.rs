//! Independent physics checks of the generic recursion (f64), for every robot in
//! robots/ and for random arms in both D-H conventions:
//!
//! - the Jacobian equals finite differences of the tool pose, and J qdot equals
//!   the tip velocity; Jdot qdot equals the finite difference of J qdot along the motion;
//! - the unified inverse dynamics (7.40)-(7.61) equals Luh's recursion;
//! - gravity torques equal the gradient of the potential energy;
//! - M(q) is symmetric positive definite, ID = M qdd + h, and the kinetic energy
//!   1/2 qdot^T M qdot equals the sum of the links' kinetic energies;
//! - power balance along a trajectory: tau . qdot = dE/dt + sum b_i qdot_i^2;
//! - a tip wrench adds J^T [f; n];
//! - a random arm written in standard and in modified D-H gives the same outputs.

use super::helpers::{Rng, all_robots, assert_close, flat, numeric, random_state};
use symdyn::recursions::jacobian::{Jacobian, Rates, jacobian};
use symdyn::recursions::kinematics::{forward_kinematics, kinematics};
use symdyn::recursions::mass_matrix::{bias, mass_matrix};
use symdyn::recursions::{Mat3, Model, Pose, Vec3, Wrench, luh, unified};

const STATES: usize = 100;

fn arr(v: Vec3<f64>) -> [f64; 3] {
    v.to_array()
}

fn mat_vec(rows: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    rows.iter().map(|r| r.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

fn axpy(q: &[f64], k: f64, d: &[f64]) -> Vec<f64> {
    q.iter().zip(d).map(|(a, b)| a + k * b).collect()
}

/// Angular velocity from dR/dt R^T (skew part), given R at t-h and t+h.
fn omega_from(minus: &Mat3<f64>, plus: &Mat3<f64>, center: &Mat3<f64>, h: f64) -> [f64; 3] {
    let (a, b, c) = (minus.rows(), plus.rows(), center.rows());
    let mut w = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            w[i][j] = (0..3).map(|k| (b[i][k] - a[i][k]) / (2.0 * h) * c[j][k]).sum();
        }
    }
    [
        (w[2][1] - w[1][2]) / 2.0,
        (w[0][2] - w[2][0]) / 2.0,
        (w[1][0] - w[0][1]) / 2.0,
    ]
}

#[test]
fn jacobian_matches_finite_differences_of_the_pose() {
    let h = 1e-6;
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        let mut rng = Rng::new(1);
        for _ in 0..STATES {
            let (q, qd, _) = random_state(&mut rng, &robot);
            let jac = jacobian(&model, &q);
            for j in 0..robot.dof() {
                let mut e = vec![0.0; robot.dof()];
                e[j] = 1.0;
                let plus = forward_kinematics(&model, &axpy(&q, h, &e));
                let minus = forward_kinematics(&model, &axpy(&q, -h, &e));
                let center = forward_kinematics(&model, &q);
                let v = (plus.position - minus.position) * (1.0 / (2.0 * h));
                let w = omega_from(&minus.rotation, &plus.rotation, &center.rotation, h);
                let fd = [arr(v), w].concat();
                assert_close(&jac.column(j), &fd, 1e-6, 1e-3, &format!("{name}: J column {j}"));
            }
            // J qdot equals the tip velocity of (7.17)-(7.20).
            let rates = Rates::new(&jac, &qd);
            let jqd = mat_vec(&jac.rows(), &qd);
            assert_close(&rates.tip_velocity(), &jqd, 1e-12, 1e-9, &format!("{name}: J qdot"));
        }
    }
}

#[test]
fn jdot_qdot_matches_finite_differences_of_j_qdot() {
    let h = 1e-5;
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        let mut rng = Rng::new(2);
        for _ in 0..STATES {
            let (q, qd, _) = random_state(&mut rng, &robot);
            let jqd = |t: f64| mat_vec(&jacobian(&model, &axpy(&q, t, &qd)).rows(), &qd);
            let (p, m) = (jqd(h), jqd(-h));
            let fd: Vec<f64> = p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect();
            let got = Rates::new(&jacobian(&model, &q), &qd).jdot_qdot();
            assert_close(&got, &fd, 1e-6, 1e-3, &format!("{name}: Jdot qdot"));
        }
    }
}

fn random_wrench(rng: &mut Rng) -> Wrench<f64> {
    let w = rng.vec(6, -20.0, 20.0);
    Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]])
}

fn without_friction(robot: &symdyn::Robot) -> symdyn::Robot {
    let mut r = robot.clone();
    for j in &mut r.joints {
        j.viscous = 0.0;
    }
    r
}

#[test]
fn unified_inverse_dynamics_equals_luh() {
    for (name, robot) in all_robots() {
        for robot in [robot.clone(), without_friction(&robot)] {
            let model = numeric(&robot);
            let mut rng = Rng::new(3);
            for k in 0..STATES {
                let (q, qd, qdd) = random_state(&mut rng, &robot);
                let wrench = (k % 2 == 0).then(|| random_wrench(&mut rng));
                let a = unified::inverse_dynamics(&model, &q, &qd, &qdd, wrench.as_ref());
                let b = luh::inverse_dynamics(&model, &q, &qd, &qdd, wrench.as_ref());
                assert_close(&a, &b, 1e-10, 1e-9, &format!("{name}: unified vs Luh"));
            }
        }
    }
}

fn potential(model: &Model<f64>, q: &[f64]) -> f64 {
    let kin = kinematics(model, q);
    model
        .links
        .iter()
        .zip(&kin.frames)
        .map(|(l, f)| -l.mass * model.gravity.dot(f.position + f.rotation.mul_vec(l.com)))
        .sum()
}

#[test]
fn gravity_torque_is_the_gradient_of_the_potential_energy() {
    let h = 1e-6;
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        let mut rng = Rng::new(4);
        let n = robot.dof();
        for _ in 0..STATES {
            let (q, _, _) = random_state(&mut rng, &robot);
            let zero = vec![0.0; n];
            let tau = unified::inverse_dynamics(&model, &q, &zero, &zero, None);
            let grad: Vec<f64> = (0..n)
                .map(|j| {
                    let mut e = vec![0.0; n];
                    e[j] = h;
                    (potential(&model, &axpy(&q, 1.0, &e)) - potential(&model, &axpy(&q, -1.0, &e))) / (2.0 * h)
                })
                .collect();
            assert_close(&tau, &grad, 1e-6, 1e-2, &format!("{name}: gravity torque"));
        }
    }
}

/// Cholesky succeeds iff the symmetric matrix is positive definite.
fn is_positive_definite(m: &[Vec<f64>]) -> bool {
    let n = m.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                if s <= 0.0 {
                    return false;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    true
}

/// Sum over links of 1/2 m |v_c|^2 + 1/2 w^T I w, velocities from finite differences of the link frames.
fn link_kinetic_energy(model: &Model<f64>, q: &[f64], qd: &[f64]) -> f64 {
    let h = 1e-6;
    let (minus, plus, center) = (
        kinematics(model, &axpy(q, -h, qd)),
        kinematics(model, &axpy(q, h, qd)),
        kinematics(model, q),
    );
    let com = |f: &Pose<f64>, l: &symdyn::recursions::ModelLink<f64>| f.position + f.rotation.mul_vec(l.com);
    let mut e = 0.0;
    for (i, l) in model.links.iter().enumerate() {
        let v = (com(&plus.frames[i], l) - com(&minus.frames[i], l)) * (1.0 / (2.0 * h));
        let w = Vec3::from_array(omega_from(
            &minus.frames[i].rotation,
            &plus.frames[i].rotation,
            &center.frames[i].rotation,
            h,
        ));
        let w_link = center.frames[i].rotation.tr_mul_vec(w);
        e += 0.5 * l.mass * v.dot(v) + 0.5 * w_link.dot(l.inertia.mul_vec(w_link));
    }
    e
}

#[test]
fn mass_matrix_is_spd_and_consistent_with_inverse_dynamics_and_energy() {
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        let mut rng = Rng::new(5);
        for _ in 0..STATES {
            let (q, qd, qdd) = random_state(&mut rng, &robot);
            let m = mass_matrix(&model, &q);
            let n = robot.dof();
            // Featherstone's CRBA in link coordinates gives the same matrix.
            let crba = symdyn::recursions::mass_matrix::crba(&model, &q);
            assert_close(
                &crba.concat(),
                &m.concat(),
                1e-10,
                1e-9,
                &format!("{name}: CRBA vs composite at the tool point"),
            );
            for i in 0..n {
                for j in 0..n {
                    assert!(
                        (m[i][j] - m[j][i]).abs() <= 1e-12 * m[i][i].abs().max(1.0),
                        "{name}: M not symmetric"
                    );
                }
            }
            // Random arms have mass in every link; the published ones may have
            // massless links, which makes M singular only if a joint moves nothing.
            assert!(is_positive_definite(&m), "{name}: M not positive definite: {m:?}");
            let tau = unified::inverse_dynamics(&model, &q, &qd, &qdd, None);
            let mh: Vec<f64> = mat_vec(&m, &qdd)
                .iter()
                .zip(bias(&model, &q, &qd))
                .map(|(a, b)| a + b)
                .collect();
            assert_close(&tau, &mh, 1e-10, 1e-9, &format!("{name}: ID vs M qdd + h"));
            let t_m = 0.5 * qd.iter().zip(mat_vec(&m, &qd)).map(|(a, b)| a * b).sum::<f64>();
            let t_links = link_kinetic_energy(&model, &q, &qd);
            assert_close(&[t_m], &[t_links], 1e-7, 1e-6, &format!("{name}: kinetic energy"));
        }
    }
}

#[test]
fn power_balance_along_a_trajectory() {
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        let n = robot.dof();
        let mut rng = Rng::new(6);
        let (q0, _, _) = random_state(&mut rng, &robot);
        let amp = rng.vec(n, 0.1, 0.6);
        let freq = rng.vec(n, 0.5, 3.0);
        let phase = rng.vec(n, 0.0, 6.0);
        let traj = |t: f64| {
            let q: Vec<f64> = (0..n)
                .map(|i| q0[i] + amp[i] * (freq[i] * t + phase[i]).sin())
                .collect();
            let qd: Vec<f64> = (0..n)
                .map(|i| amp[i] * freq[i] * (freq[i] * t + phase[i]).cos())
                .collect();
            let qdd: Vec<f64> = (0..n)
                .map(|i| -amp[i] * freq[i] * freq[i] * (freq[i] * t + phase[i]).sin())
                .collect();
            (q, qd, qdd)
        };
        let energy = |t: f64| {
            let (q, qd, _) = traj(t);
            let m = mass_matrix(&model, &q);
            0.5 * qd.iter().zip(mat_vec(&m, &qd)).map(|(a, b)| a * b).sum::<f64>() + potential(&model, &q)
        };
        let h = 1e-5;
        for k in 0..STATES {
            let t = 0.05 * k as f64;
            let (q, qd, qdd) = traj(t);
            let tau = unified::inverse_dynamics(&model, &q, &qd, &qdd, None);
            let power: f64 = tau.iter().zip(&qd).map(|(a, b)| a * b).sum();
            let de_dt = (energy(t + h) - energy(t - h)) / (2.0 * h);
            let friction: f64 = robot.joints.iter().zip(&qd).map(|(j, v)| j.viscous * v * v).sum();
            assert_close(
                &[power],
                &[de_dt + friction],
                1e-7,
                1e-3,
                &format!("{name}: power balance at t = {t}"),
            );
        }
    }
}

#[test]
fn tip_wrench_adds_j_transpose_w() {
    for (name, robot) in all_robots() {
        let model = numeric(&robot);
        let mut rng = Rng::new(7);
        for _ in 0..STATES {
            let (q, qd, qdd) = random_state(&mut rng, &robot);
            let w = random_wrench(&mut rng);
            let jac: Jacobian<f64> = jacobian(&model, &q);
            let wv = [arr(w.force), arr(w.moment)].concat();
            let jt_w: Vec<f64> = (0..robot.dof())
                .map(|j| jac.column(j).iter().zip(&wv).map(|(a, b)| a * b).sum())
                .collect();
            let with = unified::inverse_dynamics(&model, &q, &qd, &qdd, Some(&w));
            let without = unified::inverse_dynamics(&model, &q, &qd, &qdd, None);
            let diff: Vec<f64> = with.iter().zip(&without).map(|(a, b)| a - b).collect();
            assert_close(&diff, &jt_w, 1e-10, 1e-9, &format!("{name}: J^T w"));
        }
    }
}

#[test]
fn standard_and_modified_descriptions_of_one_arm_agree() {
    let mut rng = Rng::new(8);
    for k in 0..30 {
        let (std, modified) = super::helpers::random_robot_pair(&mut rng, &format!("pair{k}"));
        let (ms, mm) = (numeric(&std), numeric(&modified));
        for _ in 0..10 {
            let (q, qd, qdd) = random_state(&mut rng, &std);
            let w = random_wrench(&mut rng);
            let a = unified::unified(&ms, &q, &qd, &qdd, Some(&w));
            let b = unified::unified(&mm, &q, &qd, &qdd, Some(&w));
            assert_close(
                &flat(&a),
                &flat(&b),
                1e-10,
                1e-9,
                &format!("pair{k}: standard vs modified"),
            );
        }
    }
}
