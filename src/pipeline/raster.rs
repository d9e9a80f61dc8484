//! Rasterization (per pixel, GL 1.5 sections 3.4-3.5): walks the pixels of a set-up
//! triangle, line or point, computes each fragment's depth and colour, and hands it to
//! the fragment operations. Monomorphized over the colour source, the depth test and
//! the blend, so the inner loop holds no branch on GL state.

use super::fragment::{color_to_u8, depth_to_fixed, Blend, DepthTest};
use super::lighting::{normalize, LightSetup};
use super::setup::{Coverage, Plane};
use crate::framebuffer::Framebuffer;

/// Where a fragment's colour comes from.
pub trait Shader {
    /// RGBA at pixel `(x, y)` (pixel indices; centres implied).
    fn color(&self, x: f32, y: f32) -> [f32; 4];
}

/// One colour for the whole primitive (flat shading, or equal vertex colours).
#[derive(Clone, Copy, Debug)]
pub struct Flat(pub [f32; 4]);
impl Shader for Flat {
    #[inline(always)]
    fn color(&self, _x: f32, _y: f32) -> [f32; 4] {
        self.0
    }
}

/// Perspective-correct interpolation (GL 1.5 equation 3.6): planes of `a / w` and `1 / w`.
#[derive(Clone, Copy, Debug)]
pub struct Perspective {
    /// Planes of colour / w (RGBA).
    pub color: [Plane; 4],
    /// Plane of 1 / w.
    pub inv_w: Plane,
}
impl Shader for Perspective {
    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        let w = 1.0 / self.inv_w.at(x, y);
        [
            self.color[0].at(x, y) * w,
            self.color[1].at(x, y) * w,
            self.color[2].at(x, y) * w,
            self.color[3].at(x, y) * w,
        ]
    }
}

/// Screen-linear interpolation (allowed by `GL_PERSPECTIVE_CORRECTION_HINT` = `GL_FASTEST`).
#[derive(Clone, Copy, Debug)]
pub struct Affine(pub [Plane; 4]);
impl Shader for Affine {
    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        [self.0[0].at(x, y), self.0[1].at(x, y), self.0[2].at(x, y), self.0[3].at(x, y)]
    }
}

/// Per-fragment lighting (`GL_PHONG_WIN`): eye position and normal interpolated
/// perspective-correctly, the lighting equation evaluated at every pixel.
#[derive(Clone, Debug)]
pub struct PhongShader<'a> {
    /// Planes of eye x, y, z divided by w.
    pub eye: [Plane; 3],
    /// Planes of the eye normal divided by w.
    pub normal: [Plane; 3],
    /// Plane of 1 / w.
    pub inv_w: Plane,
    /// The lights.
    pub lights: &'a LightSetup,
    /// Face (0 front, 1 back) and whether to negate the normal.
    pub face: usize,
}
impl Shader for PhongShader<'_> {
    #[inline]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        let w = 1.0 / self.inv_w.at(x, y);
        let eye = [self.eye[0].at(x, y) * w, self.eye[1].at(x, y) * w, self.eye[2].at(x, y) * w, 1.0];
        let mut n = normalize([
            self.normal[0].at(x, y) * w,
            self.normal[1].at(x, y) * w,
            self.normal[2].at(x, y) * w,
        ]);
        if self.face == 1 {
            n = n.map(|c| -c);
        }
        self.lights.shade(eye, n, self.face, false).primary
    }
}

/// Adds a secondary colour plane set to another shader (separate specular, GL 1.5 section 3.9).
#[derive(Clone, Copy, Debug)]
pub struct WithSecondary<S> {
    /// The primary colour.
    pub primary: S,
    /// The secondary colour (RGB; alpha ignored).
    pub secondary: S,
}
impl<S: Shader> Shader for WithSecondary<S> {
    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        let p = self.primary.color(x, y);
        let s = self.secondary.color(x, y);
        let c = |v: f32| if v >= 0.0 { v.min(1.0) } else { 0.0 };
        [c(p[0]) + c(s[0]), c(p[1]) + c(s[1]), c(p[2]) + c(s[2]), p[3]]
    }
}

/// The per-draw fragment state a rasterizer writes with.
#[derive(Clone, Copy, Debug)]
pub struct Target<B> {
    /// Blend.
    pub blend: B,
    /// Bytes of the colour to write (`glColorMask`).
    pub color_mask: u32,
    /// Write depth (`glDepthMask`, and only when the depth test is on).
    pub depth_write: bool,
}

/// Processes one fragment at pixel index `idx` with depth `z` and colour `color`.
#[inline(always)]
pub fn fragment<D: DepthTest, B: Blend>(fb: &mut Framebuffer, t: &Target<B>, idx: usize, z: f32, color: [f32; 4]) {
    if D::ENABLED {
        let zf = depth_to_fixed(z);
        if !D::pass(zf, fb.depth[idx]) {
            return;
        }
        if t.depth_write {
            fb.depth[idx] = zf;
        }
    }
    let src = u32::from(color_to_u8(color[0]))
        | u32::from(color_to_u8(color[1])) << 8
        | u32::from(color_to_u8(color[2])) << 16
        | u32::from(color_to_u8(color[3])) << 24;
    let px = &mut fb.color[idx * 4..idx * 4 + 4];
    let dst = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
    let out = (t.blend.apply(src, dst) & t.color_mask) | (dst & !t.color_mask);
    px.copy_from_slice(&out.to_le_bytes());
}

/// Fills a triangle: every pixel whose centre passes the three edge functions.
pub fn fill_triangle<S: Shader, D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &S,
) {
    let [e0, e1, e2] = cov.edges;
    let width = fb.width as usize;
    for y in cov.y0..=cov.y1 {
        let mut c0 = e0.at(cov.x0, y);
        let mut c1 = e1.at(cov.x0, y);
        let mut c2 = e2.at(cov.x0, y);
        let row = y as usize * width;
        let fy = y as f32;
        for x in cov.x0..=cov.x1 {
            if (c0 | c1 | c2) >= 0 {
                let fx = x as f32;
                fragment::<D, B>(fb, target, row + x as usize, z.at(fx, fy), shader.color(fx, fy));
            }
            c0 += e0.step_x;
            c1 += e1.step_x;
            c2 += e2.step_x;
        }
    }
}
