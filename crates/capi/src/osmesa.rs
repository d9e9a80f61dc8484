//! The OSMesa API (`GL/osmesa.h`) over minigl, behaving as Mesa 22.3.6's OSMesa does
//! where it was measured (see `buffer.rs` for the formats):
//! - `OSMesaMakeCurrent(NULL, NULL, …)` releases the current context and succeeds; a
//!   null buffer, a width or height below 1, an unknown context or a format/type pair
//!   Mesa does not render fails and leaves the current context as it was;
//! - the first `OSMesaMakeCurrent` of a context sets the viewport and scissor box to the
//!   buffer; a later one with another size keeps them (and starts from a cleared
//!   framebuffer, as Mesa's new buffer does);
//! - the user's buffer is written at `glFlush`/`glFinish` (where Mesa writes it) and at
//!   `OSMesaGetColorBuffer`/`OSMesaGetDepthBuffer`; in between it is left alone;
//! - `OSMesaGetIntegerv`/`OSMesaPixelStore` with an unknown name print a message and
//!   change nothing.
//!
//! Where minigl differs: a buffer wider or taller than 16384 (`OSMESA_MAX_WIDTH`) is
//! refused (Mesa accepts it); a core-profile context is refused (minigl models the
//! compatibility profile's fixed function only); the depth buffer always holds 24-bit
//! values (4 bytes each), also for a 16-bit request; `OSMesaGetProcAddress` of a name no
//! library function has is NULL (Mesa hands out a no-op for any `gl…` name).
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::buffer::{creatable_format, Layout, UserBuffer, OSMESA_RGBA};
use crate::context::{self, lock, CContext, Visual};
use crate::guard::guard;
use minigl::framebuffer::MAX_VIEWPORT_DIM;
use std::ffi::{c_char, c_void, CStr};

/// `OSMESA_ROW_LENGTH`.
pub const OSMESA_ROW_LENGTH: i32 = 0x10;
/// `OSMESA_Y_UP`.
pub const OSMESA_Y_UP: i32 = 0x11;
/// `OSMESA_WIDTH`.
pub const OSMESA_WIDTH: i32 = 0x20;
/// `OSMESA_HEIGHT`.
pub const OSMESA_HEIGHT: i32 = 0x21;
/// `OSMESA_FORMAT` (also an attribute of `OSMesaCreateContextAttribs`).
pub const OSMESA_FORMAT: i32 = 0x22;
/// `OSMESA_TYPE`.
pub const OSMESA_TYPE: i32 = 0x23;
/// `OSMESA_MAX_WIDTH`.
pub const OSMESA_MAX_WIDTH: i32 = 0x24;
/// `OSMESA_MAX_HEIGHT`.
pub const OSMESA_MAX_HEIGHT: i32 = 0x25;
/// `OSMESA_DEPTH_BITS`.
pub const OSMESA_DEPTH_BITS: i32 = 0x30;
/// `OSMESA_STENCIL_BITS`.
pub const OSMESA_STENCIL_BITS: i32 = 0x31;
/// `OSMESA_ACCUM_BITS`.
pub const OSMESA_ACCUM_BITS: i32 = 0x32;
/// `OSMESA_PROFILE`.
pub const OSMESA_PROFILE: i32 = 0x33;
/// `OSMESA_CORE_PROFILE`.
pub const OSMESA_CORE_PROFILE: i32 = 0x34;
/// `OSMESA_COMPAT_PROFILE`.
pub const OSMESA_COMPAT_PROFILE: i32 = 0x35;
/// `OSMESA_CONTEXT_MAJOR_VERSION`.
pub const OSMESA_CONTEXT_MAJOR_VERSION: i32 = 0x36;
/// `OSMESA_CONTEXT_MINOR_VERSION`.
pub const OSMESA_CONTEXT_MINOR_VERSION: i32 = 0x37;

/// Depth, stencil and accumulation bits of `OSMesaCreateContext` (Mesa's defaults).
const DEFAULT_BITS: (i32, i32, i32) = (24, 8, 0);
/// Highest compatibility-profile version Mesa 22.3's llvmpipe creates (4.5).
const MAX_COMPAT_VERSION: (i32, i32) = (4, 5);

/// An `OSMesaContext` as C sees it.
pub type OSMesaContext = *mut c_void;

fn handle(ctx: OSMesaContext) -> usize {
    ctx as usize
}

/// A visual from `OSMesaCreateContextAttribs`' list, or `None` where Mesa returns NULL.
fn parse_attribs(attribs: &[i32]) -> Option<Visual> {
    let mut v = Visual {
        format: OSMESA_RGBA,
        depth_bits: 0,
        stencil_bits: 0,
        accum_bits: 0,
    };
    let (mut profile, mut major, mut minor) = (OSMESA_COMPAT_PROFILE, 1, 0);
    for pair in attribs.chunks(2) {
        let (name, value) = (pair[0], pair.get(1).copied().unwrap_or(0));
        match name {
            OSMESA_FORMAT => v.format = value as u32,
            OSMESA_DEPTH_BITS => v.depth_bits = value,
            OSMESA_STENCIL_BITS => v.stencil_bits = value,
            OSMESA_ACCUM_BITS => v.accum_bits = value,
            OSMESA_PROFILE => profile = value,
            OSMESA_CONTEXT_MAJOR_VERSION => major = value,
            OSMESA_CONTEXT_MINOR_VERSION => minor = value,
            _ => {
                crate::warn!("minigl: OSMesaCreateContextAttribs: bad attribute {name:#x}");
                return None;
            }
        }
    }
    if !creatable_format(v.format) {
        return None;
    }
    match profile {
        OSMESA_COMPAT_PROFILE if (major, minor) <= MAX_COMPAT_VERSION => Some(v),
        OSMESA_CORE_PROFILE => {
            crate::warn!(
                "minigl: OSMesaCreateContextAttribs: core profiles are outside the modelled subset"
            );
            None
        }
        _ => None,
    }
}

fn create(visual: Option<Visual>) -> OSMesaContext {
    match visual {
        Some(v) => context::create(CContext::new(v)) as OSMesaContext,
        None => std::ptr::null_mut(),
    }
}

/// `OSMesaCreateContext(format, sharelist)`: 24 depth, 8 stencil, no accumulation bits.
#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: u32, _sharelist: OSMesaContext) -> OSMesaContext {
    let (d, s, a) = DEFAULT_BITS;
    OSMesaCreateContextExt(format, d, s, a, _sharelist)
}

/// `OSMesaCreateContextExt(format, depthBits, stencilBits, accumBits, sharelist)`.
#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: u32,
    depth_bits: i32,
    stencil_bits: i32,
    accum_bits: i32,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    guard("OSMesaCreateContextExt", std::ptr::null_mut(), || {
        let attribs = [
            OSMESA_FORMAT,
            format as i32,
            OSMESA_DEPTH_BITS,
            depth_bits,
            OSMESA_STENCIL_BITS,
            stencil_bits,
            OSMESA_ACCUM_BITS,
            accum_bits,
        ];
        create(parse_attribs(&attribs))
    })
}

/// Most attribute pairs read from a list before giving up on its terminating 0.
const MAX_ATTRIBS: usize = 1024;

/// `OSMesaCreateContextAttribs(attribList, sharelist)`: pairs ending with 0.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribs: *const i32,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    guard("OSMesaCreateContextAttribs", std::ptr::null_mut(), || {
        let mut list = Vec::new();
        if !attribs.is_null() {
            for i in 0..MAX_ATTRIBS * 2 {
                // SAFETY: the caller's list is readable up to its terminating 0, which
                // stops the loop; pairs are read one value at a time.
                let v = unsafe { attribs.add(i).read_unaligned() };
                if v == 0 && i % 2 == 0 {
                    break;
                }
                list.push(v);
            }
        }
        create(parse_attribs(&list))
    })
}

/// `OSMesaDestroyContext(ctx)`: an unknown context is ignored.
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard("OSMesaDestroyContext", (), || {
        context::destroy(handle(ctx));
    })
}

/// `OSMesaMakeCurrent(ctx, buffer, type, width, height)`.
#[no_mangle]
pub extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: u32,
    width: i32,
    height: i32,
) -> u8 {
    guard("OSMesaMakeCurrent", 0, || {
        if ctx.is_null() && buffer.is_null() {
            context::release_current();
            return 1;
        }
        let Some(shared) = context::lookup(handle(ctx)) else {
            return 0;
        };
        if buffer.is_null() || width < 1 || height < 1 {
            return 0;
        }
        if width as u32 > MAX_VIEWPORT_DIM || height as u32 > MAX_VIEWPORT_DIM {
            crate::warn!("minigl: OSMesaMakeCurrent: {width}x{height} is larger than {MAX_VIEWPORT_DIM}x{MAX_VIEWPORT_DIM}");
            return 0;
        }
        {
            let mut cc = lock(&shared);
            let Some(layout) = Layout::of(cc.visual.format, ty) else {
                crate::warn!("minigl: OSMesaMakeCurrent: unsupported format/type");
                return 0;
            };
            if cc.bind_size(width as u32, height as u32).is_err() {
                return 0;
            }
            cc.buffer = Some(UserBuffer::new(
                buffer.cast(),
                layout,
                ty,
                width as u32,
                height as u32,
            ));
        }
        context::set_current(handle(ctx), shared);
        1
    })
}

/// `OSMesaGetCurrentContext()`: this thread's current context, or NULL.
#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    guard("OSMesaGetCurrentContext", std::ptr::null_mut(), || {
        context::current_handle().map_or(std::ptr::null_mut(), |h| h as OSMesaContext)
    })
}

/// `OSMesaPixelStore(pname, value)`: `OSMESA_ROW_LENGTH` or `OSMESA_Y_UP` of the current
/// context.
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: i32, value: i32) {
    guard("OSMesaPixelStore", (), || {
        context::with_current(|cc| match pname {
            OSMESA_ROW_LENGTH => cc.row_length = value,
            OSMESA_Y_UP => cc.y_up = value != 0,
            _ => crate::warn!("minigl: OSMesaPixelStore: invalid pname {pname:#x}"),
        });
    })
}

/// The value of `OSMesaGetIntegerv(pname)` for `cc`, `None` for an unknown name.
fn integer(cc: &CContext, pname: i32) -> Option<i32> {
    let buf = cc.buffer.as_ref();
    Some(match pname {
        OSMESA_WIDTH => buf.map_or(0, |b| b.width as i32),
        OSMESA_HEIGHT => buf.map_or(0, |b| b.height as i32),
        OSMESA_FORMAT => cc.visual.format as i32,
        OSMESA_TYPE => buf.map_or(0, |b| b.ty as i32),
        OSMESA_ROW_LENGTH => cc.row_length,
        OSMESA_Y_UP => i32::from(cc.y_up),
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_VIEWPORT_DIM as i32,
        _ => return None,
    })
}

/// `OSMesaGetIntegerv(pname, value)` on the current context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: i32, value: *mut i32) {
    guard("OSMesaGetIntegerv", (), || {
        context::with_current(|cc| match integer(cc, pname) {
            Some(v) if !value.is_null() => {
                // SAFETY: the caller passes room for one GLint (checked non-null).
                unsafe { value.write_unaligned(v) }
            }
            Some(_) => {}
            None => crate::warn!("minigl: OSMesaGetIntegerv: invalid pname {pname:#x}"),
        });
    })
}

/// Writes `v` through `p` unless it is null.
fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: the caller passes room for one value (checked non-null).
        unsafe { p.write_unaligned(v) }
    }
}

/// Writes a buffer query's answer (width, height, a third number, the address) through
/// the caller's pointers: true and the values, or false and zeros for `None`.
fn answer(
    found: Option<(i32, i32, i32, *mut c_void)>,
    ints: [*mut i32; 3],
    buffer: *mut *mut c_void,
) -> u8 {
    let (w, h, x, p) = found.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    for (out, v) in ints.into_iter().zip([w, h, x]) {
        put(out, v);
    }
    put(buffer, p);
    u8::from(found.is_some())
}

/// `OSMesaGetDepthBuffer(ctx, width, height, bytesPerValue, buffer)`: minigl's depth
/// buffer, 24-bit values in 4 bytes, bottom row first; false (and zeros) for a context
/// without one or never made current.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    ctx: OSMesaContext,
    width: *mut i32,
    height: *mut i32,
    bytes_per_value: *mut i32,
    buffer: *mut *mut c_void,
) -> u8 {
    guard("OSMesaGetDepthBuffer", 0, || {
        let found = context::lookup(handle(ctx)).and_then(|shared| {
            let mut cc = lock(&shared);
            context::present(&mut cc);
            let c = cc.context_mut().filter(|c| c.has_depth_buffer())?;
            let (w, h) = (c.width() as i32, c.height() as i32);
            Some((w, h, c.depth_buffer_mut().as_mut_ptr()))
        });
        answer(
            found.map(|(w, h, p)| (w, h, 4, p.cast())),
            [width, height, bytes_per_value],
            buffer,
        )
    })
}

/// `OSMesaGetColorBuffer(ctx, width, height, format, buffer)`: the user's buffer (made
/// up to date first), its size and format.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    ctx: OSMesaContext,
    width: *mut i32,
    height: *mut i32,
    format: *mut i32,
    buffer: *mut *mut c_void,
) -> u8 {
    guard("OSMesaGetColorBuffer", 0, || {
        let found = context::lookup(handle(ctx)).and_then(|shared| {
            let mut cc = lock(&shared);
            context::present(&mut cc);
            let fmt = cc.visual.format as i32;
            let b = cc.buffer.as_ref()?;
            Some((b.width as i32, b.height as i32, fmt, b.ptr()))
        });
        answer(
            found.map(|(w, h, f, p)| (w, h, f, p.cast())),
            [width, height, format],
            buffer,
        )
    })
}

/// `OSMesaColorClamp(enable)`: minigl's colours are always clamped to [0, 1] (they are
/// 8-bit), so this changes nothing.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: u8) {}

/// `OSMesaPostprocess(ctx, filter, value)`: Gallium's filters are outside the modelled
/// subset.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(_ctx: OSMesaContext, _filter: *const c_char, _value: u32) {
    crate::unmodelled::report("OSMesaPostprocess");
}

/// `OSMesaGetProcAddress(name)`: the address of any function this library exports
/// (GL, GLU, GLUT and OSMesa, modelled or reporting), NULL for other names.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> *const c_void {
    guard("OSMesaGetProcAddress", std::ptr::null(), || {
        if name.is_null() {
            return std::ptr::null();
        }
        // SAFETY: the caller passes a NUL-terminated string (checked non-null).
        let name = unsafe { CStr::from_ptr(name) };
        name.to_str()
            .ok()
            .and_then(crate::procs::address)
            .unwrap_or(std::ptr::null())
    })
}
