//! The device layer: minigl's software pipeline. GL state is resolved into a
//! [`DrawState`] once per draw; [`draw`] then runs primitive assembly, clipping,
//! triangle setup, rasterization and fragment operations on the vertices that the
//! per-vertex stage ([`vertex`]) produced.
//!
//! Stages, in order, each in its own module:
//! [`vertex`] (transform, [`lighting`]) → [`primitive`] (assembly) → [`clip`] →
//! [`setup`] (fixed point, fill rule, planes) → [`binned`] (filled triangles recorded
//! per tile, rasterized when pixels are needed, on the [`pool`]'s threads) →
//! [`raster`] / [`lines`] (with [`stipple`] and [`smooth`] lines and points) →
//! [`fragment`].

pub mod binned;
pub mod clip;
pub mod fast;
pub mod fragment;
pub mod lighting;
pub mod lines;
pub mod pool;
pub mod primitive;
pub mod probe;
pub mod raster;
pub mod setup;
pub mod smooth;
pub mod stipple;
pub mod vertex;

use crate::profile::Profile;
use binned::{Binned, PhongPlanes, Recorder, SetupTriangle, Shaded};
use clip::{clip_line, clip_polygon, ClipPlanes};
use fragment::{Blend, DepthTest, Ops};
use lighting::LightSetup;
use lines::{draw_line, draw_point, WinVertex};
use primitive::{assemble, Assembled};
use raster::{Affine, Flat, Perspective, Plane64, Reference, Rows, Target, WithSecondary};
use setup::{coverage, fixed_area, setup_order, snap, snap_y_down, Plane, PlaneBasis};
use stipple::LineStipple;
use vertex::Vertex;

use crate::framebuffer::Framebuffer;
use crate::gl::{GLenum, GL_LINES, GL_POLYGON, GL_QUADS, GL_QUAD_STRIP};

/// How colour varies across a primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// `GL_FLAT`: the provoking vertex's colour.
    Flat,
    /// `GL_SMOOTH`: vertex colours interpolated (Gouraud).
    Smooth,
    /// `GL_PHONG_WIN`: normals interpolated, lighting per fragment.
    Phong,
}

/// How a polygon face is rasterized (`glPolygonMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FillMode {
    /// `GL_FILL`.
    Fill,
    /// `GL_LINE`: boundary edges as lines.
    Line,
    /// `GL_POINT`: boundary vertices as points.
    Point,
}

/// The depth function, or no depth test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthMode {
    /// `GL_DEPTH_TEST` disabled.
    Off,
    /// Enabled with this `glDepthFunc`.
    Test(GLenum),
}

/// Every piece of GL state a draw needs, resolved once (GL API layer → pipeline).
#[derive(Clone, Debug)]
pub struct DrawState {
    /// Viewport scale (x, y, z): width/2, height/2, (far-near)/2.
    pub vp_scale: [f32; 3],
    /// Viewport translate (x, y, z): x + width/2, y + height/2, (near+far)/2.
    pub vp_translate: [f32; 3],
    /// Framebuffer height (the y-down window coordinate of lines is measured from it).
    pub fb_height: f32,
    /// Pixels that may be written: [x0, y0, x1, y1), framebuffer ∩ scissor.
    pub rect: [i64; 4],
    /// User clip planes.
    pub planes: ClipPlanes,
    /// Cull front faces, cull back faces.
    pub cull: [bool; 2],
    /// `glFrontFace(GL_CCW)`.
    pub front_ccw: bool,
    /// Polygon mode for front and back faces.
    pub fill: [FillMode; 2],
    /// Polygon offset (factor, units) when enabled for fill, line, point modes.
    pub offset: [Option<(f32, f32)>; 3],
    /// Shading.
    pub shading: Shading,
    /// Choose the back colour for back faces (`GL_LIGHT_MODEL_TWO_SIDE` with lighting).
    pub two_side: bool,
    /// State for which llvmpipe hands rasterization features to Mesa's draw module
    /// (smooth points or lines, line or polygon stipple), which then also takes over
    /// two-sided colour and polygon offset (`DrawState::triangles_need_pipeline`).
    pub pipeline_features: bool,
    /// Flat shading of a colour that varies per vertex: llvmpipe's fragment shader then
    /// has a constant-interpolated input (`primitive::Path::Direct`).
    pub flat_inputs: bool,
    /// Vertices carry a separate secondary colour.
    pub separate_specular: bool,
    /// Perspective-correct interpolation.
    pub perspective: bool,
    /// Depth test.
    pub depth: DepthMode,
    /// `glDepthMask`.
    pub depth_write: bool,
    /// Alpha test, blending and logic op.
    pub ops: Ops,
    /// `glColorMask` as a byte mask.
    pub color_mask: u32,
    /// `glPointSize`.
    pub point_size: f32,
    /// `glLineWidth`.
    pub line_width: f32,
    /// `GL_LINE_STIPPLE`: (repeat factor, pattern), when enabled with a pattern that is not all ones.
    pub line_stipple: Option<(u32, u16)>,
    /// `GL_POLYGON_STIPPLE`: the pattern, when enabled (row `y mod 32` of the window, bit
    /// `31 - x mod 32` of the row: a pixel is drawn where the bit is set).
    pub polygon_stipple: Option<[u32; 32]>,
    /// `GL_LINE_SMOOTH`.
    pub line_smooth: bool,
    /// `GL_POINT_SMOOTH`.
    pub point_smooth: bool,
    /// Lights for per-fragment lighting.
    pub lights: Option<LightSetup>,
    /// Rendering profile (`crate::profile`).
    pub profile: crate::profile::Profile,
}

impl DrawState {
    /// Whether Mesa's draw module, not llvmpipe, applies polygon offset (and two-sided
    /// colour) for this state: when llvmpipe hands it the rasterizer features it needs a
    /// pipeline for (`llvmpipe_create_rasterizer_state`: unfilled modes, after the
    /// state tracker's culled-face simplification, smooth points and lines, stipples).
    pub fn draw_offsets(&self) -> bool {
        self.unfilled() || self.pipeline_features || self.polygon_stipple.is_some()
    }

    /// Whether a face is drawn unfilled, after Mesa's state tracker gave a culled face
    /// the other face's mode (`st_update_rasterizer`).
    pub fn unfilled(&self) -> bool {
        let mut fill = self.fill;
        if self.cull[0] {
            fill[0] = fill[1];
        }
        if self.cull[1] {
            fill[1] = fill[0];
        }
        fill != [FillMode::Fill; 2]
    }

    /// Perspective division and the viewport transform (GL 1.5 section 2.11), computed
    /// twice, as Mesa llvmpipe computes them for each use (measured): triangles see
    /// `ndc * scale + translate` rounded after the multiply; lines see one fused
    /// multiply-add per coordinate in Mesa's y-down frame, except at vertices the
    /// clipper made, which Mesa's C clipper computes unfused. The two differ by at most
    /// one unit in the last place, which can move a line's diamond-exit decision.
    fn window(&self, v: &Vertex, face: usize) -> WinVertex {
        let TriWin { pos, y_down, inv_w } = self.tri_window(v);
        // The products `tri_window` formed, again for the fused line positions (cheaper
        // than carrying them through triangle setup).
        let ndc = [v.clip[0] * inv_w, v.clip[1] * inv_w];
        let (s, t) = (self.vp_scale, self.vp_translate);
        // y_down = ndc_y * (-s_y) + (height - t_y).
        let flip_t = self.fb_height - t[1];
        let line_pos = if v.clipped {
            [pos[0], y_down]
        } else {
            [ndc[0].mul_add(s[0], t[0]), ndc[1].mul_add(-s[1], flip_t)]
        };
        WinVertex {
            pos,
            y_down,
            line_pos,
            inv_w,
            color: v.color[face],
            secondary: if self.separate_specular {
                v.spec[face]
            } else {
                [0.0; 3]
            },
        }
    }

    /// The part of [`DrawState::window`] filled triangles need (no colour, no line
    /// positions), and y in the y-down frame that triangle setup snaps in: for the
    /// vertices the draw module's vertex shader places, `fma(ndc, scale, translate)`
    /// (`generate_viewport` in `draw_llvm.c`, `lp_build_fmuladd`; y but for the y-up
    /// copy, which only culling and the reference profile read); for vertices
    /// Mesa's C clipper made, unfused.
    #[inline]
    fn tri_window(&self, v: &Vertex) -> TriWin {
        let inv_w = 1.0 / v.clip[3];
        let ndc = [v.clip[0] * inv_w, v.clip[1] * inv_w, v.clip[2] * inv_w];
        let (s, t) = (self.vp_scale, self.vp_translate);
        let flip_t = self.fb_height - t[1];
        if v.clipped {
            return TriWin {
                pos: [
                    ndc[0] * s[0] + t[0],
                    ndc[1] * s[1] + t[1],
                    ndc[2] * s[2] + t[2],
                ],
                y_down: ndc[1] * -s[1] + flip_t,
                inv_w,
            };
        }
        TriWin {
            pos: [
                setup::fmadd(ndc[0], s[0], t[0]),
                ndc[1] * s[1] + t[1],
                setup::fmadd(ndc[2], s[2], t[2]),
            ],
            y_down: setup::fmadd(ndc[1], -s[1], flip_t),
            inv_w,
        }
    }
}

/// A vertex's window coordinates as triangle setup sees them
/// ([`DrawState::tri_window`]).
#[derive(Clone, Copy, Debug)]
struct TriWin {
    pos: [f32; 3],
    y_down: f32,
    inv_w: f32,
}

fn color_of(v: &Vertex, face: usize, separate: bool) -> [f32; 4] {
    let c = v.color[face];
    if separate {
        let s = v.spec[face];
        let cl = |x: f32| x.min(1.0);
        [cl(c[0] + s[0]), cl(c[1] + s[1]), cl(c[2] + s[2]), c[3]]
    } else {
        c
    }
}

/// Draws `verts` as primitive `mode` (a `glBegin` mode) into `fb`.
pub fn draw(fb: &mut Binned, ds: &DrawState, mode: GLenum, verts: &[Vertex]) {
    use fragment::*;
    macro_rules! with_blend {
        ($d:ty) => {
            match ds.ops {
                Ops::Replace => run::<$d, Replace>(fb, ds, Replace, mode, verts),
                Ops::Blend(b) => run::<$d, BlendFunc>(fb, ds, b, mode, verts),
                Ops::General(g) => run::<$d, FragmentOps>(fb, ds, g, mode, verts),
            }
        };
    }
    use crate::gl::*;
    match ds.depth {
        DepthMode::Off => with_blend!(NoDepth),
        DepthMode::Test(GL_NEVER) => with_blend!(Never),
        DepthMode::Test(GL_LESS) => with_blend!(Less),
        DepthMode::Test(GL_EQUAL) => with_blend!(Equal),
        DepthMode::Test(GL_LEQUAL) => with_blend!(Lequal),
        DepthMode::Test(GL_GREATER) => with_blend!(Greater),
        DepthMode::Test(GL_NOTEQUAL) => with_blend!(NotEqual),
        DepthMode::Test(GL_GEQUAL) => with_blend!(Gequal),
        DepthMode::Test(_) => with_blend!(Always),
    }
}

/// Runs one draw: filled triangles are set up now and recorded into `fb`'s bins
/// (`binned`); a draw with lines or points (primitives, or polygons in `GL_LINE` or
/// `GL_POINT` mode) rasterizes what is recorded first and is then drawn at once, in
/// order, on the calling thread (line stipple's counter runs along each primitive).
fn run<D: DepthTest + 'static, B: Blend + Send + Sync + 'static>(
    fb: &mut Binned,
    ds: &DrawState,
    blend: B,
    mode: GLenum,
    verts: &[Vertex],
) {
    let prims = assemble(mode, verts.len(), ds.path(mode, verts));
    let probe = fb.probe().cloned();
    let binnable = fb.deferred()
        && prims.points.is_empty()
        && prims.lines.is_empty()
        && ds.fill == [FillMode::Fill; 2];
    let target = Drawer::<D, B>::target(ds, blend);
    let dest = if binnable {
        let lights = (ds.shading == Shading::Phong)
            .then(|| ds.lights.clone())
            .flatten();
        Dest::Record(fb.record::<D, B>(target, lights))
    } else {
        Dest::Whole(fb.pixels())
    };
    let mut drawer = Drawer::<D, B>::new(dest, ds, target, mode);
    drawer.probe = probe;
    drawer.run(&prims, verts);
}

/// The faces (for the polygon mode, and for two-sided colour) of a triangle whose
/// window positions are `win` and snapped area `area` when Mesa's draw module runs its
/// pipeline: `None` when it is culled or, filled, has no snapped area.
///
/// The determinant is the draw module's, `(v0 - v2) x (v1 - v2)` in single precision
/// in the y-down frame (negative: counter-clockwise in GL's window coordinates). Its
/// cull stage calls zero back-facing; its unfilled stage takes the mode of the
/// clockwise face for zero; its two-side stage uses the back colours only for a strict
/// sign. A filled triangle then meets llvmpipe's setup, which drops a zero snapped area
/// and culls by the snapped area's sign.
fn pipeline_faces(ds: &DrawState, win: &[TriWin; 3], area: i64) -> Option<(usize, usize)> {
    const FRONT: usize = 0;
    const BACK: usize = 1;
    let (ex, ey) = (win[0].pos[0] - win[2].pos[0], win[0].y_down - win[2].y_down);
    let (fx, fy) = (win[1].pos[0] - win[2].pos[0], win[1].y_down - win[2].y_down);
    let det = ex * fy - ey * fx;
    let facing = |ccw: bool| if ccw == ds.front_ccw { FRONT } else { BACK };
    let cull_face = if det != 0.0 { facing(det < 0.0) } else { BACK };
    if ds.cull[cull_face] {
        return None;
    }
    // `det >= 0` is the clockwise index (NaN counts as counter-clockwise, as in C).
    let clockwise = det >= 0.0;
    let face = facing(!clockwise);
    let color_face = if !ds.two_side {
        FRONT
    } else if (det > 0.0 && ds.front_ccw) || (det < 0.0 && !ds.front_ccw) {
        BACK
    } else {
        FRONT
    };
    if ds.fill[face] == FillMode::Fill {
        let front = (area > 0) == ds.front_ccw;
        if area == 0 || ds.cull[usize::from(!front)] {
            return None;
        }
    }
    Some((face, color_face))
}

/// Where a draw goes: drawn at once into the framebuffer, or set up and recorded into
/// the bins of a [`Binned`] (filled triangles only). One per draw, on the stack, so
/// the size of the recorder's fragment state costs nothing.
#[allow(clippy::large_enum_variant)]
enum Dest<'a, D: DepthTest + 'static, B: Blend + Send + Sync + 'static> {
    Whole(&'a mut Framebuffer),
    Record(Recorder<'a, D, B>),
}

/// One draw with its depth test and blend fixed as types.
struct Drawer<'a, D: DepthTest + 'static, B: Blend + Send + Sync + 'static> {
    dest: Dest<'a, D, B>,
    ds: &'a DrawState,
    target: Target<B>,
    /// The `glBegin` mode.
    mode: GLenum,
    /// Line stipple's counter, when stipple is on.
    stipple: Option<LineStipple>,
    /// The pixel probe, and the list index of the triangle being set up.
    probe: Option<std::sync::Arc<probe::Probe>>,
    listed: usize,
    _depth: std::marker::PhantomData<fn() -> D>,
}

impl<'a, D: DepthTest + 'static, B: Blend + Send + Sync + 'static> Drawer<'a, D, B> {
    /// The fragment state of a draw with state `ds` and blend `blend`.
    fn target(ds: &DrawState, blend: B) -> Target<B> {
        Target {
            blend,
            color_mask: ds.color_mask,
            depth_write: ds.depth_write,
            polygon_stipple: ds.polygon_stipple,
        }
    }

    fn new(dest: Dest<'a, D, B>, ds: &'a DrawState, target: Target<B>, mode: GLenum) -> Self {
        Drawer {
            dest,
            ds,
            target,
            mode,
            stipple: ds
                .line_stipple
                .map(|(factor, pattern)| LineStipple::new(factor, pattern, ds.line_smooth)),
            probe: None,
            listed: 0,
            _depth: std::marker::PhantomData,
        }
    }

    /// Starts line stipple's pattern again (GL 1.5 section 3.4.2).
    fn reset_stipple(&mut self) {
        if let Some(s) = &mut self.stipple {
            s.reset();
        }
    }

    /// A point, smooth or not (the polygon stipple does not apply to points).
    fn point(&mut self, w: &WinVertex) {
        let ds = self.ds;
        if let Some(p) = &self.probe {
            p.other_primitive();
        }
        if let Dest::Whole(fb) = &mut self.dest {
            if ds.point_smooth {
                let target = Target {
                    polygon_stipple: None,
                    ..self.target
                };
                smooth::draw_aa_point::<D, B>(
                    fb,
                    &target,
                    ds.rect,
                    w,
                    ds.point_size,
                    ds.perspective,
                );
            } else {
                draw_point::<D, B>(fb, &self.target, ds.rect, w, ds.point_size);
            }
        }
    }

    /// A line in window coordinates, cut by the line stipple when it is on, each piece
    /// smooth or not.
    fn window_line(&mut self, a: &WinVertex, b: &WinVertex, flat: Option<[f32; 4]>) {
        match self.stipple.take() {
            Some(mut s) => {
                s.segments(a, b, |p, q| self.raster_line(p, q, flat));
                self.stipple = Some(s);
            }
            None => self.raster_line(a, b, flat),
        }
    }

    fn raster_line(&mut self, a: &WinVertex, b: &WinVertex, flat: Option<[f32; 4]>) {
        let ds = self.ds;
        if let Some(p) = &self.probe {
            p.other_primitive();
        }
        if let Dest::Whole(fb) = &mut self.dest {
            if ds.line_smooth {
                let target = Target {
                    polygon_stipple: None,
                    ..self.target
                };
                smooth::draw_aa_line::<D, B>(
                    fb,
                    &target,
                    ds.rect,
                    a,
                    b,
                    ds.line_width,
                    ds.perspective,
                    flat,
                );
            } else {
                draw_line::<D, B>(
                    fb,
                    &self.target,
                    ds.rect,
                    a,
                    b,
                    ds.line_width,
                    ds.perspective,
                    flat,
                );
            }
        }
    }

    fn run(&mut self, prims: &Assembled, verts: &[Vertex]) {
        let planes = &self.ds.planes;
        for &i in &prims.points {
            if planes.outcode(&verts[i]) == 0 {
                let w = self.ds.window(&verts[i], 0);
                self.point(&w);
            }
        }
        for (k, &(a, b, pv)) in prims.lines.iter().enumerate() {
            // The stipple restarts at each independent line and at the start of a strip
            // or loop (Mesa's DRAW_PIPE_RESET_STIPPLE).
            if k == 0 || self.mode == GL_LINES {
                self.reset_stipple();
            }
            let flat = (self.ds.shading == Shading::Flat)
                .then(|| color_of(&verts[pv], 0, self.ds.separate_specular));
            self.line(&verts[a], &verts[b], flat, 0.0);
        }
        let mut poly = Vec::new();
        let mut edges = Vec::new();
        let outcodes: Vec<u32> = if prims.tris.is_empty() {
            Vec::new()
        } else {
            verts.iter().map(|v| planes.outcode(v)).collect()
        };
        for (k, t) in prims.tris.iter().enumerate() {
            // The stipple of polygon outlines restarts at each triangle, at each quad, or
            // once for a polygon, as Mesa's primitive decomposition flags them.
            let restart = match self.mode {
                GL_QUADS | GL_QUAD_STRIP => k % 2 == 0,
                GL_POLYGON => k == 0,
                _ => true,
            };
            let tri = [&verts[t.v[0]], &verts[t.v[1]], &verts[t.v[2]]];
            let codes = t.v.map(|i| outcodes[i]);
            if codes[0] & codes[1] & codes[2] != 0 {
                continue;
            }
            // An edge is drawn in GL_LINE/GL_POINT mode when it is a boundary edge and
            // the edge flag of the vertex it starts from is set (GL 1.5 section 2.6.2;
            // Mesa applies the flags to every triangle primitive).
            let t_edges: [bool; 3] = std::array::from_fn(|i| t.edges[i] && tri[i].edge);
            let provoking = &verts[t.provoking];
            let mask = codes[0] | codes[1] | codes[2];
            if mask == 0 {
                self.triangle(tri, t_edges, provoking, restart);
                continue;
            }
            poly.clear();
            poly.extend(tri.iter().map(|v| **v));
            edges.clear();
            edges.extend_from_slice(&t_edges);
            clip_polygon(planes, mask, &mut poly, &mut edges);
            // Mesa's clipper emits the clipped polygon as the fan v(i) v(i+1) v0
            // (`emit_poly` in `draw_pipe_clip.c`, last-vertex convention).
            for i in 1..poly.len().saturating_sub(1) {
                let fan = [&poly[i], &poly[i + 1], &poly[0]];
                let n = poly.len();
                let e = [edges[i], i == n - 2 && edges[n - 1], i == 1 && edges[0]];
                // The clipper's polygon restarts the stipple at its first triangle.
                self.triangle(fan, e, provoking, i == 1);
            }
        }
    }

    fn line(&mut self, a: &Vertex, b: &Vertex, flat: Option<[f32; 4]>, z_offset: f32) {
        let planes = &self.ds.planes;
        let mask = planes.outcode(a) | planes.outcode(b);
        let (a, b) = if mask == 0 {
            (*a, *b)
        } else {
            match clip_line(planes, mask, a, b) {
                Some(ab) => ab,
                None => return,
            }
        };
        let mut wa = self.ds.window(&a, 0);
        let mut wb = self.ds.window(&b, 0);
        wa.pos[2] += z_offset;
        wb.pos[2] += z_offset;
        self.window_line(&wa, &wb, flat);
    }

    /// A triangle inside every clip plane, with boundary-edge flags and the provoking
    /// vertex; `restart` when an outline drawn for it restarts the line stipple.
    fn triangle(&mut self, tri: [&Vertex; 3], edges: [bool; 3], provoking: &Vertex, restart: bool) {
        let ds = self.ds;
        let win = tri.map(|v| ds.tri_window(v));
        if let Some(p) = &self.probe {
            self.listed = p.list(probe::ListedTriangle {
                window: win.map(|w| [w.pos[0], w.y_down, w.pos[2]]),
                colors: tri.map(|v| color_of(v, 0, ds.separate_specular)),
                face: None,
            });
        }
        // llvmpipe snaps in its y-down framebuffer frame; mirroring the snapped integer
        // back to y-up is exact, mirroring the float first is not (setup::snap_y_down).
        let fixed = win.map(|w| (snap(w.pos[0]), snap_y_down(w.y_down, ds.fb_height)));
        let area = fixed_area(&fixed);
        let (face, color_face) = if ds.draw_offsets() {
            // The draw module's pipeline decides the face before llvmpipe snaps:
            // from the float determinant of the window positions (`draw_pipe_cull.c`,
            // `draw_pipe_unfilled.c`, `draw_pipe_twoside.c`), so a triangle that
            // snaps to zero area still gets its unfilled mode.
            let Some(faces) = pipeline_faces(ds, &win, area) else {
                return;
            };
            faces
        } else {
            if area == 0 {
                return;
            }
            let front = (area > 0) == ds.front_ccw;
            let face = usize::from(!front);
            if ds.cull[face] {
                return;
            }
            (face, if ds.two_side { face } else { 0 })
        };
        if let Some(p) = &self.probe {
            let colors = tri.map(|v| color_of(v, color_face, ds.separate_specular));
            p.set_face(self.listed, face, colors);
        }
        let fill = ds.fill[face];
        let cov = if fill == FillMode::Fill {
            let Some(cov) = coverage(fixed, area, ds.rect, ds.fb_height as i64 - 1) else {
                return;
            };
            Some(cov)
        } else {
            None
        };
        let offset_index = match fill {
            FillMode::Fill => 0,
            FillMode::Line => 1,
            FillMode::Point => 2,
        };
        let mut win = win;
        // Polygon offset (GL 1.5 section 3.5.5), where Mesa computes it: in the draw
        // module's offset stage, per vertex, when it runs the pipeline for the state
        // (`draw_pipe_offset.c`), otherwise in llvmpipe's triangle setup, per fragment.
        let mut z_bias = 0.0;
        let mut z_offset = 0.0;
        if let Some((factor, units)) = ds.offset[offset_index] {
            if ds.draw_offsets() {
                z_offset =
                    setup::draw_offset(&win.map(|w| [w.pos[0], w.y_down, w.pos[2]]), factor, units);
                for w in &mut win {
                    w.pos[2] = setup::saturate(w.pos[2] + z_offset);
                }
            } else if fill == FillMode::Fill {
                let o = setup_order(area).map(|i| [win[i].pos[0], win[i].y_down, win[i].pos[2]]);
                z_bias = setup::setup_offset(&o, factor, units);
            }
        }
        // Filled triangles are set up in llvmpipe's vertex order and y-down frame
        // (the plane arithmetic in `setup`).
        let order = setup_order(area);
        let stri = order.map(|i| tri[i]);
        let swin = order.map(|i| win[i]);
        let emitted = tri;
        let (tri, win) = (stri, swin);
        let offset_z = |z: f32| {
            if ds.offset[offset_index].is_some() {
                setup::saturate(z + z_offset)
            } else {
                z
            }
        };
        let flat = (ds.shading == Shading::Flat)
            .then(|| color_of(provoking, color_face, ds.separate_specular));
        match fill {
            FillMode::Fill => {
                let Some(cov) = cov else { return };
                let Some(basis) = PlaneBasis::new(win.map(|w| [w.pos[0], w.y_down])) else {
                    return;
                };
                let mut z = basis.plane(win.map(|w| w.pos[2]));
                z.bias = z_bias;
                if ds.profile == Profile::Fast
                    && ds.polygon_stipple.is_none()
                    && ds.shading != Shading::Phong
                    && !ds.separate_specular
                {
                    let colors = match flat {
                        Some(c) => [c; 3],
                        None => tri.map(|v| v.color[color_face]),
                    };
                    return self.smooth_fast(&cov, &z, &basis, colors);
                }
                match ds.shading {
                    Shading::Flat => self.fill(&cov, &z, Flat::new(flat.unwrap_or_default())),
                    Shading::Phong => {
                        if ds.lights.is_none() {
                            return;
                        }
                        let inv_w = basis.plane(win.map(|w| w.inv_w));
                        let pl = |f: &dyn Fn(&Vertex) -> f32| {
                            basis.plane([
                                f(tri[0]) * win[0].inv_w,
                                f(tri[1]) * win[1].inv_w,
                                f(tri[2]) * win[2].inv_w,
                            ])
                        };
                        let shader = Shaded::Phong(PhongPlanes {
                            eye: [pl(&|v| v.eye[0]), pl(&|v| v.eye[1]), pl(&|v| v.eye[2])],
                            normal: [
                                pl(&|v| v.normal[0]),
                                pl(&|v| v.normal[1]),
                                pl(&|v| v.normal[2]),
                            ],
                            inv_w,
                            face: color_face,
                        });
                        self.fill(&cov, &z, shader);
                    }
                    Shading::Smooth => {
                        let primary = |c: [[f32; 4]; 3]| -> [[f32; 3]; 4] {
                            std::array::from_fn(|ch| [c[0][ch], c[1][ch], c[2][ch]])
                        };
                        let cols = primary(tri.map(|v| v.color[color_face]));
                        let specs = primary(tri.map(|v| {
                            let s = v.spec[color_face];
                            [s[0], s[1], s[2], 0.0]
                        }));
                        if ds.profile == Profile::Reference && !ds.separate_specular {
                            let p64 = win.map(|w| [f64::from(w.pos[0]), f64::from(w.y_down)]);
                            let iw = tri.map(|v| 1.0 / f64::from(v.clip[3]));
                            let inv_w = Plane64::through(p64, iw);
                            let color = cols.map(|a| {
                                Plane64::through(
                                    p64,
                                    [
                                        f64::from(a[0]) * iw[0],
                                        f64::from(a[1]) * iw[1],
                                        f64::from(a[2]) * iw[2],
                                    ],
                                )
                            });
                            if let (Some(inv_w), [Some(r), Some(g), Some(b), Some(a)]) =
                                (inv_w, color)
                            {
                                self.fill(
                                    &cov,
                                    &z,
                                    Reference {
                                        color: [r, g, b, a],
                                        inv_w,
                                    },
                                );
                                return;
                            }
                        }
                        if ds.perspective {
                            let inv_w = basis.plane(win.map(|w| w.inv_w));
                            let per = |c: [[f32; 3]; 4]| Perspective {
                                color: c.map(|a| {
                                    basis.plane([
                                        a[0] * win[0].inv_w,
                                        a[1] * win[1].inv_w,
                                        a[2] * win[2].inv_w,
                                    ])
                                }),
                                inv_w,
                            };
                            if ds.separate_specular {
                                self.fill(
                                    &cov,
                                    &z,
                                    WithSecondary {
                                        primary: per(cols),
                                        secondary: per(specs),
                                    },
                                );
                            } else {
                                let shader = per(cols);
                                match shader.constant() {
                                    Some(c) => self.fill(&cov, &z, Flat::new(c)),
                                    None => self.fill(&cov, &z, shader),
                                }
                            }
                        } else {
                            let aff = |c: [[f32; 3]; 4]| Affine(c.map(|a| basis.plane(a)));
                            if ds.separate_specular {
                                self.fill(
                                    &cov,
                                    &z,
                                    WithSecondary {
                                        primary: aff(cols),
                                        secondary: aff(specs),
                                    },
                                );
                            } else {
                                let shader = aff(cols);
                                match shader.constant() {
                                    Some(c) => self.fill(&cov, &z, Flat::new(c)),
                                    None => self.fill(&cov, &z, shader),
                                }
                            }
                        }
                    }
                }
            }
            FillMode::Line => {
                if restart {
                    self.reset_stipple();
                }
                // Mesa's unfilled stage draws the edges v2v0, v0v1, v1v2 in that order,
                // which decides the colour where two edges share a pixel and the
                // stipple's progress around the outline.
                for i in [2, 0, 1] {
                    if !edges[i] {
                        continue;
                    }
                    let (a, b) = (emitted[i], emitted[(i + 1) % 3]);
                    let mut wa = ds.window(a, color_face);
                    let mut wb = ds.window(b, color_face);
                    wa.pos[2] = offset_z(wa.pos[2]);
                    wb.pos[2] = offset_z(wb.pos[2]);
                    self.window_line(&wa, &wb, flat);
                }
            }
            FillMode::Point => {
                for (i, &edge) in edges.iter().enumerate() {
                    if !edge {
                        continue;
                    }
                    let mut w = ds.window(emitted[i], color_face);
                    w.pos[2] = offset_z(w.pos[2]);
                    if let Some(c) = flat {
                        // The provoking vertex's colours, summed already.
                        w.color = c;
                        w.secondary = [0.0; 3];
                    }
                    self.point(&w);
                }
            }
        }
    }

    /// A flat- or smooth-shaded triangle (vertex colours `colors`, all the provoking
    /// vertex's for flat shading) the `fast` profile's way (`GL_FASTEST`, GL 1.5
    /// sections 3.5.1 and 5.6): equal vertex colours as one colour, others
    /// screen-linear and stepped in fixed point.
    #[inline(never)]
    fn smooth_fast(
        &mut self,
        cov: &setup::Coverage,
        z: &Plane,
        basis: &PlaneBasis,
        colors: [[f32; 4]; 3],
    ) {
        let cols: [[f32; 3]; 4] =
            std::array::from_fn(|ch| [colors[0][ch], colors[1][ch], colors[2][ch]]);
        if let Some(c) = fast::uniform_color(&cols) {
            return self.fill(cov, z, Shaded::FastFlat(c));
        }
        let planes = cols.map(|a| basis.plane(a));
        self.fill(cov, z, Shaded::FastFixed(fast::FixedAffine::new(planes)));
    }

    /// A set-up filled triangle: recorded into the bins, or drawn at once.
    fn fill(&mut self, cov: &setup::Coverage, z: &Plane, shaded: impl Into<Shaded>) {
        let shaded = shaded.into();
        match &mut self.dest {
            Dest::Whole(fb) => binned::raster_triangle::<D, B>(
                &mut Rows::whole(fb),
                &self.target,
                cov,
                z,
                &shaded,
                self.ds.lights.as_ref(),
                self.probe.as_deref().map(|p| (p, self.listed)),
            ),
            Dest::Record(r) => r.push(SetupTriangle {
                cov: *cov,
                z: *z,
                shaded,
            }),
        }
    }
}
