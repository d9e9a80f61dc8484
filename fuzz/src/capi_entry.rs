//! The fuzzed C boundary, shared by the fuzz target `capi` (`fuzz/fuzz_targets/capi.rs`)
//! and the bounded smoke test of the C library (`crates/capi/tests/fuzz_smoke.rs`).
//!
//! Arbitrary bytes become a sequence of calls into the C entry points, through their
//! Rust wrappers: OSMesa context creation with any format and bits, `OSMesaMakeCurrent`
//! with any type and size (valid and invalid, with a buffer as large as the call's
//! contract asks), pixel store, integer and buffer queries with null and valid pointers,
//! destruction of live, destroyed and made-up handles, `OSMesaGetProcAddress` of any
//! name, GL calls of every modelled function with arbitrary arguments (through
//! [`ThroughC`](minigl_c::through_c::ThroughC)), and GL calls with null pointers. No
//! call may panic (the entry points catch panics; any caught is a failure here) or
//! crash, and every context is destroyed at the end.

use minigl::glt::{self, Arg, Param, SIGNATURES};
use minigl_c::osmesa::*;
use minigl_c::through_c::ThroughC;
use std::ffi::c_void;

/// Largest buffer side a fuzzed `OSMesaMakeCurrent` uses.
pub const MAX_SIDE: i32 = 48;
/// Largest `OSMESA_ROW_LENGTH` a fuzzed input sets (the buffers have room for it).
pub const MAX_ROW_LENGTH: i32 = 64;
/// Largest number of calls one input makes.
pub const MAX_CALLS: usize = 256;

const FORMATS: [u32; 9] = [0x1908, 0x1, 0x2, 0x1907, 0x4, 0x5, 0x1900, 0x1234, 0];
const TYPES: [u32; 6] = [0x1401, 0x1403, 0x1406, 0x8363, 0x1400, 0x9999];
const MAX_BYTES_PER_PIXEL: usize = 16;

struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        let (b, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        b
    }
    fn i32(&mut self) -> i32 {
        i32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    fn small(&mut self, n: u8) -> usize {
        usize::from(self.u8() % n)
    }
    fn f64(&mut self) -> f64 {
        match self.u8() % 6 {
            0 => f64::from(self.i32()),
            1 => f64::from(self.i32()) / 65536.0,
            2 => f64::NAN,
            3 => f64::INFINITY,
            4 => f64::from(self.u8()) / 255.0,
            _ => -f64::from(self.u8()) / 64.0,
        }
    }
}

/// A GL call of a random modelled function with random arguments.
fn random_call(b: &mut Bytes) -> Option<glt::Call> {
    let func = &SIGNATURES[b.small(SIGNATURES.len().min(255) as u8)];
    let args = func
        .params
        .iter()
        .map(|p| match p {
            Param::Float | Param::Double => Arg::Float(b.f64()),
            Param::Array(..) => Arg::Array((0..b.small(6)).map(|_| b.f64()).collect()),
            Param::Out(..) => Arg::Out(0),
            Param::Enum | Param::Bitfield => Arg::Int(i64::from(match b.u8() % 3 {
                0 => u32::from(b.u8()) | 0x0B00,
                1 => b.i32() as u32,
                _ => 0x1200 + u32::from(b.u8()),
            })),
            _ => Arg::Int(i64::from(b.i32() % 70)),
        })
        .collect::<Vec<_>>();
    let mut call = glt::Call {
        func,
        args,
        line: 0,
        col: 0,
    };
    // Result arrays are as long as the call writes (the replayer's rule), small reads only.
    for i in 0..call.func.params.len() {
        if matches!(call.func.params[i], Param::Out(..)) {
            let n = glt::parse(&glt::write_call(&call), "x")
                .ok()
                .and_then(|s| {
                    s.calls.first().and_then(|c| match c.args.get(i) {
                        Some(Arg::Out(n)) => Some(*n),
                        _ => None,
                    })
                })?;
            if n > 1 << 14 {
                return None;
            }
            call.args[i] = Arg::Out(n);
        }
    }
    Some(call)
}

/// GL entry points called with null pointers: each must set its error or do nothing.
fn null_call(which: usize) {
    use minigl_c::gl_exports as c;
    // SAFETY: null pointers are what is being tested; every entry point checks them.
    unsafe {
        match which {
            0 => c::vertex3fv(std::ptr::null()),
            1 => c::lightfv(0x4000, 0x1203, std::ptr::null()),
            2 => c::get_floatv(0x0BA6, std::ptr::null_mut()),
            3 => c::read_pixels(0, 0, 4, 4, 0x1908, 0x1401, std::ptr::null_mut()),
            4 => c::load_matrixd(std::ptr::null()),
            5 => c::get_clip_plane(0x3000, std::ptr::null_mut()),
            6 => c::rectfv(std::ptr::null(), std::ptr::null()),
            7 => {
                minigl_c::strings::gl_get_string(0x1F02);
            }
            8 => c::get_integerv(0x0BA2, std::ptr::null_mut()),
            _ => c::materialfv(0x0404, 0x1201, std::ptr::null()),
        }
    }
}

/// Runs one fuzz input.
pub fn capi(data: &[u8]) {
    let caught = minigl_c::guard::panics_caught();
    let mut b = Bytes(data);
    let mut contexts: Vec<OSMesaContext> = Vec::new();
    // One for the whole input: the client memory it hands the C layer stays alive (and
    // declared) from the pointer call to the draws that read it.
    let mut through = ThroughC::default();
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    let mut calls = 0;
    while !b.0.is_empty() && calls < MAX_CALLS {
        calls += 1;
        match b.u8() % 12 {
            0 => {
                let f = FORMATS[b.small(FORMATS.len() as u8)];
                let c = OSMesaCreateContextExt(
                    f,
                    i32::from(b.u8() % 40),
                    i32::from(b.u8() % 9),
                    0,
                    std::ptr::null_mut(),
                );
                if !c.is_null() {
                    contexts.push(c);
                }
            }
            1 | 2 => {
                let c = pick(&mut b, &contexts);
                let ty = TYPES[b.small(TYPES.len() as u8)];
                let (w, h) = (b.i32() % (MAX_SIDE + 2), b.i32() % (MAX_SIDE + 2));
                let side = |v: i32| v.clamp(1, MAX_SIDE) as usize;
                let room = side(h) * (MAX_ROW_LENGTH as usize).max(side(w)) * MAX_BYTES_PER_PIXEL;
                let mut buf = vec![0u8; room];
                let ptr = if b.u8() % 8 == 0 {
                    std::ptr::null_mut()
                } else {
                    buf.as_mut_ptr().cast::<c_void>()
                };
                OSMesaMakeCurrent(c, ptr, ty, w, h);
                buffers.push(buf);
            }
            3 => {
                let pname = [OSMESA_ROW_LENGTH, OSMESA_Y_UP, 0x99][b.small(3)];
                OSMesaPixelStore(pname, b.i32() % (MAX_ROW_LENGTH + 1));
            }
            4 => {
                let mut v = 0;
                let pname = 0x10 + b.small(0x30) as i32;
                let p = if b.u8() % 4 == 0 {
                    std::ptr::null_mut()
                } else {
                    &mut v as *mut i32
                };
                // SAFETY: a valid or null pointer to one GLint.
                unsafe { OSMesaGetIntegerv(pname, p) };
            }
            5 => {
                let c = pick(&mut b, &contexts);
                let (mut w, mut h, mut x) = (0, 0, 0);
                let mut p: *mut c_void = std::ptr::null_mut();
                let null = b.u8() % 2 == 0;
                let o = |r: &mut i32| {
                    if null {
                        std::ptr::null_mut()
                    } else {
                        r as *mut i32
                    }
                };
                // SAFETY: valid or null out-pointers.
                unsafe {
                    OSMesaGetDepthBuffer(c, o(&mut w), o(&mut h), o(&mut x), &mut p);
                    OSMesaGetColorBuffer(c, o(&mut w), o(&mut h), o(&mut x), &mut p);
                }
            }
            6 => {
                let c = pick(&mut b, &contexts);
                OSMesaDestroyContext(c);
                contexts.retain(|&k| k != c);
            }
            7 => {
                let name: Vec<u8> = (0..b.small(24)).map(|_| b.u8().max(1)).chain([0]).collect();
                // SAFETY: a NUL-terminated string.
                unsafe { OSMesaGetProcAddress(name.as_ptr().cast()) };
            }
            8 => null_call(b.small(10)),
            9 => {
                minigl::Gl::finish(&mut through);
            }
            _ => {
                if let Some(call) = random_call(&mut b) {
                    glt::replay_call(&call, &mut through);
                }
            }
        }
        assert_eq!(
            minigl_c::guard::panics_caught(),
            caught,
            "an entry point panicked"
        );
    }
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    for c in contexts {
        OSMesaDestroyContext(c);
    }
    drop(buffers);
}

/// A live context, a made-up handle or NULL.
fn pick(b: &mut Bytes, contexts: &[OSMesaContext]) -> OSMesaContext {
    match b.u8() {
        0..=15 => std::ptr::null_mut(),
        16..=23 => 0x1000usize as OSMesaContext,
        v if !contexts.is_empty() => contexts[usize::from(v) % contexts.len()],
        _ => std::ptr::null_mut(),
    }
}
