//! Resolved acceleration control, thesis (7.4)-(7.10) and (8.1)-(8.2): every
//! sampling period, from the joint state and the desired motion of the tool,
//! the joint torques that make the tool's error obey `e'' + K1 e' + K2 e = 0`.
//!
//! With `r = [p; orientation]` the tool's pose and `rd = J qd` its velocity
//! (world coordinates, linear on top):
//!
//! - the error `e = [p_d - p; e_o(R_d, R)]` (7.9)-(7.10), and `e' = rd_d - rd`;
//! - the adjusted acceleration (7.4) `rdd_adj = rdd_d + K1 e' + K2 e`, with
//!   `K1`, `K2` diagonal;
//! - the joint acceleration (7.8) from `J qdd = rdd_adj - Jdot qd` on the task
//!   rows ([`super::solve`]);
//! - the torques (8.2): the inverse dynamics at `(q, qd, qdd)` with the tip
//!   wrench.
//!
//! The cycle is split where the solve is: [`prepare`] (over any [`Scalar`],
//! recorded and emitted like the recursions) gives `J` and the right-hand
//! side on the task rows, the numeric solve gives `qdd`, [`torques`] (over any
//! [`Scalar`] again) gives `tau` from the kinematic terms already computed.
//! [`cycle`] is all three with `f64`, the generic reference.

use super::Task;
use super::solve::Damping;
use super::solve_sized;
use crate::recursions::jacobian::{Jacobian, Rates};
use crate::recursions::kinematics::{Kinematics, kinematics};
use crate::recursions::{Mat3, Model, Vec3, Wrench, unified};
use crate::scalar::{Scalar, Section};

/// The desired motion of the tool frame, world coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target<S> {
    /// Position of the tool point (m).
    pub position: Vec3<S>,
    /// Orientation of the tool frame (its columns are the tool's axes).
    pub rotation: Mat3<S>,
    /// Velocity `[v; omega]` (m/s, rad/s).
    pub velocity: [S; 6],
    /// Acceleration `[a; omegadot]`: the classical acceleration of the tool point.
    pub acceleration: [S; 6],
}

/// The diagonals of `K1` (1/s) and `K2` (1/s^2) of (7.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains<S> {
    /// Velocity gains.
    pub k1: [S; 6],
    /// Position gains.
    pub k2: [S; 6],
}

/// The orientation error (7.9)-(7.10): with `dA = R_d R^T`,
/// `e_o = 1/2 [dA_21 - dA_12, dA_02 - dA_20, dA_10 - dA_01]` (rows and columns
/// from 0; the thesis's `1/2 [Do_z - Da_y, Da_x - Dn_z, Dn_y - Do_x]`). If
/// `R_d = Rot(k, phi) R`, it is `sin(phi) k`: it plays the part of `r_d - r`.
pub fn orientation_error<S: Scalar>(desired: &Mat3<S>, current: &Mat3<S>) -> Vec3<S> {
    let (d, c) = (desired.rows(), current.rows());
    // dA_rc = row r of R_d . row c of R
    let da = |r: usize, k: usize| d[r][0] * c[k][0] + d[r][1] * c[k][1] + d[r][2] * c[k][2];
    let half = S::constant(0.5);
    Vec3::new(
        (da(2, 1) - da(1, 2)) * half,
        (da(0, 2) - da(2, 0)) * half,
        (da(1, 0) - da(0, 1)) * half,
    )
}

/// What [`prepare`] computes: the kinematic terms the torques reuse, and the
/// system `J qdd = rhs` on the task rows.
#[derive(Clone, Debug)]
pub struct Prepared<S> {
    /// The link frames and the tool pose.
    pub kinematics: Kinematics<S>,
    /// The Jacobian (all six rows).
    pub jacobian: Jacobian<S>,
    /// The rate terms (J qd, Jdot qd and those the inverse dynamics reuses).
    pub rates: Rates<S>,
    /// `e = [p_d - p; e_o]` (7.9)-(7.10).
    pub error: [S; 6],
    /// `rdd_adj` (7.4).
    pub acceleration: [S; 6],
    /// The task rows of `J`.
    pub task_jacobian: Vec<Vec<S>>,
    /// The task rows of `rdd_adj - Jdot qd`.
    pub rhs: Vec<S>,
}

/// The cycle up to the solve: kinematics, error, adjusted acceleration, and
/// the task rows of `J` and of `rdd_adj - Jdot qd`.
pub fn prepare<S: Scalar>(
    model: &Model<S>,
    task: &Task,
    q: &[S],
    qd: &[S],
    target: &Target<S>,
    gains: &Gains<S>,
) -> Prepared<S> {
    let kin = kinematics(model, q);
    let jac = Jacobian::from_kinematics(model, &kin);
    let rates = Rates::new(&jac, qd);
    let velocity = rates.tip_velocity();
    let jdot_qdot = rates.jdot_qdot();
    S::section(Section::OrientationError);
    let p = kin.tool.position;
    let e_o = orientation_error(&target.rotation, &kin.tool.rotation);
    let e_p = target.position - p;
    let error = [e_p.x, e_p.y, e_p.z, e_o.x, e_o.y, e_o.z];
    S::section(Section::AdjustedAcceleration);
    let acceleration: [S; 6] = std::array::from_fn(|k| {
        target.acceleration[k] + gains.k1[k] * (target.velocity[k] - velocity[k]) + gains.k2[k] * error[k]
    });
    let rows = jac.rows();
    let task_jacobian = task.rows().iter().map(|&r| rows[r].clone()).collect();
    let rhs = task.rows().iter().map(|&r| acceleration[r] - jdot_qdot[r]).collect();
    Prepared {
        kinematics: kin,
        jacobian: jac,
        rates,
        error,
        acceleration,
        task_jacobian,
        rhs,
    }
}

/// The torques (8.2) at `qdd`, with the tool applying `wrench`: the thesis's
/// unified inverse dynamics, reusing the kinematic terms of [`prepare`].
pub fn torques<S: Scalar>(model: &Model<S>, prepared: &Prepared<S>, qd: &[S], qdd: &[S], wrench: &Wrench<S>) -> Vec<S> {
    let p = prepared;
    unified::torques(model, &p.kinematics, &p.jacobian, &p.rates, qd, qdd, Some(wrench))
}

/// One cycle's results.
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// Joint torques (forces).
    pub tau: Vec<f64>,
    /// Joint accelerations from (7.8).
    pub qdd: Vec<f64>,
    /// `rdd_adj` (7.4).
    pub acceleration: [f64; 6],
    /// `e = [p_d - p; e_o]`.
    pub error: [f64; 6],
    /// Yoshikawa's manipulability of the task rows, `sqrt(det(J J^T))`.
    pub manipulability: f64,
    /// The damping `k^2` of the singularity-robust inverse (0 away from singularities).
    pub damping: f64,
}

/// The whole cycle with `f64`: the generic reference the generated `rac` is
/// checked against. `model.dof()` joints (at most 8), `task` rows; `None` if
/// the task has more rows than the arm has joints or the state has the wrong length.
#[allow(clippy::too_many_arguments)]
pub fn cycle(
    model: &Model<f64>,
    task: &Task,
    damping: &Damping,
    q: &[f64],
    qd: &[f64],
    wrench: &Wrench<f64>,
    target: &Target<f64>,
    gains: &Gains<f64>,
) -> Option<Cycle> {
    let n = model.dof();
    if q.len() != n || qd.len() != n || task.len() > n || task.is_empty() {
        return None;
    }
    let prepared = prepare(model, task, q, qd, target, gains);
    let (qdd, manipulability, k2) = solve_sized(&prepared.task_jacobian, &prepared.rhs, damping)?;
    let tau = torques(model, &prepared, qd, &qdd, wrench);
    Some(Cycle {
        tau,
        qdd,
        acceleration: prepared.acceleration,
        error: prepared.error,
        manipulability,
        damping: k2,
    })
}
