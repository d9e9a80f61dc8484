//! Per-vertex stage: transform to eye and clip coordinates and light the vertex
//! (GL 1.5 sections 2.10 and 2.14). Runs at `glVertex` time, with the state current
//! then, so material or colour changes between vertices apply as GL says.

use super::lighting::{dp3, normalize_dp3, LightSetup};
use crate::math::{transform, Mat4};

/// A vertex after the per-vertex stage, ready for primitive assembly and clipping.
/// Every field is interpolated linearly in clip space by the clipper.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Vertex {
    /// Clip coordinates (projection * modelview * object).
    pub clip: [f32; 4],
    /// Eye coordinates (modelview * object): user clip planes and per-fragment lighting.
    pub eye: [f32; 4],
    /// Eye-space normal (per-fragment lighting only).
    pub normal: [f32; 3],
    /// Primary colour for the front (0) and back (1) face.
    pub color: [[f32; 4]; 2],
    /// Secondary colour (separate specular) for front and back.
    pub spec: [[f32; 3]; 2],
    /// Made by the clipper (its window position is then computed without fused
    /// multiply-adds, as Mesa's C clipper does; see `DrawState::window`).
    pub clipped: bool,
    /// The edge flag (`glEdgeFlag`) current at the vertex: the polygon edge that starts
    /// here is drawn in `GL_LINE` and `GL_POINT` polygon modes (GL 1.5 section 2.6.2).
    pub edge: bool,
}

/// The transform and lighting state resolved for a run of vertices.
#[derive(Clone, Debug)]
pub struct VertexSetup {
    /// Modelview matrix.
    pub modelview: Mat4,
    /// Projection * modelview, multiplied in single precision as Mesa does.
    pub mvp: Mat4,
    /// Inverse transpose of the modelview's upper 3×3 (row-major rows of the inverse), for
    /// normals; `None` when lighting happens in object space and takes the normal as given
    /// (`lighting::LightSpace::Object`).
    pub normal_matrix: Option<[[f32; 3]; 3]>,
    /// `GL_RESCALE_NORMAL` factor (1 when disabled), GL 1.5 section 2.10.3.
    pub rescale: f32,
    /// `GL_NORMALIZE`.
    pub normalize: bool,
    /// Resolved lights, or `None` when lighting is disabled.
    pub lighting: Option<LightSetup>,
    /// Compute the back-face colour too (`GL_LIGHT_MODEL_TWO_SIDE`).
    pub two_side: bool,
    /// `GL_SEPARATE_SPECULAR_COLOR`.
    pub separate_specular: bool,
    /// Eye coordinates are needed (clip planes, per-fragment lighting, lighting).
    pub need_eye: bool,
    /// Keep the eye-space normal (per-fragment lighting): vertex colours are then not lit.
    pub per_fragment: bool,
}

impl VertexSetup {
    /// Transforms the normal to eye space (GL 1.5 section 2.10.3), rescaled or normalized:
    /// one `DP3` per component with the inverse's columns, as Mesa's fixed-function
    /// program does (`emit_matrix_transform_vec3`), summed in [`dp3`]'s order.
    pub fn eye_normal(&self, n: [f32; 3]) -> [f32; 3] {
        let mut e = match &self.normal_matrix {
            Some(m) => std::array::from_fn(|i| dp3(n, [m[0][i], m[1][i], m[2][i]])),
            None => n,
        };
        if self.normalize {
            e = normalize_dp3(e);
        } else if self.rescale != 1.0 {
            e = e.map(|c| c * self.rescale);
        }
        e
    }

    /// Runs the per-vertex stage on object position `obj` with the current colour and normal.
    pub fn process(&self, obj: [f32; 4], color: [f32; 4], normal: [f32; 3]) -> Vertex {
        let clip = transform(&self.mvp, obj);
        let eye = if self.need_eye {
            transform(&self.modelview, obj)
        } else {
            [0.0; 4]
        };
        let mut v = Vertex {
            clip,
            eye,
            edge: true,
            ..Vertex::default()
        };
        match &self.lighting {
            Some(lights) => {
                let n = self.eye_normal(normal);
                if self.per_fragment {
                    v.normal = n;
                    v.color = [color; 2];
                } else {
                    let front = lights.shade(eye, n, 0, self.separate_specular);
                    v.color[0] = front.primary;
                    v.spec[0] = front.secondary;
                    if self.two_side {
                        let back =
                            lights.shade(eye, [-n[0], -n[1], -n[2]], 1, self.separate_specular);
                        v.color[1] = back.primary;
                        v.spec[1] = back.secondary;
                    } else {
                        v.color[1] = front.primary;
                        v.spec[1] = front.secondary;
                    }
                }
            }
            None => {
                // GL 1.5 section 2.14: unlit colours are clamped to [0, 1].
                let c = color.map(|c| if c >= 0.0 { c.min(1.0) } else { 0.0 });
                v.color = [c; 2];
            }
        }
        v
    }
}
