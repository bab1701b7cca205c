//! Blending entry points of GL 1.4 and their EXT names
//! (`GL_EXT_blend_func_separate`, `GL_EXT_blend_color`,
//! `GL_EXT_blend_minmax`, `GL_EXT_blend_subtract`): the same commands as
//! the core ones, under the names 2004-era programs call.

use super::boundary::{compiled};
use super::gl_fragment::{glBlendColor, glBlendEquation};
use super::types::*;

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(sfactorRGB: GLenum, dfactorRGB: GLenum, sfactorAlpha: GLenum, dfactorAlpha: GLenum) {
    compiled(move |c| c.per_fragment(|f| f.set_blend_func(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha)))
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparateEXT(sfactorRGB: GLenum, dfactorRGB: GLenum, sfactorAlpha: GLenum, dfactorAlpha: GLenum) {
    glBlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha)
}

#[no_mangle]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    glBlendEquation(mode)
}

#[no_mangle]
pub extern "C" fn glBlendColorEXT(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    glBlendColor(red, green, blue, alpha)
}
