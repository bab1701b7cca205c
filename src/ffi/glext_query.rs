//! Occlusion-query entry points of GL 1.5 (§4.1.6) and
//! `GL_ARB_occlusion_query` (the same commands under ARB names).

use super::boundary::{compiled, delete_names, gen_into, gl, write_one};
use super::types::*;

#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    gen_into(n, ids, |c, n| c.state.queries.gen(n))
}

#[no_mangle]
pub unsafe extern "C" fn glGenQueriesARB(n: GLsizei, ids: *mut GLuint) {
    glGenQueries(n, ids)
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    delete_names(n, ids, |c, v| c.state.queries.delete(v))
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteQueriesARB(n: GLsizei, ids: *const GLuint) {
    glDeleteQueries(n, ids)
}

#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    gl(|c| Ok(c.state.queries.is_query(id) as GLboolean))
}

#[no_mangle]
pub extern "C" fn glIsQueryARB(id: GLuint) -> GLboolean {
    glIsQuery(id)
}

#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    compiled(move |c| c.state.queries.begin(target, id))
}

#[no_mangle]
pub extern "C" fn glBeginQueryARB(target: GLenum, id: GLuint) {
    glBeginQuery(target, id)
}

#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    compiled(move |c| c.state.queries.end(target))
}

#[no_mangle]
pub extern "C" fn glEndQueryARB(target: GLenum) {
    glEndQuery(target)
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = gl(|c| c.state.queries.get(target, pname).map(Some)) {
        write_one(params, v.min(GLint::MAX as i64) as GLint);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    glGetQueryiv(target, pname, params)
}

/// `glGetQueryObjectiv`: a count beyond `GLint` reads as its largest value.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    if let Some(v) = gl(|c| c.state.queries.object(id, pname).map(Some)) {
        write_one(params, v.min(GLint::MAX as u64) as GLint);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectivARB(id: GLuint, pname: GLenum, params: *mut GLint) {
    glGetQueryObjectiv(id, pname, params)
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    if let Some(v) = gl(|c| c.state.queries.object(id, pname).map(Some)) {
        write_one(params, v.min(GLuint::MAX as u64) as GLuint);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuivARB(id: GLuint, pname: GLenum, params: *mut GLuint) {
    glGetQueryObjectuiv(id, pname, params)
}
