//! Combiner evaluation over a span (GL 1.5 §3.8.13, ARB/EXT_texture_env_combine,
//! ARB/EXT_texture_env_dot3): [`super::env::evaluate`] for many fragments at
//! once, channel by channel.
//!
//! Contract:
//!
//! * **Takes** a unit's [`Combiner`] and the span's colours as lanes (one
//!   array of fragments per channel, [`Lanes`]): the primary colour, the
//!   previous unit's result and every unit's texture source colour
//!   ([`texture_source_span`]), all in units of `s` levels.
//! * **Hands on** the unit's result lanes, clamped to `[0, s]`: for every
//!   fragment exactly the value [`super::env::evaluate`] gives it, bit for
//!   bit, because each element goes through the same `f64` operations in
//!   the same order; only the dispatch on function, source and operand is
//!   taken once per span instead of once per fragment, and the loops are
//!   element-wise, so the compiler may vectorise them.
//! * Never panics and allocates nothing.

use super::env::{self, Combiner, Func, Operand, Rescale, Source};
use super::BaseFormat;
use crate::fragment::SPAN_MAX;
use crate::state::transform::MAX_TEXTURE_UNITS;

/// One value per fragment of a span.
pub type Lane = [f64; SPAN_MAX];
/// R, G, B, A lanes.
pub type Lanes = [Lane; 4];

/// The inputs of one unit's evaluation over the first `len` fragments.
pub struct SpanInputs<'a> {
    pub primary: &'a Lanes,
    pub previous: &'a Lanes,
    pub textures: &'a [Lanes; MAX_TEXTURE_UNITS],
    pub s: f64,
    pub rescale: Rescale,
    pub len: usize,
}

crate::cpu::multiversioned! {
    /// [`env::texture_source`] of each texel, into lanes: the base format is
    /// matched once per span, and only the components it keeps are converted
    /// (the others are constants of table 3.21).
    pub fn texture_source_span(texels: &[[f64; 4]], base: BaseFormat, s: f64, out: &mut Lanes) {
        let n = texels.len().min(SPAN_MAX);
        let texels = &texels[..n];
        let [r, g, b, a] = out;
        let (r, g, b, a) = (&mut r[..n], &mut g[..n], &mut b[..n], &mut a[..n]);
        let level = |c: f64| env::to_levels_on::<WIDE>(c, s);
        match base {
            BaseFormat::Rgba | BaseFormat::Rgb => {
                for (i, t) in texels.iter().enumerate() {
                    r[i] = level(t[0]);
                    g[i] = level(t[1]);
                    b[i] = level(t[2]);
                }
                if base == BaseFormat::Rgba {
                    for (a, t) in a.iter_mut().zip(texels) {
                        *a = level(t[3]);
                    }
                } else {
                    a.fill(s);
                }
            }
            BaseFormat::Alpha => {
                r.fill(0.0);
                g.fill(0.0);
                b.fill(0.0);
                for (a, t) in a.iter_mut().zip(texels) {
                    *a = level(t[3]);
                }
            }
            BaseFormat::Luminance | BaseFormat::DepthComponent | BaseFormat::LuminanceAlpha | BaseFormat::Intensity => {
                for (i, t) in texels.iter().enumerate() {
                    let l = level(t[0]);
                    (r[i], g[i], b[i]) = (l, l, l);
                    a[i] = match base {
                        BaseFormat::LuminanceAlpha => level(t[3]),
                        BaseFormat::Intensity => l,
                        _ => s,
                    };
                }
            }
        }
    }
}

/// Argument `k`'s lane for channel `channel` (3 is alpha): table 3.25's
/// operand of the source, as [`super::env`] takes it. A plain colour or
/// alpha operand is the source's own lane; the others are computed into
/// `scratch`.
#[inline(always)]
fn operand_lane<'a>(src: Source, op: Operand, channel: usize, k: &Combiner, inp: &'a SpanInputs, scratch: &'a mut Lane) -> &'a [f64] {
    let len = inp.len.min(SPAN_MAX);
    let s = inp.s;
    let lanes: &Lanes = match src {
        Source::Texture(n) => &inp.textures[n.min(MAX_TEXTURE_UNITS - 1)],
        Source::Primary => inp.primary,
        Source::Previous => inp.previous,
        Source::Constant => {
            let c = env::constant_levels(k, s);
            let v = match op {
                Operand::Color => c[channel],
                Operand::OneMinusColor => s - c[channel],
                Operand::Alpha => c[3],
                Operand::OneMinusAlpha => s - c[3],
            };
            scratch[..len].fill(v);
            return &scratch[..len];
        }
    };
    let (v, minus) = match op {
        Operand::Color => (&lanes[channel][..len], false),
        Operand::OneMinusColor => (&lanes[channel][..len], true),
        Operand::Alpha => (&lanes[3][..len], false),
        Operand::OneMinusAlpha => (&lanes[3][..len], true),
    };
    if !minus {
        return v;
    }
    for (o, &v) in scratch[..len].iter_mut().zip(v) {
        *o = s - v;
    }
    &scratch[..len]
}

/// The lanes of a function's arguments (up to three) for one channel.
#[inline(always)]
fn arguments<'a>(f: Func, src: &[Source; 3], op: &[Operand; 3], channel: usize, k: &Combiner, inp: &'a SpanInputs, scratch: &'a mut [Lane; 3]) -> [&'a [f64]; 3] {
    let [s0, s1, s2] = scratch;
    let n = arity(f);
    let a0 = operand_lane(src[0], op[0], channel, k, inp, s0);
    let a1 = if n > 1 { operand_lane(src[1], op[1], channel, k, inp, s1) } else { &[] };
    let a2 = if n > 2 { operand_lane(src[2], op[2], channel, k, inp, s2) } else { &[] };
    [a0, a1, a2]
}

/// How many arguments a function reads.
#[inline(always)]
fn arity(f: Func) -> usize {
    match f {
        Func::Replace => 1,
        Func::Interpolate => 3,
        _ => 2,
    }
}

crate::cpu::multiversioned! {
    /// `f(a0, a1, a2)` of table 3.24 over a lane, as `env`'s `apply` computes
    /// it; `a` holds the lanes [`arguments`] gave (as many as the function reads).
    fn apply_lane(f: Func, a: [&[f64]; 3], s: f64, rescale: Rescale, len: usize, out: &mut [f64]) {
        // One copy of the loops per rescaling, so that neither tests it per lane.
        match rescale {
            Rescale::Divide => apply_lane_by(f, a, s, len, out, |x| Rescale::Divide.of(x, s)),
            Rescale::Multiply(r) => apply_lane_by(f, a, s, len, out, |x| Rescale::Multiply(r).of(x, s)),
        }
    }
}

/// [`apply_lane`] with the rescaling `by` ([`Rescale::of`]).
#[inline(always)]
fn apply_lane_by(f: Func, a: [&[f64]; 3], s: f64, len: usize, out: &mut [f64], by: impl Fn(f64) -> f64) {
    let o = &mut out[..len.min(SPAN_MAX)];
    let [a0, a1, a2] = a;
    match f {
        Func::Replace | Func::Dot3 | Func::Dot3Ext => {
            for (o, &x) in o.iter_mut().zip(a0) {
                *o = x;
            }
        }
        Func::Modulate => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = by(x * y);
            }
        }
        Func::Add => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = x + y;
            }
        }
        Func::AddSigned => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = x + y - s / 2.0;
            }
        }
        Func::Interpolate => {
            for (((o, &x), &y), &z) in o.iter_mut().zip(a0).zip(a1).zip(a2) {
                *o = by(x * z + y * (s - z));
            }
        }
        Func::Subtract => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = x - y;
            }
        }
    }
}

crate::cpu::multiversioned! {
    /// [`env::evaluate`] for every fragment of the span: the unit's result
    /// lanes in `out`, clamped to `[0, s]`. `args` is working memory for
    /// computed operands (its contents do not matter).
    pub fn evaluate_span(k: &Combiner, inp: &SpanInputs, out: &mut Lanes, args: &mut [Lane; 3]) {
        let len = inp.len.min(SPAN_MAX);
        let s = inp.s;
        if matches!(k.rgb, Func::Dot3 | Func::Dot3Ext) {
            // 4·Σ(a0 − ½)(a1 − ½) in units of s: Σ(2a0 − s)(2a1 − s) / s.
            let mut sum = [0.0f64; SPAN_MAX];
            for c in 0..3 {
                let [a0, a1, _] = arguments(k.rgb, &k.src_rgb, &k.op_rgb, c, k, inp, args);
                for ((sum, &x), &y) in sum[..len].iter_mut().zip(a0).zip(a1) {
                    *sum += (2.0 * x - s) * (2.0 * y - s);
                }
            }
            // The rescaling as a division or a product by 1/s, each a
            // loop of its own.
            match inp.rescale {
                Rescale::Divide => sum[..len].iter_mut().for_each(|v| *v = Rescale::Divide.of(*v, s)),
                Rescale::Multiply(r) => sum[..len].iter_mut().for_each(|v| *v = Rescale::Multiply(r).of(*v, s)),
            }
            for i in 0..len {
                let d = sum[i];
                out[0][i] = d;
                out[1][i] = d;
                out[2][i] = d;
                if k.dot3_alpha {
                    out[3][i] = d;
                }
            }
        } else {
            for c in 0..3 {
                let a = arguments(k.rgb, &k.src_rgb, &k.op_rgb, c, k, inp, args);
                apply_lane(k.rgb, a, s, inp.rescale, len, &mut out[c]);
            }
        }
        if !k.dot3_alpha {
            let a = arguments(k.alpha, &k.src_alpha, &k.op_alpha, 3, k, inp, args);
            apply_lane(k.alpha, a, s, inp.rescale, len, &mut out[3]);
        }
        // EXT dot3 results are never scaled; everything else by RGB_SCALE and
        // ALPHA_SCALE (§3.8.13), as `env::evaluate` does.
        let (sr, sa) = if k.rgb == Func::Dot3Ext { (1.0, 1.0) } else { (k.scale_rgb, k.scale_alpha) };
        for (c, lane) in out.iter_mut().enumerate() {
            let scale = if c < 3 { sr } else { sa };
            for o in &mut lane[..len] {
                *o = (*o * scale).max(0.0).min(s);
            }
        }
    }
}
