//! The Jacobian (7.14)-(7.16), the tip velocity (7.17)-(7.20) and Jdot*qdot (7.21)-(7.24).
//!
//! All in world coordinates, for the tool point. Column i of the Jacobian is
//! `[beta_i; gamma_i]`: for a revolute joint `gamma_i = z_i` (the joint axis) and
//! `beta_i = gamma_i x h_i`, `h_i` the vector from the axis to the tool point; for
//! a prismatic joint `gamma_i = 0` and `beta_i = z_i`.

use super::Model;
use super::kinematics::{Kinematics, kinematics};
use crate::model::JointKind;
use crate::scalar::{LinkPart, Scalar, Section};
use crate::spatial::Vec3;

/// The Jacobian by columns: linear (beta) and angular (gamma) parts.
#[derive(Clone, Debug)]
pub struct Jacobian<S> {
    /// `0beta_i`, the tool point's velocity per unit rate of joint i.
    pub beta: Vec<Vec3<S>>,
    /// `0gamma_i`, the angular velocity per unit rate of joint i.
    pub gamma: Vec<Vec3<S>>,
}

impl<S: Scalar> Jacobian<S> {
    /// (7.15), (7.16) from the joint axes and the tool point.
    pub fn from_kinematics<M>(model: &Model<M>, kin: &Kinematics<S>) -> Jacobian<S> {
        let tip = kin.tool.position;
        let (beta, gamma) = model
            .links
            .iter()
            .zip(&kin.axes)
            .enumerate()
            .map(|(i, (link, ax))| {
                S::section(Section::Link {
                    link: i,
                    part: LinkPart::JacobianColumn,
                });
                match link.kind {
                    JointKind::Revolute => (ax.axis.cross(tip - ax.point), ax.axis),
                    JointKind::Prismatic => (ax.axis, Vec3::zero()),
                }
            })
            .unzip();
        Jacobian { beta, gamma }
    }

    /// Column `i` as `[beta; gamma]`.
    pub fn column(&self, i: usize) -> [S; 6] {
        let (b, g) = (self.beta[i], self.gamma[i]);
        [b.x, b.y, b.z, g.x, g.y, g.z]
    }

    /// Rows of the 6 x n matrix.
    pub fn rows(&self) -> Vec<Vec<S>> {
        (0..6)
            .map(|r| (0..self.beta.len()).map(|c| self.column(c)[r]).collect())
            .collect()
    }
}

/// The rate terms shared by the velocity, Jdot*qdot and inverse dynamics.
#[derive(Clone, Debug)]
pub struct Rates<S> {
    /// `0beta~_i = 0beta_i qdot_i` (7.17).
    pub beta_rate: Vec<Vec3<S>>,
    /// `0gamma~_i = 0gamma_i qdot_i` (7.18).
    pub gamma_rate: Vec<Vec3<S>>,
    /// `0omega_i`, i = 0..n (7.20); `omega[0] = 0`.
    pub omega: Vec<Vec3<S>>,
    /// `0v'_n`, the tool point's linear velocity (7.19).
    pub velocity: Vec3<S>,
    /// `0xi_i = (0omega_{i-1} + 0omega_i) x 0beta~_i` (7.23).
    pub xi: Vec<Vec3<S>>,
    /// `0eta_i = 0omega_{i-1} x 0gamma~_i` (7.24).
    pub eta: Vec<Vec3<S>>,
}

impl<S: Scalar> Rates<S> {
    /// (7.17)-(7.20), (7.23), (7.24).
    pub fn new(jac: &Jacobian<S>, qd: &[S]) -> Rates<S> {
        let n = qd.len();
        S::section(Section::VelocityTerms);
        let beta_rate: Vec<_> = jac.beta.iter().zip(qd).map(|(b, &r)| *b * r).collect();
        let gamma_rate: Vec<_> = jac.gamma.iter().zip(qd).map(|(g, &r)| *g * r).collect();
        let mut omega = vec![Vec3::zero()];
        let mut velocity = Vec3::zero();
        let (mut xi, mut eta) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for i in 0..n {
            let prev = omega[i];
            let next = prev + gamma_rate[i];
            velocity = velocity + beta_rate[i];
            xi.push((prev + next).cross(beta_rate[i]));
            eta.push(prev.cross(gamma_rate[i]));
            omega.push(next);
        }
        Rates {
            beta_rate,
            gamma_rate,
            omega,
            velocity,
            xi,
            eta,
        }
    }

    /// `J qdot = [0v_n; 0omega_n]` (7.5), (7.6).
    pub fn tip_velocity(&self) -> [S; 6] {
        let (v, w) = (self.velocity, *self.omega.last().expect("omega_0 is always present"));
        [v.x, v.y, v.z, w.x, w.y, w.z]
    }

    /// `Jdot qdot = [sum xi_i; sum eta_i]` (7.21), (7.22).
    pub fn jdot_qdot(&self) -> [S; 6] {
        S::section(Section::JdotQdot);
        let sum = |v: &[Vec3<S>]| v.iter().fold(Vec3::zero(), |a, b| a + *b);
        let (a, b) = (sum(&self.xi), sum(&self.eta));
        [a.x, a.y, a.z, b.x, b.y, b.z]
    }
}

/// The 6 x n Jacobian of the tool point, world coordinates.
pub fn jacobian<S: Scalar>(model: &Model<S>, q: &[S]) -> Jacobian<S> {
    Jacobian::from_kinematics(model, &kinematics(model, q))
}

/// `[v; omega]` of the tool frame, world coordinates.
pub fn tip_velocity<S: Scalar>(model: &Model<S>, q: &[S], qd: &[S]) -> [S; 6] {
    Rates::new(&jacobian(model, q), qd).tip_velocity()
}

/// `Jdot qdot`: the classical acceleration of the tool point (and angular
/// acceleration) at zero joint acceleration, world coordinates.
pub fn jdot_qdot<S: Scalar>(model: &Model<S>, q: &[S], qd: &[S]) -> [S; 6] {
    Rates::new(&jacobian(model, q), qd).jdot_qdot()
}
