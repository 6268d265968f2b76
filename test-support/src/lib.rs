//! Shared test support for the symdyn workspace (not published): a
//! deterministic random source, the robot files in robots/, random arms
//! written as YAML (load them with the crate under test), random states, and
//! a tolerance comparison. It depends on nothing, so the crates' unit tests
//! and integration tests can both use it.

use std::path::{Path, PathBuf};

/// SplitMix64: small, deterministic, good enough for test inputs.
pub struct Rng(u64);

impl Rng {
    /// A generator from its seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// `n` numbers uniform in [lo, hi).
    pub fn vec(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(lo, hi)).collect()
    }

    /// Uniform in 0..n.
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
}

/// The workspace root (the directory holding robots/), from any member's manifest directory.
pub fn workspace_root() -> PathBuf {
    let mut dir = Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf();
    while !dir.join("robots").is_dir() {
        assert!(dir.pop(), "no robots/ above {}", env!("CARGO_MANIFEST_DIR"));
    }
    dir
}

/// Every robot file in robots/, sorted by name.
pub fn robot_files() -> Vec<PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(workspace_root().join("robots"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no robots in robots/");
    files
}

/// `(name, file name, YAML text)` of every robot in robots/ and of six random
/// arms, each written in standard and in modified D-H ([`random_robot_pair`]).
pub fn all_robot_texts() -> Vec<(String, String, String)> {
    let mut out: Vec<_> = robot_files()
        .iter()
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            (name, p.display().to_string(), std::fs::read_to_string(p).unwrap())
        })
        .collect();
    let mut rng = Rng::new(0x5eed);
    for k in 0..6 {
        let (std, modified) = random_robot_pair(&mut rng, &format!("random{k}"));
        out.push((format!("random{k}_standard"), format!("random{k}_standard.yaml"), std));
        out.push((
            format!("random{k}_modified"),
            format!("random{k}_modified.yaml"),
            modified,
        ));
    }
    out
}

/// A random positive-definite inertia (R diag R^T with a random rotation).
fn random_inertia(rng: &mut Rng) -> [[f64; 3]; 3] {
    let principal = [rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2)];
    let r = random_rotation(rng);
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| r[i][k] * principal[k] * r[j][k]).sum();
        }
    }
    m
}

fn random_rotation(rng: &mut Rng) -> [[f64; 3]; 3] {
    rot_rpy(rng.uniform(-3.0, 3.0), rng.uniform(-1.5, 1.5), rng.uniform(-3.0, 3.0))
}

/// Rz(yaw) Ry(pitch) Rx(roll), rows.
pub fn rot_rpy(roll: f64, pitch: f64, yaw: f64) -> [[f64; 3]; 3] {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

struct RandomJoint {
    prismatic: bool,
    a: f64,
    alpha_deg: f64,
    d: f64,
    theta_deg: f64,
    viscous: f64,
    mass: f64,
    com: [f64; 3],
    inertia: [[f64; 3]; 3],
}

fn yaml_inertia(m: &[[f64; 3]; 3]) -> String {
    format!(
        "{{ xx: {:?}, yy: {:?}, zz: {:?}, xy: {:?}, xz: {:?}, yz: {:?} }}",
        m[0][0], m[1][1], m[2][2], m[0][1], m[0][2], m[1][2]
    )
}

/// The same random physical arm written twice, as YAML: in standard D-H and in
/// modified D-H (rows shifted, inertials re-expressed in the proximal frames,
/// the last link's a/alpha moved into the tool transform). 2-7 joints, a
/// quarter prismatic, a third of the angles exact multiples of 90 degrees,
/// general inertia tensors, base and tool transforms, tilted gravity.
pub fn random_robot_pair(rng: &mut Rng, name: &str) -> (String, String) {
    let n = 2 + rng.below(6) as usize;
    let angle = |rng: &mut Rng| -> f64 {
        // A third of the angles are exact multiples of 90 degrees.
        if rng.below(3) == 0 {
            90.0 * (rng.below(5) as f64 - 2.0)
        } else {
            rng.uniform(-170.0, 170.0)
        }
    };
    let joints: Vec<RandomJoint> = (0..n)
        .map(|_| RandomJoint {
            prismatic: rng.below(4) == 0,
            a: if rng.below(3) == 0 { 0.0 } else { rng.uniform(-0.5, 0.5) },
            alpha_deg: angle(rng),
            d: if rng.below(3) == 0 { 0.0 } else { rng.uniform(-0.5, 0.5) },
            theta_deg: angle(rng),
            viscous: if rng.below(2) == 0 { 0.0 } else { rng.uniform(0.0, 2.0) },
            mass: rng.uniform(0.2, 5.0),
            com: [rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)],
            inertia: random_inertia(rng),
        })
        .collect();
    let base = [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)];
    let base_rpy = [
        rng.uniform(-90.0, 90.0),
        rng.uniform(-60.0, 60.0),
        rng.uniform(-90.0, 90.0),
    ];
    let tool = [rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.0, 0.3)];
    let gravity = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-10.0, -8.0)];
    let header = |conv: &str, tool_xyz: [f64; 3], tool_rpy: [f64; 3]| {
        format!(
            "name: {name}\ndescription: random test arm\nconvention: {conv}\ngravity: {gravity:?}\n\
             base: {{ xyz: {base:?}, rpy: {base_rpy:?} }}\ntool: {{ xyz: {tool_xyz:?}, rpy: {tool_rpy:?} }}\njoints:\n"
        )
    };
    let kind = |j: &RandomJoint| if j.prismatic { "prismatic" } else { "revolute" };
    // Standard: the tool transform as drawn.
    let mut std_text = header("standard", tool, [0.0; 3]);
    for (i, j) in joints.iter().enumerate() {
        std_text += &format!(
            "  - {{ name: j{i}, type: {}, a: {:?}, alpha: {:?}, d: {:?}, theta: {:?}, viscous: {:?},\n      \
             link: {{ mass: {:?}, com: {:?}, inertia: {} }} }}\n",
            kind(j),
            j.a,
            j.alpha_deg,
            j.d,
            j.theta_deg,
            j.viscous,
            j.mass,
            j.com,
            yaml_inertia(&j.inertia)
        );
    }
    // Modified: standard frame i = modified frame i * Tx(a_i) Rx(alpha_i).
    let last = joints.last().unwrap();
    // tool_mod = Tx(a_n) Rx(alpha_n) tool_std: the translation is a_n x + Rx(alpha_n) tool.
    let (sa, ca) = last.alpha_deg.to_radians().sin_cos();
    let tool_mod = [
        last.a + tool[0],
        ca * tool[1] - sa * tool[2],
        sa * tool[1] + ca * tool[2],
    ];
    let mut mod_text = header("modified", tool_mod, [last.alpha_deg, 0.0, 0.0]);
    for (i, j) in joints.iter().enumerate() {
        let (a_prev, alpha_prev) = if i == 0 {
            (0.0, 0.0)
        } else {
            (joints[i - 1].a, joints[i - 1].alpha_deg)
        };
        let (s, c) = j.alpha_deg.to_radians().sin_cos();
        let r = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
        let com = [j.a + j.com[0], c * j.com[1] - s * j.com[2], s * j.com[1] + c * j.com[2]];
        let mut inertia = [[0.0; 3]; 3];
        for p in 0..3 {
            for q in 0..3 {
                inertia[p][q] = (0..3)
                    .map(|k| (0..3).map(|l| r[p][k] * j.inertia[k][l] * r[q][l]).sum::<f64>())
                    .sum();
            }
        }
        mod_text += &format!(
            "  - {{ name: j{i}, type: {}, a: {a_prev:?}, alpha: {alpha_prev:?}, d: {:?}, theta: {:?}, viscous: {:?},\n      \
             link: {{ mass: {:?}, com: {com:?}, inertia: {} }} }}\n",
            kind(j),
            j.d,
            j.theta_deg,
            j.viscous,
            j.mass,
            yaml_inertia(&inertia)
        );
    }
    (std_text, mod_text)
}

/// The range a joint's random positions are drawn from: its limits, else
/// +-pi for a revolute joint and +-0.5 m for a prismatic one.
pub fn joint_range(prismatic: bool, limits: Option<[f64; 2]>) -> [f64; 2] {
    limits.unwrap_or(if prismatic {
        [-0.5, 0.5]
    } else {
        [-std::f64::consts::PI, std::f64::consts::PI]
    })
}

/// A random state: positions within `ranges`, velocities in +-2, accelerations in +-5.
pub fn random_state(rng: &mut Rng, ranges: &[[f64; 2]]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = ranges.iter().map(|&[lo, hi]| rng.uniform(lo, hi)).collect();
    let n = ranges.len();
    (q, rng.vec(n, -2.0, 2.0), rng.vec(n, -5.0, 5.0))
}

/// |a - b| <= rel * max(|a|, |b|, floor) elementwise, with a message.
pub fn assert_close(a: &[f64], b: &[f64], rel: f64, floor: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths differ");
    let scale = a.iter().chain(b).fold(floor, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= rel * scale,
            "{what}: element {k}: {x} vs {y} (difference {:e}, allowed {:e})\n  a = {a:?}\n  b = {b:?}",
            (x - y).abs(),
            rel * scale
        );
    }
}
