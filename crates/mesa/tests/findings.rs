//! Measurements of Mesa's rasterization rules that minigl has to reproduce, on both
//! drivers (EGL: llvmpipe and softpipe each get a display). Run with `--nocapture` to
//! see the measured values.

mod common;

use common::*;
use minigl::gl::*;
use minigl::Gl;
use minigl_mesa::{Backend, Driver, MesaContext};

const DRIVERS: [Driver; 2] = [Driver::Llvmpipe, Driver::Softpipe];
const SIZE: u32 = 8;

fn ctx(driver: Driver) -> Option<MesaContext> {
    context(opts(Backend::Egl, driver, SIZE, SIZE))
}

#[test]
fn subpixel_bits() {
    for (driver, expected) in DRIVERS.into_iter().zip([8, 4]) {
        let Some(mut gl) = ctx(driver) else {
            return;
        };
        let mut bits = [0];
        gl.get_integerv(GL_SUBPIXEL_BITS, &mut bits);
        println!("{}: GL_SUBPIXEL_BITS = {}", driver.name(), bits[0]);
        assert_eq!(bits[0], expected, "{}", driver.name());
    }
}

#[test]
fn fill_rule_on_edges_through_pixel_centres() {
    let cases = [
        (Backend::Egl, Driver::Llvmpipe),
        (Backend::OsMesa, Driver::Llvmpipe),
        (Backend::Egl, Driver::Softpipe),
    ];
    for (backend, driver) in cases {
        let Some(mut gl) = context(opts(backend, driver, SIZE, SIZE)) else {
            return;
        };
        for reverse in [false, true] {
            let winding = if reverse { "CW" } else { "CCW" };
            let (vertical, horizontal) = shared_edge_owners(&mut gl, reverse);
            println!(
                "{} {backend:?} {winding}: column 4 (edge x=4.5) goes to the {} triangle; \
                 row 4 (edge y=4.5) goes to the {} triangle",
                driver.name(),
                vertical.name("left", "right"),
                horizontal.name("lower", "upper"),
            );
            // Exactly one triangle owns a shared edge (GL's point-sampling rule) ...
            assert!(vertical.is_one(), "{driver:?} {winding}: {vertical:?}");
            assert!(horizontal.is_one(), "{driver:?} {winding}: {horizontal:?}");
            // ... llvmpipe gives it to the right and upper triangle, softpipe to the
            // left and lower one, whatever the winding.
            let expected = if driver == Driver::Llvmpipe {
                Owner::B
            } else {
                Owner::A
            };
            assert_eq!(
                vertical, expected,
                "{driver:?} {backend:?} {winding}: vertical edge"
            );
            assert_eq!(
                horizontal, expected,
                "{driver:?} {backend:?} {winding}: horizontal edge"
            );
        }
    }
}

#[test]
fn depth_rounding() {
    // glOrtho(.., -1, 1) maps object z to window depth (1 - z) / 2.
    let cases: [(f32, f64); 4] = [
        (0.0, 0.5),
        (0.5, 0.25),
        (-0.5, 0.75),
        (1.0 / 3.0, 1.0 / 3.0),
    ];
    for driver in DRIVERS {
        let Some(mut gl) = ctx(driver) else {
            return;
        };
        for (z, depth) in cases {
            gl.clear_depth(1.0);
            gl.clear(GL_DEPTH_BUFFER_BIT);
            window_coordinates(&mut gl, SIZE, SIZE);
            gl.enable(GL_DEPTH_TEST);
            gl.depth_func(GL_ALWAYS);
            gl.begin(GL_QUADS);
            gl.vertex3f(0.0, 0.0, z);
            gl.vertex3f(8.0, 0.0, z);
            gl.vertex3f(8.0, 8.0, z);
            gl.vertex3f(0.0, 8.0, z);
            gl.end();
            let stored = gl.read_depth();
            assert!(
                stored.iter().all(|&v| v == stored[0]),
                "{driver:?}: flat depth"
            );
            let v = stored[0];
            let exact = depth * f64::from(0xFF_FFFFu32);
            // The same in single precision, as the pipeline computes it: the viewport
            // transform 0.5 * z_ndc + 0.5, then the scale to 24 bits.
            let single = ((-z) * 0.5 + 0.5) * 16_777_215.0f32;
            let rules: Vec<&str> = [
                ("nearest-even", single.round_ties_even()),
                ("nearest-half-up", single.round()),
                ("truncate", single.floor()),
            ]
            .into_iter()
            .filter(|&(_, r)| r == v as f32)
            .map(|(name, _)| name)
            .collect();
            let rule = if rules.is_empty() {
                "other".to_string()
            } else {
                rules.join(" = ")
            };
            println!(
                "{}: window z {depth:.6} -> {v:#08x} (exact {exact:.3}, f32 {single:.3}): {rule}",
                driver.name()
            );
            assert!(
                (f64::from(v) - exact).abs() <= 1.0,
                "{driver:?}: {v:#x} vs {exact}"
            );
            // llvmpipe rounds the single-precision product to nearest, ties to even;
            // softpipe truncates it.
            let expected = if driver == Driver::Llvmpipe {
                single.round_ties_even()
            } else {
                single.floor()
            };
            assert_eq!(v as f32, expected, "{}: window z {depth}", driver.name());
            if depth == 0.5 {
                let expected = if driver == Driver::Llvmpipe {
                    0x80_0000
                } else {
                    0x7F_FFFF
                };
                assert_eq!(v, expected, "{}: z = 0.5", driver.name());
            }
        }
        // glClearDepth goes through another conversion.
        gl.clear_depth(0.5);
        gl.clear(GL_DEPTH_BUFFER_BIT);
        let cleared = gl.read_depth()[0];
        println!("{}: glClearDepth(0.5) stores {cleared:#08x}", driver.name());
        assert!(cleared == 0x80_0000 || cleared == 0x7F_FFFF, "{cleared:#x}");
        gl.disable(GL_DEPTH_TEST);
        assert_eq!(gl.get_error(), GL_NO_ERROR);
    }
}

/// A candidate rule for the stored depth of object z.
type DepthModel = fn(f32) -> f64;

/// `z_window * 0xFFFFFF` in single precision for object z under
/// `glOrtho(.., -1, 1)` and the default depth range: z_ndc = -z, z_window =
/// 0.5 * z_ndc + 0.5.
fn window_z24(z: f32) -> f32 {
    ((-z) * 0.5 + 0.5) * 16_777_215.0
}

/// Pseudo-random object z values in (-1, 1), reproducible.
fn z_values(n: usize) -> Vec<f32> {
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) as f32
        })
        .collect()
}

#[test]
fn depth_conversion_model() {
    let n = 32u32;
    let zs = z_values((n * n) as usize);
    for driver in DRIVERS {
        let Some(mut gl) = context(opts(Backend::Egl, driver, n, n)) else {
            return;
        };
        gl.clear_depth(1.0);
        gl.clear(GL_DEPTH_BUFFER_BIT);
        window_coordinates(&mut gl, n, n);
        gl.enable(GL_DEPTH_TEST);
        gl.depth_func(GL_ALWAYS);
        gl.begin(GL_POINTS);
        for (i, &z) in zs.iter().enumerate() {
            let (x, y) = ((i as u32 % n) as f32 + 0.5, (i as u32 / n) as f32 + 0.5);
            gl.vertex3f(x, y, z);
        }
        gl.end();
        let stored = gl.read_depth();
        let models: [(&str, DepthModel); 4] = [
            ("f32 nearest-even", |z| {
                f64::from(window_z24(z)).round_ties_even()
            }),
            ("f32 truncate", |z| f64::from(window_z24(z)).floor()),
            ("f64 nearest", |z| {
                ((1.0 - f64::from(z)) / 2.0 * 16_777_215.0).round()
            }),
            ("f64 truncate", |z| {
                ((1.0 - f64::from(z)) / 2.0 * 16_777_215.0).floor()
            }),
        ];
        let mut hits = Vec::new();
        for (name, model) in models {
            let n = zs
                .iter()
                .zip(&stored)
                .filter(|(&z, &v)| model(z) == f64::from(v))
                .count();
            println!(
                "{}: stored depth = {name} of z_window * 0xFFFFFF: {n}/{}",
                driver.name(),
                zs.len()
            );
            hits.push(n);
        }
        // llvmpipe: the single-precision product rounded to nearest, ties to even;
        // softpipe: the same product truncated.
        let model = if driver == Driver::Llvmpipe { 0 } else { 1 };
        assert_eq!(
            hits[model],
            zs.len(),
            "{}: {}",
            driver.name(),
            models[model].0
        );
    }
}
