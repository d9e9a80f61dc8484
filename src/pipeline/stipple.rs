//! Line and polygon stipple (GL 1.5 sections 3.4.2 and 3.5.2), as Mesa's llvmpipe
//! applies them.
//!
//! Lines: llvmpipe leaves line stipple to Mesa's draw module (`draw_pipe_stipple.c`),
//! which cuts each line, after clipping and in window coordinates, into the segments
//! the pattern turns on, and rasterizes each segment as a line of its own. A line of
//! window length `l` (`max(|dx|, |dy|)`, or the Euclidean length for smooth lines) is
//! stepped in `ceil(l)` pixel steps; step `i` is on when bit `((counter + i) / factor)
//! mod 16` of the pattern is set; a run of steps `s..e` becomes the segment from
//! parameter `s / l` to `e / l` (the last run to 1), every attribute interpolated
//! linearly in window space. The counter then grows by `ceil(l)`, and is reset where
//! GL resets it: at each independent line, at the start of a strip or loop, and at each
//! polygon whose outline is drawn.
//!
//! Polygons: the draw module's polygon stipple stage binds a fragment shader that
//! discards fragments whose bit is off in a 32×32 texture of the pattern, indexed with
//! the fragment's window position; st/mesa flips the pattern for its y-down frame, so
//! the pixel at GL window (x, y) is kept exactly when bit `31 - x mod 32` of row
//! `y mod 32` is set, as section 3.5.2 says. Before the depth test, so a discarded
//! fragment writes no depth.

use super::lines::WinVertex;

/// The state of line stipple across the lines of one primitive.
#[derive(Clone, Copy, Debug)]
pub struct LineStipple {
    /// Repeat factor, 1..=256.
    factor: u32,
    /// The 16-bit pattern, bit 0 first.
    pattern: u16,
    /// Pixel steps done since the last reset.
    counter: u32,
    /// Lines are measured by their Euclidean length (smooth lines), not their major axis.
    rectangular: bool,
}

/// `a + t (b - a)` in single precision, as the draw module interpolates.
#[inline]
fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + t * (b - a)
}

/// The vertex at parameter `t` of the segment `a`–`b`, every attribute interpolated
/// linearly in window space (the draw module's `screen_interp`).
pub fn interpolate(a: &WinVertex, b: &WinVertex, t: f32) -> WinVertex {
    WinVertex {
        pos: std::array::from_fn(|i| lerp(a.pos[i], b.pos[i], t)),
        line_pos: std::array::from_fn(|i| lerp(a.line_pos[i], b.line_pos[i], t)),
        y_down: lerp(a.y_down, b.y_down, t),
        inv_w: lerp(a.inv_w, b.inv_w, t),
        color: std::array::from_fn(|i| lerp(a.color[i], b.color[i], t)),
        secondary: std::array::from_fn(|i| lerp(a.secondary[i], b.secondary[i], t)),
    }
}

impl LineStipple {
    /// Stipple with `glLineStipple(factor, pattern)`; `rectangular` for smooth lines.
    pub fn new(factor: u32, pattern: u16, rectangular: bool) -> LineStipple {
        LineStipple {
            factor: factor.max(1),
            pattern,
            counter: 0,
            rectangular,
        }
    }

    /// Starts the pattern again (GL 1.5 section 3.4.2).
    pub fn reset(&mut self) {
        self.counter = 0;
    }

    fn on(&self, step: u32) -> bool {
        let bit = (step / self.factor) & 0xF;
        self.pattern & (1 << bit) != 0
    }

    /// The segments of `a`–`b` the pattern turns on, handed to `emit` in order; the
    /// counter advances by the line's length.
    pub fn segments(
        &mut self,
        a: &WinVertex,
        b: &WinVertex,
        mut emit: impl FnMut(&WinVertex, &WinVertex),
    ) {
        let (x0, y0) = (a.line_pos[0], a.line_pos[1]);
        let (x1, y1) = (b.line_pos[0], b.line_pos[1]);
        let length = if self.rectangular {
            let (dx, dy) = (x1 - x0, y1 - y0);
            (dx * dx + dy * dy).sqrt()
        } else {
            let dx = if x0 > x1 { x0 - x1 } else { x1 - x0 };
            let dy = if y0 > y1 { y0 - y1 } else { y1 - y0 };
            dx.max(dy)
        };
        let steps = if length.is_finite() {
            // `(int) ceilf(length)`; lengths beyond i32 do not occur after clipping.
            length.ceil().min(i32::MAX as f32) as i32
        } else {
            0
        };
        let segment = |t0: f32, t1: f32, emit: &mut dyn FnMut(&WinVertex, &WinVertex)| {
            let p = if t0 > 0.0 { interpolate(a, b, t0) } else { *a };
            let q = if t1 < 1.0 { interpolate(a, b, t1) } else { *b };
            emit(&p, &q);
        };
        let mut state = false;
        let mut start = 0.0f32;
        for i in 0..steps.max(0) {
            let on = self.on(self.counter.wrapping_add(i as u32));
            if on != state {
                if state {
                    segment(start / length, i as f32 / length, &mut emit);
                } else {
                    start = i as f32;
                }
                state = on;
            }
        }
        if state && start < length {
            segment(start / length, 1.0, &mut emit);
        }
        self.counter = self.counter.wrapping_add(steps.max(0) as u32);
    }
}

/// The runs `lo..=hi` of row `y` (GL window coordinates) that polygon stipple `rows`
/// keeps, within `x0..=x1`, handed to `f` from left to right.
#[inline]
pub fn stipple_runs(rows: &[u32; 32], y: i64, x0: i64, x1: i64, mut f: impl FnMut(i64, i64)) {
    for (lo, hi) in StippleRuns::new(Some(rows), y, x0, x1) {
        f(lo, hi);
    }
}

/// The runs `lo..=hi` of one row that a polygon stipple keeps, from left to right (the
/// whole span, once, without a stipple). An iterator rather than a callback, so that the
/// rasterizer's per-pixel work stays in its own function and is compiled with its target
/// features (`raster::fill_triangle`).
pub struct StippleRuns {
    word: u32,
    x: i64,
    x1: i64,
}

impl StippleRuns {
    /// The runs of row `y` (GL window coordinates) within `x0..=x1` under stipple `rows`.
    #[inline(always)]
    pub fn new(rows: Option<&[u32; 32]>, y: i64, x0: i64, x1: i64) -> StippleRuns {
        StippleRuns {
            word: rows.map_or(u32::MAX, |r| r[(y & 31) as usize]),
            x: x0,
            x1,
        }
    }

    #[inline(always)]
    fn bit(&self, x: i64) -> bool {
        self.word & (1 << (31 - (x & 31))) != 0
    }
}

impl Iterator for StippleRuns {
    type Item = (i64, i64);

    #[inline(always)]
    fn next(&mut self) -> Option<(i64, i64)> {
        if self.word == u32::MAX {
            // Every pixel kept: the whole span is one run.
            let run = (self.x <= self.x1).then_some((self.x, self.x1));
            self.x = self.x1 + 1;
            return run;
        }
        while self.x <= self.x1 && !self.bit(self.x) {
            self.x += 1;
        }
        if self.x > self.x1 {
            return None;
        }
        let start = self.x;
        while self.x <= self.x1 && self.bit(self.x) {
            self.x += 1;
        }
        Some((start, self.x - 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f32, y: f32) -> WinVertex {
        WinVertex {
            pos: [x, 100.0 - y, 0.5],
            line_pos: [x, y],
            y_down: y,
            inv_w: 1.0,
            color: [1.0; 4],
            secondary: [0.0; 3],
        }
    }

    fn runs(s: &mut LineStipple, a: WinVertex, b: WinVertex) -> Vec<(f32, f32)> {
        let mut out = vec![];
        s.segments(&a, &b, |p, q| out.push((p.line_pos[0], q.line_pos[0])));
        out
    }

    #[test]
    fn pattern_bits_select_pixel_steps_from_bit_zero() {
        // 0x00FF: 8 on, 8 off; a line 20 long from x = 0.5.
        let mut s = LineStipple::new(1, 0x00FF, false);
        let r = runs(&mut s, at(0.5, 2.5), at(20.5, 2.5));
        assert_eq!(r, vec![(0.5, 8.5), (16.5, 20.5)]);
        // The counter carries on into the next line of a strip: steps 20..24 are on
        // (bits 4..7 of the second period), 24..32 off.
        let r = runs(&mut s, at(20.5, 2.5), at(30.5, 2.5));
        assert_eq!(r, vec![(20.5, 24.5)]);
        s.reset();
        let r = runs(&mut s, at(0.5, 2.5), at(4.5, 2.5));
        assert_eq!(r, vec![(0.5, 4.5)]);
    }

    #[test]
    fn the_factor_repeats_each_bit() {
        let mut s = LineStipple::new(3, 0b10, false);
        let r = runs(&mut s, at(0.0, 0.0), at(12.0, 0.0));
        assert_eq!(r, vec![(3.0, 6.0)]);
    }

    #[test]
    fn stipple_runs_follow_the_bits_of_the_row() {
        let mut rows = [u32::MAX; 32];
        rows[5] = 0xF000_000F; // x mod 32 in 0..4 and 28..32
        let mut got = vec![];
        stipple_runs(&rows, 37, 2, 40, |a, b| got.push((a, b)));
        assert_eq!(got, vec![(2, 3), (28, 35)]);
        got.clear();
        stipple_runs(&rows, 4, 2, 40, |a, b| got.push((a, b)));
        assert_eq!(got, vec![(2, 40)]);
    }
}
