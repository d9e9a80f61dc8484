//! Inputs that once broke minigl, each replayed through the fuzz targets' entry points
//! (`minigl_conformance::fuzz`) and checked for what it broke. A crash found by `fuzz/run.sh`
//! lands in `fuzz/artifacts/<target>/`; its bytes go here inline as a new test.
//!
//! The coverage-guided runs so far (issue 5; libFuzzer through cargo-fuzz with
//! RUSTC_BOOTSTRAP=1): 60 s a target (glt 29 485 and 34 473 executions, scn 246 779,
//! des 10 823), then 180 s a target with debug assertions (glt 106 645, scn 590 863,
//! des 143 343), then 120 s a target after the lecture's single-precision checks (glt
//! 43 108, scn 398 766, des 75 279) found no crash. The inputs below are the ones the extreme-case work found wrong
//! (wrong pixels or errors, not panics) at the same entry points, kept so that the
//! fuzz harness keeps replaying them.

use minigl_conformance::fuzz as entry;

use minigl::glt;
use std::path::Path;

/// Replays `text` through the fuzz target and returns minigl's queries and pixels.
fn replay(text: &str) -> (Vec<String>, Vec<u8>) {
    entry::glt(text.as_bytes());
    let stream = glt::parse(text, "regression.glt").expect("the regression input parses");
    let (mut ctx, queries) = glt::replay_minigl(&stream).expect("replays");
    (queries, ctx.color_buffer().to_vec())
}

fn covered(rgba: &[u8]) -> usize {
    rgba.chunks(4).filter(|p| *p != [51, 51, 51, 255]).count()
}

const HEAD: &str = "@size 16 16\nglClearColor 0.2 0.2 0.2 1\nglClear GL_COLOR_BUFFER_BIT\n";

/// far = near + 1e-12 is a different double but the same float: minigl built an
/// infinite matrix without an error. Now GL_INVALID_VALUE, as Mesa (which checks
/// the float arguments), and the matrix is unchanged.
#[test]
fn frustum_with_near_equal_far_in_float() {
    let (q, _) = replay(&format!(
        "{HEAD}glMatrixMode GL_PROJECTION\nglFrustum -1 1 -1 1 1 1.000000000001\nglGetError\n\
         glOrtho -1 1 -1 1 1 1.000000000001\nglGetError\nglGetFloatv GL_PROJECTION_MATRIX\n"
    ));
    assert_eq!(q[0], "6: glGetError -> GL_INVALID_VALUE");
    assert_eq!(q[1], "8: glGetError -> GL_INVALID_VALUE");
    assert_eq!(
        q[2],
        "9: glGetFloatv GL_PROJECTION_MATRIX -> {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}"
    );
}

/// A triangle with one vertex 1e9 pixels away was dropped: the clipper interpolated
/// from the far vertex, where t rounds to 1.
#[test]
fn triangle_with_a_vertex_1e9_pixels_away_is_drawn() {
    let draw = |far: f32| {
        let (_, px) = replay(&format!(
            "{HEAD}glMatrixMode GL_PROJECTION\nglOrtho 0 16 0 16 -1 1\nglMatrixMode GL_MODELVIEW\n\
             glBegin GL_TRIANGLES\nglVertex2f 10 15\nglVertex2f {} {}\nglVertex2f {} {}\nglEnd\n",
            -far,
            -far,
            far,
            -0.9 * far
        ));
        px
    };
    // The same edge directions (to within 1e-4 pixels over the window) with the far
    // vertices 1e5 away: the same pixels, most of the window.
    let near = draw(1e5);
    assert!(covered(&near) > 150, "{} pixels", covered(&near));
    assert_eq!(draw(1e9), near);
}

/// NaN spot, attenuation, shininess, point size and line width raised
/// GL_INVALID_VALUE where Mesa raises nothing (its checks compare, and NaN compares
/// false).
#[test]
fn nan_parameters_raise_no_error() {
    let (q, _) = replay(&format!(
        "{HEAD}glLightf GL_LIGHT0 GL_SPOT_CUTOFF nan\nglGetError\nglLightf GL_LIGHT0 GL_SPOT_EXPONENT nan\nglGetError\n\
         glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION nan\nglGetError\nglMaterialf GL_FRONT GL_SHININESS nan\nglGetError\n\
         glPointSize nan\nglGetError\nglLineWidth nan\nglGetError\n\
         glBegin GL_POINTS\nglVertex2f 0 0\nglEnd\nglBegin GL_LINES\nglVertex2f -1 -1\nglVertex2f 1 1\nglEnd\nglGetError\n"
    ));
    assert_eq!(q.len(), 7);
    assert!(q.iter().all(|l| l.ends_with("GL_NO_ERROR")), "{q:?}");
}

/// glRotatef(1e30, 0, 0, 1): minigl took the sine of the double angle, Mesa of the
/// angle rounded to float.
#[test]
fn rotate_by_a_huge_angle_rounds_the_radians_to_float() {
    let (q, _) = replay(&format!(
        "{HEAD}glRotatef 1e30 0 0 1\nglGetFloatv GL_MODELVIEW_MATRIX\n"
    ));
    assert_eq!(
        q[0],
        "5: glGetFloatv GL_MODELVIEW_MATRIX -> {-0.6190763 -0.78533083 0 0 0.78533083 -0.6190763 0 0 0 0 1 0 0 0 0 1}"
    );
}

/// GL_NORMALIZE of a 1e-30-long normal: its squared length underflows to 0 and
/// minigl lit the vertex as if the normal were zero.
#[test]
fn normalize_of_a_tiny_normal_is_the_unit_normal() {
    let lit = |n: &str| {
        let (_, px) = replay(&format!(
            "{HEAD}glEnable GL_LIGHTING\nglEnable GL_LIGHT0\nglEnable GL_NORMALIZE\nglNormal3f {n}\n\
             glBegin GL_TRIANGLES\nglVertex2f -1 -1\nglVertex2f 3 -1\nglVertex2f -1 3\nglEnd\n"
        ));
        px[..4].to_vec()
    };
    assert_eq!(lit("0 0 1e-30"), lit("0 0 1"));
    assert_eq!(lit("0 0 1e30"), lit("0 0 1"));
    assert_ne!(lit("0 0 1"), lit("0 0 0"));
}

/// A scene whose every number is 1e308: the frustum the renderer derives is
/// degenerate in float. It must be an error, never a panic or a garbage image.
#[test]
fn a_scene_of_huge_numbers_is_an_error() {
    let scn = "1e308, 1e308, 1e308, 1e308\n1\npyramid.des\n1e308,1e308,1e308\n1e308,1e308,1e308\n\
               1e308,1e308,1e308\n1\n1e308,1e308,1e308,1e308\n1e308\n";
    entry::scn(scn.as_bytes());
    let scene = minigl::lecture::parse_scene(scn, Path::new("huge.scn"), |_| {
        Ok(entry::PYRAMID_DES.as_bytes().to_vec())
    })
    .expect("every number is in range for the parser");
    let opts = minigl::lecture::RenderOptions {
        width: 16,
        height: 16,
        ..Default::default()
    };
    assert!(minigl::lecture::render_to_image(&scene, &opts).is_err());
}
