//! Texture environments (GL 1.5 §3.8.13; ARB/EXT_texture_env_combine,
//! ARB/EXT_texture_env_dot3, ARB_texture_env_crossbar): how a unit combines
//! its texel with the incoming fragment colour.
//!
//! Takes: the unit's environment state, the base format of its texture,
//! the fragment's primary colour, the previous unit's result, and the
//! texels of every unit (for crossbar sources). Hands on: the unit's
//! result colour.
//!
//! The five classic modes (MODULATE, DECAL, REPLACE, BLEND, ADD) are
//! normalised per base format into [`Combiner`] descriptions (tables 3.22 and
//! 3.23), so one combine evaluation serves every mode. Arithmetic is in
//! units of the colour buffer's levels (`S` = 255 for 8-bit buffers, see
//! [`crate::vertex::derived::Derived::color_scale`]): with 8-bit inputs the
//! operands are exact integers and halfway results (`ADD_SIGNED` of 64 and
//! 64 is 0.5 level) come out as real arithmetic gives them. The products
//! come back to units of `S` through [`Rescale`]: a division, rounded once,
//! in the reference mode; by default a multiplication by `1/S`, which is
//! several times faster and within two ulps of it, and gives the same
//! 8-bit colours wherever the inputs are levels (see [`Rescale`]).

use super::BaseFormat;
use crate::ffi::enums::*;
use crate::ffi::ext_enums::*;
use crate::ffi::types::GLenum;
use crate::state::transform::MAX_TEXTURE_UNITS;
use crate::state::GlResult;

/// The environment of one texture unit (table 6.19 and the combine state).
#[derive(Clone, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: GLenum,
    pub color: [f32; 4],
    pub combine_rgb: GLenum,
    pub combine_alpha: GLenum,
    pub source_rgb: [GLenum; 3],
    pub source_alpha: [GLenum; 3],
    pub operand_rgb: [GLenum; 3],
    pub operand_alpha: [GLenum; 3],
    pub rgb_scale: f32,
    pub alpha_scale: f32,
    /// `GL_TEXTURE_FILTER_CONTROL`'s `GL_TEXTURE_LOD_BIAS` (GL 1.4).
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: GL_MODULATE,
            color: [0.0; 4],
            combine_rgb: GL_MODULATE,
            combine_alpha: GL_MODULATE,
            source_rgb: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            source_alpha: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            operand_rgb: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

fn is_source(v: GLenum) -> bool {
    matches!(v, GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS)
        || (GL_TEXTURE0..GL_TEXTURE0 + MAX_TEXTURE_UNITS as GLenum).contains(&v)
}

fn scale_value(v: f32) -> GlResult<f32> {
    if v == 1.0 || v == 2.0 || v == 4.0 {
        Ok(v)
    } else {
        Err(GL_INVALID_VALUE)
    }
}

impl TexEnv {
    /// `glTexEnv(GL_TEXTURE_ENV, pname, param)` for the single-valued
    /// parameters; enums may come as floats (`glTexEnvf`), as the lecture
    /// passes them.
    pub fn set(&mut self, pname: GLenum, param: f64) -> GlResult {
        let e = if param >= 0.0 && param.fract() == 0.0 && param <= u32::MAX as f64 { param as GLenum } else { 0 };
        match pname {
            GL_TEXTURE_ENV_MODE => {
                if !matches!(e, GL_MODULATE | GL_DECAL | GL_BLEND | GL_REPLACE | GL_ADD | GL_COMBINE) {
                    return Err(GL_INVALID_ENUM);
                }
                self.mode = e;
            }
            GL_COMBINE_RGB => {
                if !matches!(
                    e,
                    GL_REPLACE
                        | GL_MODULATE
                        | GL_ADD
                        | GL_ADD_SIGNED
                        | GL_INTERPOLATE
                        | GL_SUBTRACT
                        | GL_DOT3_RGB
                        | GL_DOT3_RGBA
                        | GL_DOT3_RGB_EXT
                        | GL_DOT3_RGBA_EXT
                ) {
                    return Err(GL_INVALID_ENUM);
                }
                self.combine_rgb = e;
            }
            GL_COMBINE_ALPHA => {
                if !matches!(e, GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED | GL_INTERPOLATE | GL_SUBTRACT) {
                    return Err(GL_INVALID_ENUM);
                }
                self.combine_alpha = e;
            }
            GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB => {
                if !is_source(e) {
                    return Err(GL_INVALID_ENUM);
                }
                self.source_rgb[(pname - GL_SOURCE0_RGB) as usize] = e;
            }
            GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA => {
                if !is_source(e) {
                    return Err(GL_INVALID_ENUM);
                }
                self.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize] = e;
            }
            GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB => {
                if !matches!(e, GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR | GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA) {
                    return Err(GL_INVALID_ENUM);
                }
                self.operand_rgb[(pname - GL_OPERAND0_RGB) as usize] = e;
            }
            GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA => {
                if !matches!(e, GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA) {
                    return Err(GL_INVALID_ENUM);
                }
                self.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize] = e;
            }
            GL_RGB_SCALE => self.rgb_scale = scale_value(param as f32)?,
            GL_ALPHA_SCALE => self.alpha_scale = scale_value(param as f32)?,
            _ => return Err(GL_INVALID_ENUM),
        }
        Ok(())
    }

    /// `glGetTexEnv(GL_TEXTURE_ENV, pname)`: the value as a float and
    /// whether it is a colour (for the integer conversion of §6.1.2).
    pub fn get(&self, pname: GLenum) -> GlResult<Vec<f64>> {
        let one = |v: GLenum| Ok(vec![v as f64]);
        match pname {
            GL_TEXTURE_ENV_MODE => one(self.mode),
            GL_TEXTURE_ENV_COLOR => Ok(self.color.iter().map(|&c| c as f64).collect()),
            GL_COMBINE_RGB => one(self.combine_rgb),
            GL_COMBINE_ALPHA => one(self.combine_alpha),
            GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB => one(self.source_rgb[(pname - GL_SOURCE0_RGB) as usize]),
            GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA => one(self.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize]),
            GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB => one(self.operand_rgb[(pname - GL_OPERAND0_RGB) as usize]),
            GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA => {
                one(self.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize])
            }
            GL_RGB_SCALE => Ok(vec![self.rgb_scale as f64]),
            GL_ALPHA_SCALE => Ok(vec![self.alpha_scale as f64]),
            _ => Err(GL_INVALID_ENUM),
        }
    }
}

/// A combine function (table 3.24).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    /// `DOT3_RGB(A)` of GL 1.3 / ARB: scaled by RGB_SCALE / ALPHA_SCALE.
    Dot3,
    /// `DOT3_RGB(A)_EXT`: never scaled.
    Dot3Ext,
}

/// Where an argument comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The texel of texture unit `n` (TEXTURE is the unit's own).
    Texture(usize),
    Constant,
    Primary,
    Previous,
}

/// How an argument is taken from its source (table 3.25).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    Color,
    OneMinusColor,
    Alpha,
    OneMinusAlpha,
}

/// One unit's texture function as a combiner: everything evaluation needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combiner {
    pub rgb: Func,
    pub alpha: Func,
    pub src_rgb: [Source; 3],
    pub op_rgb: [Operand; 3],
    pub src_alpha: [Source; 3],
    pub op_alpha: [Operand; 3],
    pub scale_rgb: f64,
    pub scale_alpha: f64,
    /// DOT3_RGBA: the dot product is the alpha result too.
    pub dot3_alpha: bool,
    pub constant: [f32; 4],
}

fn func_of(e: GLenum) -> Func {
    match e {
        GL_REPLACE => Func::Replace,
        GL_ADD => Func::Add,
        GL_ADD_SIGNED => Func::AddSigned,
        GL_INTERPOLATE => Func::Interpolate,
        GL_SUBTRACT => Func::Subtract,
        GL_DOT3_RGB | GL_DOT3_RGBA => Func::Dot3,
        GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT => Func::Dot3Ext,
        _ => Func::Modulate,
    }
}

fn source_of(e: GLenum, unit: usize) -> Source {
    match e {
        GL_CONSTANT => Source::Constant,
        GL_PRIMARY_COLOR => Source::Primary,
        GL_PREVIOUS => Source::Previous,
        GL_TEXTURE => Source::Texture(unit),
        t => Source::Texture((t - GL_TEXTURE0) as usize),
    }
}

fn operand_of(e: GLenum) -> Operand {
    match e {
        GL_ONE_MINUS_SRC_COLOR => Operand::OneMinusColor,
        GL_SRC_ALPHA => Operand::Alpha,
        GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusAlpha,
        _ => Operand::Color,
    }
}

impl Combiner {
    /// The combiner for unit `unit`'s environment with a texture of base
    /// format `base`: COMBINE as set, the classic modes by tables 3.22/3.23
    /// (the modes the tables leave undefined, DECAL on A/L/LA/I, pass the
    /// fragment colour through).
    pub fn new(env: &TexEnv, base: BaseFormat, unit: usize) -> Combiner {
        use BaseFormat as B;
        use Func::*;
        use Source::*;
        let t = Texture(unit);
        let k = |rgb: Func, src_rgb: [Source; 3], op_rgb: [Operand; 3], alpha: Func, src_alpha: [Source; 3]| Combiner {
            rgb,
            alpha,
            src_rgb,
            op_rgb,
            src_alpha,
            op_alpha: [Operand::Alpha; 3],
            scale_rgb: 1.0,
            scale_alpha: 1.0,
            dot3_alpha: false,
            constant: env.color,
        };
        let col = [Operand::Color; 3];
        // Argument lists of the shapes the tables use.
        let fragment = [Previous; 3];
        let texel = [t; 3];
        let fragment_texel = [Previous, t, t];
        // BLEND: Cc·Ct + Cf·(1 − Ct) is INTERPOLATE(Cc, Cf, Ct).
        let blend = [Constant, Previous, t];
        let has_alpha = matches!(base, B::Alpha | B::LuminanceAlpha | B::Intensity | B::Rgba);
        let has_color = base != B::Alpha;
        // The alpha of MODULATE, BLEND and ADD: Af·At where the texture has
        // alpha, else Af.
        let (mod_alpha, mod_alpha_src) = if has_alpha { (Modulate, fragment_texel) } else { (Replace, fragment) };
        match env.mode {
            GL_COMBINE => Combiner {
                rgb: func_of(env.combine_rgb),
                alpha: func_of(env.combine_alpha),
                src_rgb: env.source_rgb.map(|s| source_of(s, unit)),
                op_rgb: env.operand_rgb.map(operand_of),
                src_alpha: env.source_alpha.map(|s| source_of(s, unit)),
                op_alpha: env.operand_alpha.map(operand_of),
                scale_rgb: env.rgb_scale as f64,
                scale_alpha: env.alpha_scale as f64,
                dot3_alpha: matches!(env.combine_rgb, GL_DOT3_RGBA | GL_DOT3_RGBA_EXT),
                constant: env.color,
            },
            GL_REPLACE => k(
                Replace,
                if has_color { texel } else { fragment },
                col,
                Replace,
                if has_alpha { texel } else { fragment },
            ),
            GL_MODULATE => k(if has_color { Modulate } else { Replace }, if has_color { fragment_texel } else { fragment }, col, mod_alpha, mod_alpha_src),
            GL_ADD => match base {
                B::Intensity => k(Add, fragment_texel, col, Add, fragment_texel),
                _ => k(if has_color { Add } else { Replace }, if has_color { fragment_texel } else { fragment }, col, mod_alpha, mod_alpha_src),
            },
            GL_DECAL => match base {
                B::Rgb => k(Replace, texel, col, Replace, fragment),
                // Cf·(1 − At) + Ct·At is INTERPOLATE(Ct, Cf, At).
                B::Rgba => k(Interpolate, [t, Previous, t], [Operand::Color, Operand::Color, Operand::Alpha], Replace, fragment),
                _ => k(Replace, fragment, col, Replace, fragment),
            },
            // GL_BLEND
            _ => match base {
                B::Alpha => k(Replace, fragment, col, Modulate, fragment_texel),
                // Af·(1 − It) + Ac·It for alpha as well.
                B::Intensity => k(Interpolate, blend, col, Interpolate, blend),
                _ => k(Interpolate, blend, col, mod_alpha, mod_alpha_src),
            },
        }
    }

    /// Whether the combiner reads texture unit `n`'s texel.
    pub fn reads_texture(&self, n: usize) -> bool {
        self.src_rgb.iter().chain(&self.src_alpha).any(|s| *s == Source::Texture(n))
    }
}

/// Where component `c` (3 is alpha) of a texture source colour comes from
/// by base format (table 3.21 of GL 1.5): ALPHA (0, 0, 0, A); LUMINANCE
/// (L, L, L, 1); LUMINANCE_ALPHA (L, L, L, A); INTENSITY (I, I, I, I); RGB
/// (R, G, B, 1); RGBA as stored. L, I and D are stored as component 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SourceComponent {
    /// The stored texel's component.
    Stored(usize),
    Zero,
    /// Full intensity (1).
    One,
}

pub fn source_component(base: BaseFormat, c: usize) -> SourceComponent {
    use SourceComponent::*;
    let alpha = c >= 3;
    match base {
        BaseFormat::Rgba => Stored(c.min(3)),
        BaseFormat::Rgb => if alpha { One } else { Stored(c) },
        BaseFormat::Alpha => if alpha { Stored(3) } else { Zero },
        BaseFormat::Luminance | BaseFormat::DepthComponent => if alpha { One } else { Stored(0) },
        BaseFormat::LuminanceAlpha => if alpha { Stored(3) } else { Stored(0) },
        BaseFormat::Intensity => Stored(0),
    }
}

/// The texture source colour of a texel by base format
/// ([`source_component`], table 3.21). `s` is the number of levels of full
/// intensity (1 for float buffers); an 8-bit texel enters as exactly its k
/// (see `to_levels`).
pub fn texture_source(texel: [f64; 4], base: BaseFormat, s: f64) -> [f64; 4] {
    let v = [to_levels(texel[0], s), to_levels(texel[1], s), to_levels(texel[2], s), to_levels(texel[3], s)];
    [0, 1, 2, 3].map(|c| match source_component(base, c) {
        SourceComponent::Stored(k) => v[k],
        SourceComponent::Zero => 0.0,
        SourceComponent::One => s,
    })
}

/// A normalised colour in units of `s` levels. A value that the `f32`
/// representation of a fixed-point level `k/s` gives (within 1/1000 of a
/// level) is that level exactly, so 8-bit texels and constants enter the
/// combiners as the integers they stand for; filtered values between levels
/// are kept as they are.
///
/// The level is `x` rounded to an integer by `x + c − c` with `c = ±2⁵²`
/// of x's sign (to nearest, exact for |x| < 2⁵¹): where x lies within
/// 1/1000 of an integer that is the integer `⌊x + ½⌋` names, and anywhere
/// else (halfway, or |x| ≥ 2⁵¹ where both are x or an integer off by at
/// least ½) the result is x either way; the test below checks it against
/// the `⌊x + ½⌋` form.
#[inline(always)]
pub(crate) fn to_levels(c: f64, s: f64) -> f64 {
    to_levels_on::<false>(c, s)
}

/// [`to_levels`] where the caller may be a wide copy of a multiversioned
/// loop (`WIDE`): there the nearest integer is SSE4.1's one round
/// instruction (`round_ties_even`, which vectorises), in the baseline copy
/// the `x + c − c` form. They differ only where |x| ≥ 2⁵¹ or x is not
/// finite, and there the result is x either way, and in the sign of a
/// zero, which the `+ 0.0` mends (checked below).
#[inline(always)]
pub(crate) fn to_levels_on<const WIDE: bool>(c: f64, s: f64) -> f64 {
    if s > 1.0 { snap_to_level_on::<WIDE>(c * s) } else { c * s }
}

/// The level `x` stands for where it lies within 1/1000 of one, else `x`:
/// [`to_levels_on`] of a colour already multiplied by `s > 1`. Loops over
/// many values test `s` once and call this.
#[inline(always)]
pub(crate) fn snap_to_level_on<const WIDE: bool>(x: f64) -> f64 {
    let k = if WIDE {
        // `+ 0.0`: a zero is +0 as `x + c − c` gives it.
        x.round_ties_even() + 0.0
    } else {
        let big = 4_503_599_627_370_496.0f64.copysign(x);
        (x + big) - big
    };
    if (x - k).abs() < 1e-3 { k } else { x }
}

/// How MODULATE, INTERPOLATE and DOT3 bring their products back to units
/// of `s` (table 3.24 in normalised units has no such step).
///
/// `Multiply` by the rounded `1/s` differs from the once-rounded quotient
/// by at most two ulps (2⁻⁵² relative). Where the operands are levels (8-bit
/// texels, constants, colours), every such result is an integer over `s` (an
/// odd 255 for 8-bit buffers) or, after a second unit, over `s²`, so it lies
/// at least `1/(2s²)` from any halfway point between levels, where the
/// final rounding could notice: both forms give the same 8-bit colour. The
/// bench's error column, against the reference mode's `Divide`, measures
/// it for the other inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rescale {
    /// `x / s`, rounded once (the reference mode).
    Divide,
    /// `x · r` with `r` the rounded `1/s`.
    Multiply(f64),
}

impl Rescale {
    /// `Divide` when `exact`, else `Multiply(1/s)`.
    pub fn new(s: f64, exact: bool) -> Rescale {
        if exact { Rescale::Divide } else { Rescale::Multiply(1.0 / s) }
    }

    /// `x` in units of `s`: `x / s` or `x · (1/s)`.
    #[inline(always)]
    pub fn of(self, x: f64, s: f64) -> f64 {
        match self {
            Rescale::Divide => x / s,
            Rescale::Multiply(r) => x * r,
        }
    }
}

/// The inputs of one evaluation, all in units of `s` (one colour level is
/// 1/s of full intensity).
pub struct CombineInputs<'a> {
    pub primary: [f64; 4],
    pub previous: [f64; 4],
    /// Texture source colours of every unit (for crossbar sources).
    pub textures: &'a [[f64; 4]; MAX_TEXTURE_UNITS],
    pub s: f64,
    pub rescale: Rescale,
}

/// The combiner's constant colour in units of `s` levels.
#[inline]
pub(crate) fn constant_levels(k: &Combiner, s: f64) -> [f64; 4] {
    let c = &k.constant;
    c.map(|v| to_levels(v as f64, s))
}

#[inline]
fn fetch(src: Source, k: &Combiner, inp: &CombineInputs) -> [f64; 4] {
    match src {
        Source::Texture(n) => inp.textures[n.min(MAX_TEXTURE_UNITS - 1)],
        // The constant colour is converted to the buffer's levels like every
        // other colour that reaches the combiners (rounded to nearest).
        Source::Constant => constant_levels(k, inp.s),
        Source::Primary => inp.primary,
        Source::Previous => inp.previous,
    }
}

#[inline]
fn operand(v: [f64; 4], op: Operand, channel: usize, s: f64) -> f64 {
    match op {
        Operand::Color => v[channel],
        Operand::OneMinusColor => s - v[channel],
        Operand::Alpha => v[3],
        Operand::OneMinusAlpha => s - v[3],
    }
}

/// `f(a0, a1, a2)` in units of `s` (table 3.24), before scale and clamp.
#[inline]
fn apply(f: Func, a: [f64; 3], s: f64, rescale: Rescale) -> f64 {
    match f {
        Func::Replace => a[0],
        Func::Modulate => rescale.of(a[0] * a[1], s),
        Func::Add => a[0] + a[1],
        Func::AddSigned => a[0] + a[1] - s / 2.0,
        Func::Interpolate => rescale.of(a[0] * a[2] + a[1] * (s - a[2]), s),
        Func::Subtract => a[0] - a[1],
        // Dot products are evaluated across channels by `evaluate`; the
        // alpha combiner never holds one (`TexEnv::set` refuses it).
        Func::Dot3 | Func::Dot3Ext => a[0],
    }
}

/// Evaluates a combiner: the unit's result colour, clamped to [0, s].
pub fn evaluate(k: &Combiner, inp: &CombineInputs) -> [f64; 4] {
    let s = inp.s;
    let srgb = [fetch(k.src_rgb[0], k, inp), fetch(k.src_rgb[1], k, inp), fetch(k.src_rgb[2], k, inp)];
    let mut out = [0.0; 4];
    let dot3 = matches!(k.rgb, Func::Dot3 | Func::Dot3Ext);
    if dot3 {
        // 4·Σ(a0 − ½)(a1 − ½) in units of s: Σ(2a0 − s)(2a1 − s) / s.
        let mut sum = 0.0;
        for c in 0..3 {
            let a0 = operand(srgb[0], k.op_rgb[0], c, s);
            let a1 = operand(srgb[1], k.op_rgb[1], c, s);
            sum += (2.0 * a0 - s) * (2.0 * a1 - s);
        }
        let d = inp.rescale.of(sum, s);
        out[..3].fill(d);
        if k.dot3_alpha {
            out[3] = d;
        }
    } else {
        for (c, o) in out.iter_mut().enumerate().take(3) {
            let a = [operand(srgb[0], k.op_rgb[0], c, s), operand(srgb[1], k.op_rgb[1], c, s), operand(srgb[2], k.op_rgb[2], c, s)];
            *o = apply(k.rgb, a, s, inp.rescale);
        }
    }
    if !k.dot3_alpha {
        let salpha = [fetch(k.src_alpha[0], k, inp), fetch(k.src_alpha[1], k, inp), fetch(k.src_alpha[2], k, inp)];
        let a = [operand(salpha[0], k.op_alpha[0], 3, s), operand(salpha[1], k.op_alpha[1], 3, s), operand(salpha[2], k.op_alpha[2], 3, s)];
        out[3] = apply(k.alpha, a, s, inp.rescale);
    }
    // EXT dot3 results are never scaled (EXT_texture_env_dot3); everything
    // else, ARB dot3 included, by RGB_SCALE and ALPHA_SCALE (§3.8.13).
    let (sr, sa) = if k.rgb == Func::Dot3Ext { (1.0, 1.0) } else { (k.scale_rgb, k.scale_alpha) };
    for (c, o) in out.iter_mut().enumerate() {
        let scale = if c < 3 { sr } else { sa };
        *o = (*o * scale).max(0.0).min(s);
    }
    out
}

impl crate::context::Context {
    /// `glTexEnv*` on the active unit. `params` holds one value, or four for
    /// `GL_TEXTURE_ENV_COLOR`; `integer` says they came from the `i`
    /// variants (colours then map [−2³¹, 2³¹ − 1] onto [−1, 1], table 2.9).
    pub fn tex_env(&mut self, target: GLenum, pname: GLenum, params: &[f64], integer: bool) -> GlResult {
        let unit = self.state.transform.active_texture;
        let env = &mut self.state.texture.units[unit].env;
        match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => {
                let Some(v) = params.get(..4) else { return Err(GL_INVALID_ENUM) };
                let norm = |x: f64| if integer { (2.0 * x + 1.0) / u32::MAX as f64 } else { x };
                env.color = [0, 1, 2, 3].map(|i| crate::state::per_fragment::clamp01(norm(v[i]) as f32));
            }
            (GL_TEXTURE_ENV, _) => env.set(pname, params[0])?,
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => env.lod_bias = params[0] as f32,
            _ => return Err(GL_INVALID_ENUM),
        }
        self.mark_dirty(crate::state::Dirty::FRAGMENT);
        Ok(())
    }

    /// `glGetTexEnv*` on the active unit.
    pub fn get_tex_env(&self, target: GLenum, pname: GLenum) -> GlResult<Vec<f64>> {
        let env = &self.state.texture.units[self.state.transform.active_texture].env;
        match (target, pname) {
            (GL_TEXTURE_ENV, _) => env.get(pname),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Ok(vec![env.lod_bias as f64]),
            _ => Err(GL_INVALID_ENUM),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{to_levels, to_levels_on, Rescale};

    /// An 8-bit colour from a value in levels, as the fragment stage converts
    /// it: `⌊clamp(v, 0, 255) + ½⌋`.
    fn to_8_bits(v: f64) -> i64 {
        (v.clamp(0.0, 255.0) + 0.5).floor() as i64
    }

    /// `⌊clamp(n / d, 0, 255) + ½⌋` in integers: the real-number result.
    fn exact_8_bits(n: i64, d: i64) -> i64 {
        if n <= 0 {
            return 0;
        }
        ((2 * n + d) / (2 * d)).min(255)
    }

    /// [`Rescale`]'s claim: with levels as operands, the product by 1/255
    /// converts to the 8 bits that real arithmetic gives, as the division
    /// does, for every MODULATE and INTERPOLATE of levels, every DOT3 sum,
    /// each under RGB_SCALE 1, 2 and 4, and for a MODULATE of the result of
    /// a first MODULATE.
    #[test]
    fn rescaled_products_of_levels_convert_to_the_real_results_8_bits() {
        let s = 255.0;
        let (divide, multiply) = (Rescale::new(s, true), Rescale::new(s, false));
        assert_eq!(divide, Rescale::Divide);
        let check = |n: i64, scale: i64| {
            let want = exact_8_bits(n * scale, 255);
            for r in [divide, multiply] {
                assert_eq!(to_8_bits(r.of(n as f64, s) * scale as f64), want, "{n}/255 × {scale} by {r:?}");
            }
        };
        // MODULATE: x·y; INTERPOLATE: x·z + y·(255 − z), every numerator of
        // which is some x·z + y·(255 − z) ≤ 255², reached by the products
        // below and their sums with one more level product.
        for n in 0..=255 * 255 {
            for scale in [1, 2, 4] {
                check(n, scale);
            }
        }
        for z in 0..=255i64 {
            for x in (0..=255i64).step_by(5) {
                for y in 0..=255i64 {
                    check(x * z + y * (255 - z), 1);
                }
            }
        }
        // DOT3: Σ(2a − 255)(2b − 255) over three channels, odd, in
        // [−3·255², 3·255²].
        for n in (-3 * 255 * 255..=3 * 255 * 255).step_by(2) {
            for scale in [1, 2, 4] {
                check(n, scale);
            }
        }
        // A second unit: the first MODULATE's result times a level.
        for n in (0..=255 * 255).step_by(7) {
            for y in 0..=255i64 {
                let want = exact_8_bits(n * y, 255 * 255);
                for r in [divide, multiply] {
                    let first = r.of(n as f64, s);
                    assert_eq!(to_8_bits(r.of(first * y as f64, s)), want, "({n}/255)·{y}/255 by {r:?}");
                }
            }
        }
    }

    /// The `⌊x + ½⌋` form `to_levels` replaces.
    fn by_floor(c: f32, s: f64) -> f64 {
        let x = c as f64 * s;
        let k = (x + 0.5).floor();
        if s > 1.0 && (x - k).abs() < 1e-3 {
            k
        } else {
            x
        }
    }

    #[test]
    fn to_levels_is_the_nearest_level_by_floor_bit_for_bit() {
        let mut v: Vec<f32> = vec![0.0, -0.0, 1.0, -1.0, 0.5, f32::INFINITY, f32::NEG_INFINITY, f32::MAX, f32::MIN, f32::MIN_POSITIVE];
        v.extend((0..=65535).map(|k| k as f32 / 65535.0));
        v.extend((0..=255).flat_map(|k| [k as f32 / 255.0, (k as f32 + 0.5) / 255.0, (k as f32 + 0.0005) / 255.0, (k as f32 - 0.001) / 255.0]));
        let mut x = 0x2545_f491u32;
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            v.push(f32::from_bits(x));
        }
        for s in [1.0, 3.0, 15.0, 255.0, 1023.0, 65535.0, 16_777_215.0, 2f64.powi(40), 2f64.powi(60)] {
            for &c in &v {
                let (a, b) = (to_levels(c as f64, s), by_floor(c, s));
                let wide = to_levels_on::<true>(c as f64, s);
                assert!(wide.to_bits() == a.to_bits() || (a.is_nan() && wide.is_nan()), "{c:e} at {s}: {wide:e} vs {a:e}");
                assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "{c:e} at {s}: {a:e} vs {b:e}");
            }
        }
        assert!(to_levels(f64::NAN, 255.0).is_nan());
    }
}
