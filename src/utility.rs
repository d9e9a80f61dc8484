//! [`UtilityState`]: what the utility libraries, GLU and GLUT, keep between calls on
//! one [`Gl`](crate::Gl). GL never sees it; every `Gl` holds one so that its
//! `glu_*`/`glut_*` methods behave as the libraries do in a program of its own.

/// GLU's quadrics by number and freeglut's teaset normals.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UtilityState {
    /// The quadrics `gluNewQuadric` handed out.
    pub quadrics: crate::glu::Quadrics,
    /// The normals of the first teapot, teacup and teaspoon drawn.
    pub teaset: crate::glut::TeasetNormals,
}
