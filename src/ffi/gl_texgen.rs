//! Entry points of texture coordinate generation (GL 1.5 §2.11.4):
//! `glTexGen` and `glGetTexGen` in every type.

use super::boundary::{compiled, gl, owned, write};
use super::enums::*;
use super::types::*;

/// How many values `pname` takes.
fn count(pname: GLenum) -> usize {
    if pname == GL_TEXTURE_GEN_MODE {
        1
    } else {
        4
    }
}

fn scalar(coord: GLenum, pname: GLenum, param: f64) {
    compiled(move |c| if pname == GL_TEXTURE_GEN_MODE { c.tex_gen(coord, pname, &[param]) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    scalar(coord, pname, param as f64)
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    scalar(coord, pname, param as f64)
}

#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    scalar(coord, pname, param)
}

unsafe fn vector<T: Copy + Into<f64>>(coord: GLenum, pname: GLenum, params: *const T) {
    if let Some(v) = owned(params, count(pname)) {
        let v: Vec<f64> = v.iter().map(|&x| x.into()).collect();
        compiled(move |c| c.tex_gen(coord, pname, &v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    vector(coord, pname, params)
}

#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    vector(coord, pname, params)
}

#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    vector(coord, pname, params)
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = gl(|c| c.get_tex_gen(coord, pname).map(Some)) {
        write(params, &v.iter().map(|&x| x.round() as GLint).collect::<Vec<_>>());
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = gl(|c| c.get_tex_gen(coord, pname).map(Some)) {
        write(params, &v.iter().map(|&x| x as GLfloat).collect::<Vec<_>>());
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = gl(|c| c.get_tex_gen(coord, pname).map(Some)) {
        write(params, &v);
    }
}
