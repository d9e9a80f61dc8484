//! `gluCylinder`: libGLU 9.0.2's cylinder (or cone, or frustum), call for call.
//!
//! The side runs from z = 0 (radius `base`) to z = `height` (radius `top`), cut into
//! `slices` around the z axis and `stacks` along it. Angles and their sines and
//! cosines are computed as in [`sphere`](super::sphere); heights and radii of each
//! stack mix double and single precision exactly as libGLU's C expressions do.
//! Flat normals drawn as points or silhouettes read a table libGLU leaves
//! uninitialized; minigl's reads zero (see the sphere's notes).

use super::quadric::{DrawStyle, GluError, Normals, Quadric};
use super::{sin_cos, CACHE_SIZE, PI};
use crate::gl::*;
use crate::Gl;

/// `gluCylinder(quad, base, top, height, slices, stacks)`: slices above 239 are
/// clamped to 239; fewer than 2 slices, no stacks, a negative radius or height,
/// or a zero-length side (`base == top` and `height == 0`) is `GLU_INVALID_VALUE`
/// and draws nothing.
pub fn cylinder<G: Gl + ?Sized>(
    gl: &mut G,
    quad: &Quadric,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) -> Result<(), GluError> {
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
        return Err(GluError::InvalidValue);
    }
    // The side's slope, for the normals: float products, a double sum.
    let delta_radius = (base - top) as f32;
    let length = (f64::from(delta_radius * delta_radius) + height * height).sqrt() as f32;
    if length == 0.0 {
        return Err(GluError::InvalidValue);
    }
    let c = Side {
        base,
        height,
        delta_radius,
        z_normal: delta_radius / length,
        stacks,
        tables: Tables::new(quad, height, length, slices as usize),
    };
    let t = &c.tables;
    let slices = t.slices;
    match quad.draw_style {
        DrawStyle::Fill => {
            for j in 0..stacks {
                let (z_low, z_high) = (c.z(j), c.z(j + 1));
                let (r_low, r_high) = (c.radius(j), c.radius(j + 1));
                gl.begin(GL_QUAD_STRIP);
                for i in 0..=slices {
                    c.side_normal(gl, quad, i);
                    let s = 1.0 - i as f32 / slices as f32;
                    let low = [r_low * t.sin[i], r_low * t.cos[i], z_low];
                    let high = [r_high * t.sin[i], r_high * t.cos[i], z_high];
                    let (first, tf, second, ts) = if quad.outside() {
                        (low, j, high, j + 1)
                    } else {
                        (high, j + 1, low, j)
                    };
                    if quad.texture {
                        gl.tex_coord2f(s, tf as f32 / stacks as f32);
                    }
                    gl.vertex3f(first[0], first[1], first[2]);
                    if quad.texture {
                        gl.tex_coord2f(s, ts as f32 / stacks as f32);
                    }
                    gl.vertex3f(second[0], second[1], second[2]);
                }
                gl.end();
            }
        }
        DrawStyle::Point => {
            gl.begin(GL_POINTS);
            for i in 0..slices {
                if quad.normals != Normals::None {
                    gl.normal3f(t.sin2[i], t.cos2[i], c.z_normal);
                }
                for j in 0..=stacks {
                    c.lengthwise_vertex(gl, quad, i, j);
                }
            }
            gl.end();
        }
        DrawStyle::Line | DrawStyle::Silhouette => {
            if quad.draw_style == DrawStyle::Line {
                for j in 1..stacks {
                    c.ring(gl, quad, j);
                }
            }
            // The two end circles, then the lines along the side.
            c.ring(gl, quad, 0);
            c.ring(gl, quad, stacks);
            for i in 0..slices {
                if quad.normals != Normals::None {
                    gl.normal3f(t.sin2[i], t.cos2[i], 0.0);
                }
                gl.begin(GL_LINE_STRIP);
                for j in 0..=stacks {
                    c.lengthwise_vertex(gl, quad, i, j);
                }
                gl.end();
            }
        }
    }
    Ok(())
}

/// The cylinder's dimensions and tables.
struct Side {
    base: f64,
    height: f64,
    delta_radius: f32,
    z_normal: f32,
    stacks: i32,
    tables: Tables,
}

impl Side {
    /// `j * height / stacks`: the height of stack boundary `j`.
    fn z(&self, j: i32) -> f32 {
        (f64::from(j) * self.height / f64::from(self.stacks)) as f32
    }

    /// `baseRadius - deltaRadius * ((float) j / stacks)`.
    fn radius(&self, j: i32) -> f32 {
        (self.base - f64::from(self.delta_radius * (j as f32 / self.stacks as f32))) as f32
    }

    /// The normal of slice boundary `i` on the side: flat or smooth.
    fn side_normal<G: Gl + ?Sized>(&self, gl: &mut G, quad: &Quadric, i: usize) {
        let t = &self.tables;
        match quad.normals {
            Normals::Flat => gl.normal3f(t.sin3[i], t.cos3[i], self.z_normal),
            Normals::Smooth => gl.normal3f(t.sin2[i], t.cos2[i], self.z_normal),
            Normals::None => {}
        }
    }

    /// The circle at stack boundary `j`, one line strip.
    fn ring<G: Gl + ?Sized>(&self, gl: &mut G, quad: &Quadric, j: i32) {
        let t = &self.tables;
        let (z, r) = (self.z(j), self.radius(j));
        gl.begin(GL_LINE_STRIP);
        for i in 0..=t.slices {
            self.side_normal(gl, quad, i);
            if quad.texture {
                gl.tex_coord2f(
                    1.0 - i as f32 / t.slices as f32,
                    j as f32 / self.stacks as f32,
                );
            }
            gl.vertex3f(r * t.sin[i], r * t.cos[i], z);
        }
        gl.end();
    }

    /// Vertex `j` of the line along slice boundary `i`.
    fn lengthwise_vertex<G: Gl + ?Sized>(&self, gl: &mut G, quad: &Quadric, i: usize, j: i32) {
        let t = &self.tables;
        let (z, r) = (self.z(j), self.radius(j));
        if quad.texture {
            gl.tex_coord2f(
                1.0 - i as f32 / t.slices as f32,
                j as f32 / self.stacks as f32,
            );
        }
        gl.vertex3f(r * t.sin[i], r * t.cos[i], z);
    }
}

/// libGLU's caches: positions, smooth normals (`2`), flat normals (`3`).
struct Tables {
    slices: usize,
    sin: [f32; CACHE_SIZE],
    cos: [f32; CACHE_SIZE],
    sin2: [f32; CACHE_SIZE],
    cos2: [f32; CACHE_SIZE],
    sin3: [f32; CACHE_SIZE],
    cos3: [f32; CACHE_SIZE],
}

impl Tables {
    fn new(quad: &Quadric, height: f64, length: f32, slices: usize) -> Tables {
        let z = [0.0f32; CACHE_SIZE];
        let mut t = Tables {
            slices,
            sin: z,
            cos: z,
            sin2: z,
            cos2: z,
            sin3: z,
            cos3: z,
        };
        let flat = quad.normals == Normals::Flat;
        let need2 = quad.normals == Normals::Smooth || (flat && quad.draw_style == DrawStyle::Line);
        let need3 = flat && quad.draw_style != DrawStyle::Point;
        let xy_ratio = (height / f64::from(length)) as f32;
        // `-xyNormalRatio * SIN(angle)` inside: the ratio negated, then multiplied.
        let ratio = f64::from(if quad.outside() { xy_ratio } else { -xy_ratio });
        let sl = slices as f64;
        for i in 0..slices {
            let angle = (2.0 * PI * i as f64 / sl) as f32;
            let (s, c) = sin_cos(angle);
            if need2 {
                t.sin2[i] = (ratio * s) as f32;
                t.cos2[i] = (ratio * c) as f32;
            }
            t.sin[i] = s as f32;
            t.cos[i] = c as f32;
        }
        if need3 {
            for i in 0..slices {
                let angle = (2.0 * PI * (i as f64 - 0.5) / sl) as f32;
                let (s, c) = sin_cos(angle);
                t.sin3[i] = (ratio * s) as f32;
                t.cos3[i] = (ratio * c) as f32;
            }
        }
        t.sin[slices] = t.sin[0];
        t.cos[slices] = t.cos[0];
        if need2 {
            t.sin2[slices] = t.sin2[0];
            t.cos2[slices] = t.cos2[0];
        }
        if need3 {
            t.sin3[slices] = t.sin3[0];
            t.cos3[slices] = t.cos3[0];
        }
        t
    }
}
