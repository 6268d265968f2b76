//! Every generated function (crate `symdyn-generated`, written by its build.rs)
//! equals the generic f64 recursion (in the file's own frames), for every robot
//! in robots/, both parameter modes with the optimal frames and the thesis's
//! frame choice, on 1,000 random states plus the zero state and a
//! near-singular state, with and without a tip wrench: 1e-10 relative, 1e-9
//! absolute floor; and the code generated from the URDF files of robots/urdf/.

use symdyn::recursions::{Model, Wrench, unified};
use symdyn::{FramedRobot, JointKind, Robot};
use symdyn_generated::{fma, fma_always, folded, runtime, thesis, unfused};
use symdyn_test_support::{Rng, assert_close, joint_range, robot_files, workspace_root};

fn load(path: &std::path::Path) -> Robot {
    symdyn::load(path).unwrap_or_else(|e| panic!("{e}"))
}

/// The generic recursion in the file's own frames.
fn numeric(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

fn random_state(rng: &mut Rng, robot: &Robot) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    symdyn_test_support::random_state(rng, &ranges)
}

const REL: f64 = 1e-10;
const FLOOR: f64 = 1e-9;
const RANDOM_STATES: usize = 1000;

/// The states: random ones, q = qd = qdd = 0, and one within 1e-7 of q = 0
/// (a singular configuration of most arms here).
/// q, qd, qdd and the tip wrench.
type TestState = (Vec<f64>, Vec<f64>, Vec<f64>, [f64; 6]);

fn states(robot: &Robot) -> Vec<TestState> {
    let n = robot.dof();
    let mut rng = Rng::new(0xC0FFEE);
    let mut out = vec![(vec![0.0; n], vec![0.0; n], vec![0.0; n], [0.0; 6])];
    let tiny = rng.vec(n, -1e-7, 1e-7);
    out.push((
        tiny,
        rng.vec(n, -1.0, 1.0),
        rng.vec(n, -1.0, 1.0),
        [1.0, -2.0, 3.0, 0.1, -0.2, 0.3],
    ));
    for k in 0..RANDOM_STATES {
        let (q, qd, qdd) = random_state(&mut rng, robot);
        let w = if k % 2 == 0 {
            let w = rng.vec(6, -20.0, 20.0);
            [w[0], w[1], w[2], w[3], w[4], w[5]]
        } else {
            [0.0; 6]
        };
        out.push((q, qd, qdd, w));
    }
    out
}

fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<f64> {
    (0..R).flat_map(|r| (0..C).map(move |c| m[(r, c)])).collect()
}

/// Compares one generated module (`$m`, with optional trailing `params`) with the generic recursion.
macro_rules! check_module {
    ($m:path, $model:expr, $robot:expr, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let model: &Model<f64> = $model;
        for (k, (q, qd, qdd, w)) in states($robot).into_iter().enumerate() {
            let what = |f: &str| format!("{} state {k}: {f}", $label);
            let qa: [f64; g::DOF] = q.clone().try_into().unwrap();
            let qda: [f64; g::DOF] = qd.clone().try_into().unwrap();
            let qdda: [f64; g::DOF] = qdd.clone().try_into().unwrap();
            let wrench = Wrench::from_array(w);
            let u = unified::unified(model, &q, &qd, &qdd, Some(&wrench));
            let pose = g::forward_kinematics(&qa $(, $params)?);
            let want_pose = [u.pose.rotation.rows().concat(), u.pose.position.to_array().to_vec()].concat();
            let got_pose = [rows(&pose.rotation), pose.position.iter().copied().collect()].concat();
            assert_close(&got_pose, &want_pose, REL, FLOOR, &what("forward_kinematics"));
            let want_j = u.jacobian.rows().concat();
            assert_close(&rows(&g::jacobian(&qa $(, $params)?)), &want_j, REL, FLOOR, &what("jacobian"));
            let v: Vec<f64> = g::tip_velocity(&qa, &qda $(, $params)?).iter().copied().collect();
            assert_close(&v, &u.velocity, REL, FLOOR, &what("tip_velocity"));
            let a: Vec<f64> = g::jdot_qdot(&qa, &qda $(, $params)?).iter().copied().collect();
            assert_close(&a, &u.jdot_qdot, REL, FLOOR, &what("jdot_qdot"));
            let tau: Vec<f64> = g::inverse_dynamics(&qa, &qda, &qdda, &w $(, $params)?).iter().copied().collect();
            assert_close(&tau, &u.tau, REL, FLOOR, &what("inverse_dynamics"));
            let free = unified::unified(model, &q, &qd, &qdd, None);
            let tau: Vec<f64> =
                g::inverse_dynamics_without_wrench(&qa, &qda, &qdda $(, $params)?).iter().copied().collect();
            assert_close(&tau, &free.tau, REL, FLOOR, &what("inverse_dynamics_without_wrench"));
            let m = rows(&g::mass_matrix(&qa $(, $params)?));
            assert_close(&m, &u.mass_matrix.concat(), REL, FLOOR, &what("mass_matrix"));
            let all = g::unified(&qa, &qda, &qdda, &w $(, $params)?);
            let got = [
                rows(&all.pose.rotation),
                all.pose.position.iter().copied().collect(),
                rows(&all.jacobian),
                all.velocity.iter().copied().collect(),
                all.jdot_qdot.iter().copied().collect(),
                all.tau.iter().copied().collect(),
                rows(&all.mass_matrix),
            ]
            .concat();
            let want = [want_pose, want_j, u.velocity.to_vec(), u.jdot_qdot.to_vec(), u.tau.clone(), u.mass_matrix.concat()].concat();
            assert_close(&got, &want, REL, FLOOR, &what("unified"));
        }
    }};
}

/// The identification regressor of one generated module (`$m`, with optional
/// trailing `params`): `regressor * base_parameter_values()` equals the
/// generic inverse dynamics without a tip wrench (gravity and friction
/// included) on the same states, `BASE_PARAMETERS` names every column, and
/// the counts constants describe the functions.
macro_rules! check_regressor {
    ($m:path, $model:expr, $robot:expr, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let model: &Model<f64> = $model;
        let values = g::base_parameter_values($($params)?);
        assert_eq!(values.len(), g::BASE_PARAMETERS.len(), "{}", $label);
        assert!(g::REGRESSOR_COUNTS.div == 0 && g::BASE_PARAMETER_VALUES_COUNTS.div == 0, "{}", $label);
        for (name, terms) in g::BASE_PARAMETERS {
            assert!(!terms.is_empty() && terms.iter().all(|(_, c)| c.is_finite()), "{}: {name}", $label);
        }
        for (k, (q, qd, qdd, _)) in states($robot).into_iter().enumerate() {
            let what = format!("{} state {k}: regressor * base_parameter_values", $label);
            let qa: [f64; g::DOF] = q.clone().try_into().unwrap();
            let qda: [f64; g::DOF] = qd.clone().try_into().unwrap();
            let qdda: [f64; g::DOF] = qdd.clone().try_into().unwrap();
            let want = unified::unified(model, &q, &qd, &qdd, None).tau;
            let y = g::regressor(&qa, &qda, &qdda $(, $params)?);
            let tau: Vec<f64> = (y * values).iter().copied().collect();
            assert_close(&tau, &want, REL, FLOOR, &what);
        }
    }};
}

macro_rules! robot_tests {
    ($($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                let path = workspace_root().join(concat!("robots/", stringify!($name), ".yaml"));
                let robot = load(&path);
                let model = numeric(&robot);
                check_module!(folded::$name, &model, &robot, concat!(stringify!($name), " folded"));
                check_module!(thesis::$name, &model, &robot, concat!(stringify!($name), " thesis frames"));
                let params = runtime::$name::Params::default();
                check_module!(runtime::$name, &model, &robot, concat!(stringify!($name), " runtime"), &params);
                check_regressor!(folded::$name, &model, &robot, concat!(stringify!($name), " folded"));
                check_regressor!(thesis::$name, &model, &robot, concat!(stringify!($name), " thesis frames"));
                check_regressor!(runtime::$name, &model, &robot, concat!(stringify!($name), " runtime"), &params);
            }
        )*

        /// The list above covers every robot in robots/.
        #[test]
        fn every_robot_is_checked() {
            let listed = [$(stringify!($name)),*];
            for file in robot_files() {
                let stem = file.file_stem().unwrap().to_string_lossy().into_owned();
                assert!(listed.contains(&stem.as_str()), "add {stem} to robot_tests! in {}", file!());
            }
        }
    };
}

robot_tests!(
    ch4_master_cartesian_1,
    ch4_master_cartesian_2,
    ch4_master_homogeneous,
    ch4_master_opposite,
    ch4_operator,
    operator2,
    panda,
    planar2,
    planar2_ch5_master,
    planar2_ch5_slave,
    planar2_virtual,
    planar3,
    planar3_bent,
    puma560,
    scara,
    slider1,
    slider1_ch6,
    stanford
);

/// The code generated from the URDF files of robots/urdf/ (build.rs: the
/// UR5 and the xArm7 with their default tips, the Panda with tip
/// panda_link8) equals the generic recursion on the robot read from the same
/// file.
#[test]
fn urdf_arms() {
    for (file, tip) in [
        ("robots/urdf/ur5.urdf", None),
        ("robots/urdf/panda.urdf", Some("panda_link8")),
        ("robots/urdf/xarm7.urdf", None),
    ] {
        let robot = Robot::from_file(workspace_root().join(file), tip).unwrap_or_else(|e| panic!("{e}"));
        let model = numeric(&robot);
        if file.contains("ur5") {
            check_module!(symdyn_generated::urdf_ur5::ur5, &model, &robot, "ur5.urdf folded");
            check_regressor!(symdyn_generated::urdf_ur5::ur5, &model, &robot, "ur5.urdf folded");
            let params = symdyn_generated::urdf_ur5_runtime::ur5::Params::default();
            check_regressor!(
                symdyn_generated::urdf_ur5_runtime::ur5,
                &model,
                &robot,
                "ur5.urdf runtime",
                &params
            );
            check_module!(
                symdyn_generated::urdf_ur5_runtime::ur5,
                &model,
                &robot,
                "ur5.urdf runtime",
                &params
            );
        } else if file.contains("panda") {
            check_module!(symdyn_generated::urdf_panda::panda, &model, &robot, "panda.urdf folded");
            check_regressor!(symdyn_generated::urdf_panda::panda, &model, &robot, "panda.urdf folded");
            let params = symdyn_generated::urdf_panda_runtime::panda::Params::default();
            check_regressor!(
                symdyn_generated::urdf_panda_runtime::panda,
                &model,
                &robot,
                "panda.urdf runtime",
                &params
            );
            check_module!(
                symdyn_generated::urdf_panda_runtime::panda,
                &model,
                &robot,
                "panda.urdf runtime",
                &params
            );
        } else {
            // The file names its robot `UF_ROBOT`, and so its module.
            check_module!(
                symdyn_generated::urdf_xarm7::UF_ROBOT,
                &model,
                &robot,
                "xarm7.urdf folded"
            );
            check_regressor!(
                symdyn_generated::urdf_xarm7::UF_ROBOT,
                &model,
                &robot,
                "xarm7.urdf folded"
            );
            let params = symdyn_generated::urdf_xarm7_runtime::UF_ROBOT::Params::default();
            check_regressor!(
                symdyn_generated::urdf_xarm7_runtime::UF_ROBOT,
                &model,
                &robot,
                "xarm7.urdf runtime",
                &params
            );
            check_module!(
                symdyn_generated::urdf_xarm7_runtime::UF_ROBOT,
                &model,
                &robot,
                "xarm7.urdf runtime",
                &params
            );
        }
    }
}

/// Fused multiply-add (issue 16): the modules built with `Builder::fma`
/// (`fma`: fused where the target has FMA, so on a baseline build the
/// unfused fallback; `fma_always`: the fused code on every target, each
/// `mul_add` a library call without hardware FMA; `unfused`, built with
/// `fma(false)`, the unfused code on every target) against the generic
/// recursion at the same tolerance as every other variant (1e-10 of the
/// largest value, 1e-9 floor): fusing changes roundings only, each `mul_add`
/// rounding once where `a * b + c` rounds twice, about 1e-16 relative per
/// operation.
#[test]
fn fused_multiply_add_matches_the_generic_recursion() {
    for name in ["puma560", "stanford"] {
        let robot = load(&workspace_root().join(format!("robots/{name}.yaml")));
        let model = numeric(&robot);
        match name {
            "puma560" => {
                check_module!(fma::puma560, &model, &robot, "puma560 fma");
                check_module!(fma_always::puma560, &model, &robot, "puma560 fma_always");
                check_module!(unfused::puma560, &model, &robot, "puma560 unfused");
            }
            _ => {
                check_module!(fma::stanford, &model, &robot, "stanford fma");
                check_module!(fma_always::stanford, &model, &robot, "stanford fma_always");
                check_module!(unfused::stanford, &model, &robot, "stanford unfused");
            }
        }
    }
}

/// The fused code really is different code: on the PUMA 560's random
/// states its torques differ from the unfused ones in the last bits (by
/// rounding only: within 1e-13 of the largest torque), and not on every
/// state identically (which would mean the fused body was never run).
#[test]
fn fused_torques_differ_from_unfused_by_rounding_only() {
    let robot = load(&workspace_root().join("robots/puma560.yaml"));
    let (mut differing, mut largest) = (0usize, 0.0f64);
    for (q, qd, qdd, w) in states(&robot) {
        let (q, qd, qdd): ([f64; 6], [f64; 6], [f64; 6]) =
            (q.try_into().unwrap(), qd.try_into().unwrap(), qdd.try_into().unwrap());
        let fused = fma_always::puma560::inverse_dynamics(&q, &qd, &qdd, &w);
        let plain = unfused::puma560::inverse_dynamics(&q, &qd, &qdd, &w);
        let scale = plain.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        let diff = (fused - plain).iter().fold(0.0f64, |m, x| m.max(x.abs())) / scale;
        largest = largest.max(diff);
        differing += usize::from(fused != plain);
    }
    assert!(largest <= 1e-13, "fused vs unfused: {largest:e} of the largest torque");
    assert!(
        differing > RANDOM_STATES / 2,
        "only {differing} states differ: is the fused code run?"
    );
}

/// A payload on the last link (mass, centre of mass and inertia changed) and a
/// tilted gravity, applied to `Params` by field name and to the robot itself.
fn with_payload(robot: &Robot, names: &[&str], values: &mut [f64]) -> Robot {
    let mut changed = robot.clone();
    let last = robot.joints.last().unwrap().name.clone();
    let link = &mut changed.joints.last_mut().unwrap().link;
    const AXES: [&str; 3] = ["x", "y", "z"];
    const TENSOR: [(&str, usize, usize); 6] = [
        ("xx", 0, 0),
        ("yy", 1, 1),
        ("zz", 2, 2),
        ("xy", 0, 1),
        ("xz", 0, 2),
        ("yz", 1, 2),
    ];
    for (name, value) in names.iter().zip(values.iter_mut()) {
        if *name == format!("{last}_mass") {
            *value += 0.75;
            link.mass = *value;
        }
        for (k, axis) in AXES.iter().enumerate() {
            if *name == format!("{last}_com_{axis}") {
                *value += 0.03;
                link.com[k] = *value;
            }
            if *name == format!("gravity_{axis}") {
                *value += [1.5, -0.5, 0.25][k];
                changed.gravity[k] = *value;
            }
        }
        for (t, r, c) in TENSOR {
            if *name == format!("{last}_inertia_{t}") {
                // Scaling the whole tensor keeps it positive definite.
                *value *= 1.4;
                link.inertia[r][c] = *value;
                link.inertia[c][r] = *value;
            }
        }
    }
    assert_ne!(&changed, robot, "the payload changed nothing");
    changed
}

macro_rules! payload_tests {
    ($($name:ident),* $(,)?) => {
        /// Runtime parameters really are runtime: changed `Params` give the
        /// generic recursion's results for the changed robot.
        #[test]
        fn runtime_params_follow_a_payload_and_tilted_gravity() {
            $(
                let path = workspace_root().join(concat!("robots/", stringify!($name), ".yaml"));
                let robot = load(&path);
                let mut values = runtime::$name::Params::default().to_array();
                let changed = with_payload(&robot, &runtime::$name::Params::NAMES, &mut values);
                let params = runtime::$name::Params::from_array(values);
                let model = numeric(&changed);
                check_module!(runtime::$name, &model, &changed, concat!(stringify!($name), " runtime with payload"), &params);
            )*
        }
    };
}

payload_tests!(
    ch4_master_cartesian_1,
    ch4_master_cartesian_2,
    ch4_master_homogeneous,
    ch4_master_opposite,
    ch4_operator,
    operator2,
    panda,
    planar2,
    planar2_ch5_master,
    planar2_ch5_slave,
    planar2_virtual,
    planar3,
    planar3_bent,
    puma560,
    scara,
    slider1,
    slider1_ch6,
    stanford
);

/// A robot of the same joint structure with random values: twists, lengths,
/// inertials, gravity and friction (the joint-variable offsets, which general
/// mode folds, are kept).
fn random_like(robot: &Robot, rng: &mut Rng) -> Robot {
    let mut r = robot.clone();
    for j in &mut r.joints {
        j.a = rng.uniform(-0.5, 0.5);
        j.alpha = symdyn::Angle::from_radians(rng.uniform(-3.0, 3.0));
        match j.kind {
            symdyn::JointKind::Revolute => j.d = rng.uniform(-0.5, 0.5),
            symdyn::JointKind::Prismatic => j.theta = symdyn::Angle::from_radians(rng.uniform(-3.0, 3.0)),
        }
        j.viscous = rng.uniform(0.0, 1.0);
        j.link.mass = rng.uniform(0.1, 3.0);
        j.link.com = [rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)];
        let (a, b, c) = (rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1));
        let (x, y, z) = (
            rng.uniform(-0.005, 0.005),
            rng.uniform(-0.005, 0.005),
            rng.uniform(-0.005, 0.005),
        );
        j.link.inertia = [[a + b, x, y], [x, b + c, z], [y, z, a + c]];
    }
    r.gravity = [rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-10.0, -8.0)];
    r
}

macro_rules! general_tests {
    ($($name:ident),* $(,)?) => {
        /// General-mode code (every constant a parameter, no zero knowledge)
        /// equals the generic recursion on robots of the same structure with
        /// random values, passed as `Params`.
        #[test]
        fn general_mode_equals_the_generic_recursion_on_random_values() {
            use symdyn_generated::general;
            let mut rng = Rng::new(77);
            $(
                let path = workspace_root().join(concat!("robots/", stringify!($name), ".yaml"));
                let robot = load(&path);
                for _ in 0..5 {
                    let other = random_like(&robot, &mut rng);
                    let (names, values): (Vec<String>, Vec<f64>) =
                        symdyn::runtime_parameters(&other, symdyn::ParamMode::General).into_iter().unzip();
                    assert_eq!(names, general::$name::Params::NAMES);
                    let params = general::$name::Params::from_array(values.try_into().unwrap());
                    let model = numeric(&other);
                    check_module!(general::$name, &model, &other, concat!(stringify!($name), " general"), &params);
                }
            )*
        }
    };
}

general_tests!(
    ch4_master_cartesian_1,
    ch4_master_cartesian_2,
    ch4_master_homogeneous,
    ch4_master_opposite,
    ch4_operator,
    operator2,
    panda,
    planar2,
    planar2_ch5_master,
    planar2_ch5_slave,
    planar2_virtual,
    planar3,
    planar3_bent,
    puma560,
    scara,
    slider1,
    slider1_ch6,
    stanford
);
