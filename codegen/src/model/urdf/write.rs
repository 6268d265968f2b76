//! Writing a [`Robot`] as URDF (`symdyn export ROBOT.yaml --urdf`): an
//! equivalent file for other tools (viewers, Pinocchio, simulators), which
//! symdyn reads back to the same arm.
//!
//! Links and joints: `world` (the root, the world frame) -> fixed joint
//! `base_joint` (the file's `base`) -> `base_link` (link frame 0) -> one
//! revolute (with limits) or continuous (without) or prismatic joint per
//! joint, named as in the file, each moving a link `<joint>_link` -> fixed
//! joint `tool_joint` (the file's `tool`) -> `tool` (the tool frame: import
//! the file back with tip `tool`). Every joint's axis is its child link's z.
//!
//! Link frames: a modified (Craig) file's link frame i is on axis i, so it is
//! the URDF link of joint i, whose joint origin is `Rx(alpha) Tx(a) Rz(theta)
//! Tz(d)` and whose inertial is the file's (origin at the centre of mass, no
//! rotation). A standard (D-H) file's link frame i is on axis i+1, where
//! URDF cannot put joint i's axis, so the URDF link of joint i is link frame
//! i-1 turned by the joint about its z; link frame i is `Rz(theta) Tz(d)
//! Tx(a) Rx(alpha)` in it, which becomes the next joint's origin and the
//! inertial's origin (`rpy = [alpha, 0, theta]`, the inertia matrix the
//! file's, in the axes of link frame i). Limits are in rad or m, `damping`
//! the viscous friction. What URDF cannot hold is said in a comment at the
//! top: gravity other than [0, 0, -9.81] (symdyn reads URDF with that
//! gravity) and the `task`.

use std::fmt::Write;

use super::{matrix_rpy, rpy_matrix};
use crate::model::{Convention, Inertial, JointKind, Robot, Transform};

/// Gravity that symdyn gives a URDF robot.
pub const URDF_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// A rigid transform as xyz + rpy (URDF's origin).
#[derive(Clone, Copy, Debug)]
struct Origin {
    xyz: [f64; 3],
    rpy: [f64; 3],
}

/// The URDF text of `robot`; `source` names the file it was read from.
pub fn urdf(robot: &Robot, source: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        out,
        "<!-- Written by symdyn export from {} ({} D-H). Read it back with symdyn and tip `tool`.",
        escape(source),
        match robot.convention {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        }
    );
    if robot.gravity != URDF_GRAVITY {
        let _ = writeln!(
            out,
            "     Not in this file: the gravity {:?} (URDF has none; symdyn reads URDF with [0, 0, -9.81]).",
            robot.gravity
        );
    }
    if let Some(task) = &robot.task {
        let names: Vec<&str> = task.iter().map(|c| c.name()).collect();
        let _ = writeln!(out, "     Not in this file: the task [{}].", names.join(", "));
    }
    let _ = writeln!(out, "-->");
    let _ = writeln!(out, "<robot name=\"{}\">", escape(&robot.name));
    let _ = writeln!(out, "  <link name=\"world\"/>");
    fixed(
        &mut out,
        "base_joint",
        "world",
        "base_link",
        &transform_origin(&robot.base),
    );
    let _ = writeln!(out, "  <link name=\"base_link\"/>");
    let mut parent = "base_link".to_string();
    // The standard convention's constant part of the previous link, which
    // is the next joint's origin.
    let mut carried: Option<Origin> = None;
    for j in &robot.joints {
        let link = format!("{}_link", j.name);
        let (origin, inertial_origin) = match robot.convention {
            Convention::Modified => {
                let (ca, sa) = (j.alpha.cos, j.alpha.sin);
                // Rx(alpha) Tx(a) Rz(theta) Tz(d) (for a prismatic joint d
                // is its value at q = 0; it slides along z from there).
                let r = mat_mul(&rx(ca, sa), &rz(j.theta.cos, j.theta.sin));
                let direct = j.theta.rad == 0.0 || j.alpha.rad == 0.0;
                let origin = Origin {
                    xyz: [j.a, -j.d * sa, j.d * ca],
                    rpy: if direct {
                        [j.alpha.rad, 0.0, j.theta.rad]
                    } else {
                        matrix_rpy(&r)
                    },
                };
                (
                    origin,
                    Origin {
                        xyz: j.link.com,
                        rpy: [0.0; 3],
                    },
                )
            }
            Convention::Standard => {
                let origin = carried.unwrap_or(Origin {
                    xyz: [0.0; 3],
                    rpy: [0.0; 3],
                });
                // Link frame i in the joint's link: Rz(theta) Tz(d) Tx(a) Rx(alpha).
                let (ct, st) = (j.theta.cos, j.theta.sin);
                let constant = Origin {
                    xyz: [j.a * ct, j.a * st, j.d],
                    rpy: [j.alpha.rad, 0.0, j.theta.rad],
                };
                carried = Some(constant);
                let r = mat_mul(&rz(ct, st), &rx(j.alpha.cos, j.alpha.sin));
                let com = add(constant.xyz, mat_vec(&r, j.link.com));
                (
                    origin,
                    Origin {
                        xyz: com,
                        rpy: constant.rpy,
                    },
                )
            }
        };
        let kind = match (j.kind, j.limits) {
            (JointKind::Prismatic, _) => "prismatic",
            (JointKind::Revolute, Some(_)) => "revolute",
            (JointKind::Revolute, None) => "continuous",
        };
        let _ = writeln!(out, "  <joint name=\"{}\" type=\"{kind}\">", escape(&j.name));
        let _ = writeln!(out, "    <parent link=\"{}\"/>", escape(&parent));
        let _ = writeln!(out, "    <child link=\"{}\"/>", escape(&link));
        origin_element(&mut out, "    ", &origin);
        let _ = writeln!(out, "    <axis xyz=\"0 0 1\"/>");
        if let Some([lower, upper]) = j.limits {
            // URDF requires effort and velocity; symdyn has neither (0: unknown).
            let _ = writeln!(
                out,
                "    <limit lower=\"{}\" upper=\"{}\" effort=\"0\" velocity=\"0\"/>",
                num(lower),
                num(upper)
            );
        }
        if j.viscous != 0.0 {
            let _ = writeln!(out, "    <dynamics damping=\"{}\"/>", num(j.viscous));
        }
        let _ = writeln!(out, "  </joint>");
        let _ = writeln!(out, "  <link name=\"{}\">", escape(&link));
        inertial_element(&mut out, &j.link, &inertial_origin);
        let _ = writeln!(out, "  </link>");
        parent = link;
    }
    // The tool: in link frame n, which is the last URDF link (modified) or
    // the carried constant away from it (standard).
    let tool = match (robot.convention, carried) {
        (Convention::Standard, Some(c)) => compose(&c, &transform_origin(&robot.tool)),
        _ => transform_origin(&robot.tool),
    };
    fixed(&mut out, "tool_joint", &parent, "tool", &tool);
    let _ = writeln!(out, "  <link name=\"tool\"/>");
    let _ = writeln!(out, "</robot>");
    out
}

fn fixed(out: &mut String, name: &str, parent: &str, child: &str, origin: &Origin) {
    let _ = writeln!(out, "  <joint name=\"{name}\" type=\"fixed\">");
    let _ = writeln!(out, "    <parent link=\"{}\"/>", escape(parent));
    let _ = writeln!(out, "    <child link=\"{}\"/>", escape(child));
    origin_element(out, "    ", origin);
    let _ = writeln!(out, "  </joint>");
}

fn origin_element(out: &mut String, indent: &str, o: &Origin) {
    let _ = writeln!(
        out,
        "{indent}<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>",
        num(o.xyz[0]),
        num(o.xyz[1]),
        num(o.xyz[2]),
        num(o.rpy[0]),
        num(o.rpy[1]),
        num(o.rpy[2])
    );
}

fn inertial_element(out: &mut String, i: &Inertial, origin: &Origin) {
    let _ = writeln!(out, "    <inertial>");
    origin_element(out, "      ", origin);
    let _ = writeln!(out, "      <mass value=\"{}\"/>", num(i.mass));
    let m = &i.inertia;
    let _ = writeln!(
        out,
        "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>",
        num(m[0][0]),
        num(m[0][1]),
        num(m[0][2]),
        num(m[1][1]),
        num(m[1][2]),
        num(m[2][2])
    );
    let _ = writeln!(out, "    </inertial>");
}

/// The shortest text that reads back as the same f64 (`-0` as `0`).
fn num(x: f64) -> String {
    if x == 0.0 { "0".to_string() } else { format!("{x}") }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn transform_origin(t: &Transform) -> Origin {
    Origin {
        xyz: t.xyz,
        rpy: t.rpy.map(|a| a.rad),
    }
}

/// `a` then `b`.
fn compose(a: &Origin, b: &Origin) -> Origin {
    let ra = rpy_matrix(a.rpy);
    let r = mat_mul(&ra, &rpy_matrix(b.rpy));
    Origin {
        xyz: add(a.xyz, mat_vec(&ra, b.xyz)),
        rpy: matrix_rpy(&r),
    }
}

type Mat = [[f64; 3]; 3];

fn rx(c: f64, s: f64) -> Mat {
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

fn rz(c: f64, s: f64) -> Mat {
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}

fn mat_vec(m: &Mat, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
