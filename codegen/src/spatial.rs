//! Small 3-vectors, 3x3 matrices and poses over any [`Scalar`], with explicit formulas.
//!
//! The recursions use these instead of nalgebra so that the sequence of
//! operations is exactly what is written here: the symbolic interpretation
//! records it operation by operation, and folding removes the zero and unit
//! terms. Elementary rotations are applied as rotations (4 multiplications per
//! vector, 12 per matrix), never as full 3x3 products.

use std::ops::{Add, Mul, Neg, Sub};

use crate::scalar::Scalar;

/// A 3-vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vec3<S> {
    /// x component
    pub x: S,
    /// y component
    pub y: S,
    /// z component
    pub z: S,
}

impl<S: Scalar> Vec3<S> {
    /// A vector from its components.
    pub fn new(x: S, y: S, z: S) -> Self {
        Vec3 { x, y, z }
    }

    /// The zero vector.
    pub fn zero() -> Self {
        Vec3::new(S::zero(), S::zero(), S::zero())
    }

    /// A vector of constants.
    pub fn constant(v: [f64; 3]) -> Self {
        Vec3::new(S::constant(v[0]), S::constant(v[1]), S::constant(v[2]))
    }

    /// Each component mapped through `f` (into another scalar).
    pub fn map<T: Scalar>(self, f: impl Fn(S) -> T) -> Vec3<T> {
        Vec3::new(f(self.x), f(self.y), f(self.z))
    }

    /// The unit vector along `axis`.
    pub fn unit(axis: Axis) -> Self {
        let mut v = Vec3::zero();
        *v.get_mut(axis) = S::one();
        v
    }

    /// Component along `axis`.
    pub fn get(&self, axis: Axis) -> S {
        match axis {
            Axis::X => self.x,
            Axis::Y => self.y,
            Axis::Z => self.z,
        }
    }

    fn get_mut(&mut self, axis: Axis) -> &mut S {
        match axis {
            Axis::X => &mut self.x,
            Axis::Y => &mut self.y,
            Axis::Z => &mut self.z,
        }
    }

    /// Dot product.
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self x o`.
    pub fn cross(self, o: Self) -> Self {
        Vec3::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// Components as an array.
    pub fn to_array(self) -> [S; 3] {
        [self.x, self.y, self.z]
    }

    /// A vector from an array.
    pub fn from_array(a: [S; 3]) -> Self {
        Vec3::new(a[0], a[1], a[2])
    }
}

impl<S: Scalar> Add for Vec3<S> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<S: Scalar> Sub for Vec3<S> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<S: Scalar> Neg for Vec3<S> {
    type Output = Self;
    fn neg(self) -> Self {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

/// Vector times scalar.
impl<S: Scalar> Mul<S> for Vec3<S> {
    type Output = Self;
    fn mul(self, k: S) -> Self {
        Vec3::new(self.x * k, self.y * k, self.z * k)
    }
}

/// A 3x3 matrix stored by columns. For a rotation `R` of frame `b` in frame
/// `a`, the columns are the unit axes of `b` expressed in `a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat3<S> {
    /// The three columns.
    pub cols: [Vec3<S>; 3],
}

impl<S: Scalar> Mat3<S> {
    /// The identity.
    pub fn identity() -> Self {
        Mat3 {
            cols: [Vec3::unit(Axis::X), Vec3::unit(Axis::Y), Vec3::unit(Axis::Z)],
        }
    }

    /// Each entry mapped through `f` (into another scalar).
    pub fn map<T: Scalar>(&self, f: impl Fn(S) -> T) -> Mat3<T> {
        Mat3 {
            cols: self.cols.map(|c| c.map(&f)),
        }
    }

    /// A matrix from rows of constants.
    pub fn constant_rows(r: [[f64; 3]; 3]) -> Self {
        Self::from_rows([
            [S::constant(r[0][0]), S::constant(r[0][1]), S::constant(r[0][2])],
            [S::constant(r[1][0]), S::constant(r[1][1]), S::constant(r[1][2])],
            [S::constant(r[2][0]), S::constant(r[2][1]), S::constant(r[2][2])],
        ])
    }

    /// A matrix from its rows.
    pub fn from_rows(r: [[S; 3]; 3]) -> Self {
        Mat3 {
            cols: [
                Vec3::new(r[0][0], r[1][0], r[2][0]),
                Vec3::new(r[0][1], r[1][1], r[2][1]),
                Vec3::new(r[0][2], r[1][2], r[2][2]),
            ],
        }
    }

    /// Column along `axis`.
    pub fn col(&self, axis: Axis) -> Vec3<S> {
        self.cols[axis.index()]
    }

    /// Rows, row-major.
    pub fn rows(&self) -> [[S; 3]; 3] {
        let [x, y, z] = self.cols;
        [[x.x, y.x, z.x], [x.y, y.y, z.y], [x.z, y.z, z.z]]
    }

    /// `M v`.
    pub fn mul_vec(&self, v: Vec3<S>) -> Vec3<S> {
        let [x, y, z] = self.cols;
        x * v.x + y * v.y + z * v.z
    }

    /// `M^T v`.
    pub fn tr_mul_vec(&self, v: Vec3<S>) -> Vec3<S> {
        let [x, y, z] = self.cols;
        Vec3::new(x.dot(v), y.dot(v), z.dot(v))
    }

    /// `M N`.
    pub fn mul_mat(&self, n: &Mat3<S>) -> Mat3<S> {
        Mat3 {
            cols: n.cols.map(|c| self.mul_vec(c)),
        }
    }
}

/// `U = skew(wd) + skew(w)^2`, so that `U p = wd x p + w x (w x p)`: the
/// acceleration of a point at `p` on a body rotating with `w`, `wd`, relative to
/// the origin. Computing `U` once (6 products) and applying it to several
/// vectors is cheaper than the two cross products per vector (Khalil and
/// Kleinfinger's customized Newton-Euler).
pub fn acceleration_operator<S: Scalar>(w: Vec3<S>, wd: Vec3<S>) -> Mat3<S> {
    // The products in the order gyroscopic() forms them, so both share them.
    let (xx, yy, zz) = (w.x * w.x, w.y * w.y, w.z * w.z);
    let (xy, xz, yz) = (w.x * w.y, w.x * w.z, w.y * w.z);
    Mat3::from_rows([
        [-(yy + zz), xy - wd.z, xz + wd.y],
        [xy + wd.z, -(xx + zz), yz - wd.x],
        [xz - wd.y, yz + wd.x, -(xx + yy)],
    ])
}

/// `w x (I w)` for a symmetric `I`, from the products `w_a w_b` (the same
/// products as [`acceleration_operator`], so they are shared):
/// `(w x I w)_a = I_ac w_a w_b - I_ab w_a w_c + (I_cc - I_bb) w_b w_c + I_bc (w_b^2 - w_c^2)`
/// for `(a, b, c)` a cyclic order of `(x, y, z)`. With a diagonal `I` this is
/// three multiplications.
pub fn gyroscopic<S: Scalar>(inertia: &Mat3<S>, w: Vec3<S>) -> Vec3<S> {
    let i = inertia.rows();
    let wv = w.to_array();
    let p = |a: usize, b: usize| wv[a] * wv[b];
    let component = |a: usize| {
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        i[a][c] * p(a, b) - i[a][b] * p(a, c) + (i[c][c] - i[b][b]) * p(b, c) + i[b][c] * (p(b, b) - p(c, c))
    };
    Vec3::new(component(0), component(1), component(2))
}

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl Axis {
    /// 0, 1 or 2.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The two other axes `(i, j)` in cyclic order, so that `i x j = self`.
    fn others(self) -> (Axis, Axis) {
        match self {
            Axis::X => (Axis::Y, Axis::Z),
            Axis::Y => (Axis::Z, Axis::X),
            Axis::Z => (Axis::X, Axis::Y),
        }
    }
}

/// A rotation about a coordinate axis by an angle given by its cosine and sine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation<S> {
    /// Axis of rotation.
    pub axis: Axis,
    /// Cosine of the angle.
    pub cos: S,
    /// Sine of the angle.
    pub sin: S,
}

impl<S: Scalar> Rotation<S> {
    /// `R v`.
    pub fn apply(&self, v: Vec3<S>) -> Vec3<S> {
        let (i, j) = self.axis.others();
        let (vi, vj) = (v.get(i), v.get(j));
        let mut out = v;
        *out.get_mut(i) = self.cos * vi - self.sin * vj;
        *out.get_mut(j) = self.sin * vi + self.cos * vj;
        out
    }

    /// `R^T v`.
    pub fn apply_transpose(&self, v: Vec3<S>) -> Vec3<S> {
        let (i, j) = self.axis.others();
        let (vi, vj) = (v.get(i), v.get(j));
        let mut out = v;
        *out.get_mut(i) = self.cos * vi + self.sin * vj;
        *out.get_mut(j) = self.cos * vj - self.sin * vi;
        out
    }

    /// `M R`: the orientation of a frame rotated by `self` relative to the frame `M`.
    pub fn right_multiply(&self, m: &Mat3<S>) -> Mat3<S> {
        let (i, j) = self.axis.others();
        let (ci, cj) = (m.col(i), m.col(j));
        let mut out = *m;
        out.cols[i.index()] = ci * self.cos + cj * self.sin;
        out.cols[j.index()] = cj * self.cos - ci * self.sin;
        out
    }

    /// The rotation as a matrix.
    pub fn matrix(&self) -> Mat3<S> {
        self.right_multiply(&Mat3::identity())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Mat3<f64>, b: Mat3<f64>) -> bool {
        (0..3).all(|c| {
            let (u, v) = (a.cols[c], b.cols[c]);
            (u.x - v.x).abs() < 1e-14 && (u.y - v.y).abs() < 1e-14 && (u.z - v.z).abs() < 1e-14
        })
    }

    #[test]
    fn elementary_rotations_match_their_matrices() {
        let (s, c) = 0.3f64.sin_cos();
        let expect = [
            (Axis::X, [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]),
            (Axis::Y, [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]),
            (Axis::Z, [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]),
        ];
        let v = Vec3::new(0.2, -1.3, 0.7);
        let m = Mat3::from_rows([[0.1, 0.2, 0.3], [-0.4, 0.5, 0.6], [0.7, -0.8, 0.9]]);
        for (axis, rows) in expect {
            let r = Rotation { axis, cos: c, sin: s };
            let full = Mat3::from_rows(rows);
            assert!(close(r.matrix(), full));
            let a = r.apply(v) - full.mul_vec(v);
            let b = r.apply_transpose(v) - full.tr_mul_vec(v);
            assert!(a.dot(a) < 1e-28 && b.dot(b) < 1e-28);
            assert!(close(r.right_multiply(&m), m.mul_mat(&full)));
        }
    }
}

/// A rigid pose: orientation and position of a frame in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose<S> {
    /// Orientation (columns are the frame's axes in world coordinates).
    pub rotation: Mat3<S>,
    /// Origin in world coordinates.
    pub position: Vec3<S>,
}

impl<S: Scalar> Pose<S> {
    /// The identity pose.
    pub fn identity() -> Self {
        Pose {
            rotation: Mat3::identity(),
            position: Vec3::zero(),
        }
    }
}

/// `(sin x, cos x)` of an angle in radians, exactly 0 and +-1 at multiples of
/// 90 degrees: a value within 4 ulp of a multiple of pi/2 (as
/// `1.5707963267948966` is) is taken as that multiple. `None` for other angles.
pub fn quarter_turn_sin_cos(rad: f64) -> Option<(f64, f64)> {
    let quarter = (rad / std::f64::consts::FRAC_PI_2).round();
    let nearest = quarter * std::f64::consts::FRAC_PI_2;
    if quarter.abs() < 1e6 && (rad - nearest).abs() <= 4.0 * f64::EPSILON * nearest.abs().max(1.0) {
        Some(quarter_turns(quarter as i64))
    } else {
        None
    }
}

/// `(sin, cos)` of `k` quarter turns.
pub fn quarter_turns(k: i64) -> (f64, f64) {
    match k.rem_euclid(4) {
        0 => (0.0, 1.0),
        1 => (1.0, 0.0),
        2 => (0.0, -1.0),
        _ => (-1.0, 0.0),
    }
}

/// `(sin x, cos x)`, exact at multiples of 90 degrees ([`quarter_turn_sin_cos`]).
pub fn exact_sin_cos(rad: f64) -> (f64, f64) {
    quarter_turn_sin_cos(rad).unwrap_or_else(|| rad.sin_cos())
}

/// Lines and the numeric zero-snapping rule of the link-frame geometry
/// (`frames/geometry.rs`, which re-exports them): values within [`EPS`]
/// (relative to the arm's size) of zero, and direction cosines within `EPS`
/// of 0 or +-1, are snapped to exactly those values, so that zeros survive
/// into the symbolic code. The URDF reader builds its link frames with them.
pub mod geometry {
    use super::Vec3;

    /// Relative tolerance for snapping.
    pub const EPS: f64 = 1e-12;

    /// A line: a point on it and a unit direction.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Line {
        /// A point on the line.
        pub point: Vec3<f64>,
        /// Unit direction.
        pub dir: Vec3<f64>,
    }

    /// Snaps a direction cosine to 0, 1 or -1 when within `EPS`.
    pub fn snap_unit(x: f64) -> f64 {
        for target in [0.0, 1.0, -1.0] {
            if (x - target).abs() <= EPS {
                return target;
            }
        }
        x
    }

    /// Snaps every component of a unit vector.
    pub fn snap_dir(v: Vec3<f64>) -> Vec3<f64> {
        Vec3::new(snap_unit(v.x), snap_unit(v.y), snap_unit(v.z))
    }

    /// `v / |v|`.
    pub fn normalize(v: Vec3<f64>) -> Vec3<f64> {
        let n = v.dot(v).sqrt();
        v * (1.0 / n)
    }

    /// Whether two unit directions are parallel (or anti-parallel).
    pub fn parallel(a: Vec3<f64>, b: Vec3<f64>) -> bool {
        let c = a.cross(b);
        c.dot(c).sqrt() <= EPS
    }

    /// The closest points of two non-parallel lines: `(on a, on b)`.
    pub fn closest_points(a: &Line, b: &Line) -> (Vec3<f64>, Vec3<f64>) {
        // Minimise |a.p + s a.d - b.p - t b.d|.
        let w = a.point - b.point;
        let (aa, ab, bb) = (a.dir.dot(a.dir), a.dir.dot(b.dir), b.dir.dot(b.dir));
        let (aw, bw) = (a.dir.dot(w), b.dir.dot(w));
        let det = aa * bb - ab * ab;
        let s = (ab * bw - bb * aw) / det;
        let t = (aa * bw - ab * aw) / det;
        (a.point + a.dir * s, b.point + b.dir * t)
    }

    /// The point of `line` closest to `p`.
    pub fn project(line: &Line, p: Vec3<f64>) -> Vec3<f64> {
        line.point + line.dir * line.dir.dot(p - line.point)
    }
}
