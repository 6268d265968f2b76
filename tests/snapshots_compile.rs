//! The committed snapshots of the emitted code compile without warnings under
//! `#![deny(warnings)]` (every item is used, so dead-code analysis sees all of
//! it), and compute exactly what the generated crate computes.
#![deny(warnings)]

mod snapshot {
    pub mod puma560_folded {
        include!("../codegen/tests/snapshots/puma560_folded.rs");
    }
    pub mod puma560_runtime {
        include!("../codegen/tests/snapshots/puma560_runtime.rs");
    }
    pub mod stanford_folded {
        include!("../codegen/tests/snapshots/stanford_folded.rs");
    }
    pub mod stanford_runtime {
        include!("../codegen/tests/snapshots/stanford_runtime.rs");
    }
}

use symdyn_generated::{folded, runtime};

const Q: [f64; 6] = [0.3, -0.7, 0.2, 1.1, -0.4, 0.9];
const QD: [f64; 6] = [0.5, 1.0, -0.3, 0.2, -1.5, 0.7];
const QDD: [f64; 6] = [-1.0, 0.4, 2.0, 0.1, 0.3, -0.6];
const W: [f64; 6] = [3.0, -1.0, 2.0, 0.2, 0.1, -0.3];

/// Snapshot module `$a` against generated module `$b` (with their own `Params`).
macro_rules! same {
    ($a:path, $b:path $(, $sp:expr, $gp:expr)?) => {{
        use $a as s;
        use $b as g;
        assert_eq!(s::DOF, g::DOF);
        let (sp, gp) = (s::forward_kinematics(&Q $(, $sp)?), g::forward_kinematics(&Q $(, $gp)?));
        assert_eq!((sp.rotation, sp.position), (gp.rotation, gp.position));
        assert_eq!(s::jacobian(&Q $(, $sp)?), g::jacobian(&Q $(, $gp)?));
        assert_eq!(s::tip_velocity(&Q, &QD $(, $sp)?), g::tip_velocity(&Q, &QD $(, $gp)?));
        assert_eq!(s::jdot_qdot(&Q, &QD $(, $sp)?), g::jdot_qdot(&Q, &QD $(, $gp)?));
        assert_eq!(s::inverse_dynamics(&Q, &QD, &QDD, &W $(, $sp)?), g::inverse_dynamics(&Q, &QD, &QDD, &W $(, $gp)?));
        assert_eq!(
            s::inverse_dynamics_without_wrench(&Q, &QD, &QDD $(, $sp)?),
            g::inverse_dynamics_without_wrench(&Q, &QD, &QDD $(, $gp)?)
        );
        assert_eq!(s::mass_matrix(&Q $(, $sp)?), g::mass_matrix(&Q $(, $gp)?));
        let (su, gu) = (s::unified(&Q, &QD, &QDD, &W $(, $sp)?), g::unified(&Q, &QD, &QDD, &W $(, $gp)?));
        assert_eq!((su.pose.rotation, su.pose.position), (gu.pose.rotation, gu.pose.position));
        assert_eq!((su.jacobian, su.velocity, su.jdot_qdot, su.tau, su.mass_matrix), (gu.jacobian, gu.velocity, gu.jdot_qdot, gu.tau, gu.mass_matrix));
        let counts = [
            (s::FORWARD_KINEMATICS_COUNTS, g::FORWARD_KINEMATICS_COUNTS),
            (s::JACOBIAN_COUNTS, g::JACOBIAN_COUNTS),
            (s::TIP_VELOCITY_COUNTS, g::TIP_VELOCITY_COUNTS),
            (s::JDOT_QDOT_COUNTS, g::JDOT_QDOT_COUNTS),
            (s::INVERSE_DYNAMICS_COUNTS, g::INVERSE_DYNAMICS_COUNTS),
            (s::INVERSE_DYNAMICS_WITHOUT_WRENCH_COUNTS, g::INVERSE_DYNAMICS_WITHOUT_WRENCH_COUNTS),
            (s::MASS_MATRIX_COUNTS, g::MASS_MATRIX_COUNTS),
            (s::UNIFIED_COUNTS, g::UNIFIED_COUNTS),
            (s::REGRESSOR_COUNTS, g::REGRESSOR_COUNTS),
            (s::BASE_PARAMETER_VALUES_COUNTS, g::BASE_PARAMETER_VALUES_COUNTS),
        ];
        // The multiply-adds the fused functions compute as one `mul_add` each.
        let fused = [
            (s::FORWARD_KINEMATICS_FUSED, g::FORWARD_KINEMATICS_FUSED),
            (s::JACOBIAN_FUSED, g::JACOBIAN_FUSED),
            (s::TIP_VELOCITY_FUSED, g::TIP_VELOCITY_FUSED),
            (s::JDOT_QDOT_FUSED, g::JDOT_QDOT_FUSED),
            (s::INVERSE_DYNAMICS_FUSED, g::INVERSE_DYNAMICS_FUSED),
            (s::INVERSE_DYNAMICS_WITHOUT_WRENCH_FUSED, g::INVERSE_DYNAMICS_WITHOUT_WRENCH_FUSED),
            (s::MASS_MATRIX_FUSED, g::MASS_MATRIX_FUSED),
            (s::UNIFIED_FUSED, g::UNIFIED_FUSED),
            (s::RAC_FUSED, g::RAC_FUSED),
            (s::REGRESSOR_FUSED, g::REGRESSOR_FUSED),
            (s::BASE_PARAMETER_VALUES_FUSED, g::BASE_PARAMETER_VALUES_FUSED),
        ];
        for (a, b) in fused {
            assert_eq!(a, b);
        }
        assert!(s::INVERSE_DYNAMICS_FUSED > 0);
        assert_eq!(s::regressor(&Q, &QD, &QDD $(, $sp)?), g::regressor(&Q, &QD, &QDD $(, $gp)?));
        assert_eq!(s::base_parameter_values($($sp)?), g::base_parameter_values($($gp)?));
        assert_eq!(s::BASE_PARAMETERS, g::BASE_PARAMETERS);
        let (sr, gr) = (s::RAC_COUNTS, g::RAC_COUNTS);
        let parts = [
            (sr.kinematics, gr.kinematics),
            (sr.error, gr.error),
            (sr.solve, gr.solve),
            (sr.damped_solve, gr.damped_solve),
            (sr.dynamics, gr.dynamics),
            (sr.total, gr.total),
        ];
        for (a, b) in counts.into_iter().chain(parts) {
            assert_eq!([a.mul, a.add, a.neg, a.div, a.sqrt, a.trig], [b.mul, b.add, b.neg, b.div, b.sqrt, b.trig]);
        }
        // The control cycle, from a target off the pose at Q, with and without damping.
        let (st, gt) = (s::Target::at_rest(&sp), g::Target::at_rest(&gp));
        let shift = nalgebra::Vector3::new(0.05, -0.02, 0.01);
        let (st, gt) = (s::Target { position: st.position + shift, ..st }, g::Target { position: gt.position + shift, ..gt });
        let (sg, gg) = (s::Gains::critically_damped(10.0), g::Gains::critically_damped(10.0));
        let (a, b) = (s::rac(&Q, &QD, &W, &st, &sg $(, $sp)?), g::rac(&Q, &QD, &W, &gt, &gg $(, $gp)?));
        assert_eq!((a.tau, a.qdd, a.acceleration, a.error, a.manipulability, a.damping), (b.tau, b.qdd, b.acceleration, b.error, b.manipulability, b.damping));
        let (sd, gd) = (s::Damping { w0: 1e6, k0: 0.1 }, g::Damping { w0: 1e6, k0: 0.1 });
        let (a, b) = (
            s::rac_with_damping(&Q, &QD, &W, &st, &sg, &sd $(, $sp)?),
            g::rac_with_damping(&Q, &QD, &W, &gt, &gg, &gd $(, $gp)?),
        );
        assert!(a.damping > 0.0, "the damped solve");
        assert_eq!((a.tau, a.qdd, a.damping), (b.tau, b.qdd, b.damping));
        let j = [[2.0, 1.0], [0.5, 3.0]];
        let x: s::Solution<2> = s::solve(&j, &[1.0, 2.0], &s::Damping::NONE);
        assert_eq!(x.x, g::solve(&j, &[1.0, 2.0], &g::Damping::NONE).x);
        // By blocks: [[2, 0], [0.5, 3]] as two 1 x 1 blocks.
        let (b1, b2): (s::Block<1>, s::Block<1>) = (s::solve_block(&[[2.0]], &[1.0]), s::solve_block(&[[3.0]], &[2.0 - 0.5 * 0.5]));
        let lower = [[2.0, 0.0], [0.5, 3.0]];
        let y = s::solve_blocks([b1.x[0], b2.x[0]], b1.det * b2.det, &lower, &[1.0, 2.0], &s::Damping::DEFAULT);
        assert_eq!((y.x, y.manipulability), (g::solve(&lower, &[1.0, 2.0], &g::Damping::DEFAULT).x, 6.0));
    }};
}

#[test]
fn snapshots_compile_and_equal_the_generated_crate() {
    same!(snapshot::puma560_folded::puma560, folded::puma560);
    same!(snapshot::stanford_folded::stanford, folded::stanford);

    use snapshot::puma560_runtime::puma560 as sp;
    assert_eq!(sp::Params::NAMES, runtime::puma560::Params::NAMES);
    assert_eq!(sp::Params::LEN, runtime::puma560::Params::LEN);
    let (a, b) = (sp::Params::default(), runtime::puma560::Params::default());
    assert_eq!(a.to_array(), b.to_array());
    same!(sp, runtime::puma560, &sp::Params::from_array(a.to_array()), &b);

    use snapshot::stanford_runtime::stanford as ss;
    assert_eq!(ss::Params::NAMES, runtime::stanford::Params::NAMES);
    assert_eq!(ss::Params::LEN, runtime::stanford::Params::LEN);
    let (a, b) = (ss::Params::default(), runtime::stanford::Params::default());
    assert_eq!(a.to_array(), b.to_array());
    same!(ss, runtime::stanford, &ss::Params::from_array(a.to_array()), &b);
}
