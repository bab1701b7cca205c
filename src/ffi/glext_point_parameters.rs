//! Point-parameter entry points of GL 1.4 (§3.3) and
//! `GL_ARB_point_parameters` / `GL_EXT_point_parameters` (the float
//! commands under their suffixed names).

use super::boundary::{compiled, slice};
use super::types::*;
use crate::state::Dirty;

/// The one body of every `glPointParameter*`: `vector` for the `v` forms,
/// which alone may set `GL_POINT_DISTANCE_ATTENUATION` (three values).
/// A NULL array does nothing.
fn point_parameter(pname: GLenum, params: Option<Vec<f32>>, vector: bool) {
    let Some(params) = params else { return };
    compiled(move |c| {
        c.state.rasterization.set_point_parameter(pname, &params, vector)?;
        // The vertex stage carries eye distances only while they matter.
        c.mark_dirty(Dirty::FRAGMENT);
        Ok(())
    })
}

/// Reads the one value, or the three of `GL_POINT_DISTANCE_ATTENUATION`.
///
/// # Safety
/// `p` is NULL or points to as many values as `pname` takes.
unsafe fn values<T: Copy>(pname: GLenum, p: *const T, to_f32: impl Fn(T) -> f32) -> Option<Vec<f32>> {
    let n = if pname == super::ext_enums::GL_POINT_DISTANCE_ATTENUATION { 3 } else { 1 };
    slice(p, n).map(|s| s.iter().map(|&v| to_f32(v)).collect())
}

#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    point_parameter(pname, Some(vec![param]), false)
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    point_parameter(pname, Some(vec![param as f32]), false)
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    point_parameter(pname, values(pname, params, |v| v), true)
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    point_parameter(pname, values(pname, params, |v| v as f32), true)
}

#[no_mangle]
pub extern "C" fn glPointParameterfARB(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param)
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfvARB(pname: GLenum, params: *const GLfloat) {
    glPointParameterfv(pname, params)
}

#[no_mangle]
pub extern "C" fn glPointParameterfEXT(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param)
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfvEXT(pname: GLenum, params: *const GLfloat) {
    glPointParameterfv(pname, params)
}
