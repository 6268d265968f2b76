//! The macro reads a URDF file (the path ends in `.urdf`), with its `tip` option.
#![deny(warnings)]

symdyn_macros::robot!("../../robots/urdf/ur5.urdf");

mod panda_arm {
    symdyn_macros::robot!(path = "../../robots/urdf/panda.urdf", tip = "panda_link8");
}

fn main() {
    assert_eq!(ur5::DOF, 6);
    assert_eq!(panda_arm::panda::DOF, 7);
    let pose = panda_arm::panda::forward_kinematics(&[0.0; 7]);
    // Franka's flange at q = 0: 0.088 m forward, 0.333 + 0.316 + 0.384 - 0.107 m up.
    assert!((pose.position[0] - 0.088).abs() < 1e-12 && (pose.position[2] - 0.926).abs() < 1e-12);
}
