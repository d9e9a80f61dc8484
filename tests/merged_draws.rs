//! Consecutive `glBegin`/`glEnd` pairs of one independent mode are one draw, as in
//! Mesa's immediate-mode buffer (`vbo_merge_draws`): per-draw decisions (the quad
//! split of the draw pipeline) see both, and what is ended is visible to every reader.

use minigl::glt::{parse, replay_minigl};

/// A convex quad, then a bow-tie quad with a corner outside the view volume (which
/// sends the whole draw through Mesa's pipeline, which splits quads p0p1p3 + p1p2p3).
const FIRST: &str = "glVertex3f -0.5123723 -0.62998563 0\nglVertex3f 0.43569863 -0.41421598 0\n\
                     glVertex3f -0.6129973 -0.7153442 0\nglVertex3f -0.076430686 -0.114722915 0\n";
const SECOND: &str = "glVertex3f -0.08398818 1.3779174 0\nglVertex3f -1.1607946 -0.71646315 0\n\
                      glVertex3f 1.0977546 -1.5778196 0\nglVertex3f -1.5702047 -0.11846425 0\n";

fn render(text: &str) -> Vec<u8> {
    let s = parse(&format!("@size 64 64\n{text}"), "t").unwrap();
    let (mut ctx, _) = replay_minigl(&s).unwrap();
    ctx.color_buffer().to_vec()
}

#[test]
fn consecutive_quads_are_one_draw() {
    let two_pairs = render(&format!(
        "glBegin GL_QUADS\n{FIRST}glEnd\nglBegin GL_QUADS\n{SECOND}glEnd\n"
    ));
    let one_pair = render(&format!("glBegin GL_QUADS\n{FIRST}{SECOND}glEnd\n"));
    assert_eq!(two_pairs, one_pair);
    // A call between them that flushes the buffer makes two draws: the first quad
    // then takes the direct path's split, and it covers other pixels.
    let flushed = render(&format!(
        "glBegin GL_QUADS\n{FIRST}glEnd\nglFlush\nglBegin GL_QUADS\n{SECOND}glEnd\n"
    ));
    assert_ne!(two_pairs, flushed);
    // So does a different mode in between (a point outside the window).
    let between = render(&format!(
        "glBegin GL_QUADS\n{FIRST}glEnd\nglBegin GL_POINTS\nglVertex2f 5 5\nglEnd\n\
         glBegin GL_QUADS\n{SECOND}glEnd\n"
    ));
    assert_eq!(between, flushed);
}

#[test]
fn an_ended_primitive_is_visible_to_every_reader() {
    let s = parse(
        &format!("@size 64 64\nglBegin GL_QUADS\n{FIRST}glEnd\n"),
        "t",
    )
    .unwrap();
    let (mut ctx, _) = replay_minigl(&s).unwrap();
    let lit = |b: &[u8]| b.chunks(4).filter(|p| p[0] == 255).count();
    let image = ctx.to_image();
    assert!(lit(image.as_raw()) > 0, "to_image sees the quad");
    let (mut again, _) = replay_minigl(&s).unwrap();
    assert_eq!(lit(again.color_buffer()), lit(image.as_raw()));
    let tested = format!("@size 64 64\nglEnable GL_DEPTH_TEST\nglBegin GL_QUADS\n{FIRST}glEnd\n");
    let (mut depth, _) = replay_minigl(&parse(&tested, "t").unwrap()).unwrap();
    let written = depth
        .depth_buffer()
        .iter()
        .filter(|&&d| d != 0xFF_FFFF)
        .count();
    assert_eq!(written, lit(image.as_raw()), "depth_buffer sees the quad");
}
