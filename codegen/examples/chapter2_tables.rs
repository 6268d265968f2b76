//! The chapter 2 tables of the thesis's 1-DOF analyses, from `symdyn::analysis`, beside the
//! reference values of the control specification (CONTROL.md 4.4-4.7, computed there with
//! scipy from the thesis's formulas):
//!
//! ```text
//! cargo run --release -p symdyn --example chapter2_tables
//! ```
//!
//! 1. `J_p` and `J_f` (2.45)-(2.46), interpretation A, of the three conventional schemes
//!    (chapter 2 gains) for the five objects, and the thesis's three statements about them;
//! 2. the passivity table: `max sigma_max(S(jw))` on `logspace(-3, 5, 4001)` rad/s;
//! 3. the passivity of (3.22)-(3.23) on a grid of its parameters: the numeric `sigma_max`
//!    against CONTROL.md 4.7's conditions, on both sides of each.

use symdyn::analysis::{
    AnalysisSettings, Arms, ConventionalScheme, GeneralLaw, Impedance, IndexSettings, IntervenientParams, Object,
    PASSIVITY_TOLERANCE, TwoPort, intervenient_passivity, passivity, performance_indices,
};

const SCHEMES: [(ConventionalScheme, &str); 3] = [
    (ConventionalScheme::SymmetricPositionServo, "symmetric position servo"),
    (ConventionalScheme::ForceReflection, "force reflection"),
    (ConventionalScheme::ForceReflectingServo, "force-reflecting servo"),
];

fn objects() -> [(Object, &'static str); 5] {
    [
        (Object::Impedance(Impedance::CHAPTER_2_CASE_1), "case 1"),
        (Object::Impedance(Impedance::CHAPTER_2_CASE_2), "case 2"),
        (Object::Impedance(Impedance::CHAPTER_2_CASE_3), "case 3"),
        (Object::FreeSpace, "Z_L = 0"),
        (Object::Immovable, "Z_L = inf"),
    ]
}

/// CONTROL.md 4.4's values (interpretation A), rows as SCHEMES, columns as objects().
const J_P_REFERENCE: [[f64; 5]; 3] = [
    [0.03361, 0.03837, 0.04120, 0.03219, 0.04120],
    [0.07057, 0.06942, 0.06962, 0.07234, 0.06963],
    [0.09632, 0.08765, 0.08504, 0.1014, 0.08504],
];
const J_F_REFERENCE: [[f64; 5]; 3] = [
    [304.2, 305.1, 306.3, 304.5, 306.3],
    [298.8, 304.0, 307.4, 298.2, 307.4],
    [161.1, 164.2, 166.1, 160.5, 166.1],
];

fn main() {
    let arms = Arms::THESIS;
    let operator = Impedance::CHAPTER_2_OPERATOR;
    let settings = IndexSettings::interpretation_a();
    let mut j = [[(0.0, 0.0); 5]; 3];
    for (i, (scheme, _)) in SCHEMES.iter().enumerate() {
        let two_port = TwoPort::new(&GeneralLaw::chapter2(*scheme), &arms);
        for (k, (object, _)) in objects().iter().enumerate() {
            let idx = performance_indices(&two_port, object, &operator, &settings).expect("indices");
            j[i][k] = (idx.j_p, idx.j_f);
        }
    }
    println!("J_p [m/(N s)] and J_f [1/s], interpretation A (w in rad/s up to 2 pi 100, T = 1/(2 pi 50)):");
    println!("computed (CONTROL.md 4.4's reference in brackets)\n");
    let header: Vec<&str> = objects().iter().map(|(_, n)| *n).collect();
    println!("| J_p | {} |", header.join(" | "));
    println!("| --- |{}", " --- |".repeat(5));
    for (i, (_, name)) in SCHEMES.iter().enumerate() {
        let cells: Vec<String> = (0..5)
            .map(|k| format!("{:.5} ({})", j[i][k].0, J_P_REFERENCE[i][k]))
            .collect();
        println!("| {name} | {} |", cells.join(" | "));
    }
    println!("\n| J_f | {} |", header.join(" | "));
    println!("| --- |{}", " --- |".repeat(5));
    for (i, (_, name)) in SCHEMES.iter().enumerate() {
        let cells: Vec<String> = (0..5)
            .map(|k| format!("{:.1} ({})", j[i][k].1, J_F_REFERENCE[i][k]))
            .collect();
        println!("| {name} | {} |", cells.join(" | "));
    }
    let (sps, fr, frs) = (0, 1, 2);
    let all = |f: &dyn Fn(usize) -> bool| (0..5).all(f);
    println!("\nThe thesis's statements (L806-808), checked on the five objects:");
    println!(
        "- \"SPS is good for position response but poor for force response\": SPS has the smallest J_p \
         everywhere: {}; the largest J_f in {} of 5",
        all(&|k| j[sps][k].0 < j[fr][k].0 && j[sps][k].0 < j[frs][k].0),
        (0..5)
            .filter(|&k| j[sps][k].1 >= j[fr][k].1 && j[sps][k].1 >= j[frs][k].1)
            .count()
    );
    println!(
        "- \"FRS has worse J_p than SPS but J_f is better in every case\": {}",
        all(&|k| j[frs][k].0 > j[sps][k].0 && j[frs][k].1 < j[sps][k].1)
    );
    println!(
        "- \"with FR both J_p and J_f become worse than with SPS\": J_p worse in {} of 5, J_f worse in {} of 5 \
         (so the statement does not hold for J_f)",
        (0..5).filter(|&k| j[fr][k].0 > j[sps][k].0).count(),
        (0..5).filter(|&k| j[fr][k].1 > j[sps][k].1).count()
    );

    println!("\nPassivity: max over w of sigma_max(S(jw)) of (2.59), w = logspace(-3, 5, 4001) rad/s:\n");
    println!("| law | max sigma_max | at w [rad/s] | passive | CONTROL.md 4.6 |");
    println!("| --- | --- | --- | --- | --- |");
    let grid = AnalysisSettings::default().grid;
    let chapter3 = Arms::equal(2.0, 0.2);
    let laws: [(String, GeneralLaw, Arms, &str); 5] = [
        (
            SCHEMES[0].1.into(),
            GeneralLaw::chapter2(SCHEMES[0].0),
            arms,
            "1.000000000 (as w -> 0), yes",
        ),
        (
            SCHEMES[1].1.into(),
            GeneralLaw::chapter2(SCHEMES[1].0),
            arms,
            "1.104172725 at 4.66, no",
        ),
        (
            SCHEMES[2].1.into(),
            GeneralLaw::chapter2(SCHEMES[2].0),
            arms,
            "1.3695919 at 7.447 on this grid, no",
        ),
        (
            "(3.17)-(3.18), chapter 3 case 1".into(),
            GeneralLaw::ideal_response_iii(&chapter3, 20.0, 100.0, 0.0, 0.0),
            chapter3,
            "1 at every w, yes (marginally)",
        ),
        (
            "(3.22)-(3.23), chapter 3 case 3".into(),
            GeneralLaw::intervenient(&chapter3, &case3()),
            chapter3,
            "1 only in the limits, yes",
        ),
    ];
    for (name, law, arms, reference) in laws {
        let p = passivity(&TwoPort::new(&law, &arms), &grid, PASSIVITY_TOLERANCE).expect("passivity");
        println!(
            "| {name} | {:.9} | {:.4e} | {} | {reference} |",
            p.max_singular_value,
            p.at_frequency,
            if p.passive { "yes" } else { "no" }
        );
    }

    println!("\nPassivity of (3.22)-(3.23) on a parameter grid (CONTROL.md 4.7): numeric verdict of (2.59)");
    println!(
        "against the conditions b^ >= 0, lambda k1 >= 0, and analyticity (k1 + lambda/2 > 0, k2 > 0, m^ >= 0, c^ >= 0):\n"
    );
    let (mut sets, mut agree) = (0, 0);
    let mut sides = [[0usize; 2]; 3];
    let mut worst_admissible = 0.0f64;
    for k1 in [5.0, 20.0] {
        for k2 in [50.0, 100.0] {
            for lambda in [-0.1, 0.0, 0.1, 1.0] {
                for m_hat in [0.0, 2.0] {
                    for b_hat in [-0.5, 0.0, 1.0] {
                        for c_hat in [-10.0, 0.0, 10.0] {
                            let p = IntervenientParams {
                                k1,
                                k2,
                                lambda,
                                m_hat,
                                b_hat,
                                c_hat,
                                k_mf: 0.0,
                                k_sf: 0.0,
                            };
                            let predicted = intervenient_passivity(&p);
                            let law = GeneralLaw::intervenient(&chapter3, &p);
                            let numeric = passivity(&TwoPort::new(&law, &chapter3), &grid, PASSIVITY_TOLERANCE)
                                .expect("passivity");
                            sets += 1;
                            agree += usize::from(numeric.passive == predicted.passive);
                            for (c, holds) in [
                                predicted.impedance_bounded,
                                predicted.position_loop_bounded,
                                predicted.analytic,
                            ]
                            .into_iter()
                            .enumerate()
                            {
                                sides[c][usize::from(holds)] += 1;
                            }
                            if predicted.passive {
                                worst_admissible = worst_admissible.max(numeric.max_singular_value);
                            }
                        }
                    }
                }
            }
        }
    }
    println!("- {sets} parameter sets; the numeric verdict equals the conditions' in {agree}");
    for (c, name) in ["b^ >= 0", "lambda k1 >= 0", "analytic"].iter().enumerate() {
        println!("- {name}: violated in {}, held in {}", sides[c][0], sides[c][1]);
    }
    println!("- largest sigma_max over the sets the conditions call passive: {worst_admissible:.12}");
}

/// Chapter 3's case 3 (CONTROL.md 6.2).
fn case3() -> IntervenientParams {
    IntervenientParams {
        k1: 20.0,
        k2: 100.0,
        lambda: 0.1,
        m_hat: 2.0,
        b_hat: 1.0,
        c_hat: 0.0,
        k_mf: 0.0,
        k_sf: 0.0,
    }
}
