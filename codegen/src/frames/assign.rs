//! Frame assignments of chapter 9: the four frame types per link, forward or
//! backward management of parallel and prismatic joints, and the framed robot
//! that results, with every link's inertials re-expressed.
//!
//! Notation (0-based indices in code, the thesis's 1-based ones in docs): axis i
//! is joint i's axis; cn_i the common normal of axes i and i+1, from P_i on
//! axis i to Q_{i+1} on axis i+1, along x_i. The Craig frame C_i of link i has
//! its origin at P_i, z along axis i, x along x_i. The four types are
//! I = C_i, I' = C_i Tz(-d_i) (origin Q_i), II = C_i Tx(a_i) Rx(alpha_i)
//! (origin Q_{i+1}, z on axis i+1, the D-H frame) and II' = II Tz(d_{i+1})
//! (origin P_{i+1}).

use super::geometry::{Geometry, Line, closest_points, normalize, parallel, project, snap_dir, snap_unit};
use super::{FramedLink, FramedRobot, Step};
use crate::model::{Angle, Inertial, JointKind};
use crate::spatial::{Axis, Mat3, Pose, Vec3};

/// The frame type of one link (section 9.2.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FrameType {
    /// Craig: z on axis i, origin P_i (start of equivalent link i).
    I,
    /// z on axis i, origin Q_i (end of equivalent link i-1); revolute joint i only.
    IPrime,
    /// Denavit-Hartenberg: z on axis i+1, origin Q_{i+1} (end of equivalent link i).
    II,
    /// z on axis i+1, origin P_{i+1} (start of equivalent link i+1); revolute joint i+1 only.
    IIPrime,
}

impl FrameType {
    /// The thesis's name.
    pub fn name(self) -> &'static str {
        match self {
            FrameType::I => "I",
            FrameType::IPrime => "I'",
            FrameType::II => "II",
            FrameType::IIPrime => "II'",
        }
    }
}

/// Runs of joints that management applies to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Runs {
    /// Maximal runs of consecutive prismatic joints: `(first joint, length)`.
    pub prismatic: Vec<(usize, usize)>,
    /// Maximal runs of consecutive equivalent links whose two axes are parallel:
    /// `(first link, length)` (link i is parallel when axes i and i+1 are).
    pub parallel: Vec<(usize, usize)>,
}

/// One frame assignment: how many joints of each run are managed forward (the
/// rest backward, STEPs 1 and 2), and the frame type of every link (STEP 3).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Assignment {
    /// Per prismatic run: the number of its joints moved forward (0..=length).
    pub prismatic_forward: Vec<usize>,
    /// Per parallel run: the number of its common normals managed forward.
    pub parallel_forward: Vec<usize>,
    /// The frame type of every link.
    pub types: Vec<FrameType>,
    /// Whether translations are merged across the steps they commute with
    /// (fewer point accelerations), or kept where the frame formulas put them
    /// (sometimes in a sparser frame). Both layouts are candidates.
    pub merge_translations: bool,
}

fn runs_of(flags: &[bool]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < flags.len() {
        if flags[i] {
            let start = i;
            while i < flags.len() && flags[i] {
                i += 1;
            }
            out.push((start, i - start));
        } else {
            i += 1;
        }
    }
    out
}

impl Geometry {
    /// The runs of prismatic joints and of parallel axes.
    pub fn runs(&self) -> Runs {
        let n = self.axes.len();
        let prismatic: Vec<bool> = self.kinds.iter().map(|k| *k == JointKind::Prismatic).collect();
        let par: Vec<bool> = (0..n.saturating_sub(1))
            .map(|i| parallel(self.axes[i].dir, self.axes[i + 1].dir))
            .collect();
        Runs {
            prismatic: runs_of(&prismatic),
            parallel: runs_of(&par),
        }
    }

    /// Whether `types` is allowed: I' needs a revolute joint i, II' a revolute
    /// joint i+1 (and is the same as II on the last link).
    #[cfg_attr(not(feature = "cli"), allow(dead_code))] // the tables of the command line
    pub fn allows(&self, types: &[FrameType]) -> bool {
        types.iter().enumerate().all(|(i, t)| match t {
            FrameType::IPrime => self.kinds[i] == JointKind::Revolute,
            FrameType::IIPrime => self.kinds.get(i + 1).is_none_or(|k| *k == JointKind::Revolute),
            _ => true,
        })
    }
}

/// The D-H geometry of one assignment: common normals and parameters.
#[derive(Clone, Debug)]
struct Normals {
    /// P_i, on axis i (i = 0..n-1; P_{n-1} is the foot of the normal to the virtual axis n).
    p: Vec<Vec3<f64>>,
    /// Q_i on axis i (i = 0..n), Q_n on the virtual axis.
    q: Vec<Vec3<f64>>,
    /// x_i (i = 0..n-1).
    x: Vec<Vec3<f64>>,
    /// z_i (i = 0..n), z_n the virtual axis.
    z: Vec<Vec3<f64>>,
}

impl Normals {
    fn new(g: &Geometry, runs: &Runs, a: &Assignment) -> Normals {
        let n = g.axes.len();
        let mut axes = g.axes.clone();
        // The point on axis i where the previous common normal lands (for axis 0:
        // the closest point to the origin of frame 0).
        let origin = Vec3::zero();
        // STEP 1: prismatic axes moved parallel to themselves. Forward moves first,
        // base to tip, then backward moves, tip to base.
        let foot_before = |axes: &[Line], i: usize| -> Vec3<f64> {
            if i == 0 {
                return project(&axes[0], origin);
            }
            if parallel(axes[i - 1].dir, axes[i].dir) {
                // the normal may slide: take the foot of the perpendicular from Q_{i-1}
                return project(&axes[i], project(&axes[i - 1], origin));
            }
            closest_points(&axes[i - 1], &axes[i]).1
        };
        for (r, &(start, _)) in runs.prismatic.iter().enumerate() {
            let k = a.prismatic_forward[r];
            if k == 0 {
                continue;
            }
            // through Q of the axis before the run (the origin of frame 0 for a run at the base)
            let through = if start == 0 {
                origin
            } else {
                foot_before(&axes, start - 1)
            };
            for line in &mut axes[start..start + k] {
                line.point = through;
            }
        }
        for (r, &(start, len)) in runs.prismatic.iter().enumerate().rev() {
            let k = a.prismatic_forward[r];
            if k == len {
                continue;
            }
            let after = start + len;
            // through P of the axis after the run (the foot of its own common normal)
            let through = if after >= n {
                g.last.point
            } else {
                let next = if after + 1 < n { axes[after + 1] } else { g.last };
                if parallel(axes[after].dir, next.dir) {
                    project(&axes[after], next.point)
                } else {
                    closest_points(&axes[after], &next).0
                }
            };
            for line in &mut axes[start + k..after] {
                line.point = through;
            }
        }
        // STEP 2: the common normals, parallel ones placed by management.
        let mut z: Vec<Vec3<f64>> = axes.iter().map(|l| l.dir).collect();
        z.push(g.last.dir);
        let line = |i: usize| if i < n { axes[i] } else { g.last };
        let mut p: Vec<Option<Vec3<f64>>> = vec![None; n];
        let mut q: Vec<Option<Vec3<f64>>> = vec![None; n + 1];
        q[0] = Some(project(&axes[0], origin));
        let slidable: Vec<bool> = (0..n).map(|i| parallel(z[i], z[i + 1])).collect();
        for i in 0..n {
            if !slidable[i] {
                let (pi, qi) = closest_points(&line(i), &line(i + 1));
                p[i] = Some(pi);
                q[i + 1] = Some(qi);
            }
        }
        // The last normal (to the virtual axis): through the last frame's origin.
        if slidable[n - 1] {
            q[n] = Some(g.last.point);
            p[n - 1] = Some(project(&axes[n - 1], g.last.point));
        }
        let forward: Vec<Option<bool>> = {
            let mut f = vec![None; n];
            for (r, &(start, len)) in runs.parallel.iter().enumerate() {
                for (k, slot) in f[start..start + len].iter_mut().enumerate() {
                    *slot = Some(k < a.parallel_forward[r]);
                }
            }
            f
        };
        // Forward: d_i = 0, the normal leaves axis i at Q_i.
        for i in 0..n {
            if forward[i] == Some(true) {
                let qi = q[i].expect("Q_i is fixed before a forward normal");
                p[i] = Some(qi);
                q[i + 1] = Some(project(&line(i + 1), qi));
            }
        }
        // Backward: d_{i+1} = 0, the normal reaches axis i+1 at P_{i+1}.
        for i in (0..n).rev() {
            if forward[i] == Some(false) {
                let pn = p.get(i + 1).copied().flatten().unwrap_or(g.last.point);
                q[i + 1] = Some(pn);
                p[i] = Some(project(&axes[i], pn));
            }
        }
        let p: Vec<Vec3<f64>> = p.into_iter().map(|v| v.expect("every normal placed")).collect();
        let q: Vec<Vec3<f64>> = q.into_iter().map(|v| v.expect("every foot placed")).collect();
        // x_i: perpendicular to both axes, signed as the file's own x_i.
        let x = (0..n)
            .map(|i| {
                let yaml_x = g.frames[i].rotation.col(Axis::X);
                let sep = q[i + 1] - p[i];
                let sep = sep - z[i] * z[i].dot(sep);
                let dir = if sep.dot(sep).sqrt() > super::geometry::EPS * g.scale {
                    normalize(sep)
                } else if !parallel(z[i], z[i + 1]) {
                    normalize(z[i].cross(z[i + 1]))
                } else {
                    normalize(yaml_x - z[i] * z[i].dot(yaml_x))
                };
                let dir = snap_dir(dir);
                if dir.dot(yaml_x) < 0.0 { -dir } else { dir }
            })
            .collect();
        let snap_point = |v: Vec3<f64>| Vec3::new(g.snap_length(v.x), g.snap_length(v.y), g.snap_length(v.z));
        Normals {
            p: p.into_iter().map(snap_point).collect(),
            q: q.into_iter().map(snap_point).collect(),
            x,
            z: z.into_iter().map(snap_dir).collect(),
        }
    }

    /// a_i, alpha_i of the normal i.
    fn a(&self, g: &Geometry, i: usize) -> f64 {
        g.snap_length((self.q[i + 1] - self.p[i]).dot(self.x[i]))
    }

    fn alpha(&self, i: usize) -> Angle {
        angle(
            self.z[i].dot(self.z[i + 1]),
            self.z[i].cross(self.z[i + 1]).dot(self.x[i]),
        )
    }

    /// d_i along axis i from Q_i to P_i (the value at q = 0 for a prismatic joint).
    fn d(&self, g: &Geometry, i: usize) -> f64 {
        g.snap_length((self.p[i] - self.q[i]).dot(self.z[i]))
    }

    /// theta_i from x_{i-1} to x_i about z_i (i >= 1).
    fn theta(&self, i: usize) -> Angle {
        let (a, b) = (self.x[i - 1], self.x[i]);
        angle(a.dot(b), a.cross(b).dot(self.z[i]))
    }

    /// The pose at q = 0 of link i's frame of type `t`.
    fn frame(&self, i: usize, t: FrameType) -> Pose<f64> {
        let n = self.x.len();
        let (origin, z) = match t {
            FrameType::I => (self.p[i], self.z[i]),
            FrameType::IPrime => (self.q[i], self.z[i]),
            FrameType::II => (self.q[i + 1], self.z[i + 1]),
            FrameType::IIPrime => (if i + 1 < n { self.p[i + 1] } else { self.q[i + 1] }, self.z[i + 1]),
        };
        let x = self.x[i];
        Pose {
            rotation: Mat3 {
                cols: [x, snap_dir(z.cross(x)), z],
            },
            position: origin,
        }
    }
}

fn angle(cos: f64, sin: f64) -> Angle {
    let (cos, sin) = (snap_unit(cos), snap_unit(sin));
    Angle {
        rad: sin.atan2(cos),
        cos,
        sin,
    }
}

/// The offset of a frame type from the Craig frame C_i, as steps.
fn offset(t: FrameType, a: f64, alpha: Angle, d_i: f64, d_next: f64) -> Vec<Step> {
    let mut s = Vec::new();
    match t {
        FrameType::I => {}
        FrameType::IPrime => s.push(Step::Translate([0.0, 0.0, -d_i])),
        FrameType::II | FrameType::IIPrime => {
            s.push(Step::Translate([a, 0.0, 0.0]));
            s.push(Step::Rotate {
                axis: Axis::X,
                angle: alpha,
            });
            if t == FrameType::IIPrime {
                s.push(Step::Translate([0.0, 0.0, d_next]));
            }
        }
    }
    s
}

/// The inverse of a constant step sequence.
fn inverse(steps: &[Step]) -> Vec<Step> {
    steps
        .iter()
        .rev()
        .map(|s| match *s {
            Step::Rotate { axis, angle } => Step::Rotate {
                axis,
                angle: Angle {
                    rad: -angle.rad,
                    cos: angle.cos,
                    sin: -angle.sin,
                },
            },
            Step::Translate(v) => Step::Translate([-v[0], -v[1], -v[2]]),
            Step::TranslateSome { v, present } => Step::TranslateSome {
                v: v.map(|x| -x),
                present,
            },
            Step::Joint => unreachable!("constant steps only"),
        })
        .collect()
}

fn is_identity(a: &Angle) -> bool {
    a.cos == 1.0 && a.sin == 0.0
}

fn along(v: &[f64; 3], axis: Axis) -> bool {
    (0..3).all(|k| k == axis.index() || v[k] == 0.0)
}

/// One tidying pass over a step sequence: drop identities, cancel adjacent
/// inverse rotations, merge adjacent translations, and fold a z translation
/// next to a prismatic joint into the joint's offset.
fn tidy(s: &mut Vec<Step>, kind: Option<JointKind>, offset: &mut f64) {
    s.retain(|st| match st {
        Step::Rotate { angle, .. } => !is_identity(angle),
        Step::Translate(v) => *v != [0.0; 3],
        Step::TranslateSome { .. } | Step::Joint => true,
    });
    let mut i = 0;
    while i + 1 < s.len() {
        match (s[i], s[i + 1]) {
            (Step::Rotate { axis: a, angle: x }, Step::Rotate { axis: b, angle: y })
                if a == b && x.cos == y.cos && x.sin == -y.sin =>
            {
                s.drain(i..i + 2);
                continue;
            }
            (Step::Translate(u), Step::Translate(v)) => {
                s[i] = Step::Translate([u[0] + v[0], u[1] + v[1], u[2] + v[2]]);
                s.remove(i + 1);
                continue;
            }
            (Step::Translate(u), Step::Joint) | (Step::Joint, Step::Translate(u))
                if kind == Some(JointKind::Prismatic) && along(&u, Axis::Z) =>
            {
                *offset += u[2];
                s.remove(if matches!(s[i], Step::Joint) { i + 1 } else { i });
                continue;
            }
            _ => {}
        }
        i += 1;
    }
}

/// The plain layout: tidy, and move a translation towards the end past a
/// rotation about its own direction or (along z) a revolute joint, so that an
/// offset and its inverse cancel.
fn simplify_plain(steps: Vec<Step>, kind: Option<JointKind>, offset: &mut f64) -> Vec<Step> {
    let mut s = steps;
    loop {
        let before = s.clone();
        tidy(&mut s, kind, offset);
        for i in 0..s.len().saturating_sub(1) {
            let later = match (s[i], s[i + 1]) {
                (Step::Translate(u), Step::Rotate { axis, .. }) => along(&u, axis),
                (Step::Translate(u), Step::Joint) => kind == Some(JointKind::Revolute) && along(&u, Axis::Z),
                _ => false,
            };
            if later {
                s.swap(i, i + 1);
            }
        }
        if s == before {
            return s;
        }
    }
}

/// The merged layout: tidy, and merge any two translations when everything
/// between them commutes with one of them (one point acceleration fewer in
/// Luh's recursion).
fn simplify(steps: Vec<Step>, kind: Option<JointKind>, offset: &mut f64) -> Vec<Step> {
    let commutes = |t: &[f64; 3], step: &Step| match step {
        Step::Rotate { axis, .. } => along(t, *axis),
        Step::Joint => along(t, Axis::Z),
        _ => false,
    };
    let mut s = steps;
    loop {
        let before = s.clone();
        tidy(&mut s, kind, offset);
        // Two translations merge when everything between them commutes with one
        // of them (a translation commutes with a rotation about its own
        // direction, and along z with a joint): one point acceleration fewer.
        let at: Vec<usize> = (0..s.len()).filter(|&k| matches!(s[k], Step::Translate(_))).collect();
        'pairs: for w in at.windows(2) {
            let (i, j) = (w[0], w[1]);
            let (Step::Translate(u), Step::Translate(v)) = (s[i], s[j]) else {
                continue;
            };
            let between = &s[i + 1..j];
            let sum = Step::Translate([u[0] + v[0], u[1] + v[1], u[2] + v[2]]);
            if between.iter().all(|st| commutes(&v, st)) {
                s[i] = sum;
                s.remove(j);
                break 'pairs;
            }
            if between.iter().all(|st| commutes(&u, st)) {
                s[j] = sum;
                s.remove(i);
                break 'pairs;
            }
        }
        // A translation next to the inverse of a rotation pair's partner: move
        // it out of the way so the rotations meet (R T R^-1 with T along R's axis).
        let mut k = 0;
        while k + 2 < s.len() {
            if let (Step::Rotate { axis: a, angle: x }, Step::Translate(t), Step::Rotate { axis: b, angle: y }) =
                (s[k], s[k + 1], s[k + 2])
                && a == b
                && x.cos == y.cos
                && x.sin == -y.sin
                && along(&t, a)
            {
                s.swap(k, k + 1);
            }
            k += 1;
        }
        if s == before {
            return s;
        }
    }
}

/// Steps for a constant pose: `Trans(p) Rz Ry Rx`.
pub fn pose_steps(pose: &Pose<f64>, g: &Geometry) -> Vec<Step> {
    let r = pose.rotation.rows();
    // R = Rz(yaw) Ry(pitch) Rx(roll)
    let sp = snap_unit(-r[2][0]);
    let cp = snap_unit((r[0][0] * r[0][0] + r[1][0] * r[1][0]).sqrt());
    let (yaw, roll) = if cp > 1e-9 {
        (
            angle(snap_unit(r[0][0] / cp), snap_unit(r[1][0] / cp)),
            angle(snap_unit(r[2][2] / cp), snap_unit(r[2][1] / cp)),
        )
    } else {
        // gimbal lock: put everything in yaw
        (angle(snap_unit(r[1][1]), snap_unit(-r[0][1])), Angle::ZERO)
    };
    let pitch = angle(cp, sp);
    let p = pose.position;
    let mut s = vec![Step::Translate([
        g.snap_length(p.x),
        g.snap_length(p.y),
        g.snap_length(p.z),
    ])];
    s.push(Step::Rotate {
        axis: Axis::Z,
        angle: yaw,
    });
    s.push(Step::Rotate {
        axis: Axis::Y,
        angle: pitch,
    });
    s.push(Step::Rotate {
        axis: Axis::X,
        angle: roll,
    });
    let mut unused = 0.0;
    simplify(s, None, &mut unused)
}

/// A pose with near-zero and near-unit entries snapped.
fn snapped(p: &Pose<f64>, g: &Geometry) -> Pose<f64> {
    Pose {
        rotation: Mat3 {
            cols: p.rotation.cols.map(snap_dir),
        },
        position: Vec3::new(
            g.snap_length(p.position.x),
            g.snap_length(p.position.y),
            g.snap_length(p.position.z),
        ),
    }
}

fn relative(a: &Pose<f64>, b: &Pose<f64>) -> Pose<f64> {
    // a^-1 b
    Pose {
        rotation: Mat3 {
            cols: b.rotation.cols.map(|c| a.rotation.tr_mul_vec(c)),
        },
        position: a.rotation.tr_mul_vec(b.position - a.position),
    }
}

/// The inertials given in frame `from`, expressed in frame `to` (both at q = 0).
fn reexpress(inertial: &Inertial, from: &Pose<f64>, to: &Pose<f64>, g: &Geometry) -> Inertial {
    let rel = relative(to, from);
    let com = rel.position + rel.rotation.mul_vec(Vec3::from_array(inertial.com));
    let r = rel.rotation;
    let i = Mat3::from_rows(inertial.inertia);
    // R I R^T
    let ri = r.mul_mat(&i);
    let rows = ri.rows();
    let rt = r.rows();
    let mut out = [[0.0; 3]; 3];
    let scale = inertial.inertia.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    for a in 0..3 {
        for b in 0..3 {
            let v: f64 = (0..3).map(|k| rows[a][k] * rt[b][k]).sum();
            out[a][b] = if v.abs() <= super::geometry::EPS * scale {
                0.0
            } else {
                v
            };
        }
    }
    // exactly symmetric
    for a in 0..3 {
        for b in a + 1..3 {
            out[b][a] = out[a][b];
        }
    }
    Inertial {
        mass: inertial.mass,
        com: [g.snap_length(com.x), g.snap_length(com.y), g.snap_length(com.z)],
        inertia: out,
    }
}

/// The links whose frame type I' differs from I under the given managements:
/// revolute joints with d_i != 0.
pub fn offset_links(g: &Geometry, runs: &Runs, prismatic_forward: &[usize], parallel_forward: &[usize]) -> Vec<usize> {
    let a = Assignment {
        prismatic_forward: prismatic_forward.to_vec(),
        parallel_forward: parallel_forward.to_vec(),
        types: vec![FrameType::I; g.axes.len()],
        merge_translations: false,
    };
    let nm = Normals::new(g, runs, &a);
    (0..g.axes.len())
        .filter(|&i| g.kinds[i] == JointKind::Revolute && nm.d(g, i) != 0.0)
        .collect()
}

/// The framed robot of `assignment` (which [`Geometry::allows`]).
pub fn framed(g: &Geometry, runs: &Runs, assignment: &Assignment) -> FramedRobot {
    let n = g.axes.len();
    let nm = Normals::new(g, runs, assignment);
    let t = &assignment.types;
    let a: Vec<f64> = (0..n).map(|i| nm.a(g, i)).collect();
    let alpha: Vec<Angle> = (0..n).map(|i| nm.alpha(i)).collect();
    let d: Vec<f64> = (0..n).map(|i| nm.d(g, i)).collect();
    let d_next = |i: usize| if i + 1 < n { d[i + 1] } else { 0.0 };
    let frames_at_zero: Vec<Pose<f64>> = (0..n).map(|i| nm.frame(i, t[i])).collect();
    let mut links = Vec::with_capacity(n);
    for i in 0..n {
        let kind = g.kinds[i];
        let mut off = 0.0;
        let mut steps = Vec::new();
        if i > 0 {
            steps.extend(inverse(&offset(t[i - 1], a[i - 1], alpha[i - 1], d[i - 1], d[i])));
            steps.push(Step::Rotate {
                axis: Axis::X,
                angle: alpha[i - 1],
            });
            steps.push(Step::Translate([a[i - 1], 0.0, 0.0]));
            let theta = nm.theta(i);
            match kind {
                JointKind::Revolute => {
                    steps.push(Step::Joint);
                    if is_quarter(&theta) {
                        steps.push(Step::Rotate {
                            axis: Axis::Z,
                            angle: theta,
                        });
                    } else {
                        off = theta.rad;
                    }
                    steps.push(Step::Translate([0.0, 0.0, d[i]]));
                }
                JointKind::Prismatic => {
                    steps.push(Step::Rotate {
                        axis: Axis::Z,
                        angle: theta,
                    });
                    steps.push(Step::Joint);
                    off = d[i];
                }
            }
        } else {
            // Frame 0 is the frame of link 1 at q = 0 before the joint.
            steps.push(Step::Joint);
        }
        steps.extend(offset(t[i], a[i], alpha[i], d[i], d_next(i)));
        // For link 1, frame 0 sits where link 1's own frame type puts its origin on axis 1.
        if i == 0 && t[0] == FrameType::IPrime {
            steps.retain(|s| !matches!(s, Step::Translate(_)));
        }
        let steps = if assignment.merge_translations {
            simplify(steps, Some(kind), &mut off)
        } else {
            simplify_plain(steps, Some(kind), &mut off)
        };
        links.push(FramedLink {
            name: g.names[i].clone(),
            kind,
            offset: off,
            steps,
            inertial: reexpress(&g.inertials[i], &g.frames[i], &frames_at_zero[i], g),
            file_inertial: g.inertials[i],
            file_frame: snapped(&relative(&frames_at_zero[i], &g.frames[i]), g),
            viscous: g.viscous[i],
        });
    }
    // Frame 0: the frame of link 1 at q = 0, before its constant offset.
    let frame0 = {
        let f1 = frames_at_zero[0];
        let back = inverse(&match t[0] {
            FrameType::I | FrameType::IPrime => Vec::new(),
            other => offset(other, a[0], alpha[0], d[0], d_next(0)),
        });
        let mut pose = f1;
        for s in &back {
            s.apply(&mut pose);
        }
        pose
    };
    let mut base = g.base.clone();
    base.extend(pose_steps(&frame0, g));
    let tool = pose_steps(&relative(&frames_at_zero[n - 1], &g.tool), g);
    let mut unused = 0.0;
    FramedRobot {
        name: g.name.clone(),
        gravity: g.gravity,
        base: simplify(base, None, &mut unused),
        links,
        tool,
    }
}

fn is_quarter(a: &Angle) -> bool {
    (a.cos == 0.0 || a.sin == 0.0) && !is_identity(a)
}

/// The relative position p* of link i (thesis (9.1)-(9.6)): the vector from
/// frame i-1's origin to frame i's, in frame i-1's coordinates if those do not
/// depend on theta_i, else in frame i's. Each component is `(constant,
/// coefficient of the prismatic variable)`.
pub fn p_star(robot: &FramedRobot, i: usize) -> [(f64, f64); 3] {
    let link = &robot.links[i];
    let single = FramedRobot {
        name: String::new(),
        gravity: [0.0; 3],
        base: Vec::new(),
        links: vec![link.clone()],
        tool: Vec::new(),
    };
    let at = |q: f64| single.walk(&[q]).tool;
    let (p0, p1, p2) = (at(0.0), at(1.0), at(0.5));
    let in_prev = |p: &Pose<f64>| p.position.to_array();
    let in_self = |p: &Pose<f64>| p.rotation.tr_mul_vec(p.position).to_array();
    let constant = |f: &dyn Fn(&Pose<f64>) -> [f64; 3]| {
        let (a, b, c) = (f(&p0), f(&p1), f(&p2));
        (0..3).all(|k| (a[k] - b[k]).abs() <= 1e-12 && (a[k] - c[k]).abs() <= 1e-12)
    };
    let pick: &dyn Fn(&Pose<f64>) -> [f64; 3] = match link.kind {
        JointKind::Revolute if !constant(&in_prev) && constant(&in_self) => &in_self,
        JointKind::Revolute => &in_prev,
        JointKind::Prismatic => {
            // linear in q: choose the frame whose components are affine in q with no theta; both are
            if is_affine(&in_prev, &p0, &p1, &p2) {
                &in_prev
            } else {
                &in_self
            }
        }
    };
    let (a, b) = (pick(&p0), pick(&p1));
    let snap = |x: f64| if x.abs() <= 1e-12 { 0.0 } else { x };
    [0, 1, 2].map(|k| match link.kind {
        JointKind::Revolute => (snap(a[k]), 0.0),
        JointKind::Prismatic => (snap(a[k]), snap(b[k] - a[k])),
    })
}

fn is_affine(f: &dyn Fn(&Pose<f64>) -> [f64; 3], p0: &Pose<f64>, p1: &Pose<f64>, p2: &Pose<f64>) -> bool {
    let (a, b, c) = (f(p0), f(p1), f(p2));
    (0..3).all(|k| ((a[k] + b[k]) / 2.0 - c[k]).abs() <= 1e-12)
}

/// The thesis's pattern of p*: `0` zero, `x` containing the prismatic variable, `*` nonzero.
pub fn pattern(p: &[(f64, f64); 3]) -> String {
    let sym = |(c, v): (f64, f64)| {
        if v != 0.0 {
            'x'
        } else if c == 0.0 {
            '0'
        } else {
            '*'
        }
    };
    format!("[{} {} {}]", sym(p[0]), sym(p[1]), sym(p[2]))
}
