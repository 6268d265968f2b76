//! What the criterion bench and the interleaved example share: the PUMA 560
//! model for the generic recursion and one fixed array of random states.

use symdyn::algorithms::Model;
use symdyn::{FramedRobot, Robot};

/// States per timed batch.
pub const STATES: usize = 1000;

/// Joint positions, velocities, accelerations and tip wrenches, `STATES` of each.
pub struct States {
    pub q: Vec<[f64; 6]>,
    pub qd: Vec<[f64; 6]>,
    pub qdd: Vec<[f64; 6]>,
    pub w: Vec<[f64; 6]>,
}

/// The same states every run (SplitMix64, fixed seed): q in [-3, 3] rad, qd in
/// [-2, 2] rad/s, qdd in [-5, 5] rad/s^2, wrench entries in [-20, 20].
pub fn states() -> States {
    let mut s = 0x1234_5678_9abc_def0u64;
    let mut next = move |lo: f64, hi: f64| {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        lo + (hi - lo) * (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64)
    };
    let mut six = |lo, hi| std::array::from_fn(|_| next(lo, hi));
    let mut out = States {
        q: vec![],
        qd: vec![],
        qdd: vec![],
        w: vec![],
    };
    for _ in 0..STATES {
        out.q.push(six(-3.0, 3.0));
        out.qd.push(six(-2.0, 2.0));
        out.qdd.push(six(-5.0, 5.0));
        out.w.push(six(-20.0, 20.0));
    }
    out
}

/// The PUMA 560 of robots/, in the file's own frames, for the generic recursion.
pub fn model() -> Model<f64> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml");
    let robot = Robot::from_yaml_file(path).expect("robots/puma560.yaml");
    Model::numeric(&FramedRobot::as_written(&robot))
}
