//! Frame invariance: for every robot in robots/ (and random arms in both
//! conventions), every frame assignment of chapter 9 gives the same tool pose,
//! Jacobian, Jdot*qdot, torques (with a tip wrench and friction) and mass matrix
//! as the file's own frames, to 1e-10 relative, on random states.

use symdyn_test_support::{Rng, assert_close, joint_range, workspace_root};

use super::FramedRobot;
use super::enumerate::{FrameChoice, enumerate, named};
use crate::model::{JointKind, Robot};
use crate::recursions::unified::{self, Unified};
use crate::recursions::{Model, Wrench, luh};

fn all_robots() -> Vec<(String, Robot)> {
    symdyn_test_support::all_robot_texts()
        .into_iter()
        .map(|(name, file, text)| (name, Robot::from_yaml_str(&text, &file).unwrap()))
        .collect()
}

fn random_state(rng: &mut Rng, robot: &Robot) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    symdyn_test_support::random_state(rng, &ranges)
}

/// Every output of one state as one vector.
fn flat(u: &Unified<f64>) -> Vec<f64> {
    let mut v = u.pose.position.to_array().to_vec();
    v.extend(u.pose.rotation.rows().concat());
    v.extend(u.jacobian.rows().concat());
    v.extend(u.velocity);
    v.extend(u.jdot_qdot);
    v.extend(&u.tau);
    v.extend(u.mass_matrix.concat());
    v
}

#[test]
fn every_assignment_gives_the_same_outputs() {
    for (name, robot) in all_robots() {
        let reference = Model::numeric(&FramedRobot::as_written(&robot));
        let mut candidates = enumerate(&robot);
        for c in [FrameChoice::Dh, FrameChoice::Craig] {
            candidates.push(named(&robot, c).unwrap());
        }
        assert!(!candidates.is_empty());
        let mut rng = Rng::new(11);
        let states: Vec<_> = (0..8).map(|_| random_state(&mut rng, &robot)).collect();
        let w = Wrench::from_array([3.0, -2.0, 1.0, 0.4, -0.1, 0.2]);
        for c in &candidates {
            let model = Model::numeric(&c.robot);
            for (q, qd, qdd) in &states {
                let a = unified::unified(&reference, q, qd, qdd, Some(&w));
                let b = unified::unified(&model, q, qd, qdd, Some(&w));
                assert_close(&flat(&b), &flat(&a), 1e-10, 1e-9, &format!("{name} [{}]", c.label));
                let luh = luh::inverse_dynamics(&model, q, qd, qdd, Some(&w));
                assert_close(&luh, &a.tau, 1e-10, 1e-9, &format!("{name} [{}] Luh", c.label));
            }
        }
    }
}

#[test]
fn the_general_structure_gives_the_same_outputs() {
    for (name, robot) in all_robots() {
        let reference = Model::numeric(&FramedRobot::as_written(&robot));
        let general = Model::numeric(&FramedRobot::general_structure(&robot));
        let mut rng = Rng::new(12);
        for _ in 0..8 {
            let (q, qd, qdd) = random_state(&mut rng, &robot);
            let w = Wrench::from_array([1.0, 2.0, -3.0, 0.3, -0.2, 0.1]);
            let a = unified::unified(&reference, &q, &qd, &qdd, Some(&w));
            let b = unified::unified(&general, &q, &qd, &qdd, Some(&w));
            assert_close(&flat(&b), &flat(&a), 1e-10, 1e-9, &format!("{name} general structure"));
        }
    }
}

/// The thesis's Tables 9.2 and 9.3: every type it lists appears among our
/// assignments with the same p* zero pattern (1p2* to 4p5*) and N. The PUMA
/// 560 of robots/ has the pattern of the thesis's PUMA type (the thesis's row VI
/// has a conversion typo: its 4p5* must be [0 0 *] for N = 8). The Stanford arm
/// of robots/ (Corke's numbers) has d4 = 0, where the thesis's Stanford type has
/// d4 != 0; with d4 nonzero all nine types appear.
#[test]
fn tables_9_2_and_9_3_patterns_appear() {
    let root = workspace_root();
    let puma = Robot::from_yaml_file(root.join("robots/puma560.yaml")).unwrap();
    let table_9_2 = [
        ("I", "[0 0 0] [* 0 *] [* * 0] [0 0 0]", 8),
        ("II", "[0 0 0] [* 0 *] [* 0 0] [0 0 *]", 8),
        ("III", "[0 0 0] [* 0 0] [* * *] [0 0 0]", 8),
        ("IV", "[0 0 0] [* 0 0] [* 0 *] [0 0 *]", 8),
        ("V", "[0 * 0] [* 0 0] [* * 0] [0 0 0]", 8),
        ("VI", "[0 * 0] [* 0 0] [* 0 0] [0 0 *]", 8),
    ];
    let mut stanford = Robot::from_yaml_file(root.join("robots/stanford.yaml")).unwrap();
    assert_eq!(stanford.joints[3].d, 0.0);
    stanford.joints[3].d = 0.1; // the thesis's Stanford type: d4 nonzero
    let table_9_3 = [
        ("I", "[0 0 0] [0 x 0] [* 0 *] [0 0 0]", 9),
        ("II", "[0 0 0] [0 x 0] [* 0 0] [0 0 *]", 9),
        ("III", "[0 0 0] [0 x 0] [* 0 0] [0 0 0]", 10),
        ("IV", "[0 0 0] [0 x *] [0 0 *] [0 0 0]", 9),
        ("V", "[0 0 0] [0 x *] [0 0 0] [0 0 *]", 9),
        ("VI", "[0 0 0] [0 x *] [0 0 0] [0 0 0]", 10),
        ("VII", "[0 * 0] [0 x 0] [0 0 *] [0 0 0]", 9),
        ("VIII", "[0 * 0] [0 x 0] [0 0 0] [0 0 *]", 9),
        ("IX", "[0 * 0] [0 x 0] [0 0 0] [0 0 0]", 10),
    ];
    for (robot, table) in [(&puma, &table_9_2[..]), (&stanford, &table_9_3[..])] {
        let ours: Vec<(String, usize)> = enumerate(robot)
            .iter()
            .map(|c| (c.patterns[1..5].join(" "), c.zeros))
            .collect();
        for (ty, pattern, n) in table {
            assert!(
                ours.iter().any(|(p, z)| p == pattern && z == n),
                "{}: type {ty} {pattern} N={n} not found among {ours:?}",
                robot.name
            );
        }
    }
}
