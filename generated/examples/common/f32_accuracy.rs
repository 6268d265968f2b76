//! The accuracy of the `f32` modules against the generic `f64` recursion
//! (issue 16 item 5), shared by tests/f32_matches_generic.rs (which asserts
//! the bound) and the `f32_accuracy` example (which prints the table of
//! docs/f32.md).
//!
//! Each state is drawn in `f64` (the joint ranges of the file, a tip wrench
//! on every other state), rounded to `f32` for the generated function, and
//! the reference is the generic recursion at those same rounded inputs (so
//! only the computation's rounding is measured, not the inputs'). The error
//! of a function at a state is `|y32 - y64|` (largest element) divided by
//! the scale `S` of the terms the output is a sum of:
//!
//! - `forward_kinematics`: `max(1, |p|, |J|)` (the rotation's entries are at
//!   most 1, the position a sum of link lengths, each at most `|J|`);
//! - `jacobian`: `max(1, |J|)`;
//! - `tip_velocity`: `max(1, |J|) |qd|_1`;
//! - `jdot_qdot`: `max(1, |J|) |qd|_1^2`;
//! - `inverse_dynamics`: `|M| (|qdd|_1 + |qd|_1^2) + |g(q)| + |J| |w|_1 + |tau|`
//!   (inertial, velocity, gravity and wrench terms; `g(q)` the torques at rest);
//! - `mass_matrix`: `|M|`;
//! - `unified`: the largest of its parts' errors, each by its own scale;
//!
//! (`|.|` the largest absolute element). A computation of `n` floating-point
//! operations, each rounding by at most `u = 2^-24` relative, on terms of
//! magnitude at most about `S`, errs by at most about `n u S` (the standard
//! forward bound; the trigonometry's 1e-7 absolute is 1.7 u): the test
//! asserts `error <= n u`, `n` the function's whole operation count (its
//! `<FUNCTION>_COUNTS`, every operation counted once). An output much
//! smaller than `S` (cancellation: `S / |y|` is its condition number) has a
//! relative error `S / |y|` times larger; the table shows both.

use symdyn::recursions::{Model, Wrench, unified};
use symdyn::{FramedRobot, JointKind, Robot};
use symdyn_test_support::{Rng, joint_range, workspace_root};

/// The unit roundoff of `f32`.
pub const U: f64 = f32::EPSILON as f64 / 2.0;

/// One function's errors over the states.
pub struct Row {
    /// The function.
    pub function: &'static str,
    /// Its operation count (the bound is `ops * U`).
    pub ops: usize,
    /// `|y32 - y64| / S`, one per state.
    pub errors: Vec<f64>,
    /// `|y32 - y64| / |y64|`, one per state (relative to the output itself).
    pub output_relative: Vec<f64>,
}

impl Row {
    /// The largest error.
    pub fn max(&self) -> f64 {
        self.errors.iter().copied().fold(0.0, f64::max)
    }

    /// The median error.
    pub fn median(&self) -> f64 {
        median(&self.errors)
    }
}

/// The median of `v`.
pub fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

/// A robot of robots/ (YAML, or URDF with a tip).
pub fn load(file: &str, tip: Option<&str>) -> Robot {
    Robot::from_file(workspace_root().join(file), tip).unwrap_or_else(|e| panic!("{e}"))
}

/// The generic recursion in the file's own frames.
pub fn model(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

/// A state in `f32`: q, qd, qdd, the tip wrench.
pub type State = (Vec<f32>, Vec<f32>, Vec<f32>, [f32; 6]);

/// `count` random states (seeded), a wrench on every other one.
pub fn states(robot: &Robot, count: usize) -> Vec<State> {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    let mut rng = Rng::new(0xF32F32);
    let single = |v: Vec<f64>| v.into_iter().map(|x| x as f32).collect::<Vec<f32>>();
    (0..count)
        .map(|k| {
            let (q, qd, qdd) = symdyn_test_support::random_state(&mut rng, &ranges);
            let w = rng.vec(6, -20.0, 20.0);
            let w = if k % 2 == 0 {
                [w[0], w[1], w[2], w[3], w[4], w[5]].map(|x| x as f32)
            } else {
                [0.0; 6]
            };
            (single(q), single(qd), single(qdd), w)
        })
        .collect()
}

/// The largest absolute element.
pub fn norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// `|a - b| / scale` and `|a - b| / |b|` (largest elements).
pub fn error(a: &[f64], b: &[f64], scale: f64) -> (f64, f64) {
    assert_eq!(a.len(), b.len());
    let d = a.iter().zip(b).fold(0.0, |m: f64, (x, y)| m.max((x - y).abs()));
    (d / scale, d / norm(b).max(f64::MIN_POSITIVE))
}

/// The reference values and scales of one state.
pub struct Reference {
    /// The generic recursion's outputs.
    pub pose: Vec<f64>,
    /// `J`, rows.
    pub jacobian: Vec<f64>,
    /// `J qd`.
    pub velocity: Vec<f64>,
    /// `Jdot qd`.
    pub jdot_qdot: Vec<f64>,
    /// Torques.
    pub tau: Vec<f64>,
    /// `M`, rows.
    pub mass_matrix: Vec<f64>,
    /// The scales, in the order of the fields above.
    pub scales: [f64; 6],
}

/// The generic recursion at `state` (its `f32` values, exactly), and the scales.
pub fn reference(model: &Model<f64>, state: &State) -> Reference {
    let double = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
    let (q, qd, qdd) = (double(&state.0), double(&state.1), double(&state.2));
    let w = state.3.map(f64::from);
    let u = unified::unified(model, &q, &qd, &qdd, Some(&Wrench::from_array(w)));
    let zero = vec![0.0; q.len()];
    let rest = unified::unified(model, &q, &zero, &zero, None).tau;
    let jacobian = u.jacobian.rows().concat();
    let mass_matrix = u.mass_matrix.concat();
    let (j, m) = (norm(&jacobian).max(1.0), norm(&mass_matrix));
    let one = |v: &[f64]| v.iter().map(|x| x.abs()).sum::<f64>();
    let position = u.pose.position.to_array().to_vec();
    let scales = [
        norm(&position).max(j),
        j,
        j * one(&qd),
        j * one(&qd).powi(2),
        m * (one(&qdd) + one(&qd).powi(2)) + norm(&rest) + j * one(&w) + norm(&u.tau),
        m,
    ];
    Reference {
        pose: [u.pose.rotation.rows().concat(), position].concat(),
        jacobian,
        velocity: u.velocity.to_vec(),
        jdot_qdot: u.jdot_qdot.to_vec(),
        tau: u.tau.clone(),
        mass_matrix,
        scales,
    }
}

/// The rows of an nalgebra matrix of `f32`, in `f64`.
pub fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f32, R, C>) -> Vec<f64> {
    (0..R).flat_map(|r| (0..C).map(move |c| f64::from(m[(r, c)]))).collect()
}

/// The operations of one `OpCounts` (every kind counted once).
#[macro_export]
macro_rules! ops {
    ($c:expr) => {{
        let c = $c;
        c.mul + c.add + c.neg + c.div + c.sqrt + c.trig
    }};
}

/// The rows of errors of the `f32` module `$m` against `$model` on `$states`.
#[macro_export]
macro_rules! measure {
    ($m:path, $model:expr, $states:expr) => {{
        use $m as g;
        let names = [
            "forward_kinematics",
            "jacobian",
            "tip_velocity",
            "jdot_qdot",
            "inverse_dynamics",
            "mass_matrix",
            "unified",
        ];
        let ops = [
            $crate::ops!(g::FORWARD_KINEMATICS_COUNTS),
            $crate::ops!(g::JACOBIAN_COUNTS),
            $crate::ops!(g::TIP_VELOCITY_COUNTS),
            $crate::ops!(g::JDOT_QDOT_COUNTS),
            $crate::ops!(g::INVERSE_DYNAMICS_COUNTS),
            $crate::ops!(g::MASS_MATRIX_COUNTS),
            $crate::ops!(g::UNIFIED_COUNTS),
        ];
        let mut rows: Vec<accuracy::Row> = names
            .iter()
            .zip(ops)
            .map(|(&function, ops)| accuracy::Row {
                function,
                ops,
                errors: Vec::new(),
                output_relative: Vec::new(),
            })
            .collect();
        for state in $states.iter() {
            let r = accuracy::reference($model, state);
            let q: [f32; g::DOF] = state.0.clone().try_into().unwrap();
            let qd: [f32; g::DOF] = state.1.clone().try_into().unwrap();
            let qdd: [f32; g::DOF] = state.2.clone().try_into().unwrap();
            let w = state.3;
            let vector = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
            let pose = g::forward_kinematics(&q);
            let pose = [accuracy::rows(&pose.rotation), vector(pose.position.as_slice())].concat();
            let all = g::unified(&q, &qd, &qdd, &w);
            let got = [
                pose,
                accuracy::rows(&g::jacobian(&q)),
                vector(g::tip_velocity(&q, &qd).as_slice()),
                vector(g::jdot_qdot(&q, &qd).as_slice()),
                vector(g::inverse_dynamics(&q, &qd, &qdd, &w).as_slice()),
                accuracy::rows(&g::mass_matrix(&q)),
            ];
            let unified = [
                [accuracy::rows(&all.pose.rotation), vector(all.pose.position.as_slice())].concat(),
                accuracy::rows(&all.jacobian),
                vector(all.velocity.as_slice()),
                vector(all.jdot_qdot.as_slice()),
                vector(all.tau.as_slice()),
                accuracy::rows(&all.mass_matrix),
            ];
            let want = [&r.pose, &r.jacobian, &r.velocity, &r.jdot_qdot, &r.tau, &r.mass_matrix];
            let (mut worst, mut worst_relative) = (0.0f64, 0.0f64);
            for k in 0..6 {
                let (e, relative) = accuracy::error(&got[k], want[k], r.scales[k]);
                rows[k].errors.push(e);
                rows[k].output_relative.push(relative);
                let (e, relative) = accuracy::error(&unified[k], want[k], r.scales[k]);
                worst = worst.max(e);
                worst_relative = worst_relative.max(relative);
            }
            rows[6].errors.push(worst);
            rows[6].output_relative.push(worst_relative);
        }
        rows
    }};
}

/// The robots of the table: (label, file, tip).
pub const ROBOTS: [(&str, &str, Option<&str>); 6] = [
    ("PUMA 560", "robots/puma560.yaml", None),
    ("Stanford arm", "robots/stanford.yaml", None),
    ("Panda (YAML)", "robots/panda.yaml", None),
    ("UR5 (URDF)", "robots/urdf/ur5.urdf", None),
    ("Panda (URDF)", "robots/urdf/panda.urdf", Some("panda_link8")),
    ("xArm7 (URDF)", "robots/urdf/xarm7.urdf", None),
];

/// Every robot's rows, in the order of [`ROBOTS`], on `count` states each.
pub fn all(count: usize) -> Vec<(&'static str, Vec<Row>)> {
    use crate::accuracy;
    ROBOTS
        .iter()
        .map(|&(label, file, tip)| {
            let robot = load(file, tip);
            let model = model(&robot);
            let states = states(&robot, count);
            let rows = match file {
                "robots/puma560.yaml" => measure!(symdyn_generated::f32::puma560, &model, states),
                "robots/stanford.yaml" => measure!(symdyn_generated::f32::stanford, &model, states),
                "robots/panda.yaml" => measure!(symdyn_generated::f32::panda, &model, states),
                "robots/urdf/ur5.urdf" => measure!(symdyn_generated::urdf_ur5_f32::ur5, &model, states),
                "robots/urdf/panda.urdf" => measure!(symdyn_generated::urdf_panda_f32::panda, &model, states),
                "robots/urdf/xarm7.urdf" => measure!(symdyn_generated::urdf_xarm7_f32::UF_ROBOT, &model, states),
                other => unreachable!("{other}"),
            };
            (label, rows)
        })
        .collect()
}
