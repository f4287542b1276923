//! A counting global allocator for tests that check that a loop allocates nothing, or that
//! a reader's allocations stay within a bound (per thread, so parallel tests do not
//! interfere). Include it with `#[path = "support/counting_allocator.rs"] mod
//! counting_allocator;`.
//!
//! Besides the number of allocations it keeps, per thread, the bytes currently allocated
//! (`live`: allocations minus frees made on this thread) and the highest `live` since
//! [`reset_peak_bytes`]. A thread may also set a hard cap ([`set_byte_cap`]): an allocation
//! that would take its `live` above the cap fails (the process then aborts with Rust's
//! "memory allocation failed" message), so that a reader gone wrong stops at the cap instead
//! of taking the machine's memory.
#![allow(dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    // Signed: a block freed on another thread than the one that allocated it subtracts here.
    static LIVE_BYTES: Cell<isize> = const { Cell::new(0) };
    static PEAK_BYTES: Cell<isize> = const { Cell::new(0) };
    static BYTE_CAP: Cell<isize> = const { Cell::new(isize::MAX) };
}

/// Counts one allocation of `grow` more bytes; false when that would pass the thread's cap.
fn count_allocation(grow: isize) -> bool {
    // try_with: the thread-locals may already be gone while a thread is torn down.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
    let live = LIVE_BYTES.try_with(|c| c.get()).unwrap_or(0);
    let cap = BYTE_CAP.try_with(|c| c.get()).unwrap_or(isize::MAX);
    let after = live.saturating_add(grow);
    if grow > 0 && after > cap {
        return false;
    }
    let _ = LIVE_BYTES.try_with(|c| c.set(after));
    let _ = PEAK_BYTES.try_with(|c| c.set(c.get().max(after)));
    true
}

fn count_free(bytes: usize) {
    let _ = LIVE_BYTES.try_with(|c| c.set(c.get().saturating_sub(bytes as isize)));
}

// SAFETY: every method forwards to the system allocator with the caller's arguments (or
// returns null, which callers must handle, when the thread's cap is reached); the counters
// are const-initialized thread-local `Cell`s, which themselves never allocate.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !count_allocation(layout.size() as isize) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if !count_allocation(layout.size() as isize) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // A shrink counts its (negative) difference too.
        if !count_allocation(new_size as isize - layout.size() as isize) {
            return std::ptr::null_mut();
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count_free(layout.size());
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Allocations made so far on this thread.
pub fn allocations_on_this_thread() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// Bytes allocated on this thread and not yet freed (frees of other threads' blocks
/// included).
pub fn live_bytes_on_this_thread() -> isize {
    LIVE_BYTES.with(|c| c.get())
}

/// Starts a new peak measurement: the peak becomes the current live bytes.
pub fn reset_peak_bytes() {
    let live = live_bytes_on_this_thread();
    PEAK_BYTES.with(|c| c.set(live));
}

/// The highest live byte count on this thread since [`reset_peak_bytes`].
pub fn peak_bytes_on_this_thread() -> isize {
    PEAK_BYTES.with(|c| c.get())
}

/// Makes allocations on this thread fail once its live bytes would pass `cap` (`None`: no
/// cap).
pub fn set_byte_cap(cap: Option<usize>) {
    let cap = cap.map_or(isize::MAX, |c| isize::try_from(c).unwrap_or(isize::MAX));
    BYTE_CAP.with(|c| c.set(cap));
}
