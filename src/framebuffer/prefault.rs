//! Backing memory with pages before a large write, one system call for the
//! whole range instead of one page fault per 4 KiB page.
//!
//! Takes: a byte range the caller is about to write (a buffer the first
//! clear fills, a `glReadPixels` destination). Hands on: nothing; the
//! contents never change, only whether the pages are already backed (and
//! whether as transparent huge pages, [`advise_huge_pages`]). On
//! Linux 5.14 and later this is `madvise(MADV_POPULATE_WRITE)`; elsewhere,
//! or where the kernel declines, nothing happens and the pages fault in as
//! they are first written. A process that draws one frame writes memory
//! fresh from the allocator almost everywhere it writes, and under a
//! hypervisor each page fault costs a trap. Populating the application's
//! colour buffer at its first whole clear and the read-back destination,
//! as the depth buffer already was, took the benchmark's one-frame process
//! (768 × 256) from 4.24 to 3.89 ms, median of 300 alternating runs (a
//! first write of 768 KiB in a C program: 0.325 → 0.221 ms).

/// Writes of fewer bytes than this are left to fault in as they go.
pub const MIN_BYTES: usize = 64 << 10;

/// The system's page size (4 KiB where it cannot be asked).
fn page_size() -> usize {
    #[cfg(unix)]
    {
        // SAFETY: sysconf has no preconditions.
        let p = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
        if p > 0 {
            return p as usize;
        }
    }
    4096
}

/// The whole pages inside `s`, as `(begin, end)` addresses, if any.
fn whole_pages<T>(s: &[T]) -> Option<(usize, usize)> {
    let page = page_size();
    let start = s.as_ptr() as usize;
    let begin = start.checked_next_multiple_of(page)?;
    let end = (start + std::mem::size_of_val(s)) & !(page - 1);
    (end > begin).then_some((begin, end))
}

/// Backs the whole pages of `s` with memory.
pub fn populate<T>(s: &[T]) {
    #[cfg(target_os = "linux")]
    if let Some((begin, end)) = whole_pages(s) {
        // SAFETY: the range lies inside `s`'s allocation; populating backs
        // its pages with memory and never changes their contents.
        unsafe { libc::madvise(begin as *mut libc::c_void, end - begin, libc::MADV_POPULATE_WRITE) };
    }
    #[cfg(not(target_os = "linux"))]
    let _ = s;
}

/// [`populate`]s `s` if it holds at least [`MIN_BYTES`] and its first
/// whole page is not yet backed (`mincore`): memory that has not been
/// written since the allocator handed it out. Memory already in use, as a
/// buffer read back into every frame is, costs one `mincore` and no more.
/// Its whole huge pages are advised first ([`advise_huge_pages`]), while
/// none of its pages is backed, so that they are backed as huge pages:
/// the application's colour buffer at 1024², of which one of its two huge
/// pages lies wholly inside a `malloc`'d buffer, drew 100,000 small
/// triangles in 67.0 against 68.4 ms and the billboards in 15.3 against
/// 15.6 (one thread, fastest of 50 alternating frames).
pub fn populate_if_untouched<T>(s: &[T]) {
    #[cfg(target_os = "linux")]
    if std::mem::size_of_val(s) >= MIN_BYTES {
        let Some((begin, _)) = whole_pages(s) else { return };
        let mut resident = 0u8;
        // SAFETY: `begin` is page-aligned and its page lies inside `s`;
        // mincore writes one byte for one page into `resident`.
        let r = unsafe { libc::mincore(begin as *mut libc::c_void, page_size(), &mut resident) };
        if r == 0 && resident & 1 == 0 {
            advise_huge_pages(s);
            populate(s);
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = s;
}

/// The size of a transparent huge page on x86-64 and most 64-bit Linux.
pub const HUGE_PAGE: usize = 2 << 20;

/// Asks for transparent huge pages (`madvise(MADV_HUGEPAGE)`) over the
/// whole huge pages inside `s`: no effect elsewhere, and none where the
/// kernel declines. Small primitives scattered over the screen touch a new
/// 4 KiB page on almost every row of a buffer, each page a TLB miss. Only
/// pages inside `s` are advised, so no memory outside it is backed.
pub fn advise_huge_pages<T>(s: &[T]) {
    #[cfg(target_os = "linux")]
    {
        let start = s.as_ptr() as usize;
        let (begin, end) = (start.next_multiple_of(HUGE_PAGE), (start + std::mem::size_of_val(s)) & !(HUGE_PAGE - 1));
        if end > begin {
            // SAFETY: the range lies inside `s`'s allocation; the advice
            // changes how its pages are backed, never their contents.
            unsafe { libc::madvise(begin as *mut libc::c_void, end - begin, libc::MADV_HUGEPAGE) };
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = s;
}

/// Whether the first whole page of `s` is backed by memory (`None` where
/// the system does not say), for tests.
#[cfg(test)]
fn first_page_resident<T>(s: &[T]) -> Option<bool> {
    let (begin, _) = whole_pages(s)?;
    let mut resident = 0u8;
    // SAFETY: as in `populate_if_untouched`.
    let r = unsafe { libc::mincore(begin as *mut libc::c_void, page_size(), &mut resident) };
    (r == 0).then_some(resident & 1 == 1)
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    /// Fresh anonymous memory of `n` bytes, unbacked until written.
    fn fresh(n: usize) -> &'static mut [u8] {
        // SAFETY: an anonymous private mapping of `n` bytes, never unmapped
        // (a test's few pages); mmap zero-fills it.
        unsafe {
            let p = libc::mmap(std::ptr::null_mut(), n, libc::PROT_READ | libc::PROT_WRITE, libc::MAP_PRIVATE | libc::MAP_ANONYMOUS, -1, 0);
            assert_ne!(p, libc::MAP_FAILED);
            std::slice::from_raw_parts_mut(p as *mut u8, n)
        }
    }

    #[test]
    fn populating_backs_fresh_memory_and_keeps_its_contents() {
        let m = fresh(MIN_BYTES * 2);
        if first_page_resident(m) != Some(false) {
            return; // a system that backs anonymous memory at once
        }
        populate_if_untouched(m);
        // Kernels before 5.14 decline MADV_POPULATE_WRITE.
        if first_page_resident(m) == Some(true) {
            assert!(m.iter().all(|&b| b == 0));
        }
    }

    /// The `VmFlags` of the mapping that holds address `a`, from
    /// `/proc/self/smaps`.
    fn vm_flags(a: usize) -> Option<String> {
        let smaps = std::fs::read_to_string("/proc/self/smaps").ok()?;
        let mut inside = false;
        for line in smaps.lines() {
            let range = line.split_whitespace().next().and_then(|r| r.split_once('-'));
            if let Some((lo, hi)) = range.and_then(|(l, h)| Some((usize::from_str_radix(l, 16).ok()?, usize::from_str_radix(h, 16).ok()?))) {
                inside = lo <= a && a < hi;
            } else if inside {
                if let Some(flags) = line.strip_prefix("VmFlags:") {
                    return Some(flags.trim().to_string());
                }
            }
        }
        None
    }

    #[test]
    fn fresh_memory_is_advised_huge_pages_only_within_it() {
        let m = fresh(3 * HUGE_PAGE);
        if first_page_resident(m) != Some(false) {
            return;
        }
        // From just past the start, so that the buffer's first whole huge
        // page is the mapping's second (or later) one.
        let s = &m[4096..];
        populate_if_untouched(s);
        let huge = (s.as_ptr() as usize).next_multiple_of(HUGE_PAGE);
        let Some(flags) = vm_flags(huge) else { return };
        assert!(flags.split_whitespace().any(|f| f == "hg"), "whole huge page inside the buffer advised: {flags}");
        let before = vm_flags(m.as_ptr() as usize).unwrap_or_default();
        assert!(!before.split_whitespace().any(|f| f == "hg"), "memory before the first whole huge page not advised: {before}");
    }

    #[test]
    fn small_or_written_memory_is_left_alone() {
        let m = fresh(MIN_BYTES * 2);
        if first_page_resident(m) != Some(false) {
            return;
        }
        populate_if_untouched(&m[..MIN_BYTES / 2]);
        assert_eq!(first_page_resident(m), Some(false), "below MIN_BYTES nothing is populated");
        m[0] = 7;
        populate_if_untouched(m);
        let page = page_size();
        assert_eq!(first_page_resident(&m[page * 5..]), Some(false), "a buffer in use is not populated again");
        assert_eq!(m[0], 7);
    }
}
