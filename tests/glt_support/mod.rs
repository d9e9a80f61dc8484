//! A `Gl` for the call-stream tests that logs every call with its C-typed
//! arguments and answers queries with values derived from the call count.

#![allow(dead_code)]

use minigl::gl::types::*;
use minigl::Gl;

/// Logs each call as `glName(arg, arg, …)` with the Rust Debug text of the C values.
#[derive(Default, Debug, Clone, PartialEq)]
pub struct LogGl {
    /// One entry per call, in order.
    pub log: Vec<String>,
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
impl Answer for u32 {
    fn answer(n: usize) -> Self {
        [0, 0x0500, 0x0501, 0x0502][n % 4]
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
}

macro_rules! log_gl {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        #[allow(clippy::too_many_arguments)]
        impl Gl for LogGl {
            $(
                fn $method(&mut self $(, $p: minigl::gl_param_type!($kind $t))*) $(-> $ret)? {
                    let n = self.log.len();
                    let parts: Vec<String> = vec![$(log_arg!($kind, $p, n)),*];
                    self.log.push(format!("{}({})", $cname, parts.join(", ")));
                    $(<$ret as Answer>::answer(n))?
                }
            )*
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
