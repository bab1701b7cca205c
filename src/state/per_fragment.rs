//! Per-fragment operation state and framebuffer control (GL 1.5 chapter 4,
//! tables 6.19–6.22): scissor, alpha test, stencil, depth, blending,
//! dithering, logic op, write masks and clear values.

use super::GlResult;
use crate::ffi::enums::*;
use crate::ffi::ext_enums::*;
use crate::ffi::types::GLenum;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

/// One face's stencil state (GL 1.5 has one; the struct keeps it together).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StencilState {
    pub func: GLenum,
    pub reference: i32,
    pub value_mask: u32,
    pub fail: GLenum,
    pub depth_fail: GLenum,
    pub depth_pass: GLenum,
    pub write_mask: u32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    pub src_rgb: GLenum,
    pub dst_rgb: GLenum,
    pub src_alpha: GLenum,
    pub dst_alpha: GLenum,
    pub equation_rgb: GLenum,
    pub equation_alpha: GLenum,
    /// `glBlendColor`, clamped to [0, 1] (GL 1.5 §4.1.8).
    pub color: [f32; 4],
}

#[derive(Clone, Debug)]
pub struct PerFragmentState {
    pub scissor_test: bool,
    pub scissor: Rect,
    pub alpha_test: bool,
    pub alpha_func: GLenum,
    /// Clamped to [0, 1] when set (§4.1.4).
    pub alpha_ref: f32,
    pub stencil_test: bool,
    pub stencil: StencilState,
    pub depth_test: bool,
    pub depth_func: GLenum,
    pub depth_mask: bool,
    pub blend: bool,
    pub blend_state: BlendState,
    pub dither: bool,
    pub color_logic_op: bool,
    pub logic_op: GLenum,
    pub color_mask: [bool; 4],
    /// `GL_INDEX_WRITEMASK` and `GL_INDEX_CLEAR_VALUE`: colour-index
    /// state, kept for queries and attribute stacks; an RGBA context has
    /// no index buffer for them to act on.
    pub index_mask: u32,
    pub clear_index: f32,
    pub clear_color: [f32; 4],
    pub clear_depth: f64,
    pub clear_stencil: i32,
    /// `GL_ACCUM_CLEAR_VALUE`, clamped to [−1, 1] (§4.2.3).
    pub clear_accum: [f32; 4],
    pub draw_buffer: GLenum,
    pub read_buffer: GLenum,
}

impl PerFragmentState {
    pub fn new(width: i32, height: i32) -> Self {
        PerFragmentState {
            scissor_test: false,
            scissor: Rect { x: 0, y: 0, width, height },
            alpha_test: false,
            alpha_func: GL_ALWAYS,
            alpha_ref: 0.0,
            stencil_test: false,
            stencil: StencilState {
                func: GL_ALWAYS,
                reference: 0,
                value_mask: !0,
                fail: GL_KEEP,
                depth_fail: GL_KEEP,
                depth_pass: GL_KEEP,
                write_mask: !0,
            },
            depth_test: false,
            depth_func: GL_LESS,
            depth_mask: true,
            blend: false,
            blend_state: BlendState {
                src_rgb: GL_ONE,
                dst_rgb: GL_ZERO,
                src_alpha: GL_ONE,
                dst_alpha: GL_ZERO,
                equation_rgb: GL_FUNC_ADD,
                equation_alpha: GL_FUNC_ADD,
                color: [0.0; 4],
            },
            dither: true,
            color_logic_op: false,
            logic_op: GL_COPY,
            color_mask: [true; 4],
            index_mask: u32::MAX,
            clear_index: 0.0,
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            clear_stencil: 0,
            clear_accum: [0.0; 4],
            draw_buffer: GL_FRONT,
            read_buffer: GL_FRONT,
        }
    }

    pub fn set_scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        if width < 0 || height < 0 {
            return Err(GL_INVALID_VALUE);
        }
        self.scissor = Rect { x, y, width, height };
        Ok(())
    }

    pub fn set_alpha_func(&mut self, func: GLenum, reference: f32) -> GlResult {
        check_compare_func(func)?;
        self.alpha_func = func;
        self.alpha_ref = clamp01(reference);
        Ok(())
    }

    pub fn set_stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) -> GlResult {
        check_compare_func(func)?;
        self.stencil.func = func;
        self.stencil.reference = reference;
        self.stencil.value_mask = mask;
        Ok(())
    }

    pub fn set_stencil_op(&mut self, fail: GLenum, depth_fail: GLenum, depth_pass: GLenum) -> GlResult {
        for op in [fail, depth_fail, depth_pass] {
            if !matches!(
                op,
                GL_KEEP | GL_ZERO | GL_REPLACE | GL_INCR | GL_DECR | GL_INVERT | GL_INCR_WRAP | GL_DECR_WRAP
            ) {
                return Err(GL_INVALID_ENUM);
            }
        }
        self.stencil.fail = fail;
        self.stencil.depth_fail = depth_fail;
        self.stencil.depth_pass = depth_pass;
        Ok(())
    }

    pub fn set_depth_func(&mut self, func: GLenum) -> GlResult {
        check_compare_func(func)?;
        self.depth_func = func;
        Ok(())
    }

    /// `glBlendFuncSeparate` (GL 1.4 §4.1.8); `glBlendFunc` sets both pairs.
    pub fn set_blend_func(&mut self, src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) -> GlResult {
        // SRC_ALPHA_SATURATE is a source factor only (table 4.2).
        for (f, is_dst) in [(src_rgb, false), (dst_rgb, true), (src_alpha, false), (dst_alpha, true)] {
            if !is_blend_factor(f) || (is_dst && f == GL_SRC_ALPHA_SATURATE) {
                return Err(GL_INVALID_ENUM);
            }
        }
        let b = &mut self.blend_state;
        b.src_rgb = src_rgb;
        b.dst_rgb = dst_rgb;
        b.src_alpha = src_alpha;
        b.dst_alpha = dst_alpha;
        Ok(())
    }

    /// `glBlendEquation` (GL 1.4; `GL_FUNC_ADD_EXT` etc. share the values).
    pub fn set_blend_equation(&mut self, rgb: GLenum, alpha: GLenum) -> GlResult {
        for e in [rgb, alpha] {
            if !matches!(e, GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX) {
                return Err(GL_INVALID_ENUM);
            }
        }
        self.blend_state.equation_rgb = rgb;
        self.blend_state.equation_alpha = alpha;
        Ok(())
    }

    pub fn set_blend_color(&mut self, c: [f32; 4]) {
        self.blend_state.color = c.map(clamp01);
    }

    pub fn set_logic_op(&mut self, op: GLenum) -> GlResult {
        if !(GL_CLEAR..=GL_SET).contains(&op) {
            return Err(GL_INVALID_ENUM);
        }
        self.logic_op = op;
        Ok(())
    }

    /// `glDrawBuffer` (§4.2.1) for a single-buffered, monoscopic drawable:
    /// buffers that do not exist are `GL_INVALID_OPERATION`.
    pub fn set_draw_buffer(&mut self, mode: GLenum) -> GlResult {
        match mode {
            GL_NONE | GL_FRONT | GL_LEFT | GL_FRONT_LEFT | GL_FRONT_AND_BACK => {
                self.draw_buffer = mode;
                Ok(())
            }
            GL_BACK | GL_BACK_LEFT | GL_BACK_RIGHT | GL_RIGHT | GL_FRONT_RIGHT => Err(GL_INVALID_OPERATION),
            m if (GL_AUX0..GL_AUX0 + 4).contains(&m) => Err(GL_INVALID_OPERATION),
            _ => Err(GL_INVALID_ENUM),
        }
    }

    /// `glReadBuffer` (§4.3.2): as `glDrawBuffer`, but `GL_NONE` and the
    /// multi-buffer names are not accepted.
    pub fn set_read_buffer(&mut self, mode: GLenum) -> GlResult {
        match mode {
            GL_FRONT | GL_LEFT | GL_FRONT_LEFT => {
                self.read_buffer = mode;
                Ok(())
            }
            GL_BACK | GL_BACK_LEFT | GL_BACK_RIGHT | GL_RIGHT | GL_FRONT_RIGHT => Err(GL_INVALID_OPERATION),
            m if (GL_AUX0..GL_AUX0 + 4).contains(&m) => Err(GL_INVALID_OPERATION),
            _ => Err(GL_INVALID_ENUM),
        }
    }

    pub fn set_clear_color(&mut self, c: [f32; 4]) {
        self.clear_color = c.map(clamp01);
    }

    /// `glClearAccum`: each component clamped to [−1, 1]; NaN counts as 0.
    pub fn set_clear_accum(&mut self, c: [f32; 4]) {
        self.clear_accum = c.map(|v| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) });
    }

    pub fn set_clear_depth(&mut self, d: f64) {
        self.clear_depth = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
    }
}

/// Clamps to [0, 1]; NaN becomes 0, so that no NaN reaches integer conversion.
pub fn clamp01(v: f32) -> f32 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

fn check_compare_func(func: GLenum) -> GlResult {
    if (GL_NEVER..=GL_ALWAYS).contains(&func) {
        Ok(())
    } else {
        Err(GL_INVALID_ENUM)
    }
}

/// The blend factors of GL 1.4 table 4.2 (and `NV_blend_square`'s use of
/// `SRC_COLOR`/`DST_COLOR` on the side they were once not allowed on).
pub fn is_blend_factor(f: GLenum) -> bool {
    matches!(
        f,
        GL_ZERO
            | GL_ONE
            | GL_SRC_COLOR
            | GL_ONE_MINUS_SRC_COLOR
            | GL_DST_COLOR
            | GL_ONE_MINUS_DST_COLOR
            | GL_SRC_ALPHA
            | GL_ONE_MINUS_SRC_ALPHA
            | GL_DST_ALPHA
            | GL_ONE_MINUS_DST_ALPHA
            | GL_CONSTANT_COLOR
            | GL_ONE_MINUS_CONSTANT_COLOR
            | GL_CONSTANT_ALPHA
            | GL_ONE_MINUS_CONSTANT_ALPHA
            | GL_SRC_ALPHA_SATURATE
    )
}
