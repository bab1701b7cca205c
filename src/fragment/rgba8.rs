//! The specialised span path for 8-bit, four-channel colour buffers (RGBA,
//! BGRA, ARGB), the common OSMesa case: alpha test (any function), depth
//! test (any function) and blending with factors that are multiples of
//! 1/255 (everything but the `CONSTANT_*` factors), with integer
//! arithmetic, and no stencil, logic op, colour mask, colour sum or fog.
//! The alpha test compares the converted alpha `k/255` with the reference
//! in `f64` as the generic path does, before the depth test, so a
//! fragment it discards leaves the depth buffer alone (§4.1.4–4.1.6).
//!
//! It must produce the same bytes as [`super::generic`] for every state it
//! accepts (tested over random states below). A packed span (a small
//! triangle's rows, [`process_packed`]) must produce the bytes of its
//! runs sent as spans one by one (tested likewise). The integer blend is
//! exact: with s, d, f the 8-bit values, the spec's real-number result
//! `(s·fs + d·fd) / 255²` rounds to `(s·fs + d·fd + 127) / 255` (no ties:
//! 255 is odd), clamped to [0, 255].

use super::{depth, runs, FragmentState, Segment, Span, SPAN_MAX};
use crate::vertex::slot;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::framebuffer::{ChannelType, Framebuffer};
use crate::state::per_fragment::BlendState;

/// What the path needs to know, decided once at validation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgba8Path {
    pub depth: bool,
    pub blend: bool,
}

/// Whether the fast path can run a state, and how.
pub fn select(fs: &FragmentState) -> Option<Rgba8Path> {
    let four_channel_u8 = fs.channel_type == Some(ChannelType::U8) && fs.color_channels == 4;
    let integer_blend = fs.blend.as_ref().is_none_or(|b| {
        [b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha].iter().all(|&f| !is_constant_factor(f))
    });
    let accepted = four_channel_u8
        && fs.has_color_buffer
        && fs.stencil.is_none()
        && fs.logic_op.is_none()
        && fs.color_mask == [true; 4]
        && fs.fog.is_none()
        && !fs.color_sum
        && integer_blend;
    accepted.then_some(Rgba8Path { depth: fs.depth.is_some(), blend: fs.blend.is_some() })
}

fn is_constant_factor(f: GLenum) -> bool {
    matches!(f, GL_CONSTANT_COLOR | GL_ONE_MINUS_CONSTANT_COLOR | GL_CONSTANT_ALPHA | GL_ONE_MINUS_CONSTANT_ALPHA)
}

/// `round(num / 255)` of a sum of 8-bit products, clamped to [0, 255]:
/// `⌊(num + 127) / 255⌋` of the clamped sum (no sum of products lies
/// halfway), computed as `(t + (t >> 8)) >> 8` with `t = num + 128`, which
/// equals it on [0, 255²] (checked exhaustively below) and has no branch
/// or division, so span loops vectorise.
#[inline]
pub(crate) fn round255(num: i32) -> u8 {
    let t = num.clamp(0, 255 * 255) as u32 + 128;
    ((t + (t >> 8)) >> 8) as u8
}

/// A colour channel (in units of 1/255) to 8 bits exactly as the generic
/// path converts it. The sum lies in [0.5, 255.5] (a NaN is taken as 0 by
/// `max`), so the truncation through `i32` is the `u32` one without its
/// saturation checks. (In `f32` the sum would round up to the next integer
/// just below a half, 0.49999997 + 0.5 giving 1, so it is `f64`.)
#[inline]
pub(crate) fn to_u8(c: f64) -> u32 {
    // `max`/`min` written as comparisons: a NaN fails `c > 0` and becomes
    // 0, as with `f64::max`, and the loops over a span vectorise.
    let c = if c > 0.0 { c } else { 0.0 };
    let c = if c < 255.0 { c } else { 255.0 };
    // SAFETY: c + 0.5 lies in [0.5, 255.5], within i32; without the
    // saturating conversion's NaN check the loops vectorise.
    unsafe { (c + 0.5).to_int_unchecked::<i32>() as u32 }
}

/// Working memory of the 8-bit path, kept by the fragment pipeline so that
/// no span clears it: a span writes the lanes `..len` of what it reads.
pub struct Work {
    src: [[u32; SPAN_MAX]; 4],
    dst: [[u32; SPAN_MAX]; 4],
    blended: [[u32; SPAN_MAX]; 4],
    factors: [[u32; SPAN_MAX]; 2],
    /// Which fragments survive the tests; also where the textured path's
    /// early depth test leaves its flags ([`process_span`]'s `tested`).
    pub(super) live: [bool; SPAN_MAX],
    /// The stored depths of a packed span's pixels.
    stored: [u32; SPAN_MAX],
    /// A packed span's colours as the buffer's words (and, blending, the
    /// stored words first).
    words: [u32; SPAN_MAX],
}

impl Work {
    /// The colour lanes, R, G, B, A, each value in [0, 255], that
    /// [`process_span`] reads with `CONVERTED`.
    pub fn colour_mut(&mut self) -> &mut [[u32; SPAN_MAX]; 4] {
        &mut self.src
    }

    pub fn new() -> Box<Work> {
        Box::new(Work {
            src: [[0; SPAN_MAX]; 4],
            dst: [[0; SPAN_MAX]; 4],
            blended: [[0; SPAN_MAX]; 4],
            factors: [[0; SPAN_MAX]; 2],
            live: [true; SPAN_MAX],
            stored: [0; SPAN_MAX],
            words: [0; SPAN_MAX],
        })
    }
}

crate::cpu::multiversioned! {
    avx512 if span.len >= crate::cpu::WIDE_SPAN;
    /// Returns how many fragments passed the alpha and depth tests (all
    /// without them). `CONVERTED`: the colours are already 8-bit, in
    /// `work.src` ([`Work::colour_mut`]; the fixed-point texturing of
    /// [`crate::texture::sample_fixed`] writes them there), and the span's
    /// colour slots are not read; otherwise they are converted from the
    /// span here. `tested`: with `DEPTH`, the depth test has been run (its
    /// writes done, before texturing: [`super::early_depth::is_last`]),
    /// with this many passing, and `work.live` holds its flags; the tests
    /// are not run again.
    pub fn process_span<const DEPTH: bool, const BLEND: bool, const CONVERTED: bool>(fb: &mut Framebuffer, fs: &FragmentState, span: &Span, work: &mut Work, tested: Option<u32>) -> u32 {
        let Some(cb) = fb.color.as_mut() else { return 0 };
        let len = span.len.min(SPAN_MAX);
        let x0 = span.x as usize;
        let y = span.y;
        let Work { src, dst, blended, factors, live, .. } = work;
        let shift = cb.layout.rgba.map(|k| 8 * k as u32);

        // One colour, no test and no blend: every pixel of the span gets
        // the same word, stored as a fill.
        if !CONVERTED && !DEPTH && !BLEND && fs.alpha_test.is_none() && span.is_constant4(slot::COLOR) {
            store_run(fb, span.color(0), span.x, y, len);
            return len as u32;
        }

        // One colour and no blend: only fragment 0's colour is converted
        // and read (below).
        let uniform = !CONVERTED && !BLEND && span.is_constant4(slot::COLOR);
        // Colour conversion, channel by channel (element-wise loops), or once
        // for a constant channel.
        if !CONVERTED {
            convert_colours(span, len, uniform, src);
        }

        // One colour, depth test and nothing else: the test and the store
        // in one pass.
        if DEPTH && uniform && fs.alpha_test.is_none() && tested.is_none() {
            if let (Some(dt), Some(db)) = (&fs.depth, fb.depth.as_mut()) {
                let word = pack(&shift, [src[0][0], src[1][0], src[2][0], src[3][0]]);
                let conv = db.to_fixed_fn();
                let drow = &mut db.row_mut(y)[x0..x0 + len];
                let row = &mut cb.row_mut(y)[4 * x0..4 * (x0 + len)];
                return depth::test_span_and_fill(dt, &conv, &span.z[..len], drow, row, word);
            }
        }

        // Alpha test, then depth: which fragments survive (the flags as
        // they are where both were run before texturing).
        let mut passed = if DEPTH { tested } else { None };
        // Both tests over varying alphas: in one pass
        // ([`depth::test_span_after_alpha`]).
        if let (true, None, Some(levels), false) = (DEPTH, passed, fs.alpha_levels, uniform) {
            if let (Some(dt), Some(db)) = (&fs.depth, fb.depth.as_mut()) {
                let conv = db.to_fixed_fn();
                let drow = &mut db.row_mut(y)[x0..x0 + len];
                passed = Some(depth::test_span_after_alpha(dt, &conv, &span.z[..len], drow, &src[3][..len], levels, &mut live[..len]));
            }
        }
        if passed.is_none() {
            live[..len].fill(true);
            if let Some(levels) = fs.alpha_levels {
                if uniform {
                    live[..len].fill(levels.passes(src[3][0]));
                } else {
                    for (l, &a) in live[..len].iter_mut().zip(&src[3][..len]) {
                        *l = levels.passes(a);
                    }
                }
            }
            // How many passed: the depth test counts them (the last test);
            // else counted from the flags.
            if DEPTH {
                if let (Some(dt), Some(db)) = (&fs.depth, fb.depth.as_mut()) {
                    let conv = db.to_fixed_fn();
                    let drow = &mut db.row_mut(y)[x0..x0 + len];
                    passed = Some(depth::test_span(dt, &conv, &span.z[..len], drow, &mut live[..len]));
                }
            }
        }
        let passed = passed.unwrap_or_else(|| live[..len].iter().filter(|&&l| l).count() as u32);

        // One colour and no blend: the same word at every live pixel,
        // selected against the stored one (no branch per fragment).
        if uniform {
            let word = pack(&shift, [src[0][0], src[1][0], src[2][0], src[3][0]]);
            let row = &mut cb.row_mut(y)[4 * x0..4 * (x0 + len)];
            for (px, &l) in row.chunks_exact_mut(4).zip(&live[..len]) {
                let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
                px.copy_from_slice(&(if l { word } else { old }).to_le_bytes());
            }
            return passed;
        }

        // Blend channel by channel over the whole span (element-wise loops),
        // then store one 32-bit word per live pixel, channels at their layout's
        // byte positions.
        let row = &mut cb.row_mut(y)[4 * x0..4 * (x0 + len)];
        let out: &[[u32; SPAN_MAX]; 4] = match (&fs.blend, BLEND) {
            (Some(b), true) => {
                // Each stored word split into its channels in one
                // element-wise loop. (Gathered into words first, the copy
                // was compiled as a call to memcpy: 10 % of the textured
                // fill's samples under GL_FASTEST.)
                let [d0, d1, d2, d3] = dst;
                let channels = d0[..len].iter_mut().zip(&mut d1[..len]).zip(&mut d2[..len]).zip(&mut d3[..len]);
                for ((((r, g), b), a), px) in channels.zip(row.chunks_exact(4)) {
                    let w = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
                    (*r, *g, *b, *a) = ((w >> shift[0]) & 0xFF, (w >> shift[1]) & 0xFF, (w >> shift[2]) & 0xFF, (w >> shift[3]) & 0xFF);
                }
                let constant = Constancy { color: !CONVERTED && span.is_constant4(slot::COLOR), alpha: !CONVERTED && span.is_constant(slot::COLOR + 3) };
                blend_span(b, src, constant, dst, len, factors, blended);
                blended
            }
            _ => src,
        };
        let word = |i: usize| pack(&shift, [out[0][i], out[1][i], out[2][i], out[3][i]]);
        // Without a test every fragment lives: the store loop then has no
        // branch (and vectorises).
        if !DEPTH && fs.alpha_test.is_none() {
            for (i, px) in row.chunks_exact_mut(4).enumerate() {
                px.copy_from_slice(&word(i).to_le_bytes());
            }
            return len as u32;
        }
        for (i, px) in row.chunks_exact_mut(4).enumerate() {
            if live[i] {
                px.copy_from_slice(&word(i).to_le_bytes());
            }
        }
        passed
    }
}

/// The span's colours converted to 8 bits, channel by channel
/// (element-wise loops), or once for a constant channel: fragment 0's
/// alone where `uniform` (one colour, of which only that is read).
///
/// A varying channel is converted up to whole vector steps past `len`
/// ([`crate::fragment::padded`]: lanes that exist, and whose words no one
/// reads; [`to_u8`] takes any value), where a loop over `len` ended in
/// scalar iterations, most of the conversion's time on short spans.
#[inline(always)]
fn convert_colours(span: &Span, len: usize, uniform: bool, src: &mut [[u32; SPAN_MAX]; 4]) {
    let whole = crate::fragment::padded(len);
    for (c, out) in src.iter_mut().enumerate() {
        let input = &span.attrs[slot::COLOR + c];
        if uniform {
            out[0] = to_u8(input[0]);
        } else if span.is_constant(slot::COLOR + c) {
            out[..len].fill(to_u8(input[0]));
        } else {
            for (o, &v) in out[..whole].iter_mut().zip(&input[..whole]) {
                *o = to_u8(v);
            }
        }
    }
}

/// The runs of `segments` within a span of `len` fragments, as (first
/// fragment, first pixel, row, length): each run takes the fragments
/// after the one before it, and none reaches past `len`.
#[inline(always)]
fn runs(segments: &[Segment], len: usize) -> impl Iterator<Item = (usize, usize, i32, usize)> + '_ {
    segments.iter().scan(0usize, move |off, s| {
        let first = *off;
        let n = (s.len as usize).min(len - first);
        *off += n;
        Some((first, s.x as usize, s.y, n))
    })
}

crate::cpu::multiversioned! {
    /// [`process_span`] for a packed span, the fragments of each of
    /// `segments` at consecutive pixels of its row
    /// ([`crate::fragment::FragmentSink::flush_packed`]; a small
    /// primitive's rows, no pixel twice): every loop that computes runs
    /// once over the whole span, element-wise as there, and only the
    /// buffers' loads and stores go run by run ([`runs`]), so the bytes
    /// are those of the runs sent one by one. Returns how many fragments
    /// passed the alpha and depth tests.
    ///
    /// The AVX-512 copy runs at any length where the CPU has it (not only
    /// from [`crate::cpu::WIDE_SPAN`] fragments, as `process_span`): its
    /// masked run loads and stores pay for the wider loops' set-up. One
    /// thread, fastest of 60 alternating frames: the mesh of 50,000
    /// triangles 17.5 → 16.4 ms, the 100,000 triangles 71.7 → 67.1 ms.
    pub fn process_packed<const DEPTH: bool, const BLEND: bool>(fb: &mut Framebuffer, fs: &FragmentState, span: &Span, work: &mut Work, segments: &[Segment]) -> u32 {
        let Some(layout) = fb.color.as_ref().map(|c| c.layout) else { return 0 };
        let len = span.len.min(SPAN_MAX);
        let Work { src, dst, blended, factors, live, stored, words } = work;
        let shift = layout.rgba.map(|k| 8 * k as u32);
        convert_colours(span, len, false, src);
        live[..len].fill(true);
        if let Some(levels) = fs.alpha_levels {
            for (l, &a) in live[..len].iter_mut().zip(&src[3][..len]) {
                *l = levels.passes(a);
            }
        }
        // A span none of whose fragments passes (a hidden small triangle)
        // reads and writes no colour: a million triangles of 10–50 pixels
        // at 1024², thirty deep, 690 → 635 ms on one thread. (Tested
        // before the colours are converted, such spans cost less and the
        // others more: the meshes of 50,000 triangles 2 % slower.)
        let passed = if DEPTH { packed_depth_test::<AVX512>(fb, fs, span, len, stored, live, segments) } else { None };
        if passed == Some(0) {
            return 0;
        }
        let Some(cb) = fb.color.as_mut() else { return 0 };
        // Where the blend reads them, the stored words, gathered run by
        // run and split into channels. (Nothing else reads the colour
        // buffer: a load of a line not in the cache is waited for, a store
        // is not.)
        let out: &[[u32; SPAN_MAX]; 4] = match (&fs.blend, BLEND) {
            (Some(b), true) => {
                for (first, x0, y, n) in runs(segments, len) {
                    runs::load_pixels::<AVX512>(&mut words[first..first + n], &cb.row_mut(y)[4 * x0..4 * (x0 + n)]);
                }
                let [d0, d1, d2, d3] = dst;
                let channels = d0[..len].iter_mut().zip(&mut d1[..len]).zip(&mut d2[..len]).zip(&mut d3[..len]);
                for ((((r, g), b), a), &w) in channels.zip(&words[..len]) {
                    (*r, *g, *b, *a) = ((w >> shift[0]) & 0xFF, (w >> shift[1]) & 0xFF, (w >> shift[2]) & 0xFF, (w >> shift[3]) & 0xFF);
                }
                let constant = Constancy { color: span.is_constant4(slot::COLOR), alpha: span.is_constant(slot::COLOR + 3) };
                blend_span(b, src, constant, dst, len, factors, blended);
                blended
            }
            _ => src,
        };
        let [o0, o1, o2, o3] = out;
        let channels = o0[..len].iter().zip(&o1[..len]).zip(&o2[..len]).zip(&o3[..len]);
        for (w, (((&r, &g), &b), &a)) in words[..len].iter_mut().zip(channels) {
            *w = pack(&shift, [r, g, b, a]);
        }
        for (first, x0, y, n) in runs(segments, len) {
            runs::store_live_pixels::<AVX512>(&mut cb.row_mut(y)[4 * x0..4 * (x0 + n)], &words[first..first + n], &live[first..first + n]);
        }
        passed.unwrap_or_else(|| live[..len].iter().filter(|&&l| l).count() as u32)
    }
}

/// The depth test of a packed span ([`process_packed`]) where `live`:
/// the stored values gathered run by run, tested in one pass, and put
/// back (unchanged where a test failed). How many fragments passed (None
/// without a test or a depth buffer).
#[inline(always)]
fn packed_depth_test<const AVX512: bool>(fb: &mut Framebuffer, fs: &FragmentState, span: &Span, len: usize, stored: &mut [u32; SPAN_MAX], live: &mut [bool; SPAN_MAX], segments: &[Segment]) -> Option<u32> {
    let (Some(dt), Some(db)) = (&fs.depth, fb.depth.as_mut()) else { return None };
    let conv = db.to_fixed_fn();
    for (first, x0, y, n) in runs(segments, len) {
        runs::copy_words::<AVX512>(&mut stored[first..first + n], &db.row_mut(y)[x0..x0 + n]);
    }
    let passed = depth::test_span(dt, &conv, &span.z[..len], &mut stored[..len], &mut live[..len]);
    if dt.write {
        for (first, x0, y, n) in runs(segments, len) {
            runs::copy_words::<AVX512>(&mut db.row_mut(y)[x0..x0 + n], &stored[first..first + n]);
        }
    }
    Some(passed)
}

/// The 32-bit word of one pixel: 8-bit channels R, G, B, A at the bit
/// positions `shift` of the buffer's layout.
#[inline(always)]
fn pack(shift: &[u32; 4], c: [u32; 4]) -> u32 {
    (c[0] << shift[0]) | (c[1] << shift[1]) | (c[2] << shift[2]) | (c[3] << shift[3])
}

/// Stores `color` (in units of 1/255, converted as every fragment is) at
/// pixels `x..x + len` of row `y`: what the path does for a run of
/// fragments of one colour with no test and no blend, at any length.
pub fn store_run(fb: &mut Framebuffer, color: [f64; 4], x: i32, y: i32, len: usize) {
    let Some(cb) = fb.color.as_mut() else { return };
    let shift = cb.layout.rgba.map(|k| 8 * k as u32);
    let word = pack(&shift, color.map(to_u8));
    let bytes = word.to_le_bytes();
    let x0 = x.max(0) as usize;
    if let Some(row) = cb.row_mut(y).get_mut(4 * x0..4 * (x0 + len)) {
        for px in row.chunks_exact_mut(4) {
            px.copy_from_slice(&bytes);
        }
    }
}

crate::cpu::multiversioned! {
    avx512 if len >= crate::cpu::WIDE_SPAN;
    /// The blend of a span, channel by channel (all four lane by lane
    /// where one pair of alpha factors serves every channel,
    /// [`alpha_weighted_sum`]): the integer form of the module's contract,
    /// `(s·fs ± d·fd + 127) / 255` clamped.
    /// `factors` is working memory; the result goes to `out`.
    /// `constant`: which channels of `s` hold the same value at every lane
    /// (a flat or one-colour primitive, or one alpha under shaded colours),
    /// so that factors of those alone are constants.
    fn blend_span(b: &BlendState, s: &[[u32; SPAN_MAX]; 4], constant: Constancy, d: &[[u32; SPAN_MAX]; 4], len: usize, factors: &mut [[u32; SPAN_MAX]; 2], out: &mut [[u32; SPAN_MAX]; 4]) {
        let s_constant = constant.color;
        let [sf, df] = factors;
        if !s_constant && alpha_weighted_sum(b) {
            // Both factors lanes of an alpha, the same for every channel
            // (filled with its value where it is uniform): made once, then
            // the four channels lane by lane. Channel by channel below, each
            // made its factor lanes again, or took its uniform factors
            // again: one thread at 1024², fastest of 50, the textured
            // fill, four layers blended by a varying alpha, 31.1 → 27.1 ms,
            // the blended fill, eight layers of one alpha each, 11.6 → 10.4.
            let (fsl, fdl) = (alpha_factor_lane(b.src_rgb, s, d, constant, sf, len), alpha_factor_lane(b.dst_rgb, s, d, constant, df, len));
            let [o0, o1, o2, o3] = out;
            let outs = o0[..len].iter_mut().zip(&mut o1[..len]).zip(&mut o2[..len]).zip(&mut o3[..len]);
            let srcs = s[0][..len].iter().zip(&s[1][..len]).zip(&s[2][..len]).zip(&s[3][..len]);
            let dsts = d[0][..len].iter().zip(&d[1][..len]).zip(&d[2][..len]).zip(&d[3][..len]);
            for (((((((o0, o1), o2), o3), (((&s0, &s1), &s2), &s3)), (((&d0, &d1), &d2), &d3)), &fs), &fd) in outs.zip(srcs).zip(dsts).zip(fsl).zip(fdl) {
                let term = |s: u32, d: u32| round255((s * fs) as i32 + (d * fd) as i32) as u32;
                (*o0, *o1, *o2, *o3) = (term(s0, d0), term(s1, d1), term(s2, d2), term(s3, d3));
            }
            return;
        }
        for c in 0..4 {
            let (fs, fd, eq) = if c < 3 { (b.src_rgb, b.dst_rgb, b.equation_rgb) } else { (b.src_alpha, b.dst_alpha, b.equation_alpha) };
            let (sc, dc, oc) = (&s[c][..len], &d[c][..len], &mut out[c][..len]);
            let uniform = (uniform_factor(fs, c, s, constant, len), uniform_factor(fd, c, s, constant, len));
            match eq {
                GL_MIN => {
                    for ((o, &s), &d) in oc.iter_mut().zip(sc).zip(dc) {
                        *o = s.min(d);
                    }
                }
                GL_MAX => {
                    for ((o, &s), &d) in oc.iter_mut().zip(sc).zip(dc) {
                        *o = s.max(d);
                    }
                }
                _ if s_constant && of_source_alone(fs) && of_source_alone(fd) && len > 0 => {
                    // The source term and the destination factor are the
                    // same at every lane: one product per lane is left.
                    let ps = (s[c][0] * factor_lane(fs, c, s, d, sf, 1)[0]) as i32;
                    let fdc = factor_lane(fd, c, s, d, df, 1)[0];
                    match eq {
                        GL_FUNC_SUBTRACT => combine_constant(oc, ps, dc, fdc, |ps, pd| ps - pd),
                        GL_FUNC_REVERSE_SUBTRACT => combine_constant(oc, ps, dc, fdc, |ps, pd| pd - ps),
                        _ => combine_constant(oc, ps, dc, fdc, |ps, pd| ps + pd),
                    }
                }
                _ if uniform.0.is_some() && uniform.1.is_some() => {
                    // Both factors the same at every lane (a constant source
                    // alpha, as Gouraud-shaded colours with one alpha have).
                    let (fsc, fdc) = (uniform.0.unwrap_or(0), uniform.1.unwrap_or(0));
                    match eq {
                        GL_FUNC_SUBTRACT => combine_uniform(oc, sc, fsc, dc, fdc, |ps, pd| ps - pd),
                        GL_FUNC_REVERSE_SUBTRACT => combine_uniform(oc, sc, fsc, dc, fdc, |ps, pd| pd - ps),
                        _ => combine_uniform(oc, sc, fsc, dc, fdc, |ps, pd| ps + pd),
                    }
                }
                _ => {
                    let fsl = factor_lane(fs, c, s, d, sf, len);
                    let fdl = factor_lane(fd, c, s, d, df, len);
                    // One loop per equation: the choice is not made again
                    // for every eight lanes.
                    match eq {
                        GL_FUNC_SUBTRACT => combine(oc, sc, fsl, dc, fdl, |ps, pd| ps - pd),
                        GL_FUNC_REVERSE_SUBTRACT => combine(oc, sc, fsl, dc, fdl, |ps, pd| pd - ps),
                        _ => combine(oc, sc, fsl, dc, fdl, |ps, pd| ps + pd),
                    }
                }
            }
        }
    }
}

/// `round255(op(s·fs, d·fd))` lane by lane: the blend equation `op` on the
/// two weighted terms, rounded and clamped.
#[inline(always)]
fn combine(o: &mut [u32], s: &[u32], fs: &[u32], d: &[u32], fd: &[u32], op: impl Fn(i32, i32) -> i32) {
    // Zipped slices of one length: no bounds checks, so the loop vectorises.
    for (((o, (&s, &fs)), &d), &fd) in o.iter_mut().zip(s.iter().zip(fs)).zip(d).zip(fd) {
        *o = round255(op((s * fs) as i32, (d * fd) as i32)) as u32;
    }
}

/// [`combine`] with the source term `ps = s·fs` and the destination
/// factor `fd` the same at every lane.
#[inline(always)]
fn combine_constant(o: &mut [u32], ps: i32, d: &[u32], fd: u32, op: impl Fn(i32, i32) -> i32) {
    for (o, &d) in o.iter_mut().zip(d) {
        *o = round255(op(ps, (d * fd) as i32)) as u32;
    }
}

/// [`combine`] with both factors the same at every lane.
#[inline(always)]
fn combine_uniform(o: &mut [u32], s: &[u32], fs: u32, d: &[u32], fd: u32, op: impl Fn(i32, i32) -> i32) {
    for ((o, &s), &d) in o.iter_mut().zip(s).zip(d) {
        *o = round255(op((s * fs) as i32, (d * fd) as i32)) as u32;
    }
}

/// Which of a span's source colour channels are the same at every fragment.
#[derive(Clone, Copy)]
struct Constancy {
    /// All four.
    color: bool,
    alpha: bool,
}

/// Factor `f` for channel `c` (table 4.2) where it is the same at every
/// lane of a span of `len` fragments: ZERO and ONE, and a factor of the
/// source's alpha (or, for the alpha channel, of its colour) when that is
/// constant, or of its colour when all of it is. `None` elsewhere.
#[inline(always)]
fn uniform_factor(f: GLenum, c: usize, s: &[[u32; SPAN_MAX]; 4], constant: Constancy, len: usize) -> Option<u32> {
    if len == 0 {
        return None;
    }
    let alpha = constant.alpha || constant.color;
    let channel = if c == 3 { alpha } else { constant.color };
    match f {
        GL_ZERO => Some(0),
        GL_ONE => Some(255),
        GL_SRC_ALPHA if alpha => Some(s[3][0]),
        GL_ONE_MINUS_SRC_ALPHA if alpha => Some(255 - s[3][0]),
        GL_SRC_COLOR if channel => Some(s[c][0]),
        GL_ONE_MINUS_SRC_COLOR if channel => Some(255 - s[c][0]),
        _ => None,
    }
}

/// Whether the blend is `s·f_s + d·f_d` on every channel with factors of
/// an alpha (source or destination, or one minus it): `glBlendFunc` with
/// such factors (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, the usual
/// transparency, among them) and the default equation. Each factor is
/// then one lane for all four channels (table 4.2).
fn alpha_weighted_sum(b: &BlendState) -> bool {
    let of_alpha = |f: GLenum| matches!(f, GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA | GL_DST_ALPHA | GL_ONE_MINUS_DST_ALPHA);
    b.equation_rgb == GL_FUNC_ADD && b.equation_alpha == GL_FUNC_ADD && b.src_rgb == b.src_alpha && b.dst_rgb == b.dst_alpha && of_alpha(b.src_rgb) && of_alpha(b.dst_rgb)
}

/// The lane of factor `f`, a factor of an alpha ([`alpha_weighted_sum`]),
/// for every channel: [`factor_lane`]'s, or its uniform value
/// ([`uniform_factor`]) in every lane of `out`.
#[inline(always)]
fn alpha_factor_lane<'a>(f: GLenum, s: &'a [[u32; SPAN_MAX]; 4], d: &'a [[u32; SPAN_MAX]; 4], constant: Constancy, out: &'a mut [u32; SPAN_MAX], len: usize) -> &'a [u32] {
    match uniform_factor(f, 0, s, constant, len) {
        Some(v) => {
            out[..len].fill(v);
            &out[..len]
        }
        None => factor_lane(f, 0, s, d, out, len),
    }
}

/// Whether factor `f` (table 4.2) depends on the source colour alone.
fn of_source_alone(f: GLenum) -> bool {
    matches!(f, GL_ZERO | GL_ONE | GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR | GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA)
}

/// Factor `f` for channel `c` over a span (table 4.2): the lane of `s` or
/// `d` it equals, or the lane computed into `out`.
/// Inlined, so that it is compiled with the instruction set of its
/// caller's version.
#[inline(always)]
fn factor_lane<'a>(f: GLenum, c: usize, s: &'a [[u32; SPAN_MAX]; 4], d: &'a [[u32; SPAN_MAX]; 4], out: &'a mut [u32; SPAN_MAX], len: usize) -> &'a [u32] {
    #[inline(always)]
    fn map<'a>(o: &'a mut [u32], v: &[u32], g: impl Fn(u32) -> u32) -> &'a [u32] {
        for (o, &v) in o.iter_mut().zip(v) {
            *o = g(v);
        }
        o
    }
    let o = &mut out[..len];
    match f {
        GL_SRC_COLOR => &s[c][..len],
        GL_DST_COLOR => &d[c][..len],
        GL_SRC_ALPHA => &s[3][..len],
        GL_DST_ALPHA => &d[3][..len],
        GL_ONE_MINUS_SRC_COLOR => map(o, &s[c][..len], |v| 255 - v),
        GL_ONE_MINUS_DST_COLOR => map(o, &d[c][..len], |v| 255 - v),
        GL_ONE_MINUS_SRC_ALPHA => map(o, &s[3][..len], |v| 255 - v),
        GL_ONE_MINUS_DST_ALPHA => map(o, &d[3][..len], |v| 255 - v),
        GL_ONE => {
            o.fill(255);
            o
        }
        GL_SRC_ALPHA_SATURATE if c == 3 => {
            o.fill(255);
            o
        }
        GL_SRC_ALPHA_SATURATE => {
            for ((o, &sa), &da) in o.iter_mut().zip(&s[3][..len]).zip(&d[3][..len]) {
                *o = sa.min(255 - da);
            }
            o
        }
        // GL_ZERO, and nothing else reaches here.
        _ => {
            o.fill(0);
            o
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::boundary::ExternalBuffer;
    use crate::fragment::SpanPath;
    use crate::framebuffer::{ColorBuffer, DepthBuffer, PixelLayout};
    use crate::state::State;
    use proptest::prelude::*;

    const W: i32 = 16;
    const FACTORS: [GLenum; 11] = [
        GL_ZERO,
        GL_ONE,
        GL_SRC_COLOR,
        GL_ONE_MINUS_SRC_COLOR,
        GL_DST_COLOR,
        GL_ONE_MINUS_DST_COLOR,
        GL_SRC_ALPHA,
        GL_ONE_MINUS_SRC_ALPHA,
        GL_DST_ALPHA,
        GL_ONE_MINUS_DST_ALPHA,
        GL_SRC_ALPHA_SATURATE,
    ];
    const EQUATIONS: [GLenum; 5] = [GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX];
    const LAYOUTS: [PixelLayout; 3] = [PixelLayout::RGBA, PixelLayout::BGRA, PixelLayout::ARGB];

    #[derive(Debug, Clone)]
    struct Case {
        layout: usize,
        depth: Option<(GLenum, bool)>,
        blend: Option<([usize; 4], [usize; 2])>,
        /// Alpha function and reference (a level k/255, or any value).
        alpha: Option<(GLenum, f32)>,
        dst: Vec<u8>,
        depth_values: Vec<u32>,
        colors: Vec<[f32; 4]>,
        z: Vec<f64>,
        /// One colour for the whole span (1), or one alpha (2), flagged
        /// constant as the rasterizer does; 0: every fragment its own.
        flat: u8,
        /// Depth buffer bits (16, 24 or 32), and whether every third stored
        /// depth equals its fragment's converted z (ties for EQUAL, LEQUAL).
        depth_bits: u32,
        ties: bool,
    }

    fn case() -> impl Strategy<Value = Case> {
        let n = W as usize;
        (
            0..3usize,
            proptest::option::of((GL_NEVER..=GL_ALWAYS, any::<bool>())),
            // Separate functions and equations for colour and alpha; one
            // function and equation for both (glBlendFunc's); and one of
            // alpha factors, added (the usual transparency).
            proptest::option::of(prop_oneof![
                2 => ([0..11usize, 0..10usize, 0..11usize, 0..10usize], [0..5usize, 0..5usize]),
                1 => (0..11usize, 0..10usize, 0..5usize).prop_map(|(s, d, e)| ([s, d, s, d], [e, e])),
                1 => (6..10usize, 6..10usize).prop_map(|(s, d)| ([s, d, s, d], [0, 0])),
            ]),
            proptest::option::of((GL_NEVER..=GL_ALWAYS, prop_oneof![(0u32..=255).prop_map(|k| k as f32 / 255.0), -0.5f32..1.5])),
            proptest::collection::vec(any::<u8>(), 4 * n),
            proptest::collection::vec(any::<u32>(), n),
            proptest::collection::vec([-50f32..300.0, -50f32..300.0, -50f32..300.0, -50f32..300.0], n),
            proptest::collection::vec(-0.1f64..1.1, n),
            0u8..3,
            (prop_oneof![Just(16u32), Just(24), Just(32)], any::<bool>()),
        )
            .prop_map(|(layout, depth, blend, alpha, dst, depth_values, colors, z, flat, (depth_bits, ties))| Case { layout, depth, blend, alpha, dst, depth_values, colors, z, flat, depth_bits, ties })
    }

    /// Window z as a `max`-valued depth: the conversion of §2.11.1, written
    /// out independently of the buffer's.
    fn db_conv(max: u32, z: f64) -> u32 {
        (z.clamp(0.0, 1.0) * max as f64 + 0.5).floor() as u32
    }

    /// The GL state of `case` for a `W` × `height` framebuffer: its depth
    /// test, blend and alpha test.
    fn state_of(case: &Case, height: i32) -> State {
        let mut state = State::new(W, height);
        let pf = &mut state.per_fragment;
        if let Some((func, write)) = case.depth {
            pf.depth_test = true;
            pf.depth_func = func;
            pf.depth_mask = write;
        }
        if let Some((f, e)) = case.blend {
            let dst = [GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA];
            pf.blend = true;
            pf.set_blend_func(FACTORS[f[0]], dst[f[1]], FACTORS[f[2]], dst[f[3]]).unwrap();
            pf.set_blend_equation(EQUATIONS[e[0]], EQUATIONS[e[1]]).unwrap();
        }
        if let Some((func, reference)) = case.alpha {
            pf.alpha_test = true;
            pf.set_alpha_func(func, reference).unwrap();
        }
        state
    }

    /// Runs one span of `case` on `path`; returns the colour and depth bytes.
    fn run(case: &Case, generic_path: bool) -> (Vec<u8>, Vec<u32>, SpanPath, u32) {
        let mut mem = case.dst.clone();
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.unwrap();
        let mut fb = Framebuffer {
            color: ColorBuffer::new(ext, W, 1, LAYOUTS[case.layout], ChannelType::U8),
            depth: Some(DepthBuffer::new(case.depth_bits, W, 1)),
            stencil: None,
            accum: None,
            width: W,
            height: 1,
        };
        let db = fb.depth.as_mut().unwrap();
        let max = db.max_value();
        for (i, (d, &v)) in db.data.iter_mut().zip(&case.depth_values).enumerate() {
            *d = if case.ties && i % 3 == 0 { db_conv(max, case.z[i]) } else { (v as u64 & max as u64) as u32 };
        }
        let state = state_of(case, 1);
        let mut fs = FragmentState::derive(&state, &fb);
        if !generic_path {
            fs.path = SpanPath::Rgba8(select(&fs).expect("the fast path accepts every generated state"));
        }
        let mut span = Box::new(Span::new());
        span.begin(0, 0, W as usize);
        // A flat colour comes as the rasterizer gives it: constant and
        // compact (fragment 0 alone written), which the sink expands for
        // the generic path only.
        let flat_channels = match case.flat {
            1 => 0..4,
            2 => 3..4,
            _ => 0..0,
        };
        for i in 0..W as usize {
            for c in 0..4 {
                let flat = flat_channels.contains(&c);
                if !flat || i == 0 {
                    let color = if flat { case.colors[0] } else { case.colors[i] };
                    span.attrs[crate::vertex::slot::COLOR + c][i] = color[c] as f64;
                }
            }
            span.z[i] = case.z[i];
        }
        for c in flat_channels {
            span.constant |= 1 << (crate::vertex::slot::COLOR + c);
        }
        if case.flat > 0 {
            span.compact = span.constant;
            if generic_path {
                span.expand_compact();
            }
        }
        let path = fs.path;
        let passed = crate::fragment::process_span(&mut fb, &fs, &span, &mut Work::new());
        let depth = fb.depth.take().unwrap().data.to_vec();
        drop(fb);
        (mem, depth, path, passed)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 4000, ..ProptestConfig::default() })]
        #[test]
        fn rgba8_path_writes_the_same_bytes_as_the_generic_path(case in case()) {
            let (g_color, g_depth, g_path, g_passed) = run(&case, true);
            let (f_color, f_depth, f_path, f_passed) = run(&case, false);
            prop_assert_eq!(g_path, SpanPath::Generic);
            prop_assert!(matches!(f_path, SpanPath::Rgba8(_)));
            prop_assert_eq!(g_color, f_color);
            prop_assert_eq!(g_depth, f_depth);
            prop_assert_eq!(g_passed, f_passed, "occlusion-query counts differ");
        }
    }

    /// Rows of the framebuffer a packed span of [`W`] fragments is cut
    /// over in [`packed_span_writes_the_bytes_of_its_runs_sent_one_by_one`].
    const ROWS: i32 = 4;

    /// Runs `case`'s fragments on the 8-bit path in a `W` × [`ROWS`]
    /// framebuffer (every row holding the case's colours and depths), cut
    /// at `cuts` into runs, run k on row k at pixel `xs[k]` (wrapped into
    /// the row): as one packed span, or each run as a span of its own.
    fn run_packed(case: &Case, cuts: &[usize], xs: &[usize], packed: bool) -> (Vec<u8>, Vec<u32>, u32) {
        let mut mem: Vec<u8> = (0..ROWS).flat_map(|_| case.dst.iter().copied()).collect();
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.unwrap();
        let mut fb = Framebuffer { color: ColorBuffer::new(ext, W, ROWS, LAYOUTS[case.layout], ChannelType::U8), depth: Some(DepthBuffer::new(case.depth_bits, W, ROWS)), stencil: None, accum: None, width: W, height: ROWS };
        let db = fb.depth.as_mut().unwrap();
        let max = db.max_value();
        for (i, d) in db.data.iter_mut().enumerate() {
            let k = i % W as usize;
            *d = if case.ties && k % 3 == 0 { db_conv(max, case.z[k]) } else { (case.depth_values[k] as u64 & max as u64) as u32 };
        }
        let state = state_of(case, ROWS);
        let mut fs = FragmentState::derive(&state, &fb);
        let path = select(&fs).expect("the fast path accepts every generated state");
        fs.path = SpanPath::Rgba8(path);
        // The runs: fragments bounds[k] .. bounds[k + 1] on row k.
        let mut bounds = vec![0];
        bounds.extend(cuts.iter().copied().filter(|&c| c > 0 && c < W as usize));
        bounds.sort_unstable();
        bounds.dedup();
        bounds.truncate(ROWS as usize);
        bounds.push(W as usize);
        let segments: Vec<Segment> = bounds
            .windows(2)
            .enumerate()
            .map(|(k, b)| {
                let len = b[1] - b[0];
                Segment { x: (xs[k] % (W as usize - len + 1)) as i32, y: k as i32, len: len as u32 }
            })
            .collect();
        // The span of fragments from..to, starting at pixel (x, y), its
        // colour flat as the case says (constant and compact).
        let span_of = |from: usize, to: usize, x: i32, y: i32| {
            let mut span = Box::new(Span::new());
            span.begin(x, y, to - from);
            let flat = match case.flat {
                1 => 0..4,
                2 => 3..4,
                _ => 0..0,
            };
            for (i, k) in (from..to).enumerate() {
                for c in 0..4 {
                    let value = if flat.contains(&c) { case.colors[0][c] } else { case.colors[k][c] };
                    span.attrs[crate::vertex::slot::COLOR + c][i] = value as f64;
                }
                span.z[i] = case.z[k];
            }
            for c in flat.clone() {
                span.constant |= 1 << (crate::vertex::slot::COLOR + c);
            }
            span.compact = span.constant;
            span
        };
        let mut work = Work::new();
        let passed = if packed {
            let span = span_of(0, W as usize, segments[0].x, segments[0].y);
            crate::fragment::rgba8_packed(path, &mut fb, &fs, &span, &mut work, &segments)
        } else {
            let mut passed = 0;
            for (s, b) in segments.iter().zip(bounds.windows(2)) {
                let span = span_of(b[0], b[1], s.x, s.y);
                passed += crate::fragment::process_span(&mut fb, &fs, &span, &mut work);
            }
            passed
        };
        let depth = fb.depth.take().unwrap().data.to_vec();
        drop(fb);
        (mem, depth, passed)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]
        #[test]
        fn packed_span_writes_the_bytes_of_its_runs_sent_one_by_one(
            case in case(),
            cuts in proptest::collection::vec(0..W as usize, 0..4),
            xs in proptest::array::uniform4(0..W as usize),
        ) {
            let (r_color, r_depth, r_passed) = run_packed(&case, &cuts, &xs, false);
            let (p_color, p_depth, p_passed) = run_packed(&case, &cuts, &xs, true);
            prop_assert_eq!(r_color, p_color);
            prop_assert_eq!(r_depth, p_depth);
            prop_assert_eq!(r_passed, p_passed, "occlusion-query counts differ");
        }
    }

    #[test]
    fn round255_is_the_rounded_quotient_on_every_sum_of_products() {
        let reference = |num: i32| -> u8 {
            if num <= 0 {
                0
            } else if num >= 255 * 255 {
                255
            } else {
                ((num + 127) / 255) as u8
            }
        };
        for num in -2 * 255 * 255..=2 * 255 * 255 {
            assert_eq!(round255(num), reference(num), "{num}");
        }
    }

    #[test]
    fn constant_factors_and_masks_stay_on_the_generic_path() {
        let mut mem = vec![0u8; 4 * W as usize];
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.unwrap();
        let fb = Framebuffer { color: ColorBuffer::new(ext, W, 1, PixelLayout::RGBA, ChannelType::U8), depth: None, stencil: None, accum: None, width: W, height: 1 };
        let mut state = State::new(W, 1);
        assert!(select(&FragmentState::derive(&state, &fb)).is_some());
        state.per_fragment.blend = true;
        state.per_fragment.set_blend_func(GL_CONSTANT_COLOR, GL_ZERO, GL_ONE, GL_ZERO).unwrap();
        assert!(select(&FragmentState::derive(&state, &fb)).is_none());
        state.per_fragment.blend = false;
        state.per_fragment.color_mask = [true, false, true, true];
        assert!(select(&FragmentState::derive(&state, &fb)).is_none());
    }

    #[test]
    fn fog_and_color_sum_stay_on_the_generic_path() {
        let mut mem = vec![0u8; 4 * W as usize];
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.unwrap();
        let fb = Framebuffer { color: ColorBuffer::new(ext, W, 1, PixelLayout::RGBA, ChannelType::U8), depth: None, stencil: None, accum: None, width: W, height: 1 };
        let mut state = State::new(W, 1);
        assert!(select(&FragmentState::derive(&state, &fb)).is_some());
        state.fog.enabled = true;
        assert!(select(&FragmentState::derive(&state, &fb)).is_none());
        state.fog.enabled = false;
        state.fog.color_sum = true;
        assert!(select(&FragmentState::derive(&state, &fb)).is_none());
    }

    /// `convert_colours` converts up to whole groups of lanes: what lies
    /// past the span (NaN, infinities, anything) changes none of its words.
    #[test]
    fn colours_past_the_span_change_none_of_its_words() {
        for len in 1..=SPAN_MAX {
            let convert = |past: f64| {
                let mut span = Span::default();
                span.len = len;
                for c in 0..4 {
                    for (i, v) in span.attrs[slot::COLOR + c].iter_mut().enumerate() {
                        *v = if i < len { ((i * 29 + c * 71) % 300) as f64 - 20.5 } else { past };
                    }
                }
                let mut words = [[0u32; SPAN_MAX]; 4];
                convert_colours(&span, len, false, &mut words);
                words.map(|w| w[..len].to_vec())
            };
            let clean = convert(0.0);
            for c in 0..4 {
                for i in 0..len {
                    assert_eq!(clean[c][i], to_u8(((i * 29 + c * 71) % 300) as f64 - 20.5));
                }
            }
            for past in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -3.0e-310] {
                assert_eq!(convert(past), clean, "{len} fragments, {past} past them");
            }
        }
    }
}
