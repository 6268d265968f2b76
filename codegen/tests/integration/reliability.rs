//! Issue 17's promises that the library and the command line keep, each
//! with a test that can fail:
//!
//! - bounded generation: arms of 40 joints generate, with the optimal frame
//!   search cut to its budget and a warning that says by how much (the work
//!   is checked, not the time: the speed is the benchmarks'); files over
//!   1 MiB or nested deeper than 64 levels are rejected, located, before
//!   they are parsed whole;
//! - the macros' entry (`macro_support::expand`, `expand_pair`) never
//!   panics on mutated files, and every error it returns is located;
//! - robot files that a pair file names outside the crate are read with a
//!   warning naming where they resolve;
//! - `symdyn emit` gives the same bytes in two processes, on one core or
//!   all, and the Builder the same module whatever the order of its files.

use std::path::{Path, PathBuf};
use std::process::Command;

use symdyn::macro_support::{MacroOptions, expand, expand_pair};
use symdyn::{Builder, FrameChoice, PairSpec, ParamMode, Severity, Source};

use super::helpers::workspace_root;

/// A fresh directory for one test.
fn directory(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-reliability-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn shipped(file: &str) -> String {
    std::fs::read_to_string(workspace_root().join(file)).unwrap()
}

/// The PUMA 560's six joints repeated to 40 (renamed `j0`..`j39`).
fn repeated_puma(n: usize) -> String {
    let text = shipped("robots/puma560.yaml");
    let (head, joints) = text.split_once("\njoints:\n").unwrap();
    let rows: Vec<&str> = joints.split("  - name: ").skip(1).collect();
    let mut yaml = format!(
        "{}\njoints:\n",
        head.replace("name: puma560", &format!("name: puma{n}"))
    );
    for k in 0..n {
        let (_, rest) = rows[k % rows.len()].split_once('\n').unwrap();
        yaml.push_str(&format!("  - name: j{k}\n{rest}"));
    }
    yaml
}

/// An arm of `n` revolute joints with every D-H parameter, base and tool
/// entry nonzero and no angle a multiple of 90 degrees (nothing folds).
fn general_arm(n: usize) -> String {
    let mut yaml = format!(
        "name: general{n}\nconvention: standard\ngravity: [0.1, -0.2, -9.81]\n\
         base: {{ xyz: [0.01, 0.02, 0.03], rpy: [1.1, 2.2, 3.3] }}\n\
         tool: {{ xyz: [0.04, 0.05, 0.06], rpy: [4.4, 5.5, 6.6] }}\njoints:\n"
    );
    for k in 0..n {
        let x = |base: f64| base + 0.001 * ((k * 7919) % 97) as f64;
        yaml.push_str(&format!(
            "  - {{ name: j{k}, type: revolute, a: {}, alpha: {}, d: {}, theta: {}, viscous: {},\n      \
             link: {{ mass: {}, com: [{}, {}, {}], inertia: {{ xx: {}, yy: {}, zz: {}, xy: {}, xz: {}, yz: {} }} }} }}\n",
            x(0.05),
            x(17.0) * 2.0,
            x(0.03),
            x(11.0) * 3.0,
            x(0.1),
            x(1.0),
            x(0.01),
            x(0.02),
            x(0.015),
            x(0.5),
            x(0.51),
            x(0.52),
            x(0.001),
            x(0.002),
            x(0.003),
        ));
    }
    yaml
}

/// The first number in `text` after `before`.
fn number_after(text: &str, before: &str) -> Option<usize> {
    let rest = &text[text.find(before)? + before.len()..];
    let digits: String = rest
        .chars()
        .skip_while(|c| !c.is_ascii_digit())
        .take_while(char::is_ascii_digit)
        .collect();
    digits.parse().ok()
}

/// The number just before `after` in `text`.
fn number_before(text: &str, after: &str) -> Option<usize> {
    let head = &text[..text.find(after)?];
    let digits: String = head.chars().rev().take_while(char::is_ascii_digit).collect();
    digits.chars().rev().collect::<String>().parse().ok()
}

/// Issue 17, item 2: 40 joints generate (a complete module that parses, 40
/// DOF), and the optimal frame search did bounded work: at most 5 frame
/// candidates recorded in full (2 by the budget at 40 joints and the three
/// named assignments), at most 3,276 assignments of STEPs 1-3 visited, as
/// the warning at the file's `joints:` line says. (Measured on a 2-core
/// machine: each under 5 s and 100 MiB, `symdyn emit`, release build; the
/// whole search took minutes and gigabytes before it had a budget.)
#[test]
fn forty_joint_arms_generate_with_a_bounded_search() {
    for (file, text) in [("puma40.yaml", repeated_puma(40)), ("general40.yaml", general_arm(40))] {
        let generated = Builder::new()
            .generate(&[Source { file, text: &text }])
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(generated.modules.len(), 1, "{file}");
        assert!(generated.contents.contains("pub const DOF: usize = 40;"), "{file}");
        syn::parse_file(&generated.contents).unwrap_or_else(|e| panic!("{file}: the module parses: {e}"));
        let bounded: Vec<_> = generated
            .warnings
            .iter()
            .filter(|w| w.message.contains("was bounded by its budget"))
            .collect();
        assert_eq!(
            bounded.len(),
            1,
            "{file}: one warning for the bounded search: {:?}",
            generated.warnings
        );
        let w = bounded[0];
        assert_eq!((w.severity, w.field.as_str()), (Severity::Warning, "joints"), "{w}");
        assert!(
            w.line > 0 && w.source_line.as_deref() == Some("joints:"),
            "{file}: located: {w}"
        );
        if w.message.contains("searched only near D-H's management") {
            let visited = number_after(&w.message, "changed: ").unwrap();
            assert!(visited <= (1 << 17) / 40, "{file}: {visited} assignments visited");
        }
        let recorded = number_before(&w.message, " candidates were recorded in full")
            .unwrap_or_else(|| panic!("{file}: the count of candidates recorded: {w}"));
        assert!(recorded <= 5, "{file}: {recorded} candidates recorded in full");
    }
}

/// Issue 17, item 2: a file over 1 MiB is rejected at the first byte beyond
/// the limit, read no further (a sparse 1 GiB file is read only to there),
/// by the robot loader, the pair loader, the Builder and the macro alike.
#[test]
fn a_file_over_one_mebibyte_is_rejected_located_before_it_is_parsed() {
    let dir = directory("size");
    let big = dir.join("big.yaml");
    let text = format!(
        "name: big\ndescription: {}\nconvention: standard\n",
        "a".repeat(1 << 20)
    );
    std::fs::write(&big, &text).unwrap();
    let sparse = dir.join("sparse.yaml");
    std::fs::File::create(&sparse).unwrap().set_len(1 << 30).unwrap();
    let located = |message: &str, file: &Path, line: usize| {
        let want = format!("{}:{line}:", file.display());
        assert!(message.contains(&want), "{want} in {message}");
        assert!(message.contains("larger than 1048576 bytes (1 MiB)"), "{message}");
    };
    for (file, line) in [(&big, 2), (&sparse, 1)] {
        let e = symdyn::load(file).unwrap_err().to_string();
        located(&e, file, line);
        let e = PairSpec::from_yaml_file(file).unwrap_err().to_string();
        located(&e, file, line);
        let e = Builder::new()
            .out_dir(&dir)
            .emit_rerun_if_changed(false)
            .compile(&[file])
            .unwrap_err()
            .to_string();
        located(&e, file, line);
    }
    let options = MacroOptions {
        path: "big.yaml".to_string(),
        params: ParamMode::Folded,
        frames: FrameChoice::Optimal,
        tip: None,
        fma: None,
        lanes: 1,
        trig_inputs: false,
        scalar: symdyn::ScalarType::F64,
    };
    let e = expand(&options, &dir, None).unwrap_err().to_string();
    assert!(e.contains("big.yaml:2:") && e.contains("1 MiB"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 17, item 2: a scenario file over 1 MiB is read only to the limit
/// and rejected there, located, like robot and pair files: here 1 MiB of
/// text followed by bytes that are not UTF-8 (read whole, the file would
/// fail as unreadable, with no line; a sparse 1 GiB file would be read
/// whole into memory).
#[test]
fn a_scenario_file_over_one_mebibyte_is_rejected_located_before_it_is_read_whole() {
    let dir = directory("scenario-size");
    let path = dir.join("big.yaml");
    let mut bytes = format!("description: {}\n", "a".repeat(1 << 20)).into_bytes();
    bytes.extend([0xff, 0xfe, 0xff, 0xfe, b'\n']);
    std::fs::write(&path, &bytes).unwrap();
    let e = symdyn::ScenarioSpec::from_yaml_file(&path).unwrap_err().to_string();
    let want = format!("{}:1:", path.display());
    assert!(e.contains(&want), "{want} in {e}");
    assert!(e.contains("larger than 1048576 bytes (1 MiB)"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 17, item 2: lists and mappings nested more than 64 levels deep
/// (flow or block) are rejected where the limit is passed; 60 levels reach
/// the schema (whose error is another).
#[test]
fn nesting_deeper_than_64_levels_is_rejected_located() {
    let flow = |depth: usize| {
        format!(
            "name: deep\nconvention: standard\njoints: {}{}\n",
            "[".repeat(depth),
            "]".repeat(depth)
        )
    };
    let block = |depth: usize| {
        let mut s = "name: deep\nconvention: standard\njoints:\n".to_string();
        for k in 0..depth {
            s.push_str(&format!("{}- \n", "  ".repeat(k + 1)));
        }
        s
    };
    for (form, text) in [("flow", flow(100)), ("block", block(100))] {
        let e = symdyn::Robot::from_yaml_str(&text, "deep.yaml").unwrap_err();
        let errors = e.errors();
        assert_eq!(errors.len(), 1, "{form}: {e}");
        assert!(
            errors[0].message.contains("nested more than 64 levels deep"),
            "{form}: {e}"
        );
        assert!(errors[0].line >= 3 && errors[0].column > 1, "{form}: located: {e}");
        let e = PairSpec::from_yaml_str(&text, "deep.yaml").unwrap_err().to_string();
        assert!(
            e.contains("nested more than 64 levels deep"),
            "{form}: the pair loader: {e}"
        );
    }
    for text in [flow(60), block(60)] {
        let e = symdyn::Robot::from_yaml_str(&text, "deep.yaml")
            .unwrap_err()
            .to_string();
        assert!(!e.contains("levels deep") && e.contains("joints"), "{e}");
    }
}

/// Whether every error line of `message` is located (`file:line:column:`
/// with both numbers positive) or names the file it could not read.
fn located(message: &str, file: &str) -> bool {
    let errors: Vec<&str> = message.lines().filter(|l| l.contains(": error: ")).collect();
    if errors.is_empty() {
        return message.contains(file) && (message.contains("cannot read") || message.contains("could not"));
    }
    errors.iter().all(|l| {
        let mut parts = l.splitn(4, ':');
        let _file = parts.next();
        let line: usize = parts.next().and_then(|p| p.trim().parse().ok()).unwrap_or(0);
        let column: usize = parts.next().and_then(|p| p.trim().parse().ok()).unwrap_or(0);
        line > 0 && column > 0
    })
}

/// Structural mutations of `text`, line by line (each line with a `key:`
/// dropped, duplicated, its key renamed, its value replaced by each of
/// `values`), and whole-file ones.
fn mutations(text: &str, values: &[&str]) -> Vec<(String, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let with = |k: usize, replacement: Option<String>| -> String {
        let mut out: Vec<String> = Vec::new();
        for (i, l) in lines.iter().enumerate() {
            if i != k {
                out.push(l.to_string());
            } else if let Some(r) = &replacement {
                out.push(r.clone());
            }
        }
        out.join("\n") + "\n"
    };
    let mut out = Vec::new();
    for (k, line) in lines.iter().enumerate() {
        let trimmed = line.trim_start();
        if trimmed.starts_with('#') || !trimmed.contains(':') || trimmed.starts_with("description") {
            continue;
        }
        let (key, _) = line.split_once(':').unwrap();
        out.push((format!("line {} dropped", k + 1), with(k, None)));
        out.push((
            format!("line {} twice", k + 1),
            with(k, Some(format!("{line}\n{line}"))),
        ));
        out.push((
            format!("line {} renamed", k + 1),
            with(k, Some(format!("{key}x:{}", &line[key.len() + 1..]))),
        ));
        for v in values {
            out.push((format!("line {} = {v}", k + 1), with(k, Some(format!("{key}: {v}")))));
        }
    }
    let name = "x".repeat(300);
    for (what, t) in [
        ("empty", String::new()),
        ("a document marker", "---\n".to_string()),
        ("a scalar", "42\n".to_string()),
        ("a list", "- 1\n- 2\n".to_string()),
        ("tabs", text.replace("  ", "\t")),
        ("CRLF", text.replace('\n', "\r\n")),
        ("a byte-order mark", format!("\u{feff}{text}")),
        ("two documents", format!("{text}---\n{text}")),
        ("an anchor and aliases", format!("{text}\nextra: &a [1, 2]\nmore: *a\n")),
        ("an unknown alias", format!("{text}\nmore: *nowhere\n")),
        ("a long name", text.replacen("name: ", &format!("name: {name}_"), 1)),
        ("a unicode name", text.replacen("name: ", "name: ünï_", 1)),
        ("a keyword as name", text.replacen("name: ", "name: fn #", 1)),
        (
            "no joints",
            text.split("\njoints:").next().unwrap().to_string() + "\njoints: []\n",
        ),
        ("deep", format!("{text}\nextra: {}{}\n", "[".repeat(80), "]".repeat(80))),
        ("truncated", text[..text.len() / 2].to_string()),
    ] {
        out.push((what.to_string(), t));
    }
    out
}

/// Issue 17, item 3: `macro_support::expand` (what `robot!()` calls) and
/// `expand_pair` (`pair!()`) never panic on structurally mutated robot and
/// pair files (fields dropped, duplicated, renamed, retyped; 0, -0,
/// 1e-300, 1e300, NaN and infinities; long, unicode and keyword names;
/// anchors, aliases, deep nesting, empty and truncated files, invalid
/// UTF-8): each gives a module or an error whose every line is located.
/// The macros turn each error into a `compile_error!` at the path literal,
/// and a panic (none is expected) into one too.
#[test]
fn the_macro_expansions_never_panic_on_mutated_files() {
    let dir = directory("mutated");
    const VALUES: [&str; 14] = [
        "0",
        "-0",
        "1e-300",
        "1e300",
        ".nan",
        "-.inf",
        "\"text\"",
        "[1, 2]",
        "{ a: 1 }",
        "~",
        "true",
        "fn",
        "\"ünïcödé\"",
        "&anchor 1",
    ];
    let robot = shipped("robots/planar2.yaml");
    let (head, _) = robot.split_once("\njoints:").unwrap();
    // The description without its prose: the joint lines are the ones mutated.
    let robot = format!(
        "{}\njoints:{}",
        head.lines()
            .filter(|l| !l.starts_with("  "))
            .collect::<Vec<_>>()
            .join("\n")
            .replace("description: >-", "description: planar"),
        robot.split_once("\njoints:").unwrap().1
    );
    let mut cases = mutations(&robot, &VALUES);
    cases.push(("invalid UTF-8".to_string(), String::new()));
    let (mut generated, mut errors) = (0, 0);
    for (k, (what, text)) in cases.iter().enumerate() {
        let file = format!("robot{k}.yaml");
        if what == "invalid UTF-8" {
            std::fs::write(dir.join(&file), [b'n', b'a', 0xff, 0xfe, b'\n']).unwrap();
        } else {
            std::fs::write(dir.join(&file), text).unwrap();
        }
        let options = MacroOptions {
            path: file.clone(),
            params: if k % 2 == 0 {
                ParamMode::Folded
            } else {
                ParamMode::Runtime
            },
            frames: FrameChoice::Optimal,
            tip: None,
            fma: None,
            lanes: 1,
            trig_inputs: false,
            scalar: symdyn::ScalarType::F64,
        };
        let result = std::panic::catch_unwind(|| expand(&options, &dir, None))
            .unwrap_or_else(|_| panic!("expand panicked on {what}:\n{text}"));
        match result {
            Ok(e) => {
                generated += 1;
                assert!(e.source.contains("pub mod "), "{what}");
                if generated % 16 == 1 {
                    syn::parse_file(&e.source).unwrap_or_else(|err| panic!("{what}: {err}"));
                }
            }
            Err(e) => {
                errors += 1;
                let message = e.to_string();
                assert!(located(&message, &file), "{what}: not located:\n{message}\n{text}");
            }
        }
    }
    // The pair file, with its robot files beside it.
    std::fs::write(dir.join("slider1.yaml"), shipped("robots/slider1.yaml")).unwrap();
    let pair = shipped("robots/pairs/slider1_position_servo.yaml").replace("../slider1.yaml", "slider1.yaml");
    for (k, (what, text)) in mutations(&pair, &VALUES).iter().enumerate() {
        let file = format!("pair{k}.yaml");
        std::fs::write(dir.join(&file), text).unwrap();
        let result = std::panic::catch_unwind(|| expand_pair(&file, &dir, None))
            .unwrap_or_else(|_| panic!("expand_pair panicked on {what}:\n{text}"));
        match result {
            Ok(e) => {
                generated += 1;
                assert!(e.source.contains("pub fn control"), "{what}");
            }
            Err(e) => {
                errors += 1;
                let message = e.to_string();
                assert!(located(&message, &file), "{what}: not located:\n{message}\n{text}");
            }
        }
    }
    eprintln!(
        "{} mutated files: {generated} generated, {errors} located errors",
        generated + errors
    );
    assert!(generated > 20 && errors > 100, "{generated} generated, {errors} errors");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 17, item 3: a pair file naming a robot file outside the crate
/// directory (through `..`, an absolute path or a symbolic link) is read,
/// with a warning at the naming line that says where the file resolves; one
/// inside the crate (even through `..`), or inside the package that holds
/// the pair file, warns of nothing, nor does the plain loader, which knows
/// no crate.
#[test]
fn robot_files_named_outside_the_crate_are_read_with_a_warning() {
    let dir = directory("outside");
    let (krate, outside) = (dir.join("crate"), dir.join("elsewhere"));
    std::fs::create_dir_all(krate.join("robots/pairs")).unwrap();
    std::fs::create_dir_all(&outside).unwrap();
    let arm = shipped("robots/slider1.yaml");
    std::fs::write(outside.join("arm.yaml"), &arm).unwrap();
    std::fs::write(krate.join("robots/arm.yaml"), &arm).unwrap();
    let outside_arm = outside.join("arm.yaml").canonicalize().unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(&outside_arm, krate.join("robots/pairs/link.yaml")).unwrap();
    let pair = shipped("robots/pairs/slider1_position_servo.yaml");
    let mut cases = vec![
        ("dotdot", "../../../elsewhere/arm.yaml".to_string(), true),
        ("absolute", outside_arm.display().to_string(), true),
        ("inside", "../arm.yaml".to_string(), false),
    ];
    if cfg!(unix) {
        cases.push(("symlink", "link.yaml".to_string(), true));
    }
    for (what, named, warns) in cases {
        let path = krate.join(format!("robots/pairs/{what}.yaml"));
        std::fs::write(
            &path,
            pair.replace("master: ../slider1.yaml", &format!("master: {named}"))
                .replace("slave: ../slider1.yaml", "slave: ../arm.yaml"),
        )
        .unwrap();
        let warnings = |spec: &PairSpec| -> Vec<String> {
            spec.warnings
                .iter()
                .filter(|w| w.message.contains("outside the crate directory"))
                .map(|w| w.to_string())
                .collect()
        };
        let spec = PairSpec::from_yaml_file_within(&path, &krate).unwrap_or_else(|e| panic!("{what}: {e}"));
        let found = warnings(&spec);
        if warns {
            assert_eq!(found.len(), 1, "{what}: {found:?}");
            let w = &spec.warnings.iter().find(|w| w.message.contains("outside")).unwrap();
            assert_eq!(
                (w.severity, w.field.as_str(), w.line),
                (Severity::Warning, "master", 11),
                "{what}: {w}"
            );
            assert!(
                w.message.contains(&outside_arm.display().to_string()),
                "{what}: names the resolved file: {w}"
            );
        } else {
            assert!(found.is_empty(), "{what}: {found:?}");
        }
        assert!(
            warnings(&PairSpec::from_yaml_file(&path).unwrap()).is_empty(),
            "{what}: the plain loader"
        );
        // The pair!() macro's entry, with the crate as CARGO_MANIFEST_DIR.
        let relative = format!("robots/pairs/{what}.yaml");
        let expansion = expand_pair(&relative, &krate, None).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(
            expansion.warnings.len(),
            usize::from(warns),
            "{what}: {:?}",
            expansion.warnings
        );
        // The Builder (its crate directory given, as CARGO_MANIFEST_DIR would be in a build script).
        Builder::new()
            .crate_dir(&krate)
            .out_dir(dir.join("out"))
            .emit_rerun_if_changed(false)
            .compile_pairs(&[&path])
            .unwrap_or_else(|e| panic!("{what}: {e}"));
    }
    // Within the package that holds the pair file (here a workspace whose
    // root package holds both the crate and `elsewhere/`), `..` warns of
    // nothing; a file beyond that package still warns.
    std::fs::write(dir.join("Cargo.toml"), "[workspace]\n").unwrap();
    let far = directory("outside-far");
    std::fs::write(far.join("arm.yaml"), &arm).unwrap();
    let path = krate.join("robots/pairs/dotdot.yaml");
    assert!(warnings_of(&path, &krate).is_empty(), "inside the pair file's package");
    let far_arm = far.join("arm.yaml").canonicalize().unwrap();
    std::fs::write(
        &path,
        pair.replace("master: ../slider1.yaml", &format!("master: {}", far_arm.display()))
            .replace("slave: ../slider1.yaml", "slave: ../arm.yaml"),
    )
    .unwrap();
    let found = warnings_of(&path, &krate);
    assert_eq!(found.len(), 1, "beyond the pair file's package: {found:?}");
    assert!(found[0].contains("and the package of the pair file"), "{}", found[0]);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&far);
}

/// The warnings of the pair file at `path`, loaded within `krate`, about robot files outside it.
fn warnings_of(path: &Path, krate: &Path) -> Vec<String> {
    PairSpec::from_yaml_file_within(path, krate)
        .unwrap_or_else(|e| panic!("{e}"))
        .warnings
        .iter()
        .filter(|w| w.message.contains("outside the crate directory"))
        .map(|w| w.to_string())
        .collect()
}

/// FNV-1a, 64 bits: a hash that is the same in every process.
fn fnv(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn emit(args: &[&str], one_core: bool) -> Vec<u8> {
    let mut command = if one_core {
        let mut c = Command::new("taskset");
        c.args(["-c", "0", env!("CARGO_BIN_EXE_symdyn")]);
        c
    } else {
        Command::new(env!("CARGO_BIN_EXE_symdyn"))
    };
    let out = command
        .arg("emit")
        .args(args)
        .current_dir(workspace_root())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// Issue 17, item 5: `symdyn emit` of a robot and of a pair gives
/// byte-identical output (the same hash) in two processes, the second
/// confined to one core where `taskset` exists (so generation runs on one
/// thread instead of one per core).
#[test]
fn emit_gives_the_same_bytes_in_two_processes_and_on_one_core() {
    let one_core = Command::new("taskset")
        .args(["-c", "0", "true"])
        .status()
        .is_ok_and(|s| s.success());
    for args in [
        &["robots/puma560.yaml"][..],
        &["robots/stanford.yaml", "--params", "runtime"][..],
        &["robots/pairs/puma560_stanford.yaml"][..],
    ] {
        let first = emit(args, false);
        let second = emit(args, one_core);
        assert!(!first.is_empty());
        assert_eq!(fnv(&first), fnv(&second), "{args:?}: the hashes of two runs");
        assert!(first == second, "{args:?}: the bytes of two runs");
    }
}

/// `symdyn emit --fma --lanes 4 --trig-inputs` prints the Builder's bytes
/// for the same options (issue 16 item 6: each option named the same way on
/// the Builder, the macro and the command line), and `--trig-inputs` adds
/// the `_trig` functions.
#[test]
fn emit_options_give_the_builders_bytes() {
    use symdyn::ScalarType;
    // (arguments, the Builder's fma if set, lanes, trig_inputs, scalar)
    for (args, fma, lanes, trig_inputs, scalar) in [
        (
            &["robots/stanford.yaml", "--trig-inputs"][..],
            None,
            1,
            true,
            ScalarType::F64,
        ),
        (
            &["robots/puma560.yaml", "--fma", "--lanes", "4", "--trig-inputs"][..],
            Some(true),
            4,
            true,
            ScalarType::F64,
        ),
        (
            &["robots/puma560.yaml", "--fma"][..],
            Some(true),
            1,
            false,
            ScalarType::F64,
        ),
        (
            &["robots/puma560.yaml", "--no-fma"][..],
            Some(false),
            1,
            false,
            ScalarType::F64,
        ),
        (
            &["robots/puma560.yaml", "--scalar", "f32", "--trig-inputs"][..],
            None,
            1,
            true,
            ScalarType::F32,
        ),
        (
            &["robots/puma560.yaml", "--scalar", "f32", "--no-fma"][..],
            Some(false),
            1,
            false,
            ScalarType::F32,
        ),
    ] {
        let file = args[0];
        let text = std::fs::read_to_string(workspace_root().join(file)).unwrap();
        let mut builder = symdyn::Builder::new();
        builder.lanes(lanes).trig_inputs(trig_inputs).scalar(scalar);
        if let Some(fma) = fma {
            builder.fma(fma);
        }
        let by_builder = builder.generate(&[symdyn::Source { file, text: &text }]).unwrap();
        let printed = String::from_utf8(emit(args, false)).unwrap();
        assert!(printed == by_builder.contents, "{args:?}: emit vs Builder");
        assert_eq!(
            printed.contains("pub fn inverse_dynamics_trig("),
            trig_inputs,
            "{args:?}"
        );
        assert_eq!(
            printed.contains("pub fn inverse_dynamics_x4_trig("),
            trig_inputs && lanes == 4,
            "{args:?}"
        );
        // Fused variants by default in f64, never in f32 or with --no-fma.
        let fused = scalar == ScalarType::F64 && fma != Some(false);
        assert_eq!(printed.contains("pub const INVERSE_DYNAMICS_FUSED"), fused, "{args:?}");
        assert_eq!(
            printed.matches("pub fn inverse_dynamics(").count(),
            if fused { 2 } else { 1 },
            "{args:?}"
        );
    }
}

/// `--scalar` names what it accepts for an unknown type, and `--scalar f32`
/// with `--lanes 4` or `--fma` is refused, saying why and what to use; for a
/// pair file every robot-only option is refused.
#[test]
fn emit_scalar_errors_say_what_is_accepted() {
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_symdyn"))
            .arg("emit")
            .args(args)
            .current_dir(workspace_root())
            .output()
            .unwrap();
        assert!(!out.status.success(), "{args:?} fails");
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let e = run(&["robots/puma560.yaml", "--scalar", "f16"]);
    assert!(e.contains("unknown scalar `f16`; expected f64 or f32"), "{e}");
    let e = run(&["robots/puma560.yaml", "--scalar", "f32", "--lanes", "4"]);
    assert!(e.contains("scalar f32 with lanes 4 is not supported"), "{e}");
    let e = run(&["robots/puma560.yaml", "--scalar", "f32", "--fma"]);
    assert!(e.contains("scalar f32 with fma is not supported"), "{e}");
    let e = run(&["robots/pairs/puma560_stanford.yaml", "--scalar", "f32"]);
    assert!(e.contains("a pair's module is f64"), "{e}");
    // The other robot-only options are refused for a pair file, each named.
    for (args, named) in [
        (&["--lanes", "4"][..], "--lanes 4"),
        (&["--trig-inputs"][..], "--trig-inputs"),
        (&["--frames", "thesis"][..], "--frames thesis"),
        (
            &["--lanes", "4", "--trig-inputs"][..],
            "--lanes 4, --trig-inputs apply to robots",
        ),
    ] {
        let e = run(&[&["robots/pairs/puma560_stanford.yaml"][..], args].concat());
        assert!(
            e.contains(named) && e.contains("for a pair file: --params, --fma, --no-fma"),
            "{args:?}: {e}"
        );
    }
}

/// The text of each `pub mod <name> {` block at the top level of a generated
/// file (brace-matched), by name.
fn modules(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("\npub mod ") {
        let start = &rest[at + 1..];
        let name: String = start["pub mod ".len()..].chars().take_while(|c| *c != ' ').collect();
        let mut depth = 0usize;
        let mut end = start.len();
        for (i, c) in start.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = i + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        out.push((name, start[..end].to_string()));
        rest = &start[end..];
    }
    out.sort();
    out
}

/// Issue 17, item 5: the Builder given the same robot files in two orders
/// writes the same modules (each module byte for byte, and the shared
/// `common` module); only their order in the file follows the order given.
#[test]
fn the_builder_gives_the_same_modules_in_any_file_order() {
    let files = ["robots/planar2.yaml", "robots/scara.yaml", "robots/slider1.yaml"].map(|f| (f, shipped(f)));
    let generate = |order: &[usize]| {
        let sources: Vec<Source> = order
            .iter()
            .map(|&k| Source {
                file: files[k].0,
                text: &files[k].1,
            })
            .collect();
        Builder::new().generate(&sources).unwrap().contents
    };
    let forward = generate(&[0, 1, 2]);
    let backward = generate(&[2, 1, 0]);
    let (a, b) = (modules(&forward), modules(&backward));
    assert_eq!(
        a.iter().map(|m| m.0.as_str()).collect::<Vec<_>>(),
        ["common", "planar2", "scara", "slider1"]
    );
    assert!(a == b, "the modules differ with the order of the files");
    assert_eq!(
        fnv(forward.as_bytes()),
        fnv(generate(&[0, 1, 2]).as_bytes()),
        "the same order, the same bytes"
    );
}

/// [`the_macro_expansions_never_panic_on_mutated_files`] on every shipped
/// robot and pair file (minutes; run it with `--ignored` after changing the
/// loaders or the pipeline).
#[test]
#[ignore]
fn every_shipped_file_mutated_never_panics() {
    const VALUES: [&str; 8] = ["0", "-0", "1e-300", "1e300", "-.inf", "\"text\"", "[1, 2]", "~"];
    let dir = directory("mutated-all");
    let mut count = 0;
    for path in super::helpers::robot_files() {
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        for (k, (what, text)) in mutations(&text, &VALUES).iter().enumerate() {
            let file = format!("{stem}_{k}.yaml");
            std::fs::write(dir.join(&file), text).unwrap();
            let options = MacroOptions {
                path: file.clone(),
                params: ParamMode::Folded,
                frames: FrameChoice::Optimal,
                tip: None,
                fma: None,
                lanes: 1,
                trig_inputs: false,
                scalar: symdyn::ScalarType::F64,
            };
            let result = std::panic::catch_unwind(|| expand(&options, &dir, None))
                .unwrap_or_else(|_| panic!("expand panicked on {stem} {what}:\n{text}"));
            if let Err(e) = result {
                assert!(located(&e.to_string(), &file), "{stem} {what}: not located:\n{e}");
            }
            count += 1;
        }
    }
    // The pairs in a copy of robots/, so that their robot files resolve.
    std::fs::create_dir_all(dir.join("robots/pairs")).unwrap();
    for path in super::helpers::robot_files() {
        std::fs::copy(&path, dir.join("robots").join(path.file_name().unwrap())).unwrap();
    }
    for entry in std::fs::read_dir(workspace_root().join("robots/pairs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "yaml") {
            continue;
        }
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        for (k, (what, text)) in mutations(&text, &VALUES).iter().enumerate() {
            let file = format!("robots/pairs/{stem}_{k}.yaml");
            std::fs::write(dir.join(&file), text).unwrap();
            let result = std::panic::catch_unwind(|| expand_pair(&file, &dir, None))
                .unwrap_or_else(|_| panic!("expand_pair panicked on {stem} {what}:\n{text}"));
            if let Err(e) = result {
                assert!(located(&e.to_string(), &file), "{stem} {what}: not located:\n{e}");
            }
            count += 1;
        }
    }
    eprintln!("{count} mutated files");
    let _ = std::fs::remove_dir_all(&dir);
}
