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

use super::env::{self, Combiner, Func, Operand, Rescale, Source, SourceComponent};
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
        // The test of `s` in `to_levels` taken out of the loops.
        if s > 1.0 {
            texture_source_span_of::<WIDE, true>(texels, base, s, out)
        } else {
            texture_source_span_of::<WIDE, false>(texels, base, s, out)
        }
    }
}

/// [`texture_source_span`] for `s > 1` (`SNAP`) or not.
#[inline(always)]
fn texture_source_span_of<const WIDE: bool, const SNAP: bool>(texels: &[[f64; 4]], base: BaseFormat, s: f64, out: &mut Lanes) {
    let n = texels.len().min(SPAN_MAX);
    let texels = &texels[..n];
    let [r, g, b, a] = out;
    let (r, g, b, a) = (&mut r[..n], &mut g[..n], &mut b[..n], &mut a[..n]);
    let level = |c: f64| level_of::<WIDE, SNAP>(c, s);
    match base {
        BaseFormat::Rgba | BaseFormat::Rgb => {
            // The four components of a texel in one iteration, so that
            // they load together (for RGB, alpha is then 1).
            let rgba = base == BaseFormat::Rgba;
            for (i, t) in texels.iter().enumerate() {
                r[i] = level(t[0]);
                g[i] = level(t[1]);
                b[i] = level(t[2]);
                let alpha = level(t[3]);
                a[i] = if rgba { alpha } else { s };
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
fn arguments<'a>(f: Func, src: &[Source; 3], op: &[Operand; 3], channel: usize, k: &Combiner, inp: &'a SpanInputs, scratch: [&'a mut Lane; 3]) -> [&'a [f64]; 3] {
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
    /// it, then scaled by `scale` and clamped to `[0, s]` as `evaluate` does;
    /// `a` holds the lanes [`arguments`] gave (as many as the function reads).
    fn apply_lane(f: Func, a: [&[f64]; 3], s: f64, rescale: Rescale, scale: f64, len: usize, out: &mut [f64]) {
        // One copy of the loops per rescaling, so that neither tests it per lane.
        let clamp = |x: f64| (x * scale).max(0.0).min(s);
        match rescale {
            Rescale::Divide => apply_lane_by(f, a, s, len, out, |x| Rescale::Divide.of(x, s), clamp),
            Rescale::Multiply(r) => apply_lane_by(f, a, s, len, out, |x| Rescale::Multiply(r).of(x, s), clamp),
        }
    }
}

/// [`apply_lane`] with the rescaling `by` ([`Rescale::of`]) and the scale
/// and clamp `clamp`.
#[inline(always)]
fn apply_lane_by(f: Func, a: [&[f64]; 3], s: f64, len: usize, out: &mut [f64], by: impl Fn(f64) -> f64, clamp: impl Fn(f64) -> f64) {
    let o = &mut out[..len.min(SPAN_MAX)];
    let [a0, a1, a2] = a;
    match f {
        Func::Replace | Func::Dot3 | Func::Dot3Ext => {
            for (o, &x) in o.iter_mut().zip(a0) {
                *o = clamp(x);
            }
        }
        Func::Modulate => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = clamp(by(x * y));
            }
        }
        Func::Add => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = clamp(x + y);
            }
        }
        Func::AddSigned => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = clamp(x + y - s / 2.0);
            }
        }
        Func::Interpolate => {
            for (((o, &x), &y), &z) in o.iter_mut().zip(a0).zip(a1).zip(a2) {
                *o = clamp(by(x * z + y * (s - z)));
            }
        }
        Func::Subtract => {
            for ((o, &x), &y) in o.iter_mut().zip(a0).zip(a1) {
                *o = clamp(x - y);
            }
        }
    }
}

crate::cpu::multiversioned! {
    /// [`env::evaluate`] for every fragment of the span: the unit's result
    /// lanes in `out`, clamped to `[0, s]`. `args` is working memory for
    /// computed operands (its contents do not matter).
    pub fn evaluate_span(k: &Combiner, inp: &SpanInputs, out: &mut Lanes, args: &mut [Lane; 6]) {
        let len = inp.len.min(SPAN_MAX);
        let s = inp.s;
        // EXT dot3 results are never scaled; everything else by RGB_SCALE and
        // ALPHA_SCALE (§3.8.13), as `env::evaluate` does.
        let (sr, sa) = if k.rgb == Func::Dot3Ext { (1.0, 1.0) } else { (k.scale_rgb, k.scale_alpha) };
        let [x0, x1, x2, y0, y1, y2] = args;
        if matches!(k.rgb, Func::Dot3 | Func::Dot3Ext) {
            // Both arguments of the three channels.
            let arg = |c: usize, n: usize, scratch| operand_lane(k.src_rgb[n], k.op_rgb[n], c, k, inp, scratch);
            let a = [arg(0, 0, x0), arg(1, 0, x1), arg(2, 0, x2)];
            let b = [arg(0, 1, y0), arg(1, 1, y1), arg(2, 1, y2)];
            let (dot3_alpha, clamp) = (k.dot3_alpha, |x: f64, scale: f64| (x * scale).max(0.0).min(s));
            // The rescaling as a division or a product by 1/s, each a
            // loop of its own.
            match inp.rescale {
                Rescale::Divide => dot3_lanes(a, b, s, len, out, |x| Rescale::Divide.of(x, s), |d| (clamp(d, sr), dot3_alpha.then(|| clamp(d, sa)))),
                Rescale::Multiply(r) => dot3_lanes(a, b, s, len, out, |x| Rescale::Multiply(r).of(x, s), |d| (clamp(d, sr), dot3_alpha.then(|| clamp(d, sa)))),
            }
        } else {
            for c in 0..3 {
                let a = arguments(k.rgb, &k.src_rgb, &k.op_rgb, c, k, inp, [&mut *x0, &mut *x1, &mut *x2]);
                apply_lane(k.rgb, a, s, inp.rescale, sr, len, &mut out[c]);
            }
        }
        if !k.dot3_alpha {
            let a = arguments(k.alpha, &k.src_alpha, &k.op_alpha, 3, k, inp, [x0, x1, x2]);
            apply_lane(k.alpha, a, s, inp.rescale, sa, len, &mut out[3]);
        }
    }
}

/// The dot product of [`evaluate_span`] in one pass: for each fragment
/// 4·Σ(a0 − ½)(a1 − ½) in units of s, Σ(2a0 − s)(2a1 − s) / s summed from
/// red to blue as `env::evaluate` sums it, rescaled by `by`; `scaled` gives
/// the RGB result and, for DOT3_RGBA, the alpha one.
#[inline(always)]
fn dot3_lanes(a: [&[f64]; 3], b: [&[f64]; 3], s: f64, len: usize, out: &mut Lanes, by: impl Fn(f64) -> f64, scaled: impl Fn(f64) -> (f64, Option<f64>)) {
    let n = len.min(SPAN_MAX).min(a.iter().chain(&b).map(|l| l.len()).min().unwrap_or(0));
    let [r, g, bl, al] = out;
    for i in 0..n {
        let mut sum = 0.0;
        for c in 0..3 {
            sum += (2.0 * a[c][i] - s) * (2.0 * b[c][i] - s);
        }
        let (rgb, alpha) = scaled(by(sum));
        (r[i], g[i], bl[i]) = (rgb, rgb, rgb);
        if let Some(alpha) = alpha {
            al[i] = alpha;
        }
    }
}

/// One channel of a [`Direct`] combiner's result before RGB_SCALE or
/// ALPHA_SCALE: table 3.24's REPLACE, MODULATE or DOT3 of plain operands
/// (table 3.25's `SRC_COLOR` or `SRC_ALPHA`) of the unit's own texel and
/// the colour before the unit. A texel component is one the base format
/// stores, or one of table 3.21's constants (`Fixed`, `FixedProduct`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Term {
    /// REPLACE of the texel's stored component `k` (as a level).
    Texel(usize),
    /// REPLACE of a constant texture-source component (0 or full intensity).
    Fixed(SourceComponent),
    /// REPLACE of the colour's component `k`.
    Primary(usize),
    /// MODULATE of the texel's stored component `k` and the colour's `l`.
    Product(usize, usize),
    /// MODULATE of a constant texture-source component and the colour's `l`.
    FixedProduct(SourceComponent, usize),
    /// DOT3 of the texture-source colour (these components for red, green
    /// and blue) and the colour's red, green and blue: the same value in
    /// every channel that has it (RGB, and alpha for DOT3_RGBA).
    Dot3([SourceComponent; 3]),
}

/// A unit's combiner that reads nothing but its own texel and the colour
/// before it through REPLACE, MODULATE or DOT3: the classic REPLACE and
/// MODULATE modes for every base format, COMBINE set up the same way,
/// and the usual DOT3 of a normal map with the colour. The colour before
/// it is PREVIOUS, which for the first unit to blend is the primary
/// colour, so there PRIMARY_COLOR may be read too. [`direct_span`]
/// evaluates it straight from the filtered texels into the colour lanes,
/// without the texture-source and argument lanes that [`evaluate_span`]
/// goes through; units that are all direct are evaluated so one after
/// another.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Direct {
    terms: [Term; 4],
    scale: [f64; 4],
}

impl Direct {
    /// The term of each channel (R, G, B, A) and its scale, for
    /// [`super::env_fixed`].
    pub(crate) fn terms(&self) -> ([Term; 4], [f64; 4]) {
        (self.terms, self.scale)
    }

    /// The direct form of `k` on unit `unit` with a texture of base format
    /// `base`, when it has one: every argument the functions read is
    /// `TEXTURE` (this unit's) or `PREVIOUS` (and `PRIMARY_COLOR` where
    /// `first`, the first unit to blend) with a plain operand (for DOT3,
    /// `SRC_COLOR`), and a product or dot product has one argument of each.
    pub fn new(k: &Combiner, base: BaseFormat, unit: usize, first: bool) -> Option<Direct> {
        // An argument: Ok(texture-source component) or Err(colour component).
        let argument = |src: Source, op: Operand, c: usize| -> Option<Result<SourceComponent, usize>> {
            let component = match op {
                Operand::Color => c,
                Operand::Alpha => 3,
                Operand::OneMinusColor | Operand::OneMinusAlpha => return None,
            };
            match src {
                Source::Texture(n) if n == unit => Some(Ok(env::source_component(base, component))),
                Source::Previous => Some(Err(component)),
                Source::Primary if first => Some(Err(component)),
                _ => None,
            }
        };
        let term = |f: Func, src: &[Source; 3], op: &[Operand; 3], c: usize| -> Option<Term> {
            match f {
                Func::Replace => Some(match argument(src[0], op[0], c)? {
                    Ok(SourceComponent::Stored(k)) => Term::Texel(k),
                    Ok(fixed) => Term::Fixed(fixed),
                    Err(l) => Term::Primary(l),
                }),
                Func::Modulate => match (argument(src[0], op[0], c)?, argument(src[1], op[1], c)?) {
                    (Ok(SourceComponent::Stored(k)), Err(l)) | (Err(l), Ok(SourceComponent::Stored(k))) => Some(Term::Product(k, l)),
                    (Ok(fixed), Err(l)) | (Err(l), Ok(fixed)) => Some(Term::FixedProduct(fixed, l)),
                    _ => None,
                },
                _ => None,
            }
        };
        if matches!(k.rgb, Func::Dot3 | Func::Dot3Ext) {
            if k.op_rgb[..2] != [Operand::Color; 2] {
                return None;
            }
            // One argument of each kind; the order does not matter (a
            // product is commutative, bit for bit).
            match (argument(k.src_rgb[0], Operand::Color, 0)?, argument(k.src_rgb[1], Operand::Color, 0)?) {
                (Ok(_), Err(_)) | (Err(_), Ok(_)) => {}
                _ => return None,
            }
            let dot = Term::Dot3([0, 1, 2].map(|c| env::source_component(base, c)));
            let alpha = if k.dot3_alpha { dot } else { term(k.alpha, &k.src_alpha, &k.op_alpha, 3)? };
            // EXT dot3 results are never scaled, alpha included (as
            // `env::evaluate` has it).
            let scale = if k.rgb == Func::Dot3Ext { [1.0; 4] } else { [k.scale_rgb, k.scale_rgb, k.scale_rgb, k.scale_alpha] };
            return Some(Direct { terms: [dot, dot, dot, alpha], scale });
        }
        if k.dot3_alpha {
            return None;
        }
        let rgb = |c| term(k.rgb, &k.src_rgb, &k.op_rgb, c);
        Some(Direct {
            terms: [rgb(0)?, rgb(1)?, rgb(2)?, term(k.alpha, &k.src_alpha, &k.op_alpha, 3)?],
            scale: [k.scale_rgb, k.scale_rgb, k.scale_rgb, k.scale_alpha],
        })
    }
}

/// [`env::to_levels_on`] with its test of `s` taken out of the caller's
/// loop: `SNAP` is `s > 1` (for [`direct_span`]'s REPLACE into a colour
/// that is only rounded, false).
#[inline(always)]
fn level_of<const WIDE: bool, const SNAP: bool>(c: f64, s: f64) -> f64 {
    if SNAP { env::snap_to_level_on::<WIDE>(c * s) } else { c * s }
}

/// A texture-source component of texel `t` in units of `s` (table 3.21,
/// as [`env::texture_source`] gives it).
#[inline(always)]
fn source_value<const WIDE: bool>(c: SourceComponent, t: &[f64; 4], s: f64) -> f64 {
    match c {
        SourceComponent::Stored(k) => env::to_levels_on::<WIDE>(t[k.min(3)], s),
        SourceComponent::Zero => 0.0,
        SourceComponent::One => s,
    }
}

crate::cpu::multiversioned! {
    /// [`texture_source_span`] and then [`evaluate_span`] of a [`Direct`]
    /// combiner for the first `len` fragments, with `color` as both the
    /// colour before the unit and the result: each element goes through the same
    /// `f64` operations as there (a product is commutative, bit for bit),
    /// channel by channel. RGB is written before alpha, the only primary
    /// component that an RGB term of another channel may read.
    ///
    /// `rounded`: the caller only rounds the result to the nearest level
    /// (an 8-bit colour buffer's conversion, with nothing in between). A
    /// unit whose every term is its texel or the primary colour (REPLACE)
    /// then skips the snap of its texels to the levels they stand for
    /// ([`env::to_levels`]): it moves a value only to its nearest integer,
    /// and by under 1/1000 (4/1000 scaled), so the rounding gives the same
    /// level either way; the values handed on differ from the generic
    /// path's only there, by that much.
    pub fn direct_span(d: &Direct, texels: &[[f64; 4]], s: f64, rescale: Rescale, len: usize, compact: Compact, rounded: bool, color: &mut Lanes) {
        use Term::{Primary as P, Texel as T};
        let texel_only = matches!(d.terms, [T(0), T(1), T(2), T(3)] | [T(0), T(1), T(2), P(3)]);
        let snap = s > 1.0 && !(rounded && texel_only);
        match rescale {
            Rescale::Divide => direct_span_by::<WIDE>(d, texels, s, snap, len, compact, color, |x| Rescale::Divide.of(x, s)),
            Rescale::Multiply(r) => direct_span_by::<WIDE>(d, texels, s, snap, len, compact, color, |x| Rescale::Multiply(r).of(x, s)),
        }
    }
}

/// [`direct_span`] with the rescaling `by` ([`Rescale::of`]) and texels
/// snapped to levels or not (`snap`: `s > 1`, unless `direct_span` found
/// the snap unneeded): in one pass over the fragments where each channel
/// reads its own components (the classic modes on RGBA and RGB textures),
/// else channel by channel.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn direct_span_by<const WIDE: bool>(d: &Direct, texels: &[[f64; 4]], s: f64, snap: bool, len: usize, compact: Compact, color: &mut Lanes, by: impl Fn(f64) -> f64) {
    // The test of `s` in `to_levels` taken out of the loop, and which of
    // the colour's channels are compact.
    const NONE: u8 = Compact::None as u8;
    const ALPHA: u8 = Compact::Alpha as u8;
    const ALL: u8 = Compact::All as u8;
    match (snap, compact) {
        (true, Compact::None) => direct_span_of::<WIDE, true, NONE>(d, texels, s, len, color, by),
        (true, Compact::Alpha) => direct_span_of::<WIDE, true, ALPHA>(d, texels, s, len, color, by),
        (true, Compact::All) => direct_span_of::<WIDE, true, ALL>(d, texels, s, len, color, by),
        (false, Compact::None) => direct_span_of::<WIDE, false, NONE>(d, texels, s, len, color, by),
        (false, Compact::Alpha) => direct_span_of::<WIDE, false, ALPHA>(d, texels, s, len, color, by),
        (false, Compact::All) => direct_span_of::<WIDE, false, ALL>(d, texels, s, len, color, by),
    }
}

/// Which channels of the colour before a [`Direct`] unit are compact (held
/// in fragment 0's lane only), for [`direct_span`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Compact {
    None,
    Alpha,
    All,
}

/// [`direct_span_by`] with texels snapped to levels (`SNAP`) or not, and a colour whose
/// channels are held in each lane or, as `COMPACT` (a [`Compact`]) says,
/// in fragment 0's.
#[inline(always)]
fn direct_span_of<const WIDE: bool, const SNAP: bool, const COMPACT: u8>(d: &Direct, texels: &[[f64; 4]], s: f64, len: usize, color: &mut Lanes, by: impl Fn(f64) -> f64) {
    use Term::{Primary as P, Product as M, Texel as T};
    match d.terms {
        [M(0, 0), M(1, 1), M(2, 2), M(3, 3)] => own_components::<WIDE, SNAP, COMPACT, PRODUCT, PRODUCT>(d, texels, s, len, color, by),
        [M(0, 0), M(1, 1), M(2, 2), P(3)] => own_components::<WIDE, SNAP, COMPACT, PRODUCT, PRIMARY>(d, texels, s, len, color, by),
        [T(0), T(1), T(2), T(3)] => own_components::<WIDE, SNAP, COMPACT, TEXEL, TEXEL>(d, texels, s, len, color, by),
        [T(0), T(1), T(2), P(3)] => own_components::<WIDE, SNAP, COMPACT, TEXEL, PRIMARY>(d, texels, s, len, color, by),
        [Term::Dot3(parts), ..] => {
            // The texel's red, green and blue as stored (RGB, RGBA) or its
            // one stored component thrice (luminance, intensity): constant
            // indices in the loop, which then vectorises.
            use SourceComponent::Stored as S;
            match parts {
                [S(0), S(1), S(2)] => dot3_components::<WIDE, SNAP, COMPACT, OWN>(d, parts, texels, s, len, color, by),
                [S(0), S(0), S(0)] => dot3_components::<WIDE, SNAP, COMPACT, FIRST>(d, parts, texels, s, len, color, by),
                _ => dot3_components::<WIDE, SNAP, COMPACT, ANY>(d, parts, texels, s, len, color, by),
            }
        }
        _ => by_channel::<WIDE, COMPACT>(d, texels, s, len, color, by),
    }
}

/// Which texel components a DOT3 unit reads, as const-generic parameters
/// of [`dot3_components`]: stored red, green and blue; stored component 0
/// for all three; any (one by one).
const OWN: u8 = 0;
const FIRST: u8 = 1;
const ANY: u8 = 2;

/// The kinds of [`Term`] as const-generic parameters of [`own_components`].
const TEXEL: u8 = 0;
const PRIMARY: u8 = 1;
const PRODUCT: u8 = 2;

/// [`direct_span_by`] where channel c's term reads texel and colour
/// component c, of kind `RGB` for red, green and blue and `ALPHA` for
/// alpha (`SNAP` and `COMPACT` as for [`direct_span_of`]): all
/// four channels of a fragment in one iteration, so that the texels'
/// components load together.
#[inline(always)]
fn own_components<const WIDE: bool, const SNAP: bool, const COMPACT: u8, const RGB: u8, const ALPHA: u8>(
    d: &Direct,
    texels: &[[f64; 4]],
    s: f64,
    len: usize,
    color: &mut Lanes,
    by: impl Fn(f64) -> f64,
) {
    let n = len.min(texels.len()).min(SPAN_MAX);
    let [r, g, b, a] = color;
    let first = [r[0], g[0], b[0], a[0]];
    // Zipped, not indexed: with an index, the compact shapes kept a bounds
    // check and were vectorised across a texel's four channels instead of
    // across fragments (a third of this function's time in the textured
    // fill, whose colour has a compact alpha).
    let mut unread = [std::mem::MaybeUninit::<f64>::uninit(); SPAN_MAX];
    let lanes = r[..n].iter_mut().zip(&mut g[..n]).zip(&mut b[..n]).zip(&mut a[..n]);
    for ((t, (((r, g), b), a)), u) in texels[..n].iter().zip(lanes).zip(&mut unread[..n]) {
        // Each texel read whole ([`read_whole`]).
        if ALPHA == PRIMARY {
            u.write(t[3]);
        }
        // The colour before the unit at this fragment.
        let p = match COMPACT {
            0 => [*r, *g, *b, *a],
            1 => [*r, *g, *b, first[3]],
            _ => first,
        };
        *r = own_term::<WIDE, SNAP, RGB>(t[0], p[0], s, d.scale[0], &by);
        *g = own_term::<WIDE, SNAP, RGB>(t[1], p[1], s, d.scale[1], &by);
        *b = own_term::<WIDE, SNAP, RGB>(t[2], p[2], s, d.scale[2], &by);
        *a = own_term::<WIDE, SNAP, ALPHA>(t[3], p[3], s, d.scale[3], &by);
    }
    read_whole(&unread);
}

/// Where a loop over texels reads only three of each one's four
/// components, the fourth is written to a scratch lane handed here: a
/// loop that reads three of every four values must end in scalar
/// iterations (as many as a vector holds, at least one, since its vectors
/// may not read past the last texel's third), which on the DOT3 scene's
/// short spans were a third of [`direct_span`]'s time. With the whole
/// texel read, a span rounded up to whole vectors has no scalar tail.
#[inline(always)]
fn read_whole(unread: &[std::mem::MaybeUninit<f64>; SPAN_MAX]) {
    std::hint::black_box(unread);
}

/// One channel of [`own_components`]: the term of kind `KIND` of texel
/// component `t` and colour component `p`, scaled and clamped. A function,
/// not a closure, so that it is always inlined into the loop (and compiled
/// with its target features).
#[inline(always)]
fn own_term<const WIDE: bool, const SNAP: bool, const KIND: u8>(t: f64, p: f64, s: f64, scale: f64, by: &impl Fn(f64) -> f64) -> f64 {
    let level = level_of::<WIDE, SNAP>(t, s);
    let x = match KIND {
        TEXEL => level,
        PRIMARY => p,
        _ => by(level * p),
    };
    (x * scale).max(0.0).min(s)
}

/// [`direct_span_by`] for a DOT3 unit ([`Term::Dot3`] in red, green and
/// blue, with the texture-source components `parts`): per fragment the
/// dot product of the texel and the colour before the unit,
/// Σ(2t − s)(2p − s) from red to blue, rescaled, scaled and clamped, into
/// red, green and blue (and alpha for DOT3_RGBA); any other alpha term
/// after it ([`channel`]), which reads only alpha. A compact colour
/// (`COMPACT` as for [`direct_span_of`]) is read from fragment 0.
/// `PARTS` says which components `parts` are: [`OWN`] (stored red, green,
/// blue), [`FIRST`] (stored component 0 thrice) or [`ANY`]; `SNAP`: `s > 1`.
#[inline(always)]
fn dot3_components<const WIDE: bool, const SNAP: bool, const COMPACT: u8, const PARTS: u8>(d: &Direct, parts: [SourceComponent; 3], texels: &[[f64; 4]], s: f64, len: usize, color: &mut Lanes, by: impl Fn(f64) -> f64) {
    let n = len.min(texels.len()).min(SPAN_MAX);
    let alpha_dot = matches!(d.terms[3], Term::Dot3(_));
    // A compact alpha and an alpha term that reads no texel (the DOT3_RGB
    // default, the constant one times the colour's alpha): the same result
    // in every lane, evaluated once.
    let uniform_alpha = COMPACT != 0 && matches!(d.terms[3], Term::Fixed(_) | Term::FixedProduct(_, 3) | Term::Primary(3));
    let [r, g, b, a] = color;
    let first = [r[0], g[0], b[0], a[0]];
    if COMPACT != 0 {
        // The alpha term reads every lane. (Where it is uniform, only the
        // first; the fill keeps the loop below vectorised, which without
        // it was compiled lane by lane.)
        a[..n].fill(first[3]);
    }
    let (sr, sa) = (d.scale[0], d.scale[3]);
    let mut unread = [std::mem::MaybeUninit::<f64>::uninit(); SPAN_MAX];
    let lanes = r[..n].iter_mut().zip(&mut g[..n]).zip(&mut b[..n]).zip(&mut a[..n]);
    for ((t, (((r, g), b), a)), u) in texels[..n].iter().zip(lanes).zip(&mut unread[..n]) {
        // Each texel read whole ([`read_whole`]).
        u.write(t[3]);
        let p = if COMPACT == 2 { [first[0], first[1], first[2]] } else { [*r, *g, *b] };
        let level = |c: f64| level_of::<WIDE, SNAP>(c, s);
        let x = match PARTS {
            OWN => [level(t[0]), level(t[1]), level(t[2])],
            FIRST => [level(t[0]); 3],
            _ => parts.map(|c| source_value::<WIDE>(c, t, s)),
        };
        let mut sum = 0.0;
        for c in 0..3 {
            sum += (2.0 * x[c] - s) * (2.0 * p[c] - s);
        }
        let dot = by(sum);
        let rgb = (dot * sr).max(0.0).min(s);
        (*r, *g, *b) = (rgb, rgb, rgb);
        if alpha_dot {
            *a = (dot * sa).max(0.0).min(s);
        }
    }
    read_whole(&unread);
    if uniform_alpha {
        // Fragment 0's lane holds the compact alpha, which the loop above
        // left as it was.
        channel::<WIDE>(d, 3, texels, s, 1, color, &by);
        let v = color[3][0];
        color[3][..n].fill(v);
    } else if !alpha_dot {
        channel::<WIDE>(d, 3, texels, s, n, color, &by);
    }
}

/// [`direct_span_by`] for any terms but DOT3, channel by channel (RGB
/// before alpha; `COMPACT` as for [`direct_span_of`]).
#[inline(always)]
fn by_channel<const WIDE: bool, const COMPACT: u8>(d: &Direct, texels: &[[f64; 4]], s: f64, len: usize, color: &mut Lanes, by: impl Fn(f64) -> f64) {
    let n = len.min(texels.len()).min(SPAN_MAX);
    if COMPACT != 0 {
        // The rare shapes take the colour expanded.
        let from = if COMPACT == 1 { 3 } else { 0 };
        for lane in &mut color[from..] {
            let v = lane[0];
            lane[..n].fill(v);
        }
    }
    for c in 0..4 {
        channel::<WIDE>(d, c, texels, s, n, color, &by);
    }
}

/// Channel `c` of a [`Direct`] unit's result for the first `n` fragments
/// of an expanded colour, in place: its term (never DOT3, which
/// [`dot3_components`] takes), scaled and clamped.
#[inline(always)]
fn channel<const WIDE: bool>(d: &Direct, c: usize, texels: &[[f64; 4]], s: f64, n: usize, color: &mut Lanes, by: &impl Fn(f64) -> f64) {
    let n = n.min(texels.len()).min(SPAN_MAX);
    let texels = &texels[..n];
    let c = c.min(3);
    let level = |c: f64| env::to_levels_on::<WIDE>(c, s);
    let scale = d.scale[c];
    let clamp = |x: f64| (x * scale).max(0.0).min(s);
    match d.terms[c] {
        Term::Texel(k) => {
            let k = k.min(3);
            for (o, t) in color[c][..n].iter_mut().zip(texels) {
                *o = clamp(level(t[k]));
            }
        }
        Term::Fixed(part) => {
            let v = clamp(source_value::<WIDE>(part, &[0.0; 4], s));
            color[c][..n].fill(v);
        }
        Term::Primary(l) => match primary_lane(color, c, l) {
            (out, None) => out[..n].iter_mut().for_each(|o| *o = clamp(*o)),
            (out, Some(p)) => {
                for (o, &p) in out[..n].iter_mut().zip(&p[..n]) {
                    *o = clamp(p);
                }
            }
        },
        Term::Product(k, l) => {
            let k = k.min(3);
            match primary_lane(color, c, l) {
                (out, None) => {
                    for (o, t) in out[..n].iter_mut().zip(texels) {
                        *o = clamp(by(level(t[k]) * *o));
                    }
                }
                (out, Some(p)) => {
                    for ((o, &p), t) in out[..n].iter_mut().zip(&p[..n]).zip(texels) {
                        *o = clamp(by(level(t[k]) * p));
                    }
                }
            }
        }
        Term::FixedProduct(part, l) => {
            let v = source_value::<WIDE>(part, &[0.0; 4], s);
            match primary_lane(color, c, l) {
                (out, None) => out[..n].iter_mut().for_each(|o| *o = clamp(by(v * *o))),
                (out, Some(p)) => {
                    for (o, &p) in out[..n].iter_mut().zip(&p[..n]) {
                        *o = clamp(by(v * p));
                    }
                }
            }
        }
        // Not reached: a DOT3 unit goes to `dot3_components`, whose alpha
        // term is never DOT3 when it calls this. Left as it is.
        Term::Dot3(_) => {}
    }
}

/// Channel `c`'s lane to write, and primary component `l`'s lane to read
/// when it is another one (`None`: the channel reads its own lane), as
/// slices the compiler knows to be apart.
#[inline(always)]
fn primary_lane(color: &mut Lanes, c: usize, l: usize) -> (&mut Lane, Option<&Lane>) {
    let (c, l) = (c.min(3), l.min(3));
    if c == l {
        return (&mut color[c], None);
    }
    let (lo, hi) = color.split_at_mut(c.max(l));
    if c < l { (&mut lo[c], Some(&hi[0])) } else { (&mut hi[0], Some(&lo[l])) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::*;

    /// REPLACE on an RGBA texture as the unit's direct form.
    fn replace() -> Direct {
        let env = env::TexEnv { mode: GL_REPLACE, ..Default::default() };
        let k = env::Combiner::new(&env, BaseFormat::Rgba, 0);
        Direct::new(&k, BaseFormat::Rgba, 0, true).expect("REPLACE has a direct form")
    }

    /// Texels as an 8-bit image's `f32` components give them, and filtered
    /// values between levels, near halves and within the snap of a level.
    fn texels() -> Vec<[f64; 4]> {
        let mut next = 0x2545_F491_4F6C_DD1Du64;
        (0..SPAN_MAX)
            .map(|i| {
                [0, 1, 2, 3].map(|c| {
                    next ^= next << 13;
                    next ^= next >> 7;
                    next ^= next << 17;
                    let level = (next % 256) as f64;
                    let offset = [0.0, 0.0004, -0.0009, 0.4999, 0.5001, 0.25][(i + c) % 6];
                    let v = if offset == 0.0 { (level as f32 / 255.0) as f64 } else { ((level + offset) / 255.0).min(1.0) };
                    v.max(0.0)
                })
            })
            .collect()
    }

    #[test]
    fn replace_into_a_rounded_colour_skips_the_snap_and_rounds_to_the_same_bytes() {
        let (d, t) = (replace(), texels());
        let run = |rounded: bool| {
            let mut colour: Lanes = [[0.5; SPAN_MAX]; 4];
            direct_span(&d, &t, 255.0, Rescale::new(255.0, false), SPAN_MAX, Compact::None, rounded, &mut colour);
            colour
        };
        let (exact, rounded) = (run(false), run(true));
        let mut differ = 0;
        for c in 0..4 {
            for i in 0..SPAN_MAX {
                let (a, b) = (exact[c][i], rounded[c][i]);
                assert_eq!(crate::fragment::rgba8::to_u8(a), crate::fragment::rgba8::to_u8(b), "channel {c}, fragment {i}: {a} against {b}");
                assert!((a - b).abs() < 1e-3);
                differ += (a != b) as usize;
            }
        }
        // The snapped values (levels within 1/1000) come out unsnapped.
        assert!(differ > 0, "the rounded form snapped too");
    }

    #[test]
    fn a_product_is_snapped_even_into_a_rounded_colour() {
        let env = env::TexEnv { mode: GL_MODULATE, ..Default::default() };
        let k = env::Combiner::new(&env, BaseFormat::Rgba, 0);
        let d = Direct::new(&k, BaseFormat::Rgba, 0, true).expect("MODULATE has a direct form");
        let t = texels();
        let run = |rounded: bool| {
            let mut colour: Lanes = [[127.0; SPAN_MAX]; 4];
            direct_span(&d, &t, 255.0, Rescale::new(255.0, false), SPAN_MAX, Compact::None, rounded, &mut colour);
            colour.map(|c| c.map(f64::to_bits))
        };
        assert_eq!(run(false), run(true));
    }

    /// The caller rounds a span up to whole vectors
    /// (`fragment::texturing`'s `direct_into_colour`): the lanes past its
    /// end, whatever they hold, change no bit of its fragments' results.
    #[test]
    fn lanes_past_the_span_change_no_bit_of_its_fragments() {
        let dot3 = env::TexEnv { mode: GL_COMBINE, combine_rgb: GL_DOT3_RGB_EXT, source_rgb: [GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT], ..Default::default() };
        let modulate = env::TexEnv { mode: GL_MODULATE, ..Default::default() };
        let replace = env::TexEnv { mode: GL_REPLACE, ..Default::default() };
        let t = texels();
        for (env, base) in [(dot3, BaseFormat::Rgb), (modulate.clone(), BaseFormat::Rgb), (modulate, BaseFormat::Rgba), (replace, BaseFormat::Rgb)] {
            let k = env::Combiner::new(&env, base, 0);
            let d = Direct::new(&k, base, 0, true).expect("a direct form");
            for compact in [Compact::None, Compact::Alpha, Compact::All] {
                for len in 1..=SPAN_MAX {
                    let run = |n: usize, past: f64| {
                        let mut texels = t.clone();
                        texels[len..].fill([past; 4]);
                        let mut colour: Lanes = [0, 1, 2, 3].map(|c| std::array::from_fn(|i| if i < len { (37 * i + 11 * c) as f64 % 256.0 } else { past }));
                        direct_span(&d, &texels, 255.0, Rescale::new(255.0, false), n, compact, true, &mut colour);
                        colour.map(|c| c[..len].iter().map(|v| v.to_bits()).collect::<Vec<_>>())
                    };
                    let whole = crate::fragment::padded(len);
                    let exact = run(len, 0.0);
                    for past in [f64::NAN, -1e300, 3.0e-310, f64::INFINITY] {
                        assert_eq!(run(whole, past), exact, "{:?} on {base:?}, {compact:?}, {len} fragments, {past} past them", env.mode);
                    }
                }
            }
        }
    }
}
