//! `glReadPixels` (GL 1.5 §4.3.2): framebuffer values packed into client
//! memory.
//!
//! Takes: a window rectangle, a format and a type, and the client's bytes.
//! Hands on: the packed pixels, laid out by the pack pixel-store modes
//! (§3.6.1, row and group placement as §3.6.4 describes for unpacking).
//! Reads: `state.pixel_store.pack`, `state.pixel_transfer` and the
//! framebuffer (colour, depth and stencil buffers); completes pending
//! rendering first.
//!
//! Colours are read as normalised RGBA; `LUMINANCE` is `R + G + B`
//! ("Conversion to L", §4.3.2); every component is clamped to [0, 1] and
//! converted by table 4.7 ([`unorm`], [`snorm`]); packed types store each
//! component in its bits with `(2ᴺ − 1)·f` (§4.3.2 and table 3.8). Stencil
//! indices are masked by table 4.6. Pixels outside the buffer are not
//! defined by the spec: their client bytes are left untouched.
//!
//! Each group goes through the pixel-transfer operations (§3.6.5, as
//! §4.3.2 orders: scale and bias, the colour maps, index shift, offset and
//! the stencil map) before that conversion; 8-bit reads copy bytes only
//! while the colour transfer is the identity.

use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::framebuffer::{ChannelType, ColorBuffer};
use crate::state::pixel_store::PixelStoreModes;
use crate::state::pixel_transfer::PixelTransferState;
use crate::state::GlResult;

use super::format::{self, check_type, color_channels, Channel, Element, Layout, Source};

/// `round(clamp(f, 0, 1) · (2ᵇ − 1))`: table 4.7 for an unsigned type of `bits`
/// bits, and the packed-type conversion for a field of `bits` bits.
#[inline]
pub fn unorm(f: f64, bits: u32) -> u64 {
    let max = ((1u64 << bits) - 1) as f64;
    let f = if f >= 1.0 {
        1.0
    } else if f > 0.0 {
        f
    } else {
        0.0
    };
    (f * max + 0.5) as u64
}

/// `round(((2ᵇ − 1)·f − 1) / 2)`: table 4.7 for a signed type of `bits` bits,
/// so that 1 maps to the largest and -1 to the smallest value; halves round
/// up (0 maps to 0). Saturates outside [-1, 1]; NaN maps to 0.
#[inline]
pub fn snorm(f: f64, bits: u32) -> i64 {
    let max = ((1u64 << bits) - 1) as f64;
    let v = ((max * f - 1.0) / 2.0 + 0.5).floor();
    let hi = (1i64 << (bits - 1)) - 1;
    let lo = -(1i64 << (bits - 1));
    if v.is_nan() {
        0
    } else {
        (v.max(lo as f64).min(hi as f64)) as i64
    }
}

fn parse_format(format: GLenum) -> GlResult<Source> {
    if let Some(channels) = color_channels(format) {
        return Ok(Source::Color(channels));
    }
    match format {
        GL_DEPTH_COMPONENT => Ok(Source::Depth),
        GL_STENCIL_INDEX => Ok(Source::Stencil),
        // Colour indices do not exist in an RGBA context (§4.3.2).
        GL_COLOR_INDEX => Err(GL_INVALID_OPERATION),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// Validates a read and lays it out in client memory (§3.6.4, §4.3.2).
fn layout(
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    pack: &PixelStoreModes,
) -> GlResult<Layout> {
    if width < 0 || height < 0 {
        return Err(GL_INVALID_VALUE);
    }
    let element = Element::parse(ty).ok_or(GL_INVALID_ENUM)?;
    // Bitmaps hold indices only (§3.6.4).
    if element == Element::Bitmap && !matches!(format, GL_STENCIL_INDEX | GL_COLOR_INDEX) {
        return Err(GL_INVALID_ENUM);
    }
    let source = parse_format(format)?;
    check_type(element, source, format)?;
    format::layout(width, height, 1, source, element, pack, false)
}

/// Writes one element's native-endian bytes, swapped if `SWAP_BYTES`.
#[inline]
fn put<const N: usize>(dst: &mut [u8], bytes: [u8; N], swap: bool) {
    let mut b = bytes;
    if swap {
        b.reverse();
    }
    dst[..N].copy_from_slice(&b);
}

/// Stores `components` (already clamped where the type needs it) as one
/// group of `element`s (table 4.7).
pub(crate) fn store_components(dst: &mut [u8], components: &[f64], element: Element, swap: bool) {
    match element {
        Element::Packed(p) => {
            let total: u32 = p.widths[..p.count].iter().sum();
            let mut v = 0u32;
            let mut shift = if p.rev { 0 } else { total };
            for (c, &bits) in components.iter().zip(&p.widths[..p.count]) {
                let field = unorm(*c, bits) as u32;
                if p.rev {
                    v |= field << shift;
                    shift += bits;
                } else {
                    shift -= bits;
                    v |= field << shift;
                }
            }
            match p.bytes {
                1 => dst[0] = v as u8,
                2 => put(dst, (v as u16).to_ne_bytes(), swap),
                _ => put(dst, v.to_ne_bytes(), swap),
            }
        }
        _ => {
            let size = element.bytes();
            for (k, &c) in components.iter().enumerate() {
                let d = &mut dst[k * size..];
                match element {
                    Element::UByte => d[0] = unorm(c, 8) as u8,
                    Element::Byte => d[0] = snorm(clamp01(c), 8) as i8 as u8,
                    Element::UShort => put(d, (unorm(c, 16) as u16).to_ne_bytes(), swap),
                    Element::Short => put(d, (snorm(clamp01(c), 16) as i16).to_ne_bytes(), swap),
                    Element::UInt => put(d, (unorm(c, 32) as u32).to_ne_bytes(), swap),
                    Element::Int => put(d, (snorm(clamp01(c), 32) as i32).to_ne_bytes(), swap),
                    Element::Float => put(d, (clamp01(c) as f32).to_ne_bytes(), swap),
                    Element::Bitmap | Element::Packed(_) => {}
                }
            }
        }
    }
}

/// Stores a stencil index, masked by table 4.6 (floats take the value).
fn store_index(dst: &mut [u8], index: u32, element: Element, swap: bool) {
    match element {
        Element::UByte => dst[0] = index as u8,
        Element::Byte => dst[0] = (index & 0x7F) as u8,
        Element::UShort => put(dst, (index as u16).to_ne_bytes(), swap),
        Element::Short => put(dst, ((index & 0x7FFF) as u16).to_ne_bytes(), swap),
        Element::UInt => put(dst, index.to_ne_bytes(), swap),
        Element::Int => put(dst, (index & 0x7FFF_FFFF).to_ne_bytes(), swap),
        Element::Float => put(dst, (index as f32).to_ne_bytes(), swap),
        Element::Bitmap | Element::Packed(_) => {}
    }
}

#[inline]
fn clamp01(v: f64) -> f64 {
    crate::framebuffer::color::clamp01(v)
}

/// The clamped components of `format` for one normalised RGBA colour.
#[inline]
pub(crate) fn components(rgba: [f64; 4], channels: &[Channel], out: &mut [f64; 4]) {
    for (o, ch) in out.iter_mut().zip(channels) {
        *o = clamp01(match ch {
            Channel::R => rgba[0],
            Channel::G => rgba[1],
            Channel::B => rgba[2],
            Channel::A => rgba[3],
            Channel::L => rgba[0] + rgba[1] + rgba[2],
        });
    }
}

/// The window columns `[x0, x1)` of a row of `width` pixels from `x` that
/// lie within `0..limit`, as offsets from `x`.
fn clip_span(x: i32, width: i32, limit: i32) -> Option<(usize, usize)> {
    let lo = (x as i64).max(0);
    let hi = (x as i64 + width as i64).min(limit as i64);
    (lo < hi).then(|| ((lo - x as i64) as usize, (hi - x as i64) as usize))
}

impl Context {
    /// Bytes of client memory that `glReadPixels(.., width, height, format,
    /// ty, ..)` writes at most under the current pack modes, or the error the
    /// call records (`GL_INVALID_VALUE`, `GL_INVALID_ENUM`,
    /// `GL_INVALID_OPERATION`, §4.3.2).
    pub fn read_pixels_size(&self, width: i32, height: i32, format: GLenum, ty: GLenum) -> GlResult<usize> {
        let l = layout(width, height, format, ty, &self.state.pixel_store.pack)?;
        self.check_source(l.source)?;
        Ok(l.size)
    }

    /// `DEPTH_COMPONENT` and `STENCIL_INDEX` need the buffer (§4.3.2).
    fn check_source(&self, source: Source) -> GlResult {
        let missing = match source {
            Source::Depth => self.framebuffer.depth.is_none(),
            Source::Stencil => self.framebuffer.stencil.is_none(),
            Source::Color(_) | Source::Index => false,
        };
        if missing {
            Err(GL_INVALID_OPERATION)
        } else {
            Ok(())
        }
    }

    /// `glReadPixels` (§4.3.2) into `out`, which holds at least
    /// [`read_pixels_size`](Self::read_pixels_size) bytes (a shorter slice is
    /// `GL_INVALID_OPERATION`). Pixels outside the buffer are not written; with
    /// no colour buffer a colour read writes nothing.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        out: &mut [u8],
    ) -> GlResult {
        let l = layout(width, height, format, ty, &self.state.pixel_store.pack)?;
        self.check_source(l.source)?;
        if out.len() < l.size {
            return Err(GL_INVALID_OPERATION);
        }
        if l.size == 0 {
            return Ok(());
        }
        self.flush()?;
        crate::framebuffer::prefault::populate_if_untouched(&out[..l.size]);
        let fb = &self.framebuffer;
        let t = &self.state.pixel_transfer;
        match l.source {
            Source::Color(channels) => {
                if let Some(cb) = &fb.color {
                    read_color(cb, x, y, width, height, channels, &l, t, out);
                }
            }
            Source::Depth => {
                if let Some(db) = &fb.depth {
                    let max = db.max_value() as f64;
                    let fetch = |wx: i32, wy: i32| t.depth(db.data[db.index(wx, wy)] as f64 / max);
                    for_each_pixel(x, y, width, height, db.width, db.height, &l, out, |wx, wy, dst| {
                        store_components(dst, &[fetch(wx, wy)], l.element, l.swap)
                    });
                }
            }
            Source::Stencil => {
                if let Some(sb) = &fb.stencil {
                    // The transferred index's integer part, as two's complement
                    // bits that the type then masks.
                    let fetch = |wx: i32, wy: i32| {
                        let v = t.stencil(sb.data[sb.index(wx, wy)] as f64);
                        if v.is_finite() { v.floor() as i64 as u32 } else { 0 }
                    };
                    if l.element == Element::Bitmap {
                        read_bitmap(x, y, width, height, sb.width, sb.height, &l, out, fetch);
                    } else {
                        for_each_pixel(x, y, width, height, sb.width, sb.height, &l, out, |wx, wy, dst| {
                            store_index(dst, fetch(wx, wy), l.element, l.swap)
                        });
                    }
                }
            }
            Source::Index => {}
        }
        Ok(())
    }
}

/// Calls `f(wx, wy, group_bytes)` for every pixel of the rectangle that lies
/// within a `buf_w` × `buf_h` buffer.
#[allow(clippy::too_many_arguments)]
fn for_each_pixel(
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    buf_w: i32,
    buf_h: i32,
    l: &Layout,
    out: &mut [u8],
    mut f: impl FnMut(i32, i32, &mut [u8]),
) {
    let Some((i0, i1)) = clip_span(x, width, buf_w) else { return };
    let Some((j0, j1)) = clip_span(y, height, buf_h) else { return };
    for j in j0..j1 {
        let row = l.start + j * l.stride;
        let wy = y + j as i32;
        for i in i0..i1 {
            let at = row + i * l.group;
            f(x + i as i32, wy, &mut out[at..at + l.group]);
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn read_color(
    cb: &ColorBuffer,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    channels: &'static [Channel],
    l: &Layout,
    t: &PixelTransferState,
    out: &mut [u8],
) {
    let layout = cb.layout;
    let bpp = cb.bytes_per_pixel();
    let bytes_direct =
        cb.ty == ChannelType::U8 && l.element == Element::UByte && !channels.contains(&Channel::L) && t.is_identity_for_color();
    if !bytes_direct {
        let mut c = [0.0; 4];
        let n = channels.len();
        for_each_pixel(x, y, width, height, cb.width, cb.height, l, out, |wx, wy, dst| {
            components(t.color(cb.read(wx, wy)), channels, &mut c);
            store_components(dst, &c[..n], l.element, l.swap);
        });
        return;
    }
    // 8-bit buffer into unsigned bytes: the stored bytes are the values.
    // Byte offsets within a buffer pixel of each requested channel (None: alpha
    // without alpha bitplanes, which reads as 1).
    let mut offsets = [None; 4];
    for (o, ch) in offsets.iter_mut().zip(channels) {
        *o = match ch {
            Channel::R => Some(layout.rgba[0]),
            Channel::G => Some(layout.rgba[1]),
            Channel::B => Some(layout.rgba[2]),
            Channel::A => layout.has_alpha.then_some(layout.rgba[3]),
            Channel::L => None,
        };
    }
    let n = channels.len();
    let identical = n == layout.channels && offsets[..n].iter().enumerate().all(|(k, o)| *o == Some(k));
    let Some((i0, i1)) = clip_span(x, width, cb.width) else { return };
    let Some((j0, j1)) = clip_span(y, height, cb.height) else { return };
    for j in j0..j1 {
        let src = &cb.row(y + j as i32)[(x as i64 + i0 as i64) as usize * bpp..(x as i64 + i1 as i64) as usize * bpp];
        let dst = &mut out[l.start + j * l.stride + i0 * l.group..][..(i1 - i0) * l.group];
        if identical {
            dst.copy_from_slice(src);
            continue;
        }
        for (d, s) in dst.chunks_exact_mut(n).zip(src.chunks_exact(bpp)) {
            for (dk, o) in d.iter_mut().zip(&offsets[..n]) {
                *dk = o.map_or(255, |o| s[o]);
            }
        }
    }
}

/// `STENCIL_INDEX` as `BITMAP`: one bit per pixel, the index's lowest bit
/// (table 4.6), most significant bit first unless `PACK_LSB_FIRST`.
#[allow(clippy::too_many_arguments)]
fn read_bitmap(
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    buf_w: i32,
    buf_h: i32,
    l: &Layout,
    out: &mut [u8],
    fetch: impl Fn(i32, i32) -> u32,
) {
    let Some((i0, i1)) = clip_span(x, width, buf_w) else { return };
    let Some((j0, j1)) = clip_span(y, height, buf_h) else { return };
    for j in j0..j1 {
        let row = l.start + j * l.stride;
        for i in i0..i1 {
            let bit = l.skip_bits + i;
            let byte = &mut out[row + bit / 8];
            let mask = if l.lsb_first { 1u8 << (bit % 8) } else { 0x80u8 >> (bit % 8) };
            if fetch(x + i as i32, y + j as i32) & 1 != 0 {
                *byte |= mask;
            } else {
                *byte &= !mask;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pack() -> PixelStoreModes {
        PixelStoreModes::default()
    }

    #[test]
    fn unsigned_conversion_rounds_to_nearest() {
        assert_eq!(unorm(0.0, 8), 0);
        assert_eq!(unorm(1.0, 8), 255);
        assert_eq!(unorm(0.5, 8), 128);
        assert_eq!(unorm(2.0, 8), 255);
        assert_eq!(unorm(-1.0, 8), 0);
        assert_eq!(unorm(f64::NAN, 8), 0);
        assert_eq!(unorm(1.0, 32), u32::MAX as u64);
        assert_eq!(unorm(1.0, 1), 1);
        // Every 8-bit value survives normalisation and back.
        for c in 0..=255u64 {
            assert_eq!(unorm(c as f64 / 255.0, 8), c);
        }
        for c in (0..=65535u64).step_by(7) {
            assert_eq!(unorm(c as f64 / 65535.0, 16), c);
        }
    }

    #[test]
    fn signed_conversion_follows_table_4_7() {
        assert_eq!(snorm(1.0, 8), 127);
        assert_eq!(snorm(-1.0, 8), -128);
        assert_eq!(snorm(0.0, 8), 0);
        assert_eq!(snorm(1.0, 16), 32767);
        assert_eq!(snorm(1.0, 32), i32::MAX as i64);
        assert_eq!(snorm(-1.0, 32), i32::MIN as i64);
        // (255·0.5 − 1)/2 = 63.25
        assert_eq!(snorm(0.5, 8), 63);
        assert_eq!(snorm(f64::NAN, 8), 0);
        assert_eq!(snorm(5.0, 8), 127);
    }

    #[test]
    fn pack_size_tight_and_aligned() {
        let mut p = pack();
        p.alignment = 1;
        assert_eq!(layout(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &p).unwrap().size, 18);
        p.alignment = 4;
        // Rows of 9 bytes padded to 12: 12 + 9.
        let l = layout(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &p).unwrap();
        assert_eq!((l.stride, l.size), (12, 21));
        assert_eq!(layout(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, &p).unwrap().size, 24);
        p.alignment = 8;
        let l = layout(3, 2, GL_RGB, GL_FLOAT, &p).unwrap();
        assert_eq!((l.stride, l.size), (40, 76));
        // Elements wider than the alignment need no padding.
        p.alignment = 2;
        let l = layout(3, 2, GL_RED, GL_FLOAT, &p).unwrap();
        assert_eq!((l.stride, l.size), (12, 24));
        assert_eq!(layout(0, 5, GL_RGBA, GL_UNSIGNED_BYTE, &p).unwrap().size, 0);
        assert_eq!(layout(5, 0, GL_RGBA, GL_UNSIGNED_BYTE, &p).unwrap().size, 0);
    }

    #[test]
    fn pack_size_with_row_length_and_skips() {
        let mut p = pack();
        p.row_length = 10;
        p.skip_rows = 2;
        p.skip_pixels = 3;
        let l = layout(4, 3, GL_RGBA, GL_UNSIGNED_SHORT, &p).unwrap();
        assert_eq!(l.group, 8);
        assert_eq!(l.stride, 80);
        assert_eq!(l.start, 2 * 80 + 3 * 8);
        assert_eq!(l.size, l.start + 2 * 80 + 4 * 8);
    }

    #[test]
    fn pack_size_of_packed_types_counts_one_element_per_pixel() {
        let mut p = pack();
        p.alignment = 4;
        let l = layout(3, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p).unwrap();
        assert_eq!((l.group, l.stride, l.size), (2, 8, 14));
        let l = layout(3, 2, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &p).unwrap();
        assert_eq!((l.group, l.stride, l.size), (4, 12, 24));
    }

    #[test]
    fn pack_size_of_bitmaps() {
        let mut p = pack();
        p.alignment = 1;
        let l = layout(10, 3, GL_STENCIL_INDEX, GL_BITMAP, &p).unwrap();
        assert_eq!((l.stride, l.size), (2, 6));
        p.alignment = 4;
        p.skip_pixels = 7;
        let l = layout(10, 3, GL_STENCIL_INDEX, GL_BITMAP, &p).unwrap();
        assert_eq!((l.stride, l.size), (4, 4 + 4 + 3));
    }

    #[test]
    fn pack_size_overflow_is_an_error_not_a_panic() {
        let mut p = pack();
        p.row_length = i32::MAX;
        p.skip_rows = i32::MAX;
        assert_eq!(layout(i32::MAX, i32::MAX, GL_RGBA, GL_FLOAT, &p), Err(GL_INVALID_VALUE));
    }

    #[test]
    fn format_and_type_errors() {
        let p = pack();
        assert_eq!(layout(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &p), Err(GL_INVALID_VALUE));
        assert_eq!(layout(1, -1, GL_RGBA, GL_UNSIGNED_BYTE, &p), Err(GL_INVALID_VALUE));
        assert_eq!(layout(1, 1, 0x1234, GL_UNSIGNED_BYTE, &p), Err(GL_INVALID_ENUM));
        assert_eq!(layout(1, 1, GL_RGBA, 0x1234, &p), Err(GL_INVALID_ENUM));
        assert_eq!(layout(1, 1, GL_RGBA, GL_DOUBLE, &p), Err(GL_INVALID_ENUM));
        assert_eq!(layout(1, 1, GL_RGBA, GL_BITMAP, &p), Err(GL_INVALID_ENUM));
        assert_eq!(layout(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &p), Err(GL_INVALID_OPERATION));
        assert_eq!(layout(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, &p), Err(GL_INVALID_OPERATION));
        assert_eq!(layout(1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, &p), Err(GL_INVALID_OPERATION));
        assert_eq!(layout(1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE_3_3_2, &p), Err(GL_INVALID_OPERATION));
        assert_eq!(layout(1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_4_4_4_4, &p), Err(GL_INVALID_OPERATION));
        assert!(layout(1, 1, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &p).is_ok());
        assert!(layout(1, 1, GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, &p).is_ok());
    }

    #[test]
    fn luminance_is_the_clamped_sum_of_rgb() {
        let mut c = [0.0; 4];
        components([0.2, 0.3, 0.1, 0.7], &[Channel::L, Channel::A], &mut c);
        assert!((c[0] - 0.6).abs() < 1e-12 && c[1] == 0.7);
        components([0.5, 0.5, 0.5, 1.0], &[Channel::L], &mut c);
        assert_eq!(c[0], 1.0);
    }

    #[test]
    fn packed_fields_in_spec_order() {
        let mut d = [0u8; 4];
        // R=1, G=0, B=1 in 5_6_5: R in bits 15..11, B in 4..0.
        store_components(&mut d, &[1.0, 0.0, 1.0], Element::parse(GL_UNSIGNED_SHORT_5_6_5).unwrap(), false);
        assert_eq!(u16::from_ne_bytes([d[0], d[1]]), 0xF81F);
        store_components(&mut d, &[1.0, 0.0, 0.0], Element::parse(GL_UNSIGNED_SHORT_5_6_5_REV).unwrap(), false);
        assert_eq!(u16::from_ne_bytes([d[0], d[1]]), 0x001F);
        // First component in the top byte of 8_8_8_8, the bottom byte of _REV.
        let c = [0x11 as f64 / 255.0, 0x22 as f64 / 255.0, 0x33 as f64 / 255.0, 0x44 as f64 / 255.0];
        store_components(&mut d, &c, Element::parse(GL_UNSIGNED_INT_8_8_8_8).unwrap(), false);
        assert_eq!(u32::from_ne_bytes(d), 0x11223344);
        store_components(&mut d, &c, Element::parse(GL_UNSIGNED_INT_8_8_8_8_REV).unwrap(), false);
        assert_eq!(u32::from_ne_bytes(d), 0x44332211);
        store_components(&mut d, &[0.0, 0.0, 0.0, 1.0], Element::parse(GL_UNSIGNED_INT_10_10_10_2).unwrap(), false);
        assert_eq!(u32::from_ne_bytes(d), 0x3);
        store_components(&mut d, &[0.0, 0.0, 0.0, 1.0], Element::parse(GL_UNSIGNED_INT_2_10_10_10_REV).unwrap(), false);
        assert_eq!(u32::from_ne_bytes(d), 0xC000_0000);
        store_components(&mut d, &[0.0, 0.0, 0.0, 1.0], Element::parse(GL_UNSIGNED_SHORT_1_5_5_5_REV).unwrap(), false);
        assert_eq!(u16::from_ne_bytes([d[0], d[1]]), 0x8000);
        store_components(&mut d, &[1.0, 0.0, 0.0], Element::parse(GL_UNSIGNED_BYTE_3_3_2).unwrap(), false);
        assert_eq!(d[0], 0xE0);
        store_components(&mut d, &[1.0, 0.0, 0.0], Element::parse(GL_UNSIGNED_BYTE_2_3_3_REV).unwrap(), false);
        assert_eq!(d[0], 0x07);
    }

    #[test]
    fn swap_bytes_reverses_each_element() {
        let mut d = [0u8; 4];
        store_components(&mut d, &[1.0, 0.0], Element::UShort, true);
        assert_eq!(d, [0xFF, 0xFF, 0, 0]);
        store_components(&mut d, &[0x0102 as f64 / 65535.0], Element::UShort, true);
        assert_eq!(u16::from_ne_bytes([d[0], d[1]]), 0x0201);
        store_index(&mut d, 0x01020304, Element::UInt, true);
        assert_eq!(u32::from_ne_bytes(d), 0x04030201);
    }

    #[test]
    fn stencil_indices_are_masked_by_type() {
        let mut d = [0u8; 4];
        store_index(&mut d, 0xFF, Element::Byte, false);
        assert_eq!(d[0], 0x7F);
        store_index(&mut d, 0xFF, Element::UByte, false);
        assert_eq!(d[0], 0xFF);
        store_index(&mut d, 200, Element::Float, false);
        assert_eq!(f32::from_ne_bytes(d), 200.0);
    }

    use crate::context::ContextConfig;
    use crate::ffi::boundary::ExternalBuffer;
    use crate::framebuffer::{DepthBuffer, PixelLayout, StencilBuffer};

    /// A context drawing into `mem`: 3 × 2 pixels, pixel (x, y) of channel k
    /// holding `10·(y·3 + x) + k` (+1 so that no byte is 0).
    fn ctx_with(mem: &mut Vec<u8>, layout: PixelLayout, ty: ChannelType) -> Context {
        let (w, h) = (3, 2);
        let mut c = Context::new(ContextConfig { format: GL_RGBA, depth_bits: 0, stencil_bits: 0, accum_bits: 0 });
        let bpp = layout.channels * ty.bytes();
        mem.clear();
        mem.resize(w * h * bpp, 0);
        // SAFETY: `mem` outlives the context in every test and is not touched meanwhile.
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.unwrap();
        let mut cb = ColorBuffer::new(ext, w as i32, h as i32, layout, ty).unwrap();
        for y in 0..h as i32 {
            for x in 0..w as i32 {
                let base = 10 * (y * 3 + x) + 1;
                let rgba = [0, 1, 2, 3].map(|k| (base + k) as f64 / 255.0);
                cb.write(x, y, rgba, [true; 4]);
            }
        }
        c.framebuffer.width = w as i32;
        c.framebuffer.height = h as i32;
        c.framebuffer.color = Some(cb);
        c
    }

    fn expected(x: i32, y: i32, k: i32) -> u8 {
        (10 * (y * 3 + x) + 1 + k) as u8
    }

    #[test]
    fn rgba_bytes_of_an_rgba_buffer_are_a_copy() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U8);
        let n = c.read_pixels_size(3, 2, GL_RGBA, GL_UNSIGNED_BYTE).unwrap();
        assert_eq!(n, 24);
        let mut out = vec![0u8; n];
        c.read_pixels(0, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, &mut out).unwrap();
        drop(c);
        assert_eq!(out, mem);
    }

    #[test]
    fn formats_select_and_reorder_channels() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::BGRA, ChannelType::U8);
        let mut out = vec![0u8; 4];
        c.read_pixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut out).unwrap();
        assert_eq!(out, [0, 1, 2, 3].map(|k| expected(1, 1, k)));
        c.read_pixels(1, 1, 1, 1, GL_BGR, GL_UNSIGNED_BYTE, &mut out[..3]).unwrap();
        assert_eq!(out[..3], [2, 1, 0].map(|k| expected(1, 1, k)));
        c.read_pixels(2, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, &mut out[..1]).unwrap();
        assert_eq!(out[0], expected(2, 0, 3));
        // Floats: exactly the stored value over 255.
        let mut f = vec![0u8; 8];
        c.read_pixels(0, 1, 1, 1, GL_LUMINANCE_ALPHA, GL_FLOAT, &mut f).unwrap();
        let l = f32::from_ne_bytes([f[0], f[1], f[2], f[3]]);
        let a = f32::from_ne_bytes([f[4], f[5], f[6], f[7]]);
        let sum = (0..3).map(|k| expected(0, 1, k) as f64 / 255.0).sum::<f64>();
        assert_eq!((l, a), (sum as f32, expected(0, 1, 3) as f32 / 255.0));
    }

    #[test]
    fn alpha_reads_as_one_without_alpha_bitplanes() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGB, ChannelType::U8);
        let mut out = vec![0u8; 4];
        c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut out).unwrap();
        assert_eq!(out, [expected(0, 0, 0), expected(0, 0, 1), expected(0, 0, 2), 255]);
        let mut s = vec![0u8; 2];
        c.read_pixels(0, 0, 1, 1, GL_ALPHA, GL_SHORT, &mut s).unwrap();
        assert_eq!(i16::from_ne_bytes([s[0], s[1]]), 32767);
    }

    #[test]
    fn sixteen_bit_buffers_read_exactly_as_unsigned_shorts() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U16);
        let mut out = vec![0u8; 8];
        c.read_pixels(2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, &mut out).unwrap();
        let stored = c.framebuffer.color.as_ref().unwrap().row(1)[2 * 8..3 * 8].to_vec();
        assert_eq!(out, stored);
    }

    #[test]
    fn pixels_outside_the_buffer_are_left_untouched() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U8);
        c.state.pixel_store.pack.alignment = 1;
        let n = c.read_pixels_size(3, 3, GL_RGB, GL_UNSIGNED_BYTE).unwrap();
        let mut out = vec![0xAAu8; n];
        c.read_pixels(-1, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, &mut out).unwrap();
        for j in 0..3 {
            for i in 0..3 {
                let px = &out[(j * 3 + i) * 3..][..3];
                let (wx, wy) = (i as i32 - 1, j as i32);
                if wx < 0 || wy >= 2 {
                    assert_eq!(px, [0xAA; 3]);
                } else {
                    assert_eq!(px, [0, 1, 2].map(|k| expected(wx, wy, k)));
                }
            }
        }
    }

    #[test]
    fn pack_modes_place_rows_and_pixels() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U8);
        let p = &mut c.state.pixel_store.pack;
        p.row_length = 5;
        p.skip_rows = 1;
        p.skip_pixels = 2;
        p.alignment = 8;
        let n = c.read_pixels_size(2, 2, GL_RED, GL_UNSIGNED_BYTE).unwrap();
        // Rows of 5 bytes padded to 8; start at 8 + 2.
        assert_eq!(n, 10 + 8 + 2);
        let mut out = vec![0u8; n];
        c.read_pixels(1, 0, 2, 2, GL_RED, GL_UNSIGNED_BYTE, &mut out).unwrap();
        assert_eq!(out[10..12], [expected(1, 0, 0), expected(2, 0, 0)]);
        assert_eq!(out[18..20], [expected(1, 1, 0), expected(2, 1, 0)]);
        assert!(out[..10].iter().chain(&out[12..18]).all(|&b| b == 0));
    }

    #[test]
    fn packed_types_read_from_the_buffer() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U8);
        let mut out = vec![0u8; 4];
        c.read_pixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &mut out).unwrap();
        let v = u32::from_ne_bytes([out[0], out[1], out[2], out[3]]);
        let [r, g, b, a] = [0, 1, 2, 3].map(|k| expected(0, 0, k) as u32);
        assert_eq!(v, a << 24 | r << 16 | g << 8 | b);
        c.state.pixel_store.pack.swap_bytes = true;
        c.read_pixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &mut out).unwrap();
        assert_eq!(u32::from_ne_bytes([out[0], out[1], out[2], out[3]]), v.swap_bytes());
    }

    #[test]
    fn depth_and_stencil_need_their_buffers() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U8);
        let mut out = vec![0u8; 64];
        assert_eq!(c.read_pixels_size(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT), Err(GL_INVALID_OPERATION));
        assert_eq!(c.read_pixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut out), Err(GL_INVALID_OPERATION));

        let mut d = DepthBuffer::new(24, 3, 2);
        d.data = vec![0, 1, 0xFFFFFF, 0x800000, 0x123456, 7].into();
        c.framebuffer.depth = Some(d);
        let mut s = StencilBuffer::new(3, 2);
        s.data = vec![0, 1, 2, 3, 0xFF, 0x80].into();
        c.framebuffer.stencil = Some(s);

        c.read_pixels(0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &mut out[..12]).unwrap();
        let z: Vec<u32> = out[..12].chunks(4).map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]])).collect();
        assert_eq!(z, vec![0, unorm(1.0 / 16777215.0, 32) as u32, u32::MAX]);
        c.read_pixels(2, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &mut out[..4]).unwrap();
        assert_eq!(f32::from_ne_bytes([out[0], out[1], out[2], out[3]]), 1.0);
        c.read_pixels(2, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &mut out[..2]).unwrap();
        assert_eq!(u16::from_ne_bytes([out[0], out[1]]), 65535);

        out.fill(0xEE);
        c.read_pixels(0, 0, 3, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut out[..7]).unwrap();
        // Rows of 3 padded to 4; the padding is not written.
        assert_eq!(out[..7], [0, 1, 2, 0xEE, 3, 0xFF, 0x80]);
        c.read_pixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_BYTE, &mut out[..1]).unwrap();
        assert_eq!(out[0], 0x7F);
    }

    #[test]
    fn stencil_as_bitmap_sets_and_clears_bits() {
        let mut mem = Vec::new();
        let mut c = ctx_with(&mut mem, PixelLayout::RGBA, ChannelType::U8);
        let mut s = StencilBuffer::new(3, 2);
        s.data = vec![1, 0, 3, 0, 1, 1].into();
        c.framebuffer.stencil = Some(s);
        c.state.pixel_store.pack.alignment = 1;
        let mut out = vec![0x55u8; 2];
        c.read_pixels(0, 0, 3, 2, GL_STENCIL_INDEX, GL_BITMAP, &mut out).unwrap();
        // MSB first: row 0 = 1,0,1 → 101xxxxx; the other bits stay as they were (0x55).
        assert_eq!(out, [0b1011_0101, 0b0111_0101]);
        c.state.pixel_store.pack.lsb_first = true;
        let mut out = vec![0u8; 2];
        c.read_pixels(0, 0, 3, 2, GL_STENCIL_INDEX, GL_BITMAP, &mut out).unwrap();
        assert_eq!(out, [0b101, 0b110]);
    }

    #[test]
    fn no_color_buffer_reads_nothing() {
        let mut c = Context::new(ContextConfig { format: GL_RGBA, depth_bits: 0, stencil_bits: 0, accum_bits: 0 });
        let mut out = vec![9u8; 4];
        assert_eq!(c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut out), Ok(()));
        assert_eq!(out, [9; 4]);
        assert_eq!(c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut out[..3]), Err(GL_INVALID_OPERATION));
    }

    #[test]
    fn clip_span_keeps_inside_columns() {
        assert_eq!(clip_span(-2, 5, 10), Some((2, 5)));
        assert_eq!(clip_span(8, 5, 10), Some((0, 2)));
        assert_eq!(clip_span(10, 5, 10), None);
        assert_eq!(clip_span(-5, 5, 10), None);
        assert_eq!(clip_span(i32::MAX, i32::MAX, 10), None);
    }
}
