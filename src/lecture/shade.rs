//! The lecture's illumination model, in double precision:
//!
//! ```text
//! I(c) = kd(c)·Ia + Σ_i Ip_i · [ kd(c)·(N̂·L̂_i) + ks·(R̂_i·V̂)^n ],   R̂_i = 2(N̂·L̂_i)N̂ − L̂_i
//! FB(c) = 255 · I(c) / Imax(c),   Imax(c) = kd(c)·Ia + Σ_i Ip_i·(kd(c) + ks)
//! ```
//!
//! Where `N̂·L̂_i ≤ 0` light i contributes nothing (neither diffuse nor highlight);
//! a negative `R̂·V̂` contributes no highlight. A channel whose `Imax` is 0 (no
//! light can reach it) is 0. A light at infinity shines along `normalize(Lx, Ly,
//! Lz)`; a local light from its position. A light vector or view vector of zero
//! length (a local light or the eye on the surface point) counts as no
//! contribution from that light or no highlight.

use super::{Light, LightAt, Material};
use glam::DVec3;

/// Which vector the specular term measures the angle with.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Specular {
    /// The lecture: `(R̂·V̂)^n` with the mirror direction `R̂ = 2(N̂·L̂)N̂ − L̂`.
    #[default]
    Reflection,
    /// GL's fixed function (Blinn): `(N̂·Ĥ)^n` with `Ĥ = normalize(L̂ + V̂)`.
    HalfVector,
}

/// Unit vector from surface point `p` toward `light` (zero if it has no length).
pub fn light_vector(light: &Light, at: LightAt, p: DVec3) -> DVec3 {
    let l = match at {
        LightAt::Infinity => light.position(),
        LightAt::Local => light.position() - p,
    };
    l.try_normalize().unwrap_or(DVec3::ZERO)
}

/// The lights of a scene and how to evaluate them: everything of the model but
/// the surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Illumination<'a> {
    /// The point sources.
    pub lights: &'a [Light],
    /// Ambient intensity `Ia`.
    pub ia: f64,
    /// Lights at infinity or local.
    pub at: LightAt,
    /// Reflection vector (the lecture) or half vector (GL).
    pub specular: Specular,
}

impl Illumination<'_> {
    /// `Imax(c) = kd(c)·Ia + Σ Ip·(kd(c) + ks)` for the three channels.
    pub fn imax(&self, material: &Material) -> [f64; 3] {
        let sum_ip: f64 = self.lights.iter().map(|l| l.ip).sum();
        material
            .kd()
            .map(|kd| kd * self.ia + sum_ip * (kd + material.ks))
    }

    /// The intensity `I(c)` at world point `p` with unit normal `normal`, seen from
    /// `eye`.
    pub fn intensity(&self, material: &Material, p: DVec3, normal: DVec3, eye: DVec3) -> [f64; 3] {
        let kd = material.kd();
        let mut diffuse = 0.0;
        let mut highlight = 0.0;
        let v = (eye - p).try_normalize().unwrap_or(DVec3::ZERO);
        for light in self.lights {
            let l = light_vector(light, self.at, p);
            let n_dot_l = normal.dot(l);
            if n_dot_l <= 0.0 {
                continue;
            }
            diffuse += light.ip * n_dot_l;
            let cos = match self.specular {
                Specular::Reflection => (2.0 * n_dot_l * normal - l).dot(v),
                Specular::HalfVector => normal.dot((l + v).try_normalize().unwrap_or(DVec3::ZERO)),
            };
            if cos > 0.0 {
                highlight += light.ip * material.ks * cos.powf(material.n);
            }
        }
        kd.map(|k| k * self.ia + k * diffuse + highlight)
    }

    /// The frame-buffer colour in [0, 1] per channel, `I(c)/Imax(c)` (0 where
    /// `Imax(c)` is 0): multiply by 255 for the 8-bit value.
    pub fn colour(&self, material: &Material, p: DVec3, normal: DVec3, eye: DVec3) -> [f64; 3] {
        let i = self.intensity(material, p, normal, eye);
        let max = self.imax(material);
        [0, 1, 2].map(|c| {
            if max[c] > 0.0 {
                (i[c] / max[c]).clamp(0.0, 1.0)
            } else {
                0.0
            }
        })
    }
}
