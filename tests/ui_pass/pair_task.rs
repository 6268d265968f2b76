//! The pair macro's module compiles without warnings, and its controller is
//! the one `symdyn::Builder::compile_pairs` generated for the same pair file,
//! with folded and with runtime parameters.
#![deny(warnings)]

symdyn_macros::pair!(path = "../../robots/pairs/planar2_task.yaml");

mod plain {
    symdyn_macros::pair!("../../robots/pairs/planar2_task.yaml");
}

mod runtime {
    symdyn_macros::pair!(path = "../../robots/pairs/planar2_task.yaml", params = runtime);
}

use symdyn_generated::pairs::planar2_task as built;
use symdyn_generated::pairs_runtime::planar2_task as built_runtime;

type Arm = ([f64; 2], [f64; 2], [f64; 2], [f64; 6]);

/// Both arms' torques, master's first, by the `control` of the module `$m`.
macro_rules! control {
    ($($m:ident)::+, $master:expr, $slave:expr) => {{
        let arm = |(q, qd, qdd, wrench): Arm| $($m)::+::ArmSignals { q, qd, qdd, wrench };
        let tau = $($m)::+::control(&arm($master), &arm($slave));
        [tau.tau_master.as_slice(), tau.tau_slave.as_slice()].concat()
    }};
}

/// The same with runtime parameters: the file's gains and parameters.
macro_rules! control_runtime {
    ($($m:ident)::+, $master:expr, $slave:expr) => {{
        let arm = |(q, qd, qdd, wrench): Arm| $($m)::+::ArmSignals { q, qd, qdd, wrench };
        let tau = $($m)::+::control(
            &arm($master),
            &arm($slave),
            &$($m)::+::Gains::FILE,
            &$($m)::+::master::Params::default(),
            &$($m)::+::slave::Params::default(),
        );
        [tau.tau_master.as_slice(), tau.tau_slave.as_slice()].concat()
    }};
}

fn main() {
    assert_eq!((planar2_task::MASTER_DOF, planar2_task::SLAVE_DOF), (2, 2));
    let zero: Arm = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 6]);
    let tau = control!(planar2_task, zero, zero);
    assert!(tau.iter().all(|t| t.is_finite()), "{tau:?}");
    // Each module has its own types: compare what they print.
    let counts = format!("{:?}", planar2_task::CONTROL_COUNTS);
    assert_eq!(counts, format!("{:?}", built::CONTROL_COUNTS));
    assert_eq!(counts, format!("{:?}", plain::planar2_task::CONTROL_COUNTS));
    assert_eq!(
        format!("{:?}", runtime::planar2_task::CONTROL_COUNTS),
        format!("{:?}", built_runtime::CONTROL_COUNTS)
    );
    let masters: [Arm; 4] = [
        zero,
        ([0.3, -0.2], [0.5, 1.0], [-1.0, 2.0], [1.0, -2.0, 0.0, 0.0, 0.0, 0.5]),
        ([1.2, 0.7], [-0.4, 0.1], [0.2, 0.3], [0.0, 3.0, 0.0, 0.0, 0.0, -1.0]),
        ([-0.8, 2.1], [2.0, -1.5], [4.0, -3.0], [-5.0, 0.5, 0.0, 0.0, 0.0, 0.2]),
    ];
    for (k, master) in masters.into_iter().enumerate() {
        // The slave a little off the master, with the opposite wrench.
        let (q, qd, qdd, wrench) = master;
        let slave: Arm = ([q[0] + 0.05, q[1] - 0.1], qd, qdd, wrench.map(|w| -w));
        let ours = control!(planar2_task, master, slave);
        assert_eq!(ours, control!(built, master, slave), "state {k}");
        assert_eq!(
            ours,
            control!(plain::planar2_task, master, slave),
            "state {k}: plain form"
        );
        let with_params = control_runtime!(runtime::planar2_task, master, slave);
        assert_eq!(with_params, control_runtime!(built_runtime, master, slave), "state {k}: runtime");
        // The runtime module with the file's values is the folded one, to round-off.
        for (a, b) in with_params.iter().zip(&ours) {
            assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "state {k}: runtime {a} against folded {b}");
        }
    }
}
