//! The list of modelled GL functions as Rust methods: one source for the [`Gl`](crate::Gl)
//! trait, the recorder and the Mesa replayer.
//!
//! Each entry is `method "glName" (param: KIND TYPE, ...) -> RET;` where KIND is
//! `val` (a scalar passed by value), `in` (a `const T *` array, `&[T]` in Rust),
//! `out` (a `T *` result array, `&mut [T]` in Rust), `mem` (a `const GLvoid *` that GL
//! reads as client memory, [`&ClientMemory`](crate::gl::ClientMemory) in Rust) or `mems`
//! (`const GLvoid *const *`, `&[ClientMemory]`). `for_each_gl_function!(m)`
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
            vertex_pointer "glVertexPointer" (size: val GLint, ty: val GLenum, stride: val GLsizei, pointer: mem ClientMemory);
            normal_pointer "glNormalPointer" (ty: val GLenum, stride: val GLsizei, pointer: mem ClientMemory);
            color_pointer "glColorPointer" (size: val GLint, ty: val GLenum, stride: val GLsizei, pointer: mem ClientMemory);
            edge_flag_pointer "glEdgeFlagPointer" (stride: val GLsizei, pointer: mem ClientMemory);
            tex_coord_pointer "glTexCoordPointer" (size: val GLint, ty: val GLenum, stride: val GLsizei, pointer: mem ClientMemory);
            enable_client_state "glEnableClientState" (array: val GLenum);
            disable_client_state "glDisableClientState" (array: val GLenum);
            array_element "glArrayElement" (i: val GLint);
            draw_arrays "glDrawArrays" (mode: val GLenum, first: val GLint, count: val GLsizei);
            draw_elements "glDrawElements" (mode: val GLenum, count: val GLsizei, ty: val GLenum, indices: mem ClientMemory);
            draw_range_elements "glDrawRangeElements" (mode: val GLenum, start: val GLuint, end: val GLuint, count: val GLsizei, ty: val GLenum, indices: mem ClientMemory);
            multi_draw_arrays "glMultiDrawArrays" (mode: val GLenum, first: in [GLint], count: in [GLsizei], drawcount: val GLsizei);
            multi_draw_elements "glMultiDrawElements" (mode: val GLenum, count: in [GLsizei], ty: val GLenum, indices: mems ClientMemory, drawcount: val GLsizei);
            interleaved_arrays "glInterleavedArrays" (format: val GLenum, stride: val GLsizei, pointer: mem ClientMemory);
            push_client_attrib "glPushClientAttrib" (mask: val GLbitfield);
            pop_client_attrib "glPopClientAttrib" ();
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
            new_list "glNewList" (list: val GLuint, mode: val GLenum);
            end_list "glEndList" ();
            call_list "glCallList" (list: val GLuint);
            call_lists "glCallLists" (n: val GLsizei, ty: val GLenum, lists: mem ClientMemory);
            list_base "glListBase" (base: val GLuint);
            gen_lists "glGenLists" (range: val GLsizei) -> GLuint;
            delete_lists "glDeleteLists" (list: val GLuint, range: val GLsizei);
            is_list "glIsList" (list: val GLuint) -> GLboolean;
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
            tex_coord2f "glTexCoord2f" (s: val GLfloat, t: val GLfloat);
        }
    };
}

/// Calls `$m! { entries }` with every modelled GLU and GLUT function, in the order
/// of [`SIGNATURES`](crate::glt::SIGNATURES). Each entry is that of
/// [`for_each_gl_function!`] followed by `=> path;`: the function that implements
/// the call on any [`Gl`](crate::Gl), called as `path(gl, args…)`. These become
/// provided methods of the trait, so a `Gl` implements them by implementing GL; the
/// [`Recorder`](crate::glt::Recorder) overrides them to record the call itself.
#[macro_export]
macro_rules! for_each_utility_function {
    ($m:ident) => {
        $m! {
            glu_perspective "gluPerspective" (fovy: val GLdouble, aspect: val GLdouble, near: val GLdouble, far: val GLdouble) => $crate::glu::perspective;
            glu_look_at "gluLookAt" (eye_x: val GLdouble, eye_y: val GLdouble, eye_z: val GLdouble, center_x: val GLdouble, center_y: val GLdouble, center_z: val GLdouble, up_x: val GLdouble, up_y: val GLdouble, up_z: val GLdouble) => $crate::glu::look_at;
            glu_ortho2d "gluOrtho2D" (left: val GLdouble, right: val GLdouble, bottom: val GLdouble, top: val GLdouble) => $crate::glu::ortho2d;
            glu_pick_matrix "gluPickMatrix" (x: val GLdouble, y: val GLdouble, width: val GLdouble, height: val GLdouble, viewport: in [GLint; 4]) => $crate::glu::pick_matrix;
            glu_project "gluProject" (obj_x: val GLdouble, obj_y: val GLdouble, obj_z: val GLdouble, model: in [GLdouble; 16], proj: in [GLdouble; 16], viewport: in [GLint; 4], win: out [GLdouble; 3]) -> GLint => $crate::glu::handles::project_into;
            glu_un_project "gluUnProject" (win_x: val GLdouble, win_y: val GLdouble, win_z: val GLdouble, model: in [GLdouble; 16], proj: in [GLdouble; 16], viewport: in [GLint; 4], obj: out [GLdouble; 3]) -> GLint => $crate::glu::handles::unproject_into;
            glu_un_project4 "gluUnProject4" (win_x: val GLdouble, win_y: val GLdouble, win_z: val GLdouble, clip_w: val GLdouble, model: in [GLdouble; 16], proj: in [GLdouble; 16], viewport: in [GLint; 4], near: val GLdouble, far: val GLdouble, obj: out [GLdouble; 4]) -> GLint => $crate::glu::handles::unproject4_into;
            glu_error_string "gluErrorString" (code: val GLenum) -> Option<&'static str> => $crate::glu::handles::error_string_of;
            glu_get_string "gluGetString" (name: val GLenum) -> Option<&'static str> => $crate::glu::handles::get_string_of;
            glu_new_quadric "gluNewQuadric" () -> GLuint => $crate::glu::handles::new_quadric;
            glu_quadric_normals "gluQuadricNormals" (quad: val GLuint, normals: val GLenum) => $crate::glu::handles::quadric_normals;
            glu_quadric_orientation "gluQuadricOrientation" (quad: val GLuint, orientation: val GLenum) => $crate::glu::handles::quadric_orientation;
            glu_quadric_draw_style "gluQuadricDrawStyle" (quad: val GLuint, style: val GLenum) => $crate::glu::handles::quadric_draw_style;
            glu_quadric_texture "gluQuadricTexture" (quad: val GLuint, texture: val GLboolean) => $crate::glu::handles::quadric_texture;
            glu_sphere "gluSphere" (quad: val GLuint, radius: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glu::handles::sphere_of;
            glu_cylinder "gluCylinder" (quad: val GLuint, base: val GLdouble, top: val GLdouble, height: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glu::handles::cylinder_of;
            glu_disk "gluDisk" (quad: val GLuint, inner: val GLdouble, outer: val GLdouble, slices: val GLint, loops: val GLint) => $crate::glu::handles::disk_of;
            glu_partial_disk "gluPartialDisk" (quad: val GLuint, inner: val GLdouble, outer: val GLdouble, slices: val GLint, loops: val GLint, start: val GLdouble, sweep: val GLdouble) => $crate::glu::handles::partial_disk_of;
            glu_delete_quadric "gluDeleteQuadric" (quad: val GLuint) => $crate::glu::handles::delete_quadric;
            glut_solid_sphere "glutSolidSphere" (radius: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glut::solid_sphere;
            glut_wire_sphere "glutWireSphere" (radius: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glut::wire_sphere;
            glut_solid_cone "glutSolidCone" (base: val GLdouble, height: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glut::solid_cone;
            glut_wire_cone "glutWireCone" (base: val GLdouble, height: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glut::wire_cone;
            glut_solid_cylinder "glutSolidCylinder" (radius: val GLdouble, height: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glut::solid_cylinder;
            glut_wire_cylinder "glutWireCylinder" (radius: val GLdouble, height: val GLdouble, slices: val GLint, stacks: val GLint) => $crate::glut::wire_cylinder;
            glut_solid_torus "glutSolidTorus" (inner: val GLdouble, outer: val GLdouble, sides: val GLint, rings: val GLint) => $crate::glut::solid_torus;
            glut_wire_torus "glutWireTorus" (inner: val GLdouble, outer: val GLdouble, sides: val GLint, rings: val GLint) => $crate::glut::wire_torus;
            glut_solid_cube "glutSolidCube" (size: val GLdouble) => $crate::glut::solid_cube;
            glut_wire_cube "glutWireCube" (size: val GLdouble) => $crate::glut::wire_cube;
            glut_solid_teapot "glutSolidTeapot" (size: val GLdouble) => $crate::glut::solid_teapot;
            glut_wire_teapot "glutWireTeapot" (size: val GLdouble) => $crate::glut::wire_teapot;
            glut_solid_teacup "glutSolidTeacup" (size: val GLdouble) => $crate::glut::solid_teacup;
            glut_wire_teacup "glutWireTeacup" (size: val GLdouble) => $crate::glut::wire_teacup;
            glut_solid_teaspoon "glutSolidTeaspoon" (size: val GLdouble) => $crate::glut::solid_teaspoon;
            glut_wire_teaspoon "glutWireTeaspoon" (size: val GLdouble) => $crate::glut::wire_teaspoon;
            glut_solid_tetrahedron "glutSolidTetrahedron" () => $crate::glut::solid_tetrahedron;
            glut_wire_tetrahedron "glutWireTetrahedron" () => $crate::glut::wire_tetrahedron;
            glut_solid_octahedron "glutSolidOctahedron" () => $crate::glut::solid_octahedron;
            glut_wire_octahedron "glutWireOctahedron" () => $crate::glut::wire_octahedron;
            glut_solid_dodecahedron "glutSolidDodecahedron" () => $crate::glut::solid_dodecahedron;
            glut_wire_dodecahedron "glutWireDodecahedron" () => $crate::glut::wire_dodecahedron;
            glut_solid_icosahedron "glutSolidIcosahedron" () => $crate::glut::solid_icosahedron;
            glut_wire_icosahedron "glutWireIcosahedron" () => $crate::glut::wire_icosahedron;
            glut_solid_rhombic_dodecahedron "glutSolidRhombicDodecahedron" () => $crate::glut::solid_rhombic_dodecahedron;
            glut_wire_rhombic_dodecahedron "glutWireRhombicDodecahedron" () => $crate::glut::wire_rhombic_dodecahedron;
            glut_solid_sierpinski_sponge "glutSolidSierpinskiSponge" (levels: val GLint, offset: in [GLdouble; 3], scale: val GLdouble) => $crate::glut::solid_sierpinski_sponge;
            glut_wire_sierpinski_sponge "glutWireSierpinskiSponge" (levels: val GLint, offset: in [GLdouble; 3], scale: val GLdouble) => $crate::glut::wire_sierpinski_sponge;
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
    (mem $t:ident) => {
        &$crate::gl::ClientMemory
    };
    (mems $t:ident) => {
        &[$crate::gl::ClientMemory]
    };
}

/// The body of a provided GLU/GLUT method: the call's result when the C function
/// returns one, else nothing (a refused GLUT shape's [`GlutError`](crate::glut::GlutError)
/// is dropped, as C's `void` function has no way to say it).
macro_rules! utility_body {
    ($call:expr) => {{
        let _ = $call;
    }};
    ($call:expr, $ret:ty) => {
        $call
    };
}

/// The GLU and GLUT calls as provided methods of [`Gl`].
macro_rules! define_utility_defaults {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)? => $imp:path;)*) => {
        $(
            #[doc = concat!("`", $cname, "`, issued as the GL calls it makes (see [`", stringify!($imp), "`]).")]
            #[allow(clippy::let_unit_value)]
            fn $method(&mut self $(, $p: $crate::gl_param_type!($kind $t))*) $(-> $ret)? {
                utility_body!($imp(self $(, $p)*) $(, $ret)?)
            }
        )*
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
        ///
        /// The GLU and GLUT calls (`glu_sphere`, `glut_solid_teapot`, …) are provided
        /// methods that issue the GL calls libGLU and freeglut issue; they keep their
        /// state (quadrics, freeglut's caches) in [`Gl::utility_state`].
        ///
        /// Client memory (vertex arrays, `glDrawElements`' indices, `glCallLists`' names)
        /// is passed as [`ClientMemory`](crate::gl::ClientMemory): an immutable block the
        /// implementation keeps alive while its state points at it. GL reads the arrays
        /// when it draws (GL 1.5 section 2.8), so a caller that holds C pointers copies the
        /// bytes a draw reads into blocks and sets the pointers again before each draw; a
        /// draw that would read past the end of a block (or from an enabled array without
        /// one) draws nothing and sets `GL_INVALID_OPERATION`.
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

            /// What GLU and GLUT keep between calls on this `Gl` (not GL state: GL
            /// never sees it).
            fn utility_state(&mut self) -> &mut $crate::utility::UtilityState;

            $crate::for_each_utility_function!(define_utility_defaults);
        }
    };
}

use crate::gl::types::*;
for_each_gl_function!(define_gl_trait);
