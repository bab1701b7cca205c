//! Texture sampling (GL 1.5 §3.8.6–3.8.9, and §3.8.14 / ARB_shadow for
//! depth textures): the value a texture unit reads for a texture
//! coordinate and a level of detail.
//!
//! Contract:
//!
//! * **Takes** a texture object that the caller has found complete
//!   (§3.8.10; an incomplete texture disables its unit, so it is never
//!   sampled), the coordinates `(s, t, r)` already divided by q (for a cube
//!   map the direction `(rx, ry, rz)`), and λ from [`super::lod::lod`].
//! * **Hands on** the filtered texel as `[f64; 4]` in the stored layout of
//!   [`super::BaseFormat`] (see the module [`super`]) for the base format
//!   [`sample_base_format`] names: a depth texture comes out as the
//!   LUMINANCE, INTENSITY or ALPHA texel its `GL_DEPTH_TEXTURE_MODE` makes
//!   of the depth (or of the comparison result, under
//!   `GL_COMPARE_R_TO_TEXTURE`).
//! * **Reads** the object's sampler parameters (filters, wrap modes, border
//!   colour, base and max level, compare mode and function, depth texture
//!   mode) and its images.
//! * Arithmetic is `f64` from the coordinate to the filtered value, which is
//!   handed on unrounded (the tests compare with an independent f64
//!   reference: they agree to a few units of the last place).
//! * Never panics and allocates nothing. NaN coordinates count as 0; ±∞ and
//!   coordinates of any size wrap or clamp (the period reduction of REPEAT
//!   and MIRRORED_REPEAT is exact in `f64`, but for REPEAT's `s + 1` when
//!   −1 < s < 0, within 2⁻⁵³); a missing or malformed image
//!   (which a complete texture does not have) gives `(0, 0, 0, 1)`.
//!
//! Where GL 1.5 is silent or loose, the choices made are those of later GL
//! versions (the texel-index wrap table of GL 2.1 and up) and of Mesa:
//! `GL_CLAMP` with NEAREST filtering never selects the border at s = 1 (the
//! index is clamped to `size − 1`); a major-axis tie in cube-face selection
//! goes to x over y over z.

use super::object::{SamplerParams, TextureObject, MAX_LEVELS};
use super::{BaseFormat, Image, Target};
use crate::ffi::*;

/// What [`sample`] returns when there is nothing to sample (a missing
/// level): the value of a disabled unit's texture, opaque black.
const MISSING: [f64; 4] = [0.0, 0.0, 0.0, 1.0];

/// The base format the env stage must read [`sample`]'s result as: the
/// `level_base` image's base format, except that a depth texture reads as
/// its `GL_DEPTH_TEXTURE_MODE` (LUMINANCE, INTENSITY or ALPHA;
/// ARB_depth_texture). A texture without that image gives RGBA.
pub fn sample_base_format(tex: &TextureObject) -> BaseFormat {
    let base = tex.params.base_level;
    let img = if (0..MAX_LEVELS as i32).contains(&base) { tex.image(0, base as usize) } else { None };
    match img.map(|i| i.base) {
        Some(BaseFormat::DepthComponent) => depth_mode_format(tex.params.depth_texture_mode),
        Some(b) => b,
        None => BaseFormat::Rgba,
    }
}

fn depth_mode_format(mode: GLenum) -> BaseFormat {
    match mode {
        GL_INTENSITY => BaseFormat::Intensity,
        GL_ALPHA => BaseFormat::Alpha,
        _ => BaseFormat::Luminance,
    }
}

/// Samples `tex` at `coord = (s, t, r)` (divided by q; the direction for a
/// cube map) with level of detail `lambda` (§3.8.8–3.8.9):
///
/// * λ > c is minification and uses `TEXTURE_MIN_FILTER`, otherwise
///   `TEXTURE_MAG_FILTER` on `level_base`; the switch-over point c is 0.5
///   when the magnification filter is LINEAR and the minification filter
///   NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR, else 0 (§3.8.9).
///   A NaN λ is magnification.
/// * Mipmapped minification chooses levels as [`select_levels`] says.
/// * Each level is filtered by NEAREST or LINEAR (§3.8.8:
///   linear, bilinear, trilinear by the image's dimensionality) after the
///   wrap modes of §3.8.7.
///
/// Returns the texel in the stored layout of [`sample_base_format`].
pub fn sample(tex: &TextureObject, coord: [f64; 3], lambda: f64) -> [f64; 4] {
    let p = &tex.params;
    let nan0 = |c: f64| if c.is_nan() { 0.0 } else { c };
    let coord = [nan0(coord[0]), nan0(coord[1]), nan0(coord[2])];
    let (face, st) = if tex.target == Target::CubeMap {
        let f = cube_face(coord);
        (f.face, [f.s, f.t, 0.0])
    } else {
        (0, coord)
    };
    let base = p.base_level;
    if base < 0 || base as usize >= MAX_LEVELS {
        return MISSING;
    }
    let base = base as usize;
    let Some(base_img) = tex.image(face, base).filter(|i| usable(i)) else { return MISSING };
    let depth = base_img.base == BaseFormat::DepthComponent;
    // Comparison (ARB_shadow, GL 1.5 §3.8.14) applies to depth textures only;
    // r is clamped to [0, 1].
    let compare = (depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE)
        .then(|| (coord[2].clamp(0.0, 1.0), p.compare_func));

    let c = switch_over(p);
    let v = if lambda > c {
        match select_levels(p, lambda, base, last_level(p, base_img, base)) {
            Levels::One { level, linear } => match level_image(tex, face, level) {
                Some(img) => filter(img, p, st, linear, compare),
                None => return MISSING,
            },
            Levels::Two { levels: [l1, l2], frac, linear } => {
                let (Some(i1), Some(i2)) = (level_image(tex, face, l1), level_image(tex, face, l2)) else {
                    return MISSING;
                };
                let t1 = filter(i1, p, st, linear, compare);
                let t2 = filter(i2, p, st, linear, compare);
                // τ = (1 − frac(λ))·τ₁ + frac(λ)·τ₂ (§3.8.8).
                let mut t = [0.0; 4];
                for ch in 0..4 {
                    t[ch] = (1.0 - frac) * t1[ch] + frac * t2[ch];
                }
                t
            }
        }
    } else {
        filter(base_img, p, st, p.mag_filter == GL_LINEAR, compare)
    };
    finish(v, depth, p.depth_texture_mode)
}

/// The switch-over point c between magnification and minification (§3.8.9).
pub fn switch_over(p: &SamplerParams) -> f64 {
    if p.mag_filter == GL_LINEAR
        && (p.min_filter == GL_NEAREST_MIPMAP_NEAREST || p.min_filter == GL_NEAREST_MIPMAP_LINEAR)
    {
        0.5
    } else {
        0.0
    }
}

/// Which level(s) minification reads, and how each is filtered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Levels {
    /// One level, filtered by NEAREST (`linear == false`) or LINEAR.
    One { level: usize, linear: bool },
    /// Two adjacent levels blended by `frac` (the weight of the second).
    Two { levels: [usize; 2], frac: f64, linear: bool },
}

/// The levels a minifying λ (λ > c) selects (§3.8.8, "Mipmapping"), with
/// `base = level_base` and `q` the last level used
/// ([`TextureObject::max_level_used`]):
///
/// * NEAREST, LINEAR: `level_base`.
/// * `*_MIPMAP_NEAREST`: d = `level_base` if λ ≤ ½;
///   `level_base + ⌈λ + ½⌉ − 1` if λ > ½ and `level_base + λ ≤ q + ½`;
///   q otherwise.
/// * `*_MIPMAP_LINEAR`: d₁ = d₂ = q if `level_base + λ ≥ q`, otherwise
///   d₁ = `level_base + ⌊λ⌋`, d₂ = d₁ + 1, blended by frac(λ).
///
/// An unknown filter enum (which `glTexParameter` refuses) is NEAREST.
pub fn select_levels(p: &SamplerParams, lambda: f64, base: usize, q: usize) -> Levels {
    select_levels_for(p.min_filter, lambda, base, q)
}

/// [`select_levels`] for the minification filter `min_filter`: a loop over
/// many fragments with one filter passes it as a constant, so that the
/// choice of formula leaves the loop.
#[inline(always)]
pub fn select_levels_for(min_filter: GLenum, lambda: f64, base: usize, q: usize) -> Levels {
    let (b, qf) = (base as f64, q as f64);
    match min_filter {
        GL_LINEAR => Levels::One { level: base, linear: true },
        GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
            let linear = min_filter == GL_LINEAR_MIPMAP_NEAREST;
            let level = if lambda <= 0.5 {
                base
            } else if b + lambda <= qf + 0.5 {
                // Here ½ < λ ≤ q − base + ½, so the sum is a small level number.
                base + ((lambda + 0.5).ceil() as usize).saturating_sub(1)
            } else {
                q
            };
            Levels::One { level: level.min(q), linear }
        }
        GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_LINEAR => {
            let linear = min_filter == GL_LINEAR_MIPMAP_LINEAR;
            if b + lambda >= qf || lambda.is_nan() {
                Levels::One { level: q, linear }
            } else {
                let fl = crate::numeric::floor(lambda);
                // λ > c ≥ 0 for minification; a caller passing λ < 0 gets
                // level_base. Here λ < q − base < MAX_LEVELS, so ⌊λ⌋ is
                // below it too, and the clamped value converts exactly.
                let levels = fl.max(0.0).min(MAX_LEVELS as f64);
                // SAFETY: `levels` is finite, in [0, MAX_LEVELS].
                let d1 = base + unsafe { levels.to_int_unchecked::<u32>() } as usize;
                let frac = if fl < 0.0 { 0.0 } else { lambda - fl };
                Levels::Two { levels: [d1.min(q), (d1 + 1).min(q)], frac, linear }
            }
        }
        _ => Levels::One { level: base, linear: false },
    }
}

/// q of §3.8.8: `min(p, level_max)` with `p = ⌊log₂ max(w_b, h_b, d_b)⌋ + level_base`
/// (the sizes of the `level_base` image of the face sampled, on the axes it
/// has), kept within `[level_base, MAX_LEVELS − 1]`: the value of
/// [`TextureObject::max_level_used`], from the image already at hand.
pub(super) fn last_level(p: &SamplerParams, base_img: &Image, base: usize) -> usize {
    let mut m = base_img.width.max(1);
    if base_img.dims >= 2 {
        m = m.max(base_img.height);
    }
    if base_img.dims >= 3 {
        m = m.max(base_img.depth);
    }
    let log2 = 31 - (m as u32).leading_zeros() as usize;
    let q = (base + log2).min(p.max_level.max(0) as usize);
    q.clamp(base, MAX_LEVELS - 1)
}

fn level_image(tex: &TextureObject, face: usize, level: usize) -> Option<&Image> {
    tex.image(face, level).filter(|i| usable(i))
}

/// An image [`filter`] can read without going out of bounds: sizes of at
/// least 1 on its axes, a border of 0 or 1, and all its texels present.
pub(super) fn usable(img: &Image) -> bool {
    if !(1..=3).contains(&img.dims) || !(0..=1).contains(&img.border) || img.width < 1 {
        return false;
    }
    if (img.dims >= 2 && img.height < 1) || (img.dims >= 3 && img.depth < 1) {
        return false;
    }
    let [w, h, d] = img.stored_size();
    (w as usize).checked_mul(h as usize).and_then(|n| n.checked_mul(d as usize)).is_some_and(|n| img.texels.len() >= n)
}

/// Wrap modes of §3.8.7.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

impl Wrap {
    /// An unknown enum (which `glTexParameter` refuses) is REPEAT, the default.
    pub(super) fn from_gl(e: GLenum) -> Wrap {
        match e {
            GL_CLAMP => Wrap::Clamp,
            GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
            GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
            GL_MIRRORED_REPEAT => Wrap::MirroredRepeat,
            _ => Wrap::Repeat,
        }
    }
}

/// The coordinate after the part of §3.8.7 that acts on coordinates:
/// REPEAT keeps the fractional part `s − ⌊s⌋`; MIRRORED_REPEAT mirrors,
/// `s' = frac(s)` when ⌊s⌋ is even and `1 − frac(s)` when it is odd
/// (computed as `(⌊s⌋ + 1) − s`); CLAMP clamps to [0, 1]. The mirror is
/// exact in `f64` for every s (Sterbenz: the operands are within a factor
/// of two, or one is 0), and so is REPEAT's fraction for s ≥ 0 and for
/// s ≤ −1, so a coordinate of 10⁶ (or 10³⁰) keeps its fraction; only for
/// −1 < s < 0 does `s + 1` round, within 2⁻⁵³. CLAMP_TO_EDGE and
/// CLAMP_TO_BORDER, and MIRRORED_REPEAT's final clamp to the edge, act on
/// texel indices ([`fix_index`]), which is the same thing exactly.
/// `WIDE`: the caller is a wide (AVX2 or AVX-512) loop ([`crate::numeric::floor_on`]).
#[inline(always)]
fn wrap_coord<const WIDE: bool>(w: Wrap, s: f64) -> f64 {
    let floor = crate::numeric::floor_on::<WIDE>;
    match w {
        Wrap::Repeat => {
            let f = s - floor(s);
            // ±∞ − ±∞ is NaN: no fraction to keep.
            if f.is_nan() {
                0.0
            } else {
                f
            }
        }
        Wrap::MirroredRepeat => {
            let fl = floor(s);
            let m = if floor(fl * 0.5) == fl * 0.5 { s - fl } else { (fl + 1.0) - s };
            if m.is_nan() {
                0.0
            } else {
                m
            }
        }
        Wrap::Clamp => s.clamp(0.0, 1.0),
        Wrap::ClampToEdge | Wrap::ClampToBorder => s,
    }
}

/// A texel index after the wrap mode (§3.8.7; the index table of GL 2.1
/// and later is the same rule written on indices): REPEAT takes it modulo
/// the size; CLAMP_TO_EDGE and MIRRORED_REPEAT clamp it to `[0, size − 1]`
/// (s clamped to `[1/2N, 1 − 1/2N]`); CLAMP_TO_BORDER to `[−1, size]`
/// (s clamped to `[−1/2N, 1 + 1/2N]`); CLAMP to `[−1, size]` for LINEAR
/// and to `[0, size − 1]` for NEAREST. Indices −1 and `size` are border
/// texels ([`fetch`]).
#[inline(always)]
fn fix_index(w: Wrap, i: i32, n: i32, linear: bool) -> i32 {
    match w {
        Wrap::Repeat => repeat_index(i, n),
        Wrap::ClampToEdge | Wrap::MirroredRepeat => i.clamp(0, n - 1),
        Wrap::ClampToBorder => i.clamp(-1, n),
        Wrap::Clamp => {
            if linear {
                i.clamp(-1, n)
            } else {
                i.clamp(0, n - 1)
            }
        }
    }
}

/// `i mod n` (`rem_euclid`) for `n ≥ 1`, without a division for the
/// indices a wrapped coordinate gives (−1 to n): one add or subtract, and
/// the division only for anything else.
#[inline(always)]
fn repeat_index(i: i32, n: i32) -> i32 {
    let r = if i < 0 {
        i + n
    } else if i >= n {
        i - n
    } else {
        i
    };
    if (0..n).contains(&r) {
        r
    } else {
        i.rem_euclid(n)
    }
}

/// `u = N·s'` (§3.8.8), bounded to `[−2, N + 2]`: beyond that every wrap
/// mode gives the same indices, and the bound keeps the integer conversion
/// exact for ±∞ and 10³⁰. REPEAT and MIRRORED_REPEAT need no bound: their
/// s' lies in [0, 1] (a difference of a value and a floor below it by less
/// than one, rounded, or 0 for NaN), so u is already in `[0, N]`.
/// `WIDE` as for [`crate::numeric::floor_on`].
#[inline(always)]
pub(super) fn scaled<const WIDE: bool>(w: Wrap, s: f64, n: i32) -> f64 {
    match w {
        Wrap::Repeat | Wrap::MirroredRepeat => wrap_coord::<WIDE>(w, s) * n as f64,
        _ => (wrap_coord::<WIDE>(w, s) * n as f64).clamp(-2.0, n as f64 + 2.0),
    }
}

/// NEAREST on one axis (§3.8.8): `i = ⌊u⌋`, wrapped.
/// `WIDE` as for [`crate::numeric::floor_on`].
#[inline(always)]
pub(super) fn nearest_index<const WIDE: bool>(w: Wrap, s: f64, n: i32) -> i32 {
    fix_index(w, crate::numeric::floor_on::<WIDE>(scaled::<WIDE>(w, s, n)) as i32, n, false)
}

/// LINEAR on one axis (§3.8.8): `i₀ = ⌊u − ½⌋`, `i₁ = i₀ + 1`, each
/// wrapped, and `α = frac(u − ½)`, the weight of `i₁`.
#[inline(always)]
pub(super) fn linear_taps(w: Wrap, s: f64, n: i32) -> ([i32; 2], f64) {
    let x = scaled::<false>(w, s, n) - 0.5;
    let f = crate::numeric::floor(x);
    let i0 = f as i32;
    ([fix_index(w, i0, n, true), fix_index(w, i0 + 1, n, true)], x - f)
}

/// Texel (i, j, k) of `img`, indices in `[−1, size]` on its axes (0 on the
/// others): a texel outside `[0, size − 1]` is a border texel, the stored
/// border when the image has one and the border colour when it has none
/// (§3.8.8). The border colour's R, G, B, A land in the stored layout
/// directly (R is L, I or D where the base format has those).
#[inline]
fn fetch(img: &Image, border_color: &[f32; 4], i: i32, j: i32, k: i32) -> [f32; 4] {
    if img.border == 0 {
        let outside = i < 0
            || i >= img.width
            || (img.dims >= 2 && (j < 0 || j >= img.height))
            || (img.dims >= 3 && (k < 0 || k >= img.depth));
        if outside {
            return *border_color;
        }
    }
    img.texel(i, j, k)
}

/// The depth comparison of ARB_shadow / GL 1.5 §3.8.14 (with the functions
/// of EXT_shadow_funcs): 1 when `r func D_t` holds, else 0.
#[inline]
fn compare(r: f64, func: GLenum, dt: f32) -> f64 {
    let dt = dt as f64;
    let pass = match func {
        GL_LEQUAL => r <= dt,
        GL_GEQUAL => r >= dt,
        GL_LESS => r < dt,
        GL_GREATER => r > dt,
        GL_EQUAL => r == dt,
        GL_NOTEQUAL => r != dt,
        GL_ALWAYS => true,
        GL_NEVER => false,
        _ => r <= dt,
    };
    if pass {
        1.0
    } else {
        0.0
    }
}

/// One level filtered by NEAREST or LINEAR on the axes the image has
/// (§3.8.8): for LINEAR the weighted sum of the 2, 4 or 8 texels
/// around u, v, w with weights `(1 − α)` / `α` per axis multiplied. With a
/// depth comparison each texel is compared before it is weighted, which
/// gives percentage-closer filtering (the spec allows any filtering of the
/// comparison results for filters other than NEAREST).
#[inline]
fn filter(img: &Image, p: &SamplerParams, st: [f64; 3], linear: bool, cmp: Option<(f64, GLenum)>) -> [f64; 4] {
    let dims = img.dims as usize;
    let n = [img.width, img.height, img.depth];
    let mut idx = [[0i32; 2]; 3];
    let mut wt = [[1.0f64, 0.0]; 3];
    let mut taps = [1usize; 3];
    for a in 0..dims {
        let w = Wrap::from_gl(p.wrap[a]);
        if linear {
            let (i, alpha) = linear_taps(w, st[a], n[a]);
            idx[a] = i;
            wt[a] = [1.0 - alpha, alpha];
            taps[a] = 2;
        } else {
            idx[a][0] = nearest_index::<false>(w, st[a], n[a]);
        }
    }
    let mut acc = [0.0f64; 4];
    for kk in 0..taps[2] {
        for jj in 0..taps[1] {
            let wjk = wt[1][jj] * wt[2][kk];
            for ii in 0..taps[0] {
                let w = wt[0][ii] * wjk;
                if w == 0.0 {
                    continue;
                }
                let t = fetch(img, &p.border_color, idx[0][ii], idx[1][jj], idx[2][kk]);
                match cmp {
                    Some((r, func)) => {
                        let v = w * compare(r, func, t[0]);
                        for a in acc.iter_mut() {
                            *a += v;
                        }
                    }
                    None => {
                        for ch in 0..4 {
                            acc[ch] += w * t[ch] as f64;
                        }
                    }
                }
            }
        }
    }
    acc
}

/// The filtered value in the stored layout, unrounded. A depth
/// value (or comparison result) v becomes the texel of its depth texture
/// mode: LUMINANCE `(v, v, v, 1)`, INTENSITY `(v, v, v, v)`, ALPHA
/// `(0, 0, 0, v)`.
#[inline]
fn finish(v: [f64; 4], depth: bool, depth_mode: GLenum) -> [f64; 4] {
    if !depth {
        return v;
    }
    let d = v[0];
    match depth_mode_format(depth_mode) {
        BaseFormat::Intensity => [d; 4],
        BaseFormat::Alpha => [0.0, 0.0, 0.0, d],
        _ => [d, d, d, 1.0],
    }
}

/// The face a cube-map direction selects and the coordinates on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeFace {
    /// 0..6: +X, −X, +Y, −Y, +Z, −Z (the order of
    /// `GL_TEXTURE_CUBE_MAP_POSITIVE_X`…, and of [`TextureObject::faces`]).
    pub face: usize,
    pub s: f64,
    pub t: f64,
}

/// How a face's sc, tc and ma come from the direction (table 3.19):
/// `sc = sc_sign · r[sc]`, `tc = tc_sign · r[tc]`, `ma = r[ma]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeAxes {
    pub sc: usize,
    pub sc_sign: f64,
    pub tc: usize,
    pub tc_sign: f64,
    pub ma: usize,
}

/// Table 3.19, by face.
const CUBE_AXES: [CubeAxes; 6] = [
    // +X: sc = −rz, tc = −ry, ma = rx
    CubeAxes { sc: 2, sc_sign: -1.0, tc: 1, tc_sign: -1.0, ma: 0 },
    // −X: sc = +rz, tc = −ry, ma = rx
    CubeAxes { sc: 2, sc_sign: 1.0, tc: 1, tc_sign: -1.0, ma: 0 },
    // +Y: sc = +rx, tc = +rz, ma = ry
    CubeAxes { sc: 0, sc_sign: 1.0, tc: 2, tc_sign: 1.0, ma: 1 },
    // −Y: sc = +rx, tc = −rz, ma = ry
    CubeAxes { sc: 0, sc_sign: 1.0, tc: 2, tc_sign: -1.0, ma: 1 },
    // +Z: sc = +rx, tc = −ry, ma = rz
    CubeAxes { sc: 0, sc_sign: 1.0, tc: 1, tc_sign: -1.0, ma: 2 },
    // −Z: sc = −rx, tc = −ry, ma = rz
    CubeAxes { sc: 0, sc_sign: -1.0, tc: 1, tc_sign: -1.0, ma: 2 },
];

/// The major axis of `r` (§3.8.6): the component of largest magnitude,
/// ties going to x, then y; its sign picks the positive or negative face.
/// `r` must not hold NaN.
pub fn cube_axes(r: [f64; 3]) -> (usize, CubeAxes) {
    let [ax, ay, az] = r.map(f64::abs);
    let axis = if ax >= ay && ax >= az {
        0
    } else if ay >= az {
        1
    } else {
        2
    };
    let face = 2 * axis + usize::from(r[axis] < 0.0);
    (face, CUBE_AXES[face])
}

/// Cube-map face selection (§3.8.6, table 3.19): the face of the major
/// axis of `r = (rx, ry, rz)` and `s = (sc/|ma| + 1)/2`, `t = (tc/|ma| + 1)/2`.
/// The face is then sampled as a 2D texture with the object's S and T
/// wrap modes. NaN components count as 0; the zero direction gives the
/// centre of +X; infinite components give the face's centre line or edge
/// as their limits do (∞/∞ is taken as 1).
pub fn cube_face(r: [f64; 3]) -> CubeFace {
    let r = r.map(|c| if c.is_nan() { 0.0 } else { c });
    let (face, a) = cube_axes(r);
    let ma = r[a.ma].abs();
    let coord = |c: f64| {
        let q = c / ma;
        let q = if q.is_nan() {
            // 0/0 (the zero direction) or ∞/∞.
            if c.is_infinite() {
                c.signum()
            } else {
                0.0
            }
        } else {
            q
        };
        (q + 1.0) * 0.5
    };
    CubeFace { face, s: coord(a.sc_sign * r[a.sc]), t: coord(a.tc_sign * r[a.tc]) }
}

#[cfg(test)]
mod tests {
    //! An independent reference sampler, written from GL 1.5 §3.8.6–3.8.9
    //! and §3.8.14 as the text reads (wrap modes on coordinates, texel sets
    //! and weights listed out, level selection by the formulas, face
    //! selection by table 3.19 as a match), in f64 and without care for
    //! speed, compared with [`sample`] over random textures, parameters,
    //! coordinates and λ.
    //!
    //! Bound: every component of [`sample`] is within 2⁻⁴⁰ of the reference
    //! (both are unrounded `f64` sums of the same products, in different
    //! orders), far inside one step of 8 bits (1/255). The tests print the
    //! largest difference and how many results differ in some bit.

    use super::*;
    use crate::texture::lod::{self, CoordDerivatives, LodEvaluation, Plane};

    const BOUND: f64 = 1.0 / (1u64 << 40) as f64;

    // ----- a small deterministic generator (SplitMix64) -----

    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.unit()
        }
        fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
            xs[self.below(xs.len())]
        }
    }

    const WRAPS: [GLenum; 5] = [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT];
    use crate::texture::test_support::MIN_FILTERS;
    const COMPARE_FUNCS: [GLenum; 8] =
        [GL_LEQUAL, GL_GEQUAL, GL_LESS, GL_GREATER, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER];

    // ----- the reference -----

    /// §3.8.7 on the coordinate, as the text reads.
    fn ref_wrap(mode: GLenum, s: f64, n: i32) -> f64 {
        let s = if s.is_nan() { 0.0 } else { s };
        let n = n as f64;
        let edge = |x: f64| x.max(1.0 / (2.0 * n)).min(1.0 - 1.0 / (2.0 * n));
        match mode {
            GL_REPEAT => {
                if s.is_infinite() {
                    0.0
                } else {
                    s - crate::numeric::floor(s)
                }
            }
            GL_CLAMP => s.clamp(0.0, 1.0),
            GL_CLAMP_TO_EDGE => edge(s),
            GL_CLAMP_TO_BORDER => s.max(-1.0 / (2.0 * n)).min(1.0 + 1.0 / (2.0 * n)),
            GL_MIRRORED_REPEAT => {
                if s.is_infinite() {
                    return edge(0.0);
                }
                // The triangle wave: frac(s) on even periods, 1 − frac(s) on odd.
                edge((s - 2.0 * ((s + 1.0) / 2.0).floor()).abs())
            }
            _ => unreachable!(),
        }
    }

    /// A texel by its index, border texels included; anything outside the
    /// stored image (and, without a border, outside the image) is the
    /// border colour.
    fn ref_texel(img: &Image, bc: [f32; 4], ijk: [i64; 3]) -> [f64; 4] {
        let dims = img.dims as usize;
        let b = img.border as i64;
        let n = [img.width as i64, img.height as i64, img.depth as i64];
        let mut stored = [1i64; 3];
        for a in 0..dims {
            if ijk[a] < -b || ijk[a] >= n[a] + b {
                return crate::numeric::widen4(bc);
            }
            stored[a] = n[a] + 2 * b;
        }
        let off = |a: usize| if a < dims { ijk[a] + b } else { 0 };
        let idx = (off(2) * stored[1] + off(1)) * stored[0] + off(0);
        crate::numeric::widen4(img.texels[idx as usize])
    }

    fn ref_compare(func: GLenum, r: f64, d: f64) -> f64 {
        let pass = match func {
            GL_LEQUAL => r <= d,
            GL_GEQUAL => r >= d,
            GL_LESS => r < d,
            GL_GREATER => r > d,
            GL_EQUAL => r == d,
            GL_NOTEQUAL => r != d,
            GL_ALWAYS => true,
            GL_NEVER => false,
            _ => unreachable!(),
        };
        if pass {
            1.0
        } else {
            0.0
        }
    }

    /// NEAREST and LINEAR (§3.8.8) on one image: the texels and weights listed out.
    fn ref_filter(img: &Image, p: &SamplerParams, st: [f64; 3], linear: bool, cmp: Option<(f64, GLenum)>) -> [f64; 4] {
        let dims = img.dims as usize;
        let n = [img.width, img.height, img.depth];
        // Per axis: the texels it contributes and their weights.
        let mut per_axis: Vec<Vec<(i64, f64)>> = vec![vec![(0, 1.0)]; 3];
        for a in 0..dims {
            let mode = p.wrap[a];
            let u = ref_wrap(mode, st[a], n[a]) * n[a] as f64;
            let nn = n[a] as i64;
            if linear {
                let i0 = crate::numeric::floor(u - 0.5);
                let alpha = (u - 0.5) - i0;
                let (mut i0, mut i1) = (i0 as i64, i0 as i64 + 1);
                if mode == GL_REPEAT {
                    i0 = i0.rem_euclid(nn);
                    i1 = i1.rem_euclid(nn);
                }
                per_axis[a] = vec![(i0, 1.0 - alpha), (i1, alpha)];
            } else {
                let mut i = crate::numeric::floor(u) as i64;
                if mode == GL_REPEAT {
                    i = i.rem_euclid(nn);
                }
                if mode == GL_CLAMP && i == nn {
                    // s = 1 under GL_CLAMP selects the last texel (GL 2.1+).
                    i = nn - 1;
                }
                per_axis[a] = vec![(i, 1.0)];
            }
        }
        let mut out = [0.0; 4];
        for &(k, wk) in &per_axis[2] {
            for &(j, wj) in &per_axis[1] {
                for &(i, wi) in &per_axis[0] {
                    let w = wi * wj * wk;
                    let t = ref_texel(img, p.border_color, [i, j, k]);
                    let t = match cmp {
                        Some((r, func)) => [ref_compare(func, r, t[0]); 4],
                        None => t,
                    };
                    for c in 0..4 {
                        out[c] += w * t[c];
                    }
                }
            }
        }
        out
    }

    /// Table 3.19 as written.
    fn ref_cube(r: [f64; 3]) -> (usize, f64, f64) {
        let [rx, ry, rz] = r.map(|c| if c.is_nan() { 0.0 } else { c });
        let (face, sc, tc, ma) = if rx.abs() >= ry.abs() && rx.abs() >= rz.abs() {
            if rx >= 0.0 {
                (0, -rz, -ry, rx)
            } else {
                (1, rz, -ry, rx)
            }
        } else if ry.abs() >= rz.abs() {
            if ry >= 0.0 {
                (2, rx, rz, ry)
            } else {
                (3, rx, -rz, ry)
            }
        } else if rz >= 0.0 {
            (4, rx, -ry, rz)
        } else {
            (5, -rx, -ry, rz)
        };
        let f = |c: f64| {
            let q = c / ma.abs();
            let q = if q.is_nan() { if c.is_infinite() { c.signum() } else { 0.0 } } else { q };
            (q + 1.0) / 2.0
        };
        (face, f(sc), f(tc))
    }

    /// The whole of §3.8.8–3.8.9 for one fragment.
    fn ref_sample(tex: &TextureObject, coord: [f64; 3], lambda: f64) -> [f64; 4] {
        let p = &tex.params;
        let coord = coord.map(|c| if c.is_nan() { 0.0 } else { c });
        let (face, st) = if tex.target == Target::CubeMap {
            let (f, s, t) = ref_cube(coord);
            (f, [s, t, 0.0])
        } else {
            (0, coord)
        };
        let base = p.base_level as usize;
        let bimg = tex.image(face, base).unwrap();
        let depth = bimg.base == BaseFormat::DepthComponent;
        let cmp = if depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE {
            Some((coord[2].clamp(0.0, 1.0), p.compare_func))
        } else {
            None
        };
        // q: halve the largest size until it is 1.
        let mut m = bimg.width.max(if bimg.dims >= 2 { bimg.height } else { 1 });
        m = m.max(if bimg.dims >= 3 { bimg.depth } else { 1 });
        let mut pp = base;
        while m > 1 {
            m /= 2;
            pp += 1;
        }
        let q = pp.min(p.max_level as usize);
        let c = if p.mag_filter == GL_LINEAR
            && matches!(p.min_filter, GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR)
        {
            0.5
        } else {
            0.0
        };
        let lin = |f: GLenum| matches!(f, GL_LINEAR | GL_LINEAR_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_LINEAR);
        let level = |l: usize, linear: bool| ref_filter(tex.image(face, l).unwrap(), p, st, linear, cmp);
        let v = if lambda > c {
            match p.min_filter {
                GL_NEAREST | GL_LINEAR => level(base, lin(p.min_filter)),
                GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
                    let d = if lambda <= 0.5 {
                        base
                    } else if base as f64 + lambda <= q as f64 + 0.5 {
                        base + (lambda + 0.5).ceil() as usize - 1
                    } else {
                        q
                    };
                    level(d, lin(p.min_filter))
                }
                _ => {
                    let (d1, d2) = if base as f64 + lambda >= q as f64 {
                        (q, q)
                    } else {
                        let d1 = base + crate::numeric::floor(lambda) as usize;
                        (d1, d1 + 1)
                    };
                    let f = lambda - crate::numeric::floor(lambda);
                    let (t1, t2) = (level(d1, lin(p.min_filter)), level(d2, lin(p.min_filter)));
                    if d1 == d2 {
                        t1
                    } else {
                        [0, 1, 2, 3].map(|c| (1.0 - f) * t1[c] + f * t2[c])
                    }
                }
            }
        } else {
            level(base, p.mag_filter == GL_LINEAR)
        };
        if depth {
            let d = v[0];
            match p.depth_texture_mode {
                GL_LUMINANCE => [d, d, d, 1.0],
                GL_INTENSITY => [d; 4],
                GL_ALPHA => [0.0, 0.0, 0.0, d],
                _ => unreachable!(),
            }
        } else {
            v
        }
    }

    // ----- building textures -----

    fn image(
        dims: u8,
        size: [i32; 3],
        border: i32,
        base: BaseFormat,
        mut f: impl FnMut(i32, i32, i32) -> [f32; 4],
    ) -> Image {
        let w = size[0];
        let h = if dims >= 2 { size[1] } else { 1 };
        let d = if dims >= 3 { size[2] } else { 1 };
        let (bj, bk) = (if dims >= 2 { border } else { 0 }, if dims >= 3 { border } else { 0 });
        let mut texels = Vec::new();
        for k in -bk..d + bk {
            for j in -bj..h + bj {
                for i in -border..w + border {
                    texels.push(f(i, j, k));
                }
            }
        }
        Image { dims, width: w, height: h, depth: d, border, internal_format: 0, base, texels, packed: Default::default() }
    }

    fn random_texel(rng: &mut Rng) -> [f32; 4] {
        [0; 4].map(|_| rng.unit() as f32)
    }

    /// A texture of `target` with random texels (and, when `mipmaps`, every
    /// level from a random base level to q), random wrap modes when `wrap`
    /// is None, and a random border colour.
    fn random_texture(
        rng: &mut Rng,
        target: Target,
        border: i32,
        base_format: BaseFormat,
        wrap: Option<GLenum>,
        mipmaps: bool,
    ) -> TextureObject {
        let mut tex = TextureObject::new(1, target);
        let dims: u8 = match target {
            Target::T1D => 1,
            Target::T2D | Target::CubeMap => 2,
            Target::T3D => 3,
        };
        let sizes: &[i32] = if dims == 3 { &[1, 2, 3, 4, 5] } else { &[1, 2, 3, 4, 5, 7, 8, 16] };
        let mut size = [rng.pick(sizes), rng.pick(sizes), rng.pick(sizes)];
        if target == Target::CubeMap {
            size[1] = size[0];
        }
        let p = &mut tex.params;
        p.wrap = [0; 3].map(|_| wrap.unwrap_or_else(|| rng.pick(&WRAPS)));
        p.border_color = random_texel(rng);
        p.base_level = if mipmaps { rng.below(3) as i32 } else { 0 };
        p.max_level = if rng.below(3) == 0 { p.base_level + rng.below(3) as i32 } else { 1000 };
        let base = p.base_level as usize;
        let faces = tex.faces.len();
        let mut level = base;
        loop {
            for f in 0..faces {
                tex.faces[f][level] = Some(image(dims, size, border, base_format, |_, _, _| random_texel(rng)));
            }
            let done = size[..dims as usize].iter().all(|&s| s == 1);
            if !mipmaps || done || level + 1 >= MAX_LEVELS {
                break;
            }
            size = size.map(|s| (s / 2).max(1));
            level += 1;
        }
        tex
    }

    /// A coordinate for an axis of size n, drawn from the cases that
    /// matter: anywhere, texel centres and edges, ±10⁶ and beyond, the
    /// clamp limits, and NaN / ±∞.
    fn random_coord(rng: &mut Rng, n: i32) -> f64 {
        let n = n.max(1) as f64;
        let k = rng.below(n as usize + 1) as f64;
        let m = rng.below(7) as f64 - 3.0;
        match rng.below(10) {
            0 => rng.range(-3.0, 4.0),
            1 => (k + 0.5) / n + m,
            2 => k / n + m,
            3 => rng.pick(&[1.0e6, -1.0e6, 1.0e6 + 1.0, -1.0e6 - 1.0]) + rng.pick(&[k / n, (k + 0.5) / n]),
            4 => rng.pick(&[1.0, -1.0]) * (1.0e6 + rng.unit() * 10.0),
            5 => rng.pick(&[
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                0.0,
                -0.0,
                1.0,
                -1.0,
                1.0e30,
                -1.0e30,
                1.0e-30,
                -1.0e-30,
                0.5,
                2.0,
                1.0e7 + 0.25,
                -1.0e7 - 0.75,
                f64::MAX,
                f64::MIN,
            ]),
            6 => rng.pick(&[0.0, 1.0]) + rng.pick(&[-1.0, 1.0]) * 1.0e-9,
            7 => rng.pick(&[1.0 / (2.0 * n), 1.0 - 1.0 / (2.0 * n), -1.0 / (2.0 * n), 1.0 + 1.0 / (2.0 * n)]),
            8 => rng.unit(),
            _ => (k + rng.pick(&[0.25, 0.75])) / n,
        }
    }

    fn random_lambda(rng: &mut Rng, p: &SamplerParams) -> f64 {
        let c = switch_over(p);
        match rng.below(5) {
            0 => rng.range(-2.0, 8.0),
            1 => rng.pick(&[c, c + 1e-9, c - 1e-9, 0.5, 0.5 + 1e-9, 1.5, 1.5 + 1e-9, 2.5]),
            2 => rng.below(6) as f64 + rng.pick(&[0.0, 0.5, 0.25, 1e-9, -1e-9]),
            3 => rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1000.0, -1000.0, 0.0]),
            _ => rng.range(0.0, 3.0),
        }
    }

    /// Tally of comparisons against the reference.
    #[derive(Default)]
    struct Tally {
        samples: usize,
        inexact: usize,
        max_diff: f64,
    }

    impl Tally {
        fn check(&mut self, tex: &TextureObject, coord: [f64; 3], lambda: f64) {
            let got = sample(tex, coord, lambda);
            let want = ref_sample(tex, coord, lambda);
            self.samples += 1;
            let mut exact = true;
            for c in 0..4 {
                let d = (got[c] - want[c]).abs();
                assert!(
                    d <= BOUND,
                    "component {c}: sample {got:?} reference {want:?} at {coord:?} λ={lambda}\nparams {:?}\nbase image {:?}",
                    tex.params,
                    tex.image(0, tex.params.base_level as usize).map(|i| (i.dims, i.width, i.height, i.depth, i.border)),
                );
                self.max_diff = self.max_diff.max(d);
                // The two order their f64 operations differently, so they
                // may differ in the last bits; count where they do.
                if got[c] != want[c] {
                    exact = false;
                }
            }
            self.inexact += usize::from(!exact);
        }

        fn report(&self, what: &str) {
            println!(
                "{what}: {} samples, max |sample − reference| = {:e} (bound {:e}), {} differ in some bit",
                self.samples, self.max_diff, BOUND, self.inexact
            );
        }
    }

    fn base_sizes(tex: &TextureObject) -> [i32; 3] {
        let img = tex.image(0, tex.params.base_level as usize).unwrap();
        [img.width, img.height, img.depth]
    }

    // ----- comparisons with the reference -----

    #[test]
    fn every_wrap_mode_filter_dimension_and_border_matches_the_reference() {
        let mut rng = Rng(1);
        let mut tally = Tally::default();
        for target in Target::ALL {
            for border in 0..=1 {
                for wrap in WRAPS {
                    // Magnification with each filter, then minification with each.
                    for mag in [GL_NEAREST, GL_LINEAR] {
                        let mut tex = random_texture(&mut rng, target, border, BaseFormat::Rgba, Some(wrap), false);
                        tex.params.mag_filter = mag;
                        tex.params.min_filter = GL_NEAREST;
                        let n = base_sizes(&tex);
                        for _ in 0..300 {
                            let coord = [0, 1, 2].map(|a| random_coord(&mut rng, n[a]));
                            tally.check(&tex, coord, rng.pick(&[0.0, -1.0, -1000.0, f64::NAN]));
                        }
                    }
                    for min in MIN_FILTERS {
                        let mut tex = random_texture(&mut rng, target, border, BaseFormat::Rgba, Some(wrap), true);
                        tex.params.mag_filter = rng.pick(&[GL_NEAREST, GL_LINEAR]);
                        tex.params.min_filter = min;
                        let n = base_sizes(&tex);
                        for _ in 0..300 {
                            let coord = [0, 1, 2].map(|a| random_coord(&mut rng, n[a]));
                            let lambda = random_lambda(&mut rng, &tex.params);
                            tally.check(&tex, coord, lambda);
                        }
                    }
                }
            }
        }
        tally.report("wrap × filter × target × border");
    }

    #[test]
    fn random_textures_parameters_and_coordinates_match_the_reference() {
        let mut rng = Rng(2);
        let mut tally = Tally::default();
        for _ in 0..1500 {
            let target = rng.pick(&Target::ALL);
            let border = rng.below(2) as i32;
            let mut tex = random_texture(&mut rng, target, border, BaseFormat::Rgba, None, true);
            tex.params.min_filter = rng.pick(&MIN_FILTERS);
            tex.params.mag_filter = rng.pick(&[GL_NEAREST, GL_LINEAR]);
            let n = base_sizes(&tex);
            for _ in 0..40 {
                let coord = [0, 1, 2].map(|a| random_coord(&mut rng, n[a]));
                let lambda = random_lambda(&mut rng, &tex.params);
                tally.check(&tex, coord, lambda);
            }
        }
        tally.report("random mixed wrap modes");
    }

    #[test]
    fn depth_textures_with_every_compare_function_and_mode_match_the_reference() {
        let mut rng = Rng(3);
        let mut tally = Tally::default();
        for target in [Target::T1D, Target::T2D] {
            for func in COMPARE_FUNCS {
                for mode in [GL_LUMINANCE, GL_INTENSITY, GL_ALPHA] {
                    for compare in [GL_NONE, GL_COMPARE_R_TO_TEXTURE] {
                        let border = rng.below(2) as i32;
                        let mut tex = random_texture(&mut rng, target, border, BaseFormat::DepthComponent, None, true);
                        let p = &mut tex.params;
                        p.compare_mode = compare;
                        p.compare_func = func;
                        p.depth_texture_mode = mode;
                        p.min_filter = rng.pick(&MIN_FILTERS);
                        p.mag_filter = rng.pick(&[GL_NEAREST, GL_LINEAR]);
                        let n = base_sizes(&tex);
                        for _ in 0..200 {
                            let mut coord = [0, 1].map(|a| random_coord(&mut rng, n[a]));
                            let r = match rng.below(4) {
                                0 => rng.range(-0.5, 1.5),
                                // Exactly a stored depth, for EQUAL and the ties of the others.
                                1 => tex.image(0, tex.params.base_level as usize).unwrap().texels[0][0] as f64,
                                2 => rng.pick(&[0.0, 1.0, f64::NAN, f64::INFINITY, -1.0e30]),
                                _ => rng.unit(),
                            };
                            if target == Target::T1D {
                                coord[1] = rng.unit();
                            }
                            let lambda = random_lambda(&mut rng, &tex.params);
                            tally.check(&tex, [coord[0], coord[1], r], lambda);
                        }
                    }
                }
            }
        }
        tally.report("depth textures");
    }

    #[test]
    fn sample_base_format_reads_depth_textures_by_their_depth_mode() {
        let mut tex = TextureObject::new(1, Target::T2D);
        assert_eq!(sample_base_format(&tex), BaseFormat::Rgba, "no image");
        tex.faces[0][0] = Some(image(2, [1, 1, 1], 0, BaseFormat::LuminanceAlpha, |_, _, _| [0.0; 4]));
        assert_eq!(sample_base_format(&tex), BaseFormat::LuminanceAlpha);
        tex.faces[0][0] = Some(image(2, [1, 1, 1], 0, BaseFormat::DepthComponent, |_, _, _| [0.0; 4]));
        for (mode, want) in [
            (GL_LUMINANCE, BaseFormat::Luminance),
            (GL_INTENSITY, BaseFormat::Intensity),
            (GL_ALPHA, BaseFormat::Alpha),
        ] {
            tex.params.depth_texture_mode = mode;
            assert_eq!(sample_base_format(&tex), want);
        }
    }

    // ----- cases worked by hand -----

    /// A 1D texture of four texels 0.1, 0.2, 0.3, 0.4 (in R), border colour
    /// 0.9, or stored border texels 0.05 (left) and 0.95 (right).
    fn ramp_1d(wrap: GLenum, filter: GLenum, border: i32) -> TextureObject {
        let mut tex = TextureObject::new(1, Target::T1D);
        tex.params.wrap = [wrap; 3];
        tex.params.mag_filter = filter;
        tex.params.min_filter = filter;
        tex.params.border_color = [0.9, 0.9, 0.9, 0.9];
        tex.faces[0][0] = Some(image(1, [4, 1, 1], border, BaseFormat::Luminance, |i, _, _| {
            let v = match i {
                -1 => 0.05,
                4 => 0.95,
                _ => 0.1 * (i + 1) as f32,
            };
            [v, 0.0, 0.0, 1.0]
        }));
        tex
    }

    /// The red of a sample, as the `f32` the stored texels are (NEAREST
    /// returns a stored texel exactly).
    fn r_at(tex: &TextureObject, s: f64) -> f32 {
        sample(tex, [s, 0.0, 0.0], 0.0)[0] as f32
    }

    fn close(a: impl Into<f64>, b: f64) -> bool {
        (a.into() - b).abs() <= 1e-6
    }

    #[test]
    fn repeat_keeps_only_the_fraction_even_at_a_million() {
        let t = ramp_1d(GL_REPEAT, GL_NEAREST, 0);
        assert_eq!(r_at(&t, -0.1), 0.4, "u = 3.6");
        assert_eq!(r_at(&t, 1.0e6 + 0.3), 0.2, "u = 1.2");
        assert_eq!(r_at(&t, -1.0e6 - 0.125), 0.4, "fraction 0.875");
        assert_eq!(r_at(&t, 1.0e30), 0.1, "no fraction left");
        assert_eq!(r_at(&t, f64::NAN), 0.1, "NaN is 0");
        assert_eq!(r_at(&t, f64::INFINITY), 0.1, "∞ has no fraction");
        let t = ramp_1d(GL_REPEAT, GL_LINEAR, 0);
        // u = 0.25: halfway between texel 3 (wrapped from −1) and texel 0.
        assert!(close(r_at(&t, 1.0e6 + 0.0625), 0.75 * 0.1 + 0.25 * 0.4));
        assert!(close(r_at(&t, 0.0), 0.25));
    }

    #[test]
    fn clamp_reaches_the_border_colour_with_linear_only() {
        let t = ramp_1d(GL_CLAMP, GL_LINEAR, 0);
        assert!(close(r_at(&t, 0.0), 0.5 * 0.9 + 0.5 * 0.1));
        assert!(close(r_at(&t, -1.0e6), 0.5 * 0.9 + 0.5 * 0.1));
        assert!(close(r_at(&t, 1.0), 0.5 * 0.4 + 0.5 * 0.9));
        let t = ramp_1d(GL_CLAMP, GL_NEAREST, 0);
        assert_eq!(r_at(&t, 1.0), 0.4, "s = 1 is the last texel");
        assert_eq!(r_at(&t, -5.0), 0.1);
        let t = ramp_1d(GL_CLAMP, GL_LINEAR, 1);
        assert!(close(r_at(&t, 0.0), 0.5 * 0.05 + 0.5 * 0.1), "the stored border, not the colour");
        assert!(close(r_at(&t, 2.0), 0.5 * 0.4 + 0.5 * 0.95));
    }

    #[test]
    fn clamp_to_edge_never_reads_a_border() {
        for border in 0..=1 {
            let t = ramp_1d(GL_CLAMP_TO_EDGE, GL_LINEAR, border);
            assert!(close(r_at(&t, 0.0), 0.1));
            assert!(close(r_at(&t, 1.0), 0.4));
            assert!(close(r_at(&t, 1.0e6), 0.4));
            assert!(close(r_at(&t, f64::NEG_INFINITY), 0.1));
            assert!(close(r_at(&t, 0.25), 0.5 * 0.1 + 0.5 * 0.2), "u = 1: between texels 0 and 1");
        }
    }

    #[test]
    fn clamp_to_border_reads_the_border_beyond_the_edge() {
        let t = ramp_1d(GL_CLAMP_TO_BORDER, GL_NEAREST, 0);
        assert_eq!(r_at(&t, 1.1), 0.9);
        assert_eq!(r_at(&t, -1.0e6), 0.9);
        assert_eq!(r_at(&t, 0.99), 0.4);
        let t = ramp_1d(GL_CLAMP_TO_BORDER, GL_LINEAR, 0);
        assert!(close(r_at(&t, 0.0), 0.5 * 0.9 + 0.5 * 0.1));
        assert!(close(r_at(&t, -0.125), 0.9), "u = −0.5: all border");
        let t = ramp_1d(GL_CLAMP_TO_BORDER, GL_NEAREST, 1);
        assert_eq!(r_at(&t, -0.1), 0.05);
        assert_eq!(r_at(&t, 7.0), 0.95);
    }

    #[test]
    fn mirrored_repeat_reverses_every_odd_period() {
        let t = ramp_1d(GL_MIRRORED_REPEAT, GL_NEAREST, 0);
        assert_eq!(r_at(&t, 1.1), 0.4, "1.1 mirrors to 0.9");
        assert_eq!(r_at(&t, -0.1), 0.1, "−0.1 mirrors to 0.1");
        assert_eq!(r_at(&t, 2.1), 0.1);
        assert_eq!(r_at(&t, 1.0e6 + 0.1), 0.1, "even period");
        assert_eq!(r_at(&t, 1.0e6 + 1.1), 0.4, "odd period");
        assert_eq!(r_at(&t, -1.0e6 - 0.3), 0.2, "−1e6 − 0.3 mirrors to 0.3");
        let t = ramp_1d(GL_MIRRORED_REPEAT, GL_LINEAR, 1);
        assert!(close(r_at(&t, 1.0), 0.4), "clamped to the edge at the mirror line");
        assert!(close(r_at(&t, 1.0e6), 0.1));
    }

    /// A 2D texture of 8×8 whose level k is the constant `k/16` (in R) with
    /// an x ramp in G on the base level, mipmapped with `min`.
    fn levels_2d(min: GLenum, mag: GLenum) -> TextureObject {
        let mut tex = TextureObject::new(1, Target::T2D);
        tex.params.min_filter = min;
        tex.params.mag_filter = mag;
        for level in 0..4 {
            let n = 8 >> level;
            tex.faces[0][level] = Some(image(2, [n, n, 1], 0, BaseFormat::Rgba, |i, _, _| {
                [level as f32 / 16.0, if level == 0 { i as f32 / 8.0 } else { 0.0 }, 0.0, 1.0]
            }));
        }
        tex
    }

    #[test]
    fn nearest_mipmap_selects_the_level_by_ceil_lambda_plus_half_minus_one() {
        let t = levels_2d(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
        let level = |l: f64| sample(&t, [0.3, 0.3, 0.0], l)[0] * 16.0;
        assert_eq!(level(0.25), 0.0, "λ ≤ ½: level_base");
        assert_eq!(level(0.5), 0.0);
        assert_eq!(level(0.5 + 1e-9), 1.0, "⌈1 + ε⌉ − 1 = 1");
        assert_eq!(level(1.5), 1.0, "⌈2⌉ − 1 = 1");
        assert_eq!(level(1.5 + 1e-9), 2.0);
        assert_eq!(level(3.5), 3.0, "level_base + λ ≤ q + ½");
        assert_eq!(level(3.5 + 1e-9), 3.0, "beyond q + ½: q");
        assert_eq!(level(f64::INFINITY), 3.0);
    }

    #[test]
    fn linear_mipmap_blends_the_two_levels_by_frac_lambda() {
        let t = levels_2d(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
        let v = |l: f64| sample(&t, [0.3, 0.3, 0.0], l)[0] as f64 * 16.0;
        assert!((v(1.25) - 1.25).abs() < 1e-6, "0.75 · level 1 + 0.25 · level 2");
        assert!((v(2.0) - 2.0).abs() < 1e-6);
        assert!((v(2.9) - 2.9).abs() < 1e-6);
        assert!((v(3.0) - 3.0).abs() < 1e-6, "level_base + λ ≥ q: q alone");
        assert!((v(7.0) - 3.0).abs() < 1e-6);
        assert!((v(0.25) - 0.25).abs() < 1e-6, "minification (c = 0) blends levels 0 and 1");
    }

    #[test]
    fn switch_over_point_is_one_half_only_for_linear_mag_with_nearest_mipmap_min() {
        // The G ramp tells LINEAR (a blend) from NEAREST (a texel value) on level 0.
        let s = [0.3, 0.3, 0.0]; // u = 2.4: NEAREST gives 2/8, LINEAR 0.1·(1/8) + 0.9·(2/8)
        let t = levels_2d(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR);
        assert_eq!(switch_over(&t.params), 0.5);
        let g = sample(&t, s, 0.5);
        assert!(close(g[1], 0.1 * 0.125 + 0.9 * 0.25) && g[0] == 0.0, "λ = c: magnification, LINEAR: {g:?}");
        let g = sample(&t, s, 0.5 + 1e-9);
        assert_eq!(g[0], 1.0 / 16.0, "λ just above c: minification, level 1");
        let t = levels_2d(GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR);
        assert_eq!(switch_over(&t.params), 0.5);
        assert!(close(sample(&t, s, 0.4)[1], 0.1 * 0.125 + 0.9 * 0.25));
        let t = levels_2d(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
        assert_eq!(switch_over(&t.params), 0.0);
        let g = sample(&t, s, 0.25);
        assert_eq!(g, [0.0, 0.25, 0.0, 1.0], "λ > c = 0: minification, NEAREST on level_base");
        for min in [GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_LINEAR] {
            assert_eq!(switch_over(&levels_2d(min, GL_LINEAR).params), 0.0);
        }
    }

    #[test]
    fn depth_comparison_is_made_per_texel_before_filtering() {
        let mut tex = TextureObject::new(1, Target::T2D);
        tex.faces[0][0] = Some(image(2, [2, 2, 1], 0, BaseFormat::DepthComponent, |i, j, _| {
            [[[0.2, 0.4], [0.6, 0.8]][j as usize][i as usize], 0.0, 0.0, 1.0]
        }));
        let p = &mut tex.params;
        p.compare_mode = GL_COMPARE_R_TO_TEXTURE;
        p.compare_func = GL_LEQUAL;
        p.min_filter = GL_NEAREST;
        p.mag_filter = GL_NEAREST;
        assert_eq!(sample(&tex, [0.25, 0.25, 0.5], 0.0), [0.0, 0.0, 0.0, 1.0], "0.5 ≤ 0.2 fails");
        assert_eq!(sample(&tex, [0.75, 0.75, 0.5], 0.0), [1.0, 1.0, 1.0, 1.0], "0.5 ≤ 0.8 holds");
        tex.params.mag_filter = GL_LINEAR;
        assert_eq!(sample(&tex, [0.5, 0.5, 0.5], 0.0), [0.5, 0.5, 0.5, 1.0], "two of four pass");
        tex.params.depth_texture_mode = GL_INTENSITY;
        assert_eq!(sample(&tex, [0.5, 0.5, 0.5], 0.0), [0.5; 4]);
        tex.params.depth_texture_mode = GL_ALPHA;
        assert_eq!(sample(&tex, [0.5, 0.5, 0.5], 0.0), [0.0, 0.0, 0.0, 0.5]);
        tex.params.compare_func = GL_GREATER;
        assert_eq!(sample(&tex, [0.5, 0.5, 0.3], 0.0), [0.0, 0.0, 0.0, 0.25], "only 0.3 > 0.2");
        tex.params.compare_func = GL_LEQUAL;
        assert_eq!(sample(&tex, [0.5, 0.5, 7.0], 0.0), [0.0; 4], "r clamps to 1");
        assert_eq!(sample(&tex, [0.5, 0.5, -7.0], 0.0), [0.0, 0.0, 0.0, 1.0], "r clamps to 0");
        tex.params.compare_mode = GL_NONE;
        tex.params.depth_texture_mode = GL_LUMINANCE;
        let d = sample(&tex, [0.5, 0.5, 0.0], 0.0)[0];
        assert!(close(d, 0.5), "without comparison: the filtered depth, {d}");
    }

    #[test]
    fn repeat_index_is_rem_euclid() {
        for n in 1..70 {
            for i in (-3 * n - 5..3 * n + 5).chain([i32::MIN, i32::MIN + 1, i32::MAX, i32::MAX - 1]) {
                assert_eq!(repeat_index(i, n), i.rem_euclid(n), "{i} mod {n}");
            }
        }
    }

    #[test]
    fn last_level_is_the_objects_max_level_used() {
        let mut rng = Rng(5);
        for _ in 0..500 {
            let target = rng.pick(&Target::ALL);
            let tex = random_texture(&mut rng, target, 0, BaseFormat::Rgba, None, true);
            let base = tex.params.base_level as usize;
            let q = last_level(&tex.params, tex.image(0, base).unwrap(), base);
            assert_eq!(q as i32, tex.max_level_used(), "{:?}", tex.params);
        }
    }

    // ----- cube maps -----

    #[test]
    fn cube_face_selection_follows_table_3_19() {
        #[rustfmt::skip]
        let cases: [([f64; 3], usize, f64, f64); 18] = [
            // face centres
            ([1.0, 0.0, 0.0], 0, 0.5, 0.5),
            ([-1.0, 0.0, 0.0], 1, 0.5, 0.5),
            ([0.0, 1.0, 0.0], 2, 0.5, 0.5),
            ([0.0, -1.0, 0.0], 3, 0.5, 0.5),
            ([0.0, 0.0, 1.0], 4, 0.5, 0.5),
            ([0.0, 0.0, -1.0], 5, 0.5, 0.5),
            // off centre: sc, tc and ma of each row of the table
            ([1.0, 0.5, -0.25], 0, 0.625, 0.25),   // sc = −rz, tc = −ry
            ([-2.0, 1.0, 1.0], 1, 0.75, 0.25),     // sc = rz, tc = −ry
            ([0.5, 2.0, -1.0], 2, 0.625, 0.25),    // sc = rx, tc = rz
            ([0.5, -2.0, -1.0], 3, 0.625, 0.75),   // sc = rx, tc = −rz
            ([0.5, 1.0, 4.0], 4, 0.5625, 0.375),   // sc = rx, tc = −ry
            ([0.5, 1.0, -4.0], 5, 0.4375, 0.375),  // sc = −rx, tc = −ry
            // edges and corners: ties go to x, then y
            ([1.0, 1.0, 0.0], 0, 0.5, 0.0),
            ([0.0, 1.0, 1.0], 2, 0.5, 1.0),
            ([1.0, 1.0, 1.0], 0, 0.0, 0.0),
            ([-1.0, -1.0, -1.0], 1, 0.0, 1.0),
            // degenerate directions
            ([0.0, 0.0, 0.0], 0, 0.5, 0.5),
            ([f64::NAN, 0.0, -3.0], 5, 0.5, 0.5),
        ];
        for (r, face, s, t) in cases {
            let f = cube_face(r);
            assert_eq!((f.face, f.s, f.t), (face, s, t), "direction {r:?}");
            assert_eq!(ref_cube(r), (face, s, t), "reference at {r:?}");
        }
    }

    #[test]
    fn cube_map_samples_the_selected_face_with_its_wrap_modes() {
        let mut tex = TextureObject::new(1, Target::CubeMap);
        for f in 0..6 {
            tex.faces[f][0] = Some(image(2, [4, 4, 1], 0, BaseFormat::Rgba, |i, j, _| {
                [f as f32 / 8.0, i as f32 / 4.0, j as f32 / 4.0, 1.0]
            }));
        }
        tex.params.mag_filter = GL_NEAREST;
        tex.params.wrap = [GL_CLAMP_TO_EDGE; 3];
        // +Y, sc = rx = 0.5, tc = rz = −1 over |ma| = 2: s = 0.625, t = 0.25 → texel (2, 1).
        assert_eq!(sample(&tex, [0.5, 2.0, -1.0], 0.0), [2.0 / 8.0, 0.5, 0.25, 1.0]);
        // The corner (1, 1, 1) is +X at s = t = 0: texel (0, 0).
        assert_eq!(sample(&tex, [1.0, 1.0, 1.0], 0.0), [0.0, 0.0, 0.0, 1.0]);
        tex.params.wrap = [GL_CLAMP_TO_BORDER; 3];
        tex.params.mag_filter = GL_LINEAR;
        tex.params.border_color = [1.0; 4];
        let v = sample(&tex, [1.0, 1.0, 1.0], 0.0);
        assert!(close(v[3], 1.0) && close(v[0], 0.75 * 1.0 + 0.25 * 0.0), "corner: ¾ border: {v:?}");
    }

    // ----- level of detail -----

    #[test]
    fn scale_factor_is_the_longer_derivative_vector_in_texels() {
        let d = CoordDerivatives { dx: [1.0 / 64.0, 0.0, 0.0], dy: [0.0, 2.0 / 32.0, 0.0] };
        assert_eq!(lod::scale_factor(&d, [64.0, 32.0, 0.0]), 2.0);
        let d = CoordDerivatives { dx: [3.0 / 16.0, 4.0 / 16.0, 0.0], dy: [0.0; 3] };
        assert_eq!(lod::scale_factor(&d, [16.0, 16.0, 0.0]), 5.0, "√(3² + 4²)");
        let d = CoordDerivatives { dx: [0.0, 0.0, 0.5], dy: [0.0; 3] };
        assert_eq!(lod::scale_factor(&d, [8.0, 8.0, 0.0]), 0.0, "r does not count for 2D");
        assert_eq!(lod::scale_factor(&d, [8.0, 8.0, 8.0]), 4.0, "but does for 3D");
    }

    #[test]
    fn lambda_adds_the_clamped_biases_then_clamps_to_min_and_max_lod() {
        let mut p = SamplerParams::default();
        assert_eq!(lod::lambda(4.0, LodEvaluation::PerFragment, &p, 0.0), 2.0);
        p.lod_bias = 1.0;
        assert_eq!(lod::lambda(4.0, LodEvaluation::PerFragment, &p, 0.5), 3.5, "object and unit biases add");
        p.lod_bias = 100.0;
        assert_eq!(lod::lambda(1.0, LodEvaluation::PerFragment, &p, 100.0), lod::MAX_TEXTURE_LOD_BIAS as f64, "bias sum clamped");
        p.lod_bias = -100.0;
        assert_eq!(lod::lambda(1.0, LodEvaluation::PerFragment, &p, 0.0), -lod::MAX_TEXTURE_LOD_BIAS as f64);
        p.lod_bias = 0.0;
        p.min_lod = 0.5;
        p.max_lod = 2.5;
        assert_eq!(lod::lambda(1.0, LodEvaluation::PerFragment, &p, 0.0), 0.5);
        assert_eq!(lod::lambda(1024.0, LodEvaluation::PerFragment, &p, 0.0), 2.5);
        assert_eq!(lod::lambda(0.0, LodEvaluation::PerFragment, &p, 0.0), 0.5, "ρ = 0 is −∞ before the clamp");
        assert_eq!(lod::lambda(f64::NAN, LodEvaluation::PerFragment, &p, 0.0), 0.5, "NaN ρ is ρ = 1, then clamped");
        assert_eq!(lod::lambda(f64::INFINITY, LodEvaluation::PerFragment, &SamplerParams::default(), 0.0), 1000.0);
        assert!(!lod::lambda(f64::NAN, LodEvaluation::PerFragment, &SamplerParams::default(), f32::NAN).is_nan());
    }

    #[test]
    fn projective_derivatives_are_the_quotient_rule_of_the_planes() {
        // s/w = 0.3 + 0.01x − 0.02y, q/w = 2 + 0.001x + 0.004y at (x, y) = (10, 20).
        let plane = |c: f64, a: f64, b: f64| move |x: f64, y: f64| Plane { value: c + a * x + b * y, dx: a, dy: b };
        let (sw, qw) = (plane(0.3, 0.01, -0.02), plane(2.0, 0.001, 0.004));
        let (x, y) = (10.0, 20.0);
        let (coord, d) = lod::derivatives_projective([sw(x, y), sw(x, y), sw(x, y)], qw(x, y));
        let s = |x: f64, y: f64| sw(x, y).value / qw(x, y).value;
        assert!((coord[0] - s(x, y)).abs() < 1e-15);
        let h = 1e-4;
        let fdx = (s(x + h, y) - s(x - h, y)) / (2.0 * h);
        let fdy = (s(x, y + h) - s(x, y - h)) / (2.0 * h);
        assert!((d.dx[0] - fdx).abs() < 1e-9 && (d.dy[0] - fdy).abs() < 1e-9, "{d:?} vs ({fdx}, {fdy})");
    }

    /// A ground plane seen in perspective: `1/w = b − a·y` falls with y, and
    /// `s = x/(256·(b − a·y))`, `t = c/(b − a·y)` with `c = 1/(256·a)`,
    /// so one pixel step in y covers `1/(b − a·y)²` texels of a 256×256
    /// texture, and one in x `1/(b − a·y)` texels.
    #[test]
    fn lod_rises_along_a_perspective_tilted_plane_as_its_derivatives_say() {
        let (a, b) = (0.004, 2.0);
        let c = 1.0 / (256.0 * a);
        let mut tex = TextureObject::new(1, Target::T2D);
        tex.params.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        tex.params.mag_filter = GL_NEAREST;
        for level in 0..9 {
            let n = 256 >> level;
            tex.faces[0][level] =
                Some(image(2, [n, n, 1], 0, BaseFormat::Rgba, |_, _, _| [level as f32 / 16.0, 0.0, 0.0, 1.0]));
        }
        let x = 37.5;
        let mut last = f64::NEG_INFINITY;
        let mut last_level = 0.0;
        for row in 0..480 {
            let y = row as f64 + 0.5;
            let inv_w = Plane { value: b - a * y, dx: 0.0, dy: -a };
            let s_w = Plane { value: x / 256.0, dx: 1.0 / 256.0, dy: 0.0 };
            let t_w = Plane { value: c, dx: 0.0, dy: 0.0 };
            let (coord, d) = lod::derivatives_projective([s_w, t_w, Plane::default()], inv_w);
            let l = lod::lod(&tex, coord, &d, 0.0, LodEvaluation::PerFragment);
            // The closed form: D = b − a·y; ρ = max(1/D, √((a·x/D²)² + (1/D²)²)).
            let dd = b - a * y;
            let rho = (1.0 / dd).max(((a * x / (dd * dd)).powi(2) + (1.0 / (dd * dd)).powi(2)).sqrt());
            assert!((l - rho.log2()).abs() < 1e-12, "row {row}: λ {l} vs {}", rho.log2());
            assert!(l > last, "λ rises with y (row {row})");
            last = l;
            // The level the sampler picks follows ⌈λ + ½⌉ − 1 and never falls.
            let level = sample(&tex, coord, l)[0] as f64 * 16.0;
            let want = if l <= 0.5 { 0.0 } else { ((l + 0.5).ceil() - 1.0).min(8.0) };
            assert_eq!(level, want, "row {row}, λ {l}");
            assert!(level >= last_level);
            last_level = level;
        }
        // At y where b − a·y = 1/2, t moves 4 texels per pixel and s 2: λ = 2 exactly.
        let y = (b - 0.5) / a;
        let (coord, d) = lod::derivatives_projective(
            [
                Plane { value: 0.0, dx: 1.0 / 256.0, dy: 0.0 },
                Plane { value: c, dx: 0.0, dy: 0.0 },
                Plane::default(),
            ],
            Plane { value: b - a * y, dx: 0.0, dy: -a },
        );
        assert!((lod::lod(&tex, coord, &d, 0.0, LodEvaluation::PerFragment) - 2.0).abs() < 1e-12);
        assert!(last > 5.0, "the far rows are well minified: λ = {last}");
    }

    #[test]
    fn cube_face_derivatives_match_finite_differences_of_the_face_coordinates() {
        let mut rng = Rng(7);
        for _ in 0..2000 {
            let r = [0; 3].map(|_| rng.range(-1.0, 1.0));
            let dr = CoordDerivatives { dx: [0; 3].map(|_| rng.range(-0.01, 0.01)), dy: [0; 3].map(|_| rng.range(-0.01, 0.01)) };
            let (face, fd) = lod::cube_face_derivatives(r, &dr);
            let h = 1e-6;
            let at = |g: &[f64; 3], e: f64| cube_face([r[0] + e * g[0], r[1] + e * g[1], r[2] + e * g[2]]);
            let (plus, minus) = (at(&dr.dx, h), at(&dr.dx, -h));
            if plus.face != face || minus.face != face {
                continue; // on a face edge: the face is held fixed, differences are not
            }
            let fds = (plus.s - minus.s) / (2.0 * h);
            let fdt = (plus.t - minus.t) / (2.0 * h);
            let scale = 1.0 + fds.abs().max(fdt.abs());
            assert!((fd.dx[0] - fds).abs() < 1e-5 * scale && (fd.dx[1] - fdt).abs() < 1e-5 * scale);
        }
    }

    // ----- nothing panics -----

    #[test]
    fn missing_or_malformed_images_give_opaque_black_without_panicking() {
        let mut tex = TextureObject::new(1, Target::T2D);
        assert_eq!(sample(&tex, [0.5; 3], 0.0), MISSING, "no image at all");
        tex.faces[0][0] = Some(image(2, [4, 4, 1], 0, BaseFormat::Rgba, |_, _, _| [1.0; 4]));
        tex.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert_eq!(sample(&tex, [0.5; 3], 1.5), MISSING, "levels 1 and 2 missing");
        tex.params.base_level = 99;
        assert_eq!(sample(&tex, [0.5; 3], 0.0), MISSING, "level_base beyond the levels");
        assert_eq!(lod::lod(&tex, [0.5; 3], &CoordDerivatives::default(), 0.0, LodEvaluation::PerQuad), 0.0);
        tex.params.base_level = -3;
        assert_eq!(sample(&tex, [0.5; 3], 0.0), MISSING);
        tex.params.base_level = 0;
        if let Some(img) = tex.faces[0][0].as_mut() {
            img.texels.truncate(3);
        }
        assert_eq!(sample(&tex, [0.5; 3], 0.0), MISSING, "texels missing");
        tex.faces[0][0] = Some(image(2, [0, 4, 1], 0, BaseFormat::Rgba, |_, _, _| [1.0; 4]));
        assert_eq!(sample(&tex, [0.5; 3], 0.0), MISSING, "zero width");
    }

    #[test]
    fn extreme_coordinates_and_lambdas_never_panic() {
        let mut rng = Rng(11);
        let special = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, f64::MIN, 1e300, -1e300, 0.0, -0.0, 1e-320];
        for _ in 0..200 {
            let target = rng.pick(&Target::ALL);
            let border = rng.below(2) as i32;
            let mut tex = random_texture(&mut rng, target, border, BaseFormat::Rgba, None, true);
            tex.params.min_filter = rng.pick(&MIN_FILTERS);
            tex.params.mag_filter = rng.pick(&[GL_NEAREST, GL_LINEAR]);
            for _ in 0..50 {
                let coord = [0; 3].map(|_| rng.pick(&special));
                let v = sample(&tex, coord, rng.pick(&special));
                assert!(v.iter().all(|c| c.is_finite()), "{v:?}");
                let d = CoordDerivatives { dx: [0; 3].map(|_| rng.pick(&special)), dy: [0; 3].map(|_| rng.pick(&special)) };
                assert!(!lod::lod(&tex, coord, &d, 0.0, LodEvaluation::PerFragment).is_nan());
            }
        }
    }
}
