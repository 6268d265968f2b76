//! The generated controller `control_with_damping` of every pair in
//! robots/pairs/ equals the generic law `symdyn::control::bilateral::control`
//! on 1,000 random states of both arms plus the zero state (singular for
//! most task Jacobians, so the damped solve is exercised), with the pair
//! file's damping; and `control` is `control_with_damping` with it.

use symdyn::PairSpec;
use symdyn::control::bilateral::{Signals, control};
use symdyn::{JointKind, Robot};
use symdyn_generated::pairs;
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

macro_rules! pair_test {
    ($name:ident) => {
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
                let arm = |x: &Signals<f64>| generated::ArmSignals {
                    q: x.q.clone().try_into().expect("the arm's joints"),
                    qd: x.qd.clone().try_into().expect("the arm's joints"),
                    qdd: x.qdd.clone().try_into().expect("the arm's joints"),
                    wrench: x.wrench,
                };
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
            }
        }
    };
}

pair_test!(planar2_isomorphic);
pair_test!(planar2_task);
pair_test!(planar2_virtual);
pair_test!(planar3_operator);
pair_test!(puma560_stanford);
pair_test!(slider1_force_reflecting_servo);
pair_test!(slider1_force_reflection);
pair_test!(slider1_general);
pair_test!(slider1_ideal_iii);
pair_test!(slider1_intervenient);
pair_test!(slider1_kappa);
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
        assert!(
            tested.contains(&format!("pair_test!({name});")),
            "robots/pairs/{name}.yaml has no test"
        );
    }
}
