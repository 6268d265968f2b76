//! URDF robot descriptions: reading a serial chain out of a URDF file into a
//! [`Robot`](crate::Robot) (`read`), and writing a robot as URDF (`write`).
//!
//! The parser is `roxmltree`, not `urdf-rs` (the ecosystem's URDF parser):
//! every error symdyn reports names the file's line and column, the element
//! and the attribute, and `roxmltree` keeps the byte range of every element
//! and attribute value after a successful parse, while `urdf-rs` deserializes
//! through serde into plain structs that carry no positions (a negative mass
//! could only be reported as "somewhere in the file"). `roxmltree` never
//! resolves external entities, so reading a URDF never opens another file.
//!
//! # The rules (also in docs/urdf.md)
//!
//! - The chain runs from the root link (the one link that is no joint's
//!   child) to the tip link: the `tip` option, or by default the child link
//!   of the last movable joint, where the movable (non-`fixed`) joints form
//!   one chain; otherwise an error names the candidates.
//! - `revolute`, `continuous` and `prismatic` joints on the chain are the
//!   joints, in chain order; `fixed` joints are merged; joints off the chain
//!   are locked at 0 and their links merged rigidly into the link they hang
//!   from (a warning names each movable one); a `mimic`, `floating` or
//!   `planar` joint on the chain is an error.
//! - World frame = the root link's frame; tool frame = the tip link's frame.
//! - The link frames of the resulting robot are Craig's (modified D-H),
//!   built from the joint axes as lines at q = 0: frame i on axis i with x
//!   along the common normal to axis i+1 (its sign that of the x axis of
//!   joint i's own link frame, so a file written in Craig's frames keeps
//!   them; where axes i and i+1 are parallel, the normal through the
//!   previous one's foot, d_i = 0); frame 0 on axis 1 with x the
//!   world's x made perpendicular to it; the last frame with its origin where
//!   the previous common normal meets the last axis and x the tip link's x
//!   made perpendicular to it. Inertials are re-expressed in those frames
//!   (`com' = R^T (com - p)`, `I' = R^T I R`, DESIGN.md), merged links
//!   combined about their joint centre of mass (parallel-axis theorem).
//! - `<limit lower upper>` are the limits (not for `continuous`),
//!   `<dynamics damping>` the viscous friction; `friction` (Coulomb) is
//!   ignored with a warning when it is not 0. Gravity is [0, 0, -9.81].
//!   Everything else (visuals, collisions, meshes, materials, Gazebo and
//!   transmission blocks, unknown elements and attributes) is ignored.
//!
//! # Zero snapping (what makes a published URDF's zeros fold)
//!
//! A URDF writes its angles and axes as decimal floats (`1.5707963` or
//! `1.57079632679` for pi/2, `1e-7`-style noise for 0), so the numbers of
//! the file are snapped before any geometry is computed:
//!
//! 1. an `rpy` angle within [`ANGLE_SNAP`] (1e-6 rad) of a multiple of pi/2
//!    is that multiple, with exact sine and cosine 0 and +-1;
//! 2. an `axis` is normalized, then each component within [`AXIS_SNAP`]
//!    (1e-6) of 0 is 0, and the axis normalized again;
//! 3. an `origin xyz` component of magnitude at most [`LENGTH_SNAP`] (1e-9 m)
//!    is 0 (inertial origins, masses and inertias are never snapped);
//! 4. the geometry computed from them (common normals, D-H lengths and
//!    direction cosines) follows `frames/geometry.rs`: a length within 1e-12
//!    of the arm's size of 0 is 0, a direction cosine within 1e-12 of 0 or
//!    +-1 is that value.
//!
//! Rules 1 and 2 change an angle by at most 1e-6 rad; a real joint offset that
//! small is below any arm's calibration, and a larger one (a calibrated UR's
//! 1.570159...) is kept as written.

pub(crate) mod read;
pub mod write;

/// An `rpy` angle within this many radians of a multiple of pi/2 is that multiple.
pub const ANGLE_SNAP: f64 = 1e-6;

/// A component of a normalized `axis` within this of 0 is 0.
pub const AXIS_SNAP: f64 = 1e-6;

/// An `origin xyz` component of at most this magnitude (m) is 0.
pub const LENGTH_SNAP: f64 = 1e-9;

/// Whether `file` names a URDF file (its name ends in `.urdf`, any case).
pub fn is_urdf(file: &str) -> bool {
    std::path::Path::new(file)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
}

/// An `rpy` angle snapped by rule 1.
pub(crate) fn snap_angle(rad: f64) -> f64 {
    let quarter = (rad / std::f64::consts::FRAC_PI_2).round();
    if quarter.abs() < 1e6 && (rad - quarter * std::f64::consts::FRAC_PI_2).abs() <= ANGLE_SNAP {
        quarter * std::f64::consts::FRAC_PI_2
    } else {
        rad
    }
}

/// `R = Rz(yaw) Ry(pitch) Rx(roll)` from snapped angles, exact at quarter turns.
pub(crate) fn rpy_matrix(rpy: [f64; 3]) -> [[f64; 3]; 3] {
    let [(sr, cr), (sp, cp), (sy, cy)] = rpy.map(crate::spatial::exact_sin_cos);
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// `[roll, pitch, yaw]` of a rotation matrix (`R = Rz(yaw) Ry(pitch) Rx(roll)`),
/// with yaw = 0 at pitch = +-pi/2. Entries already snapped give exact
/// quarter turns.
pub(crate) fn matrix_rpy(r: &[[f64; 3]; 3]) -> [f64; 3] {
    if r[2][0] == -1.0 {
        [r[0][1].atan2(r[1][1]), std::f64::consts::FRAC_PI_2, 0.0]
    } else if r[2][0] == 1.0 {
        [(-r[0][1]).atan2(r[1][1]), -std::f64::consts::FRAC_PI_2, 0.0]
    } else {
        let pitch = (-r[2][0]).atan2((r[0][0] * r[0][0] + r[1][0] * r[1][0]).sqrt());
        [r[2][1].atan2(r[2][2]), pitch, r[1][0].atan2(r[0][0])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_round_trips_through_the_matrix() {
        for rpy in [
            [0.1, 0.2, 0.3],
            [-1.0, 0.5, 2.5],
            [0.3, std::f64::consts::FRAC_PI_2, 0.0],
            [0.3, -std::f64::consts::FRAC_PI_2, 0.0],
        ] {
            let back = matrix_rpy(&rpy_matrix(rpy));
            let (a, b) = (rpy_matrix(rpy), rpy_matrix(back));
            for i in 0..3 {
                for j in 0..3 {
                    assert!((a[i][j] - b[i][j]).abs() < 1e-15, "{rpy:?} {back:?}");
                }
            }
        }
    }

    // The approximations of pi/2 and pi that published URDFs write are the point.
    #[allow(clippy::approx_constant)]
    #[test]
    fn published_quarter_turns_snap_and_others_do_not() {
        use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
        assert_eq!(snap_angle(1.5707963), FRAC_PI_2);
        assert_eq!(snap_angle(1.57079632679), FRAC_PI_2);
        assert_eq!(snap_angle(-3.14159265359), -PI);
        assert_eq!(snap_angle(3e-7), 0.0);
        assert_eq!(snap_angle(1.570159), 1.570159);
        assert_eq!(snap_angle(FRAC_PI_4), FRAC_PI_4);
        let r = rpy_matrix([snap_angle(1.5707963), 0.0, snap_angle(-3.14159265359)]);
        assert!(r.iter().flatten().all(|x| [0.0, 1.0, -1.0].contains(x)), "{r:?}");
    }
}
