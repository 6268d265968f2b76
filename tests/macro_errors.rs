//! `robot!()` and `pair!()` through trybuild: a valid use compiles under
//! `#![deny(warnings)]` and runs (a pair's controller equal to the Builder's);
//! each error is a `compile_error!` at the path literal (or at the bad
//! option), with the YAML's line, column and field (a pair's robot files'
//! included).
//! The expected messages are the `.stderr` files beside each case in tests/ui/;
//! `TRYBUILD=overwrite cargo test --test macro_errors` rewrites them for review.

#[test]
fn robot_macro_errors() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui_pass/*.rs");
    t.compile_fail("tests/ui/*.rs");
}
