//! The conformance corpus against its goldens (always) and against live Mesa (when it
//! can be loaded; with `CI=true` a Mesa that cannot be loaded is a failure).

use minigl::glt::SIGNATURES;
use minigl_conformance::case::{self, Case};
use minigl_conformance::compare::Class;
use minigl_conformance::corpus;
use minigl_conformance::run::{
    self as conformance, default_jobs, par_map, parse_case, read_golden, render_mesa, Goldens,
    Reference,
};
use minigl_mesa::{Backend, Driver, MesaError};
use std::collections::{BTreeMap, HashSet};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn cases() -> Vec<Case> {
    case::discover(&root().join("cases")).expect("the corpus loads")
}

fn golden_dir() -> PathBuf {
    root().join("golden")
}

#[test]
fn the_generated_corpus_is_current() {
    let problems = corpus::check_corpus(&root().join("cases"), corpus::DEFAULT_SEED);
    assert!(
        problems.is_empty(),
        "run `minigl gen-corpus`:\n{}",
        problems.join("\n")
    );
}

#[test]
fn the_corpus_is_large_and_every_area_is_present() {
    let cases = cases();
    assert!(cases.len() >= 150, "{} cases", cases.len());
    let mut areas: BTreeMap<&str, usize> = BTreeMap::new();
    for c in &cases {
        *areas
            .entry(c.name.split('/').next().unwrap_or(""))
            .or_default() += 1;
    }
    for area in [
        "lecture",
        "primitives",
        "tie",
        "fans",
        "depth",
        "lighting",
        "clip",
        "offset",
        "scissor",
        "mask",
        "blend",
        "transform",
        "viewport",
        "errors",
        "queries",
        "cull",
        "functions",
        "diff",
    ] {
        assert!(
            areas.get(area).is_some_and(|n| *n > 0),
            "no cases in {area}/"
        );
    }
    assert_eq!(areas["primitives"], 10 * 2 * 3 * 2);
    assert!(areas["depth"] >= 8);
    for c in &cases {
        if c.class == Class::Loose {
            assert!(
                c.reason.as_deref().is_some_and(|r| r.contains("section")),
                "{}: a LOOSE case names its spec section",
                c.name
            );
        }
    }
}

/// Every modelled function is called by some case.
#[test]
fn every_function_is_exercised() {
    let mut used = HashSet::new();
    for c in cases() {
        for line in c.text.lines() {
            let word = line
                .split(|ch: char| ch.is_whitespace() || ch == '(')
                .next()
                .unwrap_or("");
            used.insert(word.to_string());
        }
    }
    let missing: Vec<&str> = SIGNATURES
        .iter()
        .map(|s| s.name)
        .filter(|n| !used.contains(*n))
        .collect();
    assert!(missing.is_empty(), "functions no case calls: {missing:?}");
}

/// Enumerants no case uses, each for a reason: outside the modelled subset (a stream
/// naming them is a replay error), minigl's own extensions (Mesa has none), aliases of
/// a value other names cover, or an error GL cannot be made to raise.
const ENUMS_NOT_IN_THE_CORPUS: &[&str] = &[
    // Unmodelled capabilities, buffers and matrix modes.
    "GL_ALPHA_TEST",
    "GL_AUTO_NORMAL",
    "GL_COLOR_LOGIC_OP",
    "GL_FOG",
    "GL_LINE_SMOOTH",
    "GL_LINE_STIPPLE",
    "GL_LOGIC_OP",
    "GL_POINT_SMOOTH",
    "GL_POLYGON_SMOOTH",
    "GL_POLYGON_STIPPLE",
    "GL_STENCIL_TEST",
    "GL_TEXTURE_1D",
    "GL_TEXTURE_2D",
    "GL_ACCUM_BUFFER_BIT",
    "GL_STENCIL_BUFFER_BIT",
    "GL_TEXTURE",
    "GL_COLOR",
    // glReadPixels formats and types other than GL_RGBA/GL_UNSIGNED_BYTE.
    "GL_RGB",
    "GL_BYTE",
    "GL_SHORT",
    "GL_UNSIGNED_SHORT",
    "GL_INT",
    "GL_UNSIGNED_INT",
    "GL_FLOAT",
    "GL_DOUBLE",
    "GL_BGR",
    "GL_DEPTH_COMPONENT16",
    "GL_INTENSITY",
    "GL_R3_G3_B2",
    "GL_FUNC_ADD",
    // Vertex array formats outside the modelled subset: interleaved formats with
    // texture coordinates, BGRA colour arrays.
    "GL_T2F_V3F",
    "GL_T4F_V4F",
    "GL_T2F_C4UB_V3F",
    "GL_T2F_C3F_V3F",
    "GL_T2F_N3F_V3F",
    "GL_T2F_C4F_N3F_V3F",
    "GL_T4F_C4F_N3F_V4F",
    "GL_BGRA",
    // Capabilities, queries and formats outside the modelled subset that the API layer
    // names to refuse them (or to save them in the attribute stack).
    "GL_COLOR_SUM",
    "GL_DEPTH_COMPONENT",
    "GL_MAP1_COLOR_4",
    "GL_MAP1_INDEX",
    "GL_MAP1_NORMAL",
    "GL_MAP1_TEXTURE_COORD_1",
    "GL_MAP1_TEXTURE_COORD_2",
    "GL_MAP1_TEXTURE_COORD_3",
    "GL_MAP1_TEXTURE_COORD_4",
    "GL_MAP1_VERTEX_3",
    "GL_MAP1_VERTEX_4",
    "GL_MAP2_COLOR_4",
    "GL_MAP2_INDEX",
    "GL_MAP2_NORMAL",
    "GL_MAP2_TEXTURE_COORD_1",
    "GL_MAP2_TEXTURE_COORD_2",
    "GL_MAP2_TEXTURE_COORD_3",
    "GL_MAP2_TEXTURE_COORD_4",
    "GL_MAP2_VERTEX_3",
    "GL_MAP2_VERTEX_4",
    "GL_MAX_TEXTURE_SIZE",
    "GL_SRC1_ALPHA",
    "GL_TEXTURE_3D",
    "GL_TEXTURE_CUBE_MAP",
    "GL_TEXTURE_GEN_Q",
    "GL_TEXTURE_GEN_R",
    "GL_TEXTURE_GEN_S",
    "GL_TEXTURE_GEN_T",
    // minigl extensions.
    "GL_PHONG_WIN",
    "GL_PHONG_HINT_WIN",
    "GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL",
    "GL_REFLECTION_VECTOR_MINIGL",
    "GL_HALF_VECTOR_MINIGL",
    // 0, written as GL_FALSE / GL_ZERO / GL_POINTS; and an error no call can raise.
    "GL_NONE",
    "GL_OUT_OF_MEMORY",
];

/// The `GL_` names minigl's API and pipeline layers use (`src/api/`, `src/pipeline/`):
/// the enumerants whose behaviour minigl models.
fn modelled_enums() -> HashSet<String> {
    let src = root().join("../src");
    let mut names = HashSet::new();
    for dir in ["api", "pipeline"] {
        for path in case::files_below(&src.join(dir), &["rs"]).unwrap() {
            let text = std::fs::read_to_string(&path).unwrap();
            for word in text.split(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_')) {
                if word.starts_with("GL_") && minigl::gl::enum_value(word).is_some() {
                    names.insert(word.to_string());
                }
            }
        }
    }
    names
}

/// Every other enumerant minigl models appears in some case.
#[test]
fn every_enum_is_exercised() {
    let text: String = cases().iter().map(|c| c.text.as_str()).collect();
    let used: HashSet<&str> = text
        .split(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
        .collect();
    let modelled = modelled_enums();
    assert!(modelled.len() > 150, "{}", modelled.len());
    let mut missing: Vec<&str> = modelled
        .iter()
        .map(String::as_str)
        .filter(|n| !used.contains(n) && !ENUMS_NOT_IN_THE_CORPUS.contains(n))
        .collect();
    missing.sort();
    assert!(missing.is_empty(), "enumerants no case uses: {missing:?}");
}

#[test]
fn every_golden_belongs_to_a_case() {
    let stale = conformance::stale_goldens(&golden_dir(), &cases());
    assert!(stale.is_empty(), "goldens without a case: {stale:?}");
}

#[test]
fn every_case_parses() {
    for c in cases() {
        parse_case(&c).unwrap_or_else(|e| panic!("{e}"));
    }
}

/// minigl against the stored goldens: every case passes its class and its query lines
/// are identical.
#[test]
fn minigl_matches_the_goldens() {
    let cases = cases();
    let results = conformance::run_all(
        &cases,
        &Reference::Golden(Goldens::Dir(golden_dir())),
        default_jobs(),
        |_| {},
    );
    let failures: Vec<String> = results
        .iter()
        .filter(|r| !r.passed())
        .map(|r| {
            format!(
                "{} [{}]: {}",
                r.case.name,
                r.case.class,
                r.failure_summary()
            )
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases fail against the goldens:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// True when Mesa can be used; false (skip) when it cannot be loaded, unless CI=true.
fn mesa_available() -> bool {
    conformance::mesa_available_or_skip(Backend::OsMesa, Driver::Llvmpipe)
}

/// Live Mesa: EGL and OSMesa give the same image and query lines for every case, and
/// both equal the stored golden.
#[test]
fn goldens_are_current_and_egl_equals_osmesa() {
    if !mesa_available() {
        return;
    }
    let cases = cases();
    let dir = Goldens::Dir(golden_dir());
    let problems: Vec<String> = par_map(
        &cases,
        default_jobs(),
        |c| -> Vec<String> {
            let stream = match parse_case(c) {
                Ok(s) => s,
                Err(e) => return vec![e],
            };
            let render = |b: Backend| -> Result<conformance::Rendered, String> {
                render_mesa(&stream, b, Driver::Llvmpipe).map_err(|e: MesaError| e.to_string())
            };
            let (egl, osmesa) = match (render(Backend::Egl), render(Backend::OsMesa)) {
                (Ok(a), Ok(b)) => (a, b),
                (a, b) => {
                    return vec![format!(
                        "{}: Mesa failed: {:?} {:?}",
                        c.name,
                        a.err(),
                        b.err()
                    )]
                }
            };
            let mut p = Vec::new();
            if egl.image != osmesa.image {
                p.push(format!("{}: EGL and OSMesa images differ", c.name));
            }
            if egl.queries != osmesa.queries {
                p.push(format!("{}: EGL and OSMesa query lines differ", c.name));
            }
            match read_golden(&dir, &c.name) {
                Ok(g) if g == osmesa => {}
                Ok(_) => p.push(format!(
                    "{}: the golden is stale (run `minigl conformance --update-golden`)",
                    c.name
                )),
                Err(e) => p.push(e),
            }
            p
        },
        |_| {},
    )
    .into_iter()
    .flatten()
    .collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The comparison classes on constructed image pairs: each passes what it should and
/// fails what it should (the finer cases are unit tests in `compare.rs`).
mod classes {
    use image::{Rgba, RgbaImage};
    use minigl_conformance::compare::{compare, Class};

    const BG: [u8; 4] = [51, 51, 51, 255];

    /// A 40×40 image with a smooth horizontal ramp in a 20×20 square and a diagonal line.
    fn scene(shift_line: u32, ramp_offset: i16) -> RgbaImage {
        let mut img = RgbaImage::from_pixel(40, 40, Rgba(BG));
        for y in 5..25 {
            for x in 5..25 {
                let v = (100 + x as i16 * 4 + ramp_offset).clamp(0, 255) as u8;
                img.put_pixel(x, y, Rgba([v, 200 - v / 2, 30, 255]));
            }
        }
        for t in 0..30 {
            img.put_pixel(
                t + 5,
                (30 + t / 4 + shift_line).min(39),
                Rgba([255, 255, 0, 255]),
            );
        }
        img
    }

    #[test]
    fn identical_images_pass_every_class() {
        let a = scene(0, 0);
        for class in Class::ALL {
            assert!(compare(class, &a, &a.clone(), BG).passed(), "{class}");
        }
    }

    #[test]
    fn a_shading_difference_passes_shaded_only() {
        let a = scene(0, 0);
        let mut b = a.clone();
        // One pixel in 400 covered off by one: within SHADED.
        let p = b.get_pixel(10, 10).0;
        b.put_pixel(10, 10, Rgba([p[0] + 1, p[1], p[2], p[3]]));
        assert!(!compare(Class::Exact, &a, &b, BG).passed());
        assert!(compare(Class::Shaded, &a, &b, BG).passed());
        // A whole ramp off by 3 fails SHADED.
        let c = scene(0, 3);
        assert!(!compare(Class::Shaded, &a, &c, BG).passed());
    }

    #[test]
    fn a_line_moved_by_one_pixel_passes_loose_only() {
        let a = scene(0, 0);
        let b = scene(1, 0);
        assert!(!compare(Class::Exact, &a, &b, BG).passed());
        assert!(!compare(Class::Shaded, &a, &b, BG).passed());
        assert!(compare(Class::Loose, &a, &b, BG).passed());
        // Moved by two pixels it fails LOOSE too.
        let c = scene(2, 0);
        assert!(!compare(Class::Loose, &a, &c, BG).passed());
    }
}
