//! The generic fragment path: every per-fragment operation, for any state,
//! one fragment at a time in `f64`: texturing, colour sum and fog, then the
//! tests and writes of §4.1. It is the reference that specialised paths are
//! tested against.

use super::{alpha_test, blend, depth, fog, logic_op, stencil, FragmentState, Span};
use crate::framebuffer::color::clamp01;
use crate::framebuffer::Framebuffer;
use crate::vertex::slot;

/// Converts a fragment colour channel to the framebuffer's precision
/// (§2.14.9), as a normalised value: fixed-point buffers get the nearest of
/// their 2ⁿ levels (colours arrive in units of one level, see
/// [`crate::vertex::derived::Derived::color_scale`]); float buffers keep
/// the value (clamped when `OSMesaColorClamp` is on).
#[inline]
pub fn to_buffer_precision(c: f64, fs: &FragmentState) -> f64 {
    match fs.color_max {
        Some(max) => crate::numeric::floor(c.max(0.0).min(max) + 0.5) / max,
        None if fs.clamp_color => clamp01(c),
        None => {
            if c.is_nan() {
                0.0
            } else {
                c
            }
        }
    }
}

/// Runs the span's fragments; returns how many passed the alpha, stencil
/// and depth tests (the samples an occlusion query counts, §4.1.6).
pub fn process_span(fb: &mut Framebuffer, fs: &FragmentState, span: &Span) -> u32 {
    let mut passed = 0u32;
    let y = span.y;
    // Colours are in units of the buffer's levels (1 for float buffers).
    let levels = fs.color_max.unwrap_or(1.0);
    for i in 0..span.len {
        let x = span.x + i as i32;
        let mut c = span.color(i);
        if fs.color_sum {
            let s = slot::SECONDARY;
            let sec = [span.attrs[s][i], span.attrs[s + 1][i], span.attrs[s + 2][i]];
            c = fog::color_sum(c, sec, levels);
        }
        if let Some(f) = &fs.fog {
            c = f.apply(c, span.attrs[slot::FOG][i], levels);
        }
        let src = c.map(|v| to_buffer_precision(v, fs));
        if !alpha_test::passes(fs.alpha_test, src[3]) {
            continue;
        }
        if let Some(st) = &fs.stencil {
            let Some(sb) = fb.stencil.as_mut() else { continue };
            let idx = sb.index(x, y);
            if !stencil::passes(st, sb.data[idx]) {
                stencil::apply(st, st.fail, &mut sb.data[idx]);
                continue;
            }
        }
        if let Some(dt) = &fs.depth {
            if let Some(db) = fb.depth.as_mut() {
                let z = db.to_fixed(span.z[i]);
                let idx = db.index(x, y);
                let pass = depth::test_and_update(dt, z, &mut db.data[idx]);
                if let (Some(st), Some(sb)) = (&fs.stencil, fb.stencil.as_mut()) {
                    let sidx = sb.index(x, y);
                    stencil::apply(st, if pass { st.depth_pass } else { st.depth_fail }, &mut sb.data[sidx]);
                }
                if !pass {
                    continue;
                }
            }
        } else if let (Some(st), Some(sb)) = (&fs.stencil, fb.stencil.as_mut()) {
            let sidx = sb.index(x, y);
            stencil::apply(st, st.depth_pass, &mut sb.data[sidx]);
        }
        passed += 1;
        let Some(cb) = fb.color.as_mut() else { continue };
        let out = if let Some(b) = &fs.blend {
            let dst = cb.read(x, y);
            let r = blend::blend(b, &src, &dst);
            if fs.clamp_color {
                r.map(clamp01)
            } else {
                r
            }
        } else if let (Some(op), Some(max)) = (fs.logic_op, fs.color_max) {
            let dst = cb.read(x, y);
            let m = max as u32;
            let mut r = [0.0; 4];
            for k in 0..4 {
                let s = (src[k] * max + 0.5) as u32;
                let d = (dst[k] * max + 0.5) as u32;
                r[k] = logic_op::apply(op, s, d, m) as f64 / max;
            }
            r
        } else {
            src
        };
        // Dithering (§4.1.9) selects the nearest representable value at every
        // precision softgl stores, so enabled or not it changes nothing here.
        cb.write(x, y, out, fs.color_mask);
    }
    passed
}
