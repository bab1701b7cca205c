//! Level of detail (GL 1.5 §3.8.8, the scale factor ρ of eq. 3.17, with the
//! GL 1.4 texture LOD bias): how much a texture is minified at a fragment.
//!
//! Contract:
//!
//! * **Takes** the fragment's texture coordinates `(s, t, r)` *already
//!   divided by q* and their partial derivatives with respect to window x
//!   and y ([`CoordDerivatives`]), the texture object (the sizes of its
//!   `level_base` image and its LOD parameters) and the texture unit's own
//!   `GL_TEXTURE_LOD_BIAS` (`glTexEnv` with `GL_TEXTURE_FILTER_CONTROL`).
//! * **Hands on** λ, the level of detail that [`super::sample::sample`]
//!   takes: finite or ±∞ but never NaN, already biased and clamped to
//!   `[TEXTURE_MIN_LOD, TEXTURE_MAX_LOD]`.
//! * The rasterizer interpolates `s/w, t/w, r/w, q/w` linearly in window
//!   coordinates (perspective correction through 1/w); each is a plane
//!   `value + dx·Δx + dy·Δy`. [`derivatives_projective`] turns those planes,
//!   evaluated at the fragment, into the divided coordinates and their
//!   exact derivatives (the quotient rule), which is what [`lod`] takes.
//! * Cube maps (§3.8.6): the derivatives are those of the direction
//!   `(rx, ry, rz)`; [`lod`] carries them through the face projection of
//!   table 3.19 to derivatives of the face's `s, t`.
//! * Two evaluations ([`LodEvaluation`]), chosen by
//!   `GL_PERSPECTIVE_CORRECTION_HINT` (the hint on the quality of texture
//!   coordinate interpolation): `GL_NICEST` takes the exact derivatives at
//!   each fragment and λ = log₂ ρ, the spec's real-number form; otherwise
//!   λ is evaluated once per 2 × 2 quad of pixels, from forward differences
//!   ([`derivatives_quad`]) and a log₂ that is linear between powers of two
//!   ([`log2_rho`]), as Mesa's rasterizers and GPUs do. The quad form is the
//!   default: it is what images made with Mesa show, and §3.8.8 allows it
//!   (see [`LodEvaluation::PerQuad`] for how far it may move λ).
//!
//! Never panics and allocates nothing; every input, NaN and ∞ included,
//! gives a λ that is not NaN.

use super::object::{SamplerParams, TextureObject, MAX_LEVELS};
use crate::ffi::enums::GL_NICEST;
use crate::ffi::types::GLenum;
use super::sample::cube_axes;
use super::Target;

/// `GL_MAX_TEXTURE_LOD_BIAS` (GL 1.4 §3.8.8): the bound on the summed
/// object and unit biases. A bias as large as the number of levels already
/// reaches from any level to any other, so a larger bound would change
/// nothing but λ values that are clamped to a level anyway.
pub const MAX_TEXTURE_LOD_BIAS: f32 = MAX_LEVELS as f32;

/// How λ is evaluated at a fragment (§3.8.8 lets an implementation
/// approximate ρ; this chooses between the exact form and the usual one).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LodEvaluation {
    /// The exact derivatives at the fragment's centre
    /// ([`derivatives_projective`]) and λ = log₂ ρ.
    PerFragment,
    /// One λ for each 2 × 2 quad of window pixels whose lower left pixel
    /// has even x and y: the derivatives are the forward differences of the
    /// divided coordinates between that pixel's centre and its right and
    /// upper neighbours ([`derivatives_quad`]), and log₂ ρ is linear between
    /// powers of two ([`log2_rho`]). Against [`Self::PerFragment`], λ moves
    /// by at most [`QUAD_LOG2_MAX_ERROR`] through the logarithm, plus the
    /// change of the exact λ across the quad (a difference is the mean
    /// derivative between two pixel centres).
    #[default]
    PerQuad,
}

impl LodEvaluation {
    /// The evaluation `GL_PERSPECTIVE_CORRECTION_HINT`'s mode asks for.
    pub fn from_hint(mode: GLenum) -> Self {
        if mode == GL_NICEST {
            LodEvaluation::PerFragment
        } else {
            LodEvaluation::PerQuad
        }
    }
}

/// How far below log₂ ρ the quad evaluation's logarithm may be:
/// `max over m ∈ [1, 2) of (log₂ m − (m − 1)) / 2`, at `m = 1/ln 2`
/// (the logarithm is taken of ρ², hence the half).
pub const QUAD_LOG2_MAX_ERROR: f64 = 0.043_035_667;

/// The partial derivatives of the divided texture coordinates at one
/// fragment, with respect to window x and y (one pixel steps).
///
/// `dx = (∂s/∂x, ∂t/∂x, ∂r/∂x)`, `dy = (∂s/∂y, ∂t/∂y, ∂r/∂y)`, where
/// `s, t, r` are the coordinates after division by q (the values handed to
/// [`super::sample::sample`]). Components a target does not use (t and r
/// of a 1D texture, r of a 2D texture) are ignored.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CoordDerivatives {
    pub dx: [f64; 3],
    pub dy: [f64; 3],
}

/// A quantity that is linear in window coordinates, evaluated at one
/// fragment: its value there and its (constant) gradient.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    pub value: f64,
    pub dx: f64,
    pub dy: f64,
}

/// The divided coordinates `(s/q, t/q, r/q)` and their derivatives, from
/// the window-linear planes of the numerators `num = [s/w, t/w, r/w]` and of
/// the denominator `den = q/w` (the rasterizer's perspective-correct
/// interpolation). By the quotient rule, for `c = n/d`,
/// `∂c/∂x = (∂n/∂x · d − n · ∂d/∂x) / d²`, and likewise for y.
///
/// A zero or non-finite denominator gives non-finite results, which
/// [`lod`] and [`super::sample::sample`] accept.
#[inline(always)]
pub fn derivatives_projective(num: [Plane; 3], den: Plane) -> ([f64; 3], CoordDerivatives) {
    let inv = 1.0 / den.value;
    let inv2 = inv * inv;
    let mut d = CoordDerivatives::default();
    for a in 0..3 {
        let n = num[a];
        d.dx[a] = (n.dx * den.value - n.value * den.dx) * inv2;
        d.dy[a] = (n.dy * den.value - n.value * den.dy) * inv2;
    }
    (divided(num, den), d)
}

/// The divided coordinates alone, as [`derivatives_projective`] gives them.
#[inline(always)]
pub fn divided(num: [Plane; 3], den: Plane) -> [f64; 3] {
    let inv = 1.0 / den.value;
    num.map(|n| n.value * inv)
}

/// The derivatives of the divided coordinates as [`LodEvaluation::PerQuad`]
/// takes them: the same planes as [`derivatives_projective`] (evaluated at
/// the fragment), moved back by `offset` pixels (`[x mod 2, y mod 2]` of
/// the fragment) to the quad's lower left pixel `o`; then
/// `∂c/∂x ≈ c(o + (1, 0)) − c(o)` and `∂c/∂y ≈ c(o + (0, 1)) − c(o)` for each
/// divided coordinate `c = n/d`.
///
/// The neighbours may lie outside the primitive, where the planes are
/// extrapolated; a denominator that reaches zero there gives non-finite
/// derivatives, which [`lod`] accepts.
#[inline(always)]
pub fn derivatives_quad(num: [Plane; 3], den: Plane, offset: [f64; 2]) -> CoordDerivatives {
    let at = |p: Plane, fx: f64, fy: f64| p.value + (fx - offset[0]) * p.dx + (fy - offset[1]) * p.dy;
    let coords = |fx: f64, fy: f64| {
        let inv = 1.0 / at(den, fx, fy);
        num.map(|n| at(n, fx, fy) * inv)
    };
    let (o, right, up) = (coords(0.0, 0.0), coords(1.0, 0.0), coords(0.0, 1.0));
    CoordDerivatives { dx: [0, 1, 2].map(|a| right[a] - o[a]), dy: [0, 1, 2].map(|a| up[a] - o[a]) }
}

/// λ_base = log₂ ρ as `eval` computes it. [`LodEvaluation::PerQuad`] writes
/// `ρ² = 2^e · m` with `m ∈ [1, 2)` and takes `(e + m − 1) / 2`: exact at
/// every power of two (so the nearest-level choice, whose boundaries lie on
/// them, is the exact one), and at most [`QUAD_LOG2_MAX_ERROR`] below
/// between. ρ = 0 gives −∞, ρ = ∞ gives ∞, NaN stays NaN; a ρ² below the
/// normal range (ρ < 2⁻⁵¹¹, far into magnification) reads its exponent
/// field as −1023. The per-quad form has no branch, so span loops
/// vectorise.
#[inline(always)]
pub fn log2_rho(rho: f64, eval: LodEvaluation) -> f64 {
    if eval == LodEvaluation::PerFragment {
        return rho.log2();
    }
    log2_rho_squared(rho * rho, eval)
}

/// [`log2_rho`] from ρ² (what [`scale_factor_squared`] gives, so the
/// per-quad form takes no square root): the exact form is `log₂ √(ρ²)`, the
/// per-quad form reads `ρ²`'s exponent and mantissa as [`log2_rho`] says.
#[inline(always)]
pub fn log2_rho_squared(sq: f64, eval: LodEvaluation) -> f64 {
    if eval == LodEvaluation::PerFragment {
        return sq.sqrt().log2();
    }
    let bits = sq.to_bits();
    let e = ((bits >> 52) & 0x7FF) as i64 - 1023;
    let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | 1.0f64.to_bits());
    let approx = 0.5 * (e as f64 + (m - 1.0));
    let approx = if sq > 0.0 { approx } else { f64::NEG_INFINITY };
    let approx = if sq < f64::INFINITY { approx } else { f64::INFINITY };
    if sq.is_nan() {
        sq
    } else {
        approx
    }
}

/// The scale factor ρ of §3.8.8 (eq. 3.17) in its exact form:
/// with `u = w_t·s`, `v = h_t·t`, `w = d_t·r` (`size = [w_t, h_t, d_t]`, the
/// `level_base` image without border),
///
/// `ρ = max{ √((∂u/∂x)² + (∂v/∂x)² + (∂w/∂x)²), √((∂u/∂y)² + (∂v/∂y)² + (∂w/∂y)²) }`.
///
/// A size of 0 removes its axis (the spec's lower-dimensional forms for
/// 1D and 2D textures).
#[inline(always)]
pub fn scale_factor(d: &CoordDerivatives, size: [f64; 3]) -> f64 {
    scale_factor_squared(d, size).sqrt()
}

/// ρ² of [`scale_factor`]: the larger squared length. (The square root
/// is monotonic and correctly rounded, so `√(ρ²)` is `max` of the two
/// lengths' square roots, bit for bit.)
#[inline(always)]
pub fn scale_factor_squared(d: &CoordDerivatives, size: [f64; 3]) -> f64 {
    let len2 = |g: &[f64; 3]| {
        let (u, v, w) = (g[0] * size[0], g[1] * size[1], g[2] * size[2]);
        u * u + v * v + w * w
    };
    // NaN-propagating max: a NaN length must not be hidden by the other.
    let (lx, ly) = (len2(&d.dx), len2(&d.dy));
    if lx.is_nan() || ly.is_nan() {
        f64::NAN
    } else {
        lx.max(ly)
    }
}

/// λ from ρ (§3.8.8): `λ_base = log₂ ρ`,
/// `λ' = λ_base + clamp(bias_texobj + bias_texunit, ±MAX_TEXTURE_LOD_BIAS)`,
/// and λ is λ' clamped to `[TEXTURE_MIN_LOD, TEXTURE_MAX_LOD]` (where
/// `MIN_LOD > MAX_LOD`, which the spec leaves undefined, gives `MAX_LOD`).
///
/// ρ = 0 gives λ_base = −∞ (the most magnified); a NaN ρ (derivatives
/// that are NaN, or ∞ − ∞) is taken as ρ = 1, λ_base = 0. The logarithm
/// is [`log2_rho`]'s for `eval`.
#[inline(always)]
pub fn lambda(rho: f64, eval: LodEvaluation, params: &SamplerParams, unit_bias: f32) -> f64 {
    biased(if rho.is_nan() { 0.0 } else { log2_rho(rho, eval) }, params, unit_bias)
}

/// [`lambda`] from ρ² ([`scale_factor_squared`]), through
/// [`log2_rho_squared`]: what sampling computes (the exact form gives the
/// same bits as [`lambda`] of the exact ρ; a ρ so large or small that its
/// square leaves the `f64` range selects the same level either way).
#[inline(always)]
pub fn lambda_squared(sq: f64, eval: LodEvaluation, params: &SamplerParams, unit_bias: f32) -> f64 {
    biased(if sq.is_nan() { 0.0 } else { log2_rho_squared(sq, eval) }, params, unit_bias)
}

/// λ_base with the biases added and the clamps of §3.8.8 applied.
#[inline(always)]
fn biased(base: f64, params: &SamplerParams, unit_bias: f32) -> f64 {
    let max_bias = MAX_TEXTURE_LOD_BIAS as f64;
    let bias = params.lod_bias as f64 + unit_bias as f64;
    // A NaN bias (glTexEnvf with NaN) counts as no bias.
    let bias = if bias.is_nan() { 0.0 } else { bias.clamp(-max_bias, max_bias) };
    let l = base + bias;
    let (lo, hi) = (params.min_lod as f64, params.max_lod as f64);
    let l = if lo.is_nan() { l } else { l.max(lo) };
    let l = if hi.is_nan() { l } else { l.min(hi) };
    if l.is_nan() {
        0.0
    } else {
        l
    }
}

/// The level of detail λ of `tex` at a fragment (§3.8.8): the scale factor
/// of the `level_base` image ([`scale_factor`]) through [`lambda`].
///
/// `coord` is `(s, t, r)` divided by q (for a cube map the direction, from
/// which the face is chosen as in §3.8.6), `d` their derivatives
/// ([`CoordDerivatives`], exact or from [`derivatives_quad`]), `unit_bias`
/// the unit's `GL_TEXTURE_LOD_BIAS`, `eval` the logarithm's form.
/// A texture without a `level_base` image gives 0.
pub fn lod(tex: &TextureObject, coord: [f64; 3], d: &CoordDerivatives, unit_bias: f32, eval: LodEvaluation) -> f64 {
    let base = tex.params.base_level;
    if base < 0 || base as usize >= MAX_LEVELS {
        return 0.0;
    }
    if tex.target == Target::CubeMap {
        let (face, face_d) = cube_face_derivatives(coord, d);
        let Some(img) = tex.image(face, base as usize) else { return 0.0 };
        let sq = scale_factor_squared(&face_d, [img.width as f64, img.height as f64, 0.0]);
        return lambda_squared(sq, eval, &tex.params, unit_bias);
    }
    let Some(img) = tex.image(0, base as usize) else { return 0.0 };
    let size = [
        img.width as f64,
        if img.dims >= 2 { img.height as f64 } else { 0.0 },
        if img.dims >= 3 { img.depth as f64 } else { 0.0 },
    ];
    lambda_squared(scale_factor_squared(d, size), eval, &tex.params, unit_bias)
}

/// The cube face that `r` selects and the derivatives of that face's
/// `(s, t)` (in `dx[0..2]`, `dy[0..2]`), from those of `r`.
///
/// With `s = (sc/|ma| + 1)/2` (table 3.19), `∂s = ½ · (∂sc·|ma| − sc·∂|ma|) / ma²`
/// and `∂|ma| = sign(ma)·∂ma`; the same for t. The face is held fixed
/// across the pixel, as it is for the fragment's sample.
pub fn cube_face_derivatives(r: [f64; 3], d: &CoordDerivatives) -> (usize, CoordDerivatives) {
    let r = r.map(|c| if c.is_nan() { 0.0 } else { c });
    let (face, axes) = cube_axes(r);
    let ma = r[axes.ma];
    let ama = ma.abs();
    let sgn = if ma < 0.0 { -1.0 } else { 1.0 };
    let inv = 1.0 / (ma * ma);
    let sc = axes.sc_sign * r[axes.sc];
    let tc = axes.tc_sign * r[axes.tc];
    let project = |g: &[f64; 3]| {
        let dma = sgn * g[axes.ma];
        let dsc = axes.sc_sign * g[axes.sc];
        let dtc = axes.tc_sign * g[axes.tc];
        [0.5 * (dsc * ama - sc * dma) * inv, 0.5 * (dtc * ama - tc * dma) * inv, 0.0]
    };
    (face, CoordDerivatives { dx: project(&d.dx), dy: project(&d.dy) })
}

#[cfg(test)]
mod tests {
    //! The quad evaluation against the exact one: its logarithm's error
    //! bound, and its differences against the exact derivatives.

    use super::*;
    use proptest::prelude::*;

    #[test]
    fn quad_log2_is_exact_at_powers_of_two_and_at_most_its_bound_below_between() {
        for k in -40..40 {
            let rho = 2f64.powi(k);
            assert_eq!(log2_rho(rho, LodEvaluation::PerQuad), k as f64);
            // The nearest-level boundaries, λ = k + ½, are powers of two of ρ².
            // (ρ² itself is one rounding away from the power of two.)
            let half = 2f64.powf(k as f64 + 0.5);
            assert!((log2_rho(half, LodEvaluation::PerQuad) - (k as f64 + 0.5)).abs() < 1e-15);
        }
        let mut worst = 0.0f64;
        for i in 0..=100_000 {
            let rho = 1.0 + i as f64 / 100_000.0;
            let err = rho.log2() - log2_rho(rho, LodEvaluation::PerQuad);
            assert!(err >= -1e-15, "never above log₂ ρ: {rho} by {err}");
            worst = worst.max(err);
        }
        assert!(worst <= QUAD_LOG2_MAX_ERROR && worst > QUAD_LOG2_MAX_ERROR - 1e-9, "worst {worst}");
        assert_eq!(log2_rho(0.0, LodEvaluation::PerQuad), f64::NEG_INFINITY);
        assert_eq!(log2_rho(f64::INFINITY, LodEvaluation::PerQuad), f64::INFINITY);
        assert!(log2_rho(f64::NAN, LodEvaluation::PerQuad).is_nan());
        assert!(log2_rho(1e-160, LodEvaluation::PerQuad) < -500.0, "ρ² below the normal range");
        assert_eq!(log2_rho(-2.0, LodEvaluation::PerQuad), 1.0, "ρ is a length; its square decides");
    }

    proptest! {
        /// λ from ρ² (what sampling computes) against λ from ρ: the exact
        /// form gives the same bits; the per-quad form differs only by the
        /// rounding of squaring √(ρ²) again.
        #[test]
        fn lambda_from_rho_squared_matches_lambda_from_rho(d in proptest::collection::vec(-4.0f64..4.0, 6), size in [1.0f64..512.0, 1.0f64..512.0, 0.0f64..64.0], bias in -3.0f32..3.0) {
            let d = CoordDerivatives { dx: [d[0], d[1], d[2]], dy: [d[3], d[4], d[5]] };
            let p = SamplerParams::default();
            let (rho, sq) = (scale_factor(&d, size), scale_factor_squared(&d, size));
            prop_assert_eq!(rho.to_bits(), sq.sqrt().to_bits());
            let exact = |e| (lambda(rho, e, &p, bias), lambda_squared(sq, e, &p, bias));
            let (a, b) = exact(LodEvaluation::PerFragment);
            prop_assert_eq!(a.to_bits(), b.to_bits());
            let (a, b) = exact(LodEvaluation::PerQuad);
            prop_assert!((a - b).abs() <= 1e-12, "{} vs {}", a, b);
        }
    }

    /// Planes of `(s/w, t/w, r/w)` and `q/w` at window position `p`, from
    /// their values at the origin and their gradients.
    fn planes(c: &[f64; 12], p: [f64; 2]) -> ([Plane; 3], Plane) {
        let plane = |k: usize| Plane { value: c[3 * k] + p[0] * c[3 * k + 1] + p[1] * c[3 * k + 2], dx: c[3 * k + 1], dy: c[3 * k + 2] };
        ([plane(0), plane(1), plane(2)], plane(3))
    }

    fn length(g: &[f64; 3], size: [f64; 3]) -> f64 {
        (0..3).map(|a| (g[a] * size[a]).powi(2)).sum::<f64>().sqrt()
    }

    proptest! {
        /// Every fragment of a quad gets the quad's derivatives, and on a
        /// projective plane each difference is the mean of the exact
        /// derivative between the two pixel centres it spans: its length
        /// lies between the exact lengths there (the derivative of `n/d`
        /// along a line keeps its direction), so ρ lies between the exact
        /// ρ's bounds over the quad, and λ within those bounds' logarithms,
        /// less [`QUAD_LOG2_MAX_ERROR`].
        #[test]
        fn quad_lambda_lies_within_the_exact_lambdas_across_the_quad(
            num in proptest::collection::vec(-50.0f64..50.0, 9),
            den in (0.5f64..4.0, -0.05f64..0.05, -0.05f64..0.05),
            origin in (0u32..500, 0u32..500),
        ) {
            let c: [f64; 12] = [num[0], num[1], num[2], num[3], num[4], num[5], num[6], num[7], num[8], den.0, den.1, den.2];
            let o = [(2 * origin.0) as f64, (2 * origin.1) as f64];
            // q/w must stay positive over the quad and its neighbours.
            let q_at = |p: [f64; 2]| c[9] + p[0] * c[10] + p[1] * c[11];
            prop_assume!([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]].iter().all(|d| q_at([o[0] + d[0], o[1] + d[1]]) > 0.1));
            let size = [64.0, 32.0, 0.0];
            let mut quad_d = Vec::new();
            for f in [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]] {
                let (n, d) = planes(&c, [o[0] + f[0], o[1] + f[1]]);
                quad_d.push(derivatives_quad(n, d, f));
            }
            let rho = scale_factor(&quad_d[0], size);
            for d in &quad_d[1..] {
                let r = scale_factor(d, size);
                prop_assert!((r - rho).abs() <= 1e-9 * rho.max(1e-6), "one ρ per quad: {} and {}", rho, r);
            }
            let exact = |p: [f64; 2]| {
                let (n, d) = planes(&c, p);
                derivatives_projective(n, d).1
            };
            let (e0, ex, ey) = (exact(o), exact([o[0] + 1.0, o[1]]), exact([o[0], o[1] + 1.0]));
            let (lx, ly) = ((length(&e0.dx, size), length(&ex.dx, size)), (length(&e0.dy, size), length(&ey.dy, size)));
            let lo = lx.0.min(lx.1).max(ly.0.min(ly.1));
            let hi = lx.0.max(lx.1).max(ly.0.max(ly.1));
            let slack = 1e-9 * hi.max(1e-6);
            prop_assert!(rho >= lo - slack && rho <= hi + slack, "ρ {} outside [{}, {}]", rho, lo, hi);
            let p = SamplerParams::default();
            let l = lambda(rho, LodEvaluation::PerQuad, &p, 0.0);
            if lo > 1e-6 {
                prop_assert!(l >= lo.log2() - QUAD_LOG2_MAX_ERROR - 1e-9 && l <= hi.log2() + 1e-9, "λ {} for exact [{}, {}]", l, lo.log2(), hi.log2());
            }
        }

        /// With no perspective (q/w constant) the coordinates are affine and
        /// the differences are the exact derivatives.
        #[test]
        fn quad_differences_are_the_exact_derivatives_without_perspective(
            num in proptest::collection::vec(-50.0f64..50.0, 9),
            q in 0.5f64..4.0,
            f in (0u32..2, 0u32..2),
        ) {
            let c: [f64; 12] = [num[0], num[1], num[2], num[3], num[4], num[5], num[6], num[7], num[8], q, 0.0, 0.0];
            let p = [10.0 + f.0 as f64, 20.0 + f.1 as f64];
            let (n, d) = planes(&c, p);
            let quad = derivatives_quad(n, d, [f.0 as f64, f.1 as f64]);
            let exact = derivatives_projective(n, d).1;
            for a in 0..3 {
                prop_assert!((quad.dx[a] - exact.dx[a]).abs() <= 1e-12 * (1.0 + exact.dx[a].abs()) * 50.0);
                prop_assert!((quad.dy[a] - exact.dy[a]).abs() <= 1e-12 * (1.0 + exact.dy[a].abs()) * 50.0);
            }
        }
    }

    #[test]
    fn the_nicest_perspective_hint_asks_for_the_exact_form() {
        use crate::ffi::enums::{GL_DONT_CARE, GL_FASTEST};
        assert_eq!(LodEvaluation::from_hint(GL_NICEST), LodEvaluation::PerFragment);
        assert_eq!(LodEvaluation::from_hint(GL_FASTEST), LodEvaluation::PerQuad);
        assert_eq!(LodEvaluation::from_hint(GL_DONT_CARE), LodEvaluation::PerQuad);
    }
}
