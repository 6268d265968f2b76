//! The recursions, each written once over a [`Scalar`]: generic code that
//! imports the frames and the model, never the symbolic graph.
//!
//! A [`FramedRobot`] (numbers) is cast into a [`Model<S>`]: each constant goes
//! through a caller-supplied function that sees what the constant is
//! ([`Quantity`]) and its value, and returns an `S`. With `f64` that is the value
//! itself; a symbolic interpretation returns a literal (folded) or a parameter
//! (runtime). The algorithms then take `(&Model<S>, q, qd, qdd, wrench)` and return
//! values; they never compare scalars, so every interpretation follows one path.
//!
//! | module | computes | thesis |
//! | --- | --- | --- |
//! | [`kinematics`] | link frames, tool pose | (7.11)-(7.13) |
//! | [`jacobian`] | Jacobian, tip velocity, Jdot*qdot | (7.14)-(7.24) |
//! | [`unified`] | inverse dynamics in base coordinates, all outputs of one state | (7.40)-(7.61) |
//! | [`luh`] | Luh's Newton-Euler recursion in link coordinates | Luh, Walker, Paul 1980 |
//! | [`base_parameters`] | regrouped inertial parameters (same torques, more zeros) | Gautier 1991; Khalil and Kleinfinger 1987 |
//! | [`mass_matrix`] | M(q) by composite inertias, h(q, qdot) | |

pub mod base_parameters;
pub mod forward;
pub mod jacobian;
pub mod kinematics;
pub mod luh;
pub mod mass_matrix;
pub mod unified;

use crate::frames::{FramedRobot, Step};
use crate::model::JointKind;
pub use crate::scalar::Scalar;
pub use crate::spatial::{Axis, Mat3, Pose, Rotation, Vec3};

/// Which part of the model a constant belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Segment {
    /// World to frame 0.
    Base,
    /// Link `i` (0-based).
    Link(usize),
    /// Frame n to the tool frame.
    Tool,
}

/// What a constant of the model is. Lets an interpretation decide whether it
/// becomes a literal or a named parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// Cosine of the constant rotation `step` of `segment`.
    RotationCos(Segment, usize),
    /// Sine of the constant rotation `step` of `segment`.
    RotationSin(Segment, usize),
    /// Component `k` of the constant translation `step` of `segment`.
    Translation(Segment, usize, usize),
    /// The joint variable offset of link `i`.
    JointOffset(usize),
    /// Gravity component `k`, world coordinates.
    Gravity(usize),
    /// Mass of link `i`.
    Mass(usize),
    /// Centre-of-mass component `k` of link `i`, link frame.
    Com(usize, usize),
    /// Inertia tensor entry `(r, c)` with `r <= c` of link `i`, about the centre of mass.
    Inertia(usize, usize, usize),
    /// Viscous friction coefficient of joint `i`.
    Viscous(usize),
}

/// One step of a link transform, with its constants as `S`.
#[derive(Clone, Copy, Debug)]
pub enum ModelStep<S> {
    /// Constant rotation.
    Rotate(Rotation<S>),
    /// Constant translation in the current frame.
    Translate(Vec3<S>),
    /// The joint step.
    Joint,
}

/// A link of a [`Model`].
#[derive(Clone, Debug)]
pub struct ModelLink<S> {
    /// The joint's name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Offset added to q in the joint step.
    pub offset: S,
    /// Steps from frame i-1 to frame i.
    pub steps: Vec<ModelStep<S>>,
    /// Mass.
    pub mass: S,
    /// Centre of mass in frame i.
    pub com: Vec3<S>,
    /// Inertia about the centre of mass, frame-i axes (symmetric).
    pub inertia: Mat3<S>,
    /// Viscous friction coefficient.
    pub viscous: S,
}

/// A framed robot with its constants in the scalar `S`.
#[derive(Clone, Debug)]
pub struct Model<S> {
    /// World to frame 0.
    pub base: Vec<ModelStep<S>>,
    /// Links from base to tip.
    pub links: Vec<ModelLink<S>>,
    /// Frame n to the tool frame.
    pub tool: Vec<ModelStep<S>>,
    /// Gravity, world coordinates.
    pub gravity: Vec3<S>,
}

/// Which numbers a [`Model`]'s inertial constants are cast from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Inertials {
    /// The inertials as re-expressed in the robot's frames.
    InFrames,
    /// The file's own numbers (in the file's link frames), carried into the
    /// robot's frames by the model itself: `com = p + R com_file`,
    /// `I = R I_file R^T`. A constant that becomes a runtime parameter then
    /// means what the YAML means, whatever the frames.
    AsInFile,
}

impl Model<f64> {
    /// The model with its numeric values (the reference interpretation).
    pub fn numeric(robot: &FramedRobot) -> Model<f64> {
        Model::cast(robot, Inertials::InFrames, |_, value| value)
    }
}

impl<S: Scalar> Model<S> {
    /// Casts every constant of `robot` through `constant(what, value)`.
    pub fn cast(robot: &FramedRobot, inertials: Inertials, mut constant: impl FnMut(Quantity, f64) -> S) -> Model<S> {
        let file_inertials = inertials == Inertials::AsInFile;
        let mut steps = |segment: Segment, steps: &[Step]| -> Vec<ModelStep<S>> {
            steps
                .iter()
                .enumerate()
                .map(|(k, step)| match *step {
                    Step::Rotate { axis, angle } => ModelStep::Rotate(Rotation {
                        axis,
                        cos: constant(Quantity::RotationCos(segment, k), angle.cos),
                        sin: constant(Quantity::RotationSin(segment, k), angle.sin),
                    }),
                    Step::Translate(v) => ModelStep::Translate(Vec3::new(
                        constant(Quantity::Translation(segment, k, 0), v[0]),
                        constant(Quantity::Translation(segment, k, 1), v[1]),
                        constant(Quantity::Translation(segment, k, 2), v[2]),
                    )),
                    Step::TranslateSome { v, present } => {
                        let mut part = |j: usize| {
                            if present[j] {
                                constant(Quantity::Translation(segment, k, j), v[j])
                            } else {
                                S::zero()
                            }
                        };
                        ModelStep::Translate(Vec3::new(part(0), part(1), part(2)))
                    }
                    Step::Joint => ModelStep::Joint,
                })
                .collect()
        };
        let base = steps(Segment::Base, &robot.base);
        let tool = steps(Segment::Tool, &robot.tool);
        let link_steps: Vec<_> = robot
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| steps(Segment::Link(i), &l.steps))
            .collect();
        let links = robot
            .links
            .iter()
            .zip(link_steps)
            .enumerate()
            .map(|(i, (l, steps))| {
                let inertial = if file_inertials { &l.file_inertial } else { &l.inertial };
                let mut entry = [[S::zero(); 3]; 3];
                for r in 0..3 {
                    for c in r..3 {
                        let v = constant(Quantity::Inertia(i, r, c), inertial.inertia[r][c]);
                        entry[r][c] = v;
                        entry[c][r] = v;
                    }
                }
                let mass = constant(Quantity::Mass(i), inertial.mass);
                let mut com = Vec3::new(
                    constant(Quantity::Com(i, 0), inertial.com[0]),
                    constant(Quantity::Com(i, 1), inertial.com[1]),
                    constant(Quantity::Com(i, 2), inertial.com[2]),
                );
                if file_inertials && l.file_frame != Pose::identity() {
                    let rot = Mat3::<S>::constant_rows(l.file_frame.rotation.rows());
                    com = Vec3::constant(l.file_frame.position.to_array()) + rot.mul_vec(com);
                    let r = rot.rows();
                    let mut moved = [[S::zero(); 3]; 3];
                    for a in 0..3 {
                        for b in a..3 {
                            let mut v = S::zero();
                            for k in 0..3 {
                                for m in 0..3 {
                                    v = v + r[a][k] * entry[k][m] * r[b][m];
                                }
                            }
                            moved[a][b] = v;
                            moved[b][a] = v;
                        }
                    }
                    entry = moved;
                }
                ModelLink {
                    name: l.name.clone(),
                    kind: l.kind,
                    offset: constant(Quantity::JointOffset(i), l.offset),
                    steps,
                    mass,
                    com,
                    inertia: Mat3::from_rows(entry),
                    viscous: constant(Quantity::Viscous(i), l.viscous),
                }
            })
            .collect();
        let gravity = Vec3::new(
            constant(Quantity::Gravity(0), robot.gravity[0]),
            constant(Quantity::Gravity(1), robot.gravity[1]),
            constant(Quantity::Gravity(2), robot.gravity[2]),
        );
        Model {
            base,
            links,
            tool,
            gravity,
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// The same model with every constant mapped through `f` (to run a
    /// recursion in another scalar on numbers already cast).
    pub fn map<T: Scalar>(&self, f: impl Fn(S) -> T + Copy) -> Model<T> {
        let steps = |steps: &[ModelStep<S>]| -> Vec<ModelStep<T>> {
            steps
                .iter()
                .map(|s| match *s {
                    ModelStep::Rotate(r) => ModelStep::Rotate(Rotation {
                        axis: r.axis,
                        cos: f(r.cos),
                        sin: f(r.sin),
                    }),
                    ModelStep::Translate(p) => ModelStep::Translate(p.map(f)),
                    ModelStep::Joint => ModelStep::Joint,
                })
                .collect()
        };
        Model {
            base: steps(&self.base),
            links: self
                .links
                .iter()
                .map(|l| ModelLink {
                    name: l.name.clone(),
                    kind: l.kind,
                    offset: f(l.offset),
                    steps: steps(&l.steps),
                    mass: f(l.mass),
                    com: l.com.map(f),
                    inertia: l.inertia.map(f),
                    viscous: f(l.viscous),
                })
                .collect(),
            tool: steps(&self.tool),
            gravity: self.gravity.map(f),
        }
    }
}

/// Force and moment that the tool applies to the environment, at the tool
/// point, in world coordinates (the thesis's f_{n+1}, n_{n+1}).
#[derive(Clone, Copy, Debug)]
pub struct Wrench<S> {
    /// Force.
    pub force: Vec3<S>,
    /// Moment about the tool point.
    pub moment: Vec3<S>,
}

impl<S: Scalar> Wrench<S> {
    /// From `[fx, fy, fz, nx, ny, nz]`.
    pub fn from_array(w: [S; 6]) -> Self {
        Wrench {
            force: Vec3::new(w[0], w[1], w[2]),
            moment: Vec3::new(w[3], w[4], w[5]),
        }
    }
}
