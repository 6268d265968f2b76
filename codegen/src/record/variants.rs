//! The ways of computing each generated function: where several correct
//! algorithms exist, each is recorded and the cheapest kept.

use std::fmt;

use crate::recursions::luh::Form;

/// An algorithm for the inverse dynamics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum IdAlgorithm {
    /// The thesis's unified algorithm in base coordinates (7.40)-(7.61).
    Unified,
    /// Luh's recursion in link coordinates, in one form.
    Luh(Form),
    /// Luh's recursion on the regrouped (base) inertial parameters.
    LuhRegrouped(Form),
}

/// An algorithm for M(q).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MassAlgorithm {
    /// Composite rigid bodies at the tool point.
    Composite,
    /// The columns of Luh's recursion at unit accelerations.
    LuhColumns,
    /// The composite-rigid-body algorithm in link coordinates.
    Crba,
    /// The same on the regrouped (base) inertial parameters.
    CrbaRegrouped,
}

/// What [`Variant::Rates`] computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Rate {
    /// J (7.14)-(7.16).
    Jacobian,
    /// J qdot (7.14)-(7.20).
    TipVelocity,
    /// Jdot qdot (7.14)-(7.24).
    JdotQdot,
}

/// One way of computing one generated function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Variant {
    /// The tool pose (7.11)-(7.13): in one pass, or in two halves that meet
    /// at link frame `halves_at`.
    Pose {
        /// Where the halves meet.
        halves_at: Option<usize>,
    },
    /// J, J qdot or Jdot qdot, in the world or in link frame `frame` and rotated into the world.
    Rates {
        /// Which.
        rate: Rate,
        /// The link frame the computation runs in (`None`: the world).
        frame: Option<usize>,
    },
    /// The inverse dynamics.
    InverseDynamics(IdAlgorithm),
    /// M(q).
    MassMatrix(MassAlgorithm),
    /// Everything of one state in one body.
    Unified {
        /// The inverse dynamics.
        id: IdAlgorithm,
        /// M(q).
        mass: MassAlgorithm,
        /// The link frame J, J qdot and Jdot qdot are computed in (`None`: with the pose, in the world).
        rates_frame: Option<usize>,
    },
    /// A resolved acceleration control cycle: (7.4)-(7.10), the numeric solve
    /// of (7.8), the torques (8.2).
    Rac {
        /// The inverse dynamics of (8.2), reusing the cycle's kinematics.
        id: IdAlgorithm,
    },
    /// The identification regressor: one column per base parameter, each
    /// Luh's recursion (in one form) with that parameter alone equal to 1,
    /// then one column of `qd_i` per joint for viscous friction.
    Regressor(Form),
    /// The base parameters' values: the standard parameters of each link
    /// about its frame origin, combined as the regrouping says.
    BaseParameterValues,
}

/// The inverse dynamics algorithms, in the order they are tried (ties keep the first).
pub(crate) fn id_algorithms(regrouped: bool) -> Vec<IdAlgorithm> {
    let plain = std::iter::once(IdAlgorithm::Unified).chain(Form::ALL.iter().map(|&f| IdAlgorithm::Luh(f)));
    let on_base = Form::ALL.iter().map(|&f| IdAlgorithm::LuhRegrouped(f));
    plain.chain(on_base.filter(|_| regrouped)).collect()
}

/// The M(q) algorithms, in the order they are tried.
pub(crate) fn mass_algorithms(regrouped: bool) -> Vec<MassAlgorithm> {
    let mut all = vec![MassAlgorithm::Composite, MassAlgorithm::LuhColumns, MassAlgorithm::Crba];
    if regrouped {
        all.push(MassAlgorithm::CrbaRegrouped);
    }
    all
}

fn form_name(f: Form) -> &'static str {
    match (f.acceleration_operator, f.gyroscopic_products) {
        (true, true) => "(acceleration operator, gyroscopic products)",
        (false, false) => "(textbook form)",
        (true, false) => "(acceleration operator)",
        (false, true) => "(gyroscopic products)",
    }
}

impl fmt::Display for IdAlgorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            IdAlgorithm::Unified => write!(f, "the thesis's unified algorithm in base coordinates (7.40)-(7.61)"),
            IdAlgorithm::Luh(form) => write!(f, "Luh's recursion in link coordinates {}", form_name(form)),
            IdAlgorithm::LuhRegrouped(form) => write!(
                f,
                "Luh's recursion in link coordinates on regrouped (base) inertial parameters {}",
                form_name(form)
            ),
        }
    }
}

impl fmt::Display for MassAlgorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MassAlgorithm::Composite => "composite rigid bodies at the tool point",
            MassAlgorithm::LuhColumns => "columns of Luh's recursion",
            MassAlgorithm::Crba => "the composite-rigid-body algorithm in link coordinates",
            MassAlgorithm::CrbaRegrouped => {
                "the composite-rigid-body algorithm in link coordinates on regrouped (base) inertial parameters"
            }
        })
    }
}

impl fmt::Display for Variant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Variant::Pose { halves_at: None } => write!(f, "(7.11)-(7.13)"),
            Variant::Pose { halves_at: Some(j) } => write!(
                f,
                "(7.11)-(7.13) in two halves: base to link frame {j}, link frame {j} to the tool"
            ),
            Variant::Rates { rate, frame } => {
                let what = match rate {
                    Rate::Jacobian => "(7.14)-(7.16)",
                    Rate::TipVelocity => "(7.14)-(7.20)",
                    Rate::JdotQdot => "(7.14)-(7.24)",
                };
                match frame {
                    None => write!(f, "{what} in world coordinates"),
                    Some(j) => write!(
                        f,
                        "{what} in the coordinates of link frame {j}, then rotated into the world"
                    ),
                }
            }
            Variant::InverseDynamics(id) => write!(f, "{id}"),
            Variant::MassMatrix(m) => write!(f, "{m}"),
            Variant::Unified { id, mass, rates_frame } => {
                write!(f, "inverse dynamics by {id}; M by {mass}")?;
                match rates_frame {
                    None => Ok(()),
                    Some(j) => write!(f, "; J, J qdot and Jdot qdot in link frame {j}, rotated into the world"),
                }
            }
            Variant::Regressor(form) => write!(
                f,
                "one column per base parameter, Luh's recursion in link coordinates {} with that parameter \
                 alone equal to 1 (no friction), then `qd_i` per joint for viscous friction",
                form_name(form)
            ),
            Variant::BaseParameterValues => write!(
                f,
                "each link's standard parameters about its frame origin (`h = m c`, `I_o = I_c + m (|c|^2 E - c \
                 c^T)`), combined as `BASE_PARAMETERS` says"
            ),
            Variant::Rac { id } => write!(
                f,
                "error and adjusted acceleration (7.4)-(7.10), the numeric solve of (7.8), torques (8.2) by {id}"
            ),
        }
    }
}
