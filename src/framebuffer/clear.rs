//! `glClear` (GL 1.5 §4.2.3): fills the selected buffers within the scissor
//! box, honouring the colour mask, depth mask and stencil write mask (the
//! accumulation buffer has no mask). With no
//! mask in the way a fill is a row copy of one encoded pixel (memset speed).

use super::Framebuffer;
use crate::raster::crew;

/// The pixel rectangle `[x0, x1) × [y0, y1)` that a clear or draw may touch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl PixelRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    pub fn intersect(&self, o: &PixelRect) -> PixelRect {
        PixelRect { x0: self.x0.max(o.x0), y0: self.y0.max(o.y0), x1: self.x1.min(o.x1), y1: self.y1.min(o.y1) }
    }

    /// A rectangle given as origin and size, with the far edge saturated.
    pub fn from_origin_size(x: i32, y: i32, w: i32, h: i32) -> PixelRect {
        PixelRect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }
    }
}

/// What to clear and how.
#[derive(Clone, Copy, Debug)]
pub struct ClearRequest {
    pub rect: PixelRect,
    pub color: Option<([f64; 4], [bool; 4])>,
    pub depth: Option<f64>,
    pub stencil: Option<(u8, u8)>,
    pub accum: Option<[f32; 4]>,
}

impl Framebuffer {
    /// The request's rectangle within the framebuffer.
    fn clear_rect(&self, req: &ClearRequest) -> PixelRect {
        req.rect.intersect(&PixelRect { x0: 0, y0: 0, x1: self.width, y1: self.height })
    }

    /// Whether `r` is the whole framebuffer.
    fn is_whole(&self, r: &PixelRect) -> bool {
        (r.x1 - r.x0, r.y1 - r.y0) == (self.width, self.height)
    }

    /// Whether the request overwrites every channel of the colour buffer.
    fn fills_color(&self, req: &ClearRequest) -> bool {
        match (req.color, self.color.as_ref()) {
            (Some((_, mask)), Some(cb)) => mask[..if cb.layout.has_alpha { 4 } else { 3 }].iter().all(|&m| m),
            _ => false,
        }
    }

    pub fn clear(&mut self, req: &ClearRequest) {
        let r = self.clear_rect(req);
        if r.is_empty() {
            return;
        }
        let (x0, x1) = (r.x0 as usize, r.x1 as usize);
        let (whole, fills) = (self.is_whole(&r), self.fills_color(req));
        if let (Some((rgba, mask)), Some(cb)) = (req.color, self.color.as_mut()) {
            if fills {
                if whole {
                    cb.prefault();
                }
                let px = cb.encode(rgba);
                let bpp = px.len();
                for y in r.y0..r.y1 {
                    let row = &mut cb.row_mut(y)[x0 * bpp..x1 * bpp];
                    if bpp == 4 {
                        let v = u32::from_ne_bytes([px[0], px[1], px[2], px[3]]);
                        for p in row.chunks_exact_mut(4) {
                            p.copy_from_slice(&v.to_ne_bytes());
                        }
                    } else {
                        for p in row.chunks_exact_mut(bpp) {
                            p.copy_from_slice(&px);
                        }
                    }
                }
            } else if mask.iter().any(|&m| m) {
                for y in r.y0..r.y1 {
                    for x in r.x0..r.x1 {
                        cb.write(x, y, rgba, mask);
                    }
                }
            }
        }
        if let (Some(z), Some(db)) = (req.depth, self.depth.as_mut()) {
            let v = db.to_fixed(z);
            for y in r.y0..r.y1 {
                db.row_mut(y)[x0..x1].fill(v);
            }
        }
        if let (Some(value), Some(ab)) = (req.accum, self.accum.as_mut()) {
            ab.clear(r, value);
        }
        if let (Some((value, write_mask)), Some(sb)) = (req.stencil, self.stencil.as_mut()) {
            for y in r.y0..r.y1 {
                for s in &mut sb.row_mut(y)[x0..x1] {
                    *s = (*s & !write_mask) | (value & write_mask);
                }
            }
        }
    }

    /// [`Self::clear`] with the request's rows cut into `count` bands (of
    /// at least [`MIN_CLEAR_BAND_ROWS`]) that `run` has threads clear: it
    /// is handed the work, `work(t)` for any thread index, which claims
    /// bands through a counter until none is left, so the calling thread
    /// alone may do it all. What bands do not hold is done first, here:
    /// the accumulation buffer, and populating the colour buffer at its
    /// first whole clear. The same bytes as [`Self::clear`], for any count
    /// and any threads (each band is the whole clear of its rows).
    pub fn clear_in_bands(&mut self, req: &ClearRequest, count: usize, run: impl FnOnce(&(dyn Fn(usize) + Sync))) {
        let r = self.clear_rect(req);
        let count = count.min(((r.y1 - r.y0) / MIN_CLEAR_BAND_ROWS).max(0) as usize);
        if r.is_empty() || count < 2 {
            return self.clear(req);
        }
        if self.is_whole(&r) && self.fills_color(req) {
            if let Some(cb) = self.color.as_mut() {
                cb.prefault();
            }
        }
        if let (Some(value), Some(ab)) = (req.accum, self.accum.as_mut()) {
            ab.clear(r, value);
        }
        let rows = (r.y1 - r.y0) as usize;
        let mut bands: Vec<(i32, i32)> = Vec::with_capacity(count + 2);
        if r.y0 > 0 {
            bands.push((0, r.y0));
        }
        let first = bands.len();
        bands.extend((0..count).map(|k| (r.y0 + (rows * k / count) as i32, r.y0 + (rows * (k + 1) / count) as i32)));
        if r.y1 < self.height {
            bands.push((r.y1, self.height));
        }
        let done = self.with_bands(&bands, |parts| {
            let work: Vec<(PixelRect, std::sync::Mutex<&mut super::Band>)> = parts
                .iter_mut()
                .enumerate()
                .skip(first)
                .take(count)
                .map(|(k, part)| (PixelRect { y0: bands[k].0, y1: bands[k].1, ..r }, std::sync::Mutex::new(part)))
                .collect();
            let next = std::sync::atomic::AtomicUsize::new(0);
            run(&|_| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((rows, part)) = work.get(k) else { break };
                // Claimed once, so never waited for; a band whose thread
                // panicked is left as it is.
                if let Ok(mut part) = part.lock() {
                    part.clear(&ClearRequest { rect: *rows, accum: None, ..*req });
                }
            });
        });
        if !done {
            self.clear(&ClearRequest { accum: None, ..*req });
        }
    }
}

/// Rows a band of [`Framebuffer::clear_in_bands`] has at least.
pub const MIN_CLEAR_BAND_ROWS: i32 = 16;

impl crate::context::Context {
    /// `glClear(mask)`: `GL_INVALID_VALUE` for bits other than the four
    /// buffer bits; a bit whose buffer the context lacks clears nothing.
    /// In `GL_SELECT` and `GL_FEEDBACK` modes it clears nothing.
    pub fn clear(&mut self, mask: crate::ffi::types::GLbitfield) -> crate::state::GlResult {
        use crate::ffi::enums::*;
        let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !all != 0 {
            return Err(GL_INVALID_VALUE);
        }
        // Selection and feedback write no pixels (§5.2–5.3; Mesa clears
        // nothing in those modes either).
        if self.state.select.mode != GL_RENDER {
            return Ok(());
        }
        self.validate();
        let pf = &self.state.per_fragment;
        let req = ClearRequest {
            rect: self.derived.draw_rect,
            color: (mask & GL_COLOR_BUFFER_BIT != 0 && pf.draw_buffer != GL_NONE)
                .then(|| (pf.clear_color.map(|v| v as f64), pf.color_mask)),
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && pf.depth_mask).then_some(pf.clear_depth),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0)
                .then_some(((pf.clear_stencil & 0xFF) as u8, pf.stencil.write_mask as u8)),
            accum: (mask & GL_ACCUM_BUFFER_BIT != 0).then_some(pf.clear_accum),
        };
        // A large fill is shared with the crew's threads, as a draw's
        // batch of plain writes of as many pixels would be.
        let r = self.framebuffer.clear_rect(&req);
        let pixels = (r.x1 - r.x0).max(0) as f64 * (r.y1 - r.y0).max(0) as f64;
        let n = crew::threads_for(pixels * crew::PLAIN_PIXEL_WEIGHT);
        // The crew is started only for a clear that uses it.
        match if n > 1 { crew::crew() } else { None } {
            Some(c) => self.framebuffer.clear_in_bands(&req, n * crew::BANDS_PER_THREAD, |work| c.run(work)),
            None => self.framebuffer.clear(&req),
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::boundary::ExternalBuffer;
    use crate::framebuffer::{AccumBuffer, ChannelType, ColorBuffer, DepthBuffer, PixelLayout, StencilBuffer};

    const W: i32 = 37;
    const H: i32 = 150;

    /// A framebuffer of every kind of buffer over `mem`, with contents
    /// that differ from pixel to pixel.
    fn framebuffer(mem: &mut [u8]) -> Framebuffer {
        for (i, b) in mem.iter_mut().enumerate() {
            *b = (i * 7 % 251) as u8;
        }
        // SAFETY: `mem` outlives the framebuffer in each test.
        let ext = unsafe { ExternalBuffer::new(mem.as_mut_ptr(), mem.len()) }.expect("buffer");
        let mut fb = Framebuffer {
            color: ColorBuffer::new(ext, W, H, PixelLayout::RGBA, ChannelType::U8),
            depth: Some(DepthBuffer::new(24, W, H)),
            stencil: Some(StencilBuffer::new(W, H)),
            accum: AccumBuffer::new(W, H),
            width: W,
            height: H,
        };
        for (i, d) in fb.depth.as_mut().expect("depth").data.iter_mut().enumerate() {
            *d = i as u32 * 977 % 0x100_0000;
        }
        for (i, s) in fb.stencil.as_mut().expect("stencil").data.iter_mut().enumerate() {
            *s = (i * 13) as u8;
        }
        fb
    }

    fn contents(fb: &Framebuffer, mem: &[u8]) -> (Vec<u8>, Vec<u32>, Vec<u8>, String) {
        let depth = fb.depth.as_ref().map_or(Vec::new(), |d| d.data.to_vec());
        let stencil = fb.stencil.as_ref().map_or(Vec::new(), |s| s.data.to_vec());
        (mem.to_vec(), depth, stencil, format!("{:?}", fb.accum))
    }

    #[test]
    fn a_clear_in_bands_on_threads_gives_the_bytes_of_one_clear() {
        let rects = [
            PixelRect { x0: 0, y0: 0, x1: W, y1: H },
            PixelRect { x0: 3, y0: 17, x1: 30, y1: 140 },
            PixelRect { x0: -5, y0: -9, x1: 1000, y1: 99 },
            PixelRect { x0: 2, y0: 60, x1: 5, y1: 61 },
        ];
        let masks = [[true; 4], [true, false, true, true]];
        for rect in rects {
            for mask in masks {
                let req = ClearRequest {
                    rect,
                    color: Some(([0.2, 0.4, 0.6, 0.8], mask)),
                    depth: Some(0.3),
                    stencil: Some((0xA5, 0x3C)),
                    accum: Some([0.1, 0.2, 0.3, 0.4]),
                };
                let mut one = vec![0u8; (4 * W * H) as usize];
                let mut fb = framebuffer(&mut one);
                fb.clear(&req);
                let want = contents(&fb, &one);
                for count in [2, 3, 8, 64] {
                    let mut banded = vec![0u8; (4 * W * H) as usize];
                    let mut fb = framebuffer(&mut banded);
                    // Three threads, each taking bands until none is left.
                    fb.clear_in_bands(&req, count, |work| {
                        std::thread::scope(|s| {
                            for t in 1..3 {
                                s.spawn(move || work(t));
                            }
                            work(0);
                        })
                    });
                    assert!(contents(&fb, &banded) == want, "rect {rect:?}, mask {mask:?}, {count} bands");
                }
            }
        }
    }
}
