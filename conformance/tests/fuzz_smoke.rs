//! The fuzz targets' bounded run for CI: the seed corpus (every conformance case, the
//! example scenes and objects) and a few thousand deterministic mutations of it,
//! through exactly the entry points the fuzzers drive (`minigl_conformance::fuzz`). No fuzzer binary is needed; a panic is a failure. The coverage-guided runs
//! themselves are `fuzz/run.sh`.

use minigl_conformance::fuzz as entry;

use std::time::Instant;

/// Mutations per target.
const GLT_MUTATIONS: usize = 8000;
const SCN_MUTATIONS: usize = 4000;
const DES_MUTATIONS: usize = 4000;

/// Seeds larger than this are replayed as seeds but not mutated (the 10^6-vertex case).
const MUTATE_MAX_LEN: usize = 64 * 1024;

/// The seeds of a target: the built-in corpus (`glt`) or the library's example scenes
/// and objects (`scn`, `des`), sorted by name.
fn seeds(ext: &str) -> Vec<Vec<u8>> {
    if ext == "glt" {
        return minigl_conformance::embedded::case_files()
            .map(|(_, bytes)| bytes.to_vec())
            .collect();
    }
    let mut files: Vec<(&str, &str)> = minigl::lecture::examples::FILES
        .iter()
        .copied()
        .filter(|(name, _)| name.ends_with(&format!(".{ext}")))
        .collect();
    files.sort();
    files
        .iter()
        .map(|(_, text)| text.as_bytes().to_vec())
        .collect()
}

/// SplitMix64: a fixed sequence, so every run mutates identically.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Tokens that stress the parsers and GL: extreme numbers, enums, punctuation.
const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "0",
    "-0",
    "1e30",
    "-1e30",
    "1e-45",
    "3.4e38",
    "1e309",
    "-1",
    "2147483647",
    "-2147483648",
    "4294967295",
    "0x7FFFFFFF",
    "0xFFFFFFFF",
    "65536",
    "128",
    "129",
    "180",
    "90.5",
    "GL_TRIANGLES",
    "GL_LIGHT7",
    "GL_POSITION",
    "GL_FRONT_AND_BACK",
    "GL_INVALID",
    "{",
    "}",
    "(",
    ")",
    ",",
    ";",
    "|",
    "//",
    "#",
    "@size",
    "\n",
    " ",
    "\"",
    "\u{feff}",
    "glBegin GL_POLYGON\n",
    "glEnd\n",
    "glVertex4f 1 1 1 0\n",
    "glReadPixels 0 0 8 8 GL_RGBA GL_UNSIGNED_BYTE\n",
    "@size 1 1\n",
    "@size 0 5\n",
    "@size 70000 2\n",
    "glPointSize 255\n",
    "glLineWidth 1e30\n",
];

/// One deterministic mutation of `seed`, sometimes spliced with `other`.
fn mutate(rng: &mut Rng, seed: &[u8], other: &[u8]) -> Vec<u8> {
    let mut v = seed.to_vec();
    let rounds = 1 + rng.below(4);
    for _ in 0..rounds {
        let len = v.len();
        match rng.below(9) {
            // Replace a whitespace-separated word with a token.
            0 | 1 => {
                let at = rng.below(len + 1);
                let start = v[..at]
                    .iter()
                    .rposition(|b| b.is_ascii_whitespace())
                    .map_or(0, |i| i + 1);
                let end = v[at..]
                    .iter()
                    .position(|b| b.is_ascii_whitespace())
                    .map_or(len, |i| at + i);
                let t = TOKENS[rng.below(TOKENS.len())].as_bytes();
                v.splice(start..end, t.iter().copied());
            }
            // Insert a token.
            2 => {
                let at = rng.below(len + 1);
                let t = TOKENS[rng.below(TOKENS.len())].as_bytes();
                v.splice(at..at, t.iter().copied());
            }
            // Delete a range.
            3 => {
                let a = rng.below(len + 1);
                let b = (a + rng.below(64)).min(len);
                v.drain(a..b);
            }
            // Duplicate a range (repeated lines, unbalanced glBegin/glEnd).
            4 => {
                let a = rng.below(len + 1);
                let b = (a + rng.below(256)).min(len);
                let copy = v[a..b].to_vec();
                v.splice(b..b, copy);
            }
            // Flip one byte (may make the text invalid UTF-8: rejected before parsing).
            5 => {
                if len > 0 {
                    let i = rng.below(len);
                    v[i] ^= 1 << rng.below(8);
                }
            }
            // Replace a digit with another.
            6 => {
                let digits: Vec<usize> = (0..len).filter(|&i| v[i].is_ascii_digit()).collect();
                if !digits.is_empty() {
                    let i = digits[rng.below(digits.len())];
                    v[i] = b'0' + rng.below(10) as u8;
                }
            }
            // Splice: the head of this input and the tail of another.
            7 => {
                let a = rng.below(len + 1);
                let b = rng.below(other.len() + 1);
                v.truncate(a);
                v.extend_from_slice(&other[b..]);
            }
            // Cut the input short (truncated files).
            _ => {
                v.truncate(rng.below(len + 1));
            }
        }
    }
    v
}

fn run(name: &str, seeds: &[Vec<u8>], mutations: usize, f: fn(&[u8]), rng_seed: u64) {
    assert!(!seeds.is_empty(), "{name}: no seeds");
    let start = Instant::now();
    for s in seeds {
        f(s);
    }
    let small: Vec<&Vec<u8>> = seeds.iter().filter(|s| s.len() <= MUTATE_MAX_LEN).collect();
    let mut rng = Rng(rng_seed);
    for _ in 0..mutations {
        let a = small[rng.below(small.len())];
        let b = small[rng.below(small.len())];
        let input = mutate(&mut rng, a, b);
        f(&input);
    }
    eprintln!(
        "fuzz smoke {name}: {} seeds + {mutations} mutations in {:.1} s",
        seeds.len(),
        start.elapsed().as_secs_f64()
    );
}

#[test]
fn glt_seeds_and_mutations_parse_write_and_replay() {
    let seeds = seeds("glt");
    assert!(seeds.len() > 300, "{} .glt seeds", seeds.len());
    run("glt", &seeds, GLT_MUTATIONS, entry::glt, 1);
}

#[test]
fn scn_seeds_and_mutations_parse_and_render() {
    let seeds = seeds("scn");
    assert!(seeds.len() >= 4);
    run("scn", &seeds, SCN_MUTATIONS, entry::scn, 2);
}

#[test]
fn des_seeds_and_mutations_parse_and_render() {
    let seeds = seeds("des");
    assert!(seeds.len() >= 4);
    run("des", &seeds, DES_MUTATIONS, entry::des, 3);
}

#[test]
fn mutations_are_deterministic() {
    let seed = b"glBegin GL_TRIANGLES\nglVertex2f 0 0\nglEnd\n";
    let mut a = Rng(9);
    let mut b = Rng(9);
    for _ in 0..100 {
        assert_eq!(mutate(&mut a, seed, seed), mutate(&mut b, seed, seed));
    }
}
