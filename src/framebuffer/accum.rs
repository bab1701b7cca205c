//! The accumulation buffer (GL 1.5 §4.2.4): `glAccum` and the
//! accumulation part of `glClear`.
//!
//! Contract:
//!
//! * **Holds** four `f64` components per pixel, owned by the context,
//!   allocated when the context was asked for accumulation bits
//!   (`OSMesaCreateContextExt`'s `accumBits`, `OSMESA_ACCUM_BITS`).
//!   Values are kept in [−1, 1], the range §4.2.4 gives them; a result
//!   outside it is clamped (the spec leaves it undefined). `f64` rather
//!   than a 16-bit fixed point or `f32`, so that `RETURN` gives the spec's
//!   real-number result even where it lies on a rounding tie (0.45 × 2 is
//!   229.5 steps; in `f32` it is 229.49998); the 16 bits that
//!   `GL_ACCUM_*_BITS` report are a lower bound on the precision.
//! * **Takes** the operation, its value and the pixel rectangle the
//!   operations apply to (the scissor box when the scissor test is on, as
//!   for `glClear`).
//! * **Reads** the colour buffer (the read buffer) for `ACCUM` and `LOAD`;
//!   **writes** it for `RETURN`, under the colour mask, and with no other
//!   per-fragment operation than the scissor test (§4.2.4; dithering is
//!   a no-op here).
//! * Arithmetic is `f64` throughout.

use super::clear::PixelRect;
use super::Framebuffer;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::GlResult;

/// Bits per component that queries report for an accumulation buffer.
pub const ACCUM_BITS: i64 = 16;

#[derive(Debug, Clone)]
pub struct AccumBuffer {
    pub width: i32,
    pub height: i32,
    data: Vec<[f64; 4]>,
}

impl AccumBuffer {
    /// A cleared buffer of `width × height`, or `None` when that much
    /// memory cannot be had (the context then has no accumulation buffer).
    pub fn new(width: i32, height: i32) -> Option<Self> {
        let n = (width.max(0) as usize).checked_mul(height.max(0) as usize)?;
        let mut data = Vec::new();
        data.try_reserve_exact(n).ok()?;
        data.resize(n, [0.0; 4]);
        Some(AccumBuffer { width, height, data })
    }

    fn at(&mut self, x: i32, y: i32) -> &mut [f64; 4] {
        &mut self.data[y as usize * self.width as usize + x as usize]
    }

    /// Fills `rect` with `value` (`glClear(GL_ACCUM_BUFFER_BIT)`).
    pub fn clear(&mut self, rect: PixelRect, value: [f32; 4]) {
        for y in rect.y0..rect.y1 {
            for x in rect.x0..rect.x1 {
                *self.at(x, y) = value.map(f64::from);
            }
        }
    }
}

fn store(v: f64) -> f64 {
    v.clamp(-1.0, 1.0)
}

impl Framebuffer {
    /// One `glAccum` operation over `rect` (already within the buffer),
    /// writing colour through `mask` for `RETURN`.
    fn accum(&mut self, op: GLenum, value: f64, rect: PixelRect, mask: [bool; 4]) {
        let (Some(acc), Some(color)) = (self.accum.as_mut(), self.color.as_mut()) else { return };
        for y in rect.y0..rect.y1 {
            for x in rect.x0..rect.x1 {
                let a = acc.at(x, y);
                match op {
                    GL_ACCUM | GL_LOAD => {
                        let c = color.read(x, y);
                        for ch in 0..4 {
                            let add = if op == GL_ACCUM { a[ch] } else { 0.0 };
                            a[ch] = store(add + c[ch] * value);
                        }
                    }
                    GL_ADD => *a = a.map(|v| store(v + value)),
                    GL_MULT => *a = a.map(|v| store(v * value)),
                    _ => {
                        // GL_RETURN: value × accumulation, clamped to [0, 1].
                        let rgba = a.map(|v| (v * value).clamp(0.0, 1.0));
                        color.write(x, y, rgba, mask);
                    }
                }
            }
        }
    }
}

impl Context {
    /// `glAccum(op, value)` (§4.2.4): `GL_INVALID_ENUM` for another `op`,
    /// `GL_INVALID_OPERATION` without an accumulation buffer.
    pub fn accum(&mut self, op: GLenum, value: f32) -> GlResult {
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return Err(GL_INVALID_ENUM);
        }
        if self.framebuffer.accum.is_none() {
            return Err(GL_INVALID_OPERATION);
        }
        self.validate();
        let fb = &self.framebuffer;
        let rect = self.derived.draw_rect.intersect(&PixelRect { x0: 0, y0: 0, x1: fb.width, y1: fb.height });
        let pf = &self.state.per_fragment;
        if rect.is_empty() || (op == GL_RETURN && pf.draw_buffer == GL_NONE) {
            return Ok(());
        }
        let value = if value.is_nan() { 0.0 } else { value as f64 };
        let mask = pf.color_mask;
        self.framebuffer.accum(op, value, rect, mask);
        Ok(())
    }
}
