//! The Markdown is a function of the JSON alone: the tables read back from
//! their JSON give the same Markdown.

use super::{Tables, markdown, tables};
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

/// `docs/operation-counts.md` holds what `symdyn table` prints (after its
/// introduction): regenerate it with `SYMDYN_BLESS=1 cargo test -p symdyn --lib table`.
#[test]
fn the_operation_counts_document_is_current() {
    const MARKER: &str = "<!-- The rest of this file is the output of `cargo run --release -p symdyn -- table`. -->\n";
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
    let table = markdown(&tables(&robots, &pairs));
    let path = format!("{root}docs/operation-counts.md");
    let doc = std::fs::read_to_string(&path).unwrap();
    let (intro, rest) = doc.split_once(MARKER).expect("the marker line");
    if std::env::var_os("SYMDYN_BLESS").is_some() {
        std::fs::write(&path, format!("{intro}{MARKER}\n{table}")).unwrap();
    } else {
        assert_eq!(
            rest.strip_prefix('\n').unwrap_or(rest),
            table,
            "docs/operation-counts.md is not what symdyn table prints; \
             review, then SYMDYN_BLESS=1 cargo test -p symdyn --lib table"
        );
    }
}
