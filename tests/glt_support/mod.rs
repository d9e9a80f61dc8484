//! A `Gl` for the call-stream tests that logs every call with its C-typed
//! arguments and answers queries with values derived from the call count.

#![allow(dead_code)]

use minigl::gl::types::*;
use minigl::gl::*;
use minigl::glt::{pname_count, Arg, Call, Count, Elem, Param, Signature};
use minigl::Gl;

/// Logs each call as `glName(arg, arg, …)` with the Rust Debug text of the C values.
#[derive(Default, Debug, Clone, PartialEq)]
pub struct LogGl {
    /// One entry per call, in order.
    pub log: Vec<String>,
    /// Unused: GLU and GLUT calls are logged, not run.
    pub utility: minigl::utility::UtilityState,
}

/// Fills an output array with values that depend on position and call count.
pub trait Fill: Copy {
    fn fill(i: usize, n: usize) -> Self;
}
impl Fill for f32 {
    fn fill(i: usize, n: usize) -> Self {
        i as f32 * 0.25 + n as f32 * 0.1
    }
}
impl Fill for f64 {
    fn fill(i: usize, n: usize) -> Self {
        i as f64 * 0.125 + n as f64 / 3.0
    }
}
impl Fill for i32 {
    fn fill(i: usize, n: usize) -> Self {
        (i * 7 + n) as i32 - 3
    }
}
impl Fill for u8 {
    fn fill(i: usize, n: usize) -> Self {
        ((i * 37 + n) % 256) as u8
    }
}

/// Return values of query functions.
pub trait Answer {
    fn answer(n: usize) -> Self;
}
impl Answer for u8 {
    fn answer(n: usize) -> Self {
        (n % 2) as u8
    }
}
impl Answer for Option<String> {
    fn answer(n: usize) -> Self {
        (!n.is_multiple_of(3)).then(|| format!("s{n} \"q\""))
    }
}
impl Answer for u32 {
    fn answer(n: usize) -> Self {
        [0, 0x0500, 0x0501, 0x0502][n % 4]
    }
}
impl Answer for i32 {
    fn answer(n: usize) -> Self {
        (n % 2) as i32
    }
}
impl Answer for Option<&'static str> {
    fn answer(n: usize) -> Self {
        [None, Some("an answer")][n % 2]
    }
}

macro_rules! log_arg {
    (val, $p:ident, $n:expr) => {
        format!("{:?}", $p)
    };
    (in, $p:ident, $n:expr) => {
        format!("{:?}", &$p[..])
    };
    (out, $p:ident, $n:expr) => {{
        for (i, x) in $p.iter_mut().enumerate() {
            *x = Fill::fill(i, $n);
        }
        format!("out[{}]", $p.len())
    }};
    (mem, $p:ident, $n:expr) => {
        format!("{:?}", $p.bytes())
    };
    (mems, $p:ident, $n:expr) => {
        format!(
            "{:?}",
            $p.iter().map(|m| m.bytes().to_vec()).collect::<Vec<_>>()
        )
    };
}

macro_rules! log_methods {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        $(
            fn $method(&mut self $(, $p: minigl::gl_param_type!($kind $t))*) $(-> $ret)? {
                let n = self.log.len();
                let parts: Vec<String> = vec![$(log_arg!($kind, $p, n)),*];
                self.log.push(format!("{}({})", $cname, parts.join(", ")));
                $(<$ret as Answer>::answer(n))?
            }
        )*
    };
}

/// GLU and GLUT calls are logged as themselves, not as the GL calls they issue.
macro_rules! log_utility_methods {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)? => $imp:path;)*) => {
        log_methods! { $($method $cname ($($p : $kind $t),*) $(-> $ret)?;)* }
    };
}

macro_rules! log_gl {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        #[allow(clippy::too_many_arguments, unused_variables)]
        impl Gl for LogGl {
            log_methods! { $($method $cname ($($p : $kind $t),*) $(-> $ret)?;)* }

            fn utility_state(&mut self) -> &mut minigl::utility::UtilityState {
                &mut self.utility
            }

            minigl::for_each_utility_function!(log_utility_methods);
        }
    };
}

minigl::for_each_gl_function!(log_gl);

/// A tiny deterministic generator for "random-ish" test values.
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    pub fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as u64) as i64
    }
    /// A float of varied magnitude and sign, sometimes integral, never NaN.
    pub fn float(&mut self) -> f64 {
        let m = self.next() as f64 / (1u64 << 31) as f64 - 0.5;
        match self.below(6) {
            0 => self.range(-5, 5) as f64,
            1 => m,
            2 => m * 1e-30,
            3 => m * 1e30,
            4 => -0.0,
            _ => m * 1000.0,
        }
    }
}

/// A value that fits the C type of an integer-like parameter.
pub fn int_for(r: &mut Lcg, ty: Param) -> i64 {
    match ty {
        Param::Enum => match r.below(3) {
            0 => GL1X_ENUMS[r.below(GL1X_ENUMS.len() as u64) as usize].value as i64,
            1 => r.below(1 << 32) as i64,
            _ => r.range(0, 10),
        },
        Param::Bitfield => match r.below(2) {
            0 => (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) as i64,
            _ => r.below(1 << 32) as i64,
        },
        Param::Bool => match r.below(3) {
            0 => r.range(0, 255),
            _ => r.range(0, 1),
        },
        Param::Int | Param::Sizei => r.range(i32::MIN as i64, i32::MAX as i64),
        Param::Short => r.range(i16::MIN as i64, i16::MAX as i64),
        Param::Byte => r.range(-128, 127),
        Param::UByte => r.range(0, 255),
        Param::UShort => r.range(0, 65535),
        Param::UInt => r.below(1 << 32) as i64,
        _ => unreachable!(),
    }
}

pub fn elem_value(r: &mut Lcg, e: Elem, exact: bool) -> f64 {
    match e {
        Elem::F32 => float32(r, exact),
        Elem::F64 => float64(r),
        Elem::I32 => r.range(i32::MIN as i64, i32::MAX as i64) as f64,
        Elem::I16 => r.range(i16::MIN as i64, i16::MAX as i64) as f64,
        Elem::I8 => r.range(-128, 127) as f64,
        Elem::U8 | Elem::Bool => r.range(0, 255) as f64,
        Elem::U16 => r.range(0, 65535) as f64,
        Elem::U32 => r.below(1 << 32) as f64,
    }
}

/// A value for a GLfloat parameter: an exact f32 (as recorded), or a double
/// within f32 range (as parsed from `0.1`), or an infinity; only exact f32
/// values when `exact`.
pub fn float32(r: &mut Lcg, exact: bool) -> f64 {
    match r.below(8) {
        0 => f64::INFINITY,
        1 if !exact => r.float(),
        2 if !exact => r.float() * 1e-300,
        _ => f64::from(r.float() as f32),
    }
}

pub fn float64(r: &mut Lcg) -> f64 {
    match r.below(8) {
        0 => f64::NEG_INFINITY,
        1 => f64::from(r.float() as f32),
        2 => r.float() * 1e250,
        _ => r.float(),
    }
}

/// A random call of `sig` as the parser would build it (Out lengths included).
pub fn random_call(r: &mut Lcg, sig: &'static Signature, line: usize, exact: bool) -> Call {
    let mut args: Vec<Arg> = Vec::new();
    let mut by_arg: Option<usize> = None;
    for (i, p) in sig.params.iter().enumerate() {
        let arg = match *p {
            Param::Float => Arg::Float(float32(r, exact)),
            Param::Double => Arg::Float(float64(r)),
            Param::Array(e, count) => {
                let n = match count {
                    Count::Fixed(n) => n,
                    Count::ByPname(pi) => match args[pi] {
                        Arg::Int(v) => {
                            pname_count(sig.name, v as u32).unwrap_or(1 + r.below(5) as usize)
                        }
                        _ => unreachable!(),
                    },
                    // The count argument comes later; it is set to this length there.
                    Count::ByArg(_) => *by_arg.get_or_insert_with(|| r.below(4) as usize),
                };
                Arg::Array((0..n).map(|_| elem_value(r, e, exact)).collect())
            }
            Param::Memory(_) | Param::Memories(_) => {
                let record = minigl::glt::memory_record(sig, &args, i);
                let block = |r: &mut Lcg| {
                    let mut bytes = Vec::new();
                    for k in 0..r.below(9) as usize {
                        let e = record[k % record.len()];
                        minigl::glt::encode_value(e, elem_value(r, e, true), &mut bytes);
                    }
                    minigl::gl::ClientMemory::from_bytes(&bytes)
                };
                if matches!(p, Param::Memories(_)) {
                    Arg::Memories((0..r.below(3)).map(|_| block(r)).collect())
                } else {
                    Arg::Memory(block(r))
                }
            }
            Param::Out(_, count) => {
                let n = match count {
                    _ if sig.name == "glReadPixels" => {
                        match (&args[2], &args[3], &args[4], &args[5]) {
                            (Arg::Int(w), Arg::Int(h), Arg::Int(f), Arg::Int(t))
                                if *w >= 0
                                    && *h >= 0
                                    && *f == GL_RGBA as i64
                                    && *t == GL_UNSIGNED_BYTE as i64 =>
                            {
                                (w * h * 4) as usize
                            }
                            _ => 0,
                        }
                    }
                    Count::Fixed(n) => n,
                    Count::ByPname(pi) => match args[pi] {
                        Arg::Int(v) => pname_count(sig.name, v as u32).unwrap_or(0),
                        _ => unreachable!(),
                    },
                    Count::ByArg(_) => 0,
                };
                Arg::Out(n)
            }
            // Quadric 1 (gluNewQuadric comes first among the GLU calls, gluDeleteQuadric
            // last), and small counts, which a stream must keep.
            Param::UInt if sig.takes_quadric() => Arg::Int(1),
            // GLUT refuses negative counts and sponges of more than 9 levels.
            Param::Int if sig.name.contains("SierpinskiSponge") => Arg::Int(r.range(-1, 6)),
            Param::Int if sig.name.starts_with("glut") => Arg::Int(r.range(0, 40)),
            Param::Int if sig.is_utility() => Arg::Int(r.range(-3, 40)),
            _ if sig.name == "glReadPixels" && i >= 2 => Arg::Int(match i {
                2 | 3 => r.range(-2, 20),
                4 => [GL_RGBA, GL_RGB][r.below(2) as usize] as i64,
                _ => [GL_UNSIGNED_BYTE, GL_FLOAT][r.below(2) as usize] as i64,
            }),
            p if matches!(p, Param::Enum) && pname_like(sig, i) && r.below(2) == 0 => {
                // A pname that the function knows, so that arrays get their exact count.
                let known: Vec<u32> = GL1X_ENUMS
                    .iter()
                    .map(|e| e.value)
                    .filter(|v| pname_count(sig.name, *v).is_some())
                    .collect();
                Arg::Int(known[r.below(known.len() as u64) as usize] as i64)
            }
            p => Arg::Int(int_for(r, p)),
        };
        args.push(arg);
    }
    // A count that sizes earlier arrays (glMultiDraw*): the arrays' length.
    for (i, p) in sig.params.iter().enumerate() {
        if let Param::Array(_, Count::ByArg(ci)) = *p {
            if let Arg::Array(v) = &args[i] {
                args[ci] = Arg::Int(v.len() as i64);
            }
        }
    }
    Call {
        func: sig,
        args,
        line,
        col: 1,
    }
}

/// True when parameter `i` of `sig` decides an array's count.
pub fn pname_like(sig: &Signature, i: usize) -> bool {
    sig.params.iter().any(|p| {
        matches!(p, Param::Array(_, Count::ByPname(x)) | Param::Out(_, Count::ByPname(x)) if *x == i)
    })
}
