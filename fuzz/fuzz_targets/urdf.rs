//! URDF files: bytes -> `Robot::from_source(.., "fuzz_input.urdf", tip)` ->
//! (if valid) the file's, D-H's and Craig's frames and, if small, the
//! generated module, which must parse.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        symdyn_fuzz::urdf(text);
    }
});
