//! A headless GLUT: windows are minigl contexts, frames are PNG files, time is virtual.
//!
//! `glutMainLoop` runs frame slots. In each slot it calls, for every window, the reshape
//! callback with the window size when the size is new (the default sets the viewport),
//! the visibility and window-status callbacks once (visible, fully retained), and the
//! display callback when a redisplay is posted (every window starts with one). A frame
//! is written as a PNG after each `glutSwapBuffers` of a double-buffered window, and
//! when the display callback of a single-buffered window returns. Then timers that are
//! due fire, the idle callback runs, and virtual time advances by `1000 / MINIGLUT_FPS`
//! ms. The program exits with status 0 after `MINIGLUT_FRAMES` frames, or when nothing
//! is left that could draw another frame (no redisplay posted, no idle callback, no
//! timer pending).
//!
//! | variable | default | meaning |
//! |---|---|---|
//! | `MINIGLUT_FRAMES` | 1 | frames to write before exiting |
//! | `MINIGLUT_OUTPUT` | `frame-%04d.png` | file pattern (printf `%d`, `%0Nd`), numbered from 1 |
//! | `MINIGLUT_FPS` | 60 | frame slots per virtual second (`GLUT_ELAPSED_TIME`, timers) |
//!
//! Input callbacks are accepted and never called (no events arrive).

pub mod exports;
pub mod fonts;

use crate::context::{self, CContext, Visual};
use std::cell::RefCell;

/// Frames written before exiting, by default.
pub const DEFAULT_FRAMES: u64 = 1;
/// Output file pattern, by default.
pub const DEFAULT_OUTPUT: &str = "frame-%04d.png";
/// Frame slots per virtual second, by default.
pub const DEFAULT_FPS: f64 = 60.0;
/// Window size before `glutInitWindowSize` (freeglut's default).
pub const DEFAULT_WINDOW_SIZE: (i32, i32) = (300, 300);
/// Frame slots run without a frame written before the loop gives up (an idle callback
/// that never posts a redisplay would otherwise run forever).
pub const MAX_IDLE_SLOTS: u64 = 100_000;
/// The screen size `glutGet(GLUT_SCREEN_WIDTH/HEIGHT)` reports.
pub const SCREEN_SIZE: (i32, i32) = (1920, 1080);

/// `GLUT_DOUBLE`.
pub const GLUT_DOUBLE: u32 = 0x2;
/// `GLUT_ALPHA`.
pub const GLUT_ALPHA: u32 = 0x8;
/// `GLUT_DEPTH`.
pub const GLUT_DEPTH: u32 = 0x10;
/// `GLUT_STENCIL`.
pub const GLUT_STENCIL: u32 = 0x20;
/// `GLUT_ACCUM`.
pub const GLUT_ACCUM: u32 = 0x4;

/// A C callback with no arguments.
pub type Callback0 = Option<extern "C" fn()>;
/// A C callback with one int.
pub type Callback1 = Option<extern "C" fn(i32)>;
/// A C callback with two ints.
pub type Callback2 = Option<extern "C" fn(i32, i32)>;

/// One window.
#[derive(Debug)]
pub struct Window {
    /// GLUT's window number (from 1).
    pub id: i32,
    /// Its context in the registry.
    pub handle: usize,
    /// Size in pixels.
    pub size: (i32, i32),
    /// Position (as asked; there is no screen).
    pub position: (i32, i32),
    /// The display mode it was created with.
    pub mode: u32,
    /// The size the reshape callback last saw.
    pub reshaped: Option<(i32, i32)>,
    /// Visibility/status callbacks were called.
    pub shown: bool,
    /// A redisplay is posted.
    pub redisplay: bool,
    /// `glutDisplayFunc`.
    pub display: Callback0,
    /// `glutReshapeFunc`.
    pub reshape: Callback2,
    /// `glutVisibilityFunc`.
    pub visibility: Callback1,
    /// `glutWindowStatusFunc`.
    pub status: Callback1,
}

/// GLUT's process state (GLUT is single-threaded: the state is the calling thread's).
#[derive(Debug, Default)]
pub struct Glut {
    /// `glutInitDisplayMode`.
    pub mode: u32,
    /// `glutInitWindowSize`.
    pub init_size: Option<(i32, i32)>,
    /// `glutInitWindowPosition`.
    pub init_position: (i32, i32),
    /// Live windows.
    pub windows: Vec<Window>,
    /// The last window number given.
    pub last_id: i32,
    /// The current window.
    pub current: i32,
    /// `glutIdleFunc`.
    pub idle: Callback0,
    /// Pending timers: (due time in ms, callback, value), in the order set.
    pub timers: Vec<(f64, extern "C" fn(i32), i32)>,
    /// Virtual time in ms.
    pub now_ms: f64,
    /// Frames written.
    pub frames: u64,
    /// `glutLeaveMainLoop` was called.
    pub leave: bool,
    /// `GLUT_ACTION_ON_WINDOW_CLOSE` (0: exit when the loop ends).
    pub action_on_close: i32,
}

thread_local! {
    static GLUT: RefCell<Glut> = RefCell::new(Glut::default());
}

/// Runs `f` on the GLUT state. Never call C callbacks inside `f`.
pub fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    GLUT.with(|g| f(&mut g.borrow_mut()))
}

fn env_number(var: &str) -> Option<f64> {
    let v = std::env::var(var).ok()?;
    match v.trim().parse::<f64>() {
        Ok(n) if n > 0.0 && n.is_finite() => Some(n),
        _ => {
            crate::warn!("minigl: {var}={v:?} is not a positive number; using the default");
            None
        }
    }
}

/// `MINIGLUT_FRAMES`.
pub fn frames_wanted() -> u64 {
    env_number("MINIGLUT_FRAMES").map_or(DEFAULT_FRAMES, |n| n as u64)
}

/// `MINIGLUT_FPS`.
pub fn fps() -> f64 {
    env_number("MINIGLUT_FPS").unwrap_or(DEFAULT_FPS)
}

/// The file name of frame `n` for `pattern`: the first `%d` or `%0Nd` is the number
/// (`%%` is a percent sign); a pattern without one gets `-N` before its extension.
pub fn frame_path(pattern: &str, n: u64) -> String {
    let mut out = String::new();
    let mut chars = pattern.chars().peekable();
    let mut used = false;
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        if chars.peek() == Some(&'%') {
            chars.next();
            out.push('%');
            continue;
        }
        let mut width = String::new();
        while let Some(d) = chars.peek().filter(|d| d.is_ascii_digit()) {
            width.push(*d);
            chars.next();
        }
        if chars.peek() == Some(&'d') && !used {
            chars.next();
            let w: usize = width.parse().unwrap_or(0);
            out.push_str(&format!("{n:0w$}"));
            used = true;
        } else {
            out.push('%');
            out.push_str(&width);
        }
    }
    if !used {
        match out.rfind('.') {
            Some(dot) => out.insert_str(dot, &format!("-{n}")),
            None => out.push_str(&format!("-{n}")),
        }
    }
    out
}

/// The visual of a window of display `mode`.
pub fn visual(mode: u32) -> Visual {
    Visual {
        format: crate::buffer::OSMESA_RGBA,
        depth_bits: if mode & GLUT_DEPTH != 0 { 24 } else { 0 },
        stencil_bits: if mode & GLUT_STENCIL != 0 { 8 } else { 0 },
        accum_bits: if mode & GLUT_ACCUM != 0 { 16 } else { 0 },
    }
}

/// Creates a window of the current init settings; returns its number.
pub fn create_window() -> i32 {
    let (mode, size, position) = with(|g| {
        (
            g.mode,
            g.init_size.unwrap_or(DEFAULT_WINDOW_SIZE),
            g.init_position,
        )
    });
    let mut cc = CContext::new(visual(mode));
    let (w, h) = (size.0.clamp(1, 16384) as u32, size.1.clamp(1, 16384) as u32);
    if cc.bind_size(w, h).is_err() {
        return 0;
    }
    let handle = context::create(cc);
    let id = with(|g| {
        g.last_id += 1;
        let id = g.last_id;
        g.windows.push(Window {
            id,
            handle,
            size: (w as i32, h as i32),
            position,
            mode,
            reshaped: None,
            shown: false,
            redisplay: true,
            display: None,
            reshape: None,
            visibility: None,
            status: None,
        });
        g.current = id;
        id
    });
    make_current(id);
    id
}

/// Makes window `id`'s context current (nothing for an unknown window).
pub fn make_current(id: i32) {
    let handle = with(|g| {
        let w = g.windows.iter().find(|w| w.id == id)?;
        g.current = id;
        Some(w.handle)
    });
    if let Some(h) = handle {
        if let Some(shared) = context::lookup(h) {
            context::set_current(h, shared);
        }
    }
}

/// Writes the current window's frame as a PNG and counts it.
pub fn write_frame() {
    let n = with(|g| {
        g.frames += 1;
        g.frames
    });
    let alpha = with(|g| {
        let id = g.current;
        g.windows
            .iter()
            .find(|w| w.id == id)
            .map(|w| w.mode & GLUT_ALPHA != 0)
    });
    let pattern = std::env::var("MINIGLUT_OUTPUT").unwrap_or_else(|_| DEFAULT_OUTPUT.into());
    let path = frame_path(&pattern, n);
    crate::trace::comment(&format!("frame {n}: {path}"));
    crate::trace::flush();
    let saved = context::with_current(|cc| {
        context::present(cc);
        let ctx = cc.context_mut()?;
        let img = image::DynamicImage::ImageRgba8(ctx.to_image());
        let r = if alpha == Some(true) {
            img.save_with_format(&path, image::ImageFormat::Png)
        } else {
            img.to_rgb8()
                .save_with_format(&path, image::ImageFormat::Png)
        };
        Some(r)
    })
    .flatten();
    match saved {
        Some(Ok(())) => {}
        Some(Err(e)) => crate::warn!("minigl: cannot write frame {path}: {e}"),
        None => crate::warn!("minigl: glutSwapBuffers without a window"),
    }
}

/// Ends the program after the frames asked for.
fn exit_if_done() {
    if with(|g| g.frames) >= frames_wanted() {
        finish_loop();
    }
}

fn finish_loop() -> ! {
    crate::trace::flush();
    std::process::exit(0);
}

/// `glutMainLoop`: see the module docs.
pub fn main_loop() {
    let period = 1000.0 / fps();
    let mut idle_slots = 0u64;
    loop {
        let frames_before = with(|g| g.frames);
        let ids: Vec<i32> = with(|g| g.windows.iter().map(|w| w.id).collect());
        for id in ids {
            run_window(id);
            exit_if_done();
            if with(|g| g.leave) {
                return leave_loop();
            }
        }
        // Timers due in this slot, in the order they were set.
        let now = with(|g| g.now_ms);
        let due: Vec<(extern "C" fn(i32), i32)> = with(|g| {
            let (due, pending): (Vec<_>, Vec<_>) = g.timers.drain(..).partition(|t| t.0 <= now);
            g.timers = pending;
            due.into_iter().map(|(_, f, v)| (f, v)).collect()
        });
        for (f, v) in due {
            f(v);
            exit_if_done();
        }
        if let Some(idle) = with(|g| g.idle) {
            idle();
            exit_if_done();
        }
        if with(|g| g.leave) {
            return leave_loop();
        }
        with(|g| g.now_ms += period);
        let (redisplay, idle, timers) = with(|g| {
            (
                g.windows
                    .iter()
                    .any(|w| w.redisplay || w.reshaped != Some(w.size)),
                g.idle.is_some(),
                !g.timers.is_empty(),
            )
        });
        if !redisplay && !idle && !timers {
            finish_loop();
        }
        idle_slots = if with(|g| g.frames) == frames_before {
            idle_slots + 1
        } else {
            0
        };
        if idle_slots >= MAX_IDLE_SLOTS {
            crate::warn!("minigl: {MAX_IDLE_SLOTS} frame slots without a frame; exiting");
            finish_loop();
        }
    }
}

fn leave_loop() {
    with(|g| g.leave = false);
    if with(|g| g.action_on_close) == 0 {
        finish_loop();
    }
}

/// One window's part of a frame slot: reshape, visibility, display.
fn run_window(id: i32) {
    let Some((size, reshaped, shown, reshape, vis, status)) = with(|g| {
        g.windows.iter().find(|w| w.id == id).map(|w| {
            (
                w.size,
                w.reshaped,
                w.shown,
                w.reshape,
                w.visibility,
                w.status,
            )
        })
    }) else {
        return;
    };
    make_current(id);
    if reshaped != Some(size) {
        with(|g| window_mut(g, id).map(|w| w.reshaped = Some(size)));
        match reshape {
            Some(f) => f(size.0, size.1),
            None => {
                context::with_gl(|gl| gl.viewport(0, 0, size.0, size.1));
            }
        }
    }
    if !shown {
        with(|g| window_mut(g, id).map(|w| w.shown = true));
        if let Some(f) = vis {
            f(1);
        }
        if let Some(f) = status {
            f(1);
        }
    }
    let display = with(|g| {
        let w = window_mut(g, id)?;
        if !w.redisplay {
            return None;
        }
        w.redisplay = false;
        Some((w.display, w.mode & GLUT_DOUBLE != 0))
    });
    if let Some((display, double)) = display {
        make_current(id);
        match display {
            Some(f) => f(),
            None => crate::warn!("minigl: window {id} has no display callback (glutDisplayFunc)"),
        }
        if !double {
            make_current(id);
            write_frame();
        }
    }
}

/// The window `id` of `g`.
pub fn window_mut(g: &mut Glut, id: i32) -> Option<&mut Window> {
    g.windows.iter_mut().find(|w| w.id == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_paths_follow_printf_numbers() {
        assert_eq!(frame_path("frame-%04d.png", 1), "frame-0001.png");
        assert_eq!(frame_path("out/%d.png", 12), "out/12.png");
        assert_eq!(frame_path("shot.png", 3), "shot-3.png");
        assert_eq!(frame_path("100%%-%02d.png", 7), "100%-07.png");
    }
}
