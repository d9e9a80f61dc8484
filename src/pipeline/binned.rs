//! Deferred, binned rasterization. Filled triangles and clears are not drawn when they
//! are issued: each draw does its vertex work and triangle setup at once (the same
//! arithmetic as drawing immediately) and records the set-up triangles, each listed in
//! the bin of every tile of rows it touches. Tiles are rasterized when pixels are
//! needed ([`Binned::flush`]): every read of the framebuffer goes through
//! [`Binned::framebuffer`] or [`Binned::pixels`], which flush first, so no reader can
//! see a pixel before the draws issued ahead of it are in it.
//!
//! A tile is a band of [`TILE_ROWS_SHIFT`]-sized whole rows: it holds every pixel of
//! its rows, so a triangle's row spans are never cut (each row is found, stepped and
//! written as in drawing the whole framebuffer; the `fast` profile's colours, stepped
//! along a span, stay the same too). A tile rasterizes the triangles of its bin in
//! draw order, on its own rows: every fragment operation is per pixel, so each pixel
//! sees the same fragments in the same order as when draws are rasterized one at a
//! time, and the bytes are identical for any tile size and thread count. Tiles are the
//! unit of parallelism ([`super::pool`]).
//!
//! The bins' memory is bounded: when the recorded triangles and bin entries reach
//! [`BIN_MEMORY_LIMIT`], even in the middle of a draw, the tiles are flushed.

use super::fast;
use super::fragment::{Blend, DepthTest};
use super::lighting::LightSetup;
use super::probe::Probe;
use super::raster::{
    fill_triangle, Affine, Flat, Perspective, PhongShader, Reference, Rows, Target, WithSecondary,
};
use super::setup::{Coverage, Plane};
use crate::framebuffer::Framebuffer;
use std::sync::Arc;

/// Rows per tile, as a shift: tiles of 32 whole rows (at 512 pixels a row, 128 KiB of
/// colour and depth: a tile stays in the second-level cache while its triangles are
/// drawn).
pub const TILE_ROWS_SHIFT: u32 = 5;

/// Largest tile shift [`Binned::set_tile_rows_shift`] accepts (16384-row tiles: the
/// whole of the largest framebuffer).
pub const MAX_TILE_ROWS_SHIFT: u32 = 14;

/// Bytes of recorded triangles and bin entries at which the tiles are flushed.
pub const BIN_MEMORY_LIMIT: usize = 16 << 20;

/// Fewest pixels (of the recorded triangles' and clears' boxes) for which a flush is
/// spread over the rasterizer threads: below it, waking them costs more than they
/// save, and the calling thread rasterizes every tile.
pub const PARALLEL_MIN_PIXELS: u64 = 1 << 15;

/// How a set-up triangle's fragments get their colour (the shaders of
/// [`super::raster`] and [`super::fast`], as triangle setup chose them).
#[derive(Clone, Copy, Debug)]
pub enum Shaded {
    /// One colour.
    Flat(Flat),
    /// Screen-linear colour.
    Affine(Affine),
    /// Perspective-correct colour.
    Perspective(Perspective),
    /// Screen-linear primary and secondary colours.
    AffineSecondary(WithSecondary<Affine>),
    /// Perspective-correct primary and secondary colours.
    PerspectiveSecondary(WithSecondary<Perspective>),
    /// The `reference` profile's double-precision colour.
    Reference(Reference),
    /// Per-fragment lighting with the draw's lights.
    Phong(PhongPlanes),
    /// The `fast` profile's one colour.
    FastFlat([f32; 4]),
    /// The `fast` profile's fixed-point colour.
    FastFixed(fast::FixedAffine),
}

macro_rules! shaded_from {
    ($($variant:ident($ty:ty)),*) => {$(
        impl From<$ty> for Shaded {
            fn from(s: $ty) -> Shaded {
                Shaded::$variant(s)
            }
        }
    )*};
}
shaded_from!(
    Flat(Flat),
    Affine(Affine),
    Perspective(Perspective),
    AffineSecondary(WithSecondary<Affine>),
    PerspectiveSecondary(WithSecondary<Perspective>),
    Reference(Reference)
);

/// The planes of [`PhongShader`], without the lights (a draw's, kept once per draw).
#[derive(Clone, Copy, Debug)]
pub struct PhongPlanes {
    /// Planes of eye x, y, z divided by w.
    pub eye: [Plane; 3],
    /// Planes of the eye normal divided by w.
    pub normal: [Plane; 3],
    /// Plane of 1 / w.
    pub inv_w: Plane,
    /// Face (0 front, 1 back).
    pub face: usize,
}

impl PhongPlanes {
    /// The per-fragment shader of these planes under `lights`.
    pub(crate) fn shader<'a>(&self, lights: &'a LightSetup) -> PhongShader<'a> {
        PhongShader {
            eye: self.eye,
            normal: self.normal,
            inv_w: self.inv_w,
            lights,
            face: self.face,
        }
    }
}

/// A filled triangle after setup: its coverage, depth plane and colour source.
#[derive(Clone, Copy, Debug)]
pub struct SetupTriangle {
    /// Edge functions and pixel box.
    pub cov: Coverage,
    /// Depth plane.
    pub z: Plane,
    /// Colour.
    pub shaded: Shaded,
}

/// Rasterizes one set-up triangle on `rows` (the pixels of its box there); with a
/// probe, the triangle's index in its list, whose pixels it evaluates first.
pub fn raster_triangle<D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shaded: &Shaded,
    lights: Option<&LightSetup>,
    probe: Option<(&Probe, usize)>,
) {
    if let Some((p, index)) = probe {
        p.observe::<D, B>(rows, target, cov, z, shaded, lights, index);
    }
    match shaded {
        Shaded::Flat(s) => fill_triangle::<Flat, D, B>(rows, target, cov, z, s),
        Shaded::Affine(s) => fill_triangle::<Affine, D, B>(rows, target, cov, z, s),
        Shaded::Perspective(s) => fill_triangle::<Perspective, D, B>(rows, target, cov, z, s),
        Shaded::AffineSecondary(s) => fill_triangle::<_, D, B>(rows, target, cov, z, s),
        Shaded::PerspectiveSecondary(s) => fill_triangle::<_, D, B>(rows, target, cov, z, s),
        Shaded::Reference(s) => fill_triangle::<Reference, D, B>(rows, target, cov, z, s),
        Shaded::Phong(p) => {
            if let Some(lights) = lights {
                let shader = p.shader(lights);
                fill_triangle::<PhongShader<'_>, D, B>(rows, target, cov, z, &shader);
            }
        }
        Shaded::FastFlat(c) => fill_flat_fast::<D, B>(rows, target, cov, z, *c),
        Shaded::FastFixed(s) => fill_fixed_fast::<D, B>(rows, target, cov, z, s),
    }
}

/// [`fast::fill_flat`], kept out of line so that the `exact` paths of
/// [`raster_triangle`] compile as they do without the `fast` profile.
#[inline(never)]
fn fill_flat_fast<D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    color: [f32; 4],
) {
    fast::fill_flat::<D, B>(rows, target, cov, z, color);
}

/// [`fast::fill_fixed`], out of line as [`fill_flat_fast`].
#[inline(never)]
fn fill_fixed_fast<D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &fast::FixedAffine,
) {
    fast::fill_fixed::<D, B>(rows, target, cov, z, shader);
}

/// One entry of a tile's bin: primitive `prim` of command `cmd`.
#[derive(Clone, Copy, Debug)]
struct Entry {
    cmd: u32,
    prim: u32,
}

/// A recorded command: draws its primitives `entries` (all of this command) on the
/// rows of one tile.
trait Command: Send + Sync {
    fn raster(&self, rows: &mut Rows<'_>, entries: &[Entry]);
    /// The command's triangle storage, emptied, for the next draws to reuse.
    fn recycle(&mut self) -> Option<Vec<SetupTriangle>> {
        None
    }
}

/// Triangle buffers kept for reuse after a flush (and no more bytes than
/// [`BIN_MEMORY_LIMIT`]): a frame's draws then write into memory they already have,
/// instead of growing fresh buffers that the allocator returns to the system at each
/// flush (page faults on every frame).
const SPARE_BUFFERS: usize = 16;

/// The triangles of one draw, with the draw's fragment state fixed as types.
pub struct TriangleDraw<D, B> {
    target: Target<B>,
    /// The lights of per-fragment lighting.
    lights: Option<LightSetup>,
    tris: Vec<SetupTriangle>,
    _depth: std::marker::PhantomData<fn() -> D>,
}

impl<D: DepthTest, B: Blend + Send + Sync> Command for TriangleDraw<D, B> {
    fn recycle(&mut self) -> Option<Vec<SetupTriangle>> {
        Some(std::mem::take(&mut self.tris))
    }

    fn raster(&self, rows: &mut Rows<'_>, entries: &[Entry]) {
        let (y0, y1) = rows.band();
        for e in entries {
            let Some(t) = self.tris.get(e.prim as usize) else {
                continue;
            };
            // The triangle's box cut to the tile's rows: every row is found from the
            // edge functions alone, so the rows kept are drawn exactly as before.
            let mut cov = t.cov;
            cov.y0 = cov.y0.max(y0);
            cov.y1 = cov.y1.min(y1 - 1);
            if cov.y0 <= cov.y1 {
                raster_triangle::<D, B>(
                    rows,
                    &self.target,
                    &cov,
                    &t.z,
                    &t.shaded,
                    self.lights.as_ref(),
                    None,
                );
            }
        }
    }
}

/// `glClear` of a rectangle (GL 1.5 section 4.2.3).
#[derive(Clone, Copy, Debug)]
struct Clear {
    /// [x0, y0, x1, y1), inside the framebuffer.
    rect: [i64; 4],
    /// The packed clear colour and the colour write mask, when colour is cleared.
    color: Option<(u32, u32)>,
    /// The depth value, when depth is cleared.
    depth: Option<u32>,
}

impl Command for Clear {
    fn raster(&self, rows: &mut Rows<'_>, _entries: &[Entry]) {
        let [x0, y0, x1, y1] = self.rect;
        let (b0, b1) = rows.band();
        let n = (x1 - x0).max(0) as usize;
        for y in y0.max(b0)..y1.min(b1) {
            let Some((color, depth)) = rows.span(y, x0.max(0) as usize, n) else {
                continue;
            };
            if let Some((value, mask)) = self.color {
                for px in color.chunks_exact_mut(4) {
                    let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
                    px.copy_from_slice(&((value & mask) | (old & !mask)).to_le_bytes());
                }
            }
            if let Some(d) = self.depth {
                depth.fill(d);
            }
        }
    }
}

/// The framebuffer with the draws recorded for it and not yet rasterized. Its pixels
/// are reached only through [`Binned::framebuffer`] and [`Binned::pixels`], which
/// rasterize everything recorded first.
#[derive(Clone)]
pub struct Binned {
    fb: Framebuffer,
    /// Recorded commands, in the order they were issued.
    cmds: Vec<Arc<dyn Command>>,
    /// Emptied triangle buffers of flushed commands ([`SPARE_BUFFERS`] at most).
    spare: Vec<Vec<SetupTriangle>>,
    /// Per tile, the primitives touching it, in issue order.
    bins: Vec<Vec<Entry>>,
    /// Bytes recorded since the last flush (triangles and bin entries).
    bytes: usize,
    /// Pixels of the boxes recorded since the last flush (up to `parallel_min`).
    work: u64,
    /// Fewest pixels for which a flush uses the threads ([`PARALLEL_MIN_PIXELS`]).
    parallel_min: u64,
    /// Rows per tile, as a shift.
    shift: u32,
    /// Rasterizer threads.
    threads: usize,
    /// Draw every triangle at once instead (see [`Binned::set_deferred`]).
    at_once: bool,
    /// The pixel probe, when set (see [`Binned::set_probe`]).
    probe: Option<Arc<Probe>>,
}

impl std::fmt::Debug for Binned {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Binned")
            .field("width", &self.fb.width)
            .field("height", &self.fb.height)
            .field("commands", &self.cmds.len())
            .field("bytes", &self.bytes)
            .field("tile_rows_shift", &self.shift)
            .field("threads", &self.threads)
            .finish()
    }
}

impl Binned {
    /// A framebuffer of all-zero colour and depth 1.0 with nothing recorded, one thread.
    pub fn new(width: u32, height: u32) -> Binned {
        let mut b = Binned {
            fb: Framebuffer::new(width, height),
            cmds: Vec::new(),
            spare: Vec::new(),
            bins: Vec::new(),
            bytes: 0,
            work: 0,
            parallel_min: PARALLEL_MIN_PIXELS,
            shift: TILE_ROWS_SHIFT,
            threads: 1,
            at_once: false,
            probe: None,
        };
        b.reset_bins();
        b
    }

    fn reset_bins(&mut self) {
        let tiles = (self.fb.height as usize).div_ceil(1 << self.shift);
        self.bins.resize_with(tiles, Vec::new);
        self.bins.truncate(tiles);
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.fb.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.fb.height
    }

    /// The pixels, with everything recorded rasterized.
    pub fn framebuffer(&mut self) -> &Framebuffer {
        self.flush();
        &self.fb
    }

    /// The pixels for writing, with everything recorded rasterized.
    pub fn pixels(&mut self) -> &mut Framebuffer {
        self.flush();
        &mut self.fb
    }

    /// Whether commands are recorded and not yet rasterized.
    pub fn pending(&self) -> bool {
        !self.cmds.is_empty()
    }

    /// Rasterizer threads.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Sets the rasterizer threads (at least 1, at most [`super::pool::MAX_THREADS`]).
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.clamp(1, super::pool::MAX_THREADS);
    }

    /// Sets the fewest pixels (of recorded boxes) for which a flush uses the threads
    /// ([`PARALLEL_MIN_PIXELS`] by default; 0: always, as tests of the threads want).
    pub fn set_parallel_min_pixels(&mut self, pixels: u64) {
        self.parallel_min = pixels;
    }

    /// Whether filled triangles are recorded and binned (the default).
    pub fn deferred(&self) -> bool {
        !self.at_once
    }

    /// Records and bins filled triangles (`true`, the default), or draws every
    /// triangle at once over the whole framebuffer as its draw is issued, on the
    /// calling thread (`false`: the reference the binned path is tested against).
    pub fn set_deferred(&mut self, deferred: bool) {
        self.flush();
        // A probe needs issue order (`set_probe`).
        self.at_once = !deferred || self.probe.is_some();
    }

    /// Rows per tile, as a shift.
    pub fn tile_rows_shift(&self) -> u32 {
        self.shift
    }

    /// Sets the rows per tile to `1 << shift` (at most [`MAX_TILE_ROWS_SHIFT`]),
    /// rasterizing what was recorded with the old tiles first. The bytes do not depend
    /// on it.
    pub fn set_tile_rows_shift(&mut self, shift: u32) {
        self.flush();
        self.shift = shift.min(MAX_TILE_ROWS_SHIFT);
        self.reset_bins();
    }

    /// Sets (or removes) the pixel probe ([`super::probe`]). With a probe, draws are
    /// rasterized at once (what is recorded is drawn first), so that the probe sees the
    /// triangles in issue order.
    pub fn set_probe(&mut self, probe: Option<Arc<Probe>>) {
        if probe.is_some() {
            self.set_deferred(false);
        }
        self.probe = probe;
    }

    /// The pixel probe, when set.
    pub fn probe(&self) -> Option<&Arc<Probe>> {
        self.probe.as_ref()
    }

    /// Records `glClear` of `rect` ([x0, y0, x1, y1), inside the framebuffer): the
    /// colour `(value, write mask)` and the depth value, each when cleared.
    pub fn clear(&mut self, rect: [i64; 4], color: Option<(u32, u32)>, depth: Option<u32>) {
        let [x0, y0, x1, y1] = rect;
        if x1 <= x0 || y1 <= y0 || (color.is_none() && depth.is_none()) {
            return;
        }
        let clear = Clear { rect, color, depth };
        if let (Some(p), Some((_, mask))) = (&self.probe, color) {
            if mask != 0 {
                p.clear(rect);
            }
        }
        if self.at_once {
            self.flush();
            return clear.raster(&mut Rows::whole(&mut self.fb), &[]);
        }
        let cmd = self.cmds.len() as u32;
        self.bin(cmd, 0, y0, y1 - 1);
        self.add_work(x1 - x0, y1 - y0);
        self.cmds.push(Arc::new(clear));
        self.check_memory();
    }

    /// Lists primitive `prim` of command `cmd` in the bins of rows `y0..=y1`.
    fn bin(&mut self, cmd: u32, prim: u32, y0: i64, y1: i64) {
        let last = self.bins.len() as i64 - 1;
        let (t0, t1) = ((y0 >> self.shift).max(0), (y1 >> self.shift).min(last));
        for t in t0..=t1 {
            self.bins[t as usize].push(Entry { cmd, prim });
        }
        self.bytes += (t1 - t0 + 1).max(0) as usize * std::mem::size_of::<Entry>();
    }

    /// Counts a box of `w` × `h` pixels toward [`PARALLEL_MIN_PIXELS`].
    fn add_work(&mut self, w: i64, h: i64) {
        if self.work < self.parallel_min {
            self.work += (w.max(0) as u64).saturating_mul(h.max(0) as u64);
        }
    }

    fn check_memory(&mut self) {
        if self.bytes >= BIN_MEMORY_LIMIT {
            self.flush();
        }
    }

    /// Rasterizes everything recorded, tile by tile, on the rasterizer threads.
    pub fn flush(&mut self) {
        if self.cmds.is_empty() {
            return;
        }
        let width = self.fb.width as usize;
        let rows = 1usize << self.shift;
        let cmds = &self.cmds;
        let bins = &self.bins;
        let tiles: Vec<(usize, Rows<'_>)> = self
            .fb
            .color
            .chunks_mut(width * 4 * rows)
            .zip(self.fb.depth.chunks_mut(width * rows))
            .enumerate()
            .filter(|(i, _)| bins.get(*i).is_some_and(|b| !b.is_empty()))
            .map(|(i, (c, d))| (i, Rows::new(width, i * rows, c, d)))
            .collect();
        let threads = if self.work >= self.parallel_min {
            self.threads
        } else {
            1
        };
        super::pool::run(threads, tiles, |(i, mut rows)| {
            raster_tile(cmds, &bins[i], &mut rows);
        });
        let mut cmds = std::mem::take(&mut self.cmds);
        let size = std::mem::size_of::<SetupTriangle>();
        let mut kept: usize = self.spare.iter().map(|v| v.capacity() * size).sum();
        for mut c in cmds.drain(..) {
            // The pool's threads are done with the commands: each is held here alone.
            if let Some(mut tris) = Arc::get_mut(&mut c).and_then(|c| c.recycle()) {
                // At most SPARE_BUFFERS buffers, and no more memory than one flush uses.
                let bytes = tris.capacity() * size;
                if self.spare.len() < SPARE_BUFFERS && kept + bytes <= BIN_MEMORY_LIMIT {
                    kept += bytes;
                    tris.clear();
                    self.spare.push(tris);
                }
            }
        }
        self.cmds = cmds;
        for b in &mut self.bins {
            b.clear();
        }
        self.bytes = 0;
        self.work = 0;
    }

    /// A recorder for the triangles of one draw with fragment state `target` (and
    /// `lights` for per-fragment lighting).
    pub fn record<D: DepthTest + 'static, B: Blend + Send + Sync + 'static>(
        &mut self,
        target: Target<B>,
        lights: Option<LightSetup>,
    ) -> Recorder<'_, D, B> {
        let tris = self.spare.pop().unwrap_or_default();
        Recorder {
            binned: self,
            draw: TriangleDraw {
                target,
                lights,
                tris,
                _depth: std::marker::PhantomData,
            },
        }
    }
}

/// Rasterizes one tile's bin: each run of entries of one command in one call.
fn raster_tile(cmds: &[Arc<dyn Command>], bin: &[Entry], rows: &mut Rows<'_>) {
    let mut rest = bin;
    while let Some(first) = rest.first() {
        let n = rest
            .iter()
            .position(|e| e.cmd != first.cmd)
            .unwrap_or(rest.len());
        if let Some(cmd) = cmds.get(first.cmd as usize) {
            cmd.raster(rows, &rest[..n]);
        }
        rest = &rest[n..];
    }
}

/// Records one draw's set-up triangles into a [`Binned`] ([`Binned::record`]); the
/// draw becomes a command when the recorder is finished or dropped.
pub struct Recorder<'a, D: DepthTest + 'static, B: Blend + Send + Sync + 'static> {
    binned: &'a mut Binned,
    draw: TriangleDraw<D, B>,
}

impl<D: DepthTest + 'static, B: Blend + Send + Sync + 'static> Recorder<'_, D, B> {
    /// Records a triangle (drawn after everything recorded before it).
    pub fn push(&mut self, tri: SetupTriangle) {
        let cmd = self.binned.cmds.len() as u32;
        let prim = self.draw.tris.len() as u32;
        self.binned.bin(cmd, prim, tri.cov.y0, tri.cov.y1);
        let c = &tri.cov;
        self.binned.add_work(c.x1 - c.x0 + 1, c.y1 - c.y0 + 1);
        self.draw.tris.push(tri);
        self.binned.bytes += std::mem::size_of::<SetupTriangle>();
        if self.binned.bytes >= BIN_MEMORY_LIMIT {
            self.end_command();
            self.binned.flush();
            // Go on in a buffer the flush freed.
            self.draw.tris = self.binned.spare.pop().unwrap_or_default();
        }
    }

    /// Makes the triangles recorded so far a command.
    fn end_command(&mut self) {
        if self.draw.tris.is_empty() {
            return;
        }
        let draw = TriangleDraw::<D, B> {
            target: self.draw.target,
            lights: self.draw.lights.clone(),
            tris: std::mem::take(&mut self.draw.tris),
            _depth: std::marker::PhantomData,
        };
        self.binned.cmds.push(Arc::new(draw));
    }
}

impl<D: DepthTest + 'static, B: Blend + Send + Sync + 'static> Drop for Recorder<'_, D, B> {
    fn drop(&mut self) {
        self.end_command();
        // A draw that recorded nothing gives its buffer back.
        let tris = std::mem::take(&mut self.draw.tris);
        if tris.capacity() > 0 && self.binned.spare.len() < SPARE_BUFFERS {
            self.binned.spare.push(tris);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::fragment::{NoDepth, Replace};
    use crate::pipeline::setup::{coverage, fixed_area, snap};

    fn triangle(x: f32, y: f32, size: f32) -> SetupTriangle {
        let p = [(x, y), (x + size, y), (x, y + size)].map(|(x, y)| (snap(x), snap(y)));
        let area = fixed_area(&p);
        let cov = coverage(p, area, [0, 0, 64, 64], 63).expect("covers pixels");
        SetupTriangle {
            cov,
            z: Plane::constant(0.5),
            shaded: Shaded::Flat(Flat::new([1.0, 0.0, 0.0, 1.0])),
        }
    }

    fn target() -> Target<Replace> {
        Target {
            blend: Replace,
            color_mask: !0,
            depth_write: false,
            polygon_stipple: None,
        }
    }

    #[test]
    fn recorded_memory_stays_under_the_limit_within_one_draw() {
        let mut b = Binned::new(64, 64);
        let mut most = 0;
        let mut flushes = 0;
        {
            let mut r = b.record::<NoDepth, Replace>(target(), None);
            for i in 0..200_000 {
                let before = r.binned.bytes;
                r.push(triangle((i % 60) as f32, (i % 50) as f32, 3.0));
                most = most.max(r.binned.bytes);
                flushes += usize::from(r.binned.bytes < before);
            }
        }
        assert!(most < BIN_MEMORY_LIMIT + 4096, "{most} bytes recorded");
        assert!(flushes >= 2, "{flushes} flushes");
        assert!(b.pending());
        let red = b
            .framebuffer()
            .color
            .chunks(4)
            .filter(|p| p[0] == 255)
            .count();
        assert!(red > 500 && !b.pending(), "{red} red pixels");
    }

    #[test]
    fn reads_see_every_recorded_draw_and_clear() {
        let mut b = Binned::new(64, 64);
        b.clear([0, 0, 64, 64], Some((0xff00_ff00, !0)), Some(7));
        assert!(b.pending());
        drop(b.record::<NoDepth, Replace>(target(), None));
        {
            let mut r = b.record::<NoDepth, Replace>(target(), None);
            r.push(triangle(10.0, 10.0, 20.0));
        }
        let fb = b.framebuffer();
        assert_eq!(fb.color[..4], [0, 0xff, 0, 0xff]);
        assert_eq!(fb.depth[0], 7);
        let i = (12 * 64 + 12) * 4;
        assert_eq!(fb.color[i..i + 4], [255, 0, 0, 255]);
        assert!(!b.pending());
        // A clear of a scissor box recorded after the triangle covers it there only.
        b.clear([0, 0, 16, 16], Some((0, !0)), None);
        let fb = b.pixels();
        assert_eq!(fb.color[i..i + 4], [0, 0, 0, 0]);
        let j = (20 * 64 + 12) * 4;
        assert_eq!(fb.color[j..j + 4], [255, 0, 0, 255]);
    }
}
