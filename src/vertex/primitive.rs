//! Drawing a vertex sequence (GL 1.5 §2.6.1, §2.12–2.14.7, §3.5): primitive
//! assembly, flat shading, clipping, the perspective division and viewport
//! transformation, facing and culling (§3.5.1), polygon modes (§3.5.4), and
//! rasterization into the fragment stage.
//!
//! Takes: transformed [`Vertex`]es and a primitive mode. Reads: shading,
//! culling, polygon mode, point size, line width, and the derived viewport,
//! draw rectangle and fragment snapshot.

use std::borrow::Borrow;

use super::assemble::{decompose, decompose_whole, Primitive, Whole};
use super::{slot, Vertex};
use crate::clip::{self, ClipPlanes};
use crate::context::Context;
use crate::ffi::enums::*;
use crate::feedback::{FeedbackVertex, Reported};
use crate::fragment::texturing::TextureSetup;
use crate::fragment::{FragmentSink as _, FragmentPipeline, FragmentState};
use crate::framebuffer::Band;
use crate::framebuffer::clear::PixelRect;
use crate::raster::crew::{crew, one_thread, thread_count, thread_threshold, threads_for, PLAIN_PIXEL_WEIGHT};
use crate::raster::{self, AttrMask, Corner, WindowVertex};
use crate::state::rasterization::RasterizationState;
use crate::vertex::derived::ViewportMap;

/// What every primitive of one draw call shares.
struct DrawSetup<'a> {
    raster: &'a RasterizationState,
    viewport: &'a ViewportMap,
    planes: ClipPlanes,
    /// Pixels triangles may touch: the draw rectangle within the viewport.
    tri_rect: PixelRect,
    /// Pixels points and lines may touch.
    rect: PixelRect,
    flat: bool,
    /// Two-sided lighting: back-facing polygons take the back colours.
    two_side: bool,
    /// One step of the depth buffer in window z: the `r` of §3.5.5.
    depth_step: f64,
    /// Line stipple, when enabled (`start` is filled per segment).
    stipple: Option<raster::line::Stipple>,
    /// Triangles that need no clipping may skip the copy into a polygon
    /// ([`draw_unclipped_triangle`]): smooth shading, both faces filled,
    /// and not `SOFTGL_GENERIC=1` (which keeps every triangle on the
    /// clipping path, so tests can compare the two).
    unclipped_in_place: bool,
}

impl<'a> DrawSetup<'a> {
    fn new(state: &'a crate::state::State, derived: &'a crate::vertex::derived::Derived, depth_step: f64) -> Self {
        DrawSetup {
            raster: &state.rasterization,
            viewport: &derived.viewport,
            planes: ClipPlanes::new(&derived.viewport, &user_clip_planes(&state.transform)),
            tri_rect: derived.draw_rect.intersect(&derived.viewport.rect),
            rect: derived.draw_rect,
            flat: state.rasterization.shade_model == GL_FLAT,
            two_side: state.lighting.enabled && state.lighting.two_side,
            depth_step,
            stipple: state.rasterization.line_stipple.then_some(raster::line::Stipple {
                pattern: state.rasterization.line_stipple_pattern,
                factor: state.rasterization.line_stipple_factor as u32,
                start: 0,
            }),
            unclipped_in_place: unclipped_in_place(state),
        }
    }
}

/// Whether a draw's triangles that need no clipping skip the copy into a
/// polygon, and so read their vertices' [`Vertex::inside`]
/// ([`DrawSetup::unclipped_in_place`]).
pub(crate) fn unclipped_in_place(state: &crate::state::State) -> bool {
    state.rasterization.shade_model != GL_FLAT && state.rasterization.polygon_mode == [GL_FILL, GL_FILL] && !crate::fragment::force_generic()
}

pub(crate) fn to_window(v: &Vertex, vp: &ViewportMap) -> Option<WindowVertex> {
    let p = window_position(v, vp)?;
    Some(WindowVertex { x: p.x, y: p.y, z: p.z, inv_w: p.inv_w, attrs: v.attrs })
}

/// A vertex's place in window coordinates (§2.11.1) and its 1/w_c.
#[derive(Clone, Copy, Debug, Default)]
struct Position {
    x: f64,
    y: f64,
    z: f64,
    inv_w: f64,
}

/// The window position of a vertex in front of the eye with finite
/// coordinates; `None` otherwise.
fn window_position(v: &Vertex, vp: &ViewportMap) -> Option<Position> {
    let w = v.clip[3];
    if !(w > 0.0) {
        return None;
    }
    let inv_w = 1.0 / w;
    let ndc = [v.clip[0] * inv_w, v.clip[1] * inv_w, v.clip[2] * inv_w];
    let [x, y, z] = vp.to_window(ndc);
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return None;
    }
    // Clipping huge coordinates (1e30) leaves an error far larger than the
    // guard band; clamping keeps the rasterizer's fixed-point products in
    // range, and moves only vertices that are far outside the view anyway.
    let band = 2.0 * clip::GUARD_BAND_PIXELS;
    let (x, y) = (x.clamp(-band, band), y.clamp(-band, band));
    Some(Position { x, y, z, inv_w })
}

/// Gives every vertex the provoking vertex's colours (flat shading, §2.14.7).
fn flatten(vs: &mut [Vertex], provoking: &Vertex) {
    for v in vs {
        v.attrs[slot::COLOR..slot::SECONDARY + 4].copy_from_slice(&provoking.attrs[slot::COLOR..slot::SECONDARY + 4]);
        v.attrs[slot::BACK_COLOR..slot::BACK_SECONDARY + 4]
            .copy_from_slice(&provoking.attrs[slot::BACK_COLOR..slot::BACK_SECONDARY + 4]);
    }
}

/// Where a draw's vertices come from: all at once, by position from a
/// store, or chunk by chunk.
pub enum VertexSource<'v, F: FnMut(&crate::vertex::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool> {
    /// Every vertex of the draw.
    All(&'v [Vertex]),
    /// The draw's vertices are `store[order[i]]`.
    Ordered(&'v [Vertex], &'v [u32]),
    /// A producer that fills the store and order with the next chunk, as
    /// [`Self::Ordered`] has them or, leaving the order empty, as
    /// [`Self::All`] does, and returns false when there is none. It empties
    /// them first: they hold the previous chunk's, which it may reuse. Only for
    /// modes whose primitives are independent (points, lines, triangles,
    /// quads), with chunks of a multiple of [`CHUNK_MULTIPLE`] vertices but
    /// the last: the primitives are then the same as from all the vertices
    /// at once.
    Chunks(F),
}

/// The producer type of a [`VertexSource`] that has none.
pub type NoChunks = fn(&crate::vertex::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool;

/// A draw's (or chunk's) vertices in order: the store itself, or the store
/// at the positions of `order`.
#[derive(Clone, Copy)]
struct Sequence<'a> {
    store: &'a [Vertex],
    order: Option<&'a [u32]>,
}

impl<'a> Sequence<'a> {
    /// `store[order[i]]`, or `store` itself where `order` is empty.
    fn new(store: &'a [Vertex], order: &'a [u32]) -> Self {
        Sequence { store, order: (!order.is_empty()).then_some(order) }
    }

    fn len(&self) -> usize {
        self.order.map_or(self.store.len(), <[u32]>::len)
    }

    /// Appends the vertices in order to `out`.
    fn append_to(&self, out: &mut Vec<Vertex>) {
        out.extend((0..self.len()).map(|i| *self.at(i)));
    }

    /// Where the `i`th vertex is in the store: `order[i]`, or `i`.
    #[inline]
    fn index(&self, i: usize) -> u32 {
        match self.order {
            Some(o) => o[i],
            None => i as u32,
        }
    }

    /// The `i`th vertex (`i` below [`Self::len`]).
    #[inline]
    fn at(&self, i: usize) -> &'a Vertex {
        match self.order {
            Some(o) => &self.store[o[i] as usize],
            None => &self.store[i],
        }
    }
}

/// Chunks of independent primitives hold a multiple of this many vertices
/// (1, 2, 3 and 4 divide it).
pub const CHUNK_MULTIPLE: usize = 12;

impl Context {
    /// Draws `vertices` as primitives of `mode`.
    pub fn draw(&mut self, mode: u32, vertices: &[Vertex]) {
        self.draw_from(mode, VertexSource::<NoChunks>::All(vertices));
    }

    /// Draws the vertices of `source` as primitives of `mode`. From chunks,
    /// the primitives of each chunk go to the rasterizer ([`Batches`]) while
    /// the next chunk is produced.
    pub fn draw_from<F>(&mut self, mode: u32, source: VertexSource<'_, F>)
    where
        F: FnMut(&crate::vertex::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool,
    {
        self.validate();
        let depth_step = self.framebuffer.depth.as_ref().map_or(1.0 / 16_777_215.0, |d| 1.0 / d.max_value() as f64);
        let mut source = source;
        if self.state.select.mode != GL_RENDER {
            let mut all = Vec::new();
            let vertices: &[Vertex] = match &mut source {
                VertexSource::All(v) => v,
                VertexSource::Ordered(store, order) => {
                    Sequence::new(store, order).append_to(&mut all);
                    &all
                }
                VertexSource::Chunks(next) => {
                    let (mut chunk, mut order) = (Vec::new(), Vec::new());
                    while next(&self.derived, &mut chunk, &mut order) {
                        Sequence::new(&chunk, &order).append_to(&mut all);
                    }
                    &all
                }
            };
            let items = report_primitives(&DrawSetup::new(&self.state, &self.derived, depth_step), self.derived.color_scale, self.state.select.mode == GL_FEEDBACK, mode, vertices);
            self.report(&items);
            return;
        }
        // A small draw of polygons waits for the next (`vertex::pending`).
        if super::pending::joins(self, mode, &source) {
            if !self.pending.has_room(&source) {
                self.finish_pending_draw();
            }
            self.pending.add(mode, &source);
            return;
        }
        self.finish_pending_draw();
        self.draw_now(mode, source);
    }

    /// [`Context::draw_from`] at once, in render mode.
    pub(super) fn draw_now<F>(&mut self, mode: u32, source: VertexSource<'_, F>)
    where
        F: FnMut(&crate::vertex::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool,
    {
        self.validate();
        let depth_step = self.framebuffer.depth.as_ref().map_or(1.0 / 16_777_215.0, |d| 1.0 / d.max_value() as f64);
        let Some(fs) = self.derived.fragment.clone() else { return };
        if !fs.has_color_buffer && fs.depth.is_none() && fs.stencil.is_none() {
            return;
        }
        let (state, derived) = (&self.state, &self.derived);
        let setup = DrawSetup::new(state, derived, depth_step);
        let textures = TextureSetup::new(&state.texture, state.hints.perspective_correction);
        let textured;
        let fs: &FragmentState = if textures.is_active() {
            let mut f = (*fs).clone();
            for r in textures.slots() {
                f.attr_mask.add(r);
            }
            textured = f;
            &textured
        } else {
            &fs
        };
        let cache_rows = cache_band_rows(&self.framebuffer, &setup.rect);
        let mut kept = std::mem::take(&mut self.draw_scratch);
        let mut jobs = match kept.jobs.take() {
            Some(mut j) => {
                j.reset(fs.attr_mask, pixel_weight(fs, &textures));
                j
            }
            None => JobList::new(fs.attr_mask, pixel_weight(fs, &textures)),
        };
        jobs.binned = cache_rows.is_some();
        let (chunk, order) = (&mut kept.vertices, &mut kept.order);
        // Triangles that share their vertices (strips, fans, quads, and any
        // indexed sequence) map and pack each vertex once per batch.
        let mut shared_cache: Option<&mut SharedVertices> = setup.unclipped_in_place.then(|| &mut **kept.shared.get_or_insert_with(SharedVertices::new));
        let fb = &mut self.framebuffer;
        let r = &state.rasterization;
        let stipple = r.polygon_stipple.then_some(&r.polygon_stipple_pattern);
        let target = RenderTarget { fs, textures: &textures, tri_rect: setup.tri_rect, rect: setup.rect, stipple, cache_rows };
        let balance = self.band_balance;
        let (samples, times) = std::thread::scope(|scope| {
            let mut batches = Batches::new(scope, fb, target, balance);
            // The stipple counter runs on along a strip or loop and restarts
            // for each independent segment (§3.4.2).
            let mut stipple_count = 0u32;
            let restart_each_segment = mode == GL_LINES;
            let mut poly = Vec::with_capacity(16);
            let mut scratch = Vec::with_capacity(16);
            let mut win = Vec::with_capacity(16);
            let mut primitives = |vertices: Sequence, jobs: &mut JobList, batches: &mut Batches| {
                // A sequence of its own: its indices name other vertices.
                let sharing = mode != GL_TRIANGLES || vertices.order.is_some();
                let mut shared = shared_cache.as_deref_mut().filter(|_| sharing);
                if let Some(shared) = shared.as_deref_mut() {
                    shared.forget();
                }
                decompose(mode, vertices.len(), |p| {
                    match p {
                        Primitive::Point(i) => draw_point(&setup, vertices.at(i), jobs),
                        Primitive::Line([a, b]) => {
                            if restart_each_segment {
                                stipple_count = 0;
                            }
                            if setup.flat {
                                // Copies with the provoking vertex's colours.
                                let (mut va, mut vb) = (*vertices.at(a), *vertices.at(b));
                                let pv = *vertices.at(b);
                                flatten(std::slice::from_mut(&mut va), &pv);
                                flatten(std::slice::from_mut(&mut vb), &pv);
                                draw_line(&setup, &va, &vb, jobs, &mut stipple_count);
                            } else {
                                draw_line(&setup, vertices.at(a), vertices.at(b), jobs, &mut stipple_count);
                            }
                        }
                        Primitive::Triangle { v, provoking, boundary } => {
                            let keyed = shared.as_deref_mut().map(|c| (c, v.map(|i| vertices.index(i))));
                            if !draw_unclipped_triangle(&setup, v.map(|i| vertices.at(i)), keyed, &mut win, jobs) {
                                poly.clear();
                                for (k, &i) in v.iter().enumerate() {
                                    let mut vert = *vertices.at(i);
                                    vert.edge = vert.edge && boundary[k];
                                    poly.push(vert);
                                }
                                if setup.flat {
                                    flatten(&mut poly, vertices.at(provoking));
                                }
                                draw_polygon(&setup, &mut poly, &mut scratch, &mut win, jobs);
                            }
                        }
                    }
                    if jobs.is_full() {
                        batches.submit(jobs, false);
                        // The next batch packs its vertices afresh.
                        if let Some(shared) = shared.as_deref_mut() {
                            shared.forget();
                        }
                    }
                });
            };
            match source {
                VertexSource::All(vertices) => primitives(Sequence::new(vertices, &[]), &mut jobs, &mut batches),
                VertexSource::Ordered(store, order) => primitives(Sequence::new(store, order), &mut jobs, &mut batches),
                VertexSource::Chunks(mut next) => {
                    chunk.clear();
                    order.clear();
                    while next(derived, chunk, order) {
                        primitives(Sequence::new(chunk, order), &mut jobs, &mut batches);
                    }
                }
            }
            batches.submit(&mut jobs, true);
            batches.finish()
        });
        kept.jobs = Some(jobs);
        self.draw_scratch = kept.emptied();
        if let Some(t) = times {
            self.band_balance.update(t);
        }
        self.state.queries.count(samples);
    }
}

fn draw_point(setup: &DrawSetup, v: &Vertex, jobs: &mut JobList) {
    if !v.is_finite() || !clip::point_inside(v, &setup.planes.exact) {
        return;
    }
    if let Some(w) = window_position(v, setup.viewport) {
        let p = jobs.pack(w, v, false);
        jobs.jobs.push(Job::Point(p, setup.raster.derived_point_size(v.attrs[slot::EYE_DISTANCE])));
    }
}

fn draw_line(setup: &DrawSetup, a: &Vertex, b: &Vertex, jobs: &mut JobList, stipple_count: &mut u32) {
    if !a.is_finite() || !b.is_finite() {
        return;
    }
    let Some((ca, cb)) = clip::clip_line(a, b, &setup.planes.exact) else { return };
    if let (Some(wa), Some(wb)) = (window_position(&ca, setup.viewport), window_position(&cb, setup.viewport)) {
        let stipple = setup.stipple.map(|s| raster::line::Stipple { start: *stipple_count, ..s });
        *stipple_count = stipple_count.wrapping_add(raster::line::fragment_count([wa.x, wa.y], [wb.x, wb.y]));
        let (pa, pb) = (jobs.pack(wa, &ca, false), jobs.pack(wb, &cb, false));
        jobs.jobs.push(Job::Line(pa, pb, setup.raster.aliased_line_width(), stipple));
    }
}

/// Clips a polygon against `planes` and maps it to window coordinates
/// (into `win`, one position per vertex `poly` is left with), decides its
/// facing and culls ([`place_and_face`]): `None` when nothing is left to
/// draw, else whether it faces front.
fn clip_and_face(setup: &DrawSetup, poly: &mut Vec<Vertex>, scratch: &mut Vec<Vertex>, planes: &[clip::Plane], win: &mut Vec<Position>) -> Option<bool> {
    if !poly.iter().all(Vertex::is_finite) {
        return None;
    }
    if !clip::clip_polygon(poly, planes, scratch) {
        return None;
    }
    place_and_face(setup, poly, win)
}

/// Maps a clipped polygon to window coordinates (into `win`), decides its
/// facing (§3.5.1, eq. 3.6) and culls: `None` when nothing is left to
/// draw, else whether it faces front. A back face under two-sided lighting
/// takes its colours from the back slots (the caller reads them so).
fn place_and_face<V: Borrow<Vertex>>(setup: &DrawSetup, poly: &[V], win: &mut Vec<Position>) -> Option<bool> {
    win.clear();
    for v in poly {
        win.push(window_position(v.borrow(), setup.viewport)?);
    }
    facing(setup, win)
}

/// A placed polygon's facing (§3.5.1, eq. 3.6) and culling, as
/// [`place_and_face`] decides them.
fn facing(setup: &DrawSetup, win: &[Position]) -> Option<bool> {
    let n = win.len();
    let area: f64 = (0..n).map(|i| {
        let (a, b) = (&win[i], &win[(i + 1) % n]);
        a.x * b.y - b.x * a.y
    }).sum();
    if area == 0.0 || !area.is_finite() {
        return None;
    }
    let ccw = area > 0.0;
    let front = ccw == (setup.raster.front_face == GL_CCW);
    let r = setup.raster;
    if r.cull_face {
        let culled = match r.cull_face_mode {
            GL_FRONT => front,
            GL_BACK => !front,
            _ => true,
        };
        if culled {
            return None;
        }
    }
    Some(front)
}

/// The slot a fragment-stage slot is read from: under two-sided lighting a
/// back face's colours come from the back slots (§2.14.1).
#[inline]
fn source_slot(s: usize, back: bool) -> usize {
    if back && (slot::COLOR..slot::COLOR + 8).contains(&s) {
        s - slot::COLOR + slot::BACK_COLOR
    } else {
        s
    }
}

fn draw_polygon(setup: &DrawSetup, poly: &mut Vec<Vertex>, scratch: &mut Vec<Vertex>, win: &mut Vec<Position>, jobs: &mut JobList) {
    if let Some(front) = clip_and_face(setup, poly, scratch, &setup.planes.polygon, win) {
        emit_polygon(setup, poly, front, win, jobs);
    }
}

/// A triangle that needs no clipping (every vertex surely inside every
/// polygon plane, so [`clip::clip_polygon`] would leave it as it is),
/// drawn filled and smooth-shaded from the vertices where they are:
/// what [`draw_polygon`] does with a copy of them (the bench scenes render
/// the same bytes with `SOFTGL_GENERIC=1`, which turns this off). False
/// when the triangle does not qualify (the caller then takes
/// `draw_polygon`).
///
/// With `shared`, the vertices are `keys` in their sequence's store, and
/// their window positions and packed attributes come from the cache
/// where an earlier triangle of the batch made them (and go there where
/// not): the same positions, facing and packed values, so the same jobs,
/// only with each vertex's attributes stored once. Under polygon offset,
/// whose z is each polygon's own, the triangle packs its vertices itself.
fn draw_unclipped_triangle(setup: &DrawSetup, tri: [&Vertex; 3], shared: Option<(&mut SharedVertices, [u32; 3])>, win: &mut Vec<Position>, jobs: &mut JobList) -> bool {
    if !setup.unclipped_in_place || !tri.iter().all(|v| v.inside.unwrap_or_else(|| setup.planes.surely_inside_polygon(v))) {
        return false;
    }
    let Some((shared, keys)) = shared else {
        if let Some(front) = place_and_face(setup, &tri, win) {
            emit_polygon(setup, &tri, front, win, jobs);
        }
        return true;
    };
    win.clear();
    for (v, &key) in tri.iter().zip(&keys) {
        let Some(p) = shared.position(key, v, setup.viewport) else { return true };
        win.push(p);
    }
    let Some(front) = facing(setup, win) else { return true };
    // Index 2: the offset of filled polygons, the only mode here.
    if setup.raster.polygon_offset_enabled[2] {
        emit_polygon(setup, &tri, front, win, jobs);
        return true;
    }
    let back = setup.two_side && !front;
    // Written out: through `std::array::from_fn` the three packings were
    // a function of their own (3.5 % of the lit mesh's samples); inline,
    // one thread, tenth-fastest of 120 alternating frames: lit mesh 18.91
    // → 17.32 ms, mesh 18.36 → 16.90 (the 100,000 triangles within 1.5 %).
    let packed: [Packed; 3] = [shared.packed(keys[0], win[0], tri[0], back, jobs), shared.packed(keys[1], win[1], tri[1], back, jobs), shared.packed(keys[2], win[2], tri[2], back, jobs)];
    jobs.push_triangle(packed);
    true
}

/// Vertices that the triangles of one batch share: a direct-mapped cache,
/// by index in the sequence's store, of each vertex's window position and
/// packed attributes (front and back), so that a mesh whose vertices
/// each start several triangles maps and packs each once per batch, not
/// once per triangle corner. An entry holds for one sequence and one
/// batch (`epoch`): a new one of either forgets them all. The meshes of
/// 50,000 indexed triangles (fastest of 75–90 alternating frames): lit,
/// 17.0 → 16.0 ms on one thread and 9.90 → 9.57 ms on two; per-vertex
/// colours, within noise on one thread and 8.96 → 8.51 ms on two.
struct SharedVertices {
    entries: Vec<SharedVertex>,
    epoch: u32,
}

#[derive(Clone, Copy)]
struct SharedVertex {
    index: u32,
    epoch: u32,
    position: Position,
    /// The attributes' offset in the batch, front and back face
    /// ([`NOT_PACKED`]: not yet).
    at: [u32; 2],
}

/// Entries of [`SharedVertices`]: a grid mesh drawn row by row reads a
/// vertex again about two rows of vertices later.
const SHARED_VERTICES: usize = 2048;
const NOT_PACKED: u32 = u32::MAX;

impl SharedVertices {
    fn new() -> Box<SharedVertices> {
        let none = SharedVertex { index: 0, epoch: 0, position: Position::default(), at: [NOT_PACKED; 2] };
        Box::new(SharedVertices { entries: vec![none; SHARED_VERTICES], epoch: 1 })
    }

    /// A new sequence or batch: every entry is stale.
    fn forget(&mut self) {
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            // Wrapped: entries of the old epoch 1 must not look current.
            for e in &mut self.entries {
                e.epoch = 0;
            }
            self.epoch = 1;
        }
    }

    /// The window position of vertex `key` ([`window_position`]), made
    /// now unless its entry holds it.
    fn position(&mut self, key: u32, v: &Vertex, vp: &ViewportMap) -> Option<Position> {
        let epoch = self.epoch;
        let e = &mut self.entries[key as usize % SHARED_VERTICES];
        if e.epoch != epoch || e.index != key {
            *e = SharedVertex { index: key, epoch, position: window_position(v, vp)?, at: [NOT_PACKED; 2] };
        }
        Some(e.position)
    }

    /// Vertex `key` packed at `position` for a front or back face: its
    /// entry's packing, else packed now (and kept where the entry is still
    /// this vertex's; another of the triangle's vertices may have taken it).
    fn packed(&mut self, key: u32, position: Position, v: &Vertex, back: bool, jobs: &mut JobList) -> Packed {
        let epoch = self.epoch;
        let e = &mut self.entries[key as usize % SHARED_VERTICES];
        let mine = e.epoch == epoch && e.index == key;
        if mine && e.at[usize::from(back)] != NOT_PACKED {
            return Packed { x: position.x, y: position.y, z: position.z, inv_w: position.inv_w, at: e.at[usize::from(back)] };
        }
        let p = jobs.pack(position, v, back);
        if mine {
            e.at[usize::from(back)] = p.at;
        }
        p
    }
}

/// Hands on a placed polygon (`win` its window positions) as the jobs its
/// polygon mode makes: points at, or lines along, its boundary edges
/// (the edge flags), or a fan of triangles; with polygon offset (§3.5.5).
fn emit_polygon<V: Borrow<Vertex>>(setup: &DrawSetup, poly: &[V], front: bool, win: &mut [Position], jobs: &mut JobList) {
    let v = |i: usize| -> &Vertex { poly[i].borrow() };
    let back = setup.two_side && !front;
    let n = win.len();
    let r = setup.raster;
    let mode = r.polygon_mode[if front { 0 } else { 1 }];
    let which = match mode {
        GL_POINT => 0,
        GL_LINE => 1,
        _ => 2,
    };
    if r.polygon_offset_enabled[which] {
        let o = polygon_offset(win, r.polygon_offset, setup.depth_step);
        for w in win.iter_mut() {
            w.z += o;
        }
    }
    match mode {
        GL_POINT => {
            // Vertices that start a boundary edge are drawn; with the edge
            // flags assembly sets, each vertex of a quad or polygon is drawn once.
            for (i, w) in win.iter().enumerate() {
                if v(i).edge {
                    let p = jobs.pack(*w, v(i), back);
                    jobs.jobs.push(Job::Point(p, r.derived_point_size(v(i).attrs[slot::EYE_DISTANCE])));
                }
            }
        }
        GL_LINE => {
            for i in 0..n {
                if v(i).edge {
                    let j = (i + 1) % n;
                    let (a, b) = (jobs.pack(win[i], v(i), back), jobs.pack(win[j], v(j), back));
                    jobs.jobs.push(Job::Line(a, b, r.aliased_line_width(), setup.stipple));
                }
            }
        }
        _ => {
            // Each vertex is packed once; the fan's triangles share them.
            let first = jobs.pack(win[0], v(0), back);
            let mut previous = jobs.pack(win[1], v(1), back);
            for (k, w) in win.iter().enumerate().skip(2) {
                let next = jobs.pack(*w, v(k), back);
                jobs.push_triangle([first, previous, next]);
                previous = next;
            }
        }
    }
}

/// The primitives of a draw in `GL_SELECT` or `GL_FEEDBACK` mode (§5.2,
/// §5.3): clipped exactly against the view volume and the user clip
/// planes, flat-shaded, faced and culled as when rendering, then, for
/// feedback (`polygon_mode`), split by the polygon mode into points and
/// edges; selection takes polygons whole whatever their mode. Colours are
/// normalised back from the buffer's levels (`color_scale`).
fn report_primitives(setup: &DrawSetup, color_scale: Option<f64>, polygon_mode: bool, mode: u32, vertices: &[Vertex]) -> Vec<Reported> {
    let levels = color_scale.unwrap_or(1.0);
    let fv = |w: &WindowVertex| FeedbackVertex {
        window: [w.x, w.y, w.z],
        w: 1.0 / w.inv_w,
        color: std::array::from_fn(|c| (w.attrs[slot::COLOR + c] / levels) as f32),
        tex: std::array::from_fn(|c| w.attrs[slot::TEX + c] as f32),
    };
    let mut out = Vec::new();
    let mut scratch = Vec::new();
    let mut first_segment = true;
    let mut positions = Vec::new();
    let mut polygon = |poly: &mut Vec<Vertex>, out: &mut Vec<Reported>| {
        let Some(front) = clip_and_face(setup, poly, &mut scratch, &setup.planes.exact, &mut positions) else { return };
        let back = setup.two_side && !front;
        let win: Vec<WindowVertex> = positions
            .iter()
            .zip(poly.iter())
            .map(|(p, v)| WindowVertex { x: p.x, y: p.y, z: p.z, inv_w: p.inv_w, attrs: std::array::from_fn(|s| v.attrs[source_slot(s, back)]) })
            .collect();
        let n = win.len();
        match setup.raster.polygon_mode[if front { 0 } else { 1 }] {
            GL_POINT if polygon_mode => {
                out.extend((0..n).filter(|&i| poly[i].edge).map(|i| Reported::Point(fv(&win[i]))));
            }
            GL_LINE if polygon_mode => {
                // The stipple counter restarts at the polygon's first edge only.
                let edges = (0..n).filter(|&i| poly[i].edge);
                out.extend(edges.enumerate().map(|(k, i)| Reported::Line(fv(&win[i]), fv(&win[(i + 1) % n]), k == 0)));
            }
            _ => out.push(Reported::Polygon(win.iter().map(fv).collect())),
        }
    };
    let gather = |idx: &[usize], provoking: usize| {
        let mut poly: Vec<Vertex> = idx.iter().map(|&i| vertices[i]).collect();
        if setup.flat {
            flatten(&mut poly, &vertices[provoking]);
        }
        poly
    };
    decompose_whole(mode, vertices.len(), |p| match p {
            Whole::Simple(Primitive::Point(i)) => {
                let v = &vertices[i];
                if v.is_finite() && clip::point_inside(v, &setup.planes.exact) {
                    if let Some(w) = to_window(v, setup.viewport) {
                        out.push(Reported::Point(fv(&w)));
                    }
                }
            }
            Whole::Simple(Primitive::Line([a, b])) => {
                let reset = mode == GL_LINES || first_segment;
                first_segment = false;
                let seg = gather(&[a, b], b);
                if !seg.iter().all(Vertex::is_finite) {
                    return;
                }
                let Some((ca, cb)) = clip::clip_line(&seg[0], &seg[1], &setup.planes.exact) else { return };
                if let (Some(wa), Some(wb)) = (to_window(&ca, setup.viewport), to_window(&cb, setup.viewport)) {
                    out.push(Reported::Line(fv(&wa), fv(&wb), reset));
                }
            }
            Whole::Simple(Primitive::Triangle { v, provoking, .. }) => polygon(&mut gather(&v, provoking), &mut out),
            Whole::Polygon(idx, provoking) => polygon(&mut gather(idx, provoking), &mut out),
    });
    out
}

/// The polygon clip planes of a draw with this state (those of its
/// [`DrawSetup`]), for a stage that tests vertices ahead of the draw.
pub(crate) fn polygon_clip_planes(state: &crate::state::State, derived: &crate::vertex::derived::Derived) -> ClipPlanes {
    ClipPlanes::new(&derived.viewport, &user_clip_planes(&state.transform))
}

/// The enabled client clip planes in clip coordinates: a point is inside
/// plane p (eye coordinates) when p·v_e ≥ 0, and v_e = P⁻¹ v_c, so the clip-
/// space plane is (P⁻¹)ᵀ p (§2.12). A projection that cannot be inverted
/// leaves the planes out.
pub(crate) fn user_clip_planes(t: &crate::state::transform::TransformState) -> Vec<clip::Plane> {
    let inv = t.projection.top().as_dmat4().inverse();
    if !inv.is_finite() {
        return Vec::new();
    }
    let it = inv.transpose();
    (0..t.clip_planes.len())
        .filter(|&i| t.clip_plane_enabled[i])
        .map(|i| clip::Plane((it * glam::DVec4::from_array(t.clip_planes[i])).to_array()))
        .collect()
}

/// The depth offset of a polygon (§3.5.5): `m·factor + r·units`, with m the
/// largest window-z slope, `max(|∂z/∂x|, |∂z/∂y|)`, of its plane (from its
/// first three vertices) and r one step of the depth buffer.
fn polygon_offset(win: &[Position], [factor, units]: [f32; 2], r: f64) -> f64 {
    let (a, b, c) = (&win[0], &win[1], &win[2]);
    let area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    let m = if area != 0.0 {
        let dzdx = ((b.z - a.z) * (c.y - a.y) - (c.z - a.z) * (b.y - a.y)) / area;
        let dzdy = ((c.z - a.z) * (b.x - a.x) - (b.z - a.z) * (c.x - a.x)) / area;
        dzdx.abs().max(dzdy.abs())
    } else {
        0.0
    };
    let o = m * factor as f64 + r * units as f64;
    if o.is_finite() {
        o
    } else {
        0.0
    }
}

/// A window vertex in a [`JobList`]: position, depth, 1/w_c, and where its
/// packed attributes start in the list's `attrs`.
#[derive(Clone, Copy, Debug)]
struct Packed {
    x: f64,
    y: f64,
    z: f64,
    inv_w: f64,
    at: u32,
}

/// Primitives in window coordinates, ready to rasterize.
enum Job {
    Point(Packed, i32),
    Line(Packed, Packed, i32, Option<raster::line::Stipple>),
    Triangle([Packed; 3]),
}

/// A batch of jobs with the attributes of their vertices, packed: only the
/// slots the fragment stage consumes (`mask`), so a batch of untextured
/// triangles carries four values per vertex instead of every slot.
struct JobList {
    jobs: Vec<Job>,
    attrs: Vec<f64>,
    mask: AttrMask,
    /// Values per vertex: the slots of `mask`.
    width: usize,
    /// The vertex slot each packed value is read from, for a front face
    /// (`[0]`) and for a back face under two-sided lighting (`[1]`),
    /// resolved once per batch ([`source_slot`]).
    sources: [[usize; slot::COUNT]; 2],
    /// The bounding-box areas of its triangles, summed (a cost estimate:
    /// it decides only where a batch ends).
    triangle_area: f64,
    /// What a pixel of the draw costs in untextured pixels
    /// ([`pixel_weight`]).
    pixel_weight: f64,
    /// The draw may be binned into cache bands ([`cache_band_rows`]): a
    /// batch whose triangles jump about the rows ([`Self::scattered`])
    /// holds up to [`BINNED_JOB_BATCH`] jobs, and is binned.
    binned: bool,
    /// Whether its triangles are scattered ([`Self::scattered`]), once
    /// known.
    scattered: Option<bool>,
}

impl JobList {
    fn new(mask: AttrMask, pixel_weight: f64) -> Self {
        let mut list = JobList::new_empty(mask, pixel_weight);
        list.jobs.reserve(JOB_BATCH);
        list.attrs.reserve(JOB_BATCH * 3 * list.width);
        list
    }

    /// A new list for the same draw as this one (its mask, pixel weight
    /// and binning), empty.
    fn empty_like(&self) -> Self {
        JobList { binned: self.binned, ..JobList::new(self.mask, self.pixel_weight) }
    }

    /// A list with no memory reserved.
    fn new_empty(mask: AttrMask, pixel_weight: f64) -> Self {
        let mut sources = [[0; slot::COUNT]; 2];
        let mut width = 0;
        for (k, s) in mask.iter().enumerate().take(slot::COUNT) {
            sources[0][k] = source_slot(s, false);
            sources[1][k] = source_slot(s, true);
            width = k + 1;
        }
        JobList { jobs: Vec::new(), attrs: Vec::new(), mask, width, sources, triangle_area: 0.0, pixel_weight, binned: false, scattered: None }
    }

    /// Adds a triangle's job, counting its bounding box (unclipped, where
    /// `render` clips it to the draw's rectangle: only the end of the batch
    /// depends on this one) towards the batch's estimate. The box comes
    /// from the vertices as given, in registers: read back from the job
    /// just written, each read waited for that store (its parts written
    /// field by field, read sixteen bytes at a time), a tenth of the time
    /// of 1000 small indexed draws.
    #[inline(always)]
    fn push_triangle(&mut self, t: [Packed; 3]) {
        let (x0, x1, y0, y1) = triangle_bounds(&t);
        let area = (x1 - x0) * (y1 - y0);
        if area.is_finite() {
            self.triangle_area += area;
        }
        self.jobs.push(Job::Triangle(t));
    }

    /// Whether the batch is complete: at [`JOB_BATCH`] jobs, or at
    /// [`SMALL_JOB_BATCH`] when its primitives are small (the triangles'
    /// weighted bounding boxes under [`SMALL_JOB_PIXELS`] a job on
    /// average, points and lines counting as nothing: a batch that
    /// [`render`] keeps on one thread); a batch to be binned
    /// ([`Self::to_bin`]) at [`BINNED_JOB_BATCH`].
    fn is_full(&mut self) -> bool {
        let n = self.jobs.len();
        let full = n >= JOB_BATCH || (n >= SMALL_JOB_BATCH && self.pixel_weight * self.triangle_area < SMALL_JOB_PIXELS * n as f64);
        if full && self.binned {
            // Decided once, from the jobs that would make a batch.
            if *self.scattered.get_or_insert_with(|| scattered(&self.jobs)) {
                return n >= BINNED_JOB_BATCH;
            }
        }
        full
    }

    /// Whether the batch is to be binned: its draw may be, it has
    /// [`BINNED_MIN_JOBS`] jobs or more, and they are scattered.
    fn to_bin(&self) -> bool {
        self.binned && self.jobs.len() >= BINNED_MIN_JOBS && self.scattered.unwrap_or_else(|| scattered(&self.jobs))
    }

    /// Stores the consumed attributes of `v` (of a back face under two-sided
    /// lighting: `back`) at window position `w`; the vertex to put in a job.
    fn pack(&mut self, w: Position, v: &Vertex, back: bool) -> Packed {
        let at = self.attrs.len() as u32;
        let sources = &self.sources[usize::from(back)][..self.width];
        self.attrs.extend(sources.iter().map(|&s| v.attrs[s]));
        Packed { x: w.x, y: w.y, z: w.z, inv_w: w.inv_w, at }
    }

    /// The rasterizer's view of a packed vertex.
    fn corner(&self, p: &Packed) -> Corner<'_> {
        let at = p.at as usize;
        Corner { x: p.x, y: p.y, z: p.z, inv_w: p.inv_w, attrs: &self.attrs[at..at + self.width] }
    }

    fn len(&self) -> usize {
        self.jobs.len()
    }

    fn clear(&mut self) {
        self.jobs.clear();
        self.attrs.clear();
        self.triangle_area = 0.0;
        self.scattered = None;
    }

    /// Empties the list for a draw of another attribute mask and pixel
    /// weight, keeping its memory.
    fn reset(&mut self, mask: AttrMask, pixel_weight: f64) {
        self.clear();
        let (jobs, attrs) = (std::mem::take(&mut self.jobs), std::mem::take(&mut self.attrs));
        *self = JobList { jobs, attrs, ..JobList::new_empty(mask, pixel_weight) };
    }
}

/// A draw's working vectors, kept by the context from one draw to the
/// next, emptied but with their memory: a vertex chunk holds up to
/// [`DRAW_CHUNK`](crate::vertex::arrays::DRAW_CHUNK) vertices of a few
/// hundred bytes and a batch of jobs about 900 KiB, and memory the
/// allocator takes back and hands out again is faulted in again, page by
/// page, at every draw (about a hundred faults a frame in the billboard
/// scene). A vertex vector that grew past [`KEPT_VERTICES`] (a large
/// strip's vertices, drawn as one) is let go.
#[derive(Default)]
pub struct DrawScratch {
    /// Transformed vertices: a chunk's, or an array draw's whole store.
    pub vertices: Vec<Vertex>,
    /// Their order, where the primitives read them by position.
    pub order: Vec<u32>,
    /// The previous chunk's vertices, which an indexed draw's next chunk
    /// may copy (`Context::draw_indexed`).
    pub previous: Vec<Vertex>,
    jobs: Option<JobList>,
    /// The shared-vertex cache of the draws that use one
    /// ([`SharedVertices`]), made once.
    shared: Option<Box<SharedVertices>>,
}

/// The most vertices [`DrawScratch`] keeps memory for: one chunk's, as a
/// vector grows by doubling.
const KEPT_VERTICES: usize = crate::vertex::arrays::DRAW_CHUNK.next_power_of_two();

impl DrawScratch {
    /// Takes back an array draw's store and order.
    pub fn keep(&mut self, vertices: Vec<Vertex>, order: Vec<u32>) {
        (self.vertices, self.order) = (kept(vertices), kept(order));
    }

    /// Takes back an indexed draw's previous-chunk store.
    pub fn keep_previous(&mut self, previous: Vec<Vertex>) {
        self.previous = kept(previous);
    }

    /// Itself emptied, its vectors kept unless they grew too large.
    pub fn emptied(self) -> Self {
        DrawScratch { vertices: kept(self.vertices), order: kept(self.order), previous: kept(self.previous), jobs: self.jobs, shared: self.shared }
    }
}

/// `v` emptied, or a new vector if it grew past [`KEPT_VERTICES`].
fn kept<T>(mut v: Vec<T>) -> Vec<T> {
    v.clear();
    if v.capacity() > KEPT_VERTICES {
        Vec::new()
    } else {
        v
    }
}

/// Framebuffer bytes above which a draw is binned ([`cache_band_rows`]):
/// half the last-level cache of the machines measured (32 MiB). At 1024²
/// with depth (8 MiB) the 100,000 triangles of 10–50 pixels drew 30 %
/// slower binned (87 against 67 ms, one thread): their framebuffer stays
/// in that cache, and the binned batch's jobs do not.
const BINNED_FOOTPRINT: usize = 16 << 20;

/// Bytes of colour, depth and stencil a band of a binned draw holds, in
/// a core's second-level cache (2 MiB on the machines measured). Half or
/// twice this drew the same at 2048² (within 2 %).
const CACHE_BAND_BYTES: usize = 1 << 20;

/// Jobs a batch of a binned draw holds: about 14 MiB of untextured
/// triangles, drawn band by band, so that each band's memory is fetched
/// once for that many primitives. The 100,000 triangles at 4096², 160–800
/// pixels each, one thread (fastest of 9 alternating frames): 699 ms
/// unbinned, 695 ms binned by 4,096 jobs, 616 ms by 16,384, 558 ms by
/// this.
const BINNED_JOB_BATCH: usize = 65_536;

/// Jobs from which a batch of a binned draw is binned: a few large
/// primitives, each drawn over its rows in turn, gain nothing from bands
/// that each of them reaches. Four fullscreen quads in four draws at 2048²
/// and 4096², one thread: 3–4 % slower binned.
const BINNED_MIN_JOBS: usize = 64;

/// The mean move of a batch's triangles from one to the next, in rows, up
/// to which the batch is not binned ([`scattered`]).
const COHERENT_ROW_JUMP: f64 = 32.0;

/// Whether the triangles of `jobs` jump about the rows: from one to the
/// next, the first rows of their bounding boxes move by more than
/// [`COHERENT_ROW_JUMP`] on average. A mesh drawn in its order moves along
/// its rows, in the cache without bands (binned, the 50,000-triangle
/// meshes at 2048² drew 6–11 % slower); a soup of triangles in no order
/// does not. One pass over a batch's jobs, once a batch would be full
/// (not a sum kept as each triangle is added, which costs every draw).
fn scattered(jobs: &[Job]) -> bool {
    let (mut jumps, mut last, mut triangles) = (0.0f64, None::<f64>, 0usize);
    for job in jobs {
        if let Job::Triangle(t) = job {
            let y0 = triangle_bounds(t).2;
            if y0.is_finite() {
                if let Some(l) = last {
                    jumps += (y0 - l).abs();
                }
                last = Some(y0);
                triangles += 1;
            }
        }
    }
    jumps > COHERENT_ROW_JUMP * triangles as f64
}

/// Primitives gathered before they are rasterized together.
const JOB_BATCH: usize = 4096;

/// The batch of small triangles ([`JobList::is_full`]): about 220 KiB of
/// jobs and packed attributes, which stays in the cache of the core that
/// rasterizes it. At [`JOB_BATCH`] such a batch was about 900 KiB, and two
/// threads drew 100,000 small triangles about 11 % slower; batches that
/// are split into bands keep the larger size, since each split costs
/// threads and a band estimate (with 1,024 for them too, two threads drew
/// the same triangles at 4096², 160–800 pixels each, 35 % slower).
const SMALL_JOB_BATCH: usize = 1024;

/// How many batches the calling thread of [`Batches`] may hand on before
/// the rasterizing thread has taken them. A mesh drawn in its index order
/// sweeps the rows, so that a run of batches falls in one thread's band
/// and then a run in the other's; with two batches in flight each thread
/// waited for the other in turn, about a third of the frame, on the
/// 50,000-triangle meshes at 1024² (two threads, median of 60 frames:
/// 26.5 → 22.2 ms per-vertex colours, 30.8 → 26.6 ms lit). At 1,024 small
/// triangles a batch this holds about 3.5 MiB.
const BATCHES_AHEAD: usize = 16;

/// How many jobs ahead of the one being drawn a triangle's memory is
/// prefetched.
const PREFETCH_AHEAD: usize = 4;

/// How many untextured pixels of work one texture unit adds to a pixel,
/// for the thread threshold (a bilinear sample and a combiner cost a few
/// times what the rest of a fragment does).
const TEXTURED_PIXEL_WEIGHT: f64 = 3.0;

/// Rows a band of [`render`] has at least (fewer bands when the batch
/// reaches fewer rows).
const MIN_BAND_ROWS: i32 = 16;

/// Bands per thread a shared batch is cut into by [`render`], in shares of
/// the thread's run that shrink by [`BAND_SHRINK`] from one to the next
/// ([`band_shares`]).
const DRAW_BANDS_PER_THREAD: usize = 6;

/// Each band of a thread's run holds this fraction of the work of the one
/// before it. A draw ends when its last band does, and a thread that has
/// run out of bands can only wait for it: with the runs' bands shrinking,
/// the last ones are the smallest, about 3 % of a two-thread draw (one in
/// eight with four equal bands a thread before). Logged per band on two
/// threads, the billboards' batch ended with one thread idle for 10–15 %
/// of the draw with equal bands (each thread drew its own four, too large
/// for the other to take one over), the DOT3 scene's strips 1–22 %.
const BAND_SHRINK: f64 = 0.7;

/// The shares of a batch's estimated work each of `n · per_thread` bands
/// is cut to hold: thread t's run (bands `t · per_thread ..`, which
/// [`draw_bands`] hands it first) holds 1/n of it, in shares shrinking by
/// [`BAND_SHRINK`]. They sum to 1 (up to rounding, which the last band
/// absorbs: [`balanced_bands`] gives it every row left).
fn band_shares(n: usize, per_thread: usize) -> Vec<f64> {
    let run: Vec<f64> = (0..per_thread).map(|i| BAND_SHRINK.powi(i as i32)).collect();
    let sum: f64 = run.iter().sum();
    (0..n).flat_map(|_| run.iter().map(move |r| r / (sum * n as f64))).collect()
}

/// Pixels of work per primitive below which a batch is drawn on one
/// thread (unless `SOFTGL_THREAD_MIN_PIXELS=0` asks for threads always).
const SMALL_JOB_PIXELS: f64 = 256.0;

/// A job's bounding box `(x0, x1, y0, y1)` in window coordinates (a cost
/// estimate: it decides nothing but how work is shared).
fn job_bounds(job: &Job) -> (f64, f64, f64, f64) {
    match job {
        Job::Point(v, s) => (v.x - *s as f64, v.x + *s as f64, v.y - *s as f64, v.y + *s as f64),
        Job::Line(a, b, w, _) => (a.x.min(b.x), a.x.max(b.x) + *w as f64, a.y.min(b.y), a.y.max(b.y) + *w as f64),
        Job::Triangle(t) => triangle_bounds(t),
    }
}

/// A triangle's bounding box, `(x0, x1, y0, y1)`.
#[inline(always)]
fn triangle_bounds(t: &[Packed; 3]) -> (f64, f64, f64, f64) {
    (
        t.iter().map(|v| v.x).fold(f64::INFINITY, f64::min),
        t.iter().map(|v| v.x).fold(f64::NEG_INFINITY, f64::max),
        t.iter().map(|v| v.y).fold(f64::INFINITY, f64::min),
        t.iter().map(|v| v.y).fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The pixels a job's bounding box covers within `rect` (a cost estimate).
fn job_area(job: &Job, rect: &PixelRect) -> f64 {
    let (x0, x1, y0, y1) = job_bounds(job);
    let w = (x1.min(rect.x1 as f64) - x0.max(rect.x0 as f64)).max(0.0);
    let h = (y1.min(rect.y1 as f64) - y0.max(rect.y0 as f64)).max(0.0);
    w * h
}

/// Rows `y0..y1` (at least `2n` of them, n = `shares.len()`) cut into n
/// consecutive bands of at least one row each, band k holding about
/// `shares[k]` of the work (the shares sum to 1): each job's bounding box
/// spreads its width over its rows (a difference array, so the cost is one
/// pass over the jobs and one over the rows). Where the cuts fall changes
/// no pixel, only how the threads share the batch.
fn balanced_bands(jobs: &[Job], rect: &PixelRect, y0: i32, y1: i32, shares: &[f64]) -> Vec<(i32, i32)> {
    let n = shares.len();
    let rows = (y1 - y0).max(0) as usize;
    let mut diff = vec![0.0f64; rows + 1];
    for job in jobs {
        let (x0, x1, b0, b1) = job_bounds(job);
        let w = (x1.min(rect.x1 as f64) - x0.max(rect.x0 as f64)).max(0.0) + 1.0;
        let row = |y: f64| ((y - y0 as f64).max(0.0).min(rows as f64)) as usize;
        let (r0, r1) = (row(b0.floor()), row(b1.ceil() + 1.0));
        if r0 < r1 && w.is_finite() {
            diff[r0] += w;
            diff[r1] -= w;
        }
    }
    let mut work = Vec::with_capacity(rows);
    let mut acc = 0.0;
    for d in &diff[..rows] {
        acc += d;
        work.push(acc.max(0.0) + 1.0);
    }
    let total: f64 = work.iter().sum();
    let mut bands = Vec::with_capacity(n);
    let (mut start, mut row, mut done, mut share) = (0usize, 0usize, 0.0f64, 0.0f64);
    for k in 1..=n {
        share += shares[k - 1];
        let end = if k == n {
            rows
        } else {
            let goal = total * share;
            // At least one row for this band and for each one after it.
            let (lo, hi) = (start + 1, rows - (n - k));
            while row < hi && (row < lo || done + work[row] <= goal) {
                done += work[row];
                row += 1;
            }
            row
        };
        bands.push((y0 + start as i32, y0 + end as i32));
        start = end;
    }
    bands
}

/// Rasterizes every job into the rows `band` of `fb`, in order: all of
/// the list's jobs, or those of `only` (ascending indices into it, a
/// band's bin: [`bin_triangles`]).
fn rasterize_jobs(list: &JobList, fb: &mut crate::framebuffer::Framebuffer, t: &RenderTarget, band: PixelRect, only: Option<&[u32]>) -> u64 {
    let (fs, textures, stipple) = (t.fs, t.textures, t.stipple);
    let (tri_rect, rect) = (t.tri_rect.intersect(&band), t.rect.intersect(&band));
    if only.is_some() {
        fb.prefetch_band(band.y0, band.y1 - 1);
    }
    let mut sink = FragmentPipeline::new(fb, fs, textures);
    let mut scratch = raster::triangle::TriangleScratch::new();
    let c = |p: &Packed| list.corner(p);
    // The index in the list of the k-th job drawn.
    let index = |k: usize| -> Option<usize> {
        match only {
            Some(o) => o.get(k).map(|&i| i as usize),
            None => (k < list.jobs.len()).then_some(k),
        }
    };
    let job_at = |k: usize| index(k).and_then(|i| list.jobs.get(i));
    // The bounding boxes of the jobs from this one to the one prefetched,
    // each computed once, by position modulo the ring's size.
    let mut bounds = [(0.0, 0.0, 0.0, 0.0); BOUNDS_RING];
    for k in 0..PREFETCH_AHEAD {
        if let Some(job) = job_at(k) {
            bounds[k % BOUNDS_RING] = job_bounds(job);
        }
    }
    let mut k = 0;
    while let Some(job) = job_at(k) {
        // The jobs themselves, further on: a batch drawn on another thread
        // than the one that wrote it comes from that core's cache, line by
        // line (a job is two lines).
        // (Past the list's end the address is never read: no test.)
        let ahead = match only {
            Some(o) => o.get(k + JOBS_FETCHED_AHEAD).map(|&i| i as usize),
            None => Some(k + JOBS_FETCHED_AHEAD),
        };
        if let Some(i) = ahead {
            let ahead = list.jobs.as_ptr().wrapping_add(i);
            crate::cpu::prefetch(ahead);
            crate::cpu::prefetch(ahead.cast::<u8>().wrapping_add(64));
        }
        // The memory of the primitive a few jobs on is fetched while this
        // one is drawn (small primitives are otherwise bound by cache misses).
        if let Some(next) = job_at(k + PREFETCH_AHEAD) {
            let b = job_bounds(next);
            bounds[(k + PREFETCH_AHEAD) % BOUNDS_RING] = b;
            let (x0, x1, y0, y1) = b;
            let r = if matches!(next, Job::Triangle(_)) { &tri_rect } else { &rect };
            let clamp = |v: f64, lo: i32, hi: i32| (v as i32).clamp(lo, hi - 1);
            if r.x0 < r.x1 && r.y0 < r.y1 && !rows_miss(b, r) {
                sink.expect(clamp(x0, r.x0, r.x1), clamp(x1, r.x0, r.x1), clamp(y0, r.y0, r.y1), clamp(y1, r.y0, r.y1));
            }
        }
        // A triangle whose vertices all lie above or below the band's rows
        // covers no pixel of it: skipped before its set-up (the other
        // bands of a batch hold it).
        let skip = matches!(job, Job::Triangle(_)) && rows_miss(bounds[k % BOUNDS_RING], &tri_rect);
        k += 1;
        if skip {
            continue;
        }
        match job {
            Job::Point(v, size) => raster::point::rasterize(&c(v), *size, rect, &fs.attr_mask, &mut sink),
            Job::Line(a, b, width, stipple) => raster::line::rasterize(&c(a), &c(b), *width, rect, &fs.attr_mask, *stipple, &mut sink),
            Job::Triangle(t) => raster::triangle::rasterize([&c(&t[0]), &c(&t[1]), &c(&t[2])], tri_rect, &fs.attr_mask, stipple, &mut scratch, &mut sink),
        }
    }
    sink.samples_passed
}

/// How many jobs ahead of the one being drawn the job list is fetched. On
/// two threads the rasterizing thread reads batches the calling thread
/// has just written, from the other core's cache: the loads of the job
/// [`PREFETCH_AHEAD`] on were 11 % of the per-vertex-colour mesh's samples,
/// 5 % with this (16 and 32 alike). Median of 120 alternating frames,
/// 1024², two threads: that mesh 25.49 → 23.99 ms, 100,000 triangles from
/// arrays 129.07 → 113.56 ms; on one thread within noise (the fastest
/// frame of the triangles 142.87 → 135.56 ms).
const JOBS_FETCHED_AHEAD: usize = 16;

/// Entries of [`rasterize_jobs`]'s ring of bounding boxes: a power of two
/// above [`PREFETCH_AHEAD`].
const BOUNDS_RING: usize = 8;

/// Whether a triangle with bounding box `b` ([`job_bounds`], of its
/// unsnapped window positions) surely covers no pixel centre of `r`'s
/// rows: a pixel row lies a whole pixel beyond it, more than snapping to
/// the subpixel grid moves a vertex. NaN bounds never miss.
fn rows_miss(b: (f64, f64, f64, f64), r: &PixelRect) -> bool {
    b.3 < r.y0 as f64 - 1.0 || b.2 > r.y1 as f64 + 1.0
}

/// What a draw's batches are rasterized with.
#[derive(Clone, Copy)]
struct RenderTarget<'a> {
    fs: &'a FragmentState,
    textures: &'a TextureSetup<'a>,
    tri_rect: PixelRect,
    rect: PixelRect,
    stipple: Option<&'a [u32; 32]>,
    /// Rows per band of a binned draw ([`cache_band_rows`]).
    cache_rows: Option<i32>,
}

impl RenderTarget<'_> {
    /// Draws a batch into the whole of `fb` ([`render`]).
    fn render(&self, jobs: &JobList, fb: &mut crate::framebuffer::Framebuffer) -> u64 {
        render(jobs, fb, self)
    }

    /// Draws a batch into the rows `band` of `fb`, on this thread.
    fn rasterize(&self, jobs: &JobList, fb: &mut crate::framebuffer::Framebuffer, band: PixelRect) -> u64 {
        rasterize_jobs(jobs, fb, self, band, None)
    }
}

/// How a context's draws share the framebuffer's rows between the calling
/// thread and the rasterizing thread of [`Batches`] on two threads: the
/// calling thread's share of the rows the draw may touch. It is kept across
/// draws and moved after each shared one towards the share at which both
/// threads would have finished together, by the times measured. It
/// changes no pixel (each band draws every job, in order), only how long
/// the threads take.
#[derive(Clone, Copy, Debug)]
pub struct BandBalance {
    share: f64,
}

impl Default for BandBalance {
    fn default() -> Self {
        // The calling thread also transforms, clips and packs the batches.
        BandBalance { share: 0.3 }
    }
}

/// The times of a shared draw ([`BandBalance::update`]), in seconds.
#[derive(Clone, Copy, Debug)]
struct SharedTimes {
    /// The calling thread producing batches.
    produce: f64,
    /// The calling thread drawing its band.
    own: f64,
    /// The rasterizing thread drawing its band.
    other: f64,
}

impl BandBalance {
    /// The share at which, with each band's measured cost per unit of
    /// share, the calling thread's producing and drawing would take as
    /// long as the other thread's drawing; half-way there, against noise.
    fn update(&mut self, t: SharedTimes) {
        let f = self.share;
        let (a, b) = (t.own / f, t.other / (1.0 - f));
        let goal = (b - t.produce) / (a + b);
        if goal.is_finite() {
            self.share = (0.5 * f + 0.5 * goal).clamp(0.02, 0.9);
        }
    }
}

/// A draw's batches on their way to the framebuffer. The first batch of a
/// draw is rasterized as it fills; from the second on, when more than one
/// thread may run, a rasterizing thread takes the batches in order, so that
/// the calling thread produces, transforms and clips the next ones
/// meanwhile. On two threads the framebuffer's rows are cut in two bands
/// ([`BandBalance`]): the rasterizing thread draws every batch into one,
/// the calling thread into the other once it has handed the batch on. On
/// more, the rasterizing thread takes the whole framebuffer and splits
/// each large batch over the other threads itself ([`render`]). Each band
/// sees every job in the same order as without threads, so the bytes are
/// the same. Emptied batches come back for reuse.
struct Batches<'scope, 'env> {
    scope: &'scope std::thread::Scope<'scope, 'env>,
    fb: Option<&'env mut crate::framebuffer::Framebuffer>,
    target: RenderTarget<'env>,
    worker: Option<Worker<'scope>>,
    /// On two threads, the calling thread's band and its rows.
    own: Option<(Band<'env>, PixelRect)>,
    share: f64,
    /// Emptied batches the calling thread drew last.
    spare: Vec<JobList>,
    submitted: usize,
    samples: u64,
    /// Since the rasterizing thread started; the calling thread's time
    /// spent drawing its band, and waiting to hand a batch on.
    started: std::time::Instant,
    own_time: std::time::Duration,
    waited: std::time::Duration,
}

struct Worker<'scope> {
    batches: std::sync::mpsc::SyncSender<std::sync::Arc<JobList>>,
    emptied: std::sync::mpsc::Receiver<JobList>,
    /// The samples that passed and the time spent drawing.
    done: std::thread::ScopedJoinHandle<'scope, (u64, std::time::Duration)>,
}

/// What the rasterizing thread draws into.
enum WorkerTarget<'env> {
    Whole(&'env mut crate::framebuffer::Framebuffer),
    Band(Band<'env>, PixelRect),
}

impl<'scope, 'env> Batches<'scope, 'env> {
    fn new(scope: &'scope std::thread::Scope<'scope, 'env>, fb: &'env mut crate::framebuffer::Framebuffer, target: RenderTarget<'env>, balance: BandBalance) -> Self {
        let now = std::time::Instant::now();
        let zero = std::time::Duration::ZERO;
        Batches { scope, fb: Some(fb), target, worker: None, own: None, share: balance.share, spare: Vec::new(), submitted: 0, samples: 0, started: now, own_time: zero, waited: zero }
    }

    /// Hands on the jobs gathered so far (`last`: the draw's final batch),
    /// leaving `jobs` empty.
    fn submit(&mut self, jobs: &mut JobList, last: bool) {
        self.submitted += 1;
        // A binned batch's bands are shared between the threads.
        if self.worker.is_none() && !last && self.submitted >= 2 && thread_count() > 1 && !jobs.to_bin() {
            self.start_worker();
        }
        if let Some(w) = &self.worker {
            let next = self.spare.pop().or_else(|| w.emptied.try_recv().ok()).unwrap_or_else(|| jobs.empty_like());
            let batch = std::sync::Arc::new(std::mem::replace(jobs, next));
            let t = std::time::Instant::now();
            // A worker that panicked takes no more batches, and its band
            // ends without them (its join then gives no samples).
            let _ = w.batches.send(std::sync::Arc::clone(&batch));
            self.waited += t.elapsed();
            if let Some((band, rows)) = &mut self.own {
                let t = std::time::Instant::now();
                self.samples += self.target.rasterize(&batch, band, *rows);
                self.own_time += t.elapsed();
            }
            if let Ok(mut emptied) = std::sync::Arc::try_unwrap(batch) {
                emptied.clear();
                self.spare.push(emptied);
            }
            return;
        }
        if let Some(fb) = self.fb.as_deref_mut() {
            self.samples += self.target.render(jobs, fb);
        }
        jobs.clear();
    }

    /// Starts the rasterizing thread.
    fn start_worker(&mut self) {
        let Some(fb) = self.fb.take() else { return };
        let t = self.target;
        let (y0, y1) = (t.rect.y0.max(0), t.rect.y1.min(fb.height));
        let rows = |b0: i32, b1: i32| PixelRect { x0: i32::MIN, y0: b0, x1: i32::MAX, y1: b1 };
        let target = if thread_count() == 2 && y1 - y0 >= 2 {
            // At least one row on each side.
            let cut = y0 + ((self.share * (y1 - y0) as f64).round() as i32).clamp(1, y1 - y0 - 1);
            let height = fb.height;
            match fb.split_bands(&[(0, cut), (cut, height)]).map(<[Band; 2]>::try_from) {
                Ok(Ok([mine, theirs])) => {
                    self.own = Some((mine, rows(0, cut)));
                    WorkerTarget::Band(theirs, rows(cut, height))
                }
                // Not reached: `split_bands` makes one band per band asked for.
                Ok(Err(_)) => return,
                Err(fb) => WorkerTarget::Whole(fb),
            }
        } else {
            WorkerTarget::Whole(fb)
        };
        let (batches, inbox) = std::sync::mpsc::sync_channel::<std::sync::Arc<JobList>>(BATCHES_AHEAD);
        let (give_back, emptied) = std::sync::mpsc::channel::<JobList>();
        let done = self.scope.spawn(move || {
            let (mut samples, mut busy) = (0u64, std::time::Duration::ZERO);
            let mut target = target;
            for batch in inbox {
                let start = std::time::Instant::now();
                samples += match &mut target {
                    WorkerTarget::Whole(fb) => t.render(&batch, fb),
                    WorkerTarget::Band(band, rows) => t.rasterize(&batch, band, *rows),
                };
                busy += start.elapsed();
                if let Ok(mut emptied) = std::sync::Arc::try_unwrap(batch) {
                    emptied.clear();
                    let _ = give_back.send(emptied);
                }
            }
            (samples, busy)
        });
        self.started = std::time::Instant::now();
        self.worker = Some(Worker { batches, emptied, done });
    }

    /// Waits for every batch to be drawn; the samples that passed, and on
    /// two threads the times that balance the bands.
    fn finish(self) -> (u64, Option<SharedTimes>) {
        let Some(w) = self.worker else { return (self.samples, None) };
        drop(w.batches);
        let total = self.started.elapsed();
        let (samples, busy) = w.done.join().unwrap_or((0, std::time::Duration::ZERO));
        let times = self.own.is_some().then(|| SharedTimes {
            produce: total.saturating_sub(self.own_time + self.waited).as_secs_f64(),
            own: self.own_time.as_secs_f64(),
            other: busy.as_secs_f64(),
        });
        (self.samples + samples, times)
    }
}

/// What a pixel costs in untextured pixels, for the cost estimates: a
/// textured fragment costs several untextured ones, and a plain write (no
/// per-fragment test, fog, blend or logic op) a fraction of one.
fn pixel_weight(fs: &FragmentState, textures: &TextureSetup) -> f64 {
    let plain = textures.units.is_empty()
        && fs.alpha_test.is_none()
        && fs.stencil.is_none()
        && fs.depth.is_none()
        && fs.blend.is_none()
        && fs.logic_op.is_none()
        && fs.fog.is_none();
    if plain {
        PLAIN_PIXEL_WEIGHT
    } else {
        1.0 + TEXTURED_PIXEL_WEIGHT * textures.units.len() as f64
    }
}

/// Rasterizes a batch of jobs, on several threads when it is large enough:
/// the rows are cut into bands ([`DRAW_BANDS_PER_THREAD`] per thread), each
/// drawn by one thread (its own first, then any left) with every job
/// clipped to it, in submission order, so the result is the same for any
/// number of threads (each pixel sees the same fragments in the same order).
/// A batch to be binned ([`JobList::to_bin`]: on a framebuffer larger
/// than the cache, [`cache_band_rows`], at least [`BINNED_MIN_JOBS`]
/// scattered jobs) is cut into bands whose rows fit the cache, on any
/// number of threads, each drawing only the jobs that may reach it
/// ([`bin_triangles`]).
/// Returns the samples that passed (for occlusion queries).
fn render(jobs: &JobList, fb: &mut crate::framebuffer::Framebuffer, t: &RenderTarget) -> u64 {
    let all = PixelRect { x0: i32::MIN, y0: i32::MIN, x1: i32::MAX, y1: i32::MAX };
    let rect = t.rect;
    let (y0, y1) = (rect.y0.max(0), rect.y1.min(fb.height));
    // The weight the batch was gathered with, taken once per draw.
    let weight = jobs.pixel_weight;
    let work: f64 = if one_thread() { 0.0 } else { weight * jobs.jobs.iter().map(|j| job_area(j, &rect)).sum::<f64>() };
    if let Some(rows) = t.cache_rows.filter(|&r| r > 0 && y1 > y0 && jobs.to_bin()) {
        let cuts: Vec<(i32, i32)> = (y0..y1).step_by(rows as usize).map(|b0| (b0, b0.saturating_add(rows).min(y1))).collect();
        let bins = bin_triangles(&jobs.jobs, y0, rows, cuts.len());
        let n = threads_for(work).min(cuts.len());
        if let Some(samples) = draw_bands(jobs, fb, t, &cuts, n, Some(&bins)) {
            return samples;
        }
        return rasterize_jobs(jobs, fb, t, all, None);
    }
    // Batches of small primitives stay on one thread: their cost is mostly
    // per primitive (set-up, which every band repeats), and measured on
    // two cores they drew slower on two threads than on one.
    let small_jobs = work < SMALL_JOB_PIXELS * jobs.len() as f64 && thread_threshold() > 0.0;
    let n = if small_jobs { 1 } else { threads_for(work) };
    // More bands than threads, taken in turn by whichever thread is free,
    // so that a thread slowed down (by the machine, or by costlier pixels
    // than the estimate knew) holds up the others by one band at most,
    // and the last bands the smallest ([`band_shares`]).
    let wanted = n * DRAW_BANDS_PER_THREAD;
    let chunks = wanted.min(((y1 - y0) / MIN_BAND_ROWS).max(0) as usize);
    if n <= 1 || chunks < n {
        return rasterize_jobs(jobs, fb, t, all, None);
    }
    // Bands of the rows the batch may touch, holding their shares of the
    // estimated work (equal ones where the rows allow fewer bands).
    let shares = if chunks == wanted { band_shares(n, DRAW_BANDS_PER_THREAD) } else { vec![1.0 / chunks as f64; chunks] };
    let cuts = balanced_bands(&jobs.jobs, &rect, y0, y1, &shares);
    match draw_bands(jobs, fb, t, &cuts, n, None) {
        Some(samples) => samples,
        None => rasterize_jobs(jobs, fb, t, all, None),
    }
}

/// Draws a batch into the bands `cuts` (consecutive rows, ascending) on
/// `n` threads (the calling thread and the crew's), each band drawn by one
/// thread with every job (with `bins`, the jobs of its bin). The rest of
/// the framebuffer stays in bands of their own that nothing draws to.
/// The samples that passed, or `None`, having drawn nothing, when the
/// framebuffer cannot be cut so.
fn draw_bands(jobs: &JobList, fb: &mut crate::framebuffer::Framebuffer, t: &RenderTarget, cuts: &[(i32, i32)], n: usize, bins: Option<&[Vec<u32>]>) -> Option<u64> {
    let (Some(&(y0, _)), Some(&(_, y1))) = (cuts.first(), cuts.last()) else { return Some(0) };
    let mut bands: Vec<(i32, i32)> = Vec::with_capacity(cuts.len() + 2);
    if y0 > 0 {
        bands.push((0, y0));
    }
    let first_work_band = bands.len();
    bands.extend_from_slice(cuts);
    if y1 < fb.height {
        bands.push((y1, fb.height));
    }
    let n = n.max(1);
    let mut samples = 0u64;
    let done = fb.with_bands(&bands, |parts| {
        // Each band is claimed once (the counter) and then locked by the
        // one thread that claimed it, so the lock is never waited for.
        let work: Vec<(PixelRect, Option<&[u32]>, std::sync::Mutex<&mut Band>)> = parts
            .iter_mut()
            .enumerate()
            .skip(first_work_band)
            .take(cuts.len())
            .enumerate()
            .map(|(j, (k, part))| {
                let (b0, b1) = bands[k];
                let bin = bins.map(|b| b.get(j).map_or(&[][..], Vec::as_slice));
                (PixelRect { x0: i32::MIN, y0: b0, x1: i32::MAX, y1: b1 }, bin, std::sync::Mutex::new(part))
            })
            .collect();
        // Thread t takes the bands of its own consecutive run first (the
        // calling thread, t = 0, keeps the same rows from draw to draw, and
        // with them its cache), then those left in the others' runs.
        let run_start = |t: usize| t * work.len() / n;
        let next: Vec<std::sync::atomic::AtomicUsize> = (0..n).map(|t| std::sync::atomic::AtomicUsize::new(run_start(t))).collect();
        let draw = |thread: usize| {
            let mut samples = 0u64;
            for r in (thread..n).chain(0..thread) {
                let end = run_start(r + 1);
                loop {
                    let k = next[r].fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some((band, bin, part)) = work.get(k).filter(|_| k < end) else { break };
                    // A band whose thread panicked is left as it is; the
                    // panic boundary above the draw reports it.
                    if let Ok(mut part) = part.lock() {
                        samples += rasterize_jobs(jobs, &mut part, t, *band, *bin);
                    }
                }
            }
            samples
        };
        let draw = &draw;
        samples = match crew().filter(|_| n > 1) {
            // The calling thread draws too; the others are the crew's
            // threads, which outlive the draw (a thread started per draw
            // took 50 to 200 µs to begin, against draws of about a
            // millisecond in the DOT3 scene) and join it only if they come
            // before the calling thread has claimed every band.
            Some(crew) => {
                let total = std::sync::atomic::AtomicU64::new(0);
                crew.run(&|thread| {
                    if thread < n {
                        total.fetch_add(draw(thread), std::sync::atomic::Ordering::Relaxed);
                    }
                });
                total.into_inner()
            }
            None if n > 1 => std::thread::scope(|scope| {
                let handles: Vec<_> = (1..n).map(|thread| scope.spawn(move || draw(thread))).collect();
                draw(0) + handles.into_iter().map(|h| h.join().unwrap_or(0)).sum::<u64>()
            }),
            None => draw(0),
        };
    });
    done.then_some(samples)
}

/// Each of `bands` consecutive bands of `rows` rows from row `y0`: the
/// indices of the jobs that may reach it, ascending. A triangle goes to
/// every band its bounding box is not a whole pixel beyond ([`rows_miss`],
/// which [`rasterize_jobs`] tests again; a band or two more changes
/// nothing), a triangle with NaN bounds and every point and line to all.
fn bin_triangles(jobs: &[Job], y0: i32, rows: i32, bands: usize) -> Vec<Vec<u32>> {
    let mut bins: Vec<Vec<u32>> = (0..bands).map(|_| Vec::with_capacity(2 * jobs.len() / bands.max(1) + 16)).collect();
    let Some(last) = bands.checked_sub(1) else { return bins };
    let (y0, rows) = (y0 as f64, rows.max(1) as f64);
    // The band of row y, unclamped.
    let band = |y: f64| ((y - y0) / rows).floor();
    for (i, job) in jobs.iter().enumerate() {
        let (lo, hi) = match job {
            Job::Triangle(t) => {
                let (_, _, b0, b1) = triangle_bounds(t);
                // Band j = [y0 + j·rows, y0 + (j + 1)·rows) is missed when
                // b1 < its first row − 1 or b0 > its end + 1: so j lies
                // in ⌈(b0 − 1 − y0)/rows⌉ − 1 ..= ⌊(b1 + 1 − y0)/rows⌋.
                let (lo, hi) = (band(b0 - 1.0) - 1.0, band(b1 + 1.0));
                // NaN: every band; past either end: the nearest.
                let lo = if lo > 0.0 { (lo.min(last as f64)) as usize } else { 0 };
                let hi = if hi < last as f64 { (hi.max(0.0)) as usize } else { last };
                (lo, hi.max(lo))
            }
            _ => (0, last),
        };
        for bin in &mut bins[lo..=hi] {
            bin.push(i as u32);
        }
    }
    bins
}

/// Rows per band of a draw binned into bands that fit the cache, or
/// `None` to draw it in bands per thread: binned when the rows the draw
/// may touch hold more than [`BINNED_FOOTPRINT`] bytes of colour, depth
/// and stencil (a framebuffer larger than the cache, where drawing the
/// triangles in their order over all of it waits for memory at every
/// primitive), in bands of about [`CACHE_BAND_BYTES`] (at least
/// [`MIN_BAND_ROWS`] rows).
fn cache_band_rows(fb: &crate::framebuffer::Framebuffer, rect: &PixelRect) -> Option<i32> {
    let rows = (rect.y1.min(fb.height) - rect.y0.max(0)).max(0) as usize;
    let per_row = fb.bytes_per_row();
    (per_row > 0 && rows.saturating_mul(per_row) > BINNED_FOOTPRINT).then(|| ((CACHE_BAND_BYTES / per_row) as i32).max(MIN_BAND_ROWS))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A triangle whose bounding box is `x0..x1` by `y0..y1`.
    fn triangle(x0: f64, x1: f64, y0: f64, y1: f64) -> Job {
        let v = |x: f64, y: f64| Packed { x, y, z: 0.0, inv_w: 1.0, at: 0 };
        Job::Triangle([v(x0, y0), v(x1, y0), v(x0, y1)])
    }

    #[test]
    fn each_threads_run_of_bands_holds_its_share_in_shrinking_parts() {
        for n in 1..=4 {
            let shares = band_shares(n, DRAW_BANDS_PER_THREAD);
            assert_eq!(shares.len(), n * DRAW_BANDS_PER_THREAD);
            assert!((shares.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            for run in shares.chunks(DRAW_BANDS_PER_THREAD) {
                assert!((run.iter().sum::<f64>() - 1.0 / n as f64).abs() < 1e-12);
                assert!(run.windows(2).all(|w| (w[1] / w[0] - BAND_SHRINK).abs() < 1e-12));
            }
        }
    }

    #[test]
    fn bands_cover_the_rows_in_order_and_follow_their_shares_of_the_work() {
        let rect = PixelRect { x0: 0, y0: 0, x1: 1000, y1: 1000 };
        let shares = band_shares(2, DRAW_BANDS_PER_THREAD);
        // Work spread evenly over rows 100..900: band heights follow the
        // shares there (and the rows outside go to the first and last).
        let even = [triangle(0.0, 999.0, 100.0, 899.0)];
        let bands = balanced_bands(&even, &rect, 0, 1000, &shares);
        assert_eq!(bands.len(), shares.len());
        assert_eq!(bands.first().map(|b| b.0), Some(0));
        assert_eq!(bands.last().map(|b| b.1), Some(1000));
        assert!(bands.windows(2).all(|w| w[0].1 == w[1].0 && w[0].0 < w[0].1));
        for (k, (&(b0, b1), share)) in bands.iter().zip(&shares).enumerate().skip(1).take(shares.len() - 2) {
            let rows = (b1 - b0) as f64;
            assert!((rows - 800.0 * share).abs() <= 2.0, "band {k}: {rows} rows for a share of {share}");
        }
        // Nearly all the work in ten rows (every row counts one pixel
        // besides): every band still gets a row, and most cuts fall
        // within those rows.
        let thin = [triangle(0.0, 999.0, 500.0, 509.0)];
        let bands = balanced_bands(&thin, &rect, 0, 1000, &shares);
        assert!(bands.iter().all(|b| b.1 > b.0));
        let inside = bands.iter().skip(1).filter(|b| (500..=511).contains(&b.0)).count();
        assert!(inside >= shares.len() - 3, "{bands:?}");
    }
}
