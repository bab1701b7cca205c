//! Secondary-colour entry points of GL 1.4 (§2.7, §2.8) and their
//! `GL_EXT_secondary_color` names: `glSecondaryColor3*` set the current
//! secondary colour's red, green and blue (integers normalised by table
//! 2.9, alpha left at 1 — the colour sum ignores it, §3.9), and
//! `glSecondaryColorPointer` the secondary-colour array (size 3 only,
//! else `GL_INVALID_VALUE`, §2.8).

use super::boundary::{compiled_vertex, gl, read};
use crate::vertex::immediate::VertexCommand;
use super::types::*;
use crate::state::arrays::ArrayKind;
use crate::vertex::immediate::Normalize;

#[no_mangle]
pub extern "C" fn glSecondaryColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3bv(v: *const GLbyte) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3i(red: GLint, green: GLint, blue: GLint) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3ubv(v: *const GLubyte) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3uiv(v: *const GLuint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    compiled_vertex(VertexCommand::SecondaryColor([red.normalize(), green.normalize(), blue.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3usv(v: *const GLushort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::SecondaryColor(v.map(Normalize::normalize)))
    }
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    gl(|c| c.array_pointer(ArrayKind::SecondaryColor, size, type_, stride, pointer as usize))
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3bEXT(red: GLbyte, green: GLbyte, blue: GLbyte) {
    glSecondaryColor3b(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3bvEXT(v: *const GLbyte) {
    glSecondaryColor3bv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3dEXT(red: GLdouble, green: GLdouble, blue: GLdouble) {
    glSecondaryColor3d(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3dvEXT(v: *const GLdouble) {
    glSecondaryColor3dv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3fEXT(red: GLfloat, green: GLfloat, blue: GLfloat) {
    glSecondaryColor3f(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3fvEXT(v: *const GLfloat) {
    glSecondaryColor3fv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3iEXT(red: GLint, green: GLint, blue: GLint) {
    glSecondaryColor3i(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3ivEXT(v: *const GLint) {
    glSecondaryColor3iv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3sEXT(red: GLshort, green: GLshort, blue: GLshort) {
    glSecondaryColor3s(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3svEXT(v: *const GLshort) {
    glSecondaryColor3sv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3ubEXT(red: GLubyte, green: GLubyte, blue: GLubyte) {
    glSecondaryColor3ub(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3ubvEXT(v: *const GLubyte) {
    glSecondaryColor3ubv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3uiEXT(red: GLuint, green: GLuint, blue: GLuint) {
    glSecondaryColor3ui(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3uivEXT(v: *const GLuint) {
    glSecondaryColor3uiv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColor3usEXT(red: GLushort, green: GLushort, blue: GLushort) {
    glSecondaryColor3us(red, green, blue)
}

#[no_mangle]
pub unsafe extern "C" fn glSecondaryColor3usvEXT(v: *const GLushort) {
    glSecondaryColor3usv(v)
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointerEXT(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    glSecondaryColorPointer(size, type_, stride, pointer)
}
