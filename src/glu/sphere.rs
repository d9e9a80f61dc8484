//! `gluSphere`: libGLU 9.0.2's sphere, call for call.
//!
//! The sphere is cut into `slices` around the z axis and `stacks` from +z to -z. The
//! angles are computed in double precision and stored as `GLfloat`; their sines and
//! cosines are taken in double precision (C's `sin` of the float angle) and stored as
//! `GLfloat` again; vertices and normals are products of those floats. Filled
//! spheres without texture coordinates close both poles with triangle fans; every
//! other band is a quad strip.
//!
//! libGLU fills only the tables the chosen normals need and reads others regardless
//! in a few cases (flat normals drawn as points or silhouette lines, and the south
//! pole's first normal when `stacks > slices`); those reads see uninitialized stack
//! memory in C. minigl's tables start at zero, which is what libGLU reads from a
//! zeroed stack.

use super::quadric::{DrawStyle, GluError, Normals, Quadric};
use super::{sin_cos, CACHE_SIZE, PI};
use crate::gl::*;
use crate::Gl;

/// `gluSphere(quad, radius, slices, stacks)`: slices and stacks above 239 are
/// clamped to 239; fewer than 2 slices, no stacks or a negative radius is
/// `GLU_INVALID_VALUE` and draws nothing.
///
/// ```
/// use minigl::{glu, Context, Gl};
/// let mut gl = Context::new(32, 32).unwrap();
/// glu::sphere(&mut gl, &glu::Quadric::default(), 0.8, 12, 8).unwrap();
/// assert_eq!(gl.get_error(), minigl::gl::GL_NO_ERROR);
/// ```
pub fn sphere<G: Gl + ?Sized>(
    gl: &mut G,
    quad: &Quadric,
    radius: f64,
    slices: i32,
    stacks: i32,
) -> Result<(), GluError> {
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    let stacks = stacks.min(CACHE_SIZE as i32 - 1);
    if slices < 2 || stacks < 1 || radius < 0.0 {
        return Err(GluError::InvalidValue);
    }
    let t = Tables::new(quad, radius, slices as usize, stacks as usize);
    match quad.draw_style {
        DrawStyle::Fill => fill(gl, quad, &t, radius),
        DrawStyle::Point => points(gl, quad, &t),
        DrawStyle::Line | DrawStyle::Silhouette => lines(gl, quad, &t),
    }
    Ok(())
}

/// libGLU's twelve caches: `1` vertex positions, `2` smooth normals, `3` flat normals;
/// `a` around the z axis (per slice), `b` from pole to pole (per stack).
struct Tables {
    slices: usize,
    stacks: usize,
    sin1a: [f32; CACHE_SIZE],
    cos1a: [f32; CACHE_SIZE],
    sin2a: [f32; CACHE_SIZE],
    cos2a: [f32; CACHE_SIZE],
    sin3a: [f32; CACHE_SIZE],
    cos3a: [f32; CACHE_SIZE],
    sin1b: [f32; CACHE_SIZE],
    cos1b: [f32; CACHE_SIZE],
    sin2b: [f32; CACHE_SIZE],
    cos2b: [f32; CACHE_SIZE],
    sin3b: [f32; CACHE_SIZE],
    cos3b: [f32; CACHE_SIZE],
}

impl Tables {
    fn new(quad: &Quadric, radius: f64, slices: usize, stacks: usize) -> Tables {
        let z = [0.0f32; CACHE_SIZE];
        let mut t = Tables {
            slices,
            stacks,
            sin1a: z,
            cos1a: z,
            sin2a: z,
            cos2a: z,
            sin3a: z,
            cos3a: z,
            sin1b: z,
            cos1b: z,
            sin2b: z,
            cos2b: z,
            sin3b: z,
            cos3b: z,
        };
        let flat = quad.normals == Normals::Flat;
        let need2 = quad.normals == Normals::Smooth || (flat && quad.draw_style == DrawStyle::Line);
        let need3 = flat && quad.draw_style != DrawStyle::Point;
        // Inside-facing normals are negated sines and cosines (C's `-SIN(angle)`).
        let sign = if quad.outside() { 1.0 } else { -1.0 };
        let (sl, st) = (slices as f64, stacks as f64);
        for i in 0..slices {
            let angle = (2.0 * PI * i as f64 / sl) as f32;
            let (s, c) = sin_cos(angle);
            t.sin1a[i] = s as f32;
            t.cos1a[i] = c as f32;
            if need2 {
                t.sin2a[i] = t.sin1a[i];
                t.cos2a[i] = t.cos1a[i];
            }
        }
        for j in 0..=stacks {
            let angle = (PI * j as f64 / st) as f32;
            let (s, c) = sin_cos(angle);
            if need2 {
                t.sin2b[j] = (sign * s) as f32;
                t.cos2b[j] = (sign * c) as f32;
            }
            t.sin1b[j] = (radius * s) as f32;
            t.cos1b[j] = (radius * c) as f32;
        }
        // "Make sure it comes to a point."
        t.sin1b[0] = 0.0;
        t.sin1b[stacks] = 0.0;
        if need3 {
            for i in 0..slices {
                let angle = (2.0 * PI * (i as f64 - 0.5) / sl) as f32;
                let (s, c) = sin_cos(angle);
                t.sin3a[i] = s as f32;
                t.cos3a[i] = c as f32;
            }
            for j in 0..=stacks {
                let angle = (PI * (j as f64 - 0.5) / st) as f32;
                let (s, c) = sin_cos(angle);
                t.sin3b[j] = (sign * s) as f32;
                t.cos3b[j] = (sign * c) as f32;
            }
        }
        t.sin1a[slices] = t.sin1a[0];
        t.cos1a[slices] = t.cos1a[0];
        if need2 {
            t.sin2a[slices] = t.sin2a[0];
            t.cos2a[slices] = t.cos2a[0];
        }
        if need3 {
            t.sin3a[slices] = t.sin3a[0];
            t.cos3a[slices] = t.cos3a[0];
        }
        t
    }
}

/// `1 - (float) n / d`: a texture coordinate as libGLU computes it.
fn tex(n: usize, d: usize) -> f32 {
    1.0 - n as f32 / d as f32
}

fn fill<G: Gl + ?Sized>(gl: &mut G, quad: &Quadric, t: &Tables, radius: f64) {
    let (slices, stacks) = (t.slices, t.stacks);
    let outside = quad.outside();
    // libGLU's locals keep their values from one part of the sphere to the next.
    let (mut sin3, mut cos3, mut sin4, mut cos4) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    let (start, finish) = if quad.texture {
        (0, stacks)
    } else {
        // The poles as triangle fans: the north pole first.
        let sin2 = t.sin1b[1];
        let z_high = t.cos1b[1];
        match quad.normals {
            Normals::Flat => (sin3, cos3) = (t.sin3b[1], t.cos3b[1]),
            Normals::Smooth => {
                (sin3, cos3) = (t.sin2b[1], t.cos2b[1]);
                gl.normal3f(t.sin2a[0] * t.sin2b[0], t.cos2a[0] * t.sin2b[0], t.cos2b[0]);
            }
            Normals::None => {}
        }
        let apex = radius as f32;
        pole_fan(gl, quad, t, apex, [sin2, z_high, sin3, cos3], outside);

        // Then the south pole.
        let sin2 = t.sin1b[stacks - 1];
        let z_high = t.cos1b[stacks - 1];
        match quad.normals {
            Normals::Flat => (sin3, cos3) = (t.sin3b[stacks], t.cos3b[stacks]),
            Normals::Smooth => {
                (sin3, cos3) = (t.sin2b[stacks - 1], t.cos2b[stacks - 1]);
                gl.normal3f(
                    t.sin2a[stacks] * t.sin2b[stacks],
                    t.cos2a[stacks] * t.sin2b[stacks],
                    t.cos2b[stacks],
                );
            }
            Normals::None => {}
        }
        pole_fan(
            gl,
            quad,
            t,
            -radius as f32,
            [sin2, z_high, sin3, cos3],
            !outside,
        );
        (1, stacks - 1)
    };

    for j in start..finish {
        let z_low = t.cos1b[j];
        let z_high = t.cos1b[j + 1];
        let sin1 = t.sin1b[j];
        let sin2 = t.sin1b[j + 1];
        match quad.normals {
            Normals::Flat => (sin4, cos4) = (t.sin3b[j + 1], t.cos3b[j + 1]),
            Normals::Smooth => {
                let (a, b) = if outside { (j + 1, j) } else { (j, j + 1) };
                (sin3, cos3) = (t.sin2b[a], t.cos2b[a]);
                (sin4, cos4) = (t.sin2b[b], t.cos2b[b]);
            }
            Normals::None => {}
        }
        gl.begin(GL_QUAD_STRIP);
        for i in 0..=slices {
            if quad.normals == Normals::Smooth {
                gl.normal3f(t.sin2a[i] * sin3, t.cos2a[i] * sin3, cos3);
            }
            // The first vertex of the pair is the upper one outside, the lower inside.
            let (sin, z, tj) = if outside {
                (sin2, z_high, j + 1)
            } else {
                (sin1, z_low, j)
            };
            if quad.texture {
                gl.tex_coord2f(tex(i, slices), tex(tj, stacks));
            }
            gl.vertex3f(sin * t.sin1a[i], sin * t.cos1a[i], z);
            match quad.normals {
                Normals::Smooth => gl.normal3f(t.sin2a[i] * sin4, t.cos2a[i] * sin4, cos4),
                Normals::Flat => gl.normal3f(t.sin3a[i] * sin4, t.cos3a[i] * sin4, cos4),
                Normals::None => {}
            }
            let (sin, z, tj) = if outside {
                (sin1, z_low, j)
            } else {
                (sin2, z_high, j + 1)
            };
            if quad.texture {
                gl.tex_coord2f(tex(i, slices), tex(tj, stacks));
            }
            gl.vertex3f(sin * t.sin1a[i], sin * t.cos1a[i], z);
        }
        gl.end();
    }
}

/// One pole as a triangle fan around the apex at z = `apex`: its ring at radius
/// `sin2` and height `z_high`, normals from `sin3`/`cos3`. libGLU walks the ring
/// backwards for the north pole outside and the south pole inside (`reversed`),
/// and then gives a flat normal from the next slice and none for the first vertex.
fn pole_fan<G: Gl + ?Sized>(
    gl: &mut G,
    quad: &Quadric,
    t: &Tables,
    apex: f32,
    [sin2, z_high, sin3, cos3]: [f32; 4],
    reversed: bool,
) {
    let slices = t.slices;
    gl.begin(GL_TRIANGLE_FAN);
    gl.vertex3f(0.0, 0.0, apex);
    let mut ring_vertex = |i: usize, flat: Option<usize>| {
        match quad.normals {
            Normals::Smooth => gl.normal3f(t.sin2a[i] * sin3, t.cos2a[i] * sin3, cos3),
            Normals::Flat => {
                if let Some(k) = flat {
                    gl.normal3f(t.sin3a[k] * sin3, t.cos3a[k] * sin3, cos3);
                }
            }
            Normals::None => {}
        }
        gl.vertex3f(sin2 * t.sin1a[i], sin2 * t.cos1a[i], z_high);
    };
    if reversed {
        for i in (0..=slices).rev() {
            ring_vertex(i, (i != slices).then_some(i + 1));
        }
    } else {
        for i in 0..=slices {
            ring_vertex(i, Some(i));
        }
    }
    gl.end();
}

fn points<G: Gl + ?Sized>(gl: &mut G, quad: &Quadric, t: &Tables) {
    let (mut sin2, mut cos2) = (0.0f32, 0.0f32);
    gl.begin(GL_POINTS);
    for j in 0..=t.stacks {
        let sin1 = t.sin1b[j];
        let cos1 = t.cos1b[j];
        let normals = quad.normals != Normals::None;
        if normals {
            (sin2, cos2) = (t.sin2b[j], t.cos2b[j]);
        }
        for i in 0..t.slices {
            if normals {
                gl.normal3f(t.sin2a[i] * sin2, t.cos2a[i] * sin2, cos2);
            }
            if quad.texture {
                gl.tex_coord2f(tex(i, t.slices), tex(j, t.stacks));
            }
            gl.vertex3f(sin1 * t.sin1a[i], sin1 * t.cos1a[i], cos1);
        }
    }
    gl.end();
}

fn lines<G: Gl + ?Sized>(gl: &mut G, quad: &Quadric, t: &Tables) {
    let (mut sin2, mut cos2) = (0.0f32, 0.0f32);
    let normals = quad.normals != Normals::None;
    // Circles of latitude, north to south (not the poles themselves).
    for j in 1..t.stacks {
        let sin1 = t.sin1b[j];
        let cos1 = t.cos1b[j];
        if normals {
            (sin2, cos2) = (t.sin2b[j], t.cos2b[j]);
        }
        gl.begin(GL_LINE_STRIP);
        for i in 0..=t.slices {
            match quad.normals {
                Normals::Flat => gl.normal3f(t.sin3a[i] * sin2, t.cos3a[i] * sin2, cos2),
                Normals::Smooth => gl.normal3f(t.sin2a[i] * sin2, t.cos2a[i] * sin2, cos2),
                Normals::None => {}
            }
            if quad.texture {
                gl.tex_coord2f(tex(i, t.slices), tex(j, t.stacks));
            }
            gl.vertex3f(sin1 * t.sin1a[i], sin1 * t.cos1a[i], cos1);
        }
        gl.end();
    }
    // Meridians, pole to pole.
    for i in 0..t.slices {
        let sin1 = t.sin1a[i];
        let cos1 = t.cos1a[i];
        if normals {
            (sin2, cos2) = (t.sin2a[i], t.cos2a[i]);
        }
        gl.begin(GL_LINE_STRIP);
        for j in 0..=t.stacks {
            match quad.normals {
                Normals::Flat => gl.normal3f(sin2 * t.sin3b[j], cos2 * t.sin3b[j], t.cos3b[j]),
                Normals::Smooth => gl.normal3f(sin2 * t.sin2b[j], cos2 * t.sin2b[j], t.cos2b[j]),
                Normals::None => {}
            }
            if quad.texture {
                gl.tex_coord2f(tex(i, t.slices), tex(j, t.stacks));
            }
            gl.vertex3f(sin1 * t.sin1b[j], cos1 * t.sin1b[j], t.cos1b[j]);
        }
        gl.end();
    }
}
