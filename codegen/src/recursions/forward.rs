//! Forward dynamics, for simulation: the joint accelerations a torque gives,
//! `qdd = M(q)^-1 (tau - h(q, qd) - J^T w)`, with the tool applying the
//! wrench `w` to the environment (so `ID(q, qd, qdd, w) = tau`). M is
//! factored as `L D L^T` ([`ldlt_solve`]; it is symmetric positive definite):
//! no pivoting, no branch, no square root, so it runs over any [`Scalar`].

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
    ldlt_solve(&m, &rhs)
}

/// `x` with `a x = b` for a symmetric positive definite `a` (rows; an
/// inertia matrix), by the square-root-free Cholesky factorization
/// `a = L D L^T` (unit lower `L`, diagonal `D`) without pivoting, then forward
/// substitution, the division by `D` and back substitution: straight-line, so
/// that it records over the symbolic scalar (no branch on a value) and needs
/// no square root, and stable for such matrices.
pub fn ldlt_solve<S: Scalar>(a: &[Vec<S>], b: &[S]) -> Vec<S> {
    let n = b.len();
    let mut l = vec![vec![S::zero(); n]; n];
    let mut d = vec![S::zero(); n];
    for j in 0..n {
        let mut djj = a[j][j];
        for k in 0..j {
            djj = djj - l[j][k] * l[j][k] * d[k];
        }
        d[j] = djj;
        for i in j + 1..n {
            let mut x = a[i][j];
            for k in 0..j {
                x = x - l[i][k] * l[j][k] * d[k];
            }
            l[i][j] = x / djj;
        }
    }
    let mut x = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            x[i] = x[i] - l[i][k] * x[k];
        }
    }
    for i in 0..n {
        x[i] = x[i] / d[i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            x[i] = x[i] - l[k][i] * x[k];
        }
    }
    x
}
