//! The designed closed-loop properties of the GENERATED controller of every
//! shipped pair in robots/pairs/ (CONTROL.md 1.3-1.6, 2.1-2.7, 3), checked
//! as codegen/tests/integration/bilateral.rs checks them on the generic laws.
//!
//! At `STATES` seeded random states `(q, qd)` of both arms (within the
//! joints' limits; the slave near the master where both arms are one robot
//! file; task-space laws: states with a task Jacobian of either arm near
//! singular, `|det J_t| < W_MIN`, skipped), the generated
//! `control_with_damping` with a damping of `w0 = 0` (no singularity-robust
//! term) is affine in the measured `qdd_m, qdd_s, f_m, f_s`. [`close`] reads
//! that map off the generated controller (a base point and unit
//! perturbations) and solves it with
//!
//! - the arms, (5.1) `tau_m = M_m qdd_m + h_m - J_m^T f_m` and (5.2) `tau_s =
//!   M_s qdd_s + h_s + J_s^T f_s`, with `M`, `h` (gravity and viscous friction
//!   included), `J` and `Jdot qd` from the GENERIC recursion
//!   (`symdyn::recursions`) on the pair's robots (`PairSpec::generic()`), not
//!   from the pair module's own generated `master`/`slave` functions: the
//!   independent model;
//! - an operator `f_m = F - L_op xdd_m` and an environment `f_s = L_env xdd_s +
//!   c'` (random SPD 6 x 6 `L`s on the full 6-D `xdd`; the sensors report all
//!   six wrench components);
//!
//! for `(qdd_m, qdd_s, f_m, f_s)`, with one step of refinement against the
//! equations evaluated directly. The generated controller evaluated at the
//! solution is checked to reproduce the arm equations, and the surroundings
//! their equations; then the property of the pair's law, with the gains,
//! impedance, rest pose and slave map taken from the loaded `PairSpec`'s
//! `law`, is checked to [`TOL`] relative to the largest term it compares:
//!
//! - `ideal_iii` (task space): (5.9) `f_m = f_s` and (5.12) `e_y'' + K1 e_y' +
//!   K2 e_y = 0` on the task components, the slave mapped into the master's
//!   space by the law's correspondence (checked against the tools' poses at
//!   `q = 0` computed here);
//! - `intervenient`: (5.18) `f_m - f_s = M^ xdd_ms + B^ xd_ms + C^ (x_ms -
//!   x_ref)` and (5.19) `e_y'' + K1 e_y' + K2 e_y = A_lam f_ms` with the law's
//!   impedance and rest pose;
//! - `isomorphic_ideal_iii`: (5.28) `J_m^T f_m = J_s^T f_s` and (5.31) `e'' +
//!   G1 e' + G2 e = 0`;
//! - `isomorphic_virtual`: (5.37) `J_m^T f_m - J_s^T f_s = M~ qdd_ms + h~ + B~
//!   qd_ms + C~ (q_ms - q_ref)` (`M~`, `h~` of the law's virtual arm by the
//!   generic recursion) and (5.38) `e'' + G1 e' + G2 e = A~ tau_fms`;
//! - `general_1dof`: the intervenient design (3.22)-(3.23) is read off the 16
//!   gains and the arms' `m`, `b` (CONTROL.md 2.4's formulas solved for `k1,
//!   k2, k_mf, k_sf, m^, b^, c^, lambda`), the 16 gains are checked to be that
//!   design's, and then (3.20) `f_m - f_s = m^ a_ms + b^ v_ms + c^ x_ms` and
//!   (3.21) `e'' + k1 e' + k2 e = lambda f_ms`;
//! - `kappa`: the law assumes `b = 0` (CONTROL.md 2.5); with the arms' own
//!   `m`, `b` (equal arms) the exact closed loop is `f_m - f_s = 2 (m - kappa
//!   Mbar) a_ms + 2 b v_ms` and `m e'' + (2 K_v + b) e' + 2 K_p e = 0`, which
//!   is checked (at `m = Mbar`, `b = 0` CONTROL.md 2.5's `m^ = 2 (1 - kappa)
//!   Mbar`, `k1 = 2 K_v / Mbar`, `k2 = 2 K_p / Mbar`); CONTROL.md's form
//!   without `b` is evaluated too and printed, not asserted;
//! - the conventional servos (gains `k_p, k_v, k_f` read off the 16 gains,
//!   which are checked to be CONTROL.md 2.2's setting): with `D = M a + h` of
//!   each arm (its own inertia and viscosity) and `f = J^T w`, the master's
//!   actuator force `D_m - f_m` equals `k_p (x_s - x_m) - k_v v_m` (position
//!   servo), `-f_s` (force reflection: `f_m = f_s + D_m`, the operator feels
//!   the object and the master arm), `-f_s + k_f (f_m - f_s)` (force-
//!   reflecting servo: `f_m - f_s = D_m / (1 + k_f)`); the slave's `D_s + f_s`
//!   equals `k_p (x_m - x_s) - k_v v_s` (`+ k_v (v_m - v_s)` instead of
//!   `- k_v v_s` with `damping: error`).
//!
//! Each test prints the largest relative residual per property (`cargo test
//! --release --test pairs_closed_loop -- --nocapture`).

use nalgebra::{DMatrix, DVector};
use symdyn::control::Task;
use symdyn::control::bilateral::{GeneralGains, IsomorphicLaw, Law, OneDofLaw, Scale, SpecialCase, TaskLaw};
use symdyn::control::rac::orientation_error;
use symdyn::recursions::jacobian::{jacobian, jdot_qdot, tip_velocity};
use symdyn::recursions::kinematics::forward_kinematics;
use symdyn::recursions::mass_matrix::{bias, mass_matrix};
use symdyn::recursions::{Mat3, Model, Pose, Vec3};
use symdyn::{JointKind, PairSpec, Robot};
use symdyn_generated::pairs;
use symdyn_test_support::{Rng, joint_range, random_state, workspace_root};

/// The relative tolerance of every designed property (as bilateral.rs).
const TOL: f64 = 1e-9;

/// Random states accepted per pair.
const STATES: usize = 20;

/// The smallest `|det J_t|` of either arm's task Jacobian accepted for the
/// task-space laws (the others invert no Jacobian).
const W_MIN: f64 = 1e-3;

/// `(tau_m, tau_s)` of a generated controller, both arms' joints in one
/// vector, when the arms `m`, `s` (their `q`, `qd`) measure `qdd_m, qdd_s,
/// f_m, f_s` = `z` (in that order, the wrenches with all six components).
type Controller<'a> = &'a dyn Fn(&Arm, &Arm, &[f64]) -> Vec<f64>;

fn load(name: &str) -> PairSpec {
    let path = workspace_root().join("robots/pairs").join(format!("{name}.yaml"));
    PairSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A slice as an arm's joint array.
fn joints<const N: usize>(x: &[f64]) -> [f64; N] {
    x.try_into().expect("the arm's joints")
}

/// A wrench out of `z`.
fn wrench(z: &[f64]) -> [f64; 6] {
    std::array::from_fn(|k| z[k])
}

/// One arm's exact model terms at its state (the generic recursion).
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

    /// `M qdd + h`: the arm's own dynamics.
    fn inertial(&self, qdd: &[f64]) -> Vec<f64> {
        (&self.mass * DVector::from_column_slice(qdd) + &self.bias)
            .iter()
            .copied()
            .collect()
    }

    /// `|det J_t|` of the task rows (square), `sqrt(det(J_t J_t^T))` (wide).
    fn manipulability(&self, task: &Task) -> f64 {
        let rows = task.rows();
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

/// Largest |entry| of `pieces`.
fn magnitude(pieces: &[&[f64]]) -> f64 {
    pieces.iter().flat_map(|p| p.iter()).fold(0.0f64, |a, x| a.max(x.abs()))
}

/// max |residual| over the largest |piece| the property compares.
fn relative(residual: &[f64], pieces: &[&[f64]]) -> f64 {
    let r = residual.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    r / magnitude(pieces).max(f64::MIN_POSITIVE)
}

/// The largest relative residual per property, asserted at [`TOL`] as seen
/// (or only recorded).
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

    /// One block per pair (one `eprint!`, so the parallel tests' lines do
    /// not interleave).
    fn report(&self, pair: &str, notes: &[String]) {
        let mut text = String::new();
        for line in notes {
            text.push_str(&format!("{pair}: {line}\n"));
        }
        for (p, w) in &self.0 {
            text.push_str(&format!("{pair}: {p}: largest relative residual {w:.2e}\n"));
        }
        eprint!("{text}");
    }
}

/// The closed loop's equations evaluated directly at `z`: the controller's
/// torques less the arms' (5.1)-(5.2), then the operator's and the
/// environment's equations (the rows of `A z - b`).
fn loop_residual(law: Controller, m: &Arm, s: &Arm, world: &Surroundings, z: &[f64]) -> Vec<f64> {
    let (nm, ns) = (m.n(), s.n());
    let na = nm + ns;
    let tau = law(m, s, z);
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
    let mut r: Vec<f64> = (0..nm).map(|i| tau[i] - arm_m[i]).collect();
    r.extend((0..ns).map(|i| tau[nm + i] - arm_s[i]));
    r.extend(op.iter().chain(env.iter()));
    r
}

/// Solves the closed loop of the generated controller `law` with the arms
/// and `world`, and checks that `law` at the solution gives the arms'
/// torques and that the surroundings' equations hold.
fn close(law: Controller, m: &Arm, s: &Arm, world: &Surroundings, worst: &mut Worst) -> Loop {
    let (nm, ns) = (m.n(), s.n());
    let (na, nz) = (nm + ns, nm + ns + 12);
    let (fm0, fs0) = (na, na + 6);
    let base = law(m, s, &vec![0.0; nz]);
    assert_eq!(base.len(), na, "the controller's torques");
    let mut a = DMatrix::zeros(nz, nz);
    let mut b = DVector::zeros(nz);
    for k in 0..nz {
        let mut z = vec![0.0; nz];
        z[k] = 1.0;
        let t = law(m, s, &z);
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
    // One step of refinement against the equations evaluated directly.
    let r = DVector::from_vec(loop_residual(law, m, s, world, &z));
    let dz = lu.solve(&r).expect("the closed loop is non-singular");
    for k in 0..nz {
        z[k] -= dz[k];
    }
    let lp = Loop {
        qdd_m: z[..nm].to_vec(),
        qdd_s: z[nm..na].to_vec(),
        f_m: wrench(&z[fm0..]),
        f_s: wrench(&z[fs0..]),
        xdd_m: m.acceleration(&z[..nm]),
        xdd_s: s.acceleration(&z[nm..na]),
    };
    // The controller itself at the solution against the arm equations.
    let tau = law(m, s, &z);
    let (im, is) = (m.inertial(&lp.qdd_m), s.inertial(&lp.qdd_s));
    let (jfm, jfs) = (m.joint_force(&lp.f_m), s.joint_force(&lp.f_s));
    let arms: Vec<f64> = (0..nm)
        .map(|i| im[i] - jfm[i])
        .chain((0..ns).map(|i| is[i] + jfs[i]))
        .collect();
    let residual: Vec<f64> = tau.iter().zip(&arms).map(|(x, y)| x - y).collect();
    worst.see(
        "closed loop: the generated controller at the solution = the arm equations",
        relative(&residual, &[&tau, &im, &is, &jfm, &jfs]),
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

/// One arm's random state within its joints' ranges.
fn state(rng: &mut Rng, robot: &Robot) -> (Vec<f64>, Vec<f64>) {
    let (q, qd, _) = random_state(rng, &ranges(robot));
    (q, qd)
}

fn ranges(robot: &Robot) -> Vec<[f64; 2]> {
    robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect()
}

/// `STATES` random states of the pair's arms, the slave within `near` of the
/// master's joints if given (one robot file, clamped to its range), else
/// anywhere in its range; states where either arm's `task` Jacobian has
/// `|det J_t| < w_min` are skipped. `check` gets each state's arms; the
/// states drawn are returned.
fn for_states(
    rng: &mut Rng,
    robots: [&Robot; 2],
    models: [&Model<f64>; 2],
    task: &Task,
    near: Option<f64>,
    w_min: f64,
    mut check: impl FnMut(&mut Rng, &Arm, &Arm),
) -> usize {
    let mut accepted = 0;
    for drawn in 1..=20 * STATES {
        let (qm, qdm) = state(rng, robots[0]);
        let (qs, qds) = if let Some(spread) = near {
            let range = ranges(robots[1]);
            let dq = rng.vec(qm.len(), -spread, spread);
            let q = (0..qm.len())
                .map(|i| (qm[i] + dq[i]).clamp(range[i][0], range[i][1]))
                .collect();
            (q, rng.vec(qm.len(), -2.0, 2.0))
        } else {
            state(rng, robots[1])
        };
        let (m, s) = (Arm::at(models[0], &qm, &qdm), Arm::at(models[1], &qs, &qds));
        if m.manipulability(task) < w_min || s.manipulability(task) < w_min {
            continue;
        }
        check(rng, &m, &s);
        accepted += 1;
        if accepted == STATES {
            return drawn;
        }
    }
    panic!("only {accepted} of {STATES} states away from singular postures");
}

/// The slave's map into the master's space (the module documentation of
/// `bilateral`, CONTROL.md 1.6): `pb_s = zeta_p p_s + offset`, `Rb_s = R_s
/// turn`, linear rates times `zeta_p`, wrenches times `zeta_f`.
struct Map {
    zp: f64,
    zf: f64,
    offset: Vec3<f64>,
    turn: Mat3<f64>,
}

impl Map {
    /// The law's correspondence, checked against the tools' poses at `q = 0`
    /// computed here (`offset = p_m0 - zeta_p p_s0`, `turn = R_s0^T R_m0`).
    fn of_law(law: &TaskLaw<f64>, master: &Model<f64>, slave: &Model<f64>) -> Map {
        let c = &law.correspondence;
        let (zp, zf) = (c.scale.position, c.scale.force);
        let m = forward_kinematics(master, &vec![0.0; master.dof()]);
        let s = forward_kinematics(slave, &vec![0.0; slave.dof()]);
        let offset = (m.position - s.position * zp).to_array();
        let (rs, rm) = (s.rotation.rows(), m.rotation.rows());
        for k in 0..3 {
            assert!(
                (c.offset[k] - offset[k]).abs() < 1e-12,
                "the law's offset {:?}, the poses at zero give {offset:?}",
                c.offset
            );
            for j in 0..3 {
                let turn: f64 = (0..3).map(|i| rs[i][k] * rm[i][j]).sum();
                assert!(
                    (c.turn[k][j] - turn).abs() < 1e-12,
                    "the law's turn {:?}: entry ({k}, {j}) should be {turn}",
                    c.turn
                );
            }
        }
        Map {
            zp,
            zf,
            offset: Vec3::from_array(c.offset),
            turn: Mat3::from_rows(c.turn),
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
                (mh + bh + ch, z.lambda[k] * f_ms, vec![mh, bh, ch])
            }
        };
        force.push(lp.f_m[r] - fs[r] - phi);
        force_pieces.extend([lp.f_m[r], fs[r]]);
        force_pieces.extend(pieces);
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

/// The joint-space properties on the solved loop: `(J_m^T f_m - J_s^T f_s -
/// Psi, e'' + G1 e' + G2 e - A~ tau_fms)` relative, with `Psi = 0`, `A~ = 0`
/// without a virtual arm.
fn joint_residuals(law: &IsomorphicLaw<f64>, m: &Arm, s: &Arm, lp: &Loop) -> (f64, f64) {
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
            let lambda_f = match law.special {
                // A~ = 2 M_ms^-1 (M_m = M_s = M_ms at the states drawn).
                Some(SpecialCase::NoForce) => {
                    let tau = DVector::from_fn(n, |i, _| 2.0 * tau_fms[i]);
                    m.mass
                        .clone()
                        .lu()
                        .solve(&tau)
                        .expect("M is invertible")
                        .as_slice()
                        .to_vec()
                }
                _ => (0..n).map(|i| v.lambda[i] * tau_fms[i]).collect(),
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

/// A 1-DOF arm's mass and viscosity `(m, b)` from the generic recursion at
/// its state: `M` and `h / qd` (checked to be `b qd` exactly: no gravity
/// along the joint, the file's viscous coefficient).
fn mass_and_viscosity(arm: &Arm, robot: &Robot) -> (f64, f64) {
    assert_eq!(arm.n(), 1, "a 1-DOF law's arm");
    let b = robot.joints[0].viscous;
    let h = arm.bias[0];
    assert!(
        (h - b * arm.qd[0]).abs() <= 1e-12 * (1.0 + h.abs()),
        "{}: h = {h} is not b qd = {} (gravity along the joint?)",
        robot.name,
        b * arm.qd[0]
    );
    (arm.mass[(0, 0)], b)
}

/// The arm parameters and the designed response of (3.22)-(3.23).
#[derive(Clone, Copy, Debug)]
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
    /// The design of (3.22)-(3.23) the 16 gains `k` are on arms `(mm, bm)`,
    /// `(ms, bs)` (the slave's as the law sees it, CONTROL.md 1.6), read off
    /// the master's eight gains by CONTROL.md 2.4's formulas (`K_mfm + K_mfs
    /// = k_mf`, `K'_mpm + K'_mps = b_m - m_m k1`, `K_mpm + K_mps = -m_m k2`,
    /// ...) and `K_sfm + K_sfs = k_sf`; [`Self::gains`] says whether the
    /// other gains agree.
    fn read_off(k: &GeneralGains<f64>, (mm, bm): (f64, f64), (ms, bs): (f64, f64)) -> OneDofDesign {
        let kmf = k[3] + k[7];
        let ksf = k[11] + k[15];
        let pm = (1.0 + kmf) / 4.0;
        assert!(pm.abs() > 1e-9, "k_mf = -1: the impedance cannot be read off");
        let k1 = (bm - k[1] - k[5]) / mm;
        let k2 = -(k[0] + k[4]) / mm;
        OneDofDesign {
            mm,
            bm,
            ms,
            bs,
            k1,
            k2,
            kmf,
            ksf,
            mh: (mm / 2.0 - k[2]) / pm,
            bh: (k[5] + mm * k1 / 2.0) / pm,
            ch: (k[4] + mm * k2 / 2.0) / pm,
            lambda: 4.0 * (k[3] - (kmf - 1.0) / 2.0) / mm,
        }
    }

    /// The 16 gains of (2.5)-(2.6) that (3.22)-(3.23) are (CONTROL.md 2.4).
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

/// `(x, v, a, f)` of a 1-DOF arm on the solved loop, `f = J^T w`.
fn one_dof(arm: &Arm, qdd: &[f64], w: &[f64; 6]) -> [f64; 4] {
    [arm.q[0], arm.qd[0], qdd[0], arm.joint_force(w)[0]]
}

/// The 1-DOF properties on the solved loop, the slave's signals mapped as
/// CONTROL.md 1.6 (motion times `zeta_p`, force times `zeta_f`): `(f_m -
/// zeta_f f_s - (m^ a_ms + b^ v_ms + c^ x_ms), e'' + k1 e' + k2 e - lambda
/// f_ms)` relative.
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

/// The conventional schemes of CONTROL.md 2.2.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Scheme {
    PositionServo,
    ForceReflection,
    ForceReflectingServo,
}

/// `(k_p, k_v, k_f, error damping)` of a conventional scheme's 16 gains,
/// checked to be exactly CONTROL.md 2.2's setting of them.
fn servo_gains(servo: Scheme, k: &GeneralGains<f64>) -> (f64, f64, f64, bool) {
    let (kp, kv, error) = (k[8], k[13], k[9] != 0.0);
    let kf = if servo == Scheme::ForceReflectingServo {
        k[3]
    } else {
        0.0
    };
    let mut want = [0.0; 16];
    // Slave: tau_s = k_p (x_m - x_s) - k_v v_s (+ k_v v_m with error damping).
    want[8] = kp;
    want[12] = kp;
    want[13] = kv;
    if error {
        want[9] = kv;
    }
    match servo {
        Scheme::PositionServo => {
            // tau_m = k_p (x_s - x_m) - k_v v_m (+ k_v v_s).
            want[0] = -kp;
            want[4] = -kp;
            want[1] = -kv;
            if error {
                want[5] = -kv;
            }
        }
        Scheme::ForceReflection => want[7] = 1.0,
        Scheme::ForceReflectingServo => {
            want[3] = kf;
            want[7] = 1.0 + kf;
        }
    }
    assert_eq!(k, &want, "{servo:?}: the gains are not CONTROL.md 2.2's setting");
    (kp, kv, kf, error)
}

/// The conventional scheme's closed-loop identities: the master's actuator
/// force `D_m - f_m` (`D = M a + h` from the arm model) against the scheme's
/// `tau_m`, the slave's `D_s + f_s` against its servo; relative residuals.
fn servo_residuals(
    servo: Scheme,
    (kp, kv, kf, error): (f64, f64, f64, bool),
    m: &Arm,
    s: &Arm,
    lp: &Loop,
) -> (f64, f64) {
    let [xm, vm, _, fm] = one_dof(m, &lp.qdd_m, &lp.f_m);
    let [xs, vs, _, fs] = one_dof(s, &lp.qdd_s, &lp.f_s);
    let (dm, ds) = (m.inertial(&lp.qdd_m)[0], s.inertial(&lp.qdd_s)[0]);
    let (damp_m, damp_s) = if error {
        (kv * (vs - vm), kv * (vm - vs))
    } else {
        (-kv * vm, -kv * vs)
    };
    let (tau_m, mut master_pieces) = match servo {
        Scheme::PositionServo => (kp * (xs - xm) + damp_m, vec![kp * xs, kp * xm, kv * vm, kv * vs]),
        Scheme::ForceReflection => (-fs, vec![]),
        Scheme::ForceReflectingServo => (-fs + kf * (fm - fs), vec![kf * fm, kf * fs]),
    };
    master_pieces.extend([dm, fm, fs]);
    let master = relative(&[dm - fm - tau_m], &[&master_pieces]);
    let tau_s = kp * (xm - xs) + damp_s;
    let slave = relative(&[ds + fs - tau_s], &[&[ds, fs, kp * xm, kp * xs, kv * vm, kv * vs]]);
    (master, slave)
}

/// What a pair's law claims, and how to check it on a solved loop.
enum Claim<'a> {
    Task {
        law: &'a TaskLaw<f64>,
        map: Map,
        labels: [&'static str; 2],
    },
    Isomorphic {
        law: &'a IsomorphicLaw<f64>,
        labels: [&'static str; 2],
    },
    General(&'a GeneralGains<f64>, Scale),
    Kappa {
        kappa: f64,
        mbar: f64,
        kv: f64,
        kp: f64,
    },
    Servo(Scheme, &'a GeneralGains<f64>),
}

fn claim<'a>(spec: &'a PairSpec) -> Claim<'a> {
    let pair = spec.generic();
    match (&spec.law, spec.law_name) {
        (Law::Task(law), name) => {
            let labels = match (&law.impedance, name) {
                (None, "ideal_iii") => ["(5.9) f_m = f_s", "(5.12) e_y'' + K1 e_y' + K2 e_y = 0"],
                (Some(_), "intervenient") => [
                    "(5.18) f_m - f_s = M^ xdd_ms + B^ xd_ms + C^ (x_ms - x_ref)",
                    "(5.19) e_y'' + K1 e_y' + K2 e_y = A_lam f_ms",
                ],
                (z, name) => panic!("law {name} with impedance {z:?}"),
            };
            Claim::Task {
                law,
                map: Map::of_law(law, &pair.master, &pair.slave),
                labels,
            }
        }
        (Law::Isomorphic(law), name) => {
            let labels = match (&law.virtual_arm, name) {
                (None, "isomorphic_ideal_iii") => ["(5.28) J_m^T f_m = J_s^T f_s", "(5.31) e'' + G1 e' + G2 e = 0"],
                (Some(_), "isomorphic_virtual") => [
                    "(5.37) J_m^T f_m - J_s^T f_s = M~ qdd_ms + h~ + B~ qd_ms + C~ (q_ms - q_ref)",
                    "(5.38) e'' + G1 e' + G2 e = A~ tau_fms",
                ],
                (_, name) => panic!("law {name} with a virtual arm or without one"),
            };
            Claim::Isomorphic { law, labels }
        }
        (Law::OneDof(OneDofLaw::General(k), scale), "general_1dof") => Claim::General(k, *scale),
        (Law::OneDof(OneDofLaw::General(k), scale), name) => {
            assert_eq!(
                *scale,
                Scale::ONE,
                "{name}: the servos' identities are written unscaled"
            );
            let servo = match name {
                "symmetric_position_servo" => Scheme::PositionServo,
                "force_reflection" => Scheme::ForceReflection,
                "force_reflecting_servo" => Scheme::ForceReflectingServo,
                other => panic!("a 1-DOF general law named {other}"),
            };
            Claim::Servo(servo, k)
        }
        (&Law::OneDof(OneDofLaw::Kappa { kappa, mass, kv, kp }, scale), _) => {
            assert_eq!(scale, Scale::ONE, "kappa: the identities are written unscaled");
            Claim::Kappa {
                kappa,
                mbar: mass,
                kv,
                kp,
            }
        }
    }
}

/// FNV-1a: one seed per pair.
fn seed(name: &str) -> u64 {
    name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Closes the loop of the generated controller `law` of pair `name` at
/// `STATES` random states and checks the property its law claims.
fn check(name: &str, law: Controller, dofs: (usize, usize)) {
    let spec = load(name);
    assert_eq!(
        (spec.master.dof(), spec.slave.dof()),
        dofs,
        "{name}: the generated arms' joints"
    );
    let pair = spec.generic();
    let claim = claim(&spec);
    let w_min = if matches!(claim, Claim::Task { .. }) {
        W_MIN
    } else {
        0.0
    };
    // The no-force case's properties hold where M_m = M_s: at q_s = q_m.
    let no_force = matches!(&spec.law, Law::Isomorphic(l) if l.special == Some(SpecialCase::NoForce));
    let near = (spec.master.name == spec.slave.name).then_some(if no_force { 0.0 } else { 0.3 });
    let mut rng = Rng::new(seed(name));
    let mut worst = Worst::default();
    let mut notes = Vec::new();
    let robots = [&spec.master, &spec.slave];
    let drawn = for_states(
        &mut rng,
        robots,
        [&pair.master, &pair.slave],
        &spec.task,
        near,
        w_min,
        |rng, m, s| {
            let lp = close(law, m, s, &Surroundings::random(rng), &mut worst);
            let context = format!(
                "{name}, q_m = {:?}, qd_m = {:?}, q_s = {:?}, qd_s = {:?}",
                m.q, m.qd, s.q, s.qd
            );
            match &claim {
                Claim::Task { law, map, labels } => {
                    let (f, d) = task_residuals(law, &spec.task, map, m, s, &lp);
                    worst.see(labels[0], f, &context);
                    worst.see(labels[1], d, &context);
                }
                Claim::Isomorphic { law, labels } => {
                    let (f, d) = joint_residuals(law, m, s, &lp);
                    worst.see(labels[0], f, &context);
                    worst.see(labels[1], d, &context);
                }
                Claim::General(k, scale) => {
                    let (zp, zf) = (scale.position, scale.force);
                    let (mm, bm) = mass_and_viscosity(m, robots[0]);
                    let (ms, bs) = mass_and_viscosity(s, robots[1]);
                    let design = OneDofDesign::read_off(k, (mm, bm), (zf * ms / zp, zf * bs / zp));
                    if notes.is_empty() {
                        notes.push(format!("the design the 16 gains are (at the first state): {design:?}"));
                    }
                    let gains = design.gains();
                    let diff: Vec<f64> = (0..16).map(|i| gains[i] - k[i]).collect();
                    worst.see(
                        "the 16 gains = (3.22)-(3.23) of the design read off them",
                        relative(&diff, &[&k[..]]),
                        &format!("{design:?}"),
                    );
                    let (f, d) = one_dof_residuals(
                        one_dof(m, &lp.qdd_m, &lp.f_m),
                        one_dof(s, &lp.qdd_s, &lp.f_s),
                        *scale,
                        (design.mh, design.bh, design.ch, design.lambda),
                        (design.k1, design.k2),
                    );
                    worst.see("(3.20) f_m - f_s = m^ a_ms + b^ v_ms + c^ x_ms", f, &context);
                    worst.see("(3.21) e'' + k1 e' + k2 e = lambda f_ms", d, &context);
                }
                &Claim::Kappa { kappa, mbar, kv, kp } => {
                    let (mm, bm) = mass_and_viscosity(m, robots[0]);
                    let (ms, bs) = mass_and_viscosity(s, robots[1]);
                    assert_eq!((mm, bm), (ms, bs), "kappa: the identities are written for equal arms");
                    let signals = (one_dof(m, &lp.qdd_m, &lp.f_m), one_dof(s, &lp.qdd_s, &lp.f_s));
                    let (f, d) = one_dof_residuals(
                        signals.0,
                        signals.1,
                        Scale::ONE,
                        (2.0 * (mm - kappa * mbar), 2.0 * bm, 0.0, 0.0),
                        ((2.0 * kv + bm) / mm, 2.0 * kp / mm),
                    );
                    worst.see("kappa: f_m - f_s = 2 (m - kappa Mbar) a_ms + 2 b v_ms", f, &context);
                    worst.see("kappa: e'' + (2 K_v + b)/m e' + 2 K_p/m e = 0", d, &context);
                    // CONTROL.md 2.5 as written (b = 0): not what these arms do.
                    let (f, d) = one_dof_residuals(
                        signals.0,
                        signals.1,
                        Scale::ONE,
                        (2.0 * (1.0 - kappa) * mbar, 0.0, 0.0, 0.0),
                        (2.0 * kv / mbar, 2.0 * kp / mbar),
                    );
                    worst.record(
                        "[not asserted] kappa without the arms' b: f_m - f_s = 2 (1 - kappa) Mbar a_ms",
                        f,
                    );
                    worst.record(
                        "[not asserted] kappa without the arms' b: e'' + 2 K_v/Mbar e' + 2 K_p/Mbar e = 0",
                        d,
                    );
                }
                &Claim::Servo(servo, k) => {
                    let gains = servo_gains(servo, k);
                    let (kp, kv, kf, error) = gains;
                    if notes.is_empty() {
                        notes.push(format!("k_p = {kp}, k_v = {kv}, k_f = {kf}, error damping {error}"));
                    }
                    let master_label = match (servo, error) {
                        (Scheme::PositionServo, false) => {
                            "position servo: M_m a_m + h_m - f_m = k_p (x_s - x_m) - k_v v_m"
                        }
                        (Scheme::PositionServo, true) => {
                            "position servo: M_m a_m + h_m - f_m = k_p (x_s - x_m) + k_v (v_s - v_m)"
                        }
                        (Scheme::ForceReflection, _) => "force reflection: M_m a_m + h_m - f_m = -f_s",
                        (Scheme::ForceReflectingServo, _) => {
                            "force-reflecting servo: M_m a_m + h_m - f_m = -f_s + k_f (f_m - f_s)"
                        }
                    };
                    let (master, slave) = servo_residuals(servo, gains, m, s, &lp);
                    worst.see(master_label, master, &context);
                    let slave_label = if error {
                        "slave servo: M_s a_s + h_s + f_s = k_p (x_m - x_s) + k_v (v_m - v_s)"
                    } else {
                        "slave servo: M_s a_s + h_s + f_s = k_p (x_m - x_s) - k_v v_s"
                    };
                    worst.see(slave_label, slave, &context);
                }
            }
        },
    );
    notes.insert(0, format!("{STATES} states accepted of {drawn} drawn"));
    worst.report(name, &notes);
}

macro_rules! pair_test {
    ($name:ident) => {
        #[test]
        fn $name() {
            use pairs::$name as generated;
            let none = generated::Damping { w0: 0.0, k0: 0.0 };
            let law = |m: &Arm, s: &Arm, z: &[f64]| -> Vec<f64> {
                let (nm, ns) = (generated::MASTER_DOF, generated::SLAVE_DOF);
                let master = generated::ArmSignals::<{ generated::MASTER_DOF }> {
                    q: joints(&m.q),
                    qd: joints(&m.qd),
                    qdd: joints(&z[..nm]),
                    wrench: wrench(&z[nm + ns..]),
                };
                let slave = generated::ArmSignals::<{ generated::SLAVE_DOF }> {
                    q: joints(&s.q),
                    qd: joints(&s.qd),
                    qdd: joints(&z[nm..nm + ns]),
                    wrench: wrench(&z[nm + ns + 6..]),
                };
                let t = generated::control_with_damping(&master, &slave, &none);
                t.tau_master.iter().chain(t.tau_slave.iter()).copied().collect()
            };
            check(
                stringify!($name),
                &law,
                (generated::MASTER_DOF, generated::SLAVE_DOF),
            );
        }
    };
}

pair_test!(ch6_force_reflecting_servo);
pair_test!(ch6_force_reflection);
pair_test!(ch6_kappa_0);
pair_test!(ch6_kappa_0_5);
pair_test!(ch6_kappa_0_8);
pair_test!(ch6_position_servo);
pair_test!(planar2_intervenient_no_acceleration);
pair_test!(planar2_isomorphic);
pair_test!(planar2_task);
pair_test!(planar2_virtual);
pair_test!(planar2_virtual_no_acceleration);
pair_test!(planar2_virtual_no_force);
pair_test!(planar3_operator);
pair_test!(puma560_stanford);
pair_test!(slider1_force_reflecting_servo);
pair_test!(slider1_force_reflection);
pair_test!(slider1_general);
pair_test!(slider1_ideal_iii);
pair_test!(slider1_intervenient);
pair_test!(slider1_kappa);
pair_test!(slider1_no_acceleration);
pair_test!(slider1_no_force);
pair_test!(slider1_position_servo);

/// Every shipped pair file has a test above.
#[test]
fn every_pair_is_checked() {
    let tested = include_str!("pairs_closed_loop.rs");
    let mut names: Vec<String> = std::fs::read_dir(workspace_root().join("robots/pairs"))
        .expect("robots/pairs")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .map(|p| p.file_stem().expect("a name").to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(!names.is_empty(), "no pair files");
    for name in names {
        assert!(
            tested.contains(&format!("pair_test!({name});")),
            "robots/pairs/{name}.yaml has no test"
        );
    }
}
