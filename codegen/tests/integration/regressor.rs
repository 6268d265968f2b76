//! The identification regressor of the generic recursion
//! ([`symdyn::recursions::base_parameters::regressor`]) against an independent
//! derivation: the joint torques are linear in each link's standard
//! parameters, so changing one standard parameter by `delta` (the link's
//! mass, centre of mass and inertia about it re-derived from the changed
//! set) changes the torques of the textbook recursion (centre-of-mass form,
//! another path than the regressor's) by `delta` times the regressor's
//! columns, weighted by the coefficients `BASE_PARAMETERS` gives that
//! standard parameter. A wrong column, a wrong or missing coefficient, or a
//! standard parameter that acts on the torques but is in no combination,
//! fails. On every robot (robots/ and random arms), in the frames as written
//! and (the PUMA 560, the Stanford arm) the optimal ones, with random
//! inertials, not the file's: the combinations depend on the kinematics and
//! gravity only.

use super::helpers::{Rng, all_robots, load, random_state, workspace_root};
use symdyn::FramedRobot;
use symdyn::recursions::base_parameters::OriginInertia;
use symdyn::recursions::base_parameters::{
    BaseParameter, PER_LINK, base_values, regressor, regrouping, standard_parameters,
};
use symdyn::recursions::luh::{self, Form};
use symdyn::recursions::{Mat3, Model, Vec3};

/// `model` with random physical inertials and friction on every link: mass
/// in [1, 3] kg, centre of mass within 0.3 m, inertia about it `A A^T + 0.01 E`.
fn random_inertials(rng: &mut Rng, model: &Model<f64>) -> Model<f64> {
    let mut m = model.clone();
    for l in &mut m.links {
        l.mass = rng.uniform(1.0, 3.0);
        l.com = Vec3::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        let a: Vec<f64> = rng.vec(9, -0.3, 0.3);
        let mut i = [[0.0; 3]; 3];
        for r in 0..3 {
            for c in 0..3 {
                i[r][c] = (0..3).map(|k| a[3 * r + k] * a[3 * c + k]).sum::<f64>() + if r == c { 0.01 } else { 0.0 };
            }
        }
        l.inertia = Mat3::from_rows(i);
        l.viscous = rng.uniform(0.0, 2.0);
    }
    m
}

/// `model` with the standard parameters `phi` (ten per link): `m = M`,
/// `c = h / m`, `I_c = I_o - m (|c|^2 E - c c^T)`.
fn with_standard(model: &Model<f64>, phi: &[f64]) -> Model<f64> {
    let mut m = model.clone();
    for (l, a) in m.links.iter_mut().zip(phi.chunks(PER_LINK)) {
        let mass = a[9];
        let c = [a[6] / mass, a[7] / mass, a[8] / mass];
        let io = [[a[0], a[3], a[4]], [a[3], a[1], a[5]], [a[4], a[5], a[2]]];
        let cc: f64 = c.iter().map(|x| x * x).sum();
        let mut ic = [[0.0; 3]; 3];
        for r in 0..3 {
            for k in 0..3 {
                let e = if r == k { cc } else { 0.0 };
                ic[r][k] = io[r][k] - mass * (e - c[r] * c[k]);
            }
        }
        l.mass = mass;
        l.com = Vec3::new(c[0], c[1], c[2]);
        l.inertia = Mat3::from_rows(ic);
    }
    m
}

fn standard(model: &Model<f64>) -> Vec<f64> {
    model
        .links
        .iter()
        .flat_map(|l| standard_parameters(&OriginInertia::of(l)))
        .collect()
}

/// The textbook recursion (centre-of-mass form), no tip wrench.
fn torques(model: &Model<f64>, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    luh::inverse_dynamics_in_form(model, q, qd, qdd, None, Form::TEXTBOOK)
}

/// `Y v` for the regressor's columns `y`.
fn times(y: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    let n = y.first().map_or(0, Vec::len);
    (0..n).map(|r| y.iter().zip(v).map(|(c, x)| c[r] * x).sum()).collect()
}

/// `a` equals `b` to `1e-9` of `scale`.
fn close(a: &[f64], b: &[f64], scale: f64, what: &str) {
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= 1e-9 * scale.max(1e-9),
            "{what}: [{k}] = {x:e}, expected {y:e} (scale {scale:e})"
        );
    }
}

/// The checks of the module doc for one robot's model, at a few random states.
fn check(rng: &mut Rng, robot: &symdyn::Robot, framed: &FramedRobot, label: &str) -> usize {
    let file_model = Model::numeric(framed);
    let found = regrouping(&file_model).unwrap_or_else(|| panic!("{label}: a regrouping that passes its check"));
    let base: &[BaseParameter] = &found.base;
    let model = random_inertials(rng, &file_model);
    let n = model.dof();
    let phi = standard(&model);
    for s in 0..3 {
        let (q, qd, qdd) = random_state(rng, robot);
        let at = format!("{label} state {s}");
        let tau = torques(&model, &q, &qd, &qdd);
        let scale = tau.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for form in Form::ALL {
            let y = regressor(&model, base, &q, &qd, &qdd, form);
            assert_eq!(y.len(), base.len() + n, "{at}: one column per base parameter and joint");
            // The torques of the random inertials (not those the regrouping saw).
            let values = base_values(&model, base);
            close(&times(&y, &values), &tau, scale, &format!("{at} {form:?}: Y * values"));
        }
        let y = regressor(&model, base, &q, &qd, &qdd, Form::REFINED);
        let values = base_values(&model, base);
        // Each standard parameter changed alone.
        for p in 0..phi.len() {
            let delta = 0.5;
            let mut changed = phi.clone();
            changed[p] += delta;
            let m2 = with_standard(&model, &changed);
            let diff: Vec<f64> = torques(&m2, &q, &qd, &qdd)
                .iter()
                .zip(&tau)
                .map(|(a, b)| a - b)
                .collect();
            // Delta times the columns whose combination holds p, with its coefficient.
            let weights: Vec<f64> = (0..y.len())
                .map(|k| {
                    base.get(k)
                        .map_or(0.0, |b| b.terms.iter().filter(|t| t.0 == p).map(|t| t.1 * delta).sum())
                })
                .collect();
            close(
                &diff,
                &times(&y, &weights),
                scale,
                &format!("{at}: standard parameter {p}"),
            );
            // The same through base_values of the changed model.
            let v2 = base_values(&m2, base);
            let dv: Vec<f64> = v2.iter().zip(&values).map(|(a, b)| a - b).collect();
            close(
                &dv,
                &weights,
                1.0,
                &format!("{at}: base values, standard parameter {p}"),
            );
        }
        // A kept standard parameter changes its own column's value alone: the column is the torque per unit.
        for (k, b) in base.iter().enumerate() {
            let mut changed = phi.clone();
            changed[b.index] += 1.0;
            let m2 = with_standard(&model, &changed);
            let diff: Vec<f64> = torques(&m2, &q, &qd, &qdd)
                .iter()
                .zip(&tau)
                .map(|(a, b)| a - b)
                .collect();
            close(&diff, &y[k], scale, &format!("{at}: column {k}"));
        }
        // Friction: each joint's coefficient alone.
        for j in 0..n {
            let mut m2 = model.clone();
            m2.links[j].viscous += 1.0;
            let diff: Vec<f64> = torques(&m2, &q, &qd, &qdd)
                .iter()
                .zip(&tau)
                .map(|(a, b)| a - b)
                .collect();
            close(&diff, &y[base.len() + j], scale, &format!("{at}: friction column {j}"));
        }
    }
    base.len()
}

/// The columns of the generic regressor against the torques' changes, on
/// every robot, as written.
#[test]
fn regressor_columns_are_the_torques_per_unit_of_their_parameters() {
    let mut rng = Rng::new(0x1de7);
    for (name, robot) in all_robots() {
        check(
            &mut rng,
            &robot,
            &FramedRobot::as_written(&robot),
            &format!("{name} as written"),
        );
    }
}

/// The same in the optimal frames the generated code uses (PUMA 560, Stanford
/// arm), the PUMA 560's base parameters counted.
#[test]
fn regressor_columns_in_the_optimal_frames() {
    let mut rng = Rng::new(0x0b7);
    for name in ["puma560", "stanford"] {
        let robot = load(&workspace_root().join(format!("robots/{name}.yaml")));
        let framed = symdyn::framed(&robot, symdyn::FrameChoice::Optimal, symdyn::ParamMode::Folded);
        let count = check(&mut rng, &robot, &framed, &format!("{name} optimal"));
        let written = check(&mut rng, &robot, &FramedRobot::as_written(&robot), name);
        assert_eq!(count, written, "{name}: as many base parameters in any frames");
    }
}

/// The base parameters are independent: the regressor stacked over many
/// states has full column rank (so least squares has one solution), on every
/// robot.
#[test]
fn regressor_columns_are_independent() {
    let mut rng = Rng::new(0x5eed);
    for (name, robot) in all_robots() {
        let model = Model::numeric(&FramedRobot::as_written(&robot));
        let found = regrouping(&model).expect("a regrouping");
        let p = found.base.len() + model.dof();
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); p];
        for _ in 0..4 * p.div_ceil(model.dof()) {
            let (q, qd, qdd) = random_state(&mut rng, &robot);
            for (c, y) in columns
                .iter_mut()
                .zip(regressor(&model, &found.base, &q, &qd, &qdd, Form::REFINED))
            {
                c.extend(y);
            }
        }
        // Gram-Schmidt, twice: each column keeps a part independent of the others.
        let mut basis: Vec<Vec<f64>> = Vec::new();
        for (k, col) in columns.iter().enumerate() {
            let own = col.iter().map(|x| x * x).sum::<f64>().sqrt();
            let mut rest = col.clone();
            for _ in 0..2 {
                for b in &basis {
                    let d: f64 = b.iter().zip(&rest).map(|(x, y)| x * y).sum();
                    for (x, bi) in rest.iter_mut().zip(b) {
                        *x -= d * bi;
                    }
                }
            }
            let left = rest.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(
                own > 0.0 && left > 1e-8 * own,
                "{name}: column {k} depends on the others ({left:e} of {own:e})"
            );
            basis.push(rest.iter().map(|x| x / left).collect());
        }
    }
}
