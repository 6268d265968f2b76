//! Pair files: bytes -> `PairSpec::from_yaml_str` (beside copies of the
//! shipped robot files) -> (if valid) one cycle of the generic law and, for
//! small arms, the generated module, which must parse.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        symdyn_fuzz::pair(text);
    }
});
