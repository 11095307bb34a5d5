//! A closed-loop exchange allocates nothing on the heap: through the C ABI,
//! for every registry FMU, 100 communication steps of setting every Real
//! input, reading every Real output and `fmi2DoStep` count no allocation
//! (a counting global allocator, this test binary only). The set and get
//! paths run once per value per step in every master, so an allocation
//! there costs more than the dynamics of small steps.

#[path = "common/c_instance.rs"]
mod c_instance;

use c_instance::{initialized, no_callbacks, reals};
use model_description::Causality;
use spacerobot::ffi::*;
use spacerobot::fmi::types::Fmi2Status;
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Relaxed);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Relaxed);
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static A: Counting = Counting;

#[test]
fn set_get_and_step_allocate_nothing() {
    let cb = no_callbacks();
    let name = CString::new("alloc").unwrap();
    for entry in spacerobot::fmus::registry() {
        let desc = (entry.description)();
        let (in_vrs, in_vals) = reals(desc, Causality::Input);
        let (out_vrs, _) = reals(desc, Causality::Output);
        assert!(!in_vrs.is_empty() && !out_vrs.is_empty());
        let mut outs = vec![0.0; out_vrs.len()];
        let guid = CString::new(desc.guid.as_str()).unwrap();
        let c = unsafe { initialized(&name, &guid, &cb, &in_vrs, &in_vals) };
        let exchange = |t: f64, outs: &mut [f64]| unsafe {
            let s = fmi2SetReal(c, in_vrs.as_ptr(), in_vrs.len(), in_vals.as_ptr());
            assert_eq!(s, Fmi2Status::OK);
            let s = fmi2GetReal(c, out_vrs.as_ptr(), out_vrs.len(), outs.as_mut_ptr());
            assert_eq!(s, Fmi2Status::OK);
            // one value at a time too, as some masters read
            for (vr, o) in out_vrs.iter().zip(outs.iter_mut()) {
                assert_eq!(fmi2GetReal(c, vr, 1, o), Fmi2Status::OK);
            }
            for (vr, v) in in_vrs.iter().zip(&in_vals) {
                assert_eq!(fmi2SetReal(c, vr, 1, v), Fmi2Status::OK);
            }
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), Fmi2Status::OK);
        };
        exchange(0.0, &mut outs);
        let before = ALLOCS.load(Relaxed);
        for k in 1..=100 {
            exchange(k as f64 * 1e-3, &mut outs);
        }
        let allocs = ALLOCS.load(Relaxed) - before;
        unsafe { fmi2FreeInstance(c) };
        assert!(outs.iter().all(|v| v.is_finite()));
        assert_eq!(
            allocs, 0,
            "{}: {allocs} heap allocations in 100 steps of set, get and do_step",
            desc.model_name
        );
    }
}
