//! Entry points of selection and feedback (GL 1.5 §5.2–5.3).
//! `glRenderMode`, `glSelectBuffer` and `glFeedbackBuffer` execute at once
//! (§5.4); the name-stack commands and `glPassThrough` are compiled. The
//! two buffers are caller memory that later commands write: they are held
//! as [`ExternalArray`]s.

use super::boundary::{compiled, gl, ExternalArray};
use super::types::*;

#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    gl(|c| c.render_mode(mode))
}

/// # Safety
/// `buffer` is NULL or points to `size` writable values that stay valid
/// while selection may write them (until the next `glSelectBuffer` or the
/// end of `GL_SELECT` mode).
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    let b = ExternalArray::new(buffer, size.max(0) as usize);
    gl(move |c| c.select_buffer(size, b))
}

/// # Safety
/// As [`glSelectBuffer`], for feedback.
#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    let b = ExternalArray::new(buffer, size.max(0) as usize);
    gl(move |c| c.feedback_buffer(size, type_, b))
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    compiled(move |c| c.pass_through(token))
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    compiled(|c| c.init_names())
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    compiled(move |c| c.load_name(name))
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    compiled(move |c| c.push_name(name))
}

#[no_mangle]
pub extern "C" fn glPopName() {
    compiled(|c| c.pop_name())
}
