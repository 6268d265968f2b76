//! The Markdown is a function of the JSON alone: the tables read back from
//! their JSON give the same Markdown.

use super::{Tables, markdown, markdown::robot_text, tables};
use crate::model::Robot;

#[test]
fn markdown_from_the_json_alone() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
    let robots: Vec<(String, Robot)> = ["stanford.yaml"]
        .iter()
        .map(|f| {
            let path = format!("{root}{f}");
            (f.to_string(), Robot::from_yaml_file(&path).unwrap())
        })
        .collect();
    let t = tables(&robots, &[]);
    let json = serde_json::to_string(&t).unwrap();
    let back: Tables = serde_json::from_str(&json).unwrap();
    assert_eq!(markdown(&back), markdown(&t));
    assert!(
        json.contains("\"34n-24\""),
        "the thesis's formulas as the thesis writes them"
    );
}

/// In the file at `path`, after the marker line `start` and up to the marker
/// line `end` (or to the end of the file), `section` set off by blank lines;
/// under `SYMDYN_BLESS` the file is rewritten so.
fn check_section(path: &str, start: &str, end: Option<&str>, section: &str) {
    let doc = std::fs::read_to_string(path).unwrap();
    let (intro, rest) = doc.split_once(start).expect("the marker line");
    let (body, tail, want) = match end {
        Some(end) => {
            let (body, tail) = rest.split_once(end).expect("the closing marker line");
            (body, format!("{end}{tail}"), format!("\n{section}\n"))
        }
        None => (rest, String::new(), format!("\n{section}")),
    };
    if std::env::var_os("SYMDYN_BLESS").is_some() {
        std::fs::write(path, format!("{intro}{start}{want}{tail}")).unwrap();
    } else {
        assert_eq!(
            body, want,
            "{path} is not what symdyn table prints; review, then SYMDYN_BLESS=1 cargo test -p symdyn --lib table"
        );
    }
}

/// `docs/operation-counts.md` holds what `symdyn table` prints (after its
/// introduction), and the xArm7's section of `symdyn table
/// robots/urdf/xarm7.urdf` (its headings one level down): regenerate both with
/// `SYMDYN_BLESS=1 cargo test -p symdyn --lib table`.
#[test]
fn the_operation_counts_document_is_current() {
    const MARKER: &str = "<!-- The rest of this file is the output of `cargo run --release -p symdyn -- table`. -->\n";
    const URDF_START: &str = "<!-- From here to the next marker: the robot's section of `cargo run --release -p symdyn -- table robots/urdf/xarm7.urdf`, headings one level down. -->\n";
    const URDF_END: &str = "<!-- End of the xArm7's section. -->\n";
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../");
    let robots: Vec<(String, Robot)> = ["robots/puma560.yaml", "robots/stanford.yaml"]
        .iter()
        .map(|f| (f.to_string(), Robot::from_yaml_file(format!("{root}{f}")).unwrap()))
        .collect();
    let pair = "robots/pairs/puma560_stanford.yaml";
    let pairs = [(
        pair.to_string(),
        crate::pair::PairSpec::from_yaml_file(format!("{root}{pair}")).unwrap(),
    )];
    let path = format!("{root}docs/operation-counts.md");
    let urdf = "robots/urdf/xarm7.urdf";
    let xarm7 = Robot::from_file(format!("{root}{urdf}"), None).unwrap();
    let xarm7 = tables(&[(urdf.to_string(), xarm7)], &[]);
    let mut section = String::new();
    robot_text(&mut section, &xarm7.robots[0]);
    let section: String = section
        .trim_start_matches('\n')
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                format!("#{l}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    check_section(&path, URDF_START, Some(URDF_END), &section);
    check_section(&path, MARKER, None, &markdown(&tables(&robots, &pairs)));
}
