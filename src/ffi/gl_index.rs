//! Entry points of colour-index state (GL 1.5 §2.7 `glIndex`, §4.2.2
//! `glIndexMask`, §4.2.3 `glClearIndex`). softgl's contexts are RGBA
//! (`GL_INDEX_MODE` is false): these set the state the queries and
//! attribute stacks report and draw nothing differently, which is what
//! the spec makes of them in RGBA mode.

use super::boundary::{compiled, compiled_in_begin, read};
use super::types::*;

fn index(c: f32) {
    compiled_in_begin(move |ctx| {
        ctx.state.current.index = c;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glIndexd(c: GLdouble) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexf(c: GLfloat) {
    index(c)
}

#[no_mangle]
pub extern "C" fn glIndexi(c: GLint) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexs(c: GLshort) {
    index(c as f32)
}

#[no_mangle]
pub extern "C" fn glIndexub(c: GLubyte) {
    index(c as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glIndexdv(c: *const GLdouble) {
    if let Some([v]) = read::<_, 1>(c) {
        index(v as f32)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glIndexfv(c: *const GLfloat) {
    if let Some([v]) = read::<_, 1>(c) {
        index(v)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glIndexiv(c: *const GLint) {
    if let Some([v]) = read::<_, 1>(c) {
        index(v as f32)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glIndexsv(c: *const GLshort) {
    if let Some([v]) = read::<_, 1>(c) {
        index(v as f32)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glIndexubv(c: *const GLubyte) {
    if let Some([v]) = read::<_, 1>(c) {
        index(v as f32)
    }
}

#[no_mangle]
pub extern "C" fn glIndexMask(mask: GLuint) {
    compiled(move |ctx| {
        ctx.state.per_fragment.index_mask = mask;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glClearIndex(c: GLfloat) {
    compiled(move |ctx| {
        ctx.state.per_fragment.clear_index = c;
        Ok(())
    })
}
