//! Fog-coordinate entry points of GL 1.4 (§2.7, §2.8, §3.10) and their
//! `GL_EXT_fog_coord` names: `glFogCoord{f,d}[v]` set the current fog
//! coordinate (allowed between `glBegin` and `glEnd`), and
//! `glFogCoordPointer` the fog-coordinate array (size 1, `GL_FLOAT` or
//! `GL_DOUBLE`; another type is `GL_INVALID_ENUM`, a negative stride
//! `GL_INVALID_VALUE`).

use super::boundary::{compiled_vertex, gl, read};
use crate::vertex::immediate::VertexCommand;
use super::types::*;
use crate::state::arrays::ArrayKind;

#[no_mangle]
pub extern "C" fn glFogCoordf(coord: GLfloat) {
    compiled_vertex(VertexCommand::FogCoord(coord))
}

#[no_mangle]
pub unsafe extern "C" fn glFogCoordfv(coord: *const GLfloat) {
    if let Some([v]) = read::<_, 1>(coord) {
        compiled_vertex(VertexCommand::FogCoord(v))
    }
}

#[no_mangle]
pub extern "C" fn glFogCoordd(coord: GLdouble) {
    compiled_vertex(VertexCommand::FogCoord(coord as f32))
}

#[no_mangle]
pub unsafe extern "C" fn glFogCoorddv(coord: *const GLdouble) {
    if let Some([v]) = read::<_, 1>(coord) {
        compiled_vertex(VertexCommand::FogCoord(v as f32))
    }
}

#[no_mangle]
pub extern "C" fn glFogCoordPointer(type_: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    gl(|c| c.array_pointer(ArrayKind::FogCoord, 1, type_, stride, pointer as usize))
}

#[no_mangle]
pub extern "C" fn glFogCoordfEXT(coord: GLfloat) {
    glFogCoordf(coord)
}

#[no_mangle]
pub unsafe extern "C" fn glFogCoordfvEXT(coord: *const GLfloat) {
    glFogCoordfv(coord)
}

#[no_mangle]
pub extern "C" fn glFogCoorddEXT(coord: GLdouble) {
    glFogCoordd(coord)
}

#[no_mangle]
pub unsafe extern "C" fn glFogCoorddvEXT(coord: *const GLdouble) {
    glFogCoorddv(coord)
}

#[no_mangle]
pub extern "C" fn glFogCoordPointerEXT(type_: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    glFogCoordPointer(type_, stride, pointer)
}
