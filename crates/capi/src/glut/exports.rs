//! The GLUT functions minigl's headless GLUT models, with freeglut's C names. Every other
//! function of `freeglut_std.h` is exported by `unmodelled.rs` and reports itself.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::{window_mut, with, Callback0, Callback1, Callback2, Glut};
use crate::context;
use crate::guard::guard;
use std::ffi::{c_char, c_int, c_uint};

fn note(call: &str) {
    crate::trace::comment(call);
}

/// Sets a callback of the current window.
fn set_window<F: FnOnce(&mut super::Window)>(f: F) {
    with(|g: &mut Glut| {
        let id = g.current;
        if let Some(w) = window_mut(g, id) {
            f(w);
        }
    })
}

/// `glutInit(&argc, argv)`: nothing to connect to; the arguments are left as they are.
#[no_mangle]
pub extern "C" fn glutInit(_argc: *mut c_int, _argv: *mut *mut c_char) {
    note("glutInit");
}

/// `glutInitDisplayMode(mode)`.
#[no_mangle]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    note(&format!("glutInitDisplayMode {mode:#x}"));
    with(|g| g.mode = mode);
}

/// `glutInitWindowSize(width, height)`: sizes below 1 keep the default, as in freeglut.
#[no_mangle]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    note(&format!("glutInitWindowSize {width} {height}"));
    if width > 0 && height > 0 {
        with(|g| g.init_size = Some((width, height)));
    }
}

/// `glutInitWindowPosition(x, y)`.
#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    with(|g| g.init_position = (x, y));
}

/// `glutCreateWindow(title)`: a window of the init settings, made current.
#[no_mangle]
pub extern "C" fn glutCreateWindow(_title: *const c_char) -> c_int {
    guard("glutCreateWindow", 0, || {
        let id = super::create_window();
        note(&format!("glutCreateWindow -> {id}"));
        id
    })
}

/// `glutDestroyWindow(window)`.
#[no_mangle]
pub extern "C" fn glutDestroyWindow(window: c_int) {
    guard("glutDestroyWindow", (), || {
        let handle = with(|g| {
            let i = g.windows.iter().position(|w| w.id == window)?;
            let w = g.windows.remove(i);
            if g.current == window {
                g.current = 0;
            }
            Some(w.handle)
        });
        if let Some(h) = handle {
            context::destroy(h);
        }
    })
}

/// `glutSetWindow(window)`.
#[no_mangle]
pub extern "C" fn glutSetWindow(window: c_int) {
    guard("glutSetWindow", (), || super::make_current(window))
}

/// `glutGetWindow()`: the current window, 0 without one.
#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    with(|g| g.current)
}

/// `glutDisplayFunc(f)`.
#[no_mangle]
pub extern "C" fn glutDisplayFunc(f: Callback0) {
    set_window(|w| w.display = f);
}

/// `glutReshapeFunc(f)`.
#[no_mangle]
pub extern "C" fn glutReshapeFunc(f: Callback2) {
    set_window(|w| w.reshape = f);
}

/// `glutVisibilityFunc(f)`: called once with `GLUT_VISIBLE` before the first display.
#[no_mangle]
pub extern "C" fn glutVisibilityFunc(f: Callback1) {
    set_window(|w| w.visibility = f);
}

/// `glutWindowStatusFunc(f)`: called once with `GLUT_FULLY_RETAINED`.
#[no_mangle]
pub extern "C" fn glutWindowStatusFunc(f: Callback1) {
    set_window(|w| w.status = f);
}

/// `glutIdleFunc(f)`: runs once per frame slot.
#[no_mangle]
pub extern "C" fn glutIdleFunc(f: Callback0) {
    with(|g| g.idle = f);
}

/// `glutTimerFunc(ms, f, value)`: fires in the first frame slot at or after `ms` ms of
/// virtual time from now.
#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<extern "C" fn(c_int)>, value: c_int) {
    if let Some(f) = f {
        with(|g| {
            let due = g.now_ms + f64::from(ms);
            g.timers.push((due, f, value));
        });
    }
}

/// `glutPostRedisplay()`: the current window is displayed in the next frame slot.
#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    set_window(|w| w.redisplay = true);
}

/// `glutPostWindowRedisplay(window)`.
#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(window: c_int) {
    with(|g| window_mut(g, window).map(|w| w.redisplay = true));
}

/// `glutSwapBuffers()`: the frame of a double-buffered window (a single-buffered one's
/// is taken when its display callback returns; here GL is flushed, as freeglut does).
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guard("glutSwapBuffers", (), || {
        note("glutSwapBuffers");
        let double = with(|g| {
            let id = g.current;
            window_mut(g, id).map(|w| w.mode & super::GLUT_DOUBLE != 0)
        });
        match double {
            Some(true) => super::write_frame(),
            Some(false) => {
                context::with_current(context::present);
            }
            None => {}
        }
    })
}

/// `glutMainLoop()`: see the module docs of `glut`.
#[no_mangle]
pub extern "C" fn glutMainLoop() {
    note("glutMainLoop");
    guard("glutMainLoop", (), super::main_loop);
}

/// `glutLeaveMainLoop()` (freeglut): the loop ends after the current callback; the
/// program exits 0 unless `glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, …)` asked for the
/// loop to return.
#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    with(|g| g.leave = true);
}

/// `GLUT_ACTION_ON_WINDOW_CLOSE`.
const GLUT_ACTION_ON_WINDOW_CLOSE: c_int = 0x1F9;

/// `glutSetOption(what, value)` (freeglut): `GLUT_ACTION_ON_WINDOW_CLOSE` is kept; other
/// options change nothing headless.
#[no_mangle]
pub extern "C" fn glutSetOption(what: c_int, value: c_int) {
    if what == GLUT_ACTION_ON_WINDOW_CLOSE {
        with(|g| g.action_on_close = value);
    }
}

/// `glutReshapeWindow(width, height)`: a new size (reshape is called in the next slot).
#[no_mangle]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    guard("glutReshapeWindow", (), || {
        if width < 1 || height < 1 || width > 16384 || height > 16384 {
            return;
        }
        set_window(|w| {
            w.size = (width, height);
            w.redisplay = true;
        });
        context::with_current(|cc| {
            let _ = cc.bind_size(width as u32, height as u32);
        });
    })
}

/// `glutPositionWindow(x, y)`.
#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    set_window(|w| w.position = (x, y));
}

/// Accepted; a headless window has no title, icon, cursor or stacking order.
#[no_mangle]
pub extern "C" fn glutSetWindowTitle(_title: *const c_char) {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutShowWindow() {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutHideWindow() {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutIconifyWindow() {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutPushWindow() {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutPopWindow() {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutFullScreen() {}
/// Accepted (headless).
#[no_mangle]
pub extern "C" fn glutSetCursor(_cursor: c_int) {}

/// Accepted; no key events arrive.
#[no_mangle]
pub extern "C" fn glutKeyboardFunc(_f: Option<extern "C" fn(u8, c_int, c_int)>) {}
/// Accepted; no key events arrive.
#[no_mangle]
pub extern "C" fn glutKeyboardUpFunc(_f: Option<extern "C" fn(u8, c_int, c_int)>) {}
/// Accepted; no key events arrive.
#[no_mangle]
pub extern "C" fn glutSpecialFunc(_f: Option<extern "C" fn(c_int, c_int, c_int)>) {}
/// Accepted; no key events arrive.
#[no_mangle]
pub extern "C" fn glutSpecialUpFunc(_f: Option<extern "C" fn(c_int, c_int, c_int)>) {}
/// Accepted; no mouse events arrive.
#[no_mangle]
pub extern "C" fn glutMouseFunc(_f: Option<extern "C" fn(c_int, c_int, c_int, c_int)>) {}
/// Accepted; no mouse events arrive.
#[no_mangle]
pub extern "C" fn glutMotionFunc(_f: Callback2) {}
/// Accepted; no mouse events arrive.
#[no_mangle]
pub extern "C" fn glutPassiveMotionFunc(_f: Callback2) {}
/// Accepted; no pointer enters or leaves.
#[no_mangle]
pub extern "C" fn glutEntryFunc(_f: Callback1) {}

/// `GLUT_ELAPSED_TIME`.
const GLUT_ELAPSED_TIME: c_int = 0x2BC;

/// `glutGet(what)`: window size, position and buffers, the init settings, the screen,
/// and virtual elapsed time; -1 (and a report) for what headless GLUT does not know.
#[no_mangle]
pub extern "C" fn glutGet(what: c_int) -> c_int {
    guard("glutGet", -1, || {
        let v = with(|g| {
            let id = g.current;
            let (w, mode) = match g.windows.iter().find(|w| w.id == id) {
                Some(w) => ((w.size, w.position), w.mode),
                None => (((0, 0), (0, 0)), 0),
            };
            let bit = |b: u32, on: c_int| if mode & b != 0 { on } else { 0 };
            let init = g.init_size.unwrap_or(super::DEFAULT_WINDOW_SIZE);
            Some(match what {
                0x64 => w.1 .0,
                0x65 => w.1 .1,
                0x66 => w.0 .0,
                0x67 => w.0 .1,
                0x68 => 32,
                0x69 => bit(super::GLUT_STENCIL, 8),
                0x6A => bit(super::GLUT_DEPTH, 24),
                0x6B..=0x6D => 8,
                0x6E => bit(super::GLUT_ALPHA, 8),
                0x6F..=0x72 => bit(super::GLUT_ACCUM, 16),
                0x73 => bit(super::GLUT_DOUBLE, 1),
                0x74 => 1,
                0x75..=0x79 => 0,
                0xC8 => super::SCREEN_SIZE.0,
                0xC9 => super::SCREEN_SIZE.1,
                0x190 => 1,
                0x1F4 => g.init_position.0,
                0x1F5 => g.init_position.1,
                0x1F6 => init.0,
                0x1F7 => init.1,
                0x1F8 => g.mode as c_int,
                GLUT_ELAPSED_TIME => g.now_ms as c_int,
                0x7C => 1,
                _ => return None,
            })
        });
        v.unwrap_or_else(|| {
            crate::unmodelled::report(&format!("glutGet({what:#x})"));
            -1
        })
    })
}
