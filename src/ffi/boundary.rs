//! The one panic boundary and the one set of pointer helpers that every entry
//! point uses, so that no shim repeats argument-checking boilerplate.
//!
//! * [`gl`] runs a command on the current context and records the error its
//!   `Err` names (the command then has had no effect): no current context → no
//!   effect and the type's default result; a command issued between
//!   `glBegin` and `glEnd` that the spec does not allow there → records
//!   `GL_INVALID_OPERATION` (GL 1.5 §2.6.3); a panic is caught here and
//!   recorded as `GL_OUT_OF_MEMORY`, never unwinding into C.
//! * [`gl_state_query`] is [`gl`] for the queries of state, which leave
//!   pending draws waiting.
//! * [`gl_in_begin`] is the same for the commands the spec allows between
//!   `glBegin` and `glEnd` (vertex attributes, `glArrayElement`, ...).
//! * [`compiled`], [`compiled_in_begin`], [`compiled_vertex_state`],
//!   [`compiled_vertex_state_in_begin`], [`compiled_from_memory`] and
//!   [`compiled_unpack`] are the same for commands that display lists hold
//!   (GL 1.5 §5.4): between `glNewList` and `glEndList` they are recorded
//!   (and, under `GL_COMPILE_AND_EXECUTE`, run). `gl` and `gl_in_begin`
//!   are for the commands that always execute at once. Which helper a shim
//!   calls is thus its entry in §5.4's lists.
//! * [`boundary`] catches panics for entry points that need no current
//!   context (the OSMesa API).
//! * `read`, `slice`, `slice_mut` and `write` turn C pointers into Rust
//!   values; a NULL pointer gives `None`, and the shim then does nothing.
//! * [`gen_into`] and [`delete_names`] are the whole of every `glGen*` and
//!   `glDelete*` shim: the count check and the name array.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use crate::context::{self, Context};
use crate::ffi::enums::GL_INVALID_VALUE;
use crate::list::Command;
use crate::vertex::immediate::VertexCommand;
use crate::ffi::types::{GLenum, GLsizei, GLuint};
use crate::state::GlResult;

/// Runs `f` with panics caught; a panic yields `R::default()`.
pub fn boundary<R: Default>(f: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(_) => R::default(),
    }
}

fn run<R: Default>(allowed_in_begin: bool, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    boundary(|| context::with_current(|ctx| ctx.execute(allowed_in_begin, f)).unwrap_or_default())
}

/// A GL command that is illegal between `glBegin` and `glEnd` and that
/// display lists do not hold: it executes at once even while a list is
/// being compiled (§5.4's list of such commands, and every query).
pub fn gl<R: Default>(f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    run(false, f)
}

/// [`gl`] for a query of state (`glGetError`, `glGet*v`, `glIsEnabled`):
/// the draws waiting for the next stay pending
/// ([`Context::execute_state_query`]).
pub fn gl_state_query<R: Default>(f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    boundary(|| context::with_current(|ctx| ctx.execute_state_query(f)).unwrap_or_default())
}

/// A GL command that may be issued between `glBegin` and `glEnd` and that
/// display lists do not hold.
pub fn gl_in_begin<R: Default>(f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    run(true, f)
}

/// Puts `cmd` into the list under construction, and runs it too under
/// `GL_COMPILE_AND_EXECUTE`.
fn record(ctx: &mut Context, cmd: Command) {
    if ctx.compile(cmd.clone()) {
        cmd.execute(ctx);
    }
}

/// A command a display list holds, made from `value`: while a list is
/// compiled, `command(value)` goes into it (and runs under
/// `GL_COMPILE_AND_EXECUTE`); otherwise `now(ctx, value)` runs it.
#[inline(always)]
fn run_recorded<T>(value: T, command: impl FnOnce(T) -> Command, now: impl FnOnce(&mut Context, T)) {
    boundary(|| {
        context::with_current(|ctx| {
            if ctx.compiling() {
                record(ctx, command(value))
            } else {
                now(ctx, value)
            }
        });
    })
}

fn run_compiled<F>(allowed_in_begin: bool, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    run_recorded(f, |f| Command::new(allowed_in_begin, Arc::new(f)), |ctx, f| ctx.execute(allowed_in_begin, f))
}

/// A GL command that is illegal between `glBegin` and `glEnd` and that a
/// display list compiles; `f` owns its arguments.
pub fn compiled(f: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) {
    run_compiled(false, f)
}

/// [`compiled`] for a command that changes only state the vertex stage
/// reads (the matrix stacks, lights, materials): the draws waiting for the
/// next stay pending ([`Context::execute_vertex_state_command`]).
pub fn compiled_vertex_state(f: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) {
    run_vertex_state(false, f)
}

/// [`compiled_vertex_state`] for a command the spec allows between
/// `glBegin` and `glEnd` (`glMaterial`).
pub fn compiled_vertex_state_in_begin(f: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) {
    run_vertex_state(true, f)
}

fn run_vertex_state<F>(allowed_in_begin: bool, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    run_recorded(f, |f| Command::vertex_state(allowed_in_begin, Arc::new(f)), |ctx, f| ctx.execute_vertex_state_command(allowed_in_begin, f))
}

/// `glBegin(mode)`, recorded with its mode.
pub fn compiled_begin(mode: GLenum) {
    run_recorded(Command::begin(mode), |c| c, |ctx, c| c.execute(ctx))
}

/// `glEnd`, recorded as such.
pub fn compiled_end() {
    run_recorded(Command::end(), |c| c, |ctx, c| c.execute(ctx))
}

/// A vertex command (`glVertex`, `glColor`, `glNormal`, `glTexCoord`, ...),
/// recorded with its values. Inlined into each entry point, where the
/// command's kind is known, so that running it dispatches on nothing.
#[inline(always)]
pub fn compiled_vertex(cmd: VertexCommand) {
    boundary(|| {
        context::with_current(|ctx| {
            if ctx.compiling() {
                record(ctx, Command::vertex(cmd))
            } else {
                ctx.execute_block_command(|c| c.vertex_command(cmd))
            }
        });
    })
}

/// A GL command allowed between `glBegin` and `glEnd` that a display list
/// compiles (vertex attributes, `glMaterial`, `glCallList`, ...).
pub fn compiled_in_begin(f: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) {
    run_compiled(true, f)
}

/// A compiled command that reads client memory: `now` runs it on the
/// memory in place; `own`, called instead while a list is compiled, copies
/// what the command reads (so it sees the memory and pixel-store state of
/// that moment; an error it returns is recorded then) and returns the
/// command over that copy.
pub fn compiled_from_memory<F>(allowed_in_begin: bool, now: impl FnOnce(&mut Context) -> GlResult, own: impl FnOnce(&mut Context) -> GlResult<F>)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    boundary(|| {
        context::with_current(|ctx| {
            if !ctx.compiling() {
                return ctx.execute(allowed_in_begin, now);
            }
            if let Some(f) = ctx.execute(true, |c| own(c).map(Some)) {
                record(ctx, Command::new(allowed_in_begin, Arc::new(f)))
            }
        });
    })
}

/// A compiled command that unpacks an image from client memory (§3.6.4):
/// `size` says how many bytes it reads under the current unpack state, and
/// `f` runs with those bytes (`None` for a NULL pointer). A list keeps a
/// copy of the bytes and the unpack state they were laid out under, and
/// runs `f` under that state (§5.4: pixels are unpacked at compile time).
///
/// # Safety
/// `pixels` is NULL or points to the bytes `size` names.
pub unsafe fn compiled_unpack<F>(pixels: *const std::ffi::c_void, size: impl Fn(&Context) -> GlResult<usize>, f: F)
where
    F: Fn(&mut Context, Option<&[u8]>) -> GlResult + Clone + Send + Sync + 'static,
{
    let g = f.clone();
    let copy = |c: &mut Context| {
        let data: Option<Vec<u8>> = slice(pixels.cast::<u8>(), size(c)?).map(<[u8]>::to_vec);
        let unpack = c.state.pixel_store.unpack;
        Ok(move |c: &mut Context| {
            let outer = std::mem::replace(&mut c.state.pixel_store.unpack, unpack);
            let r = g(c, data.as_deref());
            c.state.pixel_store.unpack = outer;
            r
        })
    };
    compiled_from_memory(false, |c| f(c, slice(pixels.cast::<u8>(), size(c)?)), copy)
}

/// Whether `len` values of `T` are more than any allocation can hold.
fn too_large<T>(len: usize) -> bool {
    len.checked_mul(std::mem::size_of::<T>()).map_or(true, |b| b > isize::MAX as usize)
}

/// Reads `N` values from a C array; `None` for NULL.
///
/// # Safety
/// `p` is NULL or points to `N` readable values of `T`.
pub unsafe fn read<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    let mut out = [std::mem::MaybeUninit::<T>::uninit(); N];
    for (i, o) in out.iter_mut().enumerate() {
        o.write(std::ptr::read_unaligned(p.add(i)));
    }
    Some(out.map(|v| v.assume_init()))
}

/// A C array as a slice; `None` for NULL or a length that cannot be an
/// allocation.
///
/// # Safety
/// `p` is NULL or points to `len` readable, initialised, aligned values.
pub unsafe fn slice<'a, T>(p: *const T, len: usize) -> Option<&'a [T]> {
    if p.is_null() || too_large::<T>(len) {
        return None;
    }
    Some(std::slice::from_raw_parts(p, len))
}

/// A C array copied into a `Vec`; `None` for NULL. Compiled commands
/// take their array arguments this way: a display list must own what it
/// holds, never borrow client memory as a [`slice`] would.
///
/// # Safety
/// As [`slice`].
pub unsafe fn owned<T: Copy>(p: *const T, len: usize) -> Option<Vec<T>> {
    slice(p, len).map(<[T]>::to_vec)
}

/// A `glDelete*` call: the `n` names at `p` handed to `delete`;
/// `GL_INVALID_VALUE` for a negative `n`, nothing for NULL.
///
/// # Safety
/// `p` is NULL or points to `n` readable names.
pub unsafe fn delete_names(n: GLsizei, p: *const GLuint, delete: impl FnOnce(&mut Context, &[u32])) {
    if n < 0 {
        gl(|_| Err::<(), _>(GL_INVALID_VALUE));
    } else if let Some(v) = slice(p, n as usize) {
        gl(|c| {
            delete(c, v);
            Ok(())
        })
    }
}

/// A `glGen*` call: `n` names from `make`, written to `out`;
/// `GL_INVALID_VALUE` for a negative `n`.
///
/// # Safety
/// `out` is NULL or points to `n` writable names.
pub unsafe fn gen_into(n: GLsizei, out: *mut GLuint, make: impl FnOnce(&mut Context, usize) -> GlResult<Vec<u32>>) {
    let got = gl(|c| if n < 0 { Err(GL_INVALID_VALUE) } else { make(c, n as usize) });
    write(out, &got);
}

/// A writable C array as a slice; `None` for NULL or an impossible length.
///
/// # Safety
/// `p` is NULL or points to `len` writable, aligned values, not aliased.
pub unsafe fn slice_mut<'a, T>(p: *mut T, len: usize) -> Option<&'a mut [T]> {
    if p.is_null() || too_large::<T>(len) {
        return None;
    }
    Some(std::slice::from_raw_parts_mut(p, len))
}

/// Writes `values` to a C array; nothing for NULL.
///
/// # Safety
/// `p` is NULL or points to `values.len()` writable values of `T`.
pub unsafe fn write<T: Copy>(p: *mut T, values: &[T]) {
    if p.is_null() {
        return;
    }
    for (i, v) in values.iter().enumerate() {
        std::ptr::write_unaligned(p.add(i), *v);
    }
}

/// Writes one value through a C out-pointer; nothing for NULL.
///
/// # Safety
/// `p` is NULL or points to a writable `T`.
pub unsafe fn write_one<T: Copy>(p: *mut T, value: T) {
    write(p, &[value]);
}

/// A caller-owned memory region that outlives the call that handed it to us
/// (the OSMesa colour buffer). Holding the raw pointer here keeps raw
/// pointers inside `ffi/`.
#[derive(Debug)]
pub struct ExternalBuffer {
    ptr: std::ptr::NonNull<u8>,
    len: usize,
}

// The caller promises (OSMesaMakeCurrent's contract) that the buffer stays
// valid while bound; the context that holds it is used by one thread at a time.
unsafe impl Send for ExternalBuffer {}

impl ExternalBuffer {
    /// # Safety
    /// `ptr` points to `len` writable bytes that stay valid, and are not
    /// accessed by others during GL calls, until the buffer is unbound.
    pub unsafe fn new(ptr: *mut u8, len: usize) -> Option<Self> {
        if len > isize::MAX as usize {
            return None;
        }
        std::ptr::NonNull::new(ptr).map(|ptr| ExternalBuffer { ptr, len })
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn as_mut_slice(&mut self) -> &mut [u8] {
        // SAFETY: the constructor's contract.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.as_ptr(), self.len) }
    }

    pub fn as_slice(&self) -> &[u8] {
        // SAFETY: the constructor's contract.
        unsafe { std::slice::from_raw_parts(self.ptr.as_ptr(), self.len) }
    }

    /// The address, for `OSMesaGetColorBuffer`.
    pub fn as_ptr(&self) -> *mut u8 {
        self.ptr.as_ptr()
    }
}

/// The enabled client arrays as checked slices covering elements
/// `0..=max_index`; `None` when an enabled array has a NULL pointer or an
/// extent that overflows (the draw is then skipped).
///
/// # Safety
/// Each enabled array's pointer must be valid for the extent that the
/// array's size, type and stride give for `max_index` (the GL contract).
pub unsafe fn array_memory<'a>(
    arrays: &crate::state::arrays::ArrayState,
    buffers: &crate::state::buffers::BufferState,
    max_index: usize,
) -> Option<crate::vertex::arrays::ArrayMemory<'a>> {
    use crate::vertex::arrays::ArrayBytes;
    let mut slices = Vec::new();
    for kind in arrays.all_kinds() {
        let a = *arrays.array(kind);
        if !a.enabled {
            continue;
        }
        let len = a.extent(max_index)?;
        let bytes = if a.buffer != 0 {
            // A buffer object: the pointer is an offset; the whole extent must
            // lie in the buffer, and a mapped buffer is not drawn from.
            let b = buffers.objects.get(&a.buffer)?;
            if b.mapped.is_some() || a.pointer.checked_add(len)? > b.data.len() {
                return None;
            }
            ArrayBytes::Buffer(b.data.clone(), a.pointer)
        } else {
            ArrayBytes::Client(slice(a.pointer as *const u8, len)?)
        };
        slices.push((kind, a, bytes));
    }
    Some(crate::vertex::arrays::ArrayMemory { slices })
}

/// A view of part of a slice that outlives the borrow it came from, so that
/// worker threads can each hold one disjoint part of a buffer (the
/// framebuffer's row bands).
#[derive(Debug)]
pub struct ExternalSlice<T> {
    ptr: std::ptr::NonNull<T>,
    len: usize,
}

// Views are handed to one thread each, over disjoint ranges.
unsafe impl<T: Send> Send for ExternalSlice<T> {}

impl<T> ExternalSlice<T> {
    /// Disjoint views of `ranges` (start, end) of `data`; `None` if a range
    /// is out of bounds or ranges overlap.
    ///
    /// # Safety
    /// While any view is alive, `data` must not be accessed (or freed) other
    /// than through the views.
    pub unsafe fn split(data: &mut [T], ranges: &[(usize, usize)]) -> Option<Vec<ExternalSlice<T>>> {
        let mut sorted: Vec<(usize, usize)> = ranges.to_vec();
        sorted.sort();
        if sorted.iter().any(|&(a, b)| a > b || b > data.len()) || sorted.windows(2).any(|w| w[0].1 > w[1].0) {
            return None;
        }
        let base = data.as_mut_ptr();
        ranges
            .iter()
            .map(|&(a, b)| std::ptr::NonNull::new(base.add(a)).map(|ptr| ExternalSlice { ptr, len: b - a }))
            .collect()
    }

    pub fn as_slice(&self) -> &[T] {
        // SAFETY: `split`'s contract.
        unsafe { std::slice::from_raw_parts(self.ptr.as_ptr(), self.len) }
    }

    pub fn as_mut_slice(&mut self) -> &mut [T] {
        // SAFETY: `split`'s contract; views are disjoint.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.as_ptr(), self.len) }
    }
}

impl ExternalBuffer {
    /// Disjoint views of byte ranges of the buffer, for row bands.
    ///
    /// # Safety
    /// As [`ExternalSlice::split`]: `self` is not used while views live.
    pub unsafe fn split(&mut self, ranges: &[(usize, usize)]) -> Option<Vec<ExternalBuffer>> {
        let views = ExternalSlice::split(self.as_mut_slice(), ranges)?;
        Some(views.into_iter().map(|v| ExternalBuffer { ptr: v.ptr, len: v.len }).collect())
    }
}

/// Values of `k` elements each, read from a C array at element offsets
/// `starts` (the control points of `glMap1`/`glMap2`, whose strides may
/// leave gaps that are never read); `None` for NULL or an offset that
/// overflows.
///
/// # Safety
/// `p` is NULL or every `[start, start + k)` is readable.
pub unsafe fn strided<T: Copy>(p: *const T, starts: impl IntoIterator<Item = usize>, k: usize) -> Option<Vec<T>> {
    if p.is_null() {
        return None;
    }
    let mut out = Vec::new();
    for s in starts {
        let end = s.checked_add(k)?;
        if too_large::<T>(end) {
            return None;
        }
        for i in s..end {
            out.push(std::ptr::read_unaligned(p.add(i)));
        }
    }
    Some(out)
}

/// A caller-owned array that GL writes long after the call that named it
/// (the selection and feedback buffers of `glSelectBuffer` and
/// `glFeedbackBuffer`, written at each primitive and at `glRenderMode`).
/// Like [`ExternalBuffer`], it keeps its raw pointer inside `ffi/`; it
/// writes element by element (unaligned), never through a slice, and
/// never past its length.
#[derive(Clone, Debug)]
pub struct ExternalArray<T> {
    ptr: std::ptr::NonNull<T>,
    len: usize,
}

// The caller promises (the GL contract of the two commands) that the array
// stays valid until the render mode changes or another array is named; the
// context holding it is used by one thread at a time.
unsafe impl<T: Send> Send for ExternalArray<T> {}

impl<T: Copy> ExternalArray<T> {
    /// `None` for NULL or a length that cannot be an allocation.
    ///
    /// # Safety
    /// `ptr` points to `len` writable values of `T` that stay valid while
    /// the context may write them.
    pub unsafe fn new(ptr: *mut T, len: usize) -> Option<Self> {
        if too_large::<T>(len) {
            return None;
        }
        std::ptr::NonNull::new(ptr).map(|ptr| ExternalArray { ptr, len })
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Writes element `i`; nothing past the end.
    pub fn set(&mut self, i: usize, value: T) {
        if i < self.len {
            // SAFETY: the constructor's contract, and i < len.
            unsafe { std::ptr::write_unaligned(self.ptr.as_ptr().add(i), value) }
        }
    }

    /// The address, for `glGetPointerv`.
    pub fn as_ptr(&self) -> *mut T {
        self.ptr.as_ptr()
    }
}
