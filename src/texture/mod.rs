//! Texturing (GL 1.5 §3.8): texture objects and their images, sampling,
//! and the texture environments that combine a texel with the fragment.
//!
//! * [`object`]: texture names, objects and their parameters (§3.8.4,
//!   §3.8.12), images per level and face, completeness (§3.8.10).
//! * [`image`]: specifying images from client memory and the framebuffer
//!   (§3.8.1–3.8.3): internal formats, unpacking, conversion to stored texels.
//! * [`mipmap`]: automatic mipmap generation (§3.8.8).
//! * [`sample`]: what a texture unit reads for a texture coordinate and a
//!   level of detail (§3.8.8–3.8.9): wrap modes, filters, mipmaps, cube faces.
//! * [`sample_fast`]: the same for the common borderless 2D texture, with
//!   the per-fragment decisions taken once per draw (bit-identical).
//! * [`tap_sums`]: the weighted sums of [`sample_fast`]'s texel taps, two
//!   fragments to an AVX-512 register where the CPU has it.
//! * [`packed`]: an image's texels as 8-bit words, and in pairs of
//!   horizontal neighbours, for [`sample_fixed`].
//! * [`sample_fixed`]: under `GL_PERSPECTIVE_CORRECTION_HINT` `GL_FASTEST`,
//!   one-level filtering of 8-bit texels with coordinates and taps in fixed
//!   point (within 0.01 steps of the exact filter, not bit-identical).
//! * [`lod`]: the level of detail λ from the derivatives of the texture
//!   coordinates (§3.8.8), for [`sample`].
//! * [`env`]: texture environments and combiners (§3.8.13).
//! * [`env_span`]: the same combiners evaluated over a span, lane by lane
//!   (bit-identical to [`env`](mod@env)).
//! * [`env_fixed`]: under `GL_FASTEST`, chains of REPLACE, MODULATE and
//!   DOT3 units in `f32` over [`sample_fixed`]'s texels, to 8-bit colours.
//!
//! Stored texels are normalised `[f32; 4]` with the components the base
//! format has in fixed places ([`BaseFormat`]): R, G, B, A for RGB(A); L in
//! R for LUMINANCE(_ALPHA), with A in A; I in R for INTENSITY; A in A for
//! ALPHA; D in R for DEPTH_COMPONENT. [`env`] interprets them by base format
//! (tables 3.23–3.25).

pub mod compressed;
pub mod env;
pub mod env_fixed;
pub mod env_span;
pub mod image;
pub mod lod;
pub mod mipmap;
pub mod object;
pub mod packed;
pub mod sample;
pub mod sample_fast;
pub mod sample_fixed;
mod tap_sums;
#[cfg(test)]
pub(crate) mod test_support;

/// Base internal formats (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    DepthComponent,
}

/// Texture targets, in the precedence order of §3.8.15 (cube map wins).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    T1D = 0,
    T2D = 1,
    T3D = 2,
    CubeMap = 3,
}

impl Target {
    pub const ALL: [Target; 4] = [Target::T1D, Target::T2D, Target::T3D, Target::CubeMap];

    pub fn index(self) -> usize {
        self as usize
    }
}

/// One image of one level (and one cube face): `width × height × depth`
/// texels including the border, row by row, slice by slice.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// 1, 2 or 3: how many of width, height, depth the image has.
    pub dims: u8,
    /// Sizes without the border (`w_s − 2b` of §3.8.1).
    pub width: i32,
    pub height: i32,
    pub depth: i32,
    pub border: i32,
    /// The internal format as the application asked for it (for queries).
    pub internal_format: u32,
    pub base: BaseFormat,
    /// `(width + 2·border) · (height + 2·border) · (depth + 2·border)`
    /// texels (height and depth without border for 1D, depth for 2D).
    /// Changed only through [`Self::texels_mut`] once the image is made,
    /// so that [`Self::packed`] never outlives the texels it was made from.
    pub texels: Vec<[f32; 4]>,
    /// The texels as 8-bit words, made when first asked for.
    pub packed: packed::PackedTexels,
}

impl Image {
    /// The texels for writing: drops the packed copies, which are made
    /// again from the new values when next asked for.
    pub fn texels_mut(&mut self) -> &mut Vec<[f32; 4]> {
        self.packed = packed::PackedTexels::default();
        &mut self.texels
    }

    /// Stored texels along each axis, border included where the axis exists.
    pub fn stored_size(&self) -> [i32; 3] {
        let b = 2 * self.border;
        [
            self.width + b,
            if self.dims >= 2 { self.height + b } else { 1 },
            if self.dims >= 3 { self.depth + b } else { 1 },
        ]
    }

    /// Texel (i, j, k), each in `−border .. size + border` on the axes the
    /// image has (0 on the others); the caller keeps indices in range.
    #[inline]
    pub fn texel(&self, i: i32, j: i32, k: i32) -> [f32; 4] {
        let [sw, sh, _] = self.stored_size();
        let b = self.border;
        let (bj, bk) = (if self.dims >= 2 { b } else { 0 }, if self.dims >= 3 { b } else { 0 });
        let idx = ((k + bk) as usize * sh as usize + (j + bj) as usize) * sw as usize + (i + b) as usize;
        self.texels[idx]
    }
}
