//! Parser of the lecture's scene (`.scn`) and object (`.des`) files.
//!
//! Both are sequences of items separated by white space and/or a comma; `//`
//! starts a comment to the end of the line. Points are written `(x, y, z)` and
//! polygons `count, (i0, i1, …)`; the parentheses are required. Between two items
//! at most one comma may stand (`1,,2` is an error: an empty value), none directly
//! after `(` or before `)`. An object file name is one item: a run of characters
//! other than white space, `,`, `(`, `)` and `//`.

use super::{Light, Material, Object, Scene, SceneError, Transform, View};
use glam::DVec3;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Open,
    Close,
    Comma,
    Word,
}

#[derive(Clone, Copy, Debug)]
struct Tok<'a> {
    kind: Kind,
    text: &'a str,
    line: usize,
    col: usize,
}

/// Splits `text` into tokens; returns them and the position just after the last
/// one (where "end of file" is reported).
fn lex(text: &str) -> (Vec<Tok<'_>>, (usize, usize)) {
    let mut toks = Vec::new();
    let (mut line, mut col) = (1usize, 1usize);
    let mut end = (1usize, 1usize);
    let mut chars = text.char_indices().peekable();
    while let Some(&(i, c)) = chars.peek() {
        if c == '\n' {
            chars.next();
            line += 1;
            col = 1;
        } else if c.is_whitespace() {
            chars.next();
            col += 1;
        } else if text[i..].starts_with("//") {
            while let Some(&(_, c)) = chars.peek() {
                if c == '\n' {
                    break;
                }
                chars.next();
            }
        } else if c == ',' || c == '(' || c == ')' {
            chars.next();
            let kind = match c {
                ',' => Kind::Comma,
                '(' => Kind::Open,
                _ => Kind::Close,
            };
            toks.push(Tok {
                kind,
                text: &text[i..i + 1],
                line,
                col,
            });
            col += 1;
            end = (line, col);
        } else {
            let (start, start_col) = (i, col);
            let mut stop = text.len();
            while let Some(&(j, c)) = chars.peek() {
                if c.is_whitespace()
                    || c == ','
                    || c == '('
                    || c == ')'
                    || text[j..].starts_with("//")
                {
                    stop = j;
                    break;
                }
                chars.next();
                col += 1;
            }
            toks.push(Tok {
                kind: Kind::Word,
                text: &text[start..stop],
                line,
                col: start_col,
            });
            end = (line, col);
        }
    }
    (toks, end)
}

/// A position in the file, for errors found after reading a value.
#[derive(Clone, Copy, Debug)]
struct Pos {
    line: usize,
    col: usize,
}

struct Parser<'a> {
    file: &'a Path,
    toks: Vec<Tok<'a>>,
    next: usize,
    eof: (usize, usize),
}

fn is_decimal(s: &str) -> bool {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let int_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    let mut digits = i - int_start;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        let frac_start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        digits += i - frac_start;
    }
    if digits == 0 {
        return false;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        let exp_start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        if i == exp_start {
            return false;
        }
    }
    i == b.len()
}

impl<'a> Parser<'a> {
    fn new(file: &'a Path, text: &'a str) -> Parser<'a> {
        let (toks, eof) = lex(text);
        Parser {
            file,
            toks,
            next: 0,
            eof,
        }
    }

    fn error(&self, pos: Pos, message: String) -> SceneError {
        SceneError {
            file: self.file.to_path_buf(),
            line: pos.line,
            col: pos.col,
            message,
        }
    }

    /// Position of the next token (or of the end of the file).
    fn here(&self) -> Pos {
        match self.toks.get(self.next) {
            Some(t) => Pos {
                line: t.line,
                col: t.col,
            },
            None => Pos {
                line: self.eof.0,
                col: self.eof.1,
            },
        }
    }

    fn found(&self) -> String {
        match self.toks.get(self.next) {
            Some(t) => format!("'{}'", t.text),
            None => "end of file".to_string(),
        }
    }

    fn expected(&self, what: &str) -> SceneError {
        self.error(
            self.here(),
            format!("expected {what}, found {}", self.found()),
        )
    }

    /// Skips the one comma allowed between two items (not after `(`, not first).
    fn separator(&mut self) {
        if self.next == 0 {
            return;
        }
        let prev = self.toks[self.next - 1].kind;
        if prev != Kind::Open && self.toks.get(self.next).map(|t| t.kind) == Some(Kind::Comma) {
            self.next += 1;
        }
    }

    fn word(&mut self, what: &str) -> Result<(&'a str, Pos), SceneError> {
        self.separator();
        match self.toks.get(self.next) {
            Some(t) if t.kind == Kind::Word => {
                let pos = self.here();
                self.next += 1;
                Ok((t.text, pos))
            }
            _ => Err(self.expected(what)),
        }
    }

    fn number(&mut self, what: &str) -> Result<(f64, Pos), SceneError> {
        self.separator();
        let pos = self.here();
        match self.toks.get(self.next) {
            Some(t) if t.kind == Kind::Word && is_decimal(t.text) => {
                let v: f64 = t.text.parse().map_err(|_| self.expected(what))?;
                if !v.is_finite() {
                    return Err(self.error(
                        pos,
                        format!("{what}: '{}' is out of range for a number", t.text),
                    ));
                }
                self.next += 1;
                Ok((v, pos))
            }
            _ => Err(self.expected(&format!("{what} (a number)"))),
        }
    }

    fn integer(&mut self, what: &str) -> Result<(usize, Pos), SceneError> {
        self.separator();
        let pos = self.here();
        let digits = |t: &Tok<'a>| {
            let d = t.text.strip_prefix('+').unwrap_or(t.text);
            (t.kind == Kind::Word && !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
                .then_some(d)
        };
        match self.toks.get(self.next) {
            Some(t) if digits(t).is_some() => {
                let digits = digits(t).unwrap_or_default();
                let v: usize = digits
                    .parse()
                    .map_err(|_| self.error(pos, format!("{what}: '{}' is too large", t.text)))?;
                self.next += 1;
                Ok((v, pos))
            }
            _ => Err(self.expected(&format!("{what} (a non-negative integer)"))),
        }
    }

    /// The kind of the token after the next one, skipping separator commas.
    fn kind_after_next(&self) -> Option<Kind> {
        let mut i = self.next;
        if self.toks.get(i).map(|t| t.kind) == Some(Kind::Comma) {
            i += 1;
        }
        i += 1;
        if self.toks.get(i).map(|t| t.kind) == Some(Kind::Comma) {
            i += 1;
        }
        self.toks.get(i).map(|t| t.kind)
    }

    fn punct(&mut self, kind: Kind, what: &str) -> Result<(), SceneError> {
        if kind == Kind::Open {
            self.separator();
        }
        if kind == Kind::Close
            && self.toks.get(self.next).map(|t| t.kind) == Some(Kind::Comma)
            && self
                .toks
                .get(self.next + 1)
                .is_some_and(|t| t.kind != Kind::Close)
        {
            // `(0, 1, 2, 3)` after three values: report the extra value.
            self.next += 1;
            let e = self.expected(what);
            self.next -= 1;
            return Err(e);
        }
        match self.toks.get(self.next) {
            Some(t) if t.kind == kind => {
                self.next += 1;
                Ok(())
            }
            _ => Err(self.expected(what)),
        }
    }

    fn end(&mut self, after: &str) -> Result<(), SceneError> {
        if self.next < self.toks.len() {
            // Report what follows a separator comma, or the comma if it is last.
            if self.toks[self.next].kind == Kind::Comma && self.next + 1 < self.toks.len() {
                self.next += 1;
            }
            return Err(self.expected(&format!("end of file after {after}")));
        }
        Ok(())
    }

    /// A number that must satisfy `ok`; `rule` says what the range is.
    fn checked(
        &mut self,
        what: &str,
        ok: impl Fn(f64) -> bool,
        rule: &str,
    ) -> Result<f64, SceneError> {
        let (v, pos) = self.number(what)?;
        if ok(v) {
            Ok(v)
        } else {
            Err(self.error(pos, format!("{what} must be {rule}, found {v}")))
        }
    }

    fn triple(&mut self, what: [&str; 3]) -> Result<[f64; 3], SceneError> {
        Ok([
            self.number(what[0])?.0,
            self.number(what[1])?.0,
            self.number(what[2])?.0,
        ])
    }
}

/// The contents of a `.des` file.
struct Des {
    points: Vec<DVec3>,
    polygons: Vec<Vec<usize>>,
    material: Material,
}

fn parse_des_raw(text: &str, file: &Path) -> Result<Des, SceneError> {
    let mut p = Parser::new(file, text);
    let (num_pts, _) = p.integer("the number of points")?;
    let (num_polys, _) = p.integer("the number of polygons")?;
    // Counts come from the file: reserve no more than the tokens could hold.
    let mut points = Vec::with_capacity(num_pts.min(p.toks.len()));
    for i in 1..=num_pts {
        let nth = format!("point {i} of {num_pts}");
        p.punct(Kind::Open, &format!("'(' starting {nth}"))?;
        let x = p.number(&format!("x of {nth}"))?.0;
        let y = p.number(&format!("y of {nth}"))?.0;
        let z = p.number(&format!("z of {nth}"))?.0;
        p.punct(Kind::Close, &format!("')' closing {nth}"))?;
        points.push(DVec3::new(x, y, z));
    }
    if p.toks.get(p.next).map(|t| t.kind) == Some(Kind::Open)
        || (p.toks.get(p.next).map(|t| t.kind) == Some(Kind::Comma)
            && p.toks.get(p.next + 1).map(|t| t.kind) == Some(Kind::Open))
    {
        p.separator();
        return Err(p.error(
            p.here(),
            format!("expected the polygons, found another point: more than the {num_pts} points declared"),
        ));
    }
    let mut polygons = Vec::with_capacity(num_polys.min(p.toks.len()));
    for j in 1..=num_polys {
        let nth = format!("polygon {j} of {num_polys}");
        let (count, pos) = p.integer(&format!("the vertex count of {nth}"))?;
        if count < 3 {
            return Err(p.error(
                pos,
                format!("{nth} has {count} vertices; a polygon needs at least 3"),
            ));
        }
        p.punct(Kind::Open, &format!("'(' starting the indices of {nth}"))?;
        let mut indices = Vec::with_capacity(count.min(p.toks.len()));
        for k in 1..=count {
            let (index, pos) = p.integer(&format!("vertex index {k} of {count} of {nth}"))?;
            if index >= num_pts {
                return Err(p.error(
                    pos,
                    format!(
                        "vertex index {index} of {nth} is out of range: the object has \
                         {num_pts} points, indices 0 to {}",
                        num_pts as i64 - 1
                    ),
                ));
            }
            indices.push(index);
        }
        p.punct(
            Kind::Close,
            &format!("')' closing the {count} vertex indices of {nth}"),
        )?;
        polygons.push(indices);
    }
    if p.kind_after_next() == Some(Kind::Open) {
        p.separator();
        return Err(p.error(
            p.here(),
            format!(
                "expected the diffuse coefficient kr, found another polygon: more than the \
                 {num_polys} polygons declared"
            ),
        ));
    }
    let unit = |v: f64| (0.0..=1.0).contains(&v);
    let kr = p.checked("the diffuse coefficient kr", unit, "in [0, 1]")?;
    let kg = p.checked("the diffuse coefficient kg", unit, "in [0, 1]")?;
    let kb = p.checked("the diffuse coefficient kb", unit, "in [0, 1]")?;
    let ks = p.checked("the specular coefficient ks", unit, "in [0, 1]")?;
    let n = p.checked("the specular exponent n", |v| v >= 0.0, ">= 0")?;
    p.end("the specular exponent")?;
    Ok(Des {
        points,
        polygons,
        material: Material { kr, kg, kb, ks, n },
    })
}

/// Decodes UTF-8, reporting the first invalid byte at its line and column.
fn decode(bytes: &[u8], file: &Path) -> Result<String, SceneError> {
    match std::str::from_utf8(bytes) {
        Ok(s) => Ok(s.to_string()),
        Err(e) => {
            let valid = std::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or_default();
            let line = valid.matches('\n').count() + 1;
            let col = valid.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            Err(SceneError {
                file: file.to_path_buf(),
                line,
                col,
                message: "the file is not valid UTF-8 text".to_string(),
            })
        }
    }
}

/// Parses the text of a `.des` object file named `file` (used in errors and as
/// the object's name); the object gets the identity transform.
pub fn parse_des(text: &str, file: &Path) -> Result<Object, SceneError> {
    let des = parse_des_raw(text, file)?;
    Ok(Object::new(
        file.display().to_string(),
        des.points,
        des.polygons,
        des.material,
        Transform::IDENTITY,
    ))
}

/// Parses the text of a `.scn` scene file named `file`. Each object file name is
/// resolved relative to `file`'s folder and read with `read` (which returns its
/// bytes); an object file that cannot be read is an error at its name.
pub fn parse_scene(
    text: &str,
    file: &Path,
    mut read: impl FnMut(&Path) -> std::io::Result<Vec<u8>>,
) -> Result<Scene, SceneError> {
    let mut p = Parser::new(file, text);
    let positive = |v: f64| v > 0.0;
    let scrn_dist = p.checked("the screen distance scrn_dist", positive, "> 0")?;
    let rho = p.checked("the eye distance rho", positive, "> 0")?;
    let theta = p.number("the view angle theta")?.0;
    let phi = p.number("the view angle phi")?.0;
    let view = View {
        scrn_dist,
        rho,
        theta,
        phi,
    };
    let (num_objs, _) = p.integer("the number of objects")?;
    let folder = file.parent().unwrap_or_else(|| Path::new(""));
    let mut objects = Vec::with_capacity(num_objs.min(p.toks.len()));
    for i in 1..=num_objs {
        let nth = format!("object {i} of {num_objs}");
        let (name, pos) = p.word(&format!("the file name of {nth}"))?;
        let path: PathBuf = folder.join(name);
        let bytes = read(&path).map_err(|e| {
            p.error(
                pos,
                format!("cannot read object file '{name}' ({}): {e}", path.display()),
            )
        })?;
        let des = parse_des_raw(&decode(&bytes, &path)?, &path)?;
        let scale = p.triple([
            &format!("the x scale of {nth}"),
            &format!("the y scale of {nth}"),
            &format!("the z scale of {nth}"),
        ])?;
        let rotate = p.triple([
            &format!("the rotation about x of {nth}"),
            &format!("the rotation about y of {nth}"),
            &format!("the rotation about z of {nth}"),
        ])?;
        let translate = p.triple([
            &format!("the x translation of {nth}"),
            &format!("the y translation of {nth}"),
            &format!("the z translation of {nth}"),
        ])?;
        objects.push(Object::new(
            name.to_string(),
            des.points,
            des.polygons,
            des.material,
            Transform {
                scale,
                rotate,
                translate,
            },
        ));
    }
    let (num_lights, _) = p.integer("the number of light sources")?;
    let mut lights = Vec::with_capacity(num_lights.min(p.toks.len()));
    for i in 1..=num_lights {
        let nth = format!("light {i} of {num_lights}");
        let x = p.number(&format!("x of {nth}"))?.0;
        let y = p.number(&format!("y of {nth}"))?.0;
        let z = p.number(&format!("z of {nth}"))?.0;
        let ip = p.checked(&format!("the intensity of {nth}"), |v| v >= 0.0, ">= 0")?;
        lights.push(Light { x, y, z, ip });
    }
    let ia = p.checked("the ambient intensity", |v| v >= 0.0, ">= 0")?;
    p.end("the ambient intensity")?;
    Ok(Scene::new(view, objects, lights, ia))
}

/// Reads and parses the scene file at `path` and its object files.
pub(super) fn load_scene(path: &Path) -> Result<Scene, SceneError> {
    let bytes = std::fs::read(path).map_err(|e| SceneError {
        file: path.to_path_buf(),
        line: 0,
        col: 0,
        message: format!("cannot read scene file: {e}"),
    })?;
    let text = decode(&bytes, path)?;
    parse_scene(&text, path, |p| std::fs::read(p))
}
