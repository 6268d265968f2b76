//! Robot files: bytes -> `Robot::from_yaml_str` -> (if valid and small)
//! every frame assignment and the generated module, which must parse.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        symdyn_fuzz::robot(text);
    }
});
