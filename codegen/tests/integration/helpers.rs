//! The typed helpers the integration tests share; the type-free ones come
//! from `symdyn-test-support`.

use std::path::Path;

use symdyn::recursions::Model;
use symdyn::recursions::unified::Unified;
use symdyn::{FramedRobot, JointKind, Robot};
pub use symdyn_test_support::{Rng, assert_close, robot_files, workspace_root};

/// A robot file, loaded (panics with the located message if invalid).
pub fn load(path: &Path) -> Robot {
    symdyn::load(path).unwrap_or_else(|e| panic!("{e}"))
}

/// (name, robot) for every robot in robots/ and a set of random robots in both conventions.
pub fn all_robots() -> Vec<(String, Robot)> {
    symdyn_test_support::all_robot_texts()
        .into_iter()
        .map(|(name, file, text)| {
            let robot = Robot::from_yaml_str(&text, &file).unwrap_or_else(|e| panic!("{e}\n{text}"));
            (name, robot)
        })
        .collect()
}

/// The generic recursion's model of `robot` in its file's own frames.
pub fn numeric(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

/// The same random arm in standard and in modified D-H, loaded.
pub fn random_robot_pair(rng: &mut Rng, name: &str) -> (Robot, Robot) {
    let (std, modified) = symdyn_test_support::random_robot_pair(rng, name);
    let load = |text: &str, conv: &str| {
        Robot::from_yaml_str(text, &format!("{name}_{conv}.yaml")).unwrap_or_else(|e| panic!("{e}\n{text}"))
    };
    (load(&std, "standard"), load(&modified, "modified"))
}

/// A random state within the joint limits (or +-pi / +-0.5 m without limits).
pub fn random_state(rng: &mut Rng, robot: &Robot) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| symdyn_test_support::joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    symdyn_test_support::random_state(rng, &ranges)
}

/// Every output of the unified computation as one vector (pose, J, J qdot,
/// Jdot qdot, tau, M).
pub fn flat(u: &Unified<f64>) -> Vec<f64> {
    let mut v = u.pose.position.to_array().to_vec();
    v.extend(u.pose.rotation.rows().concat());
    v.extend(u.jacobian.rows().concat());
    v.extend(u.velocity);
    v.extend(u.jdot_qdot);
    v.extend(&u.tau);
    v.extend(u.mass_matrix.concat());
    v
}
