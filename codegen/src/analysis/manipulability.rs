//! Manipulability of master arms with the operator's dynamics (thesis chapter 4 and section 5.6;
//! CONTROL.md 5).
//!
//! Everything is numeric (`f64`), in SI units, with small dense matrices held by rows
//! ([`Matrix`]). The pieces, in the order the thesis builds them:
//!
//! - One arm (4.1)-(4.6): at a posture `q`, its task-row Jacobian `J` (m x n) and inertia matrix
//!   `M` (n x n) from the generic recursions ([`ArmState`]); Yoshikawa's manipulability
//!   `w = sqrt(det(J J^T))` ([`yoshikawa_manipulability`]); the acceleration map
//!   `G = J M^-1 T_tau^-1` with `T_tau^-1 = diag(tau_i,max)` ([`acceleration_matrix`], (4.5)), so
//!   that `rdd = G tau^` for normalised torques `norm(tau^) <= 1`, velocity and gravity terms
//!   left out; the dynamic manipulability `w_d = sqrt(det(G G^T))` ([`dynamic_manipulability`],
//!   (4.6)), proportional to the area (m = 2) or volume of the ellipsoid `{G tau^}`
//!   ([`Ellipse`]).
//! - The operator holding a passive master (4.7)-(4.14): the inverse inertias
//!   `W = J M^-1 J^T` ([`inverse_inertia`]), the loaded map `G~ = W_m (W_op + W_m)^-1 G_op`
//!   ((4.10) = (A.16), [`loaded_acceleration_matrix`]), the rank condition
//!   `rank [J_op J_m] = m` of (4.12)-(4.14) ([`combined_rank`]) and `w~_d`, 0 where it fails;
//!   the similarity `rho = tr(G~ G_op^T) / tr(G_op G_op^T)` ((4.22) = (5.44), [`similarity`]);
//!   the collision similarity `rho_s = tr(W~ W_op^T) / tr(W_op W_op^T)` with
//!   `W~ = W_op (W_op + W_s)^-1 W_s` ((5.49)-(5.51), [`collision_similarity`]); a master under
//!   joint-space force feedback through its equivalent inertia (4.15)
//!   ([`force_feedback_inertia`]). [`master_manipulability`] computes them all at one posture
//!   pair ([`MasterManipulability`]).
//! - Over a work area: planar 2-DOF arms from robot files ([`PlanarArm`], postures by 2R inverse
//!   kinematics with an [`Elbow`] sign, or by the exact linear solve of an all-prismatic arm),
//!   a grid of hand positions ([`WorkArea`]) and the indices there ([`MasterGrid`], drawn as a
//!   heat map from an [`IndexField`], or as ellipses). Points that an arm cannot reach are `NaN`.
//! - The chapter 4 example (Table 4.1 and the master cases of CONTROL.md 5.4, [`Chapter4`]) and
//!   its table ([`chapter4_table`], [`chapter4_markdown`]).
//!
//! Conventions. `r` is the hand position, world coordinates; a task row is a row of the world
//! 6 x n Jacobian `[v; omega]` of the tool point (DESIGN.md), chosen by the robot file's `task`.
//! `f` is the force the operator applies to the master (4.7). For `m = 2` (x, y), `G` is in
//! m/s^2 per unit normalised torque, so `w_d` is in (m/s^2)^2; `W` is in 1/kg for the linear
//! rows; `rho` and `rho_s` are pure numbers. The master of (4.7)-(4.14) produces no joint
//! torque, and the two hands are rigidly joined. Velocity-squared and gravity terms are left
//! out, as in the thesis (4.5).
//!
//! The thesis's claim `rho < 1` (Appendix 3 of chapter 4, (A.18)) is false in general
//! (CONTROL.md 5.3: its bound uses the largest eigenvalue of a non-symmetric matrix where the
//! largest singular value is needed); nothing here relies on it. `rho_s < 1` is true
//! (`W~ = (W_op^-1 + W_s^-1)^-1 <= W_op`).
//!
//! # Example
//!
//! The exoskeleton (case ib-2: the master identical to the operator, same origin, same elbow):
//! `W_m = W_op`, so `G~ = G_op / 2`, `rho = rho_s = 1/2` and `w~_d = w_d / 4` (CONTROL.md 5.4).
//!
//! ```
//! use symdyn::analysis::manipulability::{Elbow, PlanarArm, TABLE_4_1_TORQUE_LIMITS, master_manipulability};
//!
//! let arm = PlanarArm::from_yaml_file("../robots/ch4_operator.yaml").unwrap();
//! let q = arm.posture([0.1, 0.3], Elbow::Positive).unwrap();
//! let state = arm.state(&q);
//! let held = master_manipulability(&state, &TABLE_4_1_TORQUE_LIMITS, &state).unwrap();
//! assert!((held.rho.unwrap() - 0.5).abs() < 1e-12);
//! assert!((held.rho_s.unwrap() - 0.5).abs() < 1e-12);
//! assert!((held.w_d - held.w_d_operator / 4.0).abs() < 1e-9 * held.w_d);
//! ```

use std::fmt;
use std::path::Path;

use crate::recursions::Model;
use crate::recursions::jacobian::jacobian;
use crate::recursions::kinematics::kinematics;
use crate::recursions::mass_matrix::mass_matrix;
use crate::{FramedRobot, JointKind, Robot, TaskComponent};

/// A small dense matrix by rows: `a[i][j]` is row `i`, column `j` (as
/// [`mass_matrix`] returns `M(q)`).
pub type Matrix = Vec<Vec<f64>>;

/// The relative tolerance of the rank of `[J_op J_m]` in (4.12)-(4.14): a singular value counts
/// when it exceeds `RANK_TOLERANCE` times the largest.
pub const RANK_TOLERANCE: f64 = 1e-10;

/// The relative pivot below which a linear solve reports a singular matrix: a pivot counts as
/// zero when it is at most `SINGULAR_PIVOT` times the largest entry of the matrix.
pub const SINGULAR_PIVOT: f64 = 1e-14;

/// The joint torque limits `tau_i,max` of Table 4.1, shoulder then elbow (N m).
pub const TABLE_4_1_TORQUE_LIMITS: [f64; 2] = [15.0, 10.0];

// ---------------------------------------------------------------------------------------------
// One arm: (4.1)-(4.6)
// ---------------------------------------------------------------------------------------------

/// An arm's task-row Jacobian and inertia matrix at one posture: what (4.5) and (4.7)-(4.8)
/// need.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmState {
    /// `J(q)` (m x n): the rows of the world 6 x n Jacobian `[v; omega]` of the tool point named by
    /// the task (m/rad or 1 for linear rows of revolute or prismatic joints).
    pub jacobian: Matrix,
    /// `M(q)` (n x n, kg m^2 or kg), symmetric positive definite for a physical arm.
    pub mass: Matrix,
}

impl ArmState {
    /// `J` and `M` of `model` at `q` by the generic recursions ([`jacobian`], [`mass_matrix`]),
    /// the Jacobian reduced to the rows of `task` in the order given.
    ///
    /// # Panics
    ///
    /// If `q` does not have the model's number of joints.
    pub fn of(model: &Model<f64>, task: &[TaskComponent], q: &[f64]) -> ArmState {
        let rows = jacobian(model, q).rows();
        ArmState {
            jacobian: task.iter().map(|c| rows[c.row()].clone()).collect(),
            mass: mass_matrix(model, q),
        }
    }

    /// The task dimension `m`.
    pub fn task_dim(&self) -> usize {
        self.jacobian.len()
    }

    /// The number of joints `n`.
    pub fn dof(&self) -> usize {
        self.mass.len()
    }
}

/// Yoshikawa's (kinematic) manipulability `w = sqrt(det(J J^T))` of an m x n Jacobian; for
/// m = 2 linear rows in m^2/rad^2 (revolute joints). 0 at a singularity and for m > n. Computed
/// as the product of the singular values (one-sided Jacobi): the same number, accurate near a
/// singularity.
pub fn yoshikawa_manipulability(jacobian: &[Vec<f64>]) -> f64 {
    gram_root(jacobian)
}

/// The acceleration map (4.5) `G = J M^-1 T_tau^-1`, `T_tau^-1 = diag(tau_i,max)` (m x n): the
/// hand acceleration `rdd = G tau^` for the normalised torque `tau^ = T_tau tau`,
/// `norm(tau^) <= 1`, velocity-squared and gravity terms left out (to keep them, use
/// `tau - h - g` and `rdd - Jdot qd`, L1215). For the operator this is `G_op` (4.11), (5.45).
/// `None` if `M` is singular.
///
/// # Panics
///
/// If `torque_limits` does not have `n` entries.
pub fn acceleration_matrix(state: &ArmState, torque_limits: &[f64]) -> Option<Matrix> {
    let n = state.dof();
    assert_eq!(torque_limits.len(), n, "one torque limit per joint");
    let limits: Matrix = (0..n)
        .map(|i| (0..n).map(|j| if i == j { torque_limits[i] } else { 0.0 }).collect())
        .collect();
    Some(mul(&state.jacobian, &solve(&state.mass, &limits)?))
}

/// The dynamic manipulability (4.6) `w_d = sqrt(det(G G^T))` of an m x n acceleration map
/// ((m/s^2)^m for linear rows), computed as the product of the singular values of `G`
/// (one-sided Jacobi; the same number, accurate near a singularity). With `G~` in place of `G`
/// this is (4.12); see [`master_manipulability`] for the rank condition of (4.14).
pub fn dynamic_manipulability(g: &[Vec<f64>]) -> f64 {
    gram_root(g)
}

/// The inverse inertia `W = J M^-1 J^T` (m x m; 1/kg for linear rows): the hand acceleration per
/// unit hand force of an arm that produces no joint torque ((4.8), (4.9); `W_s` of (5.47),
/// `W_op` of (5.50)). `None` if `M` is singular.
pub fn inverse_inertia(state: &ArmState) -> Option<Matrix> {
    Some(mul(&state.jacobian, &solve(&state.mass, &transpose(&state.jacobian))?))
}

/// The equivalent inertia (4.15) `(E + K_f)^-1 M_m` (n' x n') of a master under joint-space
/// force feedback `tau_m = K_f J_m^T (f - f_s)` with `f_s = 0`: then
/// `M_m qdd_m = (E + K_f) J_m^T f`. `E` is the n' x n' identity (printed m x m at L1280;
/// CONTROL.md 5.2). Use it as the `mass` of the master's [`ArmState`]; for a `K_f` that does
/// not commute with `M_m` it is not symmetric, and neither is `W_m`. `None` if `E + K_f` is
/// singular.
///
/// # Panics
///
/// If the shapes differ.
pub fn force_feedback_inertia(mass: &[Vec<f64>], gain: &[Vec<f64>]) -> Option<Matrix> {
    let n = mass.len();
    assert!(
        gain.len() == n && gain.iter().all(|r| r.len() == n),
        "K_f must be n' x n'"
    );
    let plus: Matrix = (0..n)
        .map(|i| (0..n).map(|j| gain[i][j] + if i == j { 1.0 } else { 0.0 }).collect())
        .collect();
    solve(&plus, mass)
}

// ---------------------------------------------------------------------------------------------
// The operator holding a master: (4.7)-(4.14), (4.22), (5.49)-(5.51)
// ---------------------------------------------------------------------------------------------

/// The loaded acceleration map (4.10) = (A.16): `G~ = W_m (W_op + W_m)^-1 G_op` (m x n), the hand
/// acceleration per normalised operator torque when the operator's hand drives a passive master
/// rigidly. `None` if `W_op + W_m` is singular (rank `[J_op J_m] < m`, (4.13)).
pub fn loaded_acceleration_matrix(w_op: &[Vec<f64>], w_m: &[Vec<f64>], g_op: &[Vec<f64>]) -> Option<Matrix> {
    Some(mul(w_m, &solve(&add(w_op, w_m), g_op)?))
}

/// The similarity index (4.22) = (5.44) `rho = tr(G~ G_op^T) / tr(G_op G_op^T)`: the mean over
/// unit normalised torques of the inner product of the loaded and the free hand accelerations,
/// relative to the free one's mean square ((4.20)-(4.21) with their typos corrected, CONTROL.md
/// 5.3). 1 for a massless master; not bounded by 1 in general (CONTROL.md 5.3). `NaN` if
/// `G_op = 0`.
pub fn similarity(g_tilde: &[Vec<f64>], g_op: &[Vec<f64>]) -> f64 {
    frobenius(g_tilde, g_op) / frobenius(g_op, g_op)
}

/// The inverse inertia (5.49) `W~ = W_op (W_op + W_s)^-1 W_s` of the operator holding another arm
/// (the slave in 5.6.2; the master or a virtual arm too): the hand's velocity change per unit
/// impulse on the environment. `None` if `W_op + W_s` is singular.
pub fn collision_inverse_inertia(w_op: &[Vec<f64>], w_s: &[Vec<f64>]) -> Option<Matrix> {
    Some(mul(w_op, &solve(&add(w_op, w_s), w_s)?))
}

/// The collision similarity (5.51) `rho_s = tr(W~ W_op^T) / tr(W_op W_op^T)`, `W~` of (5.49);
/// in (0, 1) for positive definite `W_op`, `W_s`. `None` if `W_op + W_s` is singular.
pub fn collision_similarity(w_op: &[Vec<f64>], w_s: &[Vec<f64>]) -> Option<f64> {
    Some(frobenius(&collision_inverse_inertia(w_op, w_s)?, w_op) / frobenius(w_op, w_op))
}

/// The rank of `[J_op J_m]` (m x (n + n')) of (4.12)-(4.14), from its singular values (one-sided
/// Jacobi) with the relative tolerance [`RANK_TOLERANCE`]. `W_op + W_m` is positive definite iff
/// it is `m` (4.13).
///
/// # Panics
///
/// If the two Jacobians have different numbers of rows.
pub fn combined_rank(j_op: &[Vec<f64>], j_m: &[Vec<f64>]) -> usize {
    assert_eq!(j_op.len(), j_m.len(), "both arms share the task dimension m");
    let joined: Matrix = j_op
        .iter()
        .zip(j_m)
        .map(|(a, b)| [a.as_slice(), b.as_slice()].concat())
        .collect();
    let (sigma, _) = left_singular(&joined);
    let largest = sigma.first().copied().unwrap_or(0.0);
    sigma
        .iter()
        .filter(|&&s| largest > 0.0 && s > RANK_TOLERANCE * largest)
        .count()
}

/// Every chapter 4 and 5.6 quantity of the operator holding a master at one pair of postures.
#[derive(Clone, Debug, PartialEq)]
pub struct MasterManipulability {
    /// `W_op = J_op M_op^-1 J_op^T` (m x m), (4.9), (5.50).
    pub w_op: Matrix,
    /// `W_m = J_m M_m^-1 J_m^T` (m x m), (4.9).
    pub w_m: Matrix,
    /// `G_op = J_op M_op^-1 T_op^-1` (m x n), (4.11): the operator with no load.
    pub g_op: Matrix,
    /// `G~` (m x n), (4.10); `None` where rank `[J_op J_m] < m` (not defined there).
    pub g_tilde: Option<Matrix>,
    /// `rank [J_op J_m]` (4.12)-(4.14).
    pub rank: usize,
    /// The operator's own dynamic manipulability `w_d` of `G_op` (4.6), (m/s^2)^m.
    pub w_d_operator: f64,
    /// The master-arm manipulability `w~_d` (4.14): `sqrt(det(G~ G~^T))` if rank `[J_op J_m] = m`,
    /// else 0, (m/s^2)^m.
    pub w_d: f64,
    /// `rho` (4.22); `None` where `G~` is not defined.
    pub rho: Option<f64>,
    /// `rho_s` (5.51) with the master as the held arm (`W_s = W_m`); `None` where `W_op + W_m` is
    /// singular.
    pub rho_s: Option<f64>,
}

impl MasterManipulability {
    /// The value of one index, `NaN` where it is not defined.
    pub fn value(&self, index: GridIndex) -> f64 {
        match index {
            GridIndex::OperatorWd => self.w_d_operator,
            GridIndex::Wd => self.w_d,
            GridIndex::Rho => self.rho.unwrap_or(f64::NAN),
            GridIndex::RhoS => self.rho_s.unwrap_or(f64::NAN),
        }
    }
}

/// The operator (state `operator`, joint torque limits `torque_limits`, N m or N) holding a
/// passive master (state `master`) at the same hand point: `W_op`, `W_m`, `G_op`, `G~`, the rank
/// condition, `w_d`, `w~_d`, `rho`, `rho_s` ((4.6)-(4.14), (4.22), (5.51)). `None` if either
/// inertia matrix is singular.
///
/// # Panics
///
/// If the task dimensions differ, or `torque_limits` does not have one entry per operator joint.
pub fn master_manipulability(
    operator: &ArmState,
    torque_limits: &[f64],
    master: &ArmState,
) -> Option<MasterManipulability> {
    assert_eq!(
        operator.task_dim(),
        master.task_dim(),
        "both arms share the hand vector r"
    );
    let g_op = acceleration_matrix(operator, torque_limits)?;
    let w_op = inverse_inertia(operator)?;
    let w_m = inverse_inertia(master)?;
    let rank = combined_rank(&operator.jacobian, &master.jacobian);
    let full = rank == operator.task_dim();
    let g_tilde = if full {
        loaded_acceleration_matrix(&w_op, &w_m, &g_op)
    } else {
        None
    };
    let rho_s = if full { collision_similarity(&w_op, &w_m) } else { None };
    Some(MasterManipulability {
        w_d_operator: dynamic_manipulability(&g_op),
        w_d: g_tilde.as_deref().map_or(0.0, dynamic_manipulability),
        rho: g_tilde.as_deref().map(|g| similarity(g, &g_op)),
        rho_s,
        rank,
        g_tilde,
        w_op,
        w_m,
        g_op,
    })
}

/// The ellipse `{G tau^ : norm(tau^) <= 1}` of a 2 x n map (the dynamic manipulability ellipse of
/// Figs. 4.4-4.11), placed at a hand point: semi-axes the singular values of `G`, along its left
/// singular vectors. Its area is `pi w_d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    /// The hand point it is drawn at (m).
    pub center: [f64; 2],
    /// The semi-axes, major first (m/s^2 for linear rows).
    pub semi_axes: [f64; 2],
    /// The direction of the major axis from +x, counter-clockwise (rad, in (-pi/2, pi/2]).
    pub angle: f64,
}

impl Ellipse {
    /// The ellipse of `g` (2 x n) at `center`.
    ///
    /// # Panics
    ///
    /// If `g` does not have two rows.
    pub fn of(g: &[Vec<f64>], center: [f64; 2]) -> Ellipse {
        assert_eq!(g.len(), 2, "an ellipse needs a 2-row map");
        let (sigma, u) = left_singular(g);
        let mut angle = u[1][0].atan2(u[0][0]);
        if angle > std::f64::consts::FRAC_PI_2 {
            angle -= std::f64::consts::PI;
        } else if angle <= -std::f64::consts::FRAC_PI_2 {
            angle += std::f64::consts::PI;
        }
        Ellipse {
            center,
            semi_axes: [sigma[0], sigma[1]],
            angle,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Planar arms from robot files, and the work area
// ---------------------------------------------------------------------------------------------

/// Why an arm cannot be used, or a robot file not read.
#[derive(Clone, Debug, PartialEq)]
pub enum ManipulabilityError {
    /// A robot file could not be loaded (the loader's message).
    Load(String),
    /// The arm is not one the planar work-area evaluation knows (the message says why).
    Unsupported {
        /// The robot's name.
        robot: String,
        /// What is missing.
        why: String,
    },
}

impl fmt::Display for ManipulabilityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ManipulabilityError::Load(message) => write!(f, "{message}"),
            ManipulabilityError::Unsupported { robot, why } => {
                write!(f, "{robot}: not a planar 2-DOF arm for the manipulability grid: {why}")
            }
        }
    }
}

impl std::error::Error for ManipulabilityError {}

/// Which of the two postures of a planar 2R arm reaches a hand point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Elbow {
    /// Elbow sign +1: the relative angle of link 2 from link 1, counter-clockwise about the world
    /// +z axis, is in (0, pi); for joint axes along +z with no angle offsets, `q2 > 0`. With the
    /// shoulder at the origin facing +y, the elbow is on the +x side: a right arm (CONTROL.md
    /// 5.4).
    Positive,
    /// Elbow sign -1: that angle is in (-pi, 0).
    Negative,
}

impl Elbow {
    /// `+1.0` or `-1.0`.
    pub fn sign(self) -> f64 {
        match self {
            Elbow::Positive => 1.0,
            Elbow::Negative => -1.0,
        }
    }
}

/// How a hand point becomes joint values.
#[derive(Clone, Debug, PartialEq)]
enum Solver {
    /// Two revolute joints about world-vertical axes: the closed form.
    TwoLink {
        shoulder: [f64; 2],
        l1: f64,
        l2: f64,
        /// Direction of link 1 (shoulder to elbow) at q = 0, from +x (rad).
        link1_at_zero: f64,
        /// Relative angle of link 2 from link 1 at q = 0 (rad).
        relative_at_zero: f64,
        /// +1 where the joint axis is +z, -1 where it is -z.
        axis_signs: [f64; 2],
    },
    /// Prismatic joints only: `r(q) = r(0) + J q` exactly.
    Prismatic {
        hand_at_zero: [f64; 2],
        inverse: [[f64; 2]; 2],
    },
}

/// A planar 2-DOF arm in the world x-y plane, read from a robot file, with its inverse
/// kinematics: either two revolute joints about vertical axes (a 2R arm with an elbow sign, any
/// base position and angle offsets) or two prismatic joints in the plane (a Cartesian arm; the
/// posture is unique). The task is the hand position `[x, y]`.
#[derive(Clone, Debug)]
pub struct PlanarArm {
    /// The robot's name.
    pub name: String,
    /// The numeric model of the generic recursions, in the frames the file is written in.
    pub model: Model<f64>,
    /// The task rows: `[x, y]`.
    pub task: Vec<TaskComponent>,
    solver: Solver,
}

impl PlanarArm {
    /// Reads a robot file ([`PlanarArm::from_robot`]).
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<PlanarArm, ManipulabilityError> {
        let robot = Robot::from_yaml_file(path).map_err(|e| ManipulabilityError::Load(e.to_string()))?;
        PlanarArm::from_robot(&robot)
    }

    /// The arm of `robot`, which must have `task: [x, y]` and two joints: both revolute about axes
    /// parallel to the world z axis, or both prismatic with an invertible 2 x 2 task Jacobian.
    pub fn from_robot(robot: &Robot) -> Result<PlanarArm, ManipulabilityError> {
        let unsupported = |why: &str| ManipulabilityError::Unsupported {
            robot: robot.name.clone(),
            why: why.to_string(),
        };
        let task = robot.task.clone().unwrap_or_default();
        if task != [TaskComponent::X, TaskComponent::Y] {
            return Err(unsupported("its file must say `task: [x, y]`"));
        }
        if robot.dof() != 2 {
            return Err(unsupported(&format!("it has {} joints, not 2", robot.dof())));
        }
        let model = Model::numeric(&FramedRobot::as_written(robot));
        let zero = [0.0, 0.0];
        let kin = kinematics(&model, &zero);
        let tip = [kin.tool.position.x, kin.tool.position.y];
        let solver = match (robot.joints[0].kind, robot.joints[1].kind) {
            (JointKind::Revolute, JointKind::Revolute) => {
                if kin.axes.iter().any(|a| (a.axis.z.abs() - 1.0).abs() > 1e-12) {
                    return Err(unsupported("its joint axes are not parallel to the world z axis"));
                }
                let shoulder = [kin.axes[0].point.x, kin.axes[0].point.y];
                let elbow = [kin.axes[1].point.x, kin.axes[1].point.y];
                let (d1, d2) = (sub(elbow, shoulder), sub(tip, elbow));
                let (l1, l2) = (d1[0].hypot(d1[1]), d2[0].hypot(d2[1]));
                if l1 <= 0.0 || l2 <= 0.0 {
                    return Err(unsupported("a link has no length in the plane"));
                }
                let link1_at_zero = d1[1].atan2(d1[0]);
                Solver::TwoLink {
                    shoulder,
                    l1,
                    l2,
                    link1_at_zero,
                    relative_at_zero: d2[1].atan2(d2[0]) - link1_at_zero,
                    axis_signs: [kin.axes[0].axis.z.signum(), kin.axes[1].axis.z.signum()],
                }
            }
            (JointKind::Prismatic, JointKind::Prismatic) => {
                let j = ArmState::of(&model, &task, &zero).jacobian;
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                if det.abs() < 1e-12 {
                    return Err(unsupported("its prismatic axes do not span the x-y plane"));
                }
                Solver::Prismatic {
                    hand_at_zero: tip,
                    inverse: [[j[1][1] / det, -j[0][1] / det], [-j[1][0] / det, j[0][0] / det]],
                }
            }
            _ => return Err(unsupported("its joints must be both revolute or both prismatic")),
        };
        Ok(PlanarArm {
            name: robot.name.clone(),
            model,
            task,
            solver,
        })
    }

    /// Whether the arm is a 2R arm (its posture depends on the [`Elbow`]).
    pub fn is_two_link(&self) -> bool {
        matches!(self.solver, Solver::TwoLink { .. })
    }

    /// The hand position `[x, y]` (m) at `q` (forward kinematics of the tool point).
    pub fn hand(&self, q: &[f64]) -> [f64; 2] {
        let p = kinematics(&self.model, q).tool.position;
        [p.x, p.y]
    }

    /// The joint values that put the hand at `hand` (m), revolute angles in (-pi, pi] (rad):
    /// for a 2R arm the closed form with the elbow sign `elbow` (`cos psi_2 = (d^2 - l1^2 -
    /// l2^2) / (2 l1 l2)`), for a prismatic arm `q = J^-1 (r - r(0))` (`elbow` ignored). `None`
    /// if the point is out of reach (`|cos psi_2| > 1`).
    pub fn posture(&self, hand: [f64; 2], elbow: Elbow) -> Option<Vec<f64>> {
        let q = match self.solver {
            Solver::TwoLink {
                shoulder,
                l1,
                l2,
                link1_at_zero,
                relative_at_zero,
                axis_signs,
            } => {
                let d = sub(hand, shoulder);
                let c = (d[0] * d[0] + d[1] * d[1] - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
                if c.abs() > 1.0 + 1e-12 || c.is_nan() {
                    return None;
                }
                let relative = elbow.sign() * c.clamp(-1.0, 1.0).acos();
                let link1 = d[1].atan2(d[0]) - (l2 * relative.sin()).atan2(l1 + l2 * relative.cos());
                vec![
                    wrap(axis_signs[0] * (link1 - link1_at_zero)),
                    wrap(axis_signs[1] * (relative - relative_at_zero)),
                ]
            }
            Solver::Prismatic { hand_at_zero, inverse } => {
                let d = sub(hand, hand_at_zero);
                inverse.iter().map(|row| row[0] * d[0] + row[1] * d[1]).collect()
            }
        };
        q.iter().all(|v| v.is_finite()).then_some(q)
    }

    /// `J` (task rows) and `M` at `q` ([`ArmState::of`]).
    pub fn state(&self, q: &[f64]) -> ArmState {
        ArmState::of(&self.model, &self.task, q)
    }
}

/// The operator: a planar 2R arm, its joint torque limits and its elbow sign.
#[derive(Clone, Debug)]
pub struct OperatorArm {
    /// The arm (its file's inertials are the operator's; Table 4.1 for chapter 4).
    pub arm: PlanarArm,
    /// `tau_i,max` per joint (N m), the diagonal of `T_op^-1` (4.10).
    pub torque_limits: Vec<f64>,
    /// The operator's posture.
    pub elbow: Elbow,
}

/// A master arm held by the operator, with the posture it takes.
#[derive(Clone, Debug)]
pub struct MasterCase {
    /// A short name ("ia-1", ...).
    pub name: String,
    /// What the case is.
    pub description: String,
    /// The master arm.
    pub arm: PlanarArm,
    /// Its elbow sign (ignored for a prismatic arm).
    pub elbow: Elbow,
}

/// A grid of hand positions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WorkArea {
    /// A fan about `center`: `radii` radii evenly from `radius[0]` to `radius[1]` (m) and `angles`
    /// directions evenly from `angle_deg[0]` to `angle_deg[1]` (degrees from +x,
    /// counter-clockwise). The hand at (r, a) is `center + r (cos a, sin a)`. A grid of it has
    /// `x` = the radii (m) and `y` = the angles (deg).
    Fan {
        /// The fan's centre (m).
        center: [f64; 2],
        /// The smallest and largest radius (m).
        radius: [f64; 2],
        /// The first and last direction (deg).
        angle_deg: [f64; 2],
        /// The number of radii.
        radii: usize,
        /// The number of directions.
        angles: usize,
    },
    /// A rectangle: `nx` values of x evenly over `x` and `ny` of y over `y` (m).
    Rectangle {
        /// The x range (m).
        x: [f64; 2],
        /// The y range (m).
        y: [f64; 2],
        /// The number of x values.
        nx: usize,
        /// The number of y values.
        ny: usize,
    },
}

impl WorkArea {
    /// The fan of CONTROL.md 5.4 [proposed; Fig. 4.3 is missing]: about the operator's shoulder
    /// at the origin, `r in [0.20, 0.45]` m (11 radii), angle in [45, 135] deg (19 directions).
    pub const CHAPTER_4: WorkArea = WorkArea::Fan {
        center: [0.0, 0.0],
        radius: [0.20, 0.45],
        angle_deg: [45.0, 135.0],
        radii: 11,
        angles: 19,
    };

    /// The grid's axes, x then y: their values and labels with units.
    pub fn axes(&self) -> [GridAxis; 2] {
        let axis = |values, label| GridAxis { values, label };
        match *self {
            WorkArea::Fan {
                radius,
                angle_deg,
                radii,
                angles,
                ..
            } => [
                axis(linspace(radius, radii), "r [m]"),
                axis(linspace(angle_deg, angles), "angle [deg]"),
            ],
            WorkArea::Rectangle { x, y, nx, ny } => [axis(linspace(x, nx), "x [m]"), axis(linspace(y, ny), "y [m]")],
        }
    }

    /// The hand position (m) at grid values `(x, y)` of [`WorkArea::axes`].
    pub fn hand(&self, x: f64, y: f64) -> [f64; 2] {
        match *self {
            WorkArea::Fan { center, .. } => {
                let (s, c) = y.to_radians().sin_cos();
                [center[0] + x * c, center[1] + x * s]
            }
            WorkArea::Rectangle { .. } => [x, y],
        }
    }
}

/// One axis of a grid over a [`WorkArea`].
#[derive(Clone, Debug, PartialEq)]
pub struct GridAxis {
    /// The values, evenly spaced and increasing (for a range given low to high).
    pub values: Vec<f64>,
    /// The label with its unit (`r [m]`, `angle [deg]`, `x [m]`, `y [m]`).
    pub label: &'static str,
}

/// Which index an [`IndexField`] holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum GridIndex {
    /// The operator's own `w_d` (4.6) of `G_op`, no load ((m/s^2)^2 for m = 2).
    OperatorWd,
    /// The master-arm manipulability `w~_d` (4.14) ((m/s^2)^2 for m = 2).
    Wd,
    /// The similarity index `rho` (4.22).
    Rho,
    /// The collision similarity `rho_s` (5.51) with the master held.
    RhoS,
}

impl GridIndex {
    /// All four, in the order above.
    pub const ALL: [GridIndex; 4] = [GridIndex::OperatorWd, GridIndex::Wd, GridIndex::Rho, GridIndex::RhoS];

    /// A short key: `w_d_operator`, `w_d`, `rho`, `rho_s`.
    pub fn key(self) -> &'static str {
        match self {
            GridIndex::OperatorWd => "w_d_operator",
            GridIndex::Wd => "w_d",
            GridIndex::Rho => "rho",
            GridIndex::RhoS => "rho_s",
        }
    }

    /// A title with the equation and the unit (for m = 2).
    pub fn title(self) -> &'static str {
        match self {
            GridIndex::OperatorWd => "operator, no load: w_d (4.6) [(m/s^2)^2]",
            GridIndex::Wd => "master-arm manipulability w~_d (4.14) [(m/s^2)^2]",
            GridIndex::Rho => "similarity rho (4.22)",
            GridIndex::RhoS => "collision similarity rho_s (5.51)",
        }
    }
}

/// One index over a grid, for a heat map: `values[j][i]` at `(x[i], y[j])`, `NaN` where an arm
/// cannot reach or the index is not defined.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct IndexField {
    /// The index.
    pub index: GridIndex,
    /// The x axis label with its unit (`r [m]` on a fan, `x [m]` on a rectangle).
    pub x_label: &'static str,
    /// The y axis label with its unit (`angle [deg]` on a fan, `y [m]` on a rectangle).
    pub y_label: &'static str,
    /// The x values.
    pub x: Vec<f64>,
    /// The y values.
    pub y: Vec<f64>,
    /// The index values, by rows of constant y.
    pub values: Vec<Vec<f64>>,
}

impl IndexField {
    /// The values row by row from the lowest y, each row from the lowest x (the order of a heat
    /// map's cells, `plot::HeatMap::grid`).
    pub fn flat(&self) -> Vec<f64> {
        self.values.concat()
    }

    /// The x and y ranges of cells centred on the grid points (each grid value widened by half a
    /// step on both ends), for a heat map whose cells are the grid points. A single value gets a
    /// cell of width 1.
    pub fn cell_ranges(&self) -> [(f64, f64); 2] {
        let range = |v: &[f64]| {
            let (lo, hi) = (v.first().copied().unwrap_or(0.0), v.last().copied().unwrap_or(0.0));
            let half = if v.len() > 1 {
                0.5 * (hi - lo) / (v.len() - 1) as f64
            } else {
                0.5
            };
            (lo - half, hi + half)
        };
        [range(&self.x), range(&self.y)]
    }

    /// The mean of the finite values, `None` if there is none.
    pub fn mean(&self) -> Option<f64> {
        let finite: Vec<f64> = self
            .values
            .iter()
            .flatten()
            .copied()
            .filter(|v| v.is_finite())
            .collect();
        (!finite.is_empty()).then(|| finite.iter().sum::<f64>() / finite.len() as f64)
    }

    /// The smallest and largest finite value, `None` if there is none.
    pub fn range(&self) -> Option<[f64; 2]> {
        let finite = self.values.iter().flatten().copied().filter(|v| v.is_finite());
        finite.fold(None, |acc, v| match acc {
            None => Some([v, v]),
            Some([lo, hi]) => Some([lo.min(v), hi.max(v)]),
        })
    }
}

/// The indices of one master case over a [`WorkArea`].
#[derive(Clone, Debug)]
pub struct MasterGrid {
    /// The case's name.
    pub case: String,
    /// The work area.
    pub area: WorkArea,
    /// The grid's x values ([`WorkArea::axes`]).
    pub x: Vec<f64>,
    /// The grid's y values.
    pub y: Vec<f64>,
    /// The hand positions (m), `hands[j][i]` at `(x[i], y[j])`.
    pub hands: Vec<Vec<[f64; 2]>>,
    /// The indices there, `None` where the operator or the master cannot reach (or an inertia
    /// matrix is singular).
    pub points: Vec<Vec<Option<MasterManipulability>>>,
}

impl MasterGrid {
    /// One index as a heat-map field.
    pub fn field(&self, index: GridIndex) -> IndexField {
        let [GridAxis { label: x_label, .. }, GridAxis { label: y_label, .. }] = self.area.axes();
        IndexField {
            index,
            x_label,
            y_label,
            x: self.x.clone(),
            y: self.y.clone(),
            values: self
                .points
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|p| p.as_ref().map_or(f64::NAN, |p| p.value(index)))
                        .collect()
                })
                .collect(),
        }
    }

    /// The manipulability ellipses at every reached point: of `G~` (`loaded`, Figs. 4.4-4.10 (a))
    /// or of `G_op` (the operator with no load, Fig. 4.11). Only for m = 2.
    pub fn ellipses(&self, loaded: bool) -> Vec<Ellipse> {
        let mut out = Vec::new();
        for (row, hands) in self.points.iter().zip(&self.hands) {
            for (p, &hand) in row.iter().zip(hands) {
                let Some(p) = p else { continue };
                let g = if loaded { p.g_tilde.as_ref() } else { Some(&p.g_op) };
                if let Some(g) = g.filter(|g| g.len() == 2) {
                    out.push(Ellipse::of(g, hand));
                }
            }
        }
        out
    }
}

/// Evaluates [`master_manipulability`] at every hand point of `area`: the operator's posture by
/// its elbow sign, the master's by its own.
pub fn master_grid(operator: &OperatorArm, master: &MasterCase, area: &WorkArea) -> MasterGrid {
    let [GridAxis { values: x, .. }, GridAxis { values: y, .. }] = area.axes();
    let hands: Vec<Vec<[f64; 2]>> = y
        .iter()
        .map(|&b| x.iter().map(|&a| area.hand(a, b)).collect())
        .collect();
    let points = hands
        .iter()
        .map(|row| {
            row.iter()
                .map(|&hand| {
                    let q_op = operator.arm.posture(hand, operator.elbow)?;
                    let q_m = master.arm.posture(hand, master.elbow)?;
                    master_manipulability(
                        &operator.arm.state(&q_op),
                        &operator.torque_limits,
                        &master.arm.state(&q_m),
                    )
                })
                .collect()
        })
        .collect();
    MasterGrid {
        case: master.name.clone(),
        area: *area,
        x,
        y,
        hands,
        points,
    }
}

// ---------------------------------------------------------------------------------------------
// The chapter 4 example: Table 4.1 and the master cases of CONTROL.md 5.4
// ---------------------------------------------------------------------------------------------

/// The numerical example of thesis 4.3.3 with the geometry CONTROL.md 5.4 proposes: the Table 4.1
/// operator (shoulder at the origin, facing +y, elbow sign +1, `tau_max = (15, 10)` N m), the
/// seven master cases and the fan work area.
///
/// The operator is `ch4_operator.yaml` (Table 4.1: l = 0.25, 0.30 m, m = 1.5 kg), not
/// `operator2.yaml`, which is the Table 5.1 operator of the chapter 5 simulation (l = 1 m,
/// m = 1 kg); any [`OperatorArm`] works with [`master_grid`].
#[derive(Clone, Debug)]
pub struct Chapter4 {
    /// The operator (`ch4_operator.yaml`).
    pub operator: OperatorArm,
    /// The master cases ia-1, ia-2, ib-1, ib-2, ii-1, ii-2, iii, in that order.
    pub cases: Vec<MasterCase>,
    /// [`WorkArea::CHAPTER_4`].
    pub area: WorkArea,
}

impl Chapter4 {
    /// Loads the operator and the masters from the robot files in `robots` (the workspace's
    /// `robots/`): `ch4_operator.yaml` (the operator, and the same-origin master of ib),
    /// `ch4_master_opposite.yaml` (ia), `ch4_master_cartesian_1.yaml` (ii-1),
    /// `ch4_master_cartesian_2.yaml` (ii-2) and `ch4_master_homogeneous.yaml` (iii).
    pub fn load(robots: impl AsRef<Path>) -> Result<Chapter4, ManipulabilityError> {
        let dir = robots.as_ref();
        let arm = |file: &str| PlanarArm::from_yaml_file(dir.join(file));
        let operator = arm("ch4_operator.yaml")?;
        let opposite = arm("ch4_master_opposite.yaml")?;
        let case = |name: &str, description: &str, arm: &PlanarArm, elbow| MasterCase {
            name: name.to_string(),
            description: description.to_string(),
            arm: arm.clone(),
            elbow,
        };
        let cases = vec![
            case(
                "ia-1",
                "articulated, opposite origin (base at (0, 0.55) m), master elbow +1 (posture I)",
                &opposite,
                Elbow::Positive,
            ),
            case(
                "ia-2",
                "articulated, opposite origin, master elbow -1 (posture II)",
                &opposite,
                Elbow::Negative,
            ),
            case(
                "ib-1",
                "articulated, same origin, elbow opposite to the operator's (posture III)",
                &operator,
                Elbow::Negative,
            ),
            case(
                "ib-2",
                "articulated, same origin, the operator's elbow (posture IV: exoskeleton)",
                &operator,
                Elbow::Positive,
            ),
            case(
                "ii-1",
                "Cartesian, m_x = 0.5 kg, m_y = 2.5 kg",
                &arm("ch4_master_cartesian_1.yaml")?,
                Elbow::Positive,
            ),
            case(
                "ii-2",
                "Cartesian, m_x = 2.5 kg, m_y = 0.5 kg",
                &arm("ch4_master_cartesian_2.yaml")?,
                Elbow::Positive,
            ),
            case(
                "iii",
                "homogeneous inertia, m_x = m_y = 1.5 kg",
                &arm("ch4_master_homogeneous.yaml")?,
                Elbow::Positive,
            ),
        ];
        Ok(Chapter4 {
            operator: OperatorArm {
                arm: operator,
                torque_limits: TABLE_4_1_TORQUE_LIMITS.to_vec(),
                elbow: Elbow::Positive,
            },
            cases,
            area: WorkArea::CHAPTER_4,
        })
    }

    /// Every case's grid over `area` (for pictures; [`WorkArea::CHAPTER_4`] for the table).
    pub fn grids(&self, area: &WorkArea) -> Vec<MasterGrid> {
        self.cases
            .iter()
            .map(|c| master_grid(&self.operator, c, area))
            .collect()
    }

    /// The table of CONTROL.md 5.4 on [`Chapter4::area`]: the operator with no load, then one row
    /// per case.
    pub fn table(&self) -> Vec<Chapter4Row> {
        let grids = self.grids(&self.area);
        let mut rows = Vec::with_capacity(grids.len() + 1);
        if let Some(first) = grids.first() {
            let [lo, hi] = first.field(GridIndex::OperatorWd).range().unwrap_or([f64::NAN; 2]);
            rows.push(Chapter4Row {
                case: "operator".to_string(),
                description: "operator, no load (w_d of G_op)".to_string(),
                w_d_min: lo,
                w_d_max: hi,
                w_d_ratio: hi / lo,
                rho_min: None,
                rho_max: None,
                rho_s_min: None,
                rho_s_max: None,
                rho_mean: None,
                rho_s_mean: None,
            });
        }
        for (grid, case) in grids.iter().zip(&self.cases) {
            let [lo, hi] = grid.field(GridIndex::Wd).range().unwrap_or([f64::NAN; 2]);
            let rho = grid.field(GridIndex::Rho).range();
            let rho_s = grid.field(GridIndex::RhoS).range();
            rows.push(Chapter4Row {
                case: case.name.clone(),
                description: case.description.clone(),
                w_d_min: lo,
                w_d_max: hi,
                w_d_ratio: hi / lo,
                rho_min: rho.map(|r| r[0]),
                rho_max: rho.map(|r| r[1]),
                rho_s_min: rho_s.map(|r| r[0]),
                rho_s_max: rho_s.map(|r| r[1]),
                rho_mean: grid.field(GridIndex::Rho).mean(),
                rho_s_mean: grid.field(GridIndex::RhoS).mean(),
            });
        }
        rows
    }
}

/// One row of the chapter 4 table (CONTROL.md 5.4): the extremes of an index over the grid.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Chapter4Row {
    /// `operator`, `ia-1`, ..., `iii`.
    pub case: String,
    /// What the case is.
    pub description: String,
    /// The smallest `w~_d` (4.14) (the operator's `w_d` (4.6) in the first row), (m/s^2)^2.
    pub w_d_min: f64,
    /// The largest.
    pub w_d_max: f64,
    /// Largest over smallest: 1 for a uniform distribution.
    pub w_d_ratio: f64,
    /// The smallest `rho` (4.22); `None` for the operator.
    pub rho_min: Option<f64>,
    /// The largest `rho`.
    pub rho_max: Option<f64>,
    /// The smallest `rho_s` (5.51); `None` for the operator.
    pub rho_s_min: Option<f64>,
    /// The largest `rho_s`.
    pub rho_s_max: Option<f64>,
    /// The mean of `rho` over the grid points (not in CONTROL.md's table; it decides "(ib-1) is
    /// worse than (iii)", whose extremes overlap).
    pub rho_mean: Option<f64>,
    /// The mean of `rho_s` over the grid points.
    pub rho_s_mean: Option<f64>,
}

/// The chapter 4 table of CONTROL.md 5.4 computed from the robot files in `robots` (the
/// workspace's `robots/`): [`Chapter4::load`] then [`Chapter4::table`].
pub fn chapter4_table(robots: impl AsRef<Path>) -> Result<Vec<Chapter4Row>, ManipulabilityError> {
    Ok(Chapter4::load(robots)?.table())
}

/// The rows as a Markdown table with the columns of CONTROL.md 5.4 and the mean `rho` (`w~_d`
/// to 0.1, the ratio and the similarities to 4 digits; `-` where not defined).
pub fn chapter4_markdown(rows: &[Chapter4Row]) -> String {
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
    let mut out = String::from(
        "| case | w~_d min | w~_d max | max/min | rho min | rho max | rho_s min | rho_s max | rho mean |\n\
         | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for r in rows {
        out.push_str(&format!(
            "| {} | {:.1} | {:.1} | {:.4} | {} | {} | {} | {} | {} |\n",
            r.case,
            r.w_d_min,
            r.w_d_max,
            r.w_d_ratio,
            opt(r.rho_min),
            opt(r.rho_max),
            opt(r.rho_s_min),
            opt(r.rho_s_max),
            opt(r.rho_mean)
        ));
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Small dense linear algebra
// ---------------------------------------------------------------------------------------------

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// An angle in (-pi, pi].
fn wrap(a: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let w = (a + pi).rem_euclid(2.0 * pi) - pi;
    if w <= -pi { w + 2.0 * pi } else { w }
}

fn linspace([lo, hi]: [f64; 2], n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect(),
    }
}

fn transpose(a: &[Vec<f64>]) -> Matrix {
    let cols = a.first().map_or(0, Vec::len);
    (0..cols).map(|j| a.iter().map(|row| row[j]).collect()).collect()
}

fn mul(a: &[Vec<f64>], b: &[Vec<f64>]) -> Matrix {
    let cols = b.first().map_or(0, Vec::len);
    a.iter()
        .map(|row| {
            (0..cols)
                .map(|j| row.iter().zip(b).map(|(x, brow)| x * brow[j]).sum())
                .collect()
        })
        .collect()
}

fn add(a: &[Vec<f64>], b: &[Vec<f64>]) -> Matrix {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.iter().zip(y).map(|(u, v)| u + v).collect())
        .collect()
}

/// `tr(A B^T) = sum a_ij b_ij`.
fn frobenius(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(u, v)| u * v))
        .sum()
}

/// `A X = B` by Gaussian elimination with partial pivoting; `None` if `A` is singular (a pivot at
/// most [`SINGULAR_PIVOT`] times the largest entry of `A`).
fn solve(a: &[Vec<f64>], b: &[Vec<f64>]) -> Option<Matrix> {
    let n = a.len();
    assert!(a.iter().all(|r| r.len() == n) && b.len() == n, "solve: shapes");
    let k = b.first().map_or(0, Vec::len);
    let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut m: Matrix = a
        .iter()
        .zip(b)
        .map(|(r, s)| [r.as_slice(), s.as_slice()].concat())
        .collect();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))?;
        if m[p][c].is_nan() || m[p][c].abs() <= SINGULAR_PIVOT * scale {
            return None;
        }
        m.swap(c, p);
        for r in c + 1..n {
            let f = m[r][c] / m[c][c];
            if f != 0.0 {
                for j in c..n + k {
                    m[r][j] -= f * m[c][j];
                }
            }
        }
    }
    let mut x = vec![vec![0.0; k]; n];
    for r in (0..n).rev() {
        for j in 0..k {
            let s: f64 = (r + 1..n).map(|i| m[r][i] * x[i][j]).sum();
            x[r][j] = (m[r][n + j] - s) / m[r][r];
        }
    }
    Some(x)
}

/// `sqrt(det(A A^T))` (A m x n) as the product of the m singular values of `A` (0 for m > n):
/// the same number, but accurate to round-off relative to each singular value, where the
/// determinant of `A A^T` loses the small ones near a singularity.
fn gram_root(a: &[Vec<f64>]) -> f64 {
    let n = a.first().map_or(0, Vec::len);
    if a.len() > n {
        return 0.0;
    }
    left_singular(a).0.iter().product()
}

/// The singular values of `A` (r x c), largest first, and the matching left singular vectors
/// (the columns of the r x r result), by one-sided Jacobi rotations on the columns of `A^T`:
/// `A^T V = U Sigma`, so `A = V Sigma U^T`. Only the first `min(r, c)` values are meaningful
/// when `c < r` (the rest are 0).
fn left_singular(a: &[Vec<f64>]) -> (Vec<f64>, Matrix) {
    let r = a.len();
    // b[k] is column k of A^T, i.e. row k of A.
    let mut b: Matrix = a.to_vec();
    let mut v: Matrix = (0..r)
        .map(|i| (0..r).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
        .collect();
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    for _sweep in 0..100 {
        let mut rotated = false;
        for i in 0..r {
            for j in i + 1..r {
                let (alpha, beta, gamma) = (dot(&b[i], &b[i]), dot(&b[j], &b[j]), dot(&b[i], &b[j]));
                if gamma == 0.0 || gamma.abs() <= 1e-15 * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                let rotate = |m: &mut Matrix, by_rows: bool| {
                    let len = if by_rows { m[i].len() } else { m.len() };
                    for k in 0..len {
                        let (x, y) = if by_rows {
                            (m[i][k], m[j][k])
                        } else {
                            (m[k][i], m[k][j])
                        };
                        let (nx, ny) = (c * x - s * y, s * x + c * y);
                        if by_rows {
                            (m[i][k], m[j][k]) = (nx, ny);
                        } else {
                            (m[k][i], m[k][j]) = (nx, ny);
                        }
                    }
                };
                rotate(&mut b, true);
                rotate(&mut v, false);
            }
        }
        if !rotated {
            break;
        }
    }
    let mut order: Vec<usize> = (0..r).collect();
    let norms: Vec<f64> = b.iter().map(|x| dot(x, x).sqrt()).collect();
    order.sort_by(|&i, &j| norms[j].total_cmp(&norms[i]));
    let sigma = order.iter().map(|&k| norms[k]).collect();
    let vectors = (0..r).map(|row| order.iter().map(|&k| v[row][k]).collect()).collect();
    (sigma, vectors)
}
