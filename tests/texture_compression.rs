//! Compressed textures (GL 1.5 §3.8.3, §6.1.4) in an implementation with
//! no specific compressed format: generic compressed internal formats
//! store uncompressed images, and the compressed-image commands give the
//! errors the spec names, changing nothing.

mod common;
use common::*;
use softgl::*;

const GL_COMPRESSED_RGBA_S3TC_DXT1_EXT: GLenum = 0x83F1;

fn int(pname: GLenum) -> i32 {
    let mut v = -1;
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

fn level_int(pname: GLenum) -> i32 {
    let mut v = -1;
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &mut v) };
    v
}

#[test]
fn generic_compressed_formats_store_an_uncompressed_image_that_samples_exactly() {
    let o = Offscreen::new(1, 1);
    assert_eq!(int(GL_NUM_COMPRESSED_TEXTURE_FORMATS), 0);
    let texel: [u8; 4] = [10, 20, 30, 40];
    unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA as GLint, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.as_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(level_int(GL_TEXTURE_COMPRESSED), GL_FALSE as i32);
    assert_eq!(level_int(GL_TEXTURE_INTERNAL_FORMAT) as GLenum, GL_COMPRESSED_RGBA);
    let mut size = 0;
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &mut size) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "an uncompressed image has no compressed size");
    o.pixel_projection();
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as GLint);
    glRectf(0.0, 0.0, 1.0, 1.0);
    assert_eq!(o.pixel(0, 0), texel);
}

#[test]
fn compressed_image_commands_reject_every_format_and_check_their_arguments_first() {
    let _o = Offscreen::new(1, 1);
    let data = [0u8; 16];
    let p = data.as_ptr().cast();
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, p);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "no specific format is supported");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 8, p);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "generic formats are not accepted here");
    glCompressedTexImage2D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, p);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "a 1D target for a 2D image");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, -1, p);
    assert_eq!(glGetError(), GL_INVALID_VALUE, "negative imageSize");
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, p);
    assert_eq!(glGetError(), GL_INVALID_VALUE, "negative level");
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 0, 8, p);
    glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 1, 0, 8, p);
    glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, p);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, p);
    glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, p);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(level_int(GL_TEXTURE_WIDTH), 0, "nothing was defined");
    let mut out = [0u8; 16];
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.as_mut_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, out.as_mut_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glGetCompressedTexImage(GL_TEXTURE_2D, 99, out.as_mut_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(out, [0; 16], "nothing written");
    glBegin(GL_POINTS);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, p);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}
