//! Triangle rasterization (GL 1.5 §3.5.1): which pixel centres a triangle
//! covers, and the barycentric interpolation of depth (linear in window
//! space) and attributes (perspective-correct, through 1/w).
//!
//! Coverage: vertices are snapped to 1/256 pixel; a pixel centre is inside
//! when all three integer edge functions are positive, or zero on an edge
//! that the tie-break rule owns (edges pointing down, or pointing right on
//! a horizontal edge, for a counter-clockwise triangle). Each span's extent
//! is solved exactly per row, so no pixel test is repeated. Vertex order is
//! made canonical (counter-clockwise, lowest vertex first), so the same
//! triangle gives bit-identical fragments whatever primitive type or vertex
//! order it came from (the invariance rules of Appendix A).
//!
//! Hands spans (at most `SPAN_MAX` fragments of one row) to a
//! `FragmentSink`, row by row from the bottom; a large triangle also tells
//! the sink, two rows ahead, which pixels of a row come next, so that
//! their framebuffer memory is fetched while the rows before are drawn. A
//! small one goes, to a sink that takes them, as one packed span: its
//! rows' runs one after another, each fragment with the values its row's
//! span would give it.

use super::lanes::{self, LANE};
use super::{AttrMask, Corner, SUBPIXEL_SCALE};
use crate::vertex::slot;
use crate::fragment::{FragmentSink, Segment, Span, SPAN_MAX};
use crate::framebuffer::clear::PixelRect;

#[derive(Clone, Copy)]
struct Fixed {
    x: i64,
    y: i64,
}

fn snap(v: &Corner) -> Fixed {
    let round = crate::numeric::round;
    Fixed { x: round(v.x * SUBPIXEL_SCALE) as i64, y: round(v.y * SUBPIXEL_SCALE) as i64 }
}

/// One edge function `E(p) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x)`.
#[derive(Clone, Copy)]
struct Edge {
    a: Fixed,
    dx: i64,
    dy: i64,
    /// 0 when the edge owns pixels exactly on it, else 1.
    bias: i64,
    /// `1 / step_x()` (infinite on a horizontal edge, where it is not
    /// read): [`row_extent`] solves each row with a product, not a division.
    inv_step: f64,
}

impl Edge {
    fn new(a: Fixed, b: Fixed) -> Self {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let owns = dy < 0 || (dy == 0 && dx > 0);
        Edge { a, dx, dy, bias: if owns { 0 } else { 1 }, inv_step: 1.0 / (-dy * 256) as f64 }
    }

    /// E at pixel centre (px, py).
    #[inline]
    fn at(&self, px: i64, py: i64) -> i64 {
        let (cx, cy) = (px * 256 + 128, py * 256 + 128);
        self.dx * (cy - self.a.y) - self.dy * (cx - self.a.x)
    }

    /// Change of E for one pixel step in x.
    #[inline]
    fn step_x(&self) -> i64 {
        -self.dy * 256
    }
}

/// Signed twice-area of the snapped triangle (positive: counter-clockwise).
pub fn snapped_area(v: [&Corner; 3]) -> i64 {
    let [a, b, c] = v.map(snap);
    (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)
}

/// Rasterizes one triangle into `sink`, restricted to `rect`; with a
/// polygon stipple (§3.5.6), only the pixels whose bit (x mod 32 of row
/// y mod 32) is set.
/// `scratch` is working memory kept across triangles (its contents do
/// not matter), so that no triangle clears or copies its set-up.
pub fn rasterize(v: [&Corner; 3], rect: PixelRect, mask: &AttrMask, stipple: Option<&[u32; 32]>, scratch: &mut TriangleScratch, sink: &mut impl FragmentSink) {
    let mut p = v.map(snap);
    // Where each corner comes from: the corners are read once, in their
    // final order, from where the caller wrote them. (Swapped and rotated
    // as an array, they were copied, and the copy read sixteen bytes
    // written eight at a time, which waits for both stores: a tenth of
    // this function's time on the lit mesh.)
    let mut from = [0, 1, 2];
    let mut area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
    if area == 0 {
        return;
    }
    if area < 0 {
        p.swap(1, 2);
        from.swap(1, 2);
        area = -area;
    }
    // Canonical rotation: the lowest (then leftmost) vertex first.
    let first = (0..3).min_by_key(|&i| (p[i].y, p[i].x)).unwrap_or(0);
    // Written out: `rotate_left` on three elements is a call to memcpy.
    let turn = [first, (first + 1) % 3, (first + 2) % 3];
    let (p, v) = (turn.map(|i| p[i]), turn.map(|i| v[from[i]]));

    // Bounding box of pixel centres, clipped to the rectangle.
    let min_x = p.iter().map(|q| q.x).min().unwrap_or(0);
    let max_x = p.iter().map(|q| q.x).max().unwrap_or(0);
    let min_y = p.iter().map(|q| q.y).min().unwrap_or(0);
    let max_y = p.iter().map(|q| q.y).max().unwrap_or(0);
    let px0 = ceil_div(min_x - 128, 256).max(rect.x0 as i64);
    let px1 = floor_div(max_x - 128, 256).min(rect.x1 as i64 - 1);
    let py0 = ceil_div(min_y - 128, 256).max(rect.y0 as i64);
    let py1 = floor_div(max_y - 128, 256).min(rect.y1 as i64 - 1);
    if px0 > px1 || py0 > py1 {
        return;
    }

    // e[k] is the edge opposite vertex k; its value over the area is vertex
    // k's barycentric weight.
    let e = [Edge::new(p[1], p[2]), Edge::new(p[2], p[0]), Edge::new(p[0], p[1])];
    let inv_area = 1.0 / area as f64;
    // The barycentric weights of a span's fragments are written before
    // they are read.
    let TriangleScratch { setup, l1, l2 } = scratch;
    setup.init(v, mask, &e, inv_area);
    let setup = &*setup;
    // The gradients are the triangle's: written once, kept by every span.
    setup.write_gradients(sink.scratch());
    // Nothing varies and z is not read: every fragment has the values of
    // the first, so a sink that can may take whole rows at once.
    let runs = !setup.weighted && stipple.is_none();
    if runs {
        let span = sink.scratch();
        span.begin_planar(px0 as i32, py0 as i32, 1);
        fill_span(setup, span, 1, l1, l2);
    }

    let mut row = Row { setup, e: &e, inv_area, stipple, runs, l1, l2 };
    // On a large triangle, each row's extent is solved ROWS_AHEAD rows
    // before it is drawn, and its memory asked for then (a ring indexed by
    // row). A smaller one's rows come with its primitive's hint
    // (`FragmentSink::expect`) or from its neighbours' in the cache. Two
    // loops: with the test inside one, the small triangles' loop was
    // compiled worse (the 100,000-triangle scenes 5 % slower).
    // Packed spans for a sink that takes them, where the triangle is
    // narrow (each row fits a span) or short (PACKED_ROWS rows at most):
    // a row of a mid-sized triangle is a few fragments, and each span
    // costs its stages' set-up whatever its length.
    let packs = !row.runs && stipple.is_none() && sink.packs();
    if packs && (px1 - px0 < SPAN_MAX as i64 || py1 - py0 < PACKED_ROWS as i64) {
        row.draw_packed(sink, px0, px1, py0, py1);
    } else if py1 - py0 >= TALL_ROWS && px1 - px0 >= WIDE_PIXELS {
        let mut extents = [(0i64, -1i64); EXTENT_RING];
        for py in py0..py0 + ROWS_AHEAD as i64 {
            extents[py as usize % EXTENT_RING] = row_extent(&e, px0, px1, py);
        }
        for py in py0..=py1 {
            let ahead = py + ROWS_AHEAD as i64;
            if ahead <= py1 {
                let (lo, hi) = row_extent(&e, px0, px1, ahead);
                extents[ahead as usize % EXTENT_RING] = (lo, hi);
                if lo <= hi && hi - lo < NARROW_ROW {
                    sink.expect_row(lo as i32, hi as i32, ahead as i32);
                }
            }
            let (lo, hi) = extents[py as usize % EXTENT_RING];
            row.draw(sink, py, lo, hi);
        }
    } else {
        for py in py0..=py1 {
            let (lo, hi) = row_extent(&e, px0, px1, py);
            row.draw(sink, py, lo, hi);
        }
    }
}

/// Rows of a triangle one packed span holds at most ([`Row::draw_packed`],
/// for a sink that packs spans, [`FragmentSink::packs`]), and the rows
/// whose extents are solved together.
const PACKED_ROWS: usize = 16;

/// Rows gathered for one packed span ([`Row::draw_packed`]): `rows`
/// segments of `total` fragments, at most [`SPAN_MAX`].
struct Pack {
    segments: [Segment; PACKED_ROWS],
    rows: usize,
    total: usize,
}

/// What drawing one row of a triangle reads: its set-up, edges and
/// stipple, whether rows may still go to the sink as uniform runs, and
/// the barycentric weights' scratch.
struct Row<'a> {
    setup: &'a Interpolation,
    e: &'a [Edge; 3],
    inv_area: f64,
    stipple: Option<&'a [u32; 32]>,
    runs: bool,
    l1: &'a mut [f64; SPAN_MAX],
    l2: &'a mut [f64; SPAN_MAX],
}

impl Row<'_> {
    /// Sends the rows `py0..=py1` within `px0..=px1` as packed spans: runs
    /// of consecutive rows of at most [`SPAN_MAX`] fragments together
    /// ([`PACKED_ROWS`] rows at most), a row longer than that by itself
    /// ([`Self::draw`]). Each fragment's values are those [`Self::draw`]
    /// gives it: its weights come from its own row's exact edge values,
    /// and every later loop is element-wise.
    #[inline(always)]
    fn draw_packed(&mut self, sink: &mut impl FragmentSink, px0: i64, px1: i64, py0: i64, py1: i64) {
        let mut pack = Pack { segments: [Segment::default(); PACKED_ROWS], rows: 0, total: 0 };
        let (mut lo, mut hi) = ([0; PACKED_ROWS], [0; PACKED_ROWS]);
        let mut g0 = py0;
        while g0 <= py1 {
            // The extents of PACKED_ROWS rows at once.
            row_extents(self.e, px0, px1, g0, &mut lo, &mut hi);
            let rows = (py1 - g0 + 1).min(PACKED_ROWS as i64) as usize;
            for (r, (&lo, &hi)) in lo.iter().zip(&hi).enumerate().take(rows) {
                if lo > hi {
                    continue;
                }
                let (x, y, len) = (px0 + lo, g0 + r as i64, (hi - lo + 1) as usize);
                if len > SPAN_MAX {
                    self.flush_pack(sink, &mut pack);
                    self.draw_long_row(sink, y, x, x + len as i64 - 1);
                    continue;
                }
                if pack.total + len > SPAN_MAX || pack.rows == PACKED_ROWS {
                    self.flush_pack(sink, &mut pack);
                }
                pack.segments[pack.rows] = Segment { x: x as i32, y: y as i32, len: len as u32 };
                pack.rows += 1;
                pack.total += len;
            }
            g0 += PACKED_ROWS as i64;
        }
        self.flush_pack(sink, &mut pack);
    }

    /// Sends `pack`'s rows as one packed span and empties it. Out of line,
    /// so that the packing loop, which calls it from three places, stays
    /// small (inlined thrice: within noise, 100,000 triangles at 1024²
    /// 106.9 against 103.5 ms, the lit mesh 27.4 against 27.9).
    #[inline(never)]
    fn flush_pack(&mut self, sink: &mut impl FragmentSink, pack: &mut Pack) {
        let segments = &pack.segments[..pack.rows];
        let total = pack.total;
        (pack.rows, pack.total) = (0, 0);
        let Some(first) = segments.first() else { return };
        let (setup, e, inv_area) = (self.setup, self.e, self.inv_area);
        let span = sink.scratch();
        span.begin_planar(first.x, first.y, total);
        if setup.weighted {
            packed_barycentric(e, segments, inv_area, self.l1, self.l2);
        }
        fill_span(setup, span, total, self.l1, self.l2);
        sink.flush_packed(segments);
    }

    /// [`Self::draw`], out of line, for a packed triangle's row too long to
    /// pack.
    #[inline(never)]
    fn draw_long_row(&mut self, sink: &mut impl FragmentSink, py: i64, lo: i64, hi: i64) {
        self.draw(sink, py, lo, hi);
    }

    /// Sends pixels `lo..=hi` of row `py` to `sink`: as one uniform run
    /// if it takes them so, else as spans of at most [`SPAN_MAX`]
    /// stippled-in fragments.
    #[inline(always)]
    fn draw(&mut self, sink: &mut impl FragmentSink, py: i64, lo: i64, hi: i64) {
        let (setup, e, inv_area, stipple) = (self.setup, self.e, self.inv_area, self.stipple);
        if self.runs && lo <= hi {
            if sink.uniform_run(lo as i32, py as i32, (hi - lo + 1) as usize) {
                return;
            }
            self.runs = false;
        }
        let mut x = lo;
        while x <= hi {
            let on = |x: i64| stipple.is_none_or(|p| (p[(py & 31) as usize] >> (x & 31)) & 1 == 1);
            if !on(x) {
                x += 1;
                continue;
            }
            let mut len = ((hi - x + 1) as usize).min(SPAN_MAX);
            if stipple.is_some() {
                len = (1..len).find(|&k| !on(x + k as i64)).unwrap_or(len);
            }
            let span = sink.scratch();
            span.begin_planar(x as i32, py as i32, len);
            // Exact integer edge values, converted per pixel: the weights of a
            // pixel do not depend on where its span starts.
            if setup.weighted {
                span_weights(e[1].at(x, py), e[1].step_x(), inv_area, len, self.l1);
                span_weights(e[2].at(x, py), e[2].step_x(), inv_area, len, self.l2);
            }
            fill_span(setup, span, len, self.l1, self.l2);
            sink.flush_scratch();
            x += len as i64;
        }
    }
}

/// Pixels `lo..=hi` of row `py` within `px0..=px1` where every edge
/// function less its bias is ≥ 0 (empty when `lo > hi`), solved exactly
/// per edge: [`first_inside`] and [`last_inside`] give the bounds the
/// integer divisions `ceil(−e₀ / s)` and `floor(e₀ / −s)` give, clamped
/// to the row, from a product and one exact test.
#[inline(always)]
fn row_extent(e: &[Edge; 3], px0: i64, px1: i64, py: i64) -> (i64, i64) {
    let w = px1 - px0;
    let (mut lo, mut hi) = (0, w);
    for edge in e {
        let e0 = edge.at(px0, py) - edge.bias;
        let s = edge.step_x();
        if s > 0 {
            lo = lo.max(first_inside(e0, s, edge.inv_step, w));
        } else if s < 0 {
            hi = hi.min(last_inside(e0, s, edge.inv_step, w));
        } else if e0 < 0 {
            hi = -1;
        }
    }
    (px0 + lo, px0 + hi)
}

crate::cpu::multiversioned! {
    /// [`row_extent`] for the [`PACKED_ROWS`] rows from `py0` at once,
    /// counted from `px0` (`lo[r] > hi[r]`: row `py0 + r` is empty), edge
    /// by edge across the rows, so that the rows' lanes vectorise. An
    /// edge's value moves by `256·dx` from one row to the next, exactly.
    /// Rows past the triangle's get values too, which its caller ignores.
    fn row_extents(e: &[Edge; 3], px0: i64, px1: i64, py0: i64, lo: &mut [i64; PACKED_ROWS], hi: &mut [i64; PACKED_ROWS]) {
        let w = px1 - px0;
        *lo = [0; PACKED_ROWS];
        *hi = [w; PACKED_ROWS];
        for edge in e {
            let (e0, per_row, s, inv) = (edge.at(px0, py0) - edge.bias, edge.dx * 256, edge.step_x(), edge.inv_step);
            // |e₀| < 2⁶⁰ and |256·dx| ≤ 2³⁸ ([`first_inside`]): no overflow.
            let value = |r: usize| e0 + r as i64 * per_row;
            if s > 0 {
                for (r, lo) in lo.iter_mut().enumerate() {
                    *lo = (*lo).max(first_inside(value(r), s, inv, w));
                }
            } else if s < 0 {
                for (r, hi) in hi.iter_mut().enumerate() {
                    *hi = (*hi).min(last_inside(value(r), s, inv, w));
                }
            } else {
                for (r, hi) in hi.iter_mut().enumerate() {
                    *hi = if value(r) < 0 { -1 } else { *hi };
                }
            }
        }
    }
}

/// `round(x)` for `|x| ≤ 2⁵¹` (to nearest, ties to even), as an integer:
/// adding 1.5 · 2⁵² leaves exactly the rounded value in the low bits of
/// the sum (no SSE4.1 instruction and no library call in any copy).
#[inline(always)]
fn round_small(x: f64) -> i64 {
    const M: f64 = 6_755_399_441_055_744.0;
    (x + M).to_bits() as i64 - M.to_bits() as i64
}

/// For `s > 0`, the least `k` with `e₀ + k·s ≥ 0` (the first pixel of a
/// row inside an edge, counted from `px0`: `ceil(−e₀ / s)`), clamped to
/// `0 ..= w + 1`. `inv` is `1 / s`.
///
/// Exact: `q = −e₀ · inv` is `−e₀ / s` within a relative `2⁻⁵¹` (three
/// roundings), which is under ¼ wherever the bound lies in or near the
/// row (`w` < 2¹⁵, [`MAX_VIEWPORT_DIM`](crate::state::transform::MAX_VIEWPORT_DIM)).
/// There the true bound `t` has `q ∈ (t − 1, t]` up to that error, so
/// `round(q)` is `t − 1` or `t`, and one test of the edge decides which.
/// Beyond the row (either side), `q` clamped to `[0, w + 1]` gives a
/// bound on the same side, which the final clamp maps where `t` goes.
/// (`tests::row_extents_by_product_match_the_integer_divisions`.)
#[inline(always)]
fn first_inside(e0: i64, s: i64, inv: f64, w: i64) -> i64 {
    let q = -(e0 as f64) * inv;
    // The bounds as comparisons: a NaN (not reached: s ≠ 0, e₀ finite)
    // would become the lower one.
    let q = if q > 0.0 { q } else { 0.0 };
    let q = if q < (w + 1) as f64 { q } else { (w + 1) as f64 };
    let k = round_small(q);
    // |k| ≤ 2¹⁵ and |s| ≤ 2³⁸, |e₀| < 2⁶⁰ ([`Edge::at`]): no overflow.
    let k = k + i64::from(e0 + k * s < 0);
    k.clamp(0, w + 1)
}

/// For `s < 0`, the greatest `k` with `e₀ + k·s ≥ 0` (the last pixel of a
/// row inside an edge, counted from `px0`: `floor(e₀ / −s)`), clamped to
/// `−1 ..= w`; `inv` is `1 / s`. Exact as [`first_inside`] is: `round(q)`
/// is `t` or `t + 1` where `t` lies in or near the row.
#[inline(always)]
fn last_inside(e0: i64, s: i64, inv: f64, w: i64) -> i64 {
    let q = -(e0 as f64) * inv;
    let q = if q > -1.0 { q } else { -1.0 };
    let q = if q < w as f64 { q } else { w as f64 };
    let k = round_small(q);
    let k = k - i64::from(e0 + k * s < 0);
    k.clamp(-1, w)
}

/// How many rows ahead of the one drawn a triangle's rows are solved and
/// their framebuffer memory prefetched ([`FragmentSink::expect_row`]).
const ROWS_AHEAD: usize = 2;
/// Rows a triangle spans, less one, and pixels its bounding box is wide,
/// less one, from which it takes the per-row hint: the rows of a smaller
/// one are a line or two each, which its primitive's hint already asked
/// for (with the per-row hint on every triangle of eight rows or more,
/// the 100,000-triangle scenes were 12 % slower).
const TALL_ROWS: i64 = 8;
const WIDE_PIXELS: i64 = 32;
/// Pixels from which a row is long enough to be followed by the
/// hardware's prefetcher, and takes no hint.
const NARROW_ROW: i64 = 256;
/// The ring of solved row extents: a power of two above [`ROWS_AHEAD`].
const EXTENT_RING: usize = 4;

/// The rasterizer's working memory, kept by its caller across triangles:
/// the set-up of the triangle being drawn (over a kilobyte) and the
/// barycentric weights of its current span (first, on a 64-byte boundary,
/// so that each AVX-512 step of eight weights is one cache line).
#[repr(C, align(64))]
pub struct TriangleScratch {
    l1: [f64; SPAN_MAX],
    l2: [f64; SPAN_MAX],
    setup: Interpolation,
}

impl TriangleScratch {
    pub fn new() -> Box<TriangleScratch> {
        Box::new(TriangleScratch {
            setup: Interpolation {
                z0: 0.0,
                dz: [0.0; 2],
                q: [0.0; 3],
                perspective: false,
                slots: [0; slot::COUNT],
                base: [[0.0; 3]; slot::COUNT],
                count: 0,
                varying: 0,
                constant: 0,
                depth: false,
                weighted: false,
                grad: [[0.0; 2]; slot::COUNT],
                inv_w_grad: [0.0; 2],
            },
            l1: [0.0; SPAN_MAX],
            l2: [0.0; SPAN_MAX],
        })
    }
}

/// Per-triangle interpolation setup: for each consumed attribute, its value
/// at vertex 0 and its differences to vertices 1 and 2. Only the entries of
/// the consumed slots are meaningful (`slots[..count]`, `base[..count]`,
/// `grad[s]` for those of them that are texture coordinates); the rest are
/// left from earlier triangles.
/// The slots that vary over the triangle come first (`..varying`), the
/// constant ones after them, so a span loops over each kind without
/// testing which it is.
struct Interpolation {
    z0: f64,
    dz: [f64; 2],
    q: [f64; 3],
    perspective: bool,
    slots: [usize; slot::COUNT],
    base: [[f64; 3]; slot::COUNT],
    count: usize,
    /// How many of the consumed slots vary (they are `slots[..varying]`).
    varying: usize,
    /// Bit `s` set: consumed slot `s` is the same at all three vertices.
    constant: u64,
    /// The fragment stage reads window z.
    depth: bool,
    /// Some value varies over the triangle with the barycentric weights
    /// (z when read, 1/w, or a consumed slot): spans need the weights.
    weighted: bool,
    /// Gradients in window x, y of attribute/w per texture-coordinate
    /// slot (what texture LOD reads), and of 1/w.
    grad: [[f64; 2]; slot::COUNT],
    inv_w_grad: [f64; 2],
}

impl Interpolation {
    /// The set-up of a triangle, written in place over the previous one's.
    #[inline(always)]
    fn init(&mut self, v: [&Corner; 3], mask: &AttrMask, e: &[Edge; 3], inv_area: f64) {
        let q = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
        // Barycentric weights 1 and 2 change per pixel by these (edge k's
        // value over the area is weight k).
        let dl = [
            [e[1].step_x() as f64 * inv_area, (e[1].dx * 256) as f64 * inv_area],
            [e[2].step_x() as f64 * inv_area, (e[2].dx * 256) as f64 * inv_area],
        ];
        let plane_grad = |n: [f64; 3]| [0, 1].map(|a| (n[1] - n[0]) * dl[0][a] + (n[2] - n[0]) * dl[1][a]);
        let it = self;
        it.z0 = v[0].z;
        it.dz = [v[1].z - v[0].z, v[2].z - v[0].z];
        it.q = q;
        it.perspective = !(q[0] == q[1] && q[1] == q[2]);
        it.count = 0;
        it.varying = 0;
        it.constant = 0;
        it.depth = mask.depth;
        it.inv_w_grad = plane_grad(q);
        for (k, s) in mask.iter().enumerate() {
            if it.count >= slot::COUNT {
                break;
            }
            let a = [0, 1, 2].map(|i| v[i].attrs.get(k).copied().unwrap_or(0.0));
            let a0 = a[0];
            let entry = [a0, a[1] - a0, a[2] - a0];
            if slot::is_tex(s) {
                it.grad[s] = plane_grad([0, 1, 2].map(|i| a[i] * q[i]));
            }
            if entry[1] == 0.0 && entry[2] == 0.0 {
                it.constant |= 1 << s;
            } else {
                // A varying slot goes before the constant ones: the first
                // constant one moves to the end.
                it.slots[it.count] = it.slots[it.varying];
                it.base[it.count] = it.base[it.varying];
                it.count += 1;
                it.slots[it.varying] = s;
                it.base[it.varying] = entry;
                it.varying += 1;
                continue;
            }
            it.slots[it.count] = s;
            it.base[it.count] = entry;
            it.count += 1;
        }
        it.weighted = it.depth || it.perspective || it.varying > 0;
    }

    /// Writes the triangle's gradients (of attribute/w per consumed
    /// texture coordinate, and of 1/w) into `span`, where they stay for all
    /// its spans.
    fn write_gradients(&self, span: &mut Span) {
        for &s in self.slots[..self.count].iter().filter(|&&s| slot::is_tex(s)) {
            span.grad[s] = self.grad[s];
        }
        span.inv_w_grad = self.inv_w_grad;
    }
}

/// Whether the edge values `w + i·step` for `i` in `0..=n` come out
/// exactly when computed in `f64` from the converted `w` and `step`: both
/// ends and the step below 2⁵² in magnitude (the values between lie
/// between the ends), so every product `i·step` (the difference of two
/// values) and every sum is an integer below 2⁵³. [`barycentric`] and
/// [`packed_barycentric`] take the `f64` form only then.
#[inline(always)]
fn exact_in_f64(w: i64, step: i64, n: usize) -> bool {
    let small = |v: i64| v.unsigned_abs() < 1 << 52;
    small(w) && small(step) && (n as i64).checked_mul(step).and_then(|d| w.checked_add(d)).is_some_and(small)
}

crate::cpu::multiversioned! {
    /// [`barycentric`] for edges 1 and 2 over each run of a packed span,
    /// one after another from `l1[0]`, `l2[0]`, in one call: a run's
    /// weights are written eight at a time, the lanes past its end
    /// overwritten by the next run (or never read), so that a run of a few
    /// fragments is one vector operation rather than a loop of its own.
    /// The same exact `f64` sums as [`barycentric`]'s where its values are
    /// small, so the same bits; a run whose values are not goes to
    /// [`barycentric`].
    fn packed_barycentric(e: &[Edge; 3], segments: &[Segment], inv_area: f64, l1: &mut [f64; SPAN_MAX], l2: &mut [f64; SPAN_MAX]) {
        let mut first = 0;
        for s in segments {
            let (x, y, n) = (s.x as i64, s.y as i64, s.len as usize);
            // The caller's span holds every run (at most SPAN_MAX fragments).
            debug_assert!(first + n <= SPAN_MAX);
            if first + n > SPAN_MAX {
                return;
            }
            for (edge, out) in [(&e[1], &mut *l1), (&e[2], &mut *l2)] {
                let (w, step) = (edge.at(x, y), edge.step_x());
                let padded = n.next_multiple_of(8);
                if exact_in_f64(w, step, padded) {
                    let (wf, sf) = (w as f64, step as f64);
                    // Whole chunks up to the arrays' end; a last one that
                    // would pass it is made in a chunk of its own and its
                    // run's part copied (n < padded ≤ SPAN_MAX there).
                    let whole = if first + padded <= SPAN_MAX { padded } else { n & !7 };
                    for (chunk, lanes) in out[first..first + whole].chunks_exact_mut(8).zip(LANE.chunks_exact(8)) {
                        for (o, &k) in chunk.iter_mut().zip(lanes) {
                            *o = (wf + k * sf) * inv_area;
                        }
                    }
                    if whole < n {
                        let mut tail = [0.0f64; 8];
                        for (o, &k) in tail.iter_mut().zip(&LANE[whole..whole + 8]) {
                            *o = (wf + k * sf) * inv_area;
                        }
                        out[first + whole..first + n].copy_from_slice(&tail[..n - whole]);
                    }
                } else {
                    barycentric(w, step, inv_area, &mut out[first..first + n]);
                }
            }
            first += n;
        }
    }
}

crate::cpu::multiversioned! {
    /// [`barycentric`] into the first `len` lanes of `out`; where the
    /// values are exact in `f64` (to [`crate::fragment::padded`]`(len)`),
    /// [`lanes::edge_weights`], which writes the lanes on to there.
    fn span_weights(w: i64, step: i64, inv_area: f64, len: usize, out: &mut [f64; SPAN_MAX]) {
        if exact_in_f64(w, step, crate::fragment::padded(len)) {
            lanes::edge_weights::<AVX512>(w as f64, step as f64, inv_area, len, out);
        } else {
            barycentric(w, step, inv_area, &mut out[..len.min(SPAN_MAX)]);
        }
    }
}

crate::cpu::multiversioned! {
    avx512 if out.len() >= crate::cpu::WIDE_SPAN;
    /// `out[i] = (w + i·step) · inv_area`: the weight an edge function gives
    /// each fragment of a span, the integer edge value converted once. When
    /// every edge value of the span is below 2⁵² in magnitude, `w + i·step`
    /// is computed in `f64`, where it is then exact (every term and sum is
    /// an integer below 2⁵³), so the result is the same and the loop
    /// vectorises; otherwise in `i64`.
    fn barycentric(w: i64, step: i64, inv_area: f64, out: &mut [f64]) {
        if exact_in_f64(w, step, out.len()) {
            let (wf, sf) = (w as f64, step as f64);
            for (o, &k) in out.iter_mut().zip(&LANE) {
                *o = (wf + k * sf) * inv_area;
            }
        } else {
            let mut v = w;
            for o in out.iter_mut() {
                *o = v as f64 * inv_area;
                v = v.wrapping_add(step);
            }
        }
    }
}

crate::cpu::multiversioned! {
    /// Fills the first `len` fragments of the span from their barycentric
    /// weights (1 − l1 − l2, l1, l2), which it replaces by the
    /// perspective-correct ones. Each value is a function of its own
    /// pixel's weights only, so every loop here is element-wise
    /// ([`lanes`]; the AVX-512 copy computes the lanes on to
    /// [`crate::fragment::padded`]`(len)`, which hold no result).
    ///
    /// The AVX-512 copy runs at any length where the CPU has it (not only
    /// from [`crate::cpu::WIDE_SPAN`] fragments): one thread, fastest of 50
    /// alternating frames, the 100,000 triangles 68.2 → 59.2 ms, the lit
    /// mesh 19.1 → 18.1, the mesh 16.4 → 15.3; the textured fill 27.4 →
    /// 26.7, the billboards and DOT3 within 2 % either way.
    fn fill_span(it: &Interpolation, span: &mut Span, len: usize, l1: &mut [f64; SPAN_MAX], l2: &mut [f64; SPAN_MAX]) {
        // Without the weights (nothing varies and z is not read) the
        // loops below only fill constants.
        if it.depth {
            lanes::plane::<AVX512>(&mut span.z, l1, l2, [it.z0, it.dz[0], it.dz[1]], len);
        }
        // Perspective-correct weights (§3.5.1, equation 3.4).
        if it.perspective {
            lanes::perspective::<AVX512>(l1, l2, &mut span.inv_w, it.q, len);
        } else {
            span.inv_w[0] = it.q[0];
            span.inv_w_compact = true;
        }
        for (&s, &base) in it.slots[..it.varying].iter().zip(&it.base[..it.varying]) {
            if let Some(lane) = span.attrs.get_mut(s) {
                lanes::plane::<AVX512>(lane, l1, l2, base, len);
            }
        }
        // A constant slot: what the formula gives for it (weights are
        // ≥ 0), written once; the sink expands it for readers that need
        // every fragment. Written again for every span, since a stage
        // after the rasterizer may replace a colour in place.
        for (&s, base) in it.slots[it.varying..it.count].iter().zip(&it.base[it.varying..it.count]) {
            span.attrs[s][0] = base[0] + 0.0;
        }
        span.constant |= it.constant;
        span.compact |= it.constant;
    }
}

#[inline]
pub(crate) fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

#[inline]
pub(crate) fn ceil_div(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Records every fragment a triangle gives, as (x, y, colour) and its
    /// z, taking uniform runs or not, and packed spans or not.
    #[derive(Default)]
    struct Recorder {
        span: Box<Span>,
        takes_runs: bool,
        runs: usize,
        packs: bool,
        packed: usize,
        fragments: Vec<(i32, i32, [u64; 4])>,
        depths: Vec<u64>,
        /// `expect_row` hints (x0, x1, y), each with how many fragments
        /// had been recorded when it came.
        hints: Vec<(i32, i32, i32, usize)>,
    }

    impl Recorder {
        fn record(&mut self, first: usize, x: i32, y: i32, len: usize) {
            for i in 0..len {
                let c = self.span.color(first + i).map(f64::to_bits);
                self.fragments.push((x + i as i32, y, c));
                self.depths.push(self.span.z[first + i].to_bits());
            }
        }
    }

    impl FragmentSink for Recorder {
        fn scratch(&mut self) -> &mut Span {
            &mut self.span
        }

        fn flush_scratch(&mut self) {
            self.span.expand_compact();
            let (x, y, len) = (self.span.x, self.span.y, self.span.len);
            self.record(0, x, y, len);
        }

        fn packs(&self) -> bool {
            self.packs
        }

        fn flush_packed(&mut self, segments: &[Segment]) {
            self.packed += 1;
            self.span.expand_compact();
            let mut first = 0;
            for s in segments {
                self.record(first, s.x, s.y, s.len as usize);
                first += s.len as usize;
            }
            assert_eq!(first, self.span.len, "the segments cover the span");
            assert!(self.span.len <= SPAN_MAX && segments.len() <= PACKED_ROWS);
            assert!(segments.windows(2).all(|w| w[0].y < w[1].y), "one segment per row, rows ascending");
        }

        fn expect_row(&mut self, x0: i32, x1: i32, y: i32) {
            self.hints.push((x0, x1, y, self.fragments.len()));
        }

        fn uniform_run(&mut self, x: i32, y: i32, len: usize) -> bool {
            if self.takes_runs {
                self.runs += 1;
                let c = self.span.color(0).map(f64::to_bits);
                self.fragments.extend((0..len).map(|i| (x + i as i32, y, c)));
            }
            self.takes_runs
        }
    }

    proptest! {
        #[test]
        fn uniform_runs_cover_the_pixels_and_values_of_spans(
            xy in proptest::collection::vec(-20.0f64..220.0, 6),
            color in proptest::array::uniform4(0.0f64..255.0),
            rect in (0i32..60, 0i32..60, 100i32..200, 100i32..200),
        ) {
            let attrs = color;
            let corner = |i: usize| Corner { x: xy[2 * i], y: xy[2 * i + 1], z: 0.5, inv_w: 1.0, attrs: &attrs };
            let mut mask = AttrMask::new(&[(slot::COLOR, slot::COLOR + 4)]);
            mask.depth = false;
            let rect = PixelRect { x0: rect.0, y0: rect.1, x1: rect.2, y1: rect.3 };
            let draw = |takes_runs: bool| {
                let mut r = Recorder { span: Box::new(Span::new()), takes_runs, ..Recorder::default() };
                rasterize([&corner(0), &corner(1), &corner(2)], rect, &mask, None, &mut TriangleScratch::new(), &mut r);
                r.fragments.sort();
                (r.fragments, r.runs)
            };
            let (spans, no_runs) = draw(false);
            let (runs, run_count) = draw(true);
            prop_assert_eq!(no_runs, 0);
            prop_assert_eq!(spans.len(), runs.len());
            prop_assert!(spans == runs, "runs and spans give different fragments");
            // A triangle covering more than one span's width in some row
            // must have been taken in runs.
            prop_assert!(spans.is_empty() || run_count > 0);
        }
    }

    proptest! {
        /// Small and large triangles (the large ones take the rows-ahead
        /// loop): each row's extent, solved by division, is the set of
        /// pixel centres a direct evaluation of the three edge functions
        /// puts inside; and every row hint comes before its row and names
        /// exactly the pixels then drawn in it.
        #[test]
        fn rows_cover_the_pixels_the_edge_functions_put_inside_and_hints_name_them_in_advance(
            xy in proptest::collection::vec(-20.0f64..220.0, 6),
            scale in prop_oneof![Just(0.05f64), Just(1.0f64)],
            rect in (0i32..60, 0i32..60, 100i32..200, 100i32..200),
        ) {
            let attrs = [0.25; 4];
            let corner = |i: usize| Corner { x: xy[2 * i] * scale, y: xy[2 * i + 1] * scale, z: 0.5, inv_w: 1.0, attrs: &attrs };
            let mask = AttrMask::new(&[(slot::COLOR, slot::COLOR + 4)]);
            let rect = PixelRect { x0: rect.0, y0: rect.1, x1: rect.2, y1: rect.3 };
            let mut r = Recorder { span: Box::new(Span::new()), ..Recorder::default() };
            let c = [corner(0), corner(1), corner(2)];
            rasterize([&c[0], &c[1], &c[2]], rect, &mask, None, &mut TriangleScratch::new(), &mut r);
            // Direct: E(p) − bias ≥ 0 for all three edges of the
            // counter-clockwise snapped triangle.
            let mut p = c.each_ref().map(snap);
            let area = snapped_area([&c[0], &c[1], &c[2]]);
            if area < 0 {
                p.swap(1, 2);
            }
            let e = [Edge::new(p[1], p[2]), Edge::new(p[2], p[0]), Edge::new(p[0], p[1])];
            let mut inside = Vec::new();
            if area != 0 {
                for y in rect.y0..rect.y1 {
                    for x in rect.x0..rect.x1 {
                        if e.iter().all(|k| k.at(x as i64, y as i64) - k.bias >= 0) {
                            inside.push((x, y));
                        }
                    }
                }
            }
            let mut drawn: Vec<(i32, i32)> = r.fragments.iter().map(|f| (f.0, f.1)).collect();
            drawn.sort_by_key(|&(x, y)| (y, x));
            prop_assert_eq!(&drawn, &inside);
            for &(x0, x1, y, before) in &r.hints {
                prop_assert!(r.fragments[..before].iter().all(|f| f.1 != y), "row {} hinted after it was drawn", y);
                let row: Vec<i32> = r.fragments.iter().filter(|f| f.1 == y).map(|f| f.0).collect();
                prop_assert_eq!(row, (x0..=x1).collect::<Vec<_>>());
            }
        }
    }

    proptest! {
        /// Small and mid-sized triangles (up to 240 pixels across, rows
        /// longer than a span included) with varying colour, depth and
        /// 1/w: a sink that packs spans gets the fragments, values and
        /// order of one that takes them row by row, and the packed spans
        /// are taken, several rows to a span where the rows are short.
        #[test]
        fn packed_spans_give_the_fragments_and_values_of_row_spans(
            xy in proptest::collection::vec(-20.0f64..220.0, 6),
            scale in prop_oneof![0.02f64..0.4, 0.4f64..1.1],
            colors in proptest::collection::vec(proptest::array::uniform4(0.0f64..255.0), 3),
            z in proptest::array::uniform3(0.0f64..1.0),
            inv_w in proptest::array::uniform3(0.1f64..2.0),
            rect in (0i32..10, 0i32..10, 20i32..100, 20i32..100),
        ) {
            let corner = |i: usize| Corner { x: xy[2 * i] * scale, y: xy[2 * i + 1] * scale, z: z[i], inv_w: inv_w[i], attrs: &colors[i] };
            let mask = AttrMask::new(&[(slot::COLOR, slot::COLOR + 4)]);
            let rect = PixelRect { x0: rect.0, y0: rect.1, x1: rect.2, y1: rect.3 };
            let c = [corner(0), corner(1), corner(2)];
            let draw = |packs: bool| {
                let mut r = Recorder { span: Box::new(Span::new()), packs, ..Recorder::default() };
                rasterize([&c[0], &c[1], &c[2]], rect, &mask, None, &mut TriangleScratch::new(), &mut r);
                r
            };
            let (rows, packed) = (draw(false), draw(true));
            prop_assert_eq!(rows.packed, 0);
            prop_assert_eq!(&rows.fragments, &packed.fragments);
            prop_assert_eq!(&rows.depths, &packed.depths);
            let mut per_row = std::collections::BTreeMap::<i32, usize>::new();
            for f in &packed.fragments {
                *per_row.entry(f.1).or_default() += 1;
            }
            let short = per_row.values().filter(|&&n| n <= SPAN_MAX).count();
            prop_assert!(packed.packed <= short, "{} packed spans for {} short rows", packed.packed, short);
            // A triangle narrower than a span within the rectangle is
            // packed whatever its height (a wider one only if short).
            let xs = c.iter().map(|k| k.x);
            let (min_x, max_x) = (xs.clone().fold(f64::INFINITY, f64::min), xs.fold(f64::NEG_INFINITY, f64::max));
            let narrow = max_x.min(rect.x1 as f64) - min_x.max(rect.x0 as f64) < SPAN_MAX as f64 - 2.0;
            if narrow && !packed.fragments.is_empty() {
                prop_assert!(packed.packed >= 1);
            }
        }
    }

    /// A shaded triangle with corners `xy` drawn into 64 × 64 pixels by a
    /// sink that packs spans; and the rows it reached.
    fn packed_triangle(xy: [(f64, f64); 3]) -> (Recorder, std::collections::BTreeSet<i32>) {
        let attrs = [[10.0, 20.0, 30.0, 255.0], [200.0, 20.0, 30.0, 255.0], [10.0, 90.0, 30.0, 255.0]];
        let c = [0, 1, 2].map(|i| Corner { x: xy[i].0, y: xy[i].1, z: 0.5, inv_w: 1.0, attrs: &attrs[i] });
        let mask = AttrMask::new(&[(slot::COLOR, slot::COLOR + 4)]);
        let rect = PixelRect { x0: 0, y0: 0, x1: 64, y1: 64 };
        let mut r = Recorder { span: Box::new(Span::new()), packs: true, ..Recorder::default() };
        rasterize([&c[0], &c[1], &c[2]], rect, &mask, None, &mut TriangleScratch::new(), &mut r);
        let rows = r.fragments.iter().map(|f| f.1).collect();
        (r, rows)
    }

    #[test]
    fn a_mid_sized_triangle_goes_as_packed_spans_of_several_rows() {
        let (r, rows) = packed_triangle([(5.3, 4.1), (44.7, 9.6), (20.2, 47.9)]);
        assert!(rows.len() > 40 && r.fragments.len() > 700, "{} rows, {} fragments", rows.len(), r.fragments.len());
        assert!(r.packed >= r.fragments.len().div_ceil(SPAN_MAX) && r.packed < rows.len() / 2, "{} packed spans for {} rows", r.packed, rows.len());
    }

    #[test]
    fn a_small_triangle_goes_as_one_packed_span() {
        let (r, rows) = packed_triangle([(10.2, 10.1), (17.9, 10.6), (12.4, 16.3)]);
        assert!(rows.len() > 2 && r.fragments.len() > 10, "{} rows, {} fragments", rows.len(), r.fragments.len());
        assert_eq!(r.packed, 1);
    }

    #[test]
    fn division_rounds_towards_the_named_infinity() {
        assert_eq!(floor_div(-3, 2), -2);
        assert_eq!(ceil_div(-3, 2), -1);
        assert_eq!(floor_div(3, 2), 1);
        assert_eq!(ceil_div(3, 2), 2);
        assert_eq!(ceil_div(4, 2), 2);
    }

    /// The bounds the integer divisions give, clamped as the row needs them.
    fn extents_by_division(e0: i64, s: i64, w: i64) -> i64 {
        if s > 0 {
            ceil_div(-e0, s).clamp(0, w + 1)
        } else {
            floor_div(e0, -s).clamp(-1, w)
        }
    }

    fn by_product(e0: i64, s: i64, w: i64) -> i64 {
        let inv = 1.0 / s as f64;
        if s > 0 {
            first_inside(e0, s, inv, w)
        } else {
            last_inside(e0, s, inv, w)
        }
    }

    /// Every step of up to 64 subpixels' slope either way and the largest
    /// ones, at every edge value within a few steps of each pixel of rows
    /// from 1 to 64 pixels and the widest, and far beyond them.
    #[test]
    fn row_extents_by_product_match_the_integer_divisions() {
        let steps: Vec<i64> = (1..=64).chain([255, 256, 257, 1 << 20, (1 << 29) - 1, 1 << 29]).map(|d| d * 256).collect();
        let far = [1i64 << 40, 1 << 52, (1 << 59) + 12345];
        for &step in &steps {
            for s in [step, -step] {
                for w in (0..64).chain([16_383, 16_384]) {
                    let span = (w + 3) * step;
                    let near = (-3 * step..=3 * step).step_by(1 + (step / 97) as usize);
                    let values = near.clone().chain(near.map(|d| span + d)).chain(near_every_k(step, w)).chain(far.iter().flat_map(|&f| [f, -f]));
                    for v in values {
                        for e0 in [v, -v] {
                            assert_eq!(by_product(e0, s, w), extents_by_division(e0, s, w), "e0 {e0}, s {s}, w {w}");
                        }
                    }
                }
            }
        }
    }

    /// The edge values at which the bound moves from one pixel to the
    /// next, and one either side, for pixels `−2 ..= w + 2` (at most 70).
    fn near_every_k(step: i64, w: i64) -> impl Iterator<Item = i64> {
        (-2..=(w + 2).min(70)).flat_map(move |k| [k * step - 1, k * step, k * step + 1])
    }

    /// As the property below, for every triangle with corners on the
    /// grid of half pixels over 3 × 3 pixels: pixel centres on edges,
    /// horizontal ones included, where the tie-break rule decides.
    #[test]
    fn rows_solved_together_match_rows_solved_one_by_one_on_pixel_centres() {
        let grid: Vec<Fixed> = (0..7).flat_map(|x| (0..7).map(move |y| Fixed { x: x * 128, y: y * 128 })).collect();
        for &a in &grid {
            for &b in &grid {
                for &c in &grid {
                    let e = [Edge::new(b, c), Edge::new(c, a), Edge::new(a, b)];
                    let (mut lo, mut hi) = ([0; PACKED_ROWS], [0; PACKED_ROWS]);
                    row_extents(&e, -1, 4, -1, &mut lo, &mut hi);
                    for r in 0..6 {
                        let (l, h) = row_extent(&e, -1, 4, r as i64 - 1);
                        let (pl, ph) = (lo[r] - 1, hi[r] - 1);
                        assert_eq!(l <= h, pl <= ph, "row {r}");
                        if l <= h {
                            assert_eq!((l, h), (pl, ph), "row {r}");
                        }
                    }
                }
            }
        }
    }

    proptest! {
        /// The packed path's rows solved together give each row's extent
        /// as it is solved alone, for triangles of any size and place
        /// (corners up to the clamp of window coordinates, 2²⁰ pixels).
        #[test]
        fn rows_solved_together_match_rows_solved_one_by_one(
            corners in proptest::array::uniform3((-(1i64 << 28)..(1i64 << 28), -(1i64 << 28)..(1i64 << 28))),
            near in proptest::array::uniform3((-4000i64..4000, -4000i64..4000)),
            small in any::<bool>(),
            px0 in -20i64..20,
            width in 0i64..100,
            py0 in -20i64..20,
        ) {
            let p = if small { near } else { corners }.map(|(x, y)| Fixed { x, y });
            let e = [Edge::new(p[1], p[2]), Edge::new(p[2], p[0]), Edge::new(p[0], p[1])];
            let px1 = px0 + width;
            let (mut lo, mut hi) = ([0; PACKED_ROWS], [0; PACKED_ROWS]);
            row_extents(&e, px0, px1, py0, &mut lo, &mut hi);
            for r in 0..PACKED_ROWS {
                let (l, h) = row_extent(&e, px0, px1, py0 + r as i64);
                let (pl, ph) = (px0 + lo[r], px0 + hi[r]);
                prop_assert_eq!(l <= h, pl <= ph, "row {}: {:?} against {:?}", r, (l, h), (pl, ph));
                if l <= h {
                    prop_assert_eq!((l, h), (pl, ph), "row {}", r);
                }
            }
        }
    }

    proptest! {
        #[test]
        fn row_extents_by_product_match_the_integer_divisions_anywhere(
            e0 in -(1i64 << 59)..(1i64 << 59),
            dy in 1i64..(1 << 29),
            negative in any::<bool>(),
            w in 0i64..16_385,
        ) {
            let s = if negative { dy * 256 } else { -dy * 256 };
            prop_assert_eq!(by_product(e0, s, w), extents_by_division(e0, s, w));
            // Edge values near the row, where the bound falls inside it.
            let near = (e0 % (s.abs() * (w + 3))).abs();
            for e in [near, -near, near - s, -near + s] {
                prop_assert_eq!(by_product(e, s, w), extents_by_division(e, s, w), "e0 {}", e);
            }
        }
    }
}
