//! Issue 17, item 1: a seeded, bounded property test of every file format
//! symdyn reads. Each case takes a shipped robot, pair or scenario file and
//! applies one to three structural mutations drawn by `arbtest` from a
//! fixed sequence of seeds (so every run tries the same cases): a line
//! dropped or duplicated; a key renamed (a typo, a Rust keyword, unicode,
//! nothing); a value retyped (a string, a list, a mapping, null, a boolean,
//! an anchor, an alias); a number replaced by 0, -0, 1e-300, 1e300, NaN or
//! an infinity written as YAML; the names made very long, unicode, Rust
//! keywords; 0, 1 or 40 joints; anchors and aliases (an alias bomb too);
//! values nested up to 200 levels deep; documents near and over 1 MiB;
//! truncation, stray characters, tabs, CRLF, a byte-order mark, a second
//! document, tags.
//!
//! The property, for each case, run on a thread of its own and failed if it
//! takes more than [`LIMIT`]: no panic, and either an error whose every
//! line is located (line and column >= 1) or a result that goes on through
//! the pipeline: a robot through its frames, the recording and emission of
//! its module, which must parse with `syn::parse_file` (arms of up to 3
//! joints in their optimal frames, one in four of 4 to 7 joints in their
//! file's own, larger ones framed only: emission takes 0.1-1 s from 6
//! joints on, seconds at 40); a pair through one
//! cycle of its generic law and (for small arms, one in two) its generated
//! module, parsed likewise; a scenario loaded. Pair and scenario files are loaded
//! beside copies of the shipped files, so the files they name resolve.
//!
//! A few of the emitted modules are also compiled: the first four valid
//! robot cases whose module's code differs from their shipped file's (each
//! of a different file, up to 3 joints) are built by cargo into one crate
//! under `#![deny(warnings)]`, each module's `inverse_dynamics` and
//! `forward_kinematics` called by a program that runs
//! (`mutation_some_emitted_modules_compile_under_deny_warnings`, the throwaway
//! crates' helpers of [`super::as_a_user`]).
//!
//! `cargo test --release -p symdyn --test integration mutation -- --nocapture`
//! prints the counts and the time.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use arbtest::arbitrary::{self, Unstructured};
use symdyn::control::bilateral::{self, Signals};
use symdyn::{Builder, Diagnostic, FrameChoice, PairSpec, ParamMode, Robot, ScenarioSpec, Source};

use super::helpers::workspace_root;

/// The longest one case may take (load, frames, record, emit, parse).
const LIMIT: Duration = Duration::from_secs(5);

/// Arms of at most this many joints are emitted in their optimal frames.
const SMALL_DOF: usize = 3;

/// Arms of more joints are loaded and framed, not emitted (a 40-joint arm
/// takes seconds: its bound is the test
/// `forty_joint_arms_generate_with_a_bounded_search`).
const EMITTED_DOF: usize = 7;

/// FNV-1a, 64 bits.
fn fnv(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Pairs with more joints in all are loaded and run one cycle, not emitted.
const GENERATED_PAIR_DOF: usize = 4;

/// The numbers a mutation writes, as YAML.
const NUMBERS: [&str; 12] = [
    "0", "-0", "1e-300", "1e300", "-1e300", ".nan", ".inf", "-.inf", "1e309", "4.9e-324", "-1", "1",
];

/// The values of another type a mutation writes.
const VALUES: [&str; 14] = [
    "\"text\"",
    "[1, 2]",
    "[]",
    "{ a: 1 }",
    "{}",
    "~",
    "true",
    "fn",
    "\"ünïcödé\"",
    "&anchor 1",
    "*nowhere",
    "!!str 1",
    "!custom 1",
    "|\n  block",
];

/// Names a mutation gives.
const NAMES: [&str; 12] = [
    "fn", "self", "Self", "crate", "super", "r#type", "async", "_", "1abc", "ünï", "名前", "a-b",
];

/// What a mutated file went on to become.
#[derive(Clone, Copy, Debug, Default)]
struct Tally {
    cases: usize,
    errors: usize,
    generated: usize,
    loaded: usize,
    slowest: Duration,
}

/// The files of `dir` ending in `.yaml`, with their texts, sorted.
fn shipped(dir: &str) -> Vec<(String, String)> {
    let mut files: Vec<(String, String)> = std::fs::read_dir(workspace_root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    files.sort();
    files
}

/// A copy of the shipped robots/, robots/pairs/ and robots/scenarios/ in a
/// fresh directory (pair and scenario files name files relative to them).
fn fixtures(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-mutation-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for sub in ["robots", "robots/pairs", "robots/scenarios"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        for (file, text) in shipped(sub) {
            std::fs::write(dir.join(sub).join(file), text).unwrap();
        }
    }
    dir
}

/// A `key: value` in a line: the byte ranges of the key and the value.
#[derive(Clone, Debug)]
struct Site {
    line: usize,
    key: std::ops::Range<usize>,
    value: std::ops::Range<usize>,
}

/// Every `key: value` of `text` (block and flow), comments left out.
fn sites(text: &str) -> Vec<Site> {
    let mut out = Vec::new();
    for (n, line) in text.split('\n').enumerate() {
        let code = line.find(" #").map_or(line, |k| &line[..k]);
        if code.trim_start().starts_with('#') {
            continue;
        }
        let bytes = code.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            let starts = i == 0 || matches!(bytes[i - 1], b' ' | b'{' | b',');
            if !(starts && (bytes[i].is_ascii_alphabetic() || bytes[i] == b'_')) {
                i += 1;
                continue;
            }
            let mut end = i;
            while end < bytes.len() && (bytes[end].is_ascii_alphanumeric() || bytes[end] == b'_') {
                end += 1;
            }
            if end < bytes.len() && bytes[end] == b':' && (end + 1 == bytes.len() || bytes[end + 1] == b' ') {
                let flow = code[..i].contains('{');
                let mut start = (end + 1).min(bytes.len());
                while start < bytes.len() && bytes[start] == b' ' {
                    start += 1;
                }
                let mut stop = start;
                let mut depth = 0i32;
                while stop < bytes.len() {
                    match bytes[stop] {
                        b'[' | b'{' => depth += 1,
                        b']' | b'}' if depth == 0 => break,
                        b']' | b'}' => depth -= 1,
                        b',' if depth == 0 && flow => break,
                        _ => {}
                    }
                    stop += 1;
                }
                out.push(Site {
                    line: n,
                    key: i..end,
                    value: start..stop,
                });
                i = stop.max(end + 1);
            } else {
                i = end;
            }
        }
    }
    out
}

/// `text` with line `n`'s bytes `range` replaced by `with`.
fn replace_in_line(text: &str, n: usize, range: std::ops::Range<usize>, with: &str) -> String {
    let mut lines: Vec<String> = text.split('\n').map(str::to_string).collect();
    if let Some(line) = lines.get_mut(n) {
        line.replace_range(range, with);
    }
    lines.join("\n")
}

/// The byte ranges of the numbers in `text` (outside comments).
fn numbers(text: &str) -> Vec<std::ops::Range<usize>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut comment = false;
    while i < bytes.len() {
        match bytes[i] {
            b'#' => comment = true,
            b'\n' => comment = false,
            b if !comment && b.is_ascii_digit() && (i == 0 || matches!(bytes[i - 1], b' ' | b'[' | b',' | b'-')) => {
                let start = if i > 0 && bytes[i - 1] == b'-' { i - 1 } else { i };
                let mut end = i;
                while end < bytes.len() && (bytes[end].is_ascii_digit() || matches!(bytes[end], b'.' | b'e' | b'-')) {
                    end += 1;
                }
                out.push(start..end);
                i = end;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// A long name of `n` characters.
fn long_name(n: usize) -> String {
    (0..n).map(|k| (b'a' + (k % 26) as u8) as char).collect()
}

/// Robot files only: the joint list made `n` joints long (items repeated,
/// renamed `m0`, `m1`, ...), or `joints: []` for 0.
fn with_joints(text: &str, n: usize) -> String {
    let Some((head, tail)) = text.split_once("\njoints:\n") else {
        return text.to_string();
    };
    // The items end where the next top-level key starts.
    let end = tail
        .find("\n")
        .map(|_| {
            tail.split('\n')
                .scan(0usize, |at, l| {
                    let here = *at;
                    *at += l.len() + 1;
                    Some((here, l))
                })
                .find(|(_, l)| !l.is_empty() && !l.starts_with(' ') && !l.starts_with('#'))
                .map_or(tail.len(), |(k, _)| k)
        })
        .unwrap_or(tail.len());
    let (list, rest) = tail.split_at(end);
    let items: Vec<&str> = list.split("\n  - ").map(|s| s.trim_start_matches("  - ")).collect();
    if n == 0 || items.is_empty() {
        return format!("{head}\njoints: []\n{rest}");
    }
    let mut out = format!("{head}\njoints:\n");
    for k in 0..n {
        let item = items[k % items.len()].trim_end_matches('\n');
        let renamed = match item.find("name: ") {
            Some(at) => {
                let after = &item[at + 6..];
                let stop = after.find([',', '\n', ' ', '}']).unwrap_or(after.len());
                format!("{}name: m{k}{}", &item[..at], &after[stop..])
            }
            None => item.to_string(),
        };
        out.push_str(&format!("  - {renamed}\n"));
    }
    out.push_str(rest);
    out
}

/// One mutation of `text`, drawn from `u`.
fn mutate(u: &mut Unstructured, text: &str, robot: bool) -> arbitrary::Result<(String, String)> {
    let kind = match u.int_in_range(0u8..=14)? {
        // 10, the alias bomb, is one of [`heavy`]'s.
        10 => 15,
        k => k,
    };
    mutation(u, text, robot, kind)
}

/// The mutations that take a large part of a second each (parsing about
/// 1 MiB, or an alias bomb up to the parser's budget): the first cases of
/// each format apply one of them (`k` = 0, 1, 2) before their other mutations.
fn heavy(u: &mut Unstructured, text: &str, k: u64) -> arbitrary::Result<(String, String)> {
    match k {
        0 => mutation(u, text, false, 10),
        1 => {
            let _ = u.int_in_range(0u8..=2)?;
            let extra = format!("\nextra: [{}0]\n", "0, ".repeat(340_000));
            Ok(("a list just under 1 MiB".to_string(), format!("{text}{extra}")))
        }
        _ => {
            let extra = format!("\n# {}\n", "x".repeat(1 << 20));
            Ok(("a comment past 1 MiB".to_string(), format!("{text}{extra}")))
        }
    }
}

/// Mutation number `kind` of `text`, its details drawn from `u`.
fn mutation(u: &mut Unstructured, text: &str, robot: bool, kind: u8) -> arbitrary::Result<(String, String)> {
    let lines: Vec<&str> = text.split('\n').collect();
    let all = sites(text);
    let pick_site = |u: &mut Unstructured| -> arbitrary::Result<Option<Site>> {
        if all.is_empty() {
            return Ok(None);
        }
        Ok(Some(all[u.choose_index(all.len())?].clone()))
    };
    Ok(match kind {
        0 | 1 => {
            let k = u.choose_index(lines.len())?;
            let mut out: Vec<&str> = lines.clone();
            let what = if kind == 0 {
                out.remove(k);
                "dropped"
            } else {
                out.insert(k, lines[k]);
                "duplicated"
            };
            (format!("line {} {what}", k + 1), out.join("\n"))
        }
        2 => match pick_site(u)? {
            Some(s) => {
                let key = &lines[s.line][s.key.clone()];
                let new = match u.int_in_range(0u8..=4)? {
                    0 => format!("{key}x"),
                    1 => key.to_uppercase(),
                    2 => (*u.choose(&NAMES)?).to_string(),
                    3 => format!("{key}ü"),
                    _ => String::new(),
                };
                (
                    format!("key {key} renamed {new}"),
                    replace_in_line(text, s.line, s.key, &new),
                )
            }
            None => ("nothing".to_string(), text.to_string()),
        },
        3 | 4 => match pick_site(u)? {
            Some(s) => {
                let v = if kind == 3 {
                    *u.choose(&VALUES)?
                } else {
                    *u.choose(&NUMBERS)?
                };
                let key = lines[s.line][s.key.clone()].to_string();
                (format!("{key} = {v}"), replace_in_line(text, s.line, s.value, v))
            }
            None => ("nothing".to_string(), text.to_string()),
        },
        5 | 6 => {
            let found = numbers(text);
            if found.is_empty() {
                ("nothing".to_string(), text.to_string())
            } else {
                let r = found[u.choose_index(found.len())?].clone();
                let v = *u.choose(&NUMBERS)?;
                let mut out = text.to_string();
                out.replace_range(r.clone(), v);
                (format!("number {} = {v}", &text[r]), out)
            }
        }
        7 => {
            let name = match u.int_in_range(0u8..=2)? {
                0 => long_name(*u.choose(&[65usize, 300, 5000, 100_000])?),
                1 => (*u.choose(&NAMES)?).to_string(),
                _ => format!("{}_{}", u.choose(&NAMES)?, long_name(40)),
            };
            let mut out = text.to_string();
            for s in all.iter().rev() {
                if &lines[s.line][s.key.clone()] == "name" {
                    out = replace_in_line(&out, s.line, s.value.clone(), &name);
                }
            }
            (format!("names = {:.40}", name), out)
        }
        8 if robot => {
            let n = *u.choose(&[0usize, 1, 40])?;
            (format!("{n} joints"), with_joints(text, n))
        }
        8 | 9 => {
            // An anchor on one value, an alias to it in place of another.
            if all.len() < 2 {
                ("nothing".to_string(), text.to_string())
            } else {
                let a = all[u.choose_index(all.len())?].clone();
                let b = all[u.choose_index(all.len())?].clone();
                let value = lines[a.line][a.value.clone()].to_string();
                let mut out = replace_in_line(text, a.line, a.value.clone(), &format!("&anc {value}"));
                if b.line != a.line {
                    out = replace_in_line(&out, b.line, b.value, "*anc");
                }
                ("an anchor and an alias".to_string(), out)
            }
        }
        10 => {
            // An alias bomb: 9 levels of 9 aliases each.
            let mut bomb = String::from("\nlol0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n");
            for k in 1..9 {
                let p = k - 1;
                bomb.push_str(&format!(
                    "lol{k}: &l{k} [*l{p}, *l{p}, *l{p}, *l{p}, *l{p}, *l{p}, *l{p}, *l{p}, *l{p}]\n"
                ));
            }
            ("an alias bomb".to_string(), format!("{text}{bomb}"))
        }
        11 => match pick_site(u)? {
            Some(s) => {
                let depth = u.int_in_range(1usize..=200)?;
                let value = lines[s.line][s.value.clone()].to_string();
                let nested = format!("{}{value}{}", "[".repeat(depth), "]".repeat(depth));
                (
                    format!("nested {depth} deep"),
                    replace_in_line(text, s.line, s.value, &nested),
                )
            }
            None => ("nothing".to_string(), text.to_string()),
        },
        12 => (
            "many lines".to_string(),
            format!("{text}{}", "\n# a comment".repeat(20_000)),
        ),
        13 => {
            let mut k = u.int_in_range(0..=text.len())?;
            while !text.is_char_boundary(k) {
                k -= 1;
            }
            (format!("truncated at {k}"), text[..k].to_string())
        }
        14 => {
            let mut k = u.int_in_range(0..=text.len())?;
            while !text.is_char_boundary(k) {
                k -= 1;
            }
            let c = *u.choose(&[
                "\t", "\r", "\0", ":", "- ", "[", "{", "}", "&", "*", "!", "%", "@", "`", "|", ">", "\"", "'", "ü",
                "\u{feff}", "\u{202e}", "\n", "\n  ", "? ",
            ])?;
            let mut out = text.to_string();
            out.insert_str(k, c);
            (format!("{c:?} at {k}"), out)
        }
        _ => {
            let (what, out) = match u.int_in_range(0u8..=6)? {
                0 => ("tabs", text.replace("  ", "\t")),
                1 => ("CRLF", text.replace('\n', "\r\n")),
                2 => ("a byte-order mark", format!("\u{feff}{text}")),
                3 => ("two documents", format!("{text}\n---\n{text}")),
                4 => ("a document end", format!("{text}\n...\n")),
                5 => ("a tag on the document", format!("--- !robot\n{text}")),
                _ => ("empty", String::new()),
            };
            (what.to_string(), out)
        }
    })
}

/// Panics unless every error of `errors` is located.
fn assert_located(errors: &[&Diagnostic], what: &str) {
    assert!(!errors.is_empty(), "{what}: an invalid file with no error");
    for d in errors {
        assert!(
            d.line >= 1 && d.column >= 1,
            "{what}: an error that is not located: {d}"
        );
        assert!(!d.file.is_empty(), "{what}: an error that names no file: {d}");
    }
}

/// What became of one case.
enum Outcome {
    Error,
    Loaded,
    Generated,
}

/// A robot file's text through load, frames, record, emit and `syn`.
fn robot_case(text: &str) -> Outcome {
    let file = "mutated.yaml";
    let robot = match Robot::from_yaml_str(text, file) {
        Ok(r) => r,
        Err(e) => {
            let _ = e.to_string();
            assert_located(&e.errors(), "robot");
            return Outcome::Error;
        }
    };
    // D-H's and Craig's frames record the functions to choose their
    // management (seconds for 40 joints): for small arms only.
    let choices: &[FrameChoice] = if robot.dof() <= EMITTED_DOF {
        &[FrameChoice::AsWritten, FrameChoice::Dh, FrameChoice::Craig]
    } else {
        &[FrameChoice::AsWritten]
    };
    for &choice in choices {
        let framed = symdyn::framed(&robot, choice, ParamMode::Folded);
        let _ = symdyn::recursions::Model::numeric(&framed);
    }
    // Emission takes 10-50 ms for up to 3 joints, 0.1-1 s for 6 or 7 (the
    // optimal search records several candidates): small arms are emitted
    // in their optimal frames, one in four of the others (by a hash of the
    // text) in their file's own, arms of more than 7 joints not at all.
    let frames = match robot.dof() {
        0..=SMALL_DOF => FrameChoice::Optimal,
        _ if robot.dof() <= EMITTED_DOF && fnv(text.as_bytes()).is_multiple_of(4) => FrameChoice::AsWritten,
        _ => return Outcome::Loaded,
    };
    let generated = Builder::new()
        .frames(frames)
        .generate(&[Source { file, text }])
        .unwrap_or_else(|e| panic!("a valid robot file does not generate: {e}"));
    syn::parse_file(&generated.contents).unwrap_or_else(|e| panic!("the module does not parse: {e}"));
    Outcome::Generated
}

/// A pair file's text (at `path`, beside the copies) through load, one
/// cycle of the generic law, and for small arms emit and `syn`.
fn pair_case(text: &str, path: &Path) -> Outcome {
    let spec = match PairSpec::from_yaml_str(text, path) {
        Ok(s) => s,
        Err(e) => {
            let _ = e.to_string();
            assert_located(&e.errors(), "pair");
            return Outcome::Error;
        }
    };
    let pair = spec.generic();
    let (m, s) = (spec.master.dof(), spec.slave.dof());
    let signals = |n: usize| Signals {
        q: vec![0.3; n],
        qd: vec![0.1; n],
        qdd: vec![0.0; n],
        wrench: [1.0; 6],
    };
    let _ = bilateral::control(&pair, &signals(m), &signals(s));
    // Emission (tens of milliseconds): for small pairs, one in two by a hash of the text.
    if m + s > GENERATED_PAIR_DOF || !fnv(text.as_bytes()).is_multiple_of(2) {
        return Outcome::Loaded;
    }
    std::fs::write(path, text).unwrap();
    let generated = Builder::new()
        .generate_pairs(&[path])
        .unwrap_or_else(|e| panic!("a valid pair file does not generate: {e}"));
    syn::parse_file(&generated).unwrap_or_else(|e| panic!("the pair module does not parse: {e}"));
    Outcome::Generated
}

/// A scenario file's text (at `path`, beside the copies) through load.
fn scenario_case(text: &str, path: &Path) -> Outcome {
    match ScenarioSpec::from_yaml_str(text, path) {
        Ok(spec) => {
            let _ = spec.steps();
            Outcome::Loaded
        }
        Err(e) => {
            let _ = e.to_string();
            assert_located(&e.errors(), "scenario");
            Outcome::Error
        }
    }
}

/// Runs `case` on `text` on a thread of its own, failing on a panic or
/// past [`LIMIT`]; adds to `tally`.
fn run_case(tally: &mut Tally, what: &str, text: String, case: fn(&str, &Path) -> Outcome, path: &Path) {
    let (send, receive) = mpsc::channel();
    let path = path.to_path_buf();
    let shown: String = text.chars().take(3000).collect();
    let start = Instant::now();
    std::thread::spawn(move || {
        let outcome = std::panic::catch_unwind(|| case(&text, &path));
        let _ = send.send(outcome.map_err(|p| {
            p.downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default()
        }));
    });
    let outcome = match receive.recv_timeout(LIMIT) {
        Ok(Ok(outcome)) => outcome,
        Ok(Err(message)) => panic!("{what}: panicked: {message}\n--- the file ---\n{shown}"),
        Err(_) => panic!("{what}: still running after {LIMIT:?}\n--- the file ---\n{shown}"),
    };
    tally.slowest = tally.slowest.max(start.elapsed());
    tally.cases += 1;
    match outcome {
        Outcome::Error => tally.errors += 1,
        Outcome::Loaded => tally.loaded += 1,
        Outcome::Generated => tally.generated += 1,
    }
}

/// `cases` mutated files of `files`, seeded: case k uses [`seed`]`(k)`.
fn property(
    files: &[(String, String)],
    cases: u64,
    robot: bool,
    case: fn(&str, &Path) -> Outcome,
    path: &Path,
) -> Tally {
    let mut tally = Tally::default();
    for k in 0..cases {
        arbtest::arbtest(|u| {
            let (_, what, text) = mutated(u, files, k, robot)?;
            run_case(&mut tally, &what, text, case, path);
            Ok(())
        })
        .seed(seed(k))
        .run();
    }
    tally
}

/// The seed of case `k`: `(k, 4096)` (arbtest's seed: the random seed in the
/// high 32 bits, the size of the bytes the mutations draw from in the low).
fn seed(k: u64) -> u64 {
    ((0x5eed_0000 + k) << 32) | 4096
}

/// Case `k`'s mutated file, drawn from `u`: the index in `files` of the
/// shipped file it mutates, what was done to it, and its text. The first
/// three cases apply one of the [`heavy`] mutations first.
fn mutated(
    u: &mut Unstructured,
    files: &[(String, String)],
    k: u64,
    robot: bool,
) -> arbitrary::Result<(usize, String, String)> {
    let index = u.choose_index(files.len())?;
    let (name, text) = &files[index];
    let mut text = text.clone();
    let mut what = vec![name.clone()];
    if k < 3 {
        let (said, mutated) = heavy(u, &text, k)?;
        what.push(said);
        text = mutated;
    }
    for _ in 0..u.int_in_range(1u8..=3)? {
        let (said, mutated) = mutate(u, &text, robot)?;
        what.push(said);
        text = mutated;
    }
    Ok((index, what.join(", "), text))
}

fn report(format: &str, tally: &Tally, took: Duration) {
    eprintln!(
        "{format}: {} mutated files in {took:.1?}: {} located errors, {} loaded, {} generated and parsed; slowest \
         case {:.0?}",
        tally.cases, tally.errors, tally.loaded, tally.generated, tally.slowest
    );
}

#[test]
fn mutation_robot_files_never_panic_and_give_a_located_error_or_a_module() {
    let start = Instant::now();
    let files = shipped("robots");
    let robot = |text: &str, _: &Path| robot_case(text);
    let tally = property(&files, 1000, true, robot, Path::new(""));
    report("robot files", &tally, start.elapsed());
    assert_eq!(tally.cases, 1000);
    // Both sides of the property are reached.
    assert!(
        tally.errors > 300 && tally.loaded > 20 && tally.generated > 100,
        "{tally:?}"
    );
}

#[test]
fn mutation_pair_files_never_panic_and_give_a_located_error_or_a_pair() {
    let start = Instant::now();
    let dir = fixtures("pairs");
    let tally = property(
        &shipped("robots/pairs"),
        700,
        false,
        pair_case,
        &dir.join("robots/pairs/mutated.yaml"),
    );
    report("pair files", &tally, start.elapsed());
    assert_eq!(tally.cases, 700);
    assert!(tally.errors > 200 && tally.loaded + tally.generated > 100, "{tally:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mutation_scenario_files_never_panic_and_give_a_located_error_or_a_scenario() {
    let start = Instant::now();
    let dir = fixtures("scenarios");
    let tally = property(
        &shipped("robots/scenarios"),
        1000,
        false,
        scenario_case,
        &dir.join("robots/scenarios/mutated.yaml"),
    );
    report("scenario files", &tally, start.elapsed());
    assert_eq!(tally.cases, 1000);
    assert!(tally.errors > 200 && tally.loaded > 100, "{tally:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// How many mutated robot modules
/// `mutation_some_emitted_modules_compile_under_deny_warnings` compiles.
const COMPILED: usize = 4;

/// The code of a generated file: its lines without the comments and docs
/// (which name the file and quote its description).
fn code(contents: &str) -> String {
    contents
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The first [`COMPILED`] robot cases of [`property`]'s sequence (after the
/// heavy three) that load, have at most [`SMALL_DOF`] joints and emit a
/// module whose code differs from that of the shipped file they mutate (a
/// number, a name, a joint changed: not a shipped robot again), each from a
/// different shipped file, built by cargo into one crate under
/// `#![deny(warnings)]`, every module's `inverse_dynamics` and
/// `forward_kinematics` called by a program that runs.
#[test]
fn mutation_some_emitted_modules_compile_under_deny_warnings() {
    use super::as_a_user::{cargo_run, manifest_with, target_dir, write};
    let start = Instant::now();
    let root = workspace_root();
    let files = shipped("robots");
    let file = "mutated.yaml";
    let emit = |text: &str| {
        Builder::new()
            .generate(&[Source { file, text }])
            .unwrap_or_else(|e| panic!("a valid robot file does not generate: {e}"))
    };
    // (shipped file, what was done, module, joints, the generated file).
    let mut chosen: Vec<(String, String, String, usize, String)> = Vec::new();
    let mut k = 3;
    while chosen.len() < COMPILED {
        assert!(k < 500, "only {} modules in {k} cases", chosen.len());
        arbtest::arbtest(|u| {
            let (index, what, text) = mutated(u, &files, k, true)?;
            let shipped_name = &files[index].0;
            if chosen.iter().any(|c| &c.0 == shipped_name) {
                return Ok(());
            }
            let Ok(robot) = Robot::from_yaml_str(&text, file) else {
                return Ok(());
            };
            if robot.dof() > SMALL_DOF {
                return Ok(());
            }
            let generated = emit(&text);
            if code(&generated.contents) == code(&emit(&files[index].1).contents) {
                return Ok(());
            }
            let module = generated.modules[0].clone();
            chosen.push((shipped_name.clone(), what, module, robot.dof(), generated.contents));
            Ok(())
        })
        .seed(seed(k))
        .run();
        k += 1;
    }
    let searched = start.elapsed();

    // The crate: module `m{i}` holds case i's generated file, `evaluate`
    // calls each, and the program prints how many numbers each gave.
    let dir = std::env::temp_dir().join(format!("symdyn-mutation-compile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    write(
        &dir.join("Cargo.toml"),
        &manifest_with("mutated_modules", &root, "", ""),
    );
    let mut lib = String::from("//! Mutated robot files' modules (symdyn's mutation test).\n#![deny(warnings)]\n\n");
    let mut calls = String::new();
    for (i, (_, what, module, _, contents)) in chosen.iter().enumerate() {
        write(&dir.join(format!("src/m{i}.rs")), contents);
        lib.push_str(&format!("// {}\npub mod m{i};\n", what.replace('\n', " ")));
        calls.push_str(&format!(
            "    {{\n        use m{i}::{module} as m;\n        \
             let tau = m::inverse_dynamics(&[0.3; m::DOF], &[0.2; m::DOF], &[0.1; m::DOF], &[1.0; 6]);\n        \
             let pose = m::forward_kinematics(&[0.3; m::DOF]);\n        \
             out.push(tau.iter().chain(pose.position.iter()).chain(pose.rotation.iter()).copied().collect());\n    }}\n"
        ));
    }
    lib.push_str(&format!(
        "\n/// Every module's torques, tool position and rotation at one state.\n\
         pub fn evaluate() -> Vec<Vec<f64>> {{\n    let mut out = Vec::new();\n{calls}    out\n}}\n"
    ));
    write(&dir.join("src/lib.rs"), &lib);
    write(
        &dir.join("src/main.rs"),
        "#![deny(warnings)]\n\nfn main() {\n    \
         let lengths: Vec<String> = mutated_modules::evaluate().iter().map(|v| v.len().to_string()).collect();\n    \
         println!(\"{}\", lengths.join(\" \"));\n}\n",
    );
    let printed = String::from_utf8(cargo_run(&dir, &target_dir(&root))).unwrap();

    // Not vacuous: every chosen module was compiled, called and printed.
    let summary: Vec<String> = chosen.iter().map(|c| format!("{}::{} ({})", c.0, c.2, c.1)).collect();
    let expected: Vec<String> = chosen.iter().map(|c| (c.3 + 3 + 9).to_string()).collect();
    assert_eq!(printed.trim(), expected.join(" "), "{summary:#?}");
    assert!(chosen.len() >= 3);
    for (i, (shipped_name, what, module, dof, contents)) in chosen.iter().enumerate() {
        assert!(
            contents.contains(&format!("pub mod {module} {{")),
            "m{i}: {shipped_name}: no module {module}"
        );
        eprintln!("m{i}::{module} ({dof} joints): {what}");
    }
    eprintln!(
        "{} mutated robot modules compiled under deny(warnings) and run, {} cases searched in {searched:.1?}, \
         {:.1?} in all",
        chosen.len(),
        k - 3,
        start.elapsed()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

// ---------------------------------------------------------------------------
// URDF files (issue 18): the same property on structural mutations of the
// shipped URDFs of robots/urdf/.

/// The shipped URDF files with the tip each is read with (the Panda's
/// fingers make two chains: its flange is named).
fn shipped_urdf() -> Vec<(String, String)> {
    let mut files: Vec<(String, String)> = std::fs::read_dir(workspace_root().join("robots/urdf"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    files.sort();
    assert!(files.len() >= 3, "the shipped URDF files: {files:?}");
    files
}

/// The tip a shipped URDF file is read with.
fn urdf_tip(text: &str) -> Option<&'static str> {
    text.contains("panda_link8").then_some("panda_link8")
}

/// Every attribute `name="value"` of `text`: the byte ranges of the whole
/// attribute (with its leading space), its name and its value (inside the
/// quotes).
fn attributes(text: &str) -> Vec<[std::ops::Range<usize>; 3]> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(at) = text[i..].find("=\"").map(|k| k + i) {
        let mut start = at;
        while start > 0 && (bytes[start - 1].is_ascii_alphanumeric() || matches!(bytes[start - 1], b'_' | b':' | b'-'))
        {
            start -= 1;
        }
        let Some(close) = text[at + 2..].find('"').map(|k| k + at + 2) else {
            break;
        };
        if start < at && start > 0 && bytes[start - 1] == b' ' {
            out.push([start - 1..close + 1, start..at, at + 2..close]);
        }
        i = close + 1;
    }
    out
}

/// The byte ranges of the elements `<tag ...>...</tag>` or `<tag .../>`
/// of `text` whose tag is one of `tags`.
fn elements(text: &str, tags: &[&str]) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    for tag in tags {
        let open = format!("<{tag} ");
        let close = format!("</{tag}>");
        let mut i = 0;
        while let Some(at) = text[i..].find(&open).map(|k| k + i) {
            let head_end = match text[at..].find('>') {
                Some(k) => at + k + 1,
                None => break,
            };
            let end = if text[..head_end].ends_with("/>") {
                head_end
            } else {
                match text[head_end..].find(&close) {
                    Some(k) => head_end + k + close.len(),
                    None => break,
                }
            };
            out.push(at..end);
            i = head_end;
        }
    }
    out
}

/// The numbers a URDF mutation writes.
const URDF_NUMBERS: [&str; 13] = [
    "0", "-0", "1e-300", "1e300", "-1e300", "NaN", "nan", "inf", "-inf", "1e309", "4.9e-324", "-1", "0x10",
];

/// The values of another kind a URDF mutation writes in an attribute.
const URDF_VALUES: [&str; 12] = [
    "",
    " ",
    "text",
    "1 2",
    "1 2 3 4",
    "1,2,3",
    "ünï",
    "1 2 three",
    "&amp;",
    "&#x30;",
    "1\t2\t3",
    "  0  0  1  ",
];

/// Joint types a mutation writes.
const JOINT_TYPES: [&str; 10] = [
    "floating",
    "planar",
    "spherical",
    "ball",
    "Revolute",
    "",
    "fixed",
    "prismatic",
    "continuous",
    "revolute ",
];

/// One structural mutation of a URDF `text`, drawn from `u`.
fn urdf_mutation(u: &mut Unstructured, text: &str) -> arbitrary::Result<(String, String)> {
    let attrs = attributes(text);
    let lines: Vec<&str> = text.split('\n').collect();
    let pick = |u: &mut Unstructured| -> arbitrary::Result<[std::ops::Range<usize>; 3]> {
        Ok(attrs[u.choose_index(attrs.len())?].clone())
    };
    let splice = |r: std::ops::Range<usize>, with: &str| {
        let mut out = text.to_string();
        out.replace_range(r, with);
        out
    };
    let kind = u.int_in_range(0u8..=13)?;
    if attrs.is_empty() && kind <= 5 {
        return Ok(("nothing".to_string(), text.to_string()));
    }
    Ok(match kind {
        0 => {
            let [all, name, _] = pick(u)?;
            (format!("attribute {} dropped", &text[name]), splice(all, ""))
        }
        1 => {
            let [all, name, _] = pick(u)?;
            let copy = text[all.clone()].to_string();
            (
                format!("attribute {} duplicated", &text[name]),
                splice(all.end..all.end, &copy),
            )
        }
        2 => {
            let [_, name, value] = pick(u)?;
            let v = *u.choose(&URDF_VALUES)?;
            (format!("{} = {v:?}", &text[name]), splice(value, v))
        }
        3 | 4 => {
            // One number of a numeric attribute (xyz, rpy, value, ixx, ...).
            let [_, name, value] = pick(u)?;
            let words: Vec<&str> = text[value.clone()].split(' ').collect();
            let k = u.choose_index(words.len())?;
            let v = *u.choose(&URDF_NUMBERS)?;
            let mut new = words.clone();
            new[k] = v;
            (format!("{} word {k} = {v}", &text[name]), splice(value, &new.join(" ")))
        }
        5 => {
            // A name made long, unicode or a keyword: every occurrence in quotes
            // (its element's name and the references to it).
            let names: Vec<&[std::ops::Range<usize>; 3]> = attrs
                .iter()
                .filter(|a| ["name", "link"].contains(&&text[a[1].clone()]))
                .collect();
            if names.is_empty() {
                return Ok(("nothing".to_string(), text.to_string()));
            }
            let old = text[names[u.choose_index(names.len())?][2].clone()].to_string();
            let new = match u.int_in_range(0u8..=2)? {
                0 => long_name(*u.choose(&[65usize, 300, 5000, 100_000])?),
                1 => (*u.choose(&NAMES)?).to_string(),
                _ => format!("{}_{}", u.choose(&NAMES)?, long_name(40)),
            };
            (
                format!("name {old} = {new:.40}"),
                text.replace(&format!("\"{old}\""), &format!("\"{new}\"")),
            )
        }
        6 | 7 => {
            let found = elements(
                text,
                &[
                    "joint", "link", "inertial", "origin", "axis", "limit", "dynamics", "mass", "inertia", "parent",
                    "child", "mimic",
                ],
            );
            if found.is_empty() {
                return Ok(("nothing".to_string(), text.to_string()));
            }
            let r = found[u.choose_index(found.len())?].clone();
            let head: String = text[r.clone()].chars().take(40).collect();
            if u.int_in_range(0u8..=1)? == 0 {
                (format!("element {head} dropped"), splice(r, ""))
            } else {
                let copy = text[r.clone()].to_string();
                (format!("element {head} duplicated"), splice(r.end..r.end, &copy))
            }
        }
        8 => {
            let types: Vec<&[std::ops::Range<usize>; 3]> =
                attrs.iter().filter(|a| &text[a[1].clone()] == "type").collect();
            if types.is_empty() {
                return Ok(("nothing".to_string(), text.to_string()));
            }
            let r = types[u.choose_index(types.len())?][2].clone();
            let t = *u.choose(&JOINT_TYPES)?;
            (format!("type {} = {t:?}", &text[r.clone()]), splice(r, t))
        }
        9 => {
            // A <mimic> on a joint, or a joint naming a parent it already has as a child (a loop).
            let joints = elements(text, &["joint"]);
            if joints.is_empty() {
                return Ok(("nothing".to_string(), text.to_string()));
            }
            let r = joints[u.choose_index(joints.len())?].clone();
            let insert = match u.int_in_range(0u8..=1)? {
                0 => "<mimic joint=\"other\" multiplier=\"1\"/>",
                _ => "<parent link=\"world\"/><child link=\"world\"/>",
            };
            let at = text[r.clone()].find('>').map_or(r.start, |k| r.start + k + 1);
            (format!("{insert} inserted"), splice(at..at, insert))
        }
        10 => {
            let k = u.choose_index(lines.len())?;
            let mut out = lines.clone();
            if u.int_in_range(0u8..=1)? == 0 {
                out.remove(k);
                (format!("line {} dropped", k + 1), out.join("\n"))
            } else {
                out.insert(k, lines[k]);
                (format!("line {} duplicated", k + 1), out.join("\n"))
            }
        }
        11 => {
            let mut k = u.int_in_range(0..=text.len())?;
            while !text.is_char_boundary(k) {
                k -= 1;
            }
            (format!("truncated at {k}"), text[..k].to_string())
        }
        12 => {
            let mut k = u.int_in_range(0..=text.len())?;
            while !text.is_char_boundary(k) {
                k -= 1;
            }
            let c = *u.choose(&[
                "<",
                ">",
                "&",
                "\"",
                "'",
                "\0",
                "\u{feff}",
                "\u{202e}",
                "ü",
                "]]>",
                "<!--",
                "-->",
                "<?x?>",
                "&nowhere;",
                "&amp;",
                "<![CDATA[x]]>",
                "</robot>",
                "<robot>",
            ])?;
            let mut out = text.to_string();
            out.insert_str(k, c);
            (format!("{c:?} at {k}"), out)
        }
        _ => {
            let (what, out) = match u.int_in_range(0u8..=5)? {
                0 => ("CRLF", text.replace('\n', "\r\n")),
                1 => ("a byte-order mark", format!("\u{feff}{text}")),
                2 => (
                    "an external entity",
                    text.replacen(
                        "?>",
                        "?>\n<!DOCTYPE robot [<!ENTITY e SYSTEM \"file:///etc/passwd\">]>",
                        1,
                    )
                    .replacen("<link name=\"", "<link name=\"&e;", 1),
                ),
                3 => ("two robots", format!("{text}\n{text}")),
                4 => ("tabs", text.replace("  ", "\t")),
                _ => ("empty", String::new()),
            };
            (what.to_string(), out)
        }
    })
}

/// A URDF file's text through load (with its shipped tip), its file's,
/// D-H's and Craig's frames and, for one in four (by a hash of the text),
/// the emission of its module in the file's frames, parsed by `syn`.
fn urdf_case(text: &str, tip: Option<&str>) -> Outcome {
    let file = "mutated.urdf";
    let robot = match Robot::from_source(text, file, tip) {
        Ok(r) => r,
        Err(e) => {
            let _ = e.to_string();
            assert_located(&e.errors(), "urdf");
            return Outcome::Error;
        }
    };
    for w in &robot.warnings {
        let _ = w.to_string();
    }
    let choices: &[FrameChoice] = if robot.dof() <= EMITTED_DOF {
        &[FrameChoice::AsWritten, FrameChoice::Dh, FrameChoice::Craig]
    } else {
        &[FrameChoice::AsWritten]
    };
    for &choice in choices {
        let framed = symdyn::framed(&robot, choice, ParamMode::Folded);
        let _ = symdyn::recursions::Model::numeric(&framed);
    }
    let frames = match robot.dof() {
        0..=SMALL_DOF => FrameChoice::Optimal,
        _ if robot.dof() <= EMITTED_DOF && fnv(text.as_bytes()).is_multiple_of(4) => FrameChoice::AsWritten,
        _ => return Outcome::Loaded,
    };
    let mut builder = Builder::new();
    if let Some(tip) = tip {
        builder.tip(tip);
    }
    let generated = builder
        .frames(frames)
        .print_warnings(false)
        .generate(&[Source { file, text }])
        .unwrap_or_else(|e| panic!("a valid URDF file does not generate: {e}"));
    syn::parse_file(&generated.contents).unwrap_or_else(|e| panic!("the module does not parse: {e}"));
    Outcome::Generated
}

/// How many mutated URDF files the property tries.
const URDF_CASES: u64 = 400;

#[test]
fn mutation_urdf_files_never_panic_and_give_a_located_error_or_a_module() {
    let start = Instant::now();
    let files = shipped_urdf();
    let mut tally = Tally::default();
    for k in 0..URDF_CASES {
        arbtest::arbtest(|u| {
            let (name, text) = &files[u.choose_index(files.len())?];
            let tip = urdf_tip(text);
            let mut text = text.clone();
            let mut what = vec![name.clone()];
            if k == 0 {
                what.push("past 1 MiB".to_string());
                text.push_str(&format!("\n<!-- {} -->\n", "x".repeat(1 << 20)));
            }
            for _ in 0..u.int_in_range(1u8..=3)? {
                let (said, mutated) = urdf_mutation(u, &text)?;
                what.push(said);
                text = mutated;
            }
            // The tip is a `&'static str`: the case function takes it by its file.
            let case: fn(&str, &Path) -> Outcome = if tip.is_some() {
                |text, _| urdf_case(text, Some("panda_link8"))
            } else {
                |text, _| urdf_case(text, None)
            };
            run_case(&mut tally, &what.join(", "), text, case, Path::new(""));
            Ok(())
        })
        .seed(seed(k))
        .run();
    }
    report("URDF files", &tally, start.elapsed());
    assert_eq!(tally.cases, URDF_CASES as usize);
    assert!(
        tally.errors > 100 && tally.loaded > 50 && tally.generated > 10,
        "{tally:?}"
    );
}
