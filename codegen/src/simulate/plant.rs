//! The plant of a master-slave simulation (CONTROL.md 6.1-6.3): the two arms,
//! the operator holding the master's tip, the environment at the slave's
//! tip, and the linear equations they give for the accelerations and the
//! contact forces at one state.
//!
//! Unknowns, in this order: `u = (qdd_m, qdd_s, f_m, f_s)`, the forces on
//! the task rows only (world coordinates at the tool point; the operator
//! pushes the master with `f_m`, the slave pushes the object with `f_s`).
//! Equations:
//!
//! ```text
//! master       M_m qdd_m - J_m^T f_m = tau_m - h_m
//! slave        M_s qdd_s + J_s^T f_s = tau_s - h_s
//! operator     impedance: m (J_m qdd_m) + f_m = tau_op - m Jdot_m qd_m - b xd_m - c (x_m - x_m0)
//!              arm: M_op J_op^-1 J_m qdd_m + J_op^T f_m
//!                     = tau_op - h_op - B_op qd_op - C_op (q_op - q_op0) - M_op J_op^-1 (Jdot_m qd_m - Jdot_op qd_op)
//! environment  impedance: f_s - m_e (J_s qdd_s) = m_e Jdot_s qd_s + b_e xd_s + c_e (x_s - x_s0)
//!              wall or free: f_s = the wall's force at (x_s, xd_s), or 0
//! ```
//!
//! `J` here are the task rows of each arm's Jacobian and `h` the inverse
//! dynamics at `qdd = 0` without a wrench (gravity, Coriolis and centrifugal
//! terms, viscous friction).

use crate::control::rac::orientation_error;
use crate::recursions::jacobian::{Jacobian, Rates};
use crate::recursions::kinematics::kinematics;
use crate::recursions::mass_matrix::composite_mass_matrix;
use crate::recursions::{Mat3, Model, Pose, Vec3, unified};
use crate::scenario::{Environment, Input};

/// One arm's dynamics as the plant needs them: everything at a state
/// `(q, qd)` in one call. [`GenericArm`] runs the generic recursions; a
/// generated module's `unified` fits it too (`symdyn-generated`'s
/// `simulation_time` example shows how).
pub trait ArmDynamics {
    /// The number of joints.
    fn dof(&self) -> usize;
    /// The arm at `(q, qd)`: the tool pose, `J`, `J qd`, `Jdot qd`, `h(q, qd)`
    /// (the inverse dynamics at `qdd = 0` without a wrench: gravity,
    /// Coriolis and centrifugal terms, viscous friction) and `M(q)`.
    fn state(&self, q: &[f64], qd: &[f64]) -> ArmState;
}

/// One arm at a state (world coordinates, the tool point; SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct ArmState {
    /// The tool's position.
    pub position: [f64; 3],
    /// The tool's rotation matrix, by rows (its columns are the tool frame's axes).
    pub rotation: [[f64; 3]; 3],
    /// The Jacobian's columns (one per joint; linear velocity on top).
    pub jacobian: Vec<[f64; 6]>,
    /// `J qd`.
    pub velocity: [f64; 6],
    /// `Jdot qd`.
    pub jdot_qdot: [f64; 6],
    /// `h(q, qd)`.
    pub bias: Vec<f64>,
    /// `M(q)`, row-major (`dof x dof`).
    pub mass: Vec<f64>,
}

/// The generic recursions on a model ([`ArmDynamics`]).
#[derive(Clone, Debug)]
pub struct GenericArm(pub Model<f64>);

impl ArmDynamics for GenericArm {
    fn dof(&self) -> usize {
        self.0.dof()
    }

    fn state(&self, q: &[f64], qd: &[f64]) -> ArmState {
        let kin = kinematics(&self.0, q);
        let jac = Jacobian::from_kinematics(&self.0, &kin);
        let rates = Rates::new(&jac, qd);
        let zero = vec![0.0; q.len()];
        let bias = unified::torques(&self.0, &kin, &jac, &rates, qd, &zero, None);
        let mass = composite_mass_matrix(&self.0, &kin, &jac);
        ArmState {
            position: kin.tool.position.to_array(),
            rotation: kin.tool.rotation.rows(),
            jacobian: (0..q.len()).map(|c| jac.column(c)).collect(),
            velocity: rates.tip_velocity(),
            jdot_qdot: rates.jdot_qdot(),
            bias,
            mass: mass.into_iter().flatten().collect(),
        }
    }
}

/// A small dense matrix stored by rows in one allocation: `m[r]` is row `r`
/// as a slice, `m[r][c]` an entry.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Rows {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl Rows {
    /// `rows x cols` entries, row-major.
    pub fn new(rows: usize, cols: usize, data: Vec<f64>) -> Rows {
        debug_assert_eq!(data.len(), rows * cols);
        Rows { rows, cols, data }
    }

    /// A `rows x cols` zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Rows {
        Rows::new(rows, cols, vec![0.0; rows * cols])
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.rows
    }

    /// The number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// The rows in order.
    pub fn iter(&self) -> impl Iterator<Item = &[f64]> {
        (0..self.rows).map(|r| &self[r])
    }

    /// The entries, row-major.
    pub fn flat(&self) -> &[f64] {
        &self.data
    }

    /// The entries, row-major, by value.
    pub fn into_flat(self) -> Vec<f64> {
        self.data
    }
}

impl std::ops::Index<usize> for Rows {
    type Output = [f64];
    fn index(&self, r: usize) -> &[f64] {
        &self.data[r * self.cols..(r + 1) * self.cols]
    }
}

impl std::ops::IndexMut<usize> for Rows {
    fn index_mut(&mut self, r: usize) -> &mut [f64] {
        &mut self.data[r * self.cols..(r + 1) * self.cols]
    }
}

/// One arm's terms at a state `(q, qd)`, on the task rows.
#[derive(Clone, Debug)]
pub(crate) struct ArmTerms {
    /// The tool pose.
    pub tool: Pose<f64>,
    /// The mass matrix.
    pub mass: Rows,
    /// `h(q, qd)`: the inverse dynamics at `qdd = 0`, no wrench.
    pub bias: Vec<f64>,
    /// The task rows of `J` (one row per task component).
    pub jacobian: Rows,
    /// The task rows of `Jdot qd`, first (a task has at most six rows; the rest are 0).
    pub jdot_qdot: [f64; 6],
    /// The task rows of `xd = J qd`, first (the rest 0).
    pub velocity: [f64; 6],
}

/// One arm of the plant: its true dynamics and the task rows.
pub(crate) struct Arm {
    pub dynamics: Box<dyn ArmDynamics>,
    pub rows: Vec<usize>,
}

impl Arm {
    pub fn dof(&self) -> usize {
        self.dynamics.dof()
    }

    /// The arm's terms at `(q, qd)`.
    pub fn terms(&self, q: &[f64], qd: &[f64]) -> ArmTerms {
        let s = self.dynamics.state(q, qd);
        let n = s.bias.len();
        ArmTerms {
            tool: Pose {
                rotation: Mat3::from_rows(s.rotation),
                position: Vec3::new(s.position[0], s.position[1], s.position[2]),
            },
            jacobian: Rows::new(
                self.rows.len(),
                n,
                self.rows
                    .iter()
                    .flat_map(|&r| s.jacobian.iter().map(move |c| c[r]))
                    .collect(),
            ),
            jdot_qdot: compact(&self.rows, &s.jdot_qdot),
            velocity: compact(&self.rows, &s.velocity),
            mass: Rows::new(n, n, s.mass),
            bias: s.bias,
        }
    }

    /// The task-row displacement of the tool pose `tool` from `start`
    /// (positions: the difference; rotations: the orientation error of
    /// CONTROL.md 1.4, which is the rotation vector to first order).
    pub fn displacement(&self, tool: &Pose<f64>, start: &Pose<f64>) -> Vec<f64> {
        let dp = (tool.position - start.position).to_array();
        let dr = orientation_error(&tool.rotation, &start.rotation).to_array();
        self.rows
            .iter()
            .map(|&r| if r < 3 { dp[r] } else { dr[r - 3] })
            .collect()
    }
}

/// The task rows `rows` of a six-vector, first (the rest 0).
fn compact(rows: &[usize], v: &[f64; 6]) -> [f64; 6] {
    let mut c = [0.0; 6];
    for (c, &r) in c.iter_mut().zip(rows) {
        *c = v[r];
    }
    c
}

/// `J^T v` for task rows `j` (t x n) and `v` (t).
pub(crate) fn transpose_times(j: &Rows, v: &[f64]) -> Vec<f64> {
    (0..j.cols())
        .map(|c| j.iter().zip(v).map(|(row, v)| row[c] * v).sum())
        .collect()
}

/// An LU factorization with partial pivoting of a small dense matrix
/// (row-major, `n x n`).
pub(crate) struct Lu {
    n: usize,
    lu: Vec<f64>,
    pivots: Vec<usize>,
}

impl Lu {
    /// Factors `a` (`n x n`, row-major); `None` if it is singular to working
    /// precision (a pivot below `1e-13` of the largest entry) or not finite.
    pub fn new(n: usize, mut lu: Vec<f64>) -> Option<Lu> {
        let scale = lu.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if !(scale.is_finite() && scale > 0.0) || lu.len() != n * n {
            return None;
        }
        let mut pivots = Vec::with_capacity(n);
        for k in 0..n {
            let p = (k..n).max_by(|&i, &j| lu[i * n + k].abs().total_cmp(&lu[j * n + k].abs()))?;
            // Also refuses a NaN pivot.
            if lu[p * n + k].abs().partial_cmp(&(1e-13 * scale)) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            if p != k {
                for c in 0..n {
                    lu.swap(k * n + c, p * n + c);
                }
            }
            pivots.push(p);
            let pivot = lu[k * n + k];
            for i in k + 1..n {
                let f = lu[i * n + k] / pivot;
                lu[i * n + k] = f;
                if f != 0.0 {
                    for c in k + 1..n {
                        lu[i * n + c] -= f * lu[k * n + c];
                    }
                }
            }
        }
        Some(Lu { n, lu, pivots })
    }

    /// `x` with `a x = b`, in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.n;
        for (k, &p) in self.pivots.iter().enumerate() {
            b.swap(k, p);
        }
        for i in 0..n {
            let s: f64 = (0..i).map(|c| self.lu[i * n + c] * b[c]).sum();
            b[i] -= s;
        }
        for i in (0..n).rev() {
            let s: f64 = (i + 1..n).map(|c| self.lu[i * n + c] * b[c]).sum();
            b[i] = (b[i] - s) / self.lu[i * n + i];
        }
    }
}

/// Solves `a x = b` by [`Lu`]; `None` if `a` is singular to working precision.
pub(crate) fn solve(a: Rows, mut b: Vec<f64>) -> Option<Vec<f64>> {
    Lu::new(b.len(), a.into_flat())?.solve_in_place(&mut b);
    Some(b)
}

/// The operator's muscle input at `t`, per task component (a hand force).
pub(crate) fn hand_input(input: &Input, t: f64) -> Vec<f64> {
    match input {
        Input::RaisedCosine { amplitude, frequency } => {
            let c = (2.0 * std::f64::consts::PI * frequency * t).cos();
            amplitude.iter().map(|a| a * (1.0 - c)).collect()
        }
        Input::Step { value } => value.clone(),
    }
}

/// The force an environment component applies against the tip's motion,
/// for the state-only environments (wall, free): `f_s` on that row.
pub(crate) fn wall_force(environment: &Environment, k: usize, dx: f64, xd: f64) -> f64 {
    match environment {
        Environment::Wall {
            position,
            stiffness,
            damping,
        } => {
            let side = if position[k] < 0.0 { -1.0 } else { 1.0 };
            let depth = side * (dx - position[k]);
            if depth > 0.0 && stiffness[k] > 0.0 {
                side * (stiffness[k] * depth + damping[k] * side * xd).max(0.0)
            } else {
                0.0
            }
        }
        _ => 0.0,
    }
}

/// The operator arm: its dynamics, dampers and springs, and the IK it is
/// eliminated through.
pub(crate) struct OperatorArm {
    pub arm: Arm,
    pub joint_damping: Vec<f64>,
    pub joint_stiffness: Vec<f64>,
    /// The initial posture (the springs' rest).
    pub rest: Vec<f64>,
    /// The tool's pose there.
    pub rest_pose: Pose<f64>,
}

/// Newton iterations of the operator's inverse kinematics before it is
/// declared lost.
const IK_ITERATIONS: usize = 50;

impl OperatorArm {
    /// The operator's joints that put its tool at `target` (task components
    /// of the master's tool pose), by Newton's method from `guess`; `None`
    /// if it does not converge (out of reach, or a singular posture).
    pub fn inverse_kinematics(&self, target: &Pose<f64>, guess: &[f64]) -> Option<Vec<f64>> {
        self.inverse_kinematics_with_terms(target, guess).map(|(q, _)| q)
    }

    /// [`Self::inverse_kinematics`], with the arm's terms at the solution
    /// (at `qd = 0`: its pose, `J`, `M`, gravity).
    pub fn inverse_kinematics_with_terms(&self, target: &Pose<f64>, guess: &[f64]) -> Option<(Vec<f64>, ArmTerms)> {
        let mut q = guess.to_vec();
        let scale = 1.0 + target.position.to_array().iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let zero = vec![0.0; q.len()];
        for _ in 0..IK_ITERATIONS {
            let t = self.arm.terms(&q, &zero);
            let dp = (target.position - t.tool.position).to_array();
            let dr = orientation_error(&target.rotation, &t.tool.rotation).to_array();
            let mut e = [0.0; 6];
            for (e, &r) in e.iter_mut().zip(&self.arm.rows) {
                *e = if r < 3 { dp[r] } else { dr[r - 3] };
            }
            let size = e.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            if size <= 1e-14 * scale {
                return Some((q, t));
            }
            let step = &mut e[..self.arm.rows.len()];
            Lu::new(step.len(), t.jacobian.into_flat())?.solve_in_place(step);
            for (q, s) in q.iter_mut().zip(step.iter()) {
                *q += s;
            }
            if size <= 1e-12 * scale {
                // One more Newton step from here is below round-off.
                let t = self.arm.terms(&q, &zero);
                return Some((q, t));
            }
        }
        None
    }

    /// The initial posture on the branch `elbow` (the sign of `sin q_2`):
    /// Newton from a grid of seeds, the first converged solution on the branch.
    pub fn initial_posture(&self, target: &Pose<f64>, elbow: f64) -> Option<Vec<f64>> {
        let n = self.arm.dof();
        let seeds = [0.3, 1.2, 2.2, -0.5, -1.6, -2.6];
        let mut fallback = None;
        for k in 0..seeds.len().pow(n.min(3) as u32) {
            let mut guess = vec![0.0; n];
            let mut code = k;
            for g in guess.iter_mut().take(3) {
                *g = seeds[code % seeds.len()];
                code /= seeds.len();
            }
            if let Some(q) = self.inverse_kinematics(target, &guess) {
                let on_branch = n < 2 || q[1].sin() * elbow > 1e-9;
                if on_branch {
                    return Some(q);
                }
                fallback.get_or_insert(q);
            }
        }
        if n < 2 { fallback } else { None }
    }
}

/// The operator's equations' rows: the coefficients of `qdd_m` (t x n_m),
/// of `f_m` (t x t) and the right-hand side.
pub(crate) struct OperatorRows {
    pub qdd_m: Rows,
    pub f_m: Rows,
    pub rhs: Vec<f64>,
}

/// The operator's current state as the plant needs it.
pub(crate) enum OperatorState<'a> {
    Impedance {
        mass: &'a [f64],
        damping: &'a [f64],
        stiffness: &'a [f64],
        /// The master tool's task displacement from its start.
        dx: &'a [f64],
    },
    Arm {
        arm: &'a OperatorArm,
        q: &'a [f64],
        qd: &'a [f64],
        terms: &'a ArmTerms,
        /// The joint torques of the muscle input.
        tau: &'a [f64],
    },
}

/// The operator's rows at the master's terms `m` and hand input `hand`.
pub(crate) fn operator_rows(operator: &OperatorState, m: &ArmTerms, hand: &[f64]) -> Option<OperatorRows> {
    let t = m.jacobian.len();
    match operator {
        OperatorState::Impedance {
            mass,
            damping,
            stiffness,
            dx,
        } => {
            let n_m = m.mass.len();
            let qdd_m = Rows::new(
                t,
                n_m,
                (0..t)
                    .flat_map(|k| m.jacobian[k].iter().map(move |j| mass[k] * j))
                    .collect(),
            );
            let mut f_m = Rows::zeros(t, t);
            for k in 0..t {
                f_m[k][k] = 1.0;
            }
            let rhs = (0..t)
                .map(|k| hand[k] - mass[k] * m.jdot_qdot[k] - damping[k] * m.velocity[k] - stiffness[k] * dx[k])
                .collect();
            Some(OperatorRows { qdd_m, f_m, rhs })
        }
        OperatorState::Arm {
            arm,
            q,
            qd,
            terms: op,
            tau,
        } => {
            // qdd_op = J_op^-1 (J_m qdd_m + Jdot_m qd_m - Jdot_op qd_op) = A qdd_m + a.
            let n_m = m.mass.len();
            let j_op = Lu::new(t, op.jacobian.flat().to_vec())?;
            // A's columns, each J_op^-1 times a column of J_m (t <= 6 entries).
            let a_cols: Vec<[f64; 6]> = (0..n_m)
                .map(|c| {
                    let mut col = [0.0; 6];
                    for (k, v) in col.iter_mut().take(t).enumerate() {
                        *v = m.jacobian[k][c];
                    }
                    j_op.solve_in_place(&mut col[..t]);
                    col
                })
                .collect();
            let mut a0 = [0.0; 6];
            for (k, v) in a0.iter_mut().take(t).enumerate() {
                *v = m.jdot_qdot[k] - op.jdot_qdot[k];
            }
            j_op.solve_in_place(&mut a0[..t]);
            // M_op A (t x n_m)
            let qdd_m = Rows::new(
                t,
                n_m,
                (0..t)
                    .flat_map(|r| (0..n_m).map(move |c| (r, c)))
                    .map(|(r, c)| (0..t).map(|k| op.mass[r][k] * a_cols[c][k]).sum())
                    .collect(),
            );
            let f_m = Rows::new(
                t,
                t,
                (0..t).flat_map(|r| (0..t).map(move |c| op.jacobian[c][r])).collect(),
            );
            let rhs = (0..t)
                .map(|r| {
                    let m_a0: f64 = op.mass[r].iter().zip(&a0).map(|(m, a)| m * a).sum();
                    tau[r]
                        - op.bias[r]
                        - arm.joint_damping[r] * qd[r]
                        - arm.joint_stiffness[r] * (q[r] - arm.rest[r])
                        - m_a0
                })
                .collect();
            Some(OperatorRows { qdd_m, f_m, rhs })
        }
    }
}

/// The solved plant at one state: accelerations and contact forces.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Solution {
    pub qdd_m: Vec<f64>,
    pub qdd_s: Vec<f64>,
    pub f_m: Vec<f64>,
    pub f_s: Vec<f64>,
}

impl Solution {
    pub fn from_unknowns(u: &[f64], n_m: usize, n_s: usize, t: usize) -> Solution {
        Solution {
            qdd_m: u[..n_m].to_vec(),
            qdd_s: u[n_m..n_m + n_s].to_vec(),
            f_m: u[n_m + n_s..n_m + n_s + t].to_vec(),
            f_s: u[n_m + n_s + t..].to_vec(),
        }
    }
}

/// The plant's linear equations `A u = b0 + B tau` at one state (`B` puts
/// `tau_m`, `tau_s` on the arm rows, which come first); `A` row-major and
/// factored once.
pub(crate) struct Equations {
    pub a: Vec<f64>,
    pub b0: Vec<f64>,
    pub n_m: usize,
    pub n_s: usize,
    pub t: usize,
    factored: std::cell::OnceCell<Option<Lu>>,
}

/// Everything the slave's environment rows need.
pub(crate) struct EnvironmentState<'a> {
    pub environment: &'a Environment,
    /// The slave tool's task displacement from its start.
    pub dx: &'a [f64],
}

/// Assembles the plant's equations.
pub(crate) fn equations(m: &ArmTerms, s: &ArmTerms, op: &OperatorRows, env: &EnvironmentState) -> Equations {
    let (n_m, n_s, t) = (m.mass.len(), s.mass.len(), m.jacobian.len());
    let size = n_m + n_s + 2 * t;
    let (fm0, fs0) = (n_m + n_s, n_m + n_s + t);
    let mut rows = Rows::zeros(size, size);
    let a = &mut rows;
    let mut b0 = vec![0.0; size];
    for r in 0..n_m {
        a[r][..n_m].copy_from_slice(&m.mass[r]);
        for k in 0..t {
            a[r][fm0 + k] = -m.jacobian[k][r];
        }
        b0[r] = -m.bias[r];
    }
    for r in 0..n_s {
        a[n_m + r][n_m..n_m + n_s].copy_from_slice(&s.mass[r]);
        for k in 0..t {
            a[n_m + r][fs0 + k] = s.jacobian[k][r];
        }
        b0[n_m + r] = -s.bias[r];
    }
    for k in 0..t {
        let row = n_m + n_s + k;
        a[row][..n_m].copy_from_slice(&op.qdd_m[k]);
        a[row][fm0..fm0 + t].copy_from_slice(&op.f_m[k]);
        b0[row] = op.rhs[k];
    }
    for k in 0..t {
        let row = n_m + n_s + t + k;
        a[row][fs0 + k] = 1.0;
        b0[row] = match env.environment {
            Environment::Impedance {
                mass,
                damping,
                stiffness,
            } => {
                for c in 0..n_s {
                    a[row][n_m + c] = -mass[k] * s.jacobian[k][c];
                }
                mass[k] * s.jdot_qdot[k] + damping[k] * s.velocity[k] + stiffness[k] * env.dx[k]
            }
            other => wall_force(other, k, env.dx[k], s.velocity[k]),
        };
    }
    Equations {
        a: rows.into_flat(),
        b0,
        n_m,
        n_s,
        t,
        factored: std::cell::OnceCell::new(),
    }
}

impl Equations {
    /// The plant's solution under the torques `tau = (tau_m, tau_s)`.
    pub fn solve(&self, tau: &[f64]) -> Option<Solution> {
        let lu = self
            .factored
            .get_or_init(|| Lu::new(self.b0.len(), self.a.clone()))
            .as_ref()?;
        let mut u = self.b0.clone();
        for (b, tau) in u.iter_mut().zip(tau) {
            *b += tau;
        }
        lu.solve_in_place(&mut u);
        Some(Solution::from_unknowns(&u, self.n_m, self.n_s, self.t))
    }

    /// The closed loop with a law affine in `u`, `tau = tau0 + T u` (`T`
    /// given by columns): `(A - B T) u = b0 + B tau0`.
    pub fn solve_with_law(&self, tau0: &[f64], columns: &[Vec<f64>]) -> Option<Solution> {
        let n = self.b0.len();
        let mut a = self.a.clone();
        let mut b = self.b0.clone();
        for (r, tau0) in tau0.iter().enumerate() {
            b[r] += tau0;
            for (c, col) in columns.iter().enumerate() {
                a[r * n + c] -= col[r];
            }
        }
        Lu::new(n, a)?.solve_in_place(&mut b);
        Some(Solution::from_unknowns(&b, self.n_m, self.n_s, self.t))
    }

    /// The number of unknowns.
    pub fn size(&self) -> usize {
        self.b0.len()
    }
}
