//! `symdyn analyze SCENARIO.yaml`: the chapter 2 analyses of a 1-DOF
//! scenario's law (DESIGN.md "Analysis of a 1-DOF pair").
//!
//! The pair's generic law is read off as the 16 gains of (2.5)-(2.6) at the
//! scenario's start (it must be linear in the signals there: every 1-DOF
//! law of a pair file is); the arms are `m = M(q_0)` and `b` = each joint's
//! viscous coefficient; the operator and the object are the scenario's
//! impedances.

use serde::Serialize;

use crate::analysis::{
    self, AnalysisSettings, ArmSignals, Arms, Complex, FrequencyUnit, GeneralLaw, IdealResponse, Impedance, Object,
    TwoPort, Weight,
};
use crate::control::bilateral::{self, Signals};
use crate::error::Error;
use crate::recursions::jacobian::jacobian;
use crate::recursions::mass_matrix::mass_matrix;
use crate::scenario::{Environment, Operator, ScenarioSpec};

/// `symdyn analyze`'s options (defaults: CONTROL.md 4.4, interpretation A).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Options {
    /// `w_max` of the indices (rad/s).
    pub w_max: f64,
    /// The lag `T` of the weight (s); 0 for no weight.
    pub lag: f64,
    /// Integrate over `f` in Hz instead of `w` in rad/s.
    pub hertz: bool,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            w_max: 2.0 * std::f64::consts::PI * 100.0,
            lag: 1.0 / (2.0 * std::f64::consts::PI * 50.0),
            hertz: false,
        }
    }
}

/// Conditions (A)-(D) as JSON writes them.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub(crate) struct ConditionsJson {
    A: bool,
    B: bool,
    C: bool,
    D: bool,
}

/// The report (DESIGN.md's keys first, then what they were computed from).
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Report {
    pub conditions: ConditionsJson,
    pub ideal_response: Option<&'static str>,
    pub j_p: f64,
    pub j_f: f64,
    pub j_p_relative: Option<f64>,
    pub j_f_relative: Option<f64>,
    pub stable: bool,
    pub max_root_real_part: f64,
    pub max_singular_value: f64,
    pub at_frequency: f64,
    pub passive: bool,
    /// The 16 gains read off the pair's law, by their pair-file names.
    pub gains: std::collections::BTreeMap<&'static str, f64>,
    /// `{ "m", "b" }` of each arm.
    pub master: [f64; 2],
    pub slave: [f64; 2],
    /// `{ m, b, c }` of the operator and the object (`null`: no object).
    pub operator: [f64; 3],
    pub object: Option<[f64; 3]>,
    pub w_max: f64,
    pub lag: f64,
    pub unit: &'static str,
}

/// What the analysis is of, from the scenario.
pub(crate) struct Setting {
    pub law: GeneralLaw,
    pub arms: Arms,
    pub operator: Impedance,
    pub object: Object,
}

/// The 1-DOF setting of `spec`, or a usage error saying why it has none.
pub(crate) fn setting(spec: &ScenarioSpec) -> Result<Setting, Error> {
    let file = spec.path.display();
    let usage = |message: String| Error::Usage {
        message: format!("{file}: {message}"),
    };
    let pair = spec.pair.generic();
    let (n_m, n_s) = (pair.master.dof(), pair.slave.dof());
    if n_m != 1 || n_s != 1 {
        return Err(usage(format!(
            "`symdyn analyze` analyses 1-DOF pairs (chapter 2); this pair's arms have {n_m} and {n_s} joints"
        )));
    }
    let operator = match &spec.operator {
        Operator::Impedance {
            mass,
            damping,
            stiffness,
        } if mass.len() == 1 => Impedance::new(mass[0], damping[0], stiffness[0]),
        _ => return Err(usage("the analysis needs a 1-DOF impedance operator".into())),
    };
    let object = match &spec.environment {
        Environment::Free => Object::FreeSpace,
        Environment::Impedance {
            mass,
            damping,
            stiffness,
        } => Object::Impedance(Impedance::new(mass[0], damping[0], stiffness[0])),
        Environment::Wall { .. } => {
            return Err(usage(
                "a unilateral wall is not linear; the analysis takes an impedance object or none".into(),
            ));
        }
    };
    let (q_m, q_s) = (spec.start.master.clone(), spec.start.slave.clone());
    let arm = |model: &crate::recursions::Model<f64>, q: &[f64]| analysis::Arm {
        m: mass_matrix(model, q)[0][0],
        b: model.links[0].viscous,
    };
    let arms = Arms {
        master: arm(&pair.master, &q_m),
        slave: arm(&pair.slave, &q_s),
    };
    // The wrench whose generalized force on the joint is f: on the task row, f / J_r.
    let row = spec.pair.task.rows().first().copied().unwrap_or(0);
    let j_m = jacobian(&pair.master, &q_m).column(0)[row];
    let j_s = jacobian(&pair.slave, &q_s).column(0)[row];
    if j_m == 0.0 || j_s == 0.0 {
        return Err(usage(
            "the joint does not move the tool along the task component at the start".into(),
        ));
    }
    let signals = |q0: &[f64], s: &ArmSignals, j: f64| {
        let mut wrench = [0.0; 6];
        wrench[row] = s.f / j;
        Signals {
            q: vec![q0[0] + s.x],
            qd: vec![s.v],
            qdd: vec![s.a],
            wrench,
        }
    };
    let failed = std::cell::Cell::new(false);
    let law =
        GeneralLaw::read_off(
            |m, s| match bilateral::control(&pair, &signals(&q_m, m, j_m), &signals(&q_s, s, j_s)) {
                Some(t) => (t.master[0], t.slave[0]),
                None => {
                    failed.set(true);
                    (f64::NAN, f64::NAN)
                }
            },
        );
    // Linear: a combination of the signals gives the combination of the gains.
    let probe_m = ArmSignals {
        x: 0.3,
        v: -0.7,
        a: 1.1,
        f: 0.9,
    };
    let probe_s = ArmSignals {
        x: -0.4,
        v: 0.5,
        a: -1.3,
        f: 0.6,
    };
    let zero = ArmSignals::default();
    let at = |m: &ArmSignals, s: &ArmSignals| {
        bilateral::control(&pair, &signals(&q_m, m, j_m), &signals(&q_s, s, j_s)).map(|t| (t.master[0], t.slave[0]))
    };
    let (direct, base) = (at(&probe_m, &probe_s), at(&zero, &zero));
    let (predicted_m, predicted_s) = law.torques(&probe_m, &probe_s);
    let linear = match (direct, base) {
        (Some((dm, ds)), Some((bm, bs))) => {
            let scale = 1.0 + dm.abs().max(ds.abs());
            (dm - bm - predicted_m).abs() < 1e-9 * scale && (ds - bs - predicted_s).abs() < 1e-9 * scale
        }
        _ => false,
    };
    if failed.get() || !linear {
        return Err(usage(
            "the pair's law is not linear in the arms' signals at the start, so it has no 16 gains to analyse".into(),
        ));
    }
    Ok(Setting {
        law,
        arms,
        operator,
        object,
    })
}

/// The settings for `options`.
pub(crate) fn settings(options: &Options) -> Result<AnalysisSettings, Error> {
    if !(options.w_max.is_finite() && options.w_max > 0.0 && options.lag.is_finite() && options.lag >= 0.0) {
        return Err(Error::Usage {
            message: format!(
                "--w-max {} --lag {}: w_max must be positive and the lag non-negative",
                options.w_max, options.lag
            ),
        });
    }
    let mut settings = AnalysisSettings::default();
    settings.indices.w_max = options.w_max;
    settings.indices.weight = if options.lag > 0.0 {
        Weight::FirstOrderLag {
            time_constant: options.lag,
        }
    } else {
        Weight::Unit
    };
    settings.indices.unit = if options.hertz {
        FrequencyUnit::Hertz
    } else {
        FrequencyUnit::RadPerSecond
    };
    Ok(settings)
}

/// The analysis of `spec`'s 1-DOF setting.
pub(crate) fn report(spec: &ScenarioSpec, options: &Options) -> Result<(Setting, Report), Error> {
    let setting = setting(spec)?;
    let settings = settings(options)?;
    let a = analysis::analyze(
        &setting.law,
        &setting.arms,
        &setting.operator,
        &setting.object,
        &settings,
    )
    .map_err(|e| Error::Simulation {
        file: spec.path.display().to_string(),
        message: format!("the analysis failed: {e}"),
    })?;
    let g = &setting.law;
    let gains = [
        g.k_mpm, g.kd_mpm, g.kdd_mpm, g.k_mfm, g.k_mps, g.kd_mps, g.kdd_mps, g.k_mfs, g.k_spm, g.kd_spm, g.kdd_spm,
        g.k_sfm, g.k_sps, g.kd_sps, g.kdd_sps, g.k_sfs,
    ];
    let report = Report {
        conditions: ConditionsJson {
            A: a.conditions.a,
            B: a.conditions.b,
            C: a.conditions.c,
            D: a.conditions.d,
        },
        ideal_response: a.ideal_response.map(|r| match r {
            IdealResponse::I => "I",
            IdealResponse::II => "II",
            IdealResponse::III => "III",
        }),
        j_p: a.j_p,
        j_f: a.j_f,
        j_p_relative: a.j_p_relative,
        j_f_relative: a.j_f_relative,
        stable: a.stable,
        max_root_real_part: a.max_root_real_part,
        max_singular_value: a.max_singular_value,
        at_frequency: a.at_frequency,
        passive: a.passive,
        gains: bilateral::GENERAL_GAIN_NAMES.iter().copied().zip(gains).collect(),
        master: [setting.arms.master.m, setting.arms.master.b],
        slave: [setting.arms.slave.m, setting.arms.slave.b],
        operator: [setting.operator.m, setting.operator.b, setting.operator.c],
        object: match setting.object {
            Object::Impedance(z) => Some([z.m, z.b, z.c]),
            _ => None,
        },
        w_max: options.w_max,
        lag: options.lag,
        unit: if options.hertz { "Hz" } else { "rad/s" },
    };
    Ok((setting, report))
}

/// The frequency responses the analysis plots, on `logspace(-1, 4, n)`
/// rad/s: `|G_mp|, |G_sp|, |G_mf|, |G_sf|`, `|G_mp - G_sp|`, `|G_mf -
/// G_sf|` and `sigma_max(S(jw))`.
pub(crate) struct Responses {
    pub w: Vec<f64>,
    pub g_mp: Vec<f64>,
    pub g_sp: Vec<f64>,
    pub g_mf: Vec<f64>,
    pub g_sf: Vec<f64>,
    pub position_difference: Vec<f64>,
    pub force_difference: Vec<f64>,
    pub sigma_max: Vec<f64>,
}

/// [`Responses`] of `setting` at `n` frequencies.
pub(crate) fn responses(setting: &Setting, n: usize) -> Responses {
    let two_port = TwoPort::new(&setting.law, &setting.arms);
    let tf = two_port.transfer_functions(&setting.object, &setting.operator);
    let w: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(-1.0 + 5.0 * i as f64 / (n.max(2) - 1) as f64))
        .collect();
    let at = |r: &analysis::Rational| -> Vec<Complex> { w.iter().map(|&w| r.eval(Complex::new(0.0, w))).collect() };
    let (mp, sp, mf, sf) = (at(&tf.g_mp), at(&tf.g_sp), at(&tf.g_mf), at(&tf.g_sf));
    let abs = |v: &[Complex]| v.iter().map(|c| c.abs()).collect::<Vec<f64>>();
    let diff = |a: &[Complex], b: &[Complex]| a.iter().zip(b).map(|(a, b)| (*a - *b).abs()).collect::<Vec<f64>>();
    let sigma_max = w
        .iter()
        .map(|&w| analysis::singular_values(&two_port.scattering_matrix(Complex::new(0.0, w)))[0])
        .collect();
    Responses {
        g_mp: abs(&mp),
        g_sp: abs(&sp),
        g_mf: abs(&mf),
        g_sf: abs(&sf),
        position_difference: diff(&mp, &sp),
        force_difference: diff(&mf, &sf),
        sigma_max,
        w,
    }
}

/// The report as text, one quantity per line.
pub(crate) fn text(r: &Report) -> String {
    let opt = |v: Option<f64>| v.map_or("undefined (Z_L = 0 or infinity)".to_string(), |v| format!("{v:.6e}"));
    let c = &r.conditions;
    format!(
        "conditions: (A) {} (B) {} (C) {} (D) {}\n\
         ideal response: {}\n\
         J_p = {:.6e} m/(N s)   J_f = {:.6e} 1/s   (w_max = {} rad/s, T = {} s, over {})\n\
         J_p relative = {}   J_f relative = {}\n\
         stable: {} (largest root real part {:.6e})\n\
         sigma_max(S(jw)) = {:.9} at w = {:.6e} rad/s: {}\n",
        c.A,
        c.B,
        c.C,
        c.D,
        r.ideal_response.unwrap_or("none"),
        r.j_p,
        r.j_f,
        r.w_max,
        r.lag,
        r.unit,
        opt(r.j_p_relative),
        opt(r.j_f_relative),
        r.stable,
        r.max_root_real_part,
        r.max_singular_value,
        r.at_frequency,
        if r.passive { "passive" } else { "not passive" }
    )
}

/// The analysis figure in `out`: the Bode magnitudes of the transfer
/// functions (2.39)-(2.42), the differences `|G_mp - G_sp|` and `|G_mf -
/// G_sf|` that J_p and J_f integrate, and `sigma_max(S(jw))` of (2.59).
#[cfg(feature = "plot")]
pub(crate) fn write_plots(spec: &ScenarioSpec, setting: &Setting, out: &std::path::Path) -> Result<(), Error> {
    use crate::plot::{Dash, Figure, LinePanel, MASTER, SLAVE, Scale, Series};
    std::fs::create_dir_all(out).map_err(|error| Error::Io {
        path: out.to_path_buf(),
        action: "create the output directory",
        error,
    })?;
    let r = responses(setting, 801);
    let w = &r.w;
    let log = |p: LinePanel| p.x_scale(Scale::Log).y_scale(Scale::Log);
    let figure = Figure::new()
        .title(format!("{}: {} (chapter 2 analyses)", spec.name, spec.pair.law_name))
        .columns(2)
        .panel(log(LinePanel::new(
            "positions per operator force",
            "w [rad/s]",
            "|G| [m/N]",
        )
        .series(Series::xy("|G_mp|", w, &r.g_mp).colour(MASTER))
        .series(Series::xy("|G_sp|", w, &r.g_sp).colour(SLAVE).dash(Dash::Dashed))))
        .panel(log(LinePanel::new("forces per operator force", "w [rad/s]", "|G| [-]")
            .series(Series::xy("|G_mf|", w, &r.g_mf).colour(MASTER))
            .series(Series::xy("|G_sf|", w, &r.g_sf).colour(SLAVE).dash(Dash::Dashed))))
        .panel(log(LinePanel::new(
            "position and force transmission errors",
            "w [rad/s]",
            "magnitude",
        )
        .series(Series::xy("|G_mp - G_sp| [m/N]", w, &r.position_difference).colour(MASTER))
        .series(
            Series::xy("|G_mf - G_sf| [-]", w, &r.force_difference)
                .colour(SLAVE)
                .dash(Dash::Dashed),
        )))
        .panel(
            LinePanel::new(
                "passivity: largest singular value of S(jw)",
                "w [rad/s]",
                "sigma_max [-]",
            )
            .x_scale(Scale::Log)
            .series(Series::xy("sigma_max(S(jw))", w, &r.sigma_max).colour(MASTER))
            .series(
                Series::xy("1 (passive below)", &[w[0], w[w.len() - 1]], &[1.0, 1.0])
                    .colour(7)
                    .dash(Dash::Dotted),
            ),
        );
    figure
        .write(out, &format!("{}_analysis", spec.name))
        .map(|_| ())
        .map_err(|e| super::simulate::plot_error(out, e))
}

/// Without the `plot` feature no figure is written.
#[cfg(not(feature = "plot"))]
pub(crate) fn write_plots(spec: &ScenarioSpec, setting: &Setting, out: &std::path::Path) -> Result<(), Error> {
    let r = responses(setting, 2);
    let _ = (
        spec,
        out,
        r.w,
        r.g_mp,
        r.g_sp,
        r.g_mf,
        r.g_sf,
        r.position_difference,
        r.force_difference,
        r.sigma_max,
    );
    Ok(())
}
