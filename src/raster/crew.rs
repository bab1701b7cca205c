//! The threads that rasterize beside the calling thread: a crew started
//! once, which runs one piece of work at a time, shared by whichever of its
//! threads come in time.
//!
//! Contract:
//!
//! * **Takes** a piece of work, `work(t)` for thread index `t` (0 on the
//!   calling thread, 1 ..= helpers on the crew's), written so that the
//!   calling thread alone can do all of it: its parts are claimed through
//!   shared counters, and a thread that comes late finds nothing left.
//!   (The band renderer's bands are such parts, [`crate::vertex`].)
//! * **Hands on** nothing: [`Crew::run`] returns once the calling thread
//!   has done `work(0)` and no crew thread is still inside `work`; a crew
//!   thread that had not begun by then never begins. So the calling
//!   thread never waits for a thread to wake up, only for parts already
//!   being drawn. A panic on a crew thread is raised again on the calling
//!   thread, after the others have stopped.
//! * Crew threads that have just finished spin for a while (about
//!   [`SPIN`]) before they sleep: a frame's draws follow one another
//!   closely, and waking a sleeping thread costs tens of microseconds on a
//!   virtual machine, more than splitting a small draw saves. This is why
//!   the crew is its own: a scope of a general thread pool waits until
//!   every task it spawned has run, and so for every helper to wake.
//! * Output never depends on which threads did which part (the parts
//!   write disjoint rows).
//! * **Also here**, the policy every user of the crew shares: how many
//!   threads (`SOFTGL_THREADS`, default every core; [`thread_count`]),
//!   from how much work a batch or a clear is shared
//!   (`SOFTGL_THREAD_MIN_PIXELS`; [`thread_threshold`], [`threads_for`],
//!   with what a plain write counts, [`PLAIN_PIXEL_WEIGHT`]), into how many
//!   bands a clear ([`BANDS_PER_THREAD`]), and the crew itself, started once per
//!   process ([`crew`]).

use std::cell::UnsafeCell;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering::*};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// How long a crew thread keeps looking for the next piece of work before
/// it sleeps.
pub const SPIN: Duration = Duration::from_micros(300);

/// Set in [`Shared::active`] while a piece of work may still be joined.
const OPEN: usize = 1 << (usize::BITS - 1);

/// The work as the crew threads see it: its lifetime erased; only called
/// between [`Crew::run`] opening and the end of its wait (see there).
type Work = *const (dyn Fn(usize) + Sync + 'static);

/// Pixels of work (bounding boxes, a textured pixel counting
/// `1 + 3 × units`) below which one thread draws a batch:
/// `SOFTGL_THREAD_MIN_PIXELS`, by default 65,536 (a quad's two triangles
/// each count the quad's box, so a quad of 181² and up); 0 threads every
/// batch, which the tests use. Handing a batch to the crew ([`Crew::run`])
/// costs the calling thread a few microseconds, and a crew thread that is
/// still spinning joins at once. With the crew, on two cores (alternating
/// runs, median of 180–240 frames): the lecture's blend examples at 1024²,
/// six quads of 87,000 pixels, 4.79 ms a frame at the earlier 262,144
/// (which kept them on one thread), 3.99 ms at 32,768 and 3.61 ms at this
/// default (3.86 ms at 32,768 in the same run); at 256², quads of 5,500
/// pixels, 0.22 ms at either and 0.36 ms threading every batch. At
/// 32,768 the one-frame process of the benchmark (768 × 256, quads of
/// 16,384 pixels) started a thread for its draws; at this default it
/// starts none. (With the thread pool before the crew,
/// whose scope waited for its helper to wake, the blend examples at 256²
/// took 0.81 ms threading every batch.)
pub(crate) fn thread_threshold() -> f64 {
    static T: std::sync::OnceLock<f64> = std::sync::OnceLock::new();
    *T.get_or_init(|| {
        std::env::var("SOFTGL_THREAD_MIN_PIXELS").ok().and_then(|v| v.parse::<f64>().ok()).unwrap_or(65_536.0)
    })
}

/// What a plain write costs against an untextured pixel with a test or a
/// blend, for the thread threshold: the flat fullscreen quad wrote 3.5
/// Gpixel/s on one thread, the depth-tested one 0.47. Such a fill runs at
/// memory speed, which a second thread raises less: with the thread pool
/// before the crew, at 1024² it drew slower on two threads than on one
/// (median 0.43 against 0.31 ms), and at 2048² faster (0.59 against 0.90
/// ms, fastest of 80); with the crew, at 1024², 0.32 ms on two threads
/// against 0.65 ms on one (median of 180 frames). With 1/16, a quad's two
/// triangles, whose bounding boxes each cover it, thread from 512² up.
pub(crate) const PLAIN_PIXEL_WEIGHT: f64 = 0.0625;

/// Bands per thread that a clear's rows are cut into
/// ([`Framebuffer::clear_in_bands`](crate::framebuffer::Framebuffer::clear_in_bands));
/// a batch's are cut by its estimated work (`vertex/primitive.rs`).
pub(crate) const BANDS_PER_THREAD: usize = 4;

/// The threads to share `work` pixels of work between (a textured pixel
/// counting as the batch's weight says, a plain write as
/// [`PLAIN_PIXEL_WEIGHT`]): one below [`thread_threshold`] or where one
/// thread is asked for, else [`thread_count`] (the cores are counted only
/// then).
pub(crate) fn threads_for(work: f64) -> usize {
    if one_thread() || work < thread_threshold() {
        1
    } else {
        thread_count()
    }
}

/// `SOFTGL_THREADS=N` as set (read once; `None` when unset or not a
/// positive number).
pub(crate) fn requested_threads() -> Option<usize> {
    static N: std::sync::OnceLock<Option<usize>> = std::sync::OnceLock::new();
    *N.get_or_init(|| std::env::var("SOFTGL_THREADS").ok().and_then(|v| v.parse::<usize>().ok()).filter(|&n| n >= 1))
}

/// `SOFTGL_THREADS=N` (default: every core). Counting the cores reads the
/// process's cgroup files, a dozen system calls, so it is done only once a
/// batch could use a second thread ([`one_thread`] answers before that).
pub(crate) fn thread_count() -> usize {
    *THREAD_COUNT.get_or_init(|| requested_threads().unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())).min(64))
}

/// The threads that draw a batch's bands (`vertex/primitive.rs`), and
/// clear a large rectangle's (`framebuffer/clear.rs`), beside the calling
/// thread: [`thread_count`] − 1 of them, started once, on the first batch
/// or clear that uses them. `None` if they cannot be started, or in a child
/// of the process that started them (a `fork` copies none of its threads,
/// so work handed to them would never run): the draw then starts threads
/// of its own.
pub(crate) fn crew() -> Option<&'static Crew> {
    static CREW: std::sync::OnceLock<Option<(Crew, libc::pid_t)>> = std::sync::OnceLock::new();
    // SAFETY: getpid has no preconditions and cannot fail.
    let pid = unsafe { libc::getpid() };
    let (crew, owner) = CREW.get_or_init(|| Some((Crew::start(thread_count().saturating_sub(1).max(1))?, pid))).as_ref()?;
    (*owner == pid).then_some(crew)
}

/// [`thread_count`], once something has asked for it.
static THREAD_COUNT: std::sync::OnceLock<usize> = std::sync::OnceLock::new();

/// Whether draws may use more than one thread (counting the cores, if
/// not yet counted).
pub(crate) fn threads_available() -> bool {
    !one_thread() && thread_count() > 1
}

/// Known to be one thread without counting cores: `SOFTGL_THREADS=1`, or
/// a count already taken that came to one.
pub(crate) fn one_thread() -> bool {
    requested_threads() == Some(1) || THREAD_COUNT.get() == Some(&1)
}

struct Shared {
    /// Incremented for every piece of work posted.
    posted: AtomicU64,
    /// [`OPEN`] while the current work may be joined, and the number of
    /// crew threads inside it.
    active: AtomicUsize,
    /// The current work; written by [`Crew::run`] only while no crew
    /// thread is inside any work and none can join.
    work: UnsafeCell<Option<Work>>,
    /// A crew thread panicked inside the current work.
    panicked: AtomicBool,
    /// Crew threads asleep (or about to be) on `wake`.
    sleepers: AtomicUsize,
    lock: Mutex<()>,
    wake: Condvar,
}

// SAFETY: `work` is written only by the one thread inside `Crew::run` (the
// crew is used from one run at a time: `Crew::run` takes `busy`), while no
// crew thread can read it (the protocol in `Crew::run`); every other field
// is an atomic or a lock.
unsafe impl Sync for Shared {}
// SAFETY: as above; the raw pointer is only dereferenced under the protocol.
unsafe impl Send for Shared {}

/// A crew of threads; see the module contract.
pub struct Crew {
    shared: Arc<Shared>,
    /// Held by the run in progress: one piece of work at a time.
    busy: Mutex<()>,
}

impl Crew {
    /// A crew of `helpers` threads named `softgl-1`…, or `None` if they
    /// cannot all be started (those that were then sleep for good).
    pub fn start(helpers: usize) -> Option<Crew> {
        let shared = Arc::new(Shared {
            posted: AtomicU64::new(0),
            active: AtomicUsize::new(0),
            work: UnsafeCell::new(None),
            panicked: AtomicBool::new(false),
            sleepers: AtomicUsize::new(0),
            lock: Mutex::new(()),
            wake: Condvar::new(),
        });
        for t in 1..=helpers {
            let s = Arc::clone(&shared);
            std::thread::Builder::new().name(format!("softgl-{t}")).spawn(move || helper(&s, t)).ok()?;
        }
        Some(Crew { shared, busy: Mutex::new(()) })
    }

    /// Runs `work(0)` here and `work(t)` on each crew thread `t` that
    /// comes before this thread has finished `work(0)`; returns when none
    /// is inside `work` any more. While another thread's run holds the
    /// crew (a second context drawing on a thread of its own), this one
    /// does its work alone rather than wait.
    pub fn run(&self, work: &(dyn Fn(usize) + Sync)) {
        let _busy = match self.busy.try_lock() {
            Ok(g) => g,
            Err(std::sync::TryLockError::Poisoned(e)) => e.into_inner(),
            Err(std::sync::TryLockError::WouldBlock) => return work(0),
        };
        let s = &*self.shared;
        // SAFETY: only the lifetime is erased. The pointer is read by crew
        // threads only after they join (below, while OPEN is set), and
        // `Closed::drop` does not return, on success or unwinding, until
        // OPEN is clear and no crew thread is inside: so no crew thread
        // calls it after this function returns and `work` is still alive.
        let erased: Work = unsafe { std::mem::transmute::<*const (dyn Fn(usize) + Sync + '_), Work>(work as *const _) };
        // SAFETY: no crew thread is inside any work (the previous run
        // waited for that) and none can join (OPEN is clear), so none
        // reads `work` now; `busy` keeps other runs out.
        unsafe { *s.work.get() = Some(erased) };
        s.panicked.store(false, Relaxed);
        s.active.store(OPEN, Release);
        s.posted.fetch_add(1, SeqCst);
        if s.sleepers.load(SeqCst) > 0 {
            let _g = s.lock.lock().unwrap_or_else(|e| e.into_inner());
            s.wake.notify_all();
        }
        {
            let _closed = Closed(s);
            work(0);
        }
        if s.panicked.load(Acquire) {
            panic!("a rasterizing thread panicked");
        }
    }
}

/// Closes the current work and waits until no crew thread is inside it;
/// on drop, so that an unwinding caller waits too.
struct Closed<'a>(&'a Shared);

impl Drop for Closed<'_> {
    fn drop(&mut self) {
        let s = self.0;
        s.active.fetch_and(!OPEN, AcqRel);
        let mut spins = 0u32;
        while s.active.load(Acquire) != 0 {
            // Only threads drawing a part they claimed are waited for.
            spins += 1;
            if spins < 1 << 12 {
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
    }
}

/// A crew thread's life: wait for work, join it while it is open, repeat.
fn helper(s: &Shared, t: usize) {
    // Nothing was posted before the crew started: a thread that begins
    // after the first run opened still joins it.
    let mut seen = 0;
    loop {
        seen = next_posting(s, seen);
        let mut a = s.active.load(Acquire);
        let joined = loop {
            if a & OPEN == 0 {
                break false;
            }
            match s.active.compare_exchange_weak(a, a + 1, AcqRel, Acquire) {
                Ok(_) => break true,
                Err(now) => a = now,
            }
        };
        if !joined {
            continue;
        }
        // SAFETY: joined while OPEN: the run that set `work` is waiting for
        // this thread before it returns (see `Crew::run`), so the work is
        // alive and `work` is not being written.
        let work = unsafe { *s.work.get() };
        if let Some(work) = work {
            // SAFETY: as above: the work outlives this call.
            let work = unsafe { &*work };
            if std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(t))).is_err() {
                s.panicked.store(true, Release);
            }
        }
        s.active.fetch_sub(1, Release);
    }
}

/// Waits until `posted` moves past `seen` and returns its new value:
/// spinning for [`SPIN`], then asleep until woken.
fn next_posting(s: &Shared, seen: u64) -> u64 {
    let start = Instant::now();
    let mut spins = 0u32;
    loop {
        let now = s.posted.load(Acquire);
        if now != seen {
            return now;
        }
        spins = spins.wrapping_add(1);
        if spins % 64 == 0 && start.elapsed() > SPIN {
            break;
        }
        std::hint::spin_loop();
    }
    let mut g = s.lock.lock().unwrap_or_else(|e| e.into_inner());
    s.sleepers.fetch_add(1, SeqCst);
    loop {
        let now = s.posted.load(SeqCst);
        if now != seen {
            s.sleepers.fetch_sub(1, SeqCst);
            return now;
        }
        g = s.wake.wait(g).unwrap_or_else(|e| e.into_inner());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicU32;

    /// Parts claimed through a counter, as the band renderer claims bands.
    fn parts_done(crew: &Crew, parts: usize) -> (Vec<u32>, usize) {
        let next = AtomicUsize::new(0);
        let done: Vec<AtomicU32> = (0..parts).map(|_| AtomicU32::new(0)).collect();
        let helpers_joined = AtomicUsize::new(0);
        crew.run(&|t| {
            if t > 0 {
                helpers_joined.fetch_add(1, Relaxed);
            }
            loop {
                let k = next.fetch_add(1, Relaxed);
                let Some(d) = done.get(k) else { break };
                std::thread::sleep(Duration::from_micros(50));
                d.fetch_add(1, Relaxed);
            }
        });
        (done.iter().map(|d| d.load(Relaxed)).collect(), helpers_joined.load(Relaxed))
    }

    #[test]
    fn every_part_is_done_exactly_once_and_helpers_take_some() {
        let crew = Crew::start(2).expect("threads");
        let mut joined = 0;
        for _ in 0..50 {
            let (done, j) = parts_done(&crew, 64);
            assert!(done.iter().all(|&d| d == 1), "{done:?}");
            joined += j;
        }
        assert!(joined > 0, "no crew thread ever joined");
    }

    #[test]
    fn a_run_returns_with_no_crew_thread_inside_the_work() {
        let crew = Crew::start(3).expect("threads");
        for _ in 0..200 {
            let inside = AtomicUsize::new(0);
            let alive = AtomicBool::new(true);
            crew.run(&|t| {
                inside.fetch_add(1, SeqCst);
                if t > 0 {
                    // A crew thread inside: the run must wait for it.
                    std::thread::sleep(Duration::from_micros(20));
                    assert!(alive.load(SeqCst));
                }
                inside.fetch_sub(1, SeqCst);
            });
            alive.store(false, SeqCst);
            assert_eq!(inside.load(SeqCst), 0);
        }
    }

    #[test]
    fn a_panic_on_a_crew_thread_reaches_the_caller_and_the_crew_goes_on() {
        let crew = Crew::start(1).expect("threads");
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            crew.run(&|t| {
                if t == 0 {
                    // Give the crew thread time to join.
                    std::thread::sleep(Duration::from_millis(20));
                } else {
                    panic!("crew thread");
                }
            })
        }));
        assert!(result.is_err());
        let (done, _) = parts_done(&crew, 8);
        assert!(done.iter().all(|&d| d == 1));
    }

    #[test]
    fn a_run_while_another_holds_the_crew_does_its_work_alone_without_waiting() {
        let crew = Crew::start(1).expect("threads");
        let (started, second_done, first_done) = (AtomicBool::new(false), AtomicBool::new(false), AtomicBool::new(false));
        std::thread::scope(|s| {
            s.spawn(|| {
                crew.run(&|t| {
                    if t == 0 {
                        started.store(true, SeqCst);
                        // Hold the crew until the second run has finished.
                        let start = Instant::now();
                        while !second_done.load(SeqCst) && start.elapsed() < Duration::from_secs(5) {
                            std::thread::yield_now();
                        }
                    }
                });
                first_done.store(true, SeqCst);
            });
            while !started.load(SeqCst) {
                std::thread::yield_now();
            }
            let threads = Mutex::new(Vec::new());
            crew.run(&|t| threads.lock().expect("lock").push(t));
            // It did not wait for the first run to end.
            assert!(!first_done.load(SeqCst));
            second_done.store(true, SeqCst);
            assert_eq!(threads.into_inner().expect("lock"), vec![0]);
        });
    }

    #[test]
    fn sleeping_crew_threads_are_woken_by_the_next_run() {
        let crew = Crew::start(1).expect("threads");
        std::thread::sleep(SPIN * 4);
        let joined = AtomicBool::new(false);
        crew.run(&|t| {
            if t == 0 {
                let start = Instant::now();
                while !joined.load(SeqCst) && start.elapsed() < Duration::from_secs(5) {
                    std::thread::yield_now();
                }
            } else {
                joined.store(true, SeqCst);
            }
        });
        assert!(joined.load(SeqCst), "the sleeping thread was not woken");
    }
}
