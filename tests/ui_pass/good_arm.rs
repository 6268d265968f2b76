//! The macro's modules compile without warnings and run.
#![deny(warnings)]

symdyn_macros::robot!("../ui/good.yaml");

mod runtime {
    symdyn_macros::robot!(path = "../ui/good.yaml", frames = dh, params = runtime);
}

mod trig {
    symdyn_macros::robot!(path = "../ui/good.yaml", trig_inputs = true);
}

fn main() {
    let tau = good_arm::inverse_dynamics(&[0.3], &[1.0], &[2.0], &[0.0; 6]);
    let params = runtime::good_arm::Params::default();
    let same = runtime::good_arm::inverse_dynamics(&[0.3], &[1.0], &[2.0], &[0.0; 6], &params);
    assert_eq!(tau, same);
    let (s, c) = trig::good_arm::sin_cos([0.3]);
    let supplied = trig::good_arm::inverse_dynamics_trig(&s, &c, &[0.3], &[1.0], &[2.0], &[0.0; 6]);
    assert_eq!(tau, supplied);
    assert_eq!(good_arm::DOF, 1);
}
