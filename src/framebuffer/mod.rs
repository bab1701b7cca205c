//! The framebuffer (GL 1.5 §4): the caller's colour buffer, in one of
//! OSMesa's layouts, and the context's own depth, stencil and
//! accumulation buffers.
//!
//! Takes: fragments that passed every test, as normalised colours already
//! converted to the buffer's precision. Hands on: pixels to readback
//! (`glReadPixels`) and to the caller. Reads: nothing of the GL state; the
//! fragment stage passes masks in.

pub mod accum;
pub mod clear;
pub mod color;
pub mod depth;
pub mod prefault;
pub mod stencil;
pub mod storage;

pub use accum::AccumBuffer;
pub use color::{ChannelType, ColorBuffer, PixelLayout};
pub use depth::DepthBuffer;
pub use stencil::StencilBuffer;

/// Rows [`Framebuffer::prefetch`] asks for at most.
pub const PREFETCH_ROWS: i32 = 32;

/// Cache lines of one buffer's row [`Framebuffer::prefetch_row`] asks for
/// at most: past them, the hardware's own prefetcher follows the row.
pub const PREFETCH_ROW_LINES: usize = 8;

/// Rows of a framebuffer split by [`Framebuffer::split_bands`]: a
/// framebuffer of its own for drawing, that cannot outlive the borrow of
/// the one it was cut from. (Its framebuffer, reached through `DerefMut`,
/// must not be moved out with `mem::take`, `replace` or `swap`: that value
/// would alias the split memory with no borrow to hold it. The type does
/// not prevent it; nothing in the crate does it.)
pub struct Band<'a> {
    fb: Framebuffer,
    _split: std::marker::PhantomData<&'a mut Framebuffer>,
}

impl std::ops::Deref for Band<'_> {
    type Target = Framebuffer;
    fn deref(&self) -> &Framebuffer {
        &self.fb
    }
}

impl std::ops::DerefMut for Band<'_> {
    fn deref_mut(&mut self) -> &mut Framebuffer {
        &mut self.fb
    }
}

/// The drawable of a context: what `OSMesaMakeCurrent` binds.
#[derive(Debug, Default)]
pub struct Framebuffer {
    pub color: Option<ColorBuffer>,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<StencilBuffer>,
    /// Not split into bands: only `glAccum` and `glClear` touch it.
    pub accum: Option<AccumBuffer>,
    pub width: i32,
    pub height: i32,
}

/// The memory of a rectangle of a buffer, for a prefetch: the addresses
/// of its left and right pixels in its first row, the signed byte step
/// from one row to the next, and how many rows (all inside the buffer).
pub struct RowWalk {
    pub left: *const u8,
    pub right: *const u8,
    pub step: isize,
    pub rows: i32,
}

impl RowWalk {
    fn prefetch(&self) {
        let (mut a, mut b) = (self.left, self.right);
        for _ in 0..self.rows {
            crate::cpu::prefetch(a);
            crate::cpu::prefetch(b);
            // Wrapping: never dereferenced, and the last step may leave the
            // buffer.
            a = a.wrapping_offset(self.step);
            b = b.wrapping_offset(self.step);
        }
    }

    /// Every cache line of every row, into the second-level cache.
    fn prefetch_all(&self) {
        let (mut a, mut b) = (self.left as usize & !63, self.right as usize);
        for _ in 0..self.rows {
            for line in (a..=b).step_by(64) {
                crate::cpu::prefetch_l2(line as *const u8);
            }
            a = a.wrapping_add_signed(self.step);
            b = b.wrapping_add_signed(self.step);
        }
    }

    /// Every cache line from the left pixel to the right one of the first
    /// row, up to [`PREFETCH_ROW_LINES`].
    #[inline]
    fn prefetch_lines(&self) {
        let (a, b) = (self.left as usize & !63, self.right as usize);
        let lines = ((b.saturating_sub(a)) / 64 + 1).min(PREFETCH_ROW_LINES);
        for k in 0..lines {
            crate::cpu::prefetch(self.left.wrapping_add(k * 64));
        }
    }
}

impl Framebuffer {
    /// Prefetches the colour and depth memory of rows `y0..=y1` (at most
    /// [`PREFETCH_ROWS`] of them) from pixel `x0` to `x1`, where a small
    /// primitive is about to be drawn: its rows are a row pitch apart, so
    /// without the hint each is a cache miss waited for in turn. The
    /// rectangle is clipped to each buffer once, then walked row by row.
    pub fn prefetch(&self, x0: i32, x1: i32, y0: i32, y1: i32) {
        let y1 = y1.min(y0.saturating_add(PREFETCH_ROWS - 1));
        let walks = [self.depth.as_ref().and_then(|d| d.row_walk(x0, x1, y0, y1)), self.color.as_ref().and_then(|c| c.row_walk(x0, x1, y0, y1))];
        for w in walks.into_iter().flatten() {
            w.prefetch();
        }
    }

    /// Prefetches the colour and depth memory of rows `y0..=y1`, whole,
    /// into the second-level cache: a band of a binned draw about to be
    /// drawn, whose primitives then reach it in no order (a prefetch
    /// line after line runs at the memory's speed; the primitives' first
    /// reads of each line would be waited for one by one).
    pub fn prefetch_band(&self, y0: i32, y1: i32) {
        let w = self.width - 1;
        if let Some(walk) = self.depth.as_ref().and_then(|d| d.row_walk(0, w, y0, y1)) {
            walk.prefetch_all();
        }
        if let Some(walk) = self.color.as_ref().and_then(|c| c.row_walk(0, w, y0, y1)) {
            walk.prefetch_all();
        }
    }

    /// Prefetches the colour and depth memory of pixels `x0..=x1` of row
    /// `y`, which a primitive is about to reach: its rows lie a row pitch
    /// apart, each in a page of its own, where the hardware's prefetcher
    /// does not follow (without the hint, each row's first access to each
    /// buffer is a cache miss waited for).
    #[inline]
    pub fn prefetch_row(&self, x0: i32, x1: i32, y: i32) {
        // Each buffer by itself: gathered in an array of options, the
        // walks cost more than the prefetches (3 % of the billboards').
        if let Some(w) = self.depth.as_ref().and_then(|d| d.row_walk(x0, x1, y, y)) {
            w.prefetch_lines();
        }
        if let Some(w) = self.color.as_ref().and_then(|c| c.row_walk(x0, x1, y, y)) {
            w.prefetch_lines();
        }
    }

    /// Runs `f` on row bands of the framebuffer ([`Self::split_bands`]).
    /// Returns false, having run nothing, if the bands cannot be made.
    pub fn with_bands(&mut self, bands: &[(i32, i32)], f: impl FnOnce(&mut [Band<'_>])) -> bool {
        match self.split_bands(bands) {
            Ok(mut parts) => {
                f(&mut parts);
                true
            }
            Err(_) => false,
        }
    }

    /// The framebuffer cut into row bands, each a `Framebuffer` holding only
    /// its rows (bands are `[b0, b1)`, ascending, covering the height), or
    /// the framebuffer given back if the bands cannot be made. The bands
    /// alias its memory, which stays mutably borrowed while any of them
    /// lives, so each may go to a thread of its own.
    pub fn split_bands<'a>(&'a mut self, bands: &[(i32, i32)]) -> Result<Vec<Band<'a>>, &'a mut Framebuffer> {
        // SAFETY: the views live only inside the bands, which borrow `self`.
        match unsafe { self.band_views(bands) } {
            Some(views) => Ok(views.into_iter().map(|fb| Band { fb, _split: std::marker::PhantomData }).collect()),
            None => Err(self),
        }
    }

    /// The views of [`Self::split_bands`].
    ///
    /// # Safety
    /// The views alias this framebuffer's memory: the caller must not use
    /// it, or let it be dropped, while they live.
    unsafe fn band_views(&mut self, bands: &[(i32, i32)]) -> Option<Vec<Framebuffer>> {
        let (w, h) = (self.width, self.height);
        if bands.is_empty() || bands.iter().any(|&(a, b)| a < 0 || b > h || a >= b) {
            return None;
        }
        let rows = |b: &(i32, i32)| (b.0 as usize * w as usize, b.1 as usize * w as usize);
        let ranges: Vec<(usize, usize)> = bands.iter().map(rows).collect();
        // SAFETY: the ranges are disjoint rows; the caller keeps the views
        // from outliving the borrow.
        let color = match self.color.as_mut() {
            Some(c) => unsafe { c.band_views(bands) }?.into_iter().map(Some).collect(),
            None => bands.iter().map(|_| None).collect::<Vec<_>>(),
        };
        let depth: Vec<Option<DepthBuffer>> = match self.depth.as_mut() {
            Some(d) => unsafe { crate::ffi::boundary::ExternalSlice::split(&mut d.data, &ranges) }?
                .into_iter()
                .zip(bands)
                .map(|(view, b)| Some(DepthBuffer { bits: d.bits, width: w, height: h, data: storage::Storage::View(view), y0: b.0 }))
                .collect(),
            None => bands.iter().map(|_| None).collect(),
        };
        let stencil: Vec<Option<StencilBuffer>> = match self.stencil.as_mut() {
            Some(s) => unsafe { crate::ffi::boundary::ExternalSlice::split(&mut s.data, &ranges) }?
                .into_iter()
                .zip(bands)
                .map(|(view, b)| Some(StencilBuffer { width: w, height: h, data: storage::Storage::View(view), y0: b.0 }))
                .collect(),
            None => bands.iter().map(|_| None).collect(),
        };
        let parts = color
            .into_iter()
            .zip(depth)
            .zip(stencil)
            .map(|((color, depth), stencil)| Framebuffer { color, depth, stencil, accum: None, width: w, height: h })
            .collect();
        Some(parts)
    }

    /// The bytes of one row of the buffers a fragment may read or write:
    /// colour, depth and stencil (not the accumulation buffer, which no
    /// fragment touches). What a band of rows costs the cache.
    pub fn bytes_per_row(&self) -> usize {
        let per_pixel = self.color.as_ref().map_or(0, |c| c.bytes_per_pixel())
            + self.depth.as_ref().map_or(0, |_| std::mem::size_of::<u32>())
            + self.stencil.as_ref().map_or(0, |_| std::mem::size_of::<u8>());
        per_pixel * self.width.max(0) as usize
    }

    /// Bits per colour channel, for `glGet(GL_RED_BITS)` and friends.
    pub fn color_bits(&self) -> [i32; 4] {
        match &self.color {
            Some(c) => c.bits(),
            None => [0; 4],
        }
    }
}
