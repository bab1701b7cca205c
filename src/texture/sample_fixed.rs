//! Texturing in 8-bit fixed point, the faster and less exact choice that
//! `GL_PERSPECTIVE_CORRECTION_HINT` `GL_FASTEST` allows (§5.6): one level
//! filtered (§3.8.8) and combined by REPLACE or MODULATE (§3.8.13, table
//! 3.22) in integers, straight into the 8-bit colours of
//! [`crate::fragment::rgba8`].
//!
//! Contract:
//!
//! * **Takes** ([`FixedUnit::new`]) a texture that [`Sampler2D`] accepts,
//!   with no mipmaps and the same filter (LINEAR or NEAREST) for
//!   minification and magnification, so that the level of detail cannot
//!   matter; base format RGBA or RGB, stored with at most 8 bits a
//!   component (so that the 8-bit words of [`super::PackedTexels`] hold
//!   the stored values exactly); environment mode REPLACE or MODULATE.
//!   Per span ([`FixedUnit::shade_span`]): the unit's interpolated `s, t,
//!   q` and the primary colour (in units of 1/255) from the [`Span`], whose
//!   compact slots it reads from fragment 0.
//! * **Hands on** the textured colour as four lanes of 8-bit values, R, G,
//!   B, A, in the layout [`crate::fragment::rgba8::Work::colour_mut`]
//!   holds, for [`crate::fragment::rgba8::process_converted`]: no `f64`
//!   colour is written back and converted again.
//! * **Arithmetic.** Each coordinate is divided by q, wrapped (REPEAT: its
//!   fraction; CLAMP_TO_EDGE: clamped to [0, 1]; MIRRORED_REPEAT: mirrored
//!   into [0, 1]) and scaled to texels in 16.16 fixed point, rounded down:
//!   within 2^−16 texel of the exact `u = N·s`. LINEAR's taps are
//!   `⌊u − ½⌋` and the next, their indices wrapped or clamped as the
//!   generic sampler's are, and its two fractions are rounded to multiples
//!   of 2^−[`WEIGHT_BITS`]: each within 2^−11 + 2^−16 of the exact one.
//!   The texels are weighted and summed in integers and the sum rounded
//!   once to 8 bits. A bilinear value moves by at most 255 per texel of
//!   either fraction, so the sum is within 255 · 2 · (2^−11 + 2^−16) <
//!   0.26 steps of the exact filter, and after the rounding every channel
//!   is within one step of the exact filter's rounded value. NEAREST reads
//!   the texel of `⌊u⌋`, which differs from the exact one only where u lies
//!   within 2^−16 texel below a texel edge. The fragment's colour is
//!   converted to 8 bits as the fragment operations convert it, and
//!   MODULATE is then the exact `round(c · t / 255)` of the two 8-bit
//!   values, which is within one step of the spec's real-number product of
//!   the unrounded values. (The generic path stays the truth for every
//!   other hint; the tests below hold this path to the one-step bound
//!   against it.)
//! * Never panics (texel indices are clamped into the image, and every
//!   coordinate, NaN and ±∞ included, is brought into range before it is
//!   converted) and allocates nothing once the packed texels exist.

use super::image::InternalFormat;
use super::object::{TextureObject, MAX_TEXTURE_SIZE};
use super::sample_fast::{self, Sampler2D, CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT};
use super::BaseFormat;
use crate::ffi::*;
use crate::fragment::rgba8::{round255, to_u8};
use crate::fragment::{Span, SPAN_MAX};
use crate::vertex::slot;

/// Fraction bits of LINEAR's weights.
pub const WEIGHT_BITS: u32 = 10;
const ONE: i32 = 1 << WEIGHT_BITS;
/// Fraction bits of a coordinate in texels.
const COORD_BITS: u32 = 16;

/// Which combination: MODULATE (an RGB texture's words carry alpha 255,
/// so the fragment's alpha comes through unchanged), REPLACE of an RGBA
/// texture, REPLACE of an RGB one (the fragment keeps its alpha).
const MODULATE: u8 = 0;
const REPLACE: u8 = 1;
const REPLACE_RGB: u8 = 2;

/// Per-span working memory, each pass writing what the next reads: the
/// coordinates in 16.16 texels, the texel indices and LINEAR's weights,
/// the texels they index, one channel of the filtered texels.
pub struct Taps {
    coord: [[i32; SPAN_MAX]; 2],
    index: [[u32; SPAN_MAX]; 4],
    weight: [[i32; SPAN_MAX]; 2],
    texel: [[u32; SPAN_MAX]; 4],
    filtered: [i32; SPAN_MAX],
}

impl Taps {
    pub fn new() -> Taps {
        Taps { coord: [[0; SPAN_MAX]; 2], index: [[0; SPAN_MAX]; 4], weight: [[0; SPAN_MAX]; 2], texel: [[0; SPAN_MAX]; 4], filtered: [0; SPAN_MAX] }
    }
}

impl Default for Taps {
    fn default() -> Self {
        Taps::new()
    }
}

type ShadeFn = fn(&FixedUnit<'_>, &Span, &mut Taps, &mut [[u32; SPAN_MAX]; 4]);

/// A texture unit prepared for fixed-point texturing over a draw.
#[derive(Clone, Debug)]
pub struct FixedUnit<'a> {
    texels: &'a [u32],
    width: i32,
    height: i32,
    /// The unit's first coordinate slot (s; then t, r, q).
    slot: usize,
    shade: ShadeFn,
}

impl<'a> FixedUnit<'a> {
    /// Unit `unit`'s texture `tex` under environment mode `mode`, or `None`
    /// where the module contract does not accept it.
    pub fn new(tex: &'a TextureObject, mode: GLenum, unit: usize) -> Option<FixedUnit<'a>> {
        Sampler2D::new(tex)?;
        let p = &tex.params;
        if tex.uses_mipmaps() || p.min_filter != p.mag_filter {
            return None;
        }
        let img = tex.image(0, p.base_level as usize)?;
        let format = InternalFormat::parse(img.internal_format)?;
        if format.bits.iter().any(|&b| b > 8) || img.width > MAX_TEXTURE_SIZE || img.height > MAX_TEXTURE_SIZE {
            return None;
        }
        let combine = match (mode, img.base) {
            (GL_MODULATE, BaseFormat::Rgba | BaseFormat::Rgb) => MODULATE,
            (GL_REPLACE, BaseFormat::Rgba) => REPLACE,
            (GL_REPLACE, BaseFormat::Rgb) => REPLACE_RGB,
            _ => return None,
        };
        let slot = slot::TEX + 4 * unit;
        if slot + 3 >= slot::COUNT {
            return None;
        }
        let n = img.width as usize * img.height as usize;
        let texels = img.packed()?.get(..n)?;
        let wrap = [sample_fast::wrap_kind(p.wrap[0])?, sample_fast::wrap_kind(p.wrap[1])?];
        Some(FixedUnit { texels, width: img.width, height: img.height, slot, shade: shade_fn(wrap, p.min_filter == GL_LINEAR, combine) })
    }

    /// The unit's first coordinate slot (its q is three after it).
    pub fn slot(&self) -> usize {
        self.slot
    }

    /// Textures the fragments of `span` into `out`: lanes `..span.len` of
    /// each channel get the textured colour (lanes past it, up to a
    /// multiple of 16, are overwritten with values that mean nothing).
    pub fn shade_span(&self, span: &Span, taps: &mut Taps, out: &mut [[u32; SPAN_MAX]; 4]) {
        (self.shade)(self, span, taps, out);
    }
}

/// The span function for wrap modes `wrap`, the filter and the combination.
fn shade_fn(wrap: [u8; 2], linear: bool, combine: u8) -> ShadeFn {
    fn pick<const WS: u8, const WT: u8>(linear: bool, combine: u8) -> ShadeFn {
        match (linear, combine) {
            (true, MODULATE) => shade::<WS, WT, true, MODULATE>,
            (true, REPLACE) => shade::<WS, WT, true, REPLACE>,
            (true, _) => shade::<WS, WT, true, REPLACE_RGB>,
            (false, MODULATE) => shade::<WS, WT, false, MODULATE>,
            (false, REPLACE) => shade::<WS, WT, false, REPLACE>,
            (false, _) => shade::<WS, WT, false, REPLACE_RGB>,
        }
    }
    fn with_s<const WS: u8>(wt: u8, linear: bool, combine: u8) -> ShadeFn {
        match wt {
            REPEAT => pick::<WS, REPEAT>(linear, combine),
            CLAMP_TO_EDGE => pick::<WS, CLAMP_TO_EDGE>(linear, combine),
            _ => pick::<WS, MIRRORED_REPEAT>(linear, combine),
        }
    }
    match wrap[0] {
        REPEAT => with_s::<REPEAT>(wrap[1], linear, combine),
        CLAMP_TO_EDGE => with_s::<CLAMP_TO_EDGE>(wrap[1], linear, combine),
        _ => with_s::<MIRRORED_REPEAT>(wrap[1], linear, combine),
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

/// The fraction bits below a 16.16 coordinate's integer part as a weight
/// in [0, 2^WEIGHT_BITS], rounded to nearest.
#[inline(always)]
fn weight(u: i32) -> i32 {
    let f = u & ((1 << COORD_BITS) - 1);
    (f + (1 << (COORD_BITS - WEIGHT_BITS - 1))) >> (COORD_BITS - WEIGHT_BITS)
}

/// Channel `c` (0 = R … 3 = A) of a packed texel.
#[inline(always)]
fn channel(t: u32, c: usize) -> i32 {
    ((t >> (8 * c)) & 0xFF) as i32
}

/// The filtered channel from the four taps' values (`t00, t10, t01, t11`)
/// and the weights: `Σ wᵢ·tᵢ` with weights in units of 2^−WEIGHT_BITS per
/// axis, rounded to 8 bits. Written as two interpolations across and one
/// between them, three products instead of six, with the same integer
/// result (at most 255 · 2^20 + 2^19 before the shift).
#[inline(always)]
fn bilinear(t: [i32; 4], wa: i32, wb: i32) -> i32 {
    let top = t[0] * ONE + (t[1] - t[0]) * wa;
    let bottom = t[2] * ONE + (t[3] - t[2]) * wa;
    (top * ONE + (bottom - top) * wb + (1 << (2 * WEIGHT_BITS - 1))) >> (2 * WEIGHT_BITS)
}

/// `out[k] = texels[min(index[k], last)]` for every lane: one load each.
/// `WIDE` (an AVX2 or AVX-512 copy of a multiversioned loop, see
/// [`crate::cpu::multiversioned`]) gathers eight lanes at a time, which
/// the compiler does not choose by itself.
#[inline(always)]
fn fetch<const WIDE: bool>(texels: &[u32], index: &[u32], out: &mut [u32]) {
    let Some(last) = texels.len().checked_sub(1) else { return };
    let n = index.len().min(out.len());
    #[cfg(target_arch = "x86_64")]
    if WIDE && n % 8 == 0 && last < i32::MAX as usize {
        // SAFETY: WIDE copies run only where `cpu::simd` found AVX2; the
        // lanes are whole groups of eight, and every index is clamped to
        // `last`, below `i32::MAX`.
        unsafe { gather_avx2(texels, &index[..n], &mut out[..n], last as u32) };
        return;
    }
    for (o, &i) in out[..n].iter_mut().zip(&index[..n]) {
        let i = (i as usize).min(last);
        // SAFETY: i ≤ last < texels.len().
        *o = unsafe { *texels.get_unchecked(i) };
    }
}

/// [`fetch`] with AVX2 gathers; `index` and `out` hold whole groups of
/// eight lanes, and `last < texels.len()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn gather_avx2(texels: &[u32], index: &[u32], out: &mut [u32], last: u32) {
    use std::arch::x86_64::*;
    let last = _mm256_set1_epi32(last as i32);
    for (o, i) in out.chunks_exact_mut(8).zip(index.chunks_exact(8)) {
        // SAFETY (all three): `i` and `o` are eight u32s; every gathered
        // index is at most `last`, inside `texels`.
        unsafe {
            let v = _mm256_min_epu32(_mm256_loadu_si256(i.as_ptr().cast()), last);
            let g = _mm256_i32gather_epi32::<4>(texels.as_ptr().cast(), v);
            _mm256_storeu_si256(o.as_mut_ptr().cast(), g);
        }
    }
}

crate::cpu::multiversioned! {
    avx512 if span.len >= crate::cpu::WIDE_SPAN;
    /// [`FixedUnit::shade_span`] for wrap modes `WS`, `WT`, LINEAR or
    /// NEAREST, and combination `MODE`, in passes over the span that each
    /// run across its fragments.
    fn shade<const WS: u8, const WT: u8, const LINEAR: bool, const MODE: u8>(u: &FixedUnit<'_>, span: &Span, taps: &mut Taps, out: &mut [[u32; SPAN_MAX]; 4]) {
        // Every pass runs to a multiple of 16 lanes, without a remainder
        // loop: lanes past the span's end hold earlier values, which every
        // step brings into range like any other.
        let n = span.len.next_multiple_of(16).min(SPAN_MAX);
        if u.texels.is_empty() {
            return;
        }
        let (w, h) = (u.width, u.height);
        let base = u.slot;
        if base + 3 >= slot::COUNT {
            return;
        }

        // The coordinates divided by q (undivided where q is 0, or where q
        // is the constant 1), wrapped and scaled to 16.16 texels.
        let [cs, ct] = &mut taps.coord;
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

        // Texel indices (row-major) and, for LINEAR, the two weights.
        let Taps { coord, index, weight: weights, texel, filtered } = taps;
        let half = 1 << (COORD_BITS - 1);
        for k in 0..n {
            let (x, y) = (coord[0][k], coord[1][k]);
            if LINEAR {
                let (x, y) = (x - half, y - half);
                let (i0, j0) = (x >> COORD_BITS, y >> COORD_BITS);
                let (i1, j1) = (wrap_index::<WS>(i0 + 1, w), wrap_index::<WT>(j0 + 1, h));
                let (i0, j0) = (wrap_index::<WS>(i0, w), wrap_index::<WT>(j0, h));
                let (r0, r1) = (j0 * w, j1 * w);
                index[0][k] = (r0 + i0) as u32;
                index[1][k] = (r0 + i1) as u32;
                index[2][k] = (r1 + i0) as u32;
                index[3][k] = (r1 + i1) as u32;
                weights[0][k] = weight(x);
                weights[1][k] = weight(y);
            } else {
                let (i, j) = (wrap_index::<WS>(x >> COORD_BITS, w), wrap_index::<WT>(y >> COORD_BITS, h));
                index[0][k] = (j * w + i) as u32;
            }
        }

        // The texels, one load each, clamped into the image.
        let taps_used = if LINEAR { 4 } else { 1 };
        for tap in 0..taps_used {
            fetch::<WIDE>(u.texels, &index[tap][..n], &mut texel[tap][..n]);
        }

        // Channel by channel: the filter in integers, and the combination
        // with the fragment's 8-bit colour.
        for c in 0..4 {
            let (t0, t1, t2, t3) = (&texel[0][..n], &texel[1][..n], &texel[2][..n], &texel[3][..n]);
            let (wa, wb) = (&weights[0][..n], &weights[1][..n]);
            let f = &mut filtered[..n];
            if MODE == REPLACE_RGB && c == 3 {
                // The fragment keeps its alpha.
                f.fill(255);
            } else if LINEAR {
                for k in 0..f.len().min(t0.len()).min(t1.len()).min(t2.len()).min(t3.len()).min(wa.len()).min(wb.len()) {
                    let t = [t0[k], t1[k], t2[k], t3[k]].map(|x| channel(x, c));
                    f[k] = bilinear(t, wa[k], wb[k]);
                }
            } else {
                for (o, &t) in f.iter_mut().zip(t0) {
                    *o = channel(t, c);
                }
            }
            let o = &mut out[c][..n];
            let colour = &span.attrs[slot::COLOR + c][..n];
            let reads_colour = MODE == MODULATE || (MODE == REPLACE_RGB && c == 3);
            if !reads_colour {
                for (o, &v) in o.iter_mut().zip(&*f) {
                    *o = v as u32;
                }
            } else if span.is_constant(slot::COLOR + c) {
                let k = to_u8(colour[0]) as i32;
                for (o, &v) in o.iter_mut().zip(&*f) {
                    *o = round255(k * v) as u32;
                }
            } else {
                for ((o, &v), &k) in o.iter_mut().zip(&*f).zip(colour) {
                    *o = round255(to_u8(k) as i32 * v) as u32;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::sample::sample;
    use crate::texture::test_support::pyramid;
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

    /// The exact path's 8-bit result for one fragment: the generic
    /// sampler's texel, and REPLACE or MODULATE in real numbers, rounded.
    fn exact(tex: &TextureObject, st: [f64; 2], colour: [u8; 4], mode: GLenum) -> [i32; 4] {
        let t = sample(tex, [st[0], st[1], 0.0], 0.0);
        std::array::from_fn(|c| {
            let tc = t[c] as f64 * 255.0;
            let v = if mode == GL_MODULATE { tc * colour[c] as f64 / 255.0 } else { tc };
            (v + 0.5).floor() as i32
        })
    }

    /// A span of `coords.len()` fragments on unit 0 with these coordinates
    /// (q per fragment, or the constant `q` if given) and colours.
    fn span_of(coords: &[(f64, f64, f64)], q: Option<f64>, colours: &[[u8; 4]]) -> Span {
        let mut span = Span::new();
        span.begin(0, 0, coords.len());
        let base = slot::TEX;
        for (k, &(s, t, qk)) in coords.iter().enumerate() {
            let q = q.unwrap_or(qk);
            span.attrs[base][k] = s * q;
            span.attrs[base + 1][k] = t * q;
            span.attrs[base + 3][k] = q;
            for c in 0..4 {
                span.attrs[slot::COLOR + c][k] = colours[k][c] as f64;
            }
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
        fn fixed_point_texturing_is_within_one_step_of_the_exact_result(
            w in 1i32..40, h in 1i32..40, seed in any::<u64>(), linear in any::<bool>(),
            ws in 0usize..3, wt in 0usize..3, modulate in any::<bool>(), constant_q in any::<bool>(),
            coords in proptest::collection::vec((-3.0f64..3.0, -3.0f64..3.0, 0.25f64..4.0), 1..=SPAN_MAX),
            colours in proptest::collection::vec(any::<[u8; 4]>(), SPAN_MAX),
        ) {
            let filter = if linear { GL_LINEAR } else { GL_NEAREST };
            let tex = texture(w, h, seed, filter, [WRAPS[ws], WRAPS[wt]]);
            let mode = if modulate { GL_MODULATE } else { GL_REPLACE };
            let unit = FixedUnit::new(&tex, mode, 0).expect("an accepted texture");
            let span = span_of(&coords, constant_q.then_some(1.0), &colours);
            let mut out = [[0u32; SPAN_MAX]; 4];
            unit.shade_span(&span, &mut Taps::new(), &mut out);
            for k in 0..coords.len() {
                let st = divided(&span, k);
                let want = exact(&tex, st, colours[k], mode);
                for c in 0..4 {
                    let got = out[c][k] as i32;
                    let d = (got - want[c]).abs();
                    // NEAREST may take the neighbouring texel where u lies
                    // within 2^-16 texel below an edge; elsewhere it is exact.
                    let near_edge = [st[0] * w as f64, st[1] * h as f64].iter().any(|u| (u - u.round()).abs() < 1e-4);
                    let bound = if linear { 1 } else if near_edge { 255 } else { 0 };
                    prop_assert!(d <= bound, "fragment {} channel {}: {} against {} (st {:?})", k, c, got, want[c], st);
                }
            }
        }
    }

    #[test]
    fn fixed_point_linear_filtering_is_off_somewhere_but_never_by_more_than_one_step() {
        // A texture of extreme neighbours, sampled between texel centres:
        // the bound is met, and the quantised weights do differ from the
        // exact ones somewhere (so the test above measures something).
        let mut tex = texture(2, 2, 0, GL_LINEAR, [GL_REPEAT, GL_REPEAT]);
        let img = tex.faces[0][0].as_mut().expect("level 0");
        *img.texels_mut() = vec![[0.0; 4], [1.0; 4], [1.0; 4], [0.0; 4]];
        let unit = FixedUnit::new(&tex, GL_REPLACE, 0).expect("accepted");
        let coords: Vec<(f64, f64, f64)> = (0..SPAN_MAX).map(|k| (0.25 + k as f64 * 0.0013, 0.3 + k as f64 * 0.0007, 1.0)).collect();
        let span = span_of(&coords, Some(1.0), &[[0; 4]; SPAN_MAX]);
        let mut out = [[0u32; SPAN_MAX]; 4];
        unit.shade_span(&span, &mut Taps::new(), &mut out);
        let mut off = 0;
        for (k, &(s, t, _)) in coords.iter().enumerate() {
            let want = exact(&tex, [s, t], [0; 4], GL_REPLACE);
            let d = (out[0][k] as i32 - want[0]).abs();
            assert!(d <= 1, "fragment {k}: {} against {}", out[0][k], want[0]);
            off += d;
        }
        assert!(off > 0, "no fragment differs: the weights are not quantised");
    }

    #[test]
    fn fixed_point_coordinates_of_nan_infinity_and_1e30_stay_in_the_image() {
        let tex = texture(5, 3, 9, GL_LINEAR, [GL_REPEAT, GL_CLAMP_TO_EDGE]);
        let unit = FixedUnit::new(&tex, GL_MODULATE, 0).expect("accepted");
        let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e30, -1e30, 1e7 + 0.3, -0.0];
        let coords: Vec<(f64, f64, f64)> = bad.iter().flat_map(|&s| bad.iter().map(move |&t| (s, t, 1.0))).take(SPAN_MAX).collect();
        let mut span = span_of(&coords, None, &[[200; 4]; SPAN_MAX]);
        // q of 0, NaN and ∞ as well.
        span.attrs[slot::TEX + 3][0] = 0.0;
        span.attrs[slot::TEX + 3][1] = f64::NAN;
        span.attrs[slot::TEX + 3][2] = f64::INFINITY;
        let mut out = [[0u32; SPAN_MAX]; 4];
        unit.shade_span(&span, &mut Taps::new(), &mut out);
        assert!(out.iter().all(|c| c[..coords.len()].iter().all(|&v| v <= 255)));
    }

    #[test]
    fn only_one_level_8_bit_rgba_or_rgb_under_replace_or_modulate_is_accepted() {
        let tex = texture(8, 8, 1, GL_LINEAR, [GL_REPEAT, GL_REPEAT]);
        assert!(FixedUnit::new(&tex, GL_MODULATE, 0).is_some());
        assert!(FixedUnit::new(&tex, GL_REPLACE, 3).is_some());
        assert!(FixedUnit::new(&tex, GL_DECAL, 0).is_none());
        assert!(FixedUnit::new(&tex, GL_COMBINE, 0).is_none());
        let mut mixed = tex.clone();
        mixed.params.mag_filter = GL_NEAREST;
        assert!(FixedUnit::new(&mixed, GL_MODULATE, 0).is_none());
        let mut mipmapped = pyramid(1, (8, 8), BaseFormat::Rgba, 1, false);
        mipmapped.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!(FixedUnit::new(&mipmapped, GL_MODULATE, 0).is_none());
        let mut deep = tex.clone();
        deep.faces[0][0].as_mut().expect("level 0").internal_format = GL_RGBA16;
        assert!(FixedUnit::new(&deep, GL_MODULATE, 0).is_none());
        let mut border = tex.clone();
        border.params.wrap[0] = GL_CLAMP_TO_BORDER;
        assert!(FixedUnit::new(&border, GL_MODULATE, 0).is_none());
    }

    #[test]
    fn packed_texels_follow_a_change_of_the_texels() {
        let mut tex = texture(2, 1, 3, GL_NEAREST, [GL_REPEAT, GL_REPEAT]);
        let img = tex.faces[0][0].as_mut().expect("level 0");
        *img.texels_mut() = vec![[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.5]];
        assert_eq!(img.packed(), Some(&[0xFF00_00FF, 0x80FF_0000][..]));
        img.texels_mut()[0] = [0.0, 1.0, 0.0, 0.0];
        assert_eq!(img.packed(), Some(&[0x0000_FF00, 0x80FF_0000][..]));
        img.base = BaseFormat::Rgb;
        img.texels_mut();
        assert_eq!(img.packed(), Some(&[0xFF00_FF00, 0xFFFF_0000][..]));
    }
}
