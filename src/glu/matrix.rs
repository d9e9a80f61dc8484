//! GLU's matrix helpers (`gluPerspective`, `gluLookAt`, `gluOrtho2D`,
//! `gluPickMatrix`), issued as the GL calls that libGLU 9.0.2 makes, with its
//! arithmetic and precision, so that minigl and Mesa receive identical matrices.

use crate::Gl;

/// `gluPerspective`: builds the matrix in double precision and multiplies it
/// onto the current matrix with `glMultMatrixd`. Does nothing for a zero depth
/// range, zero `sin(fovy/2)` or zero aspect, as libGLU does.
pub fn perspective<G: Gl + ?Sized>(gl: &mut G, fovy: f64, aspect: f64, near: f64, far: f64) {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = far - near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return;
    }
    let cotangent = radians.cos() / sine;
    let mut m = [0.0f64; 16];
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(far + near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * near * far / delta_z;
    gl.mult_matrixd(&m);
}

fn normalize(v: &mut [f32; 3]) {
    let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if r == 0.0 {
        return;
    }
    for c in v.iter_mut() {
        *c /= r;
    }
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `gluLookAt`: libGLU computes the basis in single precision, multiplies it with
/// `glMultMatrixf`, then translates by the negated eye with `glTranslated`.
#[allow(clippy::too_many_arguments)]
pub fn look_at<G: Gl + ?Sized>(
    gl: &mut G,
    eye_x: f64,
    eye_y: f64,
    eye_z: f64,
    center_x: f64,
    center_y: f64,
    center_z: f64,
    up_x: f64,
    up_y: f64,
    up_z: f64,
) {
    let mut forward = [
        (center_x - eye_x) as f32,
        (center_y - eye_y) as f32,
        (center_z - eye_z) as f32,
    ];
    let up = [up_x as f32, up_y as f32, up_z as f32];
    normalize(&mut forward);
    let mut side = cross(forward, up);
    normalize(&mut side);
    let up = cross(side, forward);
    let mut m = [0.0f32; 16];
    m[0] = side[0];
    m[4] = side[1];
    m[8] = side[2];
    m[1] = up[0];
    m[5] = up[1];
    m[9] = up[2];
    m[2] = -forward[0];
    m[6] = -forward[1];
    m[10] = -forward[2];
    m[15] = 1.0;
    gl.mult_matrixf(&m);
    gl.translated(-eye_x, -eye_y, -eye_z);
}

/// `gluOrtho2D`: `glOrtho(left, right, bottom, top, -1, 1)`.
pub fn ortho2d<G: Gl + ?Sized>(gl: &mut G, left: f64, right: f64, bottom: f64, top: f64) {
    gl.ortho(left, right, bottom, top, -1.0, 1.0);
}

/// `gluPickMatrix`: maps the `width` × `height` pick region centred on window
/// position (`x`, `y`) of `viewport` onto the whole viewport, with `glTranslatef`
/// then `glScalef` (arguments computed in double, passed as floats). Does nothing
/// for a region of zero or negative size, as libGLU does.
pub fn pick_matrix<G: Gl + ?Sized>(
    gl: &mut G,
    x: f64,
    y: f64,
    width: f64,
    height: f64,
    viewport: &[i32; 4],
) {
    if width <= 0.0 || height <= 0.0 {
        return;
    }
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    gl.translatef(
        ((vw - 2.0 * (x - vx)) / width) as f32,
        ((vh - 2.0 * (y - vy)) / height) as f32,
        0.0,
    );
    gl.scalef((vw / width) as f32, (vh / height) as f32, 1.0);
}
