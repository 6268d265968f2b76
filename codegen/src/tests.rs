//! Crate-level checks of the architecture.

/// The modules of this crate and their layers: a module may import only
/// modules of lower layers (so there is no import cycle), and those of
/// [`ONLY`] only the modules listed there.
const LAYERS: &[(&str, usize)] = &[
    ("scalar", 0),
    ("error", 0),
    ("parallel", 0),
    ("spatial", 1),
    ("model", 2),
    ("frames", 3),
    ("recursions", 4),
    ("symbolic", 4),
    ("passes", 5),
    ("control", 5),
    ("count", 5),
    ("record", 6),
    ("pair", 6),
    ("scenario", 7),
    ("choose", 7),
    ("emit", 8),
    ("pipeline", 9),
    ("builder", 10),
    ("commands", 11),
    ("macro_support", 12),
    ("cli", 12),
    ("analysis", 10),
    ("plot", 0),
    ("simulate", 10),
];

/// Modules whose imports are narrower than their layer: the graph and the
/// passes over it know expressions, not robots.
const ONLY: &[(&str, &[&str])] = &[
    ("symbolic", &["scalar", "spatial"]),
    ("passes", &["symbolic"]),
    ("count", &["symbolic"]),
    // DESIGN.md: control code depends on the recursions only.
    ("control", &["scalar", "spatial", "model", "recursions"]),
    // A leaf that takes plain numbers and knows no robot (DESIGN.md: plotting).
    ("plot", &[]),
];

fn layer(module: &str) -> usize {
    LAYERS
        .iter()
        .find(|(m, _)| *m == module)
        .unwrap_or_else(|| panic!("module `{module}` is not in LAYERS"))
        .1
}

/// The crate root's re-exports (`pub use module::...::{A, B};` in lib.rs):
/// item name to the module that defines it.
fn reexports() -> Vec<(String, String)> {
    let lib = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/lib.rs")).unwrap();
    let mut out = Vec::new();
    for line in lib.lines() {
        let Some(path) = line.strip_prefix("pub use ").and_then(|l| l.strip_suffix(';')) else {
            continue;
        };
        let module = path.split("::").next().unwrap().to_string();
        let items = match path.split_once('{') {
            Some((_, list)) => list
                .trim_end_matches('}')
                .split(',')
                .map(|i| i.trim().to_string())
                .collect(),
            None => vec![path.rsplit("::").next().unwrap().to_string()],
        };
        out.extend(items.into_iter().map(|i| (i, module.clone())));
    }
    out
}

/// Every `.rs` file under `dir`, with the top-level module it belongs to.
fn sources(dir: &std::path::Path, top: Option<&str>, out: &mut Vec<(String, std::path::PathBuf)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            sources(&path, Some(top.unwrap_or(&name)), out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let module = top.unwrap_or(&name).to_string();
            let test_only = path.ends_with("tests.rs") || path.ends_with("sexpr.rs");
            if !matches!(module.as_str(), "lib" | "main" | "tests") && !test_only {
                out.push((module, path));
            }
        }
    }
}

/// No module imports one in its own layer or above (so no import cycle), and
/// the recursions never import the graph. Test code (the `tests.rs` files and
/// the graph's s-expressions) may use anything.
#[test]
fn layers() {
    let mut files = Vec::new();
    sources(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/src")),
        None,
        &mut files,
    );
    let reexports = reexports();
    let mut problems = Vec::new();
    for (module, path) in &files {
        let text = std::fs::read_to_string(path).unwrap();
        for (k, line) in text.lines().enumerate() {
            // Doc links are references, not imports.
            if line.trim_start().starts_with("//") {
                continue;
            }
            let mut rest = line;
            while let Some(i) = rest.find("crate::") {
                rest = &rest[i + "crate::".len()..];
                let mut used: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if let Some((_, defined_in)) = reexports.iter().find(|(item, _)| *item == used) {
                    used = defined_in.clone();
                }
                // `$crate::name!`: an exported macro, at the crate root, not a module.
                let is_macro = rest[used.len()..].starts_with('!');
                if used.is_empty() || is_macro || used == *module || used == "tests" {
                    continue;
                }
                let allowed = match ONLY.iter().find(|(m, _)| m == module) {
                    Some((_, only)) => only.contains(&used.as_str()),
                    None => layer(&used) < layer(module),
                };
                if !allowed {
                    problems.push(format!(
                        "{}:{}: `{module}` (layer {}) uses `{used}` (layer {})",
                        path.display(),
                        k + 1,
                        layer(module),
                        layer(&used)
                    ));
                }
            }
        }
    }
    assert!(problems.is_empty(), "layering broken:\n{}", problems.join("\n"));
}
