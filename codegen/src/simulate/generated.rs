//! Generated code in the simulation's loop: a pair module's `control` as a
//! [`Controller`](crate::simulate::Controller) and a robot module's
//! `unified` as an [`ArmDynamics`](crate::simulate::ArmDynamics), for
//! [`simulate_with`](crate::simulate::simulate_with). The modules are the
//! ones `symdyn::Builder`, `robot!()` / `pair!()` or `symdyn emit` write;
//! these macros only adapt their fixed-size signatures to the plant's
//! slices (the plant checks the joint counts before the first call).

/// A generated pair module's controller as a boxed
/// [`Controller`](crate::simulate::Controller).
///
/// `generated_controller!(my_pairs::planar2_task)` for a pair generated with
/// folded parameters; `generated_controller!(my_pairs::planar2_task, gains,
/// master_params, slave_params)` for one generated with `params: runtime`
/// (the values are moved into the closure; scale the `*_mass` and
/// `*_inertia_*` fields of the `Params` to simulate model errors).
///
/// ```ignore
/// let mut law = symdyn::generated_controller!(pairs::planar2_task);
/// let plant = symdyn::simulate::Plant {
///     master: symdyn::generated_arm!(robots::planar2_ch5_master),
///     slave: symdyn::generated_arm!(robots::planar2_ch5_slave),
///     operator: Some(symdyn::generated_arm!(robots::operator2)),
/// };
/// let run = symdyn::simulate::simulate_with(&spec, plant, &mut *law, &mut |_, _| {})?;
/// ```
#[macro_export]
macro_rules! generated_controller {
    ($($module:ident)::+) => {
        $crate::generated_controller!(@closure [$($module)::+] [])
    };
    ($($module:ident)::+, $gains:expr, $master:expr, $slave:expr) => {{
        let (gains, master, slave) = ($gains, $master, $slave);
        $crate::generated_controller!(@closure [$($module)::+] [&gains, &master, &slave])
    }};
    (@closure [$($module:ident)::+] [$($arg:expr),*]) => {
        ::std::boxed::Box::new(
            move |m: &$crate::control::bilateral::Signals<f64>, s: &$crate::control::bilateral::Signals<f64>| {
                let arm = |x: &$crate::control::bilateral::Signals<f64>| $($module)::+::ArmSignals {
                    q: ::core::array::from_fn(|i| x.q[i]),
                    qd: ::core::array::from_fn(|i| x.qd[i]),
                    qdd: ::core::array::from_fn(|i| x.qdd[i]),
                    wrench: x.wrench,
                };
                let c = $($module)::+::control(&arm(m), &arm(s) $(, $arg)*);
                ::core::option::Option::Some($crate::control::bilateral::Torques {
                    master: c.tau_master.iter().copied().collect(),
                    slave: c.tau_slave.iter().copied().collect(),
                })
            },
        ) as ::std::boxed::Box<$crate::simulate::Controller<'static>>
    };
}

/// A generated robot module (folded parameters) as a boxed
/// [`ArmDynamics`](crate::simulate::ArmDynamics): one call of its `unified`
/// per state (pose, Jacobian, `J qd`, `Jdot qd`, `h(q, qd)` and `M(q)`).
/// See [`generated_controller!`](crate::generated_controller) for an example.
#[macro_export]
macro_rules! generated_arm {
    ($($module:ident)::+) => {{
        struct GeneratedArm;
        impl $crate::simulate::ArmDynamics for GeneratedArm {
            fn dof(&self) -> usize {
                $($module)::+::DOF
            }
            fn state(&self, q: &[f64], qd: &[f64]) -> $crate::simulate::ArmState {
                const N: usize = $($module)::+::DOF;
                let u = $($module)::+::unified(
                    &::core::array::from_fn(|i| q[i]),
                    &::core::array::from_fn(|i| qd[i]),
                    &[0.0; N],
                    &[0.0; 6],
                );
                $crate::simulate::ArmState {
                    position: [u.pose.position.x, u.pose.position.y, u.pose.position.z],
                    rotation: ::core::array::from_fn(|r| ::core::array::from_fn(|c| u.pose.rotation[(r, c)])),
                    jacobian: (0..N).map(|c| ::core::array::from_fn(|r| u.jacobian[(r, c)])).collect(),
                    velocity: ::core::array::from_fn(|r| u.velocity[r]),
                    jdot_qdot: ::core::array::from_fn(|r| u.jdot_qdot[r]),
                    bias: u.tau.iter().copied().collect(),
                    mass: (0..N * N).map(|k| u.mass_matrix[(k / N, k % N)]).collect(),
                }
            }
        }
        ::std::boxed::Box::new(GeneratedArm) as ::std::boxed::Box<dyn $crate::simulate::ArmDynamics>
    }};
}
