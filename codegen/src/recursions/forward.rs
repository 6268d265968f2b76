//! Forward dynamics, for simulation: the joint accelerations a torque gives,
//! `qdd = M(q)^-1 (tau - h(q, qd) - J^T w)`, with the tool applying the
//! wrench `w` to the environment (so `ID(q, qd, qdd, w) = tau`). M is
//! factored by Cholesky (it is symmetric positive definite): no pivoting, no
//! branch, so it runs over any [`Scalar`].

use super::Wrench;
use super::jacobian::{Jacobian, Rates};
use super::kinematics::kinematics;
use super::mass_matrix::composite_mass_matrix;
use super::{Model, unified};
use crate::scalar::Scalar;

/// `qdd` with `ID(q, qd, qdd, wrench) = tau`.
pub fn forward_dynamics<S: Scalar>(
    model: &Model<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
    wrench: Option<&Wrench<S>>,
) -> Vec<S> {
    let n = model.dof();
    let kin = kinematics(model, q);
    let jac = Jacobian::from_kinematics(model, &kin);
    let rates = Rates::new(&jac, qd);
    // The torques at qdd = 0: h(q, qd) + J^T w.
    let zero = vec![S::zero(); n];
    let bias = unified::torques(model, &kin, &jac, &rates, qd, &zero, wrench);
    let m = composite_mass_matrix(model, &kin, &jac);
    let rhs: Vec<S> = tau.iter().zip(&bias).map(|(&t, &b)| t - b).collect();
    cholesky_solve(&m, &rhs)
}

/// `x` with `a x = b` for a symmetric positive definite `a` (rows), by
/// Cholesky: `a = L L^T`, then forward and back substitution.
pub fn cholesky_solve<S: Scalar>(a: &[Vec<S>], b: &[S]) -> Vec<S> {
    let n = b.len();
    let mut l = vec![vec![S::zero(); n]; n];
    for i in 0..n {
        for k in 0..=i {
            let mut s = a[i][k];
            for p in 0..k {
                s = s - l[i][p] * l[k][p];
            }
            l[i][k] = if i == k { s.sqrt() } else { s / l[k][k] };
        }
    }
    let mut y = b.to_vec();
    for i in 0..n {
        for p in 0..i {
            y[i] = y[i] - l[i][p] * y[p];
        }
        y[i] = y[i] / l[i][i];
    }
    for i in (0..n).rev() {
        for p in i + 1..n {
            y[i] = y[i] - l[p][i] * y[p];
        }
        y[i] = y[i] / l[i][i];
    }
    y
}
