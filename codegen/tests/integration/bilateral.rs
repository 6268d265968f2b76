//! The designed closed-loop properties of the master-slave laws (CONTROL.md 3).
//!
//! CONTROL.md 3's numerical method, on real arms with exact models: at a
//! random state `(q, qd)` of both arms, the law's torques are affine in the
//! measured `qdd_m, qdd_s, f_m, f_s`, so [`close`] reads that affine map off
//! [`bilateral::control`] (a base point and unit perturbations) and solves it
//! together with
//!
//! - the arms, (5.1) `tau_m = M_m qdd_m + h_m - J_m^T f_m` and (5.2) `tau_s =
//!   M_s qdd_s + h_s + J_s^T f_s` (`M`, `h`, `J`, `Jdot qd` from
//!   `symdyn::recursions`);
//! - an operator `f_m = F - L_op xdd_m` and an environment
//!   `f_s = L_env xdd_s + c'` (random SPD 6 x 6 `L`s on the full 6-D `xdd`, so
//!   the measured wrenches have all six components, also those outside a
//!   smaller task),
//!
//! for `(qdd_m, qdd_s, f_m, f_s)` (one step of refinement against the
//! equations evaluated directly). The law evaluated directly at the solution
//! is checked to reproduce the arm equations (so the affine reading is
//! exact), and then the property the law claims is checked to [`TOL`]
//! relative to the magnitudes of the terms it compares. Each test prints the
//! largest relative residual per property (`--nocapture`).

use nalgebra::{DMatrix, DVector};
use symdyn::control::Task;
use symdyn::control::bilateral::{
    self, Correspondence, Impedance, IsomorphicLaw, JointGains, Law, OneDofLaw, Pair, Scale, Signals, SpecialCase,
    TaskGains, TaskLaw, VirtualArm, control,
};
use symdyn::control::rac::orientation_error;
use symdyn::control::solve::Damping;
use symdyn::recursions::jacobian::{jacobian, jdot_qdot, tip_velocity};
use symdyn::recursions::kinematics::forward_kinematics;
use symdyn::recursions::mass_matrix::{bias, mass_matrix};
use symdyn::recursions::{Mat3, Model, Pose, Vec3};
use symdyn::{Robot, TaskComponent};

use super::helpers::{Rng, load, numeric, random_state, workspace_root};

/// The relative tolerance of every designed property.
const TOL: f64 = 1e-9;

/// Random states accepted per case.
const STATES: usize = 20;

fn robot(name: &str) -> Robot {
    load(&workspace_root().join(format!("robots/{name}.yaml")))
}

/// `robot` with every link's mass and inertia scaled by its own random
/// factor, and (if `viscous`) random viscous friction: the same kinematics,
/// other dynamics.
fn reweighted(robot: &Robot, rng: &mut Rng, factors: [f64; 2], viscous: bool) -> Robot {
    let mut r = robot.clone();
    for j in &mut r.joints {
        let k = rng.uniform(factors[0], factors[1]);
        j.link.mass *= k;
        for row in &mut j.link.inertia {
            for x in row {
                *x *= k;
            }
        }
        if viscous {
            j.viscous = rng.uniform(0.1, 0.8);
        }
    }
    r
}

/// One arm's exact model terms at its state.
struct Arm {
    q: Vec<f64>,
    qd: Vec<f64>,
    mass: DMatrix<f64>,
    bias: DVector<f64>,
    /// The 6 x n Jacobian.
    jac: DMatrix<f64>,
    jdot_qdot: DVector<f64>,
    velocity: [f64; 6],
    pose: Pose<f64>,
}

impl Arm {
    fn at(model: &Model<f64>, q: &[f64], qd: &[f64]) -> Arm {
        let n = q.len();
        let m = mass_matrix(model, q);
        let rows = jacobian(model, q).rows();
        Arm {
            q: q.to_vec(),
            qd: qd.to_vec(),
            mass: DMatrix::from_fn(n, n, |r, c| m[r][c]),
            bias: DVector::from_vec(bias(model, q, qd)),
            jac: DMatrix::from_fn(6, n, |r, c| rows[r][c]),
            jdot_qdot: DVector::from_row_slice(&jdot_qdot(model, q, qd)),
            velocity: tip_velocity(model, q, qd),
            pose: forward_kinematics(model, q),
        }
    }

    fn n(&self) -> usize {
        self.q.len()
    }

    /// `xdd = J qdd + Jdot qd`.
    fn acceleration(&self, qdd: &[f64]) -> [f64; 6] {
        let x = &self.jac * DVector::from_column_slice(qdd) + &self.jdot_qdot;
        std::array::from_fn(|k| x[k])
    }

    /// `J^T w`.
    fn joint_force(&self, w: &[f64; 6]) -> Vec<f64> {
        (self.jac.transpose() * DVector::from_column_slice(w))
            .iter()
            .copied()
            .collect()
    }

    /// `|det J_t|` of the task rows (square), `sqrt(det(J_t J_t^T))` (wide).
    fn manipulability(&self, task: &Task) -> f64 {
        let rows: Vec<usize> = task.rows().to_vec();
        let jt = DMatrix::from_fn(rows.len(), self.n(), |r, c| self.jac[(rows[r], c)]);
        if rows.len() == self.n() {
            jt.determinant().abs()
        } else {
            (&jt * jt.transpose()).determinant().max(0.0).sqrt()
        }
    }
}

/// The operator and the environment as impedances on the full 6-D motion.
struct Surroundings {
    l_op: DMatrix<f64>,
    push: DVector<f64>,
    l_env: DMatrix<f64>,
    offset: DVector<f64>,
}

fn random_spd(rng: &mut Rng, n: usize, size: f64) -> DMatrix<f64> {
    let a = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0));
    (&a * a.transpose()) * size + DMatrix::identity(n, n) * (0.2 * size)
}

impl Surroundings {
    fn random(rng: &mut Rng) -> Surroundings {
        Surroundings {
            l_op: random_spd(rng, 6, 2.0),
            push: DVector::from_vec(rng.vec(6, -20.0, 20.0)),
            l_env: random_spd(rng, 6, 5.0),
            offset: DVector::from_vec(rng.vec(6, -20.0, 20.0)),
        }
    }
}

/// The solved closed loop.
struct Loop {
    qdd_m: Vec<f64>,
    qdd_s: Vec<f64>,
    f_m: [f64; 6],
    f_s: [f64; 6],
    xdd_m: [f64; 6],
    xdd_s: [f64; 6],
}

fn add_block(a: &mut DMatrix<f64>, (r0, c0): (usize, usize), block: &DMatrix<f64>, sign: f64) {
    for r in 0..block.nrows() {
        for c in 0..block.ncols() {
            a[(r0 + r, c0 + c)] += sign * block[(r, c)];
        }
    }
}

/// The law's torques when the arms measure `qdd_m, qdd_s, f_m, f_s` = `z`
/// (in that order), the sensors reporting the wrench components `measured`
/// only (the others read 0).
fn law_torques(pair: &Pair, m: &Arm, s: &Arm, measured: &[usize], z: &[f64]) -> Vec<f64> {
    let (nm, ns) = (m.n(), s.n());
    let wrench =
        |off: usize| -> [f64; 6] { std::array::from_fn(|k| if measured.contains(&k) { z[off + k] } else { 0.0 }) };
    let master = Signals {
        q: m.q.clone(),
        qd: m.qd.clone(),
        qdd: z[..nm].to_vec(),
        wrench: wrench(nm + ns),
    };
    let slave = Signals {
        q: s.q.clone(),
        qd: s.qd.clone(),
        qdd: z[nm..nm + ns].to_vec(),
        wrench: wrench(nm + ns + 6),
    };
    let t = bilateral::control(pair, &master, &slave).expect("the law runs on this pair");
    assert_eq!((t.master.len(), t.slave.len()), (nm, ns));
    t.master.into_iter().chain(t.slave).collect()
}

/// Largest |entry| of `pieces`.
fn magnitude(pieces: &[&[f64]]) -> f64 {
    pieces.iter().flat_map(|p| p.iter()).fold(0.0f64, |a, x| a.max(x.abs()))
}

/// max |residual| over the largest |piece| the property compares.
fn relative(residual: &[f64], pieces: &[&[f64]]) -> f64 {
    let r = residual.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    r / magnitude(pieces).max(f64::MIN_POSITIVE)
}

/// The largest relative residual per property, asserted at [`TOL`] as seen.
#[derive(Default)]
struct Worst(Vec<(String, f64)>);

impl Worst {
    fn see(&mut self, property: &str, residual: f64, context: &str) {
        assert!(
            residual <= TOL,
            "{property}: relative residual {residual:e} > {TOL:e} ({context})"
        );
        self.record(property, residual);
    }

    fn record(&mut self, property: &str, residual: f64) {
        match self.0.iter_mut().find(|(p, _)| p == property) {
            Some((_, w)) => *w = w.max(residual),
            None => self.0.push((property.to_string(), residual)),
        }
    }

    fn get(&self, property: &str) -> f64 {
        self.0.iter().find(|(p, _)| p == property).map_or(0.0, |(_, w)| *w)
    }

    fn report(&self, test: &str) {
        for (p, w) in &self.0 {
            eprintln!("{test}: {p}: largest relative residual {w:.2e}");
        }
    }
}

/// The closed loop's equations evaluated directly at `z`: the law's torques
/// less the arms' (5.1)-(5.2), then the operator's and the environment's
/// equations, each as "left side - right side" (the rows of `A z - b`).
fn loop_residual(pair: &Pair, m: &Arm, s: &Arm, world: &Surroundings, measured: &[usize], z: &[f64]) -> Vec<f64> {
    let (nm, ns) = (m.n(), s.n());
    let na = nm + ns;
    let law = law_torques(pair, m, s, measured, z);
    let (qdd_m, qdd_s) = (
        DVector::from_column_slice(&z[..nm]),
        DVector::from_column_slice(&z[nm..na]),
    );
    let (f_m, f_s) = (
        DVector::from_column_slice(&z[na..na + 6]),
        DVector::from_column_slice(&z[na + 6..]),
    );
    let arm_m = &m.mass * &qdd_m + &m.bias - m.jac.transpose() * &f_m;
    let arm_s = &s.mass * &qdd_s + &s.bias + s.jac.transpose() * &f_s;
    let op = &f_m + &world.l_op * (&m.jac * &qdd_m + &m.jdot_qdot) - &world.push;
    let env = &f_s - &world.l_env * (&s.jac * &qdd_s + &s.jdot_qdot) - &world.offset;
    let mut r: Vec<f64> = (0..nm).map(|i| law[i] - arm_m[i]).collect();
    r.extend((0..ns).map(|i| law[nm + i] - arm_s[i]));
    r.extend(op.iter().chain(env.iter()));
    r
}

/// Solves the closed loop of `pair`'s law with the arms and `world`, and
/// checks that the law evaluated at the solution gives the arms' torques.
fn close(pair: &Pair, m: &Arm, s: &Arm, world: &Surroundings, measured: &[usize], worst: &mut Worst) -> Loop {
    let (nm, ns) = (m.n(), s.n());
    let (na, nz) = (nm + ns, nm + ns + 12);
    let (fm0, fs0) = (na, na + 6);
    let base = law_torques(pair, m, s, measured, &vec![0.0; nz]);
    let mut a = DMatrix::zeros(nz, nz);
    let mut b = DVector::zeros(nz);
    for k in 0..nz {
        let mut z = vec![0.0; nz];
        z[k] = 1.0;
        let t = law_torques(pair, m, s, measured, &z);
        for r in 0..na {
            a[(r, k)] = t[r] - base[r];
        }
    }
    // (5.1): law = M_m qdd_m + h_m - J_m^T f_m;  (5.2): law = M_s qdd_s + h_s + J_s^T f_s.
    add_block(&mut a, (0, 0), &m.mass, -1.0);
    add_block(&mut a, (0, fm0), &m.jac.transpose(), 1.0);
    add_block(&mut a, (nm, nm), &s.mass, -1.0);
    add_block(&mut a, (nm, fs0), &s.jac.transpose(), -1.0);
    for r in 0..nm {
        b[r] = m.bias[r] - base[r];
    }
    for r in 0..ns {
        b[nm + r] = s.bias[r] - base[nm + r];
    }
    // Operator: f_m + L_op J_m qdd_m = F - L_op Jdot_m qd_m.
    add_block(&mut a, (fm0, 0), &(&world.l_op * &m.jac), 1.0);
    add_block(&mut a, (fm0, fm0), &DMatrix::identity(6, 6), 1.0);
    let rhs = &world.push - &world.l_op * &m.jdot_qdot;
    // Environment: f_s - L_env J_s qdd_s = c' + L_env Jdot_s qd_s.
    add_block(&mut a, (fs0, nm), &(&world.l_env * &s.jac), -1.0);
    add_block(&mut a, (fs0, fs0), &DMatrix::identity(6, 6), 1.0);
    let rhs_env = &world.offset + &world.l_env * &s.jdot_qdot;
    for k in 0..6 {
        b[fm0 + k] = rhs[k];
        b[fs0 + k] = rhs_env[k];
    }
    let lu = a.lu();
    let mut z: Vec<f64> = lu
        .solve(&b)
        .expect("the closed loop is non-singular")
        .iter()
        .copied()
        .collect();
    // One step of refinement against the equations evaluated directly (the
    // differences that built A round at the size of the base torques): it
    // takes the residuals of the properties from ~1e-10 to ~1e-11 near
    // singular postures.
    let r = DVector::from_vec(loop_residual(pair, m, s, world, measured, &z));
    let dz = lu.solve(&r).expect("the closed loop is non-singular");
    for k in 0..nz {
        z[k] -= dz[k];
    }
    let lp = Loop {
        qdd_m: z[..nm].to_vec(),
        qdd_s: z[nm..na].to_vec(),
        f_m: std::array::from_fn(|k| z[fm0 + k]),
        f_s: std::array::from_fn(|k| z[fs0 + k]),
        xdd_m: m.acceleration(&z[..nm]),
        xdd_s: s.acceleration(&z[nm..na]),
    };
    // The law itself at the solution against the arm equations.
    let law = law_torques(pair, m, s, measured, &z);
    let inertial = |arm: &Arm, qdd: &[f64]| -> Vec<f64> {
        (&arm.mass * DVector::from_column_slice(qdd) + &arm.bias)
            .iter()
            .copied()
            .collect()
    };
    let (im, is) = (inertial(m, &lp.qdd_m), inertial(s, &lp.qdd_s));
    let (jfm, jfs) = (m.joint_force(&lp.f_m), s.joint_force(&lp.f_s));
    let arms: Vec<f64> = (0..nm)
        .map(|i| im[i] - jfm[i])
        .chain((0..ns).map(|i| is[i] + jfs[i]))
        .collect();
    let residual: Vec<f64> = law.iter().zip(&arms).map(|(x, y)| x - y).collect();
    worst.see(
        "closed loop: the law at the solution = the arm equations",
        relative(&residual, &[&law, &im, &is, &jfm, &jfs]),
        "",
    );
    let op: Vec<f64> = (0..6)
        .map(|k| lp.f_m[k] - world.push[k] + (0..6).map(|c| world.l_op[(k, c)] * lp.xdd_m[c]).sum::<f64>())
        .collect();
    let env: Vec<f64> = (0..6)
        .map(|k| lp.f_s[k] - world.offset[k] - (0..6).map(|c| world.l_env[(k, c)] * lp.xdd_s[c]).sum::<f64>())
        .collect();
    worst.see(
        "closed loop: operator and environment",
        relative(&[op, env].concat(), &[&lp.f_m, &lp.f_s, world.push.as_slice()]),
        "",
    );
    lp
}

/// Rodrigues: the rotation by `phi` about the unit axis `k`.
fn axis_angle(k: [f64; 3], phi: f64) -> Mat3<f64> {
    let (s, c) = phi.sin_cos();
    let v = 1.0 - c;
    let [x, y, z] = k;
    Mat3::from_rows([
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
        [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
        [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
    ])
}

fn random_turn(rng: &mut Rng, largest: f64) -> Mat3<f64> {
    loop {
        let v = rng.vec(3, -1.0, 1.0);
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 && n <= 1.0 {
            return axis_angle([v[0] / n, v[1] / n, v[2] / n], rng.uniform(0.0, largest));
        }
    }
}

/// The pair `(master, slave)` models at `STATES` random states away from
/// singular postures of `task` (`|det J_t|`, or `sqrt(det(J_t J_t^T))`, of
/// each arm above `w_min`); the slave near the master if `near` (same
/// kinematics), else anywhere in its range. `check` gets each state.
fn for_states(
    rng: &mut Rng,
    robots: [&Robot; 2],
    models: [&Model<f64>; 2],
    task: &Task,
    near: bool,
    w_min: f64,
    mut check: impl FnMut(&mut Rng, &Arm, &Arm),
) {
    let mut accepted = 0;
    for _ in 0..20 * STATES {
        let (qm, qdm, _) = random_state(rng, robots[0]);
        let (qs, qds) = if near {
            let dq = rng.vec(qm.len(), -0.3, 0.3);
            (
                qm.iter().zip(&dq).map(|(a, b)| a + b).collect(),
                rng.vec(qm.len(), -2.0, 2.0),
            )
        } else {
            let (q, qd, _) = random_state(rng, robots[1]);
            (q, qd)
        };
        let (m, s) = (Arm::at(models[0], &qm, &qdm), Arm::at(models[1], &qs, &qds));
        if m.manipulability(task) < w_min || s.manipulability(task) < w_min {
            continue;
        }
        check(rng, &m, &s);
        accepted += 1;
        if accepted == STATES {
            return;
        }
    }
    panic!("only {accepted} of {STATES} states away from singular postures");
}

fn task_gains(rng: &mut Rng, n: usize) -> TaskGains<f64> {
    TaskGains {
        k1: rng.vec(n, 5.0, 40.0),
        k2: rng.vec(n, 20.0, 400.0),
        k_mf: rng.vec(n, 0.0, 1.5),
        k_sf: rng.vec(n, 0.0, 1.5),
    }
}

fn impedance(rng: &mut Rng, n: usize, rest: Pose<f64>) -> Impedance<f64> {
    Impedance {
        m: rng.vec(n, 0.2, 5.0),
        b: rng.vec(n, 0.0, 20.0),
        c: rng.vec(n, 0.0, 200.0),
        lambda: rng.vec(n, 0.0, 0.5),
        rest,
    }
}

/// A rest pose near `pose`.
fn rest_near(rng: &mut Rng, pose: &Pose<f64>) -> Pose<f64> {
    let dp = rng.vec(3, -0.1, 0.1);
    Pose {
        position: pose.position + Vec3::new(dp[0], dp[1], dp[2]),
        rotation: random_turn(rng, 0.5).mul_mat(&pose.rotation),
    }
}

/// The slave's map into the master's space, computed here from the tools'
/// poses at `q = 0` (CONTROL.md 1.6 and the module documentation of
/// `bilateral`): `pb_s = zeta_p p_s + (p_m0 - zeta_p p_s0)`, `Rb_s = R_s
/// R_s0^T R_m0`, linear rates times `zeta_p`, wrenches times `zeta_f`.
struct Map {
    zp: f64,
    zf: f64,
    offset: Vec3<f64>,
    turn: Mat3<f64>,
}

impl Map {
    fn identity() -> Map {
        Map {
            zp: 1.0,
            zf: 1.0,
            offset: Vec3::zero(),
            turn: Mat3::identity(),
        }
    }

    fn at_zero(master: &Model<f64>, slave: &Model<f64>, scale: Scale) -> Map {
        let m = forward_kinematics(master, &vec![0.0; master.dof()]);
        let s = forward_kinematics(slave, &vec![0.0; slave.dof()]);
        let (rs, rm) = (s.rotation.rows(), m.rotation.rows());
        let st = Mat3::from_rows(std::array::from_fn(|i| std::array::from_fn(|j| rs[j][i])));
        Map {
            zp: scale.position,
            zf: scale.force,
            offset: m.position - s.position * scale.position,
            turn: st.mul_mat(&Mat3::from_rows(rm)),
        }
    }

    /// The law's correspondence is this map (to rounding).
    fn agrees_with(&self, c: &Correspondence) {
        assert_eq!((c.scale.position, c.scale.force), (self.zp, self.zf));
        for k in 0..3 {
            assert!(
                (c.offset[k] - self.offset.to_array()[k]).abs() < 1e-12,
                "offset {:?}",
                c.offset
            );
            for j in 0..3 {
                assert!(
                    (c.turn[k][j] - self.turn.rows()[k][j]).abs() < 1e-12,
                    "turn {:?}",
                    c.turn
                );
            }
        }
    }

    fn motion(&self, k: usize) -> f64 {
        if k < 3 { self.zp } else { 1.0 }
    }
}

fn six(v: Vec3<f64>, w: Vec3<f64>) -> [f64; 6] {
    [v.x, v.y, v.z, w.x, w.y, w.z]
}

/// The task-space properties of `law` on the solved loop: (5.18) `f_m -
/// zeta_f f_s - Phi` (with `Phi = 0`: (5.9)) and (5.19) `e_y'' + K1 e_y' +
/// K2 e_y - A_lam f_ms` (with `A_lam = 0`: (5.12)), on the task rows, in the
/// master's space; their relative residuals.
fn task_residuals(law: &TaskLaw<f64>, task: &Task, map: &Map, m: &Arm, s: &Arm, lp: &Loop) -> (f64, f64) {
    let ps = s.pose.position * map.zp + map.offset;
    let rs = s.pose.rotation.mul_mat(&map.turn);
    let (pm, rm) = (m.pose.position, m.pose.rotation);
    let e = six(pm - ps, orientation_error(&rm, &rs));
    let vs: [f64; 6] = std::array::from_fn(|k| s.velocity[k] * map.motion(k));
    let xdds: [f64; 6] = std::array::from_fn(|k| lp.xdd_s[k] * map.motion(k));
    let fs: [f64; 6] = lp.f_s.map(|f| f * map.zf);
    let (mut force, mut force_pieces) = (Vec::new(), Vec::new());
    let (mut dynamics, mut dynamics_pieces) = (Vec::new(), Vec::new());
    let g = &law.gains;
    for (k, &r) in task.rows().iter().enumerate() {
        let xdd_ms = (lp.xdd_m[r] + xdds[r]) / 2.0;
        let f_ms = (lp.f_m[r] + fs[r]) / 2.0;
        let (phi, lambda_f, pieces) = match &law.impedance {
            None => (0.0, 0.0, vec![]),
            Some(z) => {
                let xd_ms = (m.velocity[r] + vs[r]) / 2.0;
                let rest = six(
                    (pm + ps) * 0.5 - z.rest.position,
                    (orientation_error(&rm, &z.rest.rotation) + orientation_error(&rs, &z.rest.rotation)) * 0.5,
                );
                let (mh, bh, ch) = (z.m[k] * xdd_ms, z.b[k] * xd_ms, z.c[k] * rest[r]);
                (mh + bh + ch, z.lambda[k] * f_ms, vec![mh, bh, ch, z.lambda[k] * f_ms])
            }
        };
        force.push(lp.f_m[r] - fs[r] - phi);
        force_pieces.extend([lp.f_m[r], fs[r]]);
        force_pieces.extend(&pieces[..pieces.len().min(3)]);
        let (d, p) = (g.k1[k] * (m.velocity[r] - vs[r]), g.k2[k] * e[r]);
        dynamics.push(lp.xdd_m[r] - xdds[r] + d + p - lambda_f);
        dynamics_pieces.extend([
            lp.xdd_m[r],
            xdds[r],
            g.k1[k] * m.velocity[r],
            g.k1[k] * vs[r],
            p,
            lambda_f,
        ]);
        if r < 3 {
            // The positions subtracted to make e.
            dynamics_pieces.extend([g.k2[k] * pm.to_array()[r], g.k2[k] * ps.to_array()[r]]);
        }
    }
    (
        relative(&force, &[&force_pieces]),
        relative(&dynamics, &[&dynamics_pieces]),
    )
}

/// The generic law's torques are the same whatever accelerations are
/// measured (the no-acceleration special cases), bit for bit.
fn reads_no_acceleration(pair: &Pair, m: &Arm, s: &Arm, rng: &mut Rng) {
    let signals = |arm: &Arm, qdd: Vec<f64>, wrench: [f64; 6]| Signals {
        q: arm.q.clone(),
        qd: arm.qd.clone(),
        qdd,
        wrench,
    };
    let (wm, ws): ([f64; 6], [f64; 6]) = (
        std::array::from_fn(|_| rng.uniform(-20.0, 20.0)),
        std::array::from_fn(|_| rng.uniform(-20.0, 20.0)),
    );
    let (nm, ns) = (m.q.len(), s.q.len());
    let at = |rng: &mut Rng| {
        control(
            pair,
            &signals(m, rng.vec(nm, -5.0, 5.0), wm),
            &signals(s, rng.vec(ns, -5.0, 5.0), ws),
        )
        .expect("the law runs")
    };
    let (a, b) = (at(rng), at(rng));
    assert_eq!(a, b, "a no-acceleration law read the accelerations");
}

fn task_pair(master: &Robot, slave: &Robot, task: &Task, law: TaskLaw<f64>) -> Pair {
    Pair {
        master: numeric(master),
        slave: numeric(slave),
        task: task.clone(),
        law: Law::Task(law),
        damping: Damping::NONE,
    }
}

/// One task-space case: `STATES` states of `master`/`slave` with the task
/// law (with an impedance if `intervenient`), checked; `(force, dynamics)`
/// names the two properties.
#[allow(clippy::too_many_arguments)]
fn task_case(
    rng: &mut Rng,
    worst: &mut Worst,
    [master, slave]: [&Robot; 2],
    task: &Task,
    scale: Option<Scale>,
    intervenient: bool,
    special: Option<SpecialCase>,
    w_min: f64,
    (force, dynamics): (&str, &str),
) {
    let (mm, ms) = (numeric(master), numeric(slave));
    let (map, correspondence) = match scale {
        None => (Map::identity(), Correspondence::IDENTITY),
        Some(scale) => (Map::at_zero(&mm, &ms, scale), Correspondence::at_zero(&mm, &ms, scale)),
    };
    map.agrees_with(&correspondence);
    let near = scale.is_none();
    let name = format!("{} -> {}, task {:?}", master.name, slave.name, task.rows());
    for_states(rng, [master, slave], [&mm, &ms], task, near, w_min, |rng, m, s| {
        let n = task.len();
        let law = TaskLaw {
            gains: task_gains(rng, n),
            impedance: intervenient.then(|| {
                let rest = rest_near(rng, &m.pose);
                impedance(rng, n, rest)
            }),
            correspondence,
            special,
        };
        let pair = task_pair(master, slave, task, law.clone());
        if special == Some(SpecialCase::NoAcceleration) {
            reads_no_acceleration(&pair, m, s, rng);
        }
        let lp = close(&pair, m, s, &Surroundings::random(rng), &[0, 1, 2, 3, 4, 5], worst);
        let (f, d) = task_residuals(&law, task, &map, m, s, &lp);
        let context = format!("{name}, q_m = {:?}, q_s = {:?}", m.q, s.q);
        worst.see(force, f, &context);
        worst.see(dynamics, d, &context);
    });
}

/// The three 6-D task arms: two of six joints, one redundant (the Panda, 7).
const SIX_D: [&str; 3] = ["puma560", "stanford", "panda"];

#[test]
fn ideal_iii_gives_equal_forces_and_the_error_dynamics() {
    // (5.15)-(5.16): (5.9) f_m = f_s and (5.12) e_y'' + K1 e_y' + K2 e_y = 0,
    // master and slave of one file, the slave's masses and friction changed.
    let mut rng = Rng::new(0xb1_01);
    let mut worst = Worst::default();
    for name in SIX_D {
        let master = reweighted(&robot(name), &mut rng, [1.0, 1.0], true);
        let slave = reweighted(&master, &mut rng, [0.5, 1.8], true);
        let task = Task::of_robot(&master).unwrap();
        let properties = ("(5.9) f_m = f_s", "(5.12) e'' + K1 e' + K2 e = 0");
        task_case(
            &mut rng,
            &mut worst,
            [&master, &slave],
            &task,
            None,
            false,
            None,
            1e-3,
            properties,
        );
    }
    worst.report("ideal_iii");
}

#[test]
fn the_intervenient_no_acceleration_case_gives_the_impedance_without_reading_accelerations() {
    // CONTROL.md 2.6: K_mf = 2 Lambda_m M^-1 - E, K_sf = 2 Lambda_s M^-1 - E
    // (Lambda = J^-T M J^-1) in (5.20)-(5.21), written as its own form: the
    // same (5.18)-(5.19), and the torques do not change with the measured
    // accelerations. Full 6-D tasks and a planar [x, y] task, scaled too.
    let mut rng = Rng::new(0xb1_09);
    let mut worst = Worst::default();
    for name in SIX_D {
        let master = reweighted(&robot(name), &mut rng, [1.0, 1.0], true);
        let slave = reweighted(&master, &mut rng, [0.5, 1.8], true);
        let task = Task::of_robot(&master).unwrap();
        let properties = (
            "(5.18) f_m - f_s = Phi, no acceleration",
            "(5.19) e'' + K1 e' + K2 e = A_lam f_ms, no acceleration",
        );
        task_case(
            &mut rng,
            &mut worst,
            [&master, &slave],
            &task,
            None,
            true,
            Some(SpecialCase::NoAcceleration),
            1e-3,
            properties,
        );
    }
    let planar = robot("planar2");
    let task = Task::of(&[TaskComponent::X, TaskComponent::Y]);
    let scale = Scale {
        position: 2.0,
        force: 0.5,
    };
    let properties = (
        "(5.18) on [x, y], scaled, no acceleration",
        "(5.19) on [x, y], scaled, no acceleration",
    );
    task_case(
        &mut rng,
        &mut worst,
        [&planar, &planar],
        &task,
        Some(scale),
        true,
        Some(SpecialCase::NoAcceleration),
        1e-3,
        properties,
    );
    worst.report("intervenient, no acceleration");
}

#[test]
fn the_intervenient_law_gives_the_impedance_and_the_error_dynamics() {
    // (5.20)-(5.21): (5.18) f_m - f_s = M^ xdd_ms + B^ xd_ms + C^ (x_ms - x_ref)
    // and (5.19) e_y'' + K1 e_y' + K2 e_y = A_lam f_ms.
    let mut rng = Rng::new(0xb1_02);
    let mut worst = Worst::default();
    for name in SIX_D {
        let master = reweighted(&robot(name), &mut rng, [1.0, 1.0], true);
        let slave = reweighted(&master, &mut rng, [0.5, 1.8], true);
        let task = Task::of_robot(&master).unwrap();
        let properties = ("(5.18) f_m - f_s = Phi", "(5.19) e'' + K1 e' + K2 e = A_lam f_ms");
        task_case(
            &mut rng,
            &mut worst,
            [&master, &slave],
            &task,
            None,
            true,
            None,
            1e-3,
            properties,
        );
    }
    worst.report("intervenient");
}

/// The smaller tasks: the planar arms' own, the SCARA's, and a 3-component
/// position task of the PUMA 560 (redundant: 3 rows, 6 joints).
fn small_tasks() -> Vec<(Robot, Task)> {
    use TaskComponent::{X, Y, Z};
    let mut out: Vec<(Robot, Task)> = ["planar2", "planar3", "scara"]
        .into_iter()
        .map(|name| {
            let r = robot(name);
            let task = Task::of_robot(&r).unwrap();
            (r, task)
        })
        .collect();
    out.push((robot("puma560"), Task::of(&[X, Y, Z])));
    out
}

#[test]
fn a_smaller_task_holds_on_its_components_with_the_complement_wrench() {
    // n_t < 6 (CONTROL.md 1.5) with full 6-D measured wrenches: (5.9)/(5.12)
    // and (5.18)/(5.19) on the task components.
    let mut rng = Rng::new(0xb1_03);
    let mut worst = Worst::default();
    for (r, task) in small_tasks() {
        let master = reweighted(&r, &mut rng, [1.0, 1.0], true);
        let slave = reweighted(&master, &mut rng, [0.5, 1.8], true);
        let ideal = ("ideal III: (5.9) on the task", "ideal III: (5.12) on the task");
        task_case(
            &mut rng,
            &mut worst,
            [&master, &slave],
            &task,
            None,
            false,
            None,
            1e-3,
            ideal,
        );
        let inter = ("intervenient: (5.18) on the task", "intervenient: (5.19) on the task");
        task_case(
            &mut rng,
            &mut worst,
            [&master, &slave],
            &task,
            None,
            true,
            None,
            1e-3,
            inter,
        );
    }
    worst.report("smaller task");
}

#[test]
fn without_the_complement_wrench_a_smaller_task_fails_unless_the_complement_does_not_act() {
    // The sensors report the task components only (the law then sees Sbar f
    // = 0 and cancels nothing) while the physical wrenches have all six: the
    // properties fail where Sbar J6 != 0 (planar2's moment about z, the PUMA
    // 560's moments) and still hold where Sbar J6 = 0 (planar3 [x, y, rz],
    // SCARA [x, y, z, rz]: every axis vertical).
    let mut rng = Rng::new(0xb1_04);
    for (r, task) in small_tasks() {
        let master = reweighted(&r, &mut rng, [1.0, 1.0], true);
        let slave = reweighted(&master, &mut rng, [0.5, 1.8], true);
        let (mm, ms) = (numeric(&master), numeric(&slave));
        let mut worst = Worst::default();
        let mut failed = Worst::default();
        let complement_acts = {
            let m = Arm::at(&mm, &vec![0.3; master.dof()], &vec![0.0; master.dof()]);
            (0..6)
                .filter(|k| !task.rows().contains(k))
                .any(|k| (0..m.n()).any(|c| m.jac[(k, c)].abs() > 1e-12))
        };
        assert_eq!(complement_acts, ["planar2", "puma560"].contains(&master.name.as_str()));
        for_states(
            &mut rng,
            [&master, &slave],
            [&mm, &ms],
            &task,
            true,
            1e-3,
            |rng, m, s| {
                let law = TaskLaw {
                    gains: task_gains(rng, task.len()),
                    impedance: None,
                    correspondence: Correspondence::IDENTITY,
                    special: None,
                };
                let pair = task_pair(&master, &slave, &task, law.clone());
                let lp = close(&pair, m, s, &Surroundings::random(rng), task.rows(), &mut worst);
                let (f, d) = task_residuals(&law, &task, &Map::identity(), m, s, &lp);
                if complement_acts {
                    failed.record("(5.9)", f);
                    failed.record("(5.12)", d);
                } else {
                    worst.see("(5.9) without the complement", f, &master.name);
                    worst.see("(5.12) without the complement", d, &master.name);
                }
            },
        );
        if complement_acts {
            let (f, d) = (failed.get("(5.9)"), failed.get("(5.12)"));
            eprintln!(
                "without the complement, {} task {:?}: largest relative residual (5.9) {f:.2e}, (5.12) {d:.2e}",
                master.name,
                task.rows()
            );
            assert!(f > 1e-2 && d > 1e-2, "{}: (5.9) {f:e}, (5.12) {d:e}", master.name);
        } else {
            worst.report(&format!("without the complement, {}", master.name));
        }
    }
}

#[test]
fn scaled_laws_give_zeta_f_times_the_slave_force_and_the_error_in_x_m_minus_zeta_p_x_s() {
    // CONTROL.md 1.6: f_m = zeta_f f_s and e = x_m - zeta_p x_s (+ the offset
    // of the poses at zero) with e'' + K1 e' + K2 e = 0; the intervenient law
    // likewise with its impedance.
    let mut rng = Rng::new(0xb1_05);
    let mut worst = Worst::default();
    let scales = [
        Scale {
            position: 2.0,
            force: 0.5,
        },
        Scale {
            position: 0.4,
            force: 3.0,
        },
    ];
    for name in ["puma560", "planar2"] {
        let master = reweighted(&robot(name), &mut rng, [1.0, 1.0], true);
        let slave = reweighted(&master, &mut rng, [0.5, 1.8], true);
        let task = Task::of_robot(&master).unwrap();
        for scale in scales {
            let ideal = (
                "ideal III: f_m = zeta_f f_s",
                "ideal III: e'' + K1 e' + K2 e = 0, e = x_m - zeta_p x_s",
            );
            task_case(
                &mut rng,
                &mut worst,
                [&master, &slave],
                &task,
                Some(scale),
                false,
                None,
                1e-3,
                ideal,
            );
            let inter = ("intervenient: f_m - zeta_f f_s = Phi", "intervenient: (5.19) scaled");
            task_case(
                &mut rng,
                &mut worst,
                [&master, &slave],
                &task,
                Some(scale),
                true,
                None,
                1e-3,
                inter,
            );
        }
    }
    worst.report("scaled");
}

#[test]
fn different_arms_meet_at_their_poses_at_zero_with_the_intervenient_law() {
    // PUMA 560 master, Stanford arm slave, full 6-D task, Correspondence::at_zero:
    // (5.18)-(5.19) in the master's space (the slave's pose mapped by its pose
    // at zero), unscaled and scaled; and ideal III.
    let mut rng = Rng::new(0xb1_06);
    let mut worst = Worst::default();
    let (master, slave) = (robot("puma560"), robot("stanford"));
    let task = Task::full();
    let inter = ("intervenient: (5.18)", "intervenient: (5.19)");
    task_case(
        &mut rng,
        &mut worst,
        [&master, &slave],
        &task,
        Some(Scale::ONE),
        true,
        None,
        1e-3,
        inter,
    );
    let ideal = ("ideal III: (5.9)", "ideal III: (5.12)");
    task_case(
        &mut rng,
        &mut worst,
        [&master, &slave],
        &task,
        Some(Scale::ONE),
        false,
        None,
        1e-3,
        ideal,
    );
    let scale = Scale {
        position: 2.0,
        force: 0.5,
    };
    let scaled = ("scaled intervenient: (5.18)", "scaled intervenient: (5.19)");
    task_case(
        &mut rng,
        &mut worst,
        [&master, &slave],
        &task,
        Some(scale),
        true,
        None,
        1e-3,
        scaled,
    );
    worst.report("puma560 -> stanford");
}

fn joint_gains(rng: &mut Rng, n: usize) -> JointGains<f64> {
    JointGains {
        g1: rng.vec(n, 5.0, 40.0),
        g2: rng.vec(n, 20.0, 400.0),
        g_mf: rng.vec(n, 0.0, 1.5),
        g_sf: rng.vec(n, 0.0, 1.5),
    }
}

/// The virtual arm's robot: the same kinematics, other masses, no gravity,
/// no friction.
fn virtual_robot(robot: &Robot, rng: &mut Rng) -> Robot {
    let mut v = reweighted(robot, rng, [0.1, 0.5], false);
    v.gravity = [0.0; 3];
    for j in &mut v.joints {
        j.viscous = 0.0;
    }
    v
}

/// The isomorphic arms: a 6-joint, the 7-joint Panda, a planar 2-joint.
const ISOMORPHIC: [&str; 3] = ["puma560", "panda", "planar2"];

/// The joint-space properties on the solved loop: `(J_m^T f_m - J_s^T f_s -
/// Psi, e'' + G1 e' + G2 e - A~ tau_fms)` relative, with `Psi = 0`, `A~ = 0`
/// without a virtual arm.
fn joint_residuals(law: &IsomorphicLaw<f64>, m: &Arm, s: &Arm, lp: &Loop) -> (f64, f64) {
    joint_residuals_with(law, m, s, lp, None)
}

/// [`joint_residuals`], with `A~ tau_fms` given (the no-force case's `A~` is
/// a full matrix) instead of the virtual arm's diagonal `A~` times `tau_fms`.
fn joint_residuals_with(
    law: &IsomorphicLaw<f64>,
    m: &Arm,
    s: &Arm,
    lp: &Loop,
    a_tau_fms: Option<&[f64]>,
) -> (f64, f64) {
    let n = m.n();
    let (tfm, tfs) = (m.joint_force(&lp.f_m), s.joint_force(&lp.f_s));
    let mid = |a: &[f64], b: &[f64]| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| (x + y) / 2.0).collect() };
    let (q_ms, qd_ms, qdd_ms) = (mid(&m.q, &s.q), mid(&m.qd, &s.qd), mid(&lp.qdd_m, &lp.qdd_s));
    let tau_fms = mid(&tfm, &tfs);
    let (psi, lambda_f, mut pieces) = match &law.virtual_arm {
        None => (vec![0.0; n], vec![0.0; n], vec![]),
        Some(v) => {
            let mv = mass_matrix(&v.model, &q_ms);
            let hv = bias(&v.model, &q_ms, &qd_ms);
            let mut pieces = Vec::new();
            let psi = (0..n)
                .map(|i| {
                    let inertial = (0..n).map(|j| mv[i][j] * qdd_ms[j]).sum::<f64>();
                    let (b, c) = (v.b[i] * qd_ms[i], v.c[i] * (q_ms[i] - v.rest[i]));
                    pieces.extend([inertial, hv[i], b, c]);
                    inertial + hv[i] + b + c
                })
                .collect();
            let lambda_f = match a_tau_fms {
                Some(a) => a.to_vec(),
                None => (0..n).map(|i| v.lambda[i] * tau_fms[i]).collect(),
            };
            (psi, lambda_f, pieces)
        }
    };
    let force: Vec<f64> = (0..n).map(|i| tfm[i] - tfs[i] - psi[i]).collect();
    pieces.extend(tfm.iter().chain(&tfs));
    let g = &law.gains;
    let mut dyn_pieces = lambda_f.clone();
    let dynamics: Vec<f64> = (0..n)
        .map(|i| {
            let (d, p) = (g.g1[i] * (m.qd[i] - s.qd[i]), g.g2[i] * (m.q[i] - s.q[i]));
            dyn_pieces.extend([lp.qdd_m[i], lp.qdd_s[i], g.g1[i] * m.qd[i], g.g1[i] * s.qd[i]]);
            dyn_pieces.extend([g.g2[i] * m.q[i], g.g2[i] * s.q[i]]);
            lp.qdd_m[i] - lp.qdd_s[i] + d + p - lambda_f[i]
        })
        .collect();
    (relative(&force, &[&pieces]), relative(&dynamics, &[&dyn_pieces]))
}

fn isomorphic_case(
    rng: &mut Rng,
    worst: &mut Worst,
    with_virtual_arm: bool,
    special: Option<SpecialCase>,
    (force, dynamics): (&str, &str),
) {
    for name in ISOMORPHIC {
        let master = reweighted(&robot(name), rng, [1.0, 1.0], true);
        let slave = reweighted(&master, rng, [0.5, 1.8], true);
        let virtual_arm = virtual_robot(&master, rng);
        let (mm, ms) = (numeric(&master), numeric(&slave));
        let n = master.dof();
        // No inverse: every state will do; the full task only names the check.
        let rows = Task::full();
        for_states(rng, [&master, &slave], [&mm, &ms], &rows, true, 0.0, |rng, m, s| {
            let law = IsomorphicLaw {
                gains: joint_gains(rng, n),
                virtual_arm: with_virtual_arm.then(|| VirtualArm {
                    model: numeric(&virtual_arm),
                    b: rng.vec(n, 0.0, 5.0),
                    c: rng.vec(n, 0.0, 50.0),
                    lambda: rng.vec(n, 0.0, 0.5),
                    rest: rng.vec(n, -1.0, 1.0),
                }),
                special,
            };
            let pair = Pair {
                master: mm.clone(),
                slave: ms.clone(),
                task: Task::full(),
                law: Law::Isomorphic(law.clone()),
                damping: Damping::NONE,
            };
            if special == Some(SpecialCase::NoAcceleration) {
                reads_no_acceleration(&pair, m, s, rng);
            }
            let lp = close(&pair, m, s, &Surroundings::random(rng), &[0, 1, 2, 3, 4, 5], worst);
            let (f, d) = joint_residuals(&law, m, s, &lp);
            let context = format!("{name}, q_m = {:?}, q_s = {:?}", m.q, s.q);
            worst.see(force, f, &context);
            worst.see(dynamics, d, &context);
        });
    }
}

#[test]
fn isomorphic_ideal_iii_gives_equal_joint_forces_and_the_joint_error_dynamics() {
    // (5.35)-(5.36): (5.28) J_s^T f_s = J_m^T f_m and (5.31) e'' + G1 e' + G2 e = 0,
    // e = q_m - q_s; master and slave of one file with other masses and friction.
    let mut rng = Rng::new(0xb1_07);
    let mut worst = Worst::default();
    let properties = ("(5.28) J_m^T f_m = J_s^T f_s", "(5.31) e'' + G1 e' + G2 e = 0");
    isomorphic_case(&mut rng, &mut worst, false, None, properties);
    worst.report("isomorphic ideal III");
}

#[test]
fn the_isomorphic_law_with_a_virtual_arm_gives_its_impedance_and_the_joint_error_dynamics() {
    // (5.39)-(5.40): (5.37) J_m^T f_m - J_s^T f_s = M~ qdd_ms + h~ + B~ qd_ms +
    // C~ (q_ms - q_ref) and (5.38) e'' + G1 e' + G2 e = A~ tau_fms, the virtual
    // arm the same kinematics with other masses, no gravity and no friction.
    let mut rng = Rng::new(0xb1_08);
    let mut worst = Worst::default();
    let properties = (
        "(5.37) J_m^T f_m - J_s^T f_s = Psi",
        "(5.38) e'' + G1 e' + G2 e = A~ tau_fms",
    );
    isomorphic_case(&mut rng, &mut worst, true, None, properties);
    worst.report("isomorphic virtual arm");
}

#[test]
fn the_isomorphic_no_acceleration_case_gives_the_virtual_arms_impedance_without_reading_accelerations() {
    // L1772, CONTROL.md 2.7: G_mf = 2 M_m M~^-1 - E, G_sf = 2 M_s M~^-1 - E,
    // written as its own form of (5.39)-(5.40): the same (5.37)-(5.38), for
    // any A~, and the torques do not change with the measured accelerations.
    let mut rng = Rng::new(0xb1_0a);
    let mut worst = Worst::default();
    let properties = (
        "(5.37) J_m^T f_m - J_s^T f_s = Psi, no acceleration",
        "(5.38) e'' + G1 e' + G2 e = A~ tau_fms, no acceleration",
    );
    isomorphic_case(
        &mut rng,
        &mut worst,
        true,
        Some(SpecialCase::NoAcceleration),
        properties,
    );
    worst.report("isomorphic virtual arm, no acceleration");
}

#[test]
fn the_isomorphic_no_force_case_gives_the_virtual_arms_impedance_without_reading_forces() {
    // L1772, CONTROL.md 2.7: G_mf = G_sf = 0, A~ = 2 M_ms^-1 with M_m = M_s =
    // M_ms: master and slave of one file at the same joint values (their
    // velocities differ), so that M_m = M_s. (5.37) and (5.38) with that A~
    // hold, and the torques do not change with the measured wrenches.
    let mut rng = Rng::new(0xb1_0b);
    let mut worst = Worst::default();
    for name in ISOMORPHIC {
        let arm = reweighted(&robot(name), &mut rng, [1.0, 1.0], true);
        let virtual_arm = virtual_robot(&arm, &mut rng);
        let model = numeric(&arm);
        let n = arm.dof();
        for _ in 0..STATES {
            let (q, qd_m, _) = random_state(&mut rng, &arm);
            let qd_s = rng.vec(n, -2.0, 2.0);
            let (m, s) = (Arm::at(&model, &q, &qd_m), Arm::at(&model, &q, &qd_s));
            let law = IsomorphicLaw {
                gains: joint_gains(&mut rng, n),
                virtual_arm: Some(VirtualArm {
                    model: numeric(&virtual_arm),
                    b: rng.vec(n, 0.0, 5.0),
                    c: rng.vec(n, 0.0, 50.0),
                    lambda: vec![0.0; n],
                    rest: rng.vec(n, -1.0, 1.0),
                }),
                special: Some(SpecialCase::NoForce),
            };
            let pair = Pair {
                master: model.clone(),
                slave: model.clone(),
                task: Task::full(),
                law: Law::Isomorphic(law.clone()),
                damping: Damping::NONE,
            };
            // The wrenches are not read.
            let signals = |arm: &Arm, qdd: &[f64], wrench: [f64; 6]| Signals {
                q: arm.q.clone(),
                qd: arm.qd.clone(),
                qdd: qdd.to_vec(),
                wrench,
            };
            let qdd = rng.vec(n, -3.0, 3.0);
            let mut wrench = || -> [f64; 6] { std::array::from_fn(|_| rng.uniform(-20.0, 20.0)) };
            let (w1, w2) = (wrench(), wrench());
            let a = control(&pair, &signals(&m, &qdd, w1), &signals(&s, &qdd, w2)).unwrap();
            let b = control(&pair, &signals(&m, &qdd, w2), &signals(&s, &qdd, w1)).unwrap();
            assert_eq!(a, b, "{name}: the no-force law read a wrench");
            let lp = close(
                &pair,
                &m,
                &s,
                &Surroundings::random(&mut rng),
                &[0, 1, 2, 3, 4, 5],
                &mut worst,
            );
            // A~ tau_fms with A~ = 2 M^-1: the law's lambda is replaced by it.
            let (tfm, tfs) = (m.joint_force(&lp.f_m), s.joint_force(&lp.f_s));
            let tau_fms = DVector::from_fn(n, |i, _| (tfm[i] + tfs[i]) / 2.0);
            let a_tau = m.mass.clone().lu().solve(&(tau_fms * 2.0)).expect("M is invertible");
            let (f, d) = joint_residuals_with(&law, &m, &s, &lp, Some(a_tau.as_slice()));
            let context = format!("{name}, q = {q:?}");
            worst.see("(5.37) J_m^T f_m - J_s^T f_s = Psi, no force", f, &context);
            worst.see("(5.38) e'' + G1 e' + G2 e = 2 M^-1 tau_fms, no force", d, &context);
        }
    }
    worst.report("isomorphic virtual arm, no force");
}

/// The arm parameters and the designed response of (3.22)-(3.23).
#[derive(Clone, Copy)]
struct OneDofDesign {
    mm: f64,
    bm: f64,
    ms: f64,
    bs: f64,
    k1: f64,
    k2: f64,
    kmf: f64,
    ksf: f64,
    mh: f64,
    bh: f64,
    ch: f64,
    lambda: f64,
}

impl OneDofDesign {
    /// (3.22)-(3.23) as written (x_ref = 0), `(tau_m, tau_s)` for the signals
    /// `[x, v, a, f]` of both arms.
    fn law(&self, [xm, vm, am, fm]: [f64; 4], [xs, vs, as_, fs]: [f64; 4]) -> (f64, f64) {
        let d = self;
        let (x_ms, v_ms, a_ms, f_ms) = ((xm + xs) / 2.0, (vm + vs) / 2.0, (am + as_) / 2.0, (fm + fs) / 2.0);
        let phi = d.mh * a_ms + d.bh * v_ms + d.ch * x_ms;
        let tau_m = d.mm * (a_ms + d.k1 * (v_ms - vm) + d.k2 * (x_ms - xm)) + d.bm * vm - (1.0 + d.kmf) / 2.0 * phi
            + d.lambda / 2.0 * d.mm * f_ms
            - d.kmf * (f_ms - fm)
            - f_ms;
        let tau_s = d.ms * (a_ms + d.k1 * (v_ms - vs) + d.k2 * (x_ms - xs)) + d.bs * vs
            - (1.0 + d.ksf) / 2.0 * phi
            - d.lambda / 2.0 * d.ms * f_ms
            + d.ksf * (f_ms - fs)
            + f_ms;
        (tau_m, tau_s)
    }

    /// The 16 gains of (2.5)-(2.6) that (3.22)-(3.23) are, read off by
    /// expanding them (`a_ms = (a_m + a_s)/2`, `v_ms - v_m = (v_s - v_m)/2`,
    /// `f_ms - f_m = (f_s - f_m)/2`, ...; the slave signals' gains with the
    /// law's minus sign).
    fn gains(&self) -> [f64; 16] {
        let d = self;
        let (pm, ps) = ((1.0 + d.kmf) / 4.0, (1.0 + d.ksf) / 4.0);
        [
            -d.mm * d.k2 / 2.0 - pm * d.ch,              // K_mpm
            -d.mm * d.k1 / 2.0 + d.bm - pm * d.bh,       // K'_mpm
            d.mm / 2.0 - pm * d.mh,                      // K''_mpm
            (d.kmf - 1.0) / 2.0 + d.lambda * d.mm / 4.0, // K_mfm
            -d.mm * d.k2 / 2.0 + pm * d.ch,              // K_mps
            -d.mm * d.k1 / 2.0 + pm * d.bh,              // K'_mps
            -d.mm / 2.0 + pm * d.mh,                     // K''_mps
            (d.kmf + 1.0) / 2.0 - d.lambda * d.mm / 4.0, // K_mfs
            d.ms * d.k2 / 2.0 - ps * d.ch,               // K_spm
            d.ms * d.k1 / 2.0 - ps * d.bh,               // K'_spm
            d.ms / 2.0 - ps * d.mh,                      // K''_spm
            (d.ksf + 1.0) / 2.0 - d.lambda * d.ms / 4.0, // K_sfm
            d.ms * d.k2 / 2.0 + ps * d.ch,               // K_sps
            d.ms * d.k1 / 2.0 - d.bs + ps * d.bh,        // K'_sps
            -d.ms / 2.0 + ps * d.mh,                     // K''_sps
            (d.ksf - 1.0) / 2.0 + d.lambda * d.ms / 4.0, // K_sfs
        ]
    }
}

/// `(x, v, a, f)` of a 1-DOF arm on the solved loop (master or slave), `f =
/// J^T w` of its wrench.
fn one_dof(arm: &Arm, qdd: &[f64], w: &[f64; 6]) -> [f64; 4] {
    [arm.q[0], arm.qd[0], qdd[0], arm.joint_force(w)[0]]
}

/// The 1-DOF properties on the solved loop, signals mapped as CONTROL.md 1.6
/// (slave motion times `zeta_p`, force times `zeta_f`): `(f_m - zeta_f f_s -
/// (m^ a_ms + b^ v_ms + c^ x_ms), e'' + k1 e' + k2 e - lambda f_ms)` relative.
fn one_dof_residuals(
    [xm, vm, am, fm]: [f64; 4],
    [xs, vs, as_, fs]: [f64; 4],
    scale: Scale,
    (mh, bh, ch, lambda): (f64, f64, f64, f64),
    (k1, k2): (f64, f64),
) -> (f64, f64) {
    let (zp, zf) = (scale.position, scale.force);
    let (xs, vs, as_, fs) = (zp * xs, zp * vs, zp * as_, zf * fs);
    let (x_ms, v_ms, a_ms, f_ms) = ((xm + xs) / 2.0, (vm + vs) / 2.0, (am + as_) / 2.0, (fm + fs) / 2.0);
    let (m, b, c) = (mh * a_ms, bh * v_ms, ch * x_ms);
    let force = relative(&[fm - fs - m - b - c], &[&[fm, fs, m, b, c]]);
    let (d, p, l) = (k1 * (vm - vs), k2 * (xm - xs), lambda * f_ms);
    let dynamics = relative(
        &[am - as_ + d + p - l],
        &[&[am, as_, k1 * vm, k1 * vs, k2 * xm, k2 * xs, l]],
    );
    (force, dynamics)
}

fn slider_pair(master: &Robot, slave: &Robot, law: OneDofLaw<f64>, scale: Scale) -> Pair {
    Pair {
        master: numeric(master),
        slave: numeric(slave),
        task: Task::of_robot(master).unwrap(),
        law: Law::OneDof(law, scale),
        damping: Damping::NONE,
    }
}

#[test]
fn the_general_one_dof_law_with_the_gains_of_3_17_and_3_22_gives_its_ideal_responses() {
    // OneDofLaw::General with the 16 gains of (3.17)-(3.18) (the impedance and
    // lambda zero: (3.11) f_m = f_s, (3.14) e'' + k1 e' + k2 e = 0) and of
    // (3.22)-(3.23) ((3.20) f_m - f_s = m^ a_ms + b^ v_ms + c^ x_ms, (3.21)
    // e'' + k1 e' + k2 e = lambda f_ms), on slider1 (2 kg, 0.2 N s/m) and a
    // heavier slave; also scaled (CONTROL.md 1.6: the slave's model in the
    // gains is zeta_f m_s / zeta_p, zeta_f b_s / zeta_p).
    let mut rng = Rng::new(0xb1_09);
    let mut worst = Worst::default();
    let master = robot("slider1");
    assert_eq!((master.joints[0].link.mass, master.joints[0].viscous), (2.0, 0.2));
    let mut slave = master.clone();
    slave.joints[0].link.mass = 3.5;
    slave.joints[0].viscous = 0.6;
    let (mm, ms) = (numeric(&master), numeric(&slave));
    let task = Task::of_robot(&master).unwrap();
    let scales = [
        Scale::ONE,
        Scale {
            position: 2.0,
            force: 0.5,
        },
    ];
    for scale in scales {
        for intervenient in [false, true] {
            let label = match (intervenient, scale == Scale::ONE) {
                (false, true) => ["(3.11) f_m = f_s", "(3.14) e'' + k1 e' + k2 e = 0"],
                (true, true) => ["(3.20) f_m - f_s = m^ a_ms + b^ v_ms + c^ x_ms", "(3.21) = lambda f_ms"],
                (false, false) => ["scaled (3.11)", "scaled (3.14)"],
                (true, false) => ["scaled (3.20)", "scaled (3.21)"],
            };
            for_states(
                &mut rng,
                [&master, &slave],
                [&mm, &ms],
                &task,
                false,
                0.0,
                |rng, m, s| {
                    let (zp, zf) = (scale.position, scale.force);
                    let pick = |rng: &mut Rng, lo: f64, hi: f64| if intervenient { rng.uniform(lo, hi) } else { 0.0 };
                    let design = OneDofDesign {
                        mm: 2.0,
                        bm: 0.2,
                        ms: zf * 3.5 / zp,
                        bs: zf * 0.6 / zp,
                        k1: rng.uniform(5.0, 40.0),
                        k2: rng.uniform(20.0, 400.0),
                        kmf: rng.uniform(0.0, 2.0),
                        ksf: rng.uniform(0.0, 2.0),
                        mh: pick(rng, 0.2, 5.0),
                        bh: pick(rng, 0.0, 20.0),
                        ch: pick(rng, 0.0, 200.0),
                        lambda: pick(rng, 0.0, 0.5),
                    };
                    // The gains reproduce (3.22)-(3.23) at random signals.
                    let gains = design.gains();
                    let (xm, xs): ([f64; 4], [f64; 4]) = (
                        std::array::from_fn(|_| rng.uniform(-3.0, 3.0)),
                        std::array::from_fn(|_| rng.uniform(-3.0, 3.0)),
                    );
                    let (want_m, want_s) = design.law(xm, xs);
                    let dot = |k: &[f64]| -> f64 {
                        (0..4).map(|i| k[i] * xm[i]).sum::<f64>() - (0..4).map(|i| k[4 + i] * xs[i]).sum::<f64>()
                    };
                    let (got_m, got_s) = (dot(&gains[..8]), dot(&gains[8..]));
                    worst.see(
                        "the 16 gains = (3.22)-(3.23)",
                        relative(&[got_m - want_m, got_s - want_s], &[&[want_m, want_s]]),
                        "",
                    );
                    let pair = slider_pair(&master, &slave, OneDofLaw::General(gains), scale);
                    let lp = close(&pair, m, s, &Surroundings::random(rng), &[0, 1, 2, 3, 4, 5], &mut worst);
                    let (f, d) = one_dof_residuals(
                        one_dof(m, &lp.qdd_m, &lp.f_m),
                        one_dof(s, &lp.qdd_s, &lp.f_s),
                        scale,
                        (design.mh, design.bh, design.ch, design.lambda),
                        (design.k1, design.k2),
                    );
                    worst.see(label[0], f, &format!("{gains:?}"));
                    worst.see(label[1], d, &format!("{gains:?}"));
                },
            );
        }
    }
    worst.report("1-DOF general");
}

#[test]
fn the_kappa_law_is_ideal_iii_at_one_and_adds_the_mass_two_times_one_minus_kappa_mbar_below() {
    // OneDofLaw::Kappa on slider1 with its viscosity removed and Mbar = its
    // mass (2 kg): kappa = 1 gives f_m = f_s and e'' + k1 e' + k2 e = 0 with
    // k1 = 2 K_v / Mbar, k2 = 2 K_p / Mbar; kappa < 1 gives f_m - f_s =
    // 2 (1 - kappa) Mbar a_ms and the same error dynamics (CONTROL.md 2.5).
    let mut rng = Rng::new(0xb1_0a);
    let mut worst = Worst::default();
    let mut arm = robot("slider1");
    arm.joints[0].viscous = 0.0;
    let mbar = arm.joints[0].link.mass;
    let model = numeric(&arm);
    let task = Task::of_robot(&arm).unwrap();
    for kappa in [1.0, 0.8, 0.5, 0.0] {
        let label = if kappa == 1.0 {
            ["kappa = 1: f_m = f_s", "kappa = 1: e'' + k1 e' + k2 e = 0"]
        } else {
            [
                "kappa < 1: f_m - f_s = 2 (1 - kappa) Mbar a_ms",
                "kappa < 1: e'' + k1 e' + k2 e = 0",
            ]
        };
        for_states(
            &mut rng,
            [&arm, &arm],
            [&model, &model],
            &task,
            false,
            0.0,
            |rng, m, s| {
                let (kv, kp) = (rng.uniform(10.0, 200.0), rng.uniform(100.0, 2000.0));
                let law = OneDofLaw::Kappa {
                    kappa,
                    mass: mbar,
                    kv,
                    kp,
                };
                let pair = slider_pair(&arm, &arm, law, Scale::ONE);
                let lp = close(&pair, m, s, &Surroundings::random(rng), &[0, 1, 2, 3, 4, 5], &mut worst);
                let (f, d) = one_dof_residuals(
                    one_dof(m, &lp.qdd_m, &lp.f_m),
                    one_dof(s, &lp.qdd_s, &lp.f_s),
                    Scale::ONE,
                    (2.0 * (1.0 - kappa) * mbar, 0.0, 0.0, 0.0),
                    (2.0 * kv / mbar, 2.0 * kp / mbar),
                );
                let context = format!("kappa {kappa}, K_v {kv}, K_p {kp}");
                worst.see(label[0], f, &context);
                worst.see(label[1], d, &context);
            },
        );
    }
    worst.report("kappa");
}
