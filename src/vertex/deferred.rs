//! Deferred immediate mode (GL 1.5 §2.6–2.7): a `glBegin`/`glEnd` block of
//! independent primitives kept as its commands and drawn as one draw.
//!
//! Contract:
//!
//! * **Takes** the vertex commands ([`VertexCommand`]) of a block whose mode
//!   is POINTS, LINES, TRIANGLES or QUADS, begun with `GL_COLOR_MATERIAL`
//!   off (so that no `glColor` of it changes the material that lights the
//!   next vertex): [`Context::begin`] starts the record, and
//!   [`Context::vertex_command`] adds to it without executing.
//! * **Draws** the record at `glEnd`, and its complete primitives whenever
//!   it reaches [`RECORD_LIMIT`] commands (on one thread, a record that
//!   reaches [`ONE_THREAD_CHECK`] commands is executed instead), through
//!   [`Context::draw_vertex_commands`]: one draw whose vertices are
//!   transformed chunk by chunk while the rasterizer draws the last chunk
//!   (on two threads, the calling thread then transforms while the other
//!   rasterizes). Executed one by one, the block drew every 1,024 vertices,
//!   each batch alone on the calling thread.
//! * **Executes** the record one by one ([`Context::execute_record`]) as
//!   soon as any other command runs inside the block (`glMaterial`,
//!   `glEdgeFlag`, `glEvalCoord`, `glArrayElement`, `glCallList`, ...;
//!   [`Context::execute`] asks for it), so that the command sees the state
//!   the block has made; the rest of the block is then executed as it
//!   comes.
//! * **Reads** the current values, which the recorded commands set only as
//!   they are drawn: no command that reads them runs inside a block without
//!   executing the record first, and those outside a block come after
//!   `glEnd`.
//!
//! The vertices, primitives and their order, and the current values left
//! behind are those of executing the commands one by one, so the bytes are
//! the same (`tests/display_lists.rs` compares the two). Display lists
//! draw their blocks the same way ([`crate::list`]).

use super::arrays::DRAW_CHUNK;
use super::immediate::VertexCommand;
use super::primitive::VertexSource;
use super::lighting::Lighting;
use super::transform::LitLater;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::GlResult;

/// Commands a block keeps before its complete primitives are drawn: 24
/// MiB of commands, about 500,000 vertices with a colour each. On two
/// threads, 100,000 triangles in one block drew in 124 ms a frame (median
/// of 30; 97 ms fastest) with the whole block recorded, 139 ms (110) at
/// 2¹⁸ commands, 160 ms (120) at 2¹⁶, and 156 ms (115) executed one by
/// one: each draw starts the rasterizing thread again and draws its first
/// batch alone.
pub const RECORD_LIMIT: usize = 1 << 20;

/// Commands after which a block on one thread is executed one by one
/// instead: there the record gains nothing, and writing and reading a
/// large one cost 9 % (fastest of 30 frames, 100,000 triangles in one
/// block: 114.5 ms executed, 124.7 ms recorded). Smaller blocks stay
/// recorded, so that the cores are counted only for a large one.
const ONE_THREAD_CHECK: usize = 4096;

/// Whether a block of `mode` begun now is recorded (see the module contract).
pub fn records(ctx: &Context, mode: GLenum) -> bool {
    matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS) && !ctx.state.lighting.color_material
}

impl Context {
    /// Draws `commands`, the vertex commands of a block of `mode` (an
    /// independent-primitive mode, with no error among them), as one draw
    /// from chunks of vertices, and leaves the current values as the
    /// commands set them.
    pub fn draw_vertex_commands(&mut self, mode: GLenum, commands: impl IntoIterator<Item = VertexCommand>) {
        let mut commands = commands.into_iter();
        // The current values as the commands leave them, vertex by vertex.
        let mut cur = self.state.current.clone();
        // The commands change no lighting state: prepared once. Lit
        // vertices get their colours eight at a time, before their chunk
        // is drawn.
        let lighting = Lighting::new(&self.state.lighting);
        let mut later = LitLater::default();
        self.draw_from(
            mode,
            VertexSource::Chunks(|derived: &_, store: &mut Vec<_>, order: &mut Vec<u32>| {
                store.clear();
                order.clear();
                for cmd in commands.by_ref() {
                    if let VertexCommand::Vertex(obj) = cmd {
                        later.push_vertex(store, derived, obj, &cur, &lighting);
                        if store.len() >= DRAW_CHUNK {
                            break;
                        }
                    } else {
                        // The caller's promise: no error.
                        let _ = cmd.set_current(&mut cur);
                    }
                }
                later.flush(store, derived, &lighting);
                !store.is_empty()
            }),
        );
        // A draw that needed no vertices (nothing to draw into) leaves the
        // rest unread; its current values are still set.
        for cmd in commands {
            let _ = cmd.set_current(&mut cur);
        }
        self.state.current = cur;
    }

    /// Adds `cmd` to the open block's record, if it has one: `None` when it
    /// has not (the caller executes the command), else the command's
    /// result. A `glMultiTexCoord` of a unit that does not exist records
    /// `GL_INVALID_ENUM` and is not kept, as executed it sets nothing.
    #[inline(always)]
    pub(super) fn record_vertex_command(&mut self, cmd: VertexCommand) -> Option<GlResult> {
        let units = self.state.current.tex_coords.len();
        let record = self.assembly.as_mut()?.record.as_mut()?;
        if cmd.fails(units) {
            return Some(Err(GL_INVALID_ENUM));
        }
        record.push(cmd);
        if record.len() == ONE_THREAD_CHECK && !crate::raster::crew::threads_available() {
            self.execute_record();
        } else if record.len() >= RECORD_LIMIT {
            self.draw_recorded_primitives();
        }
        Some(Ok(()))
    }

    /// Draws the record's complete primitives, keeping the commands after
    /// the last vertex of the last one.
    fn draw_recorded_primitives(&mut self) {
        let Some(mut asm) = self.assembly.take() else { return };
        if let Some(record) = asm.record.as_mut() {
            let vertices = record.iter().filter(|c| matches!(c, VertexCommand::Vertex(_))).count();
            let complete = super::assemble::complete_primitive_vertices(asm.mode, vertices);
            // The position after the `complete`-th vertex (none if 0).
            let mut seen = 0;
            let cut = record
                .iter()
                .position(|c| {
                    seen += usize::from(matches!(c, VertexCommand::Vertex(_)));
                    complete > 0 && seen == complete
                })
                .map_or(0, |k| k + 1);
            if cut > 0 {
                self.draw_vertex_commands(asm.mode, record.drain(..cut));
            }
        }
        self.assembly = Some(asm);
    }

    /// Executes the open block's record one by one, if it has one, and
    /// ends recording for the rest of the block.
    pub fn execute_record(&mut self) {
        let Some(mut record) = self.assembly.as_mut().and_then(|a| a.record.take()) else { return };
        for cmd in record.drain(..) {
            // Recorded without error.
            let _ = self.vertex_command(cmd);
        }
        self.spare_record = record;
    }

    /// `glEnd` of a recorded block: draws what the record holds. `false`
    /// (having done nothing) when the block has no record.
    pub(super) fn end_recorded(&mut self, asm: &mut super::assemble::Assembly) -> bool {
        let Some(mut record) = asm.record.take() else { return false };
        self.draw_vertex_commands(asm.mode, record.drain(..));
        self.spare_record = record;
        true
    }
}
