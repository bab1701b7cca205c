//! The specialised sampler for the common 2D texture (GL 1.5 §3.8.7–3.8.9):
//! [`super::sample::sample`] with the per-fragment decisions taken once
//! per draw.
//!
//! Contract:
//!
//! * **Takes** a complete texture object ([`Sampler2D::new`]) and then, per
//!   span, the fragments' coordinates `(s, t)` already divided by q and
//!   their λ (from [`Sampler2D::lambda`], or 0 where the level of detail
//!   cannot matter).
//! * **Hands on** the filtered texels as `[f64; 4]`, exactly the values
//!   [`super::sample::sample`] returns for the same object, coordinates and
//!   λ, bit for bit: it runs the same `f64` operations in the same order
//!   (the wrap, tap and level-selection functions are the generic
//!   sampler's own), without the per-fragment dispatch on target, level
//!   validity, wrap mode and border.
//! * **Reads** the object's sampler parameters and the images of the
//!   levels it may select, borrowed for the draw (stored texels are
//!   already decoded `[f32; 4]`, so there is nothing to convert).
//! * **Accepts** only what it can run without a border texel: a 2D, non-depth
//!   texture whose levels `level_base ..= q` (only `level_base` without
//!   mipmaps) are present, usable and borderless, with S and T wrap modes
//!   REPEAT, CLAMP_TO_EDGE or MIRRORED_REPEAT (their texel indices always
//!   lie inside the image). Anything else (`None` from [`Sampler2D::new`])
//!   stays on the generic sampler.
//! * Never panics (indices are wrapped into the image, whose texel count
//!   was checked) and allocates nothing.
//!
//! `tests` below compare it with the generic sampler over random textures,
//! parameters, coordinates and λ, by the bits of every result.

use super::lod::{self, CoordDerivatives, LodEvaluation};
use super::object::{SamplerParams, TextureObject, MAX_LEVELS};
use super::sample::{self, Wrap};
use super::tap_sums::{tap_sums, TapLanes};
use super::{BaseFormat, Target};
use crate::ffi::*;
use crate::fragment::SPAN_MAX;

/// One level's texels, row by row (no border).
#[derive(Clone, Copy, Debug, Default)]
struct Level<'a> {
    texels: &'a [[f32; 4]],
    width: i32,
    height: i32,
}

/// Wrap modes as const-generic parameters of the span functions.
pub(super) const REPEAT: u8 = 0;
pub(super) const CLAMP_TO_EDGE: u8 = 1;
pub(super) const MIRRORED_REPEAT: u8 = 2;

#[inline(always)]
pub(super) const fn wrap_of(k: u8) -> Wrap {
    match k {
        REPEAT => Wrap::Repeat,
        CLAMP_TO_EDGE => Wrap::ClampToEdge,
        _ => Wrap::MirroredRepeat,
    }
}

/// A span of fragments sampled: `(s[i], t[i])`, `lambda[i]` → `out[i]` where `live[i]`.
type SpanFn = fn(&Sampler2D<'_>, &[f64], &[f64], &[f64], &[bool], &mut [[f64; 4]]);

/// A 2D texture prepared for sampling a draw's fragments.
#[derive(Clone, Debug)]
pub struct Sampler2D<'a> {
    params: &'a SamplerParams,
    /// The levels `base ..= q` (the rest empty, never selected).
    levels: [Level<'a>; MAX_LEVELS],
    base: usize,
    q: usize,
    /// The switch-over point c (§3.8.9).
    c: f64,
    mag_linear: bool,
    /// The `level_base` sizes as [`lod::lod`] takes them for a 2D image.
    size: [f64; 3],
    span: SpanFn,
}

pub(super) fn wrap_kind(e: GLenum) -> Option<u8> {
    match e {
        GL_REPEAT => Some(REPEAT),
        GL_CLAMP_TO_EDGE => Some(CLAMP_TO_EDGE),
        GL_MIRRORED_REPEAT => Some(MIRRORED_REPEAT),
        _ => None,
    }
}

impl<'a> Sampler2D<'a> {
    /// The sampler for `tex`, or `None` when the texture needs the generic
    /// path (see the module contract for what is accepted).
    pub fn new(tex: &'a TextureObject) -> Option<Sampler2D<'a>> {
        let p = &tex.params;
        if tex.target != Target::T2D || !(0..MAX_LEVELS as i32).contains(&p.base_level) {
            return None;
        }
        let base = p.base_level as usize;
        let level = |l: usize| -> Option<Level<'a>> {
            let img = tex.image(0, l).filter(|i| sample::usable(i))?;
            let plain = img.dims == 2 && img.border == 0 && img.base != BaseFormat::DepthComponent;
            let n = img.width as usize * img.height as usize;
            plain.then(|| Level { texels: &img.texels[..n], width: img.width, height: img.height })
        };
        let base_level = level(base)?;
        let base_img = tex.image(0, base)?;
        let q = sample::last_level(p, base_img, base);
        let mut levels = [Level::default(); MAX_LEVELS];
        levels[base] = base_level;
        if tex.uses_mipmaps() {
            for (l, slot) in levels.iter_mut().enumerate().take(q + 1).skip(base + 1) {
                *slot = level(l)?;
            }
        }
        let span = match (wrap_kind(p.wrap[0])?, wrap_kind(p.wrap[1])?) {
            (REPEAT, REPEAT) => span_fn::<REPEAT, REPEAT> as SpanFn,
            (REPEAT, CLAMP_TO_EDGE) => span_fn::<REPEAT, CLAMP_TO_EDGE>,
            (REPEAT, _) => span_fn::<REPEAT, MIRRORED_REPEAT>,
            (CLAMP_TO_EDGE, REPEAT) => span_fn::<CLAMP_TO_EDGE, REPEAT>,
            (CLAMP_TO_EDGE, CLAMP_TO_EDGE) => span_fn::<CLAMP_TO_EDGE, CLAMP_TO_EDGE>,
            (CLAMP_TO_EDGE, _) => span_fn::<CLAMP_TO_EDGE, MIRRORED_REPEAT>,
            (_, REPEAT) => span_fn::<MIRRORED_REPEAT, REPEAT>,
            (_, CLAMP_TO_EDGE) => span_fn::<MIRRORED_REPEAT, CLAMP_TO_EDGE>,
            _ => span_fn::<MIRRORED_REPEAT, MIRRORED_REPEAT>,
        };
        Some(Sampler2D {
            params: p,
            levels,
            base,
            q,
            c: sample::switch_over(p),
            mag_linear: p.mag_filter == GL_LINEAR,
            size: [base_img.width as f64, base_img.height as f64, 0.0],
            span,
        })
    }

    /// λ at a fragment: [`lod::lod`] for this texture, without looking the
    /// `level_base` image up again.
    #[inline(always)]
    pub fn lambda(&self, d: &CoordDerivatives, unit_bias: f32, eval: LodEvaluation) -> f64 {
        lod::lambda_squared(lod::scale_factor_squared(d, self.size), eval, self.params, unit_bias)
    }

    /// Each fragment's [`Choice`] of levels (and frac, for two) for its λ
    /// (§3.8.8–3.8.9), as [`mip_span`] takes them: dead lanes (`live`
    /// false) take the choice of the live one before them, or of the first
    /// live one. `false` when no fragment is live.
    /// Choices are keys ([`choice_key`], [`Choice::of`]); `WIDE` as for
    /// [`crate::numeric::floor_on`].
    #[inline(always)]
    pub(super) fn level_choices<const WIDE: bool>(&self, lambda: &[f64], live: &[bool], choice: &mut [u32; SPAN_MAX], frac: &mut [f64; SPAN_MAX]) -> bool {
        let n = lambda.len().min(live.len()).min(SPAN_MAX);
        let (lambda, live) = (&lambda[..n], &live[..n]);
        // The minification filter as a constant in each copy of the loop.
        match self.params.min_filter {
            GL_LINEAR_MIPMAP_LINEAR => choices::<GL_LINEAR_MIPMAP_LINEAR, WIDE>(self, lambda, choice, frac),
            GL_NEAREST_MIPMAP_LINEAR => choices::<GL_NEAREST_MIPMAP_LINEAR, WIDE>(self, lambda, choice, frac),
            GL_LINEAR_MIPMAP_NEAREST => choices::<GL_LINEAR_MIPMAP_NEAREST, WIDE>(self, lambda, choice, frac),
            GL_NEAREST_MIPMAP_NEAREST => choices::<GL_NEAREST_MIPMAP_NEAREST, WIDE>(self, lambda, choice, frac),
            GL_LINEAR => choices::<GL_LINEAR, WIDE>(self, lambda, choice, frac),
            _ => choices::<GL_NEAREST, WIDE>(self, lambda, choice, frac),
        }
        // Dead lanes join the run of the live lane before them (the first
        // live lane's, before it).
        let Some(first) = live.iter().position(|&l| l) else { return false };
        if first > 0 || live.iter().any(|&l| !l) {
            let mut run = choice[first];
            for k in 0..n {
                if live[k] {
                    run = choice[k];
                } else {
                    choice[k] = run;
                }
            }
        }
        true
    }

    /// The levels a fragment may read: `level_base ..= q` (§3.8.10).
    pub(super) fn level_range(&self) -> std::ops::RangeInclusive<usize> {
        self.base..=self.q
    }

    /// Samples a span: `out[i]` is `sample(tex, [s[i], t[i], r], lambda[i])`
    /// for any r (a 2D texture without comparison does not read it), for
    /// each fragment with `live[i]`; the others get opaque black unsampled.
    /// The span is `out.len()` fragments; `s` and `t` may be longer, and
    /// their entries past them, whatever their values, change no result.
    #[inline]
    pub fn sample_span(&self, s: &[f64], t: &[f64], lambda: &[f64], live: &[bool], out: &mut [[f64; 4]]) {
        (self.span)(self, s, t, lambda, live, out)
    }
}

crate::cpu::multiversioned! {
    /// The span: as one run ([`level_span`]) where every fragment reads
    /// `level_base` with LINEAR (both filters LINEAR, or every λ on the
    /// magnification side with a LINEAR magnification filter), else in runs
    /// of fragments that read the same levels ([`mip_span`]).
    fn span_fn<const WS: u8, const WT: u8>(smp: &Sampler2D<'_>, s: &[f64], t: &[f64], lambda: &[f64], live: &[bool], out: &mut [[f64; 4]]) {
        let magnified = || lambda.iter().all(|&l| !(l > smp.c));
        let one_bilinear = smp.mag_linear && (smp.params.min_filter == GL_LINEAR || magnified());
        if one_bilinear {
            level_span::<WS, WT, WIDE, AVX512>(&smp.levels[smp.base], true, s, t, live, out);
            return;
        }
        mip_span::<WS, WT, WIDE, AVX512>(smp, s, t, lambda, live, out);
    }
}

/// [`sample::linear_taps`] for the wrap modes this sampler takes, written
/// without its fallback division so that a span's lanes vectorise. The
/// fallback is never taken: REPEAT's scaled coordinate lies in `[0, N]`,
/// so `i₀ ∈ [−1, N − 1]` and `i₁ ∈ [0, N]`, where one add or subtract is
/// `mod N`; the other modes clamp. (The property tests below compare every
/// result with the generic sampler's.)
#[inline(always)]
pub(super) fn linear_taps_lane<const W: u8, const WIDE: bool>(s: f64, n: i32) -> ([i32; 2], f64) {
    let x = sample::scaled::<WIDE>(wrap_of(W), s, n) - 0.5;
    let f = crate::numeric::floor_on::<WIDE>(x);
    // f lies in [−1, N − 1]: these wrap modes put the scaled coordinate in
    // [0, N] (never NaN), so x in [−½, N − ½]. The bounds, written as
    // comparisons, make that local (a NaN becomes the lower one) and change
    // no value that can occur.
    let (lo, hi) = (-1.0, n as f64 - 1.0);
    let fc = if f > lo { f } else { lo };
    let fc = if fc < hi { fc } else { hi };
    // SAFETY: fc is finite and within [−1, N − 1], N < 2³⁰, so it fits an i32.
    let i0 = unsafe { fc.to_int_unchecked::<i32>() };
    let i1 = i0.wrapping_add(1);
    // Both taps in [0, N − 1] for any input: i₀ ∈ [−1, N − 1] and
    // i₁ ∈ [0, N], one add or subtract for REPEAT, a clamp for the others.
    let taps = if W == REPEAT {
        [if i0 < 0 { i0.wrapping_add(n) } else { i0 }, if i1 >= n { i1.wrapping_sub(n) } else { i1 }]
    } else {
        [i0.max(0).min(n - 1), i1.max(0).min(n - 1)]
    };
    (taps, x - f)
}

/// The generic sampler's `filter` on one level for a run of fragments,
/// lane by lane: first every fragment's four texel indices and weights
/// ([`taps`]; vectorised), then the weighted sums. Lanes with `live` false
/// get opaque black.
#[inline(always)]
fn level_span<const WS: u8, const WT: u8, const WIDE: bool, const AVX512: bool>(lv: &Level<'_>, linear: bool, s: &[f64], t: &[f64], live: &[bool], out: &mut [[f64; 4]]) {
    // The filter as a constant in each copy of the loops, so that both vectorise.
    if linear {
        level_span_of::<WS, WT, true, WIDE, AVX512>(lv, s, t, live, out)
    } else {
        level_span_of::<WS, WT, false, WIDE, AVX512>(lv, s, t, live, out)
    }
}

/// [`level_span`] for one filter (`LINEAR` or NEAREST).
#[inline(always)]
fn level_span_of<const WS: u8, const WT: u8, const LINEAR: bool, const WIDE: bool, const AVX512: bool>(lv: &Level<'_>, s: &[f64], t: &[f64], live: &[bool], out: &mut [[f64; 4]]) {
    let n = s.len().min(t.len()).min(live.len()).min(out.len()).min(SPAN_MAX);
    if lv.texels.is_empty() {
        // Not an accepted level (every one has texels); nothing to read.
        out[..n].fill([0.0, 0.0, 0.0, 1.0]);
        return;
    }
    // The taps of coordinates past the span's end, where `s` and `t` have
    // them, up to whole vector steps ([`crate::fragment::padded`]):
    // computed and never read, so that the vectorised loop below needs no
    // scalar remainder (any coordinate, NaN and infinities included, gives
    // indices inside the image).
    let padded = crate::fragment::padded(n).min(s.len()).min(t.len()).min(SPAN_MAX);
    // Written for the first `padded` fragments, then read for the first n
    // only: left uninitialised, so that no span clears three kilobytes first.
    // Each tap's texel as a byte offset into the level (index × 16, below
    // 2²⁹), shifted in the vectorised loop, so that the sums below load
    // each texel straight from its offset.
    let mut offset = TapLanes::<u32>::uninit();
    let mut weight = TapLanes::<f64>::uninit();
    // The index taken modulo the lanes' length (a no-op: padded ≤
    // SPAN_MAX), so that no lane index can be out of bounds. With a
    // bounds check that could fail, the compiled loop kept its last one
    // to eight fragments scalar (so that the failing one would panic in
    // order), which for the DOT3 scene's short spans was 44 % of one
    // sampler's samples, against 18 % in the vectorised steps.
    let (s, t) = (&s[..padded], &t[..padded]);
    for (k, (&sk, &tk)) in s.iter().zip(t).enumerate() {
        let k = k % SPAN_MAX;
        let nan0 = |c: f64| if c.is_nan() { 0.0 } else { c };
        let (i, w) = taps::<WS, WT, WIDE>(lv, [nan0(sk), nan0(tk)], LINEAR);
        for tap in 0..4 {
            offset[tap][k].write((i[tap] as u32) << TEXEL_SHIFT);
            weight[tap][k].write(w[tap]);
        }
    }
    // SAFETY: every offset and weight below n ≤ padded was written above,
    // each offset that of an index in 0 .. texels.len() ([`taps`]).
    unsafe { tap_sums::<AVX512>(lv.texels.as_ptr(), &offset, &weight, &live[..n], &mut out[..n]) };
}

/// log₂ of a stored texel's size in bytes.
const TEXEL_SHIFT: u32 = std::mem::size_of::<[f32; 4]>().trailing_zeros();
const _: () = assert!(1 << TEXEL_SHIFT == std::mem::size_of::<[f32; 4]>());

/// The taps of the generic sampler's `filter` on a borderless 2D level
/// whose indices the wrap modes keep inside it, as four texel indices and
/// four weights: LINEAR's ([`linear_taps_lane`] is `linear_taps` for these
/// wrap modes)
/// with `filter`'s weights `w = w_s · (w_t · 1)`, or NEAREST's one texel
/// with weight 1 and three taps of weight 0. Summed in tap order from
/// `+0`, they give `filter`'s bits: `filter` skips a tap of weight 0, and
/// adding `0 · t = +0` to a sum of non-negative products leaves it as it
/// is (stored texels are finite and non-negative).
///
/// Every index lies in `0 .. w · h`, the level's texel count, for any
/// coordinate: each axis's taps are in `[0, N − 1]` ([`linear_taps_lane`];
/// `nearest_index` wraps or clamps into the image for these modes), so
/// `j · w + i ≤ (h − 1) · w + w − 1`.
#[inline(always)]
fn taps<const WS: u8, const WT: u8, const WIDE: bool>(lv: &Level<'_>, st: [f64; 2], linear: bool) -> ([i32; 4], [f64; 4]) {
    // Indices are below w · h ≤ (2¹² + 2)², so the i32 products are exact.
    if linear {
        let ([i0, i1], a) = linear_taps_lane::<WS, WIDE>(st[0], lv.width);
        let ([j0, j1], b) = linear_taps_lane::<WT, WIDE>(st[1], lv.height);
        let (r0, r1) = (j0.wrapping_mul(lv.width), j1.wrapping_mul(lv.width));
        let index = [r0.wrapping_add(i0), r0.wrapping_add(i1), r1.wrapping_add(i0), r1.wrapping_add(i1)];
        (index, [(1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b])
    } else {
        let i = sample::nearest_index::<WIDE>(wrap_of(WS), st[0], lv.width);
        let j = sample::nearest_index::<WIDE>(wrap_of(WT), st[1], lv.height);
        let t = j.wrapping_mul(lv.width).wrapping_add(i);
        ([t; 4], [1.0, 0.0, 0.0, 0.0])
    }
}

/// The levels and filter a fragment reads: [`sample::select_levels`] on
/// the minification side of c, `level_base` with the magnification filter
/// on the other. Fragments with the same choice form the runs of
/// [`mip_span`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Choice {
    pub(super) levels: [u8; 2],
    /// Two levels, blended by the fragment's frac.
    pub(super) two: bool,
    pub(super) linear: bool,
}

impl Choice {
    /// The choice a key of [`choice_key`] stands for.
    #[inline(always)]
    pub(super) fn of(key: u32) -> Choice {
        Choice { levels: [(key & 0xFF) as u8, ((key >> 8) & 0xFF) as u8], two: key & 1 << 16 != 0, linear: key & 1 << 17 != 0 }
    }
}

/// A [`Choice`] as one word, so that a span's choices are made and
/// compared lane by lane: the two levels (each below [`MAX_LEVELS`]) in
/// bits 0–7 and 8–15, `two` in bit 16, `linear` in bit 17.
#[inline(always)]
const fn choice_key(l1: u32, l2: u32, two: bool, linear: bool) -> u32 {
    l1 | l2 << 8 | (two as u32) << 16 | (linear as u32) << 17
}

/// The generic sampler at every live fragment of a span, for any filters
/// and levels: first each fragment's [`Choice`] and frac, then, for each
/// run of fragments with the same choice, its level(s) through
/// [`level_span`], and for two levels `(1 − frac) · τ₁ + frac · τ₂`
/// (§3.8.8), as `sample` computes them. Lanes with `live` false get opaque
/// black (they join the run they are in, so as not to break it).
#[inline(always)]
fn mip_span<const WS: u8, const WT: u8, const WIDE: bool, const AVX512: bool>(smp: &Sampler2D<'_>, s: &[f64], t: &[f64], lambda: &[f64], live: &[bool], out: &mut [[f64; 4]]) {
    let n = s.len().min(t.len()).min(lambda.len()).min(live.len()).min(out.len()).min(SPAN_MAX);
    let mut choice = [0u32; SPAN_MAX];
    let mut frac = [0.0f64; SPAN_MAX];
    let (lambda, live) = (&lambda[..n], &live[..n]);
    if !smp.level_choices::<WIDE>(lambda, live, &mut choice, &mut frac) {
        out[..n].fill([0.0, 0.0, 0.0, 1.0]);
        return;
    }
    let mut second = [[0.0f64; 4]; SPAN_MAX];
    let mut k = 0;
    while k < n {
        let key = choice[k];
        let end = (k + 1..n).find(|&e| choice[e] != key).unwrap_or(n);
        let c = Choice::of(key);
        let level = |d: usize| smp.levels[(c.levels[d] as usize).min(MAX_LEVELS - 1)];
        // The coordinates from the run's start to the span's, which the
        // taps may read past the run's end ([`level_span_of`]).
        let (s, t, live, frac) = (&s[k..], &t[k..], &live[k..end], &frac[k..end]);
        level_span::<WS, WT, WIDE, AVX512>(&level(0), c.linear, s, t, live, &mut out[k..end]);
        if c.two {
            level_span::<WS, WT, WIDE, AVX512>(&level(1), c.linear, s, t, live, &mut second[k..end]);
            for (((t, t2), &f), &on) in out[k..end].iter_mut().zip(&second[k..end]).zip(frac).zip(live) {
                if on {
                    for ch in 0..4 {
                        t[ch] = (1.0 - f) * t[ch] + f * t2[ch];
                    }
                }
            }
        }
        k = end;
    }
}

/// Each fragment's [`Choice`] as a key (and frac, for two levels; 0 for
/// one) for the minification filter `MIN` (the object's, so that the
/// choice of formula is made once): [`sample::select_levels_for`] where λ
/// is above the switch-over point, else `level_base` with the
/// magnification filter, as [`sample::sample`] takes them, written without
/// branches so that the lanes vectorise.
#[inline(always)]
fn choices<const MIN: GLenum, const WIDE: bool>(smp: &Sampler2D<'_>, lambda: &[f64], choice: &mut [u32; SPAN_MAX], frac: &mut [f64; SPAN_MAX]) {
    let n = lambda.len().min(SPAN_MAX);
    let (b, qf) = (smp.base as f64, smp.q as f64);
    let (bu, qu) = (smp.base.min(MAX_LEVELS - 1) as u32, smp.q.min(MAX_LEVELS - 1) as u32);
    let magnified = choice_key(bu, bu, false, smp.mag_linear);
    let floor = crate::numeric::floor_on::<WIDE>;
    // A value in [0, MAX_LEVELS] (NaN: 0) as a level count.
    let count = |x: f64| -> u32 {
        let x = if x > 0.0 { x } else { 0.0 };
        let x = if x < MAX_LEVELS as f64 { x } else { MAX_LEVELS as f64 };
        // SAFETY: x is finite and in [0, MAX_LEVELS].
        unsafe { x.to_int_unchecked::<u32>() }
    };
    for ((o, f), &l) in choice[..n].iter_mut().zip(&mut frac[..n]).zip(lambda) {
        let (key, fr) = match MIN {
            GL_LINEAR => (choice_key(bu, bu, false, true), 0.0),
            GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
                let linear = MIN == GL_LINEAR_MIPMAP_NEAREST;
                // ⌈λ + ½⌉ − 1 levels above the base, as −⌊−(λ + ½)⌋ − 1.
                let mid = bu + count(-floor(-(l + 0.5)) - 1.0);
                let level = if l <= 0.5 {
                    bu
                } else if b + l <= qf + 0.5 {
                    mid
                } else {
                    qu
                };
                let level = level.min(qu);
                (choice_key(level, level, false, linear), 0.0)
            }
            GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_LINEAR => {
                let linear = MIN == GL_LINEAR_MIPMAP_LINEAR;
                let fl = floor(l);
                let d1 = bu + count(fl);
                let two = choice_key(d1.min(qu), (d1 + 1).min(qu), true, linear);
                let fr = if fl < 0.0 { 0.0 } else { l - fl };
                if b + l >= qf || l.is_nan() {
                    (choice_key(qu, qu, false, linear), 0.0)
                } else {
                    (two, fr)
                }
            }
            _ => (choice_key(bu, bu, false, false), 0.0),
        };
        let minified = l > smp.c;
        *o = if minified { key } else { magnified };
        *f = if minified { fr } else { 0.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::sample::sample;
    use crate::texture::test_support::{pyramid, MIN_FILTERS};
    use proptest::prelude::*;

    const WRAPS: [GLenum; 5] = [GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_BORDER];
    fn texture(w: i32, h: i32, seed: u64, fine: bool) -> TextureObject {
        pyramid(1, (w, h), BaseFormat::Rgba, seed, fine)
    }

    fn coordinate() -> impl Strategy<Value = f64> {
        prop_oneof![
            8 => -3.0f64..3.0,
            2 => -1e7f64..1e7,
            1 => proptest::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1.0, 0.5, 1e30]),
        ]
    }

    fn lambda() -> impl Strategy<Value = f64> {
        prop_oneof![
            8 => -2.0f64..12.0,
            1 => proptest::sample::select(vec![0.0, 0.5, 1.0, 2.0, f64::INFINITY, f64::NEG_INFINITY]),
        ]
    }

    #[derive(Debug, Clone)]
    struct Case {
        size: (i32, i32),
        seed: u64,
        fine: bool,
        min: usize,
        mag_linear: bool,
        wrap: [usize; 2],
        base_level: i32,
        max_level: i32,
        points: Vec<([f64; 2], f64)>,
        /// Which points are live (the rest must come back opaque black).
        live: Vec<bool>,
        /// Coordinates past the span's end, which change nothing.
        tail: Vec<[f64; 2]>,
    }

    fn case() -> impl Strategy<Value = Case> {
        (
            (1i32..40, 1i32..40),
            any::<u64>(),
            any::<bool>(),
            0..6usize,
            any::<bool>(),
            [0..5usize, 0..5usize],
            0..3i32,
            prop_oneof![Just(1000), 0..6i32],
            proptest::collection::vec(([coordinate(), coordinate()], lambda(), proptest::bool::weighted(0.8)), 1..64),
            proptest::collection::vec([coordinate(), coordinate()], 0..4),
        )
            .prop_map(|(size, seed, fine, min, mag_linear, wrap, base_level, max_level, points, tail)| Case {
                size,
                seed,
                fine,
                min,
                mag_linear,
                wrap,
                base_level,
                max_level,
                live: points.iter().map(|p| p.2).collect(),
                points: points.into_iter().map(|p| (p.0, p.1)).collect(),
                tail,
            })
    }

    fn object(c: &Case) -> TextureObject {
        let mut tex = texture(c.size.0, c.size.1, c.seed, c.fine);
        let p = &mut tex.params;
        p.min_filter = MIN_FILTERS[c.min];
        p.mag_filter = if c.mag_linear { GL_LINEAR } else { GL_NEAREST };
        p.wrap = [WRAPS[c.wrap[0]], WRAPS[c.wrap[1]], GL_REPEAT];
        p.base_level = c.base_level;
        p.max_level = c.max_level;
        tex
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        /// Every accepted texture samples to the generic sampler's bits at
        /// every live fragment of a span (whose fragments may read different
        /// levels), and dead fragments come back opaque black, whatever
        /// coordinates follow the span's.
        #[test]
        fn fast_sampler_gives_the_generic_samplers_bits(c in case()) {
            let tex = object(&c);
            let accepted = Sampler2D::new(&tex);
            let wraps_ok = c.wrap.iter().all(|&w| w < 3);
            let base_exists = tex.image(0, c.base_level as usize).is_some();
            prop_assert_eq!(accepted.is_some(), wraps_ok && base_exists);
            let Some(smp) = accepted else { return Ok(()) };
            let st: Vec<[f64; 2]> = c.points.iter().map(|p| p.0).chain(c.tail.iter().copied()).collect();
            let (s, t): (Vec<f64>, Vec<f64>) = st.iter().map(|c| (c[0], c[1])).unzip();
            let lambdas: Vec<f64> = c.points.iter().map(|p| p.1).collect();
            let mut out = vec![[0.0f64; 4]; c.points.len()];
            smp.sample_span(&s, &t, &lambdas, &c.live, &mut out);
            for (k, (st, l)) in c.points.iter().enumerate() {
                let want = if c.live[k] { sample(&tex, [st[0], st[1], 0.25], *l) } else { [0.0, 0.0, 0.0, 1.0] };
                prop_assert_eq!(out[k].map(f64::to_bits), want.map(f64::to_bits), "at {:?}, λ {}", st, l);
            }
        }

        /// λ is [`lod::lod`]'s for the same derivatives.
        #[test]
        fn fast_lambda_is_the_generic_lod(c in case(), d in proptest::collection::vec(-0.5f64..0.5, 6), bias in -3.0f32..3.0, quad in any::<bool>()) {
            let tex = object(&c);
            let Some(smp) = Sampler2D::new(&tex) else { return Ok(()) };
            let d = CoordDerivatives { dx: [d[0], d[1], d[2]], dy: [d[3], d[4], d[5]] };
            let coord = [c.points[0].0[0], c.points[0].0[1], 0.0];
            let eval = if quad { LodEvaluation::PerQuad } else { LodEvaluation::PerFragment };
            prop_assert_eq!(smp.lambda(&d, bias, eval).to_bits(), lod::lod(&tex, coord, &d, bias, eval).to_bits());
        }
    }

    #[test]
    fn border_depth_cube_and_clamping_wraps_stay_generic() {
        let mut tex = texture(8, 8, 3, false);
        assert!(Sampler2D::new(&tex).is_some());
        tex.params.wrap[0] = GL_CLAMP;
        assert!(Sampler2D::new(&tex).is_none(), "GL_CLAMP reads the border colour");
        tex.params.wrap[0] = GL_CLAMP_TO_BORDER;
        assert!(Sampler2D::new(&tex).is_none());
        tex.params.wrap[0] = GL_REPEAT;
        if let Some(img) = tex.faces[0][0].as_mut() {
            img.base = BaseFormat::DepthComponent;
        }
        assert!(Sampler2D::new(&tex).is_none(), "depth textures compare and convert");
        let cube = TextureObject::new(2, Target::CubeMap);
        assert!(Sampler2D::new(&cube).is_none());
        let mut missing = texture(8, 8, 3, false);
        missing.faces[0][2] = None;
        assert!(Sampler2D::new(&missing).is_none(), "a mipmapped texture needs every level it may select");
        missing.params.min_filter = GL_LINEAR;
        assert!(Sampler2D::new(&missing).is_some(), "but not without mipmaps");
    }
}
