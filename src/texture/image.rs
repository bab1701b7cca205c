//! Texture images (GL 1.5 §3.8.1–3.8.3, §3.8.11, §6.1.4): client images
//! and framebuffer rectangles converted to stored texels, and texels
//! packed back into client memory.
//!
//! Takes: `glTexImage{1,2,3}D`, `glTexSubImage{1,2,3}D`,
//! `glCopyTexImage{1,2}D`, `glCopyTexSubImage{1,2,3}D` and
//! `glGetTexImage`. Hands on: [`Image`]s in the object bound to the target
//! on the active unit (or the target's proxy), regenerating mipmaps when
//! `GL_GENERATE_MIPMAP` is on ([`super::mipmap`]). Reads: the unpack (and,
//! for readback, pack) pixel-store modes, the colour and depth buffers for
//! copies (completing pending rendering first), `state.transform.active_texture`.
//!
//! Conversion (§3.8.1): client groups are unpacked to RGBA
//! ([`crate::pixels::unpack`]) and clamped to [0, 1]; the components the
//! base internal format keeps (table 3.15: L and I take R, A takes A) are
//! then quantised to the precision of the internal format
//! ([`InternalFormat`]: `round(c·(2ᵇ − 1))/(2ᵇ − 1)`, b = 8 for unsized
//! formats and 1–4, the sized formats' own bits, 24 for depth), so an 8-bit
//! format stores exactly `k/255`. Stored texels are `[f32; 4]`: R, G, B, A
//! for RGB(A); L, I or D in R; A in A; unused colour places hold 0 and an
//! absent alpha holds 1.
//!
//! Choices where the spec leaves room: every size up to the target's
//! maximum is accepted at level 0 (non-power-of-two included), `max >>
//! level` at other levels; an image specified with NULL data holds zeros
//! (alpha 1 where the format has none); framebuffer pixels outside the
//! buffer copy as zero (`glCopyTexImage`) or leave their texels as they
//! were (`glCopyTexSubImage`). Depth textures are one- and two-dimensional
//! only (`GL_INVALID_OPERATION` for 3D and cube maps, as ARB_depth_texture).

use super::mipmap;
use super::object::{check_level, image_target, max_size, ImageTarget, TextureObject};
use super::{BaseFormat, Image, Target};
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::ext_enums::*;
use crate::ffi::types::GLenum;
use crate::framebuffer::color::clamp01;
use crate::pixels::draw::GroupKind;
use crate::pixels::format::{self, check_type, color_channels, Element, Source};
use crate::pixels::read::{components, store_components};
use crate::pixels::unpack;
use crate::state::{Dirty, GlResult};

/// An internal format (tables 3.15–3.17): its base format and the bits each
/// stored component is quantised to, by place (`[R/L/I/D, G, B, A]`; 0 for
/// places the base format does not have).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InternalFormat {
    pub base: BaseFormat,
    pub bits: [u8; 4],
}

impl InternalFormat {
    /// The base and sized internal formats of tables 3.15 and 3.16, the
    /// legacy component counts 1–4, and the generic compressed formats of
    /// table 3.17 (stored uncompressed, as §3.8.1 allows); `None` for
    /// anything else (`GL_INVALID_VALUE` for the caller).
    pub fn parse(internal_format: GLenum) -> Option<InternalFormat> {
        use BaseFormat::*;
        let f = |base, bits| InternalFormat { base, bits };
        Some(match internal_format {
            GL_ALPHA | GL_COMPRESSED_ALPHA => f(Alpha, [0, 0, 0, 8]),
            GL_ALPHA4 => f(Alpha, [0, 0, 0, 4]),
            GL_ALPHA8 => f(Alpha, [0, 0, 0, 8]),
            GL_ALPHA12 => f(Alpha, [0, 0, 0, 12]),
            GL_ALPHA16 => f(Alpha, [0, 0, 0, 16]),
            1 | GL_LUMINANCE | GL_COMPRESSED_LUMINANCE => f(Luminance, [8, 0, 0, 0]),
            GL_LUMINANCE4 => f(Luminance, [4, 0, 0, 0]),
            GL_LUMINANCE8 => f(Luminance, [8, 0, 0, 0]),
            GL_LUMINANCE12 => f(Luminance, [12, 0, 0, 0]),
            GL_LUMINANCE16 => f(Luminance, [16, 0, 0, 0]),
            2 | GL_LUMINANCE_ALPHA | GL_COMPRESSED_LUMINANCE_ALPHA => f(LuminanceAlpha, [8, 0, 0, 8]),
            GL_LUMINANCE4_ALPHA4 => f(LuminanceAlpha, [4, 0, 0, 4]),
            GL_LUMINANCE6_ALPHA2 => f(LuminanceAlpha, [6, 0, 0, 2]),
            GL_LUMINANCE8_ALPHA8 => f(LuminanceAlpha, [8, 0, 0, 8]),
            GL_LUMINANCE12_ALPHA4 => f(LuminanceAlpha, [12, 0, 0, 4]),
            GL_LUMINANCE12_ALPHA12 => f(LuminanceAlpha, [12, 0, 0, 12]),
            GL_LUMINANCE16_ALPHA16 => f(LuminanceAlpha, [16, 0, 0, 16]),
            GL_INTENSITY | GL_COMPRESSED_INTENSITY => f(Intensity, [8, 0, 0, 0]),
            GL_INTENSITY4 => f(Intensity, [4, 0, 0, 0]),
            GL_INTENSITY8 => f(Intensity, [8, 0, 0, 0]),
            GL_INTENSITY12 => f(Intensity, [12, 0, 0, 0]),
            GL_INTENSITY16 => f(Intensity, [16, 0, 0, 0]),
            3 | GL_RGB | GL_COMPRESSED_RGB => f(Rgb, [8, 8, 8, 0]),
            GL_R3_G3_B2 => f(Rgb, [3, 3, 2, 0]),
            GL_RGB4 => f(Rgb, [4, 4, 4, 0]),
            GL_RGB5 => f(Rgb, [5, 5, 5, 0]),
            GL_RGB8 => f(Rgb, [8, 8, 8, 0]),
            GL_RGB10 => f(Rgb, [10, 10, 10, 0]),
            GL_RGB12 => f(Rgb, [12, 12, 12, 0]),
            GL_RGB16 => f(Rgb, [16, 16, 16, 0]),
            4 | GL_RGBA | GL_COMPRESSED_RGBA => f(Rgba, [8, 8, 8, 8]),
            GL_RGBA2 => f(Rgba, [2, 2, 2, 2]),
            GL_RGBA4 => f(Rgba, [4, 4, 4, 4]),
            GL_RGB5_A1 => f(Rgba, [5, 5, 5, 1]),
            GL_RGBA8 => f(Rgba, [8, 8, 8, 8]),
            GL_RGB10_A2 => f(Rgba, [10, 10, 10, 2]),
            GL_RGBA12 => f(Rgba, [12, 12, 12, 12]),
            GL_RGBA16 => f(Rgba, [16, 16, 16, 16]),
            // An f32 holds 24 bits exactly; DEPTH_COMPONENT32 is stored as 24.
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => f(DepthComponent, [24, 0, 0, 0]),
            GL_DEPTH_COMPONENT16 => f(DepthComponent, [16, 0, 0, 0]),
            _ => return None,
        })
    }

    /// The sizes `glGetTexLevelParameter` reports: red, green, blue, alpha,
    /// luminance, intensity and depth bits (0 for components the base
    /// format does not have).
    pub fn component_sizes(&self) -> [i32; 7] {
        let [c0, c1, c2, a] = self.bits.map(|b| b as i32);
        match self.base {
            BaseFormat::Rgb | BaseFormat::Rgba => [c0, c1, c2, a, 0, 0, 0],
            BaseFormat::Alpha => [0, 0, 0, a, 0, 0, 0],
            BaseFormat::Luminance | BaseFormat::LuminanceAlpha => [0, 0, 0, a, c0, 0, 0],
            BaseFormat::Intensity => [0, 0, 0, 0, 0, c0, 0],
            BaseFormat::DepthComponent => [0, 0, 0, 0, 0, 0, c0],
        }
    }

    /// Each place quantised to its bits (places of 0 bits, which hold the
    /// constants 0 or 1, are kept): what every stored texel goes through.
    pub fn quantize(&self, v: [f64; 4]) -> [f32; 4] {
        let mut out = [0.0f32; 4];
        for k in 0..4 {
            out[k] = match self.bits[k] {
                0 => v[k] as f32,
                b => quantize(v[k], b as u32),
            };
        }
        out
    }

    /// The exact fixed-point values a stored texel stands for: each place
    /// of `b > 0` bits is `k/(2ᵇ − 1)` computed in f64 (the f32 texel is the
    /// nearest float to it), so readback into 32-bit integer types is exact.
    pub fn exact(&self, texel: [f32; 4]) -> [f64; 4] {
        let mut out = texel.map(|c| c as f64);
        for (o, &b) in out.iter_mut().zip(&self.bits) {
            if b > 0 {
                let max = ((1u64 << b) - 1) as f64;
                *o = (*o * max).round() / max;
            }
        }
        out
    }

    /// The stored texel of an unpacked RGBA group (depth in R), by table
    /// 3.15, clamped to [0, 1] and quantised.
    pub fn texel(&self, rgba: [f64; 4]) -> [f32; 4] {
        let [r, g, b, a] = rgba.map(clamp01);
        self.quantize(match self.base {
            BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
            BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::DepthComponent => [r, 0.0, 0.0, 1.0],
            BaseFormat::LuminanceAlpha => [r, 0.0, 0.0, a],
            BaseFormat::Rgb => [r, g, b, 1.0],
            BaseFormat::Rgba => [r, g, b, a],
        })
    }
}

/// `round(clamp(v)·(2ᵇ − 1)) / (2ᵇ − 1)` in f32: the nearest value of a
/// `bits`-bit unsigned normalised component (exactly `k/255` for 8 bits).
#[inline]
pub fn quantize(v: f64, bits: u32) -> f32 {
    let max = ((1u64 << bits) - 1) as f64;
    let k = (clamp01(v) * max + 0.5).floor();
    (k as f32) / (max as f32)
}

/// Table 6.1: a stored texel (as f64) as the R, G, B, A (depth in R) that
/// `glGetTexImage` packs.
pub fn texel_to_rgba(texel: [f64; 4], base: BaseFormat) -> [f64; 4] {
    let [c0, c1, c2, a] = texel;
    match base {
        BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
        BaseFormat::Luminance | BaseFormat::Intensity => [c0, 0.0, 0.0, 1.0],
        BaseFormat::LuminanceAlpha => [c0, 0.0, 0.0, a],
        BaseFormat::Rgb => [c0, c1, c2, 1.0],
        BaseFormat::Rgba => [c0, c1, c2, a],
        BaseFormat::DepthComponent => [c0, 0.0, 0.0, 0.0],
    }
}

/// `n` texels of `fill`, or `GL_OUT_OF_MEMORY`.
fn alloc_texels(n: usize, fill: [f32; 4]) -> GlResult<Vec<[f32; 4]>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    v.resize(n, fill);
    Ok(v)
}

/// A validated image specification (§3.8.1): where it goes and what it is.
struct Spec {
    it: ImageTarget,
    level: usize,
    format: InternalFormat,
    internal_format: GLenum,
    dims: u8,
    /// Specified sizes, border included (1 on axes the image lacks).
    stored: [i32; 3],
    border: i32,
    /// False for a proxy the implementation cannot hold (§3.8.11).
    supported: bool,
}

impl Spec {
    /// The image with no texels yet (and none at all for proxies).
    fn image(&self) -> Image {
        let b = self.border;
        let axis = |k: usize| if (k as u8) < self.dims { self.stored[k] - 2 * b } else { 1 };
        Image {
            dims: self.dims,
            width: axis(0),
            height: axis(1),
            depth: axis(2),
            border: b,
            internal_format: self.internal_format,
            base: self.format.base,
            texels: Vec::new(),
            packed: Default::default(),
        }
    }

    fn texel_count(&self) -> usize {
        self.stored.iter().map(|&s| s as usize).product()
    }
}

/// The target of an image command of `dims` dimensions; proxies only where
/// `proxy_ok` (`GL_INVALID_ENUM` otherwise).
pub(super) fn parse_image_target(target: GLenum, dims: u8, proxy_ok: bool) -> GlResult<ImageTarget> {
    match image_target(target) {
        Some((it, d)) if d == dims && (proxy_ok || !it.proxy) => Ok(it),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// Checks an image specification (§3.8.1, §3.8.2): target (`GL_INVALID_ENUM`),
/// internal format, level, border and sizes (`GL_INVALID_VALUE`; cube-map
/// faces must be square), depth formats on 1D and 2D targets only
/// (`GL_INVALID_OPERATION`). Sizes beyond the target's maximum at the level
/// are `GL_INVALID_VALUE`, except for proxies, which are then unsupported.
#[allow(clippy::too_many_arguments)]
fn check_spec(
    dims: u8,
    target: GLenum,
    level: i32,
    internal_format: GLenum,
    size: [i32; 3],
    border: i32,
    copy: bool,
) -> GlResult<Spec> {
    let it = parse_image_target(target, dims, !copy)?;
    // CopyTexImage takes no component counts (§3.8.2).
    let legacy = (1..=4).contains(&internal_format);
    let format = InternalFormat::parse(internal_format).filter(|_| !(copy && legacy)).ok_or(GL_INVALID_VALUE)?;
    let level = check_level(level, it.target)?;
    if border != 0 && border != 1 {
        return Err(GL_INVALID_VALUE);
    }
    let mut stored = [1; 3];
    for k in 0..dims as usize {
        if size[k] < 0 || size[k] - 2 * border < 0 {
            return Err(GL_INVALID_VALUE);
        }
        stored[k] = size[k];
    }
    if it.target == Target::CubeMap && stored[0] != stored[1] {
        return Err(GL_INVALID_VALUE);
    }
    if format.base == BaseFormat::DepthComponent && !matches!(it.target, Target::T1D | Target::T2D) {
        return Err(GL_INVALID_OPERATION);
    }
    let limit = max_size(it.target) >> level;
    let supported = (0..dims as usize).all(|k| stored[k] - 2 * border <= limit);
    if !supported && !it.proxy {
        return Err(GL_INVALID_VALUE);
    }
    Ok(Spec { it, level, format, internal_format, dims, stored, border, supported })
}

/// The region of a sub-image command within `img` (§3.8.2): `GL_INVALID_VALUE`
/// for negative sizes or a region outside the image, border included.
fn check_region(img: &Image, offset: [i32; 3], size: [i32; 3]) -> GlResult<[usize; 3]> {
    let stored = img.stored_size();
    let mut start = [0usize; 3];
    for k in 0..3 {
        let b = if (k as u8) < img.dims { img.border } else { 0 };
        let (o, s) = (offset[k] as i64, size[k] as i64);
        if s < 0 || o < -(b as i64) || o + s > (stored[k] - b) as i64 {
            return Err(GL_INVALID_VALUE);
        }
        start[k] = (o + b as i64) as usize;
    }
    Ok(start)
}

/// The stored index of texel `(i, j, k)` (stored coordinates, border at 0).
#[inline]
fn index(img_stored: [i32; 3], i: usize, j: usize, k: usize) -> usize {
    (k * img_stored[1] as usize + j) * img_stored[0] as usize + i
}


impl Context {
    fn unit(&self) -> usize {
        self.state.transform.active_texture
    }

    /// Regenerates the mipmaps of `face` if `level` is the base level and
    /// `GL_GENERATE_MIPMAP` is on (§3.8.8, "Automatic Mipmap Generation").
    fn after_image_change(&mut self, it: ImageTarget, level: usize) {
        let unit = self.unit();
        let obj: &mut TextureObject = self.state.texture.image_object_mut(unit, it);
        if !it.proxy && obj.params.generate_mipmap && obj.params.base_level as usize == level {
            mipmap::generate(obj, it.face);
        }
        self.mark_dirty(Dirty::FRAGMENT);
    }

    /// Bytes of client memory a `glTexImage`/`glTexSubImage` of these sizes
    /// reads under the current unpack modes, or the error its format, type
    /// or sizes give (§3.6.4).
    pub fn unpack_size(&self, dims: u8, size: [i32; 3], format: GLenum, ty: GLenum) -> GlResult<usize> {
        let l = unpack::layout(size[0], size[1], size[2], format, ty, &self.state.pixel_store.unpack, dims == 3)?;
        Ok(l.size)
    }

    /// `glTexImage1D/2D/3D` (§3.8.1): `size` is width, height, depth as
    /// specified (border included; 1 on axes the target lacks); `data` is
    /// `None` for a NULL pointer (an image of zeros).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        internal_format: i32,
        size: [i32; 3],
        border: i32,
        format: GLenum,
        ty: GLenum,
        data: Option<&[u8]>,
    ) -> GlResult {
        let it = parse_image_target(target, dims, true)?;
        let l = unpack::layout(size[0], size[1], size[2], format, ty, &self.state.pixel_store.unpack, dims == 3)?;
        let spec = check_spec(dims, target, level, internal_format as GLenum, size, border, false)?;
        if (l.source == Source::Depth) != (spec.format.base == BaseFormat::DepthComponent) {
            return Err(GL_INVALID_OPERATION);
        }
        let unit = self.unit();
        if it.proxy {
            let mut img = spec.image();
            if !spec.supported {
                img = Image { dims, width: 0, height: 0, depth: 0, border: 0, internal_format: 0, ..img };
            }
            self.state.texture.image_object_mut(unit, it).faces[0][spec.level] = Some(img);
            return Ok(());
        }
        let fmt = spec.format;
        let mut texels = alloc_texels(spec.texel_count(), fmt.texel([0.0; 4]))?;
        if let Some(data) = data {
            let [w, h, _] = spec.stored.map(|s| s as usize);
            unpack::for_each_group(&l, spec.stored[0], spec.stored[1], spec.stored[2], data, &self.state.pixel_transfer, |i, j, k, v| {
                texels[(k * h + j) * w + i] = fmt.texel(v);
            })?;
        }
        let img = Image { texels, ..spec.image() };
        self.state.texture.image_object_mut(unit, it).faces[it.face][spec.level] = Some(img);
        self.after_image_change(it, spec.level);
        Ok(())
    }

    /// `glTexSubImage1D/2D/3D` (§3.8.2): replaces a region of an existing
    /// image (`GL_INVALID_OPERATION` if the level has none); `offset` may be
    /// negative down to `−border`. A NULL `data` changes nothing.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        offset: [i32; 3],
        size: [i32; 3],
        format: GLenum,
        ty: GLenum,
        data: Option<&[u8]>,
    ) -> GlResult {
        let it = parse_image_target(target, dims, false)?;
        let l = unpack::layout(size[0], size[1], size[2], format, ty, &self.state.pixel_store.unpack, dims == 3)?;
        let level = check_level(level, it.target)?;
        let unit = self.unit();
        let obj = self.state.texture.image_object_mut(unit, it);
        let img = obj.faces[it.face][level].as_mut().ok_or(GL_INVALID_OPERATION)?;
        let start = check_region(img, offset, size)?;
        if (l.source == Source::Depth) != (img.base == BaseFormat::DepthComponent) {
            return Err(GL_INVALID_OPERATION);
        }
        let Some(data) = data else { return Ok(()) };
        let fmt = InternalFormat::parse(img.internal_format).ok_or(GL_INVALID_OPERATION)?;
        let stored = img.stored_size();
        let texels = img.texels_mut();
        unpack::for_each_group(&l, size[0], size[1], size[2], data, &self.state.pixel_transfer, |i, j, k, v| {
            texels[index(stored, start[0] + i, start[1] + j, start[2] + k)] = fmt.texel(v);
        })?;
        self.after_image_change(it, level);
        Ok(())
    }

    /// The buffer a copy into a texture of `base` reads, or
    /// `GL_INVALID_OPERATION` when the drawable has none.
    fn copy_source(&self, base: BaseFormat) -> GlResult<GroupKind> {
        if base == BaseFormat::DepthComponent {
            self.framebuffer.depth.as_ref().map(|_| GroupKind::Depth).ok_or(GL_INVALID_OPERATION)
        } else {
            self.framebuffer.color.as_ref().map(|_| GroupKind::Color).ok_or(GL_INVALID_OPERATION)
        }
    }

    /// `glCopyTexImage1D/2D` (§3.8.2): an image from the framebuffer
    /// rectangle at window `(x, y)`, border included (its lower left pixel
    /// becomes texel (−b, −b)); colour as RGBA for colour formats, the
    /// depth buffer for depth formats (ARB_depth_texture).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        x: i32,
        y: i32,
        size: [i32; 2],
        border: i32,
    ) -> GlResult {
        let spec = check_spec(dims, target, level, internal_format, [size[0], size[1], 1], border, true)?;
        let source = self.copy_source(spec.format.base)?;
        self.flush()?;
        let fmt = spec.format;
        let [w, h, _] = spec.stored.map(|s| s as usize);
        let mut texels = alloc_texels(spec.texel_count(), fmt.texel([0.0; 4]))?;
        for j in 0..h {
            for i in 0..w {
                let px = self.read_transferred(source, x as i64 + i as i64, y as i64 + j as i64);
                texels[j * w + i] = fmt.texel(px.unwrap_or([0.0; 4]));
            }
        }
        let img = Image { texels, ..spec.image() };
        let unit = self.unit();
        self.state.texture.image_object_mut(unit, spec.it).faces[spec.it.face][spec.level] = Some(img);
        self.after_image_change(spec.it, spec.level);
        Ok(())
    }

    /// `glCopyTexSubImage1D/2D/3D` (§3.8.2): replaces a region of an
    /// existing image (of slice `offset[2]` for 3D) with the framebuffer
    /// rectangle at window `(x, y)`.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        offset: [i32; 3],
        x: i32,
        y: i32,
        size: [i32; 2],
    ) -> GlResult {
        let it = parse_image_target(target, dims, false)?;
        let level = check_level(level, it.target)?;
        let unit = self.unit();
        let img = self.state.texture.image_object(unit, it).image(it.face, level).ok_or(GL_INVALID_OPERATION)?;
        let region = [size[0], if dims >= 2 { size[1] } else { 1 }, 1];
        let start = check_region(img, offset, region)?;
        let (base, ifmt, stored) = (img.base, img.internal_format, img.stored_size());
        let fmt = InternalFormat::parse(ifmt).ok_or(GL_INVALID_OPERATION)?;
        let source = self.copy_source(base)?;
        self.flush()?;
        let [w, h] = [region[0] as usize, region[1] as usize];
        let mut values = Vec::new();
        values.try_reserve_exact(w * h).map_err(|_| GL_OUT_OF_MEMORY)?;
        for j in 0..h {
            for i in 0..w {
                values.push(self.read_transferred(source, x as i64 + i as i64, y as i64 + j as i64));
            }
        }
        let obj = self.state.texture.image_object_mut(unit, it);
        if let Some(img) = obj.faces[it.face][level].as_mut() {
            let texels = img.texels_mut();
            for j in 0..h {
                for i in 0..w {
                    if let Some(v) = values[j * w + i] {
                        texels[index(stored, start[0] + i, start[1] + j, start[2])] = fmt.texel(v);
                    }
                }
            }
        }
        self.after_image_change(it, level);
        Ok(())
    }

    /// Validates `glGetTexImage` (§6.1.4) and lays out the image it writes
    /// (`None`: the level has no image, nothing is written).
    fn get_tex_image_layout(
        &self,
        target: GLenum,
        level: i32,
        format: GLenum,
        ty: GLenum,
    ) -> GlResult<Option<(ImageTarget, usize, format::Layout)>> {
        let it = parse_image_target_any(target)?;
        let level = check_level(level, it.target)?;
        let element = Element::parse(ty).filter(|e| *e != Element::Bitmap).ok_or(GL_INVALID_ENUM)?;
        let source = match color_channels(format) {
            Some(c) => Source::Color(c),
            None if format == GL_DEPTH_COMPONENT => Source::Depth,
            None => return Err(GL_INVALID_ENUM),
        };
        check_type(element, source, format)?;
        let Some(img) = self.state.texture.image_object(self.unit(), it).image(it.face, level) else {
            return Ok(None);
        };
        if (source == Source::Depth) != (img.base == BaseFormat::DepthComponent) {
            return Err(GL_INVALID_OPERATION);
        }
        let [w, h, d] = img.stored_size();
        let l = format::layout(w, h, d, source, element, &self.state.pixel_store.pack, img.dims == 3)?;
        Ok(Some((it, level, l)))
    }

    /// Bytes `glGetTexImage` writes at most under the current pack modes
    /// (0 for a level without an image), or the error the call records.
    pub fn get_tex_image_size(&self, target: GLenum, level: i32, format: GLenum, ty: GLenum) -> GlResult<usize> {
        Ok(self.get_tex_image_layout(target, level, format, ty)?.map_or(0, |(_, _, l)| l.size))
    }

    /// `glGetTexImage` (§6.1.4) into `out` (at least
    /// [`get_tex_image_size`](Self::get_tex_image_size) bytes, else
    /// `GL_INVALID_OPERATION`): the whole image, border included, as table
    /// 6.1 gives R, G, B, A, packed as `glReadPixels` packs them.
    pub fn get_tex_image(&self, target: GLenum, level: i32, format: GLenum, ty: GLenum, out: &mut [u8]) -> GlResult {
        let Some((it, level, l)) = self.get_tex_image_layout(target, level, format, ty)? else { return Ok(()) };
        if out.len() < l.size {
            return Err(GL_INVALID_OPERATION);
        }
        let Some(img) = self.state.texture.image_object(self.unit(), it).image(it.face, level) else { return Ok(()) };
        let [w, h, d] = img.stored_size().map(|s| s as usize);
        let fmt = InternalFormat::parse(img.internal_format).ok_or(GL_INVALID_OPERATION)?;
        // Floats get the stored f32 itself; other types the exact fixed-point value.
        let exact = l.element != Element::Float;
        let mut c = [0.0; 4];
        for k in 0..d {
            for j in 0..h {
                for i in 0..w {
                    let t = img.texels[(k * h + j) * w + i];
                    let t = if exact { fmt.exact(t) } else { t.map(|c| c as f64) };
                    let rgba = texel_to_rgba(t, img.base);
                    let dst = &mut out[l.offset(i, j, k)..][..l.group];
                    match l.source {
                        Source::Color(channels) => {
                            components(rgba, channels, &mut c);
                            store_components(dst, &c[..channels.len()], l.element, l.swap);
                        }
                        _ => store_components(dst, &[clamp01(rgba[0])], l.element, l.swap),
                    }
                }
            }
        }
        Ok(())
    }
}

/// A non-proxy image target of any dimensionality (`glGetTexImage`).
pub(super) fn parse_image_target_any(target: GLenum) -> GlResult<ImageTarget> {
    match image_target(target) {
        Some((it, _)) if !it.proxy => Ok(it),
        _ => Err(GL_INVALID_ENUM),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;

    fn ctx() -> Context {
        Context::new(ContextConfig { format: GL_RGBA, depth_bits: 0, stencil_bits: 0, accum_bits: 0 })
    }

    fn bound(c: &Context, target: Target) -> &TextureObject {
        c.state.texture.bound(0, target)
    }

    #[test]
    fn eight_bit_formats_store_exactly_k_over_255() {
        let f = InternalFormat::parse(GL_RGBA8).unwrap();
        for k in 0..=255u32 {
            let v = k as f64 / 255.0;
            assert_eq!(f.texel([v, v, v, v]), [k as f32 / 255.0; 4]);
        }
        // Values between steps round to the nearest step.
        let f = InternalFormat::parse(GL_RGBA).unwrap();
        assert_eq!(f.texel([0.5, 0.1, 1.0 / 510.0 + 1e-9, 2.0])[..], [128.0 / 255.0, 26.0 / 255.0, 1.0 / 255.0, 1.0]);
        assert_eq!(InternalFormat::parse(3).unwrap().texel([0.5; 4])[0], 128.0 / 255.0);
    }

    #[test]
    fn sized_formats_quantise_to_their_bits() {
        let f = InternalFormat::parse(GL_RGB5_A1).unwrap();
        assert_eq!(f.texel([0.5, 1.0, 0.0, 0.4]), [16.0 / 31.0, 1.0, 0.0, 0.0]);
        assert_eq!(f.texel([0.0, 0.0, 0.0, 0.6])[3], 1.0);
        let f = InternalFormat::parse(GL_INTENSITY16).unwrap();
        assert_eq!(f.texel([0.5, 0.0, 0.0, 0.0])[0], 32768.0 / 65535.0);
        let f = InternalFormat::parse(GL_R3_G3_B2).unwrap();
        assert_eq!(f.texel([1.0, 0.5, 0.5, 0.0]), [1.0, 4.0 / 7.0, 2.0 / 3.0, 1.0]);
        assert_eq!(InternalFormat::parse(GL_DEPTH_COMPONENT16).unwrap().texel([0.5, 0.0, 0.0, 0.0])[0], 32768.0 / 65535.0);
    }

    #[test]
    fn base_formats_keep_the_components_of_table_3_15() {
        let rgba = [0.2, 0.4, 0.6, 0.8];
        let q = |v: f64| quantize(v, 8);
        let t = |f: GLenum| InternalFormat::parse(f).unwrap().texel(rgba);
        assert_eq!(t(GL_ALPHA), [0.0, 0.0, 0.0, q(0.8)]);
        assert_eq!(t(GL_LUMINANCE), [q(0.2), 0.0, 0.0, 1.0]);
        assert_eq!(t(GL_LUMINANCE_ALPHA), [q(0.2), 0.0, 0.0, q(0.8)]);
        assert_eq!(t(GL_INTENSITY), [q(0.2), 0.0, 0.0, 1.0]);
        assert_eq!(t(GL_RGB), [q(0.2), q(0.4), q(0.6), 1.0]);
        assert_eq!(t(GL_RGBA), [q(0.2), q(0.4), q(0.6), q(0.8)]);
        // Clamped first.
        assert_eq!(InternalFormat::parse(GL_RGBA).unwrap().texel([-1.0, 2.0, f64::NAN, 0.0]), [0.0, 1.0, 0.0, 0.0]);
    }

    #[test]
    fn component_sizes_follow_the_base_format() {
        let s = |f: GLenum| InternalFormat::parse(f).unwrap().component_sizes();
        assert_eq!(s(GL_RGB5_A1), [5, 5, 5, 1, 0, 0, 0]);
        assert_eq!(s(GL_RGB), [8, 8, 8, 0, 0, 0, 0]);
        assert_eq!(s(GL_LUMINANCE12_ALPHA4), [0, 0, 0, 4, 12, 0, 0]);
        assert_eq!(s(GL_INTENSITY16), [0, 0, 0, 0, 0, 16, 0]);
        assert_eq!(s(GL_ALPHA4), [0, 0, 0, 4, 0, 0, 0]);
        assert_eq!(s(GL_DEPTH_COMPONENT), [0, 0, 0, 0, 0, 0, 24]);
        assert_eq!(InternalFormat::parse(GL_BGRA), None);
        assert_eq!(InternalFormat::parse(5), None);
        assert_eq!(InternalFormat::parse(GL_COLOR_INDEX), None);
    }

    #[test]
    fn tex_image_stores_rows_bottom_up_with_the_border_first() {
        let mut c = ctx();
        c.state.pixel_store.unpack.alignment = 1;
        // 4×3 stored with border 1: interior 2×1.
        let data: Vec<u8> = (0..12).collect();
        c.tex_image(2, GL_TEXTURE_2D, 0, GL_LUMINANCE as i32, [4, 3, 1], 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, Some(&data)).unwrap();
        let img = bound(&c, Target::T2D).image(0, 0).unwrap();
        assert_eq!((img.width, img.height, img.depth, img.border), (2, 1, 1, 1));
        assert_eq!(img.texel(-1, -1, 0)[0], 0.0);
        assert_eq!(img.texel(0, 0, 0)[0], 5.0 / 255.0);
        assert_eq!(img.texel(2, 1, 0)[0], 11.0 / 255.0);
    }

    #[test]
    fn tex_image_errors() {
        let mut c = ctx();
        let t = |c: &mut Context, dims, target, level, ifmt: i32, size, border, format, ty| {
            c.tex_image(dims, target, level, ifmt, size, border, format, ty, None)
        };
        let rgba = GL_RGBA as i32;
        assert_eq!(t(&mut c, 2, GL_TEXTURE_1D, 0, rgba, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_CUBE_MAP, 0, rgba, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [1, 1, 1], 0, GL_RGBA, GL_DOUBLE), Err(GL_INVALID_ENUM));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [1, 1, 1], 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, 5, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, -1, rgba, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 13, rgba, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 3, GL_TEXTURE_3D, 9, rgba, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [1, 1, 1], 2, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [-1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [1, 1, 1], 1, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [4097, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 1, rgba, [2049, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, rgba, [2, 4, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5), Err(GL_INVALID_OPERATION));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [1, 1, 1], 0, GL_DEPTH_COMPONENT, GL_FLOAT), Err(GL_INVALID_OPERATION));
        let depth = GL_DEPTH_COMPONENT as i32;
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, depth, [1, 1, 1], 0, GL_RGBA, GL_FLOAT), Err(GL_INVALID_OPERATION));
        assert_eq!(t(&mut c, 3, GL_TEXTURE_3D, 0, depth, [1, 1, 1], 0, GL_DEPTH_COMPONENT, GL_FLOAT), Err(GL_INVALID_OPERATION));
        assert!(bound(&c, Target::T2D).image(0, 0).is_none());
        // Non-power-of-two sizes are accepted, and colour indices convert.
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [3, 5, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE), Ok(()));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, rgba, [3, 5, 1], 0, GL_COLOR_INDEX, GL_BITMAP), Ok(()));
        assert_eq!(t(&mut c, 2, GL_TEXTURE_2D, 0, depth, [3, 5, 1], 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT), Ok(()));
    }

    #[test]
    fn proxies_record_level_state_without_texels_and_zero_when_too_large() {
        let mut c = ctx();
        c.tex_image(2, GL_PROXY_TEXTURE_2D, 0, GL_RGB5_A1 as i32, [64, 32, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE, None).unwrap();
        let p = c.state.texture.proxies[Target::T2D.index()].image(0, 0).unwrap();
        assert_eq!((p.width, p.height, p.internal_format), (64, 32, GL_RGB5_A1));
        assert!(p.texels.is_empty());
        assert!(bound(&c, Target::T2D).image(0, 0).is_none());
        c.tex_image(2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA as i32, [8192, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE, None).unwrap();
        let p = c.state.texture.proxies[Target::T2D.index()].image(0, 0).unwrap();
        assert_eq!((p.width, p.height, p.internal_format), (0, 0, 0));
        assert_eq!(c.get_tex_level_parameter(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH).unwrap().values(), [0.0]);
        assert_eq!(c.get_tex_level_parameter(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT).unwrap().values(), [0.0]);
    }

    #[test]
    fn sub_image_replaces_a_region_and_checks_it() {
        let mut c = ctx();
        assert_eq!(
            c.tex_sub_image(2, GL_TEXTURE_2D, 0, [0; 3], [1, 1, 1], GL_RGBA, GL_UNSIGNED_BYTE, Some(&[0; 4])),
            Err(GL_INVALID_OPERATION)
        );
        c.tex_image(2, GL_TEXTURE_2D, 0, GL_RGBA as i32, [4, 4, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE, None).unwrap();
        let px = [255u8, 0, 0, 255, 0, 255, 0, 255];
        c.tex_sub_image(2, GL_TEXTURE_2D, 0, [2, 3, 0], [2, 1, 1], GL_RGBA, GL_UNSIGNED_BYTE, Some(&px)).unwrap();
        let img = bound(&c, Target::T2D).image(0, 0).unwrap();
        assert_eq!(img.texel(2, 3, 0), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(img.texel(3, 3, 0), [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(img.texel(1, 3, 0), [0.0; 4]);
        let sub = |c: &mut Context, off: [i32; 3], size: [i32; 3]| {
            c.tex_sub_image(2, GL_TEXTURE_2D, 0, off, size, GL_RGBA, GL_UNSIGNED_BYTE, Some(&[0; 64]))
        };
        assert_eq!(sub(&mut c, [3, 0, 0], [2, 1, 1]), Err(GL_INVALID_VALUE));
        assert_eq!(sub(&mut c, [-1, 0, 0], [1, 1, 1]), Err(GL_INVALID_VALUE));
        assert_eq!(sub(&mut c, [0, 0, 0], [-1, 1, 1]), Err(GL_INVALID_VALUE));
        assert_eq!(sub(&mut c, [0, 4, 0], [1, 1, 1]), Err(GL_INVALID_VALUE));
        assert_eq!(sub(&mut c, [4, 4, 0], [0, 0, 1]), Ok(()));
        assert_eq!(
            c.tex_sub_image(2, GL_TEXTURE_2D, 0, [0; 3], [1, 1, 1], GL_DEPTH_COMPONENT, GL_FLOAT, Some(&[0; 4])),
            Err(GL_INVALID_OPERATION)
        );
        assert_eq!(
            c.tex_sub_image(2, GL_PROXY_TEXTURE_2D, 0, [0; 3], [1, 1, 1], GL_RGBA, GL_UNSIGNED_BYTE, None),
            Err(GL_INVALID_ENUM)
        );
    }

    #[test]
    fn copy_without_a_colour_buffer_is_invalid_operation() {
        let mut c = ctx();
        assert_eq!(c.copy_tex_image(2, GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, [1, 1], 0), Err(GL_INVALID_OPERATION));
        assert_eq!(c.copy_tex_image(2, GL_TEXTURE_2D, 0, 4, 0, 0, [1, 1], 0), Err(GL_INVALID_VALUE));
        assert_eq!(c.copy_tex_image(2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, [1, 1], 0), Err(GL_INVALID_ENUM));
    }

    #[test]
    fn get_tex_image_applies_table_6_1() {
        let mut c = ctx();
        c.state.pixel_store.unpack.alignment = 1;
        c.state.pixel_store.pack.alignment = 1;
        c.tex_image(1, GL_TEXTURE_1D, 0, GL_LUMINANCE_ALPHA as i32, [2, 1, 1], 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, Some(&[10, 20, 30, 40]))
            .unwrap();
        let n = c.get_tex_image_size(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE).unwrap();
        let mut out = vec![0u8; n];
        c.get_tex_image(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, &mut out).unwrap();
        assert_eq!(out, [10, 0, 0, 20, 30, 0, 0, 40]);
        assert_eq!(c.get_tex_image_size(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE), Ok(0));
        assert_eq!(c.get_tex_image_size(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_FLOAT), Err(GL_INVALID_OPERATION));
        assert_eq!(c.get_tex_image_size(GL_TEXTURE_1D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(c.get_tex_image_size(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(c.get_tex_image_size(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
    }
}
