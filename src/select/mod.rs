//! Selection (GL 1.5 §5.2) and the render mode that chooses between
//! rendering, selection and feedback (`glRenderMode`).
//!
//! Contract:
//!
//! * **Takes** the selection buffer from the C boundary (an
//!   [`ExternalArray`]), name-stack commands, and, from the vertex stage
//!   ([`crate::vertex::primitive`]) and `glRasterPos`, the window z values
//!   of every primitive that survives clipping and culling in `GL_SELECT`
//!   mode ([`Context::select_hit`]).
//! * **Hands on** hit records to the caller's buffer: the number of names,
//!   the minimum and maximum window z of the hits since the last
//!   name-stack change (each times 2³² − 1, rounded), then the names,
//!   bottom first. A record that does not fit is written as far as it fits
//!   and sets the overflow flag; `glRenderMode` then returns −1.
//! * **Reads and writes** [`crate::state::select::RenderModeState`].
//! * Polygons hit by their clipped area whatever the polygon mode; culled
//!   polygons do not hit; no depth offset is applied. `glInitNames`,
//!   `glLoadName`, `glPushName` and `glPopName` are ignored outside
//!   `GL_SELECT` (the name stack is emptied when that mode is left).

use crate::context::Context;
use crate::ffi::boundary::ExternalArray;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::select::MAX_NAME_STACK_DEPTH;
use crate::state::GlResult;

/// A window z in [0, 1] as a hit record holds it.
fn depth_word(z: f64) -> u32 {
    (z.clamp(0.0, 1.0) * u32::MAX as f64).round() as u32
}

impl Context {
    fn selecting(&self) -> bool {
        self.state.select.mode == GL_SELECT
    }

    /// `glSelectBuffer(n, buffer)`: `buffer` is `None` for NULL (nothing is
    /// then written and every hit overflows).
    pub fn select_buffer(&mut self, n: i32, buffer: Option<ExternalArray<u32>>) -> GlResult {
        if n < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if self.selecting() {
            return Err(GL_INVALID_OPERATION);
        }
        let out = &mut self.state.select.select.output;
        (out.buffer, out.size, out.specified) = (buffer, n, true);
        out.reset();
        Ok(())
    }

    /// `glRenderMode(mode)`: leaves the current mode, returning the hit
    /// records (`GL_SELECT`) or values (`GL_FEEDBACK`) written since it was
    /// entered, −1 if the buffer overflowed, 0 for `GL_RENDER`.
    pub fn render_mode(&mut self, mode: GLenum) -> GlResult<i32> {
        let s = &self.state.select;
        match mode {
            GL_RENDER => {}
            GL_SELECT if !s.select.output.specified => return Err(GL_INVALID_OPERATION),
            GL_FEEDBACK if !s.feedback.output.specified => return Err(GL_INVALID_OPERATION),
            GL_SELECT | GL_FEEDBACK => {}
            _ => return Err(GL_INVALID_ENUM),
        }
        let result = match s.mode {
            GL_SELECT => {
                self.write_hit_record();
                let sel = &mut self.state.select.select;
                let r = if sel.output.overflow { -1 } else { sel.hits.min(i32::MAX as u32) as i32 };
                sel.output.reset();
                sel.hits = 0;
                sel.names.clear();
                sel.hit = None;
                r
            }
            GL_FEEDBACK => {
                let out = &mut self.state.select.feedback.output;
                let r = if out.overflow { -1 } else { out.written.min(i32::MAX as usize) as i32 };
                out.reset();
                r
            }
            _ => 0,
        };
        self.state.select.mode = mode;
        Ok(result)
    }

    /// A primitive (or raster position) with these window z values hit
    /// (§5.2): the pending record's depth range grows to include them.
    pub fn select_hit(&mut self, zs: impl IntoIterator<Item = f64>) {
        let sel = &mut self.state.select.select;
        for z in zs {
            let (lo, hi) = sel.hit.unwrap_or((f64::INFINITY, f64::NEG_INFINITY));
            sel.hit = Some((lo.min(z), hi.max(z)));
        }
    }

    /// Writes the pending hit record, if any.
    fn write_hit_record(&mut self) {
        let sel = &mut self.state.select.select;
        let Some((lo, hi)) = sel.hit.take() else { return };
        sel.output.push(sel.names.len() as u32);
        sel.output.push(depth_word(lo));
        sel.output.push(depth_word(hi));
        for &n in &sel.names {
            sel.output.push(n);
        }
        sel.hits = sel.hits.saturating_add(1);
    }

    /// `glInitNames()`.
    pub fn init_names(&mut self) -> GlResult {
        if self.selecting() {
            self.write_hit_record();
            self.state.select.select.names.clear();
        }
        Ok(())
    }

    /// `glPushName(name)`: `GL_STACK_OVERFLOW` at `GL_MAX_NAME_STACK_DEPTH`.
    pub fn push_name(&mut self, name: u32) -> GlResult {
        if !self.selecting() {
            return Ok(());
        }
        self.write_hit_record();
        let names = &mut self.state.select.select.names;
        if names.len() >= MAX_NAME_STACK_DEPTH {
            return Err(GL_STACK_OVERFLOW);
        }
        names.push(name);
        Ok(())
    }

    /// `glPopName()`: `GL_STACK_UNDERFLOW` when the stack is empty.
    pub fn pop_name(&mut self) -> GlResult {
        if !self.selecting() {
            return Ok(());
        }
        self.write_hit_record();
        self.state.select.select.names.pop().map(|_| ()).ok_or(GL_STACK_UNDERFLOW)
    }

    /// `glLoadName(name)`: replaces the top name; `GL_INVALID_OPERATION`
    /// when the stack is empty.
    pub fn load_name(&mut self, name: u32) -> GlResult {
        if !self.selecting() {
            return Ok(());
        }
        if self.state.select.select.names.is_empty() {
            return Err(GL_INVALID_OPERATION);
        }
        self.write_hit_record();
        if let Some(top) = self.state.select.select.names.last_mut() {
            *top = name;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_words_span_the_unsigned_range() {
        assert_eq!(depth_word(0.0), 0);
        assert_eq!(depth_word(1.0), u32::MAX);
        assert_eq!(depth_word(0.5), 2_147_483_648);
        assert_eq!(depth_word(f64::NAN), 0);
    }
}
