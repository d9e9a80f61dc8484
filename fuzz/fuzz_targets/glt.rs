//! Fuzz target `glt`: see `fuzz/src/entry.rs`.
#![no_main]

#[path = "../src/entry.rs"]
#[allow(dead_code)]
mod entry;

libfuzzer_sys::fuzz_target!(|data: &[u8]| entry::glt(data));
