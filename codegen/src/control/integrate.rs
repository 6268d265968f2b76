//! Simulating a controlled arm: the classical fourth-order Runge-Kutta step,
//! and a closed loop of a plant (the generic forward dynamics of a model) and
//! a controller that returns joint torques.

use crate::recursions::forward::forward_dynamics;
use crate::recursions::{Model, Wrench};

/// One step of size `h` from `x` at time `t` of `x' = f(t, x)`.
pub fn rk4(f: &mut impl FnMut(f64, &[f64]) -> Vec<f64>, t: f64, x: &[f64], h: f64) -> Vec<f64> {
    let axpy = |x: &[f64], k: &[f64], a: f64| -> Vec<f64> { x.iter().zip(k).map(|(x, k)| x + a * k).collect() };
    let k1 = f(t, x);
    let k2 = f(t + h / 2.0, &axpy(x, &k1, h / 2.0));
    let k3 = f(t + h / 2.0, &axpy(x, &k2, h / 2.0));
    let k4 = f(t + h, &axpy(x, &k3, h));
    x.iter()
        .enumerate()
        .map(|(i, x)| x + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
        .collect()
}

/// When the controller runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// At every stage of every RK4 step: the continuous-time closed loop,
    /// integrated to the RK4 step's accuracy.
    Continuous,
    /// Once per step, its torque held over the step (a digital controller
    /// sampling at `1 / h`).
    Sampled,
}

/// A controller: `(t, q, qd) -> tau`.
pub type Controller<'a> = dyn FnMut(f64, &[f64], &[f64]) -> Vec<f64> + 'a;

/// The wrench the tool applies to the environment: `(t, q, qd) -> [fx, fy, fz, nx, ny, nz]`.
pub type Environment<'a> = dyn FnMut(f64, &[f64], &[f64]) -> [f64; 6] + 'a;

/// The arm's state after each step.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Joint positions.
    pub q: Vec<f64>,
    /// Joint velocities.
    pub qd: Vec<f64>,
}

/// Simulates `plant` from `(q0, qd0)` for `steps` RK4 steps of `h` under
/// `controller(t, q, qd) -> tau`, with the tool applying `wrench(t, q, qd)`
/// to the environment; the samples at `t = 0, h, 2h, ...` (`steps + 1` of
/// them). Stops early, with the samples so far, if the state stops being finite.
#[allow(clippy::too_many_arguments)]
pub fn closed_loop(
    plant: &Model<f64>,
    q0: &[f64],
    qd0: &[f64],
    h: f64,
    steps: usize,
    control: Control,
    controller: &mut Controller,
    wrench: &mut Environment,
) -> Vec<Sample> {
    let n = q0.len();
    let mut x: Vec<f64> = q0.iter().chain(qd0).copied().collect();
    let mut out = vec![Sample {
        t: 0.0,
        q: q0.to_vec(),
        qd: qd0.to_vec(),
    }];
    for k in 0..steps {
        let t = k as f64 * h;
        let held = match control {
            Control::Sampled => Some(controller(t, &x[..n], &x[n..])),
            Control::Continuous => None,
        };
        let mut f = |t: f64, s: &[f64]| -> Vec<f64> {
            let (q, qd) = s.split_at(n);
            let tau = match &held {
                Some(tau) => tau.clone(),
                None => controller(t, q, qd),
            };
            let w = Wrench::from_array(wrench(t, q, qd));
            let qdd = forward_dynamics(plant, q, qd, &tau, Some(&w));
            qd.iter().chain(&qdd).copied().collect()
        };
        x = rk4(&mut f, t, &x, h);
        if x.iter().any(|v| !v.is_finite()) {
            break;
        }
        out.push(Sample {
            t: t + h,
            q: x[..n].to_vec(),
            qd: x[n..].to_vec(),
        });
    }
    out
}
