//! The generated control cycle closes the loop (issue: resolved acceleration
//! control, "what must be shown"): the PUMA 560 and the 7-DOF panda under
//! their generated `rac`, the arm simulated by the generic forward dynamics
//! with RK4 at 0.1 ms (the controller evaluated at every RK4 stage: the
//! continuous-time loop), starting 5 cm and 10 degrees off a smooth
//! Cartesian trajectory.
//!
//! - Exact model: the error obeys `e'' + K1 e' + K2 e = 0`; the measured
//!   position error equals that system's analytic solution to the
//!   integration error's level (estimated by the same run at 0.2 ms), the
//!   orientation error to first order (its second-order terms are a few
//!   thousandths of a radian here).
//! - Every inertial parameter off by +-10 % (random signs): bounded error.
//! - Through the PUMA's wrist singularity (q5 crossing 0): the
//!   singularity-robust inverse keeps accelerations and torques bounded;
//!   the plain solve does not.
//!
//! The numbers: `cargo test --release --test rac_closed_loop -- --nocapture`.

use nalgebra::{Matrix3, Vector3, Vector6};
use symdyn::control::integrate::{Control, Sample, closed_loop};
use symdyn::control::rac::orientation_error;
use symdyn::recursions::jacobian::{Jacobian, Rates};
use symdyn::recursions::kinematics::kinematics;
use symdyn::recursions::{Mat3, Model, Vec3};
use symdyn::{FramedRobot, Robot};
use symdyn_generated::{folded, runtime};
use symdyn_test_support::{Rng, workspace_root};

const H: f64 = 1e-4;
const DURATION: f64 = 2.0;
/// K1 = 2 omega, K2 = omega^2 on every component: critically damped at 10 rad/s.
const OMEGA: f64 = 10.0;

fn robot(name: &str) -> Robot {
    symdyn::load(workspace_root().join(format!("robots/{name}.yaml"))).unwrap_or_else(|e| panic!("{e}"))
}

fn plant(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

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

/// The desired motion at `t`: position, rotation, velocity, acceleration.
#[derive(Clone, Copy)]
struct Desired {
    position: Vec3<f64>,
    rotation: Mat3<f64>,
    velocity: [f64; 6],
    acceleration: [f64; 6],
}

/// A smooth Cartesian trajectory through `start` (the pose the error is
/// measured from): the position on a 5 cm Lissajous figure, the orientation
/// turning back and forth by 0.2 rad about a fixed axis.
fn trajectory(start_position: Vec3<f64>, start_rotation: Mat3<f64>) -> impl Fn(f64) -> Desired {
    let axis = {
        let v = [0.3, -0.5, 0.8];
        let n: f64 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        v.map(|x| x / n.sqrt())
    };
    let (a, w) = (0.05, 2.0);
    move |t: f64| {
        let (s, c) = (w * t).sin_cos();
        let (s2, c2) = (2.0 * w * t).sin_cos();
        let position = start_position + Vec3::new(a * s, a * (1.0 - c), 0.5 * a * s2);
        let v = [a * w * c, a * w * s, a * w * c2];
        let acc = [-a * w * w * s, a * w * w * c, -2.0 * a * w * w * s2];
        let (theta, theta_d, theta_dd) = (0.2 * s, 0.2 * w * c, -0.2 * w * w * s);
        Desired {
            position,
            rotation: axis_angle(axis, theta).mul_mat(&start_rotation),
            velocity: [
                v[0],
                v[1],
                v[2],
                axis[0] * theta_d,
                axis[1] * theta_d,
                axis[2] * theta_d,
            ],
            acceleration: [
                acc[0],
                acc[1],
                acc[2],
                axis[0] * theta_dd,
                axis[1] * theta_dd,
                axis[2] * theta_dd,
            ],
        }
    }
}

/// The error `[p_d - p; e_o]` of the arm at `q` from `d`.
fn error(model: &Model<f64>, q: &[f64], d: &Desired) -> [f64; 6] {
    let tool = kinematics(model, q).tool;
    let e_o = orientation_error(&d.rotation, &tool.rotation);
    let p = d.position - tool.position;
    [p.x, p.y, p.z, e_o.x, e_o.y, e_o.z]
}

/// The tool's velocity `J qd`.
fn tool_velocity(model: &Model<f64>, q: &[f64], qd: &[f64]) -> [f64; 6] {
    let kin = kinematics(model, q);
    Rates::new(&Jacobian::from_kinematics(model, &kin), qd).tip_velocity()
}

/// The solution of `e'' + 2 omega e' + omega^2 e = 0` from `(e0, ed0)`.
fn critically_damped(e0: f64, ed0: f64, t: f64) -> f64 {
    (e0 + (ed0 + OMEGA * e0) * t) * (-OMEGA * t).exp()
}

/// The generated module's target from a desired motion.
macro_rules! target {
    ($g:path, $d:expr) => {{
        use $g as g;
        let d: &Desired = $d;
        g::Target {
            position: Vector3::from(d.position.to_array()),
            rotation: Matrix3::from_fn(|r, c| d.rotation.rows()[r][c]),
            velocity: Vector6::from(d.velocity),
            acceleration: Vector6::from(d.acceleration),
        }
    }};
}

/// What one run shows.
struct Run {
    samples: Vec<Sample>,
    /// Per sample: the measured error.
    errors: Vec<[f64; 6]>,
}

/// The tip wrench the tool applies (known to the controller, as (8.2) assumes).
const WRENCH: [f64; 6] = [5.0, -3.0, 2.0, 0.1, 0.0, -0.2];

/// Runs the generated `rac` of module `$g` (with optional `params`) on the
/// plant `$model` from `$q0` at rest, tracking `$traj` with damping `$damping`.
macro_rules! run {
    ($g:path, $model:expr, $q0:expr, $traj:expr, $h:expr, $damping:expr $(, $params:expr)?) => {{
        use $g as g;
        let model: &Model<f64> = $model;
        let q0: &[f64] = $q0;
        let n = q0.len();
        let gains = g::Gains::critically_damped(OMEGA);
        let damping: g::Damping = $damping;
        let steps = (DURATION / $h).round() as usize;
        let mut controller = |t: f64, q: &[f64], qd: &[f64]| -> Vec<f64> {
            let d = $traj(t);
            let target = target!($g, &d);
            let (q, qd): ([f64; g::DOF], [f64; g::DOF]) = (q.try_into().unwrap(), qd.try_into().unwrap());
            g::rac_with_damping(&q, &qd, &WRENCH, &target, &gains, &damping $(, $params)?).tau.iter().copied().collect()
        };
        let samples = closed_loop(model, q0, &vec![0.0; n], $h, steps, Control::Continuous, &mut controller, &mut |_, _, _| WRENCH);
        let errors = samples.iter().map(|s| error(model, &s.q, &$traj(s.t))).collect();
        Run { samples, errors }
    }};
}

/// The largest difference of the measured error from the linear system's
/// analytic solution, (position components, orientation components).
fn deviation_from_linear(run: &Run, model: &Model<f64>, traj: &dyn Fn(f64) -> Desired) -> (f64, f64) {
    let e0 = run.errors[0];
    let v0 = tool_velocity(model, &run.samples[0].q, &run.samples[0].qd);
    let d0 = traj(0.0);
    let ed0: Vec<f64> = (0..6).map(|k| d0.velocity[k] - v0[k]).collect();
    let (mut position, mut orientation) = (0.0f64, 0.0f64);
    for (s, e) in run.samples.iter().zip(&run.errors) {
        for k in 0..6 {
            let diff = (e[k] - critically_damped(e0[k], ed0[k], s.t)).abs();
            if k < 3 {
                position = position.max(diff);
            } else {
                orientation = orientation.max(diff);
            }
        }
    }
    (position, orientation)
}

fn norm3(v: &[f64]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// A start 5 cm and 10 degrees off the trajectory: the arm at `q0`, the
/// trajectory's start that far from the arm's pose.
fn offset_trajectory(model: &Model<f64>, q0: &[f64]) -> impl Fn(f64) -> Desired {
    let tool = kinematics(model, q0).tool;
    let dir = [2.0, -1.0, 2.0].map(|x: f64| x / 3.0); // unit
    let start_position = tool.position + Vec3::new(0.05 * dir[0], 0.05 * dir[1], 0.05 * dir[2]);
    let axis = [1.0, 2.0, -2.0].map(|x: f64| x / 3.0);
    let start_rotation = axis_angle(axis, 10f64.to_radians()).mul_mat(&tool.rotation);
    trajectory(start_position, start_rotation)
}

macro_rules! exact_model_test {
    ($name:ident, $robot:ident, $q0:expr) => {
        #[test]
        fn $name() {
            let robot = robot(stringify!($robot));
            let model = plant(&robot);
            let q0: Vec<f64> = $q0.to_vec();
            let traj = offset_trajectory(&model, &q0);
            let e0 = error(&model, &q0, &traj(0.0));
            assert!((norm3(&e0[..3]) - 0.05).abs() < 1e-12, "5 cm off");
            assert!(
                (norm3(&e0[3..]) - 10f64.to_radians().sin()).abs() < 1e-12,
                "10 degrees off"
            );
            let fine = run!(
                folded::$robot,
                &model,
                &q0,
                &traj,
                H,
                folded::$robot::Damping::DEFAULT
            );
            assert_eq!(
                fine.samples.len(),
                (DURATION / H).round() as usize + 1,
                "the run completed"
            );
            let coarse = run!(
                folded::$robot,
                &model,
                &q0,
                &traj,
                2.0 * H,
                folded::$robot::Damping::DEFAULT
            );
            // The integration error of the fine run: the two runs' difference at common times / 15 (RK4).
            let integration = fine
                .errors
                .iter()
                .step_by(2)
                .zip(&coarse.errors)
                .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max))
                .fold(0.0, f64::max)
                / 15.0;
            let (position, orientation) = deviation_from_linear(&fine, &model, &traj);
            let least_w = fine
                .samples
                .iter()
                .map(|s| {
                    let q: [f64; folded::$robot::DOF] = s.q.clone().try_into().unwrap();
                    let d = traj(s.t);
                    let target = target!(folded::$robot, &d);
                    let qd: [f64; folded::$robot::DOF] = s.qd.clone().try_into().unwrap();
                    folded::$robot::rac(
                        &q,
                        &qd,
                        &WRENCH,
                        &target,
                        &folded::$robot::Gains::critically_damped(OMEGA),
                    )
                    .manipulability
                })
                .fold(f64::INFINITY, f64::min);
            let last = fine.errors.last().unwrap();
            eprintln!(
                "{}: exact model, {} s at {} ms: position error vs the analytic solution: {position:.2e} m \
                 (integration error {integration:.2e} m); orientation error vs the first-order solution: \
                 {orientation:.2e}; final error {:.2e} m, {:.2e}; least manipulability {least_w:.4}",
                stringify!($robot),
                DURATION,
                H * 1e3,
                norm3(&last[..3]),
                norm3(&last[3..]),
            );
            assert!(
                least_w > folded::$robot::Damping::DEFAULT.w0,
                "the run stays away from the damping"
            );
            assert!(
                position < 1e-9,
                "position error off the linear solution by {position:e}"
            );
            assert!(
                position < 100.0 * integration.max(1e-13),
                "position: {position:e} against integration {integration:e}"
            );
            assert!(
                orientation < 5e-3,
                "orientation error off the first-order solution by {orientation:e}"
            );
            assert!(
                norm3(&last[..3]) < 1e-7 && norm3(&last[3..]) < 1e-6,
                "converged: {last:?}"
            );
        }
    };
}

exact_model_test!(
    puma560_follows_the_linear_error_dynamics,
    puma560,
    [0.3, -0.6, 0.4, 0.5, 0.8, -0.4]
);
exact_model_test!(
    panda_follows_the_linear_error_dynamics,
    panda,
    [0.2, -0.4, 0.1, -2.0, 0.3, 1.6, 0.5]
);

/// The runtime PUMA 560's parameters with every inertial one (masses,
/// centres of mass, inertia entries) scaled by 1.1 or 0.9 (random signs);
/// gravity as given.
fn inertials_off_by_ten_percent(seed: u64) -> runtime::puma560::Params {
    let mut rng = Rng::new(seed);
    let mut values = runtime::puma560::Params::default().to_array();
    for (value, name) in values.iter_mut().zip(runtime::puma560::Params::NAMES) {
        if ["_mass", "_com_", "_inertia_"].iter().any(|p| name.contains(p)) {
            *value *= if rng.below(2) == 0 { 1.1 } else { 0.9 };
        }
    }
    runtime::puma560::Params::from_array(values)
}

#[test]
fn puma560_error_stays_bounded_with_every_inertial_parameter_ten_percent_off() {
    let robot = robot("puma560");
    let model = plant(&robot);
    let q0 = [0.3, -0.6, 0.4, 0.5, 0.8, -0.4];
    let traj = offset_trajectory(&model, &q0);
    for seed in [1, 2, 3] {
        let params = inertials_off_by_ten_percent(seed);
        let wrong = run!(
            runtime::puma560,
            &model,
            &q0,
            &traj,
            H,
            runtime::puma560::Damping::DEFAULT,
            &params
        );
        assert_eq!(
            wrong.samples.len(),
            (DURATION / H).round() as usize + 1,
            "the run completed"
        );
        let position: Vec<f64> = wrong.errors.iter().map(|e| norm3(&e[..3])).collect();
        let orientation: Vec<f64> = wrong.errors.iter().map(|e| norm3(&e[3..])).collect();
        let peak = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        // Steady: the last 0.5 s.
        let tail = position.len() - (0.5 / H) as usize;
        let (steady_p, steady_o) = (peak(&position[tail..]), peak(&orientation[tail..]));
        eprintln!(
            "puma560, inertials +-10 % (seed {seed}): peak error {:.4} m, {:.4}; steady (last 0.5 s) {steady_p:.2e} m, {steady_o:.2e}",
            peak(&position),
            peak(&orientation)
        );
        // Bounded: within twice the initial error throughout, and no growth:
        // the last 0.5 s no worse than the half second before.
        let before = (
            peak(&position[tail - (0.5 / H) as usize..tail]),
            peak(&orientation[tail - (0.5 / H) as usize..tail]),
        );
        assert!(peak(&position) < 0.1 && peak(&orientation) < 2.0 * 10f64.to_radians().sin());
        assert!(
            steady_p <= 1.5 * before.0 && steady_o <= 1.5 * before.1,
            "growing: {before:?} then {steady_p:e}, {steady_o:e}"
        );
    }
}

/// A joint-space path at constant velocity through q5 = 0 (the PUMA's wrist
/// singularity, at t = 0.6 s), as a Cartesian trajectory: pose, `J qd_ref`,
/// `Jdot qd_ref`.
fn through_the_wrist_singularity(model: &Model<f64>) -> impl Fn(f64) -> Desired + '_ {
    let (start, rate) = ([0.3, -0.6, 0.4, 0.5, 0.3, -0.4], [0.2, 0.1, -0.1, 0.3, -0.5, 0.2]);
    move |t: f64| {
        let q: Vec<f64> = (0..6).map(|i| start[i] + rate[i] * t).collect();
        let kin = kinematics(model, &q);
        let rates = Rates::new(&Jacobian::from_kinematics(model, &kin), &rate);
        Desired {
            position: kin.tool.position,
            rotation: kin.tool.rotation,
            velocity: rates.tip_velocity(),
            acceleration: rates.jdot_qdot(),
        }
    }
}

/// The largest |qdd| and |tau| the controller asked for at the samples.
fn peaks(run: &Run, traj: &dyn Fn(f64) -> Desired, damping: &folded::puma560::Damping) -> (f64, f64) {
    let gains = folded::puma560::Gains::critically_damped(OMEGA);
    let (mut qdd, mut tau) = (0.0f64, 0.0f64);
    for s in &run.samples {
        let q: [f64; 6] = s.q.clone().try_into().unwrap();
        let qd: [f64; 6] = s.qd.clone().try_into().unwrap();
        let target = target!(folded::puma560, &traj(s.t));
        let r = folded::puma560::rac_with_damping(&q, &qd, &WRENCH, &target, &gains, damping);
        qdd = qdd.max(r.qdd.amax());
        tau = tau.max(r.tau.amax());
    }
    (qdd, tau)
}

#[test]
fn puma560_through_the_wrist_singularity_the_damped_solve_stays_bounded() {
    let robot = robot("puma560");
    let model = plant(&robot);
    let traj = through_the_wrist_singularity(&model);
    // Start 0.05 rad off on every joint, at rest: the error is still a few
    // millimetres when the path reaches q5 = 0.
    let q0: Vec<f64> = [0.3, -0.6, 0.4, 0.5, 0.3, -0.4].iter().map(|q| q + 0.05).collect();
    let damped = run!(
        folded::puma560,
        &model,
        &q0,
        &traj,
        H,
        folded::puma560::Damping::DEFAULT
    );
    let plain = run!(folded::puma560, &model, &q0, &traj, H, folded::puma560::Damping::NONE);
    let crossing = damped.samples.iter().any(|s| s.q[4] < 0.0) && damped.samples[0].q[4] > 0.0;
    assert!(crossing, "q5 crosses 0");
    assert_eq!(
        damped.samples.len(),
        (DURATION / H).round() as usize + 1,
        "the damped run completed"
    );
    let (qdd_damped, tau_damped) = peaks(&damped, &traj, &folded::puma560::Damping::DEFAULT);
    let (qdd_plain, tau_plain) = peaks(&plain, &traj, &folded::puma560::Damping::NONE);
    let last = |r: &Run| r.samples.last().unwrap().t;
    let final_error = |r: &Run| {
        let e = r.errors.last().unwrap();
        (norm3(&e[..3]), norm3(&e[3..]))
    };
    eprintln!(
        "puma560 through q5 = 0: singularity-robust inverse: peak |qdd| {qdd_damped:.1} rad/s^2, peak |tau| \
         {tau_damped:.1} N m, ran {:.4} s, final error {:.2e} m, {:.2e}; plain solve: peak |qdd| {qdd_plain:.3e} rad/s^2, \
         peak |tau| {tau_plain:.3e} N m, ran {:.4} s{}",
        last(&damped),
        final_error(&damped).0,
        final_error(&damped).1,
        last(&plain),
        if plain.samples.len() < damped.samples.len() {
            " (the state stopped being finite)"
        } else {
            ""
        },
    );
    assert!(qdd_damped < 200.0 && tau_damped < 500.0, "damped: bounded");
    assert!(
        qdd_plain > 10.0 * qdd_damped || plain.samples.len() < damped.samples.len(),
        "plain: unbounded"
    );
}
