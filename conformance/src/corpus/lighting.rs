//! `lighting/`: GL's lighting equation (GL 1.5 section 2.14.1), each light, light-model
//! and material parameter alone and in combination. All SHADED: lit colours are
//! evaluated in floating point per vertex and rounded to 8 bits.

use super::{f, Builder, GenCase, BG};
use crate::compare::Class;

/// Which geometry a lighting case draws.
#[derive(Clone, Copy, PartialEq)]
enum Scene {
    /// A unit sphere with per-vertex normals.
    Sphere,
    /// A tilted, finely divided square: spots and attenuation show on it.
    Plane,
    /// An open tube seen from above: its inside is back-facing (two-sided lighting).
    Tube,
}

/// A lighting case: name, about, scene, and the set-up calls after the default ones.
struct Lit {
    name: &'static str,
    about: &'static str,
    scene: Scene,
    setup: Vec<String>,
    /// Per-vertex colours (for GL_COLOR_MATERIAL).
    colors: bool,
    /// Scale applied to the object (and to its normals) before drawing.
    scale: Option<[f32; 3]>,
    /// Length of the normals as given.
    normal_len: f32,
    /// Flat shading instead of smooth.
    flat: bool,
}

fn lit(name: &'static str, about: &'static str, setup: &[&str]) -> Lit {
    Lit {
        name,
        about,
        scene: Scene::Sphere,
        setup: setup.iter().map(|s| s.to_string()).collect(),
        colors: false,
        scale: None,
        normal_len: 1.0,
        flat: false,
    }
}

impl Lit {
    fn on(mut self, scene: Scene) -> Lit {
        self.scene = scene;
        self
    }
    fn colors(mut self) -> Lit {
        self.colors = true;
        self
    }
    fn scale(mut self, s: [f32; 3]) -> Lit {
        self.scale = Some(s);
        self
    }
    fn normal_len(mut self, l: f32) -> Lit {
        self.normal_len = l;
        self
    }
    fn flat(mut self) -> Lit {
        self.flat = true;
        self
    }
}

/// A white specular material ...
const SPEC: &str = "glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}";
/// ... with shininess 30.
const SHINE: &str = "glMaterialf GL_FRONT GL_SHININESS 30";

fn cases_list() -> Vec<Lit> {
    let local = "glLightfv GL_LIGHT0 GL_POSITION {0.6 0.8 1.2 1}";
    let spot_pos = "glLightfv GL_LIGHT0 GL_POSITION {0 0 1.2 1}";
    let spot_dir = "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {0.1 -0.1 -1}";
    vec![
        lit("lighting/defaults", "GL_LIGHTING with GL_LIGHT0 and every parameter at its default", &[]),
        lit("lighting/light-ambient", "GL_LIGHT0 GL_AMBIENT alone", &["glLightfv GL_LIGHT0 GL_AMBIENT {0.6 0.3 0.1 1}"]),
        lit("lighting/light-diffuse", "GL_LIGHT0 GL_DIFFUSE alone", &["glLightfv GL_LIGHT0 GL_DIFFUSE {0.9 0.5 0.2 1}"]),
        lit("lighting/light-specular", "GL_LIGHT0 GL_SPECULAR on a shiny material", &[SPEC, SHINE, "glLightfv GL_LIGHT0 GL_SPECULAR {0.2 0.6 1 1}"]),
        lit("lighting/position-directional", "GL_LIGHT0 GL_POSITION at infinity (w = 0), oblique", &["glLightfv GL_LIGHT0 GL_POSITION {1 1 0.5 0}"]),
        lit("lighting/position-local", "GL_LIGHT0 at a finite position (w = 1)", &[local]),
        lit("lighting/position-local-w2", "a finite light position with w = 2 (divided by w)", &["glLightfv GL_LIGHT0 GL_POSITION {1.2 1.6 2.4 2}"]),
        lit("lighting/spot-direction-alone", "GL_SPOT_DIRECTION alone: no effect while the cutoff is 180", &[spot_pos, spot_dir]).on(Scene::Plane),
        lit("lighting/spot-exponent-alone", "GL_SPOT_EXPONENT alone: no effect while the cutoff is 180", &[spot_pos, "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 20"]).on(Scene::Plane),
        lit("lighting/spot-cutoff", "a spot light: GL_SPOT_CUTOFF 25 around GL_SPOT_DIRECTION", &[spot_pos, spot_dir, "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 25"]).on(Scene::Plane),
        lit("lighting/spot-cutoff-exponent", "a spot light with cutoff 40 and exponent 8", &[spot_pos, spot_dir, "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 40", "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 8"]).on(Scene::Plane),
        lit("lighting/spot-cutoff-90", "a spot with cutoff 90 pointing sideways", &[spot_pos, "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {1 0.3 -0.2}", "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 90"]).on(Scene::Plane),
        lit("lighting/spot-on-sphere", "a spot light from the upper left on the sphere, cutoff 15, exponent 2", &["glLightfv GL_LIGHT0 GL_POSITION {-2 2 2 1}", "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {0.5 -0.5 -0.7}", "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 15", "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 2"]),
        lit("lighting/attenuation-directional", "attenuation factors on a directional light: ignored", &["glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION 3", "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 2"]),
        lit("lighting/attenuation-constant", "GL_CONSTANT_ATTENUATION 2 on a local light", &[local, "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION 2"]).on(Scene::Plane),
        lit("lighting/attenuation-linear", "GL_LINEAR_ATTENUATION 0.8 on a local light", &[local, "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 0.8"]).on(Scene::Plane),
        lit("lighting/attenuation-quadratic", "GL_QUADRATIC_ATTENUATION 0.6 on a local light", &[local, "glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION 0.6"]).on(Scene::Plane),
        lit("lighting/attenuation-all", "constant 0.5, linear 0.3 and quadratic 0.2 together", &[local, "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION 0.5", "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 0.3", "glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION 0.2"]).on(Scene::Plane),
        lit("lighting/model-ambient", "GL_LIGHT_MODEL_AMBIENT alone", &["glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.5 0.1 0.3 1}"]),
        lit("lighting/model-ambient-only", "GL_LIGHT0 disabled: only the light model's ambient and the emission", &["glDisable GL_LIGHT0", "glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.9 0.6 0.3 1}"]),
        lit("lighting/model-local-viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER: the specular half vector uses the eye direction", &[SPEC, SHINE, "glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 1"]),
        lit("lighting/model-two-side", "GL_LIGHT_MODEL_TWO_SIDE on an open tube: the inside is lit with the back material and reversed normals", &["glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1", "glMaterialfv GL_BACK GL_DIFFUSE {0.9 0.3 0.1 1}", "glMaterialfv GL_FRONT GL_DIFFUSE {0.2 0.5 0.9 1}"]).on(Scene::Tube),
        lit("lighting/model-one-side", "two materials on an open tube without two-sided lighting: the inside uses the front material and the unreversed normal", &["glMaterialfv GL_BACK GL_DIFFUSE {0.9 0.3 0.1 1}", "glMaterialfv GL_FRONT GL_DIFFUSE {0.2 0.5 0.9 1}"]).on(Scene::Tube),
        lit("lighting/model-separate-specular", "GL_SEPARATE_SPECULAR_COLOR: specular added after (no texturing, so the same sum)", &[SPEC, SHINE, "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR", "glMaterialfv GL_FRONT GL_DIFFUSE {0.2 0.3 0.9 1}"]),
        lit("lighting/model-single-color", "GL_LIGHT_MODEL_COLOR_CONTROL set to GL_SEPARATE_SPECULAR_COLOR and back to GL_SINGLE_COLOR", &[SPEC, SHINE, "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR", "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SINGLE_COLOR"]),
        lit("lighting/material-ambient", "GL_AMBIENT of the material alone", &["glMaterialfv GL_FRONT GL_AMBIENT {1 0.2 0.2 1}", "glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.6 0.6 0.6 1}"]),
        lit("lighting/material-diffuse", "GL_DIFFUSE of the material alone", &["glMaterialfv GL_FRONT GL_DIFFUSE {0.1 0.9 0.4 1}"]),
        lit("lighting/material-specular", "GL_SPECULAR of the material with the default shininess 0", &["glMaterialfv GL_FRONT GL_SPECULAR {0.3 0.3 0.1 1}"]),
        lit("lighting/material-emission", "GL_EMISSION alone", &["glMaterialfv GL_FRONT GL_EMISSION {0.3 0.1 0.4 1}"]),
        lit("lighting/material-shininess-1", "shininess 1: a broad highlight", &["glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}", "glMaterialf GL_FRONT GL_SHININESS 1"]),
        lit("lighting/material-shininess-10", "shininess 10", &["glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}", "glMaterialf GL_FRONT GL_SHININESS 10"]),
        lit("lighting/material-shininess-128", "shininess 128 (the maximum): a tight highlight", &["glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}", "glMaterialf GL_FRONT GL_SHININESS 128", "glLightfv GL_LIGHT0 GL_POSITION {0.3 0.4 1 0}"]),
        lit("lighting/material-ambient-and-diffuse", "GL_AMBIENT_AND_DIFFUSE sets both", &["glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.8 0.5 0.1 1}"]),
        lit("lighting/material-front-and-back", "GL_FRONT_AND_BACK material with two-sided lighting on the tube", &["glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1", "glMaterialfv GL_FRONT_AND_BACK GL_AMBIENT_AND_DIFFUSE {0.3 0.8 0.4 1}", "glMaterialfv GL_FRONT_AND_BACK GL_SPECULAR {0.5 0.5 0.5 1}", "glMaterialf GL_FRONT_AND_BACK GL_SHININESS 12"]).on(Scene::Tube),
        lit("lighting/material-back-emission", "GL_BACK emission and shininess with two-sided lighting", &["glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1", "glMaterialfv GL_BACK GL_EMISSION {0.2 0 0.3 1}", "glMaterialfv GL_BACK GL_SPECULAR {1 1 1 1}", "glMaterialf GL_BACK GL_SHININESS 5"]).on(Scene::Tube),
        lit("lighting/material-alpha", "the lit alpha is the material's diffuse alpha, shown by blending", &["glMaterialfv GL_FRONT GL_DIFFUSE {0.9 0.9 0.2 0.5}", "glEnable GL_BLEND", "glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA"]),
        lit("lighting/color-material-default", "GL_COLOR_MATERIAL with the default glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)", &["glEnable GL_COLOR_MATERIAL"]).colors(),
        lit("lighting/color-material-ambient", "glColorMaterial(GL_FRONT, GL_AMBIENT)", &["glColorMaterial GL_FRONT GL_AMBIENT", "glEnable GL_COLOR_MATERIAL", "glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.7 0.7 0.7 1}"]).colors(),
        lit("lighting/color-material-diffuse", "glColorMaterial(GL_FRONT, GL_DIFFUSE)", &["glColorMaterial GL_FRONT GL_DIFFUSE", "glEnable GL_COLOR_MATERIAL"]).colors(),
        lit("lighting/color-material-specular", "glColorMaterial(GL_FRONT, GL_SPECULAR)", &["glColorMaterial GL_FRONT GL_SPECULAR", "glEnable GL_COLOR_MATERIAL", "glMaterialf GL_FRONT GL_SHININESS 8"]).colors(),
        lit("lighting/color-material-emission", "glColorMaterial(GL_FRONT, GL_EMISSION)", &["glColorMaterial GL_FRONT GL_EMISSION", "glEnable GL_COLOR_MATERIAL"]).colors(),
        // glColorMaterial(GL_BACK, ...) alone is left out: Mesa 22.3 does not track the
        // colour per vertex for the back material only (it does for GL_FRONT_AND_BACK);
        // minigl follows GL 1.5 section 2.14.3, checked in tests/mesa_divergences.rs.
        lit("lighting/color-material-front-and-back", "glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE) with two-sided lighting on the tube", &["glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1", "glColorMaterial GL_FRONT_AND_BACK GL_DIFFUSE", "glEnable GL_COLOR_MATERIAL"]).on(Scene::Tube).colors(),
        lit("lighting/color-material-enable-copies", "glEnable(GL_COLOR_MATERIAL) copies the current colour into the tracked parameters (GL 1.5 section 2.14.3)", &["glColor3f 0.9 0.8 0.1", "glEnable GL_COLOR_MATERIAL"]),
        lit("lighting/color-material-enable-pending", "a glMaterial value set just before glEnable(GL_COLOR_MATERIAL) stays (Mesa's pending vertex attribute); the untouched ambient takes the colour", &["glColor3f 0.9 0.8 0.1", "glMaterialfv GL_FRONT_AND_BACK GL_DIFFUSE {0.5 0.5 0.5 1}", "glEnable GL_COLOR_MATERIAL"]),
        lit("lighting/color-material-drops-material", "glMaterial of a tracked parameter while GL_COLOR_MATERIAL is on is dropped", &["glColor3f 0.9 0.8 0.1", "glColorMaterial GL_FRONT_AND_BACK GL_DIFFUSE", "glEnable GL_COLOR_MATERIAL", "glMaterialfv GL_FRONT_AND_BACK GL_DIFFUSE {0.5 0.5 0.5 1}"]),
        lit("lighting/color-material-disabled", "glColorMaterial set but GL_COLOR_MATERIAL disabled: glColor does not change the material", &["glColorMaterial GL_FRONT GL_EMISSION"]).colors(),
        lit("lighting/rescale-normal", "GL_RESCALE_NORMAL under a uniform glScalef(0.6)", &["glEnable GL_RESCALE_NORMAL"]).scale([0.6, 0.6, 0.6]),
        lit("lighting/scaled-no-rescale", "a uniform glScalef(0.6) without normal rescaling: normals grow by 1/0.6", &[]).scale([0.6, 0.6, 0.6]),
        lit("lighting/normalize", "GL_NORMALIZE under a non-uniform scale with normals of length 2", &["glEnable GL_NORMALIZE"]).scale([1.0, 0.6, 0.8]).normal_len(2.0),
        lit("lighting/unnormalized", "normals of length 0.5 without GL_NORMALIZE: darker", &[]).normal_len(0.5),
        lit("lighting/rescale-and-normalize", "GL_RESCALE_NORMAL and GL_NORMALIZE together on a non-uniform scale", &["glEnable GL_RESCALE_NORMAL", "glEnable GL_NORMALIZE"]).scale([0.7, 0.9, 0.7]).normal_len(1.5),
        lit("lighting/eight-lights", "all eight lights, each a different colour and position, some local", &[
            "glLightfv GL_LIGHT0 GL_DIFFUSE {0.3 0 0 1}",
            "glLightfv GL_LIGHT1 GL_DIFFUSE {0 0.3 0 1}", "glLightfv GL_LIGHT1 GL_POSITION {-1 0 0.5 0}", "glEnable GL_LIGHT1",
            "glLightfv GL_LIGHT2 GL_DIFFUSE {0 0 0.4 1}", "glLightfv GL_LIGHT2 GL_POSITION {0 -1 0.3 0}", "glEnable GL_LIGHT2",
            "glLightfv GL_LIGHT3 GL_DIFFUSE {0.3 0.3 0 1}", "glLightfv GL_LIGHT3 GL_POSITION {1 1 1 1}", "glEnable GL_LIGHT3",
            "glLightfv GL_LIGHT4 GL_DIFFUSE {0 0.2 0.3 1}", "glLightfv GL_LIGHT4 GL_POSITION {-1 -1 2 1}", "glEnable GL_LIGHT4",
            "glLightfv GL_LIGHT5 GL_SPECULAR {0.5 0.5 0.5 1}", "glLightfv GL_LIGHT5 GL_POSITION {0.5 0.5 1 0}", "glEnable GL_LIGHT5",
            "glLightfv GL_LIGHT6 GL_AMBIENT {0.1 0 0.1 1}", "glEnable GL_LIGHT6",
            "glLightfv GL_LIGHT7 GL_DIFFUSE {0.2 0.1 0 1}", "glLightfv GL_LIGHT7 GL_POSITION {0 2 0 1}", "glLightf GL_LIGHT7 GL_LINEAR_ATTENUATION 0.5", "glEnable GL_LIGHT7",
            "glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}", "glMaterialf GL_FRONT GL_SHININESS 20",
        ]),
        lit("lighting/light-disabled", "GL_LIGHT1 fully configured but not enabled: no contribution", &["glLightfv GL_LIGHT1 GL_DIFFUSE {1 0 0 1}", "glLightfv GL_LIGHT1 GL_POSITION {-1 0 0 0}"]),
        lit("lighting/position-under-modelview", "light position and spot direction given under a rotation: they are stored in eye coordinates", &[
            "glPushMatrix", "glRotatef 60 0 1 0", "glLightfv GL_LIGHT0 GL_POSITION {0 0 2 1}",
            "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {0 0 -1}", "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 30", "glPopMatrix",
        ]),
        lit("lighting/flat-lit", "GL_FLAT with lighting: each quad takes the lit colour of its provoking vertex", &["glShadeModel GL_FLAT", "glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0}"]).flat(),
        lit("lighting/negative-light", "a negative diffuse light colour subtracts", &["glLightfv GL_LIGHT0 GL_AMBIENT {0.8 0.8 0.8 1}", "glLightfv GL_LIGHT0 GL_DIFFUSE {-0.5 0.2 -0.3 1}"]),
        lit("lighting/over-bright", "lights summing past 1: the colour is clamped", &["glLightfv GL_LIGHT0 GL_DIFFUSE {3 2 1 1}", "glMaterialfv GL_FRONT GL_EMISSION {0.2 0.2 0.2 1}"]),
        lit("lighting/int-variants", "glLighti, glLightiv, glMateriali, glMaterialiv, glLightModeli, glLightModeliv and glLightModelf: integer colours map to [-1, 1]", &[
            "glLightiv GL_LIGHT0 GL_DIFFUSE {2147483647 1073741823 429496729 2147483647}",
            "glLightiv GL_LIGHT0 GL_POSITION {1 2 2 0}",
            "glLighti GL_LIGHT0 GL_SPOT_CUTOFF 180",
            "glMaterialiv GL_FRONT GL_SPECULAR {2147483647 2147483647 2147483647 2147483647}",
            "glMateriali GL_FRONT GL_SHININESS 16",
            "glLightModeliv GL_LIGHT_MODEL_AMBIENT {858993459 0 429496729 2147483647}",
            "glLightModelf GL_LIGHT_MODEL_LOCAL_VIEWER 1",
        ]),
        lit("lighting/combined", "spot, attenuation, local viewer, two-sided, separate specular, colour material and GL_NORMALIZE all at once on the tube", &[
            "glLightfv GL_LIGHT0 GL_POSITION {0.5 1.5 1.5 1}", "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {-0.2 -0.8 -0.6}",
            "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 50", "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 3",
            "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 0.2", "glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION 0.1",
            "glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 1", "glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1",
            "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR",
            "glColorMaterial GL_FRONT_AND_BACK GL_DIFFUSE", "glEnable GL_COLOR_MATERIAL",
            "glMaterialfv GL_FRONT_AND_BACK GL_SPECULAR {0.8 0.8 0.8 1}", "glMaterialf GL_FRONT_AND_BACK GL_SHININESS 25",
            "glEnable GL_NORMALIZE",
        ]).on(Scene::Tube).colors().normal_len(1.7),
        lit("lighting/material-in-begin-end", "glMaterialfv between glBegin and glEnd (legal) changes the diffuse colour per strip", &[]),
    ]
}

/// Emits the normal (of length `len`) and vertex of the unit-sphere point `n`, with a
/// colour from its position when `colors`.
fn emit(b: &mut Builder, n: [f32; 3], p: [f32; 3], len: f32, colors: bool) {
    if colors {
        b.color3([0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.5 + 0.5 * n[2]]);
    }
    b.normal([n[0] * len, n[1] * len, n[2] * len]);
    b.v3(p);
}

fn sphere(b: &mut Builder, len: f32, colors: bool, material_per_strip: bool) {
    let (stacks, slices) = (12, 18);
    let point = |i: usize, j: usize| -> [f32; 3] {
        let lat = (-90.0 + 180.0 * i as f32 / stacks as f32).to_radians();
        let lon = (360.0 * j as f32 / slices as f32).to_radians();
        [lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos()]
    };
    for i in 0..stacks {
        b.l("glBegin GL_QUAD_STRIP");
        if material_per_strip {
            let t = i as f32 / stacks as f32;
            b.l(format!(
                "glMaterialfv GL_FRONT GL_DIFFUSE {{{} {} {} 1}}",
                f(t),
                f(1.0 - t),
                f(0.5)
            ));
        }
        for j in 0..=slices {
            let (hi, lo) = (point(i + 1, j), point(i, j));
            emit(b, hi, hi, len, colors);
            emit(b, lo, lo, len, colors);
        }
        b.l("glEnd");
    }
}

fn plane(b: &mut Builder, len: f32, colors: bool) {
    let n = 14;
    let size = 2.6f32;
    for j in 0..n {
        b.l("glBegin GL_QUAD_STRIP");
        for i in 0..=n {
            for jj in [j + 1, j] {
                let x = -size / 2.0 + size * i as f32 / n as f32;
                let y = -size / 2.0 + size * jj as f32 / n as f32;
                if colors {
                    b.color3([0.5 + x / size, 0.5 + y / size, 0.5]);
                }
                b.normal([0.0, 0.0, len]);
                b.v3([x, y, 0.0]);
            }
        }
        b.l("glEnd");
    }
}

fn tube(b: &mut Builder, len: f32, colors: bool) {
    let slices = 24;
    let rows = 4;
    for r in 0..rows {
        let (z0, z1) = (
            -1.0 + 2.0 * r as f32 / rows as f32,
            -1.0 + 2.0 * (r + 1) as f32 / rows as f32,
        );
        b.l("glBegin GL_QUAD_STRIP");
        for j in 0..=slices {
            let a = (360.0 * j as f32 / slices as f32).to_radians();
            let n = [a.cos(), a.sin(), 0.0];
            for z in [z1, z0] {
                emit(b, n, [0.8 * n[0], 0.8 * n[1], z], len, colors);
            }
        }
        b.l("glEnd");
    }
}

fn build(c: Lit) -> GenCase {
    let mut b = Builder::new(c.name, Class::Shaded, c.about, 96, 96);
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 40 1 1 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    b.l(if c.flat {
        "glShadeModel GL_FLAT"
    } else {
        "glShadeModel GL_SMOOTH"
    });
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    for s in &c.setup {
        b.l(s);
    }
    b.l("glTranslatef 0 0 -4");
    match c.scene {
        Scene::Sphere => b.l("glRotatef 20 1 0 0").l("glRotatef -30 0 1 0"),
        Scene::Plane => b.l("glRotatef -35 1 0 0"),
        Scene::Tube => b.l("glRotatef -50 1 0 0").l("glRotatef 20 0 0 1"),
    };
    if let Some(s) = c.scale {
        b.l(format!("glScalef {} {} {}", f(s[0]), f(s[1]), f(s[2])));
    }
    match c.scene {
        Scene::Sphere => sphere(
            &mut b,
            c.normal_len,
            c.colors,
            c.name.ends_with("in-begin-end"),
        ),
        Scene::Plane => plane(&mut b, c.normal_len, c.colors),
        Scene::Tube => tube(&mut b, c.normal_len, c.colors),
    }
    b.finish()
}

pub(crate) fn cases() -> Vec<GenCase> {
    cases_list().into_iter().map(build).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_set_up_line_survives() {
        for c in cases_list() {
            assert!(c.setup.iter().all(|s| !s.is_empty()), "{}", c.name);
        }
        assert!(cases().len() >= 40);
    }
}
