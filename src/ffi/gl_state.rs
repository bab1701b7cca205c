//! Entry points for capabilities, errors, hints, synchronisation and pixel
//! storage (GL 1.5 §2.5, §2.10, §3.6.1, §5.5, §5.6).

use super::boundary::{compiled, compiled_in_begin, gl, gl_state_query, read};
use super::types::*;

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    compiled(move |c| c.set_enabled(cap, true))
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    compiled(move |c| c.set_enabled(cap, false))
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    gl_state_query(|c| c.is_enabled(cap))
}

#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    gl_state_query(|c| Ok(c.take_error()))
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    compiled(move |c| c.state.hints.set(target, mode))
}

#[no_mangle]
pub extern "C" fn glFlush() {
    gl(|c| c.flush())
}

#[no_mangle]
pub extern "C" fn glFinish() {
    gl(|c| c.flush())
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    gl(|c| c.state.pixel_store.set(pname, param))
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    gl(|c| c.state.pixel_store.set(pname, param.round() as GLint))
}

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    compiled_in_begin(move |c| {
        c.state.current.edge_flag = flag != 0;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if let Some([f]) = read::<_, 1>(flag) {
        glEdgeFlag(f)
    }
}

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    compiled(move |c| c.state.push_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    compiled(move |c| c.state.pop_attrib())
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    gl(|c| c.state.push_client_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    gl(|c| c.state.pop_client_attrib())
}
