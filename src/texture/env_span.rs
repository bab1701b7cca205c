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

use super::env::{self, Combiner, Func, Operand, Source};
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
    pub len: usize,
}

/// [`env::texture_source`] of each texel, into lanes: the base format is
/// matched once per span, and only the components it keeps are converted
/// (the others are constants of table 3.21).
pub fn texture_source_span(texels: &[[f32; 4]], base: BaseFormat, s: f64, out: &mut Lanes) {
    let n = texels.len().min(SPAN_MAX);
    let texels = &texels[..n];
    let [r, g, b, a] = out;
    let (r, g, b, a) = (&mut r[..n], &mut g[..n], &mut b[..n], &mut a[..n]);
    let level = |c: f32| env::to_levels(c, s);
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

/// Argument `k`'s lane for channel `channel` (3 is alpha): table 3.25's
/// operand of the source, as [`super::env`] takes it.
fn operand_lane(src: Source, op: Operand, channel: usize, k: &Combiner, inp: &SpanInputs, out: &mut Lane) {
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
            out[..len].fill(v);
            return;
        }
    };
    let (o, (v, minus)) = (
        &mut out[..len],
        match op {
            Operand::Color => (&lanes[channel][..len], false),
            Operand::OneMinusColor => (&lanes[channel][..len], true),
            Operand::Alpha => (&lanes[3][..len], false),
            Operand::OneMinusAlpha => (&lanes[3][..len], true),
        },
    );
    if minus {
        for (o, &v) in o.iter_mut().zip(v) {
            *o = s - v;
        }
    } else {
        o.copy_from_slice(v);
    }
}

/// How many arguments a function reads.
fn arity(f: Func) -> usize {
    match f {
        Func::Replace => 1,
        Func::Interpolate => 3,
        _ => 2,
    }
}

/// `f(a0, a1, a2)` of table 3.24 over a lane, as `env`'s `apply` computes it.
fn apply_lane(f: Func, a: &[Lane; 3], s: f64, len: usize, out: &mut [f64]) {
    let (a0, a1, a2) = (&a[0][..len], &a[1][..len], &a[2][..len]);
    let o = &mut out[..len];
    match f {
        Func::Replace | Func::Dot3 | Func::Dot3Ext => o.copy_from_slice(a0),
        Func::Modulate => {
            for i in 0..len {
                o[i] = a0[i] * a1[i] / s;
            }
        }
        Func::Add => {
            for i in 0..len {
                o[i] = a0[i] + a1[i];
            }
        }
        Func::AddSigned => {
            for i in 0..len {
                o[i] = a0[i] + a1[i] - s / 2.0;
            }
        }
        Func::Interpolate => {
            for i in 0..len {
                o[i] = (a0[i] * a2[i] + a1[i] * (s - a2[i])) / s;
            }
        }
        Func::Subtract => {
            for i in 0..len {
                o[i] = a0[i] - a1[i];
            }
        }
    }
}

/// [`env::evaluate`] for every fragment of the span: the unit's result
/// lanes in `out`, clamped to `[0, s]`.
pub fn evaluate_span(k: &Combiner, inp: &SpanInputs, out: &mut Lanes) {
    let len = inp.len.min(SPAN_MAX);
    let s = inp.s;
    let mut args = [[0.0f64; SPAN_MAX]; 3];
    if matches!(k.rgb, Func::Dot3 | Func::Dot3Ext) {
        // 4·Σ(a0 − ½)(a1 − ½) in units of s: Σ(2a0 − s)(2a1 − s) / s.
        let mut sum = [0.0f64; SPAN_MAX];
        for c in 0..3 {
            let [a0, a1, _] = &mut args;
            operand_lane(k.src_rgb[0], k.op_rgb[0], c, k, inp, a0);
            operand_lane(k.src_rgb[1], k.op_rgb[1], c, k, inp, a1);
            for i in 0..len {
                sum[i] += (2.0 * a0[i] - s) * (2.0 * a1[i] - s);
            }
        }
        for i in 0..len {
            let d = sum[i] / s;
            out[0][i] = d;
            out[1][i] = d;
            out[2][i] = d;
            if k.dot3_alpha {
                out[3][i] = d;
            }
        }
    } else {
        for c in 0..3 {
            for n in 0..arity(k.rgb) {
                operand_lane(k.src_rgb[n], k.op_rgb[n], c, k, inp, &mut args[n]);
            }
            apply_lane(k.rgb, &args, s, len, &mut out[c]);
        }
    }
    if !k.dot3_alpha {
        for n in 0..arity(k.alpha) {
            operand_lane(k.src_alpha[n], k.op_alpha[n], 3, k, inp, &mut args[n]);
        }
        apply_lane(k.alpha, &args, s, len, &mut out[3]);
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
