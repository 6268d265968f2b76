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
    let t = tables(&robots);
    let json = serde_json::to_string(&t).unwrap();
    let back: Tables = serde_json::from_str(&json).unwrap();
    assert_eq!(markdown(&back), markdown(&t));
    assert!(
        json.contains("\"34n-24\""),
        "the thesis's formulas as the thesis writes them"
    );
}
