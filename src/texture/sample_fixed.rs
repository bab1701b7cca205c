//! The sampler of `GL_PERSPECTIVE_CORRECTION_HINT` `GL_FASTEST`, the
//! faster and less exact choice the hint allows (§5.6): one level filtered
//! (§3.8.8) from 8-bit texels with coordinates and taps in fixed point,
//! for [`super::env_fixed`], which combines the result.
//!
//! Contract:
//!
//! * **Takes** ([`FixedUnit::new`]) a texture that [`Sampler2D`] accepts,
//!   with no mipmaps and the same filter (LINEAR or NEAREST) for
//!   minification and magnification, so that the level of detail cannot
//!   matter, and components of at most 8 bits (an 8-bit component's stored
//!   value is exactly its level in the words of [`super::packed::PackedTexels`]; one
//!   of fewer bits is taken at the nearest 8-bit level). Per span
//!   ([`FixedUnit::filter_span`]): the unit's interpolated `s, t, q` from
//!   the [`Span`] (q read from fragment 0 where it is constant).
//! * **Hands on** the filtered texel's four stored components in `f32`
//!   lanes, in units of 1/255 (0 to 255), unrounded.
//! * **Arithmetic.** Each coordinate is divided by q, wrapped (REPEAT: its
//!   fraction; CLAMP_TO_EDGE: clamped to [0, 1]; MIRRORED_REPEAT: mirrored
//!   into [0, 1]) and scaled to texels in 16.16 fixed point, rounded down:
//!   within 2^−16 texel of the exact `u = N·s`. LINEAR's taps are
//!   `⌊u − ½⌋` and the next, their indices wrapped or clamped as the
//!   generic sampler's are, and its two fractions the 16 bits below the
//!   point. The texels are weighted in `f32` (two interpolations across,
//!   one between). A bilinear value moves by at most 255 per texel of
//!   either fraction, so the coordinates move it by less than 255 · 2 ·
//!   2^−16 < 0.008 steps, and the `f32` arithmetic by less than 0.0001:
//!   every component is within 0.01 steps of the exact filter. NEAREST
//!   reads the texel of `⌊u⌋`, which differs from the exact one only where
//!   u lies within 2^−16 texel below a texel edge.
//! * Never panics (texel indices are clamped into the image, and every
//!   coordinate, NaN and ±∞ included, is brought into range before it is
//!   converted) and allocates nothing once the packed texels exist.

use super::image::InternalFormat;
use super::object::{TextureObject, MAX_LEVELS, MAX_TEXTURE_SIZE};
use super::sample_fast::{self, Choice, Sampler2D, CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT};
use crate::ffi::*;
use crate::fragment::{Span, SPAN_MAX};
use crate::vertex::slot;

/// Fraction bits of a coordinate in texels.
const COORD_BITS: u32 = 16;

/// Four lanes of `f32` values, one per component (R, G, B, A).
pub type Lanes32 = [[f32; SPAN_MAX]; 4];

/// Per-span working memory: the lanes of the taps, and a second level's
/// filtered texels.
pub struct Taps {
    lanes: TapLanes,
    second: Lanes32,
}

/// Each pass writing what the next reads: the coordinates in 16.16
/// texels, the texel indices and LINEAR's fractions, the texels they index.
struct TapLanes {
    coord: [[i32; SPAN_MAX]; 2],
    index: [[u32; SPAN_MAX]; 4],
    fraction: [[f32; SPAN_MAX]; 2],
    texel: [[u32; SPAN_MAX]; 4],
}

impl Taps {
    pub fn new() -> Taps {
        Taps {
            lanes: TapLanes { coord: [[0; SPAN_MAX]; 2], index: [[0; SPAN_MAX]; 4], fraction: [[0.0; SPAN_MAX]; 2], texel: [[0; SPAN_MAX]; 4] },
            second: [[0.0; SPAN_MAX]; 4],
        }
    }
}

impl Default for Taps {
    fn default() -> Self {
        Taps::new()
    }
}

/// One level's packed texels, row by row (no border), and in pairs of
/// horizontal neighbours for LINEAR where the image has them.
#[derive(Clone, Copy, Debug, Default)]
struct Level<'a> {
    texels: &'a [u32],
    pairs: Option<&'a [u64]>,
    width: i32,
    height: i32,
}

type FilterFn = fn(&FixedUnit<'_>, &Span, &mut Taps, &mut Lanes32);
type MipFn = fn(&FixedUnit<'_>, &[f64], &[f64], &[f64], usize, &mut Taps, &mut Lanes32);

/// A texture unit's texture prepared for the fixed-point sampler over a
/// draw.
#[derive(Clone, Debug)]
pub struct FixedUnit<'a> {
    /// The levels `base ..= q` (the rest empty, never selected).
    levels: [Level<'a>; MAX_LEVELS],
    base: usize,
    /// The texture's specialised sampler, whose level choices (§3.8.8–3.8.9)
    /// a unit with a level of detail takes.
    sampler: Sampler2D<'a>,
    /// No level of detail can change the sample: [`Self::filter_span`]
    /// applies; else [`Self::filter_levels`].
    lod_free: bool,
    /// The unit's first coordinate slot (s; then t, r, q).
    slot: usize,
    filter: FilterFn,
    mip: MipFn,
}

impl<'a> FixedUnit<'a> {
    /// Unit `unit`'s texture `tex`, or `None` where the module contract
    /// does not accept it.
    pub fn new(tex: &'a TextureObject, unit: usize) -> Option<FixedUnit<'a>> {
        let sampler = Sampler2D::new(tex)?;
        let p = &tex.params;
        let range = sampler.level_range();
        let base = *range.start();
        let last = if tex.uses_mipmaps() { *range.end() } else { base };
        let wrap = [sample_fast::wrap_kind(p.wrap[0])?, sample_fast::wrap_kind(p.wrap[1])?];
        let linear_somewhere = p.mag_filter == GL_LINEAR || matches!(p.min_filter, GL_LINEAR | GL_LINEAR_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_LINEAR);
        let mut levels = [Level::default(); MAX_LEVELS];
        for (l, level) in levels.iter_mut().enumerate().take(last + 1).skip(base) {
            let img = tex.image(0, l)?;
            let format = InternalFormat::parse(img.internal_format)?;
            if format.bits.iter().any(|&b| b > 8) || img.width > MAX_TEXTURE_SIZE || img.height > MAX_TEXTURE_SIZE {
                return None;
            }
            let n = img.width as usize * img.height as usize;
            // Pairs serve LINEAR alone.
            let pairs = if linear_somewhere { img.pairs(wrap[0] == REPEAT) } else { None };
            *level = Level { texels: img.packed()?.get(..n)?, pairs, width: img.width, height: img.height };
        }
        let slot = slot::TEX + 4 * unit;
        if slot + 3 >= slot::COUNT {
            return None;
        }
        let lod_free = tex.lod_free();
        let (filter, mip) = filter_fns(wrap, p.min_filter == GL_LINEAR);
        Some(FixedUnit { levels, base, sampler, lod_free, slot, filter, mip })
    }

    /// The unit's first coordinate slot (its q is three after it).
    pub fn slot(&self) -> usize {
        self.slot
    }

    /// Whether no level of detail can change the sample (one level, one
    /// filter): [`Self::filter_span`] serves; else [`Self::filter_levels`].
    pub fn lod_free(&self) -> bool {
        self.lod_free
    }

    /// The texture's specialised sampler (for λ, [`Sampler2D::lambda`]).
    pub fn sampler(&self) -> &Sampler2D<'a> {
        &self.sampler
    }

    /// The filtered texels of the fragments of `span` into `out`, for a
    /// unit without a level of detail: lanes `..span.len` of each component
    /// (lanes past it, up to a multiple of 16, are overwritten with values
    /// that mean nothing).
    pub fn filter_span(&self, span: &Span, taps: &mut Taps, out: &mut Lanes32) {
        (self.filter)(self, span, taps, out);
    }

    /// The filtered texels of `len` fragments with divided coordinates
    /// `s`, `t` and levels of detail `lambda` (each of [`SPAN_MAX`] entries,
    /// those past `len` any values) into `out`: the levels and filters
    /// each λ selects, as the exact sampler selects them, and for two
    /// levels `(1 − frac)·τ₁ + frac·τ₂` (§3.8.8). Lanes past `len` mean
    /// nothing.
    pub fn filter_levels(&self, s: &[f64], t: &[f64], lambda: &[f64], len: usize, taps: &mut Taps, out: &mut Lanes32) {
        (self.mip)(self, s, t, lambda, len, taps, out);
    }
}

/// The span functions for wrap modes `wrap`: without a level of detail
/// (with the filter, LINEAR or NEAREST), and with one.
fn filter_fns(wrap: [u8; 2], linear: bool) -> (FilterFn, MipFn) {
    fn pick<const WS: u8, const WT: u8>(linear: bool) -> (FilterFn, MipFn) {
        let f = if linear { filter::<WS, WT, true> as FilterFn } else { filter::<WS, WT, false> };
        (f, filter_mip::<WS, WT>)
    }
    fn with_s<const WS: u8>(wt: u8, linear: bool) -> (FilterFn, MipFn) {
        match wt {
            REPEAT => pick::<WS, REPEAT>(linear),
            CLAMP_TO_EDGE => pick::<WS, CLAMP_TO_EDGE>(linear),
            _ => pick::<WS, MIRRORED_REPEAT>(linear),
        }
    }
    match wrap[0] {
        REPEAT => with_s::<REPEAT>(wrap[1], linear),
        CLAMP_TO_EDGE => with_s::<CLAMP_TO_EDGE>(wrap[1], linear),
        _ => with_s::<MIRRORED_REPEAT>(wrap[1], linear),
    }
}

/// A divided coordinate wrapped into [0, 1] by wrap mode `W` (REPEAT: its
/// fraction; MIRRORED_REPEAT: its fraction, mirrored on odd integer parts;
/// CLAMP_TO_EDGE: clamped), then scaled to `n` texels in 16.16 fixed point,
/// rounded down. A NaN (and ±∞, whose fraction is NaN) becomes 0.
#[inline(always)]
fn texel_coord<const W: u8>(s: f64, n: i32) -> i32 {
    let m = match W {
        REPEAT => s - s.floor(),
        MIRRORED_REPEAT => {
            let fl = s.floor();
            let half = fl * 0.5;
            if half.floor() == half {
                s - fl
            } else {
                (fl + 1.0) - s
            }
        }
        _ => s,
    };
    let scale = (n as f64) * (1u32 << COORD_BITS) as f64;
    let u = m * scale;
    // Comparisons, not `clamp`: a NaN fails both and becomes 0, and the
    // loops over a span vectorise.
    let u = if u > 0.0 { u } else { 0.0 };
    let u = if u < scale { u } else { scale };
    // SAFETY: u is finite and within [0, 4096 · 2^16], within i32.
    unsafe { u.to_int_unchecked::<i32>() }
}

/// Texel index `i` on an axis of `n` texels, as wrap mode `W` takes it
/// (REPEAT: modulo n, for i in [−1, n]; the others: clamped to the edge).
#[inline(always)]
fn wrap_index<const W: u8>(i: i32, n: i32) -> i32 {
    if W == REPEAT {
        let i = if i < 0 { i + n } else { i };
        if i >= n {
            i - n
        } else {
            i
        }
    } else {
        i.clamp(0, n - 1)
    }
}

/// The 16 bits below a 16.16 coordinate's point as a fraction in [0, 1).
#[inline(always)]
fn fraction(u: i32) -> f32 {
    (u & ((1 << COORD_BITS) - 1)) as f32 * (1.0 / (1u32 << COORD_BITS) as f32)
}

/// Component `c` (0 to 3) of a packed texel, as an `f32` level.
#[inline(always)]
fn component(t: u32, c: usize) -> f32 {
    ((t >> (8 * c)) & 0xFF) as f32
}

/// `out[k] = texels[min(index[k], last)]` for every lane: one load each.
/// A plain loop in every copy: AVX2's gathers, eight lanes to an
/// instruction, were slower on the AMD EPYC host the benchmark runs on
/// (one thread, tenth-fastest of 60 alternating frames under GL_FASTEST,
/// both gathers against neither: DOT3 13.18 → 12.33 ms, billboards 15.73
/// → 15.16, mipmapped plane 6.75 → 6.57, textured fill 24.16 → 23.80).
#[inline(always)]
fn fetch(texels: &[u32], index: &[u32], out: &mut [u32]) {
    let Some(last) = texels.len().checked_sub(1) else { return };
    let n = index.len().min(out.len());
    for (o, &i) in out[..n].iter_mut().zip(&index[..n]) {
        let i = (i as usize).min(last);
        // SAFETY: i ≤ last < texels.len().
        *o = unsafe { *texels.get_unchecked(i) };
    }
}

/// `lo[k]` and `hi[k]` the two words of `pairs[min(index[k], last)]`: one
/// 64-bit load each (a plain loop, as [`fetch`]).
#[inline(always)]
fn fetch_pairs(pairs: &[u64], index: &[u32], lo: &mut [u32], hi: &mut [u32]) {
    let Some(last) = pairs.len().checked_sub(1) else { return };
    let n = index.len().min(lo.len()).min(hi.len());
    for ((l, h), &i) in lo[..n].iter_mut().zip(&mut hi[..n]).zip(&index[..n]) {
        let i = (i as usize).min(last);
        // SAFETY: i ≤ last < pairs.len().
        let p = unsafe { *pairs.get_unchecked(i) };
        (*l, *h) = (p as u32, (p >> 32) as u32);
    }
}

/// Lanes `k..k + m` of `taps.coord` from divided coordinates `s`, `t`,
/// for a level of `w × h` texels.
#[inline(always)]
fn coords_from_st<const WS: u8, const WT: u8>(s: &[f64], t: &[f64], w: i32, h: i32, k: usize, m: usize, taps: &mut TapLanes) {
    let [cs, ct] = &mut taps.coord;
    let end = (k + m).min(SPAN_MAX).min(s.len()).min(t.len());
    for (((xs, xt), &s), &t) in cs[k..end].iter_mut().zip(ct[k..end].iter_mut()).zip(&s[k..end]).zip(&t[k..end]) {
        *xs = texel_coord::<WS>(s, w);
        *xt = texel_coord::<WT>(t, h);
    }
}

/// Lanes `k..k + m` (m a multiple of 16 where the span allows) filtered
/// from level `lvl`: the taps of `taps.coord`, their texels, and the
/// bilinear weighting (or the one texel, for NEAREST) into `out`.
#[inline(always)]
fn filter_lanes<const WS: u8, const WT: u8, const LINEAR: bool>(lvl: &Level<'_>, k: usize, m: usize, taps: &mut TapLanes, out: &mut Lanes32) {
    let end = (k + m).min(SPAN_MAX);
    let (w, h) = (lvl.width, lvl.height);
    if lvl.texels.is_empty() || w < 1 || h < 1 {
        return;
    }
    // Texel indices (row-major) and, for LINEAR, the two fractions.
    let TapLanes { coord, index, fraction: fractions, texel } = taps;
    let half = 1 << (COORD_BITS - 1);
    if let (true, Some(pairs)) = (LINEAR, lvl.pairs) {
        // Each row's two taps in one load: entry i₀ + 1 of the row, with
        // i₀ in [−1, w − 1] (the coordinate lies in [0, w] texels).
        let stride = w + 1;
        for i in k..end {
            let (x, y) = (coord[0][i] - half, coord[1][i] - half);
            let (i0, j0) = ((x >> COORD_BITS).clamp(-1, w - 1), y >> COORD_BITS);
            let (j1, j0) = (wrap_index::<WT>(j0 + 1, h), wrap_index::<WT>(j0, h));
            index[0][i] = (j0 * stride + i0 + 1) as u32;
            index[1][i] = (j1 * stride + i0 + 1) as u32;
            fractions[0][i] = fraction(x);
            fractions[1][i] = fraction(y);
        }
        let [t0, t1, t2, t3] = texel;
        fetch_pairs(pairs, &index[0][k..end], &mut t0[k..end], &mut t1[k..end]);
        fetch_pairs(pairs, &index[1][k..end], &mut t2[k..end], &mut t3[k..end]);
    } else if LINEAR {
        for i in k..end {
            let (x, y) = (coord[0][i] - half, coord[1][i] - half);
            let (i0, j0) = (x >> COORD_BITS, y >> COORD_BITS);
            let (i1, j1) = (wrap_index::<WS>(i0 + 1, w), wrap_index::<WT>(j0 + 1, h));
            let (i0, j0) = (wrap_index::<WS>(i0, w), wrap_index::<WT>(j0, h));
            let (r0, r1) = (j0 * w, j1 * w);
            index[0][i] = (r0 + i0) as u32;
            index[1][i] = (r0 + i1) as u32;
            index[2][i] = (r1 + i0) as u32;
            index[3][i] = (r1 + i1) as u32;
            fractions[0][i] = fraction(x);
            fractions[1][i] = fraction(y);
        }
    } else {
        for i in k..end {
            let (x, y) = (coord[0][i], coord[1][i]);
            let (a, b) = (wrap_index::<WS>(x >> COORD_BITS, w), wrap_index::<WT>(y >> COORD_BITS, h));
            index[0][i] = (b * w + a) as u32;
        }
    }

    // The texels, one load each, clamped into the image.
    let taps_used = if lvl.pairs.is_some() && LINEAR { 0 } else if LINEAR { 4 } else { 1 };
    for tap in 0..taps_used {
        fetch(lvl.texels, &index[tap][k..end], &mut texel[tap][k..end]);
    }

    // Component by component: two interpolations across, one between.
    for (c, o) in out.iter_mut().enumerate() {
        let o = &mut o[k..end];
        let (t0, t1, t2, t3) = (&texel[0][k..end], &texel[1][k..end], &texel[2][k..end], &texel[3][k..end]);
        if LINEAR {
            let (fa, fb) = (&fractions[0][k..end], &fractions[1][k..end]);
            for i in 0..o.len().min(t0.len()).min(t1.len()).min(t2.len()).min(t3.len()).min(fa.len()).min(fb.len()) {
                let [a, b, c0, d] = [t0[i], t1[i], t2[i], t3[i]].map(|x| component(x, c));
                let top = a + (b - a) * fa[i];
                let bottom = c0 + (d - c0) * fa[i];
                o[i] = top + (bottom - top) * fb[i];
            }
        } else {
            for (o, &t) in o.iter_mut().zip(t0) {
                *o = component(t, c);
            }
        }
    }
}

crate::cpu::multiversioned! {
    avx512 if span.len >= crate::cpu::WIDE_SPAN;
    /// [`FixedUnit::filter_span`] for wrap modes `WS`, `WT`, LINEAR or
    /// NEAREST, in passes over the span that each run across its fragments.
    fn filter<const WS: u8, const WT: u8, const LINEAR: bool>(u: &FixedUnit<'_>, span: &Span, taps: &mut Taps, out: &mut Lanes32) {
        // Every pass runs to a multiple of 16 lanes, without a remainder
        // loop: lanes past the span's end hold earlier values, which every
        // step brings into range like any other.
        let n = span.len.next_multiple_of(16).min(SPAN_MAX);
        let lvl = u.levels[u.base.min(MAX_LEVELS - 1)];
        let base = u.slot;
        if base + 3 >= slot::COUNT {
            return;
        }
        let (w, h) = (lvl.width, lvl.height);

        // The coordinates divided by q (undivided where q is 0, or where q
        // is the constant 1), wrapped and scaled to 16.16 texels.
        let [cs, ct] = &mut taps.lanes.coord;
        let (s, t, q) = (&span.attrs[base][..n], &span.attrs[base + 1][..n], &span.attrs[base + 3][..n]);
        let q0 = span.is_constant(base + 3).then_some(q[0]);
        match q0 {
            Some(q) if q == 1.0 || q == 0.0 => {
                for (((xs, xt), &s), &t) in cs[..n].iter_mut().zip(ct[..n].iter_mut()).zip(s).zip(t) {
                    *xs = texel_coord::<WS>(s, w);
                    *xt = texel_coord::<WT>(t, h);
                }
            }
            Some(q) => {
                let r = 1.0 / q;
                for (((xs, xt), &s), &t) in cs[..n].iter_mut().zip(ct[..n].iter_mut()).zip(s).zip(t) {
                    *xs = texel_coord::<WS>(s * r, w);
                    *xt = texel_coord::<WT>(t * r, h);
                }
            }
            None => {
                for ((((xs, xt), &s), &t), &q) in cs[..n].iter_mut().zip(ct[..n].iter_mut()).zip(s).zip(t).zip(q) {
                    let r = if q != 0.0 { 1.0 / q } else { 1.0 };
                    *xs = texel_coord::<WS>(s * r, w);
                    *xt = texel_coord::<WT>(t * r, h);
                }
            }
        }
        filter_lanes::<WS, WT, LINEAR>(&lvl, 0, n, &mut taps.lanes, out);
    }
}

crate::cpu::multiversioned! {
    avx512 if len >= crate::cpu::WIDE_SPAN;
    /// [`FixedUnit::filter_levels`] for wrap modes `WS` and `WT`: each
    /// fragment's choice of levels, then for each run of fragments with
    /// the same choice its level(s), as the exact sampler runs them.
    fn filter_mip<const WS: u8, const WT: u8>(u: &FixedUnit<'_>, s: &[f64], t: &[f64], lambda: &[f64], len: usize, taps: &mut Taps, out: &mut Lanes32) {
        let len = len.min(lambda.len()).min(s.len()).min(t.len()).min(SPAN_MAX);
        let mut choice = [0u32; SPAN_MAX];
        let mut frac = [0.0f64; SPAN_MAX];
        let live = [true; SPAN_MAX];
        if !u.sampler.level_choices::<WIDE>(&lambda[..len], &live[..len], &mut choice, &mut frac) {
            return;
        }
        let mut k = 0;
        while k < len {
            let key = choice[k];
            let end = (k + 1..len).find(|&e| choice[e] != key).unwrap_or(len);
            let c = Choice::of(key);
            // Whole groups of 16 lanes where the span has them; the lanes
            // past the run's end are written again by the runs after it.
            let m = (end - k).next_multiple_of(16).min(SPAN_MAX - k);
            let level = |d: usize| u.levels[(c.levels[d] as usize).min(MAX_LEVELS - 1)];
            let first = level(0);
            let Taps { lanes, second } = taps;
            coords_from_st::<WS, WT>(s, t, first.width, first.height, k, m, lanes);
            if c.linear {
                filter_lanes::<WS, WT, true>(&first, k, m, lanes, out);
            } else {
                filter_lanes::<WS, WT, false>(&first, k, m, lanes, out);
            }
            if c.two {
                let next = level(1);
                coords_from_st::<WS, WT>(s, t, next.width, next.height, k, m, lanes);
                if c.linear {
                    filter_lanes::<WS, WT, true>(&next, k, m, lanes, second);
                } else {
                    filter_lanes::<WS, WT, false>(&next, k, m, lanes, second);
                }
                for (o, t2) in out.iter_mut().zip(&*second) {
                    for ((o, &t2), &f) in o[k..end].iter_mut().zip(&t2[k..end]).zip(&frac[k..end]) {
                        let f = f as f32;
                        *o = (1.0 - f) * *o + f * t2;
                    }
                }
            }
            k = end;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::sample::sample;
    use crate::texture::test_support::{self, pyramid};
    use crate::texture::BaseFormat;
    use proptest::prelude::*;

    /// A one-level RGBA8 texture of random texels with these parameters.
    fn texture(w: i32, h: i32, seed: u64, filter: GLenum, wrap: [GLenum; 2]) -> TextureObject {
        let mut tex = pyramid(1, (w, h), BaseFormat::Rgba, seed, false);
        for l in 1..tex.faces[0].len() {
            tex.faces[0][l] = None;
        }
        tex.params.min_filter = filter;
        tex.params.mag_filter = filter;
        tex.params.wrap = [wrap[0], wrap[1], GL_REPEAT];
        tex
    }

    /// A span of `coords.len()` fragments on unit 0 with these coordinates
    /// (s/q, t/q, q; q the constant `q` if given).
    fn span_of(coords: &[(f64, f64, f64)], q: Option<f64>) -> Span {
        let mut span = Span::new();
        span.begin(0, 0, coords.len());
        let base = slot::TEX;
        for (k, &(s, t, qk)) in coords.iter().enumerate() {
            let q = q.unwrap_or(qk);
            span.attrs[base][k] = s * q;
            span.attrs[base + 1][k] = t * q;
            span.attrs[base + 3][k] = q;
        }
        if q.is_some() {
            span.constant |= 1 << (base + 3);
        }
        span
    }

    /// The divided coordinates as the fixed path divides them.
    fn divided(span: &Span, k: usize) -> [f64; 2] {
        let q = span.attrs[slot::TEX + 3][k];
        let r = if q != 0.0 { 1.0 / q } else { 1.0 };
        [span.attrs[slot::TEX][k] * r, span.attrs[slot::TEX + 1][k] * r]
    }

    const WRAPS: [GLenum; 3] = [GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT];

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]
        #[test]
        fn fixed_point_filtering_is_within_a_hundredth_of_a_step_of_the_exact_filter(
            w in 1i32..40, h in 1i32..40, seed in any::<u64>(), linear in any::<bool>(),
            ws in 0usize..3, wt in 0usize..3, constant_q in any::<bool>(),
            coords in proptest::collection::vec((-3.0f64..3.0, -3.0f64..3.0, 0.25f64..4.0), 1..=SPAN_MAX),
        ) {
            let filter = if linear { GL_LINEAR } else { GL_NEAREST };
            let tex = texture(w, h, seed, filter, [WRAPS[ws], WRAPS[wt]]);
            let unit = FixedUnit::new(&tex, 0).expect("an accepted texture");
            let span = span_of(&coords, constant_q.then_some(1.0));
            let mut out = [[0.0f32; SPAN_MAX]; 4];
            unit.filter_span(&span, &mut Taps::new(), &mut out);
            for k in 0..coords.len() {
                let st = divided(&span, k);
                let want = sample(&tex, [st[0], st[1], 0.0], 0.0);
                // NEAREST may take the neighbouring texel where u lies
                // within 2^-16 texel below an edge; elsewhere it is exact.
                let near_edge = [st[0] * w as f64, st[1] * h as f64].iter().any(|u| (u - u.round()).abs() < 1e-4);
                let bound = if linear { 0.01 } else if near_edge { 255.0 } else { 1e-4 };
                for c in 0..4 {
                    let (got, exact) = (out[c][k] as f64, want[c] as f64 * 255.0);
                    prop_assert!((got - exact).abs() <= bound, "fragment {} component {}: {} against {} (st {:?})", k, c, got, exact, st);
                }
            }
        }
    }

    #[test]
    fn fixed_point_coordinates_of_nan_infinity_and_1e30_stay_in_the_image() {
        let tex = texture(5, 3, 9, GL_LINEAR, [GL_REPEAT, GL_CLAMP_TO_EDGE]);
        let unit = FixedUnit::new(&tex, 0).expect("accepted");
        let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e30, -1e30, 1e7 + 0.3, -0.0];
        let coords: Vec<(f64, f64, f64)> = bad.iter().flat_map(|&s| bad.iter().map(move |&t| (s, t, 1.0))).take(SPAN_MAX).collect();
        let mut span = span_of(&coords, None);
        // q of 0, NaN and ∞ as well.
        span.attrs[slot::TEX + 3][0] = 0.0;
        span.attrs[slot::TEX + 3][1] = f64::NAN;
        span.attrs[slot::TEX + 3][2] = f64::INFINITY;
        let mut out = [[-1.0f32; SPAN_MAX]; 4];
        unit.filter_span(&span, &mut Taps::new(), &mut out);
        assert!(out.iter().all(|c| c[..coords.len()].iter().all(|&v| (0.0..=255.0).contains(&v))), "{out:?}");
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]
        #[test]
        fn fixed_point_filtering_of_every_filter_and_level_is_within_a_hundredth_of_a_step_of_the_exact_sampler(
            w in 1i32..40, h in 1i32..40, seed in any::<u64>(), min in 0usize..6, mag_linear in any::<bool>(),
            ws in 0usize..3, wt in 0usize..3, base_level in 0i32..3,
            frags in proptest::collection::vec((-3.0f64..3.0, -3.0f64..3.0, -1.0f64..8.0), 1..=SPAN_MAX),
        ) {
            let mut tex = pyramid(1, (w, h), BaseFormat::Rgba, seed, false);
            tex.params.min_filter = test_support::MIN_FILTERS[min];
            tex.params.mag_filter = if mag_linear { GL_LINEAR } else { GL_NEAREST };
            tex.params.wrap = [WRAPS[ws], WRAPS[wt], GL_REPEAT];
            tex.params.base_level = base_level.min(tex.faces[0].iter().flatten().count() as i32 - 1);
            let unit = FixedUnit::new(&tex, 0).expect("an accepted texture");
            let (mut ss, mut ts, mut lambda) = ([0.0f64; SPAN_MAX], [0.0f64; SPAN_MAX], [0.0f64; SPAN_MAX]);
            for (k, &(s, t, l)) in frags.iter().enumerate() {
                (ss[k], ts[k]) = (s, t);
                lambda[k] = l;
            }
            let mut out = [[0.0f32; SPAN_MAX]; 4];
            unit.filter_levels(&ss, &ts, &lambda, frags.len(), &mut Taps::new(), &mut out);
            let nearest = tex.params.min_filter != GL_LINEAR_MIPMAP_LINEAR && tex.params.min_filter != GL_LINEAR || !mag_linear;
            for (k, &(s, t, l)) in frags.iter().enumerate() {
                let want = sample(&tex, [s, t, 0.0], l);
                // A NEAREST tap may take the neighbouring texel where u lies
                // within 2^-16 texel below an edge of the level it reads.
                let near_edge = tex.faces[0].iter().flatten().any(|img| {
                    [s * img.width as f64, t * img.height as f64].iter().any(|u| (u - u.round()).abs() < 1e-4)
                });
                let bound = if near_edge && nearest { 255.0 } else { 0.01 };
                for c in 0..4 {
                    let (got, exact) = (out[c][k] as f64, want[c] as f64 * 255.0);
                    prop_assert!((got - exact).abs() <= bound, "fragment {} component {}: {} against {} (st {:?}, λ {})", k, c, got, exact, (s, t), l);
                }
            }
        }
    }

    #[test]
    fn every_2d_texture_of_at_most_8_bits_a_component_is_accepted_and_only_one_level_with_one_filter_is_lod_free() {
        let tex = texture(8, 8, 1, GL_LINEAR, [GL_REPEAT, GL_REPEAT]);
        assert!(FixedUnit::new(&tex, 0).is_some_and(|u| u.lod_free()));
        assert!(FixedUnit::new(&tex, 3).is_some());
        let mut mixed = tex.clone();
        mixed.params.mag_filter = GL_NEAREST;
        assert!(FixedUnit::new(&mixed, 0).is_some_and(|u| !u.lod_free()));
        let mut mipmapped = pyramid(1, (8, 8), BaseFormat::Rgba, 1, false);
        mipmapped.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!(FixedUnit::new(&mipmapped, 0).is_some_and(|u| !u.lod_free()));
        let mut deep = tex.clone();
        deep.faces[0][0].as_mut().expect("level 0").internal_format = GL_RGBA16;
        assert!(FixedUnit::new(&deep, 0).is_none());
        let mut deep_level = mipmapped.clone();
        deep_level.faces[0][2].as_mut().expect("level 2").internal_format = GL_RGBA16;
        assert!(FixedUnit::new(&deep_level, 0).is_none());
        let mut border = tex.clone();
        border.params.wrap[0] = GL_CLAMP_TO_BORDER;
        assert!(FixedUnit::new(&border, 0).is_none());
    }
}
