//! Compressed-texture entry points of GL 1.3 (§3.8.3, §6.1.4), also under
//! their ARB names. No specific compressed format is supported (see
//! `texture::compressed`), so each checks its arguments and reports the
//! spec's error; none reads `data`. The image commands are compiled into
//! display lists like any texture upload; the query executes at once.

// The GL signatures are what they are.
#![allow(clippy::too_many_arguments)]

use super::boundary::{compiled, gl};
use super::types::*;

#[no_mangle]
pub extern "C" fn glCompressedTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, border: GLint, imageSize: GLsizei, data: *const GLvoid) {
    let _ = (width, border, data);
    compiled(move |c| c.compressed_tex_image(1, target, level, internalformat, imageSize))
}

#[no_mangle]
pub extern "C" fn glCompressedTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, border: GLint, imageSize: GLsizei, data: *const GLvoid) {
    let _ = (width, height, border, data);
    compiled(move |c| c.compressed_tex_image(2, target, level, internalformat, imageSize))
}

#[no_mangle]
pub extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (width, height, depth, border, data);
    compiled(move |c| c.compressed_tex_image(3, target, level, internalformat, imageSize))
}

#[no_mangle]
pub extern "C" fn glCompressedTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, imageSize: GLsizei, data: *const GLvoid) {
    let _ = (xoffset, width, data);
    compiled(move |c| c.compressed_tex_sub_image(1, target, level, format, imageSize))
}

#[no_mangle]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (xoffset, yoffset, width, height, data);
    compiled(move |c| c.compressed_tex_sub_image(2, target, level, format, imageSize))
}

#[no_mangle]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (xoffset, yoffset, zoffset, width, height, depth, data);
    compiled(move |c| c.compressed_tex_sub_image(3, target, level, format, imageSize))
}

#[no_mangle]
pub extern "C" fn glGetCompressedTexImage(target: GLenum, level: GLint, img: *mut GLvoid) {
    let _ = img;
    gl(|c| c.get_compressed_tex_image(target, level))
}
