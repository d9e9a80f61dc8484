//! GLUT's shapes as freeglut 3.4 draws them: every `glutSolid*`/`glutWire*` builds
//! the same vertex, normal (and, for the solid teaset, texture coordinate) arrays as
//! freeglut, with its single-precision arithmetic, and issues the same calls —
//! `glEnableClientState`, `glVertexPointer`, `glNormalPointer`, `glDrawArrays` /
//! `glDrawElements` with 16-bit indices, `glDisableClientState` — as its
//! fixed-function path (`fghDrawGeometrySolid11` / `fghDrawGeometryWire11`), so a
//! GLUT program's shapes reach minigl and Mesa as they reach Mesa from freeglut.
//!
//! Every function is generic over [`Gl`]; the [`Gl`] trait's `glut_*` methods call
//! them (and the [`Recorder`](crate::glt::Recorder) records those as the GLUT call).
//!
//! Where freeglut does not draw (too few slices, a negative sponge level) nothing is
//! issued and the result is `Ok`. Where freeglut's behaviour is undefined (a negative
//! slice or side count: it writes past the arrays it allocated) or a shape would
//! need more than [`MAX_SHAPE_VERTICES`] vertices, nothing is issued and the result
//! is a [`GlutError`] (freeglut would write out of bounds, or need gigabytes).
//! Past 65535 vertices the 16-bit indices wrap, as freeglut's do.

mod geometry;
mod polyhedra;
mod polyhedra_data;
mod round;
mod teapot;
mod teapot_data;

pub use teapot::TeasetNormals;

use crate::gl::*;
use crate::Gl;
use geometry::{Draw, Geometry};
use polyhedra::{
    Polyhedron, CUBE, DODECAHEDRON, ICOSAHEDRON, OCTAHEDRON, RHOMBIC_DODECAHEDRON, TETRAHEDRON,
};
use teapot::Piece;

/// Most vertices one shape may have (about 100 MB of arrays): beyond it a shape is
/// refused with [`GlutError::TooLarge`].
pub const MAX_SHAPE_VERTICES: usize = 1 << 22;

/// Why a shape was not drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlutError {
    /// A negative count, for which freeglut writes past the arrays it allocated.
    NegativeCount {
        /// Which argument (`slices`, `sides`).
        what: &'static str,
        /// Its value.
        value: i32,
    },
    /// The shape would have more than [`MAX_SHAPE_VERTICES`] vertices.
    TooLarge {
        /// The vertices it would have.
        vertices: i64,
    },
}

impl std::fmt::Display for GlutError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GlutError::NegativeCount { what, value } => write!(
                f,
                "{what} {value} is negative: freeglut writes past its arrays for it, so minigl draws nothing"
            ),
            GlutError::TooLarge { vertices } => write!(
                f,
                "the shape would have {vertices} vertices, more than minigl draws in one shape ({MAX_SHAPE_VERTICES})"
            ),
        }
    }
}

impl std::error::Error for GlutError {}

/// The vertex count `f(count)` of a shape whose argument `what` is `count`, checked.
fn vertex_count(
    what: &'static str,
    count: i32,
    f: impl Fn(i64) -> i64,
) -> Result<usize, GlutError> {
    if count < 0 {
        return Err(GlutError::NegativeCount { what, value: count });
    }
    let vertices = f(i64::from(count));
    match usize::try_from(vertices) {
        Ok(n) if n <= MAX_SHAPE_VERTICES => Ok(n),
        _ => Err(GlutError::TooLarge { vertices }),
    }
}

/// Sends a shape's arrays and draws as `fghDrawGeometrySolid11`/`Wire11` do.
fn issue<G: Gl + ?Sized>(gl: &mut G, g: &Geometry) {
    gl.enable_client_state(GL_VERTEX_ARRAY);
    gl.enable_client_state(GL_NORMAL_ARRAY);
    gl.vertex_pointer(3, GL_FLOAT, 0, &ClientMemory::from_slice(&g.vertices));
    gl.normal_pointer(GL_FLOAT, 0, &ClientMemory::from_slice(&g.normals));
    if let Some(t) = &g.tex_coords {
        gl.enable_client_state(GL_TEXTURE_COORD_ARRAY);
        gl.tex_coord_pointer(2, GL_FLOAT, 0, &ClientMemory::from_slice(t));
    }
    for d in &g.draws {
        match d {
            Draw::Arrays { mode, first, count } => gl.draw_arrays(*mode, *first, *count),
            Draw::Elements { mode, indices } => gl.draw_elements(
                *mode,
                indices.len() as i32,
                GL_UNSIGNED_SHORT,
                &ClientMemory::from_slice(indices),
            ),
        }
    }
    gl.disable_client_state(GL_VERTEX_ARRAY);
    gl.disable_client_state(GL_NORMAL_ARRAY);
    if g.tex_coords.is_some() {
        gl.disable_client_state(GL_TEXTURE_COORD_ARRAY);
    }
}

/// Issues a shape that may be refused or empty.
fn draw<G: Gl + ?Sized>(
    gl: &mut G,
    g: Result<Option<Geometry>, GlutError>,
) -> Result<(), GlutError> {
    if let Some(g) = g? {
        issue(gl, &g);
    }
    Ok(())
}

macro_rules! round_shape {
    ($(#[$doc:meta])* $solid:ident, $wire:ident, $gen:path, ($($a:ident),*), ($($n:ident),*)) => {
        $(#[$doc])*
        pub fn $solid<G: Gl + ?Sized>(gl: &mut G $(, $a: f64)* $(, $n: i32)*) -> Result<(), GlutError> {
            draw(gl, $gen($($a as f32,)* $($n,)* false))
        }
        #[doc = concat!("The wire version of [`", stringify!($solid), "`].")]
        pub fn $wire<G: Gl + ?Sized>(gl: &mut G $(, $a: f64)* $(, $n: i32)*) -> Result<(), GlutError> {
            draw(gl, $gen($($a as f32,)* $($n,)* true))
        }
    };
}

round_shape!(
    /// `glutSolidSphere(radius, slices, stacks)`: nothing for no slices or fewer than
    /// 2 stacks.
    solid_sphere, wire_sphere, round::sphere, (radius), (slices, stacks)
);
round_shape!(
    /// `glutSolidCone(base, height, slices, stacks)`: base at z = 0, apex at z = height.
    solid_cone, wire_cone, round::cone, (base, height), (slices, stacks)
);
round_shape!(
    /// `glutSolidCylinder(radius, height, slices, stacks)`, closed at both ends.
    solid_cylinder, wire_cylinder, round::cylinder, (radius, height), (slices, stacks)
);
round_shape!(
    /// `glutSolidTorus(inner, outer, sides, rings)`: nothing for fewer than 2 sides or rings.
    solid_torus, wire_torus, round::torus, (inner, outer), (sides, rings)
);

macro_rules! polyhedron {
    ($(#[$doc:meta])* $solid:ident, $wire:ident, $shape:expr) => {
        $(#[$doc])*
        pub fn $solid<G: Gl + ?Sized>(gl: &mut G) {
            issue(gl, &$shape.geometry(1.0, false));
        }
        #[doc = concat!("The wire version of [`", stringify!($solid), "`].")]
        pub fn $wire<G: Gl + ?Sized>(gl: &mut G) {
            issue(gl, &$shape.geometry(1.0, true));
        }
    };
}

polyhedron!(
    /// `glutSolidTetrahedron`: circumradius 1, a vertex on +x.
    solid_tetrahedron, wire_tetrahedron, TETRAHEDRON
);
polyhedron!(
    /// `glutSolidOctahedron`: vertices on the axes at distance 1.
    solid_octahedron, wire_octahedron, OCTAHEDRON
);
polyhedron!(
    /// `glutSolidDodecahedron`: circumradius √3.
    solid_dodecahedron, wire_dodecahedron, DODECAHEDRON
);
polyhedron!(
    /// `glutSolidIcosahedron`: circumradius 1.
    solid_icosahedron, wire_icosahedron, ICOSAHEDRON
);
polyhedron!(
    /// `glutSolidRhombicDodecahedron`.
    solid_rhombic_dodecahedron, wire_rhombic_dodecahedron, RHOMBIC_DODECAHEDRON
);

fn cube<G: Gl + ?Sized>(gl: &mut G, size: f64, wire_mode: bool) {
    let shape: &Polyhedron<4> = &CUBE;
    issue(gl, &shape.geometry(size as f32, wire_mode));
}

/// `glutSolidCube(size)`: centred on the origin, edges `size` long.
pub fn solid_cube<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    cube(gl, size, false);
}

/// The wire version of [`solid_cube`].
pub fn wire_cube<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    cube(gl, size, true);
}

/// `glutSolidSierpinskiSponge(levels, offset, scale)`: 4^levels tetrahedra.
pub fn solid_sierpinski_sponge<G: Gl + ?Sized>(
    gl: &mut G,
    levels: i32,
    offset: &[f64; 3],
    scale: f64,
) -> Result<(), GlutError> {
    draw(
        gl,
        polyhedra::sierpinski_sponge(levels, *offset, scale as f32, false),
    )
}

/// The wire version of [`solid_sierpinski_sponge`].
pub fn wire_sierpinski_sponge<G: Gl + ?Sized>(
    gl: &mut G,
    levels: i32,
    offset: &[f64; 3],
    scale: f64,
) -> Result<(), GlutError> {
    draw(
        gl,
        polyhedra::sierpinski_sponge(levels, *offset, scale as f32, true),
    )
}

fn teaset<G: Gl + ?Sized>(gl: &mut G, piece: Piece, scale: f32, wire_mode: bool) {
    let g = teapot::teaset(piece, scale, wire_mode, &mut gl.utility_state().teaset);
    issue(gl, &g);
}

/// `glutSolidTeapot(size)`: the Newell teapot with freeglut's bottom, spout along +x,
/// lid up +y. Its normals are those of the first teapot drawn on this `Gl` (see the
/// notes of [`TeasetNormals`]).
pub fn solid_teapot<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    teaset(gl, Piece::Teapot, size as f32, false);
}

/// The wire version of [`solid_teapot`].
pub fn wire_teapot<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    teaset(gl, Piece::Teapot, size as f32, true);
}

/// `glutSolidTeacup(size)` (freeglut scales it by `size / 2.5`).
pub fn solid_teacup<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    teaset(gl, Piece::Teacup, size as f32 / 2.5, false);
}

/// The wire version of [`solid_teacup`].
pub fn wire_teacup<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    teaset(gl, Piece::Teacup, size as f32 / 2.5, true);
}

/// `glutSolidTeaspoon(size)` (freeglut scales it by `size / 2.5`).
pub fn solid_teaspoon<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    teaset(gl, Piece::Teaspoon, size as f32 / 2.5, false);
}

/// The wire version of [`solid_teaspoon`].
pub fn wire_teaspoon<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    teaset(gl, Piece::Teaspoon, size as f32 / 2.5, true);
}

/// A `.glt` call's GLUT problem: the index of the offending argument and what is
/// wrong, for a shape [`solid_sphere`] and the like would refuse.
pub(crate) fn stream_problem(name: &str, int: impl Fn(usize) -> i32) -> Option<(usize, GlutError)> {
    let round = name
        .trim_start_matches("glutSolid")
        .trim_start_matches("glutWire");
    let (arg, size) = match round {
        "Sphere" => (1, round::sphere_size(int(1), int(2))),
        "Cone" => (2, round::cone_size(int(2), int(3))),
        "Cylinder" => (2, round::cylinder_size(int(2), int(3))),
        "Torus" => (2, round::torus_size(int(2), int(3))),
        "SierpinskiSponge" => (0, polyhedra::sponge_size(int(0))),
        _ => return None,
    };
    size.err().map(|e| (arg, e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glt::{parse, Recorder};
    use crate::Context;

    #[test]
    fn undefined_and_oversized_shapes_draw_nothing() {
        let mut rec = Recorder::new(Context::new(4, 4).unwrap());
        assert_eq!(
            solid_sphere(&mut rec, 1.0, -3, 4),
            Err(GlutError::NegativeCount {
                what: "slices",
                value: -3
            })
        );
        assert_eq!(
            wire_cone(&mut rec, 1.0, 1.0, 5000, 5000),
            Err(GlutError::TooLarge {
                vertices: 5000 * 5002 + 1
            })
        );
        assert!(solid_sierpinski_sponge(&mut rec, 10, &[0.0; 3], 1.0).is_err());
        // Nothing to draw is not an error, and issues no call.
        assert_eq!(solid_torus(&mut rec, 0.2, 1.0, 1, 8), Ok(()));
        assert_eq!(wire_sphere(&mut rec, 1.0, 0, 8), Ok(()));
        assert!(rec.calls().is_empty());
        solid_cube(&mut rec, 1.0);
        let names: Vec<&str> = rec.calls().iter().map(|c| c.func.name).collect();
        assert_eq!(
            names,
            [
                "glEnableClientState",
                "glEnableClientState",
                "glVertexPointer",
                "glNormalPointer",
                "glDrawElements",
                "glDisableClientState",
                "glDisableClientState"
            ]
        );
        assert_eq!(rec.inner_mut().get_error(), GL_NO_ERROR);
    }

    #[test]
    fn streams_refuse_what_freeglut_cannot_draw() {
        let e = parse("glutSolidSphere(1, -2, 8)", "s.glt").unwrap_err();
        assert_eq!(e.line, 1);
        assert_eq!(e.col, 20);
        assert!(e.message.contains("slices -2 is negative"), "{e}");
        let e = parse("glutWireSierpinskiSponge 11 {0 0 0} 1", "s.glt").unwrap_err();
        assert!(e.message.contains("more than minigl draws"), "{e}");
        assert!(parse("glutWireSierpinskiSponge 20 {0 0 0} 1", "s.glt").is_ok());
    }

    #[test]
    fn the_recorder_keeps_glut_calls_as_written() {
        let mut rec = Recorder::new(Context::new(8, 8).unwrap());
        rec.glut_solid_teapot(1.0);
        rec.glut_wire_sierpinski_sponge(2, &[0.0, 0.5, 0.0], 1.5);
        let text = crate::glt::write(&rec.stream(8, 8));
        assert_eq!(
            text,
            "@size 8 8\nglutSolidTeapot 1.0\nglutWireSierpinskiSponge 2 {0.0 0.5 0.0} 1.5\n"
        );
    }
}
