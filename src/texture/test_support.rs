//! Test helpers shared by the sampler and texturing tests: the filter
//! enums, and random 2D textures with full mipmap pyramids.

use super::object::TextureObject;
use super::{BaseFormat, Image, Target};
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// Every minification filter (§3.8.8).
pub const MIN_FILTERS: [GLenum; 6] = [
    GL_NEAREST,
    GL_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_LINEAR_MIPMAP_NEAREST,
    GL_NEAREST_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR,
];

/// A 2D texture object named `name` of `w × h` with every level down to
/// 1 × 1, its texels drawn from `seed` in the stored layout of `base`:
/// 8-bit levels `k/255`, or with `fine` any f32 in [0, 1].
pub fn pyramid(name: u32, (w, h): (i32, i32), base: BaseFormat, seed: u64, fine: bool) -> TextureObject {
    let mut tex = TextureObject::new(name, Target::T2D);
    let mut s = seed | 1;
    let mut value = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        if fine {
            (s >> 40) as f32 / (1u64 << 24) as f32
        } else {
            (s % 256) as f32 / 255.0
        }
    };
    let (mut lw, mut lh, mut level) = (w.max(1), h.max(1), 0);
    loop {
        let texels = (0..lw * lh)
            .map(|_| {
                let [r, g, b, a] = [value(), value(), value(), value()];
                match base {
                    BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
                    BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::DepthComponent => [r, 0.0, 0.0, 1.0],
                    BaseFormat::LuminanceAlpha => [r, 0.0, 0.0, a],
                    BaseFormat::Rgb => [r, g, b, 1.0],
                    BaseFormat::Rgba => [r, g, b, a],
                }
            })
            .collect();
        let img = Image { dims: 2, width: lw, height: lh, depth: 1, border: 0, internal_format: GL_RGBA8, base, texels, packed: Default::default() };
        if let Some(slot) = tex.faces[0].get_mut(level) {
            *slot = Some(img);
        }
        if lw == 1 && lh == 1 {
            break;
        }
        (lw, lh, level) = ((lw / 2).max(1), (lh / 2).max(1), level + 1);
    }
    tex
}
