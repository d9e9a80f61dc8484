//! Where a long `glBegin`/`glEnd` is cut into draws: a model of Mesa's immediate-mode
//! vertex buffer (`src/mesa/vbo/`: `vbo_exec_api.c`, `vbo_exec_draw.c`, `vbo_exec.c`).
//!
//! GL 1.5 section 2.6 defines a primitive by all its vertices, but neither GL nor Mesa
//! keeps them all: Mesa writes each vertex into a buffer of [`BUFFER_SIZE`] bytes, and
//! when the buffer is full it draws what it holds and carries the vertices the primitive
//! still needs into the next buffer (`vbo_exec_vtx_wrap`). A draw is llvmpipe's unit for
//! per-draw decisions (whether a primitive runs Mesa's draw pipeline, which decides how
//! quads are split), so minigl cuts a primitive exactly where Mesa does and draws each
//! piece as its own draw. This also bounds minigl's memory: only one piece of a
//! primitive is held at a time.
//!
//! The model tracks what decides the cut: the vertex format (which attributes have been
//! set since the last flush, with their sizes: `vertex_size` floats a vertex), the bytes
//! of the buffer already used, and the vertices written since the last flush. Mesa flushes
//! ("FLUSH_STORED_VERTICES") before most state changes; minigl flushes at every call that
//! is not a vertex attribute or `glBegin`/`glEnd` (Mesa skips some of those flushes when
//! a setter leaves its state unchanged, which can only move a cut when it changes the
//! vertex format that follows).

use crate::gl::*;

/// `gl_constants::glBeginEndBufferSize`: bytes of one immediate-mode vertex buffer.
pub const BUFFER_SIZE: u32 = 512 * 1024;

/// A flush leaving fewer than this many bytes free starts a new buffer
/// (`vbo_exec_buffer_has_space`).
const BUFFER_SLACK: u32 = 1024;

/// Primitives one buffer holds before it is drawn (`VBO_MAX_PRIM`).
const MAX_PRIMS: u32 = 64;

/// The vertex attributes of the immediate-mode vertex, as Mesa's `VBO_ATTRIB_*`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attr {
    /// `glVertex`.
    Position = 0,
    /// `glNormal`.
    Normal = 1,
    /// `glColor`.
    Color = 2,
    /// `glEdgeFlag`.
    EdgeFlag = 3,
    /// `glMaterial` parameters, front then back: ambient, diffuse, specular, emission,
    /// shininess (one value), colour indexes (three).
    Material = 4,
}

/// Attribute slots: position, normal, colour, edge flag, then 12 material slots.
const SLOTS: usize = 4 + 12;

/// The material slot (relative to [`Attr::Material`]) of `pname` for `face` (0 front,
/// 1 back), and its size.
pub fn material_slot(pname: GLenum, face: usize) -> Option<(usize, u32)> {
    let (i, n) = match pname {
        GL_AMBIENT => (0, 4),
        GL_DIFFUSE => (1, 4),
        GL_SPECULAR => (2, 4),
        GL_EMISSION => (3, 4),
        GL_SHININESS => (4, 1),
        GL_COLOR_INDEXES => (5, 3),
        _ => return None,
    };
    Some((Attr::Material as usize + face * 6 + i, n))
}

/// What the context must do with the open primitive when the buffer is cut.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cut {
    /// The primitive the piece is drawn as (`GL_LINE_LOOP` pieces are drawn as strips).
    pub mode: GLenum,
    /// First vertex of the piece that is drawn.
    pub start: usize,
    /// Vertices drawn from `start`.
    pub count: usize,
    /// Vertices (indices into the piece) carried into the next piece, in order.
    pub carry: Carry,
}

/// The vertices a cut primitive carries into its next piece (`vbo_copy_vertices`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Carry {
    /// The last `n` vertices.
    Last(usize),
    /// The first vertex and the last (fans, polygons, loops); just the first when the
    /// piece has one vertex, none when it has none.
    FirstAndLast,
}

/// Mesa's immediate-mode vertex buffer bookkeeping (no vertex data: the context keeps
/// the vertices of the open primitive's current piece).
#[derive(Clone, Debug)]
pub struct Immediate {
    size: [u32; SLOTS],
    active: [u32; SLOTS],
    /// Floats a vertex takes.
    vertex_size: u32,
    /// Bytes of the buffer used before the vertices since the last flush.
    used: u32,
    /// Vertices written since the last flush (all primitives of the buffer).
    count: u32,
    /// `count` at which the buffer is cut.
    max: u32,
    /// Primitives in the buffer since the last flush, and the last one's mode and size
    /// (for Mesa's merging of consecutive primitives).
    prims: u32,
    last_prim: Option<(GLenum, u32)>,
    /// Vertices written that a flush must draw (Mesa's `FLUSH_STORED_VERTICES`).
    stored: bool,
    /// The open primitive: its mode, its piece's first vertex in the buffer, and whether
    /// the piece starts the primitive (Mesa's `begin` marker).
    open: Option<(GLenum, u32, bool)>,
}

impl Default for Immediate {
    fn default() -> Self {
        Immediate {
            size: [0; SLOTS],
            active: [0; SLOTS],
            vertex_size: 0,
            used: 0,
            count: 0,
            max: 0,
            prims: 0,
            last_prim: None,
            stored: false,
            open: None,
        }
    }
}

impl Immediate {
    /// Vertices the buffer holds before it is cut, for the current format and space
    /// (`vbo_compute_max_verts`: one fewer than fit, room for a line loop's closing vertex).
    fn compute_max(&self) -> u32 {
        if self.vertex_size == 0 {
            return 0;
        }
        let n = (BUFFER_SIZE - self.used) / (self.vertex_size * 4);
        n.saturating_sub(1)
    }

    /// Draws the buffer (`vbo_exec_vtx_flush` with a persistent mapping): the bytes
    /// written are used up, a nearly full buffer is replaced.
    fn flush_buffer(&mut self) {
        self.used += self.count * self.vertex_size * 4;
        if BUFFER_SIZE <= self.used + BUFFER_SLACK {
            self.used = 0;
        }
        self.max = self.compute_max();
        self.count = 0;
        self.prims = 0;
        self.last_prim = None;
    }

    /// Whether attribute `slot` has been set since the vertex format was last reset.
    pub fn in_format(&self, slot: usize) -> bool {
        self.size[slot] > 0
    }

    fn reset_format(&mut self) {
        self.size = [0; SLOTS];
        self.active = [0; SLOTS];
        self.vertex_size = 0;
    }

    /// `FLUSH_VERTICES` before a state change or a query that needs the buffer drawn:
    /// draws stored vertices and starts a new vertex format. Nothing happens between
    /// `glBegin` and `glEnd`.
    pub fn flush(&mut self) {
        if self.open.is_some() || !self.stored {
            return;
        }
        if self.count > 0 {
            self.flush_buffer();
        }
        if self.vertex_size > 0 {
            self.reset_format();
        }
        self.stored = false;
    }

    /// Closes the open primitive's piece and draws the buffer (`vbo_exec_wrap_buffers`);
    /// returns how the piece is cut, and updates the open primitive to the next piece.
    fn wrap(&mut self) -> Option<Cut> {
        let Some((mode, start, begin)) = self.open else {
            if self.count > 0 {
                self.flush_buffer();
            } else {
                self.prims = 0;
            }
            return None;
        };
        let n = (self.count - start) as usize;
        let cut = cut_of(mode, n, begin);
        let carried = cut.carry.count(n) as u32;
        if self.count > 0 {
            self.flush_buffer();
        } else {
            self.prims = 0;
        }
        // The next piece starts the primitive again only if nothing was drawn.
        let next_begin = begin && carried as usize == n;
        self.open = Some((mode, 0, next_begin));
        self.prims = 1;
        Some(cut)
    }

    /// Writes the carried vertices of a cut into the new buffer.
    fn carry(&mut self, cut: Option<&Cut>, n: usize) {
        if let Some(c) = cut {
            self.count += c.carry.count(n) as u32;
        }
    }

    /// An attribute other than the position is set to `n` components (`ATTR_UNION`).
    /// Returns the cut when the vertex format grows (`vbo_exec_wrap_upgrade_vertex`).
    pub fn attr(&mut self, slot: usize, n: u32, piece_len: usize) -> Option<Cut> {
        if self.active[slot] == n {
            return None;
        }
        if n > self.size[slot] {
            return self.upgrade(slot, n, piece_len);
        }
        // Smaller: the missing components take their defaults, no flush.
        self.active[slot] = n;
        None
    }

    /// A vertex of `n` components was written; returns the cut when the vertex format
    /// grew first (`before`) and when the buffer is full after it (`after`).
    pub fn vertex(&mut self, n: u32, piece_len: usize) -> (Option<Cut>, bool) {
        let before = if self.size[Attr::Position as usize] < n {
            self.upgrade(Attr::Position as usize, n, piece_len)
        } else {
            None
        };
        self.count += 1;
        (before, self.count >= self.max)
    }

    /// The buffer is full (`vbo_exec_vtx_wrap`): cut, carry, go on.
    pub fn full(&mut self, piece_len: usize) -> Option<Cut> {
        let cut = self.wrap();
        self.carry(cut.as_ref(), piece_len);
        cut
    }

    fn upgrade(&mut self, slot: usize, n: u32, piece_len: usize) -> Option<Cut> {
        let last_count = self.count;
        let old = self.size[slot];
        let cut = self.wrap();
        if self.open.is_none() && old == 0 && last_count > 8 && self.vertex_size > 0 {
            // Attributes set outside Begin/End are kept out of the vertex format.
            self.reset_format();
        }
        self.size[slot] = n;
        self.active[slot] = n;
        // After the reset `old` is 0 (the reset needs a new attribute).
        self.vertex_size = self.vertex_size + n - old;
        self.max = self.compute_max();
        self.count = 0;
        self.carry(cut.as_ref(), piece_len);
        cut
    }

    /// `glBegin(mode)`: attributes set only outside Begin/End leave the vertex format.
    pub fn begin(&mut self, mode: GLenum) {
        if self.vertex_size > 0 && self.size[Attr::Position as usize] == 0 {
            self.stored = true;
            self.flush();
        }
        self.open = Some((mode, self.count, true));
        self.prims += 1;
    }

    /// `glEnd` (`vbo_exec_End`, `try_vbo_merge`): how the primitive's last piece joins
    /// the buffer's list of draws. `line_stipple` is whether line stipple is on (line
    /// primitives are not merged then).
    pub fn end(&mut self, line_stipple: bool) -> End {
        let Some((mode, start, begin)) = self.open.take() else {
            return End::default();
        };
        let mut n = self.count - start;
        if n > 0 {
            self.stored = true;
        }
        let loop_tail = mode == GL_LINE_LOOP && !begin;
        let mut mode = mode;
        if loop_tail {
            self.count += 1;
            mode = GL_LINE_STRIP;
        }
        // vbo_try_prim_conversion and vbo_merge_draws: consecutive independent
        // primitives of one mode share one slot of the buffer's primitive list.
        if mode == GL_LINE_STRIP && n == 2 {
            mode = GL_LINES;
        } else if (mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN) && n == 3 {
            mode = GL_TRIANGLES;
        }
        let mut merged = false;
        if let Some((m0, n0)) = self.last_prim {
            let whole = match m0 {
                GL_POINTS => true,
                GL_LINES => n0 % 2 == 0 && !line_stipple,
                GL_TRIANGLES => n0 % 3 == 0,
                GL_QUADS => n0 % 4 == 0,
                _ => false,
            };
            if m0 == mode && whole && !loop_tail {
                self.prims -= 1;
                n += n0;
                merged = true;
            }
        }
        self.last_prim = Some((mode, n));
        let drawn = self.prims == MAX_PRIMS;
        if drawn {
            self.flush_buffer();
        }
        End {
            loop_tail,
            mode,
            merged,
            drawn,
        }
    }
}

/// How a primitive's last piece ends ([`Immediate::end`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct End {
    /// The primitive was cut and ends as a line loop's last piece (drawn as a strip with
    /// its first vertex appended).
    pub loop_tail: bool,
    /// The mode the piece is drawn as after `vbo_try_prim_conversion` (a two-vertex
    /// line strip as `GL_LINES`, a three-vertex triangle strip or fan as `GL_TRIANGLES`).
    pub mode: GLenum,
    /// The piece extends the previous draw of the buffer (`vbo_merge_draws`): one draw.
    pub merged: bool,
    /// The buffer was drawn after it (its list of draws is full).
    pub drawn: bool,
}

impl Carry {
    /// How many vertices a piece of `n` vertices carries.
    pub fn count(self, n: usize) -> usize {
        match self {
            Carry::Last(k) => k.min(n),
            Carry::FirstAndLast => n.min(2),
        }
    }

    /// The carried vertices' indices in a piece of `n`.
    pub fn indices(self, n: usize) -> Vec<usize> {
        match self {
            Carry::Last(k) => (n - k.min(n)..n).collect(),
            Carry::FirstAndLast => match n {
                0 => vec![],
                1 => vec![0],
                _ => vec![0, n - 1],
            },
        }
    }
}

/// How a piece of `n` vertices of primitive `mode` is drawn and what it carries
/// (`vbo_exec_wrap_buffers` and `vbo_copy_vertices`). `begin` is false for every piece
/// after the first.
pub fn cut_of(mode: GLenum, n: usize, begin: bool) -> Cut {
    let last = |k: usize| Carry::Last(k);
    let strip = if n <= 1 { n } else { 2 + n % 2 };
    let (draw_mode, start, count, carry) = match mode {
        GL_POINTS => (mode, 0, n, last(0)),
        GL_LINES => (mode, 0, n, last(n % 2)),
        GL_TRIANGLES => (mode, 0, n, last(n % 3)),
        GL_QUADS => (mode, 0, n, last(n % 4)),
        GL_LINE_STRIP => (mode, 0, n, last(n.min(1))),
        // Every piece is drawn as a strip; pieces after the first skip the loop's first
        // vertex, which is carried along to close the loop at glEnd.
        GL_LINE_LOOP if n == 0 => (GL_LINE_STRIP, 0, 0, Carry::FirstAndLast),
        GL_LINE_LOOP => {
            let skip = usize::from(!begin);
            (GL_LINE_STRIP, skip, n - skip, Carry::FirstAndLast)
        }
        GL_TRIANGLE_FAN | GL_POLYGON => (mode, 0, n, Carry::FirstAndLast),
        // An even number of triangles keeps the strip's facing.
        GL_TRIANGLE_STRIP => (mode, 0, n - n % 2, last(strip)),
        GL_QUAD_STRIP => (mode, 0, n, last(strip)),
        _ => (mode, 0, n, last(0)),
    };
    Cut {
        mode: draw_mode,
        start,
        count,
        carry,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feeds `total` vertices of `size` components into one `glBegin(mode)` and returns
    /// the number of vertices drawn per piece.
    fn pieces(mode: GLenum, size: u32, total: usize) -> Vec<usize> {
        let mut imm = Immediate::default();
        imm.begin(mode);
        let mut piece = 0usize;
        let mut out = Vec::new();
        for _ in 0..total {
            let (before, full) = imm.vertex(size, piece);
            assert!(before.is_none() || piece == 0);
            piece += 1;
            if full {
                let cut = imm.full(piece).expect("inside Begin/End");
                out.push(cut.count);
                piece = cut.carry.count(piece);
            }
        }
        imm.end(false);
        out.push(piece);
        out
    }

    #[test]
    fn triangles_cut_at_the_buffer_size() {
        // 3 floats a vertex: 43690 fit, one is kept free: 43689 written, 43689 % 3 = 0.
        let p = pieces(GL_TRIANGLES, 3, 100_000);
        assert_eq!(p[0], 43689);
        assert_eq!(p.iter().sum::<usize>(), 100_000);
    }

    #[test]
    fn polygons_and_fans_carry_their_first_vertex() {
        let c = cut_of(GL_POLYGON, 10, true);
        assert_eq!(c.carry.indices(10), vec![0, 9]);
        assert_eq!((c.mode, c.start, c.count), (GL_POLYGON, 0, 10));
        let l = cut_of(GL_LINE_LOOP, 10, false);
        assert_eq!((l.mode, l.start, l.count), (GL_LINE_STRIP, 1, 9));
        let s = cut_of(GL_TRIANGLE_STRIP, 7, true);
        assert_eq!((s.count, s.carry.indices(7)), (6, vec![4, 5, 6]));
        let q = cut_of(GL_QUAD_STRIP, 8, true);
        assert_eq!(q.carry.indices(8), vec![6, 7]);
        assert_eq!(cut_of(GL_QUADS, 7, true).carry.indices(7), vec![4, 5, 6]);
    }

    #[test]
    fn a_new_attribute_inside_begin_end_cuts_the_primitive() {
        let mut imm = Immediate::default();
        imm.begin(GL_TRIANGLES);
        for i in 0..4 {
            imm.vertex(3, i);
        }
        let cut = imm.attr(Attr::Color as usize, 4, 4).expect("format grew");
        assert_eq!((cut.count, cut.carry.indices(4)), (4, vec![3]));
        assert!(
            imm.attr(Attr::Color as usize, 3, 1).is_none(),
            "smaller: no cut"
        );
        assert!(
            imm.attr(Attr::Color as usize, 4, 1).is_none(),
            "back to the size held"
        );
    }

    #[test]
    fn buffers_fill_across_primitives() {
        let mut imm = Immediate::default();
        for _ in 0..1000 {
            imm.begin(GL_POINTS);
            let (_, full) = imm.vertex(3, 1);
            assert!(!full);
            imm.end(false);
        }
        imm.flush();
        assert_eq!(imm.used, 12_000);
        imm.begin(GL_POINTS);
        let mut first = 0;
        for i in 0..50_000 {
            if imm.vertex(3, i).1 {
                first = i + 1;
                break;
            }
        }
        assert_eq!(first, (BUFFER_SIZE as usize - 12_000) / 12 - 1);
    }
}
