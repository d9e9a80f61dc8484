//! The lecture's OpenGL sample, ported line by line: `OnDraw` sets up the frame,
//! the projection, a green material and one directional light, then `DrawCube`
//! draws the six faces as `GL_POLYGON`s, each with one normal from `CalcNormal`.
//!
//! The functions are generic over [`Gl`], so the same code draws on minigl's
//! [`Context`](minigl::Context), is recorded by [`Recorder`](minigl::glt::Recorder)
//! or replays on Mesa. Its calls are exactly the streams `examples/lecture-cube-*.glt`
//! (also the corpus cases `conformance/cases/lecture/cube-*.glt`).
//!
//! `cargo run --release -p minigl --example lecture_cube -- [smooth|flat] [OUT.png]` renders the cube
//! with minigl, writes the PNG (default `out/lecture-cube-smooth.png`) and prints
//! the call stream.

use minigl::gl::*;
use minigl::Gl;

/// The lecture's `CalcNormal`: the cross product of `v[1] − v[0]` and
/// `v[2] − v[0]` (the face's first three vertices, counter-clockwise seen from
/// outside), reduced to unit length. GL has no such helper.
pub fn calc_normal(v: [[f32; 3]; 3], out: &mut [f32; 3]) {
    let a = [v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]];
    let b = [v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]];
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
    let length = (out[0] * out[0] + out[1] * out[1] + out[2] * out[2]).sqrt();
    // The cube's faces are never degenerate; the guard keeps NaN out of GL anyway.
    if length > 0.0 {
        out[0] /= length;
        out[1] /= length;
        out[2] /= length;
    }
}

/// One face of the cube: `glBegin(GL_POLYGON)`, its `CalcNormal` normal, four
/// vertices, `glEnd()`.
fn face<G: Gl>(gl: &mut G, v: [[f32; 3]; 4]) {
    let mut normal = [0.0f32; 3];
    calc_normal([v[0], v[1], v[2]], &mut normal);
    gl.begin(GL_POLYGON);
    gl.normal3f(normal[0], normal[1], normal[2]);
    gl.vertex3f(v[0][0], v[0][1], v[0][2]);
    gl.vertex3f(v[1][0], v[1][1], v[1][2]);
    gl.vertex3f(v[2][0], v[2][1], v[2][2]);
    gl.vertex3f(v[3][0], v[3][1], v[3][2]);
    gl.end();
}

/// The lecture's `DrawCube`: a unit cube 3 units in front of the eye, turned 20°
/// about x and 20° about y.
pub fn draw_cube<G: Gl>(gl: &mut G) {
    gl.translatef(0.0, 0.0, -3.0);
    gl.rotatef(20.0, 1.0, 0.0, 0.0);
    gl.rotatef(20.0, 0.0, 1.0, 0.0);
    // Front (z = +0.5).
    face(
        gl,
        [
            [-0.5, 0.5, 0.5],
            [-0.5, -0.5, 0.5],
            [0.5, -0.5, 0.5],
            [0.5, 0.5, 0.5],
        ],
    );
    // Back (z = −0.5).
    face(
        gl,
        [
            [0.5, 0.5, -0.5],
            [0.5, -0.5, -0.5],
            [-0.5, -0.5, -0.5],
            [-0.5, 0.5, -0.5],
        ],
    );
    // Left (x = −0.5).
    face(
        gl,
        [
            [-0.5, 0.5, -0.5],
            [-0.5, -0.5, -0.5],
            [-0.5, -0.5, 0.5],
            [-0.5, 0.5, 0.5],
        ],
    );
    // Right (x = +0.5).
    face(
        gl,
        [
            [0.5, 0.5, 0.5],
            [0.5, -0.5, 0.5],
            [0.5, -0.5, -0.5],
            [0.5, 0.5, -0.5],
        ],
    );
    // Top (y = +0.5).
    face(
        gl,
        [
            [-0.5, 0.5, -0.5],
            [-0.5, 0.5, 0.5],
            [0.5, 0.5, 0.5],
            [0.5, 0.5, -0.5],
        ],
    );
    // Bottom (y = −0.5).
    face(
        gl,
        [
            [-0.5, -0.5, 0.5],
            [-0.5, -0.5, -0.5],
            [0.5, -0.5, -0.5],
            [0.5, -0.5, 0.5],
        ],
    );
}

/// The lecture's `OnDraw`, with `shade_model` `GL_SMOOTH` or `GL_FLAT`.
pub fn on_draw<G: Gl>(gl: &mut G, shade_model: GLenum) {
    gl.shade_model(shade_model);
    gl.enable(GL_DEPTH_TEST);
    gl.clear_color(1.0, 1.0, 1.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 7.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, &[0.0, 0.7, 0.0, 1.0]);
    gl.materialfv(GL_FRONT, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialf(GL_FRONT, GL_SHININESS, 20.0);
    gl.lightfv(GL_LIGHT0, GL_AMBIENT, &[0.3, 0.3, 0.3, 1.0]);
    gl.lightfv(GL_LIGHT0, GL_DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
    gl.lightfv(GL_LIGHT0, GL_SPECULAR, &[0.0, 0.0, 0.0, 1.0]);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 1.0, 0.0]);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    draw_cube(gl);
    gl.flush();
}

/// The window size of the lecture's sample.
pub const SIZE: u32 = 256;

#[allow(dead_code)]
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let variant = args.first().map_or("smooth", String::as_str);
    let shade_model = match variant {
        "smooth" => GL_SMOOTH,
        "flat" => GL_FLAT,
        other => return Err(format!("unknown variant '{other}': expected smooth or flat").into()),
    };
    let out = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| format!("out/lecture-cube-{variant}.png"));
    let mut rec = minigl::glt::Recorder::new(minigl::Context::new(SIZE, SIZE)?);
    on_draw(&mut rec, shade_model);
    let (mut ctx, stream) = rec.finish(SIZE, SIZE);
    if let Some(parent) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(parent)?;
    }
    ctx.to_image().save(&out)?;
    print!("{}", minigl::glt::write(&stream));
    eprintln!("wrote {out}");
    Ok(())
}
