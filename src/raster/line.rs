//! Non-antialiased line segments (GL 1.5 §3.4.1): the "diamond exit" rule
//! in its column-per-step form. An x-major segment (|Δx| ≥ |Δy|) produces
//! one fragment per pixel column whose centre lies in [x_start, x_end) along
//! the direction of travel, at the row containing the segment's y there;
//! y-major segments likewise per row. The end pixel is left for the next
//! segment of a strip. A width w > 1 repeats each fragment over w rows (x-
//! major) or columns (y-major) centred on the line.
//!
//! Depth is interpolated linearly in window space, attributes through 1/w.
//! Line stipple (§3.4.2) drops fragments by their place along the line.

use super::{AttrMask, Corner};
use crate::fragment::FragmentSink;
use crate::framebuffer::clear::PixelRect;

/// Line stipple (§3.4.2): fragment k of a line (counted from the start of
/// the segment, plus `start` for the segments before it in a strip) is
/// kept when bit ⌊k / factor⌋ mod 16 of `pattern` is 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stipple {
    pub pattern: u16,
    pub factor: u32,
    pub start: u32,
}

/// Whether the segment is x-major, and its first and last major-axis pixel.
fn steps(a: [f64; 2], b: [f64; 2]) -> Option<(bool, f64, f64, i64, i64)> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    if !(dx.is_finite() && dy.is_finite()) || (dx == 0.0 && dy == 0.0) {
        return None;
    }
    let x_major = dx.abs() >= dy.abs();
    let (ma, mb, d_major) = if x_major { (a[0], b[0], dx) } else { (a[1], b[1], dy) };
    // Pixel centres c + 0.5 in [ma, mb) going up, or (mb, ma] going down.
    let (first, last) = if d_major > 0.0 {
        ((ma - 0.5).ceil() as i64, (mb - 0.5).ceil() as i64 - 1)
    } else {
        ((mb - 0.5).floor() as i64 + 1, (ma - 0.5).floor() as i64)
    };
    Some((x_major, ma, d_major, first, last))
}

/// How many fragment positions (major-axis steps) the segment has: what a
/// strip's stipple counter advances by (from the window positions).
pub fn fragment_count(a: [f64; 2], b: [f64; 2]) -> u32 {
    steps(a, b).map_or(0, |(_, _, _, first, last)| (last - first + 1).clamp(0, u32::MAX as i64) as u32)
}

pub fn rasterize(a: &Corner, b: &Corner, width: i32, rect: PixelRect, mask: &AttrMask, stipple: Option<Stipple>, sink: &mut impl FragmentSink) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let Some((x_major, ma, d_major, first0, last0)) = steps([a.x, a.y], [b.x, b.y]) else { return };
    // Limit to the rectangle along the major axis.
    let (lim0, lim1) = if x_major { (rect.x0 as i64, rect.x1 as i64 - 1) } else { (rect.y0 as i64, rect.y1 as i64 - 1) };
    let (first, last) = (first0.max(lim0), last0.min(lim1));
    // The segment is shifted by −(w − 1)/2 along the minor axis (§3.4.2).
    let shift = (width - 1) as f64 / 2.0;
    for m in first..=last {
        if let Some(s) = stipple {
            // The fragment's place along the direction of travel.
            let k = if d_major > 0.0 { m - first0 } else { last0 - m } as u64 + s.start as u64;
            let bit = (k / s.factor.max(1) as u64) % 16;
            if (s.pattern >> bit) & 1 == 0 {
                continue;
            }
        }
        let t = ((m as f64 + 0.5) - ma) / d_major;
        let minor = if x_major { a.y + t * dy } else { a.x + t * dx };
        let base = (minor - shift).floor() as i64;
        let z = a.z + t * (b.z - a.z);
        // Perspective-correct parameter for the attributes.
        let tq = {
            let (qa, qb) = (a.inv_w, b.inv_w);
            if qa == qb {
                t
            } else {
                let num = t * qb;
                num / ((1.0 - t) * qa + num)
            }
        };
        for k in 0..width as i64 {
            let n = base + k;
            let (x, y) = if x_major { (m, n) } else { (n, m) };
            if x < rect.x0 as i64 || x >= rect.x1 as i64 || y < rect.y0 as i64 || y >= rect.y1 as i64 {
                continue;
            }
            let span = sink.scratch();
            span.begin(x as i32, y as i32, 1);
            span.z[0] = z;
            span.inv_w[0] = a.inv_w + t * (b.inv_w - a.inv_w);
            for ((s, &a0), &b0) in mask.iter().zip(a.attrs).zip(b.attrs) {
                span.attrs[s][0] = a0 + tq * (b0 - a0);
            }
            sink.flush_scratch();
        }
    }
}
