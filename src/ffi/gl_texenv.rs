//! Entry points of texture environments (GL 1.5 §3.8.13): `glTexEnv` and
//! `glGetTexEnv` in every type.

use super::boundary::{compiled, gl, owned, write};
use super::enums::*;
use super::types::*;

/// How many values `pname` takes.
fn count(pname: GLenum) -> usize {
    if pname == GL_TEXTURE_ENV_COLOR {
        4
    } else {
        1
    }
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    compiled(move |c| if count(pname) == 1 { c.tex_env(target, pname, &[param as f64], false) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    compiled(move |c| if count(pname) == 1 { c.tex_env(target, pname, &[param as f64], false) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some(v) = owned(params, count(pname)) {
        let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        compiled(move |c| c.tex_env(target, pname, &v, false))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    if let Some(v) = owned(params, count(pname)) {
        let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        // Only the colour is converted as a normalised integer.
        compiled(move |c| c.tex_env(target, pname, &v, pname == GL_TEXTURE_ENV_COLOR))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = gl(|c| c.get_tex_env(target, pname).map(Some)) {
        write(params, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = gl(|c| c.get_tex_env(target, pname).map(Some)) {
        let ints: Vec<GLint> = if pname == GL_TEXTURE_ENV_COLOR {
            // Colours map [0, 1] linearly onto the integer range (§6.1.2).
            v.iter().map(|&x| (x * i32::MAX as f64).round() as GLint).collect()
        } else {
            v.iter().map(|&x| x.round() as GLint).collect()
        };
        write(params, &ints);
    }
}

