//! Pair files, their located errors, and `symdyn control`.
//!
//! - every shipped pair in robots/pairs/ loads, and its numbers are the
//!   thesis's (the conventional schemes against the analysis module's gain
//!   settings, the 16-gain file against the intervenient law it was read off);
//! - one test per kind of bad pair file, each asserting the whole headline of
//!   every message (file, line, column, field, what is wrong and what is
//!   accepted), the files written into a temporary directory beside copies of
//!   robot files;
//! - `symdyn control` through the binary equals `bilateral::control` called
//!   directly, and reports a bad states file at its place.

use std::path::PathBuf;

use symdyn::analysis::{Arms, ConventionalScheme, GeneralLaw, IntervenientParams};
use symdyn::control::bilateral::{self, Law, OneDofLaw, Signals, SpecialCase};
use symdyn::{PairError, PairSpec, Severity};

use super::helpers::{Rng, assert_close, random_state, workspace_root};

/// Every pair file shipped in robots/pairs/, sorted.
fn shipped() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(workspace_root().join("robots/pairs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
}

fn load_shipped(name: &str) -> PairSpec {
    let path = workspace_root().join(format!("robots/pairs/{name}.yaml"));
    PairSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Random signals of an arm of `robot` (the wrench random too).
fn random_signals(rng: &mut Rng, robot: &symdyn::Robot) -> Signals<f64> {
    let (q, qd, qdd) = random_state(rng, robot);
    let w = rng.vec(6, -10.0, 10.0);
    Signals {
        q,
        qd,
        qdd,
        wrench: std::array::from_fn(|k| w[k]),
    }
}

#[test]
fn every_shipped_pair_loads() {
    let names: Vec<String> = shipped()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "ch6_force_reflecting_servo",
            "ch6_force_reflection",
            "ch6_kappa_0",
            "ch6_kappa_0_5",
            "ch6_kappa_0_8",
            "ch6_position_servo",
            "planar2_intervenient_no_acceleration",
            "planar2_isomorphic",
            "planar2_task",
            "planar2_virtual",
            "planar2_virtual_no_acceleration",
            "planar2_virtual_no_force",
            "planar3_operator",
            "puma560_stanford",
            "slider1_force_reflecting_servo",
            "slider1_force_reflection",
            "slider1_general",
            "slider1_ideal_iii",
            "slider1_intervenient",
            "slider1_kappa",
            "slider1_no_acceleration",
            "slider1_no_force",
            "slider1_position_servo",
        ]
    );
    let mut rng = Rng::new(31);
    for path in shipped() {
        let pair = PairSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        assert_eq!(pair.name, stem);
        assert!(pair.description.contains("Yokokohji"), "{stem}: cite the thesis");
        assert_eq!(pair.path, path);
        assert_eq!(pair.files[0], path);
        for robot in [Some(&pair.master), Some(&pair.slave), pair.virtual_arm.as_ref()]
            .into_iter()
            .flatten()
        {
            let named = pair
                .files
                .iter()
                .any(|f| symdyn::Robot::from_yaml_file(f).is_ok_and(|r| r.name == robot.name));
            assert!(named, "{stem}: {} is not in files {:?}", robot.name, pair.files);
        }
        // Only the PUMA 560 / Stanford pair starts at a singular posture.
        let own: Vec<String> = pair
            .warnings
            .iter()
            .filter(|w| w.file == path.display().to_string())
            .map(|w| w.headline())
            .collect();
        if stem == "puma560_stanford" {
            assert_eq!(own.len(), 2, "{own:#?}");
            assert!(own.iter().all(|w| w.contains("is singular at q = 0")), "{own:#?}");
        } else {
            assert!(own.is_empty(), "{stem}: {own:#?}");
        }
        assert!(pair.warnings.iter().all(|w| w.severity == Severity::Warning));
        // The generic law runs on it.
        let generic = pair.generic();
        for _ in 0..5 {
            let m = random_signals(&mut rng, &pair.master);
            let s = random_signals(&mut rng, &pair.slave);
            let tau = bilateral::control(&generic, &m, &s).unwrap();
            assert_eq!(
                (tau.master.len(), tau.slave.len()),
                (pair.master.dof(), pair.slave.dof())
            );
            assert!(
                tau.master.iter().chain(&tau.slave).all(|t| t.is_finite()),
                "{stem}: {tau:?}"
            );
        }
    }
}

/// The 16 gains of a pair of a 1-DOF general law.
fn general_gains(pair: &PairSpec) -> [f64; 16] {
    match &pair.law {
        Law::OneDof(OneDofLaw::General(k), scale) => {
            assert_eq!(*scale, bilateral::Scale::ONE);
            *k
        }
        other => panic!("{}: not a general 1-DOF law: {other:?}", pair.name),
    }
}

fn as_array(g: &GeneralLaw) -> [f64; 16] {
    [
        g.k_mpm, g.kd_mpm, g.kdd_mpm, g.k_mfm, g.k_mps, g.kd_mps, g.kdd_mps, g.k_mfs, g.k_spm, g.kd_spm, g.kdd_spm,
        g.k_sfm, g.k_sps, g.kd_sps, g.kdd_sps, g.k_sfs,
    ]
}

#[test]
fn the_conventional_schemes_are_chapter_2s_gain_settings() {
    for (name, scheme) in [
        ("slider1_position_servo", ConventionalScheme::SymmetricPositionServo),
        ("slider1_force_reflection", ConventionalScheme::ForceReflection),
        (
            "slider1_force_reflecting_servo",
            ConventionalScheme::ForceReflectingServo,
        ),
    ] {
        let pair = load_shipped(name);
        assert_eq!(general_gains(&pair), as_array(&GeneralLaw::chapter2(scheme)), "{name}");
    }
}

#[test]
fn error_damping_gives_chapter_6s_setting() {
    let dir = TempDir::new("error-damping");
    for (law, scheme, kf) in [
        (
            "symmetric_position_servo",
            ConventionalScheme::SymmetricPositionServo,
            "",
        ),
        ("force_reflection", ConventionalScheme::ForceReflection, ""),
        (
            "force_reflecting_servo",
            ConventionalScheme::ForceReflectingServo,
            ", kf: 0.3",
        ),
    ] {
        let path = dir.write(
            "p.yaml",
            &format!(
                "name: p\nmaster: ../slider1.yaml\nslave: ../slider1.yaml\nlaw: {law}\n\
                 gains: {{ kp: 1406.1, kv: 163.5, damping: error{kf} }}\n"
            ),
        );
        let pair = PairSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(general_gains(&pair), as_array(&GeneralLaw::chapter6(scheme)), "{law}");
    }
}

#[test]
fn the_general_file_is_the_intervenient_law_of_chapter_3_case_3() {
    let general = load_shipped("slider1_general");
    let read_off = GeneralLaw::intervenient(&Arms::THESIS, &IntervenientParams::CHAPTER_3_CASE_3);
    assert_close(&general_gains(&general), &as_array(&read_off), 1e-12, 1e-12, "16 gains");
    // And it gives the intervenient file's torques.
    let intervenient = load_shipped("slider1_intervenient");
    let (a, b) = (general.generic(), intervenient.generic());
    let mut rng = Rng::new(32);
    for _ in 0..50 {
        let m = random_signals(&mut rng, &general.master);
        let s = random_signals(&mut rng, &general.slave);
        let (x, y) = (
            bilateral::control(&a, &m, &s).unwrap(),
            bilateral::control(&b, &m, &s).unwrap(),
        );
        assert_close(
            &[x.master[0], x.slave[0]],
            &[y.master[0], y.slave[0]],
            1e-12,
            1e-9,
            "tau",
        );
    }
}

#[test]
fn the_shipped_numbers_are_the_theses() {
    let kappa = load_shipped("slider1_kappa");
    let Law::OneDof(OneDofLaw::Kappa { kappa: k, mass, kv, kp }, _) = kappa.law else {
        panic!("{:?}", kappa.law)
    };
    assert_eq!((k, mass, kv, kp), (0.8, 2.0, 163.5, 1406.1));
    assert_eq!(mass, kappa.master.joints[0].link.mass, "Mbar is the slider's mass");

    let Law::Task(t) = load_shipped("slider1_intervenient").law else {
        panic!()
    };
    let z = t.impedance.unwrap();
    assert_eq!((t.gains.k1, t.gains.k2), (vec![20.0], vec![100.0]));
    assert_eq!((z.m, z.b, z.c, z.lambda), (vec![2.0], vec![1.0], vec![0.0], vec![0.1]));

    // Chapter 5's different configuration: both tips at (1, 1) at q = 0, so
    // the slave's map into the master's space moves no point.
    let task = load_shipped("planar2_task");
    assert_eq!(
        task.task.components().iter().map(|c| c.name()).collect::<Vec<_>>(),
        ["x", "y"]
    );
    let Law::Task(t) = &task.law else { panic!() };
    assert!(t.impedance.is_none());
    assert_eq!(t.correspondence.offset, [0.0; 3]);
    assert_eq!(
        (t.gains.k1.clone(), t.gains.k2.clone()),
        (vec![20.0; 2], vec![100.0; 2])
    );
    let generic = task.generic();
    for model in [&generic.master, &generic.slave] {
        let tip = symdyn::recursions::kinematics::forward_kinematics(model, &[0.0, 0.0]).position;
        assert_close(&tip.to_array(), &[1.0, 1.0, 0.0], 1e-15, 1.0, "tip at q = 0");
    }

    let Law::Isomorphic(iso) = load_shipped("planar2_isomorphic").law else {
        panic!()
    };
    assert!(iso.virtual_arm.is_none());
    assert_eq!((iso.gains.g1, iso.gains.g2), (vec![20.0; 2], vec![100.0; 2]));

    let virt = load_shipped("planar2_virtual");
    let Law::Isomorphic(iso) = &virt.law else { panic!() };
    let arm = iso.virtual_arm.as_ref().unwrap();
    assert_eq!(arm.rest, [0.0, 0.0]);
    assert_eq!(virt.virtual_arm.as_ref().unwrap().gravity, [0.0; 3]);
    assert_eq!(virt.virtual_arm.as_ref().unwrap().name, "planar2_virtual");
}

#[test]
fn the_intervenient_rest_defaults_to_the_tools_at_q_0_and_can_be_written() {
    // PUMA 560 master, Stanford slave: the slave's tool at q = 0 maps onto
    // the master's, so the default rest is the master's tool pose there.
    let pair = load_shipped("puma560_stanford");
    assert_eq!(pair.task.len(), 6);
    let Law::Task(t) = &pair.law else { panic!() };
    let rest = &t.impedance.as_ref().unwrap().rest;
    let generic = pair.generic();
    let zero = symdyn::recursions::kinematics::forward_kinematics(&generic.master, &[0.0; 6]);
    assert_close(
        &rest.position.to_array(),
        &zero.position.to_array(),
        1e-15,
        1.0,
        "p_ref",
    );
    assert_eq!(rest.rotation.rows(), zero.rotation.rows(), "R_ref");
    // planar3_operator writes it: position in m, rpy in degrees.
    let pair = load_shipped("planar3_operator");
    let Law::Task(t) = &pair.law else { panic!() };
    let rest = &t.impedance.as_ref().unwrap().rest;
    assert_eq!(rest.position.to_array(), [0.25, 0.30, 0.0]);
    assert_eq!(
        rest.rotation.rows(),
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    );
    // A turn about z of 90 degrees, exact; in radians with angle_unit: rad.
    let dir = TempDir::new("rest");
    let shipped = std::fs::read_to_string(workspace_root().join("robots/pairs/planar3_operator.yaml")).unwrap();
    for (unit, angle) in [("", "90"), ("angle_unit: rad\n", "1.5707963267948966")] {
        let text = shipped
            .replace("rpy: [0, 0, 0]", &format!("rpy: [0, 0, {angle}]"))
            .replace("\nmaster:", &format!("\n{unit}master:"));
        let pair = PairSpec::from_yaml_file(dir.write("turned.yaml", &text)).unwrap_or_else(|e| panic!("{e}"));
        let Law::Task(t) = &pair.law else { panic!() };
        let r = t.impedance.as_ref().unwrap().rest.rotation.rows();
        assert_eq!(r, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], "{unit}");
    }
}

// ---------------------------------------------------------------------------
// Bad pair files.

/// A temporary directory `DIR` with copies of robot files in it and pair
/// files written into `DIR/pairs/` (so that `../slider1.yaml` names a copy).
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("symdyn-pairs-{}-{name}", std::process::id()));
        std::fs::create_dir_all(dir.join("pairs")).unwrap();
        for robot in [
            "slider1",
            "planar2",
            "planar3",
            "planar3_bent",
            "puma560",
            "planar2_virtual",
        ] {
            std::fs::copy(
                workspace_root().join(format!("robots/{robot}.yaml")),
                dir.join(format!("{robot}.yaml")),
            )
            .unwrap();
        }
        std::fs::write(
            dir.join("bad.yaml"),
            "name: bad\nconvention: standard\njoints:\n  - { name: x, type: prismatic, a: 0, alpha: 0, d: 0, theta: 0,\n      link: { mass: -1 } }\n",
        )
        .unwrap();
        TempDir(dir)
    }

    fn root(&self) -> String {
        self.0.display().to_string()
    }

    /// Writes `DIR/pairs/name`; its path.
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join("pairs").join(name);
        std::fs::write(&path, text).unwrap();
        path
    }
}

/// The headlines of the errors of the pair file `text` (written as
/// `DIR/pairs/bad.yaml`), and the directory.
fn errors(test: &str, text: &str) -> (Vec<String>, String) {
    let dir = TempDir::new(test);
    let path = dir.write("bad.yaml", text);
    match PairSpec::from_yaml_file(&path) {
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

/// A valid pair of slider1 arms; tests replace one line.
const GOOD: &str = "\
name: p
master: ../slider1.yaml
slave: ../slider1.yaml
law: ideal_iii
gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }
";

fn with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from}");
    GOOD.replacen(from, to, 1)
}

#[test]
fn the_good_file_loads() {
    let dir = TempDir::new("good");
    let pair = PairSpec::from_yaml_file(dir.write("good.yaml", GOOD)).unwrap();
    assert_eq!(pair.name, "p");
    assert!(pair.warnings.is_empty());
    assert_eq!(pair.files.len(), 2, "{:?}", pair.files);
    assert_eq!(pair.damping, symdyn::control::solve::Damping::DEFAULT);
}

#[test]
fn unknown_law() {
    assert_errors(
        "unknown-law",
        &with("law: ideal_iii\n", "law: ideal_ii\n"),
        &[
            "{dir}/pairs/bad.yaml:4:6: error: law: unknown value \"ideal_ii\"; expected one of general_1dof, \
           symmetric_position_servo, force_reflection, force_reflecting_servo, ideal_iii, intervenient, kappa, \
           isomorphic_ideal_iii, isomorphic_virtual",
        ],
    );
}

#[test]
fn missing_law() {
    assert_errors(
        "missing-law",
        &with("law: ideal_iii\n", ""),
        &[
            "{dir}/pairs/bad.yaml:1:1: error: law: missing field `law` in the document; expected one of general_1dof, \
           symmetric_position_servo, force_reflection, force_reflecting_servo, ideal_iii, intervenient, kappa, \
           isomorphic_ideal_iii, isomorphic_virtual",
        ],
    );
}

#[test]
fn unknown_top_level_field() {
    assert_errors(
        "unknown-field",
        &with("law: ideal_iii\n", "law: ideal_iii\nscal: { position: 2 }\n"),
        &[
            "{dir}/pairs/bad.yaml:5:1: error: scal: unknown field `scal` (did you mean `scale`?); accepted fields here: \
           name, description, angle_unit, master, slave, task, law, gains, impedance, virtual_arm, scale, damping",
        ],
    );
}

#[test]
fn unknown_gain_key() {
    assert_errors(
        "unknown-key",
        &with("k_mf: 0, k_sf: 0 }", "k_mf: 0, k_sf: 0, k_fm: 1 }"),
        &[
            "{dir}/pairs/bad.yaml:5:45: error: gains.k_fm: unknown field `k_fm` (did you mean `k_mf`?); accepted fields \
           here: k1, k2, k_mf, k_sf",
        ],
    );
    // The 16 names of the general law, and a gain of one law given to another.
    assert_errors(
        "unknown-key-general",
        &with(
            "law: ideal_iii\ngains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
            "law: general_1dof\ngains: { K_mpm: -500, K_mpn: 1 }\n",
        ),
        &[
            "{dir}/pairs/bad.yaml:5:23: error: gains.K_mpn: unknown field `K_mpn` (did you mean `K_mpm`?); accepted fields \
           here: K_mpm, Kd_mpm, Kdd_mpm, K_mfm, K_mps, Kd_mps, Kdd_mps, K_mfs, K_spm, Kd_spm, Kdd_spm, K_sfm, K_sps, \
           Kd_sps, Kdd_sps, K_sfs",
        ],
    );
    assert_errors(
        "kf-for-force-reflection",
        &with(
            "law: ideal_iii\ngains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
            "law: force_reflection\ngains: { kp: 500, kv: 50, kf: 2.5 }\n",
        ),
        &[
            "{dir}/pairs/bad.yaml:5:27: error: gains.kf: unknown field `kf` (did you mean `kp`?); accepted fields here: \
           kp, kv, damping",
        ],
    );
}

#[test]
fn missing_gain_key() {
    assert_errors(
        "missing-key",
        &with("k2: 100, ", ""),
        &[
            "{dir}/pairs/bad.yaml:5:8: error: gains.k2: missing field `k2` in `gains`; expected K2, the error stiffness \
           (1/s^2): a number",
        ],
    );
    assert_errors(
        "missing-gains",
        &with("gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n", ""),
        &[
            "{dir}/pairs/bad.yaml:1:1: error: gains: missing field `gains` in the document; expected the gains of law \
           `ideal_iii`: a mapping with k1, k2, k_mf, k_sf",
        ],
    );
    assert_errors(
        "missing-impedance",
        &with("law: ideal_iii\n", "law: intervenient\n"),
        &[
            "{dir}/pairs/bad.yaml:1:1: error: impedance: missing field `impedance` in the document; expected the \
           intervenient impedance of law `intervenient`: a mapping with m, b, c, lambda, rest",
        ],
    );
}

#[test]
fn general_gains_not_written_are_zero() {
    let dir = TempDir::new("general-zero");
    let text = with(
        "law: ideal_iii\ngains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
        "law: general_1dof\ngains: { K_mfs: 1, K_spm: 500, K_sps: 500, Kd_sps: 50 }\n",
    );
    let pair = PairSpec::from_yaml_file(dir.write("fr.yaml", &text)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        general_gains(&pair),
        as_array(&GeneralLaw::chapter2(ConventionalScheme::ForceReflection))
    );
}

#[test]
fn wrong_gain_count() {
    let two = "\
name: p
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_ideal_iii
gains: { g1: [20, 20, 20], g2: 100, g_mf: [0, 0], g_sf: [0, x] }
";
    assert_errors(
        "count",
        two,
        &[
            "{dir}/pairs/bad.yaml:5:14: error: gains.g1: expected a list of 2 numbers (one per joint: j1, j2), found 3 items",
            "{dir}/pairs/bad.yaml:5:32: error: gains.g2: expected a list of 2 numbers (one per joint: j1, j2), found the number 100",
            "{dir}/pairs/bad.yaml:5:61: error: gains.g_sf[1]: expected a number, found the string \"x\"",
        ],
    );
    // Task-space: one per task component.
    let task = "\
name: p
master: ../planar3_bent.yaml
slave: ../planar3_bent.yaml
law: ideal_iii
gains: { k1: [20, 20], k2: [100, 100, 100], k_mf: [0, 0, 0], k_sf: [0, 0, 0] }
";
    assert_errors(
        "count-task",
        task,
        &[
            "{dir}/pairs/bad.yaml:5:14: error: gains.k1: expected a list of 3 numbers (one per task component: x, y, rz), \
           found 2 items",
        ],
    );
    // A list for a 1-DOF law's scalar gain.
    assert_errors(
        "count-one",
        &with(
            "law: ideal_iii\ngains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
            "law: kappa\ngains: { kappa: [0.5, 0.8], mass: 2, kv: 163.5, kp: 1406.1 }\n",
        ),
        &["{dir}/pairs/bad.yaml:5:17: error: gains.kappa: expected a number, found 2 items"],
    );
}

#[test]
fn missing_robot_file() {
    assert_errors(
        "missing-robot",
        &with("slave: ../slider1.yaml\n", "slave: ../nosuch.yaml\n"),
        &[
            "{dir}/pairs/bad.yaml:3:8: error: slave: cannot read the robot file \"../nosuch.yaml\" \
           ({dir}/pairs/../nosuch.yaml): No such file or directory (os error 2); expected the slave's robot file: a \
           path relative to this file",
        ],
    );
    assert_errors(
        "missing-master",
        &with("master: ../slider1.yaml\n", ""),
        &[
            "{dir}/pairs/bad.yaml:1:1: error: master: missing field `master` in the document; expected the master's \
           robot file: a path relative to this file",
        ],
    );
}

#[test]
fn invalid_robot_file_is_reported_at_the_line_naming_it_then_with_its_own_errors() {
    let text = with("master: ../slider1.yaml\n", "master: ../bad.yaml\n");
    let (got, dir) = errors("invalid-robot", &text);
    assert_eq!(
        got,
        [
            format!(
                "{dir}/pairs/bad.yaml:2:9: error: master: the robot file \"../bad.yaml\" is invalid (1 error below); \
                 expected the master's robot file, a valid robot description"
            ),
            format!(
                "{dir}/pairs/../bad.yaml:5:21: error: joints[0].link.mass: negative mass -1; expected a mass >= 0 (kg)"
            ),
        ]
    );
    // The whole message: each with its snippet, then the count.
    let d = TempDir::new("invalid-robot-text");
    let err = PairSpec::from_yaml_file(d.write("bad.yaml", &text)).unwrap_err();
    let shown = err.to_string();
    assert!(
        shown.contains("2 | master: ../bad.yaml\n  |         ^^^^^^^^^^^\n"),
        "{shown}"
    );
    assert!(
        shown.contains("5 |       link: { mass: -1 } }\n  |                     ^^\n"),
        "{shown}"
    );
    assert!(
        shown.ends_with("pairs/bad.yaml: 2 errors in the master-slave pair"),
        "{shown}"
    );
}

#[test]
fn a_robot_files_warnings_come_with_the_errors_after_the_line_naming_it() {
    let text = "name: p\nmaster: ../puma560.yaml\nslave: ../puma560.yaml\nlaw: ideal_ii\ngains: {}\n";
    let dir = TempDir::new("robot-warnings");
    let err = PairSpec::from_yaml_file(dir.write("bad.yaml", text)).unwrap_err();
    let PairError::Invalid { file, diagnostics } = &err else {
        panic!("{err}")
    };
    let places: Vec<String> = diagnostics
        .iter()
        .map(|d| format!("{}:{}: {:?}", d.file.rsplit('/').next().unwrap(), d.line, d.severity))
        .collect();
    // The PUMA 560's two inertia warnings once (the file is named twice), then the error.
    assert_eq!(
        places,
        [
            "puma560.yaml:45: Warning",
            "puma560.yaml:69: Warning",
            "bad.yaml:4: Error"
        ],
        "{err}"
    );
    assert!(file.ends_with("pairs/bad.yaml"));
    assert!(
        err.to_string()
            .ends_with(&format!("{file}: 1 error in the master-slave pair")),
        "{err}"
    );
}

#[test]
fn missing_pair_file() {
    let err = PairSpec::from_yaml_file("no/such/pair.yaml").unwrap_err();
    assert!(matches!(err, PairError::Io { .. }));
    assert!(
        err.to_string().starts_with("no/such/pair.yaml: cannot read the file: "),
        "{err}"
    );
}

#[test]
fn empty_file_and_syntax_error() {
    assert_errors(
        "empty",
        "",
        &[
            "{dir}/pairs/bad.yaml:1:1: error: the file is empty; expected a master-slave pair (a mapping with name, \
           master, slave, law, gains, ...)",
        ],
    );
    assert_errors(
        "syntax",
        &with("law: ideal_iii\n", "law: [ideal_iii\n"),
        &["{dir}/pairs/bad.yaml:5:6: error: YAML syntax error: illegal placement of ':' indicator"],
    );
}

#[test]
fn name_and_keywords() {
    assert_errors(
        "name",
        &with("name: p\n", "name: my-pair\n"),
        &[
            "{dir}/pairs/bad.yaml:1:7: error: name: `my-pair` is not an identifier; expected a Rust identifier (ASCII \
           letters, digits and _, not starting with a digit, not a keyword)",
        ],
    );
    assert_errors(
        "damping-keyword",
        &with(
            "law: ideal_iii\ngains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
            "law: force_reflection\ngains: { kp: 500, kv: 50, damping: both }\n",
        ),
        &["{dir}/pairs/bad.yaml:5:36: error: gains.damping: unknown value \"both\"; expected one of own, error"],
    );
    assert_errors(
        "task-component",
        &with("law: ideal_iii\n", "task: [w]\nlaw: ideal_iii\n"),
        &["{dir}/pairs/bad.yaml:4:8: error: task[0]: unknown value \"w\"; expected one of x, y, z, rx, ry, rz"],
    );
}

#[test]
fn scale_and_damping_values() {
    assert_errors(
        "scale",
        &with(
            "law: ideal_iii\n",
            "law: ideal_iii\nscale: { position: 0, force: -1 }\n",
        ),
        &[
            "{dir}/pairs/bad.yaml:5:20: error: scale.position: a scale factor of 0; expected a number > 0 (zeta: master per slave)",
            "{dir}/pairs/bad.yaml:5:30: error: scale.force: a scale factor of -1; expected a number > 0 (zeta: master per slave)",
        ],
    );
    assert_errors(
        "damping",
        &with("law: ideal_iii\n", "law: ideal_iii\ndamping: { w0: -0.01 }\n"),
        &[
            "{dir}/pairs/bad.yaml:5:16: error: damping.w0: -0.01 is negative; expected the manipulability below which \
           the solve is damped, >= 0",
        ],
    );
    let dir = TempDir::new("scale-ok");
    let text = with(
        "law: ideal_iii\n",
        "law: ideal_iii\nscale: { position: 2 }\ndamping: { k0: 0 }\n",
    );
    let pair = PairSpec::from_yaml_file(dir.write("ok.yaml", &text)).unwrap_or_else(|e| panic!("{e}"));
    let Law::Task(t) = &pair.law else { panic!() };
    assert_eq!(
        t.correspondence.scale,
        bilateral::Scale {
            position: 2.0,
            force: 1.0
        }
    );
    assert_eq!(pair.damping.k0, 0.0);
    assert_eq!(pair.damping.w0, symdyn::control::solve::Damping::DEFAULT.w0);
}

#[test]
fn fields_the_law_does_not_take() {
    let iso = "\
name: p
master: ../planar2.yaml
slave: ../planar2.yaml
task: [x, y]
law: isomorphic_ideal_iii
gains: { g1: [20, 20], g2: [100, 100], g_mf: [0, 0], g_sf: [0, 0] }
impedance: { b: [1, 1], c: [0, 0], lambda: [0, 0] }
virtual_arm: ../planar2.yaml
scale: { position: 2 }
";
    assert_errors(
        "not-for-the-law",
        iso,
        &[
            "{dir}/pairs/bad.yaml:4:1: error: task: law `isomorphic_ideal_iii` takes no `task`; it is a field of the \
             task-space laws ideal_iii and intervenient",
            "{dir}/pairs/bad.yaml:7:1: error: impedance: law `isomorphic_ideal_iii` takes no `impedance`; it is a field \
             of the laws intervenient and isomorphic_virtual",
            "{dir}/pairs/bad.yaml:8:1: error: virtual_arm: law `isomorphic_ideal_iii` takes no `virtual_arm`; it is a \
             field of the law isomorphic_virtual",
            "{dir}/pairs/bad.yaml:9:1: error: scale: law `isomorphic_ideal_iii` takes no `scale`; it is a field of the \
             1-DOF and task-space laws (the isomorphic laws compare joint vectors, which are not scaled)",
        ],
    );
}

#[test]
fn one_dof_law_on_arms_of_more_joints() {
    assert_errors(
        "one-dof",
        &with(
            "master: ../slider1.yaml\nslave: ../slider1.yaml\nlaw: ideal_iii\ngains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }\n",
            "master: ../planar2.yaml\nslave: ../slider1.yaml\nlaw: kappa\ngains: { kappa: 0.8, mass: 2, kv: 163.5, kp: 1406.1 }\n",
        ),
        &[
            "{dir}/pairs/bad.yaml:4:6: error: law: law `kappa` is a 1-DOF law, but the master (../planar2.yaml) has 2 \
           joints; expected arms of one joint each (for arms of more joints: ideal_iii, intervenient, \
           isomorphic_ideal_iii, isomorphic_virtual)",
        ],
    );
}

#[test]
fn task_space_law_with_a_task_that_does_not_fit_an_arm() {
    // Given in the pair file: the error is at the task.
    let text = "\
name: p
master: ../planar2.yaml
slave: ../planar3_bent.yaml
task: [x, y]
law: ideal_iii
gains: { k1: [20, 20], k2: [100, 100], k_mf: [0, 0], k_sf: [0, 0] }
";
    assert_errors(
        "task-size",
        text,
        &[
            "{dir}/pairs/bad.yaml:4:7: error: task: law `ideal_iii` needs as many task components as joints, but the \
           pair file's task, [x, y], has 2 and the slave (../planar3_bent.yaml) has 3 joints; expected a task of 3 \
           components (the thesis's task-space laws invert a square task Jacobian, n_t = n)",
        ],
    );
    // Taken from the master's file: at the law.
    let text = "\
name: p
master: ../planar3_bent.yaml
slave: ../planar2.yaml
law: intervenient
gains: { k1: [20, 20, 20], k2: [100, 100, 100], k_mf: [0, 0, 0], k_sf: [0, 0, 0] }
impedance: { m: [1, 1, 0.1], b: [1, 1, 0.1], c: [0, 0, 0], lambda: [0, 0, 0] }
";
    assert_errors(
        "task-size-default",
        text,
        &[
            "{dir}/pairs/bad.yaml:4:6: error: law: law `intervenient` needs as many task components as joints, but the \
           task of ../planar3_bent.yaml, [x, y, rz], has 3 and the slave (../planar2.yaml) has 2 joints; expected a \
           task of 2 components (the thesis's task-space laws invert a square task Jacobian, n_t = n)",
        ],
    );
}

#[test]
fn isomorphic_law_on_arms_of_different_kinematics() {
    let text = "\
name: p
master: ../planar3.yaml
slave: ../planar3_bent.yaml
law: isomorphic_ideal_iii
gains: { g1: [20, 20, 20], g2: [100, 100, 100], g_mf: [0, 0, 0], g_sf: [0, 0, 0] }
";
    assert_errors(
        "iso",
        text,
        &[
            "{dir}/pairs/bad.yaml:4:6: error: law: law `isomorphic_ideal_iii` needs arms of the same kinematics (the \
           tools coincide whenever the joint vectors do), but the tools of the master (../planar3.yaml) and the slave \
           (../planar3_bent.yaml) differ at q = [0.0000, 0.0000, 0.0000] by 3.000e-1 m in position and 0.000e0 in the \
           rotation matrix (more than 1e-9); for arms that differ use ideal_iii or intervenient",
        ],
    );
    assert_errors(
        "iso-dof",
        &text.replace("../planar3_bent.yaml", "../planar2.yaml"),
        &[
            "{dir}/pairs/bad.yaml:4:6: error: law: law `isomorphic_ideal_iii` needs arms of the same kinematics (the \
           tools coincide whenever the joint vectors do), but the master (../planar3.yaml) has 3 joints and the slave \
           (../planar2.yaml) 2; for arms that differ use ideal_iii or intervenient",
        ],
    );
    // The virtual arm too, at its own line.
    let text = "\
name: p
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_virtual
gains: { g1: [20, 20], g2: [100, 100], g_mf: [0, 0], g_sf: [0, 0] }
impedance: { b: [1, 1], c: [0, 0], lambda: [0, 0] }
virtual_arm: ../slider1.yaml
";
    assert_errors(
        "iso-virtual",
        text,
        &[
            "{dir}/pairs/bad.yaml:7:14: error: virtual_arm: law `isomorphic_virtual` needs arms of the same kinematics \
           (the tools coincide whenever the joint vectors do), but the master (../planar2.yaml) has 2 joints and the \
           virtual arm (../slider1.yaml) 1; for arms that differ use ideal_iii or intervenient",
        ],
    );
    assert_errors(
        "iso-virtual-missing",
        &text.replace("virtual_arm: ../slider1.yaml\n", ""),
        &[
            "{dir}/pairs/bad.yaml:1:1: error: virtual_arm: missing field `virtual_arm` in the document; expected the \
           virtual arm's robot file: a path relative to this file",
        ],
    );
}

#[test]
fn isomorphic_rest_is_in_the_files_angle_unit() {
    let dir = TempDir::new("iso-rest");
    let text = "\
name: p
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_virtual
gains: { g1: [20, 20], g2: [100, 100], g_mf: [0, 0], g_sf: [0, 0] }
impedance: { b: [1, 1], c: [2, 2], lambda: [0, 0], rest: [90, -45] }
virtual_arm: ../planar2.yaml
";
    let pair = PairSpec::from_yaml_file(dir.write("rest.yaml", text)).unwrap_or_else(|e| panic!("{e}"));
    let Law::Isomorphic(iso) = &pair.law else { panic!() };
    let arm = iso.virtual_arm.as_ref().unwrap();
    assert_eq!(arm.rest, [90f64.to_radians(), (-45f64).to_radians()]);
    assert_eq!((arm.b.clone(), arm.c.clone()), (vec![1.0; 2], vec![2.0; 2]));
    let text = text.replace("name: p\n", "name: p\nangle_unit: rad\n");
    let pair = PairSpec::from_yaml_file(dir.write("rad.yaml", &text)).unwrap_or_else(|e| panic!("{e}"));
    let Law::Isomorphic(iso) = &pair.law else { panic!() };
    assert_eq!(iso.virtual_arm.as_ref().unwrap().rest, [90.0, -45.0]);
}

#[test]
fn a_task_jacobian_singular_at_q_0_is_a_warning() {
    let dir = TempDir::new("singular");
    let text = "\
name: p
master: ../planar2.yaml
slave: ../planar3_bent.yaml
task: [x, y]
law: ideal_iii
gains: { k1: [20, 20], k2: [100, 100], k_mf: [0, 0], k_sf: [0, 0] }
";
    // planar3_bent is regular at q = 0 but has 3 joints: use a 2-joint slave.
    let text = text.replace("../planar3_bent.yaml", "../planar2.yaml");
    let path = dir.write("singular.yaml", &text);
    let pair = PairSpec::from_yaml_file(&path).expect("a warning, not an error");
    let w: Vec<String> = pair.warnings.iter().map(|d| d.headline()).collect();
    let file = path.display();
    assert_eq!(
        w,
        [
            format!(
                "{file}:2:9: warning: master: the task Jacobian (rows x, y) of the master is singular at q = 0 \
                 (|det| = 0.000e0 < 1e-9): near there law `ideal_iii` solves with the singularity-robust inverse and \
                 its designed response holds only approximately; start away from q = 0"
            ),
            format!(
                "{file}:3:8: warning: slave: the task Jacobian (rows x, y) of the slave is singular at q = 0 \
                 (|det| = 0.000e0 < 1e-9): near there law `ideal_iii` solves with the singularity-robust inverse and \
                 its designed response holds only approximately; start away from q = 0"
            ),
        ]
    );
}

#[test]
fn every_error_in_a_file_is_reported_in_document_order() {
    let text = "\
name: 1p
master: ../nosuch.yaml
slave: ../slider1.yaml
law: intervenient
gains: { k1: 20, k2: x, k_mf: 0 }
impedance: { m: 1, b: 1, c: 0, lambda: 0, rest: { position: [0, 0] } }
";
    let (got, _) = errors("many", text);
    let positions: Vec<&str> = got
        .iter()
        .map(|m| m.split(": error").next().unwrap().rsplit('/').next().unwrap())
        .collect();
    assert_eq!(
        positions,
        [
            "bad.yaml:1:7",
            "bad.yaml:2:9",
            "bad.yaml:5:8",
            "bad.yaml:5:22",
            "bad.yaml:6:61"
        ],
        "{got:#?}"
    );
}

// ---------------------------------------------------------------------------
// `symdyn control`.

fn symdyn(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(args)
        .current_dir(workspace_root())
        .output()
        .unwrap()
}

fn arm_json(s: &Signals<f64>, with_wrench: bool) -> serde_json::Value {
    let mut v = serde_json::json!({ "q": s.q, "qd": s.qd, "qdd": s.qdd });
    if with_wrench {
        v["wrench"] = serde_json::json!(s.wrench);
    }
    v
}

#[test]
fn control_prints_the_generic_law_for_every_state() {
    let dir = TempDir::new("control");
    let mut rng = Rng::new(33);
    for name in [
        "slider1_kappa",
        "slider1_force_reflecting_servo",
        "slider1_intervenient",
        "planar2_task",
        "planar2_virtual",
        "planar3_operator",
        "puma560_stanford",
    ] {
        let pair = load_shipped(name);
        let generic = pair.generic();
        let (mut inputs, mut expected) = (Vec::new(), Vec::new());
        for k in 0..10 {
            let mut m = random_signals(&mut rng, &pair.master);
            let mut s = random_signals(&mut rng, &pair.slave);
            // Without a wrench the file means zeros.
            let with_wrench = k % 3 != 0;
            if !with_wrench {
                m.wrench = [0.0; 6];
                s.wrench = [0.0; 6];
            }
            inputs.push(serde_json::json!({
                "master": arm_json(&m, with_wrench),
                "slave": arm_json(&s, with_wrench),
            }));
            let tau = bilateral::control(&generic, &m, &s).unwrap();
            expected.push(serde_json::json!({ "tau_master": tau.master, "tau_slave": tau.slave }));
        }
        let states = dir.write(&format!("{name}.json"), &serde_json::to_string_pretty(&inputs).unwrap());
        let out = symdyn(&[
            "control",
            &format!("robots/pairs/{name}.yaml"),
            "--states",
            states.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let got: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        // JSON round-trips f64 exactly: the same numbers, bit for bit.
        assert_eq!(got, serde_json::Value::Array(expected), "{name}");
    }
}

/// `symdyn control PAIR --states` with `states` that must fail: the stderr,
/// the states file named by its file name alone.
fn control_error(pair: &str, states: &str) -> String {
    let dir = TempDir::new("control-bad");
    let path = dir.write("bad_states.json", states);
    let out = symdyn(&["control", pair, "--states", path.to_str().unwrap()]);
    assert!(!out.status.success(), "accepted: {states}");
    assert!(out.stdout.is_empty(), "no half-written output");
    let prefix = format!("{}/", path.parent().unwrap().display());
    String::from_utf8_lossy(&out.stderr).replace(&prefix, "")
}

#[test]
fn control_reports_bad_states_at_their_place() {
    let pair = "robots/pairs/planar2_task.yaml";
    let good = r#"{"master": {"q": [0.1, 0.2], "qd": [0, 0], "qdd": [0, 0]},
  "slave": {"q": [0.1, 0.2], "qd": [0, 0], "qdd": [0, 0], "wrench": [1, 0, 0, 0, 0, 0]}}"#;
    // A slave qd of the wrong length in the second state.
    let short = good.replace(
        r#""slave": {"q": [0.1, 0.2], "qd": [0, 0]"#,
        r#""slave": {"q": [0.1, 0.2], "qd": [0]"#,
    );
    let err = control_error(pair, &format!("[{good},\n{short}]"));
    assert_eq!(
        err.trim_end(),
        "bad_states.json:4:36: error: states[1].slave.qd: 1 number given; the slave has 2 joints"
    );
    // Both arms wrong: every problem, in order.
    let both = good.replace("[0.1, 0.2], \"qd\"", "[0.1], \"qd\"");
    let err = control_error(pair, &format!("[{both}]"));
    assert_eq!(
        err.lines().collect::<Vec<_>>(),
        [
            "bad_states.json:1:19: error: states[0].master.q: 1 number given; the master has 2 joints",
            "bad_states.json:2:18: error: states[0].slave.q: 1 number given; the slave has 2 joints",
        ],
    );
    // serde's own problems: a wrench of 5, an unknown field, a missing one, bad JSON.
    let err = control_error(
        pair,
        &format!("[{}]", good.replace("[1, 0, 0, 0, 0, 0]", "[1, 0, 0, 0, 0]")),
    );
    assert!(
        err.starts_with(
            "bad_states.json:2:83: error: invalid length 5, expected an array of length 6; expected a JSON array"
        ),
        "{err}"
    );
    let err = control_error(
        pair,
        &format!(
            "[{}]",
            good.replacen("\"qdd\": [0, 0]}", "\"qdd\": [0, 0], \"f\": 1}", 1)
        ),
    );
    assert!(
        err.contains("unknown field `f`, expected one of `q`, `qd`, `qdd`, `wrench`"),
        "{err}"
    );
    let err = control_error(pair, &format!("[{}]", good.replace(", \"qdd\": [0, 0]}", "}")));
    assert!(err.contains("missing field `qdd`"), "{err}");
    let err = control_error(pair, "[{\"master\": ");
    assert!(
        err.starts_with("bad_states.json:1:12: error: EOF while parsing a value"),
        "{err}"
    );
}

#[test]
fn control_reports_a_bad_pair_file_and_writes_nothing() {
    let dir = TempDir::new("control-bad-pair");
    let path = dir.write("bad.yaml", &with("law: ideal_iii\n", "law: ideal_ii\n"));
    let states = dir.write("s.json", "[]");
    let out = symdyn(&["control", path.to_str().unwrap(), "--states", states.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!(
            "{}:4:6: error: law: unknown value \"ideal_ii\"",
            path.display()
        )),
        "{err}"
    );
    assert!(err.trim_end().ends_with("1 error in the master-slave pair"), "{err}");
}

/// The kappa file's generic law is the analysis module's chapter 6 law
/// ([`KappaLaw`], which the chapter 2 analyses read its network off) with
/// the file's numbers, on the slider's signals (x = q, v = qd, a = qdd, f =
/// J^T w).
#[test]
fn the_kappa_file_is_the_analysis_modules_kappa_law() {
    let pair = load_shipped("slider1_kappa");
    let Law::OneDof(OneDofLaw::Kappa { kappa, mass, kv, kp }, _) = pair.law else {
        panic!("slider1_kappa: a kappa law")
    };
    let law = symdyn::analysis::KappaLaw {
        mbar: mass,
        k_v: kv,
        k_p: kp,
        kappa,
    };
    let generic = pair.generic();
    let column =
        |model: &symdyn::recursions::Model<f64>| symdyn::recursions::jacobian::jacobian(model, &[0.0]).column(0);
    let (cm, cs) = (column(&generic.master), column(&generic.slave));
    let mut rng = Rng::new(61);
    for _ in 0..50 {
        let m = random_signals(&mut rng, &pair.master);
        let s = random_signals(&mut rng, &pair.slave);
        let signals = |x: &Signals<f64>, c: &[f64; 6]| symdyn::analysis::ArmSignals {
            x: x.q[0],
            v: x.qd[0],
            a: x.qdd[0],
            f: c.iter().zip(&x.wrench).map(|(a, b)| a * b).sum(),
        };
        let (tm, ts) = law.torques(&signals(&m, &cm), &signals(&s, &cs));
        let got = bilateral::control(&generic, &m, &s).unwrap();
        assert_close(&[got.master[0], got.slave[0]], &[tm, ts], 1e-12, 1e-9, "kappa torques");
    }
}

// ---------------------------------------------------------------------------
// The special cases of CONTROL.md 2.6 and 2.7.

/// An intervenient pair of slider1 arms in the no-acceleration case.
const NO_ACCELERATION: &str = "\
name: p
master: ../slider1.yaml
slave: ../slider1.yaml
law: intervenient
gains: { k1: 20, k2: 100, special_case: no_acceleration }
impedance: { m: 4, b: 1, c: 0, lambda: 0.1 }
";

/// An isomorphic pair of planar2 arms with a virtual arm in the no-force case.
const NO_FORCE: &str = "\
name: p
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_virtual
gains: { g1: [20, 20], g2: [100, 100], special_case: no_force }
impedance: { b: [1, 1], c: [0, 0] }
virtual_arm: ../planar2_virtual.yaml
";

#[test]
fn the_special_cases_load() {
    let dir = TempDir::new("special-good");
    for (name, text, case) in [
        ("a.yaml", NO_ACCELERATION, SpecialCase::NoAcceleration),
        ("f.yaml", NO_FORCE, SpecialCase::NoForce),
    ] {
        let pair = PairSpec::from_yaml_file(dir.write(name, text)).unwrap_or_else(|e| panic!("{e}"));
        let special = match &pair.law {
            Law::Task(t) => t.special,
            Law::Isomorphic(i) => i.special,
            Law::OneDof(..) => None,
        };
        assert_eq!(special, Some(case), "{name}");
    }
}

#[test]
fn a_special_case_sets_the_force_gains_so_the_file_does_not() {
    let text = NO_ACCELERATION.replace(
        "special_case: no_acceleration",
        "k_mf: 0, special_case: no_acceleration",
    );
    let (got, _) = errors("special-k-mf", &text);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].contains("bad.yaml:5:")
            && got[0].contains("gains.k_mf")
            && got[0].contains("special_case no_acceleration sets k_mf (K_mf = 2 Lambda_m M^-1 - E"),
        "{}",
        got[0]
    );
    let text = NO_FORCE.replace("c: [0, 0] }", "c: [0, 0], lambda: [0, 0] }");
    let (got, _) = errors("special-lambda", &text);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].contains("bad.yaml:6:") && got[0].contains("impedance.lambda") && got[0].contains("A~ = 2 M_ms^-1"),
        "{}",
        got[0]
    );
}

#[test]
fn no_force_is_not_a_task_space_case_and_needs_one_inertia() {
    let text = NO_ACCELERATION.replace("special_case: no_acceleration", "special_case: no_force");
    let (got, _) = errors("special-task-no-force", &text);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].contains("gains.special_case") && got[0].contains("no_acceleration"),
        "{}",
        got[0]
    );
    // The slave: planar2 with other masses (the same kinematics).
    let dir = TempDir::new("special-heavier");
    let heavier = std::fs::read_to_string(workspace_root().join("robots/planar2.yaml"))
        .unwrap()
        .replace("mass: 2.0", "mass: 3.0");
    std::fs::write(dir.0.join("heavier.yaml"), heavier).unwrap();
    let text = NO_FORCE.replace("slave: ../planar2.yaml", "slave: ../heavier.yaml");
    let err = PairSpec::from_yaml_file(dir.write("bad.yaml", &text))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("bad.yaml:5:") && err.contains("special_case no_force needs the master's and the slave's inertia"),
        "{err}"
    );
}

#[test]
fn no_acceleration_needs_an_intervenient_mass() {
    let text = NO_ACCELERATION.replace("m: 4,", "m: 0,");
    let (got, _) = errors("special-massless", &text);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].contains("bad.yaml:6:") && got[0].contains("impedance.m") && got[0].contains("must be > 0"),
        "{}",
        got[0]
    );
}
