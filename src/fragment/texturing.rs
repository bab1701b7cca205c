//! Texturing of fragments (GL 1.5 §3.8): for each enabled texture unit in
//! order, the texture coordinates' level of detail, the filtered texel, and
//! the unit's texture environment.
//!
//! Takes: a span's interpolated texture coordinates (s, t, r, q per unit),
//! 1/w and the attribute/w gradients for the derivatives (exact, or the
//! differences across each 2 × 2 pixel quad, as [`LodEvaluation`] says),
//! and the primary colour in units of the colour buffer's levels. Hands on:
//! the textured colour in the same units. Reads: the texture state and
//! `GL_PERSPECTIVE_CORRECTION_HINT`, through the per-draw [`TextureSetup`].
//!
//! Two paths give the same bits: [`TextureSetup::shade`] runs one fragment
//! through the generic sampler ([`sample::sample`], [`lod::lod`]) and
//! combiner ([`env::evaluate`]); when every unit's texture is one
//! [`Sampler2D`] accepts, a span goes unit by unit through the specialised
//! sampler and then through the combiners lane by lane
//! ([`crate::texture::env_span`]). `SOFTGL_GENERIC=1` keeps every draw on
//! the first (the tests below compare the two over random states). One
//! exception, where only the bytes can be seen: when the 8-bit path only
//! rounds the colour next, a last REPLACE unit skips snapping its texels
//! to the levels they stand for, which moves no value across a rounding
//! (each by under 1/100 of a level), so the bytes are the generic path's
//! and the colours handed on may differ from its bits there.
//!
//! Under `GL_PERSPECTIVE_CORRECTION_HINT` `GL_FASTEST`, a draw into an
//! 8-bit colour buffer whose blending units all have a direct form
//! ([`Direct`]) and textures that [`FixedUnit`] accepts (one level, 8-bit
//! components) is textured from 8-bit texels with fixed-point taps and
//! `f32` combiners instead ([`crate::texture::sample_fixed`],
//! [`crate::texture::env_fixed`]), straight into the 8-bit path's
//! colours; never in the reference mode or under `SOFTGL_GENERIC=1`.

use crate::ffi::enums::GL_FASTEST;
use crate::ffi::types::GLenum;
use crate::state::texture::TextureState;
use crate::state::transform::MAX_TEXTURE_UNITS;
use crate::texture::env::{self, CombineInputs, Combiner};
use crate::texture::env_span::{self, Direct, Lanes};
use crate::texture::object::TextureObject;
use crate::texture::lod::{self, CoordDerivatives, LodEvaluation, Plane};
use crate::texture::sample_fast::Sampler2D;
use crate::texture::env_fixed;
use crate::texture::sample_fixed::{self, FixedUnit, Lanes32};
use crate::texture::{sample, BaseFormat};
use crate::vertex::slot;

use super::{Span, SPAN_MAX};

/// A unit that applies a texture.
#[derive(Clone, Debug)]
pub struct ActiveUnit<'a> {
    pub unit: usize,
    pub object: &'a TextureObject,
    pub base: BaseFormat,
    pub combiner: Combiner,
    /// The unit's environment LOD bias (`GL_TEXTURE_FILTER_CONTROL`).
    pub lod_bias: f64,
    /// False when the combiner reads a unit that applies no texture: the
    /// unit then passes its input through (GL 1.4 §3.8.13, crossbar).
    pub blends: bool,
    /// True when the level of detail cannot change the sample: no mipmaps,
    /// and the same filter for magnification and minification.
    pub lod_free: bool,
    /// The specialised sampler, where the texture is one it accepts.
    pub fast: Option<Sampler2D<'a>>,
    /// Per fragment or per quad ([`LodEvaluation`]).
    pub lod_eval: LodEvaluation,
}

/// Working memory of the specialised span path, kept by the fragment
/// pipeline so that no span allocates or clears it. Lanes of units that
/// apply no texture are never read (those units' readers do not blend).
pub struct Scratch {
    /// The divided coordinates s and t, lane by lane.
    s: [f64; SPAN_MAX],
    t: [f64; SPAN_MAX],
    lambda: [f64; SPAN_MAX],
    texels: [[f64; 4]; SPAN_MAX],
    textures: [Lanes; MAX_TEXTURE_UNITS],
    /// Two buffers for the units' results, used in turn.
    results: [Lanes; 2],
    /// Computed combiner operands.
    args: [env_span::Lane; 6],
}

/// Working memory of the fixed-point path (`GL_FASTEST`), kept by the
/// fragment pipeline of a draw that takes it: the taps, filtered texels,
/// and two colour buffers used in turn.
pub struct FixedScratch {
    taps: sample_fixed::Taps,
    texels: Lanes32,
    colour: [Lanes32; 2],
}

impl FixedScratch {
    pub fn new() -> Box<FixedScratch> {
        Box::new(FixedScratch { taps: sample_fixed::Taps::new(), texels: [[0.0; SPAN_MAX]; 4], colour: [[[0.0; SPAN_MAX]; 4]; 2] })
    }
}

impl Scratch {
    pub fn new() -> Box<Scratch> {
        let lanes = [[0.0; SPAN_MAX]; 4];
        Box::new(Scratch {
            s: [0.0; SPAN_MAX],
            t: [0.0; SPAN_MAX],
            lambda: [0.0; SPAN_MAX],
            texels: [[0.0; 4]; SPAN_MAX],
            textures: [lanes; MAX_TEXTURE_UNITS],
            results: [lanes; 2],
            args: [[0.0; SPAN_MAX]; 6],
        })
    }
}

/// The texturing of one draw call, resolved from the texture state.
#[derive(Clone, Debug, Default)]
pub struct TextureSetup<'a> {
    pub units: Vec<ActiveUnit<'a>>,
    /// Every unit has a specialised sampler: spans take the lane-by-lane path.
    pub all_fast: bool,
    /// The combiners divide by the level count exactly ([`env::Rescale`]),
    /// as the reference mode does; else they multiply by its reciprocal.
    pub exact_rescale: bool,
    /// The last unit that blends, where its combiner has a direct form and
    /// no other unit reads its texel: its position in `units` and the form.
    /// The specialised path evaluates it from its texels and the colour
    /// before it straight into the colour.
    pub direct: Option<(usize, Direct)>,
    /// Every unit that blends, in order, where each has a direct form
    /// (it then reads no other unit's texel): their positions in `units`
    /// and forms. The specialised path then evaluates them one after
    /// another, each from its texels into the colour, with no texture
    /// source or argument lanes; `direct` is unused. Empty otherwise.
    pub chain: Vec<(usize, Direct)>,
    /// What [`Self::compact_slots_read`] answers, decided with `direct`,
    /// `chain` and the units.
    compact_slots: u64,
    /// What [`Self::reads_inv_w_compact`] answers.
    inv_w_compact: bool,
    /// What [`Self::fixed_compact_slots`] answers, decided with `fixed`.
    fixed_compact: (u64, bool),
    /// Under `GL_FASTEST`, the blending units in order with their direct
    /// forms and positions in `units`, where every one can be textured so:
    /// spans into an 8-bit colour buffer then take [`Self::apply_fixed`].
    /// Empty otherwise.
    pub fixed: Vec<(FixedUnit<'a>, Direct, usize)>,
}

impl<'a> TextureSetup<'a> {
    /// The units that apply a texture: enabled, and with a complete texture
    /// object bound to the enabled target of highest precedence (§3.8.10,
    /// §3.8.15). Specialised samplers are used where they apply, except
    /// under `SOFTGL_GENERIC=1`. `hint` is `GL_PERSPECTIVE_CORRECTION_HINT`'s
    /// mode: λ is evaluated as it says ([`LodEvaluation::from_hint`]), and
    /// `GL_FASTEST` allows the fixed-point path. The reference mode
    /// ([`super::reference`]) takes the exact λ per fragment whatever the
    /// hint, and has the combiners divide exactly ([`env::Rescale`]).
    pub fn new(state: &'a TextureState, hint: GLenum) -> Self {
        let (reference, fast) = (super::reference(), !super::force_generic());
        let lod_eval = if reference { LodEvaluation::PerFragment } else { LodEvaluation::from_hint(hint) };
        let mut setup = Self::with_fast_paths(state, lod_eval, fast);
        setup.exact_rescale = reference;
        if hint == GL_FASTEST && fast && !reference {
            setup.fixed = setup.fixed_chain().unwrap_or_default();
            let q = setup.fixed.iter().filter(|(f, ..)| f.lod_free()).fold(0u64, |m, (f, ..)| m | 1 << (f.slot() + 3));
            setup.fixed_compact = ((0xF << slot::COLOR) | q, setup.fixed.iter().all(|(f, ..)| f.lod_free()));
        }
        setup
    }

    /// The chain's units for the fixed-point path, where [`FixedUnit`]
    /// accepts every one's texture.
    fn fixed_chain(&self) -> Option<Vec<(FixedUnit<'a>, Direct, usize)>> {
        self.chain
            .iter()
            .map(|&(i, d)| {
                let a = self.units.get(i)?;
                FixedUnit::new(a.object, a.unit).map(|f| (f, d, i))
            })
            .collect()
    }

    /// [`Self::new`], with the specialised samplers only when `fast`.
    pub fn with_fast_paths(state: &'a TextureState, lod_eval: LodEvaluation, fast: bool) -> Self {
        let mut units = Vec::new();
        for (u, tu) in state.units.iter().enumerate() {
            let Some(target) = tu.active_target() else { continue };
            let object = state.bound(u, target);
            if !object.is_complete() {
                continue;
            }
            let base = sample::sample_base_format(object);
            units.push(ActiveUnit {
                unit: u,
                object,
                base,
                combiner: Combiner::new(&tu.env, base, u),
                lod_bias: tu.env.lod_bias as f64,
                blends: true,
                lod_free: object.lod_free(),
                fast: if fast { Sampler2D::new(object) } else { None },
                lod_eval,
            });
        }
        let applying: Vec<usize> = units.iter().map(|a| a.unit).collect();
        for a in &mut units {
            a.blends = (0..MAX_TEXTURE_UNITS).all(|n| !a.combiner.reads_texture(n) || applying.contains(&n));
        }
        let all_fast = !units.is_empty() && units.iter().all(|a| a.fast.is_some());
        // The last unit to blend, and whether it is the first as well.
        let last = units.iter().rposition(|a| a.blends).map(|l| (l, !units[..l].iter().any(|b| b.blends)));
        let direct = last.and_then(|(last, first)| {
            let a = &units[last];
            let read_elsewhere = units.iter().enumerate().any(|(i, b)| i != last && b.blends && b.combiner.reads_texture(a.unit));
            if read_elsewhere {
                return None;
            }
            Direct::new(&a.combiner, a.base, a.unit, first).map(|d| (last, d))
        });
        // Every blending unit direct: the chain, each unit's colour before
        // it the previous one's result (the primary colour for the first).
        let blending: Vec<usize> = (0..units.len()).filter(|&i| units[i].blends).collect();
        let chain: Vec<(usize, Direct)> = blending
            .iter()
            .enumerate()
            .map_while(|(k, &i)| Direct::new(&units[i].combiner, units[i].base, units[i].unit, k == 0).map(|d| (i, d)))
            .collect();
        let chain = if all_fast && !blending.is_empty() && chain.len() == blending.len() { chain } else { Vec::new() };
        // The direct unit alone, or the chain's first, reads the primary
        // colour, compact or not.
        let alone = last.is_some_and(|(_, first)| first);
        let colour = if all_fast && ((direct.is_some() && alone) || !chain.is_empty()) { 0xF << slot::COLOR } else { 0 };
        // A unit without a level of detail reads s and t lane by lane, q
        // from fragment 0 where it is constant, and neither r (a 2D
        // sampler) nor 1/w; the others read all four and 1/w per fragment.
        let lod_free_coords = units.iter().filter(|a| a.lod_free).fold(0u64, |m, a| m | (0b1100 << (slot::TEX + 4 * a.unit)));
        let compact_slots = if all_fast { colour | lod_free_coords } else { 0 };
        let inv_w_compact = all_fast && units.iter().all(|a| a.lod_free);
        TextureSetup { units, all_fast, exact_rescale: false, direct, chain, compact_slots, inv_w_compact, fixed: Vec::new(), fixed_compact: (0, false) }
    }

    pub fn is_active(&self) -> bool {
        !self.units.is_empty()
    }

    /// The slots [`Self::apply_to_span`] reads where they are compact
    /// (only fragment 0 written), on the specialised path: the colour,
    /// where a direct combiner reads it first (the only unit to blend, or
    /// the first of a chain), and the r and q coordinates of units without
    /// a level of detail. The others must come expanded.
    pub fn compact_slots_read(&self) -> u64 {
        self.compact_slots
    }

    /// Whether [`Self::apply_to_span`] takes a compact `inv_w` as it is:
    /// on the specialised path with no unit that has a level of detail
    /// (nothing else reads it).
    pub fn reads_inv_w_compact(&self) -> bool {
        self.inv_w_compact
    }

    /// The texture-coordinate slots the rasterizer must interpolate.
    pub fn slots(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.units.iter().map(|a| (slot::TEX + 4 * a.unit, slot::TEX + 4 * a.unit + 4))
    }

    /// Textures every fragment of `span`: its primary colour (in units of
    /// `levels`) is replaced by the textured colour, so the fragment
    /// operations that follow, generic or specialised, see one input.
    /// `scratch` is working memory for the specialised path. Fragments
    /// with `live[i]` false (which a later test is known to discard) need
    /// no texture: they are not sampled, and their colour is left
    /// unspecified. `rounded`: what follows only rounds the colour to the
    /// nearest of `levels` (the 8-bit path's conversion); the specialised
    /// path then hands on colours that round as the generic path's do,
    /// which may differ from them by under 1/100 of a level
    /// ([`env_span::direct_span`]).
    pub fn apply_to_span(&self, span: &mut Span, levels: f64, rounded: bool, scratch: &mut Scratch, live: &[bool; SPAN_MAX]) {
        if self.all_fast {
            self.apply_fast(span, levels, rounded, scratch, live);
            return;
        }
        for i in 0..span.len.min(SPAN_MAX) {
            if !live[i] {
                continue;
            }
            let primary = span.color(i);
            let c = self.shade(span, i, primary, levels);
            for (k, v) in c.iter().enumerate() {
                span.attrs[slot::COLOR + k][i] = *v;
            }
        }
        span.constant &= !(0xF << slot::COLOR);
    }

    /// [`Self::apply_to_span`] unit by unit over the span, with the
    /// specialised samplers and the combiners evaluated lane by lane
    /// ([`env_span`]): the same coordinates, λ, texels and combiner
    /// arithmetic as [`Self::shade`] gives each fragment.
    fn apply_fast(&self, span: &mut Span, s: f64, rounded: bool, w: &mut Scratch, live: &[bool; SPAN_MAX]) {
        let len = span.len.min(SPAN_MAX);
        let rescale = env::Rescale::new(s, self.exact_rescale);
        if !self.chain.is_empty() {
            // Only the last unit's colour goes straight to the rounding.
            let last = self.chain.len() - 1;
            for (k, &(i, d)) in self.chain.iter().enumerate() {
                sample_span(&self.units[i], span, w, live);
                direct_into_colour(span, &d, &w.texels, s, rescale, len, rounded && k == last);
            }
            return;
        }
        let direct = self.direct.as_ref();
        let is_direct = |i: usize| direct.is_some_and(|&(d, _)| d == i);
        for (i, a) in self.units.iter().enumerate() {
            // The direct unit is sampled last, so that its texels stay.
            if is_direct(i) {
                continue;
            }
            sample_span(a, span, w, live);
            env_span::texture_source_span(&w.texels[..len], a.base, s, &mut w.textures[a.unit]);
        }
        if let Some(&(d, _)) = direct {
            sample_span(&self.units[d], span, w, live);
        }
        // The primary colour is read where the span holds it (the four
        // colour slots, an array of four lanes).
        let Some(primary) = span.attrs[slot::COLOR..].first_chunk::<4>() else { return };
        // Unit results alternate between the two result buffers; the first
        // unit's previous colour is the primary colour itself.
        let Scratch { results, textures, args, texels, .. } = w;
        let mut last: Option<usize> = None;
        for (_, a) in self.units.iter().enumerate().filter(|&(i, a)| a.blends && !is_direct(i)) {
            let k = last.map_or(0, |l| 1 - l);
            let (lo, hi) = results.split_at_mut(1);
            let (out, other) = if k == 0 { (&mut lo[0], &hi[0]) } else { (&mut hi[0], &lo[0]) };
            let previous = if last.is_some() { other } else { &*primary };
            let inputs = env_span::SpanInputs { primary, previous, textures, s, rescale, len };
            env_span::evaluate_span(&a.combiner, &inputs, out, args);
            last = Some(k);
        }
        // With no blending unit the colour stays the primary one.
        if let Some(k) = last {
            for c in 0..4 {
                span.attrs[slot::COLOR + c][..len].copy_from_slice(&results[k][c][..len]);
            }
            span.constant &= !(0xF << slot::COLOR);
        }
        // The direct unit: from its texels and the colour so far (the
        // previous unit's result, or the primary colour) into the colour.
        if let Some((_, d)) = direct {
            direct_into_colour(span, d, texels, s, rescale, len, rounded);
        }
    }

    /// Under `GL_FASTEST`, for an 8-bit colour buffer: textures `span`
    /// unit by unit ([`FixedUnit::filter_span`], [`env_fixed::combine_span`])
    /// into `out`, 8-bit colour lanes for
    /// [`crate::fragment::rgba8::process_span`] with its colours converted
    /// (`out` untouched where the draw has no fixed-point chain).
    ///
    /// A unit without a level of detail reads its q from fragment 0 where
    /// it is constant, compact or not ([`Self::fixed_compact_slots`]); one
    /// with a level of detail reads all four coordinates and 1/w per
    /// fragment, as the exact path does.
    pub fn apply_fixed(&self, span: &Span, scratch: &mut Scratch, fixed: &mut FixedScratch, out: &mut [[u32; SPAN_MAX]; 4]) {
        if self.fixed.is_empty() {
            return;
        }
        let len = span.len.min(SPAN_MAX);
        let n = len.next_multiple_of(16).min(SPAN_MAX);
        let Scratch { s, t, lambda, .. } = scratch;
        let FixedScratch { taps, texels: fixed_texels, colour } = fixed;
        let [a, b] = colour;
        env_fixed::primary_span(span, n, a);
        let (mut prev, mut next) = (a, b);
        for (unit, d, i) in &self.fixed {
            if unit.lod_free() {
                unit.filter_span(span, taps, fixed_texels);
            } else if let Some(a) = self.units.get(*i) {
                // λ as the exact path evaluates it, then the levels in fixed point.
                coords_and_lambdas(a.unit, a.lod_eval, a.lod_bias as f32, unit.sampler(), span, &mut s[..len], &mut t[..len], &mut lambda[..len]);
                unit.filter_levels(s, t, lambda, len, taps, fixed_texels);
            }
            env_fixed::combine_span(d, fixed_texels, prev, next, n);
            std::mem::swap(&mut prev, &mut next);
        }
        env_fixed::to_u8_span(prev, out, n);
    }

    /// The slots [`Self::apply_fixed`] reads where they are compact (only
    /// fragment 0 written): the colour, and the q of units without a level
    /// of detail; and whether it takes a compact 1/w (every unit without a
    /// level of detail). The others must come expanded.
    pub fn fixed_compact_slots(&self) -> (u64, bool) {
        self.fixed_compact
    }

    /// Textures fragment `i` of `span`: `primary` in units of `s` levels.
    pub fn shade(&self, span: &Span, i: usize, primary: [f64; 4], s: f64) -> [f64; 4] {
        let mut textures = [[0.0f64; 4]; MAX_TEXTURE_UNITS];
        for a in &self.units {
            let texel = sample_unit(a, span, i);
            textures[a.unit] = env::texture_source(texel, a.base, s);
        }
        let mut previous = primary;
        let rescale = env::Rescale::new(s, self.exact_rescale);
        for a in &self.units {
            if !a.blends {
                continue;
            }
            let inputs = CombineInputs { primary, previous, textures: &textures, s, rescale };
            previous = env::evaluate(&a.combiner, &inputs);
        }
        previous
    }
}

/// A direct unit ([`Direct`]) from its filtered texels and the colour
/// before it (the span's colour) into the span's colour. A compact colour
/// (see [`TextureSetup::compact_slots_read`]) is read from fragment 0;
/// every lane is written. Part of it compact is expanded first.
/// `rounded` as for [`env_span::direct_span`].
///
/// `texels` holds a whole span's lanes: the unit is evaluated for the first
/// `len` fragments rounded up to whole vector steps
/// ([`crate::fragment::padded`]), so that its loops have no scalar tail. Lanes past `len`
/// hold whatever earlier spans left there: what is computed from them is
/// never read, and nothing computed lane by lane depends on another lane.
fn direct_into_colour(span: &mut Span, d: &Direct, texels: &[[f64; 4]; SPAN_MAX], s: f64, rescale: env::Rescale, len: usize, rounded: bool) {
    let len = crate::fragment::padded(len);
    let colour_slots = 0xF << slot::COLOR;
    let compact = match (span.compact & colour_slots) >> slot::COLOR {
        0 => env_span::Compact::None,
        0b1000 => env_span::Compact::Alpha,
        0b1111 => env_span::Compact::All,
        _ => {
            span.expand_compact_but(!colour_slots);
            env_span::Compact::None
        }
    };
    if let Some(color) = span.attrs[slot::COLOR..].first_chunk_mut::<4>() {
        env_span::direct_span(d, texels, s, rescale, len, compact, rounded, color);
        span.constant &= !colour_slots;
        span.compact &= !colour_slots;
    }
}

/// Unit `a`'s filtered texels for the live fragments of `span`, into
/// `w.texels`, through its specialised sampler (a unit without one, which
/// the specialised path never has, leaves them as they are).
#[inline(always)]
fn sample_span(a: &ActiveUnit, span: &Span, w: &mut Scratch, live: &[bool; SPAN_MAX]) {
    let len = span.len.min(SPAN_MAX);
    let Some(smp) = &a.fast else { return };
    let base = slot::TEX + 4 * a.unit;
    // The coordinates up to whole vector steps: the sampler may compute
    // (and never use) taps past the span's end.
    let padded = crate::fragment::padded(len);
    let (s, t): (&[f64], &[f64]) = if a.lod_free {
        // A q constant over the triangle (exactly its vertices' value at
        // every fragment) is read from fragment 0, compact or not.
        let q = (span.constant & (1 << (base + 3)) != 0).then_some(span.attrs[base + 3][0]);
        let (s, t) = (&span.attrs[base], &span.attrs[base + 1]);
        w.lambda[..len].fill(0.0);
        match q {
            // x / 1 = x, and q = 0 takes the coordinates undivided: the
            // span's own lanes, read where they are.
            Some(q) if q == 1.0 || q == 0.0 => (&s[..padded], &t[..padded]),
            Some(q) => {
                divided_by(&s[..len], &t[..len], q, &mut w.s[..len], &mut w.t[..len]);
                (&w.s[..padded], &w.t[..padded])
            }
            None => {
                divided_coords(&s[..len], &t[..len], &span.attrs[base + 3][..len], &mut w.s[..len], &mut w.t[..len]);
                (&w.s[..padded], &w.t[..padded])
            }
        }
    } else {
        coords_and_lambdas(a.unit, a.lod_eval, a.lod_bias as f32, smp, span, &mut w.s[..len], &mut w.t[..len], &mut w.lambda[..len]);
        (&w.s[..padded], &w.t[..padded])
    };
    smp.sample_span(s, t, &w.lambda[..len], &live[..len], &mut w.texels[..len]);
}

crate::cpu::multiversioned! {
    /// `(s/q, t/q)` lane by lane (undivided where q = 0), as
    /// [`sample_unit`] takes them where the level of detail cannot matter.
    fn divided_coords(s: &[f64], t: &[f64], q: &[f64], s_out: &mut [f64], t_out: &mut [f64]) {
        for ((((os, ot), &s), &t), &q) in s_out.iter_mut().zip(t_out.iter_mut()).zip(s).zip(t).zip(q) {
            (*os, *ot) = if q != 0.0 { (s / q, t / q) } else { (s, t) };
        }
    }
}

crate::cpu::multiversioned! {
    /// `(s/q, t/q)` lane by lane for one q ≠ 0: [`divided_coords`] where
    /// every q is that one.
    fn divided_by(s: &[f64], t: &[f64], q: f64, s_out: &mut [f64], t_out: &mut [f64]) {
        for (((os, ot), &s), &t) in s_out.iter_mut().zip(t_out.iter_mut()).zip(s).zip(t) {
            (*os, *ot) = (s / q, t / q);
        }
    }
}

crate::cpu::multiversioned! {
    /// Each fragment's divided `(s, t)` and λ for the specialised sampler:
    /// [`coords_and_derivatives`] and [`Sampler2D::lambda`] lane by lane, as
    /// [`TextureSetup::shade`] computes them one fragment at a time.
    fn coords_and_lambdas(unit: usize, eval: LodEvaluation, bias: f32, smp: &Sampler2D<'_>, span: &Span, s: &mut [f64], t: &mut [f64], lambda: &mut [f64]) {
        // One loop per evaluation, each with `eval` a constant in it.
        match eval {
            LodEvaluation::PerQuad => lanes::<true>(unit, bias, smp, span, s, t, lambda),
            LodEvaluation::PerFragment => lanes::<false>(unit, bias, smp, span, s, t, lambda),
        }
    }
}

/// [`coords_and_lambdas`]'s loop for one evaluation (`QUAD`: per quad).
#[inline(always)]
fn lanes<const QUAD: bool>(unit: usize, bias: f32, smp: &Sampler2D<'_>, span: &Span, s: &mut [f64], t: &mut [f64], lambda: &mut [f64]) {
    let eval = if QUAD { LodEvaluation::PerQuad } else { LodEvaluation::PerFragment };
    // Indices below SPAN_MAX, and the unit's slots checked once, leave the
    // loop without bounds checks, so that it vectorises.
    let n = s.len().min(t.len()).min(lambda.len()).min(SPAN_MAX);
    if slot::TEX + 4 * unit + 3 >= slot::COUNT {
        return;
    }
    for i in 0..n {
        let (coord, deriv) = coords_and_derivatives(unit, eval, span, i);
        (s[i], t[i]) = (coord[0], coord[1]);
        lambda[i] = smp.lambda(&deriv, bias, eval);
    }
}

/// The planes of unit slots `base..base + 4` (`s/w, t/w, r/w, q/w`) at
/// fragment `i`: values there and gradients.
#[inline(always)]
fn planes(base: usize, span: &Span, i: usize) -> ([Plane; 3], Plane) {
    let inv_w = span.inv_w[i];
    let plane = |s: usize| Plane { value: span.attrs[s][i] * inv_w, dx: span.grad[s][0], dy: span.grad[s][1] };
    ([plane(base), plane(base + 1), plane(base + 2)], plane(base + 3))
}

/// The unit's texture coordinates at fragment `i`, divided by q, and their
/// derivatives in window x and y (§3.8.8 asks for ∂u/∂x and friends), from
/// the planes of attribute/w that the rasterizer hands on: through the
/// exact quotient rule of [`lod::derivatives_projective`], or as the
/// differences across the fragment's 2 × 2 quad of [`lod::derivatives_quad`]
/// (from the fragment's own planes, so that lanes are independent: the
/// fragments of a quad agree on λ to rounding). Everything is computed and
/// then selected, without branches, so that span loops vectorise.
#[inline(always)]
fn coords_and_derivatives(unit: usize, eval: LodEvaluation, span: &Span, i: usize) -> ([f64; 3], CoordDerivatives) {
    let base = slot::TEX + 4 * unit;
    let (num, den) = planes(base, span, i);
    let (coord, d) = match eval {
        LodEvaluation::PerFragment => lod::derivatives_projective(num, den),
        LodEvaluation::PerQuad => {
            let x = span.x.wrapping_add(i as i32);
            (lod::divided(num, den), lod::derivatives_quad(num, den, [(x & 1) as f64, (span.y & 1) as f64]))
        }
    };
    // q = 0 is legal input (a degenerate projection); its coordinates are
    // taken undivided rather than infinite, with no derivatives.
    let degenerate = span.attrs[base + 3][i] == 0.0;
    let pick = |a: f64, b: f64| if degenerate { a } else { b };
    let raw = [0, 1, 2].map(|c| span.attrs[base + c][i]);
    (
        [pick(raw[0], coord[0]), pick(raw[1], coord[1]), pick(raw[2], coord[2])],
        CoordDerivatives { dx: d.dx.map(|v| pick(0.0, v)), dy: d.dy.map(|v| pick(0.0, v)) },
    )
}

fn sample_unit(a: &ActiveUnit, span: &Span, i: usize) -> [f64; 4] {
    if a.lod_free {
        let base = slot::TEX + 4 * a.unit;
        let q = span.attrs[base + 3][i];
        let coord = [0, 1, 2].map(|c| {
            let v = span.attrs[base + c][i];
            if q != 0.0 {
                v / q
            } else {
                v
            }
        });
        return sample::sample(a.object, coord, 0.0);
    }
    let (coord, deriv) = coords_and_derivatives(a.unit, a.lod_eval, span, i);
    let lambda = lod::lod(a.object, coord, &deriv, a.lod_bias as f32, a.lod_eval);
    sample::sample(a.object, coord, lambda)
}

#[cfg(test)]
mod tests {
    //! The specialised span path against the per-fragment generic path, over
    //! random units, textures, environments and spans: every fragment's
    //! textured colour must have the same bits.

    use super::*;
    use crate::ffi::enums::*;
    use crate::ffi::ext_enums::*;
    use crate::ffi::types::GLenum;
    use crate::texture::test_support::{pyramid, MIN_FILTERS};
    use crate::texture::Target;
    use proptest::prelude::*;

    const BASES: [BaseFormat; 6] = [
        BaseFormat::Rgba,
        BaseFormat::Rgb,
        BaseFormat::Luminance,
        BaseFormat::LuminanceAlpha,
        BaseFormat::Alpha,
        BaseFormat::Intensity,
    ];
    const WRAPS: [GLenum; 4] = [GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_REPEAT];
    const MODES: [GLenum; 6] = [GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE];
    const RGB_FUNCS: [GLenum; 10] = [
        GL_REPLACE,
        GL_MODULATE,
        GL_ADD,
        GL_ADD_SIGNED,
        GL_INTERPOLATE,
        GL_SUBTRACT,
        GL_DOT3_RGB,
        GL_DOT3_RGBA,
        GL_DOT3_RGB_EXT,
        GL_DOT3_RGBA_EXT,
    ];
    const SOURCES: [GLenum; 8] =
        [GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE2, GL_TEXTURE3];
    const OPERANDS: [GLenum; 4] = [GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA];

    #[derive(Debug, Clone)]
    struct UnitCase {
        size: (i32, i32),
        base: usize,
        seed: u64,
        filters: (usize, bool),
        wrap: [usize; 2],
        mode: usize,
        /// combine RGB and alpha functions, three sources and operands of
        /// each, RGB and alpha scale.
        combine: (usize, usize, [usize; 6], [usize; 6], [u8; 2]),
        color: [u8; 4],
        lod_bias: f32,
    }

    fn unit_case() -> impl Strategy<Value = UnitCase> {
        (
            (1i32..33, 1i32..33),
            0..6usize,
            any::<u64>(),
            (0..6usize, any::<bool>()),
            [0..4usize, 0..4usize],
            0..6usize,
            (0..10usize, 0..6usize, [(); 6].map(|_| 0..8usize), [(); 6].map(|_| 0..4usize), [0..3u8, 0..3u8]),
            any::<[u8; 4]>(),
            -2.0f32..2.0,
        )
            .prop_map(|(size, base, seed, filters, wrap, mode, combine, color, lod_bias)| UnitCase {
                size,
                base,
                seed,
                filters,
                wrap,
                mode,
                combine,
                color,
                lod_bias,
            })
    }

    #[derive(Debug, Clone)]
    struct Case {
        units: Vec<Option<UnitCase>>,
        len: usize,
        colors: Vec<[f32; 4]>,
        /// Per unit and fragment: s, t, r, q (already times 1/w).
        coords: Vec<[f32; 16]>,
        inv_w: Vec<f64>,
        grads: Vec<f64>,
        /// Fragments an early test has discarded (their colour is free).
        dead: Vec<bool>,
        /// The span's window position (its parity places the quads).
        origin: (i32, i32),
        lod_eval: LodEvaluation,
        /// Per unit: q as interpolated (0), or constant over the span and
        /// marked so, at 1 (1) or at 2 (2).
        constant_q: Vec<u8>,
        /// The colour buffer's levels of full intensity (1 for a float buffer).
        levels: f64,
        /// The colour constant over the span and stored compact (only
        /// fragment 0 written): not (0), all four channels (1), alpha (2).
        compact_color: u8,
        /// 1/w constant over the span and stored compact.
        compact_inv_w: bool,
    }

    fn case() -> impl Strategy<Value = Case> {
        (
            proptest::collection::vec(proptest::option::of(unit_case()), MAX_TEXTURE_UNITS),
            1..=SPAN_MAX,
            proptest::collection::vec(
                [0u32..=255, 0u32..=255, 0u32..=255, 0u32..=255].prop_map(|c| c.map(|v| v as f32)),
                SPAN_MAX,
            ),
            proptest::collection::vec(
                prop_oneof![8 => -4.0f32..4.0, 1 => -1e6f32..1e6, 1 => Just(0.0f32)],
                16 * SPAN_MAX,
            ),
            proptest::collection::vec(0.01f64..4.0, SPAN_MAX),
            proptest::collection::vec(-0.05f64..0.05, 2 * 16),
            proptest::collection::vec(proptest::bool::weighted(0.2), SPAN_MAX),
            ((0i32..4, 0i32..4), any::<bool>()),
            (proptest::collection::vec(0u8..3, MAX_TEXTURE_UNITS), prop_oneof![6 => Just(255.0), 1 => Just(1.0), 1 => Just(31.0), 1 => Just(65535.0)], prop_oneof![2 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8)], any::<bool>()),
        )
            .prop_map(|(units, len, colors, flat, inv_w, grads, dead, (origin, quad), (constant_q, levels, compact_color, compact_inv_w))| Case {
                units,
                len,
                colors,
                coords: flat.chunks(16).map(|c| c.try_into().unwrap()).collect(),
                inv_w,
                grads,
                dead,
                origin,
                lod_eval: if quad { LodEvaluation::PerQuad } else { LodEvaluation::PerFragment },
                constant_q,
                levels,
                compact_color,
                compact_inv_w,
            })
    }

    fn texture_state(c: &Case) -> TextureState {
        let mut st = TextureState::default();
        for (u, uc) in c.units.iter().enumerate() {
            let Some(uc) = uc else { continue };
            let name = u as u32 + 1;
            let mut tex = pyramid(name, uc.size, BASES[uc.base], uc.seed, false);
            tex.params.min_filter = MIN_FILTERS[uc.filters.0];
            tex.params.mag_filter = if uc.filters.1 { GL_LINEAR } else { GL_NEAREST };
            tex.params.wrap = [WRAPS[uc.wrap[0]], WRAPS[uc.wrap[1]], GL_REPEAT];
            st.objects.insert(name, tex);
            let unit = &mut st.units[u];
            unit.enabled[Target::T2D.index()] = true;
            unit.bound[Target::T2D.index()] = name;
            let env = &mut unit.env;
            env.mode = MODES[uc.mode];
            env.color = uc.color.map(|v| v as f32 / 255.0);
            env.lod_bias = uc.lod_bias;
            let (rgb, alpha, src, op, scale) = uc.combine;
            let _ = env.set(GL_COMBINE_RGB, RGB_FUNCS[rgb] as f64);
            let _ = env.set(GL_COMBINE_ALPHA, RGB_FUNCS[alpha] as f64);
            for k in 0..3 {
                let _ = env.set(GL_SOURCE0_RGB + k as GLenum, SOURCES[src[k]] as f64);
                let _ = env.set(GL_SOURCE0_ALPHA + k as GLenum, SOURCES[src[3 + k]] as f64);
                let _ = env.set(GL_OPERAND0_RGB + k as GLenum, OPERANDS[op[k]] as f64);
                let _ = env.set(GL_OPERAND0_ALPHA + k as GLenum, OPERANDS[2 + op[3 + k] % 2] as f64);
            }
            let _ = env.set(GL_RGB_SCALE, (1u32 << scale[0]) as f64);
            let _ = env.set(GL_ALPHA_SCALE, (1u32 << scale[1]) as f64);
        }
        st
    }

    fn span(c: &Case) -> Box<Span> {
        let mut sp = Box::new(Span::new());
        sp.begin(c.origin.0, c.origin.1, c.len);
        for i in 0..c.len {
            for k in 0..4 {
                sp.attrs[slot::COLOR + k][i] = c.colors[i][k] as f64 * c.levels / 255.0;
            }
            for k in 0..16 {
                sp.attrs[slot::TEX + k][i] = c.coords[i][k] as f64;
            }
            sp.inv_w[i] = c.inv_w[i];
        }
        for k in 0..16 {
            sp.grad[slot::TEX + k] = [c.grads[2 * k], c.grads[2 * k + 1]];
        }
        // A compact colour holds fragment 0's value; the other lanes are
        // not to be read (NaN here, so that reading one shows).
        let channels = match c.compact_color {
            1 => 0..4,
            2 => 3..4,
            _ => 0..0,
        };
        for k in channels {
            sp.attrs[slot::COLOR + k][1..].fill(f64::NAN);
            sp.compact |= 1 << (slot::COLOR + k);
            sp.constant |= 1 << (slot::COLOR + k);
        }
        // A constant q (and then r, at fragment 0's value) is compact as
        // the rasterizer hands it on: NaN past fragment 0.
        for (u, &kind) in c.constant_q.iter().enumerate().take(4) {
            if kind > 0 {
                let (r, q) = (slot::TEX + 4 * u + 2, slot::TEX + 4 * u + 3);
                sp.attrs[q][0] = kind as f64;
                for k in [r, q] {
                    sp.attrs[k][1..].fill(f64::NAN);
                    sp.constant |= 1 << k;
                    sp.compact |= 1 << k;
                }
            }
        }
        if c.compact_inv_w {
            sp.inv_w[1..].fill(f64::NAN);
            sp.inv_w_compact = true;
        }
        sp
    }

    /// Which direct evaluation the specialised path took for a case.
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Took {
        /// The last unit direct (`TextureSetup::direct`).
        direct: bool,
        /// Every blending unit direct, one after another (`TextureSetup::chain`).
        chain: bool,
    }

    /// The specialised span path against the generic one on `c`: the same
    /// bits in every live fragment's colour; returns which direct
    /// evaluation the span took.
    fn fast_matches_generic(c: &Case) -> Result<Took, TestCaseError> {
        let st = texture_state(c);
        let generic = TextureSetup::with_fast_paths(&st, c.lod_eval, false);
        let fast = TextureSetup::with_fast_paths(&st, c.lod_eval, true);
        prop_assert!(!generic.all_fast);
        let any_unit = c.units.iter().any(|u| u.is_some());
        prop_assert_eq!(fast.all_fast, any_unit, "every generated texture is one the fast sampler takes");
        let mut scratch = Scratch::new();
        let (mut a, mut b) = (span(c), span(c));
        // As the fragment pipeline expands them for each path.
        a.expand_compact();
        b.expand_compact_keeping(fast.compact_slots_read(), fast.reads_inv_w_compact());
        let mut live = [true; SPAN_MAX];
        for (l, &d) in live.iter_mut().zip(&c.dead) {
            *l = !d;
        }
        let mut rounded = span(c);
        rounded.expand_compact_keeping(fast.compact_slots_read(), fast.reads_inv_w_compact());
        generic.apply_to_span(&mut a, c.levels, false, &mut scratch, &live);
        fast.apply_to_span(&mut b, c.levels, false, &mut scratch, &live);
        fast.apply_to_span(&mut rounded, c.levels, true, &mut scratch, &live);
        let bits = |sp: &Span, k: usize| -> Vec<Option<u64>> {
            (0..c.len).map(|i| live[i].then(|| sp.attrs[slot::COLOR + k][i].to_bits())).collect()
        };
        for k in 0..4 {
            prop_assert_eq!(bits(&a, k), bits(&b, k), "channel {}", k);
        }
        // For a colour that is only rounded to 8 bits next, the bytes the
        // 8-bit path converts it to.
        if c.levels == 255.0 {
            let bytes = |sp: &Span, k: usize| -> Vec<Option<u32>> {
                (0..c.len).map(|i| live[i].then(|| crate::fragment::rgba8::to_u8(sp.attrs[slot::COLOR + k][i]))).collect()
            };
            for k in 0..4 {
                prop_assert_eq!(bytes(&a, k), bytes(&rounded, k), "channel {} rounded", k);
            }
        }
        // The colour slots a path still calls constant (with no unit to
        // blend the specialised path keeps the primary colour's flags) are.
        let colour = 0xFu64 << slot::COLOR;
        prop_assert_eq!(a.constant & !colour, b.constant & !colour);
        for k in (0..4).filter(|&k| b.constant & (1 << (slot::COLOR + k)) != 0) {
            let values: Vec<u64> = bits(&b, k).into_iter().flatten().collect();
            prop_assert!(values.windows(2).all(|w| w[0] == w[1]), "channel {} is not constant", k);
        }
        Ok(Took { direct: fast.direct.is_some(), chain: !fast.chain.is_empty() })
    }

    /// A unit whose environment is REPLACE, MODULATE, or COMBINE with those
    /// functions of mostly plain operands of its own texel (unit `index`)
    /// and the colour before it, so that it mostly has a direct form.
    fn direct_unit(mut u: UnitCase, index: usize, funcs: [usize; 2], mode: usize, sources: [usize; 6], operands: [usize; 6]) -> UnitCase {
        u.mode = [0, 1, 5][mode];
        (u.combine.0, u.combine.1) = (funcs[0], funcs[1]);
        // The unit's own TEXTUREn; alpha operands are SRC_ALPHA or ONE_MINUS_SRC_ALPHA.
        u.combine.2 = sources.map(|s| if s == 4 { 4 + index } else { s });
        u.combine.3 = operands;
        for k in 3..6 {
            u.combine.3[k] = operands[k] / 2;
        }
        u
    }

    /// [`case`] with its last unit (the unit of `index`, or a single unit
    /// there when `alone`) made a [`direct_unit`], so that most spans take
    /// the direct combiner, after any other units when not `alone`.
    fn direct_case(alone: bool) -> impl Strategy<Value = Case> {
        // Indices into SOURCES (TEXTURE, PRIMARY_COLOR, PREVIOUS, TEXTUREn
        // as 4 + n, CONSTANT) and OPERANDS (SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_COLOR).
        let source = prop_oneof![3 => Just(0usize), 3 => Just(2usize), 3 => Just(3usize), 2 => Just(4usize), 1 => Just(1usize)];
        let operand = prop_oneof![6 => Just(0usize), 3 => Just(2usize), 1 => Just(1usize)];
        let sources = [(); 6].map(|_| source.clone());
        let operands = [(); 6].map(|_| operand.clone());
        let index = if alone { (0..MAX_TEXTURE_UNITS).boxed() } else { (1..MAX_TEXTURE_UNITS).boxed() };
        (case(), unit_case(), index, [0..2usize, 0..2usize], 0..3usize, sources, operands).prop_map(
            move |(mut c, u, index, funcs, mode, sources, operands)| {
                if alone {
                    c.units = vec![None; MAX_TEXTURE_UNITS];
                } else {
                    c.units.truncate(index);
                    c.units.resize(MAX_TEXTURE_UNITS, None);
                }
                c.units[index] = Some(direct_unit(u, index, funcs, mode, sources, operands));
                c
            },
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1500))]

        #[test]
        fn fast_texturing_gives_the_generic_paths_bits(c in case()) {
            fast_matches_generic(&c)?;
        }

        #[test]
        fn direct_combiner_gives_the_generic_paths_bits(c in direct_case(true)) {
            fast_matches_generic(&c)?;
        }

        #[test]
        fn direct_last_unit_after_others_gives_the_generic_paths_bits(c in direct_case(false)) {
            fast_matches_generic(&c)?;
        }

        #[test]
        fn direct_units_one_after_another_give_the_generic_paths_bits(c in chain_case()) {
            fast_matches_generic(&c)?;
        }
    }

    /// [`case`] with every unit present a [`direct_unit`] (some units
    /// left out), whose RGB function may be any DOT3 as well, so that most
    /// spans evaluate the units one after another (`TextureSetup::chain`).
    fn chain_case() -> impl Strategy<Value = Case> {
        // Mostly TEXTURE and PREVIOUS; PRIMARY_COLOR (direct on the first
        // unit only), TEXTUREn and CONSTANT now and then.
        let source = prop_oneof![8 => Just(0usize), 8 => Just(3usize), 1 => Just(2usize), 1 => Just(4usize), 1 => Just(1usize)];
        let operand = prop_oneof![8 => Just(0usize), 1 => Just(2usize), 1 => Just(1usize)];
        // REPLACE, MODULATE, or one of the four DOT3 functions.
        let rgb = prop_oneof![1 => Just(0usize), 2 => Just(1usize), 1 => Just(6usize), 1 => Just(7usize), 1 => Just(8usize), 1 => Just(9usize)];
        let unit = (unit_case(), (rgb, 0..2usize), 0..3usize, [(); 6].map(|_| source.clone()), [(); 6].map(|_| operand.clone()), proptest::bool::weighted(0.25), (proptest::bool::weighted(0.7), any::<[bool; 2]>()));
        (case(), proptest::collection::vec(unit, MAX_TEXTURE_UNITS)).prop_map(|(mut c, units)| {
            for (index, (u, (rgb, alpha), mode, mut sources, operands, present, (tidy, order))) in units.into_iter().enumerate() {
                let funcs = [rgb, alpha];
                if tidy {
                    // The two arguments TEXTURE and PREVIOUS, in either order.
                    for (k, swap) in order.into_iter().enumerate() {
                        (sources[3 * k], sources[3 * k + 1]) = if swap { (3, 0) } else { (0, 3) };
                    }
                }
                // Unit 0 always, the others at random; DOT3 only through COMBINE.
                let mode = if funcs[0] >= 6 { 2 } else { mode };
                c.units[index] = (index == 0 || present).then(|| direct_unit(u, index, funcs, mode, sources, operands));
            }
            c
        })
    }

    /// [`chain_case`] does what it is for: most of a fixed sample of its
    /// cases evaluate every unit directly one after another (and match the
    /// generic path), and some of those have a DOT3 unit.
    #[test]
    fn chain_cases_mostly_take_the_chain() {
        use proptest::strategy::ValueTree;
        use proptest::test_runner::TestRunner;
        let mut runner = TestRunner::deterministic();
        let strategy = chain_case();
        let (mut chain, mut dot3) = (0, 0);
        for _ in 0..400 {
            let c = strategy.new_tree(&mut runner).unwrap().current();
            if fast_matches_generic(&c).unwrap().chain {
                chain += 1;
                dot3 += c.units.iter().flatten().any(|u| u.combine.0 >= 6) as usize;
            }
        }
        assert!(chain > 150 && dot3 > 60, "{chain} of 400 cases took the chain, {dot3} of them with a DOT3 unit");
    }

    /// [`direct_case`] does what it is for: most of a fixed sample of its
    /// cases take the direct combiner (and match the generic path), alone
    /// and after other units.
    #[test]
    fn direct_cases_mostly_take_the_direct_combiner() {
        use proptest::strategy::ValueTree;
        use proptest::test_runner::TestRunner;
        for alone in [true, false] {
            let mut runner = TestRunner::deterministic();
            let strategy = direct_case(alone);
            let mut direct = 0;
            for _ in 0..400 {
                let c = strategy.new_tree(&mut runner).unwrap().current();
                if fast_matches_generic(&c).unwrap().direct {
                    direct += 1;
                }
            }
            assert!(direct > 150, "alone {alone}: {direct} of 400 cases took the direct combiner");
        }
    }

    /// A run of spans over the same pixels through the fragment pipeline,
    /// which skips texturing where the early depth test fails, against
    /// texturing every fragment and then the fragment operations: the same
    /// colour and depth bytes and the same sample counts.
    #[derive(Debug, Clone)]
    struct DepthCase {
        unit: UnitCase,
        depth: (GLenum, bool),
        alpha: Option<(GLenum, u8)>,
        blend: bool,
        spans: Vec<(Vec<f64>, Vec<[f32; 4]>, Vec<[f32; 2]>)>,
    }

    fn depth_case() -> impl Strategy<Value = DepthCase> {
        let span = (
            proptest::collection::vec(0.0f64..1.0, 16),
            proptest::collection::vec([0u32..=255, 0u32..=255, 0u32..=255, 0u32..=255].prop_map(|c| c.map(|v| v as f32)), 16),
            proptest::collection::vec([-2.0f32..2.0, -2.0f32..2.0], 16),
        );
        (
            unit_case(),
            (GL_NEVER..=GL_ALWAYS, any::<bool>()),
            proptest::option::of((GL_NEVER..=GL_ALWAYS, any::<u8>())),
            any::<bool>(),
            proptest::collection::vec(span, 1..6),
        )
            .prop_map(|(unit, depth, alpha, blend, spans)| DepthCase { unit, depth, alpha, blend, spans })
    }

    /// Under `hint`; `fixed` counts the spans the fixed-point path took.
    fn run_depth_case(c: &DepthCase, early: bool, hint: GLenum, fixed: &mut usize) -> (Vec<u8>, Vec<u32>, u64) {
        use crate::ffi::boundary::ExternalBuffer;
        use crate::fragment::{FragmentPipeline, FragmentSink, FragmentState};
        use crate::framebuffer::{ChannelType, ColorBuffer, DepthBuffer, Framebuffer, PixelLayout};
        const W: usize = 16;
        let mut mem = vec![7u8; 4 * W];
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.unwrap();
        let mut fb = Framebuffer {
            color: ColorBuffer::new(ext, W as i32, 1, PixelLayout::RGBA, ChannelType::U8),
            depth: Some(DepthBuffer::new(24, W as i32, 1)),
            stencil: None,
            accum: None,
            width: W as i32,
            height: 1,
        };
        fb.depth.as_mut().unwrap().data.fill(0x80_0000);
        let mut state = crate::state::State::new(W as i32, 1);
        let tc = Case { units: vec![Some(c.unit.clone())], len: 1, colors: vec![], coords: vec![], inv_w: vec![], grads: vec![], dead: vec![], origin: (0, 0), lod_eval: LodEvaluation::PerQuad, constant_q: vec![], levels: 255.0, compact_color: 0, compact_inv_w: false };
        state.texture = texture_state(&tc);
        let pf = &mut state.per_fragment;
        pf.depth_test = true;
        (pf.depth_func, pf.depth_mask) = c.depth;
        if let Some((func, r)) = c.alpha {
            pf.alpha_test = true;
            pf.set_alpha_func(func, r as f32 / 255.0).unwrap();
        }
        if c.blend {
            pf.blend = true;
            pf.set_blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).unwrap();
        }
        let fs = FragmentState::new(&state, &fb);
        let textures = TextureSetup::new(&state.texture, hint);
        let mut samples = 0;
        for (z, colors, st) in &c.spans {
            let mut pipe = FragmentPipeline::new(&mut fb, &fs, &textures);
            let sp = pipe.scratch();
            sp.begin(0, 0, W);
            for i in 0..W {
                sp.z[i] = z[i];
                for k in 0..4 {
                    sp.attrs[slot::COLOR + k][i] = colors[i][k] as f64;
                }
                sp.attrs[slot::TEX][i] = st[i][0] as f64;
                sp.attrs[slot::TEX + 1][i] = st[i][1] as f64;
                sp.attrs[slot::TEX + 3][i] = 1.0;
            }
            *fixed += pipe.fixed.is_some() as usize;
            if early {
                pipe.flush_scratch();
            } else if let Some(f) = pipe.fixed.as_deref_mut() {
                textures.apply_fixed(&pipe.span, &mut Scratch::new(), f, pipe.work.colour_mut());
                pipe.samples_passed += crate::fragment::process_converted(pipe.fb, pipe.state, &pipe.span, &mut pipe.work) as u64;
            } else {
                let mut scratch = Scratch::new();
                let rounded = matches!(pipe.state.path, crate::fragment::SpanPath::Rgba8(_));
                textures.apply_to_span(&mut pipe.span, 255.0, rounded, &mut scratch, &[true; SPAN_MAX]);
                pipe.samples_passed += crate::fragment::process_span(pipe.fb, pipe.state, &pipe.span, &mut pipe.work) as u64;
            }
            samples += pipe.samples_passed;
        }
        let depth = fb.depth.take().unwrap().data.to_vec();
        drop(fb);
        (mem, depth, samples)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(500))]

        #[test]
        fn early_depth_test_changes_no_byte(c in depth_case()) {
            let n = &mut 0;
            prop_assert_eq!(run_depth_case(&c, true, GL_DONT_CARE, n), run_depth_case(&c, false, GL_DONT_CARE, n));
            prop_assert_eq!(*n, 0);
        }

        /// The same on the fixed-point path of `GL_FASTEST`, which also
        /// leaves the fragments after a span's last live one untextured.
        #[test]
        fn early_depth_test_under_gl_fastest_changes_no_byte(c in depth_case()) {
            let n = &mut 0;
            prop_assert_eq!(run_depth_case(&c, true, GL_FASTEST, n), run_depth_case(&c, false, GL_FASTEST, n));
        }
    }

    #[test]
    fn depth_cases_under_gl_fastest_mostly_take_the_fixed_point_path() {
        use proptest::strategy::ValueTree;
        let mut runner = proptest::test_runner::TestRunner::deterministic();
        let (mut fixed, mut spans) = (0, 0);
        for _ in 0..200 {
            let c = depth_case().new_tree(&mut runner).unwrap().current();
            run_depth_case(&c, true, GL_FASTEST, &mut fixed);
            spans += c.spans.len();
        }
        assert!(fixed * 2 > spans, "{fixed} of {spans} spans on the fixed-point path");
    }
}
