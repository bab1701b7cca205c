//! The colour buffer: caller memory in OSMesa's layouts (RGBA, BGRA, ARGB,
//! RGB, BGR) with 8-bit, 16-bit or float channels, rows bottom-up (the
//! default) or top-down, and any row length (`OSMesaPixelStore`).
//!
//! Values cross this module as normalised `f64` colours; integer channels
//! store `round(c · (2ⁿ − 1))` of the clamped value (GL 1.5 §2.14.9), so a
//! value that the fragment stage has already converted to the buffer's
//! precision is stored exactly.

use crate::ffi::boundary::ExternalBuffer;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChannelType {
    U8,
    U16,
    F32,
}

impl ChannelType {
    pub fn bytes(self) -> usize {
        match self {
            ChannelType::U8 => 1,
            ChannelType::U16 => 2,
            ChannelType::F32 => 4,
        }
    }

    /// The largest stored integer, or `None` for float channels.
    pub fn max_value(self) -> Option<f64> {
        match self {
            ChannelType::U8 => Some(255.0),
            ChannelType::U16 => Some(65535.0),
            ChannelType::F32 => None,
        }
    }

    pub fn bits(self) -> i32 {
        match self {
            ChannelType::U8 => 8,
            ChannelType::U16 => 16,
            ChannelType::F32 => 32,
        }
    }
}

/// Where R, G, B and A sit within a pixel, in channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelLayout {
    pub channels: usize,
    /// Index of R, G, B and (if any) A.
    pub rgba: [usize; 4],
    pub has_alpha: bool,
}

impl PixelLayout {
    pub const RGBA: PixelLayout = PixelLayout { channels: 4, rgba: [0, 1, 2, 3], has_alpha: true };
    pub const BGRA: PixelLayout = PixelLayout { channels: 4, rgba: [2, 1, 0, 3], has_alpha: true };
    pub const ARGB: PixelLayout = PixelLayout { channels: 4, rgba: [1, 2, 3, 0], has_alpha: true };
    pub const RGB: PixelLayout = PixelLayout { channels: 3, rgba: [0, 1, 2, 0], has_alpha: false };
    pub const BGR: PixelLayout = PixelLayout { channels: 3, rgba: [2, 1, 0, 0], has_alpha: false };
}

#[derive(Debug)]
pub struct ColorBuffer {
    mem: ExternalBuffer,
    pub width: i32,
    pub height: i32,
    /// Pixels from one row to the next (≥ width).
    pub row_length: i32,
    pub layout: PixelLayout,
    pub ty: ChannelType,
    /// True: row 0 of memory is the bottom row (y = 0), as OSMesa's default.
    pub y_up: bool,
    /// Float buffers clamp fragment colours to [0, 1] only after
    /// `OSMesaColorClamp(GL_TRUE)`.
    pub clamp: bool,
    /// The window rows `[b0, b1)` that `mem` holds: all of them, except in a
    /// row band given to a worker thread.
    pub band: (i32, i32),
    /// No whole clear has run on the buffer since it was bound
    /// ([`Self::prefault`]).
    unwritten: bool,
}

impl ColorBuffer {
    /// Bytes the buffer needs for these dimensions.
    pub fn required_bytes(row_length: i32, height: i32, layout: PixelLayout, ty: ChannelType) -> Option<usize> {
        (row_length.max(0) as usize)
            .checked_mul(height.max(0) as usize)?
            .checked_mul(layout.channels * ty.bytes())
    }

    /// `None` when `mem` is too small for the dimensions.
    pub fn new(mem: ExternalBuffer, width: i32, height: i32, layout: PixelLayout, ty: ChannelType) -> Option<Self> {
        let need = Self::required_bytes(width, height, layout, ty)?;
        if mem.len() < need {
            return None;
        }
        Some(ColorBuffer { mem, width, height, row_length: width, layout, ty, y_up: true, clamp: false, band: (0, height), unwritten: true })
    }

    /// Sets the row length (`OSMESA_ROW_LENGTH`; 0 means the width), with
    /// the memory that holds that many pixels per row. Refused (false) when
    /// it is shorter than a row or the memory is too small.
    pub fn set_row_length(&mut self, row_length: i32, mem: ExternalBuffer) -> bool {
        let rl = if row_length == 0 { self.width } else { row_length };
        match Self::required_bytes(rl, self.height, self.layout, self.ty) {
            Some(need) if rl >= self.width && need <= mem.len() => {
                self.row_length = rl;
                self.mem = mem;
                true
            }
            _ => false,
        }
    }

    pub fn bits(&self) -> [i32; 4] {
        let b = self.ty.bits();
        [b, b, b, if self.layout.has_alpha { b } else { 0 }]
    }

    pub fn bytes_per_pixel(&self) -> usize {
        self.layout.channels * self.ty.bytes()
    }

    /// Backs the buffer's memory with pages now if none of it has been
    /// written yet ([`prefault`](super::prefault)): for a clear about to
    /// write all of it. Asked at the buffer's first whole clear only; a
    /// buffer cleared every frame is in use from then on.
    pub fn prefault(&mut self) {
        if std::mem::take(&mut self.unwritten) {
            super::prefault::populate_if_untouched(self.mem.as_slice());
        }
    }

    pub fn as_ptr(&self) -> *mut u8 {
        self.mem.as_ptr()
    }

    /// The memory row that holds window row `y`.
    fn memory_row(&self, y: i32) -> usize {
        let (b0, b1) = self.band;
        if self.y_up {
            (y - b0) as usize
        } else {
            (b1 - 1 - y) as usize
        }
    }

    /// Bytes from one memory row to the next.
    pub fn stride(&self) -> usize {
        self.row_length as usize * self.bytes_per_pixel()
    }

    /// Views of the rows of each band `[b0, b1)` (ascending, disjoint).
    ///
    /// # Safety
    /// `self` is not used while the views live.
    pub unsafe fn band_views(&mut self, bands: &[(i32, i32)]) -> Option<Vec<ColorBuffer>> {
        let stride = self.stride();
        let ranges: Vec<(usize, usize)> = bands
            .iter()
            .map(|&(b0, b1)| {
                let first = if self.y_up { b0 } else { self.height - b1 } as usize;
                (first * stride, first * stride + (b1 - b0) as usize * stride)
            })
            .collect();
        // The last memory row need not be padded to the full stride.
        let len = self.mem.len();
        let ranges: Vec<(usize, usize)> = ranges.into_iter().map(|(a, b)| (a, b.min(len))).collect();
        let views = self.mem.split(&ranges)?;
        Some(
            views
                .into_iter()
                .zip(bands)
                .map(|(mem, &band)| ColorBuffer { mem, band, ..*self })
                .collect(),
        )
    }

    /// Where pixel `(x, y)` is in memory, for a prefetch (`None` outside
    /// the buffer or its band).
    fn pixel_ptr(&self, x: i32, y: i32) -> Option<*const u8> {
        let (b0, b1) = self.band;
        if !(b0..b1).contains(&y) || !(0..self.width).contains(&x) {
            return None;
        }
        let bpp = self.bytes_per_pixel();
        let at = (self.memory_row(y) * self.row_length as usize + x as usize) * bpp;
        self.mem.as_slice().get(at).map(|b| b as *const u8)
    }

    /// Pixels `x0..=x1` of rows `y0..=y1` clipped to the buffer's band and
    /// width, for a prefetch (`None` if nothing is left).
    #[inline]
    pub fn row_walk(&self, x0: i32, x1: i32, y0: i32, y1: i32) -> Option<super::RowWalk> {
        let (ya, yb) = (y0.max(self.band.0), y1.min(self.band.1 - 1));
        let (xa, xb) = (x0.max(0), x1.min(self.width - 1));
        if ya > yb || xa > xb {
            return None;
        }
        let step = self.stride() as isize;
        Some(super::RowWalk { left: self.pixel_ptr(xa, ya)?, right: self.pixel_ptr(xb, ya)?, step: if self.y_up { step } else { -step }, rows: yb - ya + 1 })
    }

    /// The bytes of window row `y`, pixels `0..width`.
    pub fn row(&self, y: i32) -> &[u8] {
        let bpp = self.bytes_per_pixel();
        let start = self.memory_row(y) * self.row_length as usize * bpp;
        &self.mem.as_slice()[start..start + self.width as usize * bpp]
    }

    pub fn row_mut(&mut self, y: i32) -> &mut [u8] {
        let bpp = self.bytes_per_pixel();
        let start = self.memory_row(y) * self.row_length as usize * bpp;
        let w = self.width as usize;
        &mut self.mem.as_mut_slice()[start..start + w * bpp]
    }

    /// Reads pixel `(x, y)` as normalised RGBA; alpha is 1 without alpha
    /// bitplanes (GL 1.5 §4.1.8).
    pub fn read(&self, x: i32, y: i32) -> [f64; 4] {
        let bpp = self.bytes_per_pixel();
        let px = &self.row(y)[x as usize * bpp..][..bpp];
        let l = self.layout;
        let mut out = [1.0; 4];
        for c in 0..if l.has_alpha { 4 } else { 3 } {
            out[c] = read_channel(px, l.rgba[c], self.ty);
        }
        out
    }

    /// Writes the channels of `(x, y)` that `mask` allows.
    pub fn write(&mut self, x: i32, y: i32, rgba: [f64; 4], mask: [bool; 4]) {
        let (l, ty, clamp) = (self.layout, self.ty, self.clamp);
        let bpp = self.bytes_per_pixel();
        let px = &mut self.row_mut(y)[x as usize * bpp..][..bpp];
        for c in 0..if l.has_alpha { 4 } else { 3 } {
            if mask[c] {
                write_channel(px, l.rgba[c], ty, rgba[c], clamp);
            }
        }
    }

    /// One pixel's bytes for a colour, for fills.
    pub fn encode(&self, rgba: [f64; 4]) -> Vec<u8> {
        let mut px = vec![0u8; self.bytes_per_pixel()];
        let l = self.layout;
        for c in 0..if l.has_alpha { 4 } else { 3 } {
            write_channel(&mut px, l.rgba[c], self.ty, rgba[c], self.clamp);
        }
        px
    }
}

/// A channel as a normalised value.
pub fn read_channel(px: &[u8], index: usize, ty: ChannelType) -> f64 {
    match ty {
        ChannelType::U8 => px[index] as f64 / 255.0,
        ChannelType::U16 => u16::from_ne_bytes([px[2 * index], px[2 * index + 1]]) as f64 / 65535.0,
        ChannelType::F32 => {
            let b = &px[4 * index..4 * index + 4];
            f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64
        }
    }
}

/// Stores a normalised value: integers as `round(clamp(v) · max)`.
pub fn write_channel(px: &mut [u8], index: usize, ty: ChannelType, v: f64, clamp: bool) {
    match ty {
        ChannelType::U8 => px[index] = to_fixed(v, 255.0) as u8,
        ChannelType::U16 => {
            px[2 * index..2 * index + 2].copy_from_slice(&(to_fixed(v, 65535.0) as u16).to_ne_bytes())
        }
        ChannelType::F32 => {
            let v = if clamp { crate::framebuffer::color::clamp01(v) } else { v };
            px[4 * index..4 * index + 4].copy_from_slice(&(v as f32).to_ne_bytes())
        }
    }
}

/// `round(clamp(v, 0, 1) · max)`, the conversion of GL 1.5 §2.14.9; NaN → 0.
#[inline]
pub fn to_fixed(v: f64, max: f64) -> u32 {
    (clamp01(v) * max + 0.5) as u32
}

/// Clamps to [0, 1]; NaN becomes 0. Branch-free (min/max), so loops over
/// it vectorise.
#[inline]
pub fn clamp01(v: f64) -> f64 {
    v.max(0.0).min(1.0)
}
