//! Storage of the depth and stencil buffers: owned by the context, or, for
//! a row band handed to a worker thread, a view of the owner's memory.
//!
//! A large buffer is placed on a 2 MiB boundary and, on Linux, marked for
//! transparent huge pages (`madvise(MADV_HUGEPAGE)`, a hint the kernel may
//! ignore): small primitives scattered over the screen touch a new 4 KiB
//! page on almost every row, and each such page costs a TLB miss.

use std::ops::{Deref, DerefMut};

use super::prefault::{advise_huge_pages, HUGE_PAGE};
use crate::ffi::boundary::ExternalSlice;

#[derive(Debug)]
pub enum Storage<T> {
    Owned(Vec<T>),
    /// `len` elements from `start` of a vector allocated larger, so that
    /// they begin on a huge-page boundary ([`Storage::zeroed`]).
    Aligned { vec: Vec<T>, start: usize, len: usize },
    View(ExternalSlice<T>),
}

impl Storage<u32> {
    /// `n` zeros. A buffer of at least two huge pages starts on a huge-page
    /// boundary, its whole huge pages advised as such; smaller ones are a
    /// plain vector (a huge page would add resident memory for nothing).
    pub fn zeroed(n: usize) -> Self {
        let pad = HUGE_PAGE / std::mem::size_of::<u32>();
        if n.saturating_mul(std::mem::size_of::<u32>()) < 2 * HUGE_PAGE || !cfg!(target_os = "linux") {
            let vec = vec![0; n];
            super::prefault::populate(&vec);
            return Storage::Owned(vec);
        }
        // Zeroed memory from the allocator is not touched until written, so
        // the advice comes before any page is faulted in.
        let vec: Vec<u32> = vec![0; n + pad];
        let addr = vec.as_ptr() as usize;
        let start = (addr.next_multiple_of(HUGE_PAGE) - addr) / std::mem::size_of::<u32>();
        let start = start.min(pad);
        advise_huge_pages(&vec[start..start + n]);
        Storage::Aligned { vec, start, len: n }
    }
}

impl<T> Deref for Storage<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        match self {
            Storage::Owned(v) => v,
            Storage::Aligned { vec, start, len } => &vec[*start..*start + *len],
            Storage::View(s) => s.as_slice(),
        }
    }
}

impl<T> DerefMut for Storage<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        match self {
            Storage::Owned(v) => v,
            Storage::Aligned { vec, start, len } => &mut vec[*start..*start + *len],
            Storage::View(s) => s.as_mut_slice(),
        }
    }
}

impl<T> From<Vec<T>> for Storage<T> {
    fn from(v: Vec<T>) -> Self {
        Storage::Owned(v)
    }
}

/// A clone is always owned (a view is copied).
impl<T: Clone> Clone for Storage<T> {
    fn clone(&self) -> Self {
        Storage::Owned(self.to_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeroed_storage_is_n_zeros_and_large_buffers_start_on_a_huge_page() {
        for n in [0, 1, 1000, HUGE_PAGE / 4 - 1, HUGE_PAGE / 2, HUGE_PAGE / 2 + 3, 1 << 20] {
            let mut s = Storage::zeroed(n);
            assert_eq!(s.len(), n);
            assert!(s.iter().all(|&v| v == 0));
            if n * 4 >= 2 * HUGE_PAGE && cfg!(target_os = "linux") {
                assert_eq!(s.as_ptr() as usize % HUGE_PAGE, 0, "{n} elements");
            }
            if let Some(last) = s.last_mut() {
                *last = 7;
            }
            let copy = s.clone();
            assert_eq!(&copy[..], &s[..]);
        }
    }
}
