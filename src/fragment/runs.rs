//! The buffer side of a packed span (GL 1.5 §4.1, for the fragments of
//! several rows that [`super::rgba8::process_packed`] takes at once): the
//! words of a run of consecutive pixels copied between a buffer's row and
//! the span's lanes, and a run's colour words stored where its fragments
//! are live.
//!
//! Contract:
//!
//! * **Takes** a run: a slice of a row (depth words, or colour bytes four
//!   to a pixel) and the span's lanes for the same fragments. A run is as
//!   long as the shorter of the two.
//! * **Hands on** the copied words. Nothing outside the run is read or
//!   written, and the masked store writes only the pixels of live
//!   fragments.
//! * **Reads** no state. `AVX512`, the constant of the copy of
//!   [`crate::cpu::multiversioned!`] it is called from, chooses masked
//!   AVX-512 loads and stores of sixteen words at a time over a loop
//!   word by word: a small triangle's runs are a few pixels each, where
//!   the loop cost a branch and a load per word (and its unrolled form a
//!   remainder loop per run). Both move the same bytes; the tests below
//!   compare them at every length up to a span's.
//! * Never panics: lengths come from the slices.

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;

/// `dst[i] = src[i]` over the run.
#[inline(always)]
pub fn copy_words<const AVX512: bool>(dst: &mut [u32], src: &[u32]) {
    let n = dst.len().min(src.len());
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: `AVX512` is true only in the AVX-512 copy of a
        // multiversioned function, which runs only where the CPU has
        // AVX-512 F, BW and VL; both pointers hold n words.
        unsafe { copy_words_avx512(dst.as_mut_ptr(), src.as_ptr(), n) };
        return;
    }
    for (d, &s) in dst[..n].iter_mut().zip(&src[..n]) {
        *d = s;
    }
}

/// The words of a run of colour pixels (four bytes each, in memory
/// order, read as little-endian words) into `dst`.
#[inline(always)]
pub fn load_pixels<const AVX512: bool>(dst: &mut [u32], row: &[u8]) {
    let n = dst.len().min(row.len() / 4);
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: as in `copy_words`; `row` holds 4n bytes, and x86-64
        // words are little-endian, as `from_le_bytes` reads them.
        unsafe { copy_words_avx512(dst.as_mut_ptr(), row.as_ptr().cast(), n) };
        return;
    }
    for (w, px) in dst[..n].iter_mut().zip(row.chunks_exact(4)) {
        *w = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
    }
}

/// Each word of `words` stored, little-endian, at its pixel of the run of
/// colour pixels `row` (four bytes each) where `live` is true.
#[inline(always)]
pub fn store_live_pixels<const AVX512: bool>(row: &mut [u8], words: &[u32], live: &[bool]) {
    let n = (row.len() / 4).min(words.len()).min(live.len());
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: as in `copy_words`; `row` holds 4n bytes, `words` n
        // words and `live` n bools (one byte each, 0 or 1).
        unsafe { store_live_avx512(row.as_mut_ptr().cast(), words.as_ptr(), live.as_ptr().cast(), n) };
        return;
    }
    for ((px, &w), &l) in row.chunks_exact_mut(4).zip(&words[..n]).zip(&live[..n]) {
        if l {
            px.copy_from_slice(&w.to_le_bytes());
        }
    }
}

/// The mask of the first `n` of sixteen lanes (all for n ≥ 16).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn first_lanes(n: usize) -> __mmask16 {
    if n >= 16 {
        0xFFFF
    } else {
        (1u16 << n) - 1
    }
}

/// [`copy_words`] of `n` words, sixteen at a time; the lanes past the run's
/// end are masked off, so they are neither read nor written.
///
/// # Safety
/// The CPU has AVX-512 F; `src` may be read and `dst` written for `n`
/// words.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn copy_words_avx512(dst: *mut u32, src: *const u32, n: usize) {
    let mut i = 0;
    while i < n {
        let k = first_lanes(n - i);
        // SAFETY: the lanes of k lie within the n words of each pointer.
        unsafe {
            let v = _mm512_maskz_loadu_epi32(k, src.add(i).cast());
            _mm512_mask_storeu_epi32(dst.add(i).cast(), k, v);
        }
        i += 16;
    }
}

/// [`store_live_pixels`] of `n` pixels, sixteen at a time.
///
/// # Safety
/// The CPU has AVX-512 F, BW and VL; `dst` may be written and `words`
/// read for `n` words, and `live` read for `n` bytes, each 0 or 1.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw,avx512vl")]
#[inline]
unsafe fn store_live_avx512(dst: *mut u32, words: *const u32, live: *const u8, n: usize) {
    let mut i = 0;
    while i < n {
        let k = first_lanes(n - i);
        // SAFETY: the lanes of k lie within the n entries of each pointer.
        unsafe {
            let l = _mm_maskz_loadu_epi8(k, live.add(i).cast());
            let on = k & _mm_test_epi8_mask(l, l);
            let v = _mm512_maskz_loadu_epi32(k, words.add(i).cast());
            _mm512_mask_storeu_epi32(dst.add(i).cast(), on, v);
        }
        i += 16;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A row of distinct words with a guard word either side of the run.
    fn row(len: usize) -> Vec<u32> {
        (0..len as u32 + 2).map(|i| 0x1000_0000 + i * 0x0101_0101).collect()
    }

    #[test]
    fn masked_and_plain_copies_move_the_same_words_and_nothing_past_the_run() {
        if !crate::cpu::runs_avx512() {
            return;
        }
        for n in 0..=64 {
            let src = row(n);
            let (mut a, mut b) = (vec![7u32; n + 2], vec![7u32; n + 2]);
            copy_words::<true>(&mut a[1..n + 1], &src[1..n + 1]);
            copy_words::<false>(&mut b[1..n + 1], &src[1..n + 1]);
            assert_eq!(a, b, "run of {n}");
            assert_eq!((a[0], a[n + 1]), (7, 7), "run of {n}");
        }
    }

    #[test]
    fn masked_and_plain_pixel_loads_read_the_same_words() {
        if !crate::cpu::runs_avx512() {
            return;
        }
        for n in 0..=64 {
            let bytes: Vec<u8> = (0..4 * n).map(|i| (i * 37 % 251) as u8).collect();
            let (mut a, mut b) = (vec![0u32; n], vec![0u32; n]);
            load_pixels::<true>(&mut a, &bytes);
            load_pixels::<false>(&mut b, &bytes);
            assert_eq!(a, b, "run of {n}");
        }
    }

    #[test]
    fn masked_and_plain_live_stores_write_only_live_pixels_of_the_run() {
        if !crate::cpu::runs_avx512() {
            return;
        }
        for n in 0..=64 {
            let words = row(n);
            let live: Vec<bool> = (0..n).map(|i| (i * 7 + n) % 3 != 0).collect();
            let (mut a, mut b) = (vec![0xEEu8; 4 * n + 8], vec![0xEEu8; 4 * n + 8]);
            store_live_pixels::<true>(&mut a[4..4 * n + 4], &words[..n], &live);
            store_live_pixels::<false>(&mut b[4..4 * n + 4], &words[..n], &live);
            assert_eq!(a, b, "run of {n}");
            assert!(a[..4].iter().chain(&a[4 * n + 4..]).all(|&x| x == 0xEE), "run of {n}");
            for (i, &l) in live.iter().enumerate() {
                let px = u32::from_le_bytes(a[4 + 4 * i..8 + 4 * i].try_into().unwrap());
                assert_eq!(px, if l { words[i] } else { 0xEEEE_EEEE }, "run of {n}, pixel {i}");
            }
        }
    }
}
