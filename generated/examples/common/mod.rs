//! What the criterion bench and the interleaved example share: one fixed
//! array of random PUMA 560 states, the model for the generic recursion, and
//! each timed function applied to one state with every output summed (so
//! nothing is optimised away).

use std::hint::black_box;

use symdyn::recursions::{Model, Wrench, jacobian, luh, unified};
use symdyn::{FramedRobot, Robot};
use symdyn_generated::{folded::puma560 as folded, runtime::puma560 as runtime};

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
}

impl Workload {
    /// The same states every run (the tests' SplitMix64, fixed seed): q in
    /// [-3, 3] rad, qd in [-2, 2] rad/s, qdd in [-5, 5] rad/s^2, wrench
    /// entries in [-20, 20]; the PUMA 560 of robots/ in the file's own frames.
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
        Workload {
            q,
            qd,
            qdd,
            w,
            model: Model::numeric(&FramedRobot::as_written(&robot)),
            params: runtime::Params::default(),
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
