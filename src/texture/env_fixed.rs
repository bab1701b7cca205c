//! The texture environments of `GL_PERSPECTIVE_CORRECTION_HINT`
//! `GL_FASTEST` (§3.8.13): a chain of units whose combiners have a
//! [`Direct`] form (REPLACE, MODULATE or DOT3 of the unit's texel and the
//! colour before it, with RGB_SCALE and ALPHA_SCALE), evaluated in `f32`
//! from the filtered texels of [`super::sample_fixed`].
//!
//! Contract:
//!
//! * **Takes** the primary colour from the [`Span`] in units of 1/255
//!   ([`primary_span`]), then per unit its [`Direct`] form, its filtered
//!   texels (stored components in units of 1/255) and the colour before it
//!   ([`combine_span`]).
//! * **Hands on** the colour after the unit in the same units, and at the
//!   end ([`to_u8_span`]) the 8-bit colour the fragment operations take,
//!   rounded as [`crate::fragment::rgba8`] converts a colour, into the
//!   lanes [`crate::fragment::rgba8::Work::colour_mut`] holds.
//! * **Arithmetic** (table 3.24, in units of 1/255): REPLACE `a`; MODULATE
//!   `a·b/255`; DOT3 `Σ (2a − 255)(2b − 255)/255` over red, green and blue
//!   (the spec's `4·Σ (a − ½)(b − ½)` with a, b in [0, 1]); then the scale
//!   and the clamp to [0, 255], per unit. Nothing is rounded between units.
//!   `f32` keeps each result within 0.001 steps of the same arithmetic in
//!   real numbers on the same inputs, so the error of the whole is what
//!   the sampler's 0.01 steps a component become through the combiners
//!   (DOT3 multiplies an input's error by at most 2 per component, 6 in
//!   all, scales by at most 4), plus the final rounding.
//! * Never panics and allocates nothing; a NaN in a colour becomes 0 at the
//!   final conversion.

use super::env::SourceComponent;
use super::env_span::{Direct, Term};
use super::sample_fixed::Lanes32;
use crate::fragment::{Span, SPAN_MAX};
use crate::vertex::slot;

crate::cpu::multiversioned! {
    /// The primary colour of `span`'s first `n` fragments (a multiple of 16,
    /// at most [`SPAN_MAX`]) in `f32` lanes; a constant channel is read from
    /// fragment 0, compact or not.
    pub fn primary_span(span: &Span, n: usize, out: &mut Lanes32) {
        let n = n.min(SPAN_MAX);
        for (c, o) in out.iter_mut().enumerate() {
            let input = &span.attrs[slot::COLOR + c];
            if span.is_constant(slot::COLOR + c) {
                o[..n].fill(input[0] as f32);
            } else {
                for (o, &v) in o[..n].iter_mut().zip(&input[..n]) {
                    *o = v as f32;
                }
            }
        }
    }
}

/// Lanes of 0 and of full intensity, for constant texture-source
/// components read as lanes.
static ZERO_LANE: [f32; SPAN_MAX] = [0.0; SPAN_MAX];
static FULL_LANE: [f32; SPAN_MAX] = [255.0; SPAN_MAX];

/// The lane of texture-source component `c` (table 3.21) over the
/// fragments, from the stored components `texel`.
#[inline(always)]
fn lane(c: SourceComponent, texel: &Lanes32) -> &[f32; SPAN_MAX] {
    match c {
        SourceComponent::Stored(i) => &texel[i.min(3)],
        SourceComponent::Zero => &ZERO_LANE,
        SourceComponent::One => &FULL_LANE,
    }
}

/// `v` scaled and clamped to [0, 255] (a NaN becomes 0 there).
#[inline(always)]
fn scaled(v: f32, scale: f32) -> f32 {
    let v = v * scale;
    let v = if v > 0.0 { v } else { 0.0 };
    if v < 255.0 {
        v
    } else {
        255.0
    }
}

crate::cpu::multiversioned! {
    /// Unit `d` on the first `n` fragments: `out` from its filtered
    /// `texel` and the colour before it, `prev`.
    pub fn combine_span(d: &Direct, texel: &Lanes32, prev: &Lanes32, out: &mut Lanes32, n: usize) {
        let n = n.min(SPAN_MAX);
        let (terms, scales) = d.terms();
        for c in 0..4 {
            let scale = scales[c] as f32;
            // A DOT3 channel with the channel before it: the same value.
            if c > 0 && terms[c] == terms[c - 1] && scales[c] == scales[c - 1] && matches!(terms[c], Term::Dot3(_)) {
                let (done, rest) = out.split_at_mut(c);
                rest[0][..n].copy_from_slice(&done[c - 1][..n]);
                continue;
            }
            let o = &mut out[c][..n];
            match terms[c] {
                Term::Texel(k) => {
                    for (o, &t) in o.iter_mut().zip(&texel[k.min(3)][..n]) {
                        *o = scaled(t, scale);
                    }
                }
                Term::Fixed(f) => o.fill(scaled(lane(f, texel)[0], scale)),
                Term::Primary(l) => {
                    for (o, &p) in o.iter_mut().zip(&prev[l.min(3)][..n]) {
                        *o = scaled(p, scale);
                    }
                }
                Term::Product(k, l) => {
                    for ((o, &t), &p) in o.iter_mut().zip(&texel[k.min(3)][..n]).zip(&prev[l.min(3)][..n]) {
                        *o = scaled(t * p * (1.0 / 255.0), scale);
                    }
                }
                Term::FixedProduct(f, l) => {
                    let t = lane(f, texel)[0];
                    for (o, &p) in o.iter_mut().zip(&prev[l.min(3)][..n]) {
                        *o = scaled(t * p * (1.0 / 255.0), scale);
                    }
                }
                Term::Dot3(parts) => {
                    // Each part a lane (a constant one for 0 or full
                    // intensity), so that the loop runs across fragments.
                    let [a, b, c] = parts.map(|part| lane(part, texel));
                    let (a, b, c) = (&a[..n], &b[..n], &c[..n]);
                    let (pr, pg, pb) = (&prev[0][..n], &prev[1][..n], &prev[2][..n]);
                    for k in 0..o.len().min(a.len()).min(b.len()).min(c.len()).min(pr.len()).min(pg.len()).min(pb.len()) {
                        let sum = (2.0 * a[k] - 255.0) * (2.0 * pr[k] - 255.0) + (2.0 * b[k] - 255.0) * (2.0 * pg[k] - 255.0) + (2.0 * c[k] - 255.0) * (2.0 * pb[k] - 255.0);
                        o[k] = scaled(sum * (1.0 / 255.0), scale);
                    }
                }
            }
        }
    }
}

crate::cpu::multiversioned! {
    /// The colour `v` of the first `n` fragments as 8-bit values:
    /// `⌊v + ½⌋` of the value clamped to [0, 255] (a NaN becomes 0).
    pub fn to_u8_span(v: &Lanes32, out: &mut [[u32; SPAN_MAX]; 4], n: usize) {
        let n = n.min(SPAN_MAX);
        for (o, v) in out.iter_mut().zip(v) {
            for (o, &v) in o[..n].iter_mut().zip(&v[..n]) {
                let v = if v > 0.0 { v } else { 0.0 };
                let v = if v < 255.0 { v } else { 255.0 };
                // SAFETY: v + 0.5 lies in [0.5, 255.5], within u32.
                *o = unsafe { (v + 0.5).to_int_unchecked::<u32>() };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::*;
    use crate::state::transform::MAX_TEXTURE_UNITS;
    use crate::texture::env::{self, CombineInputs, Combiner, Rescale, TexEnv};
    use crate::texture::BaseFormat;
    use proptest::prelude::*;

    const BASES: [BaseFormat; 6] =
        [BaseFormat::Rgba, BaseFormat::Rgb, BaseFormat::Alpha, BaseFormat::Luminance, BaseFormat::LuminanceAlpha, BaseFormat::Intensity];
    const RGB_FUNCS: [GLenum; 6] = [GL_REPLACE, GL_MODULATE, GL_DOT3_RGB, GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT];
    const SOURCES: [GLenum; 3] = [GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR];
    const OPERANDS: [GLenum; 2] = [GL_SRC_COLOR, GL_SRC_ALPHA];
    const SCALES: [f32; 3] = [1.0, 2.0, 4.0];

    /// An environment: a classic mode, or COMBINE with these choices.
    fn environment(mode: usize, rgb: usize, alpha: usize, src: [usize; 4], op: [usize; 2], scale: [usize; 2]) -> TexEnv {
        let mut e = TexEnv { mode: [GL_REPLACE, GL_MODULATE, GL_COMBINE][mode], ..TexEnv::default() };
        e.combine_rgb = RGB_FUNCS[rgb];
        e.combine_alpha = [GL_REPLACE, GL_MODULATE][alpha];
        e.source_rgb = [SOURCES[src[0]], SOURCES[src[1]], GL_CONSTANT];
        e.source_alpha = [SOURCES[src[2]], SOURCES[src[3]], GL_CONSTANT];
        e.operand_rgb = [OPERANDS[op[0]], OPERANDS[op[1]], GL_SRC_ALPHA];
        e.rgb_scale = SCALES[scale[0]];
        e.alpha_scale = SCALES[scale[1]];
        e
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]
        #[test]
        fn fixed_combiners_are_within_a_thousandth_of_a_step_of_the_exact_combiners(
            base in 0usize..6, mode in 0usize..3, rgb in 0usize..6, alpha in 0usize..2,
            src in proptest::array::uniform4(0usize..3), op in proptest::array::uniform2(0usize..2),
            scale in proptest::array::uniform2(0usize..3),
            texel in proptest::array::uniform4(0u8..=255), prev in proptest::array::uniform4(0.0f64..=255.0),
        ) {
            let base = BASES[base];
            let k = Combiner::new(&environment(mode, rgb, alpha, src, op, scale), base, 0);
            let Some(d) = Direct::new(&k, base, 0, true) else { return Ok(()) };
            let stored = texel.map(|v| (v as f32 / 255.0) as f64);
            let mut textures = [[0.0; 4]; MAX_TEXTURE_UNITS];
            textures[0] = env::texture_source(stored, base, 255.0);
            let inputs = CombineInputs { primary: prev, previous: prev, textures: &textures, s: 255.0, rescale: Rescale::Divide };
            let want = env::evaluate(&k, &inputs);
            let (mut t, mut p, mut out) = ([[0.0f32; SPAN_MAX]; 4], [[0.0f32; SPAN_MAX]; 4], [[0.0f32; SPAN_MAX]; 4]);
            for c in 0..4 {
                t[c][..16].fill(texel[c] as f32);
                p[c][..16].fill(prev[c] as f32);
            }
            combine_span(&d, &t, &p, &mut out, 16);
            for c in 0..4 {
                prop_assert!((out[c][0] as f64 - want[c]).abs() <= 1e-3, "channel {}: {} against {} ({:?})", c, out[c][0], want[c], d);
            }
        }
    }

    #[test]
    fn the_final_conversion_rounds_half_up_and_clamps_like_the_8_bit_path() {
        let mut v = [[0.0f32; SPAN_MAX]; 4];
        let inputs = [0.49, 0.5, 127.5, 254.6, 300.0, -3.0, f32::NAN, f32::INFINITY];
        for (k, &x) in inputs.iter().enumerate() {
            v[0][k] = x;
        }
        let mut out = [[0u32; SPAN_MAX]; 4];
        to_u8_span(&v, &mut out, 16);
        assert_eq!(&out[0][..inputs.len()], &[0, 1, 128, 255, 255, 0, 0, 255]);
    }
}
