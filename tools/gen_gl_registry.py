#!/usr/bin/env python3
"""Generates src/gl/registry.rs: every GL 1.0-1.5 function (with its C prototype) and
every GL 1.x enumerant, from the Khronos registry's gl.xml.

    python3 tools/gen_gl_registry.py [--xml PATH_TO_gl.xml]

Without --xml the script downloads gl.xml of the pinned OpenGL-Registry commit below.
It also reads src/api/functions.rs (the functions minigl models) to mark each GL 1.x
function modelled or not; rerun it after adding a function there (the test
`registry_marks_exactly_the_modelled_functions` says when).

What counts as GL 1.x: the commands and enums the features GL_VERSION_1_0 ... 1_5
require, plus the GL_ARB_imaging subset, which the GL 1.2-1.5 gl.h declares.
Alias names (accepted when reading, never written): enum names whose value is a GL 1.x
value and which gl.xml marks as an alias of a GL 1.x name (`GL_CLIP_DISTANCE0` for
`GL_CLIP_PLANE0`), names of later core versions sharing a GL 1.x name's value and
group, and GL 1.x names with an `_EXT`/`_ARB` suffix of the same value
(`GL_FUNC_ADD_EXT`).
"""

import argparse
import os
import re
import sys
import urllib.request
import xml.etree.ElementTree as ET

REGISTRY_COMMIT = "a30033d3e812c9bf10094f1010374a6b15e192eb"
GL_XML_URL = (
    "https://raw.githubusercontent.com/KhronosGroup/OpenGL-Registry/"
    f"{REGISTRY_COMMIT}/xml/gl.xml"
)
VERSIONS = ["1.0", "1.1", "1.2", "1.3", "1.4", "1.5"]
LATER = ["2.0", "2.1", "3.0", "3.1", "3.2", "3.3", "4.0", "4.1", "4.2", "4.3", "4.4", "4.5", "4.6"]
IMAGING = "GL_ARB_imaging"
# Where a value has several GL 1.x names, the one written out (otherwise the earliest
# version's, then gl.xml's order).
PREFERRED = {
    "GL_LOGIC_OP",  # 0x0BF1, also GL_INDEX_LOGIC_OP
    "GL_POINT_SIZE_RANGE",  # 0x0B12, also GL_SMOOTH_POINT_SIZE_RANGE
    "GL_POINT_SIZE_GRANULARITY",
    "GL_LINE_WIDTH_RANGE",
    "GL_LINE_WIDTH_GRANULARITY",
}
RUST_KEYWORDS = {"type", "ref", "in", "fn", "mod", "match", "box", "move", "loop", "use", "impl"}

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_xml(path):
    if path:
        return ET.parse(path).getroot()
    with urllib.request.urlopen(GL_XML_URL) as r:
        return ET.fromstring(r.read())


def feature_items(root, name_attr, number=None):
    """(enum names, command names) a feature or extension requires, in order."""
    enums, cmds = [], []
    for feat in root.iter("feature" if number else "extension"):
        if feat.get("api", "gl") != "gl":
            continue
        if (number and feat.get("number") != number) or (not number and feat.get("name") != name_attr):
            continue
        for req in feat.iter("require"):
            if req.get("api", "gl") != "gl":
                continue
            for e in req.iter("enum"):
                enums.append(e.get("name"))
            for c in req.iter("command"):
                cmds.append(c.get("name"))
    return enums, cmds


def enum_defs(root):
    """name -> (value, groups, alias), in definition order (api gl or unspecified)."""
    defs = {}
    for block in root.iter("enums"):
        for e in block.iter("enum"):
            if e.get("api", "gl") != "gl":
                continue
            name = e.get("name")
            if name in defs:
                continue
            v = int(e.get("value"), 0)
            if v > 0xFFFFFFFF:
                continue
            groups = set(filter(None, (e.get("group") or "").split(",")))
            defs[name] = (v, groups, e.get("alias"))
    return defs


def c_text(elem):
    """The C text of a <proto> or <param>: its words with the name removed."""
    parts = [elem.text or ""]
    name = None
    for child in elem:
        if child.tag == "name":
            name = child.text
        else:
            parts.append(child.text or "")
        parts.append(child.tail or "")
    return " ".join("".join(parts).split()), name


def rust_type(c):
    """A C type of gl.xml (`const GLfloat *`, `void **`) as a Rust type path."""
    toks = re.findall(r"\*|[A-Za-z_][A-Za-z0-9_]*", c)
    base, const = None, False
    i = 0
    while i < len(toks) and toks[i] != "*":
        if toks[i] == "const":
            const = True
        else:
            base = toks[i]
        i += 1
    rust = "::core::ffi::c_void" if base in ("void", "GLvoid") else f"$crate::gl::types::{base}"
    pointee_const = const
    for t in toks[i:]:
        if t == "*":
            rust = ("*const " if pointee_const else "*mut ") + rust
            pointee_const = False
        elif t == "const":
            pointee_const = True
    if base == "void" and "*" not in toks:
        return "()"
    return rust


def commands(root):
    out = {}
    for cmd in (c for block in root.iter("commands") for c in block.iter("command")):
        ret, name = c_text(cmd.find("proto"))
        params = []
        for p in cmd.findall("param"):
            ctype, pname = c_text(p)
            params.append((ctype, pname, p.get("group")))
        out[name] = (ret, params)
    return out


def modelled_names():
    text = open(os.path.join(ROOT, "src/api/functions.rs")).read()
    return set(re.findall(r'^\s*\w+ "(gl[A-Za-z0-9]+)" \(', text, re.M))


def rust_param(name):
    return name + "_" if name in RUST_KEYWORDS else name


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--xml", help="path to gl.xml (default: download the pinned commit's)")
    ap.add_argument("--out", default=os.path.join(ROOT, "src/gl/registry.rs"))
    args = ap.parse_args()
    root = load_xml(args.xml)
    defs = enum_defs(root)
    cmds = commands(root)

    # GL 1.x functions and enums, each with the version that introduced it.
    fn_version, enum_version = {}, {}
    order_fns, order_enums = [], []
    for v in VERSIONS:
        es, cs = feature_items(root, None, v)
        for e in es:
            if e not in enum_version:
                enum_version[e] = v
                order_enums.append(e)
        for c in cs:
            if c not in fn_version:
                fn_version[c] = v
                order_fns.append(c)
    es, cs = feature_items(root, IMAGING)
    for e in es:
        if e not in enum_version:
            enum_version[e] = "imaging"
            order_enums.append(e)
    for c in cs:
        if c not in fn_version:
            fn_version[c] = "imaging"
            order_fns.append(c)

    gl1 = {n: defs[n] for n in order_enums}
    by_value = {}
    for n in order_enums:
        by_value.setdefault(gl1[n][0], []).append(n)
    rank = {v: i for i, v in enumerate(VERSIONS + ["imaging"])}
    primary = {}
    for value, names in by_value.items():
        pref = [n for n in names if n in PREFERRED]
        primary[value] = pref[0] if pref else min(names, key=lambda n: (rank[enum_version[n]], order_enums.index(n)))

    # Alias names.
    later = []
    for v in LATER:
        later += feature_items(root, None, v)[0]
    aliases = {}
    for name, (value, groups, alias) in defs.items():
        if name in gl1 or value not in by_value:
            continue
        targets = by_value[value]
        why = None
        if alias in targets:
            why = alias
        elif name in later and any(groups & gl1[t][1] for t in targets):
            why = next(t for t in targets if groups & gl1[t][1])
        else:
            m = re.fullmatch(r"(GL_\w+?)_(EXT|ARB)", name)
            if m and m.group(1) in targets:
                why = m.group(1)
        if why:
            aliases[name] = (value, why)

    modelled = modelled_names()
    out = []
    w = out.append
    w("//! Every GL 1.0-1.5 function and enumerant (and the GL_ARB_imaging subset that")
    w("//! GL 1.2-1.5's `gl.h` declares), GENERATED by `tools/gen_gl_registry.py` from the")
    w(f"//! Khronos OpenGL registry's `xml/gl.xml` (OpenGL-Registry commit {REGISTRY_COMMIT[:12]},")
    w("//! Apache-2.0). Do not edit by hand: rerun the script.")
    w("")
    w("use super::types::GLenum;")
    w("")
    w("/// Where a GL 1.x name comes from.")
    w("#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]")
    w("pub enum Origin {")
    w("    /// Introduced by this GL version (`\"1.0\"` ... `\"1.5\"`).")
    w("    Version(&'static str),")
    w("    /// The GL_ARB_imaging subset (GL 1.2-1.5, optional).")
    w("    Imaging,")
    w("    /// An extension of minigl's own (not from the registry).")
    w("    Minigl,")
    w("}")
    w("")
    w("/// A GL 1.x enumerant name.")
    w("#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]")
    w("pub struct EnumInfo {")
    w("    /// `GL_` name.")
    w("    pub name: &'static str,")
    w("    /// Value.")
    w("    pub value: GLenum,")
    w("    /// Where the name comes from; `None` for an alias of a GL 1.x name.")
    w("    pub origin: Option<Origin>,")
    w("    /// The name written for this value (the GL 1.x name for an alias; one name per")
    w("    /// value where GL 1.x has several, e.g. `GL_LOGIC_OP` for `GL_INDEX_LOGIC_OP`).")
    w("    pub primary: &'static str,")
    w("    /// Whether the registry lists the name as a `glGet` parameter (group `GetPName`).")
    w("    pub get_pname: bool,")
    w("}")
    w("")
    w("/// A GL 1.x function with its C prototype as the GL 1.5 headers declare it.")
    w("#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]")
    w("pub struct FunctionInfo {")
    w("    /// C name.")
    w("    pub name: &'static str,")
    w("    /// Where it comes from.")
    w("    pub origin: Origin,")
    w("    /// Return type, parameter types and names: `void glAccum(GLenum op, GLfloat value)`.")
    w("    pub prototype: &'static str,")
    w("    /// Whether minigl models it (it is in `for_each_gl_function!`).")
    w("    pub modelled: bool,")
    w("}")
    w("")

    def origin(v):
        return "Origin::Imaging" if v == "imaging" else f'Origin::Version("{v}")'

    w("macro_rules! gl1x_enum_consts {")
    w("    ($($name:ident = $value:expr;)*) => {")
    w("        $(")
    w("            #[doc = concat!(\"`\", stringify!($name), \"`\")]")
    w("            pub const $name: GLenum = $value;")
    w("        )*")
    w("    };")
    w("}")
    w("")
    w("gl1x_enum_consts! {")
    for n in order_enums:
        w(f"    {n} = 0x{gl1[n][0]:04X};")
    for n in sorted(aliases):
        w(f"    {n} = 0x{aliases[n][0]:04X};")
    w("}")
    w("")
    w("/// Every GL 1.x enumerant name, then the alias names, each with the name written for its value.")
    w("#[rustfmt::skip]")
    w("pub const GL1X_ENUMS: &[EnumInfo] = &[")
    for n in order_enums:
        v = gl1[n][0]
        gp = "true" if "GetPName" in gl1[n][1] else "false"
        w(f'    EnumInfo {{ name: "{n}", value: 0x{v:04X}, origin: Some({origin(enum_version[n])}), primary: "{primary[v]}", get_pname: {gp} }},')
    for n in sorted(aliases):
        v, _ = aliases[n]
        w(f'    EnumInfo {{ name: "{n}", value: 0x{v:04X}, origin: None, primary: "{primary[v]}", get_pname: false }},')
    w("];")
    w("")

    def prototype(name):
        ret, params = cmds[name]
        def decl(c, n):
            c = c.replace("*const*", "*const *")
            return f"{c}{n}" if c.endswith("*") else f"{c} {n}"
        ps = ", ".join(decl(c, p) for c, p, _ in params) or "void"
        return decl(ret, name) + f"({ps})"

    w("/// Every GL 1.x function, in the order of the versions that introduced them.")
    w("#[rustfmt::skip]")
    w("pub const GL1X_FUNCTIONS: &[FunctionInfo] = &[")
    for n in order_fns:
        w(f'    FunctionInfo {{ name: "{n}", origin: {origin(fn_version[n])}, prototype: "{prototype(n)}", modelled: {"true" if n in modelled else "false"} }},')
    w("];")
    w("")

    def entry(n):
        ret, params = cmds[n]
        ps = ", ".join(f"{rust_param(p)}: {rust_type(c)}" for c, p, _ in params)
        r = rust_type(ret)
        return f"{n} ({ps}) -> {r};"

    w("/// Calls `$m! { entries }` with every GL 1.x function, each `glName [modelled|unmodelled]")
    w("/// (param: RustType, ...) -> RustRet;`: the C types of its prototype as Rust FFI types")
    w("/// (`*const $crate::gl::types::GLfloat`, `*mut ::core::ffi::c_void`, `()` for `void`).")
    w("/// Tokens after the macro name (`for_each_gl1x_function!(m, a b)`) come first in the call.")
    w("#[macro_export]")
    w("macro_rules! for_each_gl1x_function {")
    w("    ($m:path $(, $($pre:tt)*)?) => {")
    w("        $m! {")
    w("            $($($pre)*)?")
    for n in order_fns:
        tag = "modelled" if n in modelled else "unmodelled"
        e = entry(n)
        name, rest = e.split(" ", 1)
        w(f"            {name} [{tag}] {rest}")
    w("        }")
    w("    };")
    w("}")
    w("")
    w("/// Calls `$m! { glName (param: RustType, ...) -> RustRet; }` once for each GL 1.x function")
    w("/// minigl does not model (types as in [`for_each_gl1x_function!`]), e.g. to declare a C")
    w("/// library's stubs.")
    w("#[macro_export]")
    w("macro_rules! for_each_unmodelled_gl_function {")
    w("    ($m:path) => {")
    w("        $crate::for_each_gl1x_function! { $crate::__gl1x_unmodelled_each, $m; }")
    w("    };")
    w("}")
    w("")
    w("#[doc(hidden)]")
    w("#[macro_export]")
    w("macro_rules! __gl1x_unmodelled_each {")
    w("    ($m:path; $($name:ident [$tag:ident] ($($p:ident : $t:ty),*) -> $r:ty;)*) => {")
    w("        $($crate::__gl1x_if_unmodelled! { $m [$tag] $name ($($p: $t),*) -> $r; })*")
    w("    };")
    w("}")
    w("")
    w("#[doc(hidden)]")
    w("#[macro_export]")
    w("macro_rules! __gl1x_if_unmodelled {")
    w("    ($m:path [unmodelled] $($rest:tt)*) => {")
    w("        $m! { $($rest)* }")
    w("    };")
    w("    ($m:path [modelled] $($rest:tt)*) => {};")
    w("}")
    text = "\n".join(out) + "\n"
    with open(args.out, "w") as f:
        f.write(text)
    print(
        f"{args.out}: {len(order_fns)} functions ({sum(n in modelled for n in order_fns)} modelled), "
        f"{len(order_enums)} enums, {len(aliases)} alias names",
        file=sys.stderr,
    )


if __name__ == "__main__":
    main()
