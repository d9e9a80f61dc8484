//! Per-fragment operations (GL 1.5 chapter 4.1): scissor (by restricting the raster
//! rectangle), depth test, blending, colour and depth write masks.
//!
//! The choices are monomorphized: [`DepthTest`] and [`Blend`] implementations are
//! zero-sized types picked once per draw, so the per-pixel loop does not branch on GL
//! state. Blending works on 8-bit values as llvmpipe does for RGBA8 targets
//! (`x * y / 255` in llvmpipe's integer approximation, [`mul_norm`]), which GL 1.5
//! section 4.1.7 permits ("blending computations are treated as if carried out in
//! floating point"; the result is rounded to 8 bits).

use crate::framebuffer::DEPTH_MAX;
use crate::gl::*;

/// A depth comparison (GL 1.5 section 4.1.5, Table 4.2): passes when `incoming OP stored`.
pub trait DepthTest: Copy {
    /// Whether the test is on at all (when off, depth is neither tested nor written).
    const ENABLED: bool;
    /// The comparison.
    fn pass(incoming: u32, stored: u32) -> bool;
}

macro_rules! depth_tests {
    ($($name:ident => |$a:ident, $b:ident| $e:expr;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`")]
        #[derive(Clone, Copy, Debug)]
        pub struct $name;
        impl DepthTest for $name {
            const ENABLED: bool = true;
            #[inline(always)]
            fn pass($a: u32, $b: u32) -> bool { $e }
        }
    )*};
}

depth_tests! {
    Never => |_a, _b| false;
    Less => |a, b| a < b;
    Equal => |a, b| a == b;
    Lequal => |a, b| a <= b;
    Greater => |a, b| a > b;
    NotEqual => |a, b| a != b;
    Gequal => |a, b| a >= b;
    Always => |_a, _b| true;
}

/// Depth test disabled (GL 1.5 section 4.1.5: no test, no depth write).
#[derive(Clone, Copy, Debug)]
pub struct NoDepth;
impl DepthTest for NoDepth {
    const ENABLED: bool = false;
    #[inline(always)]
    fn pass(_: u32, _: u32) -> bool {
        true
    }
}

/// Fragment depth in [0, 1] to the stored 24-bit value, rounded to nearest (llvmpipe;
/// GL 1.5 section 2.11.1 leaves the conversion's rounding to the implementation).
#[inline(always)]
pub fn depth_to_fixed(z: f32) -> u32 {
    // Clamped with compare-selects (NaN and -0 give +0, which converts as 0 does).
    let z = if z > 0.0 { z } else { 0.0 };
    let z = if z < 1.0 { z } else { 1.0 };
    let p = z * DEPTH_MAX as f32;
    // Round half to even without a libm call (so that spans vectorize): below 2^23,
    // adding 2^23 leaves the rounded integer in the mantissa; from 2^23 on, f32 holds
    // only integers and the value is its own rounding.
    let big = p >= TWO_23;
    let q = if big { p } else { p + TWO_23 };
    q.to_bits() - TWO_23_BITS + if big { 1 << 23 } else { 0 }
}

/// 2^23: from here on every f32 is an integer.
const TWO_23: f32 = 8_388_608.0;
/// The bit pattern of 2^23 (the integer k < 2^23 added to it sits in the mantissa).
const TWO_23_BITS: u32 = 0x4B00_0000;

/// Colour in [0, 1] to 8 bits, rounded to nearest (llvmpipe's float-to-unorm conversion).
#[inline(always)]
pub fn color_to_u8(c: f32) -> u8 {
    color_to_unorm8(c) as u8
}

/// [`color_to_u8`] as a `u32` in 0..=255, branch-free (the form span loops vectorize).
#[inline(always)]
pub fn color_to_unorm8(c: f32) -> u32 {
    let c = if c > 0.0 { c } else { 0.0 };
    let c = if c < 1.0 { c } else { 1.0 };
    // c * 255 is in [0, 255]: adding 2^23 rounds it half to even into the mantissa.
    (c * 255.0 + TWO_23).to_bits() - TWO_23_BITS
}

/// Packs RGBA in [0, 1] into RGBA8 (R in the low byte), as [`color_to_u8`] rounds.
#[inline(always)]
pub fn pack_color(c: [f32; 4]) -> u32 {
    color_to_unorm8(c[0])
        | color_to_unorm8(c[1]) << 8
        | color_to_unorm8(c[2]) << 16
        | color_to_unorm8(c[3]) << 24
}

/// `a * b / 255` as llvmpipe's 8-bit blend computes it (gallivm's `lp_build_mul_norm`:
/// `(ab + (ab >> 8) + 128) >> 8`). It is the rounded quotient for all but 24 of the
/// 65,536 pairs, where it is one lower (173 × 241 / 255 = 163.50 gives 163).
#[inline(always)]
fn mul_norm(a: u32, b: u32) -> u32 {
    let ab = a * b;
    (ab + (ab >> 8) + 128) >> 8
}

/// A blend factor (GL 1.5 Table 4.1), resolved per draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Factor {
    /// `GL_ZERO`
    Zero,
    /// `GL_ONE`
    One,
    /// `GL_SRC_COLOR`
    SrcColor,
    /// `GL_ONE_MINUS_SRC_COLOR`
    OneMinusSrcColor,
    /// `GL_DST_COLOR`
    DstColor,
    /// `GL_ONE_MINUS_DST_COLOR`
    OneMinusDstColor,
    /// `GL_SRC_ALPHA`
    SrcAlpha,
    /// `GL_ONE_MINUS_SRC_ALPHA`
    OneMinusSrcAlpha,
    /// `GL_DST_ALPHA`
    DstAlpha,
    /// `GL_ONE_MINUS_DST_ALPHA`
    OneMinusDstAlpha,
    /// `GL_SRC_ALPHA_SATURATE`
    SrcAlphaSaturate,
    /// `GL_CONSTANT_COLOR` (GL 1.4, `glBlendColor`)
    ConstantColor,
    /// `GL_ONE_MINUS_CONSTANT_COLOR`
    OneMinusConstantColor,
    /// `GL_CONSTANT_ALPHA`
    ConstantAlpha,
    /// `GL_ONE_MINUS_CONSTANT_ALPHA`
    OneMinusConstantAlpha,
}

impl Factor {
    /// The factor for a GL enum (valid as a source or destination factor, as Mesa's GL
    /// 4.5 compatibility context accepts them), `None` for any other value.
    pub fn from_gl(e: GLenum) -> Option<Factor> {
        Some(match e {
            GL_ZERO => Factor::Zero,
            GL_ONE => Factor::One,
            GL_SRC_COLOR => Factor::SrcColor,
            GL_ONE_MINUS_SRC_COLOR => Factor::OneMinusSrcColor,
            GL_DST_COLOR => Factor::DstColor,
            GL_ONE_MINUS_DST_COLOR => Factor::OneMinusDstColor,
            GL_SRC_ALPHA => Factor::SrcAlpha,
            GL_ONE_MINUS_SRC_ALPHA => Factor::OneMinusSrcAlpha,
            GL_DST_ALPHA => Factor::DstAlpha,
            GL_ONE_MINUS_DST_ALPHA => Factor::OneMinusDstAlpha,
            GL_SRC_ALPHA_SATURATE => Factor::SrcAlphaSaturate,
            GL_CONSTANT_COLOR => Factor::ConstantColor,
            GL_ONE_MINUS_CONSTANT_COLOR => Factor::OneMinusConstantColor,
            GL_CONSTANT_ALPHA => Factor::ConstantAlpha,
            GL_ONE_MINUS_CONSTANT_ALPHA => Factor::OneMinusConstantAlpha,
            _ => return None,
        })
    }

    /// Whether the factor reads the blend colour.
    pub fn is_constant(self) -> bool {
        matches!(
            self,
            Factor::ConstantColor
                | Factor::OneMinusConstantColor
                | Factor::ConstantAlpha
                | Factor::OneMinusConstantAlpha
        )
    }

    /// The 8-bit weights of the four channels for source `s`, destination `d` and
    /// constant `c` (the blend colour).
    #[inline(always)]
    fn weights(self, s: [u32; 4], d: [u32; 4], c: [u32; 4]) -> [u32; 4] {
        match self {
            Factor::Zero => [0; 4],
            Factor::One => [255; 4],
            Factor::SrcColor => s,
            Factor::OneMinusSrcColor => s.map(|v| 255 - v),
            Factor::DstColor => d,
            Factor::OneMinusDstColor => d.map(|v| 255 - v),
            Factor::SrcAlpha => [s[3]; 4],
            Factor::OneMinusSrcAlpha => [255 - s[3]; 4],
            Factor::DstAlpha => [d[3]; 4],
            Factor::OneMinusDstAlpha => [255 - d[3]; 4],
            Factor::SrcAlphaSaturate => {
                let f = s[3].min(255 - d[3]);
                [f, f, f, 255]
            }
            Factor::ConstantColor => c,
            Factor::OneMinusConstantColor => c.map(|v| 255 - v),
            Factor::ConstantAlpha => [c[3]; 4],
            Factor::OneMinusConstantAlpha => [255 - c[3]; 4],
        }
    }
}

/// What a fragment's colour does to the stored one: alpha test, then logic op or
/// blending (GL 1.5 sections 4.1.4, 4.1.7, 4.1.10). Implementations are chosen per draw;
/// [`Replace`] and [`BlendFunc`] cover the common states, [`FragmentOps`] the rest.
pub trait Blend: Copy {
    /// Whether [`Blend::keep`] can reject a fragment (an alpha test). When false, the
    /// test is compiled out of the pixel loops.
    const TESTS: bool = false;
    /// Whether a fragment of colour `src` (RGBA8, R in the low byte) survives the alpha
    /// test; a rejected fragment writes neither colour nor depth.
    #[inline(always)]
    fn keep(&self, _src: u32) -> bool {
        true
    }
    /// The colour to store for incoming `src` over stored `dst` (both RGBA8 as u32, R in the low byte).
    fn apply(&self, src: u32, dst: u32) -> u32;
}

/// Blending disabled: the fragment replaces the stored colour.
#[derive(Clone, Copy, Debug)]
pub struct Replace;
impl Blend for Replace {
    #[inline(always)]
    fn apply(&self, src: u32, _dst: u32) -> u32 {
        src
    }
}

/// `GL_BLEND` with `glBlendFunc(src, dst)`, the same factors for colour and alpha, no
/// constant colour and `GL_FUNC_ADD` (GL 1.5 section 4.1.7): the GL 1.1 blend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendFunc {
    /// Source factor.
    pub src: Factor,
    /// Destination factor.
    pub dst: Factor,
}

#[inline(always)]
fn unpack(c: u32) -> [u32; 4] {
    [c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF, c >> 24]
}

impl Blend for BlendFunc {
    #[inline(always)]
    fn apply(&self, src: u32, dst: u32) -> u32 {
        let s = unpack(src);
        let d = unpack(dst);
        let fs = self.src.weights(s, d, [0; 4]);
        let fd = self.dst.weights(s, d, [0; 4]);
        let mut out = 0;
        for i in 0..4 {
            let v = (mul_norm(s[i], fs[i]) + mul_norm(d[i], fd[i])).min(255);
            out |= v << (8 * i);
        }
        out
    }
}

/// A blend equation (GL 1.5 section 4.1.7, `glBlendEquation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Equation {
    /// `GL_FUNC_ADD`: `s·fs + d·fd`, saturated.
    Add,
    /// `GL_FUNC_SUBTRACT`: `s·fs - d·fd`, clamped at 0.
    Subtract,
    /// `GL_FUNC_REVERSE_SUBTRACT`: `d·fd - s·fs`, clamped at 0.
    ReverseSubtract,
    /// `GL_MIN`: `min(s, d)`, the factors unused.
    Min,
    /// `GL_MAX`: `max(s, d)`.
    Max,
}

impl Equation {
    /// The equation for a `glBlendEquation` mode.
    pub fn from_gl(mode: GLenum) -> Option<Equation> {
        Some(match mode {
            GL_FUNC_ADD => Equation::Add,
            GL_FUNC_SUBTRACT => Equation::Subtract,
            GL_FUNC_REVERSE_SUBTRACT => Equation::ReverseSubtract,
            GL_MIN => Equation::Min,
            GL_MAX => Equation::Max,
            _ => return None,
        })
    }
}

/// Any blend: separate colour and alpha factors, an equation, the blend colour.
/// llvmpipe blends RGBA8 in 8-bit fixed point: each term `x·f/255` rounded, then added
/// (saturating) or subtracted (clamped at 0); `GL_MIN`/`GL_MAX` compare the colours
/// themselves (Mesa sets both factors to `GL_ONE` for them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendEq {
    /// Source and destination factors of R, G, B.
    pub rgb: [Factor; 2],
    /// Source and destination factors of A.
    pub alpha: [Factor; 2],
    /// The equation (the same for colour and alpha in GL 1.x).
    pub equation: Equation,
    /// `GL_BLEND_COLOR` in 8 bits (as llvmpipe converts it, [`blend_color_to_u8`]).
    pub constant: [u32; 4],
}

impl BlendEq {
    #[inline(always)]
    fn apply(&self, src: u32, dst: u32) -> u32 {
        let s = unpack(src);
        let d = unpack(dst);
        let c = self.constant;
        let ws = self.rgb[0].weights(s, d, c);
        let wd = self.rgb[1].weights(s, d, c);
        let was = self.alpha[0].weights(s, d, c)[3];
        let wad = self.alpha[1].weights(s, d, c)[3];
        let mut out = 0;
        for i in 0..4 {
            let (fs, fd) = if i == 3 { (was, wad) } else { (ws[i], wd[i]) };
            let (ts, td) = (mul_norm(s[i], fs), mul_norm(d[i], fd));
            let v = match self.equation {
                Equation::Add => (ts + td).min(255),
                Equation::Subtract => ts.saturating_sub(td),
                Equation::ReverseSubtract => td.saturating_sub(ts),
                Equation::Min => s[i].min(d[i]),
                Equation::Max => s[i].max(d[i]),
            };
            out |= v << (8 * i);
        }
        out
    }
}

/// `glBlendColor`'s value in 8 bits as llvmpipe stores it (`float_to_ubyte`: clamped,
/// then `c · 255/256 + 2^15` in single precision, whose low 8 bits are the result).
pub fn blend_color_to_u8(c: f32) -> u32 {
    if c.is_nan() || c <= 0.0 {
        0
    } else if c >= 1.0 {
        255
    } else {
        (c * (255.0 / 256.0) + 32768.0).to_bits() & 0xFF
    }
}

/// A logic op (GL 1.5 Table 4.5) on the bits of source and destination.
#[inline(always)]
pub fn logic_op(op: GLenum, s: u32, d: u32) -> u32 {
    match op {
        GL_CLEAR => 0,
        GL_AND => s & d,
        GL_AND_REVERSE => s & !d,
        GL_COPY => s,
        GL_AND_INVERTED => !s & d,
        GL_NOOP => d,
        GL_XOR => s ^ d,
        GL_OR => s | d,
        GL_NOR => !(s | d),
        GL_EQUIV => !(s ^ d),
        GL_INVERT => !d,
        GL_OR_REVERSE => s | !d,
        GL_COPY_INVERTED => !s,
        GL_OR_INVERTED => !s | d,
        GL_NAND => !(s & d),
        _ => u32::MAX, // GL_SET
    }
}

/// How the colour is combined in [`FragmentOps`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorOp {
    /// The fragment replaces the stored colour.
    Replace,
    /// Blending.
    Blend(BlendEq),
    /// `GL_COLOR_LOGIC_OP` with this opcode (it takes the place of blending, section 4.1.10).
    Logic(GLenum),
}

/// The alpha test: the fragment's alpha against the reference, both in the colour
/// buffer's 8 bits, as llvmpipe compares them for RGBA8 (GL 1.5 section 4.1.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AlphaTest {
    /// `GL_ALPHA_TEST_FUNC`.
    pub func: GLenum,
    /// `GL_ALPHA_TEST_REF`, clamped and converted to 8 bits.
    pub reference: u32,
}

impl AlphaTest {
    /// Whether alpha `a` (8 bits) passes.
    #[inline(always)]
    pub fn pass(&self, a: u32) -> bool {
        let r = self.reference;
        match self.func {
            GL_NEVER => false,
            GL_LESS => a < r,
            GL_EQUAL => a == r,
            GL_LEQUAL => a <= r,
            GL_GREATER => a > r,
            GL_NOTEQUAL => a != r,
            GL_GEQUAL => a >= r,
            _ => true,
        }
    }
}

/// The general fragment operations: an optional alpha test, then a colour op. Chosen
/// per draw only when [`Replace`] and [`BlendFunc`] do not cover the state, so the common
/// paths carry none of its branches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FragmentOps {
    /// The alpha test, when enabled.
    pub alpha: Option<AlphaTest>,
    /// Logic op, blend or replace.
    pub op: ColorOp,
}

impl Blend for FragmentOps {
    const TESTS: bool = true;
    #[inline(always)]
    fn keep(&self, src: u32) -> bool {
        match self.alpha {
            Some(t) => t.pass(src >> 24),
            None => true,
        }
    }
    #[inline(always)]
    fn apply(&self, src: u32, dst: u32) -> u32 {
        match self.op {
            ColorOp::Replace => src,
            ColorOp::Blend(b) => b.apply(src, dst),
            ColorOp::Logic(op) => logic_op(op, src, dst),
        }
    }
}

/// A draw's fragment operations as resolved: the cheapest implementation of [`Blend`]
/// that covers the state (so a disabled feature costs nothing per pixel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ops {
    /// No alpha test, blend or logic op.
    Replace,
    /// The GL 1.1 blend ([`BlendFunc`]), nothing else.
    Blend(BlendFunc),
    /// Anything else ([`FragmentOps`]).
    General(FragmentOps),
}

/// `glColorMask` as a mask of the bytes to write.
pub fn color_write_mask(mask: [bool; 4]) -> u32 {
    mask.iter()
        .enumerate()
        .map(|(i, &m)| if m { 0xFF << (8 * i) } else { 0 })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mul_norm_is_rounded_but_for_llvmpipes_24_pairs() {
        let mut low = Vec::new();
        for a in 0..256u32 {
            for b in 0..256u32 {
                let exact = ((a * b) as f64 / 255.0).round() as u32;
                let m = mul_norm(a, b);
                if m != exact {
                    assert_eq!(m + 1, exact, "{a} {b}");
                    low.push((a, b));
                }
            }
        }
        assert_eq!(low.len(), 24);
        assert!(low.contains(&(173, 241)) && low.contains(&(241, 173)));
        // One and zero are exact, so GL_ONE/GL_ZERO blending copies.
        assert!((0..256).all(|a| mul_norm(a, 255) == a && mul_norm(a, 0) == 0));
    }

    #[test]
    fn depth_rounds_to_nearest() {
        assert_eq!(depth_to_fixed(0.5), 0x80_0000);
        assert_eq!(depth_to_fixed(1.0), DEPTH_MAX);
        assert_eq!(depth_to_fixed(-0.1), 0);
        assert_eq!(depth_to_fixed(f32::NAN), 0);
    }

    #[test]
    fn conversions_round_half_to_even_like_the_float_definition() {
        let reference_u8 = |c: f32| {
            let c = if c >= 0.0 { c.min(1.0) } else { 0.0 };
            (c * 255.0).round_ties_even() as u8
        };
        let reference_depth = |z: f32| {
            let z = if z >= 0.0 { z.min(1.0) } else { 0.0 };
            (z * DEPTH_MAX as f32).round_ties_even() as u32
        };
        // Every f32 in [0, 1] at a stride, the ties, and values outside.
        let mut values: Vec<f32> = (0..=(1u32 << 20))
            .map(|i| i as f32 / (1u32 << 20) as f32)
            .collect();
        values.extend((0..=510).map(|i| (i as f32 * 0.5) / 255.0));
        values.extend((0..=1000).map(|i| f32::from_bits(0x3F80_0000 - i)));
        values.extend([
            -0.0,
            -1.0,
            2.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            0.5,
            1.0,
        ]);
        for v in values {
            assert_eq!(color_to_u8(v), reference_u8(v), "colour {v:e}");
            assert_eq!(depth_to_fixed(v), reference_depth(v), "depth {v:e}");
        }
    }

    #[test]
    fn additive_blend_saturates() {
        let b = BlendFunc {
            src: Factor::One,
            dst: Factor::One,
        };
        assert_eq!(b.apply(0x0101_0101, 0x01FE_0203), 0x02FF_0304);
        let a = BlendFunc {
            src: Factor::SrcAlpha,
            dst: Factor::OneMinusSrcAlpha,
        };
        // 50% of 255 over 0.
        assert_eq!(a.apply(0x80FF_FFFF, 0) & 0xFF, 128);
    }

    #[test]
    fn each_depth_function_compares_as_table_4_2() {
        assert!(Less::pass(1, 2) && !Less::pass(2, 2));
        assert!(Lequal::pass(2, 2) && !Lequal::pass(3, 2));
        assert!(Equal::pass(2, 2) && !Equal::pass(1, 2));
        assert!(Greater::pass(3, 2) && !Greater::pass(2, 2));
        assert!(Gequal::pass(2, 2) && !Gequal::pass(1, 2));
        assert!(NotEqual::pass(1, 2) && !NotEqual::pass(2, 2));
        assert!(Always::pass(5, 0) && !Never::pass(0, 5));
    }
}
