//! Rectangles of fragments from client memory (GL 1.5 §3.6.4, §3.7):
//! `glBitmap` and `glDrawPixels` at the current raster position, with
//! `glPixelZoom`; their fragments go through texturing and every
//! per-fragment operation like any other. Stencil images write the
//! stencil buffer instead (§4.3.1's stencil case of DrawPixels).
//!
//! Takes: unpacked, transferred images (`pixels::unpack`,
//! `pixels::transfer`; `glCopyPixels` hands on framebuffer groups the
//! same way) and the raster position. Hands on: spans to the fragment
//! stage.

use super::format::{check_type, Element, Layout, Source};
use super::unpack;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::fragment::texturing::TextureSetup;
use crate::fragment::{FragmentPipeline, FragmentSink, FragmentState, SPAN_MAX};
use crate::state::GlResult;
use crate::vertex::slot;

/// One row of fragments: window y, first x, and per fragment its colour
/// (normalised) and window z.
pub struct PixelRow {
    pub y: i32,
    pub x0: i32,
    pub pixels: Vec<([f32; 4], f64)>,
}

/// The window rows (or columns) whose centres lie in `[a, b)` (either order).
fn covered(a: f64, b: f64) -> std::ops::Range<i64> {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    ((lo - 0.5).ceil() as i64)..((hi - 0.5).ceil() as i64)
}

impl Context {
    /// Sends rows of fragments with the raster position's texture
    /// coordinates, secondary colour and distance to the fragment stage.
    fn draw_pixel_rows(&mut self, rows: &[PixelRow]) {
        self.validate();
        let Some(fs) = self.derived.fragment.clone() else { return };
        let textures = TextureSetup::new(&self.state.texture, self.state.hints.perspective_correction);
        let mut f: FragmentState = (*fs).clone();
        for r in textures.slots() {
            f.attr_mask.add(r);
        }
        let rect = self.derived.draw_rect;
        let scale = self.derived.color_scale.unwrap_or(1.0);
        let raster = self.state.current.raster.clone();
        let mut sink = FragmentPipeline::new(&mut self.framebuffer, &f, &textures);
        for row in rows {
            if row.y < rect.y0 || row.y >= rect.y1 {
                continue;
            }
            let mut i = 0usize;
            while i < row.pixels.len() {
                let x = row.x0 + i as i32;
                if x < rect.x0 {
                    i += (rect.x0 - x) as usize;
                    continue;
                }
                if x >= rect.x1 {
                    break;
                }
                let len = (row.pixels.len() - i).min(SPAN_MAX).min((rect.x1 - x) as usize);
                let span = sink.scratch();
                span.begin(x, row.y, len);
                for k in 0..len {
                    let (c, z) = row.pixels[i + k];
                    for ch in 0..4 {
                        span.attrs[slot::COLOR + ch][k] = c[ch] as f64 * scale;
                        span.attrs[slot::SECONDARY + ch][k] = raster.secondary[ch] as f64 * scale;
                    }
                    span.z[k] = z;
                    span.inv_w[k] = 1.0;
                    span.attrs[slot::FOG][k] = raster.distance as f64;
                    for (u, tc) in raster.tex_coords.iter().enumerate() {
                        for ch in 0..4 {
                            span.attrs[slot::TEX + 4 * u + ch][k] = tc[ch] as f64;
                        }
                    }
                }
                sink.flush_scratch();
                i += len;
            }
        }
        let samples = sink.samples_passed;
        self.state.queries.count(samples);
    }

    /// `glBitmap` (§3.7): a set bit makes a fragment of the raster colour at
    /// (⌊x_r − x_o⌋ + i, ⌊y_r − y_o⌋ + j); then the raster position moves by
    /// (x_move, y_move). With an invalid raster position nothing happens.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(&mut self, width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, data: Option<&[u8]>) -> GlResult {
        if width < 0 || height < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if !self.state.current.raster.valid {
            return Ok(());
        }
        let raster = self.state.current.raster.clone();
        let render = self.pixel_rectangle(GL_BITMAP_TOKEN);
        if let (Some(data), true) = (data, render && width > 0 && height > 0) {
            let l = unpack::layout(width, height, 1, GL_COLOR_INDEX, GL_BITMAP, &self.state.pixel_store.unpack, false)?;
            if data.len() < l.size {
                return Err(GL_INVALID_OPERATION);
            }
            let x0 = (raster.window[0] - xorig as f64).floor() as i32;
            let y0 = (raster.window[1] - yorig as f64).floor() as i32;
            let mut rows = Vec::new();
            for j in 0..height as usize {
                let row = &data[l.offset(0, j, 0)..];
                let bit = |i: usize| {
                    let b = l.skip_bits + i;
                    let mask = if l.lsb_first { 1u8 << (b % 8) } else { 0x80u8 >> (b % 8) };
                    row[b / 8] & mask != 0
                };
                let mut i = 0;
                while i < width as usize {
                    if !bit(i) {
                        i += 1;
                        continue;
                    }
                    let start = i;
                    while i < width as usize && bit(i) {
                        i += 1;
                    }
                    rows.push(PixelRow {
                        y: y0 + j as i32,
                        x0: x0 + start as i32,
                        pixels: vec![(raster.color, raster.window[2]); i - start],
                    });
                }
            }
            self.draw_pixel_rows(&rows);
        }
        let r = &mut self.state.current.raster;
        r.window[0] += xmove as f64;
        r.window[1] += ymove as f64;
        Ok(())
    }

    /// The client layout `glDrawPixels` reads: every format of table 3.6,
    /// `STENCIL_INDEX` included.
    fn draw_layout(&self, width: i32, height: i32, format: GLenum, ty: GLenum) -> GlResult<Layout> {
        if width < 0 || height < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let modes = &self.state.pixel_store.unpack;
        if format == GL_STENCIL_INDEX {
            let element = Element::parse(ty).ok_or(GL_INVALID_ENUM)?;
            check_type(element, Source::Stencil, format)?;
            return super::format::layout(width, height, 1, Source::Stencil, element, modes, false);
        }
        unpack::layout(width, height, 1, format, ty, modes, false)
    }

    /// The bytes `glDrawPixels` reads for these arguments.
    pub fn draw_pixels_size(&self, width: i32, height: i32, format: GLenum, ty: GLenum) -> GlResult<usize> {
        Ok(self.draw_layout(width, height, format, ty)?.size)
    }

    /// `glDrawPixels` (§3.6.4): the image unpacked and through the
    /// pixel-transfer operations, then drawn by [`Context::draw_groups`].
    /// `GL_INVALID_OPERATION` for a depth or stencil image without that
    /// buffer.
    pub fn draw_pixels(&mut self, width: i32, height: i32, format: GLenum, ty: GLenum, data: Option<&[u8]>) -> GlResult {
        let l = self.draw_layout(width, height, format, ty)?;
        let kind = match l.source {
            Source::Depth => GroupKind::Depth,
            Source::Stencil => GroupKind::Stencil,
            _ => GroupKind::Color,
        };
        if !kind.has_buffer_in(&self.framebuffer) {
            return Err(GL_INVALID_OPERATION);
        }
        if !self.pixel_rectangle(GL_DRAW_PIXEL_TOKEN) {
            return Ok(());
        }
        let (Some(data), true) = (data, self.state.current.raster.valid) else { return Ok(()) };
        let (w, h) = (width as usize, height as usize);
        let mut values = Vec::new();
        values.try_reserve_exact(w * h).map_err(|_| GL_OUT_OF_MEMORY)?;
        values.resize(w * h, [0.0f64; 4]);
        unpack::for_each_group(&l, width, height, 1, data, &self.state.pixel_transfer, |i, j, _, v| values[j * w + i] = v)?;
        self.draw_groups(0..w, 0..h, kind, |i, j| Some(values[j * w + i]));
        Ok(())
    }

    /// Draws the columns `cols` and rows `rows` of a rectangle of
    /// transferred groups at the raster position (§3.6.4): group (i, j)
    /// covers the window pixels whose
    /// centres lie in the zoomed rectangle [x_r + z_x·i, x_r + z_x·(i + 1))
    /// × [y_r + z_y·j, …). Colour groups make fragments of their colour at
    /// the raster z; depth groups fragments of the raster colour at their
    /// depth; both go through every fragment operation. Stencil groups
    /// write the stencil buffer directly, through only the pixel-ownership
    /// and scissor tests and the stencil write mask. A `None` group makes
    /// nothing.
    pub(crate) fn draw_groups(&mut self, cols: std::ops::Range<usize>, rows_of: std::ops::Range<usize>, kind: GroupKind, group: impl Fn(usize, usize) -> Option<[f64; 4]>) {
        let raster = self.state.current.raster.clone();
        let [zx, zy] = self.state.rasterization.pixel_zoom.map(|z| z as f64);
        // Only window pixels can take fragments: a huge zoom costs no more
        // than the window.
        let (fw, fh) = (self.framebuffer.width as i64, self.framebuffer.height as i64);
        let covered = |a: f64, b: f64, limit: i64| {
            let r = covered(a, b);
            r.start.max(0)..r.end.min(limit)
        };
        let mut rows = Vec::new();
        let mut stencil_writes: Vec<(i64, i64, u8)> = Vec::new();
        for j in rows_of {
            let ys = covered(raster.window[1] + zy * j as f64, raster.window[1] + zy * (j + 1) as f64, fh);
            for y in ys {
                // Consecutive pixels cover abutting column ranges; a negative
                // zoom runs them right to left, which sorting by x undoes.
                let mut frags: Vec<(i64, ([f32; 4], f64))> = Vec::new();
                for i in cols.clone() {
                    let Some(v) = group(i, j) else { continue };
                    let xs = covered(raster.window[0] + zx * i as f64, raster.window[0] + zx * (i + 1) as f64, fw);
                    if kind == GroupKind::Stencil {
                        stencil_writes.extend(xs.map(|x| (x, y, super::transfer::stencil_bits(v[0]))));
                        continue;
                    }
                    let frag = match kind {
                        GroupKind::Depth => (raster.color, v[0].clamp(0.0, 1.0)),
                        _ => (v.map(|c| c.clamp(0.0, 1.0) as f32), raster.window[2]),
                    };
                    frags.extend(xs.map(|x| (x, frag)));
                }
                frags.sort_by_key(|f| f.0);
                // One row per run of consecutive columns (a `None` group
                // leaves a gap).
                let mut start = 0;
                for k in 1..=frags.len() {
                    if k == frags.len() || frags[k].0 != frags[k - 1].0 + 1 {
                        if k > start {
                            let pixels = frags[start..k].iter().map(|f| f.1).collect();
                            rows.push(PixelRow { y: y as i32, x0: frags[start].0 as i32, pixels });
                        }
                        start = k;
                    }
                }
            }
        }
        if kind == GroupKind::Stencil {
            self.write_stencil(&stencil_writes);
        } else {
            self.draw_pixel_rows(&rows);
        }
    }

    /// Stencil `glDrawPixels`/`glCopyPixels` writes: within the draw
    /// rectangle (framebuffer and scissor box), under the write mask.
    fn write_stencil(&mut self, writes: &[(i64, i64, u8)]) {
        self.validate();
        let rect = self.derived.draw_rect;
        let mask = self.state.per_fragment.stencil.write_mask as u8;
        let Some(sb) = self.framebuffer.stencil.as_mut() else { return };
        for &(x, y, v) in writes {
            if x >= rect.x0 as i64 && x < rect.x1 as i64 && y >= rect.y0 as i64 && y < rect.y1 as i64 {
                let at = sb.index(x as i32, y as i32);
                let s = &mut sb.data[at];
                *s = (*s & !mask) | (v & mask);
            }
        }
    }
}

/// What the groups of a pixel rectangle are, and so which framebuffer
/// values a copy reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GroupKind {
    Color,
    Depth,
    Stencil,
}

impl GroupKind {
    /// Whether the framebuffer has the buffer these groups need: a depth
    /// or stencil image without one is `GL_INVALID_OPERATION` (§3.6.4,
    /// §4.3.3); colour groups always have a place to go.
    pub fn has_buffer_in(self, fb: &crate::framebuffer::Framebuffer) -> bool {
        match self {
            GroupKind::Color => true,
            GroupKind::Depth => fb.depth.is_some(),
            GroupKind::Stencil => fb.stencil.is_some(),
        }
    }
}

impl Context {
    fn stipple_layout(&self, pack: bool) -> GlResult<super::format::Layout> {
        let modes = if pack { &self.state.pixel_store.pack } else { &self.state.pixel_store.unpack };
        super::format::layout(32, 32, 1, super::format::Source::Index, super::format::Element::Bitmap, modes, false)
    }

    /// Bytes `glPolygonStipple` reads (`pack` false) or `glGetPolygonStipple`
    /// writes (`pack` true) under the pixel-store modes.
    pub fn polygon_stipple_size(&self, pack: bool) -> GlResult<usize> {
        Ok(self.stipple_layout(pack)?.size)
    }

    /// `glPolygonStipple` (§3.5.6): a 32 × 32 bitmap, unpacked like
    /// `glBitmap`'s.
    pub fn set_polygon_stipple(&mut self, data: &[u8]) -> GlResult {
        let l = self.stipple_layout(false)?;
        if data.len() < l.size {
            return Err(GL_INVALID_OPERATION);
        }
        let mut pattern = [0u32; 32];
        for (j, row_bits) in pattern.iter_mut().enumerate() {
            let row = &data[l.offset(0, j, 0)..];
            for i in 0..32 {
                let b = l.skip_bits + i;
                let mask = if l.lsb_first { 1u8 << (b % 8) } else { 0x80u8 >> (b % 8) };
                if row[b / 8] & mask != 0 {
                    *row_bits |= 1 << i;
                }
            }
        }
        self.state.rasterization.polygon_stipple_pattern = pattern;
        Ok(())
    }

    /// `glGetPolygonStipple`: the pattern packed as a bitmap.
    pub fn get_polygon_stipple(&self, out: &mut [u8]) -> GlResult {
        let l = self.stipple_layout(true)?;
        if out.len() < l.size {
            return Err(GL_INVALID_OPERATION);
        }
        let pattern = &self.state.rasterization.polygon_stipple_pattern;
        for (j, bits) in pattern.iter().enumerate() {
            let start = l.offset(0, j, 0);
            for i in 0..32 {
                let b = l.skip_bits + i;
                let mask = if l.lsb_first { 1u8 << (b % 8) } else { 0x80u8 >> (b % 8) };
                let byte = &mut out[start + b / 8];
                if (bits >> i) & 1 == 1 {
                    *byte |= mask;
                } else {
                    *byte &= !mask;
                }
            }
        }
        Ok(())
    }
}
