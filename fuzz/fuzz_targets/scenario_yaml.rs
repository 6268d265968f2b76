//! Scenario files: bytes -> `ScenarioSpec::from_yaml_str` (beside copies of
//! the shipped pair and robot files) -> (if valid and short) the simulation.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        symdyn_fuzz::scenario(text);
    }
});
