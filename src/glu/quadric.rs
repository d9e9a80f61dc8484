//! Quadric objects (GLU 1.3 section 6): the four settings a `GLUquadric` holds, the
//! setters that validate them as libGLU does, and the table of numbered quadrics
//! that the `gluNewQuadric` call of a [`Gl`](crate::Gl) (and of a `.glt` stream)
//! hands out.

use std::collections::BTreeMap;

use super::enums::*;
use crate::gl::types::*;

/// `gluQuadricNormals`: which normals the drawing calls issue.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Normals {
    /// `GLU_SMOOTH` (the initial value): one normal per vertex.
    Smooth,
    /// `GLU_FLAT`: one normal per facet.
    Flat,
    /// `GLU_NONE`: no `glNormal` calls at all.
    None,
}

/// `gluQuadricOrientation`: which way the normals (and the winding) face.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// `GLU_OUTSIDE` (the initial value).
    Outside,
    /// `GLU_INSIDE`.
    Inside,
}

/// `gluQuadricDrawStyle`: the primitives the drawing calls issue.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DrawStyle {
    /// `GLU_FILL` (the initial value): quad strips and triangle fans.
    Fill,
    /// `GLU_LINE`: line strips along both parameter directions.
    Line,
    /// `GLU_SILHOUETTE`: the outline lines only.
    Silhouette,
    /// `GLU_POINT`: the vertices as points.
    Point,
}

/// A GLU error, as libGLU reports it to a quadric's `GLU_ERROR` callback.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GluError {
    /// `GLU_INVALID_ENUM`: a setter was given a value it does not know; the setting is unchanged.
    InvalidEnum,
    /// `GLU_INVALID_VALUE`: a drawing call's size or count is out of range; nothing was drawn.
    InvalidValue,
}

impl GluError {
    /// The GLU enum of this error (`GLU_INVALID_ENUM`, `GLU_INVALID_VALUE`).
    pub fn to_glu(self) -> GLenum {
        match self {
            GluError::InvalidEnum => GLU_INVALID_ENUM,
            GluError::InvalidValue => GLU_INVALID_VALUE,
        }
    }
}

impl std::fmt::Display for GluError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(super::error_string(self.to_glu()).unwrap_or("GLU error"))
    }
}

impl std::error::Error for GluError {}

/// The state of one `GLUquadric`, with libGLU's initial values
/// (`GLU_SMOOTH`, no texture coordinates, `GLU_OUTSIDE`, `GLU_FILL`).
///
/// ```
/// use minigl::glu::{self, DrawStyle, Quadric, GLU_LINE};
/// let mut q = Quadric::default();
/// q.set_draw_style(GLU_LINE).unwrap();
/// assert_eq!(q.draw_style, DrawStyle::Line);
/// assert!(q.set_draw_style(12345).is_err()); // GLU_INVALID_ENUM, setting unchanged
/// assert_eq!(q.draw_style, DrawStyle::Line);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Quadric {
    /// `gluQuadricNormals`.
    pub normals: Normals,
    /// `gluQuadricTexture`: issue `glTexCoord2f` before each vertex.
    pub texture: bool,
    /// `gluQuadricOrientation`.
    pub orientation: Orientation,
    /// `gluQuadricDrawStyle`.
    pub draw_style: DrawStyle,
}

impl Default for Quadric {
    fn default() -> Self {
        Quadric {
            normals: Normals::Smooth,
            texture: false,
            orientation: Orientation::Outside,
            draw_style: DrawStyle::Fill,
        }
    }
}

impl Quadric {
    /// `gluQuadricNormals`: `GLU_SMOOTH`, `GLU_FLAT` or `GLU_NONE`; any other value
    /// is `GLU_INVALID_ENUM` and leaves the setting unchanged.
    pub fn set_normals(&mut self, normals: GLenum) -> Result<(), GluError> {
        self.normals = match normals {
            GLU_SMOOTH => Normals::Smooth,
            GLU_FLAT => Normals::Flat,
            GLU_NONE => Normals::None,
            _ => return Err(GluError::InvalidEnum),
        };
        Ok(())
    }

    /// `gluQuadricTexture`: libGLU stores any non-zero `GLboolean` as "on".
    pub fn set_texture(&mut self, texture: GLboolean) {
        self.texture = texture != 0;
    }

    /// `gluQuadricOrientation`: `GLU_OUTSIDE` or `GLU_INSIDE`, else `GLU_INVALID_ENUM`.
    pub fn set_orientation(&mut self, orientation: GLenum) -> Result<(), GluError> {
        self.orientation = match orientation {
            GLU_OUTSIDE => Orientation::Outside,
            GLU_INSIDE => Orientation::Inside,
            _ => return Err(GluError::InvalidEnum),
        };
        Ok(())
    }

    /// `gluQuadricDrawStyle`: `GLU_FILL`, `GLU_LINE`, `GLU_SILHOUETTE` or `GLU_POINT`,
    /// else `GLU_INVALID_ENUM`.
    pub fn set_draw_style(&mut self, style: GLenum) -> Result<(), GluError> {
        self.draw_style = match style {
            GLU_FILL => DrawStyle::Fill,
            GLU_LINE => DrawStyle::Line,
            GLU_SILHOUETTE => DrawStyle::Silhouette,
            GLU_POINT => DrawStyle::Point,
            _ => return Err(GluError::InvalidEnum),
        };
        Ok(())
    }

    /// True for `GLU_OUTSIDE`.
    pub(crate) fn outside(&self) -> bool {
        self.orientation == Orientation::Outside
    }
}

/// The quadrics a [`Gl`](crate::Gl) has handed out by number: `gluNewQuadric`
/// returns 1, 2, 3, … in order and never reuses a number after `gluDeleteQuadric`,
/// so a `.glt` stream can name the quadric a program received.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Quadrics {
    last: GLuint,
    live: BTreeMap<GLuint, Quadric>,
}

impl Quadrics {
    /// `gluNewQuadric`: a new quadric with the initial settings; its number, or 0
    /// (libGLU's `NULL`) once every number has been handed out.
    pub fn create(&mut self) -> GLuint {
        let Some(next) = self.last.checked_add(1) else {
            return 0;
        };
        self.last = next;
        self.live.insert(next, Quadric::default());
        next
    }

    /// `gluDeleteQuadric`; false when `handle` names no live quadric.
    pub fn delete(&mut self, handle: GLuint) -> bool {
        self.live.remove(&handle).is_some()
    }

    /// The quadric numbered `handle`, if it is live.
    pub fn get(&self, handle: GLuint) -> Option<&Quadric> {
        self.live.get(&handle)
    }

    /// The quadric numbered `handle`, mutably, if it is live.
    pub fn get_mut(&mut self, handle: GLuint) -> Option<&mut Quadric> {
        self.live.get_mut(&handle)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn setters_validate_as_libglu() {
        let mut q = Quadric::default();
        assert_eq!(q.set_normals(GLU_FLAT), Ok(()));
        assert_eq!(q.set_normals(GLU_FILL), Err(GluError::InvalidEnum));
        assert_eq!(q.normals, Normals::Flat);
        assert_eq!(q.set_orientation(GLU_INSIDE), Ok(()));
        assert_eq!(q.set_orientation(GLU_SMOOTH), Err(GluError::InvalidEnum));
        assert!(!q.outside());
        for (e, s) in [
            (GLU_POINT, DrawStyle::Point),
            (GLU_LINE, DrawStyle::Line),
            (GLU_SILHOUETTE, DrawStyle::Silhouette),
            (GLU_FILL, DrawStyle::Fill),
        ] {
            q.set_draw_style(e).unwrap();
            assert_eq!(q.draw_style, s);
        }
        q.set_texture(2);
        assert!(q.texture);
        q.set_texture(0);
        assert!(!q.texture);
        assert_eq!(GluError::InvalidValue.to_string(), "invalid value");
    }

    #[test]
    fn handles_count_up_and_are_never_reused() {
        let mut t = Quadrics::default();
        assert_eq!((t.create(), t.create()), (1, 2));
        assert!(t.delete(1));
        assert!(!t.delete(1));
        assert_eq!(t.create(), 3);
        assert!(t.get(1).is_none());
        t.get_mut(2).unwrap().texture = true;
        assert!(t.get(2).unwrap().texture);
        t.last = GLuint::MAX;
        assert_eq!(t.create(), 0);
    }
}
