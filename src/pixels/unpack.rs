//! Unpacking client images (GL 1.5 §3.6.4–3.6.5 as used by §3.8.1): the
//! groups of a `glTexImage`/`glTexSubImage` image read from client memory
//! as RGBA (or depth) values.
//!
//! Takes: a format, a type, sizes, the unpack pixel-store modes and the
//! client's bytes. Hands on: one value per group, in image order (`i`
//! fastest, then rows `j`, then images `k`), as `[f64; 4]`: colours as
//! R, G, B, A, depth in the first component. Reads: nothing but its
//! arguments (the caller passes `state.pixel_store.unpack`).
//!
//! * Elements are read in the machine's byte order, reversed per element
//!   with `UNPACK_SWAP_BYTES` (a packed type's group is one element).
//! * Unsigned and signed integers convert to floating point by table 2.9
//!   (`c/(2ᵇ − 1)` and `(2c + 1)/(2ᵇ − 1)`), packed fields by their own
//!   width (table 3.8); floats are taken as they are. Values are not
//!   clamped here: §3.8.1 clamps them when they become texels.
//! * "Conversion to RGB" and "Final expansion to RGBA" (§3.6.5): luminance
//!   is copied to R, G and B; missing R, G, B are 0 and a missing A is 1.
//! * `COLOR_INDEX` groups (and `BITMAP` bits, most significant bit first
//!   unless `UNPACK_LSB_FIRST`) are indices converted to RGBA by the
//!   index-to-RGBA maps (§3.6.5, "Conversion to RGBA values"). softgl has
//!   no `glPixelMap` yet, so the maps keep their initial state (one entry,
//!   0.0) and every index becomes (0, 0, 0, 0), as the spec then says.
//! * Pixel-transfer scale and bias are identity (their initial values).

use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::pixel_store::PixelStoreModes;
use crate::state::pixel_transfer::PixelTransferState;
use crate::state::GlResult;

use super::format::{self, check_type, color_channels, Channel, Element, Layout, Source};

/// The format and type of an image upload (§3.8.1): every format of
/// table 3.6 but `STENCIL_INDEX` (`GL_INVALID_ENUM`), and the checks of
/// [`format::check_type`].
pub fn parse(format: GLenum, ty: GLenum) -> GlResult<(Source, Element)> {
    let element = Element::parse(ty).ok_or(GL_INVALID_ENUM)?;
    let source = match color_channels(format) {
        Some(channels) => Source::Color(channels),
        None => match format {
            GL_DEPTH_COMPONENT => Source::Depth,
            GL_COLOR_INDEX => Source::Index,
            _ => return Err(GL_INVALID_ENUM),
        },
    };
    check_type(element, source, format)?;
    Ok((source, element))
}

/// The client layout of a `width × height × depth` upload (see [`parse`]
/// and [`format::layout`]).
pub fn layout(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    ty: GLenum,
    modes: &PixelStoreModes,
    three_d: bool,
) -> GlResult<Layout> {
    let (source, element) = parse(format, ty)?;
    format::layout(width, height, depth, source, element, modes, three_d)
}

/// One element's bytes in machine order, reversed if `swap`.
#[inline]
fn take<const N: usize>(src: &[u8], swap: bool) -> [u8; N] {
    let mut b = [0u8; N];
    b.copy_from_slice(&src[..N]);
    if swap {
        b.reverse();
    }
    b
}

const U32_MAX: f64 = u32::MAX as f64;

/// Element `k` of a group, converted to floating point by table 2.9.
#[inline]
fn element_value(src: &[u8], element: Element, k: usize, swap: bool) -> f64 {
    let at = &src[k * element.bytes()..];
    match element {
        Element::UByte => at[0] as f64 / 255.0,
        Element::Byte => (2.0 * (at[0] as i8) as f64 + 1.0) / 255.0,
        Element::UShort => u16::from_ne_bytes(take(at, swap)) as f64 / 65535.0,
        Element::Short => (2.0 * i16::from_ne_bytes(take(at, swap)) as f64 + 1.0) / 65535.0,
        Element::UInt => u32::from_ne_bytes(take(at, swap)) as f64 / U32_MAX,
        Element::Int => (2.0 * i32::from_ne_bytes(take(at, swap)) as f64 + 1.0) / U32_MAX,
        Element::Float => f32::from_ne_bytes(take(at, swap)) as f64,
        Element::Bitmap | Element::Packed(_) => 0.0,
    }
}

/// A packed group's fields in component order, each `c/(2ᴺ − 1)` (table 3.8).
#[inline]
fn packed_values(src: &[u8], p: &format::Packed, swap: bool) -> [f64; 4] {
    let v: u32 = match p.bytes {
        1 => src[0] as u32,
        2 => u16::from_ne_bytes(take(src, swap)) as u32,
        _ => u32::from_ne_bytes(take(src, swap)),
    };
    let total: u32 = p.widths[..p.count].iter().sum();
    let mut out = [0.0; 4];
    let mut shift = if p.rev { 0 } else { total };
    for (o, &bits) in out.iter_mut().zip(&p.widths[..p.count]) {
        if !p.rev {
            shift -= bits;
        }
        let mask = (1u32 << bits) - 1;
        *o = ((v >> shift) & mask) as f64 / mask as f64;
        if p.rev {
            shift += bits;
        }
    }
    out
}

/// An index element as an integer (floats: their integer part, saturated).
#[inline]
/// An index element as a real (a float index keeps its fraction, §3.6.5).
fn index_value(src: &[u8], element: Element, swap: bool) -> f64 {
    match element {
        Element::UByte => src[0] as f64,
        Element::Byte => src[0] as i8 as f64,
        Element::UShort => u16::from_ne_bytes(take(src, swap)) as f64,
        Element::Short => i16::from_ne_bytes(take(src, swap)) as f64,
        Element::UInt => u32::from_ne_bytes(take(src, swap)) as f64,
        Element::Int => i32::from_ne_bytes(take(src, swap)) as f64,
        Element::Float => f32::from_ne_bytes(take(src, swap)) as f64,
        Element::Bitmap | Element::Packed(_) => 0.0,
    }
}

/// An index group after the pixel-transfer operations: a colour index
/// becomes RGBA through the index-to-RGBA maps; a stencil index stays an
/// index, in the first component.
#[inline]
fn transfer_index(source: Source, index: f64, t: &PixelTransferState) -> [f64; 4] {
    match source {
        Source::Stencil => [t.stencil(index), 0.0, 0.0, 0.0],
        _ => t.index_to_rgba(index),
    }
}

/// The group's colour components completed to RGBA (§3.6.5).
#[inline]
fn complete_rgba(values: &[f64; 4], channels: &[Channel]) -> [f64; 4] {
    let mut rgba = [0.0, 0.0, 0.0, 1.0];
    for (v, ch) in values.iter().zip(channels) {
        match ch {
            Channel::R => rgba[0] = *v,
            Channel::G => rgba[1] = *v,
            Channel::B => rgba[2] = *v,
            Channel::A => rgba[3] = *v,
            Channel::L => {
                rgba[0] = *v;
                rgba[1] = *v;
                rgba[2] = *v;
            }
        }
    }
    rgba
}

/// Calls `f(i, j, k, value)` for every group of a `width × height × depth`
/// image laid out by `l` in `data`, which holds at least `l.size` bytes
/// (a shorter slice is `GL_INVALID_OPERATION` and nothing is read).
/// `value` has been through the pixel-transfer operations `t` (§3.6.5):
/// an RGBA colour, unclamped; a depth in the first component; a colour
/// index as the RGBA its maps give; a stencil index in the first
/// component.
pub fn for_each_group(
    l: &Layout,
    width: i32,
    height: i32,
    depth: i32,
    data: &[u8],
    t: &PixelTransferState,
    mut f: impl FnMut(usize, usize, usize, [f64; 4]),
) -> GlResult {
    if data.len() < l.size {
        return Err(GL_INVALID_OPERATION);
    }
    if l.size == 0 {
        return Ok(());
    }
    let (w, h, d) = (width as usize, height as usize, depth as usize);
    for k in 0..d {
        for j in 0..h {
            if l.element == Element::Bitmap {
                let row = &data[l.offset(0, j, k)..];
                for i in 0..w {
                    let bit = l.skip_bits + i;
                    let mask = if l.lsb_first { 1u8 << (bit % 8) } else { 0x80u8 >> (bit % 8) };
                    let index = (row[bit / 8] & mask != 0) as u8 as f64;
                    f(i, j, k, transfer_index(l.source, index, t));
                }
                continue;
            }
            for i in 0..w {
                let src = &data[l.offset(i, j, k)..][..l.group];
                let value = match (l.source, l.element) {
                    (Source::Index | Source::Stencil, e) => transfer_index(l.source, index_value(src, e, l.swap), t),
                    (Source::Color(channels), Element::Packed(p)) => {
                        t.color(complete_rgba(&packed_values(src, &p, l.swap), channels))
                    }
                    (Source::Color(channels), e) => {
                        let mut v = [0.0; 4];
                        for (kk, o) in v.iter_mut().enumerate().take(channels.len()) {
                            *o = element_value(src, e, kk, l.swap);
                        }
                        t.color(complete_rgba(&v, channels))
                    }
                    (Source::Depth, e) => [t.depth(element_value(src, e, 0, l.swap)), 0.0, 0.0, 0.0],
                };
                f(i, j, k, value);
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn modes() -> PixelStoreModes {
        PixelStoreModes::default()
    }

    /// Every group of a 2D image, in image order.
    fn unpack(w: i32, h: i32, format: GLenum, ty: GLenum, m: &PixelStoreModes, data: &[u8]) -> Vec<[f64; 4]> {
        let l = layout(w, h, 1, format, ty, m, false).unwrap();
        let mut out = Vec::new();
        for_each_group(&l, w, h, 1, data, &Default::default(), |_, _, _, v| out.push(v)).unwrap();
        out
    }

    fn one(format: GLenum, ty: GLenum, data: &[u8]) -> [f64; 4] {
        unpack(1, 1, format, ty, &modes(), data)[0]
    }

    #[test]
    fn unsigned_and_signed_types_follow_table_2_9() {
        assert_eq!(one(GL_RED, GL_UNSIGNED_BYTE, &[51]), [0.2, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_ALPHA, GL_BYTE, &[127]), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_ALPHA, GL_BYTE, &[0x80]), [0.0, 0.0, 0.0, -1.0]);
        assert_eq!(one(GL_GREEN, GL_BYTE, &[0])[1], 1.0 / 255.0);
        assert_eq!(one(GL_BLUE, GL_UNSIGNED_SHORT, &65535u16.to_ne_bytes())[2], 1.0);
        assert_eq!(one(GL_BLUE, GL_UNSIGNED_SHORT, &257u16.to_ne_bytes())[2], 257.0 / 65535.0);
        assert_eq!(one(GL_RED, GL_SHORT, &(-32768i16).to_ne_bytes())[0], -1.0);
        assert_eq!(one(GL_RED, GL_SHORT, &32767i16.to_ne_bytes())[0], 1.0);
        assert_eq!(one(GL_RED, GL_UNSIGNED_INT, &u32::MAX.to_ne_bytes())[0], 1.0);
        assert_eq!(one(GL_RED, GL_UNSIGNED_INT, &0x8000_0000u32.to_ne_bytes())[0], 2147483648.0 / U32_MAX);
        assert_eq!(one(GL_RED, GL_INT, &i32::MAX.to_ne_bytes())[0], 1.0);
        assert_eq!(one(GL_RED, GL_INT, &i32::MIN.to_ne_bytes())[0], -1.0);
        assert_eq!(one(GL_RED, GL_FLOAT, &1.5f32.to_ne_bytes())[0], 1.5);
    }

    #[test]
    fn formats_place_components_and_complete_rgba() {
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_BYTE, &[255, 0, 51, 102]), [1.0, 0.0, 0.2, 0.4]);
        assert_eq!(one(GL_BGRA, GL_UNSIGNED_BYTE, &[255, 0, 51, 102]), [0.2, 0.0, 1.0, 0.4]);
        assert_eq!(one(GL_BGR, GL_UNSIGNED_BYTE, &[255, 0, 51]), [0.2, 0.0, 1.0, 1.0]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_BYTE, &[255, 0, 51]), [1.0, 0.0, 0.2, 1.0]);
        assert_eq!(one(GL_LUMINANCE, GL_UNSIGNED_BYTE, &[51]), [0.2, 0.2, 0.2, 1.0]);
        assert_eq!(one(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, &[51, 0]), [0.2, 0.2, 0.2, 0.0]);
        assert_eq!(one(GL_ALPHA, GL_UNSIGNED_BYTE, &[51]), [0.0, 0.0, 0.0, 0.2]);
        assert_eq!(one(GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &65535u16.to_ne_bytes())[0], 1.0);
        assert_eq!(one(GL_DEPTH_COMPONENT, GL_FLOAT, &0.25f32.to_ne_bytes())[0], 0.25);
    }

    #[test]
    fn packed_types_read_fields_from_the_most_significant_bits_or_reversed() {
        let v = |x: u16| x.to_ne_bytes();
        // 5_6_5: R in 15..11, G in 10..5, B in 4..0.
        assert_eq!(one(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &v(0xF800)), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &v(0x07E0)), [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, &v(0x001F)), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &[0xE0]), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &[0x03]), [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, &[0x07]), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &v(0x1234)), [1.0 / 15.0, 2.0 / 15.0, 3.0 / 15.0, 4.0 / 15.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, &v(0x1234)), [4.0 / 15.0, 3.0 / 15.0, 2.0 / 15.0, 1.0 / 15.0]);
        // BGRA: the first field is blue.
        assert_eq!(one(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, &v(0x1234)), [3.0 / 15.0, 2.0 / 15.0, 1.0 / 15.0, 4.0 / 15.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, &v(0x0001)), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &v(0x8000)), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &v(0x001F)), [1.0, 0.0, 0.0, 0.0]);
        let w = |x: u32| x.to_ne_bytes();
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &w(0xFF00_3366)), [1.0, 0.0, 0.2, 0.4]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &w(0xFF00_3366)), [0.4, 0.2, 0.0, 1.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &w(0xFFC0_0003)), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, &w(0xC000_03FF)), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, &w(0x0000_0001))[0], 1.0 / 1023.0);
    }

    #[test]
    fn swap_bytes_reverses_each_element() {
        let mut m = modes();
        m.swap_bytes = true;
        let ushort = unpack(1, 1, GL_RED, GL_UNSIGNED_SHORT, &m, &0x0102u16.to_ne_bytes());
        assert_eq!(ushort[0][0], 0x0201 as f64 / 65535.0);
        let mut reversed = 0.75f32.to_ne_bytes();
        reversed.reverse();
        assert_eq!(unpack(1, 1, GL_RED, GL_FLOAT, &m, &reversed)[0][0], 0.75);
        let packed = unpack(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &m, &0xF800u16.swap_bytes().to_ne_bytes());
        assert_eq!(packed[0], [1.0, 0.0, 0.0, 1.0]);
        let int = unpack(1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &m, &0xFF00_3366u32.swap_bytes().to_ne_bytes());
        assert_eq!(int[0], [1.0, 0.0, 0.2, 0.4]);
        // Bytes have nothing to swap.
        assert_eq!(unpack(1, 1, GL_RED, GL_UNSIGNED_BYTE, &m, &[51])[0][0], 0.2);
    }

    #[test]
    fn alignment_pads_rows() {
        // 3 RGB bytes per row, aligned to 4: one padding byte per row.
        let data = [255, 0, 0, 9, 0, 255, 0, 9];
        let px = unpack(1, 2, GL_RGB, GL_UNSIGNED_BYTE, &modes(), &data);
        assert_eq!(px, vec![[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]]);
        let mut m = modes();
        m.alignment = 1;
        let px = unpack(1, 2, GL_RGB, GL_UNSIGNED_BYTE, &m, &data[..6]);
        assert_eq!(px[1], [9.0 / 255.0, 0.0, 1.0, 1.0]);
    }

    #[test]
    fn row_length_and_skips_select_a_sub_rectangle() {
        // A 4×3 luminance image, values 10·row + column; unpack the 2×2 at (1, 1).
        let data: Vec<u8> = (0..3).flat_map(|j| (0..4).map(move |i| (10 * j + i) as u8)).collect();
        let mut m = modes();
        m.alignment = 1;
        m.row_length = 4;
        m.skip_rows = 1;
        m.skip_pixels = 1;
        let px = unpack(2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, &m, &data);
        let got: Vec<u8> = px.iter().map(|v| (v[0] * 255.0).round() as u8).collect();
        assert_eq!(got, vec![11, 12, 21, 22]);
    }

    #[test]
    fn skip_images_and_image_height_select_slices() {
        let mut m = modes();
        m.alignment = 1;
        m.image_height = 3;
        m.skip_images = 1;
        // Slices of 3 rows of 1 byte; two slices wanted after skipping one: rows 0..2 of slices 1, 2.
        let data: Vec<u8> = (0..9).collect();
        let l = layout(1, 2, 2, GL_ALPHA, GL_UNSIGNED_BYTE, &m, true).unwrap();
        let mut got = Vec::new();
        for_each_group(&l, 1, 2, 2, &data, &Default::default(), |i, j, k, v| got.push((i, j, k, (v[3] * 255.0).round() as u8))).unwrap();
        assert_eq!(got, vec![(0, 0, 0, 3), (0, 1, 0, 4), (0, 0, 1, 6), (0, 1, 1, 7)]);
    }

    #[test]
    fn short_client_memory_is_refused_before_reading() {
        let l = layout(2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, &modes(), false).unwrap();
        let mut called = false;
        assert_eq!(for_each_group(&l, 2, 2, 1, &[0; 15], &Default::default(), |_, _, _, _| called = true), Err(GL_INVALID_OPERATION));
        assert!(!called);
    }

    #[test]
    fn colour_indices_map_through_the_initial_index_maps() {
        assert_eq!(one(GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &[7]), [0.0; 4]);
        let mut m = modes();
        m.alignment = 1;
        m.lsb_first = true;
        let px = unpack(9, 1, GL_COLOR_INDEX, GL_BITMAP, &m, &[0xFF, 0x01]);
        assert_eq!(px.len(), 9);
        assert!(px.iter().all(|v| *v == [0.0; 4]));
    }

    #[test]
    fn upload_formats_and_types_are_validated() {
        assert_eq!(parse(GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(parse(GL_RGBA, GL_DOUBLE), Err(GL_INVALID_ENUM));
        assert_eq!(parse(GL_INTENSITY, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(parse(GL_RGBA, GL_BITMAP), Err(GL_INVALID_ENUM));
        assert_eq!(parse(GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4), Err(GL_INVALID_OPERATION));
        assert_eq!(parse(GL_BGR, GL_UNSIGNED_SHORT_5_6_5), Err(GL_INVALID_OPERATION));
        assert_eq!(parse(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_8_8_8_8), Err(GL_INVALID_OPERATION));
        assert!(parse(GL_COLOR_INDEX, GL_BITMAP).is_ok());
        assert!(parse(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV).is_ok());
    }
}
