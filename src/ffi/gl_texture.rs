//! Texture entry points of gl.h (GL 1.5 §3.8, §6.1.3–6.1.4): texture
//! objects (1.1), `glTexParameter`, images from client memory and the
//! framebuffer (1.0–1.2), and the texture queries. Each shim reads its
//! arrays with the [`boundary`](super::boundary) helpers and calls one
//! method of the context (`texture::object`, `texture::image`).

// The GL signatures are what they are.
#![allow(clippy::too_many_arguments)]

use super::boundary::{compiled, compiled_unpack, delete_names, gen_into, gl, owned, slice, slice_mut, write};
use super::enums::*;
use super::types::*;
use crate::context::Context;
use crate::texture::object::{tex_parameter_count, ParamValues};

/// `glTexImage*`: the image is read under the current unpack modes. A
/// display list holds a copy of it, except for a proxy target, whose
/// command executes at once (§5.4).
///
/// # Safety
/// `pixels` is NULL or points to the image the GL contract describes.
unsafe fn tex_image(dims: u8, target: GLenum, level: GLint, internal: GLint, size: [i32; 3], border: GLint, format: GLenum, type_: GLenum, pixels: *const GLvoid) {
    let upload = move |c: &mut Context, data: Option<&[u8]>| c.tex_image(dims, target, level, internal, size, border, format, type_, data);
    let bytes = move |c: &Context| c.unpack_size(dims, size, format, type_);
    if matches!(target, GL_PROXY_TEXTURE_1D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_3D | GL_PROXY_TEXTURE_CUBE_MAP) {
        gl(|c| upload(c, slice(pixels.cast::<u8>(), bytes(c)?)))
    } else {
        compiled_unpack(pixels, bytes, upload)
    }
}

/// `glTexSubImage*`, compiled with a copy of its image like
/// [`tex_image`].
///
/// # Safety
/// As [`tex_image`].
unsafe fn tex_sub_image(dims: u8, target: GLenum, level: GLint, offset: [i32; 3], size: [i32; 3], format: GLenum, type_: GLenum, pixels: *const GLvoid) {
    compiled_unpack(
        pixels,
        move |c| c.unpack_size(dims, size, format, type_),
        move |c, data| c.tex_sub_image(dims, target, level, offset, size, format, type_, data),
    )
}

/// The `n` elements of a C array (none for NULL or negative `n`).
///
/// # Safety
/// `p` is NULL or points to `n` values.
unsafe fn array<'a, T>(p: *const T, n: GLsizei) -> &'a [T] {
    slice(p, n.max(0) as usize).unwrap_or(&[])
}

#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    gen_into(n, textures, |c, n| c.state.texture.gen_names(n))
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    delete_names(n, textures, |c, v| c.delete_textures(v))
}

#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    compiled(move |c| c.bind_texture(target, texture))
}

#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    gl(|c| c.is_texture(texture).map(GLboolean::from))
}

#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    // Every texture is resident: `residences` is not written (§3.8.12).
    let _ = residences;
    gl(|c| c.are_textures_resident(n, array(textures, n)).map(GLboolean::from))
}

#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    let (textures, priorities) = (array(textures, n).to_vec(), array(priorities, n).to_vec());
    compiled(move |c| c.prioritize_textures(n, &textures, &priorities))
}

#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    compiled(move |c| c.tex_parameter(target, pname, ParamValues::Floats(&[param]), false))
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    compiled(move |c| c.tex_parameter(target, pname, ParamValues::Ints(&[param]), false))
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some(v) = owned(params, tex_parameter_count(pname)) {
        compiled(move |c| c.tex_parameter(target, pname, ParamValues::Floats(&v), true))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    if let Some(v) = owned(params, tex_parameter_count(pname)) {
        compiled(move |c| c.tex_parameter(target, pname, ParamValues::Ints(&v), true))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    gl(|c| {
        write(params, &c.get_tex_parameter(target, pname)?.to_floats());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    gl(|c| {
        write(params, &c.get_tex_parameter(target, pname)?.to_integers());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    gl(|c| {
        write(params, &c.get_tex_level_parameter(target, level, pname)?.to_floats());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    gl(|c| {
        write(params, &c.get_tex_level_parameter(target, level, pname)?.to_integers());
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    tex_image(1, target, level, internalFormat, [width, 1, 1], border, format, type_, pixels)
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    tex_image(2, target, level, internalFormat, [width, height, 1], border, format, type_, pixels)
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    tex_image(3, target, level, internalFormat, [width, height, depth], border, format, type_, pixels)
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    tex_sub_image(1, target, level, [xoffset, 0, 0], [width, 1, 1], format, type_, pixels)
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    tex_sub_image(2, target, level, [xoffset, yoffset, 0], [width, height, 1], format, type_, pixels)
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    tex_sub_image(3, target, level, [xoffset, yoffset, zoffset], [width, height, depth], format, type_, pixels)
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    compiled(move |c| c.copy_tex_image(1, target, level, internalformat, x, y, [width, 1], border))
}

#[no_mangle]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    compiled(move |c| c.copy_tex_image(2, target, level, internalformat, x, y, [width, height], border))
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) {
    compiled(move |c| c.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], x, y, [width, 1]))
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    compiled(move |c| c.copy_tex_sub_image(2, target, level, [xoffset, yoffset, 0], x, y, [width, height]))
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    compiled(move |c| c.copy_tex_sub_image(3, target, level, [xoffset, yoffset, zoffset], x, y, [width, height]))
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, type_: GLenum, pixels: *mut GLvoid) {
    gl(|c| {
        let n = c.get_tex_image_size(target, level, format, type_)?;
        match slice_mut(pixels.cast::<u8>(), n) {
            Some(out) => c.get_tex_image(target, level, format, type_, out),
            None => Ok(()),
        }
    })
}
