//! A draw kept open for the next one (GL 1.5 §2.6.1, §5.1): consecutive
//! small draws of filled, smooth-shaded polygons under one state are drawn
//! as one draw of independent triangles.
//!
//! Contract:
//!
//! * **Takes** a draw that [`joins`] says may wait: render mode, a polygon
//!   mode (triangles, strips, fans, quads, quad strips, polygons), smooth
//!   shading with both faces filled and no forced generic path
//!   ([`super::primitive::unclipped_in_place`]), and at most [`JOIN_MAX`]
//!   vertices, all at once or by position from a store of that size.
//!   [`PendingDraw::add`] keeps copies of its transformed vertices and, in
//!   the order [`decompose`] gives them, the vertex indices of its
//!   triangles. A short recorded block (`vertex::deferred`) is executed at
//!   `glEnd` so that its draw may join ([`joins_record`]).
//! * **Draws** what it holds ([`Context::finish_pending_draw`]) as one draw
//!   of `GL_TRIANGLES` by position, before anything else can see the
//!   framebuffer or change what a draw reads: [`Context::execute`] finishes
//!   it before every command outside a `glBegin`/`glEnd` block (every state
//!   change, read, `glFlush` and `glFinish`) but those that change only
//!   what the vertex stage reads (matrices, lights, materials:
//!   [`Context::execute_vertex_state_command`]) and the queries of state
//!   ([`Context::execute_state_query`]), [`Context::draw_from`] before a
//!   draw that does not join, and the OSMesa calls that bind, release or
//!   hand out a context's buffers. `OSMesaDestroyContext` drops it.
//! * **Same bytes** as the draws one by one: the same triangles of the same
//!   vertices in the same order. What runs between two joined draws without
//!   finishing the first is `glBegin`, vertex commands, `glEnd`, and the
//!   matrix, light and material commands while no user clip plane is
//!   enabled: they change only current values and state that drawn
//!   vertices no longer read (a user clip plane is taken through the
//!   projection when a draw is drawn). Where a
//!   triangle's provoking vertex or edge flags would matter (flat shading,
//!   polygon modes other than fill), draws do not join.
//! * **Why:** every draw pays its set-up (the fragment snapshot, texture
//!   set-up, job list) and, on two threads, a start of the crew and a wait
//!   for its last band. A scene of many short strips in immediate mode, or
//!   of many objects each under its own matrix, pays that per block.
//! * As with Mesa's OSMesa, the bound buffer's memory holds a draw's pixels
//!   once a later command has run (`glFinish`, `glFlush`, `glReadPixels`,
//!   `OSMesaGetColorBuffer`, ...), not necessarily when the draw returns.

use super::assemble::{decompose, Primitive};
use super::primitive::{unclipped_in_place, NoChunks, VertexSource};
use super::Vertex;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// The most vertices a draw may have, or a store it reads by position
/// (and the most positions it reads there), to wait for the next; and
/// the most vertices, and triangles, the pending draw holds (it is
/// finished first when the next would pass this).
pub const JOIN_MAX: usize = 4096;

/// The vertices and triangles of the draws that wait.
#[derive(Default)]
pub struct PendingDraw {
    vertices: Vec<Vertex>,
    /// Three indices into `vertices` per triangle.
    order: Vec<u32>,
}

/// Whether a draw of `mode` from `source` may wait for the next under the
/// current state (see the module contract); the caller has validated the
/// state and checked the render mode.
pub fn joins<F>(ctx: &Context, mode: GLenum, source: &VertexSource<'_, F>) -> bool
where
    F: FnMut(&super::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool,
{
    let polygons = matches!(mode, GL_TRIANGLES | GL_TRIANGLE_STRIP | GL_TRIANGLE_FAN | GL_QUADS | GL_QUAD_STRIP | GL_POLYGON);
    let small = extent(source).is_some_and(|(store, positions)| store.len() <= JOIN_MAX && positions <= JOIN_MAX);
    polygons && small && unclipped_in_place(&ctx.state)
}

/// The vertices of a source a pending draw may keep (all at once or by
/// position), with the number of positions it reads; `None` for chunks.
fn extent<'s, F>(source: &'s VertexSource<'_, F>) -> Option<(&'s [Vertex], usize)>
where
    F: FnMut(&super::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool,
{
    match source {
        VertexSource::All(v) => Some((v, v.len())),
        VertexSource::Ordered(store, order) => Some((store, order.len())),
        VertexSource::Chunks(_) => None,
    }
}

/// Whether the open block has a record (`vertex::deferred`) short enough
/// to be executed at `glEnd` instead, so that its draw may join: a few
/// quads or triangles, as code that wraps each shape in its own
/// `glBegin`/`glEnd` sends them.
pub fn joins_record(ctx: &Context) -> bool {
    let Some(asm) = ctx.assembly.as_ref() else { return false };
    let short = asm.record.as_ref().is_some_and(|r| r.len() <= JOIN_RECORD_MAX);
    short && matches!(asm.mode, GL_TRIANGLES | GL_QUADS) && ctx.state.select.mode == GL_RENDER && unclipped_in_place(&ctx.state)
}

/// The most commands of a recorded block that [`joins_record`] executes
/// at its end.
const JOIN_RECORD_MAX: usize = 256;

impl PendingDraw {
    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// Whether a draw from `source` fits beside what waits: its vertices,
    /// and its positions (each making at most one triangle).
    pub fn has_room<F>(&self, source: &VertexSource<'_, F>) -> bool
    where
        F: FnMut(&super::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool,
    {
        extent(source).is_some_and(|(store, positions)| self.vertices.len() + store.len() <= JOIN_MAX && self.order.len() + 3 * positions <= 3 * JOIN_MAX)
    }

    /// Keeps the triangles of `mode` over `source`'s vertices, a source
    /// that [`joins`] accepted.
    pub fn add<F>(&mut self, mode: GLenum, source: &VertexSource<'_, F>)
    where
        F: FnMut(&super::derived::Derived, &mut Vec<Vertex>, &mut Vec<u32>) -> bool,
    {
        let base = self.vertices.len() as u32;
        let Some((store, n)) = extent(source) else { return };
        let order = match source {
            VertexSource::Ordered(_, order) => Some(*order),
            _ => None,
        };
        // Positions past the store are the caller's bug: such a triangle
        // is dropped rather than read out of bounds.
        let index = |i: usize| order.map_or(Some(i as u32), |o| o.get(i).copied().filter(|&k| (k as usize) < store.len()));
        let triangles_before = self.order.len();
        self.vertices.extend_from_slice(store);
        decompose(mode, n, |p| {
            if let Primitive::Triangle { v, .. } = p {
                if let [Some(a), Some(b), Some(c)] = v.map(index) {
                    self.order.extend_from_slice(&[base + a, base + b, base + c]);
                }
            }
        });
        if self.order.len() == triangles_before {
            // Nothing to draw: no vertices kept either.
            self.vertices.truncate(base as usize);
        }
    }
}

impl Context {
    /// Draws the pending draw, if there is one (see the module contract).
    pub fn finish_pending_draw(&mut self) {
        if self.pending.is_empty() {
            return;
        }
        let PendingDraw { mut vertices, mut order } = std::mem::take(&mut self.pending);
        self.draw_now(GL_TRIANGLES, VertexSource::<NoChunks>::Ordered(&vertices, &order));
        vertices.clear();
        order.clear();
        self.pending = PendingDraw { vertices, order };
    }
}
