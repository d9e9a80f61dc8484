//! A bounded, deterministic run of the `capi` fuzz target's entry point
//! (`fuzz/src/capi_entry.rs`) on the conformance streams' bytes and on mutations of them,
//! so that every `cargo test` drives the C boundary the fuzzer drives.

#[path = "../../../fuzz/src/capi_entry.rs"]
mod capi_entry;

/// Mutated inputs per seed.
const MUTATIONS: usize = 64;

#[test]
fn c_entry_points_survive_mutated_call_sequences() {
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../conformance/cases/errors");
    let mut seeds: Vec<Vec<u8>> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| std::fs::read(e.path()).unwrap())
        .collect();
    seeds.sort();
    assert!(!seeds.is_empty());
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let mut runs = 0;
    for seed in &seeds {
        capi_entry::capi(seed);
        for _ in 0..MUTATIONS {
            let mut m = seed.clone();
            for _ in 0..1 + next() % 16 {
                if m.is_empty() {
                    break;
                }
                let i = (next() % m.len() as u64) as usize;
                m[i] = next() as u8;
            }
            m.truncate(1 + (next() % 2048) as usize);
            capi_entry::capi(&m);
            runs += 1;
        }
    }
    assert_eq!(minigl_c::context::live_contexts(), 0);
    assert!(runs >= MUTATIONS);
}
