//! URDF import (issue 18): the generic recursion on the imported chain
//! against Pinocchio on the same files (fixture made by
//! `fixtures/urdf/make_fixtures.py`, versions recorded in it; CI needs no
//! Python), the zeros of the published UR5 and Panda surviving into the
//! generated code (beside the hand-written D-H robots/panda.yaml), every
//! entry point reading a `.urdf` file, and located errors for bad files.

use serde_json::Value;
use symdyn::recursions::unified;
use symdyn::recursions::{Vec3, Wrench};
use symdyn::{FrameChoice, FramedRobot, JointKind, Robot, Severity};

use super::helpers::{assert_close, workspace_root};

fn floats(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(floats).collect(),
        Value::Number(x) => vec![x.as_f64().unwrap()],
        other => panic!("not a number: {other}"),
    }
}

fn urdf(name: &str, tip: Option<&str>) -> Robot {
    Robot::from_file(workspace_root().join("robots/urdf").join(name), tip).unwrap_or_else(|e| panic!("{e}"))
}

const REL: f64 = 1e-9;

/// Pose, Jacobian (LOCAL_WORLD_ALIGNED), tip velocity, classical
/// acceleration, rnea + damping + J^T wrench, and crba, from Pinocchio, for
/// the UR5, the Panda and the xArm7 with two tips each, in the file's Craig
/// frames and in the optimal frames.
#[test]
fn urdf_generic_recursion_matches_pinocchio() {
    let path = workspace_root().join("codegen/tests/fixtures/urdf/pinocchio.json");
    let fixture: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cases = fixture["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 6);
    for case in cases {
        let file = case["file"].as_str().unwrap();
        let tip = case["tip"].as_str().unwrap();
        let robot = Robot::from_file(workspace_root().join(file), Some(tip)).unwrap_or_else(|e| panic!("{e}"));
        let joints: Vec<&str> = case["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j.as_str().unwrap())
            .collect();
        let names: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, joints, "{file}: the chain's joints");
        let viscous: Vec<f64> = robot.joints.iter().map(|j| j.viscous).collect();
        assert_eq!(viscous, floats(&case["damping"]), "{file}: <dynamics damping>");
        for frames in [FrameChoice::AsWritten, FrameChoice::Optimal] {
            let model = symdyn::recursions::Model::numeric(&symdyn::framed(&robot, frames, symdyn::ParamMode::Folded));
            for (k, s) in case["states"].as_array().unwrap().iter().enumerate() {
                let what = |x: &str| {
                    format!(
                        "{file} tip {tip} state {k} ({}): {x} (Pinocchio {})",
                        frames.name(),
                        fixture["pinocchio"]
                    )
                };
                let (q, qd, qdd, w) = (
                    floats(&s["q"]),
                    floats(&s["qd"]),
                    floats(&s["qdd"]),
                    floats(&s["wrench"]),
                );
                let wrench = Wrench {
                    force: Vec3::new(w[0], w[1], w[2]),
                    moment: Vec3::new(w[3], w[4], w[5]),
                };
                let u = unified::unified(&model, &q, &qd, &qdd, Some(&wrench));
                let check = |ours: &[f64], key: &str| assert_close(ours, &floats(&s[key]), REL, 1e-9, &what(key));
                check(&u.pose.position.to_array(), "position");
                check(&u.pose.rotation.rows().concat(), "rotation");
                check(&u.jacobian.rows().concat(), "jacobian");
                check(&u.velocity, "velocity");
                check(&u.jdot_qdot, "jdot_qdot");
                check(&u.tau, "tau");
                check(&u.mass_matrix.concat(), "mass_matrix");
            }
        }
    }
}

/// The numbers of the imported chain are the file's (or exact zeros and
/// quarter turns): a twist of pi/2 written `1.57079632679` (UR5) is exactly a
/// quarter turn, and no length is rounding noise. Every a and d of the UR5
/// is a sum of the file's numbers; the Panda's are Franka's D-H table
/// (robots/panda.yaml, hand-written from Franka's documentation).
#[test]
fn urdf_zeros_and_quarter_turns_are_exact() {
    let quarter = |a: &symdyn::Angle| [0.0, 1.0, -1.0].contains(&a.cos) && [0.0, 1.0, -1.0].contains(&a.sin);
    for (robot, yaml) in [
        (urdf("panda.urdf", Some("panda_link8")), Some("panda.yaml")),
        (urdf("ur5.urdf", None), None),
    ] {
        for j in &robot.joints {
            assert!(quarter(&j.alpha), "{}: alpha {:?}", j.name, j.alpha);
            assert!(quarter(&j.theta), "{}: theta {:?}", j.name, j.theta);
        }
        let lengths: Vec<f64> = robot.joints.iter().flat_map(|j| [j.a, j.d]).collect();
        assert!(
            lengths.iter().all(|x| *x == 0.0 || x.abs() > 1e-3),
            "{}: a length of rounding noise: {lengths:?}",
            robot.name
        );
        if let Some(yaml) = yaml {
            let hand = Robot::from_yaml_file(workspace_root().join("robots").join(yaml)).unwrap();
            for (ours, theirs) in robot.joints.iter().zip(&hand.joints) {
                // Zeros exact; the other lengths are differences of root
                // coordinates, within an ulp or two of the table's.
                for (x, y) in [(ours.a, theirs.a), (ours.d, theirs.d)] {
                    assert_eq!(x == 0.0, y == 0.0, "{}: a, d: {x} vs {y}", ours.name);
                    assert!((x - y).abs() <= 1e-15, "{}: a, d: {x} vs {y}", ours.name);
                }
                assert_eq!(
                    (ours.alpha.cos, ours.alpha.sin, ours.theta.cos, ours.theta.sin),
                    (theirs.alpha.cos, theirs.alpha.sin, theirs.theta.cos, theirs.theta.sin),
                    "{}: alpha, theta",
                    ours.name
                );
                let limits = theirs.limits.unwrap();
                let ours_limits = ours.limits.unwrap();
                for k in 0..2 {
                    assert!((ours_limits[k] - limits[k]).abs() < 1e-12, "{}: limits", ours.name);
                }
            }
            assert!(hand.tool.rpy.iter().all(|a| a.sin == 0.0 && a.cos == 1.0));
            assert_eq!(robot.tool.xyz[..2], [0.0, 0.0], "the flange");
            assert!((robot.tool.xyz[2] - hand.tool.xyz[2]).abs() <= 1e-15, "the flange");
            assert!(robot.base.is_identity() && hand.base.is_identity());
        }
    }
    // The UR5's a and d from its file: a2 = -0.425 and a3 = -0.39225 along
    // the arm, d1 = 0.089159, and the shoulder and elbow offsets along y.
    let ur5 = urdf("ur5.urdf", None);
    let mut lengths: Vec<f64> = ur5
        .joints
        .iter()
        .flat_map(|j| [j.a, j.d])
        .filter(|x| *x != 0.0)
        .collect();
    lengths.sort_by(f64::total_cmp);
    let published: [f64; 7] = [0.089159, 0.13585, -0.1197, 0.425, 0.39225, 0.093, 0.09465];
    for x in &lengths {
        assert!(
            published.iter().any(|p| (x.abs() - p.abs()).abs() < 1e-15)
                || (x.abs() - (0.13585 - 0.1197 + 0.093)).abs() < 1e-15
                || (x.abs() - (0.13585 - 0.1197)).abs() < 1e-15,
            "UR5 length {x} is none of the file's numbers ({lengths:?})"
        );
    }
}

/// The generated code of the imported arms holds no literal of rounding
/// noise (every zero folded away), and the Panda's kinematic functions cost
/// exactly what those of robots/panda.yaml (the same arm, hand-written in
/// Franka's D-H table) cost; its dynamics differ only by the URDF's own
/// numbers: the hand (0.73 kg) merged into link 7, link 1's COM z, and
/// damping 0.003 per joint (viscous 0 in the YAML); without those, every
/// function costs exactly the same.
#[test]
fn urdf_generated_code_has_no_noise_and_the_panda_costs_as_its_dh_table() {
    let generate = |file: &str, tip: Option<&str>| {
        let path = workspace_root().join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        let mut builder = symdyn::Builder::new();
        if let Some(t) = tip {
            builder.tip(t);
        }
        builder
            .generate(&[symdyn::Source { file, text: &text }])
            .unwrap_or_else(|e| panic!("{e}"))
            .contents
    };
    // The literals of the robot's code (not the range-reduction constants
    // of the shared sin_cos, whose third part of pi/2 is 2.0e-21).
    let literals = |code: &str| -> Vec<f64> {
        let code: String = code
            .lines()
            .filter(|l| !l.contains("const PIO2_"))
            .collect::<Vec<_>>()
            .join("\n");
        code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '_' || c == '-'))
            .filter(|w| w.contains('.') && w.trim_start_matches('-').starts_with(|c: char| c.is_ascii_digit()))
            .filter_map(|w| w.trim_end_matches('.').parse::<f64>().ok())
            .collect()
    };
    let panda_urdf = generate("robots/urdf/panda.urdf", Some("panda_link8"));
    let ur5 = generate("robots/urdf/ur5.urdf", None);
    for (name, code) in [("panda", &panda_urdf), ("ur5", &ur5)] {
        let numbers = literals(code);
        assert!(numbers.len() > 50, "{name}: {} literals", numbers.len());
        let noise: Vec<&f64> = numbers.iter().filter(|x| **x != 0.0 && x.abs() < 1e-12).collect();
        assert!(noise.is_empty(), "{name}: literals of rounding noise {noise:?}");
    }
    let panda_yaml = generate("robots/panda.yaml", None);
    let counts = |code: &str, function: &str| -> String {
        let key = format!("pub const {function}_COUNTS: OpCounts");
        let at = code.find(&key).unwrap_or_else(|| panic!("no {key}"));
        code[at..at + code[at..].find(';').unwrap()].to_string()
    };
    for function in ["FORWARD_KINEMATICS", "JACOBIAN", "TIP_VELOCITY", "JDOT_QDOT"] {
        assert_eq!(
            counts(&panda_urdf, function).replace("panda", ""),
            counts(&panda_yaml, function).replace("panda", ""),
            "{function}"
        );
    }
    // With those three differences taken out of the URDF (damping 0, link
    // 1's COM z 0, the hand and fingers removed), every function costs
    // exactly what the D-H table's costs.
    let text = std::fs::read_to_string(workspace_root().join("robots/urdf/panda.urdf")).unwrap();
    let arm_only = text
        .replace("damping=\"0.003\"", "damping=\"0\"")
        .replace("xyz=\"0.003875 0.002081 -0.04762\"", "xyz=\"0.003875 0.002081 0\"");
    let cut = arm_only.find("<joint name=\"panda_hand_joint\"").unwrap();
    let arm_only = format!("{}</robot>\n", &arm_only[..cut]);
    let stripped = symdyn::Builder::new()
        .tip("panda_link8")
        .generate(&[symdyn::Source {
            file: "panda_arm.urdf",
            text: &arm_only,
        }])
        .unwrap_or_else(|e| panic!("{e}"))
        .contents;
    for function in [
        "FORWARD_KINEMATICS",
        "JACOBIAN",
        "TIP_VELOCITY",
        "JDOT_QDOT",
        "INVERSE_DYNAMICS",
        "MASS_MATRIX",
        "UNIFIED",
    ] {
        assert_eq!(counts(&stripped, function), counts(&panda_yaml, function), "{function}");
    }
}

/// `symdyn eval` on a URDF (the command line's robot loading) equals the
/// library's generic recursion on the same file, and `--tip` selects the chain.
#[test]
fn urdf_eval_and_tip_on_the_command_line() {
    let dir = std::env::temp_dir().join(format!("symdyn-urdf-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let states = dir.join("states.json");
    std::fs::write(
        &states,
        r#"[{"q": [0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7], "qd": [1, 1, 1, 1, 1, 1, 1], "qdd": [0, 0, 0, 0, 0, 0, 0]}]"#,
    )
    .unwrap();
    let panda = workspace_root().join("robots/urdf/panda.urdf");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args([
            "eval",
            panda.to_str().unwrap(),
            "--tip",
            "panda_hand",
            "--states",
            states.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("panda_finger_joint1") && stderr.contains("locked at 0"),
        "{stderr}"
    );
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let robot = urdf("panda.urdf", Some("panda_hand"));
    let model = super::helpers::numeric(&robot);
    let q = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7];
    let u = unified::unified(&model, &q, &[1.0; 7], &[0.0; 7], None);
    assert_close(&floats(&json[0]["tau"]), &u.tau, 1e-12, 1e-12, "tau");
    // Without --tip the fingers make two chains: a located error naming them.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["eval", panda.to_str().unwrap(), "--states", states.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("`panda_leftfinger`, `panda_rightfinger`"), "{stderr}");
    // --tip on a YAML robot is a usage error.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args([
            "frames",
            workspace_root().join("robots/planar2.yaml").to_str().unwrap(),
            "--tip",
            "x",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("applies to URDF files only"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A pair file may name a URDF robot file (the default tip applies).
#[test]
fn urdf_in_a_pair_file() {
    let dir = std::env::temp_dir().join(format!("symdyn-urdf-pair-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(workspace_root().join("robots/urdf/ur5.urdf"), dir.join("ur5.urdf")).unwrap();
    let pair = dir.join("pair.yaml");
    std::fs::write(
        &pair,
        "name: ur5_pair\nmaster: ur5.urdf\nslave: ur5.urdf\nlaw: isomorphic_ideal_iii\n\
         gains: { g1: [1, 1, 1, 1, 1, 1], g2: [2, 2, 2, 2, 2, 2], g_mf: [0, 0, 0, 0, 0, 0], g_sf: [0, 0, 0, 0, 0, 0] }\n",
    )
    .unwrap();
    let spec = symdyn::PairSpec::from_yaml_file(&pair).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(spec.master.dof(), 6);
    assert_eq!(spec.master.joints[0].name, "shoulder_pan_joint");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Links hanging off the tip (the UR5's ee_link and tool0) and fixed joints
/// are merged; choosing tool0 as the tip moves only the tool frame.
#[test]
fn urdf_tip_moves_only_the_tool() {
    let wrist = urdf("ur5.urdf", None);
    let tool0 = urdf("ur5.urdf", Some("tool0"));
    assert_eq!(wrist.dof(), 6);
    assert_eq!(wrist.joints, tool0.joints);
    assert_ne!(wrist.tool, tool0.tool);
    assert!(wrist.warnings.is_empty(), "{:?}", wrist.warnings);
    let _ = FramedRobot::as_written(&wrist);
    assert!(wrist.joints.iter().all(|j| j.kind == JointKind::Revolute));
}

// ---------------------------------------------------------------------------
// Located errors: one per kind of bad URDF, each headline whole.

const GOOD: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <link name="lower">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
"#;

fn with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from}");
    GOOD.replacen(from, to, 1)
}

fn headlines(text: &str, tip: Option<&str>) -> Vec<String> {
    match Robot::from_source(text, "bad.urdf", tip) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.errors().iter().map(|d| d.headline()).collect(),
    }
}

fn assert_error(text: &str, expected: &str) {
    assert_eq!(
        headlines(text, None),
        [expected.to_string()],
        "\n{}",
        Robot::from_source(text, "bad.urdf", None).unwrap_err()
    );
}

#[test]
fn urdf_good_file_loads_with_its_numbers() {
    let r = Robot::from_source(GOOD, "good.urdf", None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.dof(), 2);
    assert_eq!(r.joints[0].limits, Some([-1.5, 1.5]));
    assert_eq!(r.joints[1].limits, None, "continuous");
    assert_eq!(r.joints[0].viscous, 0.1);
    // Axes 1 and 2 are parallel: the common normal through frame 0's origin
    // (the world's, d_1 = 0), so the height 0.1 is in the tool transform.
    assert_eq!(r.joints[1].a, 0.5);
    assert_eq!((r.joints[0].d, r.joints[1].d), (0.0, 0.0));
    assert_eq!(r.tool.xyz, [0.0, 0.0, 0.1]);
    assert_eq!(r.joints[0].link.com, [0.2, 0.0, 0.1]);
    assert!(r.warnings.is_empty());
}

#[test]
fn urdf_xml_syntax_error() {
    assert_error(
        &with("<child link=\"upper\"/>", "<child link=\"upper\">"),
        "bad.urdf:24:3: error: XML syntax error: expected 'child' tag, not 'joint'",
    );
}

#[test]
fn urdf_missing_attribute() {
    assert_error(
        &with("<mass value=\"2.0\"/>", "<mass/>"),
        "bad.urdf:7:7: error: link[upper]/inertial/mass@value: missing attribute `value` in <mass>; expected the mass (kg), a number",
    );
}

#[test]
fn urdf_bad_number() {
    assert_error(
        &with("xyz=\"0.5 0 0\"", "xyz=\"0.5 zero 0\""),
        "bad.urdf:28:18: error: joint[elbow]/origin@xyz: `zero` is not a number; expected the translation x y z (m), 3 numbers separated by spaces",
    );
}

#[test]
fn urdf_negative_mass() {
    assert_error(
        &with("<mass value=\"1.0\"/>", "<mass value=\"-1.0\"/>"),
        "bad.urdf:13:20: error: link[lower]/inertial/mass@value: negative mass -1; expected a mass of 0 kg or more",
    );
}

#[test]
fn urdf_unknown_joint_type() {
    assert_error(
        &with("type=\"continuous\"", "type=\"hinge\""),
        "bad.urdf:25:29: error: joint[elbow]@type: unknown joint type `hinge`; expected revolute, continuous, prismatic, fixed, floating or planar",
    );
}

#[test]
fn urdf_mimic_joint_on_the_chain() {
    assert_error(
        &with(
            "<axis xyz=\"0 0 1\"/>\n  </joint>\n</robot>",
            "<axis xyz=\"0 0 1\"/>\n    <mimic joint=\"shoulder\"/>\n  </joint>\n</robot>",
        ),
        "bad.urdf:30:5: error: joint[elbow]/mimic: joint `elbow` on the chain mimics another joint; symdyn's joints are independent (expected no <mimic> on the joints from the root to the tip)",
    );
}

#[test]
fn urdf_floating_joint_on_the_chain() {
    assert_error(
        &with("type=\"continuous\"", "type=\"floating\""),
        "bad.urdf:25:29: error: joint[elbow]@type: joint `elbow` on the chain is floating; expected revolute, continuous, prismatic or fixed (a serial arm's joints have one degree of freedom)",
    );
}

/// Two movable branches and no tip: an error naming both ends; with a tip,
/// the other branch is locked with a warning.
#[test]
fn urdf_two_chains_without_a_tip() {
    let two = with(
        "</robot>",
        "  <link name=\"finger\"/>\n  <joint name=\"grip\" type=\"prismatic\">\n    <parent link=\"upper\"/>\n    <child link=\"finger\"/>\n    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"0\" upper=\"0.04\"/>\n  </joint>\n</robot>",
    );
    assert_eq!(
        headlines(&two, None),
        [
            "bad.urdf:2:1: error: tip: the movable joints form 2 chains, ending at the links `lower`, `finger`; name the tip link (`--tip LINK`, the Builder's `.tip(..)`, the macro's `tip = \"..\"`)"
        ]
    );
    let r = Robot::from_source(&two, "two.urdf", Some("lower")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.dof(), 2);
    let warnings: Vec<String> = r
        .warnings
        .iter()
        .filter(|w| w.severity == Severity::Warning)
        .map(|w| w.headline())
        .collect();
    assert_eq!(
        warnings,
        [
            "two.urdf:32:3: warning: joint[grip]: joint `grip` (prismatic) is off the chain from `base` to `lower`: locked at 0, its link `finger` merged rigidly into the link it hangs from"
        ]
    );
}

#[test]
fn urdf_tip_that_is_no_link() {
    assert_eq!(
        headlines(GOOD, Some("hand")),
        ["bad.urdf:2:1: error: tip: the tip `hand` is no link of this file; expected one of base, lower, upper"]
    );
}

#[test]
fn urdf_a_loop() {
    let looped = with("<parent link=\"base\"/>", "<parent link=\"lower\"/>");
    assert_eq!(
        headlines(&looped, None),
        [
            "bad.urdf:17:3: error: joint[shoulder]: joint `shoulder` is on a loop of joints not connected to the root link `base`; a URDF is a tree"
        ]
    );
}

#[test]
fn urdf_unknown_link() {
    assert_error(
        &with("<parent link=\"upper\"/>", "<parent link=\"uper\"/>"),
        "bad.urdf:26:19: error: joint[elbow]/parent@link: no link named `uper`; expected the name of a <link> of this file",
    );
}

#[test]
fn urdf_coulomb_friction_is_ignored_with_a_warning() {
    let text = with("friction=\"0\"", "friction=\"0.5\"");
    let r = Robot::from_source(&text, "f.urdf", None).unwrap_or_else(|e| panic!("{e}"));
    let warnings: Vec<String> = r.warnings.iter().map(|w| w.headline()).collect();
    assert_eq!(
        warnings,
        [
            "f.urdf:23:39: warning: joint[shoulder]/dynamics@friction: Coulomb friction 0.5 is ignored (symdyn models viscous friction, `damping`, only)"
        ]
    );
}

// ---------------------------------------------------------------------------
// Export: YAML -> URDF -> symdyn is the same arm.

/// Every robot of robots/ written as URDF and read back (tip `tool`) gives
/// the same pose, Jacobian, tip velocity, Jdot qdot, torques (with a tip
/// wrench) and mass matrix on random states, to 1e-12; the one robot whose
/// gravity URDF cannot hold (planar2_virtual, gravity 0: the thesis's h~) is
/// compared with that gravity put back.
#[test]
fn urdf_export_round_trip_is_the_same_arm() {
    let mut rng = super::helpers::Rng::new(18);
    let mut checked = Vec::new();
    for path in super::helpers::robot_files() {
        let yaml = Robot::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let text = symdyn::urdf::write::urdf(&yaml, &path.display().to_string());
        let mut back = Robot::from_source(&text, "exported.urdf", Some("tool"))
            .unwrap_or_else(|e| panic!("{}: the exported URDF does not load:\n{e}\n{text}", path.display()));
        if yaml.gravity != symdyn::urdf::write::URDF_GRAVITY {
            assert!(text.contains("Not in this file: the gravity"), "{text}");
            back.gravity = yaml.gravity;
        }
        assert_eq!(back.dof(), yaml.dof());
        let names = |r: &Robot| {
            r.joints
                .iter()
                .map(|j| (j.name.clone(), j.kind, j.limits, j.viscous))
                .collect::<Vec<_>>()
        };
        assert_eq!(names(&back), names(&yaml), "{}", path.display());
        let (a, b) = (super::helpers::numeric(&yaml), super::helpers::numeric(&back));
        for _ in 0..20 {
            let (q, qd, qdd) = super::helpers::random_state(&mut rng, &yaml);
            let w = rng.vec(6, -5.0, 5.0);
            let wrench = Wrench {
                force: Vec3::new(w[0], w[1], w[2]),
                moment: Vec3::new(w[3], w[4], w[5]),
            };
            let ua = unified::unified(&a, &q, &qd, &qdd, Some(&wrench));
            let ub = unified::unified(&b, &q, &qd, &qdd, Some(&wrench));
            assert_close(
                &super::helpers::flat(&ub),
                &super::helpers::flat(&ua),
                1e-12,
                1e-12,
                &format!("{} round trip", path.display()),
            );
        }
        checked.push(yaml.name.clone());
    }
    assert!(checked.len() >= 18, "{checked:?}");
}

/// `symdyn export --urdf --out FILE` writes the file (and nothing on stdout);
/// without `--urdf` it is a usage error.
#[test]
fn urdf_export_on_the_command_line() {
    let dir = std::env::temp_dir().join(format!("symdyn-urdf-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out_file = dir.join("panda.urdf");
    let yaml = workspace_root().join("robots/panda.yaml");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args([
            "export",
            yaml.to_str().unwrap(),
            "--urdf",
            "--out",
            out_file.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stdout.is_empty());
    let back = Robot::from_file(&out_file, Some("tool")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.dof(), 7);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["export", yaml.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--urdf"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A file of more joints than any arm has is refused at the first joint
/// beyond the limit (the tree's checks stay bounded in time).
#[test]
fn urdf_too_many_joints() {
    let mut text = String::from("<robot name=\"long\">\n<link name=\"l0\"/>\n");
    for k in 1..=2001 {
        text.push_str(&format!(
            "<link name=\"l{k}\"/><joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/></joint>\n",
            k - 1
        ));
    }
    text.push_str("</robot>\n");
    let got = headlines(&text, None);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].starts_with("bad.urdf:2003:21: error: joint: 2001 joints, more than the 2000 symdyn reads"),
        "{got:?}"
    );
}

/// The axis of a fixed joint is not read (URDF ignores it): a zero axis
/// there, as example-robot-data's Kinova arm writes, loads; on a moving
/// joint it is still an error.
#[test]
fn urdf_fixed_joint_axis_is_ignored() {
    let text = with(
        "</robot>",
        "  <link name=\"flange\"/>\n  <joint name=\"mount\" type=\"fixed\">\n    <parent link=\"lower\"/>\n    \
         <child link=\"flange\"/>\n    <origin xyz=\"0.3 0 0\"/>\n    <axis xyz=\"0 0 0\"/>\n  </joint>\n</robot>",
    );
    let r = Robot::from_source(&text, "good.urdf", Some("flange")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.dof(), 2);
    let moving = with(
        "<axis xyz=\"0 0 1\"/>\n  </joint>\n</robot>",
        "<axis xyz=\"0 0 0\"/>\n  </joint>\n</robot>",
    );
    let got = headlines(&moving, None);
    assert!(
        got.len() == 1 && got[0].contains("the axis is the zero vector"),
        "{got:?}"
    );
}
