//! The depth buffer test (GL 1.5 §4.1.6): the fragment's window z,
//! converted to the buffer's fixed point, against the stored value.

use super::{compare, DepthTest};
use crate::ffi::enums::*;
use crate::framebuffer::depth::DepthConversion;

/// Tests and (on pass, if writes are on) updates one depth value.
#[inline]
pub fn test_and_update(test: &DepthTest, z: u32, stored: &mut u32) -> bool {
    let pass = compare(test.func, z, *stored);
    if pass && test.write {
        *stored = z;
    }
    pass
}

crate::cpu::multiversioned! {
    avx512 if z.len() >= crate::cpu::WIDE_SPAN;
    /// The depth test over a span: `live[i]` becomes whether fragment `i`
    /// passes; passing values are written if writes are on. A fragment that
    /// arrives with `live[i]` false (discarded by an earlier test) stays so
    /// and leaves its depth untouched. One loop per comparison function, so
    /// the comparison is not re-dispatched per pixel, and no branch per
    /// fragment (the stored value is selected), so the loops vectorise.
    /// Returns how many fragments passed, counted in the loop: a count
    /// taken afterwards from `live` reads back, in wider loads, what the
    /// loop has just stored in narrow ones, and waits for those stores
    /// to reach the cache (a load cannot take its bytes from several
    /// stores in flight).
    pub fn test_span(test: &DepthTest, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool]) -> u32 {
        let w = test.write;
        match test.func {
            GL_NEVER => run(w, conv, z, stored, live, |_, _| false),
            GL_LESS => run(w, conv, z, stored, live, |a, b| a < b),
            GL_EQUAL => run(w, conv, z, stored, live, |a, b| a == b),
            GL_LEQUAL => run(w, conv, z, stored, live, |a, b| a <= b),
            GL_GREATER => run(w, conv, z, stored, live, |a, b| a > b),
            GL_NOTEQUAL => run(w, conv, z, stored, live, |a, b| a != b),
            GL_GEQUAL => run(w, conv, z, stored, live, |a, b| a >= b),
            _ => run(w, conv, z, stored, live, |_, _| true),
        }
    }
}

#[inline(always)]
fn run(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool], pass: impl Fn(u32, u32) -> bool) -> u32 {
    // The conversion's width decided once per span, not per lane.
    if conv.narrow() {
        run_as::<true>(write, conv, z, stored, live, pass)
    } else {
        run_as::<false>(write, conv, z, stored, live, pass)
    }
}

#[inline(always)]
fn run_as<const NARROW: bool>(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool], pass: impl Fn(u32, u32) -> bool) -> u32 {
    let mut passed = 0;
    for ((&zi, s), l) in z.iter().zip(stored.iter_mut()).zip(live.iter_mut()) {
        let v = conv.convert_as::<NARROW>(zi);
        // `&`, not `&&`: both sides are cheap and read anyway, and without
        // the short circuit the loop vectorises.
        let p = *l & pass(v, *s);
        *s = if p & write { v } else { *s };
        *l = p;
        passed += p as u32;
    }
    passed
}

crate::cpu::multiversioned! {
    avx512 if z.len() >= crate::cpu::WIDE_SPAN;
    /// [`test_span`] for a span whose every fragment is alive and has the
    /// colour `word`, fused with the colour store: each passing fragment
    /// writes `word` to its 4-byte pixel of `pixels` in the same pass over
    /// the span (the 8-bit path's flat depth-tested fill). Returns how many
    /// passed.
    pub fn test_span_and_fill(test: &DepthTest, conv: &DepthConversion, z: &[f64], stored: &mut [u32], pixels: &mut [u8], word: u32) -> u32 {
        let w = test.write;
        match test.func {
            GL_NEVER => 0,
            GL_LESS => fill(w, conv, z, stored, pixels, word, |a, b| a < b),
            GL_EQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a == b),
            GL_LEQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a <= b),
            GL_GREATER => fill(w, conv, z, stored, pixels, word, |a, b| a > b),
            GL_NOTEQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a != b),
            GL_GEQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a >= b),
            _ => fill(w, conv, z, stored, pixels, word, |_, _| true),
        }
    }
}

#[inline(always)]
fn fill(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], pixels: &mut [u8], word: u32, pass: impl Fn(u32, u32) -> bool) -> u32 {
    if conv.narrow() {
        fill_as::<true>(write, conv, z, stored, pixels, word, pass)
    } else {
        fill_as::<false>(write, conv, z, stored, pixels, word, pass)
    }
}

#[inline(always)]
fn fill_as<const NARROW: bool>(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], pixels: &mut [u8], word: u32, pass: impl Fn(u32, u32) -> bool) -> u32 {
    let mut passed = 0;
    for ((&zi, s), px) in z.iter().zip(stored.iter_mut()).zip(pixels.chunks_exact_mut(4)) {
        let v = conv.convert_as::<NARROW>(zi);
        let p = pass(v, *s);
        *s = if p & write { v } else { *s };
        let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        px.copy_from_slice(&(if p { word } else { old }).to_le_bytes());
        passed += p as u32;
    }
    passed
}
