//! Bilateral master-slave laws (thesis chapters 2, 3, 5, 6), written once
//! over [`Scalar`] so that a pair's controller is recorded, folded, counted
//! and emitted like the recursions; run with `f64` they are the generic laws
//! the generated controllers are checked against.
//!
//! Every multi-DOF law has one shape (CONTROL.md 2.9): per arm, a reference
//! acceleration and an inverse dynamics call with a wrench (or, in joint
//! space, with extra joint torques). One cycle is:
//!
//! 1. both arms' kinematics at their measured states ([`motion`]): pose,
//!    `J`, `xd = J qd` and the measured `xdd = J qdd + Jdot qd`;
//! 2. the law's algebra ([`task_references`], [`isomorphic_references`]);
//! 3. per arm, for the task-space laws, `J qdd_ref = a_ref - Jdot qd` on the
//!    task rows (the numeric solve of [`super::solve`]), then the torques
//!    `ID(q, qd, qdd_ref, w)` reusing the kinematics of step 1.
//!
//! Signs (CONTROL.md 1.3): the master's measured wrench is what the operator
//! applies to the master's tool (the thesis's `f_m`); the slave's is what the
//! slave's tool applies to the object (`f_s`, symdyn's tip wrench); both are
//! world coordinates at the tool point, `[f; n]`. symdyn's inverse dynamics
//! adds `J^T w` for a wrench `w` the tool applies, so the master's arm
//! equation (5.1) is `ID(.., -f_m)` and the slave's (5.2) is `ID(.., +f_s)`.
//!
//! Where the pair differs (different arms, or scale factors), the slave's
//! signals are mapped into the master's space before the law, as CONTROL.md
//! 1.6 does for scaling: positions `pb_s = zeta_p (p_s - p_s0) + p_m0`,
//! orientation `Rb_s = R_s R_s0^T R_m0` (so the two tools' poses at `q = 0`
//! correspond), linear velocities and accelerations times `zeta_p`, angular
//! ones unchanged, wrenches (forces and moments) times `zeta_f`; the slave's
//! reference acceleration and wrench are mapped back. For two equal arms
//! without scaling the map is the identity and the laws are the thesis's.

use super::Task;
use super::rac::orientation_error;
use super::solve::Damping;
use super::solve_sized;
use crate::recursions::forward::ldlt_solve;
use crate::recursions::jacobian::{Jacobian, Rates};
use crate::recursions::kinematics::{Kinematics, forward_kinematics, kinematics};
use crate::recursions::mass_matrix::mass_matrix;
use crate::recursions::{Mat3, Model, Pose, Vec3, Wrench, unified};
use crate::scalar::{Scalar, Section};

/// What a controller reads of one arm per cycle (CONTROL.md 1.7).
#[derive(Clone, Debug, PartialEq)]
pub struct Signals<S> {
    /// Joint positions (rad or m).
    pub q: Vec<S>,
    /// Joint velocities.
    pub qd: Vec<S>,
    /// Joint accelerations, measured or estimated (the laws need them).
    pub qdd: Vec<S>,
    /// The measured wrench `[f; n]`, world coordinates at the tool point: for
    /// the master what the operator applies to it, for the slave what it
    /// applies to the object.
    pub wrench: [S; 6],
}

/// One arm's kinematics at its measured state.
#[derive(Clone, Debug)]
pub struct Motion<S> {
    /// The link frames and the tool pose.
    pub kinematics: Kinematics<S>,
    /// The Jacobian.
    pub jacobian: Jacobian<S>,
    /// The rate terms the inverse dynamics reuses.
    pub rates: Rates<S>,
    /// `xd = J qd`.
    pub velocity: [S; 6],
    /// `Jdot qd`.
    pub jdot_qdot: [S; 6],
    /// The measured `xdd = J qdd + Jdot qd`.
    pub acceleration: [S; 6],
}

/// [`Motion`] of an arm at `signals`.
pub fn motion<S: Scalar>(model: &Model<S>, signals: &Signals<S>) -> Motion<S> {
    let kin = kinematics(model, &signals.q);
    let jac = Jacobian::from_kinematics(model, &kin);
    let rates = Rates::new(&jac, &signals.qd);
    let velocity = rates.tip_velocity();
    let jdot_qdot = rates.jdot_qdot();
    let mut acceleration = jdot_qdot;
    for (i, &qdd) in signals.qdd.iter().enumerate() {
        let column = jac.column(i);
        for r in 0..6 {
            acceleration[r] = acceleration[r] + column[r] * qdd;
        }
    }
    Motion {
        kinematics: kin,
        jacobian: jac,
        rates,
        velocity,
        jdot_qdot,
        acceleration,
    }
}

/// `J^T w`: the joint torques (forces) a wrench `w` at the tool makes.
pub fn transpose_times<S: Scalar>(jacobian: &Jacobian<S>, dof: usize, w: &[S; 6]) -> Vec<S> {
    (0..dof)
        .map(|i| {
            let c = jacobian.column(i);
            (1..6).fold(c[0] * w[0], |s, r| s + c[r] * w[r])
        })
        .collect()
}

/// The 16 gains of the general 1-DOF law (2.5)-(2.6), in the order of
/// [`GENERAL_GAIN_NAMES`]:
///
/// ```text
/// tau_m = K_mpm x_m + K'_mpm v_m + K''_mpm a_m + K_mfm f_m - (K_mps x_s + K'_mps v_s + K''_mps a_s + K_mfs f_s)
/// tau_s = K_spm x_m + K'_spm v_m + K''_spm a_m + K_sfm f_m - (K_sps x_s + K'_sps v_s + K''_sps a_s + K_sfs f_s)
/// ```
pub type GeneralGains<S> = [S; 16];

/// The names of [`GeneralGains`]' entries, as pair files write them (`Kd`:
/// the thesis's `K'`, a velocity gain; `Kdd`: `K''`, an acceleration gain).
pub const GENERAL_GAIN_NAMES: [&str; 16] = [
    "K_mpm", "Kd_mpm", "Kdd_mpm", "K_mfm", "K_mps", "Kd_mps", "Kdd_mps", "K_mfs", "K_spm", "Kd_spm", "Kdd_spm",
    "K_sfm", "K_sps", "Kd_sps", "Kdd_sps", "K_sfs",
];

/// A 1-DOF law: on arms of one joint each, it reads `x = q`, `v = qd`, `a =
/// qdd` and `f = J^T w` (the wrench's generalized force on the joint) and
/// gives the actuator forces directly.
#[derive(Clone, Debug, PartialEq)]
pub enum OneDofLaw<S> {
    /// The general law (2.5)-(2.6); the three conventional schemes of
    /// chapter 2 are settings of it (CONTROL.md 2.2).
    General(GeneralGains<S>),
    /// The chapter 6 proposed type (CONTROL.md 2.5, in chapter 3's force
    /// signs): `tau_m = kappa Mbar a_ms + K_v (v_s - v_m) + K_p (x_s - x_m) -
    /// f_ms`, `tau_s = kappa Mbar a_ms + K_v (v_m - v_s) + K_p (x_m - x_s) +
    /// f_ms`. It is the intervenient law (3.22)-(3.23) with arm masses `Mbar`,
    /// no viscosity, `k1 = 2 K_v / Mbar`, `k2 = 2 K_p / Mbar` and the
    /// intervenient mass `m^ = 2 (1 - kappa) Mbar`: ideal response III at
    /// `kappa = 1`.
    Kappa {
        /// The dynamics-compensation coefficient kappa.
        kappa: S,
        /// The equivalent mass `Mbar` (kg).
        mass: S,
        /// `K_v` (N s/m).
        kv: S,
        /// `K_p` (N/m).
        kp: S,
    },
}

/// One arm's signals as a 1-DOF law reads them: `(x, v, a, f)`.
fn one_dof_signals<S: Scalar>(model: &Model<S>, signals: &Signals<S>) -> [S; 4] {
    let kin = kinematics(model, &signals.q);
    let jac = Jacobian::from_kinematics(model, &kin);
    let f = transpose_times(&jac, 1, &signals.wrench)[0];
    [signals.q[0], signals.qd[0], signals.qdd[0], f]
}

/// `(tau_m, tau_s)` of a 1-DOF law; the slave's signals scaled as
/// CONTROL.md 1.6 says (`zeta_p` on motion, `zeta_f` on force, its force
/// divided by `zeta_f`).
pub fn one_dof_torques<S: Scalar>(
    law: &OneDofLaw<S>,
    models: [&Model<S>; 2],
    master: &Signals<S>,
    slave: &Signals<S>,
    scale: &Scale,
) -> (S, S) {
    S::section(Section::BilateralLaw);
    let [xm, vm, am, fm] = one_dof_signals(models[0], master);
    let [xs, vs, as_, fs] = one_dof_signals(models[1], slave);
    let (zp, zf) = (S::constant(scale.position), S::constant(scale.force));
    let (xs, vs, as_, fs) = (scaled(xs, zp), scaled(vs, zp), scaled(as_, zp), scaled(fs, zf));
    let (tau_m, tau_s) = match law {
        OneDofLaw::General(k) => {
            let m = k[0] * xm + k[1] * vm + k[2] * am + k[3] * fm - (k[4] * xs + k[5] * vs + k[6] * as_ + k[7] * fs);
            let s =
                k[8] * xm + k[9] * vm + k[10] * am + k[11] * fm - (k[12] * xs + k[13] * vs + k[14] * as_ + k[15] * fs);
            (m, s)
        }
        &OneDofLaw::Kappa { kappa, mass, kv, kp } => {
            let half = S::constant(0.5);
            let compensation = kappa * mass * ((am + as_) * half);
            let f_ms = (fm + fs) * half;
            let m = compensation + kv * (vs - vm) + kp * (xs - xm) - f_ms;
            let s = compensation + kv * (vm - vs) + kp * (xm - xs) + f_ms;
            (m, s)
        }
    };
    (tau_m, unscaled(tau_s, scale.force))
}

/// `x zeta`, folded where `zeta` is 1.
fn scaled<S: Scalar>(x: S, zeta: S) -> S {
    x * zeta
}

/// `x / zeta` for a constant `zeta` (as a product by its inverse).
fn unscaled<S: Scalar>(x: S, zeta: f64) -> S {
    x * S::constant(1.0 / zeta)
}

/// Transmission ratios (CONTROL.md 1.6): `x_m = zeta_p x_s` and `f_m =
/// zeta_f f_s` in the ideal response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scale {
    /// `zeta_p`: master displacement per slave displacement (linear components).
    pub position: f64,
    /// `zeta_f`: master force per slave force (forces and moments).
    pub force: f64,
}

impl Scale {
    /// No scaling.
    pub const ONE: Scale = Scale {
        position: 1.0,
        force: 1.0,
    };
}

/// The task-space laws' gains, one entry per task component (the diagonals
/// of K1, K2, K_mf, K_sf).
#[derive(Clone, Debug, PartialEq)]
pub struct TaskGains<S> {
    /// K1 (1/s).
    pub k1: Vec<S>,
    /// K2 (1/s^2).
    pub k2: Vec<S>,
    /// The master's force gain K_mf.
    pub k_mf: Vec<S>,
    /// The slave's force gain K_sf.
    pub k_sf: Vec<S>,
}

/// The intervenient impedance of (5.20)-(5.21), one entry per task component
/// (the diagonals of M^, B^, C^, A_lambda), and the spring's rest pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Impedance<S> {
    /// M^ (kg; kg m^2 for rotations).
    pub m: Vec<S>,
    /// B^ (N s/m; N m s/rad).
    pub b: Vec<S>,
    /// C^ (N/m; N m/rad).
    pub c: Vec<S>,
    /// A_lambda (1/kg; 1/(kg m^2)).
    pub lambda: Vec<S>,
    /// `x_ref`, the rest pose of the spring C^ (in the master's space).
    pub rest: Pose<S>,
}

/// Where the slave's pose meets the master's: the two tools' poses at `q =
/// 0`, and the scale (the map of the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Correspondence {
    /// `p_m0 - zeta_p p_s0`: added to `zeta_p p_s`.
    pub offset: [f64; 3],
    /// `R_s0^T R_m0`: `Rb_s = R_s` times this.
    pub turn: [[f64; 3]; 3],
    /// The transmission ratios.
    pub scale: Scale,
}

impl Correspondence {
    /// The tools' poses at `q = 0` correspond.
    pub fn at_zero(master: &Model<f64>, slave: &Model<f64>, scale: Scale) -> Correspondence {
        let m = forward_kinematics(master, &vec![0.0; master.dof()]);
        let s = forward_kinematics(slave, &vec![0.0; slave.dof()]);
        let offset = std::array::from_fn(|k| {
            let (pm, ps) = (m.position.to_array()[k], s.position.to_array()[k]);
            snap(pm - scale.position * ps)
        });
        let (rm, rs) = (m.rotation.rows(), s.rotation.rows());
        // (R_s^T R_m)_ij = sum_k R_s[k][i] R_m[k][j]
        let turn = std::array::from_fn(|i| std::array::from_fn(|j| snap((0..3).map(|k| rs[k][i] * rm[k][j]).sum())));
        Correspondence { offset, turn, scale }
    }

    /// The identity map (equal arms, no scaling).
    pub const IDENTITY: Correspondence = Correspondence {
        offset: [0.0; 3],
        turn: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        scale: Scale::ONE,
    };
}

/// Rounding noise of the poses at zero to exact 0, 1 and -1 (so that equal
/// arms give the identity map, which folds).
fn snap(x: f64) -> f64 {
    for exact in [0.0, 1.0, -1.0] {
        if (x - exact).abs() < 1e-12 {
            return exact;
        }
    }
    x
}

/// The thesis's special cases of the many-DOF laws with an impedance
/// (CONTROL.md 2.6, 2.7), where posture-dependent force gains make the law
/// read no acceleration, or no force, at all. No constant gain gives them,
/// so each is its own form of the law, with the cancelled terms left out
/// (so that the generated controller does not read those signals).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpecialCase {
    /// Task space: `K_mf = 2 Lambda_m M^-1 - E`, `K_sf = 2 Lambda_s M^-1 - E`
    /// (`Lambda = J^-T M J^-1`, the arm's inertia on the task rows) in
    /// (5.20)-(5.21); joint space (L1772): `G_mf = 2 M_m M~^-1 - E`, `G_sf =
    /// 2 M_s M~^-1 - E` in (5.39)-(5.40). No acceleration is read; the
    /// designed properties are those of the law, for any `A`.
    NoAcceleration,
    /// Joint space only (L1772): `G_mf = G_sf = 0`, `A~ = 2 M_ms^-1` with
    /// `M_m = M_s = M_ms` in (5.39)-(5.40). No force is read; (5.37) and
    /// (5.38) (with that `A~`) hold exactly where both arms have the same
    /// `M` (one robot file, `q_m = q_s`), to first order in `e` elsewhere.
    NoForce,
}

impl SpecialCase {
    /// The pair file's name of the case.
    pub fn name(self) -> &'static str {
        match self {
            SpecialCase::NoAcceleration => "no_acceleration",
            SpecialCase::NoForce => "no_force",
        }
    }
}

/// A task-space law: ideal response III (5.15)-(5.16) without an impedance,
/// the intervenient law (5.20)-(5.21) with one.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskLaw<S> {
    /// The gains (with a special case, `k_mf` and `k_sf` are not used).
    pub gains: TaskGains<S>,
    /// The intervenient impedance, if any.
    pub impedance: Option<Impedance<S>>,
    /// The slave's map into the master's space.
    pub correspondence: Correspondence,
    /// [`SpecialCase::NoAcceleration`] (with an impedance), or the law as written.
    pub special: Option<SpecialCase>,
}

/// One arm's part of a task-space law: its reference acceleration on the
/// task rows and the wrench its inverse dynamics takes.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference<S> {
    /// `a_ref` on the task rows (the arm's own space).
    pub acceleration: Vec<S>,
    /// The ID wrench `w` (6, world coordinates at the tool point), the
    /// complement of CONTROL.md 1.5 included.
    pub wrench: [S; 6],
}

/// The references of a task-space law (CONTROL.md 2.6, 2.9), with the
/// complement wrench of 1.5 on the components outside the task:
///
/// ```text
/// Phi     = M^ xdd_ms + B^ xd_ms + C^ (x_ms - x_ref)
/// a_m^ref = xdd_ms - K1 e_y'/2 - K2 e_y/2 + A_lam f_ms/2
/// a_s^ref = xdd_ms + K1 e_y'/2 + K2 e_y/2 - A_lam f_ms/2
/// w_m     = -[(E + K_mf) Phi/2 + K_mf (f_ms - f_m) + f_ms] - Sbar f_m
/// w_s     =   -(E + K_sf) Phi/2 + K_sf (f_ms - f_s) + f_ms + Sbar f_s
/// ```
///
/// Designed property (with exact models): (5.18) `f_m - f_s = M^ xdd_ms + B^
/// xd_ms + C^ (x_ms - x_ref)` and (5.19) `e_y'' + K1 e_y' + K2 e_y = A_lam
/// f_ms` on the task components; without an impedance (5.9) `f_m = f_s` and
/// (5.12) `e_y'' + K1 e_y' + K2 e_y = 0`.
///
/// [`SpecialCase::NoAcceleration`]: with `(E + K_mf)/2 = Lambda_m M^-1` the
/// master's `Lambda_m xdd_ms` (through its inverse dynamics) and `-Lambda_m
/// M^-1 M^ xdd_ms` (in `Phi`) cancel, and likewise the slave's, leaving
///
/// ```text
/// w       = M^-1 (B^ xd_ms + C^ (x_ms - x_ref) + f_s - f_m)
/// a_m^ref = -K1 e_y'/2 - K2 e_y/2 + A_lam f_ms/2 - w,   w_m = -f_m
/// a_s^ref =  K1 e_y'/2 + K2 e_y/2 - A_lam f_ms/2 - w,   w_s =  f_s
/// ```
///
/// (`-w` is the intervenient object's acceleration under the two forces;
/// each arm follows it, corrected by the error dynamics). The same
/// properties (5.18)-(5.19) hold.
pub fn task_references<S: Scalar>(
    law: &TaskLaw<S>,
    task: &Task,
    [m, s]: [&Motion<S>; 2],
    [fm, fs]: [&[S; 6]; 2],
) -> [Reference<S>; 2] {
    S::section(Section::BilateralLaw);
    let map = &law.correspondence;
    let (zp, zf) = (map.scale.position, map.scale.force);
    let c = S::constant;
    let half = c(0.5);
    // The slave in the master's space.
    let zeta_motion = |k: usize| if k < 3 { zp } else { 1.0 };
    let rs = s.kinematics.tool.rotation.mul_mat(&Mat3::constant_rows(map.turn));
    let ps = s.kinematics.tool.position * c(zp) + Vec3::constant(map.offset);
    let (pm, rm) = (m.kinematics.tool.position, m.kinematics.tool.rotation);
    let vs: [S; 6] = std::array::from_fn(|k| s.velocity[k] * c(zeta_motion(k)));
    let fs: [S; 6] = std::array::from_fn(|k| fs[k] * c(zf));
    let e_p = pm - ps;
    let e_o = orientation_error(&rm, &rs);
    let e = [e_p.x, e_p.y, e_p.z, e_o.x, e_o.y, e_o.z];
    let ed: [S; 6] = std::array::from_fn(|k| m.velocity[k] - vs[k]);
    let f_ms: [S; 6] = std::array::from_fn(|k| (fm[k] + fs[k]) * half);
    // The intervenient damper's and spring's displacements: xd_ms and x_ms - x_ref.
    let spring = |z: &Impedance<S>| -> ([S; 6], [S; 6]) {
        let xd_ms = std::array::from_fn(|k| (m.velocity[k] + vs[k]) * half);
        let p_rest = (pm + ps) * half - z.rest.position;
        let o_rest = (orientation_error(&rm, &z.rest.rotation) + orientation_error(&rs, &z.rest.rotation)) * half;
        (xd_ms, [p_rest.x, p_rest.y, p_rest.z, o_rest.x, o_rest.y, o_rest.z])
    };
    if let (Some(SpecialCase::NoAcceleration), Some(z)) = (law.special, &law.impedance) {
        // Phi's xdd_ms term cancels: the acceleration is not read.
        let g = &law.gains;
        let (xd_ms, x_rest) = spring(z);
        let (mut am, mut as_) = (Vec::with_capacity(task.len()), Vec::with_capacity(task.len()));
        for (k, &r) in task.rows().iter().enumerate() {
            let correction = (g.k1[k] * ed[r] + g.k2[k] * e[r]) * half;
            let w = (z.b[k] * xd_ms[r] + z.c[k] * x_rest[r] + fs[r] - fm[r]) / z.m[k];
            let lambda_f = z.lambda[k] * f_ms[r] * half;
            am.push(-correction + lambda_f - w);
            as_.push((correction - lambda_f - w) * c(1.0 / zeta_motion(r)));
        }
        // The wrenches: -f_m and f_s on every component (the task's and the complement's).
        return [
            Reference {
                acceleration: am,
                wrench: std::array::from_fn(|k| -fm[k]),
            },
            Reference {
                acceleration: as_,
                wrench: fs.map(|w| w * c(1.0 / zf)),
            },
        ];
    }
    let xdds: [S; 6] = std::array::from_fn(|k| s.acceleration[k] * c(zeta_motion(k)));
    let xdd_ms: [S; 6] = std::array::from_fn(|k| (m.acceleration[k] + xdds[k]) * half);
    // Phi, and the impedance's acceleration term, on the task rows.
    let (phi, lambda_f): (Vec<S>, Vec<S>) = match &law.impedance {
        None => (vec![c(0.0); task.len()], vec![c(0.0); task.len()]),
        Some(z) => {
            let (xd_ms, x_rest) = spring(z);
            task.rows()
                .iter()
                .enumerate()
                .map(|(k, &r)| {
                    let phi = z.m[k] * xdd_ms[r] + z.b[k] * xd_ms[r] + z.c[k] * x_rest[r];
                    (phi, z.lambda[k] * f_ms[r] * half)
                })
                .unzip()
        }
    };
    let g = &law.gains;
    let mut am = Vec::with_capacity(task.len());
    let mut as_ = Vec::with_capacity(task.len());
    // The components outside the task: the measured wrench cancelled (1.5).
    let mut wm: [S; 6] = std::array::from_fn(|k| -fm[k]);
    let mut ws: [S; 6] = fs;
    for (k, &r) in task.rows().iter().enumerate() {
        let correction = (g.k1[k] * ed[r] + g.k2[k] * e[r]) * half;
        am.push(xdd_ms[r] - correction + lambda_f[k]);
        as_.push((xdd_ms[r] + correction - lambda_f[k]) * c(1.0 / zeta_motion(r)));
        let one = c(1.0);
        wm[r] = -((one + g.k_mf[k]) * phi[k] * half + g.k_mf[k] * (f_ms[r] - fm[r]) + f_ms[r]);
        ws[r] = -((one + g.k_sf[k]) * phi[k] * half) + g.k_sf[k] * (f_ms[r] - fs[r]) + f_ms[r];
    }
    let ws = ws.map(|w| w * c(1.0 / zf));
    [
        Reference {
            acceleration: am,
            wrench: wm,
        },
        Reference {
            acceleration: as_,
            wrench: ws,
        },
    ]
}

/// The joint-space (isomorphic) laws' gains, one entry per joint (the
/// diagonals of Gamma_1, Gamma_2, Gamma_mf, Gamma_sf).
#[derive(Clone, Debug, PartialEq)]
pub struct JointGains<S> {
    /// Gamma_1 (1/s).
    pub g1: Vec<S>,
    /// Gamma_2 (1/s^2).
    pub g2: Vec<S>,
    /// Gamma_mf.
    pub g_mf: Vec<S>,
    /// Gamma_sf.
    pub g_sf: Vec<S>,
}

/// The virtual arm of (5.39)-(5.40): its model (the same kinematics; `M~`
/// and `h~` are its inverse dynamics, evaluated as its file is written: the
/// thesis's `h~` has no gravity) and the diagonals `B~`, `C~`, `A~` with the
/// spring's rest `q_ref`.
#[derive(Clone, Debug)]
pub struct VirtualArm<S> {
    /// The virtual arm's model.
    pub model: Model<S>,
    /// B~.
    pub b: Vec<S>,
    /// C~.
    pub c: Vec<S>,
    /// A~.
    pub lambda: Vec<S>,
    /// q_ref.
    pub rest: Vec<S>,
}

/// A joint-space law for arms of the same kinematics: (5.35)-(5.36) without
/// a virtual arm, (5.39)-(5.40) with one.
#[derive(Clone, Debug)]
pub struct IsomorphicLaw<S> {
    /// The gains (with a special case, `g_mf` and `g_sf` are not used).
    pub gains: JointGains<S>,
    /// The virtual arm, if any.
    pub virtual_arm: Option<VirtualArm<S>>,
    /// A [`SpecialCase`] (with a virtual arm; [`SpecialCase::NoForce`]
    /// does not use `A~` either), or the law as written.
    pub special: Option<SpecialCase>,
}

/// One arm's part of a joint-space law: its reference acceleration `eta` and
/// the joint torques added to `ID(q, qd, eta, 0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct JointReference<S> {
    /// `eta`.
    pub acceleration: Vec<S>,
    /// The added joint torques.
    pub torques: Vec<S>,
}

/// The references of a joint-space law (CONTROL.md 2.7):
///
/// ```text
/// tau_f = J^T f (each arm's own J),  tau_fms = (tau_fm + tau_fs)/2,  e = q_m - q_s
/// Psi   = M~(q_ms) qdd_ms + h~(q_ms, qd_ms) + B~ qd_ms + C~ (q_ms - q_ref)
/// eta_m = qdd_ms - G1 e'/2 - G2 e/2 + A~ tau_fms/2,   eta_s = qdd_ms + G1 e'/2 + G2 e/2 - A~ tau_fms/2
/// tau_m = ID_m(q_m, qd_m, eta_m, 0) - (E + G_mf) Psi/2 - G_mf (tau_fms - tau_fm) - tau_fms
/// tau_s = ID_s(q_s, qd_s, eta_s, 0) - (E + G_sf) Psi/2 + G_sf (tau_fms - tau_fs) + tau_fms
/// ```
///
/// Designed property: (5.37) `J_m^T f_m - J_s^T f_s = M~ qdd_ms + h~ + B~
/// qd_ms + C~ (q_ms - q_ref)` and (5.38) `e'' + G1 e' + G2 e = A~ tau_fms`;
/// without a virtual arm (5.28) `J_s^T f_s = J_m^T f_m` and (5.31) `e'' + G1
/// e' + G2 e = 0`.
///
/// The special cases (L1772), with `c = G1 e'/2 + G2 e/2`:
///
/// ```text
/// no_acceleration  w = M~^-1 (h~ + B~ qd_ms + C~ (q_ms - q_ref) + tau_fs - tau_fm)
///                  eta_m = -c + A~ tau_fms/2 - w, added -tau_fm;  eta_s = c - A~ tau_fms/2 - w, added tau_fs
/// no_force         eta_m = qdd_ms - c, added -Psi/2;  eta_s = qdd_ms + c, added -Psi/2
/// ```
///
/// (`-w` is the virtual arm's forward dynamics under the two arms' joint
/// forces; the `M_m qdd_ms` of `ID_m` and `-M_m M~^-1 M~ qdd_ms` cancel. In
/// `no_force`, `A~ tau_fms/2 = M_m^-1 tau_fms` cancels `tau_fms`.)
pub fn isomorphic_references<S: Scalar>(
    law: &IsomorphicLaw<S>,
    [m, s]: [&Motion<S>; 2],
    [sm, ss]: [&Signals<S>; 2],
) -> [JointReference<S>; 2] {
    S::section(Section::BilateralLaw);
    let n = sm.q.len();
    let half = S::constant(0.5);
    if let (Some(case), Some(v)) = (law.special, &law.virtual_arm) {
        return isomorphic_special(case, &law.gains, v, [m, s], [sm, ss]);
    }
    let tau_fm = transpose_times(&m.jacobian, n, &sm.wrench);
    let tau_fs = transpose_times(&s.jacobian, n, &ss.wrench);
    let mid = |a: &[S], b: &[S]| -> Vec<S> { a.iter().zip(b).map(|(&x, &y)| (x + y) * half).collect() };
    let tau_fms = mid(&tau_fm, &tau_fs);
    let qdd_ms = mid(&sm.qdd, &ss.qdd);
    let (psi, lambda_f) = match &law.virtual_arm {
        None => (vec![S::zero(); n], vec![S::zero(); n]),
        Some(v) => {
            let (q_ms, qd_ms) = (mid(&sm.q, &ss.q), mid(&sm.qd, &ss.qd));
            let inertial = unified::inverse_dynamics(&v.model, &q_ms, &qd_ms, &qdd_ms, None);
            S::section(Section::BilateralLaw);
            let psi = (0..n)
                .map(|i| inertial[i] + v.b[i] * qd_ms[i] + v.c[i] * (q_ms[i] - v.rest[i]))
                .collect();
            let lambda_f = (0..n).map(|i| v.lambda[i] * tau_fms[i] * half).collect();
            (psi, lambda_f)
        }
    };
    let g = &law.gains;
    let one = S::one();
    let mut out = [(Vec::new(), Vec::new()), (Vec::new(), Vec::new())];
    for i in 0..n {
        let correction = (g.g1[i] * (sm.qd[i] - ss.qd[i]) + g.g2[i] * (sm.q[i] - ss.q[i])) * half;
        out[0].0.push(qdd_ms[i] - correction + lambda_f[i]);
        out[1].0.push(qdd_ms[i] + correction - lambda_f[i]);
        out[0]
            .1
            .push(-((one + g.g_mf[i]) * psi[i] * half) - g.g_mf[i] * (tau_fms[i] - tau_fm[i]) - tau_fms[i]);
        out[1]
            .1
            .push(-((one + g.g_sf[i]) * psi[i] * half) + g.g_sf[i] * (tau_fms[i] - tau_fs[i]) + tau_fms[i]);
    }
    out.map(|(acceleration, torques)| JointReference { acceleration, torques })
}

/// [`isomorphic_references`] in a [`SpecialCase`].
fn isomorphic_special<S: Scalar>(
    case: SpecialCase,
    g: &JointGains<S>,
    v: &VirtualArm<S>,
    [m, s]: [&Motion<S>; 2],
    [sm, ss]: [&Signals<S>; 2],
) -> [JointReference<S>; 2] {
    let n = sm.q.len();
    let half = S::constant(0.5);
    let mid = |a: &[S], b: &[S]| -> Vec<S> { a.iter().zip(b).map(|(&x, &y)| (x + y) * half).collect() };
    let (q_ms, qd_ms) = (mid(&sm.q, &ss.q), mid(&sm.qd, &ss.qd));
    let correction: Vec<S> = (0..n)
        .map(|i| (g.g1[i] * (sm.qd[i] - ss.qd[i]) + g.g2[i] * (sm.q[i] - ss.q[i])) * half)
        .collect();
    let spring = |i: usize| v.b[i] * qd_ms[i] + v.c[i] * (q_ms[i] - v.rest[i]);
    match case {
        SpecialCase::NoAcceleration => {
            let tau_fm = transpose_times(&m.jacobian, n, &sm.wrench);
            let tau_fs = transpose_times(&s.jacobian, n, &ss.wrench);
            let h = unified::inverse_dynamics(&v.model, &q_ms, &qd_ms, &vec![S::zero(); n], None);
            let mass = mass_matrix(&v.model, &q_ms);
            S::section(Section::BilateralLaw);
            let load: Vec<S> = (0..n).map(|i| h[i] + spring(i) + tau_fs[i] - tau_fm[i]).collect();
            let w = ldlt_solve(&mass, &load);
            let mut out = [(Vec::new(), Vec::new()), (Vec::new(), Vec::new())];
            for i in 0..n {
                let lambda_f = v.lambda[i] * (tau_fm[i] + tau_fs[i]) * half * half;
                out[0].0.push(-correction[i] + lambda_f - w[i]);
                out[0].1.push(-tau_fm[i]);
                out[1].0.push(correction[i] - lambda_f - w[i]);
                out[1].1.push(tau_fs[i]);
            }
            out.map(|(acceleration, torques)| JointReference { acceleration, torques })
        }
        SpecialCase::NoForce => {
            let qdd_ms = mid(&sm.qdd, &ss.qdd);
            let inertial = unified::inverse_dynamics(&v.model, &q_ms, &qd_ms, &qdd_ms, None);
            S::section(Section::BilateralLaw);
            let half_psi: Vec<S> = (0..n).map(|i| -((inertial[i] + spring(i)) * half)).collect();
            let eta = |sign: f64| -> Vec<S> { (0..n).map(|i| qdd_ms[i] + S::constant(sign) * correction[i]).collect() };
            [
                JointReference {
                    acceleration: eta(-1.0),
                    torques: half_psi.clone(),
                },
                JointReference {
                    acceleration: eta(1.0),
                    torques: half_psi,
                },
            ]
        }
    }
}

/// The torques `ID(q, qd, qdd, w)` of an arm whose kinematics at `(q, qd)`
/// are `motion`.
pub fn arm_torques<S: Scalar>(
    model: &Model<S>,
    motion: &Motion<S>,
    qd: &[S],
    qdd: &[S],
    wrench: Option<&[S; 6]>,
) -> Vec<S> {
    S::section(Section::BilateralTorques);
    let w = wrench.map(|w| Wrench::from_array(*w));
    unified::torques(
        model,
        &motion.kinematics,
        &motion.jacobian,
        &motion.rates,
        qd,
        qdd,
        w.as_ref(),
    )
}

/// A pair's law, any of the thesis's.
#[derive(Clone, Debug)]
pub enum Law<S> {
    /// A 1-DOF law (arms of one joint).
    OneDof(OneDofLaw<S>, Scale),
    /// A task-space law.
    Task(TaskLaw<S>),
    /// A joint-space law (arms of the same kinematics).
    Isomorphic(IsomorphicLaw<S>),
}

/// A pair as the generic laws take it: the two arms' models, the task of
/// the task-space laws, the law, and the damping of their solves.
#[derive(Clone, Debug)]
pub struct Pair {
    /// The master's model.
    pub master: Model<f64>,
    /// The slave's model.
    pub slave: Model<f64>,
    /// The controlled components (task-space laws).
    pub task: Task,
    /// The law.
    pub law: Law<f64>,
    /// The singularity-robust inverse of the task-space laws' solves.
    pub damping: Damping,
}

/// One cycle's torques.
#[derive(Clone, Debug, PartialEq)]
pub struct Torques {
    /// The master's joint torques (forces).
    pub master: Vec<f64>,
    /// The slave's.
    pub slave: Vec<f64>,
}

/// The generic law: both arms' torques for their signals, or `None` where
/// a state does not fit the arms (wrong lengths, an arm too large for the
/// solve).
pub fn control(pair: &Pair, master: &Signals<f64>, slave: &Signals<f64>) -> Option<Torques> {
    let fits = |model: &Model<f64>, s: &Signals<f64>| {
        let n = model.dof();
        s.q.len() == n && s.qd.len() == n && s.qdd.len() == n
    };
    if !fits(&pair.master, master) || !fits(&pair.slave, slave) {
        return None;
    }
    let models = [&pair.master, &pair.slave];
    let signals = [master, slave];
    match &pair.law {
        Law::OneDof(law, scale) => {
            let (m, s) = one_dof_torques(law, models, master, slave, scale);
            Some(Torques {
                master: vec![m],
                slave: vec![s],
            })
        }
        Law::Task(law) => {
            let motions = [motion(models[0], master), motion(models[1], slave)];
            let refs = task_references(
                law,
                &pair.task,
                [&motions[0], &motions[1]],
                [&master.wrench, &slave.wrench],
            );
            let mut tau = Vec::with_capacity(2);
            for k in 0..2 {
                let rows = motions[k].jacobian.rows();
                let j: Vec<Vec<f64>> = pair.task.rows().iter().map(|&r| rows[r].clone()).collect();
                let rhs: Vec<f64> = pair
                    .task
                    .rows()
                    .iter()
                    .zip(&refs[k].acceleration)
                    .map(|(&r, a)| a - motions[k].jdot_qdot[r])
                    .collect();
                let (qdd, _, _) = solve_sized(&j, &rhs, &pair.damping)?;
                tau.push(arm_torques(
                    models[k],
                    &motions[k],
                    &signals[k].qd,
                    &qdd,
                    Some(&refs[k].wrench),
                ));
            }
            let slave = tau.pop()?;
            Some(Torques {
                master: tau.pop()?,
                slave,
            })
        }
        Law::Isomorphic(law) => {
            let motions = [motion(models[0], master), motion(models[1], slave)];
            let refs = isomorphic_references(law, [&motions[0], &motions[1]], signals);
            let tau = |k: usize| -> Vec<f64> {
                let id = arm_torques(models[k], &motions[k], &signals[k].qd, &refs[k].acceleration, None);
                id.iter().zip(&refs[k].torques).map(|(a, b)| a + b).collect()
            };
            Some(Torques {
                master: tau(0),
                slave: tau(1),
            })
        }
    }
}
