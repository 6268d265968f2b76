//! The pair macro's module compiles without warnings, and its controller is
//! the one `symdyn::Builder::compile_pairs` generated for the same pair file.
#![deny(warnings)]

symdyn_macros::pair!(path = "../../robots/pairs/planar2_task.yaml");

mod plain {
    symdyn_macros::pair!("../../robots/pairs/planar2_task.yaml");
}

use symdyn_generated::pairs::planar2_task as built;

type Arm = ([f64; 2], [f64; 2], [f64; 2], [f64; 6]);

/// Both arms' torques, master's first, by the `control` of the module `$m`.
macro_rules! control {
    ($($m:ident)::+, $master:expr, $slave:expr) => {{
        let arm = |(q, qd, qdd, wrench): Arm| $($m)::+::ArmSignals { q, qd, qdd, wrench };
        let tau = $($m)::+::control(&arm($master), &arm($slave));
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
    }
}
