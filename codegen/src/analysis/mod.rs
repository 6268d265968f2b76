//! Chapter 2 analyses of 1-DOF bilateral master-slave laws (thesis 2.2-2.5, 3.3; CONTROL.md 4),
//! and the manipulability of master arms of chapter 4 and 5.6 (CONTROL.md 5).
//!
//! Everything here is linear, 1-DOF and in the Laplace variable `s` (on the frequency axis
//! `s = j w`, `w` in rad/s). The pieces, in the order the thesis builds them:
//!
//! - [`law`]: the general law (2.5)-(2.6) as 16 gains ([`GeneralLaw`]), and every scheme of
//!   chapters 2, 3 and 6 as a setting of it: the conventional schemes of 2.2
//!   ([`GeneralLaw::chapter2`], [`GeneralLaw::chapter6`]; own-velocity and velocity-error damping
//!   kept apart), ideal response III (3.17)-(3.18), the law with intervenient impedance
//!   (3.22)-(3.23) and the chapter 6 kappa law ([`KappaLaw`]).
//! - [`two_port`]: the network coefficients `P, Q, R, S` (2.12)-(2.13), the two-port
//!   numerators and denominators `N_ij`, `D_Z`, `D_Y` (2.15)-(2.19) ([`TwoPort`]), conditions
//!   (A)-(D) and the ideal response achieved, the transfer functions (2.39)-(2.54) and stability
//!   from the roots of (2.55).
//! - [`indices`]: the performance indices `J_p`, `J_f` (2.45)-(2.46) and their relative forms
//!   (2.51)-(2.52), by adaptive Gauss-Kronrod quadrature.
//! - [`passivity`](mod@passivity): the scattering matrix (2.59), its largest singular value on a frequency grid,
//!   the pole check and the verdict; the closed form (3.30)-(3.32) of (3.22)-(3.23) (typos
//!   corrected) and its parameter conditions.
//! - [`polynomial`]: the exact Laurent-polynomial arithmetic underneath (with per-coefficient
//!   round-off scales, which give the polynomial identities a meaningful tolerance), rational
//!   functions and the Aberth-Ehrlich root finder; [`complex`]: a small complex type.
//! - [`manipulability`]: many-DOF and numeric in `f64`, not in `s`: Yoshikawa's and the dynamic
//!   manipulability (4.5)-(4.6), the master-arm manipulability with the operator's dynamics
//!   (4.7)-(4.14), the similarity indices `rho` (4.22) and `rho_s` (5.51), over a grid of the
//!   operator's work area, from the generic `M(q)` and `J(q)` of robot files; the chapter 4
//!   example of CONTROL.md 5.4 and its table ([`Chapter4`], [`chapter4_table`]).
//!
//! Conventions (CONTROL.md 1.1): `f_m` is the force the operator applies to the master, `f_s`
//! the force the slave applies to the object; port 2's current is `-I_s = -s X_s`. The object
//! `Z_L = m_w s + b_w + c_w/s` ([`Object`], with the limits `Z_L = 0` and `Z_L = infinity`) and
//! the operator `Z_G = m_op s + b_op + c_op/s` ([`Impedance`]) are in rigid contact. Chapter 6's
//! forces have the opposite sign; [`KappaLaw`] and [`GeneralLaw::chapter6`] are already converted.
//!
//! [`analyze`] gathers the results that `symdyn analyze` reports (DESIGN.md, "Analysis of a
//! 1-DOF pair").
//!
//! # Example
//!
//! The symmetric position servo of the chapter 2 example with the soft object (case 1),
//! CONTROL.md 4.4 and 4.6:
//!
//! ```
//! use symdyn::analysis::{
//!     analyze, AnalysisSettings, Arms, ConventionalScheme, GeneralLaw, Impedance, Object,
//! };
//!
//! let law = GeneralLaw::chapter2(ConventionalScheme::SymmetricPositionServo);
//! let object = Object::Impedance(Impedance::CHAPTER_2_CASE_1);
//! let a = analyze(&law, &Arms::THESIS, &Impedance::CHAPTER_2_OPERATOR, &object, &AnalysisSettings::default())
//!     .unwrap();
//! // Interpretation A: w in rad/s up to 2 pi 100, lag T = 1/(2 pi 50).
//! assert!((a.j_p - 0.03361).abs() < 5e-6); // m/(N s)
//! assert!((a.j_f - 304.2).abs() < 0.05); // 1/s
//! assert_eq!(a.ideal_response, None); // no acceleration signals: (C) cannot hold
//! assert!(a.stable);
//! // sigma_max(S(jw)) tends to 1 from below as w -> 0: passive, lossless only in the limit.
//! assert!(a.passive && (a.max_singular_value - 1.0).abs() < 1e-9);
//! ```

pub mod complex;
pub mod indices;
pub mod law;
pub mod manipulability;
pub mod passivity;
pub mod polynomial;
pub mod two_port;

pub use complex::Complex;
pub use indices::{FrequencyUnit, IndexSettings, Indices, Quadrature, Weight, performance_indices};
pub use law::{
    Arm, ArmSignals, Arms, ConventionalScheme, Damping, GeneralLaw, IntervenientParams, KappaLaw, ServoGains,
};
pub use manipulability::{
    ArmState, Chapter4, Chapter4Row, Elbow, Ellipse, GridAxis, GridIndex, IndexField, ManipulabilityError, MasterCase,
    MasterGrid, MasterManipulability, OperatorArm, PlanarArm, WorkArea, chapter4_markdown, chapter4_table, master_grid,
    master_manipulability,
};
pub use passivity::{
    FrequencyGrid, IntervenientPassivity, PASSIVITY_TOLERANCE, PassivityReport, intervenient_passivity,
    intervenient_scattering_matrix, intervenient_singular_values, passivity, singular_values,
};
pub use polynomial::{DEFAULT_TOLERANCE, Laurent, Rational};
pub use two_port::{
    Conditions, IdealResponse, Impedance, MARGINAL_DAMPING, NetworkCoefficients, Object, Stability, TransferFunctions,
    TwoPort,
};

use std::fmt;

/// Why an analysis could not be completed.
#[derive(Clone, Debug, PartialEq)]
pub enum AnalysisError {
    /// Settings out of range (the message says which).
    InvalidSettings(String),
    /// The quadrature did not reach its tolerance within its interval budget.
    QuadratureNotConverged {
        /// The best value reached.
        value: f64,
        /// Its error estimate.
        error_estimate: f64,
        /// The subintervals used.
        intervals: usize,
    },
    /// The integrand is not finite at `w` (a pole on the frequency axis, or a law that leaves
    /// the loop singular).
    NonFiniteIntegrand {
        /// The frequency (rad/s).
        w: f64,
    },
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::InvalidSettings(why) => write!(f, "invalid analysis settings: {why}"),
            AnalysisError::QuadratureNotConverged {
                value,
                error_estimate,
                intervals,
            } => write!(
                f,
                "the index integral did not converge: {value} +- {error_estimate} after {intervals} intervals"
            ),
            AnalysisError::NonFiniteIntegrand { w } => {
                write!(
                    f,
                    "the index integrand is not finite at w = {w} rad/s (a pole on the frequency axis?)"
                )
            }
        }
    }
}

impl std::error::Error for AnalysisError {}

/// Settings of [`analyze`].
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisSettings {
    /// Range, weight and measure of `J_p`, `J_f` (default: interpretation A).
    pub indices: IndexSettings,
    /// The frequencies for `sigma_max(S(jw))` (default: `logspace(-3, 5, 4001)` rad/s).
    pub grid: FrequencyGrid,
    /// The relative tolerance of polynomial identities and round-off coefficients
    /// (default [`DEFAULT_TOLERANCE`]).
    pub coefficient_tolerance: f64,
    /// The passivity tolerance on `sigma_max` (default [`PASSIVITY_TOLERANCE`]).
    pub passivity_tolerance: f64,
}

impl Default for AnalysisSettings {
    fn default() -> AnalysisSettings {
        AnalysisSettings {
            indices: IndexSettings::default(),
            grid: FrequencyGrid::default(),
            coefficient_tolerance: DEFAULT_TOLERANCE,
            passivity_tolerance: PASSIVITY_TOLERANCE,
        }
    }
}

/// The chapter 2 analysis of one law, arm pair, operator and object: the keys of `symdyn
/// analyze` (DESIGN.md).
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Conditions (A)-(D) (2.25)-(2.30).
    pub conditions: Conditions,
    /// The ideal response achieved, if any.
    pub ideal_response: Option<IdealResponse>,
    /// `J_p` (2.45).
    pub j_p: f64,
    /// `J_f` (2.46).
    pub j_f: f64,
    /// Relative `J_p` (2.51); `None` for `Z_L = 0`, `infinity`.
    pub j_p_relative: Option<f64>,
    /// Relative `J_f` (2.52); `None` for `Z_L = 0`, `infinity`.
    pub j_f_relative: Option<f64>,
    /// Every root of the characteristic polynomial (2.55) in the open left half-plane.
    pub stable: bool,
    /// The largest real part of those roots.
    pub max_root_real_part: f64,
    /// `max sigma_max(S(jw))` on the grid (2.58)-(2.59).
    pub max_singular_value: f64,
    /// Where it occurs (rad/s).
    pub at_frequency: f64,
    /// `sigma_max <= 1 + tolerance` on the grid and no right-half-plane pole of `S`.
    pub passive: bool,
}

/// Runs every chapter 2 analysis.
pub fn analyze(
    law: &GeneralLaw,
    arms: &Arms,
    operator: &Impedance,
    object: &Object,
    settings: &AnalysisSettings,
) -> Result<Analysis, AnalysisError> {
    let two_port = TwoPort::new(law, arms);
    let conditions = two_port.conditions(settings.coefficient_tolerance);
    let idx = performance_indices(&two_port, object, operator, &settings.indices)?;
    let stability = two_port.stability(object, operator, settings.coefficient_tolerance);
    let pass = passivity(&two_port, &settings.grid, settings.passivity_tolerance)?;
    Ok(Analysis {
        conditions,
        ideal_response: conditions.ideal_response(),
        j_p: idx.j_p,
        j_f: idx.j_f,
        j_p_relative: idx.j_p_relative,
        j_f_relative: idx.j_f_relative,
        stable: stability.stable,
        max_root_real_part: stability.max_real_part,
        max_singular_value: pass.max_singular_value,
        at_frequency: pass.at_frequency,
        passive: pass.passive,
    })
}
