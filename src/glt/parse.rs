//! `.glt` text to [`Stream`]: the syntax of `docs/glt.md`.
//!
//! Every argument is checked against the function's [`Param`] kinds, so a
//! replayer can convert the [`Arg`]s to C types without further checks.

use std::path::Path;

use super::error::{ParseError, ParseErrorKind as K, UnmodelledCall};
use super::{is_unmodelled, SIGNATURES};
use super::{pname_count, signature, Arg, Call, Count, Elem, Param, Signature, Stream};
use crate::gl;

/// Framebuffer width and height of a stream without `@size`.
pub const DEFAULT_SIZE: u32 = 256;

/// Largest width or height `@size` accepts: `GL_MAX_VIEWPORT_DIMS` of minigl
/// (and of Mesa's software rasterizers).
pub const MAX_SIZE: u32 = crate::framebuffer::MAX_VIEWPORT_DIM;

/// Largest `glReadPixels` rectangle, in pixels, a stream may read (its output
/// array is allocated by every replayer).
pub const MAX_READ_PIXELS: usize = 1 << 26;

/// Parses `.glt` text. `file` names the source in error messages.
///
/// Nothing is returned from a stream with an error: the first error found is
/// reported with its line and column.
pub fn parse(text: &str, file: &str) -> Result<Stream, ParseError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut stream = Stream {
        width: DEFAULT_SIZE,
        height: DEFAULT_SIZE,
        calls: Vec::new(),
    };
    let mut size_line: Option<usize> = None;
    // Calls of functions outside the modelled subset: every one is reported, with the
    // modelled calls' own refusals (`glEnable(GL_TEXTURE_2D)`), once the rest parses.
    let mut unmodelled: Vec<UnmodelledCall> = Vec::new();
    let mut names = super::utility::StreamNames::default();
    let code = strip_comments(text, file)?;
    for (i, line) in code.lines().enumerate() {
        let lp = LineParser {
            file,
            line: i + 1,
            text: line,
        };
        let toks = lp.tokenize();
        let Some(first) = toks.first() else {
            continue;
        };
        if let Tok::Word(w) = first.tok {
            if w.starts_with('@') {
                let (width, height) = lp.directive(&toks, &stream.calls, size_line)?;
                stream.width = width;
                stream.height = height;
                size_line = Some(lp.line);
                continue;
            }
        }
        // Calls ended by `;` may share a line; the last one's `;` is optional.
        let mut rest = &toks[..];
        while !rest.is_empty() {
            let end = rest
                .iter()
                .position(|t| t.tok == Tok::Semi)
                .map_or(rest.len(), |i| i + 1);
            let call_toks = &rest[..end];
            rest = &rest[end..];
            let call = match lp.call(call_toks) {
                Ok(call) => call,
                Err(e) if e.kind == K::Unmodelled => {
                    unmodelled.push(UnmodelledCall {
                        line: e.line,
                        col: e.col,
                        what: call_toks[0].tok.text().to_string(),
                    });
                    continue;
                }
                Err(e) => return Err(e),
            };
            if let Err((arg, kind, message)) = names.check(&call) {
                return Err(lp.err(kind, lp.arg_col(call_toks, arg), message));
            }
            stream.calls.push(call);
        }
    }
    if !unmodelled.is_empty() {
        unmodelled.extend(super::replay::unmodelled_in(&stream));
        unmodelled.sort_by_key(|c| (c.line, c.col));
        let (line, col) = (unmodelled[0].line, unmodelled[0].col);
        return Err(ParseError {
            file: file.to_string(),
            line,
            col,
            kind: K::Unmodelled,
            message: format!("{} is outside the modelled subset", unmodelled[0].what),
            unmodelled,
        });
    }
    Ok(stream)
}

/// The text with every comment (`#` or `//` to the end of the line, `/* */` across
/// lines) blanked to spaces, so that lines and columns stay where they were.
fn strip_comments(text: &str, file: &str) -> Result<String, ParseError> {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    let (mut line, mut col) = (1, 0);
    let mut open: Option<(usize, usize)> = None;
    let mut to_eol = false;
    while let Some(c) = chars.next() {
        col += 1;
        if c == '\n' {
            out.push('\n');
            line += 1;
            col = 0;
            to_eol = false;
            continue;
        }
        if to_eol {
            out.push(' ');
            continue;
        }
        if open.is_some() {
            if c == '*' && chars.peek() == Some(&'/') {
                chars.next();
                col += 1;
                out.push_str("  ");
                open = None;
            } else {
                out.push(if c == '\r' { '\r' } else { ' ' });
            }
            continue;
        }
        match (c, chars.peek()) {
            ('#', _) => {
                to_eol = true;
                out.push(' ');
            }
            ('/', Some('/')) => {
                to_eol = true;
                out.push(' ');
            }
            ('/', Some('*')) => {
                chars.next();
                open = Some((line, col));
                col += 1;
                out.push_str("  ");
            }
            _ => out.push(c),
        }
    }
    if let Some((line, col)) = open {
        return Err(ParseError {
            file: file.to_string(),
            line,
            col,
            kind: K::Syntax,
            message: "unterminated comment: `/*` has no `*/`".to_string(),
            unmodelled: Vec::new(),
        });
    }
    Ok(out)
}

/// Reads and parses a `.glt` file; errors name the file by `path`.
pub fn parse_file(path: impl AsRef<Path>) -> Result<Stream, ParseError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ParseError {
        file: file.clone(),
        line: 0,
        col: 0,
        kind: K::Io,
        message: format!("cannot read the stream: {e}"),
        unmodelled: Vec::new(),
    })?;
    match std::str::from_utf8(&bytes) {
        Ok(text) => parse(text, &file),
        Err(e) => {
            // Locate the first invalid byte: the valid prefix is UTF-8.
            let good = std::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or("");
            let line = good.matches('\n').count() + 1;
            let col = good.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            Err(ParseError {
                file,
                line,
                col,
                kind: K::Io,
                message: "the stream is not UTF-8 text".to_string(),
                unmodelled: Vec::new(),
            })
        }
    }
}

/// The length of the output array of parameter `index` of `func`, given the
/// other arguments: what `glGet*` writes for the pname (0 for a pname GL
/// rejects), 4 for `glGetClipPlane`, `w*h*4` for an RGBA/UNSIGNED_BYTE
/// `glReadPixels` (0 for other formats, which minigl does not model).
pub(crate) fn out_len(func: &Signature, args: &[Arg], index: usize) -> usize {
    let int_arg = |i: usize| match args.get(i) {
        Some(Arg::Int(v)) => Some(*v),
        _ => None,
    };
    if func.name == "glReadPixels" {
        let (Some(w), Some(h)) = (int_arg(2), int_arg(3)) else {
            return 0;
        };
        let rgba = int_arg(4) == Some(i64::from(gl::GL_RGBA))
            && int_arg(5) == Some(i64::from(gl::GL_UNSIGNED_BYTE));
        if !rgba || w < 0 || h < 0 {
            return 0;
        }
        return usize::try_from(w.saturating_mul(h).saturating_mul(4)).unwrap_or(usize::MAX);
    }
    match func.params.get(index) {
        Some(Param::Out(_, Count::Fixed(n))) => *n,
        Some(Param::Out(_, Count::ByPname(p))) => int_arg(*p)
            .and_then(|v| u32::try_from(v).ok())
            .and_then(|pname| pname_count(func.name, pname))
            .unwrap_or(0),
        _ => 0,
    }
}

/// The number of values the input array of parameter `index` of `func` must
/// hold, or `None` when its pname is not valid for `func` (any count >= 1).
pub(crate) fn array_len(func: &Signature, args: &[Arg], index: usize) -> Option<usize> {
    match func.params.get(index) {
        Some(Param::Array(_, Count::Fixed(n))) => Some(*n),
        Some(Param::Array(_, Count::ByPname(p))) => match args.get(*p) {
            Some(Arg::Int(v)) => u32::try_from(*v)
                .ok()
                .and_then(|pname| pname_count(func.name, pname)),
            _ => None,
        },
        _ => None,
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Tok<'a> {
    Word(&'a str),
    LParen,
    RParen,
    LBrace,
    RBrace,
    Pipe,
    Semi,
}

impl Tok<'_> {
    fn text(&self) -> &str {
        match self {
            Tok::Word(w) => w,
            Tok::LParen => "(",
            Tok::RParen => ")",
            Tok::LBrace => "{",
            Tok::RBrace => "}",
            Tok::Pipe => "|",
            Tok::Semi => ";",
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Token<'a> {
    tok: Tok<'a>,
    /// 1-based column of the first character.
    col: usize,
}

/// One value as written: terms joined by `|`.
struct Expr<'a> {
    col: usize,
    terms: Vec<(&'a str, usize)>,
    /// Column of the first `|`, if any.
    pipe: Option<usize>,
}

/// A written argument: a value, values in braces, or blocks of values in braces.
enum Group<'a> {
    Scalar(Expr<'a>),
    Braced {
        col: usize,
        items: Vec<Expr<'a>>,
    },
    Nested {
        col: usize,
        blocks: Vec<(usize, Vec<Expr<'a>>)>,
    },
}

impl Group<'_> {
    fn col(&self) -> usize {
        match self {
            Group::Scalar(e) => e.col,
            Group::Braced { col, .. } | Group::Nested { col, .. } => *col,
        }
    }
}

/// The C type a written value is converted to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ty {
    Enum,
    Bitfield,
    Bool,
    Int,
    Sizei,
    Float,
    Double,
    Short,
    Byte,
    UByte,
    UShort,
    UInt,
}

impl Ty {
    fn of_param(p: Param) -> Ty {
        match p {
            Param::Enum => Ty::Enum,
            Param::Bitfield => Ty::Bitfield,
            Param::Bool => Ty::Bool,
            Param::Int => Ty::Int,
            Param::Sizei => Ty::Sizei,
            Param::Float => Ty::Float,
            Param::Double => Ty::Double,
            Param::Short => Ty::Short,
            Param::Byte => Ty::Byte,
            Param::UByte => Ty::UByte,
            Param::UShort => Ty::UShort,
            Param::UInt => Ty::UInt,
            Param::Array(e, _) | Param::Out(e, _) => Ty::of_elem(e),
            Param::Memory(_) | Param::Memories(_) => Ty::UByte,
        }
    }
    fn of_elem(e: Elem) -> Ty {
        match e {
            Elem::F32 => Ty::Float,
            Elem::F64 => Ty::Double,
            Elem::I32 => Ty::Int,
            Elem::I16 => Ty::Short,
            Elem::I8 => Ty::Byte,
            Elem::U8 => Ty::UByte,
            Elem::U16 => Ty::UShort,
            Elem::U32 => Ty::UInt,
            Elem::Bool => Ty::Bool,
        }
    }
    fn c_name(self) -> &'static str {
        match self {
            Ty::Enum => "GLenum",
            Ty::Bitfield => "GLbitfield",
            Ty::Bool => "GLboolean",
            Ty::Int => "GLint",
            Ty::Sizei => "GLsizei",
            Ty::Float => "GLfloat",
            Ty::Double => "GLdouble",
            Ty::Short => "GLshort",
            Ty::Byte => "GLbyte",
            Ty::UByte => "GLubyte",
            Ty::UShort => "GLushort",
            Ty::UInt => "GLuint",
        }
    }
    fn is_float(self) -> bool {
        matches!(self, Ty::Float | Ty::Double)
    }
    fn is_enumlike(self) -> bool {
        matches!(self, Ty::Enum | Ty::Bitfield | Ty::Bool)
    }
    /// Inclusive integer range of the C type.
    fn int_range(self) -> (i128, i128) {
        match self {
            Ty::Enum | Ty::Bitfield => (0, i128::from(u32::MAX)),
            Ty::Bool | Ty::UByte => (0, 255),
            Ty::UShort => (0, i128::from(u16::MAX)),
            Ty::UInt => (0, i128::from(u32::MAX)),
            Ty::Int | Ty::Sizei => (i128::from(i32::MIN), i128::from(i32::MAX)),
            Ty::Short => (i128::from(i16::MIN), i128::from(i16::MAX)),
            Ty::Byte => (i128::from(i8::MIN), i128::from(i8::MAX)),
            Ty::Float | Ty::Double => (i128::MIN, i128::MAX),
        }
    }
}

/// A number literal's value.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Num {
    Int(i128),
    /// A floating literal; `literal` is false for `nan`/`inf`, which may not overflow.
    Float {
        value: f64,
        literal: bool,
    },
}

enum NumErr {
    Malformed,
    Octal,
    /// An integer literal beyond 64 bits.
    TooBig,
    /// A finite floating literal that is infinite in its type (`1e400`, `1e39f`).
    Overflow,
}

/// Parses a C numeric literal (or `nan`/`inf`/`-inf`).
fn parse_number(s: &str) -> Result<Num, NumErr> {
    match s {
        "nan" => {
            return Ok(Num::Float {
                value: f64::NAN,
                literal: false,
            })
        }
        "inf" | "+inf" => {
            return Ok(Num::Float {
                value: f64::INFINITY,
                literal: false,
            })
        }
        "-inf" => {
            return Ok(Num::Float {
                value: f64::NEG_INFINITY,
                literal: false,
            })
        }
        _ => {}
    }
    let (neg, body) = match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    };
    let b = body.as_bytes();
    if b.len() > 2 && b[0] == b'0' && (b[1] == b'x' || b[1] == b'X') {
        let digits_end = 2 + b[2..].iter().take_while(|c| c.is_ascii_hexdigit()).count();
        if digits_end == 2 || !is_int_suffix(&body[digits_end..]) {
            return Err(NumErr::Malformed);
        }
        let v = u64::from_str_radix(&body[2..digits_end], 16).map_err(|_| NumErr::TooBig)?;
        let v = i128::from(v);
        return Ok(Num::Int(if neg { -v } else { v }));
    }
    let mut i = 0;
    let int_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    let int_digits = &body[int_start..i];
    let mut frac_digits = "";
    let mut has_dot = false;
    if i < b.len() && b[i] == b'.' {
        has_dot = true;
        i += 1;
        let f = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        frac_digits = &body[f..i];
    }
    if int_digits.is_empty() && frac_digits.is_empty() {
        return Err(NumErr::Malformed);
    }
    let mut exp = "";
    let mut has_exp = false;
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        has_exp = true;
        i += 1;
        let e = i;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        let d = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        if i == d {
            return Err(NumErr::Malformed);
        }
        exp = &body[e..i];
    }
    let suffix = &body[i..];
    let is_float = has_dot || has_exp || matches!(suffix, "f" | "F");
    if !is_float {
        if !is_int_suffix(suffix) {
            return Err(NumErr::Malformed);
        }
        if int_digits.len() > 1 && int_digits.starts_with('0') {
            return Err(NumErr::Octal);
        }
        let v: u64 = int_digits.parse().map_err(|_| NumErr::TooBig)?;
        let v = i128::from(v);
        return Ok(Num::Int(if neg { -v } else { v }));
    }
    let single = match suffix {
        "" | "l" | "L" => false,
        "f" | "F" => true,
        _ => return Err(NumErr::Malformed),
    };
    let text = format!(
        "{}{}.{}e{}",
        if neg { "-" } else { "" },
        if int_digits.is_empty() {
            "0"
        } else {
            int_digits
        },
        if frac_digits.is_empty() {
            "0"
        } else {
            frac_digits
        },
        if exp.is_empty() { "0" } else { exp },
    );
    let value = if single {
        // A C compiler rounds the decimal straight to float: no double rounding.
        text.parse::<f32>().map(f64::from)
    } else {
        text.parse::<f64>()
    }
    .map_err(|_| NumErr::Malformed)?;
    if value.is_infinite() {
        return Err(NumErr::Overflow);
    }
    Ok(Num::Float {
        value,
        literal: true,
    })
}

/// C integer suffixes: `u`, `l`, `ll` in either order and either case.
fn is_int_suffix(s: &str) -> bool {
    let lower = s.to_ascii_lowercase();
    matches!(
        lower.as_str(),
        "" | "u" | "l" | "ul" | "lu" | "ll" | "ull" | "llu"
    ) && !s.contains("lL")
        && !s.contains("Ll")
}

/// Levenshtein distance, for "did you mean" hints.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(!ca.eq_ignore_ascii_case(cb));
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

/// The closest of `names` to `word`, if close enough to be a likely typo.
fn suggest<'n>(word: &str, names: impl Iterator<Item = &'n str>) -> Option<&'n str> {
    if word.chars().count() > 64 {
        return None;
    }
    let limit = (word.len() / 4).clamp(1, 3);
    names
        .map(|n| (distance(word, n), n))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, n)| n)
}

fn hint(s: Option<&str>) -> String {
    s.map_or(String::new(), |s| format!("; did you mean `{s}`?"))
}

struct LineParser<'a> {
    file: &'a str,
    line: usize,
    text: &'a str,
}

impl<'a> LineParser<'a> {
    fn err(&self, kind: K, col: usize, message: impl Into<String>) -> ParseError {
        ParseError {
            file: self.file.to_string(),
            line: self.line,
            col,
            kind,
            message: message.into(),
            unmodelled: Vec::new(),
        }
    }

    fn tokenize(&self) -> Vec<Token<'a>> {
        let text = self.text;
        let mut toks = Vec::new();
        let mut word_start: Option<(usize, usize)> = None;
        let mut col = 0;
        for (byte, c) in text.char_indices() {
            col += 1;
            let punct = match c {
                '(' => Some(Tok::LParen),
                ')' => Some(Tok::RParen),
                '{' => Some(Tok::LBrace),
                '}' => Some(Tok::RBrace),
                '|' => Some(Tok::Pipe),
                ';' => Some(Tok::Semi),
                _ => None,
            };
            let sep = punct.is_some() || c == ',' || c.is_whitespace();
            if sep {
                if let Some((b0, c0)) = word_start.take() {
                    toks.push(Token {
                        tok: Tok::Word(&text[b0..byte]),
                        col: c0,
                    });
                }
                if let Some(tok) = punct {
                    toks.push(Token { tok, col });
                }
            } else if word_start.is_none() {
                word_start = Some((byte, col));
            }
        }
        if let Some((b0, c0)) = word_start {
            toks.push(Token {
                tok: Tok::Word(&text[b0..]),
                col: c0,
            });
        }
        toks
    }

    /// Column just after the last character of the line's code.
    fn end_col(&self) -> usize {
        self.text.trim_end().chars().count() + 1
    }

    /// `@size W H`.
    fn directive(
        &self,
        toks: &[Token<'a>],
        calls: &[Call],
        size_line: Option<usize>,
    ) -> Result<(u32, u32), ParseError> {
        let at = toks[0].col;
        let name = toks[0].tok.text();
        if name != "@size" {
            return Err(self.err(
                K::UnknownDirective,
                at,
                format!("unknown directive `{name}`; expected `@size W H`"),
            ));
        }
        if let Some(first) = calls.first() {
            return Err(self.err(
                K::MisplacedDirective,
                at,
                format!(
                    "`@size` must come before the first call (the first call is on line {})",
                    first.line
                ),
            ));
        }
        if let Some(l) = size_line {
            return Err(self.err(
                K::MisplacedDirective,
                at,
                format!("`@size` given twice (first on line {l})"),
            ));
        }
        let mut dims = [0u32; 2];
        let mut n = 0;
        for t in &toks[1..] {
            let Tok::Word(w) = t.tok else {
                return Err(self.err(
                    K::Syntax,
                    t.col,
                    format!("unexpected `{}`; expected `@size W H`", t.tok.text()),
                ));
            };
            if n == 2 {
                return Err(self.err(
                    K::WrongCount,
                    t.col,
                    format!("unexpected `{w}`: `@size` takes 2 numbers, width and height"),
                ));
            }
            let v = match parse_number(w) {
                Ok(Num::Int(v)) => v,
                Ok(Num::Float { .. }) | Err(_) => {
                    return Err(self.err(
                        K::BadNumber,
                        t.col,
                        format!("expected a whole number of pixels for `@size`, found `{w}`"),
                    ))
                }
            };
            if !(1..=i128::from(MAX_SIZE)).contains(&v) {
                return Err(self.err(
                    K::OutOfRange,
                    t.col,
                    format!("`@size` {w} is out of range: width and height are 1 to {MAX_SIZE}"),
                ));
            }
            dims[n] = v as u32;
            n += 1;
        }
        if n < 2 {
            return Err(self.err(
                K::WrongCount,
                self.end_col(),
                format!("`@size` takes 2 numbers, width and height; found {n}"),
            ));
        }
        Ok((dims[0], dims[1]))
    }

    fn call(&self, toks: &[Token<'a>]) -> Result<Call, ParseError> {
        let first = toks[0];
        let Tok::Word(name) = first.tok else {
            return Err(self.err(
                K::Syntax,
                first.col,
                format!("expected a GL function name, found `{}`", first.tok.text()),
            ));
        };
        let Some(sig) = signature(name) else {
            if is_unmodelled(name) {
                return Err(self.err(
                    K::Unmodelled,
                    first.col,
                    format!("{name} is outside the modelled subset"),
                ));
            }
            let near = suggest(name, SIGNATURES.iter().map(|s| s.name));
            return Err(self.err(
                K::UnknownFunction,
                first.col,
                format!(
                    "unknown function `{name}`; expected a GL function name{}",
                    hint(near)
                ),
            ));
        };
        let (arg_toks, close_col) = self.delimit(&toks[1..])?;
        let groups = self.groups(arg_toks)?;
        let args = self.bind(sig, &groups, close_col)?;
        Ok(Call {
            func: sig,
            args,
            line: self.line,
            col: first.col,
        })
    }

    /// Splits off the optional parentheses and trailing `;`; returns the
    /// argument tokens and the column where a missing argument is reported.
    fn delimit<'t>(&self, rest: &'t [Token<'a>]) -> Result<(&'t [Token<'a>], usize), ParseError> {
        let trailing = |after: &[Token<'a>]| -> Result<(), ParseError> {
            let mut it = after.iter();
            if let Some(t) = it.next() {
                if t.tok != Tok::Semi {
                    return Err(self.unexpected_after(t));
                }
            }
            if let Some(t) = it.next() {
                return Err(self.unexpected_after(t));
            }
            Ok(())
        };
        if let Some(open) = rest.first().filter(|t| t.tok == Tok::LParen) {
            let inner = &rest[1..];
            for (i, t) in inner.iter().enumerate() {
                match t.tok {
                    Tok::RParen => {
                        trailing(&inner[i + 1..])?;
                        return Ok((&inner[..i], t.col));
                    }
                    Tok::LParen => return Err(self.err(
                        K::Syntax,
                        t.col,
                        "unexpected `(`: only one pair of parentheses goes around the arguments",
                    )),
                    Tok::Semi => {
                        return Err(self.err(
                            K::Syntax,
                            t.col,
                            format!("expected `)` to close the `(` at column {}", open.col),
                        ))
                    }
                    _ => {}
                }
            }
            return Err(self.err(
                K::Syntax,
                self.end_col(),
                format!("expected `)` to close the `(` at column {}", open.col),
            ));
        }
        for (i, t) in rest.iter().enumerate() {
            match t.tok {
                Tok::Semi => {
                    trailing(&rest[i..])?;
                    return Ok((&rest[..i], t.col));
                }
                Tok::RParen => return Err(self.err(K::Syntax, t.col, "unmatched `)`")),
                Tok::LParen => {
                    return Err(self.err(
                        K::Syntax,
                        t.col,
                        "unexpected `(`: parentheses go right after the function name",
                    ))
                }
                _ => {}
            }
        }
        Ok((rest, self.end_col()))
    }

    /// The column of written argument `index` of a call that parsed.
    fn arg_col(&self, toks: &[Token<'a>], index: usize) -> usize {
        let groups = self
            .delimit(&toks[1..])
            .and_then(|(args, _)| self.groups(args));
        match groups {
            Ok(g) => g.get(index).map_or(toks[0].col, Group::col),
            Err(_) => toks[0].col,
        }
    }

    fn unexpected_after(&self, t: &Token<'a>) -> ParseError {
        self.err(
            K::Syntax,
            t.col,
            format!(
                "unexpected `{}` after the end of the call; calls that share a line each end with `;`",
                t.tok.text()
            ),
        )
    }

    fn groups(&self, toks: &[Token<'a>]) -> Result<Vec<Group<'a>>, ParseError> {
        let mut groups = Vec::new();
        let mut i = 0;
        while i < toks.len() {
            let t = toks[i];
            match t.tok {
                Tok::LBrace if toks.get(i + 1).is_some_and(|u| u.tok == Tok::LBrace) => {
                    let mut blocks = Vec::new();
                    i += 1;
                    loop {
                        match toks.get(i) {
                            Some(u) if u.tok == Tok::LBrace => {
                                let (items, next) = self.braced(toks, i)?;
                                blocks.push((u.col, items));
                                i = next;
                            }
                            Some(u) if u.tok == Tok::RBrace => {
                                i += 1;
                                break;
                            }
                            Some(u) => {
                                return Err(self.err(
                                    K::Syntax,
                                    u.col,
                                    format!(
                                    "unexpected `{}`: a list of blocks holds only blocks in braces",
                                    u.tok.text()
                                ),
                                ))
                            }
                            None => {
                                return Err(self.err(
                                    K::Syntax,
                                    self.end_col(),
                                    format!("expected `}}` to close the `{{` at column {}", t.col),
                                ))
                            }
                        }
                    }
                    groups.push(Group::Nested { col: t.col, blocks });
                }
                Tok::LBrace => {
                    let (items, next) = self.braced(toks, i)?;
                    i = next;
                    groups.push(Group::Braced { col: t.col, items });
                }
                Tok::RBrace => return Err(self.err(K::Syntax, t.col, "unmatched `}`")),
                _ => {
                    let (e, next) = self.expr(toks, i)?;
                    groups.push(Group::Scalar(e));
                    i = next;
                }
            }
        }
        Ok(groups)
    }

    /// The values of the braces that open at `toks[i]`; returns them and the index after
    /// the closing brace.
    fn braced(
        &self,
        toks: &[Token<'a>],
        mut i: usize,
    ) -> Result<(Vec<Expr<'a>>, usize), ParseError> {
        let t = toks[i];
        let mut items = Vec::new();
        i += 1;
        loop {
            let Some(u) = toks.get(i) else {
                let col = toks
                    .last()
                    .map_or(t.col, |l| l.col + l.tok.text().chars().count());
                return Err(self.err(
                    K::Syntax,
                    col,
                    format!("expected `}}` to close the `{{` at column {}", t.col),
                ));
            };
            match u.tok {
                Tok::RBrace => {
                    i += 1;
                    break;
                }
                Tok::LBrace => {
                    return Err(self.err(K::Syntax, u.col, "unexpected `{`: arrays do not nest"))
                }
                _ => {
                    let (e, next) = self.expr(toks, i)?;
                    items.push(e);
                    i = next;
                }
            }
        }
        Ok((items, i))
    }

    /// A value at `toks[i]`: a word, or words joined by `|`.
    fn expr(&self, toks: &[Token<'a>], mut i: usize) -> Result<(Expr<'a>, usize), ParseError> {
        let t = toks[i];
        let Tok::Word(w) = t.tok else {
            return Err(self.err(
                K::Syntax,
                t.col,
                format!("unexpected `{}`; expected a value", t.tok.text()),
            ));
        };
        let mut e = Expr {
            col: t.col,
            terms: vec![(w, t.col)],
            pipe: None,
        };
        i += 1;
        while let Some(p) = toks.get(i).filter(|p| p.tok == Tok::Pipe) {
            e.pipe.get_or_insert(p.col);
            match toks.get(i + 1) {
                Some(Token {
                    tok: Tok::Word(w),
                    col,
                }) => e.terms.push((w, *col)),
                other => {
                    let col = other.map_or(p.col + 1, |o| o.col);
                    return Err(self.err(K::Syntax, col, "expected a value after `|`"));
                }
            }
            i += 2;
        }
        Ok((e, i))
    }

    /// Matches the written groups to the function's parameters.
    fn bind(
        &self,
        sig: &'static Signature,
        groups: &[Group<'a>],
        close_col: usize,
    ) -> Result<Vec<Arg>, ParseError> {
        let written = sig
            .params
            .iter()
            .filter(|p| !matches!(p, Param::Out(..)))
            .count();
        let count_msg = |found: usize| {
            let list: Vec<String> = sig
                .params
                .iter()
                .filter_map(|p| match p {
                    Param::Out(..) => None,
                    Param::Array(e, _) => Some(format!("{{{}…}}", Ty::of_elem(*e).c_name())),
                    Param::Memory(_) => Some("{values…}".to_string()),
                    Param::Memories(_) => Some("{{values…} …}".to_string()),
                    p => Some(Ty::of_param(*p).c_name().to_string()),
                })
                .collect();
            let outs = if written < sig.params.len() {
                " (its output array is not written in a stream)"
            } else {
                ""
            };
            format!(
                "{} takes {} argument{}{}{}, found {}{}",
                sig.name,
                written,
                if written == 1 { "" } else { "s" },
                if list.is_empty() { "" } else { ": " },
                list.join(" "),
                found,
                outs
            )
        };
        let mut args: Vec<Arg> = Vec::with_capacity(sig.params.len());
        let mut g = 0;
        // Arrays whose length is a later argument: (parameter, column, values).
        let mut by_arg: Vec<(usize, usize, usize)> = Vec::new();
        for (pi, p) in sig.params.iter().enumerate() {
            match *p {
                Param::Out(..) => args.push(Arg::Out(0)),
                Param::Memory(_) | Param::Memories(_) => {
                    let many = matches!(p, Param::Memories(_));
                    let blocks: Vec<&[Expr<'a>]> = match groups.get(g) {
                        Some(Group::Braced { items, .. }) if !many => vec![&items[..]],
                        Some(Group::Braced { items, .. }) if items.is_empty() => vec![],
                        Some(Group::Nested { blocks, .. }) if many => {
                            blocks.iter().map(|(_, b)| &b[..]).collect()
                        }
                        Some(other) => {
                            let what = if many {
                                "blocks of values, each in braces, all in braces: {{0 1 2} {2 3 0}}"
                            } else {
                                "its values in braces: {0 0 1  1 0 0}"
                            };
                            return Err(self.err(
                                K::Syntax,
                                other.col(),
                                format!(
                                    "argument {} of {} is client memory, written as {what}",
                                    g + 1,
                                    sig.name
                                ),
                            ));
                        }
                        None => return Err(self.err(K::WrongCount, close_col, count_msg(g))),
                    };
                    g += 1;
                    let record = super::memory::record(sig, &args, pi);
                    let mut mems = Vec::with_capacity(blocks.len());
                    for b in blocks {
                        let mut bytes = Vec::new();
                        for (k, e) in b.iter().enumerate() {
                            let elem = record[k % record.len()];
                            let v = match self.value(e, Ty::of_elem(elem), sig, pi)? {
                                Num::Int(v) => v as f64,
                                Num::Float { value, .. } => value,
                            };
                            super::memory::encode(elem, v, &mut bytes);
                        }
                        mems.push(crate::gl::ClientMemory::from_bytes(&bytes));
                    }
                    args.push(if many {
                        Arg::Memories(mems)
                    } else {
                        Arg::Memory(mems.pop().unwrap_or_default())
                    });
                }
                Param::Array(elem, Count::ByArg(_)) => {
                    let (items, col) = match groups.get(g) {
                        Some(Group::Braced { col, items }) => (items, *col),
                        Some(other) => {
                            return Err(self.err(
                                K::Syntax,
                                other.col(),
                                format!(
                                    "argument {} of {} is an array written in braces: {{1 2 3}}",
                                    g + 1,
                                    sig.name
                                ),
                            ))
                        }
                        None => return Err(self.err(K::WrongCount, close_col, count_msg(g))),
                    };
                    g += 1;
                    let mut vals = Vec::with_capacity(items.len());
                    for e in items {
                        vals.push(match self.value(e, Ty::of_elem(elem), sig, pi)? {
                            Num::Int(v) => v as f64,
                            Num::Float { value, .. } => value,
                        });
                    }
                    by_arg.push((pi, col, vals.len()));
                    args.push(Arg::Array(vals));
                }
                Param::Array(elem, _) => {
                    let (items, col): (Vec<&Expr<'a>>, usize) = match groups.get(g) {
                        Some(Group::Braced { col, items }) => {
                            g += 1;
                            (items.iter().collect(), *col)
                        }
                        Some(Group::Nested { col, .. }) => {
                            return Err(self.err(
                                K::Syntax,
                                *col,
                                "unexpected `{`: arrays do not nest",
                            ))
                        }
                        Some(Group::Scalar(e)) => {
                            let col = e.col;
                            let mut items = Vec::new();
                            while let Some(gr) = groups.get(g) {
                                match gr {
                                    Group::Scalar(e) => items.push(e),
                                    Group::Braced { col, .. } | Group::Nested { col, .. } => return Err(self.err(
                                        K::Syntax,
                                        *col,
                                        "unexpected `{`: the array's values are already under way",
                                    )),
                                }
                                g += 1;
                            }
                            (items, col)
                        }
                        None => (Vec::new(), close_col),
                    };
                    let ty = Ty::of_elem(elem);
                    let want = array_len(sig, &args, pi);
                    let ok = match want {
                        Some(n) => items.len() == n,
                        None => !items.is_empty(),
                    };
                    if !ok {
                        let what = match (want, sig.params.get(pi)) {
                            (Some(n), Some(Param::Array(_, Count::ByPname(pn)))) => format!(
                                "{} with {} takes {} value{}",
                                sig.name,
                                pname_text(&args, *pn),
                                n,
                                if n == 1 { "" } else { "s" }
                            ),
                            (Some(n), _) => format!(
                                "{} takes {} value{} in its array",
                                sig.name,
                                n,
                                if n == 1 { "" } else { "s" }
                            ),
                            (None, _) => {
                                format!("{} takes at least 1 value in its array", sig.name)
                            }
                        };
                        let col = if want.is_some_and(|n| items.len() > n) {
                            items[want.unwrap_or(0)].col
                        } else {
                            col
                        };
                        return Err(self.err(
                            K::WrongCount,
                            col,
                            format!("{what} ({}), found {}", ty.c_name(), items.len()),
                        ));
                    }
                    let mut vals = Vec::with_capacity(items.len());
                    for e in items {
                        vals.push(match self.value(e, ty, sig, pi)? {
                            Num::Int(v) => v as f64,
                            Num::Float { value, .. } => value,
                        });
                    }
                    args.push(Arg::Array(vals));
                }
                p => {
                    let ty = Ty::of_param(p);
                    let e = match groups.get(g) {
                        Some(Group::Scalar(e)) => e,
                        Some(Group::Braced { col, .. } | Group::Nested { col, .. }) => {
                            return Err(self.err(
                                K::Syntax,
                                *col,
                                format!(
                                    "unexpected `{{`: argument {} of {} is a single {}",
                                    g + 1,
                                    sig.name,
                                    ty.c_name()
                                ),
                            ))
                        }
                        None => return Err(self.err(K::WrongCount, close_col, count_msg(g))),
                    };
                    g += 1;
                    args.push(match self.value(e, ty, sig, pi)? {
                        Num::Int(v) if ty.is_float() => Arg::Float(v as f64),
                        Num::Int(v) => Arg::Int(v as i64),
                        Num::Float { value, .. } => Arg::Float(value),
                    });
                }
            }
        }
        if let Some(extra) = groups.get(g) {
            return Err(self.err(K::WrongCount, extra.col(), count_msg(groups.len())));
        }
        for (pi, col, n) in by_arg {
            let Some(Param::Array(_, Count::ByArg(ci))) = sig.params.get(pi) else {
                continue;
            };
            let want = match args.get(*ci) {
                Some(Arg::Int(v)) => *v,
                _ => continue,
            };
            // A negative count is GL's GL_INVALID_VALUE, not a stream error.
            if want >= 0 && want as usize != n {
                return Err(self.err(
                    K::WrongCount,
                    col,
                    format!(
                        "{} reads {want} value{} from argument {} (its count, argument {}), found {n}",
                        sig.name,
                        if want == 1 { "" } else { "s" },
                        pi + 1,
                        ci + 1
                    ),
                ));
            }
        }
        for pi in 0..sig.params.len() {
            if matches!(sig.params[pi], Param::Out(..)) {
                let n = out_len(sig, &args, pi);
                if sig.name == "glReadPixels" && n / 4 > MAX_READ_PIXELS {
                    return Err(self.err(
                        K::OutOfRange,
                        groups.get(2).map_or(close_col, Group::col),
                        format!(
                            "glReadPixels of {} pixels is too large for a stream (at most {MAX_READ_PIXELS})",
                            n / 4
                        ),
                    ));
                }
                args[pi] = Arg::Out(n);
            }
        }
        Ok(args)
    }

    /// Evaluates one written value for a parameter of type `ty`.
    fn value(&self, e: &Expr<'a>, ty: Ty, sig: &Signature, pi: usize) -> Result<Num, ParseError> {
        if let Some(pipe) = e.pipe {
            if ty != Ty::Bitfield {
                return Err(self.err(
                    K::Syntax,
                    pipe,
                    format!(
                        "`|` joins the bits of a GLbitfield; argument {} of {} is a {}",
                        pi + 1,
                        sig.name,
                        ty.c_name()
                    ),
                ));
            }
        }
        let mut acc: i128 = 0;
        for &(w, col) in &e.terms {
            let n = self.term(w, col, ty)?;
            if e.terms.len() == 1 {
                return Ok(n);
            }
            if let Num::Int(v) = n {
                acc |= v;
            }
        }
        Ok(Num::Int(acc))
    }

    fn term(&self, w: &str, col: usize, ty: Ty) -> Result<Num, ParseError> {
        let first = w.chars().next().unwrap_or(' ');
        let is_word = (first.is_alphabetic() || first == '_') && !matches!(w, "nan" | "inf");
        let n = if is_word {
            if w.starts_with("GLU_") {
                match crate::glu::glu_enum_value(w) {
                    Some(v) => Num::Int(i128::from(v)),
                    None => {
                        let near = suggest(w, crate::glu::GLU_ENUM_NAMES.iter().map(|(n, _)| *n));
                        return Err(self.err(
                            K::UnknownEnum,
                            col,
                            format!(
                                "unknown enum `{w}`; expected a GLU_ name or a number{}",
                                hint(near)
                            ),
                        ));
                    }
                }
            } else if w.starts_with("GL_") {
                match gl::enum_value(w) {
                    Some(v) => Num::Int(i128::from(v)),
                    None => {
                        let near = suggest(w, gl::all_enums().map(|e| e.name));
                        return Err(self.err(
                            K::UnknownEnum,
                            col,
                            format!(
                                "unknown enum `{w}`; expected a GL_ name or a number{}",
                                hint(near)
                            ),
                        ));
                    }
                }
            } else if ty.is_enumlike() {
                let near = suggest(&format!("GL_{w}"), gl::all_enums().map(|e| e.name))
                    .or_else(|| suggest(w, gl::all_enums().map(|e| e.name)));
                return Err(self.err(
                    K::UnknownEnum,
                    col,
                    format!(
                        "expected a GL_ name or a number for a {}, found `{w}`{}",
                        ty.c_name(),
                        hint(near)
                    ),
                ));
            } else {
                return Err(self.err(
                    K::BadNumber,
                    col,
                    format!("expected a number for a {}, found `{w}`", ty.c_name()),
                ));
            }
        } else {
            match parse_number(w) {
                Ok(n) => n,
                Err(NumErr::Malformed) => {
                    return Err(self.err(
                        K::BadNumber,
                        col,
                        format!(
                            "malformed number `{w}`; expected a C {} literal",
                            if ty.is_float() { "numeric" } else { "integer" }
                        ),
                    ))
                }
                Err(NumErr::Octal) => {
                    return Err(self.err(
                        K::BadNumber,
                        col,
                        format!(
                            "`{w}` would be an octal literal in C, which streams do not accept; \
                             write it in decimal or with 0x"
                        ),
                    ))
                }
                Err(NumErr::TooBig) => {
                    return Err(self.err(
                        K::OutOfRange,
                        col,
                        format!("`{w}` is out of range for a {}", ty.c_name()),
                    ))
                }
                Err(NumErr::Overflow) => {
                    return Err(self.err(
                        K::OutOfRange,
                        col,
                        format!("`{w}` overflows: it is out of range for a {}", ty.c_name()),
                    ))
                }
            }
        };
        match n {
            Num::Int(v) => {
                let (lo, hi) = ty.int_range();
                if v < lo || v > hi {
                    return Err(self.err(
                        K::OutOfRange,
                        col,
                        format!("`{w}` is out of range for a {} ({lo} to {hi})", ty.c_name()),
                    ));
                }
                Ok(n)
            }
            Num::Float { value, literal } => {
                if !ty.is_float() {
                    return Err(self.err(
                        K::BadNumber,
                        col,
                        format!(
                            "`{w}` is a floating-point value; a {} takes an integer{}",
                            ty.c_name(),
                            if ty.is_enumlike() {
                                " or a GL_ name"
                            } else {
                                ""
                            }
                        ),
                    ));
                }
                if literal && ty == Ty::Float && (value as f32).is_infinite() {
                    return Err(self.err(
                        K::OutOfRange,
                        col,
                        format!("`{w}` is out of range for a GLfloat"),
                    ));
                }
                Ok(n)
            }
        }
    }
}

/// How a pname argument reads in a message: its name, or its number.
fn pname_text(args: &[Arg], index: usize) -> String {
    match args.get(index) {
        Some(Arg::Int(v)) => u32::try_from(*v)
            .ok()
            .and_then(gl::enum_name)
            .map_or_else(|| v.to_string(), str::to_string),
        _ => "its pname".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn int_suffixes() {
        for ok in [
            "", "u", "U", "l", "L", "ul", "lu", "ULL", "llu", "LLU", "uLL",
        ] {
            assert!(is_int_suffix(ok), "{ok}");
        }
        for bad in ["uu", "lll", "x", "lul", "f", "lL"] {
            assert!(!is_int_suffix(bad), "{bad}");
        }
    }

    #[test]
    fn numbers() {
        assert_eq!(parse_number("0x1F").ok(), Some(Num::Int(31)));
        assert_eq!(parse_number("-12").ok(), Some(Num::Int(-12)));
        assert_eq!(parse_number("0").ok(), Some(Num::Int(0)));
        let f = |s: &str| match parse_number(s) {
            Ok(Num::Float { value, .. }) => Some(value),
            _ => None,
        };
        assert_eq!(f("1."), Some(1.0));
        assert_eq!(f(".5"), Some(0.5));
        assert_eq!(f("-2.5e-1"), Some(-0.25));
        assert_eq!(f("0.1f"), Some(f64::from(0.1f32)));
        assert_eq!(f("0.1"), Some(0.1));
        assert_eq!(f("1e3"), Some(1000.0));
        assert!(matches!(parse_number("010"), Err(NumErr::Octal)));
        assert!(matches!(parse_number("1e400"), Err(NumErr::Overflow)));
        assert!(matches!(parse_number("1e39f"), Err(NumErr::Overflow)));
        for bad in [
            "1.2.3", "e5", ".", "-", "1e", "0x", "0xg", "1x", "1.0u", "--1",
        ] {
            assert!(matches!(parse_number(bad), Err(NumErr::Malformed)), "{bad}");
        }
    }
}
