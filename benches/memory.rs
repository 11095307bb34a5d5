//! Memory of one instance of every registry FMU: bytes
//! allocated by fmi2Instantiate + fmi2SetupExperiment +
//! fmi2EnterInitializationMode + fmi2ExitInitializationMode, counted with a
//! counting global allocator (in-process calls of the exported functions,
//! the same code as the FMU binary), the bytes still live afterwards, and the
//! allocations of one fmi2DoStep, of an FMU state and of its serialization.
//!
//! `cargo bench --bench memory`

#[path = "../tests/common/c_instance.rs"]
mod c_instance;

use c_instance::{initialized, no_callbacks, reals};
use model_description::Causality;
use spacerobot::ffi::*;
use spacerobot::fmi::types::{fmi2FMUstate, Fmi2Status};
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicIsize, AtomicUsize, Ordering::Relaxed};

struct Counting;
static ALLOCATED: AtomicUsize = AtomicUsize::new(0);
static ALLOCS: AtomicUsize = AtomicUsize::new(0);
static LIVE: AtomicIsize = AtomicIsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCATED.fetch_add(l.size(), Relaxed);
        ALLOCS.fetch_add(1, Relaxed);
        LIVE.fetch_add(l.size() as isize, Relaxed);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size() as isize, Relaxed);
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCATED.fetch_add(n, Relaxed);
        ALLOCS.fetch_add(1, Relaxed);
        LIVE.fetch_add(n as isize - l.size() as isize, Relaxed);
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static A: Counting = Counting;

#[derive(Clone, Copy)]
struct Mark(usize, usize, isize);
fn mark() -> Mark {
    Mark(
        ALLOCATED.load(Relaxed),
        ALLOCS.load(Relaxed),
        LIVE.load(Relaxed),
    )
}
fn since(m: Mark) -> (usize, usize, isize) {
    let n = mark();
    (n.0 - m.0, n.1 - m.1, n.2 - m.2)
}

fn main() {
    let cb = no_callbacks();
    let name = CString::new("memory").unwrap();
    println!(
        "{:<26} {:>14} {:>8} {:>12} {:>14} {:>16} {:>12}",
        "FMU", "init bytes", "allocs", "live bytes", "step allocs", "FMU state bytes", "serialized"
    );
    for entry in spacerobot::fmus::registry() {
        let desc = (entry.description)();
        // the Real inputs at their start values, set in Initialization Mode
        let (in_vrs, in_vals) = reals(desc, Causality::Input);
        let guid = CString::new(desc.guid.as_str()).unwrap();
        // warm up the statics (description, index) so they are not counted
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &cb, 0, 0);
            fmi2FreeInstance(c);
        }
        let m = mark();
        let c = unsafe { initialized(&name, &guid, &cb, &in_vrs, &in_vals) };
        let (init_bytes, init_allocs, live) = since(m);
        // a master sets the inputs at every communication point
        let step = |t: f64| unsafe {
            let s = fmi2SetReal(c, in_vrs.as_ptr(), in_vrs.len(), in_vals.as_ptr());
            assert_eq!(s, Fmi2Status::OK);
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), Fmi2Status::OK);
        };
        step(0.0);
        let m = mark();
        let steps = 100;
        for k in 1..=steps {
            step(k as f64 * 1e-3);
        }
        let step_allocs = since(m).1 as f64 / steps as f64;
        let m = mark();
        let mut st: fmi2FMUstate = null_mut();
        unsafe { assert_eq!(fmi2GetFMUstate(c, &mut st), Fmi2Status::OK) };
        let state_bytes = since(m).2;
        let mut size = 0usize;
        unsafe {
            assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), Fmi2Status::OK);
            assert_eq!(fmi2FreeFMUstate(c, &mut st), Fmi2Status::OK);
        }
        let m = mark();
        unsafe { fmi2FreeInstance(c) };
        let freed = -since(m).2;
        println!(
            "{:<26} {:>14} {:>8} {:>12} {:>14.1} {:>16} {:>12}",
            desc.model_name, init_bytes, init_allocs, live, step_allocs, state_bytes, size
        );
        assert!(
            freed >= live - 64,
            "{}: fmi2FreeInstance freed {freed} of {live} live bytes",
            desc.model_name
        );
    }
}
