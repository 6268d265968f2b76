//! The regrouped inertial parameters: the same joint torques and M(q) as the
//! file's parameters at states they were not computed from, with fewer nonzero
//! parameters, and the zeros Khalil and Kleinfinger's regrouping rules predict.

use super::helpers::{Rng, all_robots, load, workspace_root};
use symdyn::recursions::base_parameters::{OriginInertia, regrouped};
use symdyn::recursions::kinematics::kinematics;
use symdyn::recursions::luh::{self, Form};
use symdyn::recursions::mass_matrix::{crba, crba_about_origins};
use symdyn::recursions::{Axis, Model, Wrench};
use symdyn::{FramedRobot, JointKind};

/// `a` equals `b` to 1e-10 of the largest |b|.
fn close(a: &[f64], b: &[f64], what: &str) {
    let scale = b.iter().fold(1e-12f64, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= 1e-10 * scale,
            "{what}: [{k}] = {x:e}, expected {y:e} (scale {scale:e})"
        );
    }
}

fn nonzero(p: &[OriginInertia<f64>]) -> usize {
    p.iter()
        .map(|l| {
            let i = l.inertia.rows();
            let entries = [i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2]];
            entries
                .iter()
                .chain(&l.first_moment.to_array())
                .chain([&l.mass])
                .filter(|x| **x != 0.0)
                .count()
        })
        .sum()
}

/// Every robot (robots/ and random arms of both conventions), in the frames
/// the generated code uses and as written: with the regrouped parameters the
/// torques equal the textbook recursion on the file's own parameters (with
/// and without a tip wrench, in every form of the recursion, and with the
/// wrench rotated by the tool orientation as the unified function does), and
/// M(q) by the CRBA equals the CRBA on the file's parameters. Regrouping
/// removes parameters of the arms with full inertials, and adds none to any.
#[test]
fn regrouped_parameters_give_the_same_torques_and_mass_matrix() {
    let mut rng = Rng::new(0xba5e);
    for (name, robot) in all_robots() {
        let framings = [
            ("as written", FramedRobot::as_written(&robot)),
            (
                "optimal",
                symdyn::framed(&robot, symdyn::FrameChoice::Optimal, symdyn::ParamMode::Folded),
            ),
        ];
        for (frames, framed) in framings {
            let model = Model::numeric(&framed);
            let base = regrouped(&model).expect("regrouped parameters that pass their check");
            let own: Vec<OriginInertia<f64>> = model.links.iter().map(OriginInertia::of).collect();
            // Arms with full inertials lose parameters; for others (slider1: one
            // mass) there may be nothing to regroup.
            let full = ["puma560", "stanford", "panda"].contains(&name.as_str());
            assert!(
                nonzero(&base) < nonzero(&own) || !full && nonzero(&base) <= nonzero(&own),
                "{name} ({frames}): {} nonzero regrouped parameters, {} of the file's",
                nonzero(&base),
                nonzero(&own)
            );
            let n = model.dof();
            for s in 0..50 {
                let q = rng.vec(n, -4.0, 4.0);
                let qd = rng.vec(n, -3.0, 3.0);
                let qdd = rng.vec(n, -3.0, 3.0);
                let w = rng.vec(6, -20.0, 20.0);
                let wrench = Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]]);
                let at = format!("{name} ({frames}), state {s}");
                for with in [None, Some(&wrench)] {
                    let expected = luh::inverse_dynamics_in_form(&model, &q, &qd, &qdd, with, Form::TEXTBOOK);
                    for form in Form::ALL {
                        let what = format!("{at}, {form:?}, wrench {}", with.is_some());
                        let about_origins =
                            luh::inverse_dynamics_about_origins(&model, &own, &q, &qd, &qdd, with, form);
                        close(
                            &about_origins,
                            &expected,
                            &format!("{what}, file parameters about the origins"),
                        );
                        let got = luh::inverse_dynamics_about_origins(&model, &base, &q, &qd, &qdd, with, form);
                        close(&got, &expected, &format!("{what}, regrouped"));
                    }
                }
                let tool = kinematics(&model, &q).tool.rotation;
                let expected = luh::inverse_dynamics_in_form(&model, &q, &qd, &qdd, Some(&wrench), Form::TEXTBOOK);
                let got = luh::inverse_dynamics_with_tool_rotation(
                    &model,
                    Some(&base),
                    &q,
                    &qd,
                    &qdd,
                    &wrench,
                    &tool,
                    Form::REFINED,
                );
                close(
                    &got,
                    &expected,
                    &format!("{at}, regrouped, wrench by the tool rotation"),
                );
                let m: Vec<f64> = crba(&model, &q).concat();
                close(
                    &crba_about_origins(&model, &own, &q).concat(),
                    &m,
                    &format!("{at}, M, file parameters"),
                );
                close(
                    &crba_about_origins(&model, &base, &q).concat(),
                    &m,
                    &format!("{at}, M, regrouped"),
                );
            }
        }
    }
}

/// For a revolute joint whose axis is the z axis of its link frame, Khalil
/// and Kleinfinger's rules (1987) group the link's mass M, first moment MZ
/// along the axis and moment YY into the links before it, leaving XX - YY;
/// of the first link of a fixed base whose axis is parallel to gravity only
/// ZZ acts. The numerical regrouping must find those zeros exactly (not 1e-17)
/// on the PUMA 560 and the Stanford arm in modified D-H (Craig) frames, the
/// frames the rules are stated in (joint j's axis is z of frame j, its origin
/// on the axis), and keep ZZ of the first link.
#[test]
fn regrouping_finds_khalils_zeros() {
    for file in ["puma560.yaml", "stanford.yaml"] {
        let robot = load(&workspace_root().join("robots").join(file));
        let craig = symdyn::framed(&robot, symdyn::FrameChoice::Craig, symdyn::ParamMode::Folded);
        let model = Model::numeric(&craig);
        // The precondition of the first link's rule: its axis parallel to gravity.
        let axis = kinematics(&model, &vec![0.0; model.dof()]).frames[0]
            .rotation
            .col(Axis::Z);
        let g = model.gravity;
        let cross = axis.cross(g);
        assert!(
            cross.dot(cross).sqrt() < 1e-12 * g.dot(g).sqrt(),
            "{file}: first axis not vertical"
        );
        let base = regrouped(&model).expect("regrouped parameters that pass their check");
        for (j, (link, p)) in model.links.iter().zip(&base).enumerate() {
            if link.kind == JointKind::Revolute {
                let i = p.inertia.rows();
                assert_eq!(p.mass, 0.0, "{file}: link {} M", j + 1);
                assert_eq!(p.first_moment.z, 0.0, "{file}: link {} MZ", j + 1);
                assert_eq!(i[1][1], 0.0, "{file}: link {} YY", j + 1);
            }
        }
        let first = base[0].inertia.rows();
        assert_eq!(
            [
                first[0][0],
                first[0][1],
                first[0][2],
                first[1][2],
                base[0].first_moment.x,
                base[0].first_moment.y
            ],
            [0.0; 6],
            "{file}: only ZZ of link 1 acts about a vertical first axis"
        );
        assert!(first[2][2] != 0.0, "{file}: ZZ of link 1 is kept");
    }
}

/// A geometry a hair away from a structural dependence (a link offset along y
/// where the PUMA has none) must not be regrouped as if the dependence were
/// exact: either the regrouping declines (its closing check fails) or what it
/// returns still gives the model's torques and M(q). A real offset (0.1 mm)
/// is regrouped; among the tiny ones the check declines at least one, so the
/// check, not only the column test, is exercised.
#[test]
fn near_dependence_is_not_taken_for_dependence() {
    use symdyn::recursions::ModelStep;
    let robot = load(&workspace_root().join("robots").join("puma560.yaml"));
    let mut declined = Vec::new();
    for offset in [1e-4, 1e-7, 1e-9, 1e-10, 1e-11, 1e-13] {
        let mut model = Model::numeric(&FramedRobot::as_written(&robot));
        let step = model.links[3]
            .steps
            .iter_mut()
            .find_map(|s| match s {
                ModelStep::Translate(p) => Some(p),
                _ => None,
            })
            .expect("link 4 has a translation");
        step.y += offset;
        let mut rng = Rng::new(0x0ff5e7);
        let Some(base) = regrouped(&model) else {
            declined.push(offset);
            continue;
        };
        for s in 0..200 {
            let q = rng.vec(6, -4.0, 4.0);
            let qd = rng.vec(6, -3.0, 3.0);
            let qdd = rng.vec(6, -3.0, 3.0);
            let what = format!("offset {offset:e}, state {s}");
            let expected = luh::inverse_dynamics_in_form(&model, &q, &qd, &qdd, None, Form::TEXTBOOK);
            let got = luh::inverse_dynamics_about_origins(&model, &base, &q, &qd, &qdd, None, Form::REFINED);
            close(&got, &expected, &what);
            close(
                &crba_about_origins(&model, &base, &q).concat(),
                &crba(&model, &q).concat(),
                &format!("{what}, M"),
            );
        }
    }
    assert!(
        !declined.contains(&1e-4),
        "a real offset regrouped (declined: {declined:?})"
    );
    assert!(
        !declined.is_empty(),
        "the closing check declined none of the tiny offsets"
    );
}
