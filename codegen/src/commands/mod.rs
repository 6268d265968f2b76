//! The commands of the command line, as library functions that return their
//! output as text: each loads its input through the [`pipeline`](crate::pipeline)
//! and calls the layers below the same way the Builder and the macro do.

pub(crate) mod analyze;
pub(crate) mod control;
pub(crate) mod eval;
pub(crate) mod frames;
mod json_path;
pub(crate) mod rac;
pub(crate) mod simulate;
pub(crate) mod table;

/// serde_json's message without its trailing " at line L column C" (the
/// location is reported in front, as for every other problem).
pub(crate) fn json_message(e: &serde_json::Error) -> String {
    let text = e.to_string();
    match text.rfind(" at line ") {
        Some(k) => text[..k].to_string(),
        None => text,
    }
}
