//! Test support for the lecture tests: a `Gl` that logs every call.

#![allow(dead_code)]

use minigl::gl::types::*;
use minigl::Gl;

/// One argument of a logged call.
#[derive(Clone, Debug, PartialEq)]
pub enum LogArg {
    /// A scalar, widened to f64.
    Val(f64),
    /// An input array.
    Arr(Vec<f64>),
    /// An output array (not recorded).
    Out,
}

/// One logged call.
#[derive(Clone, Debug, PartialEq)]
pub struct LogCall {
    /// The C name, e.g. `glVertex3d`.
    pub name: &'static str,
    /// The arguments.
    pub args: Vec<LogArg>,
}

impl LogCall {
    /// Scalar argument `i`.
    pub fn val(&self, i: usize) -> f64 {
        match &self.args[i] {
            LogArg::Val(v) => *v,
            other => panic!("{}: argument {i} is {other:?}", self.name),
        }
    }

    /// Array argument `i`.
    pub fn arr(&self, i: usize) -> &[f64] {
        match &self.args[i] {
            LogArg::Arr(v) => v,
            other => panic!("{}: argument {i} is {other:?}", self.name),
        }
    }
}

/// A `Gl` that records every call; queries return zero.
#[derive(Default)]
pub struct Log {
    /// The calls, in order.
    pub calls: Vec<LogCall>,
    /// GLU's and GLUT's state (their calls are logged as the GL calls they issue).
    pub utility: minigl::utility::UtilityState,
}

impl Log {
    /// Calls named `name`.
    pub fn named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a LogCall> + 'a {
        self.calls.iter().filter(move |c| c.name == name)
    }

    /// Whether a call `name` with these scalar arguments was made.
    pub fn has(&self, name: &str, args: &[f64]) -> bool {
        self.named(name).any(|c| {
            c.args.len() == args.len()
                && c.args.iter().zip(args).all(|(a, b)| *a == LogArg::Val(*b))
        })
    }
}

macro_rules! log_arg {
    (val, $p:ident) => {
        LogArg::Val(f64::from($p))
    };
    (in, $p:ident) => {
        LogArg::Arr($p.iter().map(|&v| f64::from(v)).collect())
    };
    (out, $p:ident) => {{
        let _ = &$p;
        LogArg::Out
    }};
    (mem, $p:ident) => {
        LogArg::Arr($p.bytes().iter().map(|&v| f64::from(v)).collect())
    };
    (mems, $p:ident) => {
        LogArg::Arr(
            $p.iter()
                .flat_map(|m| m.bytes().iter().map(|&v| f64::from(v)))
                .collect(),
        )
    };
}

macro_rules! impl_log {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        impl Gl for Log {
            $(
                #[allow(unused_variables)]
                fn $method(&mut self $(, $p: minigl::gl_param_type!($kind $t))*) $(-> $ret)? {
                    self.calls.push(LogCall { name: $cname, args: vec![$(log_arg!($kind, $p)),*] });
                    Default::default()
                }
            )*

            fn utility_state(&mut self) -> &mut minigl::utility::UtilityState {
                &mut self.utility
            }
        }
    };
}

minigl::for_each_gl_function!(impl_log);
