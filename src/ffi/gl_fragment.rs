//! Entry points of per-fragment operations and whole-framebuffer control
//! (GL 1.5 §4.1–4.2): scissor, alpha, stencil, depth, blending, logic op,
//! masks, clear values, `glClear` and the accumulation buffer (§4.2.4).

use super::boundary::{compiled};
use super::types::*;

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    compiled(move |c| c.per_fragment(|f| f.set_scissor(x, y, width, height)))
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    compiled(move |c| c.per_fragment(|f| f.set_alpha_func(func, reference)))
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    compiled(move |c| c.per_fragment(|f| f.set_stencil_func(func, reference, mask)))
}

#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_stencil_op(fail, zfail, zpass)))
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.stencil.write_mask = mask;
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.clear_stencil = s;
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_depth_func(func)))
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.depth_mask = flag != 0;
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.set_clear_depth(depth);
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_blend_func(sfactor, dfactor, sfactor, dfactor)))
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_blend_equation(mode, mode)))
}

#[no_mangle]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.set_blend_color([red, green, blue, alpha]);
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_logic_op(opcode)))
}

#[no_mangle]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.color_mask = [red != 0, green != 0, blue != 0, alpha != 0];
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.set_clear_color([red, green, blue, alpha]);
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    compiled(move |c| {
        c.per_fragment(|f| {
            f.set_clear_accum([red, green, blue, alpha]);
            Ok(())
        })
    })
}

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    compiled(move |c| c.accum(op, value))
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    compiled(move |c| c.clear(mask))
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_draw_buffer(mode)))
}

#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_read_buffer(mode)))
}
