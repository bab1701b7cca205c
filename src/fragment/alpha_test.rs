//! The alpha test (GL 1.5 §4.1.4): the fragment's alpha, already at the
//! framebuffer's precision, against the reference converted the same way.
//!
//! Takes the fragment's alpha and the test's function and reference (from
//! [`super::FragmentState`]); hands on whether the fragment survives.
//! [`Levels`] is the same test for the 8-bit path, worked out once per
//! state for all 256 alpha levels.

use super::compare;
use crate::ffi::types::GLenum;

#[inline]
pub fn passes(test: Option<(GLenum, f64)>, alpha: f64) -> bool {
    match test {
        Some((func, reference)) => compare(func, alpha, reference),
        None => true,
    }
}

/// The 8-bit alpha levels `a` (0 to 255) that pass the test the 8-bit
/// path runs, `compare(func, a / 255, reference)`, as a range: since
/// `a / 255` grows with `a`, LESS and LEQUAL pass a run of levels from 0,
/// GREATER and GEQUAL a run up to 255, EQUAL at most one level, NOTEQUAL
/// all but at most one, ALWAYS and NEVER all or none. So a level passes
/// when it lies in `lo..hi` (`inside`) or outside it (not `inside`): one
/// subtraction and one comparison, which a span's loop vectorises,
/// instead of a division and the function's dispatch per fragment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Levels {
    lo: u32,
    hi: u32,
    inside: bool,
}

impl Levels {
    /// The levels that pass `func` against `reference`: worked out from
    /// the test itself at each of the 256 levels (the passing levels, or
    /// else the failing ones, form one run; the tests below check every
    /// function over many references).
    pub fn new(func: GLenum, reference: f64) -> Levels {
        let pass: [bool; 256] = std::array::from_fn(|a| compare(func, a as f64 / 255.0, reference));
        // The run of levels with the outcome `v`: first to one past the last.
        let run = |v: bool| match (pass.iter().position(|&p| p == v), pass.iter().rposition(|&p| p == v)) {
            (Some(lo), Some(last)) => (lo as u32, last as u32 + 1),
            _ => (0, 0),
        };
        let (lo, hi) = run(true);
        if pass[lo as usize..hi as usize].iter().all(|&p| p) {
            Levels { lo, hi, inside: true }
        } else {
            let (lo, hi) = run(false);
            Levels { lo, hi, inside: false }
        }
    }

    /// Whether level `a` passes.
    #[inline(always)]
    pub fn passes(self, a: u32) -> bool {
        (a.wrapping_sub(self.lo) < self.hi - self.lo) == self.inside
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::enums::*;

    #[test]
    fn levels_pass_exactly_where_the_test_does_for_every_function_and_reference() {
        let mut references: Vec<f64> = (0..=255).map(|k| k as f64 / 255.0).collect();
        references.extend((0..=1020).map(|k| k as f64 / 1020.0));
        references.extend([-1.0, 2.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.5, 1e-9, 1.0 - 1e-12]);
        for func in GL_NEVER..=GL_ALWAYS {
            for &r in &references {
                let levels = Levels::new(func, r);
                for a in 0..=255u32 {
                    assert_eq!(levels.passes(a), compare(func, a as f64 / 255.0, r), "func {func:#x}, reference {r}, level {a}");
                }
            }
        }
    }
}
