//! The thesis's unified computation (7.40)-(7.61): inverse dynamics in base
//! coordinates, sharing its terms with the kinematics, and all outputs of one
//! state in one pass.
//!
//! Forward part, i = 1..n, everything in world coordinates:
//!
//! - (7.40) `0v'dot_i = 0v'dot_{i-1} + 0beta_i qddot_i + 0xi_i`: acceleration of the
//!   point of link i that coincides with the tool point;
//! - (7.41) `0omegadot_i = 0omegadot_{i-1} + 0gamma_i qddot_i + 0eta_i`;
//! - (7.43), (7.44) `0t_i = 0A_i is_i - 0h_i`: from the tool point to the centre of mass;
//! - (7.42) `0vdot^_i = 0omegadot_i x 0t_i + 0omega_i x (0omega_i x 0t_i) + 0v'dot_i + g~`,
//!   where `g~ = -gravity` (gravity enters as a base acceleration);
//! - (7.45), (7.46) `F_i = m_i 0vdot^_i`, `N_i = 0A_i I_i iA_0 0omegadot_i + 0omega_i x (0A_i I_i iA_0 0omega_i)`;
//! - (7.50), (7.51) `F'_i = F_i`, `N'_i = N_i + 0t_i x F_i`: the same wrench, at the tool point.
//!
//! Backward part, i = n..1: (7.60), (7.61) `F*_i = F*_{i+1} + F'_i`,
//! `N*_i = N*_{i+1} + N'_i` from `F*_{n+1} = f_{n+1}`, `N*_{n+1} = n_{n+1}` (the tip
//! wrench), and (7.59) `tau_i = 0beta_i . F*_i + 0gamma_i . N*_i + b_i qdot_i`.

use super::jacobian::{Jacobian, Rates};
use super::kinematics::{Kinematics, kinematics};
use super::mass_matrix::composite_mass_matrix;
use super::{Model, Pose, Wrench};
use crate::scalar::{LinkPart, Scalar, Section};
use crate::spatial::Vec3;

/// Joint torques (forces) for `qdd` at `(q, qd)` with the tool applying `wrench`.
pub fn inverse_dynamics<S: Scalar>(
    model: &Model<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    wrench: Option<&Wrench<S>>,
) -> Vec<S> {
    let kin = kinematics(model, q);
    let jac = Jacobian::from_kinematics(model, &kin);
    let rates = Rates::new(&jac, qd);
    torques(model, &kin, &jac, &rates, qd, qdd, wrench)
}

/// (7.40)-(7.61) from the kinematic terms already computed, with (7.42)'s
/// `wd x t + w x (w x t)` through the acceleration operator.
pub fn torques<S: Scalar>(
    model: &Model<S>,
    kin: &Kinematics<S>,
    jac: &Jacobian<S>,
    rates: &Rates<S>,
    qd: &[S],
    qdd: &[S],
    wrench: Option<&Wrench<S>>,
) -> Vec<S> {
    torques_in_form(model, kin, jac, rates, qd, qdd, wrench, true)
}

/// As [`torques`]; with `acceleration_operator` false, (7.42) is taken as
/// written (two cross products), as the thesis counts it.
#[allow(clippy::too_many_arguments)]
pub fn torques_in_form<S: Scalar>(
    model: &Model<S>,
    kin: &Kinematics<S>,
    jac: &Jacobian<S>,
    rates: &Rates<S>,
    qd: &[S],
    qdd: &[S],
    wrench: Option<&Wrench<S>>,
    acceleration_operator: bool,
) -> Vec<S> {
    let n = model.dof();
    assert!(qd.len() == n && qdd.len() == n, "qd or qdd has the wrong length");
    let tip = kin.tool.position;
    let mut vdot = Vec3::zero();
    let mut wdot = Vec3::zero();
    let mut tip_wrenches = Vec::with_capacity(n);
    for (i, link) in model.links.iter().enumerate() {
        S::section(Section::Link {
            link: i,
            part: LinkPart::ForwardDynamics,
        });
        vdot = vdot + jac.beta[i] * qdd[i] + rates.xi[i]; // (7.40)
        wdot = wdot + jac.gamma[i] * qdd[i] + rates.eta[i]; // (7.41)
        let w = rates.omega[i + 1];
        let frame = &kin.frames[i];
        let s = frame.rotation.mul_vec(link.com); // (7.44)
        let h = tip - frame.position; // 0h_i
        let t = s - h; // (7.43)
        let relative = if acceleration_operator {
            crate::spatial::acceleration_operator(w, wdot).mul_vec(t)
        } else {
            wdot.cross(t) + w.cross(w.cross(t))
        };
        let accel = relative + vdot - model.gravity; // (7.42)
        let force = accel * link.mass; // (7.45)
        let inertia_times = |v: Vec3<S>| {
            frame
                .rotation
                .mul_vec(link.inertia.mul_vec(frame.rotation.tr_mul_vec(v)))
        };
        let moment = inertia_times(wdot) + w.cross(inertia_times(w)); // (7.46)
        tip_wrenches.push((force, moment + t.cross(force))); // (7.50), (7.51)
    }
    let (mut f_star, mut n_star) = match wrench {
        Some(w) => (w.force, w.moment),
        None => (Vec3::zero(), Vec3::zero()),
    };
    let mut tau = vec![S::zero(); n];
    for i in (0..n).rev() {
        S::section(Section::Link {
            link: i,
            part: LinkPart::JointTorque,
        });
        f_star = f_star + tip_wrenches[i].0; // (7.60)
        n_star = n_star + tip_wrenches[i].1; // (7.61)
        tau[i] = jac.beta[i].dot(f_star) + jac.gamma[i].dot(n_star) + model.links[i].viscous * qd[i]; // (7.59)
    }
    tau
}

/// Everything the control cycle needs for one state, computed once.
#[derive(Clone, Debug)]
pub struct Unified<S> {
    /// Tool pose.
    pub pose: Pose<S>,
    /// Jacobian of the tool point.
    pub jacobian: Jacobian<S>,
    /// `J qdot`.
    pub velocity: [S; 6],
    /// `Jdot qdot`.
    pub jdot_qdot: [S; 6],
    /// Inverse dynamics torques.
    pub tau: Vec<S>,
    /// Joint-space inertia matrix, rows.
    pub mass_matrix: Vec<Vec<S>>,
}

/// The thesis's unified computation (Table 7.2 Case B): DK, J, J qdot, Jdot qdot,
/// inverse dynamics and M(q) sharing every common term.
pub fn unified<S: Scalar>(model: &Model<S>, q: &[S], qd: &[S], qdd: &[S], wrench: Option<&Wrench<S>>) -> Unified<S> {
    let kin = kinematics(model, q);
    let jac = Jacobian::from_kinematics(model, &kin);
    let rates = Rates::new(&jac, qd);
    let tau = torques(model, &kin, &jac, &rates, qd, qdd, wrench);
    let mass_matrix = composite_mass_matrix(model, &kin, &jac);
    Unified {
        pose: kin.tool,
        velocity: rates.tip_velocity(),
        jdot_qdot: rates.jdot_qdot(),
        jacobian: jac,
        tau,
        mass_matrix,
    }
}
