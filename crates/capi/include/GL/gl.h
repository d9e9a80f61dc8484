/* GL/gl.h for minigl's C library (libminigl_c): the OpenGL 1.0-1.5 API, its types,
 * enumerants and entry points, as the library exports them.
 *
 * minigl models a subset of OpenGL 1.x fixed function (see the README's "C programs").
 * Every function declared here is exported; one outside the modelled subset does
 * nothing, sets no GL error and reports itself once on stderr (MINIGL_QUIET=1 silences
 * the report, MINIGL_STRICT=1 makes it fatal).
 *
 * Written from the OpenGL 1.5 specification's function and token lists. */
#ifndef MINIGL_GL_H
#define MINIGL_GL_H
/* The guards of other gl.h files, so that headers written for them (glext.h) see this one. */
#define __gl_h_
#define __GL_H__

#include <stddef.h>

#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#ifndef APIENTRY
#define APIENTRY GLAPIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Scalar types (OpenGL 1.5, Table 2.2). */
typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef signed char GLbyte;
typedef short GLshort;
typedef int GLint;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef int GLsizei;
typedef float GLfloat;
typedef float GLclampf;
typedef double GLdouble;
typedef double GLclampd;
typedef ptrdiff_t GLintptr;
typedef ptrdiff_t GLsizeiptr;

/* The versions whose entry points this header declares. */
#define GL_VERSION_1_1 1
#define GL_VERSION_1_2 1
#define GL_VERSION_1_3 1
#define GL_VERSION_1_4 1
#define GL_VERSION_1_5 1

/* Enumerants. */
#define GL_ARB_imaging                           1
#define GL_FALSE                                 0
#define GL_TRUE                                  1
#define GL_BYTE                                  0x1400
#define GL_UNSIGNED_BYTE                         0x1401
#define GL_SHORT                                 0x1402
#define GL_UNSIGNED_SHORT                        0x1403
#define GL_INT                                   0x1404
#define GL_UNSIGNED_INT                          0x1405
#define GL_FLOAT                                 0x1406
#define GL_2_BYTES                               0x1407
#define GL_3_BYTES                               0x1408
#define GL_4_BYTES                               0x1409
#define GL_DOUBLE                                0x140A
#define GL_POINTS                                0x0000
#define GL_LINES                                 0x0001
#define GL_LINE_LOOP                             0x0002
#define GL_LINE_STRIP                            0x0003
#define GL_TRIANGLES                             0x0004
#define GL_TRIANGLE_STRIP                        0x0005
#define GL_TRIANGLE_FAN                          0x0006
#define GL_QUADS                                 0x0007
#define GL_QUAD_STRIP                            0x0008
#define GL_POLYGON                               0x0009
#define GL_VERTEX_ARRAY                          0x8074
#define GL_NORMAL_ARRAY                          0x8075
#define GL_COLOR_ARRAY                           0x8076
#define GL_INDEX_ARRAY                           0x8077
#define GL_TEXTURE_COORD_ARRAY                   0x8078
#define GL_EDGE_FLAG_ARRAY                       0x8079
#define GL_VERTEX_ARRAY_SIZE                     0x807A
#define GL_VERTEX_ARRAY_TYPE                     0x807B
#define GL_VERTEX_ARRAY_STRIDE                   0x807C
#define GL_NORMAL_ARRAY_TYPE                     0x807E
#define GL_NORMAL_ARRAY_STRIDE                   0x807F
#define GL_COLOR_ARRAY_SIZE                      0x8081
#define GL_COLOR_ARRAY_TYPE                      0x8082
#define GL_COLOR_ARRAY_STRIDE                    0x8083
#define GL_INDEX_ARRAY_TYPE                      0x8085
#define GL_INDEX_ARRAY_STRIDE                    0x8086
#define GL_TEXTURE_COORD_ARRAY_SIZE              0x8088
#define GL_TEXTURE_COORD_ARRAY_TYPE              0x8089
#define GL_TEXTURE_COORD_ARRAY_STRIDE            0x808A
#define GL_EDGE_FLAG_ARRAY_STRIDE                0x808C
#define GL_VERTEX_ARRAY_POINTER                  0x808E
#define GL_NORMAL_ARRAY_POINTER                  0x808F
#define GL_COLOR_ARRAY_POINTER                   0x8090
#define GL_INDEX_ARRAY_POINTER                   0x8091
#define GL_TEXTURE_COORD_ARRAY_POINTER           0x8092
#define GL_EDGE_FLAG_ARRAY_POINTER               0x8093
#define GL_V2F                                   0x2A20
#define GL_V3F                                   0x2A21
#define GL_C4UB_V2F                              0x2A22
#define GL_C4UB_V3F                              0x2A23
#define GL_C3F_V3F                               0x2A24
#define GL_N3F_V3F                               0x2A25
#define GL_C4F_N3F_V3F                           0x2A26
#define GL_T2F_V3F                               0x2A27
#define GL_T4F_V4F                               0x2A28
#define GL_T2F_C4UB_V3F                          0x2A29
#define GL_T2F_C3F_V3F                           0x2A2A
#define GL_T2F_N3F_V3F                           0x2A2B
#define GL_T2F_C4F_N3F_V3F                       0x2A2C
#define GL_T4F_C4F_N3F_V4F                       0x2A2D
#define GL_MATRIX_MODE                           0x0BA0
#define GL_MODELVIEW                             0x1700
#define GL_PROJECTION                            0x1701
#define GL_TEXTURE                               0x1702
#define GL_POINT_SMOOTH                          0x0B10
#define GL_POINT_SIZE                            0x0B11
#define GL_POINT_SIZE_GRANULARITY                0x0B13
#define GL_POINT_SIZE_RANGE                      0x0B12
#define GL_LINE_SMOOTH                           0x0B20
#define GL_LINE_STIPPLE                          0x0B24
#define GL_LINE_STIPPLE_PATTERN                  0x0B25
#define GL_LINE_STIPPLE_REPEAT                   0x0B26
#define GL_LINE_WIDTH                            0x0B21
#define GL_LINE_WIDTH_GRANULARITY                0x0B23
#define GL_LINE_WIDTH_RANGE                      0x0B22
#define GL_POINT                                 0x1B00
#define GL_LINE                                  0x1B01
#define GL_FILL                                  0x1B02
#define GL_CW                                    0x0900
#define GL_CCW                                   0x0901
#define GL_FRONT                                 0x0404
#define GL_BACK                                  0x0405
#define GL_POLYGON_MODE                          0x0B40
#define GL_POLYGON_SMOOTH                        0x0B41
#define GL_POLYGON_STIPPLE                       0x0B42
#define GL_EDGE_FLAG                             0x0B43
#define GL_CULL_FACE                             0x0B44
#define GL_CULL_FACE_MODE                        0x0B45
#define GL_FRONT_FACE                            0x0B46
#define GL_POLYGON_OFFSET_FACTOR                 0x8038
#define GL_POLYGON_OFFSET_UNITS                  0x2A00
#define GL_POLYGON_OFFSET_POINT                  0x2A01
#define GL_POLYGON_OFFSET_LINE                   0x2A02
#define GL_POLYGON_OFFSET_FILL                   0x8037
#define GL_COMPILE                               0x1300
#define GL_COMPILE_AND_EXECUTE                   0x1301
#define GL_LIST_BASE                             0x0B32
#define GL_LIST_INDEX                            0x0B33
#define GL_LIST_MODE                             0x0B30
#define GL_NEVER                                 0x0200
#define GL_LESS                                  0x0201
#define GL_EQUAL                                 0x0202
#define GL_LEQUAL                                0x0203
#define GL_GREATER                               0x0204
#define GL_NOTEQUAL                              0x0205
#define GL_GEQUAL                                0x0206
#define GL_ALWAYS                                0x0207
#define GL_DEPTH_TEST                            0x0B71
#define GL_DEPTH_BITS                            0x0D56
#define GL_DEPTH_CLEAR_VALUE                     0x0B73
#define GL_DEPTH_FUNC                            0x0B74
#define GL_DEPTH_RANGE                           0x0B70
#define GL_DEPTH_WRITEMASK                       0x0B72
#define GL_DEPTH_COMPONENT                       0x1902
#define GL_LIGHTING                              0x0B50
#define GL_LIGHT0                                0x4000
#define GL_LIGHT1                                0x4001
#define GL_LIGHT2                                0x4002
#define GL_LIGHT3                                0x4003
#define GL_LIGHT4                                0x4004
#define GL_LIGHT5                                0x4005
#define GL_LIGHT6                                0x4006
#define GL_LIGHT7                                0x4007
#define GL_SPOT_EXPONENT                         0x1205
#define GL_SPOT_CUTOFF                           0x1206
#define GL_CONSTANT_ATTENUATION                  0x1207
#define GL_LINEAR_ATTENUATION                    0x1208
#define GL_QUADRATIC_ATTENUATION                 0x1209
#define GL_AMBIENT                               0x1200
#define GL_DIFFUSE                               0x1201
#define GL_SPECULAR                              0x1202
#define GL_SHININESS                             0x1601
#define GL_EMISSION                              0x1600
#define GL_POSITION                              0x1203
#define GL_SPOT_DIRECTION                        0x1204
#define GL_AMBIENT_AND_DIFFUSE                   0x1602
#define GL_COLOR_INDEXES                         0x1603
#define GL_LIGHT_MODEL_TWO_SIDE                  0x0B52
#define GL_LIGHT_MODEL_LOCAL_VIEWER              0x0B51
#define GL_LIGHT_MODEL_AMBIENT                   0x0B53
#define GL_FRONT_AND_BACK                        0x0408
#define GL_SHADE_MODEL                           0x0B54
#define GL_FLAT                                  0x1D00
#define GL_SMOOTH                                0x1D01
#define GL_COLOR_MATERIAL                        0x0B57
#define GL_COLOR_MATERIAL_FACE                   0x0B55
#define GL_COLOR_MATERIAL_PARAMETER              0x0B56
#define GL_NORMALIZE                             0x0BA1
#define GL_CLIP_PLANE0                           0x3000
#define GL_CLIP_PLANE1                           0x3001
#define GL_CLIP_PLANE2                           0x3002
#define GL_CLIP_PLANE3                           0x3003
#define GL_CLIP_PLANE4                           0x3004
#define GL_CLIP_PLANE5                           0x3005
#define GL_ACCUM_RED_BITS                        0x0D58
#define GL_ACCUM_GREEN_BITS                      0x0D59
#define GL_ACCUM_BLUE_BITS                       0x0D5A
#define GL_ACCUM_ALPHA_BITS                      0x0D5B
#define GL_ACCUM_CLEAR_VALUE                     0x0B80
#define GL_ACCUM                                 0x0100
#define GL_ADD                                   0x0104
#define GL_LOAD                                  0x0101
#define GL_MULT                                  0x0103
#define GL_RETURN                                0x0102
#define GL_ALPHA_TEST                            0x0BC0
#define GL_ALPHA_TEST_REF                        0x0BC2
#define GL_ALPHA_TEST_FUNC                       0x0BC1
#define GL_BLEND                                 0x0BE2
#define GL_BLEND_SRC                             0x0BE1
#define GL_BLEND_DST                             0x0BE0
#define GL_ZERO                                  0
#define GL_ONE                                   1
#define GL_SRC_COLOR                             0x0300
#define GL_ONE_MINUS_SRC_COLOR                   0x0301
#define GL_SRC_ALPHA                             0x0302
#define GL_ONE_MINUS_SRC_ALPHA                   0x0303
#define GL_DST_ALPHA                             0x0304
#define GL_ONE_MINUS_DST_ALPHA                   0x0305
#define GL_DST_COLOR                             0x0306
#define GL_ONE_MINUS_DST_COLOR                   0x0307
#define GL_SRC_ALPHA_SATURATE                    0x0308
#define GL_FEEDBACK                              0x1C01
#define GL_RENDER                                0x1C00
#define GL_SELECT                                0x1C02
#define GL_2D                                    0x0600
#define GL_3D                                    0x0601
#define GL_3D_COLOR                              0x0602
#define GL_3D_COLOR_TEXTURE                      0x0603
#define GL_4D_COLOR_TEXTURE                      0x0604
#define GL_POINT_TOKEN                           0x0701
#define GL_LINE_TOKEN                            0x0702
#define GL_LINE_RESET_TOKEN                      0x0707
#define GL_POLYGON_TOKEN                         0x0703
#define GL_BITMAP_TOKEN                          0x0704
#define GL_DRAW_PIXEL_TOKEN                      0x0705
#define GL_COPY_PIXEL_TOKEN                      0x0706
#define GL_PASS_THROUGH_TOKEN                    0x0700
#define GL_FEEDBACK_BUFFER_POINTER               0x0DF0
#define GL_FEEDBACK_BUFFER_SIZE                  0x0DF1
#define GL_FEEDBACK_BUFFER_TYPE                  0x0DF2
#define GL_SELECTION_BUFFER_POINTER              0x0DF3
#define GL_SELECTION_BUFFER_SIZE                 0x0DF4
#define GL_FOG                                   0x0B60
#define GL_FOG_MODE                              0x0B65
#define GL_FOG_DENSITY                           0x0B62
#define GL_FOG_COLOR                             0x0B66
#define GL_FOG_INDEX                             0x0B61
#define GL_FOG_START                             0x0B63
#define GL_FOG_END                               0x0B64
#define GL_LINEAR                                0x2601
#define GL_EXP                                   0x0800
#define GL_EXP2                                  0x0801
#define GL_LOGIC_OP                              0x0BF1
#define GL_INDEX_LOGIC_OP                        0x0BF1
#define GL_COLOR_LOGIC_OP                        0x0BF2
#define GL_LOGIC_OP_MODE                         0x0BF0
#define GL_CLEAR                                 0x1500
#define GL_SET                                   0x150F
#define GL_COPY                                  0x1503
#define GL_COPY_INVERTED                         0x150C
#define GL_NOOP                                  0x1505
#define GL_INVERT                                0x150A
#define GL_AND                                   0x1501
#define GL_NAND                                  0x150E
#define GL_OR                                    0x1507
#define GL_NOR                                   0x1508
#define GL_XOR                                   0x1506
#define GL_EQUIV                                 0x1509
#define GL_AND_REVERSE                           0x1502
#define GL_AND_INVERTED                          0x1504
#define GL_OR_REVERSE                            0x150B
#define GL_OR_INVERTED                           0x150D
#define GL_STENCIL_BITS                          0x0D57
#define GL_STENCIL_TEST                          0x0B90
#define GL_STENCIL_CLEAR_VALUE                   0x0B91
#define GL_STENCIL_FUNC                          0x0B92
#define GL_STENCIL_VALUE_MASK                    0x0B93
#define GL_STENCIL_FAIL                          0x0B94
#define GL_STENCIL_PASS_DEPTH_FAIL               0x0B95
#define GL_STENCIL_PASS_DEPTH_PASS               0x0B96
#define GL_STENCIL_REF                           0x0B97
#define GL_STENCIL_WRITEMASK                     0x0B98
#define GL_STENCIL_INDEX                         0x1901
#define GL_KEEP                                  0x1E00
#define GL_REPLACE                               0x1E01
#define GL_INCR                                  0x1E02
#define GL_DECR                                  0x1E03
#define GL_NONE                                  0
#define GL_LEFT                                  0x0406
#define GL_RIGHT                                 0x0407
#define GL_FRONT_LEFT                            0x0400
#define GL_FRONT_RIGHT                           0x0401
#define GL_BACK_LEFT                             0x0402
#define GL_BACK_RIGHT                            0x0403
#define GL_AUX0                                  0x0409
#define GL_AUX1                                  0x040A
#define GL_AUX2                                  0x040B
#define GL_AUX3                                  0x040C
#define GL_COLOR_INDEX                           0x1900
#define GL_RED                                   0x1903
#define GL_GREEN                                 0x1904
#define GL_BLUE                                  0x1905
#define GL_ALPHA                                 0x1906
#define GL_LUMINANCE                             0x1909
#define GL_LUMINANCE_ALPHA                       0x190A
#define GL_ALPHA_BITS                            0x0D55
#define GL_RED_BITS                              0x0D52
#define GL_GREEN_BITS                            0x0D53
#define GL_BLUE_BITS                             0x0D54
#define GL_INDEX_BITS                            0x0D51
#define GL_SUBPIXEL_BITS                         0x0D50
#define GL_AUX_BUFFERS                           0x0C00
#define GL_READ_BUFFER                           0x0C02
#define GL_DRAW_BUFFER                           0x0C01
#define GL_DOUBLEBUFFER                          0x0C32
#define GL_STEREO                                0x0C33
#define GL_BITMAP                                0x1A00
#define GL_COLOR                                 0x1800
#define GL_DEPTH                                 0x1801
#define GL_STENCIL                               0x1802
#define GL_DITHER                                0x0BD0
#define GL_RGB                                   0x1907
#define GL_RGBA                                  0x1908
#define GL_MAX_LIST_NESTING                      0x0B31
#define GL_MAX_EVAL_ORDER                        0x0D30
#define GL_MAX_LIGHTS                            0x0D31
#define GL_MAX_CLIP_PLANES                       0x0D32
#define GL_MAX_TEXTURE_SIZE                      0x0D33
#define GL_MAX_PIXEL_MAP_TABLE                   0x0D34
#define GL_MAX_ATTRIB_STACK_DEPTH                0x0D35
#define GL_MAX_MODELVIEW_STACK_DEPTH             0x0D36
#define GL_MAX_NAME_STACK_DEPTH                  0x0D37
#define GL_MAX_PROJECTION_STACK_DEPTH            0x0D38
#define GL_MAX_TEXTURE_STACK_DEPTH               0x0D39
#define GL_MAX_VIEWPORT_DIMS                     0x0D3A
#define GL_MAX_CLIENT_ATTRIB_STACK_DEPTH         0x0D3B
#define GL_ATTRIB_STACK_DEPTH                    0x0BB0
#define GL_CLIENT_ATTRIB_STACK_DEPTH             0x0BB1
#define GL_COLOR_CLEAR_VALUE                     0x0C22
#define GL_COLOR_WRITEMASK                       0x0C23
#define GL_CURRENT_INDEX                         0x0B01
#define GL_CURRENT_COLOR                         0x0B00
#define GL_CURRENT_NORMAL                        0x0B02
#define GL_CURRENT_RASTER_COLOR                  0x0B04
#define GL_CURRENT_RASTER_DISTANCE               0x0B09
#define GL_CURRENT_RASTER_INDEX                  0x0B05
#define GL_CURRENT_RASTER_POSITION               0x0B07
#define GL_CURRENT_RASTER_TEXTURE_COORDS         0x0B06
#define GL_CURRENT_RASTER_POSITION_VALID         0x0B08
#define GL_CURRENT_TEXTURE_COORDS                0x0B03
#define GL_INDEX_CLEAR_VALUE                     0x0C20
#define GL_INDEX_MODE                            0x0C30
#define GL_INDEX_WRITEMASK                       0x0C21
#define GL_MODELVIEW_MATRIX                      0x0BA6
#define GL_MODELVIEW_STACK_DEPTH                 0x0BA3
#define GL_NAME_STACK_DEPTH                      0x0D70
#define GL_PROJECTION_MATRIX                     0x0BA7
#define GL_PROJECTION_STACK_DEPTH                0x0BA4
#define GL_RENDER_MODE                           0x0C40
#define GL_RGBA_MODE                             0x0C31
#define GL_TEXTURE_MATRIX                        0x0BA8
#define GL_TEXTURE_STACK_DEPTH                   0x0BA5
#define GL_VIEWPORT                              0x0BA2
#define GL_AUTO_NORMAL                           0x0D80
#define GL_MAP1_COLOR_4                          0x0D90
#define GL_MAP1_INDEX                            0x0D91
#define GL_MAP1_NORMAL                           0x0D92
#define GL_MAP1_TEXTURE_COORD_1                  0x0D93
#define GL_MAP1_TEXTURE_COORD_2                  0x0D94
#define GL_MAP1_TEXTURE_COORD_3                  0x0D95
#define GL_MAP1_TEXTURE_COORD_4                  0x0D96
#define GL_MAP1_VERTEX_3                         0x0D97
#define GL_MAP1_VERTEX_4                         0x0D98
#define GL_MAP2_COLOR_4                          0x0DB0
#define GL_MAP2_INDEX                            0x0DB1
#define GL_MAP2_NORMAL                           0x0DB2
#define GL_MAP2_TEXTURE_COORD_1                  0x0DB3
#define GL_MAP2_TEXTURE_COORD_2                  0x0DB4
#define GL_MAP2_TEXTURE_COORD_3                  0x0DB5
#define GL_MAP2_TEXTURE_COORD_4                  0x0DB6
#define GL_MAP2_VERTEX_3                         0x0DB7
#define GL_MAP2_VERTEX_4                         0x0DB8
#define GL_MAP1_GRID_DOMAIN                      0x0DD0
#define GL_MAP1_GRID_SEGMENTS                    0x0DD1
#define GL_MAP2_GRID_DOMAIN                      0x0DD2
#define GL_MAP2_GRID_SEGMENTS                    0x0DD3
#define GL_COEFF                                 0x0A00
#define GL_ORDER                                 0x0A01
#define GL_DOMAIN                                0x0A02
#define GL_PERSPECTIVE_CORRECTION_HINT           0x0C50
#define GL_POINT_SMOOTH_HINT                     0x0C51
#define GL_LINE_SMOOTH_HINT                      0x0C52
#define GL_POLYGON_SMOOTH_HINT                   0x0C53
#define GL_FOG_HINT                              0x0C54
#define GL_DONT_CARE                             0x1100
#define GL_FASTEST                               0x1101
#define GL_NICEST                                0x1102
#define GL_SCISSOR_BOX                           0x0C10
#define GL_SCISSOR_TEST                          0x0C11
#define GL_MAP_COLOR                             0x0D10
#define GL_MAP_STENCIL                           0x0D11
#define GL_INDEX_SHIFT                           0x0D12
#define GL_INDEX_OFFSET                          0x0D13
#define GL_RED_SCALE                             0x0D14
#define GL_RED_BIAS                              0x0D15
#define GL_GREEN_SCALE                           0x0D18
#define GL_GREEN_BIAS                            0x0D19
#define GL_BLUE_SCALE                            0x0D1A
#define GL_BLUE_BIAS                             0x0D1B
#define GL_ALPHA_SCALE                           0x0D1C
#define GL_ALPHA_BIAS                            0x0D1D
#define GL_DEPTH_SCALE                           0x0D1E
#define GL_DEPTH_BIAS                            0x0D1F
#define GL_PIXEL_MAP_S_TO_S_SIZE                 0x0CB1
#define GL_PIXEL_MAP_I_TO_I_SIZE                 0x0CB0
#define GL_PIXEL_MAP_I_TO_R_SIZE                 0x0CB2
#define GL_PIXEL_MAP_I_TO_G_SIZE                 0x0CB3
#define GL_PIXEL_MAP_I_TO_B_SIZE                 0x0CB4
#define GL_PIXEL_MAP_I_TO_A_SIZE                 0x0CB5
#define GL_PIXEL_MAP_R_TO_R_SIZE                 0x0CB6
#define GL_PIXEL_MAP_G_TO_G_SIZE                 0x0CB7
#define GL_PIXEL_MAP_B_TO_B_SIZE                 0x0CB8
#define GL_PIXEL_MAP_A_TO_A_SIZE                 0x0CB9
#define GL_PIXEL_MAP_S_TO_S                      0x0C71
#define GL_PIXEL_MAP_I_TO_I                      0x0C70
#define GL_PIXEL_MAP_I_TO_R                      0x0C72
#define GL_PIXEL_MAP_I_TO_G                      0x0C73
#define GL_PIXEL_MAP_I_TO_B                      0x0C74
#define GL_PIXEL_MAP_I_TO_A                      0x0C75
#define GL_PIXEL_MAP_R_TO_R                      0x0C76
#define GL_PIXEL_MAP_G_TO_G                      0x0C77
#define GL_PIXEL_MAP_B_TO_B                      0x0C78
#define GL_PIXEL_MAP_A_TO_A                      0x0C79
#define GL_PACK_ALIGNMENT                        0x0D05
#define GL_PACK_LSB_FIRST                        0x0D01
#define GL_PACK_ROW_LENGTH                       0x0D02
#define GL_PACK_SKIP_PIXELS                      0x0D04
#define GL_PACK_SKIP_ROWS                        0x0D03
#define GL_PACK_SWAP_BYTES                       0x0D00
#define GL_UNPACK_ALIGNMENT                      0x0CF5
#define GL_UNPACK_LSB_FIRST                      0x0CF1
#define GL_UNPACK_ROW_LENGTH                     0x0CF2
#define GL_UNPACK_SKIP_PIXELS                    0x0CF4
#define GL_UNPACK_SKIP_ROWS                      0x0CF3
#define GL_UNPACK_SWAP_BYTES                     0x0CF0
#define GL_ZOOM_X                                0x0D16
#define GL_ZOOM_Y                                0x0D17
#define GL_TEXTURE_ENV                           0x2300
#define GL_TEXTURE_ENV_MODE                      0x2200
#define GL_TEXTURE_1D                            0x0DE0
#define GL_TEXTURE_2D                            0x0DE1
#define GL_TEXTURE_WRAP_S                        0x2802
#define GL_TEXTURE_WRAP_T                        0x2803
#define GL_TEXTURE_MAG_FILTER                    0x2800
#define GL_TEXTURE_MIN_FILTER                    0x2801
#define GL_TEXTURE_ENV_COLOR                     0x2201
#define GL_TEXTURE_GEN_S                         0x0C60
#define GL_TEXTURE_GEN_T                         0x0C61
#define GL_TEXTURE_GEN_R                         0x0C62
#define GL_TEXTURE_GEN_Q                         0x0C63
#define GL_TEXTURE_GEN_MODE                      0x2500
#define GL_TEXTURE_BORDER_COLOR                  0x1004
#define GL_TEXTURE_WIDTH                         0x1000
#define GL_TEXTURE_HEIGHT                        0x1001
#define GL_TEXTURE_BORDER                        0x1005
#define GL_TEXTURE_COMPONENTS                    0x1003
#define GL_TEXTURE_RED_SIZE                      0x805C
#define GL_TEXTURE_GREEN_SIZE                    0x805D
#define GL_TEXTURE_BLUE_SIZE                     0x805E
#define GL_TEXTURE_ALPHA_SIZE                    0x805F
#define GL_TEXTURE_LUMINANCE_SIZE                0x8060
#define GL_TEXTURE_INTENSITY_SIZE                0x8061
#define GL_NEAREST_MIPMAP_NEAREST                0x2700
#define GL_NEAREST_MIPMAP_LINEAR                 0x2702
#define GL_LINEAR_MIPMAP_NEAREST                 0x2701
#define GL_LINEAR_MIPMAP_LINEAR                  0x2703
#define GL_OBJECT_LINEAR                         0x2401
#define GL_OBJECT_PLANE                          0x2501
#define GL_EYE_LINEAR                            0x2400
#define GL_EYE_PLANE                             0x2502
#define GL_SPHERE_MAP                            0x2402
#define GL_DECAL                                 0x2101
#define GL_MODULATE                              0x2100
#define GL_NEAREST                               0x2600
#define GL_REPEAT                                0x2901
#define GL_CLAMP                                 0x2900
#define GL_S                                     0x2000
#define GL_T                                     0x2001
#define GL_R                                     0x2002
#define GL_Q                                     0x2003
#define GL_VENDOR                                0x1F00
#define GL_RENDERER                              0x1F01
#define GL_VERSION                               0x1F02
#define GL_EXTENSIONS                            0x1F03
#define GL_NO_ERROR                              0
#define GL_INVALID_ENUM                          0x0500
#define GL_INVALID_VALUE                         0x0501
#define GL_INVALID_OPERATION                     0x0502
#define GL_STACK_OVERFLOW                        0x0503
#define GL_STACK_UNDERFLOW                       0x0504
#define GL_OUT_OF_MEMORY                         0x0505
#define GL_CURRENT_BIT                           0x00000001
#define GL_POINT_BIT                             0x00000002
#define GL_LINE_BIT                              0x00000004
#define GL_POLYGON_BIT                           0x00000008
#define GL_POLYGON_STIPPLE_BIT                   0x00000010
#define GL_PIXEL_MODE_BIT                        0x00000020
#define GL_LIGHTING_BIT                          0x00000040
#define GL_FOG_BIT                               0x00000080
#define GL_DEPTH_BUFFER_BIT                      0x00000100
#define GL_ACCUM_BUFFER_BIT                      0x00000200
#define GL_STENCIL_BUFFER_BIT                    0x00000400
#define GL_VIEWPORT_BIT                          0x00000800
#define GL_TRANSFORM_BIT                         0x00001000
#define GL_ENABLE_BIT                            0x00002000
#define GL_COLOR_BUFFER_BIT                      0x00004000
#define GL_HINT_BIT                              0x00008000
#define GL_EVAL_BIT                              0x00010000
#define GL_LIST_BIT                              0x00020000
#define GL_TEXTURE_BIT                           0x00040000
#define GL_SCISSOR_BIT                           0x00080000
#define GL_ALL_ATTRIB_BITS                       0xFFFFFFFF
#define GL_PROXY_TEXTURE_1D                      0x8063
#define GL_PROXY_TEXTURE_2D                      0x8064
#define GL_TEXTURE_PRIORITY                      0x8066
#define GL_TEXTURE_RESIDENT                      0x8067
#define GL_TEXTURE_BINDING_1D                    0x8068
#define GL_TEXTURE_BINDING_2D                    0x8069
#define GL_TEXTURE_INTERNAL_FORMAT               0x1003
#define GL_ALPHA4                                0x803B
#define GL_ALPHA8                                0x803C
#define GL_ALPHA12                               0x803D
#define GL_ALPHA16                               0x803E
#define GL_LUMINANCE4                            0x803F
#define GL_LUMINANCE8                            0x8040
#define GL_LUMINANCE12                           0x8041
#define GL_LUMINANCE16                           0x8042
#define GL_LUMINANCE4_ALPHA4                     0x8043
#define GL_LUMINANCE6_ALPHA2                     0x8044
#define GL_LUMINANCE8_ALPHA8                     0x8045
#define GL_LUMINANCE12_ALPHA4                    0x8046
#define GL_LUMINANCE12_ALPHA12                   0x8047
#define GL_LUMINANCE16_ALPHA16                   0x8048
#define GL_INTENSITY                             0x8049
#define GL_INTENSITY4                            0x804A
#define GL_INTENSITY8                            0x804B
#define GL_INTENSITY12                           0x804C
#define GL_INTENSITY16                           0x804D
#define GL_R3_G3_B2                              0x2A10
#define GL_RGB4                                  0x804F
#define GL_RGB5                                  0x8050
#define GL_RGB8                                  0x8051
#define GL_RGB10                                 0x8052
#define GL_RGB12                                 0x8053
#define GL_RGB16                                 0x8054
#define GL_RGBA2                                 0x8055
#define GL_RGBA4                                 0x8056
#define GL_RGB5_A1                               0x8057
#define GL_RGBA8                                 0x8058
#define GL_RGB10_A2                              0x8059
#define GL_RGBA12                                0x805A
#define GL_RGBA16                                0x805B
#define GL_CLIENT_PIXEL_STORE_BIT                0x00000001
#define GL_CLIENT_VERTEX_ARRAY_BIT               0x00000002
#define GL_ALL_CLIENT_ATTRIB_BITS                0xFFFFFFFF
#define GL_CLIENT_ALL_ATTRIB_BITS                0xFFFFFFFF
#define GL_RESCALE_NORMAL                        0x803A
#define GL_CLAMP_TO_EDGE                         0x812F
#define GL_MAX_ELEMENTS_VERTICES                 0x80E8
#define GL_MAX_ELEMENTS_INDICES                  0x80E9
#define GL_BGR                                   0x80E0
#define GL_BGRA                                  0x80E1
#define GL_UNSIGNED_BYTE_3_3_2                   0x8032
#define GL_UNSIGNED_BYTE_2_3_3_REV               0x8362
#define GL_UNSIGNED_SHORT_5_6_5                  0x8363
#define GL_UNSIGNED_SHORT_5_6_5_REV              0x8364
#define GL_UNSIGNED_SHORT_4_4_4_4                0x8033
#define GL_UNSIGNED_SHORT_4_4_4_4_REV            0x8365
#define GL_UNSIGNED_SHORT_5_5_5_1                0x8034
#define GL_UNSIGNED_SHORT_1_5_5_5_REV            0x8366
#define GL_UNSIGNED_INT_8_8_8_8                  0x8035
#define GL_UNSIGNED_INT_8_8_8_8_REV              0x8367
#define GL_UNSIGNED_INT_10_10_10_2               0x8036
#define GL_UNSIGNED_INT_2_10_10_10_REV           0x8368
#define GL_LIGHT_MODEL_COLOR_CONTROL             0x81F8
#define GL_SINGLE_COLOR                          0x81F9
#define GL_SEPARATE_SPECULAR_COLOR               0x81FA
#define GL_TEXTURE_MIN_LOD                       0x813A
#define GL_TEXTURE_MAX_LOD                       0x813B
#define GL_TEXTURE_BASE_LEVEL                    0x813C
#define GL_TEXTURE_MAX_LEVEL                     0x813D
#define GL_SMOOTH_POINT_SIZE_RANGE               0x0B12
#define GL_SMOOTH_POINT_SIZE_GRANULARITY         0x0B13
#define GL_SMOOTH_LINE_WIDTH_RANGE               0x0B22
#define GL_SMOOTH_LINE_WIDTH_GRANULARITY         0x0B23
#define GL_ALIASED_POINT_SIZE_RANGE              0x846D
#define GL_ALIASED_LINE_WIDTH_RANGE              0x846E
#define GL_PACK_SKIP_IMAGES                      0x806B
#define GL_PACK_IMAGE_HEIGHT                     0x806C
#define GL_UNPACK_SKIP_IMAGES                    0x806D
#define GL_UNPACK_IMAGE_HEIGHT                   0x806E
#define GL_TEXTURE_3D                            0x806F
#define GL_PROXY_TEXTURE_3D                      0x8070
#define GL_TEXTURE_DEPTH                         0x8071
#define GL_TEXTURE_WRAP_R                        0x8072
#define GL_MAX_3D_TEXTURE_SIZE                   0x8073
#define GL_TEXTURE_BINDING_3D                    0x806A
#define GL_CONSTANT_COLOR                        0x8001
#define GL_ONE_MINUS_CONSTANT_COLOR              0x8002
#define GL_CONSTANT_ALPHA                        0x8003
#define GL_ONE_MINUS_CONSTANT_ALPHA              0x8004
#define GL_COLOR_TABLE                           0x80D0
#define GL_POST_CONVOLUTION_COLOR_TABLE          0x80D1
#define GL_POST_COLOR_MATRIX_COLOR_TABLE         0x80D2
#define GL_PROXY_COLOR_TABLE                     0x80D3
#define GL_PROXY_POST_CONVOLUTION_COLOR_TABLE    0x80D4
#define GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE   0x80D5
#define GL_COLOR_TABLE_SCALE                     0x80D6
#define GL_COLOR_TABLE_BIAS                      0x80D7
#define GL_COLOR_TABLE_FORMAT                    0x80D8
#define GL_COLOR_TABLE_WIDTH                     0x80D9
#define GL_COLOR_TABLE_RED_SIZE                  0x80DA
#define GL_COLOR_TABLE_GREEN_SIZE                0x80DB
#define GL_COLOR_TABLE_BLUE_SIZE                 0x80DC
#define GL_COLOR_TABLE_ALPHA_SIZE                0x80DD
#define GL_COLOR_TABLE_LUMINANCE_SIZE            0x80DE
#define GL_COLOR_TABLE_INTENSITY_SIZE            0x80DF
#define GL_CONVOLUTION_1D                        0x8010
#define GL_CONVOLUTION_2D                        0x8011
#define GL_SEPARABLE_2D                          0x8012
#define GL_CONVOLUTION_BORDER_MODE               0x8013
#define GL_CONVOLUTION_FILTER_SCALE              0x8014
#define GL_CONVOLUTION_FILTER_BIAS               0x8015
#define GL_REDUCE                                0x8016
#define GL_CONVOLUTION_FORMAT                    0x8017
#define GL_CONVOLUTION_WIDTH                     0x8018
#define GL_CONVOLUTION_HEIGHT                    0x8019
#define GL_MAX_CONVOLUTION_WIDTH                 0x801A
#define GL_MAX_CONVOLUTION_HEIGHT                0x801B
#define GL_POST_CONVOLUTION_RED_SCALE            0x801C
#define GL_POST_CONVOLUTION_GREEN_SCALE          0x801D
#define GL_POST_CONVOLUTION_BLUE_SCALE           0x801E
#define GL_POST_CONVOLUTION_ALPHA_SCALE          0x801F
#define GL_POST_CONVOLUTION_RED_BIAS             0x8020
#define GL_POST_CONVOLUTION_GREEN_BIAS           0x8021
#define GL_POST_CONVOLUTION_BLUE_BIAS            0x8022
#define GL_POST_CONVOLUTION_ALPHA_BIAS           0x8023
#define GL_CONSTANT_BORDER                       0x8151
#define GL_REPLICATE_BORDER                      0x8153
#define GL_CONVOLUTION_BORDER_COLOR              0x8154
#define GL_COLOR_MATRIX                          0x80B1
#define GL_COLOR_MATRIX_STACK_DEPTH              0x80B2
#define GL_MAX_COLOR_MATRIX_STACK_DEPTH          0x80B3
#define GL_POST_COLOR_MATRIX_RED_SCALE           0x80B4
#define GL_POST_COLOR_MATRIX_GREEN_SCALE         0x80B5
#define GL_POST_COLOR_MATRIX_BLUE_SCALE          0x80B6
#define GL_POST_COLOR_MATRIX_ALPHA_SCALE         0x80B7
#define GL_POST_COLOR_MATRIX_RED_BIAS            0x80B8
#define GL_POST_COLOR_MATRIX_GREEN_BIAS          0x80B9
#define GL_POST_COLOR_MATRIX_BLUE_BIAS           0x80BA
#define GL_POST_COLOR_MATRIX_ALPHA_BIAS          0x80BB
#define GL_HISTOGRAM                             0x8024
#define GL_PROXY_HISTOGRAM                       0x8025
#define GL_HISTOGRAM_WIDTH                       0x8026
#define GL_HISTOGRAM_FORMAT                      0x8027
#define GL_HISTOGRAM_RED_SIZE                    0x8028
#define GL_HISTOGRAM_GREEN_SIZE                  0x8029
#define GL_HISTOGRAM_BLUE_SIZE                   0x802A
#define GL_HISTOGRAM_ALPHA_SIZE                  0x802B
#define GL_HISTOGRAM_LUMINANCE_SIZE              0x802C
#define GL_HISTOGRAM_SINK                        0x802D
#define GL_MINMAX                                0x802E
#define GL_MINMAX_FORMAT                         0x802F
#define GL_MINMAX_SINK                           0x8030
#define GL_TABLE_TOO_LARGE                       0x8031
#define GL_BLEND_EQUATION                        0x8009
#define GL_MIN                                   0x8007
#define GL_MAX                                   0x8008
#define GL_FUNC_ADD                              0x8006
#define GL_FUNC_SUBTRACT                         0x800A
#define GL_FUNC_REVERSE_SUBTRACT                 0x800B
#define GL_BLEND_COLOR                           0x8005
#define GL_TEXTURE0                              0x84C0
#define GL_TEXTURE1                              0x84C1
#define GL_TEXTURE2                              0x84C2
#define GL_TEXTURE3                              0x84C3
#define GL_TEXTURE4                              0x84C4
#define GL_TEXTURE5                              0x84C5
#define GL_TEXTURE6                              0x84C6
#define GL_TEXTURE7                              0x84C7
#define GL_TEXTURE8                              0x84C8
#define GL_TEXTURE9                              0x84C9
#define GL_TEXTURE10                             0x84CA
#define GL_TEXTURE11                             0x84CB
#define GL_TEXTURE12                             0x84CC
#define GL_TEXTURE13                             0x84CD
#define GL_TEXTURE14                             0x84CE
#define GL_TEXTURE15                             0x84CF
#define GL_TEXTURE16                             0x84D0
#define GL_TEXTURE17                             0x84D1
#define GL_TEXTURE18                             0x84D2
#define GL_TEXTURE19                             0x84D3
#define GL_TEXTURE20                             0x84D4
#define GL_TEXTURE21                             0x84D5
#define GL_TEXTURE22                             0x84D6
#define GL_TEXTURE23                             0x84D7
#define GL_TEXTURE24                             0x84D8
#define GL_TEXTURE25                             0x84D9
#define GL_TEXTURE26                             0x84DA
#define GL_TEXTURE27                             0x84DB
#define GL_TEXTURE28                             0x84DC
#define GL_TEXTURE29                             0x84DD
#define GL_TEXTURE30                             0x84DE
#define GL_TEXTURE31                             0x84DF
#define GL_ACTIVE_TEXTURE                        0x84E0
#define GL_CLIENT_ACTIVE_TEXTURE                 0x84E1
#define GL_MAX_TEXTURE_UNITS                     0x84E2
#define GL_NORMAL_MAP                            0x8511
#define GL_REFLECTION_MAP                        0x8512
#define GL_TEXTURE_CUBE_MAP                      0x8513
#define GL_TEXTURE_BINDING_CUBE_MAP              0x8514
#define GL_TEXTURE_CUBE_MAP_POSITIVE_X           0x8515
#define GL_TEXTURE_CUBE_MAP_NEGATIVE_X           0x8516
#define GL_TEXTURE_CUBE_MAP_POSITIVE_Y           0x8517
#define GL_TEXTURE_CUBE_MAP_NEGATIVE_Y           0x8518
#define GL_TEXTURE_CUBE_MAP_POSITIVE_Z           0x8519
#define GL_TEXTURE_CUBE_MAP_NEGATIVE_Z           0x851A
#define GL_PROXY_TEXTURE_CUBE_MAP                0x851B
#define GL_MAX_CUBE_MAP_TEXTURE_SIZE             0x851C
#define GL_COMPRESSED_ALPHA                      0x84E9
#define GL_COMPRESSED_LUMINANCE                  0x84EA
#define GL_COMPRESSED_LUMINANCE_ALPHA            0x84EB
#define GL_COMPRESSED_INTENSITY                  0x84EC
#define GL_COMPRESSED_RGB                        0x84ED
#define GL_COMPRESSED_RGBA                       0x84EE
#define GL_TEXTURE_COMPRESSION_HINT              0x84EF
#define GL_TEXTURE_COMPRESSED_IMAGE_SIZE         0x86A0
#define GL_TEXTURE_COMPRESSED                    0x86A1
#define GL_NUM_COMPRESSED_TEXTURE_FORMATS        0x86A2
#define GL_COMPRESSED_TEXTURE_FORMATS            0x86A3
#define GL_MULTISAMPLE                           0x809D
#define GL_SAMPLE_ALPHA_TO_COVERAGE              0x809E
#define GL_SAMPLE_ALPHA_TO_ONE                   0x809F
#define GL_SAMPLE_COVERAGE                       0x80A0
#define GL_SAMPLE_BUFFERS                        0x80A8
#define GL_SAMPLES                               0x80A9
#define GL_SAMPLE_COVERAGE_VALUE                 0x80AA
#define GL_SAMPLE_COVERAGE_INVERT                0x80AB
#define GL_MULTISAMPLE_BIT                       0x20000000
#define GL_TRANSPOSE_MODELVIEW_MATRIX            0x84E3
#define GL_TRANSPOSE_PROJECTION_MATRIX           0x84E4
#define GL_TRANSPOSE_TEXTURE_MATRIX              0x84E5
#define GL_TRANSPOSE_COLOR_MATRIX                0x84E6
#define GL_COMBINE                               0x8570
#define GL_COMBINE_RGB                           0x8571
#define GL_COMBINE_ALPHA                         0x8572
#define GL_SOURCE0_RGB                           0x8580
#define GL_SOURCE1_RGB                           0x8581
#define GL_SOURCE2_RGB                           0x8582
#define GL_SOURCE0_ALPHA                         0x8588
#define GL_SOURCE1_ALPHA                         0x8589
#define GL_SOURCE2_ALPHA                         0x858A
#define GL_OPERAND0_RGB                          0x8590
#define GL_OPERAND1_RGB                          0x8591
#define GL_OPERAND2_RGB                          0x8592
#define GL_OPERAND0_ALPHA                        0x8598
#define GL_OPERAND1_ALPHA                        0x8599
#define GL_OPERAND2_ALPHA                        0x859A
#define GL_RGB_SCALE                             0x8573
#define GL_ADD_SIGNED                            0x8574
#define GL_INTERPOLATE                           0x8575
#define GL_SUBTRACT                              0x84E7
#define GL_CONSTANT                              0x8576
#define GL_PRIMARY_COLOR                         0x8577
#define GL_PREVIOUS                              0x8578
#define GL_DOT3_RGB                              0x86AE
#define GL_DOT3_RGBA                             0x86AF
#define GL_CLAMP_TO_BORDER                       0x812D
#define GL_ARB_multitexture                      1
#define GL_MESA_packed_depth_stencil             1
#define GL_ATI_blend_equation_separate           1
#define GL_OES_EGL_image                         1
#define GL_BLEND_DST_RGB                         0x80C8
#define GL_BLEND_SRC_RGB                         0x80C9
#define GL_BLEND_DST_ALPHA                       0x80CA
#define GL_BLEND_SRC_ALPHA                       0x80CB
#define GL_POINT_FADE_THRESHOLD_SIZE             0x8128
#define GL_DEPTH_COMPONENT16                     0x81A5
#define GL_DEPTH_COMPONENT24                     0x81A6
#define GL_DEPTH_COMPONENT32                     0x81A7
#define GL_MIRRORED_REPEAT                       0x8370
#define GL_MAX_TEXTURE_LOD_BIAS                  0x84FD
#define GL_TEXTURE_LOD_BIAS                      0x8501
#define GL_INCR_WRAP                             0x8507
#define GL_DECR_WRAP                             0x8508
#define GL_TEXTURE_DEPTH_SIZE                    0x884A
#define GL_TEXTURE_COMPARE_MODE                  0x884C
#define GL_TEXTURE_COMPARE_FUNC                  0x884D
#define GL_POINT_SIZE_MIN                        0x8126
#define GL_POINT_SIZE_MAX                        0x8127
#define GL_POINT_DISTANCE_ATTENUATION            0x8129
#define GL_GENERATE_MIPMAP                       0x8191
#define GL_GENERATE_MIPMAP_HINT                  0x8192
#define GL_FOG_COORDINATE_SOURCE                 0x8450
#define GL_FOG_COORDINATE                        0x8451
#define GL_FRAGMENT_DEPTH                        0x8452
#define GL_CURRENT_FOG_COORDINATE                0x8453
#define GL_FOG_COORDINATE_ARRAY_TYPE             0x8454
#define GL_FOG_COORDINATE_ARRAY_STRIDE           0x8455
#define GL_FOG_COORDINATE_ARRAY_POINTER          0x8456
#define GL_FOG_COORDINATE_ARRAY                  0x8457
#define GL_COLOR_SUM                             0x8458
#define GL_CURRENT_SECONDARY_COLOR               0x8459
#define GL_SECONDARY_COLOR_ARRAY_SIZE            0x845A
#define GL_SECONDARY_COLOR_ARRAY_TYPE            0x845B
#define GL_SECONDARY_COLOR_ARRAY_STRIDE          0x845C
#define GL_SECONDARY_COLOR_ARRAY_POINTER         0x845D
#define GL_SECONDARY_COLOR_ARRAY                 0x845E
#define GL_TEXTURE_FILTER_CONTROL                0x8500
#define GL_DEPTH_TEXTURE_MODE                    0x884B
#define GL_COMPARE_R_TO_TEXTURE                  0x884E
#define GL_BUFFER_SIZE                           0x8764
#define GL_BUFFER_USAGE                          0x8765
#define GL_QUERY_COUNTER_BITS                    0x8864
#define GL_CURRENT_QUERY                         0x8865
#define GL_QUERY_RESULT                          0x8866
#define GL_QUERY_RESULT_AVAILABLE                0x8867
#define GL_ARRAY_BUFFER                          0x8892
#define GL_ELEMENT_ARRAY_BUFFER                  0x8893
#define GL_ARRAY_BUFFER_BINDING                  0x8894
#define GL_ELEMENT_ARRAY_BUFFER_BINDING          0x8895
#define GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING    0x889F
#define GL_READ_ONLY                             0x88B8
#define GL_WRITE_ONLY                            0x88B9
#define GL_READ_WRITE                            0x88BA
#define GL_BUFFER_ACCESS                         0x88BB
#define GL_BUFFER_MAPPED                         0x88BC
#define GL_BUFFER_MAP_POINTER                    0x88BD
#define GL_STREAM_DRAW                           0x88E0
#define GL_STREAM_READ                           0x88E1
#define GL_STREAM_COPY                           0x88E2
#define GL_STATIC_DRAW                           0x88E4
#define GL_STATIC_READ                           0x88E5
#define GL_STATIC_COPY                           0x88E6
#define GL_DYNAMIC_DRAW                          0x88E8
#define GL_DYNAMIC_READ                          0x88E9
#define GL_DYNAMIC_COPY                          0x88EA
#define GL_SAMPLES_PASSED                        0x8914
#define GL_SRC1_ALPHA                            0x8589
#define GL_VERTEX_ARRAY_BUFFER_BINDING           0x8896
#define GL_NORMAL_ARRAY_BUFFER_BINDING           0x8897
#define GL_COLOR_ARRAY_BUFFER_BINDING            0x8898
#define GL_INDEX_ARRAY_BUFFER_BINDING            0x8899
#define GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING    0x889A
#define GL_EDGE_FLAG_ARRAY_BUFFER_BINDING        0x889B
#define GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING  0x889C
#define GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING   0x889D
#define GL_WEIGHT_ARRAY_BUFFER_BINDING           0x889E
#define GL_FOG_COORD_SRC                         0x8450
#define GL_FOG_COORD                             0x8451
#define GL_CURRENT_FOG_COORD                     0x8453
#define GL_FOG_COORD_ARRAY_TYPE                  0x8454
#define GL_FOG_COORD_ARRAY_STRIDE                0x8455
#define GL_FOG_COORD_ARRAY_POINTER               0x8456
#define GL_FOG_COORD_ARRAY                       0x8457
#define GL_FOG_COORD_ARRAY_BUFFER_BINDING        0x889D
#define GL_SRC0_RGB                              0x8580
#define GL_SRC1_RGB                              0x8581
#define GL_SRC2_RGB                              0x8582
#define GL_SRC0_ALPHA                            0x8588
#define GL_SRC2_ALPHA                            0x858A

/* Entry points. */
GLAPI void glClearIndex(GLfloat c);
GLAPI void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha);
GLAPI void glClear(GLbitfield mask);
GLAPI void glIndexMask(GLuint mask);
GLAPI void glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha);
GLAPI void glAlphaFunc(GLenum func, GLclampf ref);
GLAPI void glBlendFunc(GLenum sfactor, GLenum dfactor);
GLAPI void glLogicOp(GLenum opcode);
GLAPI void glCullFace(GLenum mode);
GLAPI void glFrontFace(GLenum mode);
GLAPI void glPointSize(GLfloat size);
GLAPI void glLineWidth(GLfloat width);
GLAPI void glLineStipple(GLint factor, GLushort pattern);
GLAPI void glPolygonMode(GLenum face, GLenum mode);
GLAPI void glPolygonOffset(GLfloat factor, GLfloat units);
GLAPI void glPolygonStipple(const GLubyte *mask);
GLAPI void glGetPolygonStipple(GLubyte *mask);
GLAPI void glEdgeFlag(GLboolean flag);
GLAPI void glEdgeFlagv(const GLboolean *flag);
GLAPI void glScissor(GLint x, GLint y, GLsizei width, GLsizei height);
GLAPI void glClipPlane(GLenum plane, const GLdouble *equation);
GLAPI void glGetClipPlane(GLenum plane, GLdouble *equation);
GLAPI void glDrawBuffer(GLenum mode);
GLAPI void glReadBuffer(GLenum mode);
GLAPI void glEnable(GLenum cap);
GLAPI void glDisable(GLenum cap);
GLAPI GLboolean glIsEnabled(GLenum cap);
GLAPI void glEnableClientState(GLenum cap);
GLAPI void glDisableClientState(GLenum cap);
GLAPI void glGetBooleanv(GLenum pname, GLboolean *params);
GLAPI void glGetDoublev(GLenum pname, GLdouble *params);
GLAPI void glGetFloatv(GLenum pname, GLfloat *params);
GLAPI void glGetIntegerv(GLenum pname, GLint *params);
GLAPI void glPushAttrib(GLbitfield mask);
GLAPI void glPopAttrib(void);
GLAPI void glPushClientAttrib(GLbitfield mask);
GLAPI void glPopClientAttrib(void);
GLAPI GLint glRenderMode(GLenum mode);
GLAPI GLenum glGetError(void);
GLAPI const GLubyte * glGetString(GLenum name);
GLAPI void glFinish(void);
GLAPI void glFlush(void);
GLAPI void glHint(GLenum target, GLenum mode);
GLAPI void glClearDepth(GLclampd depth);
GLAPI void glDepthFunc(GLenum func);
GLAPI void glDepthMask(GLboolean flag);
GLAPI void glDepthRange(GLclampd near_val, GLclampd far_val);
GLAPI void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
GLAPI void glAccum(GLenum op, GLfloat value);
GLAPI void glMatrixMode(GLenum mode);
GLAPI void glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val, GLdouble far_val);
GLAPI void glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val, GLdouble far_val);
GLAPI void glViewport(GLint x, GLint y, GLsizei width, GLsizei height);
GLAPI void glPushMatrix(void);
GLAPI void glPopMatrix(void);
GLAPI void glLoadIdentity(void);
GLAPI void glLoadMatrixd(const GLdouble *m);
GLAPI void glLoadMatrixf(const GLfloat *m);
GLAPI void glMultMatrixd(const GLdouble *m);
GLAPI void glMultMatrixf(const GLfloat *m);
GLAPI void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z);
GLAPI void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
GLAPI void glScaled(GLdouble x, GLdouble y, GLdouble z);
GLAPI void glScalef(GLfloat x, GLfloat y, GLfloat z);
GLAPI void glTranslated(GLdouble x, GLdouble y, GLdouble z);
GLAPI void glTranslatef(GLfloat x, GLfloat y, GLfloat z);
GLAPI GLboolean glIsList(GLuint list);
GLAPI void glDeleteLists(GLuint list, GLsizei range);
GLAPI GLuint glGenLists(GLsizei range);
GLAPI void glNewList(GLuint list, GLenum mode);
GLAPI void glEndList(void);
GLAPI void glCallList(GLuint list);
GLAPI void glCallLists(GLsizei n, GLenum type, const GLvoid *lists);
GLAPI void glListBase(GLuint base);
GLAPI void glBegin(GLenum mode);
GLAPI void glEnd(void);
GLAPI void glVertex2d(GLdouble x, GLdouble y);
GLAPI void glVertex2f(GLfloat x, GLfloat y);
GLAPI void glVertex2i(GLint x, GLint y);
GLAPI void glVertex2s(GLshort x, GLshort y);
GLAPI void glVertex3d(GLdouble x, GLdouble y, GLdouble z);
GLAPI void glVertex3f(GLfloat x, GLfloat y, GLfloat z);
GLAPI void glVertex3i(GLint x, GLint y, GLint z);
GLAPI void glVertex3s(GLshort x, GLshort y, GLshort z);
GLAPI void glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w);
GLAPI void glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
GLAPI void glVertex4i(GLint x, GLint y, GLint z, GLint w);
GLAPI void glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w);
GLAPI void glVertex2dv(const GLdouble *v);
GLAPI void glVertex2fv(const GLfloat *v);
GLAPI void glVertex2iv(const GLint *v);
GLAPI void glVertex2sv(const GLshort *v);
GLAPI void glVertex3dv(const GLdouble *v);
GLAPI void glVertex3fv(const GLfloat *v);
GLAPI void glVertex3iv(const GLint *v);
GLAPI void glVertex3sv(const GLshort *v);
GLAPI void glVertex4dv(const GLdouble *v);
GLAPI void glVertex4fv(const GLfloat *v);
GLAPI void glVertex4iv(const GLint *v);
GLAPI void glVertex4sv(const GLshort *v);
GLAPI void glNormal3b(GLbyte nx, GLbyte ny, GLbyte nz);
GLAPI void glNormal3d(GLdouble nx, GLdouble ny, GLdouble nz);
GLAPI void glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz);
GLAPI void glNormal3i(GLint nx, GLint ny, GLint nz);
GLAPI void glNormal3s(GLshort nx, GLshort ny, GLshort nz);
GLAPI void glNormal3bv(const GLbyte *v);
GLAPI void glNormal3dv(const GLdouble *v);
GLAPI void glNormal3fv(const GLfloat *v);
GLAPI void glNormal3iv(const GLint *v);
GLAPI void glNormal3sv(const GLshort *v);
GLAPI void glIndexd(GLdouble c);
GLAPI void glIndexf(GLfloat c);
GLAPI void glIndexi(GLint c);
GLAPI void glIndexs(GLshort c);
GLAPI void glIndexub(GLubyte c);
GLAPI void glIndexdv(const GLdouble *c);
GLAPI void glIndexfv(const GLfloat *c);
GLAPI void glIndexiv(const GLint *c);
GLAPI void glIndexsv(const GLshort *c);
GLAPI void glIndexubv(const GLubyte *c);
GLAPI void glColor3b(GLbyte red, GLbyte green, GLbyte blue);
GLAPI void glColor3d(GLdouble red, GLdouble green, GLdouble blue);
GLAPI void glColor3f(GLfloat red, GLfloat green, GLfloat blue);
GLAPI void glColor3i(GLint red, GLint green, GLint blue);
GLAPI void glColor3s(GLshort red, GLshort green, GLshort blue);
GLAPI void glColor3ub(GLubyte red, GLubyte green, GLubyte blue);
GLAPI void glColor3ui(GLuint red, GLuint green, GLuint blue);
GLAPI void glColor3us(GLushort red, GLushort green, GLushort blue);
GLAPI void glColor4b(GLbyte red, GLbyte green, GLbyte blue, GLbyte alpha);
GLAPI void glColor4d(GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha);
GLAPI void glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
GLAPI void glColor4i(GLint red, GLint green, GLint blue, GLint alpha);
GLAPI void glColor4s(GLshort red, GLshort green, GLshort blue, GLshort alpha);
GLAPI void glColor4ub(GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha);
GLAPI void glColor4ui(GLuint red, GLuint green, GLuint blue, GLuint alpha);
GLAPI void glColor4us(GLushort red, GLushort green, GLushort blue, GLushort alpha);
GLAPI void glColor3bv(const GLbyte *v);
GLAPI void glColor3dv(const GLdouble *v);
GLAPI void glColor3fv(const GLfloat *v);
GLAPI void glColor3iv(const GLint *v);
GLAPI void glColor3sv(const GLshort *v);
GLAPI void glColor3ubv(const GLubyte *v);
GLAPI void glColor3uiv(const GLuint *v);
GLAPI void glColor3usv(const GLushort *v);
GLAPI void glColor4bv(const GLbyte *v);
GLAPI void glColor4dv(const GLdouble *v);
GLAPI void glColor4fv(const GLfloat *v);
GLAPI void glColor4iv(const GLint *v);
GLAPI void glColor4sv(const GLshort *v);
GLAPI void glColor4ubv(const GLubyte *v);
GLAPI void glColor4uiv(const GLuint *v);
GLAPI void glColor4usv(const GLushort *v);
GLAPI void glTexCoord1d(GLdouble s);
GLAPI void glTexCoord1f(GLfloat s);
GLAPI void glTexCoord1i(GLint s);
GLAPI void glTexCoord1s(GLshort s);
GLAPI void glTexCoord2d(GLdouble s, GLdouble t);
GLAPI void glTexCoord2f(GLfloat s, GLfloat t);
GLAPI void glTexCoord2i(GLint s, GLint t);
GLAPI void glTexCoord2s(GLshort s, GLshort t);
GLAPI void glTexCoord3d(GLdouble s, GLdouble t, GLdouble r);
GLAPI void glTexCoord3f(GLfloat s, GLfloat t, GLfloat r);
GLAPI void glTexCoord3i(GLint s, GLint t, GLint r);
GLAPI void glTexCoord3s(GLshort s, GLshort t, GLshort r);
GLAPI void glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q);
GLAPI void glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q);
GLAPI void glTexCoord4i(GLint s, GLint t, GLint r, GLint q);
GLAPI void glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q);
GLAPI void glTexCoord1dv(const GLdouble *v);
GLAPI void glTexCoord1fv(const GLfloat *v);
GLAPI void glTexCoord1iv(const GLint *v);
GLAPI void glTexCoord1sv(const GLshort *v);
GLAPI void glTexCoord2dv(const GLdouble *v);
GLAPI void glTexCoord2fv(const GLfloat *v);
GLAPI void glTexCoord2iv(const GLint *v);
GLAPI void glTexCoord2sv(const GLshort *v);
GLAPI void glTexCoord3dv(const GLdouble *v);
GLAPI void glTexCoord3fv(const GLfloat *v);
GLAPI void glTexCoord3iv(const GLint *v);
GLAPI void glTexCoord3sv(const GLshort *v);
GLAPI void glTexCoord4dv(const GLdouble *v);
GLAPI void glTexCoord4fv(const GLfloat *v);
GLAPI void glTexCoord4iv(const GLint *v);
GLAPI void glTexCoord4sv(const GLshort *v);
GLAPI void glRasterPos2d(GLdouble x, GLdouble y);
GLAPI void glRasterPos2f(GLfloat x, GLfloat y);
GLAPI void glRasterPos2i(GLint x, GLint y);
GLAPI void glRasterPos2s(GLshort x, GLshort y);
GLAPI void glRasterPos3d(GLdouble x, GLdouble y, GLdouble z);
GLAPI void glRasterPos3f(GLfloat x, GLfloat y, GLfloat z);
GLAPI void glRasterPos3i(GLint x, GLint y, GLint z);
GLAPI void glRasterPos3s(GLshort x, GLshort y, GLshort z);
GLAPI void glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w);
GLAPI void glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
GLAPI void glRasterPos4i(GLint x, GLint y, GLint z, GLint w);
GLAPI void glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w);
GLAPI void glRasterPos2dv(const GLdouble *v);
GLAPI void glRasterPos2fv(const GLfloat *v);
GLAPI void glRasterPos2iv(const GLint *v);
GLAPI void glRasterPos2sv(const GLshort *v);
GLAPI void glRasterPos3dv(const GLdouble *v);
GLAPI void glRasterPos3fv(const GLfloat *v);
GLAPI void glRasterPos3iv(const GLint *v);
GLAPI void glRasterPos3sv(const GLshort *v);
GLAPI void glRasterPos4dv(const GLdouble *v);
GLAPI void glRasterPos4fv(const GLfloat *v);
GLAPI void glRasterPos4iv(const GLint *v);
GLAPI void glRasterPos4sv(const GLshort *v);
GLAPI void glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2);
GLAPI void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2);
GLAPI void glRecti(GLint x1, GLint y1, GLint x2, GLint y2);
GLAPI void glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2);
GLAPI void glRectdv(const GLdouble *v1, const GLdouble *v2);
GLAPI void glRectfv(const GLfloat *v1, const GLfloat *v2);
GLAPI void glRectiv(const GLint *v1, const GLint *v2);
GLAPI void glRectsv(const GLshort *v1, const GLshort *v2);
GLAPI void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr);
GLAPI void glNormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr);
GLAPI void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr);
GLAPI void glIndexPointer(GLenum type, GLsizei stride, const GLvoid *ptr);
GLAPI void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr);
GLAPI void glEdgeFlagPointer(GLsizei stride, const GLvoid *ptr);
GLAPI void glGetPointerv(GLenum pname, GLvoid **params);
GLAPI void glArrayElement(GLint i);
GLAPI void glDrawArrays(GLenum mode, GLint first, GLsizei count);
GLAPI void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices);
GLAPI void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid *pointer);
GLAPI void glShadeModel(GLenum mode);
GLAPI void glLightf(GLenum light, GLenum pname, GLfloat param);
GLAPI void glLighti(GLenum light, GLenum pname, GLint param);
GLAPI void glLightfv(GLenum light, GLenum pname, const GLfloat *params);
GLAPI void glLightiv(GLenum light, GLenum pname, const GLint *params);
GLAPI void glGetLightfv(GLenum light, GLenum pname, GLfloat *params);
GLAPI void glGetLightiv(GLenum light, GLenum pname, GLint *params);
GLAPI void glLightModelf(GLenum pname, GLfloat param);
GLAPI void glLightModeli(GLenum pname, GLint param);
GLAPI void glLightModelfv(GLenum pname, const GLfloat *params);
GLAPI void glLightModeliv(GLenum pname, const GLint *params);
GLAPI void glMaterialf(GLenum face, GLenum pname, GLfloat param);
GLAPI void glMateriali(GLenum face, GLenum pname, GLint param);
GLAPI void glMaterialfv(GLenum face, GLenum pname, const GLfloat *params);
GLAPI void glMaterialiv(GLenum face, GLenum pname, const GLint *params);
GLAPI void glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params);
GLAPI void glGetMaterialiv(GLenum face, GLenum pname, GLint *params);
GLAPI void glColorMaterial(GLenum face, GLenum mode);
GLAPI void glPixelZoom(GLfloat xfactor, GLfloat yfactor);
GLAPI void glPixelStoref(GLenum pname, GLfloat param);
GLAPI void glPixelStorei(GLenum pname, GLint param);
GLAPI void glPixelTransferf(GLenum pname, GLfloat param);
GLAPI void glPixelTransferi(GLenum pname, GLint param);
GLAPI void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat *values);
GLAPI void glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint *values);
GLAPI void glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort *values);
GLAPI void glGetPixelMapfv(GLenum map, GLfloat *values);
GLAPI void glGetPixelMapuiv(GLenum map, GLuint *values);
GLAPI void glGetPixelMapusv(GLenum map, GLushort *values);
GLAPI void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte *bitmap);
GLAPI void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, GLvoid *pixels);
GLAPI void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
GLAPI void glStencilFunc(GLenum func, GLint ref, GLuint mask);
GLAPI void glStencilMask(GLuint mask);
GLAPI void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass);
GLAPI void glClearStencil(GLint s);
GLAPI void glTexGend(GLenum coord, GLenum pname, GLdouble param);
GLAPI void glTexGenf(GLenum coord, GLenum pname, GLfloat param);
GLAPI void glTexGeni(GLenum coord, GLenum pname, GLint param);
GLAPI void glTexGendv(GLenum coord, GLenum pname, const GLdouble *params);
GLAPI void glTexGenfv(GLenum coord, GLenum pname, const GLfloat *params);
GLAPI void glTexGeniv(GLenum coord, GLenum pname, const GLint *params);
GLAPI void glGetTexGendv(GLenum coord, GLenum pname, GLdouble *params);
GLAPI void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat *params);
GLAPI void glGetTexGeniv(GLenum coord, GLenum pname, GLint *params);
GLAPI void glTexEnvf(GLenum target, GLenum pname, GLfloat param);
GLAPI void glTexEnvi(GLenum target, GLenum pname, GLint param);
GLAPI void glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params);
GLAPI void glTexEnviv(GLenum target, GLenum pname, const GLint *params);
GLAPI void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params);
GLAPI void glGetTexEnviv(GLenum target, GLenum pname, GLint *params);
GLAPI void glTexParameterf(GLenum target, GLenum pname, GLfloat param);
GLAPI void glTexParameteri(GLenum target, GLenum pname, GLint param);
GLAPI void glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params);
GLAPI void glTexParameteriv(GLenum target, GLenum pname, const GLint *params);
GLAPI void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params);
GLAPI void glGetTexParameteriv(GLenum target, GLenum pname, GLint *params);
GLAPI void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat *params);
GLAPI void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params);
GLAPI void glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLint border, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid *pixels);
GLAPI void glGenTextures(GLsizei n, GLuint *textures);
GLAPI void glDeleteTextures(GLsizei n, const GLuint *textures);
GLAPI void glBindTexture(GLenum target, GLuint texture);
GLAPI void glPrioritizeTextures(GLsizei n, const GLuint *textures, const GLclampf *priorities);
GLAPI GLboolean glAreTexturesResident(GLsizei n, const GLuint *textures, GLboolean *residences);
GLAPI GLboolean glIsTexture(GLuint texture);
GLAPI void glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLint border);
GLAPI void glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height, GLint border);
GLAPI void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width);
GLAPI void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width, GLsizei height);
GLAPI void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points);
GLAPI void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points);
GLAPI void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points);
GLAPI void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points);
GLAPI void glGetMapdv(GLenum target, GLenum query, GLdouble *v);
GLAPI void glGetMapfv(GLenum target, GLenum query, GLfloat *v);
GLAPI void glGetMapiv(GLenum target, GLenum query, GLint *v);
GLAPI void glEvalCoord1d(GLdouble u);
GLAPI void glEvalCoord1f(GLfloat u);
GLAPI void glEvalCoord1dv(const GLdouble *u);
GLAPI void glEvalCoord1fv(const GLfloat *u);
GLAPI void glEvalCoord2d(GLdouble u, GLdouble v);
GLAPI void glEvalCoord2f(GLfloat u, GLfloat v);
GLAPI void glEvalCoord2dv(const GLdouble *u);
GLAPI void glEvalCoord2fv(const GLfloat *u);
GLAPI void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2);
GLAPI void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2);
GLAPI void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2);
GLAPI void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2);
GLAPI void glEvalPoint1(GLint i);
GLAPI void glEvalPoint2(GLint i, GLint j);
GLAPI void glEvalMesh1(GLenum mode, GLint i1, GLint i2);
GLAPI void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
GLAPI void glFogf(GLenum pname, GLfloat param);
GLAPI void glFogi(GLenum pname, GLint param);
GLAPI void glFogfv(GLenum pname, const GLfloat *params);
GLAPI void glFogiv(GLenum pname, const GLint *params);
GLAPI void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer);
GLAPI void glPassThrough(GLfloat token);
GLAPI void glSelectBuffer(GLsizei size, GLuint *buffer);
GLAPI void glInitNames(void);
GLAPI void glLoadName(GLuint name);
GLAPI void glPushName(GLuint name);
GLAPI void glPopName(void);
GLAPI void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const GLvoid *indices);
GLAPI void glMultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei drawcount);
GLAPI void glMultiDrawElements(GLenum mode, const GLsizei *count, GLenum type, const GLvoid *const *indices, GLsizei drawcount);
GLAPI void glTexImage3D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const GLvoid *pixels);
GLAPI void glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height);
GLAPI void glColorTable(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const GLvoid *table);
GLAPI void glColorSubTable(GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type, const GLvoid *data);
GLAPI void glColorTableParameteriv(GLenum target, GLenum pname, const GLint *params);
GLAPI void glColorTableParameterfv(GLenum target, GLenum pname, const GLfloat *params);
GLAPI void glCopyColorSubTable(GLenum target, GLsizei start, GLint x, GLint y, GLsizei width);
GLAPI void glCopyColorTable(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width);
GLAPI void glGetColorTable(GLenum target, GLenum format, GLenum type, GLvoid *table);
GLAPI void glGetColorTableParameterfv(GLenum target, GLenum pname, GLfloat *params);
GLAPI void glGetColorTableParameteriv(GLenum target, GLenum pname, GLint *params);
GLAPI void glBlendEquation(GLenum mode);
GLAPI void glBlendColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha);
GLAPI void glHistogram(GLenum target, GLsizei width, GLenum internalformat, GLboolean sink);
GLAPI void glResetHistogram(GLenum target);
GLAPI void glGetHistogram(GLenum target, GLboolean reset, GLenum format, GLenum type, GLvoid *values);
GLAPI void glGetHistogramParameterfv(GLenum target, GLenum pname, GLfloat *params);
GLAPI void glGetHistogramParameteriv(GLenum target, GLenum pname, GLint *params);
GLAPI void glMinmax(GLenum target, GLenum internalformat, GLboolean sink);
GLAPI void glResetMinmax(GLenum target);
GLAPI void glGetMinmax(GLenum target, GLboolean reset, GLenum format, GLenum types, GLvoid *values);
GLAPI void glGetMinmaxParameterfv(GLenum target, GLenum pname, GLfloat *params);
GLAPI void glGetMinmaxParameteriv(GLenum target, GLenum pname, GLint *params);
GLAPI void glConvolutionFilter1D(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type, const GLvoid *image);
GLAPI void glConvolutionFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *image);
GLAPI void glConvolutionParameterf(GLenum target, GLenum pname, GLfloat params);
GLAPI void glConvolutionParameterfv(GLenum target, GLenum pname, const GLfloat *params);
GLAPI void glConvolutionParameteri(GLenum target, GLenum pname, GLint params);
GLAPI void glConvolutionParameteriv(GLenum target, GLenum pname, const GLint *params);
GLAPI void glCopyConvolutionFilter1D(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width);
GLAPI void glCopyConvolutionFilter2D(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width, GLsizei height);
GLAPI void glGetConvolutionFilter(GLenum target, GLenum format, GLenum type, GLvoid *image);
GLAPI void glGetConvolutionParameterfv(GLenum target, GLenum pname, GLfloat *params);
GLAPI void glGetConvolutionParameteriv(GLenum target, GLenum pname, GLint *params);
GLAPI void glSeparableFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *row, const GLvoid *column);
GLAPI void glGetSeparableFilter(GLenum target, GLenum format, GLenum type, GLvoid *row, GLvoid *column, GLvoid *span);
GLAPI void glActiveTexture(GLenum texture);
GLAPI void glClientActiveTexture(GLenum texture);
GLAPI void glCompressedTexImage1D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, GLsizei imageSize, const GLvoid *data);
GLAPI void glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const GLvoid *data);
GLAPI void glCompressedTexImage3D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const GLvoid *data);
GLAPI void glCompressedTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLsizei imageSize, const GLvoid *data);
GLAPI void glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLsizei imageSize, const GLvoid *data);
GLAPI void glCompressedTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize, const GLvoid *data);
GLAPI void glGetCompressedTexImage(GLenum target, GLint lod, GLvoid *img);
GLAPI void glMultiTexCoord1d(GLenum target, GLdouble s);
GLAPI void glMultiTexCoord1dv(GLenum target, const GLdouble *v);
GLAPI void glMultiTexCoord1f(GLenum target, GLfloat s);
GLAPI void glMultiTexCoord1fv(GLenum target, const GLfloat *v);
GLAPI void glMultiTexCoord1i(GLenum target, GLint s);
GLAPI void glMultiTexCoord1iv(GLenum target, const GLint *v);
GLAPI void glMultiTexCoord1s(GLenum target, GLshort s);
GLAPI void glMultiTexCoord1sv(GLenum target, const GLshort *v);
GLAPI void glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t);
GLAPI void glMultiTexCoord2dv(GLenum target, const GLdouble *v);
GLAPI void glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t);
GLAPI void glMultiTexCoord2fv(GLenum target, const GLfloat *v);
GLAPI void glMultiTexCoord2i(GLenum target, GLint s, GLint t);
GLAPI void glMultiTexCoord2iv(GLenum target, const GLint *v);
GLAPI void glMultiTexCoord2s(GLenum target, GLshort s, GLshort t);
GLAPI void glMultiTexCoord2sv(GLenum target, const GLshort *v);
GLAPI void glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r);
GLAPI void glMultiTexCoord3dv(GLenum target, const GLdouble *v);
GLAPI void glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r);
GLAPI void glMultiTexCoord3fv(GLenum target, const GLfloat *v);
GLAPI void glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r);
GLAPI void glMultiTexCoord3iv(GLenum target, const GLint *v);
GLAPI void glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r);
GLAPI void glMultiTexCoord3sv(GLenum target, const GLshort *v);
GLAPI void glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q);
GLAPI void glMultiTexCoord4dv(GLenum target, const GLdouble *v);
GLAPI void glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
GLAPI void glMultiTexCoord4fv(GLenum target, const GLfloat *v);
GLAPI void glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q);
GLAPI void glMultiTexCoord4iv(GLenum target, const GLint *v);
GLAPI void glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q);
GLAPI void glMultiTexCoord4sv(GLenum target, const GLshort *v);
GLAPI void glLoadTransposeMatrixd(const GLdouble m[16]);
GLAPI void glLoadTransposeMatrixf(const GLfloat m[16]);
GLAPI void glMultTransposeMatrixd(const GLdouble m[16]);
GLAPI void glMultTransposeMatrixf(const GLfloat m[16]);
GLAPI void glSampleCoverage(GLclampf value, GLboolean invert);

#ifdef __cplusplus
}
#endif
#endif
