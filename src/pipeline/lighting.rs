//! The lighting equation, GL 1.5 section 2.14.1 (equation 2.5), as Mesa's fixed-function
//! vertex program evaluates it (`ffvertex_prog.c`), in single precision.
//!
//! Where GL leaves room, Mesa's choices are followed (each cited where it applies):
//! - the specular term is included only when `N·L > 0` (GL 1.5 says `N·L != 0`);
//! - the spot cutoff test is strict (`spot > cos(cutoff)`), and a spot cone also
//!   attenuates directional lights (GL 1.5 defines it for positional lights only);
//! - exponents are clamped to [-128, 128] as the `LIT` instruction does;
//! - the arithmetic is the vertex program's on llvmpipe, operation by operation
//!   ([`LightSetup::shade`]): [`dp3`]'s summation order, products and sums unfused,
//!   exact square roots and reciprocals, and [`lp_pow`] (gallivm's polynomials, where
//!   `0^0 = 0`, which GL leaves open) for spot and specular exponents;
//! - with every shininess in use at 0 and no spot or attenuated light, Mesa's shortcut
//!   (specular factor 1 facing the light) is taken. Under a spot or attenuated light
//!   Mesa's shortcut departs from GL 1.5 equation 2.5; minigl takes the general path,
//!   the specification's answer.
//!
//! State is resolved once per change into [`LightSetup`]; [`LightSetup::shade`] then runs
//! per vertex (or per fragment for `GL_PHONG_WIN`).

use crate::api::state::{LightingState, MaterialState, SpecularVector};

type V3 = [f32; 3];

/// `a·b` summed left to right, as Mesa computes state on the CPU (`NORMALIZE_3FV`).
#[inline]
fn dot(a: V3, b: V3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a·b` as the vertex program's `DP3` runs on llvmpipe: NIR lowers it to products
/// summed from the last component, `(z·z' + y·y') + x·x'`.
#[inline]
pub fn dp3(a: V3, b: V3) -> f32 {
    (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]
}

/// `v / |v|` as the vertex program normalizes: `v · (1 / sqrt(v·v))` with the `DP3`
/// above (`RSQ` is a true square root and division on llvmpipe).
#[inline]
fn dp3_normalize(v: V3) -> V3 {
    let r = 1.0 / dp3(v, v).sqrt();
    [v[0] * r, v[1] * r, v[2] * r]
}

/// `v / |v|` with the squared length summed left to right, as Mesa normalizes light
/// state on the CPU (`NORMALIZE_3FV`); see [`normalize_by`].
#[inline]
pub fn normalize(v: V3) -> V3 {
    normalize_by(v, dot)
}

/// `v / |v|` as the vertex program's `GL_NORMALIZE` of the normal (`DP3`, `RSQ`, `MUL`:
/// the squared length in [`dp3`]'s order); see [`normalize_by`].
#[inline]
pub fn normalize_dp3(v: V3) -> V3 {
    normalize_by(v, dp3)
}

/// `v · (1 / sqrt(v·v))` with the dot product `dot`, and the zero vector for a
/// zero-length (or non-finite) input, so that a degenerate normal or light vector
/// lights nothing instead of spreading NaN.
#[inline]
fn normalize_by(v: V3, dot: fn(V3, V3) -> f32) -> V3 {
    let len2 = dot(v, v);
    if len2 > 0.0 && len2.is_finite() {
        let inv = 1.0 / len2.sqrt();
        [v[0] * inv, v[1] * inv, v[2] * inv]
    } else if len2.is_infinite() || (len2 == 0.0 && v != [0.0; 3]) {
        // Scale before normalizing a vector whose squared length overflows (1e30-long
        // normals) or underflows (1e-30-long ones): GL 1.5 section 2.11.3 asks for the
        // unit vector, which exists for every non-zero finite vector.
        let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
        if !m.is_finite() {
            return [0.0; 3];
        }
        normalize_by([v[0] / m, v[1] / m, v[2] / m], dot)
    } else {
        [0.0; 3]
    }
}

/// llvmpipe's `pow`: `exp2(log2(x) * y)`, each a polynomial (gallivm's
/// `lp_build_pow`), and 0 whenever `x` is 0 (so `0^0 = 0`, a value GL 1.5 section
/// 2.14.1 leaves open). Spot and specular exponents go through it, so a lit colour
/// matches Mesa's to the bit rather than to a few units.
#[inline]
pub fn lp_pow(x: f32, y: f32) -> f32 {
    if x == 0.0 {
        return 0.0;
    }
    lp_exp2(lp_log2(x) * y)
}

/// Evaluates a polynomial as gallivm does: even and odd coefficients apart in `x²`,
/// each step a fused multiply-add, coefficients rounded to `f32`.
#[inline]
fn lp_polynomial(x: f32, coeffs: &[f64]) -> f32 {
    let x2 = x * x;
    let (mut even, mut odd): (Option<f32>, Option<f32>) = (None, None);
    for (i, c) in coeffs.iter().enumerate().rev() {
        let c = *c as f32;
        let slot = if i % 2 == 0 { &mut even } else { &mut odd };
        *slot = Some(match *slot {
            Some(v) => x2.mul_add(v, c),
            None => c,
        });
    }
    match (odd, even) {
        (Some(o), Some(e)) => o.mul_add(x, e),
        (None, Some(e)) => e,
        _ => 0.0,
    }
}

/// gallivm's minimax fit of `2^x` on [0, 1) (`EXP_POLY_DEGREE` 5), digits as gallivm
/// writes them (each is rounded to `f32` on use, as gallivm rounds them).
#[allow(clippy::excessive_precision)]
const LP_EXP2_POLY: [f64; 6] = [
    1.0,
    0.693153073200168932794,
    0.240153617044375388211,
    0.0558263180532956664775,
    0.00898934009049466391101,
    0.00187757667519147912699,
];

/// gallivm's minimax fit of `log2((1 + √x) / (1 - √x)) / √x` on [0, 1/9)
/// (`LOG_POLY_DEGREE` 4), digits as gallivm writes them.
#[allow(clippy::excessive_precision)]
const LP_LOG2_POLY: [f64; 5] = [
    2.88539009343309178325,
    0.961791550404184197881,
    0.577440339438736392009,
    0.403343858251329912514,
    0.406718052498846252698,
];

/// gallivm's `lp_build_exp2`: `2^floor(x)` from the exponent bits times the polynomial
/// of the fraction, `x` clamped to [-126.99999, 128].
#[inline]
fn lp_exp2(x: f32) -> f32 {
    let x = if x.is_nan() {
        x
    } else {
        x.min(128.0).max(-126.99999f64 as f32)
    };
    let ipart = x.floor();
    let fpart = x - ipart;
    let exp = f32::from_bits(((ipart as i32 + 127) as u32) << 23);
    exp * lp_polynomial(fpart, &LP_EXP2_POLY)
}

/// gallivm's `lp_build_log2_safe`: exponent plus `y·P(y²)` with `y = (m - 1)/(m + 1)`
/// for the mantissa `m` in [1, 2); NaN below 0, -inf at 0, inf at inf.
#[inline]
fn lp_log2(x: f32) -> f32 {
    if x < 0.0 {
        return f32::NAN;
    }
    if x == 0.0 {
        return f32::NEG_INFINITY;
    }
    if x >= f32::INFINITY {
        return f32::INFINITY;
    }
    let bits = x.to_bits();
    let logexp = (((bits & 0x7f80_0000) >> 23) as i32 - 127) as f32;
    let mant = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let y = (mant - 1.0) / (mant + 1.0);
    let z = y * y;
    y.mul_add(lp_polynomial(z, &LP_LOG2_POLY), logexp)
}

/// A lit colour component clamped to [0, 1] as Mesa's draw module clamps vertex colours
/// (`do_clamp_vertex_color`: `max(min(v, 1), 0)` with the SSE `minps`/`maxps`, which
/// return their second operand when one is NaN): NaN becomes 1. A NaN comes from an
/// infinite specular power times a zero specular product (a normal longer than one
/// under a high shininess), where GL 1.5 section 2.14.1 leaves the result open.
#[inline]
fn clamp_color(v: f32) -> f32 {
    let sse_min = |a: f32, b: f32| if a < b { a } else { b };
    let sse_max = |a: f32, b: f32| if a > b { a } else { b };
    sse_max(sse_min(v, 1.0), 0.0)
}

/// One enabled light, with everything that does not depend on the vertex precomputed.
#[derive(Clone, Copy, Debug)]
struct ActiveLight {
    /// Eye-space position (w = 1) or, for directional lights, the unit direction toward the light.
    position: V3,
    positional: bool,
    /// Unit spot direction, cosine of the cutoff and exponent, when the cutoff is not 180.
    spot: Option<(V3, f32, f32)>,
    attenuation: [f32; 3],
    /// The attenuation is not the default (1, 0, 0): Mesa then evaluates it.
    attenuated: bool,
    /// Half vector for a directional light and a non-local viewer (constant).
    half_inf: V3,
    /// light.ambient * material.ambient, per face.
    ambient: [V3; 2],
    /// light.diffuse * material.diffuse, per face.
    diffuse: [V3; 2],
    /// light.specular * material.specular, per face.
    specular: [V3; 2],
}

/// Lighting state resolved for drawing: the enabled lights and the material products.
#[derive(Clone, Debug)]
pub struct LightSetup {
    lights: Vec<ActiveLight>,
    /// emission + model ambient * material ambient, per face.
    scene: [V3; 2],
    /// Material diffuse alpha, per face (the lit alpha, GL 1.5 section 2.14.1).
    alpha: [f32; 2],
    shininess: [f32; 2],
    local_viewer: bool,
    reflection: bool,
    /// Mesa's shortcut for zero shininess applies: every shininess in use is 0 and no
    /// enabled light has a spot cone or attenuation, so the specular factor is 1 for a
    /// point facing the light without `(n·ĥ)^0` (which is 0 for `n·ĥ = 0` on the
    /// general path, see [`lp_pow`]). With an attenuated light Mesa's shortcut departs
    /// from GL 1.5 equation 2.5 (it raises `n·VP` to the power `n·VP`); minigl takes
    /// the general path there, which is the specification's answer (the conformance
    /// harness has Mesa render that answer, `spec_answer.rs`).
    degenerate: bool,
}

/// The result of lighting one point: primary and secondary (separate specular) colours.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lit {
    /// Primary colour, clamped to [0, 1].
    pub primary: [f32; 4],
    /// Secondary colour (specular when `GL_SEPARATE_SPECULAR_COLOR`), clamped; zero otherwise.
    pub secondary: [f32; 3],
}

fn mul3(a: [f32; 4], b: [f32; 4]) -> V3 {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// The space the lighting equation is evaluated in.
#[derive(Clone, Copy, Debug)]
pub enum LightSpace<'a> {
    /// Eye coordinates (GL 1.5 section 2.14.1).
    Eye,
    /// Object coordinates, as Mesa lights when nothing needs eye coordinates
    /// (`_mesa_update_tnl_spaces`: every light directional without a spot cone, no local
    /// viewer, no separate specular colour, a modelview matrix known to keep lengths).
    /// The normal is taken as given; light directions are brought back by the
    /// modelview's `inverse` (`compute_light_positions`: `TRANSFORM_POINT`), and the
    /// viewer's direction (0, 0, 1) by the `modelview` itself (`TRANSFORM_NORMAL`).
    /// The same answer as eye space, but rounded differently.
    Object {
        /// The modelview matrix's inverse (column-major), as Mesa computes it.
        inverse: &'a [f32; 16],
        /// The modelview matrix (column-major).
        modelview: &'a [f32; 16],
    },
}

impl LightSpace<'_> {
    /// Whether Mesa lights in object space for `state` under a modelview matrix that
    /// is (`length_preserving`) or is not known to keep lengths.
    pub fn object_space_for(state: &LightingState, length_preserving: bool) -> bool {
        length_preserving
            && !state.local_viewer
            && !state.separate_specular
            && state.specular_vector != SpecularVector::Reflection
            && state
                .lights
                .iter()
                .filter(|l| l.enabled)
                .all(|l| l.position[3] == 0.0 && l.spot_cutoff == 180.0)
    }
}

impl LightSetup {
    /// Resolves `state` with `material` (front, back) for drawing in eye space.
    pub fn new(state: &LightingState, material: &[MaterialState; 2]) -> LightSetup {
        LightSetup::new_in(state, material, LightSpace::Eye)
    }

    /// Resolves `state` with `material` (front, back) for drawing in `space`.
    pub fn new_in(
        state: &LightingState,
        material: &[MaterialState; 2],
        space: LightSpace<'_>,
    ) -> LightSetup {
        let mut lights = Vec::new();
        // The viewer's direction: +z in eye space.
        let eye_z = match space {
            LightSpace::Eye => [0.0, 0.0, 1.0],
            LightSpace::Object { modelview: m, .. } => [
                0.0 * m[0] + 0.0 * m[1] + m[2],
                0.0 * m[4] + 0.0 * m[5] + m[6],
                0.0 * m[8] + 0.0 * m[9] + m[10],
            ],
        };
        for l in state.lights.iter().filter(|l| l.enabled) {
            let positional = l.position[3] != 0.0;
            let l_position = match space {
                LightSpace::Eye => l.position,
                LightSpace::Object { inverse, .. } => crate::math::transform(inverse, l.position),
            };
            let position = if positional {
                // Mesa divides by w as a multiplication by its reciprocal (light.c).
                let w = 1.0 / l_position[3];
                [l_position[0] * w, l_position[1] * w, l_position[2] * w]
            } else {
                normalize([l_position[0], l_position[1], l_position[2]])
            };
            let spot = (l.spot_cutoff != 180.0).then(|| {
                let cos_cutoff = (l.spot_cutoff as f64 * std::f64::consts::PI / 180.0).cos() as f32;
                // Normalized twice, as `compute_light_positions` does (once when it
                // copies the direction, once after): the second can move the last bit.
                (
                    normalize(normalize(l.spot_direction)),
                    cos_cutoff,
                    l.spot_exponent,
                )
            });
            let half_inf = normalize([
                position[0] + eye_z[0],
                position[1] + eye_z[1],
                position[2] + eye_z[2],
            ]);
            lights.push(ActiveLight {
                position,
                positional,
                spot,
                attenuation: l.attenuation,
                attenuated: l.attenuation != [1.0, 0.0, 0.0],
                half_inf,
                ambient: [
                    mul3(l.ambient, material[0].ambient),
                    mul3(l.ambient, material[1].ambient),
                ],
                diffuse: [
                    mul3(l.diffuse, material[0].diffuse),
                    mul3(l.diffuse, material[1].diffuse),
                ],
                specular: [
                    mul3(l.specular, material[0].specular),
                    mul3(l.specular, material[1].specular),
                ],
            });
        }
        let scene = |m: &MaterialState| {
            let a = mul3(state.model_ambient, m.ambient);
            [
                m.emission[0] + a[0],
                m.emission[1] + a[1],
                m.emission[2] + a[2],
            ]
        };
        let shininess_zero =
            material[0].shininess == 0.0 && (!state.two_side || material[1].shininess == 0.0);
        let attenuated = lights.iter().any(|l| l.spot.is_some() || l.attenuated);
        LightSetup {
            degenerate: shininess_zero && !attenuated,
            lights,
            scene: [scene(&material[0]), scene(&material[1])],
            alpha: [material[0].diffuse[3], material[1].diffuse[3]],
            shininess: [material[0].shininess, material[1].shininess],
            local_viewer: state.local_viewer,
            reflection: state.specular_vector == SpecularVector::Reflection,
        }
    }

    /// Lights the eye-space point `eye` with unit (or as given) normal `normal` for
    /// `face` 0 (front) or 1 (back; pass the negated normal). `separate` keeps the
    /// specular term apart (`GL_SEPARATE_SPECULAR_COLOR`).
    pub fn shade(&self, eye: [f32; 4], normal: V3, face: usize, separate: bool) -> Lit {
        // The operations, their order and their rounding follow Mesa's fixed-function
        // vertex program (`ffvertex_prog.c`, `build_lighting`) as llvmpipe runs it:
        // `MAD` is a product then a sum (no fusing), `DP3` is [`dp3`], `RSQ` and `RCP`
        // are exact, `POW` is [`lp_pow`].
        let mut col0 = self.scene[face];
        let mut col1 = [0.0f32; 3];
        let eye3 = [eye[0], eye[1], eye[2]];
        let eye_hat = if self.local_viewer {
            dp3_normalize(eye3)
        } else {
            [0.0; 3]
        };
        let shininess = self.shininess[face].clamp(-128.0, 128.0);
        for l in &self.lights {
            let (vp, inv_dist) = if l.positional {
                let d = [
                    l.position[0] - eye3[0],
                    l.position[1] - eye3[1],
                    l.position[2] - eye3[2],
                ];
                let len2 = dp3(d, d);
                let r = 1.0 / len2.sqrt();
                ([d[0] * r, d[1] * r, d[2] * r], Some((r, len2)))
            } else {
                (l.position, None)
            };
            // Spot: (cos < s) * |s|^exponent, s = -VP·ŝ.
            let mut att = l.spot.map(|(dir, cos_cutoff, exponent)| {
                let s = dp3([-vp[0], -vp[1], -vp[2]], dir);
                let inside = if cos_cutoff < s { 1.0 } else { 0.0 };
                inside * lp_pow(s.abs(), exponent)
            });
            // Distance: 1 / (k0·(r·d) + k1·d + k2·d²), r = 1/|VP|. The program forms
            // d = RCP(RSQ(|VP|²)) and d² = d·d, which Mesa's shader optimizer rewrites
            // (`nir_opt_algebraic`: frcp(frsq(a)) is fsqrt(a), fsqrt(a)·fsqrt(a) is |a|):
            // d = √|VP|², d² = |VP|² itself.
            if let (true, Some((r, len2))) = (l.attenuated, inv_dist) {
                let d = len2.sqrt();
                let denom = dp3(l.attenuation, [r * d, d, len2]);
                let da = if denom > 0.0 { 1.0 / denom } else { 0.0 };
                att = Some(match att {
                    Some(spot) => da * spot,
                    None => da,
                });
            }
            // For the back face (a negated normal) both dot products change sign, as
            // Mesa's negated `dots` do.
            let n_dot_l = dp3(normal, vp);
            let (diffuse, spec) = if self.degenerate {
                (n_dot_l.max(0.0), if 0.0 < n_dot_l { 1.0 } else { 0.0 })
            } else {
                let n_dot_h = if self.reflection {
                    let r = [
                        2.0 * n_dot_l * normal[0] - vp[0],
                        2.0 * n_dot_l * normal[1] - vp[1],
                        2.0 * n_dot_l * normal[2] - vp[2],
                    ];
                    let view = if self.local_viewer {
                        [-eye_hat[0], -eye_hat[1], -eye_hat[2]]
                    } else {
                        [0.0, 0.0, 1.0]
                    };
                    dp3(r, view)
                } else {
                    let h = if self.local_viewer {
                        dp3_normalize([vp[0] - eye_hat[0], vp[1] - eye_hat[1], vp[2] - eye_hat[2]])
                    } else if l.positional {
                        dp3_normalize([vp[0], vp[1], vp[2] + 1.0])
                    } else {
                        l.half_inf
                    };
                    dp3(normal, h)
                };
                // LIT: y = max(n·VP, 0), z = n·VP <= 0 ? 0 : max(n·ĥ, 0)^s.
                let spec = if 0.0 >= n_dot_l {
                    0.0
                } else {
                    lp_pow(n_dot_h.max(0.0), shininess)
                };
                (n_dot_l.max(0.0), spec)
            };
            let amb = l.ambient[face];
            let dif = l.diffuse[face];
            let spc = l.specular[face];
            let (ka, kd, ks) = match att {
                Some(a) => (Some(a), diffuse * a, spec * a),
                None => (None, diffuse, spec),
            };
            for c in 0..3 {
                col0[c] = match ka {
                    Some(a) => a * amb[c] + col0[c],
                    None => amb[c] + col0[c],
                };
                col0[c] += kd * dif[c];
                if separate {
                    col1[c] += ks * spc[c];
                } else {
                    col0[c] += ks * spc[c];
                }
            }
        }
        let clamp = clamp_color;
        Lit {
            primary: [
                clamp(col0[0]),
                clamp(col0[1]),
                clamp(col0[2]),
                clamp(self.alpha[face]),
            ],
            secondary: if separate {
                [clamp(col1[0]), clamp(col1[1]), clamp(col1[2])]
            } else {
                [0.0; 3]
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lit_colours_clamp_nan_to_one_as_mesa_does() {
        assert_eq!(clamp_color(f32::NAN), 1.0);
        assert_eq!(clamp_color(f32::INFINITY), 1.0);
        assert_eq!(clamp_color(f32::NEG_INFINITY), 0.0);
        assert_eq!(clamp_color(0.25), 0.25);
        assert_eq!(clamp_color(-0.0).to_bits(), 0.0f32.to_bits());
        assert_eq!(clamp_color(1.5), 1.0);
    }
    use crate::api::state::State;

    /// The lighting equation term by term in f64, written independently of `shade`.
    fn reference(st: &LightingState, eye: [f64; 3], n: [f64; 3]) -> [f64; 3] {
        let m = &st.material[0];
        let d3 = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let nrm = |a: [f64; 3]| {
            let l = d3(a, a).sqrt();
            [a[0] / l, a[1] / l, a[2] / l]
        };
        let mut c = [0.0; 3];
        for (i, ci) in c.iter_mut().enumerate() {
            *ci = m.emission[i] as f64 + m.ambient[i] as f64 * st.model_ambient[i] as f64;
        }
        for l in st.lights.iter().filter(|l| l.enabled) {
            let p = [
                l.position[0] as f64,
                l.position[1] as f64,
                l.position[2] as f64,
            ];
            let (vp, att) = if l.position[3] != 0.0 {
                let d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
                let dist = d3(d, d).sqrt();
                let a = l.attenuation.map(|v| v as f64);
                (nrm(d), 1.0 / (a[0] + a[1] * dist + a[2] * dist * dist))
            } else {
                (nrm(p), 1.0)
            };
            let ndl = d3(n, vp);
            let h = nrm([vp[0], vp[1], vp[2] + 1.0]);
            let spec = if ndl > 0.0 {
                d3(n, h).max(0.0).powf(m.shininess as f64)
            } else {
                0.0
            };
            #[allow(clippy::needless_range_loop)]
            for i in 0..3 {
                c[i] += att
                    * (l.ambient[i] as f64 * m.ambient[i] as f64
                        + ndl.max(0.0) * l.diffuse[i] as f64 * m.diffuse[i] as f64
                        + spec * l.specular[i] as f64 * m.specular[i] as f64);
            }
        }
        c.map(|v| v.clamp(0.0, 1.0))
    }

    #[test]
    fn matches_double_precision_equation_term_by_term() {
        let mut st = State::new(1, 1).lighting;
        st.lights[0].enabled = true;
        st.lights[0].position = [1.0, 1.0, 1.0, 0.0];
        st.lights[0].ambient = [0.1, 0.2, 0.3, 1.0];
        st.lights[1].enabled = true;
        st.lights[1].position = [0.0, 2.0, 1.0, 1.0];
        st.lights[1].diffuse = [0.5, 0.4, 0.3, 1.0];
        st.lights[1].specular = [0.2, 0.2, 0.2, 1.0];
        st.lights[1].attenuation = [1.0, 0.1, 0.05];
        st.material[0].specular = [0.7, 0.6, 0.5, 1.0];
        st.material[0].shininess = 20.0;
        st.material[0].emission = [0.05, 0.0, 0.02, 1.0];
        let setup = LightSetup::new(&st, &st.material);
        for (eye, n) in [
            ([0.0, 0.0, -3.0], [0.0, 0.0, 1.0]),
            ([0.5, -0.2, -2.0], [0.267, 0.534, 0.802]),
            ([1.0, 1.0, -5.0], [-0.6, 0.0, 0.8]),
        ] {
            let lit = setup.shade(
                [eye[0] as f32, eye[1] as f32, eye[2] as f32, 1.0],
                [n[0] as f32, n[1] as f32, n[2] as f32],
                0,
                false,
            );
            let want = reference(&st, eye, n);
            for c in 0..3 {
                assert!(
                    (lit.primary[c] as f64 - want[c]).abs() < 2e-6,
                    "{c}: {lit:?} vs {want:?}"
                );
            }
            assert_eq!(lit.primary[3], 1.0);
        }
    }

    #[test]
    fn spot_cutoff_is_strict_and_attenuates_directional_lights() {
        let mut st = State::new(1, 1).lighting;
        st.lights[0].enabled = true;
        st.lights[0].position = [0.0, 0.0, 1.0, 0.0];
        st.lights[0].spot_direction = [0.0, 0.0, -1.0];
        st.lights[0].spot_cutoff = 0.0;
        st.model_ambient = [0.0; 4];
        let setup = LightSetup::new(&st, &st.material);
        // spot = 1 = cos(0): not strictly greater, so the light is cut off.
        let lit = setup.shade([0.0, 0.0, -1.0, 1.0], [0.0, 0.0, 1.0], 0, false);
        assert_eq!(lit.primary[..3], [0.0, 0.0, 0.0]);
        st.lights[0].spot_cutoff = 10.0;
        let setup = LightSetup::new(&st, &st.material);
        let lit = setup.shade([0.0, 0.0, -1.0, 1.0], [0.0, 0.0, 1.0], 0, false);
        assert!((lit.primary[0] - 0.8).abs() < 1e-6);
    }

    #[test]
    fn object_space_only_when_nothing_needs_eye_coordinates() {
        let mut st = State::new(1, 1).lighting;
        st.lights[0].enabled = true;
        st.lights[0].position = [0.3, 0.4, 0.5, 0.0];
        assert!(LightSpace::object_space_for(&st, true));
        assert!(!LightSpace::object_space_for(&st, false));
        for change in 0..4 {
            let mut s = st.clone();
            match change {
                0 => s.lights[0].position[3] = 1.0,
                1 => s.lights[0].spot_cutoff = 45.0,
                2 => s.local_viewer = true,
                _ => s.separate_specular = true,
            }
            assert!(!LightSpace::object_space_for(&s, true), "change {change}");
        }
        // A rotation about z by 90 degrees: the light's direction comes back through the
        // inverse, so object space lights a rotated normal as eye space lights the normal.
        let m: [f32; 16] = [
            0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let inv: [f32; 16] = [
            0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let eye = LightSetup::new(&st, &st.material).shade([0.0; 4], [1.0, 0.0, 0.0], 0, false);
        let object = LightSetup::new_in(
            &st,
            &st.material,
            LightSpace::Object {
                inverse: &inv,
                modelview: &m,
            },
        )
        .shade([0.0; 4], [0.0, -1.0, 0.0], 0, false);
        assert_eq!(eye, object);
        assert!(eye.primary[0] > 0.2, "{eye:?}");
    }

    #[test]
    fn degenerate_vectors_never_give_nan() {
        assert_eq!(normalize([0.0; 3]), [0.0; 3]);
        let n = normalize([1e30, 1e30, 0.0]);
        assert!((n[0] - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6);
        assert_eq!(lp_pow(0.0, 0.0), 0.0);
        assert_eq!(lp_pow(0.0, 5.0), 0.0);
        assert!(!lp_pow(0.5, 128.0).is_nan());
    }

    #[test]
    fn llvmpipe_pow_is_within_a_few_ulp_and_exact_where_gallivm_is() {
        // x^0 = 1 and x^1 = x only approximately in general, but 2^k is exact: the
        // exponent bits carry it and both polynomials give exactly 1 and 0 at 0.
        assert_eq!(lp_pow(2.0, 3.0), 8.0);
        assert_eq!(lp_pow(0.7, 0.0), 1.0);
        for (x, y) in [(0.9f32, 20.0f32), (0.3, 5.0), (0.99, 128.0), (0.5, 1.5)] {
            let want = (x as f64).powf(y as f64);
            let got = lp_pow(x, y) as f64;
            assert!(
                (got - want).abs() <= want * 2e-5,
                "{x}^{y}: {got} vs {want}"
            );
        }
        // Not the correctly rounded value everywhere: the polynomials show.
        let differs = (1..200).any(|i| {
            let x = i as f32 / 200.0;
            lp_pow(x, 20.0) != x.powf(20.0)
        });
        assert!(differs);
    }

    #[test]
    fn reflection_vector_differs_from_half_vector() {
        let mut st = State::new(1, 1).lighting;
        st.lights[0].enabled = true;
        st.lights[0].position = [0.0, 1.0, 1.0, 0.0];
        st.material[0].specular = [1.0; 4];
        st.material[0].shininess = 10.0;
        st.model_ambient = [0.0; 4];
        st.material[0].diffuse = [0.0, 0.0, 0.0, 1.0];
        let half = LightSetup::new(&st, &st.material).shade(
            [0.0, 0.0, -1.0, 1.0],
            [0.0, 0.0, 1.0],
            0,
            false,
        );
        st.specular_vector = SpecularVector::Reflection;
        let refl = LightSetup::new(&st, &st.material).shade(
            [0.0, 0.0, -1.0, 1.0],
            [0.0, 0.0, 1.0],
            0,
            false,
        );
        // N·H = cos(22.5°), R·V = cos(45°).
        let h = (22.5f64.to_radians().cos()).powf(10.0);
        let r = (45f64.to_radians().cos()).powf(10.0);
        assert!((half.primary[0] as f64 - h).abs() < 1e-5, "{half:?}");
        assert!((refl.primary[0] as f64 - r).abs() < 1e-5, "{refl:?}");
    }
}
