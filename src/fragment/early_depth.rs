//! The early depth test (§4.1.5 read ahead of texturing): which
//! fragments of a span can still pass the depth test, so that texturing
//! may skip the others. Takes the span's window z, reads the depth buffer
//! and the depth, stencil and alpha test state; changes no byte of the
//! result, since the depth test that follows discards exactly the
//! fragments this one marks. Where no test comes between them, it is the
//! depth test itself (writes included), and the later one is not run.
//!
//! Also the fixed-point texturing path's choice of which spans take it:
//! where little is occluded, the extra read of the depth row costs more
//! than the texturing it saves.

use super::{depth, DepthTest, FragmentState, Span, SPAN_MAX};
use crate::framebuffer::Framebuffer;

/// The early depth test: which fragments of `span` can still pass the
/// depth test, into `live` (each of the span's lanes written), judged
/// against the depth buffer as it is (read, and written only where `last`
/// says so, below); returns how
/// many can. Texturing skips the others, which the depth test discards
/// whatever their colour. Without stencil only: with it, the alpha test
/// decides whether a depth-failing fragment updates the stencil buffer
/// (§4.1.4–4.1.6), so its colour still matters. Nothing writes depth
/// between this and the real test, and a span's pixels are distinct, so
/// the two agree.
///
/// Written in place and counted by the test, not returned and scanned:
/// the caller's reads of flags just stored (a copy of the array, a scan
/// for any) waited for the stores, 1.4 % of the billboards' frame.
///
/// `last`: no test after this one can discard a fragment (see
/// [`is_last`]), so this test is the depth test itself and writes the
/// passing fragments' depths as it would; the flags and count are then
/// its result, and the depth test after texturing is not run.
pub fn live(fb: &mut Framebuffer, fs: &FragmentState, span: &Span, live: &mut [bool; SPAN_MAX], last: bool) -> usize {
    let len = span.len.min(SPAN_MAX);
    // The whole array in full-width stores (a fill of `len` flags stored
    // some one by one, and the test's wider loads of them waited).
    *live = [true; SPAN_MAX];
    if let (None, Some(dt), Some(db)) = (&fs.stencil, &fs.depth, fb.depth.as_mut()) {
        let test = DepthTest { write: dt.write && last, ..*dt };
        let conv = db.to_fixed_fn();
        let x0 = span.x.max(0) as usize;
        if let Some(row) = db.row_mut(span.y).get_mut(x0..x0 + len) {
            return depth::test_span(&test, &conv, &span.z[..len], row, &mut live[..len]) as usize;
        }
    }
    len
}

/// Whether [`live`] can mark a fragment dead under this state and
/// framebuffer: a depth test and a depth buffer, and no stencil test.
/// A fact of the draw, decided once for it.
pub fn applies(fb: &Framebuffer, fs: &FragmentState) -> bool {
    fs.stencil.is_none() && fs.depth.is_some() && fb.depth.is_some()
}

/// Whether [`live`] may be the depth test itself on the 8-bit path: it
/// applies ([`applies`]) and there is no alpha test, the only test that
/// path runs before the depth test, so every fragment it passes reaches
/// the depth test with the same z against the same stored value (nothing
/// writes depth in between, and a span's pixels are distinct).
pub fn is_last(fb: &Framebuffer, fs: &FragmentState) -> bool {
    applies(fb, fs) && fs.alpha_test.is_none()
}

/// Fragments tested before [`Sampling`] judges the rate of failures.
const WARM_UP: u32 = 512;
/// Fragments over which failures are counted: past it, both counts are
/// halved, so the rate follows the recent spans.
const WINDOW: u32 = 8192;
/// Below the rate, one span in this many takes the test, to notice when
/// the primitives start to be occluded.
const PROBE_EVERY: u32 = 16;

/// Which spans take the early depth test on a path where it is optional:
/// every span while at least an eighth of the recently tested fragments
/// failed it (or fewer than [`WARM_UP`] were tested), else one span in
/// [`PROBE_EVERY`]. Which spans take it never changes the result, only
/// the time (billboards in random depth order: 8 % faster with it; the
/// DOT3 scene, where every fragment passes, 12 % slower with it on every
/// span).
#[derive(Clone, Copy, Debug, Default)]
pub struct Sampling {
    tested: u32,
    failed: u32,
    since_probe: u32,
}

impl Sampling {
    /// Whether the next span takes the test.
    pub fn wants_test(&mut self) -> bool {
        if self.tested < WARM_UP || self.failed.saturating_mul(8) >= self.tested {
            return true;
        }
        self.since_probe += 1;
        if self.since_probe >= PROBE_EVERY {
            self.since_probe = 0;
            return true;
        }
        false
    }

    /// Records a tested span: `tested` fragments, `failed` of them failing.
    pub fn record(&mut self, tested: usize, failed: usize) {
        self.tested = self.tested.saturating_add(tested as u32);
        self.failed = self.failed.saturating_add(failed as u32);
        if self.tested >= WINDOW {
            self.tested /= 2;
            self.failed /= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampling_tests_every_span_while_fragments_fail_and_probes_otherwise() {
        let mut s = Sampling::default();
        // Warm-up: every span, however few fail.
        for _ in 0..WARM_UP / 64 {
            assert!(s.wants_test());
            s.record(64, 0);
        }
        // Nothing fails: one span in PROBE_EVERY.
        assert_eq!((0..PROBE_EVERY * 4).filter(|_| s.wants_test()).count(), 4);
        // Half fail: every span again, once they outweigh the history.
        for _ in 0..WINDOW / 64 {
            s.record(64, 32);
        }
        assert!((0..PROBE_EVERY).all(|_| s.wants_test()));
        // Then nothing fails for a while: back to probing.
        for _ in 0..WINDOW / 16 {
            s.record(64, 0);
        }
        assert_eq!((0..PROBE_EVERY).filter(|_| s.wants_test()).count(), 1);
    }
}
