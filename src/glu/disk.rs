//! `gluDisk` and `gluPartialDisk`: libGLU 9.0.2's disks in the z = 0 plane, call
//! for call. A disk is the partial disk from 0° to 360°. Angles are measured
//! clockwise from +y (libGLU puts the sine on x and the cosine on y); the normal,
//! when the quadric has normals, is one `glNormal3f(0, 0, ±1)` before everything.

use super::quadric::{DrawStyle, GluError, Normals, Quadric};
use super::{sin_cos, CACHE_SIZE, PI};
use crate::gl::*;
use crate::Gl;

/// `gluDisk(quad, inner, outer, slices, loops)`: `gluPartialDisk` from 0° sweeping 360°.
pub fn disk<G: Gl + ?Sized>(
    gl: &mut G,
    quad: &Quadric,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
) -> Result<(), GluError> {
    partial_disk(gl, quad, inner, outer, slices, loops, 0.0, 360.0)
}

/// `gluPartialDisk(quad, inner, outer, slices, loops, start, sweep)`: slices above
/// 239 are clamped to 239; fewer than 2 slices, no loops, `outer <= 0`, `inner < 0`
/// or `inner > outer` is `GLU_INVALID_VALUE` and draws nothing. A sweep beyond
/// ±360° becomes 360° (libGLU turns a sweep below -360° into +360° too); a negative
/// sweep runs from `start + sweep` forward.
#[allow(clippy::too_many_arguments)]
pub fn partial_disk<G: Gl + ?Sized>(
    gl: &mut G,
    quad: &Quadric,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) -> Result<(), GluError> {
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
        return Err(GluError::InvalidValue);
    }
    let (mut start, mut sweep) = (start, sweep);
    // Two comparisons, not a range test: a NaN sweep stays NaN, as in libGLU.
    #[allow(clippy::manual_range_contains)]
    if sweep < -360.0 || sweep > 360.0 {
        sweep = 360.0;
    }
    if sweep < 0.0 {
        start += sweep;
        sweep = -sweep;
    }
    let full = sweep == 360.0;
    let slices = slices as usize;
    // Straight edges along the radius: one per slice boundary, one more when open.
    let spokes = if full { slices } else { slices + 1 };
    let d = Disk {
        outer,
        delta_radius: (outer - inner) as f32,
        loops,
        texture: quad.texture,
        sin_cos: angles(start, sweep, slices, full),
    };
    let (sin, cos) = (&d.sin_cos.0, &d.sin_cos.1);

    match quad.normals {
        Normals::Flat | Normals::Smooth => {
            let z = if quad.outside() { 1.0 } else { -1.0 };
            gl.normal3f(0.0, 0.0, z);
        }
        Normals::None => {}
    }

    match quad.draw_style {
        DrawStyle::Fill => {
            let finish = if inner == 0.0 {
                // The innermost loop is a fan around the centre.
                gl.begin(GL_TRIANGLE_FAN);
                if d.texture {
                    gl.tex_coord2f(0.5, 0.5);
                }
                gl.vertex3f(0.0, 0.0, 0.0);
                let r = d.radius(loops - 1);
                let tex_r = d.tex_radius(r);
                if quad.outside() {
                    for i in (0..=slices).rev() {
                        d.vertex(gl, r, tex_r, i);
                    }
                } else {
                    for i in 0..=slices {
                        d.vertex(gl, r, tex_r, i);
                    }
                }
                gl.end();
                loops - 1
            } else {
                loops
            };
            for j in 0..finish {
                let (r_low, r_high) = (d.radius(j), d.radius(j + 1));
                let (t_low, t_high) = (d.tex_radius(r_low), d.tex_radius(r_high));
                gl.begin(GL_QUAD_STRIP);
                for i in 0..=slices {
                    if quad.outside() {
                        d.vertex(gl, r_low, t_low, i);
                        d.vertex(gl, r_high, t_high, i);
                    } else {
                        d.vertex(gl, r_high, t_high, i);
                        d.vertex(gl, r_low, t_low, i);
                    }
                }
                gl.end();
            }
        }
        DrawStyle::Point => {
            gl.begin(GL_POINTS);
            for i in 0..spokes {
                for j in 0..=loops {
                    let r = d.radius(j);
                    d.vertex(gl, r, d.tex_radius(r), i);
                }
            }
            gl.end();
        }
        DrawStyle::Line => {
            if inner == outer {
                // A single circle at the (double) inner radius.
                gl.begin(GL_LINE_STRIP);
                for i in 0..=slices {
                    if d.texture {
                        gl.tex_coord2f(
                            (f64::from(sin[i] / 2.0) + 0.5) as f32,
                            (f64::from(cos[i] / 2.0) + 0.5) as f32,
                        );
                    }
                    gl.vertex3f(
                        (inner * f64::from(sin[i])) as f32,
                        (inner * f64::from(cos[i])) as f32,
                        0.0,
                    );
                }
                gl.end();
                return Ok(());
            }
            for j in 0..=loops {
                d.circle(gl, j, slices);
            }
            for i in 0..spokes {
                d.spoke(gl, i);
            }
        }
        DrawStyle::Silhouette => {
            if sweep < 360.0 {
                d.spoke(gl, 0);
                d.spoke(gl, slices);
            }
            d.circle(gl, 0, slices);
            if inner != outer {
                d.circle(gl, loops, slices);
            }
        }
    }
    Ok(())
}

/// `angleOffset + ((PI * sweepAngle) / 180.0) * i / slices` for i in 0..=slices, as
/// float angles, then their sines and cosines; a full circle ends where it began.
fn angles(
    start: f64,
    sweep: f64,
    slices: usize,
    full: bool,
) -> ([f32; CACHE_SIZE], [f32; CACHE_SIZE]) {
    let mut sin = [0.0f32; CACHE_SIZE];
    let mut cos = [0.0f32; CACHE_SIZE];
    let offset = (start / 180.0 * PI) as f32;
    for i in 0..=slices {
        let angle = (f64::from(offset) + PI * sweep / 180.0 * i as f64 / slices as f64) as f32;
        let (s, c) = sin_cos(angle);
        sin[i] = s as f32;
        cos[i] = c as f32;
    }
    if full {
        sin[slices] = sin[0];
        cos[slices] = cos[0];
    }
    (sin, cos)
}

struct Disk {
    outer: f64,
    delta_radius: f32,
    loops: i32,
    texture: bool,
    sin_cos: ([f32; CACHE_SIZE], [f32; CACHE_SIZE]),
}

impl Disk {
    /// `outerRadius - deltaRadius * ((float) j / loops)`: loop `j` counted inwards.
    fn radius(&self, j: i32) -> f32 {
        (self.outer - f64::from(self.delta_radius * (j as f32 / self.loops as f32))) as f32
    }

    /// `radius / outerRadius / 2`: the texture radius of a loop.
    fn tex_radius(&self, r: f32) -> f32 {
        (f64::from(r) / self.outer / 2.0) as f32
    }

    /// The vertex at radius `r` on slice boundary `i`, with its texture coordinate.
    fn vertex<G: Gl + ?Sized>(&self, gl: &mut G, r: f32, tex_r: f32, i: usize) {
        let (s, c) = (self.sin_cos.0[i], self.sin_cos.1[i]);
        if self.texture {
            gl.tex_coord2f(
                (f64::from(tex_r * s) + 0.5) as f32,
                (f64::from(tex_r * c) + 0.5) as f32,
            );
        }
        gl.vertex3f(r * s, r * c, 0.0);
    }

    /// Loop `j` as a line strip around the slices.
    fn circle<G: Gl + ?Sized>(&self, gl: &mut G, j: i32, slices: usize) {
        let r = self.radius(j);
        let tex_r = self.tex_radius(r);
        gl.begin(GL_LINE_STRIP);
        for i in 0..=slices {
            self.vertex(gl, r, tex_r, i);
        }
        gl.end();
    }

    /// The straight line along slice boundary `i`, outer loop to inner.
    fn spoke<G: Gl + ?Sized>(&self, gl: &mut G, i: usize) {
        gl.begin(GL_LINE_STRIP);
        for j in 0..=self.loops {
            let r = self.radius(j);
            self.vertex(gl, r, self.tex_radius(r), i);
        }
        gl.end();
    }
}
