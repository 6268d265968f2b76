//! The generated control cycle `rac_with_damping` equals the generic cycle
//! `symdyn::control::rac::cycle` (in the file's own frames) for every robot in
//! robots/, in the folded, runtime and general modules and in the thesis's
//! frames, on 1,000 random states and targets plus the zero state (singular
//! for most arms, so the damped solve is exercised) and a near-singular one.

use nalgebra::{Matrix3, Vector3, Vector6};
use symdyn::control::Task;
use symdyn::control::rac::{Gains, Target, cycle};
use symdyn::control::solve::Damping;
use symdyn::recursions::{Mat3, Model, Vec3, Wrench, kinematics::kinematics};
use symdyn::{FramedRobot, JointKind, Robot};
use symdyn_generated::{folded, general, runtime, thesis};
use symdyn_test_support::{Rng, assert_close, joint_range, robot_files, rot_rpy, workspace_root};

fn load(path: &std::path::Path) -> Robot {
    symdyn::load(path).unwrap_or_else(|e| panic!("{e}"))
}

/// The solve amplifies the rounding differences of J and the right-hand side
/// by J's condition number; away from singularities that stays below 1e3 here.
const REL: f64 = 1e-8;
const FLOOR: f64 = 1e-8;
const RANDOM_STATES: usize = 1000;

/// One test case: state, tip wrench, target (rows of the rotation), gains.
struct Case {
    q: Vec<f64>,
    qd: Vec<f64>,
    wrench: [f64; 6],
    target: Target<f64>,
    gains: Gains<f64>,
}

fn six(rng: &mut Rng, lo: f64, hi: f64) -> [f64; 6] {
    let v = rng.vec(6, lo, hi);
    std::array::from_fn(|k| v[k])
}

/// A target near the tool's pose at `q`: up to 0.1 m and about 0.5 rad off,
/// random velocity and acceleration, random positive gains.
fn case(rng: &mut Rng, model: &Model<f64>, q: Vec<f64>, qd: Vec<f64>, wrench: [f64; 6]) -> Case {
    let tool = kinematics(model, &q).tool;
    let offset = rot_rpy(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    let target = Target {
        position: tool.position + Vec3::new(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)),
        rotation: Mat3::from_rows(offset).mul_mat(&tool.rotation),
        velocity: six(rng, -1.0, 1.0),
        acceleration: six(rng, -5.0, 5.0),
    };
    let gains = Gains {
        k1: six(rng, 5.0, 40.0),
        k2: six(rng, 20.0, 400.0),
    };
    Case {
        q,
        qd,
        wrench,
        target,
        gains,
    }
}

fn cases(robot: &Robot, model: &Model<f64>) -> Vec<Case> {
    let n = robot.dof();
    let mut rng = Rng::new(0x05EE_D0AC);
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    let mut out = vec![case(&mut rng, model, vec![0.0; n], vec![0.0; n], [0.0; 6])];
    let tiny = rng.vec(n, -1e-7, 1e-7);
    let qd = rng.vec(n, -1.0, 1.0);
    out.push(case(&mut rng, model, tiny, qd, [1.0, -2.0, 3.0, 0.1, -0.2, 0.3]));
    for k in 0..RANDOM_STATES {
        let (q, qd, _) = symdyn_test_support::random_state(&mut rng, &ranges);
        let wrench = if k % 2 == 0 {
            six(&mut rng, -20.0, 20.0)
        } else {
            [0.0; 6]
        };
        out.push(case(&mut rng, model, q, qd, wrench));
    }
    out
}

/// Compares one generated module (`$m`, with optional trailing `params`) with the generic cycle.
macro_rules! check_rac {
    ($m:path, $model:expr, $robot:expr, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let model: &Model<f64> = $model;
        let robot: &Robot = $robot;
        let task = Task::of_robot(robot).expect("every robot in robots/ has a task");
        let damping = Damping::DEFAULT;
        let mut damped = 0;
        for (k, c) in cases(robot, model).iter().enumerate() {
            let what = |f: &str| format!("{} case {k}: {f}", $label);
            let want = cycle(model, &task, &damping, &c.q, &c.qd, &Wrench::from_array(c.wrench), &c.target, &c.gains)
                .expect("a supported size");
            let qa: [f64; g::DOF] = c.q.clone().try_into().unwrap();
            let qda: [f64; g::DOF] = c.qd.clone().try_into().unwrap();
            let t = &c.target;
            let target = g::Target {
                position: Vector3::from(t.position.to_array()),
                rotation: Matrix3::from_fn(|r, col| t.rotation.rows()[r][col]),
                velocity: Vector6::from(t.velocity),
                acceleration: Vector6::from(t.acceleration),
            };
            let gains = g::Gains { k1: c.gains.k1, k2: c.gains.k2 };
            let got = g::rac_with_damping(&qa, &qda, &c.wrench, &target, &gains, &g::Damping { w0: damping.w0, k0: damping.k0 } $(, $params)?);
            assert_close(got.error.as_slice(), &want.error, REL, FLOOR, &what("error"));
            assert_close(got.acceleration.as_slice(), &want.acceleration, REL, FLOOR, &what("acceleration"));
            assert_close(&[got.manipulability], &[want.manipulability], REL, 1e-12, &what("manipulability"));
            assert_close(&[got.damping], &[want.damping], 1e-6, 1e-12, &what("damping"));
            assert_close(got.qdd.as_slice(), &want.qdd, REL, FLOOR, &what("qdd"));
            assert_close(got.tau.as_slice(), &want.tau, REL, FLOOR, &what("tau"));
            // The default damping is what `rac` uses.
            let short = g::rac(&qa, &qda, &c.wrench, &target, &gains $(, $params)?);
            assert_eq!(short, got, "{}", what("rac against rac_with_damping(.., DEFAULT)"));
            damped += usize::from(want.damping > 0.0);
        }
        damped
    }};
}

fn numeric(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

macro_rules! robot_tests {
    ($($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                let path = workspace_root().join(concat!("robots/", stringify!($name), ".yaml"));
                let robot = load(&path);
                let model = numeric(&robot);
                let damped = check_rac!(folded::$name, &model, &robot, concat!(stringify!($name), " folded"));
                check_rac!(thesis::$name, &model, &robot, concat!(stringify!($name), " thesis frames"));
                let params = runtime::$name::Params::default();
                check_rac!(runtime::$name, &model, &robot, concat!(stringify!($name), " runtime"), &params);
                let (_, values): (Vec<String>, Vec<f64>) =
                    symdyn::runtime_parameters(&robot, symdyn::ParamMode::General).into_iter().unzip();
                let params = general::$name::Params::from_array(values.try_into().unwrap());
                check_rac!(general::$name, &model, &robot, concat!(stringify!($name), " general"), &params);
                eprintln!("{}: {damped} of {} cases took the damped solve", stringify!($name), RANDOM_STATES + 2);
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
