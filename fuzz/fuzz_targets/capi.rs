//! Fuzz target `capi`: the C library's entry points; see `fuzz/src/capi_entry.rs`.
#![no_main]

#[path = "../src/capi_entry.rs"]
mod capi_entry;

libfuzzer_sys::fuzz_target!(|data: &[u8]| capi_entry::capi(data));
