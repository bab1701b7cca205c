//! The rendering context: GL state, the error flag, the drawable, and the
//! per-thread notion of "current" (as OSMesa's, one context per thread).
//!
//! Takes: calls from [`crate::ffi`]. Hands on: vertices to [`crate::vertex`],
//! validated snapshots to the later stages. The `Context` methods that the
//! entry points call live beside the stage they drive (`vertex/`,
//! `fragment/`, `query/`, ...), as `impl Context` blocks.

use std::cell::RefCell;
use std::sync::{Arc, Mutex};

use crate::ffi::enums::*;
use crate::ffi::types::{GLboolean, GLenum};
use crate::state::per_fragment::PerFragmentState;
use crate::state::transform::MAX_TEXTURE_UNITS;
use crate::state::GlResult;
use crate::framebuffer::Framebuffer;
use crate::state::{Dirty, State};
use crate::vertex::assemble::Assembly;

/// The OpenGL version whose every entry point softgl implements: what
/// `glGetString(GL_VERSION)` reports and `OSMesaCreateContextAttribs` accepts.
pub const IMPLEMENTED_GL_VERSION: (u32, u32) = (1, 5);

/// How the context was asked for (`OSMesaCreateContextExt`/`Attribs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextConfig {
    /// `OSMESA_RGBA`, `OSMESA_BGRA`, ...
    pub format: GLenum,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum_bits: u32,
}

/// What `OSMesaPixelStore` and `OSMesaColorClamp` set; it outlives any one
/// bound buffer.
#[derive(Clone, Copy, Debug)]
pub struct OsmesaSettings {
    /// `OSMESA_ROW_LENGTH` as set: 0 means the buffer's width.
    pub row_length: i32,
    /// `OSMESA_Y_UP`: row 0 of memory is the bottom row.
    pub y_up: bool,
    /// `OSMesaColorClamp`: off by default, as Mesa documents; it governs
    /// float buffers only (fixed-point values are always clamped).
    pub clamp: bool,
}

impl Default for OsmesaSettings {
    fn default() -> Self {
        OsmesaSettings { row_length: 0, y_up: true, clamp: false }
    }
}

pub struct Context {
    pub config: ContextConfig,
    pub osmesa: OsmesaSettings,
    pub state: State,
    pub framebuffer: Framebuffer,
    /// `Some` between `glBegin` and `glEnd`.
    pub assembly: Option<Assembly>,
    /// The emptied record of the last recorded block, kept for the next
    /// (`vertex::deferred`).
    pub spare_record: Vec<crate::vertex::immediate::VertexCommand>,
    /// The first error since the last `glGetError` (GL 1.5 §2.5).
    error: GLenum,
    /// Derived state, valid where `state.dirty` is clear.
    pub derived: crate::vertex::derived::Derived,
    /// Set once by `OSMesaDestroyContext`; every later call is a no-op.
    pub destroyed: bool,
    /// How draws share the framebuffer's rows between two threads.
    pub band_balance: crate::vertex::primitive::BandBalance,
    /// Vectors a draw fills and empties, kept for the next.
    pub draw_scratch: crate::vertex::primitive::DrawScratch,
    /// The draws that wait for the next (`vertex::pending`).
    pub pending: crate::vertex::pending::PendingDraw,
}

impl Context {
    pub fn new(config: ContextConfig) -> Self {
        Context {
            config,
            osmesa: OsmesaSettings::default(),
            state: State::new(0, 0),
            framebuffer: Framebuffer::default(),
            assembly: None,
            spare_record: Vec::new(),
            error: GL_NO_ERROR,
            derived: Default::default(),
            destroyed: false,
            band_balance: Default::default(),
            draw_scratch: Default::default(),
            pending: Default::default(),
        }
    }

    pub fn in_begin_end(&self) -> bool {
        self.assembly.is_some()
    }

    /// Executes one command as the spec orders (§2.5, §2.6.3): one that is
    /// not `allowed_in_begin` records `GL_INVALID_OPERATION` between
    /// `glBegin` and `glEnd` and does nothing; an `Err` is recorded (the
    /// command then has had no effect); a panic is recorded as
    /// `GL_OUT_OF_MEMORY`. Entry points and display lists both run commands
    /// through here.
    pub fn execute<R: Default>(&mut self, allowed_in_begin: bool, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
        if !self.in_begin_end() && !self.pending.is_empty() {
            // Whatever the command reads or changes, the draws before it
            // are done (`vertex::pending`); tested here first, so that a
            // command with none waiting pays no extra panic guard.
            self.execute_block_command(|c| {
                c.finish_pending_draw();
                Ok(())
            });
        }
        self.execute_keeping_pending(allowed_in_begin, f)
    }

    /// A command that changes only state the vertex stage reads (the
    /// matrix stacks, lights, materials, the colour material), as
    /// [`Context::execute`] runs a command, except that the draws waiting
    /// stay pending: their vertices are transformed and lit already, and
    /// nothing else they are drawn with reads that state. Unless a user
    /// clip plane is enabled: a draw clips against the planes taken through
    /// the projection it is drawn under
    /// (`vertex::primitive::user_clip_planes`).
    pub fn execute_vertex_state_command<R: Default>(&mut self, allowed_in_begin: bool, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
        if self.state.transform.clip_plane_enabled.iter().any(|&on| on) {
            return self.execute(allowed_in_begin, f);
        }
        self.execute_keeping_pending(allowed_in_begin, f)
    }

    /// A query of state (`glGetError`, `glGet*v`, `glIsEnabled`), as
    /// [`Context::execute`] runs a command, except that the draws waiting
    /// stay pending: drawing them changes no state a query reads and
    /// records no error.
    pub fn execute_state_query<R: Default>(&mut self, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
        self.execute_keeping_pending(false, f)
    }

    /// `glBegin(mode)` as [`Context::execute`] runs a command, except that
    /// the draws waiting stay pending: the block's draw may join them.
    pub fn execute_begin(&mut self, mode: GLenum) {
        self.execute_keeping_pending(false, |c| c.begin(mode))
    }

    fn execute_keeping_pending<R: Default>(&mut self, allowed_in_begin: bool, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
        if self.in_begin_end() {
            if !allowed_in_begin {
                self.record_error(GL_INVALID_OPERATION);
                return R::default();
            }
            // A command inside a block sees the state the block has made so
            // far (`vertex::deferred`); the record runs under its guard.
            return self.execute_block_command(|c| {
                c.execute_record();
                f(c)
            });
        }
        self.execute_block_command(f)
    }

    /// [`Context::execute`] for a command of a `glBegin`/`glEnd` block
    /// itself (`glEnd`, a vertex command, the list replay that declines
    /// inside a block): allowed there, and leaving a block's record as it
    /// is (`vertex::deferred`).
    #[inline]
    pub fn execute_block_command<R: Default>(&mut self, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(self))) {
            Ok(Ok(r)) => r,
            Ok(Err(e)) => {
                self.record_error(e);
                R::default()
            }
            Err(_) => {
                self.record_error(GL_OUT_OF_MEMORY);
                R::default()
            }
        }
    }

    /// Records `error` unless an earlier one is still unread (§2.5).
    pub fn record_error(&mut self, error: GLenum) {
        if self.error == GL_NO_ERROR {
            self.error = error;
        }
    }

    /// `glGetError`: returns and clears the error flag.
    pub fn take_error(&mut self) -> GLenum {
        std::mem::replace(&mut self.error, GL_NO_ERROR)
    }

    pub fn mark_dirty(&mut self, d: Dirty) {
        self.state.dirty |= d;
    }

    /// Runs a change of per-fragment state and marks the snapshot stale.
    pub fn per_fragment(&mut self, f: impl FnOnce(&mut PerFragmentState) -> GlResult) -> GlResult {
        f(&mut self.state.per_fragment)?;
        self.mark_dirty(Dirty::FRAGMENT);
        Ok(())
    }

    pub fn set_enabled(&mut self, cap: GLenum, value: bool) -> GlResult {
        self.state.set_enabled(cap, value)
    }

    pub fn is_enabled(&mut self, cap: GLenum) -> GlResult<GLboolean> {
        self.state.is_enabled(cap).map(GLboolean::from)
    }

    /// `glActiveTexture` (§2.7): `GL_INVALID_ENUM` past the last unit.
    pub fn active_texture(&mut self, texture: GLenum) -> GlResult {
        let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return Err(GL_INVALID_ENUM);
        }
        self.state.transform.active_texture = unit;
        Ok(())
    }

    /// `glClientActiveTexture` (§2.8).
    pub fn client_active_texture(&mut self, texture: GLenum) -> GlResult {
        let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return Err(GL_INVALID_ENUM);
        }
        self.state.arrays.client_active_texture = unit;
        Ok(())
    }

    /// `glFlush`/`glFinish`, and what the OSMesa calls that hand over a
    /// context's buffer run: the draws waiting for the next are drawn
    /// (`vertex::pending`); every other draw is complete when its command
    /// returns.
    pub fn flush(&mut self) -> GlResult {
        self.finish_pending_draw();
        Ok(())
    }
}

/// A context shared between the OSMesa handle and the thread it is current on.
pub type SharedContext = Arc<Mutex<Context>>;

thread_local! {
    static CURRENT: RefCell<Option<SharedContext>> = const { RefCell::new(None) };
}

/// Runs `f` on this thread's current context; `None` when there is none
/// (or it was destroyed).
pub fn with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    CURRENT.with(|c| {
        let cur = c.borrow();
        let shared = cur.as_ref()?;
        let mut ctx = shared.lock().unwrap_or_else(|e| e.into_inner());
        if ctx.destroyed {
            return None;
        }
        Some(f(&mut ctx))
    })
}

/// Makes `ctx` current on this thread (or none).
pub fn set_current(ctx: Option<SharedContext>) {
    CURRENT.with(|c| *c.borrow_mut() = ctx);
}

/// This thread's current context.
pub fn current() -> Option<SharedContext> {
    CURRENT.with(|c| c.borrow().clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unwinder the library links (see the build script) must carry a
    /// panic to the boundary, which records it and leaves the context usable.
    #[test]
    fn a_panicking_command_is_recorded_as_out_of_memory_and_the_context_lives_on() {
        let mut c = Context::new(ContextConfig { format: GL_RGBA, depth_bits: 0, stencil_bits: 0, accum_bits: 0 });
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let r: u32 = c.execute(false, |_| -> GlResult<u32> { panic!("a bug") });
        std::panic::set_hook(hook);
        assert_eq!(r, 0);
        assert_eq!(c.take_error(), GL_OUT_OF_MEMORY);
        assert_eq!(c.execute(false, |_| Ok(7u32)), 7);
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }
}
