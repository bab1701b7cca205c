//! Display lists (GL 1.5 §5.4): `glNewList`/`glEndList` record commands,
//! `glCallList`/`glCallLists` replay them, `glGenLists`, `glDeleteLists`,
//! `glIsList` and `glListBase` manage the names.
//!
//! Contract:
//!
//! * **Takes** commands from the C boundary ([`crate::ffi::boundary`]'s
//!   `compiled*` helpers) as [`Command`]s: closures over owned values only.
//!   Whatever a command reads from client memory (vertex arrays, pixel
//!   images, name arrays) the boundary has copied at compile time, under
//!   the pixel-store state of that moment, as §5.4 requires.
//! * **Hands on** each command, when its list is called, to
//!   [`Context::execute`] — the same checks an entry point makes: a command
//!   not allowed between `glBegin` and `glEnd` records
//!   `GL_INVALID_OPERATION` there, and errors are generated when the list
//!   executes, not when it is compiled.
//! * **Reads and writes** [`crate::state::lists::ListState`].
//! * The commands §5.4 says are executed immediately (`glGen*`, `glGet*`,
//!   client state, `glReadPixels`, `glPixelStore`, `glFlush`, ...) never
//!   reach this module: their entry points use the boundary's `gl`.
//! * Calls nested deeper than `GL_MAX_LIST_NESTING` are ignored; a list is
//!   held by `Arc` while it runs, so nothing it does can free it under
//!   itself.

use std::sync::Arc;

use crate::context::Context;
use crate::ffi::enums::*;
use crate::state::lists::{Compiling, MAX_LISTS, MAX_LIST_NESTING};
use crate::state::GlResult;
use crate::ffi::types::GLenum;
use crate::vertex::immediate::VertexCommand;

mod block;

/// What a command does, over owned values only.
pub type CommandFn = dyn Fn(&mut Context) -> GlResult + Send + Sync;

/// One command of a display list. `glBegin`, `glEnd` and the vertex
/// commands are held as values (their [`Shape`]), which [`block`] reads and
/// which take no allocation each; every other command as a closure.
#[derive(Clone)]
pub struct Command(Body);

#[derive(Clone)]
enum Body {
    Call {
        /// Whether the spec allows the command between `glBegin` and
        /// `glEnd` (§2.6.3).
        allowed_in_begin: bool,
        /// A command that changes only state the vertex stage reads
        /// ([`Context::execute_vertex_state_command`]).
        vertex_state: bool,
        f: Arc<CommandFn>,
    },
    Begin(GLenum),
    End,
    Vertex(VertexCommand),
}

/// What a command is, as [`block`] needs to know: `glBegin`, `glEnd`, a
/// vertex command with its values, or any other.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Other,
    Begin(GLenum),
    End,
    Vertex(VertexCommand),
}

impl Command {
    pub fn new(allowed_in_begin: bool, f: Arc<CommandFn>) -> Self {
        Command(Body::Call { allowed_in_begin, vertex_state: false, f })
    }

    /// A command that changes only state the vertex stage reads
    /// (`glTranslate`, `glPushMatrix`, `glLight`, `glMaterial`, ...;
    /// [`Context::execute_vertex_state_command`]).
    pub fn vertex_state(allowed_in_begin: bool, f: Arc<CommandFn>) -> Self {
        Command(Body::Call { allowed_in_begin, vertex_state: true, f })
    }

    /// `glBegin(mode)`.
    pub fn begin(mode: GLenum) -> Self {
        Command(Body::Begin(mode))
    }

    /// `glEnd`.
    pub fn end() -> Self {
        Command(Body::End)
    }

    /// A vertex command (`glVertex`, `glColor`, ...).
    pub fn vertex(cmd: VertexCommand) -> Self {
        Command(Body::Vertex(cmd))
    }

    pub fn shape(&self) -> Shape {
        match self.0 {
            Body::Call { .. } => Shape::Other,
            Body::Begin(mode) => Shape::Begin(mode),
            Body::End => Shape::End,
            Body::Vertex(v) => Shape::Vertex(v),
        }
    }

    /// Runs the command as its entry point would have.
    pub fn execute(&self, ctx: &mut Context) {
        match &self.0 {
            Body::Call { vertex_state: true, allowed_in_begin, f } => ctx.execute_vertex_state_command(*allowed_in_begin, |c| f(c)),
            Body::Call { allowed_in_begin, f, .. } => ctx.execute(*allowed_in_begin, |c| f(c)),
            Body::Begin(mode) => ctx.execute_begin(*mode),
            Body::End => ctx.execute_block_command(|c| c.end()),
            Body::Vertex(v) => ctx.execute_block_command(|c| c.vertex_command(*v)),
        }
    }
}

impl Context {
    /// Whether a `glNewList` is open; commands then go to [`Context::compile`].
    pub fn compiling(&self) -> bool {
        self.state.lists.compiling.is_some()
    }

    /// Appends `cmd` to the list under construction; returns whether it
    /// should also execute now (`GL_COMPILE_AND_EXECUTE`).
    pub fn compile(&mut self, cmd: Command) -> bool {
        match &mut self.state.lists.compiling {
            Some(c) => {
                if c.commands.try_reserve(1).is_err() {
                    self.record_error(GL_OUT_OF_MEMORY);
                    return false;
                }
                c.commands.push(cmd);
                c.mode == GL_COMPILE_AND_EXECUTE
            }
            None => true,
        }
    }

    /// `glNewList(list, mode)`.
    pub fn new_list(&mut self, list: u32, mode: u32) -> GlResult {
        if list == 0 {
            return Err(GL_INVALID_VALUE);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return Err(GL_INVALID_ENUM);
        }
        if self.compiling() {
            return Err(GL_INVALID_OPERATION);
        }
        self.state.lists.compiling = Some(Compiling { name: list, mode, commands: Vec::new() });
        Ok(())
    }

    /// `glEndList()`: the list replaces any old one of its name only now
    /// (§5.4), so a list may call the old definition of its own name.
    pub fn end_list(&mut self) -> GlResult {
        let c = self.state.lists.compiling.take().ok_or(GL_INVALID_OPERATION)?;
        let lists = &mut self.state.lists.objects;
        if !lists.contains_key(&c.name) && lists.len() >= MAX_LISTS {
            return Err(GL_OUT_OF_MEMORY);
        }
        lists.insert(c.name, Arc::from(c.commands));
        Ok(())
    }

    /// `glCallList(list)`: executes the list's commands in order; an
    /// undefined name does nothing.
    pub fn call_list(&mut self, list: u32) -> GlResult {
        let lists = &self.state.lists;
        if lists.depth >= MAX_LIST_NESTING {
            return Ok(());
        }
        let Some(commands) = lists.objects.get(&list).cloned() else { return Ok(()) };
        self.state.lists.depth += 1;
        let mut i = 0;
        while let Some(cmd) = commands.get(i) {
            // A glBegin/glEnd block of vertex commands draws at once (under
            // the panic guard each command has, so that the depth count
            // below is kept).
            i = match self.execute_block_command(|c| Ok(c.replay_block(&commands, i))) {
                Some(end) => end + 1,
                None => {
                    cmd.execute(self);
                    i + 1
                }
            };
        }
        self.state.lists.depth -= 1;
        Ok(())
    }

    /// `glCallLists`: each offset plus `GL_LIST_BASE` (as it is when the
    /// call executes) names a list to call.
    pub fn call_lists(&mut self, offsets: &[u32]) -> GlResult {
        for &o in offsets {
            self.call_list(self.state.lists.base.wrapping_add(o))?;
        }
        Ok(())
    }

    /// `glGenLists(range)`: `range` consecutive names of new empty lists;
    /// 0 for a range of 0 or when no such run is free.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        if range < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if range == 0 {
            return Ok(0);
        }
        let lists = &mut self.state.lists;
        if range as usize > MAX_LISTS - lists.objects.len().min(MAX_LISTS) {
            return Err(GL_OUT_OF_MEMORY);
        }
        let first = lists.free_run(range as u32).ok_or(GL_OUT_OF_MEMORY)?;
        let empty: Arc<[Command]> = Arc::from(Vec::new());
        for name in first..=first + (range as u32 - 1) {
            lists.objects.insert(name, empty.clone());
        }
        Ok(first)
    }

    /// `glDeleteLists(list, range)`: unused names in the range are ignored.
    pub fn delete_lists(&mut self, list: u32, range: i32) -> GlResult {
        if range < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let end = u64::from(list) + range as u64;
        let doomed: Vec<u32> = self.state.lists.objects.range(list..).map(|(&k, _)| k).take_while(|&k| u64::from(k) < end).collect();
        for k in doomed {
            self.state.lists.objects.remove(&k);
        }
        Ok(())
    }

    /// `glIsList(list)`.
    pub fn is_list(&self, list: u32) -> bool {
        self.state.lists.objects.contains_key(&list)
    }
}

/// The list offsets of a `glCallLists` array (§5.4, table 5.7): `n`
/// elements of `ty` read from `bytes`, or `None` if `ty` is not one of the
/// table's types or the array is too short.
pub fn call_lists_offsets(n: usize, ty: u32, bytes: &[u8]) -> Option<Vec<u32>> {
    let size = call_lists_type_size(ty)?;
    let bytes = bytes.get(..n.checked_mul(size)?)?;
    Some(
        bytes
            .chunks_exact(size)
            .map(|b| match ty {
                GL_BYTE => b[0] as i8 as u32,
                GL_UNSIGNED_BYTE => u32::from(b[0]),
                GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as u32,
                GL_UNSIGNED_SHORT => u32::from(u16::from_ne_bytes([b[0], b[1]])),
                GL_INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
                GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                // Table 5.7: the float's value as an integer name.
                GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as u32,
                // GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian byte runs.
                _ => b.iter().fold(0u32, |acc, &x| (acc << 8) | u32::from(x)),
            })
            .collect(),
    )
}

/// Bytes per element of a `glCallLists` type; `None` for any other enum.
pub fn call_lists_type_size(ty: u32) -> Option<usize> {
    Some(match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn call_lists_offsets_read_every_type_of_table_5_7() {
        assert_eq!(call_lists_offsets(2, GL_BYTE, &[0xff, 3]), Some(vec![u32::MAX, 3]));
        assert_eq!(call_lists_offsets(1, GL_UNSIGNED_SHORT, &7u16.to_ne_bytes()), Some(vec![7]));
        assert_eq!(call_lists_offsets(1, GL_FLOAT, &5.75f32.to_ne_bytes()), Some(vec![5]));
        assert_eq!(call_lists_offsets(1, GL_2_BYTES, &[1, 2]), Some(vec![0x102]));
        assert_eq!(call_lists_offsets(1, GL_3_BYTES, &[1, 2, 3]), Some(vec![0x10203]));
        assert_eq!(call_lists_offsets(1, GL_4_BYTES, &[1, 2, 3, 4]), Some(vec![0x1020304]));
        assert_eq!(call_lists_offsets(2, GL_INT, &[0; 4]), None);
        assert_eq!(call_lists_offsets(1, GL_DOUBLE, &[0; 8]), None);
    }
}
