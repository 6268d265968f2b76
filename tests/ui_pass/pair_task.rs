//! The pair macro's module compiles without warnings, and its controller is
//! the one `symdyn::Builder::compile_pairs` generated for the same pair file.
#![deny(warnings)]

symdyn_macros::pair!(path = "../../robots/pairs/planar2_task.yaml");

mod plain {
    symdyn_macros::pair!("../../robots/pairs/planar2_task.yaml");
}

use symdyn_generated::pairs::planar2_task as built;

fn main() {
    let zero = planar2_task::ArmSignals {
        q: [0.0; 2],
        qd: [0.0; 2],
        qdd: [0.0; 2],
        wrench: [0.0; 6],
    };
    let tau = planar2_task::control(&zero, &zero);
    assert!(tau.tau_master.iter().chain(tau.tau_slave.iter()).all(|t| t.is_finite()));
    assert_eq!(planar2_task::CONTROL_COUNTS, plain::planar2_task::CONTROL_COUNTS);
    assert_eq!((planar2_task::MASTER_DOF, planar2_task::SLAVE_DOF), (2, 2));
    let states = [
        ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0; 6]),
        ([0.3, -0.2], [0.5, 1.0], [-1.0, 2.0], [1.0, -2.0, 0.0, 0.0, 0.0, 0.5]),
        ([1.2, 0.7], [-0.4, 0.1], [0.2, 0.3], [0.0, 3.0, 0.0, 0.0, 0.0, -1.0]),
        ([-0.8, 2.1], [2.0, -1.5], [4.0, -3.0], [-5.0, 0.5, 0.0, 0.0, 0.0, 0.2]),
    ];
    for (k, (q, qd, qdd, wrench)) in states.iter().enumerate() {
        // The slave a little off the master, with the opposite wrench.
        let slave_q = [q[0] + 0.05, q[1] - 0.1];
        let slave_wrench = wrench.map(|w| -w);
        let ours = planar2_task::control(
            &planar2_task::ArmSignals { q: *q, qd: *qd, qdd: *qdd, wrench: *wrench },
            &planar2_task::ArmSignals { q: slave_q, qd: *qd, qdd: *qdd, wrench: slave_wrench },
        );
        let theirs = built::control(
            &built::ArmSignals { q: *q, qd: *qd, qdd: *qdd, wrench: *wrench },
            &built::ArmSignals { q: slave_q, qd: *qd, qdd: *qdd, wrench: slave_wrench },
        );
        assert_eq!(ours.tau_master.as_slice(), theirs.tau_master.as_slice(), "state {k}: master");
        assert_eq!(ours.tau_slave.as_slice(), theirs.tau_slave.as_slice(), "state {k}: slave");
        let again = plain::planar2_task::control(
            &plain::planar2_task::ArmSignals { q: *q, qd: *qd, qdd: *qdd, wrench: *wrench },
            &plain::planar2_task::ArmSignals { q: slave_q, qd: *qd, qdd: *qdd, wrench: slave_wrench },
        );
        assert_eq!(again.tau_master.as_slice(), ours.tau_master.as_slice(), "state {k}: plain form");
    }
}
