//! What the criterion bench and the interleaved example share: one fixed
//! array of random PUMA 560 states, the model for the generic recursion, and
//! each timed function applied to one state with every output summed (so
//! nothing is optimised away). For the control cycle `rac`, each state also
//! has a target and gains, in the generic cycle's types and in each generated
//! module's.

use std::hint::black_box;

use nalgebra::{Matrix3, SVector, Vector3, Vector6};
use symdyn::control::Task;
use symdyn::control::rac::{self, cycle};
use symdyn::control::solve::Damping;
use symdyn::recursions::kinematics::forward_kinematics;
use symdyn::recursions::{Mat3, Model, Pose, Vec3, Wrench, jacobian, luh, unified};
use symdyn::{FramedRobot, Robot};
use symdyn_generated::{folded::puma560 as folded, runtime::puma560 as runtime};
use symdyn_test_support::{Rng, rot_rpy};

/// One timed batch of one function, as the harnesses hold it.
pub type Batch<'a> = &'a dyn Fn() -> f64;

/// States per timed batch.
pub const STATES: usize = 1000;

/// The states, the generic model and the runtime parameters.
pub struct Workload {
    q: Vec<[f64; 6]>,
    qd: Vec<[f64; 6]>,
    qdd: Vec<[f64; 6]>,
    w: Vec<[f64; 6]>,
    model: Model<f64>,
    params: runtime::Params,
    /// The PUMA 560's task (all six components), for the generic cycle.
    task: Task,
    /// Per state: the target and gains of the generic cycle,
    rac_generic: Vec<(rac::Target<f64>, rac::Gains<f64>)>,
    /// the same in the folded module's types,
    rac_folded: Vec<(folded::Target, folded::Gains)>,
    /// and in the runtime module's.
    rac_runtime: Vec<(runtime::Target, runtime::Gains)>,
}

/// One random target near the tool pose `tool` (up to 5 cm off on each axis,
/// rotated by up to 0.2 rad about each of three axes, so about 0.3 rad at
/// most; velocity in [-1, 1] m/s or rad/s, acceleration in [-5, 5]) and random
/// positive gains around the critically damped ones at 10 rad/s (K1 in
/// [5, 40] 1/s, K2 in [20, 400] 1/s^2).
fn rac_input(rng: &mut Rng, tool: &Pose<f64>) -> (rac::Target<f64>, rac::Gains<f64>) {
    let offset = Vec3::new(
        rng.uniform(-0.05, 0.05),
        rng.uniform(-0.05, 0.05),
        rng.uniform(-0.05, 0.05),
    );
    let turn = rot_rpy(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    let mut six = |lo, hi| std::array::from_fn(|_| rng.uniform(lo, hi));
    let target = rac::Target {
        position: tool.position + offset,
        rotation: Mat3::from_rows(turn).mul_mat(&tool.rotation),
        velocity: six(-1.0, 1.0),
        acceleration: six(-5.0, 5.0),
    };
    let gains = rac::Gains {
        k1: six(5.0, 40.0),
        k2: six(20.0, 400.0),
    };
    (target, gains)
}

/// The generic target in a generated module's types (the same fields in each module).
macro_rules! generated_input {
    ($m:ident, $t:expr, $g:expr) => {
        (
            $m::Target {
                position: Vector3::from($t.position.to_array()),
                rotation: Matrix3::from_fn(|r, c| $t.rotation.rows()[r][c]),
                velocity: Vector6::from($t.velocity),
                acceleration: Vector6::from($t.acceleration),
            },
            $m::Gains { k1: $g.k1, k2: $g.k2 },
        )
    };
}

impl Workload {
    /// The same states every run (the tests' SplitMix64, fixed seed): q in
    /// [-3, 3] rad, qd in [-2, 2] rad/s, qdd in [-5, 5] rad/s^2, wrench
    /// entries in [-20, 20]; the PUMA 560 of robots/ in the file's own frames.
    /// The rac targets and gains ([`rac_input`]) come from a second generator
    /// of their own, so the states are those of before they were added.
    pub fn new() -> Workload {
        let mut rng = symdyn_test_support::Rng::new(0x1234_5678_9abc_def0);
        let mut six = |lo, hi| std::array::from_fn(|_| rng.uniform(lo, hi));
        let (mut q, mut qd, mut qdd, mut w) = (vec![], vec![], vec![], vec![]);
        for _ in 0..STATES {
            q.push(six(-3.0, 3.0));
            qd.push(six(-2.0, 2.0));
            qdd.push(six(-5.0, 5.0));
            w.push(six(-20.0, 20.0));
        }
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml");
        let robot = Robot::from_yaml_file(path).expect("robots/puma560.yaml");
        let model = Model::numeric(&FramedRobot::as_written(&robot));
        let mut rng = Rng::new(0x0ac0_5eed_2468_ace0);
        let rac_generic: Vec<_> = q
            .iter()
            .map(|q| rac_input(&mut rng, &forward_kinematics(&model, q)))
            .collect();
        let rac_folded = rac_generic
            .iter()
            .map(|(t, g)| generated_input!(folded, t, g))
            .collect();
        let rac_runtime = rac_generic
            .iter()
            .map(|(t, g)| generated_input!(runtime, t, g))
            .collect();
        Workload {
            q,
            qd,
            qdd,
            w,
            model,
            params: runtime::Params::default(),
            task: Task::of_robot(&robot).expect("the PUMA 560 has six joints"),
            rac_generic,
            rac_folded,
            rac_runtime,
        }
    }

    /// One batch: `f` on every state, summed.
    pub fn batch(&self, f: impl Fn(&Self, usize) -> f64) -> f64 {
        (0..STATES).map(|k| f(self, k)).sum()
    }

    fn wrench(&self, k: usize) -> Wrench<f64> {
        Wrench::from_array(self.w[k])
    }

    pub fn id_folded(&self, k: usize) -> f64 {
        folded::inverse_dynamics(&self.q[k], &self.qd[k], &self.qdd[k], &self.w[k]).sum()
    }

    pub fn id_runtime(&self, k: usize) -> f64 {
        runtime::inverse_dynamics(&self.q[k], &self.qd[k], &self.qdd[k], &self.w[k], &self.params).sum()
    }

    pub fn id_luh(&self, k: usize) -> f64 {
        let m = black_box(&self.model);
        luh::inverse_dynamics(m, &self.q[k], &self.qd[k], &self.qdd[k], Some(&self.wrench(k)))
            .iter()
            .sum()
    }

    pub fn id_unified(&self, k: usize) -> f64 {
        let m = black_box(&self.model);
        unified::inverse_dynamics(m, &self.q[k], &self.qd[k], &self.qdd[k], Some(&self.wrench(k)))
            .iter()
            .sum()
    }

    pub fn jacobian_generated(&self, k: usize) -> f64 {
        folded::jacobian(&self.q[k]).sum()
    }

    pub fn jacobian_generic(&self, k: usize) -> f64 {
        let j = jacobian::jacobian(black_box(&self.model), &self.q[k]);
        j.beta.iter().chain(&j.gamma).map(|v| v.x + v.y + v.z).sum()
    }

    pub fn jdot_qdot_generated(&self, k: usize) -> f64 {
        folded::jdot_qdot(&self.q[k], &self.qd[k]).sum()
    }

    pub fn jdot_qdot_generic(&self, k: usize) -> f64 {
        jacobian::jdot_qdot(black_box(&self.model), &self.q[k], &self.qd[k])
            .iter()
            .sum()
    }

    pub fn unified_generated(&self, k: usize) -> f64 {
        let u = folded::unified(&self.q[k], &self.qd[k], &self.qdd[k], &self.w[k]);
        u.tau.sum() + u.mass_matrix.sum() + u.jacobian.sum() + u.jdot_qdot.sum() + u.pose.position.sum()
    }

    pub fn unified_generic(&self, k: usize) -> f64 {
        let u = unified::unified(
            black_box(&self.model),
            &self.q[k],
            &self.qd[k],
            &self.qdd[k],
            Some(&self.wrench(k)),
        );
        u.tau.iter().sum::<f64>()
            + u.mass_matrix.iter().flatten().sum::<f64>()
            + u.jdot_qdot.iter().sum::<f64>()
            + u.pose.position.x
    }

    /// The generated control cycle, folded parameters.
    pub fn rac_folded(&self, k: usize) -> f64 {
        let (t, g) = &self.rac_folded[k];
        let r = folded::rac(&self.q[k], &self.qd[k], &self.w[k], t, g);
        r.tau.sum() + r.qdd.sum() + r.acceleration.sum() + r.error.sum() + r.manipulability + r.damping
    }

    /// The generated control cycle, folded parameters, without the
    /// singularity-robust inverse (`Damping::NONE`: every state takes the
    /// plain solve, as a cycle away from singularities does).
    pub fn rac_folded_undamped(&self, k: usize) -> f64 {
        let (t, g) = &self.rac_folded[k];
        let r = folded::rac_with_damping(&self.q[k], &self.qd[k], &self.w[k], t, g, &folded::Damping::NONE);
        r.tau.sum() + r.qdd.sum() + r.acceleration.sum() + r.error.sum() + r.manipulability + r.damping
    }

    /// The generic control cycle without the singularity-robust inverse.
    pub fn rac_generic_undamped(&self, k: usize) -> f64 {
        self.generic_cycle(k, &Damping::NONE)
    }

    /// The generated control cycle, runtime parameters.
    pub fn rac_runtime(&self, k: usize) -> f64 {
        let (t, g) = &self.rac_runtime[k];
        let r = runtime::rac(&self.q[k], &self.qd[k], &self.w[k], t, g, &self.params);
        r.tau.sum() + r.qdd.sum() + r.acceleration.sum() + r.error.sum() + r.manipulability + r.damping
    }

    /// The generic control cycle (`symdyn::control::rac::cycle`), the default damping as `rac`'s.
    pub fn rac_generic(&self, k: usize) -> f64 {
        self.generic_cycle(k, &Damping::DEFAULT)
    }

    fn generic_cycle(&self, k: usize, damping: &Damping) -> f64 {
        let (t, g) = &self.rac_generic[k];
        let c = cycle(
            black_box(&self.model),
            &self.task,
            damping,
            &self.q[k],
            &self.qd[k],
            &self.wrench(k),
            t,
            g,
        )
        .expect("six joints, six task rows");
        c.tau.iter().sum::<f64>()
            + c.qdd.iter().sum::<f64>()
            + c.acceleration.iter().sum::<f64>()
            + c.error.iter().sum::<f64>()
            + c.manipulability
            + c.damping
    }

    /// The cycle composed of the generated functions that came before `rac`:
    /// `unified` at `qdd = 0` (pose, J, J qd, Jdot qd, M and `h = tau(qdd = 0)`),
    /// the error and adjusted acceleration as `rac` takes them, the generated
    /// `solve` (the default damping), and `tau = M qdd + h`.
    pub fn rac_composed(&self, k: usize) -> Composed {
        let (t, g) = &self.rac_folded[k];
        let u = folded::unified(&self.q[k], &self.qd[k], &[0.0; 6], &self.w[k]);
        // e_o from the six entries of dA = R_d R^T it needs
        let (rd, r) = (&t.rotation, &u.pose.rotation);
        let da = |i: usize, j: usize| rd.row(i).dot(&r.row(j));
        let p = t.position - u.pose.position;
        let error = [
            p.x,
            p.y,
            p.z,
            (da(2, 1) - da(1, 2)) * 0.5,
            (da(0, 2) - da(2, 0)) * 0.5,
            (da(1, 0) - da(0, 1)) * 0.5,
        ];
        let acceleration: [f64; 6] =
            std::array::from_fn(|i| t.acceleration[i] + g.k1[i] * (t.velocity[i] - u.velocity[i]) + g.k2[i] * error[i]);
        let j: [[f64; 6]; 6] = std::array::from_fn(|i| std::array::from_fn(|c| u.jacobian[(i, c)]));
        let b = std::array::from_fn(|i| acceleration[i] - u.jdot_qdot[i]);
        let s = folded::solve(&j, &b, &folded::Damping::DEFAULT);
        let qdd = SVector::from(s.x);
        Composed {
            tau: u.mass_matrix * qdd + u.tau,
            qdd,
            acceleration,
            error,
            manipulability: s.manipulability,
            damping: s.damping,
        }
    }

    /// [`Self::rac_composed`] summed as the other rac rows are.
    pub fn rac_composed_sum(&self, k: usize) -> f64 {
        let c = self.rac_composed(k);
        c.tau.sum()
            + c.qdd.sum()
            + c.acceleration.iter().sum::<f64>()
            + c.error.iter().sum::<f64>()
            + c.manipulability
            + c.damping
    }

    /// Checks, before anything is timed, that the four rac cycles compute the
    /// same on every state (tau and qdd within 1e-6 of the largest entry);
    /// returns how many states took the damped solve.
    pub fn check_rac(&self) -> usize {
        let close = |a: &[f64], b: &[f64], what: &str, k: usize| {
            let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
            let gap = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                gap <= 1e-6 * scale,
                "rac state {k}: {what} off by {gap:e} (scale {scale:e})"
            );
        };
        let mut damped = 0;
        for k in 0..STATES {
            let (t, g) = &self.rac_generic[k];
            let want = cycle(
                &self.model,
                &self.task,
                &Damping::DEFAULT,
                &self.q[k],
                &self.qd[k],
                &self.wrench(k),
                t,
                g,
            )
            .expect("six joints, six task rows");
            let (t, g) = &self.rac_folded[k];
            let f = folded::rac(&self.q[k], &self.qd[k], &self.w[k], t, g);
            let (t, g) = &self.rac_runtime[k];
            let r = runtime::rac(&self.q[k], &self.qd[k], &self.w[k], t, g, &self.params);
            let c = self.rac_composed(k);
            for (got, qdd, what) in [
                (f.tau.as_slice(), f.qdd.as_slice(), "folded"),
                (r.tau.as_slice(), r.qdd.as_slice(), "runtime"),
                (c.tau.as_slice(), c.qdd.as_slice(), "unified + solve"),
            ] {
                close(got, &want.tau, &format!("{what} tau"), k);
                close(qdd, &want.qdd, &format!("{what} qdd"), k);
            }
            damped += usize::from(want.damping > 0.0);
        }
        damped
    }

    /// sin and cos of the six joint angles by the generated module's batched `sin_cos`.
    pub fn trig_batched(&self, k: usize) -> f64 {
        let (s, c) = folded::sin_cos(self.q[k]);
        s.iter().sum::<f64>() + c.iter().sum::<f64>()
    }

    /// sin and cos of the six joint angles by `f64::sin_cos`, as the generic recursion takes them.
    pub fn trig_std(&self, k: usize) -> f64 {
        self.q[k]
            .iter()
            .map(|x| {
                let (s, c) = x.sin_cos();
                s + c
            })
            .sum()
    }
}

/// What [`Workload::rac_composed`] gives: the fields of `rac`'s result.
pub struct Composed {
    pub tau: SVector<f64, 6>,
    pub qdd: SVector<f64, 6>,
    pub acceleration: [f64; 6],
    pub error: [f64; 6],
    pub manipulability: f64,
    pub damping: f64,
}

/// ns per state of one timed batch (its result consumed).
pub fn ns_per_state(f: Batch) -> f64 {
    let t = std::time::Instant::now();
    black_box(f());
    t.elapsed().as_secs_f64() * 1e9 / STATES as f64
}

/// The `p` quantile of sorted samples (the nearest one).
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}
