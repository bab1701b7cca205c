//! Entry points of display lists (GL 1.5 §5.4). `glNewList`, `glEndList`,
//! `glGenLists`, `glDeleteLists` and `glIsList` execute at once;
//! `glCallList`, `glCallLists` and `glListBase` are compiled like any other
//! command, and `glCallLists` copies its name array when it is.

use super::boundary::{compiled, compiled_from_memory, compiled_in_begin, gl, slice};
use super::enums::GL_INVALID_ENUM;
use super::types::*;
use crate::list::{call_lists_offsets, call_lists_type_size};

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    gl(|c| c.new_list(list, mode))
}

#[no_mangle]
pub extern "C" fn glEndList() {
    gl(|c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    compiled_in_begin(move |c| c.call_list(list))
}

/// # Safety
/// `lists` is NULL or points to `n` elements of `type_`.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    let offsets = || -> Result<Vec<u32>, GLenum> {
        if n < 0 {
            return Err(super::enums::GL_INVALID_VALUE);
        }
        let size = call_lists_type_size(type_).ok_or(GL_INVALID_ENUM)?;
        let bytes = slice(lists.cast::<u8>(), (n as usize).saturating_mul(size)).unwrap_or(&[]);
        Ok(call_lists_offsets(if bytes.is_empty() { 0 } else { n as usize }, type_, bytes).unwrap_or_default())
    };
    compiled_from_memory(
        true,
        |c| {
            let o = offsets()?;
            c.call_lists(&o)
        },
        |_| {
            let o = offsets()?;
            Ok(move |c: &mut crate::context::Context| c.call_lists(&o))
        },
    )
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    compiled(move |c| {
        c.state.lists.base = base;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    gl(|c| c.gen_lists(range))
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    gl(|c| c.delete_lists(list, range))
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    gl(|c| Ok(GLboolean::from(c.is_list(list))))
}
