//! The lecture's rendering system on top of minigl.
//!
//! The lecture loads a polygon model from a scene file (`.scn`) and object files
//! (`.des`), transforms every vertex world → viewing → screen, culls back faces,
//! computes colours with its illumination model and scan-converts with a z-buffer.
//! This module keeps the lecture's data model ([`Scene`], [`View`], [`Object`],
//! [`Polygon`], [`Material`], [`Light`]) and renders it through the [`Gl`](crate::Gl)
//! trait, so that the same GL call sequence runs on minigl, is recorded as a `.glt`
//! stream and replays on Mesa.
//!
//! * [`Scene::load`] parses a `.scn` file and the `.des` files it names; every
//!   malformed input is a [`SceneError`] naming `file:line:col`.
//! * [`render`] issues the GL calls for one of the five display modes ([`Mode`]),
//!   with GL's lighting equation or the lecture's ([`Lighting`]).
//! * [`shade`] is the lecture's illumination model in double precision.
//! * [`geom`] holds the normals (the lecture's `CalcNormal` and Newell's method),
//!   the object transform and the viewing model.
//!
//! # The window mapping
//! The lecture projects onto a screen at distance `d` from the eye,
//! `x_s = d·x_v/z_v`, `y_s = d·y_v/z_v`, with the screen origin at the centre of the
//! window and y up. minigl takes one screen unit to be one pixel: the screen point
//! `(x_s, y_s)` lands at window coordinates `(W/2 + x_s, H/2 + y_s)` (GL window
//! coordinates, origin at the bottom-left corner, pixel centres at half-integers).
//! The default window is 512 × 512. See [`render`] for how this becomes a
//! `glFrustum` and which near plane clips points behind the eye.

mod error;
pub mod examples;
pub mod geom;
mod parse;
mod render;
pub mod shade;

pub use error::SceneError;
pub use geom::NormalMethod;
pub use parse::{parse_des, parse_scene};
pub use render::{
    frustum_for, render, render_to_image, viewing_matrix, LightAt, Lighting, Mode, RenderError,
    RenderOptions, UnknownName,
};

use glam::{DVec2, DVec3};
use std::path::Path;

/// The viewing parameters of a scene: the eye at spherical coordinates
/// (ρ, θ, φ) around the world origin, looking at the origin, world z up, and the
/// screen at distance `scrn_dist` from the eye.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Distance `d` from the eye to the projection screen (screen units = pixels).
    pub scrn_dist: f64,
    /// Distance ρ of the eye from the world origin.
    pub rho: f64,
    /// Azimuth θ in degrees, from the world x axis toward y.
    pub theta: f64,
    /// Polar angle φ in degrees, from the world z axis.
    pub phi: f64,
}

/// A point light source; at infinity (a directional light toward `(x, y, z)`) or
/// local at `(x, y, z)`, as [`LightAt`] chooses at render time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// World x of the light (its direction when at infinity).
    pub x: f64,
    /// World y of the light.
    pub y: f64,
    /// World z of the light.
    pub z: f64,
    /// Intensity `Ip` of the light.
    pub ip: f64,
}

impl Light {
    /// The light's position (or direction) as a vector.
    pub fn position(&self) -> DVec3 {
        DVec3::new(self.x, self.y, self.z)
    }
}

/// The material of an object: the lecture's `kr, kg, kb, ks, n`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Diffuse (and ambient) reflection coefficient, red, in [0, 1].
    pub kr: f64,
    /// Diffuse (and ambient) reflection coefficient, green, in [0, 1].
    pub kg: f64,
    /// Diffuse (and ambient) reflection coefficient, blue, in [0, 1].
    pub kb: f64,
    /// Specular coefficient, in [0, 1]; highlights take the light's colour.
    pub ks: f64,
    /// Specular exponent (glossiness), ≥ 0.
    pub n: f64,
}

impl Material {
    /// The diffuse coefficients as `[kr, kg, kb]`.
    pub fn kd(&self) -> [f64; 3] {
        [self.kr, self.kg, self.kb]
    }
}

/// The object transform of a scene entry: points are scaled, rotated about x, then
/// y, then z (degrees, right-handed as `glRotate`), then translated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Scale factors `sx, sy, sz`.
    pub scale: [f64; 3],
    /// Rotation angles about x, y, z, in degrees.
    pub rotate: [f64; 3],
    /// Translation `tx, ty, tz`.
    pub translate: [f64; 3],
}

impl Transform {
    /// The identity transform.
    pub const IDENTITY: Transform = Transform {
        scale: [1.0; 3],
        rotate: [0.0; 3],
        translate: [0.0; 3],
    };
}

/// One polygon of an object: vertex indices, counter-clockwise seen from outside.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// Indices into the object's points, from 0; at least 3.
    pub indices: Vec<usize>,
    /// The lecture's back-face test for the current view: the polygon's normal
    /// faces the eye. Always false for a degenerate polygon.
    pub visible: bool,
    /// Unit polygon normal in world coordinates, or zero for a degenerate polygon
    /// (see [`Polygon::is_degenerate`]).
    pub normal: DVec3,
}

impl Polygon {
    /// A degenerate polygon (no area, or its normal method found none) has a zero
    /// normal; minigl skips it in every display mode.
    pub fn is_degenerate(&self) -> bool {
        self.normal == DVec3::ZERO
    }
}

/// One object of a scene: the contents of its `.des` file, its transform and the
/// lecture's three point arrays.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// The object file name as the scene file gives it.
    pub name: String,
    /// The points as the `.des` file gives them.
    pub des_points: Vec<DVec3>,
    /// The points in world coordinates (after the object transform).
    pub world: Vec<DVec3>,
    /// The points in the lecture's (left-handed) viewing coordinates.
    pub viewing: Vec<DVec3>,
    /// The points on the screen (`x_s, y_s`, in pixels from the window centre), or
    /// `None` where `z_v ≤ 0` (behind the eye: clipped, not divided).
    pub screen: Vec<Option<DVec2>>,
    /// The polygons.
    pub polygons: Vec<Polygon>,
    /// Unit vertex normals in world coordinates: the normalized average of the
    /// normals of the non-degenerate polygons sharing the vertex; zero where there
    /// is none or they cancel (the polygon normal is used there).
    pub vertex_normals: Vec<DVec3>,
    /// The material.
    pub material: Material,
    /// The object transform from the scene file.
    pub transform: Transform,
}

impl Object {
    /// An object from its `.des` contents and a transform; computes world points and
    /// normals (Newell's method). Viewing and screen points stay empty until the
    /// object is placed in a [`Scene`].
    pub fn new(
        name: String,
        des_points: Vec<DVec3>,
        polygons: Vec<Vec<usize>>,
        material: Material,
        transform: Transform,
    ) -> Object {
        let mut object = Object {
            name,
            des_points,
            world: Vec::new(),
            viewing: Vec::new(),
            screen: Vec::new(),
            polygons: polygons
                .into_iter()
                .map(|indices| Polygon {
                    indices,
                    visible: false,
                    normal: DVec3::ZERO,
                })
                .collect(),
            vertex_normals: Vec::new(),
            material,
            transform,
        };
        if geom::mirrors(&transform) {
            for polygon in &mut object.polygons {
                polygon.indices[1..].reverse();
            }
        }
        object.apply_transform();
        object.compute_normals(NormalMethod::Newell);
        object
    }

    /// Recomputes the world points from `des_points` and `transform`; call
    /// [`Object::compute_normals`] afterwards. (A transform that mirrors, with a
    /// negative product of the scale factors, turns the polygons clockwise seen
    /// from outside: [`Object::new`] reverses their vertex order, keeping the first
    /// vertex, so that they stay counter-clockwise.)
    pub fn apply_transform(&mut self) {
        let m = geom::object_matrix(&self.transform);
        self.world = self
            .des_points
            .iter()
            .map(|&p| m.transform_point3(p))
            .collect();
    }

    /// Recomputes polygon and vertex normals from the world points.
    pub fn compute_normals(&mut self, method: NormalMethod) {
        for polygon in &mut self.polygons {
            let points: Vec<DVec3> = polygon.indices.iter().map(|&i| self.world[i]).collect();
            polygon.normal = method.normal(&points);
        }
        self.vertex_normals = geom::vertex_normals(self.world.len(), &self.polygons);
    }

    /// Recomputes viewing and screen points and the polygons' `visible` flags for
    /// `view`.
    pub fn apply_view(&mut self, view: &View) {
        self.viewing = self
            .world
            .iter()
            .map(|&p| geom::to_viewing(view, p))
            .collect();
        self.screen = self
            .viewing
            .iter()
            .map(|&v| geom::to_screen(view, v))
            .collect();
        let eye = geom::eye_position(view);
        for polygon in &mut self.polygons {
            polygon.visible = geom::faces_eye(polygon.normal, self.world[polygon.indices[0]], eye);
        }
    }

    /// The unit normal used at corner `corner` of polygon `polygon` for
    /// interpolated shading: the vertex normal, or the polygon normal where the
    /// vertex normal is zero.
    pub fn corner_normal(&self, polygon: usize, corner: usize) -> DVec3 {
        let p = &self.polygons[polygon];
        let n = self.vertex_normals[p.indices[corner]];
        if n == DVec3::ZERO {
            p.normal
        } else {
            n
        }
    }

    /// The centroid (mean of the vertices, world coordinates) of polygon `polygon`.
    pub fn centroid(&self, polygon: usize) -> DVec3 {
        let p = &self.polygons[polygon];
        let sum: DVec3 = p.indices.iter().map(|&i| self.world[i]).sum();
        sum / p.indices.len() as f64
    }
}

/// A scene: the lecture's view, objects, lights and ambient intensity.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Viewing parameters.
    pub view: View,
    /// The objects, in file order.
    pub objects: Vec<Object>,
    /// The point light sources.
    pub lights: Vec<Light>,
    /// Ambient intensity `Ia`.
    pub ia: f64,
}

impl Scene {
    /// Loads a `.scn` file and the `.des` files it names (relative to the scene
    /// file's folder).
    pub fn load(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        parse::load_scene(path.as_ref())
    }

    /// Builds a scene and computes every object's viewing and screen points and
    /// back-face flags.
    pub fn new(view: View, objects: Vec<Object>, lights: Vec<Light>, ia: f64) -> Scene {
        let mut scene = Scene {
            view,
            objects,
            lights,
            ia,
        };
        scene.set_view(view);
        scene
    }

    /// Changes the view and recomputes viewing and screen points and back faces.
    pub fn set_view(&mut self, view: View) {
        self.view = view;
        for object in &mut self.objects {
            object.apply_view(&view);
        }
    }

    /// Recomputes every object's normals with `method`, then its back-face flags.
    pub fn compute_normals(&mut self, method: NormalMethod) {
        for object in &mut self.objects {
            object.compute_normals(method);
            object.apply_view(&self.view);
        }
    }

    /// The eye position in world coordinates.
    pub fn eye(&self) -> DVec3 {
        geom::eye_position(&self.view)
    }
}
