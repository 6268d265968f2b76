//! Luh, Walker and Paul's recursive Newton-Euler inverse dynamics (1980), in link
//! coordinates: the classical reference against which the thesis compares its
//! unified algorithm (Table 7.1, "ID (Luh)"; Table 9.1 by frame type).
//!
//! Forward, the angular velocity `omega`, angular acceleration `omegadot` and the
//! linear acceleration `vdot` of the current frame's origin are carried in the
//! current frame's own coordinates through every step of every link:
//!
//! - constant rotation `R`: each vector becomes `R^T v`;
//! - constant translation `p`: `vdot += omegadot x p + omega x (omega x p)`;
//! - revolute joint: `omega += z qdot`, `omegadot += z qddot + omega x z qdot`, then
//!   the rotation `Rz(q + offset)`;
//! - prismatic joint, `p = z (q + offset)`: `vdot += omegadot x p + omega x (omega x p)
//!   + 2 omega x z qdot + z qddot`.
//!
//! Gravity enters as the base acceleration `vdot_0 = -gravity`. At frame i the
//! link's inertial force and moment are `F = m (vdot + omegadot x c + omega x (omega x c))`
//! and `N = I omegadot + omega x (I omega)` (about the centre of mass `c`).
//! Backward, the wrench `(f, n)` that link i-1 exerts on link i is carried back
//! through the same steps (rotation `R`: `R f`, `R n`; translation `p`:
//! `n += p x f`), and `tau_i` is its z component at the joint step plus `b_i qdot_i`.

use super::base_parameters::OriginInertia;
use super::kinematics::joint_rotation;
use super::{Model, ModelLink, ModelStep, Wrench};
use crate::model::JointKind;
use crate::scalar::{LinkPart, Scalar, Section};
use crate::spatial::{Axis, Mat3, Rotation, Vec3, acceleration_operator, gyroscopic};

/// Motion of a frame origin, in that frame's coordinates.
#[derive(Clone, Copy, Debug)]
struct Motion<S> {
    w: Vec3<S>,
    wd: Vec3<S>,
    vd: Vec3<S>,
}

impl<S: Scalar> Motion<S> {
    fn rotate_into(self, r: &Rotation<S>) -> Self {
        Motion {
            w: r.apply_transpose(self.w),
            wd: r.apply_transpose(self.wd),
            vd: r.apply_transpose(self.vd),
        }
    }

    fn translate(self, p: Vec3<S>, form: Form) -> Self {
        Motion {
            vd: self.vd + self.point(p, form),
            ..self
        }
    }

    /// `wd x p + w x (w x p)`: through [`acceleration_operator`] (whose
    /// products are shared by every point of the same frame), or as the two
    /// cross products of the textbook form.
    fn point(&self, p: Vec3<S>, form: Form) -> Vec3<S> {
        if form.acceleration_operator {
            acceleration_operator(self.w, self.wd).mul_vec(p)
        } else {
            self.wd.cross(p) + self.w.cross(self.w.cross(p))
        }
    }

    /// `w x (I w)`, from the products `w_a w_b` or as written.
    #[inline]
    fn gyroscopic(&self, inertia: &Mat3<S>, form: Form) -> Vec3<S> {
        if form.gyroscopic_products {
            gyroscopic(inertia, self.w)
        } else {
            self.w.cross(inertia.mul_vec(self.w))
        }
    }

    fn step(self, step: &ModelStep<S>, form: Form) -> Self {
        match step {
            ModelStep::Rotate(r) => self.rotate_into(r),
            ModelStep::Translate(p) => self.translate(*p, form),
            ModelStep::Joint => unreachable!("joint steps are applied by the caller"),
        }
    }
}

/// How the link terms are written. The textbook form (Luh, Walker and Paul)
/// takes `wd x p + w x (w x p)` as two cross products and `w x (I w)` as
/// written; the default shares the products `w_a w_b` between Khalil and
/// Kleinfinger's acceleration operator and the gyroscopic term, which is
/// cheaper whenever several points of a frame or a diagonal inertia occur.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Form {
    /// Use `U = skew(wd) + skew(w)^2` for point accelerations.
    pub acceleration_operator: bool,
    /// Write `w x (I w)` from the products `w_a w_b`.
    pub gyroscopic_products: bool,
}

impl Form {
    /// Both refinements (the default).
    pub const REFINED: Form = Form {
        acceleration_operator: true,
        gyroscopic_products: true,
    };
    /// The textbook recursion.
    pub const TEXTBOOK: Form = Form {
        acceleration_operator: false,
        gyroscopic_products: false,
    };
    /// Every form.
    pub const ALL: [Form; 4] = [
        Form::REFINED,
        Form::TEXTBOOK,
        Form {
            acceleration_operator: true,
            gyroscopic_products: false,
        },
        Form {
            acceleration_operator: false,
            gyroscopic_products: true,
        },
    ];
}

/// A wrench about the current frame origin, in its coordinates.
#[derive(Clone, Copy, Debug)]
struct Force<S> {
    f: Vec3<S>,
    n: Vec3<S>,
}

impl<S: Scalar> Force<S> {
    /// The wrench expressed before `step` (steps are undone in reverse).
    fn unstep(self, step: &ModelStep<S>) -> Self {
        match step {
            ModelStep::Rotate(r) => Force {
                f: r.apply(self.f),
                n: r.apply(self.n),
            },
            ModelStep::Translate(p) => Force {
                n: self.n + p.cross(self.f),
                ..self
            },
            ModelStep::Joint => unreachable!("joint steps are undone by the caller"),
        }
    }
}

/// The joint state a recursion runs at.
#[derive(Clone, Copy)]
struct JointState<'a, S> {
    q: &'a [S],
    qd: &'a [S],
    qdd: &'a [S],
}

/// Whose inertial parameters the links have.
#[derive(Clone, Copy)]
enum LinkInertials<'a, S> {
    /// The model's (mass, centre of mass, inertia about it).
    Model,
    /// One set per link about its frame origin.
    AboutOrigins(&'a [OriginInertia<S>]),
}

/// How the tip wrench enters.
#[derive(Clone, Copy)]
enum TipWrench<'a, S> {
    /// No tip wrench.
    None,
    /// A world-frame wrench, carried into each frame's coordinates along the
    /// forward pass (its rotations only).
    World(&'a Wrench<S>),
    /// A world-frame wrench rotated into the tool frame by the tool
    /// orientation, already known.
    ByToolRotation(&'a Wrench<S>, &'a Mat3<S>),
}

impl<'a, S> TipWrench<'a, S> {
    fn of(wrench: Option<&'a Wrench<S>>) -> Self {
        wrench.map_or(TipWrench::None, TipWrench::World)
    }
}

/// Joint torques (forces) for `qdd` at `(q, qd)` with the tool applying `wrench`.
///
/// The world-frame wrench is carried into each frame's coordinates along the
/// forward pass (its rotations only), which is cheaper than forming the tool
/// orientation when nothing else needs it.
pub fn inverse_dynamics<S: Scalar>(
    model: &Model<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    wrench: Option<&Wrench<S>>,
) -> Vec<S> {
    inverse_dynamics_in_form(model, q, qd, qdd, wrench, Form::REFINED)
}

/// As [`inverse_dynamics`], in a chosen [`Form`].
pub fn inverse_dynamics_in_form<S: Scalar>(
    model: &Model<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    wrench: Option<&Wrench<S>>,
    form: Form,
) -> Vec<S> {
    let state = JointState { q, qd, qdd };
    recursion(model, state, LinkInertials::Model, TipWrench::of(wrench), form)
}

/// As [`inverse_dynamics_in_form`], with each link's inertial parameters
/// taken from `inertials` (about the link frame's origin) instead of the
/// model's: the link's inertial force is `m vdot + U h` and its moment about
/// the origin `I_o omegadot + omega x (I_o omega) + h x vdot`. With
/// [`regrouped`](super::base_parameters::regrouped) parameters this is the
/// customized recursion on base parameters.
pub fn inverse_dynamics_about_origins<S: Scalar>(
    model: &Model<S>,
    inertials: &[OriginInertia<S>],
    q: &[S],
    qd: &[S],
    qdd: &[S],
    wrench: Option<&Wrench<S>>,
    form: Form,
) -> Vec<S> {
    let state = JointState { q, qd, qdd };
    recursion(
        model,
        state,
        LinkInertials::AboutOrigins(inertials),
        TipWrench::of(wrench),
        form,
    )
}

/// As [`inverse_dynamics`], with the tool orientation already known (as in the
/// unified computation): the wrench is rotated into the tool frame by it.
/// With `inertials`, as [`inverse_dynamics_about_origins`].
#[allow(clippy::too_many_arguments)]
pub fn inverse_dynamics_with_tool_rotation<S: Scalar>(
    model: &Model<S>,
    inertials: Option<&[OriginInertia<S>]>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    wrench: &Wrench<S>,
    tool_rotation: &Mat3<S>,
    form: Form,
) -> Vec<S> {
    let state = JointState { q, qd, qdd };
    let inertials = inertials.map_or(LinkInertials::Model, LinkInertials::AboutOrigins);
    recursion(
        model,
        state,
        inertials,
        TipWrench::ByToolRotation(wrench, tool_rotation),
        form,
    )
}

/// Rotates a free wrench (coordinates only) into the frame after `r`.
fn rotate_into<S: Scalar>(w: Force<S>, r: &Rotation<S>) -> Force<S> {
    Force {
        f: r.apply_transpose(w.f),
        n: r.apply_transpose(w.n),
    }
}

fn recursion<S: Scalar>(
    model: &Model<S>,
    state: JointState<'_, S>,
    inertials: LinkInertials<'_, S>,
    tip: TipWrench<'_, S>,
    form: Form,
) -> Vec<S> {
    let n = model.dof();
    assert!(
        state.q.len() == n && state.qd.len() == n && state.qdd.len() == n,
        "state has the wrong length"
    );
    if let LinkInertials::AboutOrigins(p) = inertials {
        assert_eq!(p.len(), n, "one set of inertial parameters per link");
    }
    let (inertial, carried) = forward(model, state, inertials, tip, form);
    let at_frame_n = tip_wrench_at_frame_n(model, tip, carried);
    backward(model, state, &inertial, at_frame_n)
}

/// The forward recursion: the motion of every link frame and the link's
/// inertial wrench there, and a [`TipWrench::World`] carried along into the
/// last link frame's coordinates.
fn forward<S: Scalar>(
    model: &Model<S>,
    state: JointState<'_, S>,
    inertials: LinkInertials<'_, S>,
    tip: TipWrench<'_, S>,
    form: Form,
) -> (Vec<Force<S>>, Option<Force<S>>) {
    let JointState { q, qd, qdd } = state;
    let z = Vec3::unit(Axis::Z);
    let mut m = Motion {
        w: Vec3::zero(),
        wd: Vec3::zero(),
        vd: -model.gravity,
    };
    // The tip wrench, in the coordinates of the current frame (moment about the tool point).
    let mut ext = match tip {
        TipWrench::World(w) => Some(Force {
            f: w.force,
            n: w.moment,
        }),
        _ => None,
    };
    S::section(Section::Base);
    for step in &model.base {
        m = m.step(step, form);
        if let (ModelStep::Rotate(r), Some(e)) = (step, ext.as_mut()) {
            *e = rotate_into(*e, r);
        }
    }
    let mut inertial = Vec::with_capacity(model.dof());
    for (i, link) in model.links.iter().enumerate() {
        S::section(Section::Link {
            link: i,
            part: LinkPart::ForwardRecursion,
        });
        for step in &link.steps {
            m = match step {
                ModelStep::Joint => match link.kind {
                    JointKind::Revolute => {
                        let w_rel = z * qd[i];
                        let r = joint_rotation(q[i], link.offset);
                        if let Some(e) = ext.as_mut() {
                            *e = rotate_into(*e, &r);
                        }
                        Motion {
                            w: m.w + w_rel,
                            wd: m.wd + z * qdd[i] + m.w.cross(w_rel),
                            vd: m.vd,
                        }
                        .rotate_into(&r)
                    }
                    JointKind::Prismatic => {
                        let shifted = m.translate(z * (q[i] + link.offset), form);
                        let coriolis = m.w.cross(z * qd[i]);
                        Motion {
                            vd: shifted.vd + coriolis + coriolis + z * qdd[i],
                            ..shifted
                        }
                    }
                },
                other => {
                    if let (ModelStep::Rotate(r), Some(e)) = (other, ext.as_mut()) {
                        *e = rotate_into(*e, r);
                    }
                    m.step(other, form)
                }
            };
        }
        inertial.push(inertial_wrench(&m, link, inertials, i, form));
    }
    (inertial, ext)
}

/// Link `i`'s inertial wrench about its frame origin, in its coordinates.
fn inertial_wrench<S: Scalar>(
    m: &Motion<S>,
    link: &ModelLink<S>,
    inertials: LinkInertials<'_, S>,
    i: usize,
    form: Form,
) -> Force<S> {
    match inertials {
        LinkInertials::Model => {
            let c = link.com;
            let f = (m.vd + m.point(c, form)) * link.mass;
            let g = m.gyroscopic(&link.inertia, form);
            let n_com = link.inertia.mul_vec(m.wd) + g;
            Force {
                f,
                n: n_com + c.cross(f),
            }
        }
        LinkInertials::AboutOrigins(p) => {
            let p = &p[i];
            let f = m.vd * p.mass + m.point(p.first_moment, form);
            let g = m.gyroscopic(&p.inertia, form);
            Force {
                f,
                n: p.inertia.mul_vec(m.wd) + g + p.first_moment.cross(m.vd),
            }
        }
    }
}

/// The tip wrench in the tool frame (rotated there by the tool orientation,
/// or carried on from the last link frame), moved back to the last link frame.
fn tip_wrench_at_frame_n<S: Scalar>(model: &Model<S>, tip: TipWrench<'_, S>, carried: Option<Force<S>>) -> Force<S> {
    S::section(Section::TipWrenchIntoTool);
    let at_tool = match (tip, carried) {
        (TipWrench::ByToolRotation(w, r), _) => Some(Force {
            f: r.tr_mul_vec(w.force),
            n: r.tr_mul_vec(w.moment),
        }),
        (_, Some(mut e)) => {
            for step in &model.tool {
                if let ModelStep::Rotate(r) = step {
                    e = rotate_into(e, r);
                }
            }
            Some(e)
        }
        _ => None,
    };
    match at_tool {
        Some(mut w) => {
            for step in model.tool.iter().rev() {
                w = w.unstep(step);
            }
            w
        }
        None => Force {
            f: Vec3::zero(),
            n: Vec3::zero(),
        },
    }
}

/// The backward recursion: the wrench each link exerts on the next, carried
/// back through its steps, and the joint torques.
fn backward<S: Scalar>(
    model: &Model<S>,
    state: JointState<'_, S>,
    inertial: &[Force<S>],
    at_frame_n: Force<S>,
) -> Vec<S> {
    let JointState { q, qd, .. } = state;
    let z = Vec3::unit(Axis::Z);
    let mut child = at_frame_n;
    let mut tau = vec![S::zero(); model.dof()];
    for (i, link) in model.links.iter().enumerate().rev() {
        S::section(Section::Link {
            link: i,
            part: LinkPart::BackwardRecursion,
        });
        let mut w = Force {
            f: child.f + inertial[i].f,
            n: child.n + inertial[i].n,
        };
        for step in link.steps.iter().rev() {
            w = match step {
                ModelStep::Joint => match link.kind {
                    JointKind::Revolute => {
                        tau[i] = w.n.z + link.viscous * qd[i];
                        let r = joint_rotation(q[i], link.offset);
                        Force {
                            f: r.apply(w.f),
                            n: r.apply(w.n),
                        }
                    }
                    JointKind::Prismatic => {
                        tau[i] = w.f.z + link.viscous * qd[i];
                        Force {
                            n: w.n + (z * (q[i] + link.offset)).cross(w.f),
                            ..w
                        }
                    }
                },
                other => w.unstep(other),
            };
        }
        child = w;
    }
    tau
}
