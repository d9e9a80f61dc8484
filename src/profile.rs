//! Rendering profiles: how closely minigl reproduces Mesa and how much work it spends.
//!
//! A [`Profile`] is chosen per [`Context`] ([`Context::with_profile`],
//! [`Context::set_profile`]) and on the command line (`minigl ... --profile exact|fast|reference`).
//! Coverage (which pixels a primitive touches: fixed-point snapping, fill rule, clipping)
//! and depth values are the same in every profile; the profiles differ in how colour
//! is interpolated across filled triangles and in how much work that takes:
//!
//! - [`Profile::Exact`] (the default) reproduces Mesa llvmpipe byte for byte: colour is
//!   interpolated perspective-correctly in single precision (`c/w` and `1/w` planes,
//!   one division per pixel), each plane evaluated as `(a0 + dx x) + dy y` at every
//!   pixel and rounded half to even to 8 bits. (Where `1/w` is constant, as under
//!   `glOrtho`, the division is done once per row: the same bits.)
//! - [`Profile::Fast`] takes the cheapest choices GL 1.5 still permits. Coverage and
//!   depth values stay those of Exact (same snapping to 8 subpixel bits, same fill rule,
//!   same per-pixel depth plane and 24-bit rounding), so shared edges are hit exactly
//!   once and depth tests order fragments exactly as in Exact. What changes:
//!   - Colour (and line attributes) are interpolated linearly in window space, as
//!     `GL_PERSPECTIVE_CORRECTION_HINT` = `GL_FASTEST` allows (GL 1.5 section 5.6),
//!     which saves the per-pixel division and the `c/w` multiplications under a
//!     perspective projection. (Where `w` is constant, as under `glOrtho` or an
//!     identity projection, this alone draws what Exact draws.)
//!   - Smooth colour on filled triangles is stepped along each row's span in fixed
//!     point (`pipeline::fast::FixedAffine`: 8 bits of colour and
//!     `pipeline::fast::COLOR_FRAC_BITS` = 16 fraction bits, one plane evaluation per
//!     span and channel, then one integer addition per pixel and channel, ties rounded
//!     up) instead of evaluating a float plane at every pixel; GL 1.5 section 3.5.1
//!     requires only that colour be interpolated approximately as equation 3.6
//!     (section 3.5.1's "approximately", and section 5.6's `GL_FASTEST`). Spans whose
//!     ends leave the 8-bit range are clamped per pixel as Exact clamps.
//!   - A triangle whose vertices have equal colours is filled with that one colour
//!     (what its zero-gradient planes evaluate to: no change in the result).
//!   - Spans are processed in one fused loop (colour, depth test, blend, writes), and
//!     one-colour triangles narrower than 16 pixels visit every pixel of their box in
//!     one branch-free loop per row (edge functions stepped incrementally in integers,
//!     pixels outside written back unchanged) instead of searching each row's span;
//!     no staging buffers. These are implementation choices with the same fragments
//!     and per-fragment operations (sections 3.5.1, 4.1): no change in the result.
//!
//!   Error bound: where `w` is constant (screen-linear in both profiles), every
//!   channel of every pixel is within `pipeline::fast::MAX_COLOR_ERROR` = 1 of Exact
//!   (measured on the bench: W3 max 1, mean 0.003). Under a perspective projection the
//!   screen-linear interpolation itself differs more (bounded at 64 by the
//!   `profiles_differ_only_slightly_in_colour` test scene).
//! - [`Profile::Reference`] is a yardstick, not a renderer to match: colour planes are
//!   set up and evaluated per pixel in double precision, perspective-correctly, and
//!   rounded once at the end. Its distance to Exact and to Mesa measures the rounding
//!   error of the single-precision paths. It is slower than Exact.
//!
//! The number of rasterizer threads ([`Context::set_threads`]) is independent of the
//! profile: a multi-threaded draw gives exactly the single-threaded bytes.

use crate::api::{Context, ContextError};

/// How closely (and how cheaply) a [`Context`] renders; see the module documentation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Profile {
    /// Byte-identical to Mesa llvmpipe (the default).
    #[default]
    Exact,
    /// The cheapest interpolation GL permits (screen-linear colour stepped in fixed point).
    Fast,
    /// Double-precision colour interpolation: a yardstick for the others' error.
    Reference,
}

impl Profile {
    /// Every profile, in the order tools list them.
    pub const ALL: [Profile; 3] = [Profile::Exact, Profile::Fast, Profile::Reference];

    /// The profile's name on the command line: `exact`, `fast` or `reference`.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Exact => "exact",
            Profile::Fast => "fast",
            Profile::Reference => "reference",
        }
    }
}

impl std::fmt::Display for Profile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A profile name that is not `exact`, `fast` or `reference`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownProfile(pub String);

impl std::fmt::Display for UnknownProfile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown profile {:?} (expected exact, fast or reference)",
            self.0
        )
    }
}

impl std::error::Error for UnknownProfile {}

impl std::str::FromStr for Profile {
    type Err = UnknownProfile;
    fn from_str(s: &str) -> Result<Profile, UnknownProfile> {
        Profile::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| UnknownProfile(s.to_string()))
    }
}

impl Context {
    /// A context like [`Context::new`] rendering with `profile`.
    pub fn with_profile(
        width: u32,
        height: u32,
        profile: Profile,
    ) -> Result<Context, ContextError> {
        let mut ctx = Context::new(width, height)?;
        ctx.set_profile(profile);
        Ok(ctx)
    }

    /// The rendering profile.
    pub fn profile(&self) -> Profile {
        self.profile
    }

    /// Changes the rendering profile for the following draws.
    pub fn set_profile(&mut self, profile: Profile) {
        self.profile = profile;
    }

    /// Rasterizer threads (1 by default: everything on the calling thread).
    pub fn threads(&self) -> usize {
        self.fb.threads()
    }

    /// Sets the rasterizer threads; 0 means one per available core. The rendered bytes
    /// do not depend on the count.
    pub fn set_threads(&mut self, threads: usize) {
        self.fb.set_threads(if threads == 0 {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        } else {
            threads
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_rejected() {
        for p in Profile::ALL {
            assert_eq!(p.name().parse::<Profile>(), Ok(p));
        }
        let err = "fastest".parse::<Profile>().unwrap_err();
        assert!(err.to_string().contains("fastest"), "{err}");
        assert_eq!(Profile::default(), Profile::Exact);
    }

    /// Overlapping smooth, depth-tested, blended triangles and a quad strip over 256².
    fn scene(threads: usize, profile: Profile) -> (Vec<u8>, Vec<u32>) {
        use crate::gl::*;
        use crate::Gl;
        let mut c = Context::with_profile(256, 256, profile).unwrap();
        c.set_threads(threads);
        c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        c.enable(GL_DEPTH_TEST);
        c.matrix_mode(GL_PROJECTION);
        c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        c.matrix_mode(GL_MODELVIEW);
        c.translatef(0.0, 0.0, -2.0);
        for i in 0..6 {
            let t = i as f32 * 0.37;
            if i == 3 {
                c.enable(GL_BLEND);
                c.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            }
            c.begin(GL_TRIANGLES);
            c.color4f(1.0, t.fract(), 0.2, 0.6);
            c.vertex3f(-1.5 + t, -1.3, -t);
            c.color4f(0.1, 0.9, t.fract(), 1.0);
            c.vertex3f(1.4, -1.0 + t, 0.5 - t);
            c.color4f(0.3, 0.2, 1.0, 0.4);
            c.vertex3f(-0.2, 1.6 - t, 0.3);
            c.end();
        }
        c.begin(GL_QUAD_STRIP);
        for k in 0..9 {
            let x = -1.2 + k as f32 * 0.3;
            c.color3f(k as f32 / 8.0, 0.5, 1.0 - k as f32 / 8.0);
            c.vertex3f(x, -0.4, -0.5 + 0.1 * k as f32);
            c.vertex3f(x, 0.5, -1.0);
        }
        c.end();
        (c.color_buffer().to_vec(), c.depth_buffer().to_vec())
    }

    #[test]
    fn threads_give_the_single_threaded_bytes() {
        for profile in Profile::ALL {
            let one = scene(1, profile);
            assert!(
                one.0.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 10_000,
                "scene draws pixels"
            );
            for n in [2, 3, 5] {
                let many = scene(n, profile);
                assert!(
                    one.0 == many.0 && one.1 == many.1,
                    "{profile}: {n} threads differ from one"
                );
            }
        }
    }

    #[test]
    fn profiles_differ_only_slightly_in_colour() {
        let exact = scene(1, Profile::Exact);
        for profile in [Profile::Fast, Profile::Reference] {
            let other = scene(1, profile);
            assert_eq!(exact.1, other.1, "{profile}: depth is profile-independent");
            let max = exact
                .0
                .iter()
                .zip(&other.0)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap_or(0);
            // Fast is screen-linear under a perspective projection: visibly different, but bounded.
            let bound = if profile == Profile::Fast { 64 } else { 2 };
            assert!(max <= bound, "{profile}: max colour difference {max}");
        }
        assert_ne!(
            exact.0,
            scene(1, Profile::Fast).0,
            "fast really interpolates differently"
        );
    }

    /// Smooth, depth-tested triangles (some blended, some wider than a row chunk, some
    /// tiny and one-coloured) under `glOrtho`, where `w` is constant, over 256².
    fn ortho_scene(profile: Profile, blend: bool) -> (Vec<u8>, Vec<u32>) {
        use crate::gl::*;
        use crate::Gl;
        let mut c = Context::with_profile(256, 256, profile).unwrap();
        c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        c.enable(GL_DEPTH_TEST);
        c.depth_func(GL_LEQUAL);
        c.matrix_mode(GL_PROJECTION);
        c.ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
        c.matrix_mode(GL_MODELVIEW);
        let mut seed = 5u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        for i in 0..120 {
            if blend && i == 60 {
                c.enable(GL_BLEND);
                c.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            }
            let size = if i % 3 == 0 { 8.0 } else { 300.0 };
            let (x, y) = (rnd() * 256.0, rnd() * 256.0);
            let uniform = i % 5 == 0;
            let base = [rnd(), rnd(), rnd(), rnd()];
            c.begin(GL_TRIANGLES);
            for _ in 0..3 {
                if uniform {
                    c.color4f(base[0], base[1], base[2], base[3]);
                } else {
                    c.color4f(rnd(), rnd(), rnd(), rnd());
                }
                c.vertex3f(
                    x + (rnd() - 0.5) * size,
                    y + (rnd() - 0.5) * size,
                    rnd() - 0.5,
                );
            }
            c.end();
        }
        (c.color_buffer().to_vec(), c.depth_buffer().to_vec())
    }

    #[test]
    fn fast_is_within_one_step_of_exact_where_w_is_constant() {
        use crate::pipeline::fast::{MAX_BLENDED_COLOR_ERROR, MAX_COLOR_ERROR};
        for (blend, bound) in [(false, MAX_COLOR_ERROR), (true, MAX_BLENDED_COLOR_ERROR)] {
            let exact = ortho_scene(Profile::Exact, blend);
            let fast = ortho_scene(Profile::Fast, blend);
            assert_eq!(exact.1, fast.1, "depth is profile-independent");
            let max = exact
                .0
                .iter()
                .zip(&fast.0)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap_or(0);
            assert!(max <= bound, "blend {blend}: max colour difference {max}");
            assert!(
                exact.0.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 30_000,
                "scene draws pixels"
            );
        }
    }

    #[test]
    fn context_keeps_profile_and_threads() {
        let mut c = Context::with_profile(4, 4, Profile::Fast).unwrap();
        assert_eq!(c.profile(), Profile::Fast);
        assert_eq!(c.threads(), 1);
        c.set_threads(3);
        assert_eq!(c.threads(), 3);
        c.set_threads(0);
        assert!(c.threads() >= 1);
    }
}
