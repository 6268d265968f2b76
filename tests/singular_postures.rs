//! Issue 17, item 4: the solvers at exactly singular postures. Resolved
//! acceleration control (generic `cycle` and generated `rac_with_damping`),
//! a task-space pair law's singularity-robust solves (generic
//! `bilateral::control` and the generated `control`) and a simulation
//! started at a singular posture give finite values with the default
//! damping, never a panic; undamped, the solve gives the documented
//! non-finite (or, where rounding leaves a pivot of 1e-17, huge) values,
//! still without a panic.
//!
//! Postures: the PUMA 560's wrist singularity (q5 = 0, joints 4 and 6
//! aligned), the Stanford arm's (q5 = 0), the planar 2R arm stretched
//! (q2 = 0): each checked singular independently, by the smallest singular
//! value of the task rows of the generic Jacobian (nalgebra's SVD).

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};
use symdyn::control::Task;
use symdyn::control::bilateral::{Signals, control};
use symdyn::control::rac::{Gains, Target, cycle};
use symdyn::control::solve::Damping;
use symdyn::recursions::jacobian::{Rates, jacobian};
use symdyn::recursions::kinematics::kinematics;
use symdyn::recursions::{Model, Vec3, Wrench};
use symdyn::{FramedRobot, PairSpec, Robot, ScenarioSpec};
use symdyn_generated::{folded, pairs};
use symdyn_test_support::workspace_root;

fn robot(name: &str) -> Robot {
    symdyn::load(workspace_root().join(format!("robots/{name}.yaml"))).unwrap_or_else(|e| panic!("{e}"))
}

fn numeric(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

/// The smallest singular value of the task rows of the Jacobian at `q`.
fn smallest_singular_value(model: &Model<f64>, task: &Task, q: &[f64]) -> f64 {
    let rows = jacobian(model, q).rows();
    let n = q.len();
    let m = DMatrix::from_fn(task.len(), n, |r, c| rows[task.rows()[r]][c]);
    m.singular_values().min()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// A target 1 cm and a little rotation off the tool at `q`, moving.
fn target_near(model: &Model<f64>, q: &[f64]) -> Target<f64> {
    let tool = kinematics(model, q).tool;
    Target {
        position: tool.position + Vec3::new(0.01, -0.01, 0.01),
        rotation: tool.rotation,
        velocity: [0.1, 0.2, -0.1, 0.3, -0.2, 0.1],
        acceleration: [1.0, -1.0, 0.5, 0.2, 0.1, -0.3],
    }
}

const GAINS: Gains<f64> = Gains {
    k1: [20.0; 6],
    k2: [100.0; 6],
};

/// RAC at `q` (a singular posture of `name`), generic and generated: finite
/// and within the singularity-robust inverse's bound with the default
/// damping; no panic without it.
macro_rules! rac_at_singular {
    ($name:ident, $q:expr) => {{
        use folded::$name as g;
        let r = robot(stringify!($name));
        let model = numeric(&r);
        let task = Task::of_robot(&r).expect("a task");
        let q: [f64; g::DOF] = $q;
        let qd = [0.2; g::DOF];
        let what = format!("{} at {q:?}", stringify!($name));
        let sigma = smallest_singular_value(&model, &task, &q);
        assert!(sigma < 1e-12, "{what}: singular (smallest singular value {sigma:e})");
        let target = target_near(&model, &q);
        let wrench = [1.0, -2.0, 3.0, 0.1, -0.2, 0.3];
        let c = cycle(
            &model,
            &task,
            &Damping::DEFAULT,
            &q,
            &qd,
            &Wrench::from_array(wrench),
            &target,
            &GAINS,
        )
        .expect("a supported size");
        assert!(
            c.qdd.iter().chain(&c.tau).all(|x| x.is_finite()),
            "{what}: generic, damped: finite: {c:?}"
        );
        assert!(c.damping > 0.0, "{what}: the damped solve was taken");
        // The singularity-robust inverse x = J^T (J J^T + k^2 I)^-1 b has
        // |x| <= |b| / (2 k) (sigma / (sigma^2 + k^2) <= 1 / (2 k)), b =
        // rdd_adj - Jdot qd on the task rows.
        let jdq = Rates::new(&jacobian(&model, &q), &qd).jdot_qdot();
        let b: Vec<f64> = task.rows().iter().map(|&r| c.acceleration[r] - jdq[r]).collect();
        let bound = norm(&b) / (2.0 * c.damping.sqrt());
        assert!(
            norm(&c.qdd) <= bound * (1.0 + 1e-9),
            "{what}: |qdd| {} > {bound}",
            norm(&c.qdd)
        );
        // The generated cycle: the same numbers.
        let gt = g::Target {
            position: Vector3::from(target.position.to_array()),
            rotation: Matrix3::from_fn(|r, col| target.rotation.rows()[r][col]),
            velocity: Vector6::from(target.velocity),
            acceleration: Vector6::from(target.acceleration),
        };
        let gains = g::Gains {
            k1: GAINS.k1,
            k2: GAINS.k2,
        };
        let got = g::rac(&q, &qd, &wrench, &gt, &gains);
        assert!(
            got.qdd.iter().chain(got.tau.iter()).all(|x| x.is_finite()),
            "{what}: generated, damped: finite"
        );
        symdyn_test_support::assert_close(got.qdd.as_slice(), &c.qdd, 1e-6, 1e-6, &format!("{what}: qdd"));
        symdyn_test_support::assert_close(got.tau.as_slice(), &c.tau, 1e-6, 1e-6, &format!("{what}: tau"));
        // Undamped: whatever the solve gives (non-finite, or huge where
        // rounding leaves a tiny pivot), it returns; no panic.
        let none = g::Damping { w0: 0.0, k0: 0.0 };
        let plain = g::rac_with_damping(&q, &qd, &wrench, &gt, &gains, &none);
        let generic = cycle(
            &model,
            &task,
            &Damping::NONE,
            &q,
            &qd,
            &Wrench::from_array(wrench),
            &target,
            &GAINS,
        )
        .expect("a supported size");
        assert_eq!((plain.damping, generic.damping), (0.0, 0.0), "{what}: undamped");
        let wild = |x: &[f64]| x.iter().any(|v| !v.is_finite() || v.abs() > 1e6);
        eprintln!(
            "{what}: smallest singular value {sigma:.1e}; damped |qdd| {:.3} (bound {bound:.3}), k^2 {:.2e}; undamped \
             |qdd| generic {:.3e}, generated {:.3e}",
            norm(&c.qdd),
            c.damping,
            norm(&generic.qdd),
            plain.qdd.norm(),
        );
        assert!(
            wild(&generic.qdd) || norm(&generic.qdd) > 10.0 * norm(&c.qdd),
            "{what}: undamped is unbounded"
        );
    }};
}

#[test]
fn rac_at_exact_wrist_and_elbow_singularities_is_finite_damped_and_never_panics() {
    rac_at_singular!(puma560, [0.3, -0.6, 0.4, 0.5, 0.0, -0.4]);
    rac_at_singular!(stanford, [0.3, -0.6, 0.5, 0.5, 0.0, -0.4]);
    rac_at_singular!(planar2, [0.4, 0.0]);
    rac_at_singular!(planar2, [0.0, 0.0]);
}

fn signals(q: Vec<f64>) -> Signals<f64> {
    let n = q.len();
    Signals {
        q,
        qd: vec![0.1; n],
        qdd: vec![0.5; n],
        wrench: [1.0, -2.0, 3.0, 0.1, -0.2, 0.3],
    }
}

#[test]
fn a_task_space_pair_at_both_wrist_singularities_gives_finite_torques() {
    // puma560_stanford: the intervenient law in all six task components, both
    // arms solving J qdd = b with the singularity-robust inverse.
    let spec = PairSpec::from_yaml_file(workspace_root().join("robots/pairs/puma560_stanford.yaml"))
        .unwrap_or_else(|e| panic!("{e}"));
    let pair = spec.generic();
    let (qm, qs) = (
        vec![0.3, -0.6, 0.4, 0.5, 0.0, -0.4],
        vec![0.3, -0.6, 0.5, 0.5, 0.0, -0.4],
    );
    for (arm, q) in [(&pair.master, &qm), (&pair.slave, &qs)] {
        let sigma = smallest_singular_value(arm, &pair.task, q);
        assert!(sigma < 1e-12, "singular: {sigma:e}");
    }
    let (m, s) = (signals(qm), signals(qs));
    let want = control(&pair, &m, &s).expect("the state fits");
    assert!(
        want.master.iter().chain(&want.slave).all(|x| x.is_finite()),
        "generic: finite: {want:?}"
    );
    use pairs::puma560_stanford as g;
    let arm = |x: &Signals<f64>| g::ArmSignals {
        q: x.q.clone().try_into().unwrap(),
        qd: x.qd.clone().try_into().unwrap(),
        qdd: x.qdd.clone().try_into().unwrap(),
        wrench: x.wrench,
    };
    let got = g::control(&arm(&m), &arm(&s));
    assert!(
        got.tau_master.iter().chain(got.tau_slave.iter()).all(|x| x.is_finite()),
        "generated: finite"
    );
    symdyn_test_support::assert_close(got.tau_master.as_slice(), &want.master, 1e-6, 1e-6, "master");
    symdyn_test_support::assert_close(got.tau_slave.as_slice(), &want.slave, 1e-6, 1e-6, "slave");
    // Undamped: no panic, whatever the numbers.
    let _ = g::control_with_damping(&arm(&m), &arm(&s), &g::Damping { w0: 0.0, k0: 0.0 });
    let mut undamped = pair.clone();
    undamped.damping = Damping::NONE;
    let _ = control(&undamped, &m, &s);
}

/// The chapter 5 task-space pair (planar 2R arms, ideal response III, the
/// default damping) started with both arms stretched (q2 = 0 in the
/// thesis's joint angles: the files measure from (90, -90) and (90, 90)
/// deg, so q = (0, 90) and (0, -90) deg), an impedance operator, and the
/// hand force `input`, over 0.2 s.
fn stretched_run(input: [f64; 2]) -> (ScenarioSpec, symdyn::simulate::Run) {
    let pair = workspace_root().join("robots/pairs/planar2_task.yaml");
    let text = format!(
        "pair: {}\noperator: {{ mass: [1, 1], damping: [2, 2], stiffness: [0, 0] }}\n\
         input: {{ kind: step, value: [{}, {}] }}\nduration: 0.2\nsampling: 0.001\nsubsteps: 2\n\
         start: {{ master: [0, 90], slave: [0, -90] }}\n",
        pair.display(),
        input[0],
        input[1]
    );
    let dir = std::env::temp_dir().join(format!("symdyn-singular-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = ScenarioSpec::from_yaml_str(&text, dir.join("stretched.yaml")).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_dir_all(&dir);
    let generic = spec.pair.generic();
    for (arm, q) in [
        (&generic.master, &spec.start.master),
        (&generic.slave, &spec.start.slave),
    ] {
        let sigma = smallest_singular_value(arm, &spec.pair.task, q);
        assert!(sigma < 1e-12, "the arm starts singular: {sigma:e}");
    }
    let mut controller = symdyn::simulate::generic_controller(&spec);
    let run = symdyn::simulate::simulate(&spec, &mut controller, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("the run starts: {e}"));
    (spec, run)
}

#[test]
fn a_simulation_held_at_a_singular_posture_runs_finite() {
    // No hand force: the loop must hold the arms at the singular posture,
    // every solve there a damped one; the run completes, every value finite.
    let (spec, run) = stretched_run([0.0, 0.0]);
    assert!(run.stopped.is_none(), "the run completes: {:?}", run.stopped);
    assert_eq!(run.rows.len(), spec.steps() + 1);
    assert!(run.rows.iter().flatten().all(|x| x.is_finite()), "every value finite");
}

#[test]
fn a_simulation_pushed_out_of_a_singular_posture_ends_finite_or_stops_with_its_reason() {
    // A hand force pushing the stretched master along its arm and across:
    // near (not at) the singularity the undamped solve asks for large
    // accelerations, and at 1 ms sampling the loop may diverge. What is
    // promised is no panic, and either a complete finite run or the
    // documented stop: the samples up to it finite, the reason said.
    let (spec, run) = stretched_run([1.0, -2.0]);
    assert!(
        run.rows.iter().flatten().all(|x| x.is_finite()),
        "every value kept is finite"
    );
    match &run.stopped {
        None => assert_eq!(run.rows.len(), spec.steps() + 1),
        Some(stop) => {
            eprintln!(
                "pushed from the singular posture: stopped at t = {:.4} s: {}",
                stop.time, stop.reason
            );
            assert!(
                stop.reason.contains("no longer finite") || stop.reason.contains("cannot"),
                "{}",
                stop.reason
            );
            assert!(run.rows.len() < spec.steps() + 1 && !run.rows.is_empty());
        }
    }
}
