//! The list of modelled GL functions as Rust methods: one source for the [`Gl`](crate::Gl)
//! trait, the recorder and the Mesa replayer.
//!
//! Each entry is `method "glName" (param: KIND TYPE, ...) -> RET;` where KIND is
//! `val` (a scalar passed by value), `in` (a `const T *` array, `&[T]` in Rust) or
//! `out` (a `T *` result array, `&mut [T]` in Rust). `for_each_gl_function!(m)`
//! calls the macro `m!` once with the whole list, so every consumer sees the same
//! functions with the same C types, in the same order as
//! [`SIGNATURES`](crate::glt::SIGNATURES).

/// Calls `$m! { entries }` with every modelled function; see the module docs.
#[macro_export]
macro_rules! for_each_gl_function {
    ($m:ident) => {
        $m! {
            begin "glBegin" (mode: val GLenum);
            end "glEnd" ();
            vertex2f "glVertex2f" (x: val GLfloat, y: val GLfloat);
            vertex3f "glVertex3f" (x: val GLfloat, y: val GLfloat, z: val GLfloat);
            vertex4f "glVertex4f" (x: val GLfloat, y: val GLfloat, z: val GLfloat, w: val GLfloat);
            vertex2d "glVertex2d" (x: val GLdouble, y: val GLdouble);
            vertex3d "glVertex3d" (x: val GLdouble, y: val GLdouble, z: val GLdouble);
            vertex4d "glVertex4d" (x: val GLdouble, y: val GLdouble, z: val GLdouble, w: val GLdouble);
            vertex2i "glVertex2i" (x: val GLint, y: val GLint);
            vertex3i "glVertex3i" (x: val GLint, y: val GLint, z: val GLint);
            vertex4i "glVertex4i" (x: val GLint, y: val GLint, z: val GLint, w: val GLint);
            vertex2s "glVertex2s" (x: val GLshort, y: val GLshort);
            vertex3s "glVertex3s" (x: val GLshort, y: val GLshort, z: val GLshort);
            vertex4s "glVertex4s" (x: val GLshort, y: val GLshort, z: val GLshort, w: val GLshort);
            vertex2fv "glVertex2fv" (v: in [GLfloat; 2]);
            vertex3fv "glVertex3fv" (v: in [GLfloat; 3]);
            vertex4fv "glVertex4fv" (v: in [GLfloat; 4]);
            vertex2dv "glVertex2dv" (v: in [GLdouble; 2]);
            vertex3dv "glVertex3dv" (v: in [GLdouble; 3]);
            vertex4dv "glVertex4dv" (v: in [GLdouble; 4]);
            vertex2iv "glVertex2iv" (v: in [GLint; 2]);
            vertex3iv "glVertex3iv" (v: in [GLint; 3]);
            vertex4iv "glVertex4iv" (v: in [GLint; 4]);
            vertex2sv "glVertex2sv" (v: in [GLshort; 2]);
            vertex3sv "glVertex3sv" (v: in [GLshort; 3]);
            vertex4sv "glVertex4sv" (v: in [GLshort; 4]);
            normal3f "glNormal3f" (x: val GLfloat, y: val GLfloat, z: val GLfloat);
            normal3d "glNormal3d" (x: val GLdouble, y: val GLdouble, z: val GLdouble);
            normal3b "glNormal3b" (x: val GLbyte, y: val GLbyte, z: val GLbyte);
            normal3s "glNormal3s" (x: val GLshort, y: val GLshort, z: val GLshort);
            normal3i "glNormal3i" (x: val GLint, y: val GLint, z: val GLint);
            normal3fv "glNormal3fv" (v: in [GLfloat; 3]);
            normal3dv "glNormal3dv" (v: in [GLdouble; 3]);
            normal3bv "glNormal3bv" (v: in [GLbyte; 3]);
            normal3sv "glNormal3sv" (v: in [GLshort; 3]);
            normal3iv "glNormal3iv" (v: in [GLint; 3]);
            color3f "glColor3f" (r: val GLfloat, g: val GLfloat, b: val GLfloat);
            color4f "glColor4f" (r: val GLfloat, g: val GLfloat, b: val GLfloat, a: val GLfloat);
            color3d "glColor3d" (r: val GLdouble, g: val GLdouble, b: val GLdouble);
            color4d "glColor4d" (r: val GLdouble, g: val GLdouble, b: val GLdouble, a: val GLdouble);
            color3ub "glColor3ub" (r: val GLubyte, g: val GLubyte, b: val GLubyte);
            color4ub "glColor4ub" (r: val GLubyte, g: val GLubyte, b: val GLubyte, a: val GLubyte);
            color3fv "glColor3fv" (v: in [GLfloat; 3]);
            color4fv "glColor4fv" (v: in [GLfloat; 4]);
            color3dv "glColor3dv" (v: in [GLdouble; 3]);
            color4dv "glColor4dv" (v: in [GLdouble; 4]);
            color3ubv "glColor3ubv" (v: in [GLubyte; 3]);
            color4ubv "glColor4ubv" (v: in [GLubyte; 4]);
            color3b "glColor3b" (r: val GLbyte, g: val GLbyte, b: val GLbyte);
            color4b "glColor4b" (r: val GLbyte, g: val GLbyte, b: val GLbyte, a: val GLbyte);
            color3s "glColor3s" (r: val GLshort, g: val GLshort, b: val GLshort);
            color4s "glColor4s" (r: val GLshort, g: val GLshort, b: val GLshort, a: val GLshort);
            color3i "glColor3i" (r: val GLint, g: val GLint, b: val GLint);
            color4i "glColor4i" (r: val GLint, g: val GLint, b: val GLint, a: val GLint);
            color3us "glColor3us" (r: val GLushort, g: val GLushort, b: val GLushort);
            color4us "glColor4us" (r: val GLushort, g: val GLushort, b: val GLushort, a: val GLushort);
            color3ui "glColor3ui" (r: val GLuint, g: val GLuint, b: val GLuint);
            color4ui "glColor4ui" (r: val GLuint, g: val GLuint, b: val GLuint, a: val GLuint);
            color3bv "glColor3bv" (v: in [GLbyte; 3]);
            color4bv "glColor4bv" (v: in [GLbyte; 4]);
            color3sv "glColor3sv" (v: in [GLshort; 3]);
            color4sv "glColor4sv" (v: in [GLshort; 4]);
            color3iv "glColor3iv" (v: in [GLint; 3]);
            color4iv "glColor4iv" (v: in [GLint; 4]);
            color3usv "glColor3usv" (v: in [GLushort; 3]);
            color4usv "glColor4usv" (v: in [GLushort; 4]);
            color3uiv "glColor3uiv" (v: in [GLuint; 3]);
            color4uiv "glColor4uiv" (v: in [GLuint; 4]);
            edge_flag "glEdgeFlag" (flag: val GLboolean);
            edge_flagv "glEdgeFlagv" (flag: in [GLboolean; 1]);
            rects "glRects" (x1: val GLshort, y1: val GLshort, x2: val GLshort, y2: val GLshort);
            recti "glRecti" (x1: val GLint, y1: val GLint, x2: val GLint, y2: val GLint);
            rectf "glRectf" (x1: val GLfloat, y1: val GLfloat, x2: val GLfloat, y2: val GLfloat);
            rectd "glRectd" (x1: val GLdouble, y1: val GLdouble, x2: val GLdouble, y2: val GLdouble);
            rectsv "glRectsv" (v1: in [GLshort; 2], v2: in [GLshort; 2]);
            rectiv "glRectiv" (v1: in [GLint; 2], v2: in [GLint; 2]);
            rectfv "glRectfv" (v1: in [GLfloat; 2], v2: in [GLfloat; 2]);
            rectdv "glRectdv" (v1: in [GLdouble; 2], v2: in [GLdouble; 2]);
            matrix_mode "glMatrixMode" (mode: val GLenum);
            load_identity "glLoadIdentity" ();
            load_matrixf "glLoadMatrixf" (m: in [GLfloat; 16]);
            load_matrixd "glLoadMatrixd" (m: in [GLdouble; 16]);
            mult_matrixf "glMultMatrixf" (m: in [GLfloat; 16]);
            mult_matrixd "glMultMatrixd" (m: in [GLdouble; 16]);
            push_matrix "glPushMatrix" ();
            pop_matrix "glPopMatrix" ();
            translatef "glTranslatef" (x: val GLfloat, y: val GLfloat, z: val GLfloat);
            translated "glTranslated" (x: val GLdouble, y: val GLdouble, z: val GLdouble);
            rotatef "glRotatef" (angle: val GLfloat, x: val GLfloat, y: val GLfloat, z: val GLfloat);
            rotated "glRotated" (angle: val GLdouble, x: val GLdouble, y: val GLdouble, z: val GLdouble);
            scalef "glScalef" (x: val GLfloat, y: val GLfloat, z: val GLfloat);
            scaled "glScaled" (x: val GLdouble, y: val GLdouble, z: val GLdouble);
            frustum "glFrustum" (left: val GLdouble, right: val GLdouble, bottom: val GLdouble, top: val GLdouble, near: val GLdouble, far: val GLdouble);
            ortho "glOrtho" (left: val GLdouble, right: val GLdouble, bottom: val GLdouble, top: val GLdouble, near: val GLdouble, far: val GLdouble);
            viewport "glViewport" (x: val GLint, y: val GLint, width: val GLsizei, height: val GLsizei);
            depth_range "glDepthRange" (near: val GLdouble, far: val GLdouble);
            clip_plane "glClipPlane" (plane: val GLenum, equation: in [GLdouble; 4]);
            lightf "glLightf" (light: val GLenum, pname: val GLenum, param: val GLfloat);
            lighti "glLighti" (light: val GLenum, pname: val GLenum, param: val GLint);
            lightfv "glLightfv" (light: val GLenum, pname: val GLenum, params: in [GLfloat]);
            lightiv "glLightiv" (light: val GLenum, pname: val GLenum, params: in [GLint]);
            light_modelf "glLightModelf" (pname: val GLenum, param: val GLfloat);
            light_modeli "glLightModeli" (pname: val GLenum, param: val GLint);
            light_modelfv "glLightModelfv" (pname: val GLenum, params: in [GLfloat]);
            light_modeliv "glLightModeliv" (pname: val GLenum, params: in [GLint]);
            materialf "glMaterialf" (face: val GLenum, pname: val GLenum, param: val GLfloat);
            materiali "glMateriali" (face: val GLenum, pname: val GLenum, param: val GLint);
            materialfv "glMaterialfv" (face: val GLenum, pname: val GLenum, params: in [GLfloat]);
            materialiv "glMaterialiv" (face: val GLenum, pname: val GLenum, params: in [GLint]);
            color_material "glColorMaterial" (face: val GLenum, mode: val GLenum);
            shade_model "glShadeModel" (mode: val GLenum);
            point_size "glPointSize" (size: val GLfloat);
            line_width "glLineWidth" (width: val GLfloat);
            line_stipple "glLineStipple" (factor: val GLint, pattern: val GLushort);
            polygon_stipple "glPolygonStipple" (mask: in [GLubyte; 128]);
            get_polygon_stipple "glGetPolygonStipple" (mask: out [GLubyte; 128]);
            cull_face "glCullFace" (mode: val GLenum);
            front_face "glFrontFace" (mode: val GLenum);
            polygon_mode "glPolygonMode" (face: val GLenum, mode: val GLenum);
            polygon_offset "glPolygonOffset" (factor: val GLfloat, units: val GLfloat);
            hint "glHint" (target: val GLenum, mode: val GLenum);
            scissor "glScissor" (x: val GLint, y: val GLint, width: val GLsizei, height: val GLsizei);
            depth_func "glDepthFunc" (func: val GLenum);
            depth_mask "glDepthMask" (flag: val GLboolean);
            alpha_func "glAlphaFunc" (func: val GLenum, reference: val GLclampf);
            blend_func "glBlendFunc" (sfactor: val GLenum, dfactor: val GLenum);
            blend_func_separate "glBlendFuncSeparate" (sfactor_rgb: val GLenum, dfactor_rgb: val GLenum, sfactor_alpha: val GLenum, dfactor_alpha: val GLenum);
            blend_equation "glBlendEquation" (mode: val GLenum);
            blend_color "glBlendColor" (r: val GLclampf, g: val GLclampf, b: val GLclampf, a: val GLclampf);
            logic_op "glLogicOp" (opcode: val GLenum);
            draw_buffer "glDrawBuffer" (mode: val GLenum);
            read_buffer "glReadBuffer" (mode: val GLenum);
            color_mask "glColorMask" (r: val GLboolean, g: val GLboolean, b: val GLboolean, a: val GLboolean);
            clear "glClear" (mask: val GLbitfield);
            clear_color "glClearColor" (r: val GLclampf, g: val GLclampf, b: val GLclampf, a: val GLclampf);
            clear_depth "glClearDepth" (depth: val GLclampd);
            pixel_storei "glPixelStorei" (pname: val GLenum, param: val GLint);
            pixel_storef "glPixelStoref" (pname: val GLenum, param: val GLfloat);
            read_pixels "glReadPixels" (x: val GLint, y: val GLint, width: val GLsizei, height: val GLsizei, format: val GLenum, ty: val GLenum, pixels: out [GLubyte]);
            flush "glFlush" ();
            finish "glFinish" ();
            push_attrib "glPushAttrib" (mask: val GLbitfield);
            pop_attrib "glPopAttrib" ();
            enable "glEnable" (cap: val GLenum);
            disable "glDisable" (cap: val GLenum);
            is_enabled "glIsEnabled" (cap: val GLenum) -> GLboolean;
            get_error "glGetError" () -> GLenum;
            get_string "glGetString" (name: val GLenum) -> Option<String>;
            get_floatv "glGetFloatv" (pname: val GLenum, params: out [GLfloat]);
            get_doublev "glGetDoublev" (pname: val GLenum, params: out [GLdouble]);
            get_integerv "glGetIntegerv" (pname: val GLenum, params: out [GLint]);
            get_booleanv "glGetBooleanv" (pname: val GLenum, params: out [GLboolean]);
            get_lightfv "glGetLightfv" (light: val GLenum, pname: val GLenum, params: out [GLfloat]);
            get_lightiv "glGetLightiv" (light: val GLenum, pname: val GLenum, params: out [GLint]);
            get_materialfv "glGetMaterialfv" (face: val GLenum, pname: val GLenum, params: out [GLfloat]);
            get_materialiv "glGetMaterialiv" (face: val GLenum, pname: val GLenum, params: out [GLint]);
            get_clip_plane "glGetClipPlane" (plane: val GLenum, equation: out [GLdouble; 4]);
            glu_perspective "gluPerspective" (fovy: val GLdouble, aspect: val GLdouble, near: val GLdouble, far: val GLdouble);
            glu_look_at "gluLookAt" (eye_x: val GLdouble, eye_y: val GLdouble, eye_z: val GLdouble, center_x: val GLdouble, center_y: val GLdouble, center_z: val GLdouble, up_x: val GLdouble, up_y: val GLdouble, up_z: val GLdouble);
            glu_ortho2d "gluOrtho2D" (left: val GLdouble, right: val GLdouble, bottom: val GLdouble, top: val GLdouble);
        }
    };
}

/// The Rust type of a parameter of kind `val`, `in` or `out`.
#[macro_export]
#[doc(hidden)]
macro_rules! gl_param_type {
    (val $t:ty) => {
        $t
    };
    (in [$t:ty; $n:literal]) => {
        &[$t; $n]
    };
    (in [$t:ty]) => {
        &[$t]
    };
    (out [$t:ty; $n:literal]) => {
        &mut [$t; $n]
    };
    (out [$t:ty]) => {
        &mut [$t]
    };
}

macro_rules! define_gl_trait {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        /// OpenGL 1.x under its own names: `gl.begin(GL_POLYGON)` for `glBegin(GL_POLYGON)`.
        ///
        /// Implemented by minigl's [`Context`](crate::Context), by the
        /// [`Recorder`](crate::glt::Recorder) that writes calls as a `.glt` stream, and by
        /// the Mesa replayer (crate `minigl-mesa`), so one program drives all three.
        /// A GL error sets the error flag read by `get_error`, exactly as GL does;
        /// an array shorter than the function reads is `GL_INVALID_VALUE`.
        #[allow(clippy::too_many_arguments)]
        pub trait Gl {
            $(
                #[doc = concat!("`", $cname, "`")]
                fn $method(&mut self $(, $p: $crate::gl_param_type!($kind $t))*) $(-> $ret)?;
            )*

            /// The first call so far that asked for GL outside the implementation's
            /// modelled subset (`glEnable(GL_TEXTURE_2D)` on minigl), which GL itself
            /// would not flag; `None` when there was none (always for Mesa, which
            /// models all of GL).
            fn unmodelled(&self) -> Option<&$crate::Unmodelled> {
                self.unmodelled_calls().first()
            }

            /// Every such call so far, oldest first (a context keeps the first
            /// [`MAX_UNMODELLED_KEPT`](crate::api::MAX_UNMODELLED_KEPT)).
            fn unmodelled_calls(&self) -> &[$crate::Unmodelled] {
                &[]
            }

            /// How many such calls there were (all of them, kept or not).
            fn unmodelled_count(&self) -> usize {
                self.unmodelled_calls().len()
            }

            /// The bytes `glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, …)`
            /// writes under the current pack modes (GL 1.5 section 4.3.2): not a GL call,
            /// but what a caller sizing its buffer needs (replayers use it). The default
            /// is the tightly packed size of GL's initial pack modes; minigl's context and
            /// the Mesa backend answer from their pack state.
            fn read_pixels_len(&mut self, width: GLsizei, height: GLsizei) -> usize {
                $crate::api::pixels::read_pixels_len(&Default::default(), width, height)
                    .unwrap_or(usize::MAX)
            }
        }
    };
}

use crate::gl::types::*;
for_each_gl_function!(define_gl_trait);
