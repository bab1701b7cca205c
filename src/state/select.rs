//! Render-mode state (GL 1.5 §5.2–5.3, table 6.35): the render mode, the
//! selection buffer, name stack and pending hit, and the feedback buffer.
//!
//! Reads and writes nothing but itself; [`crate::select`] and
//! [`crate::feedback`] implement the commands. The buffers are caller
//! memory, held as [`ExternalArray`]s that only `ffi/` creates.

use crate::ffi::boundary::ExternalArray;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// `GL_MAX_NAME_STACK_DEPTH`.
pub const MAX_NAME_STACK_DEPTH: usize = crate::query::get::limits::MAX_NAME_STACK_DEPTH as usize;

/// Words or values written to a caller's array, and whether some did not fit.
#[derive(Clone, Debug, Default)]
pub struct Output<T> {
    /// `None` before the buffer is named, or when it was named NULL.
    pub buffer: Option<ExternalArray<T>>,
    /// The size given (`GL_SELECTION_BUFFER_SIZE`, `GL_FEEDBACK_BUFFER_SIZE`).
    pub size: i32,
    /// Whether the buffer has ever been named (`glRenderMode` needs it).
    pub specified: bool,
    /// Values written since the mode was entered.
    pub written: usize,
    /// Some value did not fit (`glRenderMode` then returns −1).
    pub overflow: bool,
}

impl<T: Copy> Output<T> {
    /// Appends `v`, or sets the overflow flag when the buffer is full.
    pub fn push(&mut self, v: T) {
        let cap = self.buffer.as_ref().map_or(0, ExternalArray::len);
        match &mut self.buffer {
            Some(b) if self.written < cap => {
                b.set(self.written, v);
                self.written += 1;
            }
            _ => self.overflow = true,
        }
    }

    /// Starts over at the beginning of the buffer.
    pub fn reset(&mut self) {
        self.written = 0;
        self.overflow = false;
    }

    /// The buffer's address, for `glGetPointerv`.
    pub fn pointer(&self) -> usize {
        self.buffer.as_ref().map_or(0, |b| b.as_ptr() as usize)
    }
}

#[derive(Clone, Debug, Default)]
pub struct SelectState {
    pub output: Output<u32>,
    /// Hit records written since `GL_SELECT` was entered.
    pub hits: u32,
    /// The name stack, bottom first.
    pub names: Vec<u32>,
    /// The window-z range of the hits since the last name-stack change:
    /// the hit flag is `Some`.
    pub hit: Option<(f64, f64)>,
}

#[derive(Clone, Debug)]
pub struct FeedbackState {
    pub output: Output<f32>,
    /// `GL_2D` … `GL_4D_COLOR_TEXTURE`.
    pub ty: GLenum,
}

impl Default for FeedbackState {
    fn default() -> Self {
        FeedbackState { output: Output::default(), ty: GL_2D }
    }
}

#[derive(Clone, Debug)]
pub struct RenderModeState {
    /// `GL_RENDER`, `GL_SELECT` or `GL_FEEDBACK`.
    pub mode: GLenum,
    pub select: SelectState,
    pub feedback: FeedbackState,
}

impl Default for RenderModeState {
    fn default() -> Self {
        RenderModeState { mode: GL_RENDER, select: SelectState::default(), feedback: FeedbackState::default() }
    }
}
