//! Replay of a display list's `glBegin`/`glEnd` block as one draw (GL 1.5
//! §5.4 with §2.6–2.7).
//!
//! Contract:
//!
//! * **Takes** a list's commands and the position of a `glBegin` in them.
//! * **Draws** the block at once when it can: its mode is POINTS, LINES,
//!   TRIANGLES or QUADS (independent primitives), every command up to the
//!   matching `glEnd` in the same list is a vertex command recorded with
//!   its values ([`VertexCommand`]; a `glMultiTexCoord` of an existing
//!   unit), no `glBegin` is open, and `GL_COLOR_MATERIAL` is off (so no
//!   `glColor` of the block changes the material that lights the next
//!   vertex). The commands go to [`Context::draw_vertex_commands`], as a
//!   recorded block of immediate mode does ([`crate::vertex::deferred`]):
//!   vertices transformed chunk by chunk while the rasterizer draws the
//!   last chunk. The vertices, primitives and their order,
//!   and the current values left behind are those of executing the
//!   commands one by one, so the bytes are the same (`tests/display_lists.rs`
//!   compares the two).
//! * **Hands back** the position of the block's `glEnd`, or `None` (having
//!   done nothing) for the caller to execute the commands one by one.

use super::{Command, Shape};
use crate::context::Context;

impl Context {
    /// Draws the block that starts at `commands[begin]` (see the module
    /// contract); the position of its `glEnd`, or `None` if it is not one
    /// this replays.
    pub(super) fn replay_block(&mut self, commands: &[Command], begin: usize) -> Option<usize> {
        let Shape::Begin(mode) = commands.get(begin)?.shape() else { return None };
        if !crate::vertex::deferred::records(self, mode) || self.in_begin_end() {
            return None;
        }
        let units = self.state.current.tex_coords.len();
        let mut end = None;
        for (k, c) in commands.iter().enumerate().skip(begin + 1) {
            match c.shape() {
                Shape::End => {
                    end = Some(k);
                    break;
                }
                // One that records an error stays on the one-by-one path.
                Shape::Vertex(cmd) if cmd.fails(units) => return None,
                Shape::Vertex(_) => {}
                Shape::Begin(_) | Shape::Other => return None,
            }
        }
        let end = end?;
        let body = commands[begin + 1..end].iter().filter_map(|c| match c.shape() {
            Shape::Vertex(cmd) => Some(cmd),
            _ => None,
        });
        self.draw_vertex_commands(mode, body);
        Some(end)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;
    use crate::ffi::enums::*;
    use crate::ffi::types::GLenum;
    use crate::vertex::arrays::DRAW_CHUNK;
    use crate::vertex::immediate::VertexCommand;
    use std::sync::Arc;

    fn context() -> Context {
        Context::new(ContextConfig { format: GL_RGBA, depth_bits: 0, stencil_bits: 0, accum_bits: 0 })
    }

    /// A command as the boundary records it.
    fn command(shape: Shape) -> Command {
        match shape {
            Shape::Begin(mode) => Command::begin(mode),
            Shape::End => Command::end(),
            Shape::Vertex(v) => Command::vertex(v),
            Shape::Other => Command::new(true, Arc::new(|c: &mut Context| c.normal([0.0, 0.0, -1.0]))),
        }
    }

    /// A block of `mode` with `n` vertices and every current-attribute
    /// command between them, `extra` spliced in after the first vertex.
    fn block(mode: GLenum, n: usize, extra: &[Shape]) -> Vec<Command> {
        use VertexCommand::*;
        let mut shapes = vec![Shape::Begin(mode)];
        for i in 0..n {
            let f = i as f32;
            shapes.extend([
                Shape::Vertex(Color([f / n as f32, 0.5, 1.0 - f / n as f32, 0.75])),
                Shape::Vertex(SecondaryColor([0.25, f / n as f32, 0.5])),
                Shape::Vertex(Normal([0.0, (f * 0.1).sin(), (f * 0.1).cos()])),
                Shape::Vertex(TexCoord([f * 0.01, 0.5, 0.0, 1.0])),
                Shape::Vertex(MultiTexCoord(GL_TEXTURE1, [0.5, f * 0.02, 0.0, 1.0])),
                Shape::Vertex(FogCoord(f)),
                Shape::Vertex(Vertex([(f * 0.37).sin(), (f * 0.53).cos(), 0.0, 1.0])),
            ]);
            if i == 0 {
                shapes.extend_from_slice(extra);
            }
        }
        shapes.push(Shape::End);
        shapes.into_iter().map(command).collect()
    }

    /// Replays `commands` at once on one context and one by one on
    /// another: whether the block was replayed, and both contexts.
    fn replay(commands: &[Command], setup: impl Fn(&mut Context)) -> (Option<usize>, Context, Context) {
        let (mut at_once, mut one_by_one) = (context(), context());
        setup(&mut at_once);
        setup(&mut one_by_one);
        let end = at_once.replay_block(commands, 0);
        for c in commands {
            c.execute(&mut one_by_one);
        }
        (end, at_once, one_by_one)
    }

    #[test]
    fn blocks_of_independent_primitives_replay_at_once_and_leave_the_current_values_of_one_by_one_execution() {
        for mode in [GL_POINTS, GL_LINES, GL_TRIANGLES, GL_QUADS] {
            // More vertices than a chunk, and a last primitive cut short.
            let commands = block(mode, DRAW_CHUNK + 7, &[]);
            let (end, mut at_once, mut one_by_one) = replay(&commands, |_| {});
            assert_eq!(end, Some(commands.len() - 1), "mode {mode:#x}");
            assert_eq!(format!("{:?}", at_once.state.current), format!("{:?}", one_by_one.state.current), "mode {mode:#x}");
            assert!(!at_once.in_begin_end());
            assert_eq!((at_once.take_error(), one_by_one.take_error()), (GL_NO_ERROR, GL_NO_ERROR));
        }
    }

    #[test]
    fn other_blocks_are_left_to_one_by_one_execution() {
        let no_setup = |_: &mut Context| {};
        // A strip's primitives share vertices across chunks.
        assert_eq!(replay(&block(GL_TRIANGLE_STRIP, 5, &[]), no_setup).0, None);
        // Another command inside (here glNormal recorded as an opaque one).
        assert_eq!(replay(&block(GL_TRIANGLES, 5, &[Shape::Other]), no_setup).0, None);
        // A unit that does not exist records GL_INVALID_ENUM where it stands.
        let bad_unit = [Shape::Vertex(VertexCommand::MultiTexCoord(GL_TEXTURE0 + 64, [0.0; 4]))];
        let (end, _, mut one_by_one) = replay(&block(GL_TRIANGLES, 5, &bad_unit), no_setup);
        assert_eq!((end, one_by_one.take_error()), (None, GL_INVALID_ENUM));
        // A nested glBegin, or no glEnd in the list.
        assert_eq!(replay(&block(GL_TRIANGLES, 3, &[Shape::Begin(GL_POINTS)]), no_setup).0, None);
        assert_eq!(replay(&block(GL_TRIANGLES, 3, &[])[..10], no_setup).0, None);
        // glColor sets the material under GL_COLOR_MATERIAL.
        let (end, _, _) = replay(&block(GL_TRIANGLES, 3, &[]), |c| c.state.lighting.color_material = true);
        assert_eq!(end, None);
        // A glBegin already open.
        let (end, _, _) = replay(&block(GL_TRIANGLES, 3, &[]), |c| {
            let _ = c.begin(GL_POINTS);
        });
        assert_eq!(end, None);
    }
}
