//! Helpers shared by the Mesa probes.
#![allow(dead_code)]

use minigl::gl::*;
use minigl::Gl;
use minigl_mesa::{Backend, Driver, MesaContext, MesaError, MesaOptions};

/// Creates a context, or `None` (with a printed reason) when Mesa is not installed.
/// On CI (`CI=true`) a missing Mesa is a failure; any other error always is.
pub fn context(options: MesaOptions) -> Option<MesaContext> {
    match MesaContext::new(options) {
        Ok(ctx) => Some(ctx),
        Err(e) => skip_or_fail(options, e),
    }
}

/// The policy of [`context`] for an error already in hand.
pub fn skip_or_fail(options: MesaOptions, e: MesaError) -> Option<MesaContext> {
    if e.is_unavailable() {
        if std::env::var("CI").as_deref() == Ok("true") {
            panic!("CI=true and Mesa cannot be loaded ({options:?}): {e}");
        }
        eprintln!("skipping: Mesa cannot be loaded: {e}");
        None
    } else {
        panic!("creating a Mesa context {options:?} failed: {e}");
    }
}

/// Options for `backend`/`driver` at `w` × `h`.
pub fn opts(backend: Backend, driver: Driver, w: u32, h: u32) -> MesaOptions {
    MesaOptions::new(backend, driver, w, h)
}

/// The RGBA of pixel (x, y), y counted from the bottom (glReadPixels order).
pub fn pixel(rgba: &[u8], width: u32, x: u32, y: u32) -> [u8; 4] {
    let i = ((y * width + x) * 4) as usize;
    [rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]]
}

/// Window coordinates: one unit per pixel, origin at the lower-left corner, pixel
/// centres at (x + 0.5, y + 0.5).
pub fn window_coordinates<G: Gl>(gl: &mut G, w: u32, h: u32) {
    gl.viewport(0, 0, w as i32, h as i32);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, f64::from(w), 0.0, f64::from(h), -1.0, 1.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
}

/// A small lit scene: a smooth-shaded, specular, depth-tested sphere (latitude /
/// longitude quads as triangle strips) in perspective, with one positional light.
pub fn lit_scene<G: Gl>(gl: &mut G, w: u32, h: u32) {
    gl.viewport(0, 0, w as i32, h as i32);
    gl.clear_color(0.1, 0.1, 0.15, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.enable(GL_DEPTH_TEST);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.shade_model(GL_SMOOTH);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.glu_perspective(45.0, f64::from(w) / f64::from(h), 0.5, 20.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[2.0, 3.0, 4.0, 1.0]);
    gl.lightfv(GL_LIGHT0, GL_DIFFUSE, &[1.0, 0.9, 0.8, 1.0]);
    gl.lightfv(GL_LIGHT0, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, &[0.2, 0.5, 0.8, 1.0]);
    gl.materialfv(GL_FRONT, GL_SPECULAR, &[0.8, 0.8, 0.8, 1.0]);
    gl.materialf(GL_FRONT, GL_SHININESS, 32.0);
    let (stacks, slices) = (12, 16);
    for i in 0..stacks {
        let lat0 = std::f32::consts::PI * (i as f32 / stacks as f32 - 0.5);
        let lat1 = std::f32::consts::PI * ((i + 1) as f32 / stacks as f32 - 0.5);
        gl.begin(GL_TRIANGLE_STRIP);
        for j in 0..=slices {
            let lon = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
            for lat in [lat1, lat0] {
                let n = [lat.cos() * lon.cos(), lat.sin(), lat.cos() * lon.sin()];
                gl.normal3fv(&n);
                gl.vertex3f(n[0], n[1], n[2]);
            }
        }
        gl.end();
    }
    // A flat red floor quad behind, unlit, to mix in a second code path.
    gl.disable(GL_LIGHTING);
    gl.color3f(0.8, 0.2, 0.2);
    gl.begin(GL_QUADS);
    gl.vertex3f(-3.0, -1.2, -3.0);
    gl.vertex3f(-3.0, -1.2, 2.0);
    gl.vertex3f(3.0, -1.2, 2.0);
    gl.vertex3f(3.0, -1.2, -3.0);
    gl.end();
}

/// Number of distinct RGBA values in an image.
pub fn distinct_colours(rgba: &[u8]) -> usize {
    let mut v: Vec<[u8; 4]> = rgba
        .chunks_exact(4)
        .map(|p| [p[0], p[1], p[2], p[3]])
        .collect();
    v.sort_unstable();
    v.dedup();
    v.len()
}

/// Threads of this process whose name starts with `llvmpipe-` (llvmpipe's rasterizer
/// threads), from /proc/self/task.
pub fn llvmpipe_threads() -> usize {
    let Ok(tasks) = std::fs::read_dir("/proc/self/task") else {
        return 0;
    };
    tasks
        .filter_map(Result::ok)
        .filter(|t| {
            std::fs::read_to_string(t.path().join("comm"))
                .map(|c| c.starts_with("llvmpipe-"))
                .unwrap_or(false)
        })
        .count()
}

pub const RED: [u8; 4] = [255, 0, 0, 255];
pub const GREEN: [u8; 4] = [0, 255, 0, 255];
pub const BLACK: [u8; 4] = [0, 0, 0, 255];
/// Size of the fill-rule framebuffer.
pub const EDGE_SIZE: u32 = 8;

/// Who draws the pixels whose centres lie on the edge shared by triangles `a` and `b`.
#[derive(Debug, PartialEq, Eq)]
pub enum Owner {
    /// The first triangle, always.
    A,
    /// The second triangle, always.
    B,
    /// Both draw the pixels (the later one shows).
    Both,
    /// Neither draws them (a crack).
    Neither,
    /// Not the same for every pixel of the edge.
    Mixed,
}

impl Owner {
    /// True when exactly one triangle owns the edge.
    pub fn is_one(&self) -> bool {
        matches!(self, Owner::A | Owner::B)
    }

    /// `a` or `b` for a single owner, else the variant's name.
    pub fn name(&self, a: &'static str, b: &'static str) -> &'static str {
        match self {
            Owner::A => a,
            Owner::B => b,
            Owner::Both => "both",
            Owner::Neither => "neither",
            Owner::Mixed => "mixed",
        }
    }
}

fn draw_triangle(gl: &mut MesaContext, tri: &[[f32; 2]; 3], colour: [u8; 4], reverse: bool) {
    gl.color4ubv(&colour);
    gl.begin(GL_TRIANGLES);
    let order: [usize; 3] = if reverse { [2, 1, 0] } else { [0, 1, 2] };
    for i in order {
        gl.vertex2fv(&tri[i]);
    }
    gl.end();
}

/// Draws `a` (red) and `b` (green) in both orders and classifies the pixels selected by
/// `on_edge` (their centres lie on the shared edge); every other pixel of the 8 × 8
/// window must be covered by exactly one of the two.
pub fn owner(
    gl: &mut MesaContext,
    a: &[[f32; 2]; 3],
    b: &[[f32; 2]; 3],
    reverse: bool,
    on_edge: impl Fn(u32, u32) -> bool,
) -> Owner {
    for cap in [
        GL_LIGHTING,
        GL_DEPTH_TEST,
        GL_CULL_FACE,
        GL_BLEND,
        GL_SCISSOR_TEST,
    ] {
        gl.disable(cap);
    }
    gl.polygon_mode(GL_FRONT_AND_BACK, GL_FILL);
    let width = gl.width();
    let mut images = Vec::new();
    for first_a in [true, false] {
        gl.clear_color(0.0, 0.0, 0.0, 1.0);
        gl.clear(GL_COLOR_BUFFER_BIT);
        window_coordinates(gl, EDGE_SIZE, EDGE_SIZE);
        if first_a {
            draw_triangle(gl, a, RED, reverse);
            draw_triangle(gl, b, GREEN, reverse);
        } else {
            draw_triangle(gl, b, GREEN, reverse);
            draw_triangle(gl, a, RED, reverse);
        }
        images.push(gl.read_color());
    }
    let mut owners = Vec::new();
    for y in 0..EDGE_SIZE {
        for x in 0..EDGE_SIZE {
            let (p1, p2) = (
                pixel(&images[0], width, x, y),
                pixel(&images[1], width, x, y),
            );
            let o = match (p1, p2) {
                (RED, RED) => Owner::A,
                (GREEN, GREEN) => Owner::B,
                (GREEN, RED) => Owner::Both,
                (BLACK, BLACK) => Owner::Neither,
                _ => Owner::Mixed,
            };
            if on_edge(x, y) {
                owners.push(o);
            } else {
                assert!(
                    o == Owner::A || o == Owner::B,
                    "pixel ({x},{y}) off the edge: {o:?}"
                );
            }
        }
    }
    let first = owners.remove(0);
    if owners.iter().all(|o| *o == first) {
        first
    } else {
        Owner::Mixed
    }
}

/// Owners of the vertical edge x = 4.5 (left triangle A, right B) and of the
/// horizontal edge y = 4.5 (lower A, upper B) in an 8 × 8 window whose pixel centres
/// at (i + 0.5, j + 0.5) lie on those edges (column 4, row 4). Triangles are CCW, or
/// CW with `reverse`.
pub fn shared_edge_owners(gl: &mut MesaContext, reverse: bool) -> (Owner, Owner) {
    let left = [[4.5, -8.0], [4.5, 16.0], [-20.0, 4.0]];
    let right = [[4.5, -8.0], [28.0, 4.0], [4.5, 16.0]];
    let below = [[-8.0, 4.5], [4.0, -20.0], [16.0, 4.5]];
    let above = [[-8.0, 4.5], [16.0, 4.5], [4.0, 28.0]];
    (
        owner(gl, &left, &right, reverse, |x, _| x == 4),
        owner(gl, &below, &above, reverse, |_, y| y == 4),
    )
}
