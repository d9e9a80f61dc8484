//! Random valid call streams over the modelled state space.
//!
//! A stream is a list of `.glt` lines built from *parts*: the projection, the
//! modelview, the viewport, global state, lighting, and a few draws with state changes
//! between them. Each part is a function of the generator that writes its calls and
//! records the [`Feature`]s it used; a feature landing later (vertex arrays, display
//! lists, stipples, attribute stacks) is one more part in [`Gen::state_parts`] or one more
//! kind of draw in [`Gen::draw`].
//!
//! Corners where minigl deliberately follows the GL specification instead of Mesa 22.3
//! (the README's "Where minigl deliberately differs") are avoided by construction,
//! each at the place it arises, with the reason: `glColorMaterial(GL_BACK)` alone,
//! `GL_NORMALIZE` of normals beyond 1e±20, subnormal and near-overflow coordinates,
//! user clip planes under a singular projection (Mesa clips in clip coordinates through
//! the inverse projection), `glMaterial` inside `glBegin` of a connected primitive (Mesa
//! splits the primitive where the vertex format grows),
//! viewports beyond ±32768, integer queries of matrices, offset enables for modes not
//! drawn (Mesa offsets filled polygons when only `GL_POLYGON_OFFSET_LINE`/`POINT` is
//! enabled), nine-vertex `GL_TRIANGLES` draws (llvmpipe drops the first two
//! triangles when the last one's vertices share one window y, `lp_setup_analyse_triangles`),
//! and three- and four-component colours in one stream (Mesa's vbo module gives a batch
//! of vertices the colour size of its last colour call, `vbo_exec_fixup_vertex`, so a
//! `glColor3` after a `glColor4` gives every vertex of the batch alpha 1; GL 1.5 section
//! 2.7 keeps each vertex's alpha).

use super::features::{Feature, Features};
use std::fmt::Write as _;

/// A small, fast, reproducible random source (SplitMix64).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// The source for `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x9E37_79B9_7F4A_7C15)
    }
    /// 64 random bits.
    pub fn bits(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: u64) -> u64 {
        self.bits() % n.max(1)
    }
    /// Uniform in `lo..=hi`.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as u64) as i64
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.bits() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// One of `items`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }
}

/// A generated stream: its size, its `.glt` lines and the features it uses.
#[derive(Clone, Debug)]
pub struct Generated {
    /// Framebuffer width and height.
    pub size: (u32, u32),
    /// The calls, one `.glt` line each (without the `@size` line).
    pub lines: Vec<String>,
    /// The features used.
    pub features: Features,
}

impl Generated {
    /// The stream as `.glt` text.
    pub fn text(&self) -> String {
        let mut s = format!("@size {} {}\n", self.size.0, self.size.1);
        for l in &self.lines {
            s.push_str(l);
            s.push('\n');
        }
        s
    }
}

/// A float as `.glt` writes it: the shortest text that reads back as the same `f32`.
pub fn num(v: f64) -> String {
    let f = v as f32;
    if f == f.trunc() && f.abs() < 1e7 {
        format!("{}", f as i64)
    } else {
        format!("{f}")
    }
}

/// The window size a stream draws into: fixed, or drawn per stream.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeChoice {
    /// Always this size.
    Fixed(u32, u32),
    /// 1x1 to 2048x2048, log-uniform, non-square sometimes.
    Random,
}

/// Default window size of a stream.
pub const DEFAULT_SIZE: (u32, u32) = (64, 64);

/// What the projection part chose, which the geometry must fit.
#[derive(Clone, Copy, Debug, PartialEq)]
enum View {
    /// glOrtho-like: geometry in about [-1, 1]^3.
    Box,
    /// Perspective: eye looking down -z, geometry around z = -dist.
    Persp { dist: f64 },
    /// glOrtho(0, w, 0, h): window coordinates, for pixel-grid vertices.
    Pixels,
}

/// The generator of one stream.
pub struct Gen {
    rng: Rng,
    size: (u32, u32),
    lines: Vec<String>,
    features: Features,
    view: View,
    /// Coordinate scale of the geometry (tiny, huge), compensated in the modelview.
    coord_scale: f64,
    lighting: bool,
    normalize: bool,
    polygon_modes: bool,
    offset_fill: bool,
    flat: bool,
    /// Vertices of the GL_TRIANGLES draws since the last flush (nine-vertex quirk).
    tri_run: usize,
    /// This stream's colours have four components (module documentation).
    rgba: bool,
    /// The projection matrix is singular.
    singular_projection: bool,
}

/// Modes of `glBegin`, with their feature.
const MODES: [(&str, Feature); 10] = [
    ("GL_POINTS", Feature::Points),
    ("GL_LINES", Feature::Lines),
    ("GL_LINE_STRIP", Feature::LineStrip),
    ("GL_LINE_LOOP", Feature::LineLoop),
    ("GL_TRIANGLES", Feature::Triangles),
    ("GL_TRIANGLE_STRIP", Feature::TriangleStrip),
    ("GL_TRIANGLE_FAN", Feature::TriangleFan),
    ("GL_QUADS", Feature::Quads),
    ("GL_QUAD_STRIP", Feature::QuadStrip),
    ("GL_POLYGON", Feature::Polygon),
];

const DEPTH_FUNCS: [&str; 8] = [
    "GL_NEVER",
    "GL_LESS",
    "GL_EQUAL",
    "GL_LEQUAL",
    "GL_GREATER",
    "GL_NOTEQUAL",
    "GL_GEQUAL",
    "GL_ALWAYS",
];

const BLEND_SRC: [&str; 9] = [
    "GL_ZERO",
    "GL_ONE",
    "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR",
    "GL_SRC_ALPHA",
    "GL_ONE_MINUS_SRC_ALPHA",
    "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA",
    "GL_SRC_ALPHA_SATURATE",
];
/// The constant-colour blend factors (GL 1.4).
const BLEND_CONSTANT: [&str; 4] = [
    "GL_CONSTANT_COLOR",
    "GL_ONE_MINUS_CONSTANT_COLOR",
    "GL_CONSTANT_ALPHA",
    "GL_ONE_MINUS_CONSTANT_ALPHA",
];
const BLEND_EQUATIONS: [&str; 5] = [
    "GL_FUNC_ADD",
    "GL_FUNC_SUBTRACT",
    "GL_FUNC_REVERSE_SUBTRACT",
    "GL_MIN",
    "GL_MAX",
];
/// The comparison functions (`glAlphaFunc`, `glDepthFunc`).
pub(crate) const COMPARISONS: [&str; 8] = [
    "GL_NEVER",
    "GL_LESS",
    "GL_EQUAL",
    "GL_LEQUAL",
    "GL_GREATER",
    "GL_NOTEQUAL",
    "GL_GEQUAL",
    "GL_ALWAYS",
];
/// The logic ops of `glLogicOp` (GL 1.5 Table 4.5), in value order.
pub(crate) const LOGIC_OPS: [&str; 16] = [
    "GL_CLEAR",
    "GL_AND",
    "GL_AND_REVERSE",
    "GL_COPY",
    "GL_AND_INVERTED",
    "GL_NOOP",
    "GL_XOR",
    "GL_OR",
    "GL_NOR",
    "GL_EQUIV",
    "GL_INVERT",
    "GL_OR_REVERSE",
    "GL_COPY_INVERTED",
    "GL_OR_INVERTED",
    "GL_NAND",
    "GL_SET",
];
/// A group pushed and the change made to it before the pop.
const ATTRIB_CHANGES: [(&str, &str); 5] = [
    ("GL_ENABLE_BIT", "glEnable GL_CULL_FACE"),
    ("GL_CURRENT_BIT", "glColor4f 1 0 1 0.5"),
    ("GL_POLYGON_BIT", "glPolygonMode GL_FRONT_AND_BACK GL_LINE"),
    ("GL_VIEWPORT_BIT|GL_SCISSOR_BIT", "glViewport 0 0 3 3"),
    ("GL_ALL_ATTRIB_BITS", "glDisable GL_DEPTH_TEST"),
];
const BLEND_DST: [&str; 8] = [
    "GL_ZERO",
    "GL_ONE",
    "GL_SRC_COLOR",
    "GL_ONE_MINUS_SRC_COLOR",
    "GL_SRC_ALPHA",
    "GL_ONE_MINUS_SRC_ALPHA",
    "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA",
];

/// Generates stream number `index` of the run with seed `seed`.
pub fn generate(seed: u64, size: SizeChoice) -> Generated {
    let mut rng = Rng::new(seed);
    let size = match size {
        SizeChoice::Fixed(w, h) => (w, h),
        SizeChoice::Random => {
            let side =
                |r: &mut Rng| (2f64.powf(r.range(0.0, 11.0))).round().clamp(1.0, 2048.0) as u32;
            let w = side(&mut rng);
            let h = if rng.chance(0.6) { w } else { side(&mut rng) };
            (w, h)
        }
    };
    let mut g = Gen {
        rng,
        size,
        lines: Vec::new(),
        features: Features::default(),
        view: View::Box,
        coord_scale: 1.0,
        lighting: false,
        normalize: false,
        polygon_modes: false,
        offset_fill: false,
        flat: false,
        tri_run: 0,
        rgba: false,
        singular_projection: false,
    };
    g.rgba = g.rng.chance(0.5);
    if size != DEFAULT_SIZE {
        g.features.add(Feature::WindowSize);
    }
    g.stream();
    Generated {
        size: g.size,
        lines: g.lines,
        features: g.features,
    }
}

impl Gen {
    fn line(&mut self, s: impl Into<String>) {
        self.lines.push(s.into());
    }
    fn use_(&mut self, f: Feature) {
        self.features.add(f);
    }
    fn f(&mut self, lo: f64, hi: f64) -> String {
        num(self.rng.range(lo, hi))
    }
    fn color4(&mut self) -> String {
        let c: Vec<String> = (0..4).map(|_| self.f(0.0, 1.0)).collect();
        c.join(" ")
    }

    fn stream(&mut self) {
        // Clearing (the initial buffers are colour 0, depth 1 without it).
        if self.rng.chance(0.9) {
            let c = format!(
                "glClearColor {} {} {} {}",
                self.f(0.0, 0.5),
                self.f(0.0, 0.5),
                self.f(0.0, 0.5),
                self.f(0.5, 1.0)
            );
            self.line(c);
            if self.rng.chance(0.2) {
                let d = self.f(0.3, 1.0);
                self.line(format!("glClearDepth {d}"));
            }
            self.line("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT");
        } else {
            self.use_(Feature::NoClear);
        }
        self.projection();
        self.modelview();
        self.viewport();
        for part in Self::state_parts() {
            part(self);
        }
        if self.rng.chance(0.45) {
            self.lighting_part();
        }
        let draws = if self.rng.chance(0.5) {
            1
        } else {
            self.rng.int(2, 4)
        };
        if draws > 1 {
            self.use_(Feature::SeveralDraws);
        }
        for i in 0..draws {
            if i > 0 && self.rng.chance(0.5) {
                self.use_(Feature::StateBetweenDraws);
                self.between_draws();
            }
            self.draw();
        }
        if self.rng.chance(0.1) {
            self.use_(Feature::Queries);
            self.line("glGetError");
            let q = self.rng.pick(&[
                "glGetFloatv GL_CURRENT_COLOR",
                "glGetIntegerv GL_VIEWPORT",
                "glGetBooleanv GL_DEPTH_TEST",
                "glGetFloatv GL_DEPTH_RANGE",
            ]);
            self.line(q);
        }
    }

    /// The parts of global state, each independently likely. A feature landing later
    /// adds its part here.
    fn state_parts() -> &'static [fn(&mut Gen)] {
        &[
            Gen::shading_part,
            Gen::depth_part,
            Gen::cull_part,
            Gen::polygon_part,
            Gen::clip_part,
            Gen::scissor_part,
            Gen::mask_part,
            Gen::blend_part,
            Gen::size_part,
            Gen::stipple_part,
            Gen::smooth_part,
            Gen::alpha_part,
            Gen::logic_op_part,
            Gen::attrib_part,
        ]
    }

    fn projection(&mut self) {
        self.line("glMatrixMode GL_PROJECTION");
        self.line("glLoadIdentity");
        let r = self.rng.below(100);
        if r < 30 {
            self.use_(Feature::Ortho);
            let (a, b) = (self.rng.range(0.8, 2.0), self.rng.range(0.8, 2.0));
            let (n, f) = if self.rng.chance(0.15) {
                (1.5, -1.5)
            } else {
                (-self.rng.range(1.0, 2.0), self.rng.range(1.0, 2.0))
            };
            let (l, r, bo, t) = if self.rng.chance(0.1) {
                (a, -a, b, -b) // mirrored
            } else {
                (-a, a, -b, b)
            };
            self.line(format!(
                "glOrtho {} {} {} {} {} {}",
                num(l),
                num(r),
                num(bo),
                num(t),
                num(n),
                num(f)
            ));
        } else if r < 50 {
            self.use_(Feature::Frustum);
            let n = self.rng.range(0.5, 2.0);
            let f = n + self.rng.range(1.0, 8.0);
            let a = self.rng.range(0.3, 1.0) * n;
            let b = self.rng.range(0.3, 1.0) * n;
            let dx = self.rng.range(-0.2, 0.2) * n;
            self.line(format!(
                "glFrustum {} {} {} {} {} {}",
                num(-a + dx),
                num(a + dx),
                num(-b),
                num(b),
                num(n),
                num(f)
            ));
            // Geometry of half-size about 1 at distance dist fits when a/n ~ 1/dist.
            self.view = View::Persp {
                dist: (n / a.max(b)).max(n + 1.0).min(f - 0.5),
            };
        } else if r < 62 {
            self.use_(Feature::Perspective);
            let fovy = self.rng.range(20.0, 100.0);
            let aspect = self.rng.range(0.5, 2.0);
            let n = self.rng.range(0.2, 2.0);
            let f = n + self.rng.range(2.0, 20.0);
            self.line(format!(
                "gluPerspective {} {} {} {}",
                num(fovy),
                num(aspect),
                num(n),
                num(f)
            ));
            let half = (fovy.to_radians() / 2.0).tan();
            self.view = View::Persp {
                dist: (1.3 / half).max(n + 1.0).min(f - 0.5),
            };
        } else if r < 72 {
            self.use_(Feature::LoadMatrixProjective);
            // A frustum-like matrix with perturbed terms (column-major), w from -z.
            let n = self.rng.range(0.5, 2.0);
            let f = n + self.rng.range(2.0, 10.0);
            let mut m = [0.0; 16];
            m[0] = n * self.rng.range(0.7, 1.5);
            m[5] = n * self.rng.range(0.7, 1.5);
            m[8] = self.rng.range(-0.3, 0.3);
            m[9] = self.rng.range(-0.3, 0.3);
            m[10] = -(f + n) / (f - n);
            m[11] = -1.0 + self.rng.range(-0.05, 0.05);
            m[14] = -2.0 * f * n / (f - n);
            m[3] = self.rng.range(-0.1, 0.1);
            m[7] = self.rng.range(-0.1, 0.1);
            m[15] = self.rng.range(-0.2, 0.2);
            self.load_matrix(&m);
            self.view = View::Persp {
                dist: n + (f - n) * 0.3,
            };
        } else if r < 77 {
            self.use_(Feature::LoadMatrixDegenerate);
            self.singular_projection = true;
            let mut m = [0.0; 16];
            m[0] = 1.0;
            m[5] = 1.0;
            m[10] = 1.0;
            m[15] = 1.0;
            match self.rng.below(3) {
                0 => m[10] = 0.0, // flattens z
                1 => {
                    m[4] = m[0]; // y follows x: a line of the plane
                    m[5] = 0.0;
                }
                _ => m[0] = 0.0,
            }
            self.load_matrix(&m);
        } else if r < 85 {
            self.use_(Feature::Ortho);
            self.use_(Feature::PixelGrid);
            let (w, h) = self.size;
            self.line(format!("glOrtho 0 {w} 0 {h} -1 1"));
            self.view = View::Pixels;
        }
        // else: identity projection.
    }

    fn load_matrix(&mut self, m: &[f64; 16]) {
        let vals: Vec<String> = m.iter().map(|v| num(*v)).collect();
        self.line(format!("glLoadMatrixf {}", vals.join(" ")));
    }

    fn modelview(&mut self) {
        self.line("glMatrixMode GL_MODELVIEW");
        self.line("glLoadIdentity");
        if let View::Persp { dist } = self.view {
            self.line(format!("glTranslatef 0 0 {}", num(-dist)));
        }
        if self.view == View::Pixels {
            return;
        }
        if self.rng.chance(0.1) {
            self.use_(Feature::TinyCoords);
            self.coord_scale = 10f64.powf(-self.rng.range(2.0, 5.0));
        } else if self.rng.chance(0.1) {
            self.use_(Feature::HugeCoords);
            self.coord_scale = 10f64.powf(self.rng.range(2.0, 5.0));
        }
        if self.coord_scale != 1.0 {
            let s = num(1.0 / self.coord_scale);
            self.line(format!("glScalef {s} {s} {s}"));
        }
        if self.rng.chance(0.4) {
            self.use_(Feature::ModelviewTransform);
            let angle = self.f(-360.0, 360.0);
            let axis = if self.rng.chance(0.3) {
                self.rng.pick(&["1 0 0", "0 1 0", "0 0 1"]).to_string()
            } else {
                format!(
                    "{} {} {}",
                    self.f(-1.0, 1.0),
                    self.f(-1.0, 1.0),
                    self.f(-1.0, 1.0)
                )
            };
            self.line(format!("glRotatef {angle} {axis}"));
            if self.rng.chance(0.5) {
                let t = format!(
                    "glTranslatef {} {} {}",
                    self.f(-0.3, 0.3),
                    self.f(-0.3, 0.3),
                    self.f(-0.3, 0.3)
                );
                self.line(t);
            }
            if self.rng.chance(0.3) {
                let s = format!(
                    "glScalef {} {} {}",
                    self.f(0.5, 1.5),
                    num(self.rng.range(0.5, 1.5) * if self.rng.chance(0.2) { -1.0 } else { 1.0 }),
                    self.f(0.5, 1.5)
                );
                self.line(s);
            }
        }
        if self.rng.chance(0.1) {
            self.use_(Feature::LoadMatrixModelview);
            let mut m = [0.0; 16];
            for (i, v) in m.iter_mut().enumerate() {
                *v = if i % 5 == 0 { 1.0 } else { 0.0 } + self.rng.range(-0.3, 0.3);
            }
            m[3] = 0.0;
            m[7] = 0.0;
            m[11] = 0.0;
            m[15] = 1.0;
            let vals: Vec<String> = m.iter().map(|v| num(*v)).collect();
            self.line(format!("glMultMatrixf {}", vals.join(" ")));
        }
    }

    fn viewport(&mut self) {
        if self.view == View::Pixels || !self.rng.chance(0.2) {
            return;
        }
        self.use_(Feature::Viewport);
        let (w, h) = (i64::from(self.size.0), i64::from(self.size.1));
        // Viewports stay within +-32768 (Mesa clamps beyond, GL 1.5 does not).
        let x = self.rng.int(-w / 2, w / 2);
        let y = self.rng.int(-h / 2, h / 2);
        let vw = self.rng.int(1, w * 3 / 2 + 1);
        let vh = self.rng.int(1, h * 3 / 2 + 1);
        self.line(format!("glViewport {x} {y} {vw} {vh}"));
    }

    fn shading_part(&mut self) {
        if self.rng.chance(0.3) {
            self.flat = true;
            self.line("glShadeModel GL_FLAT");
        }
    }

    fn depth_part(&mut self) {
        if self.rng.chance(0.5) {
            self.use_(Feature::DepthTest);
            self.line("glEnable GL_DEPTH_TEST");
            if self.rng.chance(0.5) {
                self.use_(Feature::DepthFunc);
                let f = self.rng.pick(&DEPTH_FUNCS);
                self.line(format!("glDepthFunc {f}"));
            }
            if self.rng.chance(0.15) {
                self.use_(Feature::DepthMask);
                self.line("glDepthMask GL_FALSE");
            }
        }
        if self.rng.chance(0.12) {
            self.use_(Feature::DepthRange);
            let (n, f) = (self.rng.range(0.0, 1.0), self.rng.range(0.0, 1.0));
            self.line(format!("glDepthRange {} {}", num(n), num(f)));
        }
    }

    fn cull_part(&mut self) {
        if self.rng.chance(0.2) {
            self.use_(Feature::Cull);
            self.line("glEnable GL_CULL_FACE");
            let f = self.rng.pick(&["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]);
            self.line(format!("glCullFace {f}"));
        }
        if self.rng.chance(0.2) {
            self.use_(Feature::FrontFaceCw);
            self.line("glFrontFace GL_CW");
        }
    }

    fn polygon_part(&mut self) {
        if self.rng.chance(0.15) {
            self.polygon_modes = true;
            for face in ["GL_FRONT", "GL_BACK"] {
                let m = self.rng.pick(&["GL_FILL", "GL_LINE", "GL_POINT"]);
                match m {
                    "GL_LINE" => self.use_(Feature::PolygonModeLine),
                    "GL_POINT" => self.use_(Feature::PolygonModePoint),
                    _ => {}
                }
                self.line(format!("glPolygonMode {face} {m}"));
            }
        }
        if self.rng.chance(0.12) {
            self.use_(Feature::PolygonOffset);
            let (f, u) = (self.f(-2.0, 4.0), self.f(-4.0, 8.0));
            self.line(format!("glPolygonOffset {f} {u}"));
            // GL_POLYGON_OFFSET_LINE/POINT only with _FILL: Mesa 22.3 offsets filled
            // polygons whenever any of the three is enabled (its rasterizer state keeps
            // the offset for llvmpipe's setup), GL 1.5 section 3.5.5 only for _FILL.
            self.offset_fill = true;
            self.line("glEnable GL_POLYGON_OFFSET_FILL");
            if self.rng.chance(0.5) {
                self.line("glEnable GL_POLYGON_OFFSET_LINE");
            }
            if self.rng.chance(0.5) {
                self.line("glEnable GL_POLYGON_OFFSET_POINT");
            }
        }
    }

    fn clip_part(&mut self) {
        // Not with a singular projection: Mesa clips against the planes carried into
        // clip coordinates by the inverse projection, which does not exist there;
        // GL 1.5 section 2.12 clips in eye coordinates.
        if !self.singular_projection && self.rng.chance(0.15) {
            self.use_(Feature::ClipPlane);
            for i in 0..self.rng.int(1, 3) {
                let p = format!(
                    "glClipPlane GL_CLIP_PLANE{i} {} {} {} {}",
                    self.f(-1.0, 1.0),
                    self.f(-1.0, 1.0),
                    self.f(-1.0, 1.0),
                    num(self.rng.range(-0.3, 0.6) / self.coord_scale)
                );
                self.line(p);
                self.line(format!("glEnable GL_CLIP_PLANE{i}"));
            }
        }
    }

    fn scissor_part(&mut self) {
        if self.rng.chance(0.12) {
            self.use_(Feature::Scissor);
            let (w, h) = (i64::from(self.size.0), i64::from(self.size.1));
            let (x, y) = (self.rng.int(-2, w - 1), self.rng.int(-2, h - 1));
            let (sw, sh) = (self.rng.int(0, w), self.rng.int(0, h));
            self.line(format!("glScissor {x} {y} {sw} {sh}"));
            self.line("glEnable GL_SCISSOR_TEST");
        }
    }

    fn mask_part(&mut self) {
        if self.rng.chance(0.08) {
            self.use_(Feature::ColorMask);
            let b: Vec<&str> = (0..4)
                .map(|_| {
                    if self.rng.chance(0.6) {
                        "GL_TRUE"
                    } else {
                        "GL_FALSE"
                    }
                })
                .collect();
            self.line(format!("glColorMask {}", b.join(" ")));
        }
    }

    fn blend_part(&mut self) {
        if self.rng.chance(0.15) {
            self.use_(Feature::Blend);
            self.line("glEnable GL_BLEND");
            let (s, d) = if self.rng.chance(0.25) {
                // The constant-colour factors (GL 1.4 / ARB_imaging).
                self.use_(Feature::BlendColor);
                let c = self.color4();
                self.line(format!("glBlendColor {c}"));
                (
                    self.rng.pick(&BLEND_CONSTANT),
                    self.rng.pick(&BLEND_CONSTANT),
                )
            } else {
                (self.rng.pick(&BLEND_SRC), self.rng.pick(&BLEND_DST))
            };
            self.line(format!("glBlendFunc {s} {d}"));
            if self.rng.chance(0.3) {
                self.use_(Feature::BlendEquation);
                let e = self.rng.pick(&BLEND_EQUATIONS);
                self.line(format!("glBlendEquation {e}"));
            }
        }
    }

    /// Line and polygon stipple (GL 1.5 sections 3.4.2, 3.5.2).
    fn stipple_part(&mut self) {
        if self.rng.chance(0.1) {
            self.use_(Feature::LineStipple);
            self.line("glEnable GL_LINE_STIPPLE");
            let factor = self.rng.int(1, 4);
            let pattern = self.rng.below(0x1_0000);
            self.line(format!("glLineStipple {factor} 0x{pattern:04X}"));
        }
        if self.rng.chance(0.08) {
            self.use_(Feature::PolygonStipple);
            self.line("glEnable GL_POLYGON_STIPPLE");
            let mask: Vec<String> = (0..128).map(|_| self.rng.below(256).to_string()).collect();
            self.line(format!("glPolygonStipple {{{}}}", mask.join(" ")));
        }
    }

    /// Smooth lines and points (GL 1.5 sections 3.4.3, 3.3.2).
    fn smooth_part(&mut self) {
        if self.rng.chance(0.08) {
            self.use_(Feature::LineSmooth);
            self.line("glEnable GL_LINE_SMOOTH");
        }
        if self.rng.chance(0.08) {
            self.use_(Feature::PointSmooth);
            self.line("glEnable GL_POINT_SMOOTH");
        }
    }

    /// The alpha test (GL 1.5 section 4.1.4).
    fn alpha_part(&mut self) {
        if self.rng.chance(0.1) {
            self.use_(Feature::AlphaTest);
            self.line("glEnable GL_ALPHA_TEST");
            let func = self.rng.pick(&COMPARISONS);
            let r = self.f(0.0, 1.0);
            self.line(format!("glAlphaFunc {func} {r}"));
        }
    }

    /// The logic op (GL 1.5 section 4.1.10).
    fn logic_op_part(&mut self) {
        if self.rng.chance(0.08) {
            self.use_(Feature::LogicOp);
            self.line("glEnable GL_COLOR_LOGIC_OP");
            let op = self.rng.pick(&LOGIC_OPS);
            self.line(format!("glLogicOp {op}"));
        }
    }

    /// A pushed attribute group changed and popped again (GL 1.5 section 6.1.14): the
    /// draws must see the state from before the push.
    fn attrib_part(&mut self) {
        if self.rng.chance(0.1) {
            self.use_(Feature::AttribStack);
            let (bits, change) = self.rng.pick(&ATTRIB_CHANGES);
            self.line(format!("glPushAttrib {bits}"));
            self.line(change);
            self.line("glPopAttrib");
        }
    }

    fn size_part(&mut self) {
        if self.rng.chance(0.15) {
            self.use_(Feature::PointSize);
            let s = self.f(0.5, 9.0);
            self.line(format!("glPointSize {s}"));
        }
        if self.rng.chance(0.15) {
            self.use_(Feature::LineWidth);
            let s = self.f(0.5, 7.0);
            self.line(format!("glLineWidth {s}"));
        }
    }

    fn lighting_part(&mut self) {
        self.lighting = true;
        self.use_(Feature::Lighting);
        self.line("glEnable GL_LIGHTING");
        let n = if self.rng.chance(0.3) {
            self.use_(Feature::SeveralLights);
            self.rng.int(2, 3)
        } else {
            1
        };
        for i in 0..n {
            let l = if n == 1 { self.rng.int(0, 7) } else { i };
            self.line(format!("glEnable GL_LIGHT{l}"));
            let positional = self.rng.chance(0.5);
            let w = if positional {
                self.use_(Feature::LocalLight);
                1.0
            } else {
                0.0
            };
            let s = if positional { self.coord_scale } else { 1.0 };
            let pos = format!(
                "glLightfv GL_LIGHT{l} GL_POSITION {} {} {} {}",
                num(self.rng.range(-2.0, 2.0) * s),
                num(self.rng.range(-2.0, 2.0) * s),
                num(self.rng.range(0.2, 3.0) * s),
                num(w)
            );
            self.line(pos);
            for p in ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"] {
                if self.rng.chance(0.5) {
                    let c = self.color4();
                    self.line(format!("glLightfv GL_LIGHT{l} {p} {c}"));
                }
            }
            if self.rng.chance(0.25) {
                self.use_(Feature::SpotLight);
                let d = format!(
                    "glLightfv GL_LIGHT{l} GL_SPOT_DIRECTION {} {} {}",
                    self.f(-1.0, 1.0),
                    self.f(-1.0, 1.0),
                    self.f(-1.5, 0.0)
                );
                self.line(d);
                let cutoff = if self.rng.chance(0.2) {
                    90.0
                } else {
                    self.rng.range(5.0, 90.0)
                };
                self.line(format!(
                    "glLightf GL_LIGHT{l} GL_SPOT_CUTOFF {}",
                    num(cutoff)
                ));
                let e = self.f(0.0, 64.0);
                self.line(format!("glLightf GL_LIGHT{l} GL_SPOT_EXPONENT {e}"));
            }
            if positional && self.rng.chance(0.3) {
                self.use_(Feature::Attenuation);
                let c = self.f(0.2, 2.0);
                let li = num(self.rng.range(0.0, 1.0) / self.coord_scale);
                let q = num(self.rng.range(0.0, 0.5) / (self.coord_scale * self.coord_scale));
                self.line(format!("glLightf GL_LIGHT{l} GL_CONSTANT_ATTENUATION {c}"));
                self.line(format!("glLightf GL_LIGHT{l} GL_LINEAR_ATTENUATION {li}"));
                self.line(format!("glLightf GL_LIGHT{l} GL_QUADRATIC_ATTENUATION {q}"));
            }
        }
        if self.rng.chance(0.3) {
            self.use_(Feature::LightModelAmbient);
            let c = self.color4();
            self.line(format!("glLightModelfv GL_LIGHT_MODEL_AMBIENT {c}"));
        }
        if self.rng.chance(0.2) {
            self.use_(Feature::LocalViewer);
            self.line("glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 1");
        }
        if self.rng.chance(0.3) {
            self.use_(Feature::TwoSide);
            self.line("glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1");
        }
        if self.rng.chance(0.2) {
            self.use_(Feature::SeparateSpecular);
            self.line("glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR");
        }
        if self.rng.chance(0.7) {
            self.material(false);
        }
        if self.rng.chance(0.3) {
            self.use_(Feature::ColorMaterial);
            // Not GL_BACK alone: Mesa lights the whole primitive's back faces with one
            // colour there, GL 1.5 section 2.14.3 tracks the colour per vertex.
            let face = self.rng.pick(&["GL_FRONT", "GL_FRONT_AND_BACK"]);
            let mode = self.rng.pick(&[
                "GL_AMBIENT",
                "GL_DIFFUSE",
                "GL_SPECULAR",
                "GL_EMISSION",
                "GL_AMBIENT_AND_DIFFUSE",
            ]);
            self.line(format!("glColorMaterial {face} {mode}"));
            self.line("glEnable GL_COLOR_MATERIAL");
        }
        if self.rng.chance(0.3) {
            self.use_(Feature::Normalize);
            self.normalize = true;
            self.line("glEnable GL_NORMALIZE");
        } else if self.rng.chance(0.15) {
            self.use_(Feature::RescaleNormal);
            self.line("glEnable GL_RESCALE_NORMAL");
        }
    }

    fn material(&mut self, inside: bool) {
        self.use_(Feature::Material);
        if inside {
            self.use_(Feature::MaterialInBegin);
        }
        let face = self.rng.pick(&["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]);
        if face != "GL_FRONT" {
            self.use_(Feature::BackMaterial);
        }
        for p in ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"] {
            if self.rng.chance(0.4) {
                let c = self.color4();
                self.line(format!("glMaterialfv {face} {p} {c}"));
            }
        }
        if self.rng.chance(0.4) {
            let s = self.f(0.0, 128.0);
            self.line(format!("glMaterialf {face} GL_SHININESS {s}"));
        }
    }

    fn between_draws(&mut self) {
        match self.rng.below(7) {
            0 => {
                let m = if self.flat { "GL_SMOOTH" } else { "GL_FLAT" };
                self.flat = !self.flat;
                self.line(format!("glShadeModel {m}"));
            }
            1 => {
                self.use_(Feature::ModelviewTransform);
                let a = self.f(-90.0, 90.0);
                self.line(format!("glRotatef {a} 0 0 1"));
            }
            2 => {
                self.use_(Feature::PushPop);
                self.line("glPushMatrix");
                let t = format!("glTranslatef {} {} 0", self.f(-0.2, 0.2), self.f(-0.2, 0.2));
                self.line(t);
                self.draw();
                self.line("glPopMatrix");
            }
            3 => self.cull_part(),
            4 => self.depth_part(),
            5 if self.lighting => self.material(false),
            _ => self.blend_part(),
        }
    }

    /// One vertex position (x y z [w]) of the geometry.
    fn position(&mut self, spread: f64) -> (String, Feature) {
        if self.view == View::Pixels {
            let (w, h) = (f64::from(self.size.0), f64::from(self.size.1));
            // Pixel centres and corners (ties), a little beyond the window.
            let q = |r: &mut Rng, m: f64| (r.range(-2.0, m + 2.0) * 2.0).round() / 2.0;
            let (x, y) = (q(&mut self.rng, w), q(&mut self.rng, h));
            let z = self.f(-0.9, 0.9);
            return (
                format!("glVertex3f {} {} {z}", num(x), num(y)),
                Feature::PixelGrid,
            );
        }
        let s = self.coord_scale;
        let mut c = [0.0; 3];
        for v in &mut c {
            *v = self.rng.range(-spread, spread) * s;
        }
        if let View::Persp { .. } = self.view {
            if self.rng.chance(0.05) {
                self.use_(Feature::AcrossEyePlane);
                c[2] = self.rng.range(1.0, 6.0) * s; // behind the eye
            }
        }
        if spread > 1.0 && c.iter().any(|v| v.abs() > s) {
            self.use_(Feature::BeyondViewVolume);
        }
        if self.rng.chance(0.04) {
            self.use_(Feature::VertexW);
            let w = if self.rng.chance(0.2) {
                -self.rng.range(0.5, 2.0)
            } else {
                self.rng.range(0.5, 2.0)
            };
            let p = format!(
                "glVertex4f {} {} {} {}",
                num(c[0] * w),
                num(c[1] * w),
                num(c[2] * w),
                num(w)
            );
            return (p, Feature::VertexW);
        }
        (
            format!("glVertex3f {} {} {}", num(c[0]), num(c[1]), num(c[2])),
            Feature::Smooth,
        )
    }

    fn vertex_count(&mut self, mode: &str) -> usize {
        let n = match mode {
            "GL_POINTS" => self.rng.int(1, 8),
            "GL_LINES" | "GL_LINE_STRIP" | "GL_LINE_LOOP" => self.rng.int(2, 8),
            "GL_TRIANGLES" => 3 * self.rng.int(1, 4) + i64::from(self.rng.chance(0.1)),
            "GL_QUADS" => 4 * self.rng.int(1, 3) + i64::from(self.rng.chance(0.1)),
            "GL_QUAD_STRIP" => 2 * self.rng.int(2, 5) + i64::from(self.rng.chance(0.1)),
            _ => self.rng.int(3, 8),
        };
        n as usize
    }

    /// One `glBegin`/`glEnd` with colours, normals and sometimes materials per vertex.
    pub fn draw(&mut self) {
        if self.rng.chance(0.08) {
            return self.rect();
        }
        let (mode, feature) = self.rng.pick(&MODES);
        self.use_(feature);
        let mut n = self.vertex_count(mode);
        if mode == "GL_TRIANGLES" {
            // No nine-vertex triangle draws (see the module documentation); consecutive
            // GL_TRIANGLES draws are one draw to Mesa, so their sum counts.
            if self.tri_run + n == 9 {
                n += 3;
            }
            self.tri_run += n;
        } else {
            self.tri_run = 0;
        }
        if self.flat {
            self.use_(Feature::Flat);
        } else {
            self.use_(Feature::Smooth);
        }
        let spread = if self.rng.chance(0.7) { 1.0 } else { 1.6 };
        let per_vertex = self.rng.chance(0.75);
        if per_vertex {
            self.use_(Feature::PerVertexColor);
        }
        let c = self.color_call();
        self.line(c);
        if self.lighting {
            let nrm = self.normal();
            self.line(nrm);
        }
        self.line(format!("glBegin {mode}"));
        for i in 0..n {
            if per_vertex && i > 0 {
                let c = self.color_call();
                self.line(c);
            }
            if self.lighting && self.rng.chance(0.6) {
                let nrm = self.normal();
                self.line(nrm);
            }
            // glMaterial inside glBegin only for independent primitives: its first use
            // in a batch changes Mesa's vertex format, which splits the primitive
            // (`vbo_exec_wrap_upgrade_vertex`); a split strip, fan, loop or polygon
            // loses its joins there, where GL 1.5 section 2.6.3 leaves the primitive whole.
            if self.lighting
                && matches!(mode, "GL_POINTS" | "GL_LINES" | "GL_TRIANGLES")
                && self.rng.chance(0.08)
            {
                self.material(true);
            }
            let (p, _) = self.position(spread);
            self.line(p);
        }
        self.line("glEnd");
    }

    /// `glRectf` (GL 1.5 section 2.9): a quad at z = 0 in one colour.
    fn rect(&mut self) {
        self.use_(Feature::Rect);
        self.tri_run = 0;
        let c = self.color_call();
        self.line(c);
        if self.lighting {
            let nrm = self.normal();
            self.line(nrm);
        }
        let r = format!(
            "glRectf {} {} {} {}",
            self.f(-1.0, 1.0),
            self.f(-1.0, 1.0),
            self.f(-1.0, 1.0),
            self.f(-1.0, 1.0)
        );
        self.line(r);
    }

    fn color_call(&mut self) -> String {
        let kind = 2 * self.rng.below(2) + u64::from(self.rgba);
        match kind {
            0 => format!(
                "glColor3f {} {} {}",
                self.f(0.0, 1.0),
                self.f(0.0, 1.0),
                self.f(0.0, 1.0)
            ),
            1 => {
                let c = self.color4();
                format!("glColor4f {c}")
            }
            2 => format!(
                "glColor3ub {} {} {}",
                self.rng.int(0, 255),
                self.rng.int(0, 255),
                self.rng.int(0, 255)
            ),
            _ => format!(
                "glColor4ub {} {} {} {}",
                self.rng.int(0, 255),
                self.rng.int(0, 255),
                self.rng.int(0, 255),
                self.rng.int(0, 255)
            ),
        }
    }

    fn normal(&mut self) -> String {
        // Lengths within 1e±20 when normalizing (beyond, Mesa's reciprocal square root
        // overflows where GL 1.5 section 2.11.3 gives unit normals).
        let len = if self.rng.chance(0.2) {
            self.rng.range(0.2, 3.0)
        } else {
            1.0
        };
        let mut v = [
            self.rng.range(-1.0, 1.0),
            self.rng.range(-1.0, 1.0),
            self.rng.range(-0.2, 1.0),
        ];
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
        for c in &mut v {
            *c *= len / l;
        }
        let _ = self.normalize;
        let mut s = String::from("glNormal3f");
        for c in v {
            let _ = write!(s, " {}", num(c));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_parse_and_are_reproducible() {
        for seed in 0..300 {
            let a = generate(seed, SizeChoice::Fixed(64, 64));
            let b = generate(seed, SizeChoice::Fixed(64, 64));
            assert_eq!(a.lines, b.lines);
            minigl::glt::parse(&a.text(), "gen").unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        }
    }

    #[test]
    fn random_sizes_span_the_range() {
        let sizes: Vec<_> = (0..2000)
            .map(|s| generate(s, SizeChoice::Random).size)
            .collect();
        assert!(sizes.iter().any(|s| s.0 == 1 || s.1 == 1));
        assert!(sizes.iter().any(|s| s.0 >= 1500));
        assert!(sizes.iter().all(|s| s.0 <= 2048 && s.1 <= 2048));
    }
}
