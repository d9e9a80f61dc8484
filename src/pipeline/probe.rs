//! A pixel probe: for chosen pixels, which filled triangle wrote each last and the
//! float colour its shader gave there before the colour was packed to 8 bits; and the
//! list of the triangles that reached setup after clipping, with their window positions
//! and vertex colours. It serves tracing a one-unit difference from a reference
//! renderer to its arithmetic.
//!
//! A probe is set on a [`Binned`](super::binned::Binned) framebuffer, which then draws
//! every triangle at once (rasterization order is then issue order; the bytes are those
//! of binned drawing). Each triangle whose pixel box holds a probed pixel evaluates that
//! pixel as the rasterizer does: the edge functions, the polygon stipple, the shader's
//! colour ([`Shader::color`]), the alpha test and the depth test against the stored
//! depth. Without a probe the draw loop pays one test of an `Option` per triangle.
//!
//! The probe records filled triangles and clears. Lines and points (also polygons in
//! `GL_LINE` or `GL_POINT` mode) are only counted ([`Probe::other_primitives`]): when
//! any was drawn, the last writer of a probed pixel may be one of them.

use super::binned::Shaded;
use super::fragment::{depth_to_fixed, pack_color, Blend, DepthTest};
use super::lighting::LightSetup;
use super::raster::{Affine, Flat, Perspective, Reference, RowPlane, Rows, Shader, Target};
use super::setup::{Coverage, Plane};
use super::stipple::StippleRuns;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// What last wrote a probed pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Writer {
    /// A filled triangle: its index in [`Probe::triangles`], its shader's colour at the
    /// pixel (`None` for the `fast` profile's stepped colours, which are not evaluated
    /// per pixel) and the fixed-point depth it stored or tested.
    Triangle {
        /// Index into the triangle list.
        index: usize,
        /// RGBA before packing.
        color: Option<[f32; 4]>,
        /// The fragment's 24-bit depth.
        depth: u32,
    },
    /// `glClear` of the colour buffer.
    Clear,
}

/// A triangle that reached setup after clipping, as the probe lists it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ListedTriangle {
    /// Window x, y (counted down from the top edge of the framebuffer, the frame
    /// triangle setup works in) and z of each vertex, in the order the clipper
    /// emitted them.
    pub window: [[f32; 3]; 3],
    /// Each vertex's RGBA (of the face drawn; the front face's when dropped).
    pub colors: [[f32; 4]; 3],
    /// The face drawn (0 front, 1 back), `None` when it was culled or has no area
    /// after snapping.
    pub face: Option<usize>,
}

/// The probe (module documentation).
#[derive(Debug)]
pub struct Probe {
    /// Probed pixels, framebuffer x and row (row 0 at the bottom).
    pixels: Vec<(i64, i64)>,
    writers: Mutex<Vec<Option<Writer>>>,
    triangles: Mutex<Vec<ListedTriangle>>,
    other: AtomicUsize,
}

impl Probe {
    /// A probe of `pixels`, each framebuffer x and row (row 0 at the bottom).
    pub fn new(pixels: Vec<(i64, i64)>) -> Probe {
        let n = pixels.len();
        Probe {
            pixels,
            writers: Mutex::new(vec![None; n]),
            triangles: Mutex::new(Vec::new()),
            other: AtomicUsize::new(0),
        }
    }

    /// The probed pixels.
    pub fn pixels(&self) -> &[(i64, i64)] {
        &self.pixels
    }

    /// The last writer of each probed pixel (`None`: nothing the probe sees wrote it).
    pub fn writers(&self) -> Vec<Option<Writer>> {
        lock(&self.writers).clone()
    }

    /// The triangles that reached setup, in order.
    pub fn triangles(&self) -> Vec<ListedTriangle> {
        lock(&self.triangles).clone()
    }

    /// Lines and points drawn (including polygon edges and vertices in `GL_LINE` and
    /// `GL_POINT` mode), which the probe does not evaluate.
    pub fn other_primitives(&self) -> usize {
        self.other.load(Ordering::Relaxed)
    }

    /// Lists a triangle that reached setup; returns its index.
    pub(crate) fn list(&self, t: ListedTriangle) -> usize {
        let mut list = lock(&self.triangles);
        list.push(t);
        list.len() - 1
    }

    /// Records the face (and the colours of that face) of listed triangle `index`.
    pub(crate) fn set_face(&self, index: usize, face: usize, colors: [[f32; 4]; 3]) {
        if let Some(t) = lock(&self.triangles).get_mut(index) {
            t.face = Some(face);
            t.colors = colors;
        }
    }

    /// Counts a line or point.
    pub(crate) fn other_primitive(&self) {
        self.other.fetch_add(1, Ordering::Relaxed);
    }

    /// A colour clear of `rect` ([x0, y0, x1, y1)).
    pub(crate) fn clear(&self, rect: [i64; 4]) {
        let mut writers = lock(&self.writers);
        for (w, &(x, y)) in writers.iter_mut().zip(&self.pixels) {
            if (rect[0]..rect[2]).contains(&x) && (rect[1]..rect[3]).contains(&y) {
                *w = Some(Writer::Clear);
            }
        }
    }

    /// Evaluates the probed pixels inside listed triangle `index`'s box on `rows`, as
    /// `raster::fill_triangle` does, before it draws them: a pixel whose fragment
    /// passes the alpha and depth tests gets the triangle as its writer.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn observe<D: DepthTest, B: Blend>(
        &self,
        rows: &mut Rows<'_>,
        target: &Target<B>,
        cov: &Coverage,
        z: &Plane,
        shaded: &Shaded,
        lights: Option<&LightSetup>,
        index: usize,
    ) {
        for (k, &(x, y)) in self.pixels.iter().enumerate() {
            if x < cov.x0 || x > cov.x1 || y < cov.y0 || y > cov.y1 {
                continue;
            }
            if cov.edges.iter().any(|e| e.at(x, y) < 0) {
                continue;
            }
            if StippleRuns::new(target.polygon_stipple.as_ref(), y, x, x)
                .next()
                .is_none()
            {
                continue;
            }
            let Some((_, depth)) = rows.span(y, x as usize, 1) else {
                continue;
            };
            let fy = cov.plane_y(y);
            let fx = x as f32;
            let color = color_at(shaded, fx, fy, lights);
            if B::TESTS {
                if let Some(c) = color {
                    if !target.blend.keep(pack_color(c)) {
                        continue;
                    }
                }
            }
            // As `fill_small` and `span_depth`: a flat plane's one value, else the
            // row plane at the pixel.
            let zf = if z.is_flat() {
                depth_to_fixed(z.flat_value())
            } else {
                depth_to_fixed(RowPlane::new(z, fy).at(fx))
            };
            if D::ENABLED && !D::pass(zf, depth[0]) {
                continue;
            }
            if let Some(w) = lock(&self.writers).get_mut(k) {
                *w = Some(Writer::Triangle {
                    index,
                    color,
                    depth: zf,
                });
            }
        }
    }
}

/// The shader's colour of `shaded` at pixel `(x, fy)` (plane frame), `None` for the
/// `fast` profile's stepped colours.
fn color_at(shaded: &Shaded, x: f32, fy: f32, lights: Option<&LightSetup>) -> Option<[f32; 4]> {
    Some(match shaded {
        Shaded::Flat(s) => Flat::color(s, x, fy),
        Shaded::Affine(s) => Affine::color(s, x, fy),
        Shaded::Perspective(s) => Perspective::color(s, x, fy),
        Shaded::AffineSecondary(s) => s.color(x, fy),
        Shaded::PerspectiveSecondary(s) => s.color(x, fy),
        Shaded::Reference(s) => Reference::color(s, x, fy),
        Shaded::Phong(p) => p.shader(lights?).color(x, fy),
        Shaded::FastFlat(c) => *c,
        Shaded::FastFixed(_) => return None,
    })
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}
