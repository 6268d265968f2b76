//! Scenario files and their located errors.
//!
//! - every shipped scenario in robots/scenarios/ loads, names the pair the
//!   thesis's simulation uses, cites its sources, and starts with the tips
//!   together; a few of them are read back value by value (the values as
//!   the files write them);
//! - one test per kind of bad scenario file, each asserting the whole
//!   headline of every message (file, line, column, field, what is wrong
//!   and what is accepted), the files written into a temporary directory
//!   beside copies of robot files and pair files.

use std::path::PathBuf;

use symdyn::control::bilateral::Law;
use symdyn::scenario::{Environment, Input, Measurement, ModelError, Operator, Start};
use symdyn::{ScenarioError, ScenarioSpec, Severity};

use super::helpers::workspace_root;

/// Every scenario file shipped in robots/scenarios/, sorted.
fn shipped() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(workspace_root().join("robots/scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
}

fn load_shipped(name: &str) -> ScenarioSpec {
    let path = workspace_root().join(format!("robots/scenarios/{name}.yaml"));
    ScenarioSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The shipped scenarios and the pair file each names (CONTROL.md 6.2-6.4).
const SHIPPED: &[(&str, &str)] = &[
    ("ch3_case1_m0", "slider1_ideal_iii"),
    ("ch3_case1_m1", "slider1_ideal_iii"),
    ("ch3_case2_m0", "slider1_force_reflecting_servo"),
    ("ch3_case2_m1", "slider1_force_reflecting_servo"),
    ("ch3_case3_m0", "slider1_intervenient"),
    ("ch3_case3_m1", "slider1_intervenient"),
    ("ch5_isomorphic_error_m0", "planar2_isomorphic"),
    ("ch5_isomorphic_error_m1", "planar2_isomorphic"),
    ("ch5_isomorphic_error_m1_1ms", "planar2_isomorphic"),
    ("ch5_isomorphic_exact_m0", "planar2_isomorphic"),
    ("ch5_isomorphic_exact_m1", "planar2_isomorphic"),
    ("ch5_task_error_m0", "planar2_task"),
    ("ch5_task_error_m1", "planar2_task"),
    ("ch5_task_error_m1_1ms", "planar2_task"),
    ("ch5_task_exact_m0", "planar2_task"),
    ("ch5_task_exact_m1", "planar2_task"),
    ("ch6_task1_fr", "ch6_force_reflection"),
    ("ch6_task1_frs", "ch6_force_reflecting_servo"),
    ("ch6_task1_kappa_0", "ch6_kappa_0"),
    ("ch6_task1_kappa_0_5", "ch6_kappa_0_5"),
    ("ch6_task1_kappa_0_8", "ch6_kappa_0_8"),
    ("ch6_task1_sps", "ch6_position_servo"),
    ("ch6_task2_fr", "ch6_force_reflection"),
    ("ch6_task2_frs", "ch6_force_reflecting_servo"),
    ("ch6_task2_kappa_0", "ch6_kappa_0"),
    ("ch6_task2_kappa_0_5", "ch6_kappa_0_5"),
    ("ch6_task2_kappa_0_8", "ch6_kappa_0_8"),
    ("ch6_task2_sps", "ch6_position_servo"),
    ("ch6_task3_fr", "ch6_force_reflection"),
    ("ch6_task3_frs", "ch6_force_reflecting_servo"),
    ("ch6_task3_kappa_0", "ch6_kappa_0"),
    ("ch6_task3_kappa_0_5", "ch6_kappa_0_5"),
    ("ch6_task3_kappa_0_8", "ch6_kappa_0_8"),
    ("ch6_task3_sps", "ch6_position_servo"),
    ("puma560_stanford_soft", "puma560_stanford"),
];

#[test]
fn every_shipped_scenario_loads() {
    let names: Vec<String> = shipped()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    let listed: Vec<&str> = SHIPPED.iter().map(|s| s.0).collect();
    assert_eq!(names, listed);
    for (path, (stem, pair)) in shipped().iter().zip(SHIPPED) {
        let scenario = ScenarioSpec::from_yaml_file(path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(scenario.name, *stem);
        assert_eq!(&scenario.path, path);
        assert_eq!(scenario.pair.name, *pair, "{stem}");
        assert!(scenario.description.contains("Yokokohji"), "{stem}: cite the thesis");
        // The header comment cites the thesis and the control specification.
        let text = std::fs::read_to_string(path).unwrap();
        let header: String = text
            .lines()
            .take_while(|l| l.starts_with('#'))
            .collect::<Vec<_>>()
            .join(" ");
        assert!(header.contains("Yokokohji"), "{stem}: the header cites the thesis");
        assert!(header.contains("CONTROL.md 6."), "{stem}: the header cites CONTROL.md");
        // Files: the scenario, then the pair's, then the operator's robot file.
        assert_eq!(&scenario.files[0], path);
        assert_eq!(
            scenario.files[1..=scenario.pair.files.len()],
            scenario.pair.files[..],
            "{stem}"
        );
        if let Operator::Arm { path: robot, .. } = &scenario.operator {
            assert_eq!(scenario.files.last(), Some(robot), "{stem}");
        }
        // No warning of its own: every start value within its limits and the
        // arms together; the pair's warnings (the PUMA 560 / Stanford pair's
        // singular zero posture, the robot files' inertias) are passed on.
        let own: Vec<String> = scenario
            .warnings
            .iter()
            .filter(|w| w.file == path.display().to_string())
            .map(|w| w.headline())
            .collect();
        assert!(own.is_empty(), "{stem}: {own:#?}");
        assert_eq!(scenario.warnings.len(), scenario.pair.warnings.len(), "{stem}");
        assert!(scenario.warnings.iter().all(|w| w.severity == Severity::Warning));
        assert!(scenario.steps() >= 100, "{stem}: {} steps", scenario.steps());
    }
}

#[test]
fn the_chapter_3_scenarios_are_the_theses() {
    // CONTROL.md 6.2: m_op 1.0, b_op 2.0, c_op 10.0; tau_op = 5 - 5 cos(4 pi t);
    // m_w 3.0, b_w 1.0, c_w 100.0; Ts 1 ms, RK4 step 0.1 ms; 2.0 s.
    for case in 1..=3 {
        for (mode, measurement) in [("m0", Measurement::Simultaneous), ("m1", Measurement::LeftLimit)] {
            let s = load_shipped(&format!("ch3_case{case}_{mode}"));
            let Operator::Impedance {
                mass,
                damping,
                stiffness,
            } = &s.operator
            else {
                panic!("{}: {:?}", s.name, s.operator)
            };
            assert_eq!(
                (&mass[..], &damping[..], &stiffness[..]),
                (&[1.0][..], &[2.0][..], &[10.0][..])
            );
            assert_eq!(
                s.input,
                Input::RaisedCosine {
                    amplitude: vec![5.0],
                    frequency: 2.0
                }
            );
            assert_eq!(
                s.environment,
                Environment::Impedance {
                    mass: vec![3.0],
                    damping: vec![1.0],
                    stiffness: vec![100.0]
                }
            );
            assert_eq!((s.duration, s.sampling, s.substeps), (2.0, 0.001, 10));
            assert_eq!(s.steps(), 2000);
            assert_eq!(s.measurement, measurement);
            assert_eq!(s.model_error, ModelError::NONE);
            assert_eq!(
                s.start,
                Start {
                    master: vec![0.0],
                    slave: vec![0.0]
                }
            );
        }
    }
}

#[test]
fn the_chapter_5_scenarios_are_the_theses() {
    for law in ["task", "isomorphic"] {
        for (variant, errors, measurement, sampling, substeps) in [
            ("exact_m0", false, Measurement::Simultaneous, 0.01, 10),
            ("exact_m1", false, Measurement::LeftLimit, 0.01, 10),
            ("error_m0", true, Measurement::Simultaneous, 0.01, 10),
            ("error_m1", true, Measurement::LeftLimit, 0.01, 10),
            ("error_m1_1ms", true, Measurement::LeftLimit, 0.001, 1),
        ] {
            let s = load_shipped(&format!("ch5_{law}_{variant}"));
            let Operator::Arm {
                robot,
                path,
                joint_damping,
                joint_stiffness,
                elbow,
            } = &s.operator
            else {
                panic!("{}: {:?}", s.name, s.operator)
            };
            assert_eq!(robot.name, "operator2");
            assert!(path.ends_with("scenarios/../operator2.yaml"), "{}", path.display());
            assert_eq!(
                (&joint_damping[..], &joint_stiffness[..], *elbow),
                (&[0.0, 0.0][..], &[1.0, 1.0][..], 1.0)
            );
            assert_eq!(
                s.input,
                Input::Step {
                    value: vec![-10.0, 1.0]
                }
            );
            assert_eq!(
                s.environment,
                Environment::Impedance {
                    mass: vec![10.0, 0.0],
                    damping: vec![50.0, 1.0],
                    stiffness: vec![1000.0, 0.0]
                }
            );
            assert_eq!((s.duration, s.sampling, s.substeps), (2.0, sampling, substeps));
            assert_eq!(s.measurement, measurement);
            let model = if errors {
                ModelError {
                    master: 1.1,
                    slave: 0.9,
                }
            } else {
                ModelError::NONE
            };
            assert_eq!(s.model_error, model, "{}", s.name);
            // The isomorphic arms start at (0, 90) deg; the task pair's robot
            // files measure their joints from the initial postures.
            let start = if law == "isomorphic" {
                vec![0.0, 90f64.to_radians()]
            } else {
                vec![0.0, 0.0]
            };
            assert_eq!(
                s.start,
                Start {
                    master: start.clone(),
                    slave: start
                }
            );
            assert!(matches!(
                (law, &s.pair.law),
                ("task", Law::Task(_)) | ("isomorphic", Law::Isomorphic(_))
            ));
        }
    }
}

#[test]
fn the_chapter_6_scenarios_are_the_analog_of_control_md() {
    for task in 1..=3 {
        for scheme in ["sps", "fr", "frs", "kappa_0", "kappa_0_5", "kappa_0_8"] {
            let s = load_shipped(&format!("ch6_task{task}_{scheme}"));
            let Operator::Impedance {
                mass,
                damping,
                stiffness,
            } = &s.operator
            else {
                panic!("{}: {:?}", s.name, s.operator)
            };
            assert_eq!(
                (&mass[..], &damping[..], &stiffness[..]),
                (&[1.0][..], &[20.0][..], &[200.0][..])
            );
            assert_eq!(
                s.input,
                Input::RaisedCosine {
                    amplitude: vec![5.0],
                    frequency: 1.0
                }
            );
            let environment = match task {
                1 => Environment::Free,
                2 => Environment::Wall {
                    position: vec![0.010],
                    stiffness: vec![2e4],
                    damping: vec![300.0],
                },
                _ => Environment::Impedance {
                    mass: vec![0.0],
                    damping: vec![5.0],
                    stiffness: vec![300.0],
                },
            };
            assert_eq!(s.environment, environment, "{}", s.name);
            assert_eq!((s.duration, s.sampling, s.substeps), (3.0, 0.00168, 8));
            assert_eq!(s.steps(), 1786);
            assert_eq!(s.measurement, Measurement::Filtered { cutoff_hz: 19.8 });
            // The arms: tip masses of 5.48 kg without friction.
            for arm in [&s.pair.master, &s.pair.slave] {
                assert_eq!(arm.name, "slider1_ch6");
                assert_eq!((arm.joints[0].link.mass, arm.joints[0].viscous), (5.48, 0.0));
            }
        }
    }
}

#[test]
fn the_six_dof_scenario_starts_with_the_tools_together_away_from_singularity() {
    let s = load_shipped("puma560_stanford_soft");
    assert_eq!(s.start.master.len(), 6);
    let deg = |v: &[f64]| -> Vec<f64> { v.iter().map(|x| x.to_radians()).collect() };
    assert_eq!(s.start.master, deg(&[0.0, 80.0, 15.0, 85.0, 50.0, 75.0]));
    // The Stanford arm's prismatic joint is in metres, within its stroke.
    assert_eq!(s.start.slave[2], 0.809399890);
    // The pair warns that q = 0 is singular; the scenario itself does not
    // (its start is within the limits and the mapped tools coincide there).
    let pair_file = s.pair.path.display().to_string();
    let singular: Vec<&symdyn::Diagnostic> = s
        .warnings
        .iter()
        .filter(|w| w.file == pair_file && w.message.contains("is singular at q = 0"))
        .collect();
    assert_eq!(singular.len(), 2, "{:#?}", s.warnings);
}

// ---------------------------------------------------------------------------
// Bad scenario files.

/// A temporary directory `DIR` with copies of robot files, pair files in
/// `DIR/pairs/` and scenario files written into `DIR/scenarios/` (so that
/// `../pairs/slider.yaml` names a pair there and `../operator2.yaml` a copy).
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("symdyn-scenarios-{}-{name}", std::process::id()));
        std::fs::create_dir_all(dir.join("pairs")).unwrap();
        std::fs::create_dir_all(dir.join("scenarios")).unwrap();
        let robots = workspace_root().join("robots");
        for robot in ["slider1", "planar2", "planar3", "operator2", "puma560", "stanford"] {
            std::fs::copy(robots.join(format!("{robot}.yaml")), dir.join(format!("{robot}.yaml"))).unwrap();
        }
        std::fs::copy(robots.join("pairs/puma560_stanford.yaml"), dir.join("pairs/puma.yaml")).unwrap();
        let slider = std::fs::read_to_string(robots.join("slider1.yaml")).unwrap();
        let task = "task: [x]                     # the tool components a task-space controller controls\n";
        assert!(slider.contains(task));
        std::fs::write(dir.join("slider1_notask.yaml"), slider.replace(task, "")).unwrap();
        std::fs::write(
            dir.join("bad.yaml"),
            "name: bad\nconvention: standard\njoints:\n  - { name: x, type: revolute, a: 0, alpha: 0, d: 0, theta: 0,\n      link: { mass: -1 } }\n",
        )
        .unwrap();
        let pairs = [
            (
                "slider.yaml",
                "name: p\nmaster: ../slider1.yaml\nslave: ../slider1.yaml\nlaw: ideal_iii\n\
                 gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
            ),
            (
                "servo.yaml",
                "name: p\nmaster: ../slider1.yaml\nslave: ../slider1.yaml\nlaw: force_reflecting_servo\n\
                 gains: { kp: 500, kv: 50, kf: 2.5 }\n",
            ),
            (
                "planar.yaml",
                "name: p\nmaster: ../planar2.yaml\nslave: ../planar2.yaml\nlaw: isomorphic_ideal_iii\n\
                 gains: { g1: [20, 20], g2: [100, 100], g_mf: [0, 0], g_sf: [0, 0] }\n",
            ),
            (
                "notask.yaml",
                "name: p\nmaster: ../slider1_notask.yaml\nslave: ../slider1_notask.yaml\n\
                 law: symmetric_position_servo\ngains: { kp: 500, kv: 50 }\n",
            ),
            (
                "bad_pair.yaml",
                "name: p\nmaster: ../slider1.yaml\nslave: ../slider1.yaml\nlaw: ideal_ii\ngains: {}\n",
            ),
        ];
        for (name, text) in pairs {
            std::fs::write(dir.join("pairs").join(name), text).unwrap();
        }
        TempDir(dir)
    }

    fn root(&self) -> String {
        self.0.display().to_string()
    }

    /// Writes `DIR/scenarios/name`; its path.
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join("scenarios").join(name);
        std::fs::write(&path, text).unwrap();
        path
    }
}

/// The headlines of the errors of the scenario file `text` (written as
/// `DIR/scenarios/bad.yaml`), and the directory.
fn errors(test: &str, text: &str) -> (Vec<String>, String) {
    let dir = TempDir::new(test);
    let path = dir.write("bad.yaml", text);
    match ScenarioSpec::from_yaml_file(&path) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            let all: Vec<String> = e.errors().iter().map(|d| d.headline()).collect();
            assert!(!all.is_empty(), "{e}");
            (all, dir.root())
        }
    }
}

/// Asserts the errors' headlines, `{dir}` standing for the directory.
fn assert_errors(test: &str, text: &str, expected: &[&str]) {
    let (got, dir) = errors(test, text);
    let expected: Vec<String> = expected.iter().map(|e| e.replace("{dir}", &dir)).collect();
    assert_eq!(got, expected, "\n{}", got.join("\n"));
}

/// Loads `text` (written as `DIR/scenarios/good.yaml`); panics with the
/// located message if it is invalid.
fn loads(test: &str, text: &str) -> (ScenarioSpec, String) {
    let dir = TempDir::new(test);
    let path = dir.write("good.yaml", text);
    let s = ScenarioSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"));
    (s, dir.root())
}

/// The headlines of the warnings of `text` that are the scenario's own.
fn own_warnings(test: &str, text: &str) -> Vec<String> {
    let (s, dir) = loads(test, text);
    let file = format!("{dir}/scenarios/good.yaml");
    s.warnings
        .iter()
        .filter(|w| w.file == file)
        .map(|w| w.headline().replace(&dir, "{dir}"))
        .collect()
}

/// A valid 1-DOF scenario (chapter 3's case 1); tests replace one line.
const GOOD: &str = "\
pair: ../pairs/slider.yaml
operator: { mass: 1.0, damping: 2.0, stiffness: 10.0 }
input: { kind: raised_cosine, amplitude: 5, frequency: 2 }
environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }
duration: 2.0
sampling: 0.001
substeps: 10
measurement: left_limit
";

fn with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from}");
    GOOD.replacen(from, to, 1)
}

/// A valid 2-DOF scenario with an operator arm (chapter 5's isomorphic law).
const PLANAR: &str = "\
pair: ../pairs/planar.yaml
operator:
  robot: ../operator2.yaml
  joint_damping: [0, 0]
  joint_stiffness: [1, 1]
  elbow: 1
input: { kind: step, value: [-10, 1] }
environment: { mass: [10, 0], damping: [50, 1], stiffness: [1000, 0] }
duration: 2.0
sampling: 0.01
substeps: 10
measurement: simultaneous
model_error: { master: 1.1, slave: 0.9 }
start: { master: [0, 90], slave: [0, 90] }
";

fn planar_with(from: &str, to: &str) -> String {
    assert!(PLANAR.contains(from), "{from}");
    PLANAR.replacen(from, to, 1)
}

#[test]
fn the_good_files_load_with_their_values() {
    let (s, dir) = loads("good", GOOD);
    assert_eq!(s.name, "good");
    assert_eq!(s.description, "");
    assert_eq!(
        s.files,
        [
            PathBuf::from(format!("{dir}/scenarios/good.yaml")),
            PathBuf::from(format!("{dir}/scenarios/../pairs/slider.yaml")),
            PathBuf::from(format!("{dir}/scenarios/../pairs/../slider1.yaml")),
        ]
    );
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    assert_eq!(s.measurement, Measurement::LeftLimit);
    assert_eq!((s.duration, s.sampling, s.substeps, s.steps()), (2.0, 0.001, 10, 2000));

    let (s, dir) = loads("planar", PLANAR);
    let Operator::Arm {
        robot,
        path,
        joint_damping,
        joint_stiffness,
        elbow,
    } = &s.operator
    else {
        panic!("{:?}", s.operator)
    };
    assert_eq!(robot.name, "operator2");
    let operator = PathBuf::from(format!("{dir}/scenarios/../operator2.yaml"));
    assert_eq!(path, &operator);
    assert_eq!(
        (&joint_damping[..], &joint_stiffness[..], *elbow),
        (&[0.0, 0.0][..], &[1.0, 1.0][..], 1.0)
    );
    assert_eq!(s.files.last(), Some(&operator));
    assert_eq!(s.files.len(), 4, "{:?}", s.files);
    assert_eq!(
        s.input,
        Input::Step {
            value: vec![-10.0, 1.0]
        }
    );
    assert_eq!(s.measurement, Measurement::Simultaneous);
    assert_eq!(
        s.model_error,
        ModelError {
            master: 1.1,
            slave: 0.9
        }
    );
    assert_eq!(s.start.master, [0.0, 90f64.to_radians()]);
    assert_eq!(s.start.slave, s.start.master);
}

#[test]
fn defaults_and_optional_forms() {
    // Without environment, substeps, measurement, model_error and start.
    let minimal = "pair: ../pairs/slider.yaml\noperator: { mass: 1, damping: 2, stiffness: 10 }\n\
                   input: { kind: step, value: 1 }\nduration: 1\nsampling: 0.01\n";
    let (s, _) = loads("minimal", minimal);
    assert_eq!(s.environment, Environment::Free);
    assert_eq!(s.substeps, 1);
    assert_eq!(s.measurement, Measurement::LeftLimit);
    assert_eq!(s.model_error, ModelError::NONE);
    assert_eq!(
        s.start,
        Start {
            master: vec![0.0],
            slave: vec![0.0]
        }
    );
    assert_eq!(s.input, Input::Step { value: vec![1.0] });
    // An environment's entries default to zeros; `kind: impedance` may be written.
    let (s, _) = loads(
        "environment-defaults",
        &with(
            "environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }",
            "environment: { kind: impedance, stiffness: 100 }",
        ),
    );
    assert_eq!(
        s.environment,
        Environment::Impedance {
            mass: vec![0.0],
            damping: vec![0.0],
            stiffness: vec![100.0]
        }
    );
    // A wall's damping defaults to zeros.
    let (s, _) = loads(
        "wall",
        &with(
            "environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }",
            "environment: { kind: wall, position: -0.01, stiffness: 2e4 }",
        ),
    );
    assert_eq!(
        s.environment,
        Environment::Wall {
            position: vec![-0.01],
            stiffness: vec![2e4],
            damping: vec![0.0]
        }
    );
    // Every measurement as a mapping.
    for (written, measurement) in [
        ("{ kind: simultaneous }", Measurement::Simultaneous),
        ("{ kind: left_limit }", Measurement::LeftLimit),
        (
            "{ kind: filtered, cutoff_hz: 19.8 }",
            Measurement::Filtered { cutoff_hz: 19.8 },
        ),
    ] {
        let (s, _) = loads(
            "measurement",
            &with("measurement: left_limit", &format!("measurement: {written}")),
        );
        assert_eq!(s.measurement, measurement);
    }
    // An operator arm's joint lists default to zeros, its elbow to +1; start
    // values of revolute joints in the file's angle unit.
    let (s, _) = loads(
        "arm-defaults",
        &planar_with("  joint_damping: [0, 0]\n  joint_stiffness: [1, 1]\n  elbow: 1\n", "").replace(
            "start: { master: [0, 90], slave: [0, 90] }",
            "angle_unit: rad\nstart: { master: [0, 1.5], slave: [0, 1.5] }",
        ),
    );
    let Operator::Arm {
        joint_damping,
        joint_stiffness,
        elbow,
        ..
    } = &s.operator
    else {
        panic!("{:?}", s.operator)
    };
    assert_eq!(
        (&joint_damping[..], &joint_stiffness[..], *elbow),
        (&[0.0, 0.0][..], &[0.0, 0.0][..], 1.0)
    );
    assert_eq!(s.start.master, [0.0, 1.5]);
    // A prismatic joint's start is in m, whatever the angle unit (a number
    // where the arm has one joint).
    let (s, _) = loads(
        "prismatic",
        &format!("{GOOD}start: {{ slave: [0.25], master: 0.25 }}\n"),
    );
    assert_eq!(s.start.master, [0.25]);
    assert_eq!(s.start.slave, [0.25]);
    // The elbow may be -1; model_error entries default to 1.
    let (s, _) = loads(
        "elbow",
        &planar_with("  elbow: 1\n", "  elbow: -1\n").replace(
            "model_error: { master: 1.1, slave: 0.9 }",
            "model_error: { slave: 0.9 }",
        ),
    );
    assert!(matches!(s.operator, Operator::Arm { elbow, .. } if elbow == -1.0));
    assert_eq!(
        s.model_error,
        ModelError {
            master: 1.0,
            slave: 0.9
        }
    );
}

#[test]
fn missing_pair_file() {
    assert_errors(
        "missing-pair",
        &with("pair: ../pairs/slider.yaml", "pair: ../pairs/nosuch.yaml"),
        &[
            "{dir}/scenarios/bad.yaml:1:7: error: pair: cannot read the pair file \"../pairs/nosuch.yaml\" \
           ({dir}/scenarios/../pairs/nosuch.yaml): No such file or directory (os error 2); expected the master-slave \
           pair file: a path relative to this file",
        ],
    );
    assert_errors(
        "no-pair",
        &with("pair: ../pairs/slider.yaml\n", ""),
        &[
            "{dir}/scenarios/bad.yaml:1:1: error: pair: missing field `pair` in the document; expected the master-slave \
           pair file: a path relative to this file",
        ],
    );
    let err = ScenarioSpec::from_yaml_file("no/such/scenario.yaml").unwrap_err();
    assert!(matches!(err, ScenarioError::Io { .. }));
    assert!(
        err.to_string()
            .starts_with("no/such/scenario.yaml: cannot read the file: "),
        "{err}"
    );
}

#[test]
fn invalid_pair_is_reported_at_the_line_naming_it_then_with_its_own_errors() {
    let text = with("pair: ../pairs/slider.yaml", "pair: ../pairs/bad_pair.yaml");
    let (got, dir) = errors("invalid-pair", &text);
    assert_eq!(
        got,
        [
            format!(
                "{dir}/scenarios/bad.yaml:1:7: error: pair: the pair file \"../pairs/bad_pair.yaml\" is invalid (1 \
                 error below); expected the master-slave pair file, a valid pair"
            ),
            format!(
                "{dir}/scenarios/../pairs/bad_pair.yaml:4:6: error: law: unknown value \"ideal_ii\"; expected one of \
                 general_1dof, symmetric_position_servo, force_reflection, force_reflecting_servo, ideal_iii, \
                 intervenient, kappa, isomorphic_ideal_iii, isomorphic_virtual"
            ),
        ]
    );
    // The whole message: each with its snippet, then the count.
    let d = TempDir::new("invalid-pair-text");
    let err = ScenarioSpec::from_yaml_file(d.write("bad.yaml", &text)).unwrap_err();
    let shown = err.to_string();
    assert!(
        shown.contains("1 | pair: ../pairs/bad_pair.yaml\n  |       ^^^^^^^^^^^^^^^^^^^^^^\n"),
        "{shown}"
    );
    assert!(
        shown.ends_with("scenarios/bad.yaml: 2 errors in the scenario"),
        "{shown}"
    );
    // Its other problems are reported too.
    assert_errors(
        "invalid-pair-and-more",
        &text.replace("duration: 2.0", "duration: -2.0"),
        &[
            "{dir}/scenarios/bad.yaml:1:7: error: pair: the pair file \"../pairs/bad_pair.yaml\" is invalid (1 \
             error below); expected the master-slave pair file, a valid pair",
            "{dir}/scenarios/../pairs/bad_pair.yaml:4:6: error: law: unknown value \"ideal_ii\"; expected one of \
             general_1dof, symmetric_position_servo, force_reflection, force_reflecting_servo, ideal_iii, \
             intervenient, kappa, isomorphic_ideal_iii, isomorphic_virtual",
            "{dir}/scenarios/bad.yaml:5:11: error: duration: -2 is not positive; expected the simulated time (s): a \
             number > 0",
        ],
    );
}

#[test]
fn a_pairs_warnings_are_the_scenarios_at_the_line_naming_it() {
    // The PUMA 560 / Stanford pair: the pair's singular zero posture (at its
    // master and slave lines, each followed by that robot file's inertia
    // warnings), all placed at the scenario's `pair` line, before its error.
    let text = "\
description: six DOF
pair: ../pairs/puma.yaml
operator: { mass: [1, 1, 1, 0, 0, 0], damping: [1, 1, 1, 1, 1, 1], stiffness: [0, 0, 0, 0, 0, 0] }
input: { kind: stepp, value: [1, 0, 0, 0, 0, 0] }
duration: 1
sampling: 0.001
";
    let dir = TempDir::new("pair-warnings");
    let err = ScenarioSpec::from_yaml_file(dir.write("bad.yaml", text)).unwrap_err();
    let ScenarioError::Invalid { diagnostics, .. } = &err else {
        panic!("{err}")
    };
    let places: Vec<String> = diagnostics
        .iter()
        .map(|d| format!("{}:{}: {:?}", d.file.rsplit('/').next().unwrap(), d.line, d.severity))
        .collect();
    assert_eq!(
        places,
        [
            "puma.yaml:22: Warning",
            "puma560.yaml:45: Warning",
            "puma560.yaml:69: Warning",
            "puma.yaml:23: Warning",
            "stanford.yaml:85: Warning",
            "bad.yaml:4: Error",
        ],
        "{err}"
    );
    assert!(
        err.to_string().ends_with("scenarios/bad.yaml: 1 error in the scenario"),
        "{err}"
    );
}

#[test]
fn empty_file_and_syntax_error() {
    assert_errors(
        "empty",
        "",
        &[
            "{dir}/scenarios/bad.yaml:1:1: error: the file is empty; expected a scenario (a mapping with pair, operator, \
           input, duration, sampling, ...)",
        ],
    );
    assert_errors(
        "syntax",
        &with("measurement: left_limit\n", "measurement: [left_limit\n"),
        &["{dir}/scenarios/bad.yaml:8:14: error: YAML syntax error: unclosed bracket '['"],
    );
}

#[test]
fn unknown_keys() {
    assert_errors(
        "unknown-top",
        &with("substeps: 10", "substep: 10"),
        &[
            "{dir}/scenarios/bad.yaml:7:1: error: substep: unknown field `substep` (did you mean `substeps`?); accepted \
           fields here: pair, description, angle_unit, operator, input, environment, duration, sampling, substeps, \
           measurement, model_error, start",
        ],
    );
    assert_errors(
        "unknown-operator",
        &with("stiffness: 10.0 }", "stifness: 10.0 }"),
        &[
            "{dir}/scenarios/bad.yaml:2:11: error: operator.stiffness: missing field `stiffness` in `operator`; \
             expected the operator's stiffness c_op (N/m; N m/rad on a rotation), >= 0: a number",
            "{dir}/scenarios/bad.yaml:2:38: error: operator.stifness: unknown field `stifness` (did you mean \
             `stiffness`?); accepted fields here: mass, damping, stiffness, robot, joint_damping, joint_stiffness, \
             elbow",
        ],
    );
    assert_errors(
        "unknown-environment",
        &with("stiffness: [100.0] }", "stiffness: [100.0], spring: [1] }"),
        &[
            "{dir}/scenarios/bad.yaml:4:65: error: environment.spring: unknown field `spring`; accepted fields here: \
           kind, mass, damping, stiffness, position",
        ],
    );
    assert_errors(
        "unknown-start",
        &format!("{GOOD}start: {{ master: [0], slaves: [0] }}\n"),
        &[
            "{dir}/scenarios/bad.yaml:9:23: error: start.slaves: unknown field `slaves` (did you mean `slave`?); accepted \
           fields here: master, slave",
        ],
    );
    assert_errors(
        "unknown-model-error",
        &format!("{GOOD}model_error: {{ operator: 1.1 }}\n"),
        &[
            "{dir}/scenarios/bad.yaml:9:16: error: model_error.operator: unknown field `operator`; accepted fields here: \
           master, slave",
        ],
    );
}

#[test]
fn missing_required_fields() {
    let none = "description: nothing else\n";
    assert_errors(
        "missing",
        none,
        &[
            "{dir}/scenarios/bad.yaml:1:1: error: pair: missing field `pair` in the document; expected the \
             master-slave pair file: a path relative to this file",
            "{dir}/scenarios/bad.yaml:1:1: error: operator: missing field `operator` in the document; expected who \
             holds the master's tip: an impedance { mass, damping, stiffness } (one entry per task component each) or \
             an arm { robot, joint_damping, joint_stiffness, elbow }",
            "{dir}/scenarios/bad.yaml:1:1: error: input: missing field `input` in the document; expected the \
             operator's input: { kind: raised_cosine, amplitude, frequency } or { kind: step, value }",
            "{dir}/scenarios/bad.yaml:1:1: error: duration: missing field `duration` in the document; expected the \
             simulated time (s): a number > 0",
            "{dir}/scenarios/bad.yaml:1:1: error: sampling: missing field `sampling` in the document; expected the \
             control period Ts (s), at most the duration: a number > 0",
        ],
    );
    assert_errors(
        "missing-kind",
        &with(
            "{ kind: raised_cosine, amplitude: 5, frequency: 2 }",
            "{ amplitude: 5, frequency: 2 }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:3:8: error: input.kind: missing field `kind` in `input`; expected raised_cosine or \
           step",
        ],
    );
    assert_errors(
        "missing-amplitude",
        &with("amplitude: 5, ", ""),
        &[
            "{dir}/scenarios/bad.yaml:3:8: error: input.amplitude: missing field `amplitude` in `input`; expected A of \
           tau_op = A (1 - cos(2 pi f t)) (N; N m on a rotation): a number",
        ],
    );
    assert_errors(
        "missing-wall-position",
        &with(
            "environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }",
            "environment: { kind: wall, stiffness: [100.0] }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:4:14: error: environment.position: missing field `position` in `environment`; \
           expected where the wall is, relative to the slave tip's initial position (m; rad on a rotation), its sign \
           the side: a number",
        ],
    );
}

#[test]
fn wrong_list_lengths() {
    assert_errors(
        "length-one",
        &with("mass: [3.0]", "mass: [3.0, 1.0]"),
        &["{dir}/scenarios/bad.yaml:4:22: error: environment.mass: expected a number, found 2 items"],
    );
    assert_errors(
        "length-two",
        &planar_with("stiffness: [1000, 0] }", "stiffness: [1000, 0, 0] }"),
        &[
            "{dir}/scenarios/bad.yaml:8:60: error: environment.stiffness: expected a list of 2 numbers (one per task \
           component: x, y), found 3 items",
        ],
    );
    // No broadcasting: a single number for a task of two components.
    assert_errors(
        "number-for-two",
        &planar_with("value: [-10, 1]", "value: -10"),
        &[
            "{dir}/scenarios/bad.yaml:7:29: error: input.value: expected a list of 2 numbers (one per task component: x, \
           y), found the number -10",
        ],
    );
    assert_errors(
        "operator-joints",
        &planar_with("joint_stiffness: [1, 1]", "joint_stiffness: [1]"),
        &[
            "{dir}/scenarios/bad.yaml:5:20: error: operator.joint_stiffness: expected a list of 2 numbers (one per \
           joint: shoulder, elbow), found 1 item",
        ],
    );
    assert_errors(
        "start-length",
        &planar_with(
            "start: { master: [0, 90], slave: [0, 90] }",
            "start: { master: [0], slave: [0, 90, 0] }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:14:18: error: start.master: expected a list of 2 numbers (one per joint: j1, \
             j2), found 1 item",
            "{dir}/scenarios/bad.yaml:14:30: error: start.slave: expected a list of 2 numbers (one per joint: j1, \
             j2), found 3 items",
        ],
    );
    assert_errors(
        "start-item",
        &planar_with("slave: [0, 90]", "slave: [0, up]"),
        &["{dir}/scenarios/bad.yaml:14:38: error: start.slave[1]: expected a number, found the string \"up\""],
    );
}

#[test]
fn negative_and_non_finite_values() {
    assert_errors(
        "negative-mass",
        &with("mass: 1.0", "mass: -1"),
        &[
            "{dir}/scenarios/bad.yaml:2:19: error: operator.mass: -1 is negative; expected the operator's mass m_op \
           (kg; kg m^2 on a rotation) >= 0",
        ],
    );
    assert_errors(
        "negative-entry",
        &planar_with("damping: [50, 1]", "damping: [50, -1]"),
        &[
            "{dir}/scenarios/bad.yaml:8:45: error: environment.damping[1]: -1 is negative; expected the object's \
           damping b_w (N s/m; N m s/rad on a rotation) >= 0",
        ],
    );
    assert_errors(
        "negative-joint",
        &planar_with("joint_damping: [0, 0]", "joint_damping: [-0.5, 0]"),
        &[
            "{dir}/scenarios/bad.yaml:4:19: error: operator.joint_damping[0]: -0.5 is negative; expected the \
           operator's joint damper B_op (N m s/rad; N s/m on a prismatic joint) >= 0",
        ],
    );
    assert_errors(
        "negative-wall",
        &with(
            "environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }",
            "environment: { kind: wall, position: 0.01, stiffness: -2e4 }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:4:55: error: environment.stiffness: -20000 is negative; expected the wall's \
           stiffness k (N/m; N m/rad on a rotation) >= 0",
        ],
    );
    assert_errors(
        "infinite",
        &with("duration: 2.0", "duration: .inf"),
        &["{dir}/scenarios/bad.yaml:5:11: error: duration: expected a finite number, found inf"],
    );
    assert_errors(
        "nan-amplitude",
        &with("amplitude: 5,", "amplitude: .nan,"),
        &["{dir}/scenarios/bad.yaml:3:42: error: input.amplitude: expected a finite number, found NaN"],
    );
    assert_errors(
        "model-error",
        &planar_with("master: 1.1,", "master: 0,"),
        &[
            "{dir}/scenarios/bad.yaml:13:24: error: model_error.master: 0 is not positive; expected the factor on the \
           master model's masses and inertias: a number > 0",
        ],
    );
    assert_errors(
        "frequency",
        &with("frequency: 2 }", "frequency: 0 }"),
        &[
            "{dir}/scenarios/bad.yaml:3:56: error: input.frequency: 0 is not positive; expected f of tau_op = A (1 - \
           cos(2 pi f t)) (Hz): a number > 0",
        ],
    );
}

#[test]
fn measurement_models() {
    assert_errors(
        "bad-measurement",
        &with("measurement: left_limit", "measurement: left"),
        &[
            "{dir}/scenarios/bad.yaml:8:14: error: measurement: unknown value \"left\"; expected simultaneous, \
           left_limit or { kind: filtered, cutoff_hz: F } (F > 0, Hz)",
        ],
    );
    assert_errors(
        "measurement-number",
        &with("measurement: left_limit", "measurement: 1"),
        &[
            "{dir}/scenarios/bad.yaml:8:14: error: measurement: expected simultaneous, left_limit or { kind: filtered, \
           cutoff_hz: F } (F > 0, Hz), found the number 1",
        ],
    );
    assert_errors(
        "filtered-without-cutoff",
        &with("measurement: left_limit", "measurement: filtered"),
        &[
            "{dir}/scenarios/bad.yaml:8:14: error: measurement: measurement `filtered` needs its cut-off; expected { \
           kind: filtered, cutoff_hz: F } (F > 0, Hz)",
        ],
    );
    assert_errors(
        "filtered-mapping-without-cutoff",
        &with("measurement: left_limit", "measurement: { kind: filtered }"),
        &[
            "{dir}/scenarios/bad.yaml:8:14: error: measurement.cutoff_hz: missing field `cutoff_hz` in `measurement`; \
           expected the cut-off f_c of the first-order low-pass (Hz): a number > 0",
        ],
    );
    assert_errors(
        "cutoff-zero",
        &with(
            "measurement: left_limit",
            "measurement: { kind: filtered, cutoff_hz: 0 }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:8:43: error: measurement.cutoff_hz: 0 is not positive; expected the cut-off f_c \
           of the first-order low-pass (Hz): a number > 0",
        ],
    );
    assert_errors(
        "cutoff-for-left-limit",
        &with(
            "measurement: left_limit",
            "measurement: { kind: left_limit, cutoff_hz: 19.8 }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:8:34: error: measurement.cutoff_hz: measurement `left_limit` takes no \
           `cutoff_hz`; its fields are kind",
        ],
    );
    assert_errors(
        "measurement-kind",
        &with("measurement: left_limit", "measurement: { kind: M2 }"),
        &[
            "{dir}/scenarios/bad.yaml:8:22: error: measurement.kind: unknown value \"M2\"; expected one of simultaneous, \
           left_limit, filtered",
        ],
    );
}

#[test]
fn timing() {
    assert_errors(
        "sampling-longer",
        &with("sampling: 0.001", "sampling: 3"),
        &[
            "{dir}/scenarios/bad.yaml:6:11: error: sampling: a control period of 3 s is longer than the duration, 2 s; \
           expected 0 < sampling <= duration",
        ],
    );
    assert_errors(
        "too-many-steps",
        &with("sampling: 0.001", "sampling: 1e-7"),
        &[
            "{dir}/scenarios/bad.yaml:6:11: error: sampling: duration / sampling = 2 / 0.0000001 gives 2e7 control \
           samples, more than the 10000000 a simulation runs; expected a sampling of at least duration / 10000000 = \
           2e-7 s",
        ],
    );
    assert_errors(
        "sampling-zero",
        &with("sampling: 0.001", "sampling: 0"),
        &[
            "{dir}/scenarios/bad.yaml:6:11: error: sampling: 0 is not positive; expected the control period Ts (s), at \
           most the duration: a number > 0",
        ],
    );
    for (written, shown) in [("0", "0"), ("2.5", "2.5"), ("20000", "20000")] {
        assert_errors(
            "substeps",
            &with("substeps: 10", &format!("substeps: {written}")),
            &[&format!(
                "{{dir}}/scenarios/bad.yaml:7:11: error: substeps: {shown} RK4 steps per control period; expected an \
                 integer from 1 to 10000 (the RK4 step is sampling / substeps)"
            )],
        );
    }
    // The limits themselves are accepted.
    let (s, _) = loads(
        "limits",
        &with("duration: 2.0", "duration: 10")
            .replace("substeps: 10", "substeps: 10000")
            .replace("sampling: 0.001", "sampling: 1e-6"),
    );
    assert_eq!((s.steps(), s.substeps), (10_000_000, 10_000));
}

#[test]
fn operator_forms() {
    assert_errors(
        "arm-joints",
        &planar_with("robot: ../operator2.yaml", "robot: ../planar3.yaml"),
        &[
            "{dir}/scenarios/bad.yaml:3:10: error: operator.robot: the operator's arm (\"../planar3.yaml\") has 3 \
           joints, but the pair's task, [x, y], has 2 components; expected an arm of 2 joints (its tip follows the \
           master's on the task components and its joints come from its inverse kinematics, which needs a square \
           task Jacobian)",
        ],
    );
    assert_errors(
        "arm-missing",
        &planar_with("robot: ../operator2.yaml", "robot: ../nosuch.yaml"),
        &[
            "{dir}/scenarios/bad.yaml:3:10: error: operator.robot: cannot read the robot file \"../nosuch.yaml\" \
           ({dir}/scenarios/../nosuch.yaml): No such file or directory (os error 2); expected the operator's robot \
           file: a path relative to this file",
        ],
    );
    assert_errors(
        "arm-invalid",
        &planar_with("robot: ../operator2.yaml", "robot: ../bad.yaml"),
        &[
            "{dir}/scenarios/bad.yaml:3:10: error: operator.robot: the robot file \"../bad.yaml\" is invalid (1 error \
             below); expected the operator's robot file, a valid robot description",
            "{dir}/scenarios/../bad.yaml:5:21: error: joints[0].link.mass: negative mass -1; expected a mass >= 0 (kg)",
        ],
    );
    assert_errors(
        "arm-and-impedance",
        &planar_with("  elbow: 1\n", "  elbow: 1\n  mass: [1, 1]\n"),
        &[
            "{dir}/scenarios/bad.yaml:7:3: error: operator.mass: an arm operator (one with `robot`) takes no `mass`; its \
           fields are robot, joint_damping, joint_stiffness, elbow",
        ],
    );
    assert_errors(
        "impedance-and-elbow",
        &with("stiffness: 10.0 }", "stiffness: 10.0, elbow: 1 }"),
        &[
            "{dir}/scenarios/bad.yaml:2:55: error: operator.elbow: an impedance operator (one without `robot`) takes no \
           `elbow`; its fields are mass, damping, stiffness",
        ],
    );
    assert_errors(
        "elbow",
        &planar_with("elbow: 1", "elbow: 0.5"),
        &[
            "{dir}/scenarios/bad.yaml:6:10: error: operator.elbow: 0.5 is not an elbow sign; expected 1 or -1 (the sign \
           of sin q_2 of the initial posture, the branch of the inverse kinematics)",
        ],
    );
    assert_errors(
        "operator-not-a-mapping",
        &with(
            "operator: { mass: 1.0, damping: 2.0, stiffness: 10.0 }",
            "operator: human",
        ),
        &[
            "{dir}/scenarios/bad.yaml:2:11: error: operator: expected a mapping with the fields mass, damping, \
           stiffness, robot, joint_damping, joint_stiffness, elbow, found the string \"human\"",
        ],
    );
}

#[test]
fn input_and_environment_forms() {
    assert_errors(
        "input-kind",
        &with("kind: raised_cosine", "kind: sine"),
        &[
            "{dir}/scenarios/bad.yaml:3:16: error: input.kind: unknown value \"sine\"; expected one of raised_cosine, \
           step",
        ],
    );
    assert_errors(
        "step-with-amplitude",
        &planar_with(
            "{ kind: step, value: [-10, 1] }",
            "{ kind: step, value: [-10, 1], amplitude: 5 }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:7:39: error: input.amplitude: input kind `step` takes no `amplitude`; its fields \
           are kind, value",
        ],
    );
    assert_errors(
        "raised-cosine-with-value",
        &with("frequency: 2 }", "frequency: 2, value: 1 }"),
        &[
            "{dir}/scenarios/bad.yaml:3:59: error: input.value: input kind `raised_cosine` takes no `value`; its fields \
           are kind, amplitude, frequency",
        ],
    );
    assert_errors(
        "environment-kind",
        &with("{ mass: [3.0],", "{ kind: sponge, mass: [3.0],"),
        &[
            "{dir}/scenarios/bad.yaml:4:22: error: environment.kind: unknown value \"sponge\"; expected one of \
           impedance, wall",
        ],
    );
    assert_errors(
        "wall-with-mass",
        &with("{ mass: [3.0],", "{ kind: wall, position: 0.01, mass: [3.0],"),
        &[
            "{dir}/scenarios/bad.yaml:4:44: error: environment.mass: environment kind `wall` takes no `mass`; its fields \
           are kind, position, stiffness, damping",
        ],
    );
    assert_errors(
        "impedance-with-position",
        &with("{ mass: [3.0],", "{ position: [0.01], mass: [3.0],"),
        &[
            "{dir}/scenarios/bad.yaml:4:16: error: environment.position: an impedance environment takes no `position`; \
           its fields are kind, mass, damping, stiffness",
        ],
    );
    assert_errors(
        "wall-at-zero",
        &with(
            "environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }",
            "environment: { kind: wall, position: [0], stiffness: [2e4] }",
        ),
        &[
            "{dir}/scenarios/bad.yaml:4:39: error: environment.position[0]: a wall at 0 has no side; expected a position \
           != 0 where the wall has a stiffness or damping (its sign says which side of the slave tip's initial \
           position the wall is on), or stiffness and damping 0 for a free component",
        ],
    );
}

#[test]
fn a_one_dof_law_needs_a_task_of_one_component() {
    assert_errors(
        "no-task",
        &with("pair: ../pairs/slider.yaml", "pair: ../pairs/notask.yaml"),
        &[
            "{dir}/scenarios/bad.yaml:1:7: error: pair: the 1-DOF law `symmetric_position_servo` of this pair moves one \
           task component (x = q), but the pair's task is [x, y, z, rx, ry, rz] (the master's robot file gives no \
           task, so all six); expected a master whose robot file writes a task of one component, e.g. `task: [x]`",
        ],
    );
}

#[test]
fn a_start_outside_the_limits_or_with_the_arms_apart_is_a_warning() {
    // The Stanford arm's prismatic joint at 0 m, below its stroke [0.3048, 1.27] m.
    let six = "\
pair: ../pairs/puma.yaml
operator: { mass: [1, 1, 1, 0, 0, 0], damping: [1, 1, 1, 1, 1, 1], stiffness: [0, 0, 0, 0, 0, 0] }
input: { kind: step, value: [1, 0, 0, 0, 0, 0] }
duration: 1
sampling: 0.001
start: { slave: [0, 0, 0, 0, 0, 0], master: [0, 0, 0, 0, 0, 0] }
";
    assert_eq!(
        own_warnings("limits", six),
        [
            "{dir}/scenarios/good.yaml:6:24: warning: start.slave[2]: 0 is outside the limits [0.3048, 1.27] (m) of \
             joint `j3` of the slave; the simulation does not enforce limits, but the arm cannot start there",
        ]
    );
    // A 1-DOF task-space law (ideal_iii on sliders): the tools apart.
    assert_eq!(
        own_warnings("apart-task", &format!("{GOOD}start: {{ master: [0.1] }}\n")),
        [
            "{dir}/scenarios/good.yaml:9:8: warning: start: the master's tool and the slave's, mapped into the master's \
          space (the pair's tools correspond at q = 0), are 1e-1 apart (largest task component of the position and \
          orientation error (7.10), m or rad) at the start: the simulation starts with that error instead of at rest \
          with the tips together; expected a start where the error is 0 (within 1e-6)"
        ]
    );
    // A 1-DOF law (the force-reflecting servo): x_m - zeta_p x_s.
    assert_eq!(
        own_warnings(
            "apart-one-dof",
            &format!(
                "{}start: {{ master: [0.5], slave: [0.25] }}\n",
                with("pair: ../pairs/slider.yaml", "pair: ../pairs/servo.yaml")
            )
        ),
        [
            "{dir}/scenarios/good.yaml:9:8: warning: start: the 1-DOF law's error x_m - zeta_p x_s is 2.5e-1 at the start \
          (x_m = 0.5, x_s = 0.25, zeta_p = 1): the simulation starts with that error instead of at rest with the tips \
          together; expected a start where the error is 0 (within 1e-6)"
        ]
    );
    // An isomorphic law: the joint vectors.
    assert_eq!(
        own_warnings("apart-isomorphic", &planar_with("slave: [0, 90]", "slave: [0, 89]")),
        [format!(
            "{{dir}}/scenarios/good.yaml:14:8: warning: start: the joint-space law's error q_m - q_s is {:e} (largest \
             entry, rad or m) at the start: the simulation starts with that error instead of at rest with the tips \
             together; expected a start where the error is 0 (within 1e-6)",
            (90f64.to_radians() - 89f64.to_radians()).abs()
        )]
    );
    // Together: no warning.
    assert!(own_warnings("together", PLANAR).is_empty());
}

#[test]
fn every_error_in_a_file_is_reported_in_document_order() {
    let text = "\
pair: ../pairs/planar.yaml
operator:
  robot: ../operator2.yaml
  joint_damping: [0, -1]
  elbow: 2
input: { kind: step, value: [1] }
environment: { kind: wall, position: [0.1, 0], stiffness: [1, 1] }
duration: 0
sampling: 0.01
substeps: 0
measurement: filtered
model_error: { master: -1 }
start: { master: [0], slave: [0, 0] }
";
    let (got, _) = errors("many", text);
    let places: Vec<String> = got
        .iter()
        .map(|h| {
            let rest = h.split("/scenarios/bad.yaml:").nth(1).unwrap();
            let mut parts = rest.splitn(5, ':');
            let (line, column) = (parts.next().unwrap(), parts.next().unwrap());
            let field = parts.nth(1).unwrap().trim();
            format!("{line}:{column} {field}")
        })
        .collect();
    assert_eq!(
        places,
        [
            "4:22 operator.joint_damping[1]",
            "5:10 operator.elbow",
            "6:29 input.value",
            "7:44 environment.position[1]",
            "8:11 duration",
            "10:11 substeps",
            "11:14 measurement",
            "12:24 model_error.master",
            "13:18 start.master",
        ],
        "{got:#?}"
    );
}
