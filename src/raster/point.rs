//! Non-antialiased points (GL 1.5 §3.3.1): a square of s × s pixels, s the
//! point size rounded to an integer; for odd s centred on the pixel that
//! holds the vertex, for even s on the pixel corner nearest to it. Every
//! fragment takes the vertex's depth and attributes.

use super::{AttrMask, Corner};
use crate::fragment::{FragmentSink, SPAN_MAX};
use crate::framebuffer::clear::PixelRect;

pub fn rasterize(v: &Corner, size: i32, rect: PixelRect, mask: &AttrMask, sink: &mut impl FragmentSink) {
    if !(v.x.is_finite() && v.y.is_finite()) {
        return;
    }
    let s = size as i64;
    let start = |c: f64| -> i64 {
        if s % 2 == 1 {
            c.floor() as i64 - (s - 1) / 2
        } else {
            (c + 0.5).floor() as i64 - s / 2
        }
    };
    let (x0, y0) = (start(v.x), start(v.y));
    let x_lo = x0.max(rect.x0 as i64);
    let x_hi = (x0 + s).min(rect.x1 as i64);
    let y_lo = y0.max(rect.y0 as i64);
    let y_hi = (y0 + s).min(rect.y1 as i64);
    for y in y_lo..y_hi {
        let mut x = x_lo;
        while x < x_hi {
            let len = ((x_hi - x) as usize).min(SPAN_MAX);
            let span = sink.scratch();
            span.begin(x as i32, y as i32, len);
            span.z[..len].fill(v.z);
            span.inv_w[..len].fill(v.inv_w);
            for (sl, &a) in mask.iter().zip(v.attrs) {
                span.attrs[sl][..len].fill(a);
                span.constant |= 1 << sl;
            }
            sink.flush_scratch();
            x += len as i64;
        }
    }
}
