//! Cost of the FMI layer: one 1 ms `fmi2DoStep` (RK4, h_max = 1e-3) of the
//! built ContinuumSpaceRobot .so, called through its C ABI (dlopen with
//! libloading, real callbacks: a variadic C logger, calloc, free), against
//! the same step of the model code in process, measured side by side in
//! this run; `fmi2GetReal` of every output; the real-time factor of a 15 s
//! open-loop run (holding torque) through the C ABI; the same step, reads
//! and writes through the FMI 3.0 C ABI of the same binary (array
//! variables), interleaved with FMI 2.0's. Medians of interleaved
//! repetitions. Prints figures, asserts nothing about timing.
//!
//! Run: `cargo bench --bench fmi_step` (builds target/fmu/ContinuumSpaceRobot.fmu
//! with fmu-build if it is missing).

use std::ffi::{c_char, c_int, c_uint, c_void, CString};
use std::io::Read;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use model_description::Causality;
use nalgebra::Vector6;
use spacerobot::fmi::ModelLog;
use spacerobot::fmus::plant;
use spacerobot::model::integrate::Settings;
use spacerobot::model::simulation::{Disturbance, Simulation, Start};
use spacerobot::model::Params;

#[path = "../tests/abi3/mod.rs"]
mod abi3;

const ID: &str = "ContinuumSpaceRobot";
const H: f64 = 1e-3;

// ------------------------------------------------------------ C ABI types

type Component = *mut c_void;
type Status = c_int;
type Logger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_uint, // fmi2Status, an enum (bindgen's u32 in fmi-sys)
    *const c_char,
    *const c_char,
    ...
);

#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    component_environment: *mut c_void,
}

extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks,
    c_int,
    c_int,
) -> Component;
type SetupExperiment = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
type OneArg = unsafe extern "C" fn(Component) -> Status;
type GetSetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status;
type SetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *const f64) -> Status;
type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
type FreeInstance = unsafe extern "C" fn(Component);

/// The C functions of one loaded FMU binary (or of this process).
struct Api {
    _lib: Option<libloading::Library>,
    instantiate: Instantiate,
    setup: SetupExperiment,
    enter: OneArg,
    exit: OneArg,
    terminate: OneArg,
    get_real: GetSetReal,
    set_real: SetReal,
    do_step: DoStep,
    free_instance: FreeInstance,
}

impl Api {
    unsafe fn load(path: &std::path::Path) -> Api {
        let lib = libloading::Library::new(path).expect("dlopen the FMU binary");
        macro_rules! sym {
            ($name:literal) => {
                *lib.get(concat!($name, "\0").as_bytes())
                    .unwrap_or_else(|e| panic!("{}: {e}", $name))
            };
        }
        Api {
            instantiate: sym!("fmi2Instantiate"),
            setup: sym!("fmi2SetupExperiment"),
            enter: sym!("fmi2EnterInitializationMode"),
            exit: sym!("fmi2ExitInitializationMode"),
            terminate: sym!("fmi2Terminate"),
            get_real: sym!("fmi2GetReal"),
            set_real: sym!("fmi2SetReal"),
            do_step: sym!("fmi2DoStep"),
            free_instance: sym!("fmi2FreeInstance"),
            _lib: Some(lib),
        }
    }

    /// The same functions statically linked into this benchmark (the
    /// `spacerobot` rlib): the FMI layer without dlopen, compiled together
    /// with the in-process baseline.
    fn in_process() -> Api {
        use spacerobot::ffi as abi;
        macro_rules! f {
            ($f:path, $t:ty) => {
                // SAFETY: the same C signature as the alias (the abi's own
                // pointer and enum types are these C types)
                unsafe { std::mem::transmute::<*const (), $t>($f as *const ()) }
            };
        }
        Api {
            instantiate: f!(abi::fmi2Instantiate, Instantiate),
            setup: f!(abi::fmi2SetupExperiment, SetupExperiment),
            enter: f!(abi::fmi2EnterInitializationMode, OneArg),
            exit: f!(abi::fmi2ExitInitializationMode, OneArg),
            terminate: f!(abi::fmi2Terminate, OneArg),
            get_real: f!(abi::fmi2GetReal, GetSetReal),
            set_real: f!(abi::fmi2SetReal, SetReal),
            do_step: f!(abi::fmi2DoStep, DoStep),
            free_instance: f!(abi::fmi2FreeInstance, FreeInstance),
            _lib: None,
        }
    }
}

fn check(what: &str, s: Status) {
    assert_eq!(s, 0, "{what} returned status {s}");
}

/// An initialized instance of the plant through the C ABI.
struct CInstance<'a> {
    api: &'a Api,
    c: Component,
    _cb: Box<Callbacks>,
}

impl<'a> CInstance<'a> {
    fn new(api: &'a Api, guid: &str, resources: &str, name: &str) -> Self {
        let cb = Box::new(Callbacks {
            logger: Some(fmi::fmi2::binding::logger::callback_logger_handler as Logger),
            allocate_memory: Some(calloc),
            free_memory: Some(free),
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        });
        let (n, g, r) = (
            CString::new(name).unwrap(),
            CString::new(guid).unwrap(),
            CString::new(resources).unwrap(),
        );
        unsafe {
            let c = (api.instantiate)(n.as_ptr(), 1, g.as_ptr(), r.as_ptr(), &*cb, 0, 0);
            assert!(!c.is_null(), "fmi2Instantiate returned NULL");
            check("fmi2SetupExperiment", (api.setup)(c, 0, 0.0, 0.0, 0, 0.0));
            check("fmi2EnterInitializationMode", (api.enter)(c));
            check("fmi2ExitInitializationMode", (api.exit)(c));
            CInstance { api, c, _cb: cb }
        }
    }

    fn set(&mut self, vrs: &[u32], v: &[f64]) {
        check("fmi2SetReal", unsafe {
            (self.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr())
        });
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64]) {
        check("fmi2GetReal", unsafe {
            (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        });
    }

    fn step(&mut self, t: f64) {
        check("fmi2DoStep", unsafe { (self.api.do_step)(self.c, t, H, 1) });
    }
}

impl Drop for CInstance<'_> {
    fn drop(&mut self) {
        unsafe {
            (self.api.terminate)(self.c);
            (self.api.free_instance)(self.c);
        }
    }
}

// ------------------------------------------------------------ the .fmu

fn fmu_path() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => root.join(d),
        _ => root.join("target"),
    };
    let fmu = target.join("fmu").join(format!("{ID}.fmu"));
    if !fmu.is_file() {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let st = Command::new(cargo)
            .current_dir(&root)
            .args(["run", "--release", "-q", "-p", "fmu-build", "--", "build"])
            .status()
            .expect("run cargo");
        assert!(st.success() && fmu.is_file(), "fmu-build build failed");
    }
    fmu
}

/// Unzips the .fmu; returns (folder, GUID from its modelDescription.xml).
fn unpack(fmu: &std::path::Path) -> (tempfile::TempDir, String) {
    let dir = tempfile::Builder::new()
        .prefix("fmi_step")
        .tempdir()
        .unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.extract(dir.path()).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    let at = xml.find("guid=\"").expect("guid attribute") + 6;
    let guid = xml[at..at + xml[at..].find('"').unwrap()].to_string();
    (dir, guid)
}

// ------------------------------------------------------------ helpers

struct NoLog;
impl ModelLog for NoLog {
    fn warning(&mut self, _m: &str) {}
    fn event(&mut self, _m: &str) {}
    fn integrator(&mut self, _m: std::fmt::Arguments<'_>) {}
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Seconds per iteration of `f` over `n` iterations.
fn per_call(n: usize, mut f: impl FnMut(usize)) -> f64 {
    let t = Instant::now();
    for i in 0..n {
        f(i);
    }
    t.elapsed().as_secs_f64() / n as f64
}

fn main() {
    let fmu = fmu_path();
    let (dir, guid) = unpack(&fmu);
    let so = dir.path().join("binaries/linux64").join(format!("{ID}.so"));
    let resources = format!("file://{}", dir.path().join("resources").display());
    let api = unsafe { Api::load(&so) };
    let d = plant::description();
    assert_eq!(
        d.guid, guid,
        "the .fmu is stale (its GUID differs from this build's): rebuild it"
    );
    let vr = |name: &str| d.variable_by_name(name).unwrap().value_reference;
    let tau: Vec<u32> = (1..=6).map(|i| vr(&format!("tau[{i}]"))).collect();
    let outputs: Vec<u32> = d
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.is_real())
        .map(|v| v.value_reference)
        .collect();
    let k = 1.05e11 * 3.98e-8 / 0.45;
    let hold: [f64; 6] = std::array::from_fn(|j| if j % 2 == 1 { k * 0.8 } else { 0.0 });

    // (a) the model's stepping entry point alone (input mapping, integration,
    // divergence check), (b) the plant's FmuModel::do_step (that and all
    // outputs), (c) fmi2DoStep via the C ABI
    let settings = Settings::default(); // RK4, h_max = 1e-3
    let mut sim = Simulation::new(
        Params::default(),
        1e-3,
        settings,
        &Start::at_rest(Vector6::repeat(0.8)),
    )
    .unwrap();
    let tau_q = Vector6::from_column_slice(&hold);

    let mut m = plant::instantiate();
    m.setup_experiment(None, 0.0, None);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    for (v, x) in tau.iter().zip(hold) {
        m.set_real(*v, x).unwrap();
    }

    let mut c = CInstance::new(&api, &guid, &resources, "bench");
    c.set(&tau, &hold);

    let local = Api::in_process();
    let mut cl = CInstance::new(&local, &guid, &resources, "bench-local");
    cl.set(&tau, &hold);

    // four timings per repetition, in a rotating order so that no variant
    // always runs first or after the same neighbour
    let (reps, n) = (16, 300);
    let mut times: [Vec<f64>; 4] = Default::default();
    let mut step = 0usize;
    for r in 0..reps {
        let t0 = step as f64 * H;
        for k in 0..4 {
            let which = (k + r) % 4;
            let dt = match which {
                0 => per_call(n, |i| {
                    sim.step(
                        t0 + i as f64 * H,
                        H,
                        &tau_q,
                        &Vector6::zeros(),
                        &Disturbance::NONE,
                    )
                    .unwrap();
                }),
                1 => per_call(n, |i| m.do_step(t0 + i as f64 * H, H, &mut NoLog).unwrap()),
                2 => per_call(n, |i| cl.step(t0 + i as f64 * H)),
                _ => per_call(n, |i| c.step(t0 + i as f64 * H)),
            };
            times[which].push(dt);
        }
        step += n;
    }
    drop(cl);
    let paired = |x: usize, y: usize| -> f64 {
        median(times[x].iter().zip(&times[y]).map(|(a, b)| a - b).collect())
    };
    let [a, b, cl_t, cc] = times.clone().map(median);
    let over_local = paired(2, 1);
    let over_so = paired(3, 1);
    let so_vs_local = paired(3, 2);
    // the fastest block of each: least disturbed by other load on the machine
    let [amin, bmin, clmin, dmin] = times
        .clone()
        .map(|v| v.into_iter().fold(f64::INFINITY, f64::min));

    // fmi2GetReal of every output, and of one (the bare call overhead)
    let mut buf = vec![0.0; outputs.len()];
    let mut g_all = vec![];
    let mut g_one = vec![];
    let mut s_tau = vec![];
    // the same through FMI 3.0: every output in one call (17 array and scalar
    // variables), the torque as one array; steps of both, interleaved
    let fmu3 = abi3::fmus()
        .iter()
        .find(|f| f.id == ID)
        .expect("FMI 3.0 plant");
    let mut i3 = fmu3.running("bench3");
    // logging off, as for the FMI 2.0 instance (the test helper turns it on)
    assert_eq!(
        unsafe { (fmu3.fns().fmi3SetDebugLogging)(i3.c, false, 0, std::ptr::null()) },
        abi3::OK
    );
    let (out3, n3) = fmu3.float_outputs();
    assert_eq!(n3, outputs.len());
    let tau3 = [fmu3.var("tau").value_reference];
    let f3 = fmu3.fns();
    let set3 =
        |i3: &abi3::Inst| unsafe { (f3.fmi3SetFloat64)(i3.c, tau3.as_ptr(), 1, hold.as_ptr(), 6) };
    assert_eq!(set3(&i3), abi3::OK);
    let (mut g3_all, mut s3_tau, mut st2, mut st3) = (vec![], vec![], vec![], vec![]);
    let mut buf3 = vec![0.0; n3];
    for r in 0..reps {
        let get3 = |i3: &abi3::Inst, b: &mut [f64]| unsafe {
            (f3.fmi3GetFloat64)(i3.c, out3.as_ptr(), out3.len(), b.as_mut_ptr(), b.len())
        };
        if r % 2 == 0 {
            g_all.push(per_call(20_000, |_| c.get(&outputs, &mut buf)));
            g3_all.push(per_call(20_000, |_| {
                assert_eq!(get3(&i3, &mut buf3), abi3::OK)
            }));
        } else {
            g3_all.push(per_call(20_000, |_| {
                assert_eq!(get3(&i3, &mut buf3), abi3::OK)
            }));
            g_all.push(per_call(20_000, |_| c.get(&outputs, &mut buf)));
        }
        g_one.push(per_call(20_000, |_| c.get(&outputs[..1], &mut buf[..1])));
        s_tau.push(per_call(20_000, |_| c.set(&tau, &hold)));
        s3_tau.push(per_call(20_000, |_| assert_eq!(set3(&i3), abi3::OK)));
        let t2 = step as f64 * H;
        st2.push(per_call(n, |i| c.step(t2 + i as f64 * H)));
        step += n;
        st3.push(per_call(n, |_| assert_eq!(i3.step(H), abi3::OK)));
    }
    std::hint::black_box((&buf, &buf3));
    drop(c);
    drop(i3);

    // 15 s open loop through the C ABI: set tau, step, read every output
    let mut rtf = vec![];
    for r in 0..3 {
        let mut c = CInstance::new(&api, &guid, &resources, &format!("rt{r}"));
        let t = Instant::now();
        for i in 0..15_000 {
            c.set(&tau, &hold);
            c.step(i as f64 * H);
            c.get(&outputs, &mut buf);
        }
        rtf.push(15.0 / t.elapsed().as_secs_f64());
    }

    println!(
        "ContinuumSpaceRobot, 1 ms communication step, RK4 with h_max = 1e-3 (one internal step)"
    );
    println!("medians of {reps} interleaved repetitions x {n} steps:");
    println!(
        "  (a) model::simulation::Simulation::step   {:8.2} us",
        a * 1e6
    );
    println!(
        "  (b) plant FmuModel::do_step (in process)  {:8.2} us  (outputs: +{:.2} us over (a))",
        b * 1e6,
        (b - a) * 1e6
    );
    println!(
        "  (c) fmi2DoStep, C ABI linked in process   {:8.2} us",
        cl_t * 1e6
    );
    println!(
        "  (d) fmi2DoStep, C ABI of the dlopen'ed .so {:7.2} us",
        cc * 1e6
    );
    println!(
        "  ratio (d)/(b) = {:.4}, (c)/(b) = {:.4}, (d)/(a) = {:.4}",
        cc / b,
        cl_t / b,
        cc / a
    );
    println!("  FMI layer overhead per fmi2DoStep (median of paired differences; target < 1 us):");
    println!(
        "    layer alone, (c)-(b):                 {:+.3} us",
        over_local * 1e6
    );
    println!(
        "    through the .so, (d)-(b):             {:+.3} us",
        over_so * 1e6
    );
    println!(
        "    same layer, .so vs linked in, (d)-(c): {:+.3} us",
        so_vs_local * 1e6
    );
    println!(
        "  fastest blocks: (a) {:.2}, (b) {:.2}, (c) {:.2}, (d) {:.2} us; (c)-(b) {:+.3} us, (d)-(b) {:+.3} us",
        amin * 1e6,
        bmin * 1e6,
        clmin * 1e6,
        dmin * 1e6,
        (clmin - bmin) * 1e6,
        (dmin - bmin) * 1e6
    );
    println!(
        "fmi2GetReal of all {} outputs: {:.3} us per call ({:.1} ns per value)",
        outputs.len(),
        median(g_all.clone()) * 1e6,
        median(g_all.clone()) * 1e9 / outputs.len() as f64
    );
    println!(
        "fmi2GetReal of 1 value:          {:.3} us per call (bare C-ABI call cost)",
        median(g_one) * 1e6
    );
    println!(
        "fmi2SetReal of the 6 torques:    {:.3} us per call",
        median(s_tau.clone()) * 1e6
    );
    println!(
        "FMI 3.0 beside FMI 2.0 (same .so, medians of {reps} interleaved blocks): all outputs {:.3} us (fmi3GetFloat64, {} variables) vs {:.3} us (fmi2GetReal, {} scalars), ratio {:.3}; torques {:.3} vs {:.3} us; 1 ms step {:.2} vs {:.2} us, ratio {:.3}",
        median(g3_all.clone()) * 1e6,
        out3.len(),
        median(g_all.clone()) * 1e6,
        outputs.len(),
        median(g3_all) / median(g_all),
        median(s3_tau) * 1e6,
        median(s_tau) * 1e6,
        median(st3.clone()) * 1e6,
        median(st2.clone()) * 1e6,
        median(st3) / median(st2)
    );
    println!("15 s open loop (holding torque; SetReal tau + DoStep + GetReal all outputs per 1 ms): real-time factor {:.1} (median of 3; runs {:?})",
        median(rtf.clone()), rtf.iter().map(|r| format!("{r:.1}")).collect::<Vec<_>>());
}
