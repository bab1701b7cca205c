//! Compressed texture images (GL 1.5 §3.8.3, §6.1.4; GL 1.3's
//! ARB_texture_compression): `glCompressedTexImage`,
//! `glCompressedTexSubImage` and `glGetCompressedTexImage`.
//!
//! softgl supports no specific compressed format:
//! `GL_NUM_COMPRESSED_TEXTURE_FORMATS` is 0 and the format list empty. The
//! generic compressed internal formats (`GL_COMPRESSED_RGB`, …) are
//! accepted by `glTexImage` and stored uncompressed, as §3.8.1 allows
//! (`GL_TEXTURE_COMPRESSED` is then false). These commands therefore check
//! their arguments in the spec's order and end in the error it names for
//! a format the implementation does not support — `GL_INVALID_ENUM` — or,
//! for the query, for an image that is not compressed —
//! `GL_INVALID_OPERATION`. No state changes.
//!
//! Reads: the bound texture objects (for the query). Takes nothing from
//! client memory: no command here reads its data.

use super::image::{parse_image_target, parse_image_target_any};
use super::object::check_level;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::GlResult;

impl Context {
    /// `glCompressedTexImage1D/2D/3D` with `dims` dimensions.
    pub fn compressed_tex_image(&mut self, dims: u8, target: GLenum, level: i32, internal_format: GLenum, image_size: i32) -> GlResult {
        let it = parse_image_target(target, dims, true)?;
        if image_size < 0 {
            return Err(GL_INVALID_VALUE);
        }
        check_level(level, it.target)?;
        // No specific compressed format is supported, and the generic ones
        // are not accepted here (§3.8.3).
        let _ = internal_format;
        Err(GL_INVALID_ENUM)
    }

    /// `glCompressedTexSubImage1D/2D/3D`: `format` must be the image's
    /// specific compressed format, which no image here has.
    pub fn compressed_tex_sub_image(&mut self, dims: u8, target: GLenum, level: i32, format: GLenum, image_size: i32) -> GlResult {
        let it = parse_image_target(target, dims, false)?;
        if image_size < 0 {
            return Err(GL_INVALID_VALUE);
        }
        check_level(level, it.target)?;
        let _ = format;
        Err(GL_INVALID_ENUM)
    }

    /// `glGetCompressedTexImage(target, level)`: `GL_INVALID_OPERATION`
    /// for an image that is not stored compressed (every image here).
    pub fn get_compressed_tex_image(&self, target: GLenum, level: i32) -> GlResult {
        let it = parse_image_target_any(target)?;
        check_level(level, it.target)?;
        Err(GL_INVALID_OPERATION)
    }
}
