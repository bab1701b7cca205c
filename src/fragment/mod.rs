//! Per-fragment operations (GL 1.5 chapter 4.1): fragments from the
//! rasterizer, tested and combined into the framebuffer.
//!
//! Takes: [`Span`]s of fragments (window position, depth, interpolated
//! attributes) and a [`FragmentState`] snapshot. Hands on: pixels to
//! [`crate::framebuffer`]. Reads: the snapshot only, never the GL state.
//!
//! Order: texturing ([`texturing`], §3.8), colour sum and fog ([`fog`],
//! §3.9–3.10), then (§4.1) pixel ownership and scissor (done by the
//! rasterizer's rectangle), colour conversion to the framebuffer's precision (§2.14.9),
//! [`alpha_test`], [`stencil`], [`depth`], [`blend`] (or [`logic_op`]),
//! dithering, and the colour mask. [`generic`] runs them for any state; it
//! is the reference that any specialised path must match bit for bit.
//! Before texturing, an early depth test reads (never writes) the depth
//! buffer so that fragments it is bound to discard are not textured
//! (without stencil only; it changes no byte, see [`early_depth`]).
//! [`rgba8`] is the 8-bit specialisation, for textured fragments too.
//! Under `GL_PERSPECTIVE_CORRECTION_HINT` `GL_FASTEST` a draw whose
//! texturing the fixed-point path takes ([`texturing::TextureSetup::apply_fixed`])
//! is textured straight into the 8-bit path's colours, taking the early
//! depth test on the spans [`early_depth::Sampling`] picks, and goes on
//! from the colour conversion's end.

pub mod alpha_test;
pub mod blend;
pub mod depth;
pub mod early_depth;
pub mod fog;
pub mod generic;
pub mod logic_op;
pub mod rgba8;
pub mod runs;
pub mod stencil;
pub mod texturing;

use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::framebuffer::{ChannelType, Framebuffer};
use crate::raster::AttrMask;
use crate::state::per_fragment::{BlendState, StencilState};
use crate::state::State;
use crate::vertex::slot;

/// Fragments per span: spans longer than this are cut.
pub const SPAN_MAX: usize = 64;

/// Lanes per vector step of the lane-wise loops over a span: eight `f64`
/// in an AVX-512 register.
pub const PAD: usize = 8;

/// `len` fragments rounded up to whole vector steps ([`PAD`]), at most
/// [`SPAN_MAX`]. Element-wise stages may compute the lanes from `len` up
/// to this (from whatever those lanes hold, and never read as results),
/// so that their loops need no one-by-one remainder
/// ([`crate::raster::lanes`]).
#[inline(always)]
pub fn padded(len: usize) -> usize {
    len.next_multiple_of(PAD).min(SPAN_MAX)
}

/// A horizontal run of fragments with their interpolated values.
///
/// Laid out in declaration order on a 64-byte boundary, the lanes first,
/// so that every lane array starts a cache line and an AVX-512 load or
/// store of eight lanes touches one line, not two.
#[repr(C, align(64))]
pub struct Span {
    /// Window z in [0, 1], before conversion to the depth buffer's format.
    pub z: [f64; SPAN_MAX],
    /// Interpolated attributes by slot; only the slots the state consumes
    /// are written.
    pub attrs: [[f64; SPAN_MAX]; slot::COUNT],
    /// 1/w_c at each fragment (linear in window coordinates, §3.5.1).
    pub inv_w: [f64; SPAN_MAX],
    pub x: i32,
    pub y: i32,
    pub len: usize,
    /// Bit `s` set: slot `s` has the same value at every fragment of the
    /// span (a specialised path may then convert it once).
    pub constant: u64,
    /// Bit `s` set: slot `s` is constant and only its fragment 0 is
    /// written ([`Span::expand_compact`] fills the rest). Only the
    /// 8-bit path, which reads a constant slot's fragment 0 alone, takes
    /// spans with compact slots; the sink expands them for every other
    /// reader. A subset of `constant`.
    pub compact: u64,
    /// `inv_w` is the same at every fragment and only its fragment 0 is
    /// written (as for `compact`).
    pub inv_w_compact: bool,
    /// For each interpolated texture-coordinate slot, the gradient of
    /// attribute/w_c in window x and y (constant over a triangle; zero for
    /// points and lines), and the same for 1/w_c: what texture LOD needs
    /// for exact derivatives (other slots' entries are not kept).
    pub grad: [[f64; 2]; slot::COUNT],
    pub inv_w_grad: [f64; 2],
}

impl Span {
    pub fn new() -> Self {
        Span {
            x: 0,
            y: 0,
            len: 0,
            z: [0.0; SPAN_MAX],
            attrs: [[0.0; SPAN_MAX]; slot::COUNT],
            constant: 0,
            compact: 0,
            inv_w: [1.0; SPAN_MAX],
            inv_w_compact: false,
            grad: [[0.0; 2]; slot::COUNT],
            inv_w_grad: [0.0; 2],
        }
    }

    /// Starts a span whose attributes have no gradients (points, lines,
    /// pixel rectangles).
    pub fn begin(&mut self, x: i32, y: i32, len: usize) {
        self.begin_planar(x, y, len);
        self.grad = [[0.0; 2]; slot::COUNT];
        self.inv_w_grad = [0.0; 2];
    }

    /// Starts a span of a primitive with attribute planes, keeping
    /// `inv_w_grad` and the gradients: the primitive's rasterizer sets
    /// them (once for all its spans) for every slot the fragment stage
    /// consumes (the others are never read, and are left as they were).
    #[inline]
    pub fn begin_planar(&mut self, x: i32, y: i32, len: usize) {
        self.x = x;
        self.y = y;
        self.len = len;
        self.constant = 0;
        self.compact = 0;
        self.inv_w_compact = false;
    }

    /// Fills every compact slot (and a compact `inv_w`) from its fragment
    /// 0, so that every fragment holds its value.
    pub fn expand_compact(&mut self) {
        self.expand_compact_but(0);
    }

    /// [`Self::expand_compact`] but for the slots of `keep` (a mask of
    /// slots), which stay compact for a reader that takes them so.
    pub fn expand_compact_but(&mut self, keep: u64) {
        self.expand_compact_keeping(keep, false);
    }

    /// [`Self::expand_compact_but`], keeping a compact `inv_w` as well
    /// where `keep_inv_w`.
    pub fn expand_compact_keeping(&mut self, keep: u64, keep_inv_w: bool) {
        if self.compact & !keep != 0 || (self.inv_w_compact && !keep_inv_w) {
            expand_compact(self, keep, keep_inv_w);
        }
    }

    /// Whether slot `s` is constant over the span.
    #[inline]
    pub fn is_constant(&self, s: usize) -> bool {
        (self.constant >> s) & 1 == 1
    }

    /// Whether all four slots from `first` are constant over the span.
    #[inline]
    pub fn is_constant4(&self, first: usize) -> bool {
        (self.constant >> first) & 0xF == 0xF
    }

    /// The primary colour of fragment `i`.
    #[inline]
    pub fn color(&self, i: usize) -> [f64; 4] {
        let c = slot::COLOR;
        [self.attrs[c][i], self.attrs[c + 1][i], self.attrs[c + 2][i], self.attrs[c + 3][i]]
    }
}

crate::cpu::multiversioned! {
    avx512 if span.len >= crate::cpu::WIDE_SPAN;
    /// [`Span::expand_compact_keeping`]'s fills, compiled for the wide stores too.
    fn expand_compact(span: &mut Span, keep: u64, keep_inv_w: bool) {
        let len = span.len.min(SPAN_MAX);
        let mut bits = span.compact & !keep;
        while bits != 0 {
            let s = bits.trailing_zeros() as usize;
            if let Some(lane) = span.attrs.get_mut(s) {
                let v = lane[0];
                lane[..len].fill(v);
            }
            bits &= bits - 1;
        }
        if span.inv_w_compact && !keep_inv_w {
            let v = span.inv_w[0];
            span.inv_w[..len].fill(v);
            span.inv_w_compact = false;
        }
        span.compact &= keep;
    }
}

impl Default for Span {
    fn default() -> Self {
        Self::new()
    }
}

/// Where rasterizers send spans: they fill the sink's scratch span, then
/// hand it on with `flush_scratch` (one span buffer per draw, not per
/// primitive).
pub trait FragmentSink {
    fn scratch(&mut self) -> &mut Span;
    fn flush_scratch(&mut self);
    /// A hint that fragments in pixels `x0..=x1` of rows `y0..=y1` follow
    /// (the sink may fetch their memory ahead); changes no result.
    fn expect(&mut self, _x0: i32, _x1: i32, _y0: i32, _y1: i32) {}
    /// A hint that fragments in pixels `x0..=x1` of row `y` follow, a few
    /// rows on in the primitive being drawn; changes no result.
    fn expect_row(&mut self, _x0: i32, _x1: i32, _y: i32) {}
    /// Fragments `x..x + len` of row `y` (within the primitive's
    /// rectangle), each with the values of the scratch span's fragment 0,
    /// whose every consumed slot is compact and whose z is not read. A
    /// sink that can store the run at once does so and returns `true`;
    /// `false` (the default) asks for it as spans. The answer depends on
    /// the state alone, so it is the same for every run of a primitive.
    fn uniform_run(&mut self, _x: i32, _y: i32, _len: usize) -> bool {
        false
    }
    /// Whether the sink takes packed spans ([`Self::flush_packed`]): the
    /// answer depends on the state alone, so it is the same for every
    /// primitive of a draw.
    fn packs(&self) -> bool {
        false
    }
    /// The scratch span as fragments of several rows of one primitive,
    /// each of `segments` taking the fragments after the one before it at
    /// consecutive pixels of its row (no pixel twice). Only called where
    /// [`Self::packs`] said so; the results are those of sending each
    /// segment as a span of its own.
    fn flush_packed(&mut self, _segments: &[Segment]) {}
}

/// One row's run of a packed span ([`FragmentSink::flush_packed`]):
/// `len` fragments at pixels `x..x + len` of row `y`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Segment {
    pub x: i32,
    pub y: i32,
    pub len: u32,
}

/// Depth test state, present only when the test is on and a depth buffer
/// exists (with no depth buffer the test always passes, §4.1.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthTest {
    pub func: GLenum,
    pub write: bool,
}

/// Everything the fragment stage reads, validated and derived once per
/// state change (DESIGN: "a stage reads the state it needs through a
/// derived, validated snapshot").
#[derive(Clone, Debug)]
pub struct FragmentState {
    /// Function and reference, converted like an alpha value (§4.1.4).
    pub alpha_test: Option<(GLenum, f64)>,
    /// The same test over the 8-bit alpha levels, for the 8-bit path.
    pub alpha_levels: Option<alpha_test::Levels>,
    pub stencil: Option<StencilState>,
    pub depth: Option<DepthTest>,
    /// Blending, when on and no logic op replaces it (§4.1.10).
    pub blend: Option<BlendState>,
    /// Logic op, when on and the buffer is fixed point.
    pub logic_op: Option<GLenum>,
    pub color_mask: [bool; 4],
    /// `2ⁿ − 1` of the colour buffer, `None` for float buffers.
    pub color_max: Option<f64>,
    pub channel_type: Option<ChannelType>,
    /// Float buffers clamp colours unless `OSMesaColorClamp(GL_FALSE)`.
    pub clamp_color: bool,
    pub has_color_buffer: bool,
    /// Channels per pixel of the colour buffer (3 or 4).
    pub color_channels: usize,
    /// Fog (§3.10), when `GL_FOG` is on.
    pub fog: Option<fog::Fog>,
    /// Colour sum (§3.9): `GL_COLOR_SUM`, or separate-specular lighting
    /// ([`fog::color_sum_applies`]).
    pub color_sum: bool,
    /// The span function chosen for this state.
    pub path: SpanPath,
    /// Attributes the rasterizer must interpolate.
    pub attr_mask: AttrMask,
}

/// Which span function runs a state: the generic path, or a specialisation
/// that is tested to give the same bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpanPath {
    Generic,
    Rgba8(rgba8::Rgba8Path),
}

impl FragmentState {
    /// The snapshot of `state` for `fb`, with its span path chosen.
    pub fn new(state: &State, fb: &Framebuffer) -> Self {
        let mut fs = Self::derive(state, fb);
        if !force_generic() {
            if let Some(p) = rgba8::select(&fs) {
                fs.path = SpanPath::Rgba8(p);
            }
        }
        fs
    }

    pub(crate) fn derive(state: &State, fb: &Framebuffer) -> Self {
        let pf = &state.per_fragment;
        let color = fb.color.as_ref();
        let color_max = color.and_then(|c| c.ty.max_value());
        let quantize = |v: f64| match color_max {
            Some(m) => (v * m + 0.5).floor() / m,
            None => v,
        };
        let color_sum = fog::color_sum_applies(state);
        let fog = state.fog.enabled.then(|| fog::Fog::new(&state.fog));
        let mut attr_mask = AttrMask::new(&[(slot::COLOR, slot::COLOR + 4)]);
        if color_sum {
            attr_mask.add((slot::SECONDARY, slot::SECONDARY + 4));
        }
        if fog.is_some() {
            attr_mask.add((slot::FOG, slot::FOG + 1));
        }
        let depth = (pf.depth_test && fb.depth.is_some()).then_some(DepthTest { func: pf.depth_func, write: pf.depth_mask });
        attr_mask.depth = depth.is_some();
        let alpha_test = pf.alpha_test.then(|| (pf.alpha_func, quantize(pf.alpha_ref as f64)));
        FragmentState {
            alpha_test,
            alpha_levels: alpha_test.map(|(func, reference)| alpha_test::Levels::new(func, reference)),
            stencil: (pf.stencil_test && fb.stencil.is_some()).then_some(pf.stencil),
            depth,
            blend: (pf.blend && !(pf.color_logic_op && color_max.is_some())).then_some(pf.blend_state),
            logic_op: (pf.color_logic_op && color_max.is_some() && pf.logic_op != GL_COPY).then_some(pf.logic_op),
            color_mask: pf.color_mask,
            color_max,
            channel_type: color.map(|c| c.ty),
            clamp_color: color.map_or(true, |c| c.clamp || c.ty != ChannelType::F32),
            has_color_buffer: color.is_some() && pf.draw_buffer != GL_NONE,
            color_channels: color.map_or(0, |c| c.layout.channels),
            fog,
            color_sum,
            path: SpanPath::Generic,
            attr_mask,
        }
    }
}

/// The fragment stage bound to a framebuffer: the sink rasterizers write to.
pub struct FragmentPipeline<'a> {
    pub fb: &'a mut Framebuffer,
    pub state: &'a FragmentState,
    pub textures: &'a texturing::TextureSetup<'a>,
    pub span: Box<Span>,
    /// Working memory of the textured span path (none without texturing).
    pub texture_scratch: Option<Box<texturing::Scratch>>,
    /// Working memory of the 8-bit path.
    pub work: Box<rgba8::Work>,
    /// Fragments that passed the alpha, stencil and depth tests.
    pub samples_passed: u64,
    /// Spans reach the 8-bit path untextured, which reads compact slots as
    /// they are; every other reader gets them expanded.
    reads_compact: bool,
    /// Uniform runs are stored at once: the 8-bit path with no test, blend
    /// or texture.
    stores_runs: bool,
    /// Spans are textured in fixed point straight into the 8-bit path's
    /// colours (`GL_FASTEST`, [`texturing::TextureSetup::apply_fixed`]),
    /// with this working memory.
    fixed: Option<Box<texturing::FixedScratch>>,
    /// The pixels of the primitive before this one, `[x0, x1, y0, y1]`
    /// inclusive ([`FragmentSink::expect`]).
    previous: [i32; 4],
    /// How often the fixed-point path's spans take the early depth test,
    /// where it can discard anything ([`early_depth::applies`]).
    early_sampling: Option<early_depth::Sampling>,
    /// Textured spans on the 8-bit path with a depth test and no test
    /// before it: the early depth test is the depth test
    /// ([`early_depth::is_last`]), run once, before texturing.
    early_is_last: bool,
}

/// How close to the primitive before it (in pixels, on each side) a
/// primitive's rectangle lies when [`FragmentSink::expect`] fetches
/// nothing ahead: a mesh drawn in order moves to a neighbour whose rows
/// the last primitives brought into the cache, and the hint then only
/// costs its loop (the per-vertex-colour and lit meshes, one thread: 6 %
/// faster without it; 23.32 -> 21.89 and 27.01 -> 25.43 ms fastest of 120
/// and 80 alternating frames). Scattered small triangles keep it (the
/// 100,000-triangle scenes: 12-16 % slower without it).
const NEIGHBOUR_PIXELS: i32 = 32;

impl<'a> FragmentPipeline<'a> {
    pub fn new(fb: &'a mut Framebuffer, state: &'a FragmentState, textures: &'a texturing::TextureSetup<'a>) -> Self {
        let texture_scratch = textures.is_active().then(texturing::Scratch::new);
        let reads_compact = texture_scratch.is_none() && matches!(state.path, SpanPath::Rgba8(_));
        let plain = matches!(state.path, SpanPath::Rgba8(rgba8::Rgba8Path { depth: false, blend: false }));
        let stores_runs = reads_compact && plain && state.alpha_test.is_none();
        let fixed = (!textures.fixed.is_empty() && matches!(state.path, SpanPath::Rgba8(_))).then(texturing::FixedScratch::new);
        let early_sampling = early_depth::applies(fb, state).then(early_depth::Sampling::default);
        let depth_path = matches!(state.path, SpanPath::Rgba8(rgba8::Rgba8Path { depth: true, .. }));
        let early_is_last = texture_scratch.is_some() && fixed.is_none() && depth_path && early_depth::is_last(fb, state);
        FragmentPipeline { fb, state, textures, span: Box::default(), texture_scratch, work: rgba8::Work::new(), samples_passed: 0, reads_compact, stores_runs, fixed, previous: [i32::MIN; 4], early_sampling, early_is_last }
    }
}

impl FragmentSink for FragmentPipeline<'_> {
    fn scratch(&mut self) -> &mut Span {
        &mut self.span
    }

    fn expect(&mut self, x0: i32, x1: i32, y0: i32, y1: i32) {
        let [px0, px1, py0, py1] = self.previous;
        let near = |a0: i32, a1: i32, b0: i32, b1: i32| a0 <= b1.saturating_add(NEIGHBOUR_PIXELS) && b0 <= a1.saturating_add(NEIGHBOUR_PIXELS);
        if !(near(x0, x1, px0, px1) && near(y0, y1, py0, py1)) {
            self.fb.prefetch(x0, x1, y0, y1);
        }
        self.previous = [x0, x1, y0, y1];
    }

    fn expect_row(&mut self, x0: i32, x1: i32, y: i32) {
        self.fb.prefetch_row(x0, x1, y);
    }

    fn uniform_run(&mut self, x: i32, y: i32, len: usize) -> bool {
        if !self.stores_runs || !self.span.is_constant4(slot::COLOR) {
            return false;
        }
        rgba8::store_run(self.fb, self.span.color(0), x, y, len);
        self.samples_passed += len as u64;
        true
    }

    fn packs(&self) -> bool {
        // Untextured spans on the 8-bit path: its operations are
        // element-wise but for the buffers' loads and stores.
        self.reads_compact
    }

    fn flush_packed(&mut self, segments: &[Segment]) {
        // `packs` (untextured, so `reads_compact`) holds: the span is as
        // the rasterizer wrote it, on the 8-bit path.
        if let SpanPath::Rgba8(p) = self.state.path {
            let (fb, fs, span) = (&mut *self.fb, self.state, &*self.span);
            self.samples_passed += rgba8_packed(p, fb, fs, span, &mut self.work, segments) as u64;
        }
    }

    fn flush_scratch(&mut self) {
        if let Some(fixed) = self.fixed.as_deref_mut() {
            if let Some(scratch) = self.texture_scratch.as_deref_mut() {
                let (keep, keep_inv_w) = self.textures.fixed_compact_slots();
                self.span.expand_compact_keeping(keep, keep_inv_w);
                // Where the early test is taken, fragments after the last
                // that can pass the depth test are not textured (their
                // colour is never read), and a span none of whose
                // fragments can pass is done.
                let len = self.span.len.min(SPAN_MAX);
                let mut textured = len;
                let sampling = self.early_sampling.as_mut();
                if let Some(sampling) = sampling.and_then(|s| s.wants_test().then_some(s)) {
                    let mut live = [false; SPAN_MAX];
                    let passing = early_depth::live(self.fb, self.state, &self.span, &mut live, false);
                    sampling.record(len, len - passing);
                    if passing == 0 {
                        return;
                    }
                    textured = live[..len].iter().rposition(|&l| l).map_or(0, |i| i + 1);
                }
                self.span.len = textured;
                self.textures.apply_fixed(&self.span, scratch, fixed, self.work.colour_mut());
                self.span.len = len;
                let (fb, fs, span) = (&mut *self.fb, self.state, &*self.span);
                self.samples_passed += process_converted(fb, fs, span, &mut self.work) as u64;
                return;
            }
        }
        if !self.reads_compact {
            // Texturing takes the slots it reads compact as they are (a
            // compact colour for the direct combiner, the constant
            // coordinates of units without a level of detail).
            let (keep, keep_inv_w) = if self.texture_scratch.is_some() { (self.textures.compact_slots_read(), self.textures.reads_inv_w_compact()) } else { (0, false) };
            self.span.expand_compact_keeping(keep, keep_inv_w);
        }
        if let Some(scratch) = self.texture_scratch.as_deref_mut() {
            // The early test's flags in the 8-bit path's array, which that
            // path rewrites for its own tests, or takes as they are where
            // this test is the depth test.
            let live = &mut self.work.live;
            let last = self.early_is_last;
            // No fragment can pass: nothing to texture, and (without
            // stencil, as the early test is) nothing the tests would store.
            // (Texturing skips dead fragments within a span by itself.)
            let passing = early_depth::live(self.fb, self.state, &self.span, live, last);
            if passing == 0 {
                return;
            }
            // On the 8-bit path the colour is only rounded to 8 bits next.
            let rounded = matches!(self.state.path, SpanPath::Rgba8(_));
            self.textures.apply_to_span(&mut self.span, self.state.color_max.unwrap_or(1.0), rounded, scratch, live);
            if let (true, SpanPath::Rgba8(p)) = (last, self.state.path) {
                let (fb, fs, span) = (&mut *self.fb, self.state, &*self.span);
                self.samples_passed += rgba8_span::<false>(p, fb, fs, span, &mut self.work, Some(passing as u32)) as u64;
                return;
            }
            // The 8-bit path reads compact slots as they are; the generic
            // one gets every slot texturing left compact expanded.
            if matches!(self.state.path, SpanPath::Generic) {
                self.span.expand_compact();
            }
        }
        let (fb, fs, span) = (&mut *self.fb, self.state, &*self.span);
        self.samples_passed += process_span(fb, fs, span, &mut self.work) as u64;
    }
}

/// Runs a span through the fragment operations on the path `fs` selected
/// (`work` is the 8-bit path's working memory); returns how many of its
/// fragments passed the depth test.
pub fn process_span(fb: &mut Framebuffer, fs: &FragmentState, span: &Span, work: &mut rgba8::Work) -> u32 {
    match fs.path {
        SpanPath::Generic => generic::process_span(fb, fs, span),
        SpanPath::Rgba8(p) => rgba8_span::<false>(p, fb, fs, span, work, None),
    }
}

/// [`process_span`] for a span whose colours are already 8-bit, in the
/// 8-bit path's working memory ([`rgba8::Work::colour_mut`]); a state on
/// the generic path stores nothing.
fn process_converted(fb: &mut Framebuffer, fs: &FragmentState, span: &Span, work: &mut rgba8::Work) -> u32 {
    match fs.path {
        SpanPath::Generic => 0,
        SpanPath::Rgba8(p) => rgba8_span::<true>(p, fb, fs, span, work, None),
    }
}

/// The 8-bit path's span function for `p` (`CONVERTED` as there).
fn rgba8_span<const CONVERTED: bool>(p: rgba8::Rgba8Path, fb: &mut Framebuffer, fs: &FragmentState, span: &Span, work: &mut rgba8::Work, tested: Option<u32>) -> u32 {
    use rgba8::Rgba8Path;
    match p {
        Rgba8Path { depth: false, blend: false } => rgba8::process_span::<false, false, CONVERTED>(fb, fs, span, work, tested),
        Rgba8Path { depth: true, blend: false } => rgba8::process_span::<true, false, CONVERTED>(fb, fs, span, work, tested),
        Rgba8Path { depth: false, blend: true } => rgba8::process_span::<false, true, CONVERTED>(fb, fs, span, work, tested),
        Rgba8Path { depth: true, blend: true } => rgba8::process_span::<true, true, CONVERTED>(fb, fs, span, work, tested),
    }
}

/// [`rgba8_span`] for a packed span ([`FragmentSink::flush_packed`]).
fn rgba8_packed(p: rgba8::Rgba8Path, fb: &mut Framebuffer, fs: &FragmentState, span: &Span, work: &mut rgba8::Work, segments: &[Segment]) -> u32 {
    use rgba8::Rgba8Path;
    match p {
        Rgba8Path { depth: false, blend: false } => rgba8::process_packed::<false, false>(fb, fs, span, work, segments),
        Rgba8Path { depth: true, blend: false } => rgba8::process_packed::<true, false>(fb, fs, span, work, segments),
        Rgba8Path { depth: false, blend: true } => rgba8::process_packed::<false, true>(fb, fs, span, work, segments),
        Rgba8Path { depth: true, blend: true } => rgba8::process_packed::<true, true>(fb, fs, span, work, segments),
    }
}

/// `func(a, b)` for the eight comparison functions (§4.1.4–4.1.6).
#[inline]
pub fn compare<T: PartialOrd>(func: GLenum, a: T, b: T) -> bool {
    match func {
        GL_NEVER => false,
        GL_LESS => a < b,
        GL_EQUAL => a == b,
        GL_LEQUAL => a <= b,
        GL_GREATER => a > b,
        GL_NOTEQUAL => a != b,
        GL_GEQUAL => a >= b,
        _ => true,
    }
}

/// `SOFTGL_GENERIC=1` runs every state on the generic path (for comparing
/// against it and measuring what the specialisations gain); the reference
/// mode implies it.
pub(crate) fn force_generic() -> bool {
    static FORCE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *FORCE.get_or_init(|| reference() || env_flag("SOFTGL_GENERIC"))
}

/// `SOFTGL_REFERENCE=1`: the reference mode, the spec's real-number
/// equations in `f64` with no approximation a fast path may take. Every
/// stage already computes in `f64` (vertex transformation, lighting,
/// clipping, interpolation, filtering, combiners, blending) and rounds only
/// where the spec converts to the framebuffer's fixed point; the reference
/// mode adds what the default leaves out on purpose: it runs the generic
/// fragment path (no specialisation) and evaluates texture λ exactly per
/// fragment (§3.8.8's ρ from the exact derivatives, as under
/// `GL_PERSPECTIVE_CORRECTION_HINT` `GL_NICEST`) whatever the hint. It
/// shares the rasterizer's coverage rule, so against it a fast path's error
/// is arithmetic, never edge placement.
pub(crate) fn reference() -> bool {
    static REFERENCE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *REFERENCE.get_or_init(|| env_flag("SOFTGL_REFERENCE"))
}

/// An environment switch: set, and not `0`.
fn env_flag(name: &str) -> bool {
    std::env::var_os(name).is_some_and(|v| v != "0")
}
