//! The generated controller `control_with_damping` of every pair in
//! robots/pairs/ equals the generic law `symdyn::control::bilateral::control`
//! on 1,000 random states of both arms plus the zero state (singular for
//! most task Jacobians, so the damped solve is exercised), with the pair
//! file's damping; and `control` is `control_with_damping` with it. The
//! runtime modules equal it with the file's gains and parameters, and with
//! changed ones (every gain scaled, a heavier last link on both arms). The
//! four pairs of `pairs_fma_always` (fused on every target) equal it on the
//! same states.

use symdyn::PairSpec;
use symdyn::control::bilateral::{GENERAL_GAIN_NAMES, Law, OneDofLaw, Signals, control};
use symdyn::{JointKind, Robot};
use symdyn_generated::{pairs, pairs_fma_always, pairs_runtime};
use symdyn_test_support::{Rng, assert_close, joint_range, random_state, workspace_root};

/// As the control cycle's check: the solves amplify rounding by the task
/// Jacobians' condition numbers.
const REL: f64 = 1e-8;
const FLOOR: f64 = 1e-8;
const RANDOM_STATES: usize = 1000;

fn load(name: &str) -> PairSpec {
    let path = workspace_root().join("robots/pairs").join(format!("{name}.yaml"));
    PairSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// One arm's random signals within its joint limits; wrenches up to 20 N
/// (N m), accelerations up to 5 rad/s^2 (m/s^2).
fn signals(rng: &mut Rng, robot: &Robot) -> Signals<f64> {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    let (q, qd, qdd) = random_state(rng, &ranges);
    let w = rng.vec(6, -20.0, 20.0);
    Signals {
        q,
        qd,
        qdd,
        wrench: std::array::from_fn(|k| w[k]),
    }
}

/// `law` with the gain values of a generated `Gains` (by the names of its
/// `NAMES`, `field[i]`).
fn with_gains(law: &Law<f64>, names: &[&str], values: &[f64]) -> Law<f64> {
    let mut law = law.clone();
    for (name, &v) in names.iter().zip(values) {
        let (field, index) = name.trim_end_matches(']').split_once('[').expect("field[i]");
        let i: usize = index.parse().expect("an index");
        let slot: &mut f64 = match &mut law {
            Law::OneDof(OneDofLaw::General(k), _) => {
                let at = GENERAL_GAIN_NAMES
                    .iter()
                    .position(|g| g.to_lowercase() == field)
                    .expect("a gain of the general law");
                &mut k[at]
            }
            Law::OneDof(OneDofLaw::Kappa { kappa, mass, kv, kp }, _) => match field {
                "kappa" => kappa,
                "mass" => mass,
                "kv" => kv,
                "kp" => kp,
                other => panic!("no kappa gain {other}"),
            },
            Law::Task(t) => match field {
                "k1" => &mut t.gains.k1[i],
                "k2" => &mut t.gains.k2[i],
                "k_mf" => &mut t.gains.k_mf[i],
                "k_sf" => &mut t.gains.k_sf[i],
                "m" => &mut t.impedance.as_mut().expect("an impedance").m[i],
                "b" => &mut t.impedance.as_mut().expect("an impedance").b[i],
                "c" => &mut t.impedance.as_mut().expect("an impedance").c[i],
                "lambda" => &mut t.impedance.as_mut().expect("an impedance").lambda[i],
                other => panic!("no task gain {other}"),
            },
            Law::Isomorphic(l) => match field {
                "g1" => &mut l.gains.g1[i],
                "g2" => &mut l.gains.g2[i],
                "g_mf" => &mut l.gains.g_mf[i],
                "g_sf" => &mut l.gains.g_sf[i],
                "b" => &mut l.virtual_arm.as_mut().expect("a virtual arm").b[i],
                "c" => &mut l.virtual_arm.as_mut().expect("a virtual arm").c[i],
                "lambda" => &mut l.virtual_arm.as_mut().expect("a virtual arm").lambda[i],
                other => panic!("no isomorphic gain {other}"),
            },
        };
        *slot = v;
    }
    law
}

/// `robot` with its last link's mass (a `Params` field where it is nonzero)
/// increased by half, in `names`/`values` and in the robot.
fn heavier(robot: &Robot, names: &[&str], values: &mut [f64]) -> Robot {
    let mut changed = robot.clone();
    let last = robot.joints.last().expect("a joint").name.clone();
    for (name, value) in names.iter().zip(values.iter_mut()) {
        if *name == format!("{last}_mass") {
            *value *= 1.5;
            changed.joints.last_mut().expect("a joint").link.mass = *value;
        }
    }
    changed
}

/// One arm's signals as the generated module `$m`'s `ArmSignals` (its
/// arrays of the arm's joint count).
macro_rules! arm_signals {
    ($m:ident, $x:expr) => {
        $m::ArmSignals {
            q: $x.q.clone().try_into().expect("the arm's joints"),
            qd: $x.qd.clone().try_into().expect("the arm's joints"),
            qdd: $x.qdd.clone().try_into().expect("the arm's joints"),
            wrench: $x.wrench,
        }
    };
}

macro_rules! pair_test {
    // `fused`: the pair is also in `pairs_fma_always` (its controller fused,
    // `mul_add` on every target), checked on the same states.
    ($name:ident $(, $fused:tt)?) => {
        #[test]
        fn $name() {
            use pairs::$name as generated;
            let spec = load(stringify!($name));
            let pair = spec.generic();
            let d = generated::DAMPING;
            assert_eq!(
                (d.w0, d.k0),
                (spec.damping.w0, spec.damping.k0),
                "the file's damping"
            );
            let damping = generated::Damping { w0: d.w0, k0: d.k0 };
            let mut rng = Rng::new(0x0BA5_1DE5);
            let zero = |robot: &Robot| Signals {
                q: vec![0.0; robot.dof()],
                qd: vec![0.0; robot.dof()],
                qdd: vec![0.0; robot.dof()],
                wrench: [0.0; 6],
            };
            let mut cases = vec![(zero(&spec.master), zero(&spec.slave))];
            for _ in 0..RANDOM_STATES {
                cases.push((signals(&mut rng, &spec.master), signals(&mut rng, &spec.slave)));
            }
            for (k, (m, s)) in cases.iter().enumerate() {
                let want = control(&pair, m, s).expect("the state fits the arms");
                let arm = |x: &Signals<f64>| arm_signals!(generated, x);
                let (gm, gs) = (arm(m), arm(s));
                let got = generated::control_with_damping(&gm, &gs, &damping);
                let what = format!("{} case {k}", stringify!($name));
                assert_close(
                    got.tau_master.as_slice(),
                    &want.master,
                    REL,
                    FLOOR,
                    &format!("{what}: master"),
                );
                assert_close(
                    got.tau_slave.as_slice(),
                    &want.slave,
                    REL,
                    FLOOR,
                    &format!("{what}: slave"),
                );
                assert_eq!(generated::control(&gm, &gs), got, "{what}: control uses DAMPING");
                $({
                    let _ = stringify!($fused);
                    use pairs_fma_always::$name as fused;
                    assert!(fused::CONTROL_FUSED > 0, "{what}: nothing fused");
                    let arm = |x: &Signals<f64>| arm_signals!(fused, x);
                    let got = fused::control_with_damping(&arm(m), &arm(s), &fused::Damping { w0: d.w0, k0: d.k0 });
                    let what = format!("{what} fused");
                    assert_close(got.tau_master.as_slice(), &want.master, REL, FLOOR, &format!("{what}: master"));
                    assert_close(got.tau_slave.as_slice(), &want.slave, REL, FLOOR, &format!("{what}: slave"));
                })?
            }
            // Runtime gains and parameters: the file's give the same torques;
            // changed gains (every one 1.3 times) and a heavier last link of
            // both arms give the generic law's for the changed pair.
            use pairs_runtime::$name as runtime;
            let (gains, mp, sp) = (
                runtime::Gains::default(),
                runtime::master::Params::default(),
                runtime::slave::Params::default(),
            );
            let scaled: Vec<f64> = gains.to_array().iter().map(|g| g * 1.3).collect();
            let mut mv = mp.to_array();
            let mut sv = sp.to_array();
            let mut changed = spec.clone();
            changed.law = with_gains(&spec.law, &runtime::Gains::NAMES, &scaled);
            changed.master = heavier(&spec.master, &runtime::master::Params::NAMES, &mut mv);
            changed.slave = heavier(&spec.slave, &runtime::slave::Params::NAMES, &mut sv);
            if let Law::Isomorphic(l) = &mut changed.law
                && let (Some(v), Law::Isomorphic(original)) = (&mut l.virtual_arm, &spec.law)
            {
                // The virtual arm's model stays the file's (it has no parameters).
                v.model = original
                    .virtual_arm
                    .as_ref()
                    .expect("a virtual arm")
                    .model
                    .clone();
            }
            let changed_pair = changed.generic();
            let new_gains = runtime::Gains::from_array(scaled.clone().try_into().expect("the gains' length"));
            let (new_mp, new_sp) = (
                runtime::master::Params::from_array(mv),
                runtime::slave::Params::from_array(sv),
            );
            let rd = runtime::Damping { w0: d.w0, k0: d.k0 };
            for (k, (m, s)) in cases.iter().enumerate().take(200) {
                let arm = |x: &Signals<f64>| arm_signals!(runtime, x);
                let (gm, gs) = (arm(m), arm(s));
                let what = format!("{} runtime case {k}", stringify!($name));
                let want = control(&pair, m, s).expect("fits");
                let got = runtime::control_with_damping(&gm, &gs, &gains, &mp, &sp, &rd);
                assert_close(
                    got.tau_master.as_slice(),
                    &want.master,
                    REL,
                    FLOOR,
                    &format!("{what}: master"),
                );
                assert_close(
                    got.tau_slave.as_slice(),
                    &want.slave,
                    REL,
                    FLOOR,
                    &format!("{what}: slave"),
                );
                let want = control(&changed_pair, m, s).expect("fits");
                let got = runtime::control_with_damping(&gm, &gs, &new_gains, &new_mp, &new_sp, &rd);
                assert_close(
                    got.tau_master.as_slice(),
                    &want.master,
                    REL,
                    FLOOR,
                    &format!("{what}, changed: master"),
                );
                assert_close(
                    got.tau_slave.as_slice(),
                    &want.slave,
                    REL,
                    FLOOR,
                    &format!("{what}, changed: slave"),
                );
            }
        }
    };
}

pair_test!(ch6_force_reflecting_servo);
pair_test!(ch6_force_reflection, fused);
pair_test!(ch6_kappa_0);
pair_test!(ch6_kappa_0_5);
pair_test!(ch6_kappa_0_8);
pair_test!(ch6_position_servo);
pair_test!(planar2_intervenient_no_acceleration);
pair_test!(planar2_isomorphic);
pair_test!(planar2_task, fused);
pair_test!(planar2_virtual);
pair_test!(planar2_virtual_no_acceleration);
pair_test!(planar2_virtual_no_force);
pair_test!(planar3_operator, fused);
pair_test!(puma560_stanford, fused);
pair_test!(slider1_force_reflecting_servo);
pair_test!(slider1_force_reflection);
pair_test!(slider1_general);
pair_test!(slider1_ideal_iii);
pair_test!(slider1_intervenient);
pair_test!(slider1_kappa);
pair_test!(slider1_no_acceleration);
pair_test!(slider1_no_force);
pair_test!(slider1_position_servo);

/// Every shipped pair file has a test above.
#[test]
fn every_pair_is_checked() {
    let tested = include_str!("pairs_match_generic.rs");
    let mut names: Vec<String> = std::fs::read_dir(workspace_root().join("robots/pairs"))
        .expect("robots/pairs")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .map(|p| p.file_stem().expect("a name").to_string_lossy().into_owned())
        .collect();
    names.sort();
    for name in names {
        let plain = format!("pair_test!({name});");
        let with_fused = format!("pair_test!({name}, fused);");
        assert!(
            tested.contains(&plain) || tested.contains(&with_fused),
            "robots/pairs/{name}.yaml has no test"
        );
    }
}

/// Whether a generated controller's source reads a signal of either arm
/// (`master.qdd[`, `slave.wrench[`, ...).
fn reads(source: &str, pair: &str, signal: &str) -> bool {
    let start = source.find(&format!("pub mod {pair} {{")).expect("the pair's module");
    let body = &source[start..];
    let end = body.find("pub fn control(").expect("its control function");
    let body = &body[..end];
    body.contains(&format!("master.{signal}[")) || body.contains(&format!("slave.{signal}["))
}

/// CONTROL.md 2.4's special cases, shipped as pair files: the generated
/// controller of `slider1_no_acceleration` reads no acceleration, that of
/// `slider1_no_force` no force, the general intervenient law both; their
/// counts say the same.
#[test]
fn the_special_cases_generate_no_such_term() {
    let source = symdyn::Builder::new()
        .generate_pairs(&[
            workspace_root().join("robots/pairs/slider1_intervenient.yaml"),
            workspace_root().join("robots/pairs/slider1_no_acceleration.yaml"),
            workspace_root().join("robots/pairs/slider1_no_force.yaml"),
        ])
        .expect("the pairs generate");
    assert!(reads(&source, "slider1_intervenient", "qdd") && reads(&source, "slider1_intervenient", "wrench"));
    assert!(!reads(&source, "slider1_no_acceleration", "qdd"));
    assert!(reads(&source, "slider1_no_acceleration", "wrench"));
    assert!(!reads(&source, "slider1_no_force", "wrench"));
    assert!(reads(&source, "slider1_no_force", "qdd"));
    macro_rules! total {
        ($pair:ident) => {{
            let c = pairs::$pair::CONTROL_COUNTS.total;
            c.mul + c.add + c.neg
        }};
    }
    let general = total!(slider1_intervenient);
    assert!(
        total!(slider1_no_acceleration) < general,
        "fewer operations without the acceleration terms"
    );
    assert!(
        total!(slider1_no_force) < general,
        "fewer operations without the force terms"
    );
}

/// The many-DOF special cases of CONTROL.md 2.6 and 2.7 (posture-dependent
/// force gains, written as their own forms of the laws): the generated
/// controllers of the `*_no_acceleration` pairs read no acceleration, the
/// `*_no_force` pair no force, the general laws both; the no-force law costs
/// fewer operations than the general one on the same arms (the
/// no-acceleration one solves with the virtual arm's inertia instead).
#[test]
fn the_many_dof_special_cases_generate_no_such_term() {
    let source = symdyn::Builder::new()
        .generate_pairs(&[
            workspace_root().join("robots/pairs/puma560_stanford.yaml"),
            workspace_root().join("robots/pairs/planar2_intervenient_no_acceleration.yaml"),
            workspace_root().join("robots/pairs/planar2_virtual.yaml"),
            workspace_root().join("robots/pairs/planar2_virtual_no_acceleration.yaml"),
            workspace_root().join("robots/pairs/planar2_virtual_no_force.yaml"),
        ])
        .expect("the pairs generate");
    for general in ["puma560_stanford", "planar2_virtual"] {
        assert!(
            reads(&source, general, "qdd") && reads(&source, general, "wrench"),
            "{general}"
        );
    }
    for pair in [
        "planar2_intervenient_no_acceleration",
        "planar2_virtual_no_acceleration",
    ] {
        assert!(!reads(&source, pair, "qdd"), "{pair} reads an acceleration");
        assert!(reads(&source, pair, "wrench"), "{pair} reads no force");
    }
    assert!(!reads(&source, "planar2_virtual_no_force", "wrench"));
    assert!(reads(&source, "planar2_virtual_no_force", "qdd"));
    macro_rules! total {
        ($pair:ident) => {{
            let c = pairs::$pair::CONTROL_COUNTS.total;
            c.mul + c.add + c.neg
        }};
    }
    let general = total!(planar2_virtual);
    assert!(total!(planar2_virtual_no_force) < general, "no force: fewer operations");
}
