//! One test per kind of bad input. Each asserts the whole headline of the
//! message: file, line, column, field, what is wrong and what is accepted.

use symdyn::{LoadError, Robot, Severity};

/// A valid one-joint arm; tests replace one line.
const GOOD: &str = "\
name: arm
convention: standard
joints:
  - name: shoulder
    type: revolute
    a: 0.5
    alpha: 90
    d: 0
    theta: 0
    limits: [-90, 90]
    viscous: 0.1
    link:
      mass: 2.0
      com: [0.1, 0, 0]
      inertia: { xx: 0.1, yy: 0.2, zz: 0.25 }
";

fn with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from}");
    GOOD.replacen(from, to, 1)
}

fn errors(text: &str) -> Vec<String> {
    match Robot::from_yaml_str(text, "bad.yaml") {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            let all = e.errors().iter().map(|d| d.headline()).collect::<Vec<_>>();
            assert!(!all.is_empty(), "{e}");
            all
        }
    }
}

fn assert_error(text: &str, expected: &str) {
    let got = errors(text);
    assert_eq!(
        got,
        [expected.to_string()],
        "\nfull error:\n{}",
        Robot::from_yaml_str(text, "bad.yaml").unwrap_err()
    );
}

#[test]
fn the_good_file_loads() {
    let r = Robot::from_yaml_str(GOOD, "good.yaml").unwrap();
    assert_eq!(r.dof(), 1);
    assert!(r.warnings.is_empty());
    assert_eq!(r.joints[0].limits, Some([-90f64.to_radians(), 90f64.to_radians()]));
    assert_eq!((r.joints[0].alpha.cos, r.joints[0].alpha.sin), (0.0, 1.0));
}

#[test]
fn yaml_syntax_error() {
    assert_error(
        &with("    a: 0.5\n", "    a: [0.5\n"),
        "bad.yaml:7:10: error: YAML syntax error: illegal placement of ':' indicator",
    );
}

#[test]
fn empty_file() {
    assert_error(
        "",
        "bad.yaml:1:1: error: the file is empty; expected a robot description (a mapping with name, convention, joints, ...)",
    );
}

#[test]
fn unknown_field_with_suggestion() {
    assert_error(
        &with("      mass: 2.0\n", "      mas: 2.0\n      mass: 2.0\n"),
        "bad.yaml:13:7: error: joints[0].link.mas: unknown field `mas` (did you mean `mass`?); accepted fields here: mass, com, inertia",
    );
}

#[test]
fn unknown_top_level_field() {
    assert_error(
        &with("convention: standard\n", "convention: standard\ncolour: red\n"),
        "bad.yaml:3:1: error: colour: unknown field `colour`; accepted fields here: name, description, convention, angle_unit, gravity, base, tool, joints, task",
    );
}

#[test]
fn missing_field() {
    assert_error(
        &with("    d: 0\n", ""),
        "bad.yaml:4:5: error: joints[0].d: missing field `d` in `joints[0]`; expected the joint offset d (m)",
    );
}

#[test]
fn missing_top_level_field() {
    assert_error(
        &with("convention: standard\n", ""),
        "bad.yaml:1:1: error: convention: missing field `convention` in the document; expected standard or modified",
    );
}

#[test]
fn wrong_type_string_for_number() {
    assert_error(
        &with("      mass: 2.0\n", "      mass: heavy\n"),
        "bad.yaml:13:13: error: joints[0].link.mass: expected a number, found the string \"heavy\"",
    );
}

#[test]
fn wrong_type_number_for_mapping() {
    assert_error(
        &with(
            "      inertia: { xx: 0.1, yy: 0.2, zz: 0.25 }\n",
            "      inertia: 0.1\n",
        ),
        "bad.yaml:15:16: error: joints[0].link.inertia: expected a mapping with the fields xx, yy, zz, xy, xz, yz, found the number 0.1",
    );
}

#[test]
fn wrong_vector_length() {
    assert_error(
        &with("      com: [0.1, 0, 0]\n", "      com: [0.1, 0]\n"),
        "bad.yaml:14:12: error: joints[0].link.com: expected a list of 3 numbers, found 2 items",
    );
}

#[test]
fn nan() {
    assert_error(
        &with("    a: 0.5\n", "    a: .nan\n"),
        "bad.yaml:6:8: error: joints[0].a: expected a finite number, found NaN",
    );
}

#[test]
fn infinite_number() {
    assert_error(
        &with("      com: [0.1, 0, 0]\n", "      com: [0.1, -.inf, 0]\n"),
        "bad.yaml:14:18: error: joints[0].link.com[1]: expected a finite number, found -inf",
    );
}

#[test]
fn negative_mass() {
    assert_error(
        &with("      mass: 2.0\n", "      mass: -2.0\n"),
        "bad.yaml:13:13: error: joints[0].link.mass: negative mass -2; expected a mass >= 0 (kg)",
    );
}

#[test]
fn inertia_not_positive_semidefinite() {
    // [[0.1, 0.5], [0.5, 0.2]] has eigenvalues 0.15 -+ sqrt(0.05^2 + 0.5^2); zz = 0.25 is the third.
    assert_error(
        &with(
            "{ xx: 0.1, yy: 0.2, zz: 0.25 }",
            "{ xx: 0.1, yy: 0.2, zz: 0.25, xy: 0.5 }",
        ),
        "bad.yaml:15:16: error: joints[0].link.inertia: inertia tensor is not positive semi-definite \
         (principal moments -3.524938e-1, 2.500000e-1, 6.524938e-1); expected a symmetric matrix with no negative principal moment",
    );
}

#[test]
fn inertia_breaking_the_triangle_inequality_is_a_warning() {
    let text = with("{ xx: 0.1, yy: 0.2, zz: 0.25 }", "{ xx: 0, yy: 0.35, zz: 0 }");
    let robot = Robot::from_yaml_str(&text, "puma_link1.yaml").expect("a warning, not an error");
    let w: Vec<_> = robot.warnings.iter().map(|d| d.headline()).collect();
    assert_eq!(
        w,
        [
            "puma_link1.yaml:15:16: warning: joints[0].link.inertia: inertia breaks the triangle inequality \
          (xx = 0, yy = 0.35, zz = 0: the two smaller moments sum to 0.000000e0 < 3.500000e-1); \
          no rigid body has this inertia, but it is accepted as given"
        ]
    );
    assert_eq!(robot.warnings[0].severity, Severity::Warning);
}

#[test]
fn empty_joint_list() {
    let text = "name: arm\nconvention: standard\njoints: []\n";
    assert_error(
        text,
        "bad.yaml:3:9: error: joints: the joint list is empty; a robot needs at least one joint",
    );
}

#[test]
fn duplicate_joint_name() {
    let second = GOOD.split_once("joints:\n").unwrap().1;
    let text = format!("{GOOD}{second}");
    assert_error(
        &text,
        "bad.yaml:16:11: error: joints[1].name: duplicate joint name `shoulder` (already used by joints[0]); names must be unique",
    );
}

#[test]
fn robot_name_not_an_identifier() {
    assert_error(
        &with("name: arm\n", "name: my-arm\n"),
        "bad.yaml:1:7: error: name: `my-arm` is not an identifier; expected a Rust identifier \
         (ASCII letters, digits and _, not starting with a digit, not a keyword)",
    );
}

#[test]
fn joint_name_is_a_keyword() {
    assert_error(
        &with("  - name: shoulder\n", "  - name: fn\n"),
        "bad.yaml:4:11: error: joints[0].name: `fn` is a Rust keyword; expected a Rust identifier \
         (ASCII letters, digits and _, not starting with a digit, not a keyword)",
    );
}

#[test]
fn limits_out_of_order() {
    assert_error(
        &with("    limits: [-90, 90]\n", "    limits: [90, -90]\n"),
        "bad.yaml:10:13: error: joints[0].limits: limits out of order: [90, -90]; expected [lower, upper] with lower < upper",
    );
}

#[test]
fn unknown_keyword_value() {
    assert_error(
        &with("    type: revolute\n", "    type: rotary\n"),
        "bad.yaml:5:11: error: joints[0].type: unknown value \"rotary\"; expected one of revolute, prismatic",
    );
    assert_error(
        &with("convention: standard\n", "convention: craig\n"),
        "bad.yaml:2:13: error: convention: unknown value \"craig\"; expected one of standard, modified",
    );
    assert_error(
        &with("convention: standard\n", "convention: standard\nangle_unit: grad\n"),
        "bad.yaml:3:13: error: angle_unit: unknown value \"grad\"; expected one of deg, rad",
    );
}

#[test]
fn negative_viscous_friction() {
    assert_error(
        &with("    viscous: 0.1\n", "    viscous: -0.1\n"),
        "bad.yaml:11:14: error: joints[0].viscous: negative viscous friction -0.1; expected a coefficient >= 0 (N m s/rad or N s/m)",
    );
}

#[test]
fn duplicate_key() {
    assert_error(
        &with("    a: 0.5\n", "    a: 0.5\n    a: 0.6\n"),
        "bad.yaml:7:5: error: joints[0].a: field `a` is given twice; give it once",
    );
}

#[test]
fn every_error_in_a_file_is_reported_in_document_order() {
    let text = with("    a: 0.5\n", "    a: x\n")
        .replace("      mass: 2.0\n", "      mass: -1\n")
        .replace("    limits: [-90, 90]\n", "    limits: [90, 0]\n");
    let got = errors(&text);
    let positions: Vec<&str> = got.iter().map(|m| m.split(": error").next().unwrap()).collect();
    assert_eq!(
        positions,
        ["bad.yaml:6:8", "bad.yaml:10:13", "bad.yaml:13:13"],
        "{got:#?}"
    );
}

#[test]
fn the_message_shows_the_source_line() {
    let err = Robot::from_yaml_str(&with("      mass: 2.0\n", "      mass: -2.0\n"), "bad.yaml").unwrap_err();
    let text = err.to_string();
    assert!(text.contains("13 |       mass: -2.0\n   |             ^^^^"), "{text}");
    assert!(text.ends_with("bad.yaml: 1 error in the robot description"), "{text}");
}

#[test]
fn missing_file() {
    let err = Robot::from_yaml_file("no/such/robot.yaml").unwrap_err();
    assert!(matches!(err, LoadError::Io { .. }));
    assert!(
        err.to_string()
            .starts_with("no/such/robot.yaml: cannot read the file: "),
        "{err}"
    );
}
