//! Fuzz target `scn`: see `minigl_conformance::fuzz` (`conformance/src/fuzz.rs`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| minigl_conformance::fuzz::scn(data));
