//! The general linear 1-DOF bilateral law (2.5)-(2.6) as 16 gains, and the laws of chapters 2,
//! 3 and 6 as gain settings of it.
//!
//! Every scheme with a formula in the thesis ((3.17)-(3.18), (3.22)-(3.23), the chapter 6
//! kappa law) is implemented here **as that formula**, a function of the signals of both arms,
//! and its 16 gains are then read off by [`GeneralLaw::read_off`] (one evaluation per signal).
//! The gain tables of CONTROL.md 2.4 are not typed in, so the tests can compare the gains with
//! them.

/// The signals of one arm that a 1-DOF law reads (CONTROL.md 1.1).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ArmSignals {
    /// Displacement `x` (m), from the rest position.
    pub x: f64,
    /// Velocity `v = x'` (m/s).
    pub v: f64,
    /// Acceleration `a = x''` (m/s^2).
    pub a: f64,
    /// Contact force (N): for the master `f_m`, the force the operator applies to the master;
    /// for the slave `f_s`, the force the slave applies to the object (chapter 2-3 signs).
    pub f: f64,
}

/// The general 1-DOF law (2.5)-(2.6) with its 16 gains.
///
/// ```text
/// tau_m = K_mpm x_m + K'_mpm v_m + K''_mpm a_m + K_mfm f_m - (K_mps x_s + K'_mps v_s + K''_mps a_s + K_mfs f_s)
/// tau_s = K_spm x_m + K'_spm v_m + K''_spm a_m + K_sfm f_m - (K_sps x_s + K'_sps v_s + K''_sps a_s + K_sfs f_s)
/// ```
///
/// Naming (CONTROL.md 2.1): the first letter after `k` is the arm driven (`m`, `s`), the
/// second the signal family (`p` position, `f` force), the third the arm measured; `kd` is the
/// thesis's `K'` (velocity gain) and `kdd` its `K''` (acceleration gain). Note the **minus sign
/// in front of every slave-signal gain**: the chapter 2 position servo's `tau_m = 500 (x_s - x_m)`
/// has `k_mps = -500`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GeneralLaw {
    /// `K_mpm` (N/m): master position into `tau_m`.
    pub k_mpm: f64,
    /// `K'_mpm` (N s/m): master velocity into `tau_m`.
    pub kd_mpm: f64,
    /// `K''_mpm` (kg): master acceleration into `tau_m`.
    pub kdd_mpm: f64,
    /// `K_mfm` (-): master force into `tau_m`.
    pub k_mfm: f64,
    /// `K_mps` (N/m): slave position into `tau_m` (with a minus sign).
    pub k_mps: f64,
    /// `K'_mps` (N s/m): slave velocity into `tau_m` (with a minus sign).
    pub kd_mps: f64,
    /// `K''_mps` (kg): slave acceleration into `tau_m` (with a minus sign).
    pub kdd_mps: f64,
    /// `K_mfs` (-): slave force into `tau_m` (with a minus sign).
    pub k_mfs: f64,
    /// `K_spm` (N/m): master position into `tau_s`.
    pub k_spm: f64,
    /// `K'_spm` (N s/m): master velocity into `tau_s`.
    pub kd_spm: f64,
    /// `K''_spm` (kg): master acceleration into `tau_s`.
    pub kdd_spm: f64,
    /// `K_sfm` (-): master force into `tau_s`.
    pub k_sfm: f64,
    /// `K_sps` (N/m): slave position into `tau_s` (with a minus sign).
    pub k_sps: f64,
    /// `K'_sps` (N s/m): slave velocity into `tau_s` (with a minus sign).
    pub kd_sps: f64,
    /// `K''_sps` (kg): slave acceleration into `tau_s` (with a minus sign).
    pub kdd_sps: f64,
    /// `K_sfs` (-): slave force into `tau_s` (with a minus sign).
    pub k_sfs: f64,
}

/// How a conventional servo damps (CONTROL.md 2.2): the two settings of the thesis differ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Damping {
    /// Each arm damps its own velocity (chapter 2, L788-802): `K'_mpm = -k_v`, `K'_sps = k_v`.
    OwnVelocity,
    /// The velocity error is damped (chapter 6, L2080-2112): `K'_mpm = K'_mps = -k_v`,
    /// `K'_spm = K'_sps = k_v`.
    VelocityError,
}

/// Position-servo gains of the conventional schemes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoGains {
    /// Position gain `k_p` (N/m).
    pub k_p: f64,
    /// Velocity gain `k_v` (N s/m).
    pub k_v: f64,
    /// Own-velocity or velocity-error damping.
    pub damping: Damping,
}

impl ServoGains {
    /// Chapter 2 example (L788-802), also chapter 3 case 2: `k_p = 500`, `k_v = 50`, own velocity.
    pub const CHAPTER_2: ServoGains = ServoGains {
        k_p: 500.0,
        k_v: 50.0,
        damping: Damping::OwnVelocity,
    };
    /// Chapter 6 experiments (L2080-2112) at the tip: `K_p = 1406.1 N/m`, `K_v = 163.5 N s/m`,
    /// velocity-error damping.
    pub const CHAPTER_6: ServoGains = ServoGains {
        k_p: 1406.1,
        k_v: 163.5,
        damping: Damping::VelocityError,
    };
}

/// The three conventional schemes of chapter 2 (2.4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConventionalScheme {
    /// Symmetric position servo: each arm servoes to the other's position.
    SymmetricPositionServo,
    /// Force reflection: `tau_m = -f_s`, the slave servoes to the master.
    ForceReflection,
    /// Force-reflecting servo: `tau_m = -f_s + K_f (f_m - f_s)`, the slave servoes to the master.
    ForceReflectingServo,
}

impl GeneralLaw {
    /// `(tau_m, tau_s)` of (2.5)-(2.6) for the given signals.
    pub fn torques(&self, master: &ArmSignals, slave: &ArmSignals) -> (f64, f64) {
        let (m, s) = (master, slave);
        let tau_m = self.k_mpm * m.x + self.kd_mpm * m.v + self.kdd_mpm * m.a + self.k_mfm * m.f
            - (self.k_mps * s.x + self.kd_mps * s.v + self.kdd_mps * s.a + self.k_mfs * s.f);
        let tau_s = self.k_spm * m.x + self.kd_spm * m.v + self.kdd_spm * m.a + self.k_sfm * m.f
            - (self.k_sps * s.x + self.kd_sps * s.v + self.kdd_sps * s.a + self.k_sfs * s.f);
        (tau_m, tau_s)
    }

    /// The gains of a linear law given as a function of the signals: each gain is the change of
    /// `tau_m` or `tau_s` when one signal is set to 1 and the others are 0 (the value at all
    /// zeros, an affine offset such as a spring rest pose, is subtracted), with the sign of
    /// (2.5)-(2.6) (slave gains negated). Exact for a law linear in the signals.
    pub fn read_off(law: impl Fn(&ArmSignals, &ArmSignals) -> (f64, f64)) -> GeneralLaw {
        let zero = ArmSignals::default();
        let (t0m, t0s) = law(&zero, &zero);
        let unit = |field: usize| {
            let mut u = ArmSignals::default();
            match field {
                0 => u.x = 1.0,
                1 => u.v = 1.0,
                2 => u.a = 1.0,
                _ => u.f = 1.0,
            }
            u
        };
        let mut master = [(0.0, 0.0); 4];
        let mut slave = [(0.0, 0.0); 4];
        for k in 0..4 {
            let (tm, ts) = law(&unit(k), &zero);
            master[k] = (tm - t0m, ts - t0s);
            let (tm, ts) = law(&zero, &unit(k));
            slave[k] = (-(tm - t0m), -(ts - t0s));
        }
        GeneralLaw {
            k_mpm: master[0].0,
            kd_mpm: master[1].0,
            kdd_mpm: master[2].0,
            k_mfm: master[3].0,
            k_mps: slave[0].0,
            kd_mps: slave[1].0,
            kdd_mps: slave[2].0,
            k_mfs: slave[3].0,
            k_spm: master[0].1,
            kd_spm: master[1].1,
            kdd_spm: master[2].1,
            k_sfm: master[3].1,
            k_sps: slave[0].1,
            kd_sps: slave[1].1,
            kdd_sps: slave[2].1,
            k_sfs: slave[3].1,
        }
    }

    /// The slave half shared by the three conventional schemes: `tau_s = k_p (x_m - x_s)` plus
    /// damping of the slave's own velocity or of the velocity error.
    fn slave_servo(servo: &ServoGains) -> GeneralLaw {
        let mut law = GeneralLaw {
            k_spm: servo.k_p,
            k_sps: servo.k_p,
            kd_sps: servo.k_v,
            ..GeneralLaw::default()
        };
        if servo.damping == Damping::VelocityError {
            law.kd_spm = servo.k_v;
        }
        law
    }

    /// Symmetric position servo: `tau_m = k_p (x_s - x_m) - k_v v_m` (own damping) or
    /// `... + k_v (v_s - v_m)` (error damping), and the mirror image for the slave.
    pub fn symmetric_position_servo(servo: &ServoGains) -> GeneralLaw {
        let mut law = GeneralLaw::slave_servo(servo);
        law.k_mpm = -servo.k_p;
        law.k_mps = -servo.k_p;
        law.kd_mpm = -servo.k_v;
        if servo.damping == Damping::VelocityError {
            law.kd_mps = -servo.k_v;
        }
        law
    }

    /// Force reflection: `tau_m = -f_s` (`K_mfs = 1`), the slave a position servo.
    pub fn force_reflection(servo: &ServoGains) -> GeneralLaw {
        GeneralLaw {
            k_mfs: 1.0,
            ..GeneralLaw::slave_servo(servo)
        }
    }

    /// Force-reflecting servo: `tau_m = -f_s + k_f (f_m - f_s)` (`K_mfm = k_f`,
    /// `K_mfs = 1 + k_f`), the slave a position servo.
    pub fn force_reflecting_servo(servo: &ServoGains, k_f: f64) -> GeneralLaw {
        GeneralLaw {
            k_mfm: k_f,
            k_mfs: 1.0 + k_f,
            ..GeneralLaw::slave_servo(servo)
        }
    }

    /// A conventional scheme with the chapter 2 example gains (L788-802): servo
    /// [`ServoGains::CHAPTER_2`], force-reflecting servo `K_mfm = 2.5`, `K_mfs = 3.5`.
    pub fn chapter2(scheme: ConventionalScheme) -> GeneralLaw {
        GeneralLaw::conventional(scheme, &ServoGains::CHAPTER_2, 2.5)
    }

    /// A conventional scheme with the chapter 6 experiment gains (L2080-2112) in chapter 2
    /// signs and tip units: servo [`ServoGains::CHAPTER_6`], force-reflecting servo `K_f = 0.3`
    /// (`K_mfm = 0.3`, `K_mfs = 1.3`).
    pub fn chapter6(scheme: ConventionalScheme) -> GeneralLaw {
        GeneralLaw::conventional(scheme, &ServoGains::CHAPTER_6, 0.3)
    }

    /// A conventional scheme; `k_f` is used only by the force-reflecting servo.
    pub fn conventional(scheme: ConventionalScheme, servo: &ServoGains, k_f: f64) -> GeneralLaw {
        match scheme {
            ConventionalScheme::SymmetricPositionServo => GeneralLaw::symmetric_position_servo(servo),
            ConventionalScheme::ForceReflection => GeneralLaw::force_reflection(servo),
            ConventionalScheme::ForceReflectingServo => GeneralLaw::force_reflecting_servo(servo, k_f),
        }
    }

    /// Ideal response III, (3.17)-(3.18), for the given arm models; its gains read off the
    /// formula.
    pub fn ideal_response_iii(arms: &Arms, k1: f64, k2: f64, k_mf: f64, k_sf: f64) -> GeneralLaw {
        GeneralLaw::read_off(|m, s| ideal_iii_torques(arms, k1, k2, k_mf, k_sf, m, s))
    }

    /// The law with intervenient impedance, (3.22)-(3.23), for the given arm models; its gains
    /// read off the formula (they equal CONTROL.md 2.4's table).
    pub fn intervenient(arms: &Arms, p: &IntervenientParams) -> GeneralLaw {
        GeneralLaw::read_off(|m, s| intervenient_torques(arms, p, m, s))
    }
}

/// The model of one arm: `m a + b v` (2.1)-(2.2); impedance `Z = m s + b` (2.11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arm {
    /// Mass `m` (kg).
    pub m: f64,
    /// Viscous coefficient `b` (N s/m).
    pub b: f64,
}

/// The models of master and slave arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arms {
    /// Master arm `m_m`, `b_m`.
    pub master: Arm,
    /// Slave arm `m_s`, `b_s`.
    pub slave: Arm,
}

impl Arms {
    /// Two equal arms.
    pub const fn equal(m: f64, b: f64) -> Arms {
        Arms {
            master: Arm { m, b },
            slave: Arm { m, b },
        }
    }

    /// The chapter 2 and 3 arms (L784, L1114): `m_m = m_s = 2.0 kg`, `b_m = b_s = 0.2 N s/m`.
    pub const THESIS: Arms = Arms::equal(2.0, 0.2);
}

/// Parameters of (3.22)-(3.23): the error dynamics `e'' + k1 e' + k2 e = lambda f_ms` (3.21),
/// the intervenient impedance `f_m - f_s = m^ a_ms + b^ v_ms + c^ x_ms` (3.20), and the force
/// gains. All zero except `k1`, `k2` gives (3.17)-(3.18).
///
/// The rest pose `x_ref` of the spring `c^` (CONTROL.md 2.4) only shifts the equilibrium, not
/// the network, so it is not a parameter here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntervenientParams {
    /// Error damping `k1` (1/s).
    pub k1: f64,
    /// Error stiffness `k2` (1/s^2).
    pub k2: f64,
    /// Force-to-error gain `lambda` (1/kg) (`lambda = 0`: ideal response I).
    pub lambda: f64,
    /// Intervenient mass `m^` (kg).
    pub m_hat: f64,
    /// Intervenient viscosity `b^` (N s/m).
    pub b_hat: f64,
    /// Intervenient stiffness `c^` (N/m).
    pub c_hat: f64,
    /// Master force gain `k_mf` (-).
    pub k_mf: f64,
    /// Slave force gain `k_sf` (-).
    pub k_sf: f64,
}

impl IntervenientParams {
    /// (3.17)-(3.18): no intervenient impedance, `lambda = 0`.
    pub const fn ideal_iii(k1: f64, k2: f64, k_mf: f64, k_sf: f64) -> IntervenientParams {
        IntervenientParams {
            k1,
            k2,
            lambda: 0.0,
            m_hat: 0.0,
            b_hat: 0.0,
            c_hat: 0.0,
            k_mf,
            k_sf,
        }
    }

    /// Chapter 3 case 1 (L1130): (3.17)-(3.18) with `k1 = 20`, `k2 = 100`, `k_mf = k_sf = 0`.
    pub const CHAPTER_3_CASE_1: IntervenientParams = IntervenientParams::ideal_iii(20.0, 100.0, 0.0, 0.0);

    /// Chapter 3 case 3 (L1136): `k1 = 20`, `k2 = 100`, `m^ = 2`, `b^ = 1`, `c^ = 0`,
    /// `lambda = 0.1`, `k_mf = k_sf = 0`.
    pub const CHAPTER_3_CASE_3: IntervenientParams = IntervenientParams {
        k1: 20.0,
        k2: 100.0,
        lambda: 0.1,
        m_hat: 2.0,
        b_hat: 1.0,
        c_hat: 0.0,
        k_mf: 0.0,
        k_sf: 0.0,
    };
}

/// Midpoint quantities `x_ms, v_ms, a_ms, f_ms` (CONTROL.md 1.1).
fn midpoint(m: &ArmSignals, s: &ArmSignals) -> ArmSignals {
    ArmSignals {
        x: (m.x + s.x) / 2.0,
        v: (m.v + s.v) / 2.0,
        a: (m.a + s.a) / 2.0,
        f: (m.f + s.f) / 2.0,
    }
}

/// `(tau_m, tau_s)` of (3.17)-(3.18), ideal response III, written as printed (CONTROL.md 2.3).
pub fn ideal_iii_torques(
    arms: &Arms,
    k1: f64,
    k2: f64,
    k_mf: f64,
    k_sf: f64,
    master: &ArmSignals,
    slave: &ArmSignals,
) -> (f64, f64) {
    let (am, sl) = (&arms.master, &arms.slave);
    let ms = midpoint(master, slave);
    let tau_m = am.m * (ms.a + k1 * (ms.v - master.v) + k2 * (ms.x - master.x)) + am.b * master.v
        - k_mf * (ms.f - master.f)
        - ms.f;
    let tau_s =
        sl.m * (ms.a + k1 * (ms.v - slave.v) + k2 * (ms.x - slave.x)) + sl.b * slave.v + k_sf * (ms.f - slave.f) + ms.f;
    (tau_m, tau_s)
}

/// `(tau_m, tau_s)` of (3.22)-(3.23), written as printed (CONTROL.md 2.4) with `x_ref = 0`:
/// `Phi = m^ a_ms + b^ v_ms + c^ x_ms`.
pub fn intervenient_torques(
    arms: &Arms,
    p: &IntervenientParams,
    master: &ArmSignals,
    slave: &ArmSignals,
) -> (f64, f64) {
    let (am, sl) = (&arms.master, &arms.slave);
    let ms = midpoint(master, slave);
    let phi = p.m_hat * ms.a + p.b_hat * ms.v + p.c_hat * ms.x;
    let tau_m = am.m * (ms.a + p.k1 * (ms.v - master.v) + p.k2 * (ms.x - master.x)) + am.b * master.v
        - (1.0 + p.k_mf) / 2.0 * phi
        + p.lambda / 2.0 * am.m * ms.f
        - p.k_mf * (ms.f - master.f)
        - ms.f;
    let tau_s = sl.m * (ms.a + p.k1 * (ms.v - slave.v) + p.k2 * (ms.x - slave.x)) + sl.b * slave.v
        - (1.0 + p.k_sf) / 2.0 * phi
        - p.lambda / 2.0 * sl.m * ms.f
        + p.k_sf * (ms.f - slave.f)
        + ms.f;
    (tau_m, tau_s)
}

/// The chapter 6 "proposed type" with dynamics-compensation coefficient `kappa` (L2126-2138),
/// CONTROL.md 2.5.
///
/// As printed, in chapter 6 force signs `f6 = -f`:
/// `tau_m = kappa Mbar a_ms + K_v (v_s - v_m) + K_p (x_s - x_m) + f6_ms`,
/// `tau_s = kappa Mbar a_ms + K_v (v_m - v_s) + K_p (x_m - x_s) - f6_ms`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KappaLaw {
    /// Equivalent mass of each arm at the tip `Mbar` in kg (5.48 in the experiments).
    pub mbar: f64,
    /// Velocity gain `K_v` (N s/m).
    pub k_v: f64,
    /// Position gain `K_p` (N/m).
    pub k_p: f64,
    /// Dynamics-compensation coefficient `kappa` (0, 0.5, 0.8 in the experiments; 1 is ideal
    /// response III).
    pub kappa: f64,
}

impl KappaLaw {
    /// The experiment's values `Mbar = 5.48`, `K_v = 163.5`, `K_p = 1406.1` with the given `kappa`.
    pub const fn chapter6(kappa: f64) -> KappaLaw {
        KappaLaw {
            mbar: 5.48,
            k_v: 163.5,
            k_p: 1406.1,
            kappa,
        }
    }

    /// `(tau_m, tau_s)` for signals in chapter 2-3 signs: the printed law evaluated with
    /// `f6_m = -f_m`, `f6_s = -f_s`.
    pub fn torques(&self, master: &ArmSignals, slave: &ArmSignals) -> (f64, f64) {
        let f6_ms = (-master.f - slave.f) / 2.0;
        let a_ms = (master.a + slave.a) / 2.0;
        let tau_m =
            self.kappa * self.mbar * a_ms + self.k_v * (slave.v - master.v) + self.k_p * (slave.x - master.x) + f6_ms;
        let tau_s =
            self.kappa * self.mbar * a_ms + self.k_v * (master.v - slave.v) + self.k_p * (master.x - slave.x) - f6_ms;
        (tau_m, tau_s)
    }

    /// The 16 gains, read off [`KappaLaw::torques`].
    pub fn gains(&self) -> GeneralLaw {
        GeneralLaw::read_off(|m, s| self.torques(m, s))
    }

    /// The arm models the law is designed for: both arms `Mbar`, no viscosity.
    pub fn arms(&self) -> Arms {
        Arms::equal(self.mbar, 0.0)
    }

    /// The same law as (3.22)-(3.23) (CONTROL.md 2.5): arms [`KappaLaw::arms`],
    /// `k1 = 2 K_v/Mbar`, `k2 = 2 K_p/Mbar`, `lambda = 0`, `k_mf = k_sf = 0`,
    /// `m^ = 2 (1 - kappa) Mbar`, `b^ = c^ = 0`.
    pub fn as_intervenient(&self) -> (Arms, IntervenientParams) {
        let p = IntervenientParams {
            k1: 2.0 * self.k_v / self.mbar,
            k2: 2.0 * self.k_p / self.mbar,
            lambda: 0.0,
            m_hat: 2.0 * (1.0 - self.kappa) * self.mbar,
            b_hat: 0.0,
            c_hat: 0.0,
            k_mf: 0.0,
            k_sf: 0.0,
        };
        (self.arms(), p)
    }
}
