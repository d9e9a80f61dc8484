//! Rendering a [`Scene`] through the [`Gl`] trait.

use super::shade::{Illumination, Specular};
use super::{Object, Scene};
use crate::gl::*;
use crate::Gl;
use glam::DVec3;
use std::fmt;
use std::str::FromStr;

/// The lecture's five display modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Mode {
    /// `wire`: every polygon edge, no hidden-surface removal (polygon mode
    /// `GL_LINE`, no depth test, no culling).
    Wire,
    /// `wire-cull`: wireframe with back faces culled.
    WireCull,
    /// `flat`: z-buffer, one colour per polygon.
    Flat,
    /// `gouraud`: z-buffer, vertex colours interpolated.
    #[default]
    Gouraud,
    /// `phong`: z-buffer, vertex normals interpolated and the model evaluated at
    /// every pixel (`GL_PHONG_WIN`).
    Phong,
}

impl Mode {
    /// Every mode, in the lecture's order.
    pub const ALL: [Mode; 5] = [
        Mode::Wire,
        Mode::WireCull,
        Mode::Flat,
        Mode::Gouraud,
        Mode::Phong,
    ];

    /// The mode's name on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            Mode::Wire => "wire",
            Mode::WireCull => "wire-cull",
            Mode::Flat => "flat",
            Mode::Gouraud => "gouraud",
            Mode::Phong => "phong",
        }
    }

    /// Whether the mode fills polygons (with the z-buffer and lighting).
    pub fn is_shaded(self) -> bool {
        matches!(self, Mode::Flat | Mode::Gouraud | Mode::Phong)
    }
}

/// Which illumination equation the shaded modes use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Lighting {
    /// `gl`: GL's fixed-function lighting (half-vector specular), set up with
    /// plain GL calls so that the stream replays identically on Mesa.
    Gl,
    /// `lecture`: the lecture's reflection-vector model. `flat` and `gouraud`
    /// send colours computed on the CPU in double precision with lighting off;
    /// `phong` uses GL lighting with minigl's reflection-vector extension.
    #[default]
    Lecture,
}

impl Lighting {
    /// The name on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            Lighting::Gl => "gl",
            Lighting::Lecture => "lecture",
        }
    }
}

/// Where the scene's lights are.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LightAt {
    /// `infinity` (the default, as on the lecture's slide): a directional light
    /// shining along `normalize(Lx, Ly, Lz)` (GL position w = 0).
    #[default]
    Infinity,
    /// `local`: a point light at `(Lx, Ly, Lz)` (GL position w = 1).
    Local,
}

impl LightAt {
    /// The name on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            LightAt::Infinity => "infinity",
            LightAt::Local => "local",
        }
    }
}

/// A name that is not one of the values of a [`Mode`], [`Lighting`] or
/// [`LightAt`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownName {
    /// What was being parsed (`mode`, `lighting`, `light position`).
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// The accepted names.
    pub expected: &'static [&'static str],
}

impl fmt::Display for UnknownName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown {} '{}': expected one of {}",
            self.what,
            self.given,
            self.expected.join(", ")
        )
    }
}

impl std::error::Error for UnknownName {}

macro_rules! named_enum {
    ($ty:ident, $what:literal, $($variant:ident),*) => {
        impl FromStr for $ty {
            type Err = UnknownName;
            fn from_str(s: &str) -> Result<Self, UnknownName> {
                $(if s == $ty::$variant.name() {
                    return Ok($ty::$variant);
                })*
                const NAMES: &[&str] = &[$($ty::$variant.name()),*];
                Err(UnknownName {
                    what: $what,
                    given: s.to_string(),
                    expected: NAMES,
                })
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

named_enum!(Mode, "mode", Wire, WireCull, Flat, Gouraud, Phong);
named_enum!(Lighting, "lighting", Gl, Lecture);
named_enum!(LightAt, "light position", Infinity, Local);

/// How to render a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RenderOptions {
    /// Display mode.
    pub mode: Mode,
    /// Illumination equation of the shaded modes.
    pub lighting: Lighting,
    /// Lights at infinity (default) or local.
    pub light_at: LightAt,
    /// Window width in pixels (= screen units).
    pub width: u32,
    /// Window height in pixels.
    pub height: u32,
}

impl Default for RenderOptions {
    /// Gouraud, the lecture's lighting, lights at infinity, 512 × 512.
    fn default() -> Self {
        RenderOptions {
            mode: Mode::default(),
            lighting: Lighting::default(),
            light_at: LightAt::default(),
            width: 512,
            height: 512,
        }
    }
}

/// Why a scene cannot be rendered with the given options. Checked before the first
/// GL call, so an error never leaves a partial stream.
#[derive(Clone, Debug, PartialEq)]
pub enum RenderError {
    /// GL lighting has 8 lights; the scene has more.
    TooManyLights {
        /// The scene's number of lights.
        count: usize,
    },
    /// GL limits `GL_SHININESS` to [0, 128].
    Shininess {
        /// The object's file name.
        object: String,
        /// Its specular exponent.
        n: f64,
    },
    /// A light at infinity needs a direction: `(Lx, Ly, Lz)` is zero.
    LightDirection {
        /// 1-based number of the light.
        light: usize,
    },
    /// The window size is zero or larger than GL accepts.
    Size {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
    },
    /// A value GL would receive lies beyond single precision, which GL's pipeline
    /// computes in (`what` names it: an object's point, a light, or the view).
    SinglePrecision {
        /// What is out of range, and its value.
        what: String,
    },
    /// The minigl context could not be created, or its GL reported an error.
    Context(String),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::TooManyLights { count } => write!(
                f,
                "the scene has {count} lights; GL lighting supports at most 8"
            ),
            RenderError::Shininess { object, n } => write!(
                f,
                "object {object}: specular exponent {n} is outside GL's shininess range [0, 128]"
            ),
            RenderError::LightDirection { light } => write!(
                f,
                "light {light} is at infinity but its direction (Lx, Ly, Lz) is zero"
            ),
            RenderError::Size { width, height } => {
                write!(
                    f,
                    "window size {width}x{height} must be 1 to 16384 pixels a side"
                )
            }
            RenderError::SinglePrecision { what } => write!(
                f,
                "{what} is beyond single precision (finite and at most {:e} in magnitude), \
                 which GL renders in",
                f32::MAX
            ),
            RenderError::Context(message) => write!(f, "{message}"),
        }
    }
}

impl std::error::Error for RenderError {}

/// The lecture's viewing transform as a GL modelview matrix (column-major, for
/// `glLoadMatrixd`). GL's eye coordinates are right-handed with the eye looking
/// down −z, so `(x_e, y_e, z_e) = (x_v, y_v, −z_v)`; the matrix is a rotation.
pub fn viewing_matrix(view: &super::View) -> [f64; 16] {
    let (st, ct) = view.theta.to_radians().sin_cos();
    let (sp, cp) = view.phi.to_radians().sin_cos();
    // Rows of the matrix.
    let rows = [
        [-st, ct, 0.0, 0.0],
        [-ct * cp, -st * cp, sp, 0.0],
        [sp * ct, sp * st, cp, -view.rho],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let mut m = [0.0; 16];
    for (r, row) in rows.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            m[c * 4 + r] = v;
        }
    }
    m
}

/// The `glFrustum(left, right, bottom, top, near, far)` that maps the lecture's
/// screen onto a `width × height` window, one screen unit per pixel, screen origin
/// at the window centre.
///
/// `near` and `far` bracket the scene's viewing depths `z_v`: `far` is 1% beyond
/// the farthest vertex; `near` is half the nearest vertex depth, but at least
/// `far/1000` (for the z-buffer's precision). Points nearer than `near` — in
/// particular every point with `z_v ≤ 0`, behind the eye — are clipped by GL,
/// never divided. A scene with nothing in front of the eye gets `near = 1`,
/// `far = 2`.
pub fn frustum_for(scene: &Scene, width: u32, height: u32) -> [f64; 6] {
    let depths = scene
        .objects
        .iter()
        .flat_map(|o| o.viewing.iter().map(|v| v.z));
    let (mut zmin, mut zmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for z in depths {
        zmin = zmin.min(z);
        zmax = zmax.max(z);
    }
    let (near, far) = if zmax > 0.0 {
        let far = zmax * 1.01;
        let near = if zmin > 0.0 { zmin * 0.5 } else { 0.0 };
        (near.max(far * 1e-3), far)
    } else {
        (1.0, 2.0)
    };
    let d = scene.view.scrn_dist;
    let half_w = near * f64::from(width) / (2.0 * d);
    let half_h = near * f64::from(height) / (2.0 * d);
    [-half_w, half_w, -half_h, half_h, near, far]
}

fn uses_gl_lighting(opts: &RenderOptions) -> bool {
    opts.mode.is_shaded() && (opts.lighting == Lighting::Gl || opts.mode == Mode::Phong)
}

/// Checks that `scene` can be rendered with `opts`, and returns the projection it is
/// rendered with ([`frustum_for`]).
fn validate(scene: &Scene, opts: &RenderOptions) -> Result<[f64; 6], RenderError> {
    if opts.width == 0 || opts.height == 0 || opts.width > 16384 || opts.height > 16384 {
        return Err(RenderError::Size {
            width: opts.width,
            height: opts.height,
        });
    }
    if opts.mode.is_shaded() && opts.light_at == LightAt::Infinity {
        if let Some(i) = scene
            .lights
            .iter()
            .position(|l| l.position() == DVec3::ZERO)
        {
            return Err(RenderError::LightDirection { light: i + 1 });
        }
    }
    if uses_gl_lighting(opts) {
        if scene.lights.len() > 8 {
            return Err(RenderError::TooManyLights {
                count: scene.lights.len(),
            });
        }
        if let Some(o) = scene.objects.iter().find(|o| o.material.n > 128.0) {
            return Err(RenderError::Shininess {
                object: o.name.clone(),
                n: o.material.n,
            });
        }
    }
    validate_single_precision(scene, opts)
}

/// Whether `v` survives the conversion to GL's `float`: finite, and finite as `f32`.
fn fits_f32(v: f64) -> bool {
    (v as f32).is_finite()
}

/// Every value the stream hands GL must fit single precision: GL converts the
/// `glVertex3d` points, the light positions and the `glFrustum`/`glLoadMatrixd`
/// values to `float` (GL 1.5 section 2.1.1), where beyond `f32::MAX` they become
/// infinities and the primitives that use them vanish or the call is refused. The
/// projection's planes must also stay distinct in single precision.
/// Returns the projection of [`frustum_for`] when it fits, too.
fn validate_single_precision(scene: &Scene, opts: &RenderOptions) -> Result<[f64; 6], RenderError> {
    let out = |what: String| Err(RenderError::SinglePrecision { what });
    for o in &scene.objects {
        for (i, p) in o.world.iter().enumerate() {
            if !p.to_array().into_iter().all(fits_f32) {
                return out(format!(
                    "object {}: point {} at world coordinates ({:?}, {:?}, {:?})",
                    o.name,
                    i + 1,
                    p.x,
                    p.y,
                    p.z
                ));
            }
        }
    }
    for (i, l) in scene.lights.iter().enumerate() {
        if !l.position().to_array().into_iter().all(fits_f32) {
            return out(format!(
                "light {}: position ({:?}, {:?}, {:?})",
                i + 1,
                l.x,
                l.y,
                l.z
            ));
        }
    }
    let projection = frustum_for(scene, opts.width, opts.height);
    let frustum = projection.map(|v| v as f32);
    let [l, r, b, t, n, f] = frustum;
    let distinct = l < r && b < t && 0.0 < n && n < f;
    let fits = frustum.iter().all(|v| v.is_finite())
        && distinct
        && viewing_matrix(&scene.view).into_iter().all(fits_f32);
    if !fits {
        let v = &scene.view;
        return out(format!(
            "the view (screen distance {:?}, rho {:?}) with the scene's depths, giving \
             glFrustum({l}, {r}, {b}, {t}, {n}, {f}),",
            v.scrn_dist, v.rho
        ));
    }
    Ok(projection)
}

fn f4(v: [f64; 3], w: f64) -> [f32; 4] {
    [v[0] as f32, v[1] as f32, v[2] as f32, w as f32]
}

/// GL lights and materials for one object: per channel, the light colours are the
/// intensities divided by the object's `Imax(c)`, so that GL's result is the
/// lecture's `I(c)/Imax(c)`.
fn gl_object_lighting<G: Gl + ?Sized>(gl: &mut G, scene: &Scene, object: &Object) {
    let illumination = Illumination {
        lights: &scene.lights,
        ia: scene.ia,
        at: LightAt::Infinity,
        specular: Specular::HalfVector,
    };
    let imax = illumination.imax(&object.material);
    let scaled = |i: f64| imax.map(|m| if m > 0.0 { i / m } else { 0.0 });
    gl.light_modelfv(GL_LIGHT_MODEL_AMBIENT, &f4(scaled(scene.ia), 1.0));
    for (i, light) in scene.lights.iter().enumerate() {
        let id = GL_LIGHT0 + i as GLenum;
        gl.lightfv(id, GL_DIFFUSE, &f4(scaled(light.ip), 1.0));
        gl.lightfv(id, GL_SPECULAR, &f4(scaled(light.ip), 1.0));
    }
    let m = &object.material;
    gl.materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, &f4(m.kd(), 1.0));
    gl.materialfv(GL_FRONT, GL_SPECULAR, &f4([m.ks; 3], 1.0));
    gl.materialf(GL_FRONT, GL_SHININESS, m.n as f32);
}

/// Renders `scene` with `opts`, issuing every GL call on `gl` (so that the same
/// sequence can be recorded as a `.glt` stream and replayed on Mesa).
///
/// The stream sets the viewport to the whole window, clears colour (black) and
/// depth, loads the projection of [`frustum_for`] and the modelview
/// [`viewing_matrix`], and draws every non-degenerate polygon as one
/// `glBegin(GL_POLYGON)` with its world points (`glVertex3d`; GL splits it into a
/// fan from vertex 0, so polygons must be convex).
///
/// * `wire`, `wire-cull`: white lines (`glPolygonMode(GL_FRONT_AND_BACK,
///   GL_LINE)`), lighting and depth test off; `wire-cull` enables `GL_CULL_FACE`.
/// * `flat`, `gouraud`, `phong`: depth test (`GL_LESS`) and back-face culling on
///   (the lecture's process culls before the z-buffer).
///   * With [`Lighting::Gl`], and for `phong` with either lighting: GL lighting with
///     local viewer, one GL light per scene light (ambient 0, diffuse = specular =
///     `Ip/Imax(c)`, position `(Lx, Ly, Lz, 0 or 1)` in world coordinates), model
///     ambient `Ia/Imax(c)`, material ambient = diffuse = `kd`, specular `ks`,
///     shininess `n`; `Imax` is per object. `flat` sends the polygon normal,
///     `gouraud` and `phong` the vertex normals; shade model `GL_FLAT`,
///     `GL_SMOOTH` or `GL_PHONG_WIN`. The lecture's `phong` adds
///     `glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL,
///     GL_REFLECTION_VECTOR_MINIGL)`.
///   * With [`Lighting::Lecture`], `flat` and `gouraud` have lighting off and send
///     the lecture's colours `I(c)/Imax(c)` with `glColor3d`: per polygon (at its
///     centroid, with its normal) or per vertex (with the vertex normal).
pub fn render<G: Gl + ?Sized>(
    scene: &Scene,
    opts: &RenderOptions,
    gl: &mut G,
) -> Result<(), RenderError> {
    let projection = validate(scene, opts)?;
    draw(scene, opts, projection, gl)
}

/// [`render`] once `scene` and `opts` are validated, with the projection `validate`
/// returned.
fn draw<G: Gl + ?Sized>(
    scene: &Scene,
    opts: &RenderOptions,
    projection: [f64; 6],
    gl: &mut G,
) -> Result<(), RenderError> {
    let gl_lighting = uses_gl_lighting(opts);
    gl.viewport(0, 0, opts.width as GLsizei, opts.height as GLsizei);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    let [l, r, b, t, n, f] = projection;
    gl.frustum(l, r, b, t, n, f);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_matrixd(&viewing_matrix(&scene.view));
    gl.front_face(GL_CCW);
    gl.cull_face(GL_BACK);
    if opts.mode.is_shaded() {
        gl.polygon_mode(GL_FRONT_AND_BACK, GL_FILL);
        gl.enable(GL_DEPTH_TEST);
        gl.depth_func(GL_LESS);
        gl.enable(GL_CULL_FACE);
    } else {
        gl.polygon_mode(GL_FRONT_AND_BACK, GL_LINE);
        gl.disable(GL_DEPTH_TEST);
        if opts.mode == Mode::WireCull {
            gl.enable(GL_CULL_FACE);
        } else {
            gl.disable(GL_CULL_FACE);
        }
    }
    gl.shade_model(match opts.mode {
        Mode::Gouraud => GL_SMOOTH,
        Mode::Phong => GL_PHONG_WIN,
        _ => GL_FLAT,
    });
    if gl_lighting {
        gl.enable(GL_LIGHTING);
        gl.light_modeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE as GLint);
        if opts.lighting == Lighting::Lecture {
            gl.light_modeli(
                GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL,
                GL_REFLECTION_VECTOR_MINIGL as GLint,
            );
        }
        let w = match opts.light_at {
            LightAt::Infinity => 0.0,
            LightAt::Local => 1.0,
        };
        for i in 0..8 {
            let id = GL_LIGHT0 + i as GLenum;
            match scene.lights.get(i) {
                Some(light) => {
                    gl.lightfv(id, GL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
                    gl.lightfv(id, GL_POSITION, &f4([light.x, light.y, light.z], w));
                    gl.enable(id);
                }
                None => gl.disable(id),
            }
        }
    } else {
        gl.disable(GL_LIGHTING);
        gl.color3d(1.0, 1.0, 1.0);
    }
    let eye = scene.eye();
    let illumination = Illumination {
        lights: &scene.lights,
        ia: scene.ia,
        at: opts.light_at,
        specular: Specular::Reflection,
    };
    for object in &scene.objects {
        if gl_lighting {
            gl_object_lighting(gl, scene, object);
        }
        for (pi, polygon) in object.polygons.iter().enumerate() {
            if polygon.is_degenerate() {
                continue;
            }
            gl.begin(GL_POLYGON);
            match (opts.mode, gl_lighting) {
                (Mode::Flat, true) => {
                    let nrm = polygon.normal;
                    gl.normal3d(nrm.x, nrm.y, nrm.z);
                }
                (Mode::Flat, false) => {
                    let c = illumination.colour(
                        &object.material,
                        object.centroid(pi),
                        polygon.normal,
                        eye,
                    );
                    gl.color3d(c[0], c[1], c[2]);
                }
                _ => {}
            }
            for (corner, &index) in polygon.indices.iter().enumerate() {
                let p = object.world[index];
                match (opts.mode, gl_lighting) {
                    (Mode::Gouraud | Mode::Phong, true) => {
                        let nrm = object.corner_normal(pi, corner);
                        gl.normal3d(nrm.x, nrm.y, nrm.z);
                    }
                    (Mode::Gouraud, false) => {
                        let nrm = object.corner_normal(pi, corner);
                        let c = illumination.colour(&object.material, p, nrm, eye);
                        gl.color3d(c[0], c[1], c[2]);
                    }
                    _ => {}
                }
                gl.vertex3d(p.x, p.y, p.z);
            }
            gl.end();
        }
    }
    gl.flush();
    Ok(())
}

/// Renders `scene` on a new minigl [`Context`](crate::Context) of
/// `opts.width × opts.height` and returns the colour buffer, top row first.
pub fn render_to_image(
    scene: &Scene,
    opts: &RenderOptions,
) -> Result<image::RgbaImage, RenderError> {
    let projection = validate(scene, opts)?;
    let mut ctx = crate::Context::new(opts.width, opts.height)
        .map_err(|e| RenderError::Context(e.to_string()))?;
    draw(scene, opts, projection, &mut ctx)?;
    if let Some(u) = ctx.unmodelled() {
        return Err(RenderError::Context(u.to_string()));
    }
    let error = ctx.get_error();
    if error != GL_NO_ERROR {
        let name = enum_name(error).unwrap_or("unknown error");
        return Err(RenderError::Context(format!(
            "GL reported {name} while rendering the scene"
        )));
    }
    Ok(ctx.to_image())
}
