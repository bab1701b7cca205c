//! Entry points of state queries and pixel reads (GL 1.5 §6.1.2, §6.1.11,
//! §4.3.2): `glGetBooleanv`, `glGetIntegerv`, `glGetFloatv`, `glGetDoublev`,
//! `glGetString` and `glReadPixels`.

use super::boundary::{gl, gl_state_query, slice_mut, write};
use super::types::*;

#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    gl_state_query(|c| {
        write(params, &c.get(pname)?.to_booleans());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    gl_state_query(|c| {
        write(params, &c.get(pname)?.to_integers());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    gl_state_query(|c| {
        write(params, &c.get(pname)?.to_floats());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    gl_state_query(|c| {
        write(params, &c.get(pname)?.to_doubles());
        Ok(())
    })
}

/// NULL for an unknown name (recorded as `GL_INVALID_ENUM`) or with no
/// current context.
#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    gl(|c| Ok(Some(c.get_string(name)?))).map_or(std::ptr::null(), |s| s.as_ptr().cast())
}

#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    gl(|c| {
        let n = c.read_pixels_size(width, height, format, type_)?;
        match slice_mut(pixels.cast::<u8>(), n) {
            Some(out) => c.read_pixels(x, y, width, height, format, type_, out),
            None => Ok(()),
        }
    })
}
