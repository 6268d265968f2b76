//! The joint-space inertia matrix M(q) and the bias h(q, qdot).
//!
//! M is computed by composite rigid bodies in world coordinates, referenced at
//! the tool point so that it reuses the Jacobian columns `beta_j`, `gamma_j`
//! (the twist of joint j, taken at the tool point). For links j..n together let
//! `m_j` be the mass, `c_j = sum m_k t_k` the first moment and
//! `J_j = sum (I^w_k + m_k (|t_k|^2 E - t_k t_k^T))` the rotational inertia about
//! the tool point (`t_k` from the tool point to the centre of mass of link k,
//! `I^w_k = 0A_k I_k kA_0`). The momentum of that composite body moving with
//! joint j's unit twist is `P_j = m_j beta_j + gamma_j x c_j` (linear) and
//! `L_j = J_j gamma_j + c_j x beta_j` (angular, about the tool point), and
//! `M_ij = M_ji = beta_i . P_j + gamma_i . L_j` for i <= j.
//!
//! h(q, qdot) is the inverse dynamics at zero acceleration and no tip wrench:
//! Coriolis, centrifugal, gravity and viscous friction, so that
//! `ID(q, qdot, qddot) = M(q) qddot + h(q, qdot)`.

use super::base_parameters::{ENTRIES, OriginInertia};
use super::jacobian::Jacobian;
use super::kinematics::{Kinematics, kinematics};
use super::{Model, unified};
use crate::scalar::{LinkPart, Scalar, Section};
use crate::spatial::{Mat3, Vec3};

/// M(q), rows.
pub fn mass_matrix<S: Scalar>(model: &Model<S>, q: &[S]) -> Vec<Vec<S>> {
    let kin = kinematics(model, q);
    let jac = Jacobian::from_kinematics(model, &kin);
    composite_mass_matrix(model, &kin, &jac)
}

/// h(q, qdot): inverse dynamics with qddot = 0 and no tip wrench.
pub fn bias<S: Scalar>(model: &Model<S>, q: &[S], qd: &[S]) -> Vec<S> {
    let zero = vec![S::zero(); model.dof()];
    unified::inverse_dynamics(model, q, qd, &zero, None)
}

/// M(q) from the kinematics and Jacobian already computed.
pub fn composite_mass_matrix<S: Scalar>(model: &Model<S>, kin: &Kinematics<S>, jac: &Jacobian<S>) -> Vec<Vec<S>> {
    let n = model.dof();
    let tip = kin.tool.position;
    let mut m = vec![vec![S::zero(); n]; n];
    let mut mass = S::zero();
    let mut first = Vec3::zero();
    let mut rot = Mat3::from_rows([[S::zero(); 3]; 3]);
    for j in (0..n).rev() {
        let link = &model.links[j];
        S::section(Section::Link {
            link: j,
            part: LinkPart::CompositeInertia,
        });
        let frame = &kin.frames[j];
        let t = frame.position + frame.rotation.mul_vec(link.com) - tip;
        let world = congruence(&frame.rotation, &link.inertia);
        let tt = t.dot(t);
        let mt = t * link.mass;
        mass = mass + link.mass;
        first = first + mt;
        // J += I^w + m (|t|^2 E - t t^T)
        let mut rows = rot.rows();
        let w = world.rows();
        let tv = t.to_array();
        let mv = mt.to_array();
        for r in 0..3 {
            for c in 0..3 {
                let parallel = if r == c {
                    link.mass * tt - mv[r] * tv[c]
                } else {
                    -(mv[r] * tv[c])
                };
                rows[r][c] = rows[r][c] + w[r][c] + parallel;
            }
        }
        rot = Mat3::from_rows(rows);
        let (b, g) = (jac.beta[j], jac.gamma[j]);
        let p = b * mass + g.cross(first);
        let l = rot.mul_vec(g) + first.cross(b);
        for i in 0..=j {
            let v = jac.beta[i].dot(p) + jac.gamma[i].dot(l);
            m[i][j] = v;
            m[j][i] = v;
        }
    }
    m
}

/// `R A R^T`.
fn congruence<S: Scalar>(r: &Mat3<S>, a: &Mat3<S>) -> Mat3<S> {
    // (R A R^T) columns: R (A R^T)_k; A R^T's column k is A (row k of R).
    let rows = r.rows();
    Mat3 {
        cols: rows.map(|row| r.mul_vec(a.mul_vec(Vec3::from_array(row)))),
    }
}

/// The inertia of a rigid body (or of several rigidly joined) about the origin
/// of the current frame, in its coordinates: mass, first moment `h = m c`, and
/// rotational inertia `J` about the origin (symmetric; kept as its six entries).
#[derive(Clone, Copy, Debug)]
struct BodyInertia<S> {
    m: S,
    h: Vec3<S>,
    /// `[xx, yy, zz, xy, xz, yz]`
    j: [S; 6],
}

/// Index of `(r, c)` in `[xx, yy, zz, xy, xz, yz]`.
fn sym(r: usize, c: usize) -> usize {
    match (r.min(c), r.max(c)) {
        (0, 0) => 0,
        (1, 1) => 1,
        (2, 2) => 2,
        (0, 1) => 3,
        (0, 2) => 4,
        _ => 5,
    }
}

impl<S: Scalar> BodyInertia<S> {
    /// A link's inertia about its frame origin.
    fn of_link(link: &super::ModelLink<S>) -> Self {
        Self::of(&OriginInertia::of(link))
    }

    fn of(p: &OriginInertia<S>) -> Self {
        let rows = p.inertia.rows();
        BodyInertia {
            m: p.mass,
            h: p.first_moment,
            j: ENTRIES.map(|(r, k)| rows[r][k]),
        }
    }

    fn add(self, o: Self) -> Self {
        BodyInertia {
            m: self.m + o.m,
            h: self.h + o.h,
            j: std::array::from_fn(|k| self.j[k] + o.j[k]),
        }
    }

    /// Expressed in the frame before the rotation `r` (`R J R^T`, `R h`).
    fn unrotate(self, r: &crate::spatial::Rotation<S>) -> Self {
        let (i, j) = match r.axis {
            crate::spatial::Axis::X => (1, 2),
            crate::spatial::Axis::Y => (2, 0),
            crate::spatial::Axis::Z => (0, 1),
        };
        let k = r.axis.index();
        let (c, s) = (r.cos, r.sin);
        let jm = |a: usize, b: usize| self.j[sym(a, b)];
        // With c2 = cos 2t, s2 = sin 2t and the trace of the (i, j) block kept:
        // J'ii = (Jii + Jjj)/2 + (Jii - Jjj)/2 c2 - Jij s2, J'jj = Jii + Jjj - J'ii,
        // J'ij = (Jii - Jjj)/2 s2 + Jij c2, J'ik = c Jik - s Jjk, J'jk = s Jik + c Jjk.
        let c2 = c * c - s * s;
        let s2 = c * s * S::constant(2.0);
        let sum = jm(i, i) + jm(j, j);
        let half_diff = (jm(i, i) - jm(j, j)) * S::constant(0.5);
        let ii = sum * S::constant(0.5) + half_diff * c2 - jm(i, j) * s2;
        let mut out = self.j;
        out[sym(i, i)] = ii;
        out[sym(j, j)] = sum - ii;
        out[sym(i, j)] = half_diff * s2 + jm(i, j) * c2;
        out[sym(i, k)] = c * jm(i, k) - s * jm(j, k);
        out[sym(j, k)] = s * jm(i, k) + c * jm(j, k);
        BodyInertia {
            m: self.m,
            h: r.apply(self.h),
            j: out,
        }
    }

    /// Referred to the origin before the translation `p` (the current origin is
    /// at `p` in the previous frame): `h' = h + m p`,
    /// `J'_ab = J_ab + delta_ab (h.p + h'.p) - (h_a p_b + p_a h'_b)`.
    fn untranslate(self, p: Vec3<S>) -> Self {
        let h2 = self.h + p * self.m;
        let (hv, pv, h2v) = (self.h.to_array(), p.to_array(), h2.to_array());
        let trace = self.h.dot(p) + h2.dot(p);
        let j = ENTRIES.map(|(a, b)| {
            let cross = hv[a] * pv[b] + pv[a] * h2v[b];
            if a == b {
                self.j[sym(a, a)] + trace - cross
            } else {
                self.j[sym(a, b)] - cross
            }
        });
        BodyInertia { m: self.m, h: h2, j }
    }
}

/// M(q) by the composite-rigid-body algorithm in link coordinates (Featherstone):
/// composite inertias accumulated from the tip, carried back through each
/// link's steps; at joint i, `M_ii` is the composite's inertia about the joint
/// axis (or its mass), and the momentum of joint i's unit motion, carried back
/// as a wrench, gives `M_ji` at every joint j < i.
pub fn crba<S: Scalar>(model: &Model<S>, q: &[S]) -> Vec<Vec<S>> {
    crba_with(model, None, q)
}

/// As [`crba`], with each link's inertial parameters taken from `inertials`
/// (about the link frame's origin, one per link) instead of the model's: with
/// [`regrouped`](super::base_parameters::regrouped) parameters, the same M(q).
pub fn crba_about_origins<S: Scalar>(model: &Model<S>, inertials: &[OriginInertia<S>], q: &[S]) -> Vec<Vec<S>> {
    assert_eq!(inertials.len(), model.dof(), "one set of inertial parameters per link");
    crba_with(model, Some(inertials), q)
}

fn crba_with<S: Scalar>(model: &Model<S>, inertials: Option<&[OriginInertia<S>]>, q: &[S]) -> Vec<Vec<S>> {
    use super::ModelStep;
    use super::kinematics::joint_rotation;
    use crate::model::JointKind;
    let n = model.dof();
    assert_eq!(q.len(), n, "q has the wrong length");
    let z = Vec3::unit(crate::spatial::Axis::Z);
    let mut m = vec![vec![S::zero(); n]; n];
    // Per joint: the wrench of its unit motion, carried towards the base.
    let mut pending: Vec<(usize, Vec3<S>, Vec3<S>)> = Vec::new();
    let mut composite: Option<BodyInertia<S>> = None;
    for i in (0..n).rev() {
        let link = &model.links[i];
        S::section(Section::Link {
            link: i,
            part: LinkPart::CompositeInertia,
        });
        let own = match inertials {
            Some(p) => BodyInertia::of(&p[i]),
            None => BodyInertia::of_link(link),
        };
        let mut body = match composite {
            Some(c) => c.add(own),
            None => own,
        };
        for step in link.steps.iter().rev() {
            match step {
                ModelStep::Rotate(r) => {
                    body = body.unrotate(r);
                    for (_, f, nn) in &mut pending {
                        (*f, *nn) = (r.apply(*f), r.apply(*nn));
                    }
                }
                ModelStep::Translate(p) => {
                    body = body.untranslate(*p);
                    for (_, f, nn) in &mut pending {
                        *nn = *nn + p.cross(*f);
                    }
                }
                ModelStep::Joint => {
                    // At the joint, in the frame just after it: read the column, add this joint's motion.
                    for (col, f, nn) in &pending {
                        m[i][*col] = match link.kind {
                            JointKind::Revolute => nn.z,
                            JointKind::Prismatic => f.z,
                        };
                        m[*col][i] = m[i][*col];
                    }
                    let (f, nn) = match link.kind {
                        // unit rotation about z: P = z x h, L = J z
                        JointKind::Revolute => (z.cross(body.h), Vec3::new(body.j[4], body.j[5], body.j[2])),
                        // unit translation along z: P = m z, L = h x z
                        JointKind::Prismatic => (z * body.m, body.h.cross(z)),
                    };
                    m[i][i] = match link.kind {
                        JointKind::Revolute => body.j[2],
                        JointKind::Prismatic => body.m,
                    };
                    pending.push((i, f, nn));
                    match link.kind {
                        JointKind::Revolute => {
                            let r = joint_rotation(q[i], link.offset);
                            body = body.unrotate(&r);
                            for (_, f, nn) in &mut pending {
                                (*f, *nn) = (r.apply(*f), r.apply(*nn));
                            }
                        }
                        JointKind::Prismatic => {
                            let p = z * (q[i] + link.offset);
                            body = body.untranslate(p);
                            for (_, f, nn) in &mut pending {
                                *nn = *nn + p.cross(*f);
                            }
                        }
                    }
                }
            }
        }
        composite = Some(body);
    }
    m
}
