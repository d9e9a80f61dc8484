//! The features a generated stream can use, for the per-feature table: every feature of
//! the modelled state space the generator covers, one variant each.

/// One feature of a generated stream.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Feature {
    Points,
    Lines,
    LineStrip,
    LineLoop,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
    Smooth,
    Flat,
    PerVertexColor,
    Lighting,
    LocalLight,
    SpotLight,
    Attenuation,
    SeveralLights,
    LightModelAmbient,
    LocalViewer,
    TwoSide,
    SeparateSpecular,
    Material,
    MaterialInBegin,
    BackMaterial,
    ColorMaterial,
    Normalize,
    RescaleNormal,
    Ortho,
    Frustum,
    Perspective,
    LoadMatrixProjective,
    LoadMatrixDegenerate,
    ModelviewTransform,
    LoadMatrixModelview,
    PushPop,
    Viewport,
    DepthRange,
    DepthTest,
    DepthFunc,
    DepthMask,
    NoClear,
    Cull,
    FrontFaceCw,
    PolygonModeLine,
    PolygonModePoint,
    PolygonOffset,
    ClipPlane,
    Scissor,
    ColorMask,
    Blend,
    PointSize,
    LineWidth,
    BeyondViewVolume,
    AcrossEyePlane,
    VertexW,
    TinyCoords,
    HugeCoords,
    PixelGrid,
    SeveralDraws,
    StateBetweenDraws,
    WindowSize,
    Queries,
    Rect,
    LineStipple,
    PolygonStipple,
    LineSmooth,
    PointSmooth,
    AlphaTest,
    LogicOp,
    BlendEquation,
    BlendColor,
    AttribStack,
}

impl Feature {
    /// Every feature, in table order.
    pub const ALL: [Feature; 73] = {
        use Feature::*;
        [
            Points,
            Lines,
            LineStrip,
            LineLoop,
            Triangles,
            TriangleStrip,
            TriangleFan,
            Quads,
            QuadStrip,
            Polygon,
            Smooth,
            Flat,
            PerVertexColor,
            Lighting,
            LocalLight,
            SpotLight,
            Attenuation,
            SeveralLights,
            LightModelAmbient,
            LocalViewer,
            TwoSide,
            SeparateSpecular,
            Material,
            MaterialInBegin,
            BackMaterial,
            ColorMaterial,
            Normalize,
            RescaleNormal,
            Ortho,
            Frustum,
            Perspective,
            LoadMatrixProjective,
            LoadMatrixDegenerate,
            ModelviewTransform,
            LoadMatrixModelview,
            PushPop,
            Viewport,
            DepthRange,
            DepthTest,
            DepthFunc,
            DepthMask,
            NoClear,
            Cull,
            FrontFaceCw,
            PolygonModeLine,
            PolygonModePoint,
            PolygonOffset,
            ClipPlane,
            Scissor,
            ColorMask,
            Blend,
            PointSize,
            LineWidth,
            BeyondViewVolume,
            AcrossEyePlane,
            VertexW,
            TinyCoords,
            HugeCoords,
            PixelGrid,
            SeveralDraws,
            StateBetweenDraws,
            WindowSize,
            Queries,
            Rect,
            LineStipple,
            PolygonStipple,
            LineSmooth,
            PointSmooth,
            AlphaTest,
            LogicOp,
            BlendEquation,
            BlendColor,
            AttribStack,
        ]
    };

    /// The name in the table.
    pub fn name(self) -> &'static str {
        use Feature::*;
        match self {
            Points => "GL_POINTS",
            Lines => "GL_LINES",
            LineStrip => "GL_LINE_STRIP",
            LineLoop => "GL_LINE_LOOP",
            Triangles => "GL_TRIANGLES",
            TriangleStrip => "GL_TRIANGLE_STRIP",
            TriangleFan => "GL_TRIANGLE_FAN",
            Quads => "GL_QUADS",
            QuadStrip => "GL_QUAD_STRIP",
            Polygon => "GL_POLYGON",
            Smooth => "smooth shading",
            Flat => "flat shading",
            PerVertexColor => "colour per vertex",
            Lighting => "lighting",
            LocalLight => "positional light",
            SpotLight => "spot light",
            Attenuation => "attenuation",
            SeveralLights => "several lights",
            LightModelAmbient => "light model ambient",
            LocalViewer => "local viewer",
            TwoSide => "two-sided lighting",
            SeparateSpecular => "separate specular",
            Material => "material",
            MaterialInBegin => "material inside glBegin",
            BackMaterial => "back material",
            ColorMaterial => "colour material",
            Normalize => "GL_NORMALIZE",
            RescaleNormal => "GL_RESCALE_NORMAL",
            Ortho => "glOrtho",
            Frustum => "glFrustum",
            Perspective => "gluPerspective",
            LoadMatrixProjective => "glLoadMatrix projective",
            LoadMatrixDegenerate => "glLoadMatrix degenerate",
            ModelviewTransform => "rotate/translate/scale",
            LoadMatrixModelview => "glLoadMatrix/glMultMatrix modelview",
            PushPop => "push/pop matrix",
            Viewport => "viewport",
            DepthRange => "depth range",
            DepthTest => "depth test",
            DepthFunc => "depth function",
            DepthMask => "depth mask off",
            NoClear => "no glClear",
            Cull => "culling",
            FrontFaceCw => "glFrontFace(GL_CW)",
            PolygonModeLine => "polygon mode line",
            PolygonModePoint => "polygon mode point",
            PolygonOffset => "polygon offset",
            ClipPlane => "user clip plane",
            Scissor => "scissor",
            ColorMask => "colour mask",
            Blend => "blending",
            PointSize => "point size",
            LineWidth => "line width",
            BeyondViewVolume => "beyond the view volume",
            AcrossEyePlane => "across the eye plane",
            VertexW => "glVertex4 with w",
            TinyCoords => "tiny coordinates",
            HugeCoords => "huge coordinates",
            PixelGrid => "vertices on the pixel grid",
            SeveralDraws => "several glBegin/glEnd",
            StateBetweenDraws => "state changes between draws",
            WindowSize => "window size other than the default",
            Queries => "queries (glGetError, glGet)",
            Rect => "glRect",
            LineStipple => "line stipple",
            PolygonStipple => "polygon stipple",
            LineSmooth => "GL_LINE_SMOOTH",
            PointSmooth => "GL_POINT_SMOOTH",
            AlphaTest => "alpha test",
            LogicOp => "logic op",
            BlendEquation => "blend equation",
            BlendColor => "blend colour",
            AttribStack => "attribute stack",
        }
    }

    fn bit(self) -> u128 {
        1u128 << (self as u32)
    }
}

/// A set of features.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Features(u128);

impl Features {
    /// Adds `f`.
    pub fn add(&mut self, f: Feature) {
        self.0 |= f.bit();
    }
    /// Whether `f` is in the set.
    pub fn has(self, f: Feature) -> bool {
        self.0 & f.bit() != 0
    }
    /// The features in the set, in table order.
    pub fn iter(self) -> impl Iterator<Item = Feature> {
        Feature::ALL.into_iter().filter(move |f| self.has(*f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_lists_every_feature_once_in_order() {
        for (i, f) in Feature::ALL.iter().enumerate() {
            assert_eq!(*f as usize, i, "{}", f.name());
        }
        let mut s = Features::default();
        s.add(Feature::Queries);
        s.add(Feature::Points);
        assert_eq!(
            s.iter().collect::<Vec<_>>(),
            [Feature::Points, Feature::Queries]
        );
    }
}
