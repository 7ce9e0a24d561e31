//! The cases of issue 15 the export layer answers for: foreign and freed handles, work per
//! DoStep, the communication-point check far from t = 0, non-finite outputs, the FMI 2.0
//! state table of the getters and status functions, outstanding FMU states at free, and the
//! integrity of serialized states.

mod common;
use common::*;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fmi2_export::ffi;
use serde::{Deserialize, Serialize};

/// Bytes this thread holds from the allocator, to see what a call leaves allocated.
struct CountingAllocator;

thread_local! {
    static LIVE_BYTES: Cell<isize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE_BYTES.with(|b| b.set(b.get() + layout.size() as isize));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE_BYTES.with(|b| b.set(b.get() - layout.size() as isize));
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

fn live_bytes() -> isize {
    LIVE_BYTES.with(Cell::get)
}

/// A second model, as another FMU in the same process would be.
#[derive(Fmi2Model, Clone, Serialize, Deserialize)]
#[fmi2(model_identifier = "other")]
pub struct Other {
    /// A value
    #[var(causality = "output")]
    pub value: f64,
    /// Its buffer: reading a Decay as an Other would take garbage for this vector's fields
    buffer: Vec<f64>,
}

impl Model for Other {
    fn initialize(&mut self, _ctx: &Context) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _ctx: &Context, _time: f64, _step: f64) -> Result<(), ModelError> {
        self.buffer.push(self.value);
        Ok(())
    }
}

fn last_log() -> String {
    take_log().pop().unwrap_or_default()
}

#[test]
fn another_models_instance_and_a_freed_one_are_refused_untouched() {
    let _g = SERIAL.lock().unwrap();
    let c = initialized("mine");
    unsafe {
        let before = get(c, "y");
        let mut v = [0.0];
        assert_eq!(ffi::fmi2DoStep::<Other>(c, 0.0, 0.1, 1), fmi2Error);
        assert_eq!(ffi::fmi2GetReal::<Other>(c, &0, 1, v.as_mut_ptr()), fmi2Error);
        assert_eq!(ffi::fmi2Reset::<Other>(c), fmi2Error);
        ffi::fmi2FreeInstance::<Other>(c);
        // still ours, unchanged and usable
        assert_eq!(get(c, "y"), before);
        assert_eq!(fmi::fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
        fmi::fmi2FreeInstance(c);
        assert_eq!(fmi::fmi2DoStep(c, 0.1, 0.1, 1), fmi2Error);
        assert_eq!(fmi::fmi2GetReal(c, &vr("y"), 1, v.as_mut_ptr()), fmi2Error);
        fmi::fmi2FreeInstance(c); // a second free does nothing
    }
}

#[test]
fn foreign_forged_and_freed_fmu_states_are_refused() {
    let _g = SERIAL.lock().unwrap();
    let (a, b) = (initialized("a"), initialized("b"));
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(a, &mut state), fmi2OK);
        assert_eq!(fmi::fmi2SetFMUstate(b, state), fmi2Error);
        assert!(last_log().contains("not a state of this instance"));
        let mut forged = vec![0xa5u8; 4096];
        let forged = forged.as_mut_ptr() as fmi2FMUstate;
        let mut size = 0usize;
        assert_eq!(fmi::fmi2SetFMUstate(a, forged), fmi2Error);
        assert_eq!(fmi::fmi2SerializedFMUstateSize(a, forged, &mut size), fmi2Error);
        let mut passed_back = forged;
        assert_eq!(fmi::fmi2GetFMUstate(a, &mut passed_back), fmi2Error);
        assert_eq!(fmi::fmi2FreeFMUstate(a, &mut passed_back), fmi2Error);
        let freed = state;
        assert_eq!(fmi::fmi2FreeFMUstate(a, &mut state), fmi2OK);
        assert_eq!(fmi::fmi2SetFMUstate(a, freed), fmi2Error);
        assert_eq!(fmi::fmi2DoStep(a, 0.0, 0.1, 1), fmi2OK);
        fmi::fmi2FreeInstance(a);
        fmi::fmi2FreeInstance(b);
    }
}

#[test]
fn free_instance_frees_the_states_still_outstanding() {
    let _g = SERIAL.lock().unwrap();
    take_log();
    let before = live_bytes();
    let c = initialized("leaky importer");
    unsafe {
        for _ in 0..3 {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi::fmi2GetFMUstate(c, &mut state), fmi2OK);
        }
        fmi::fmi2FreeInstance(c);
    }
    assert_eq!(live_bytes(), before);
}

#[test]
fn a_step_over_the_work_bound_is_refused_and_changes_nothing() {
    let _g = SERIAL.lock().unwrap();
    let c = initialized("big steps");
    unsafe {
        let limit_s = DECAY_INTERNAL_STEP_S * DECAY_MAX_INTERNAL_STEPS;
        for step in [limit_s * 1.01, 1e6, 1e300] {
            assert_eq!(fmi::fmi2DoStep(c, 0.0, step, 1), fmi2Error);
            let message = last_log();
            assert!(message.contains("more than the 1e3 one DoStep may take"), "{message}");
            assert!(message.contains(&format!("communicationStepSize = {step:e} s needs")), "{message}");
        }
        assert_eq!(get(c, "y"), 1.0);
        assert_eq!(fmi::fmi2DoStep(c, 0.0, limit_s, 1), fmi2OK);
        assert!((get(c, "y") - (-0.5 * limit_s).exp()).abs() < 1e-12);
        // the accepted step is remembered, a longer one is checked again
        assert_eq!(fmi::fmi2DoStep(c, limit_s, limit_s, 1), fmi2OK);
        assert_eq!(fmi::fmi2DoStep(c, 2.0 * limit_s, limit_s * 1.01, 1), fmi2Error);
        fmi::fmi2FreeInstance(c);
    }
}

#[test]
fn communication_point_tolerance_does_not_grow_with_the_clock() {
    let _g = SERIAL.lock().unwrap();
    let c = instantiate("far from zero");
    let start = 1.7e9;
    let h = 0.01;
    unsafe {
        assert_eq!(fmi::fmi2SetupExperiment(c, 0, 0.0, start, 0, 0.0), fmi2OK);
        assert_eq!(fmi::fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi::fmi2ExitInitializationMode(c), fmi2OK);
        // a master that computes t = start + n h instead of summing steps is accepted
        for n in 0..100 {
            assert_eq!(fmi::fmi2DoStep(c, start + n as f64 * h, h, 1), fmi2OK, "n = {n}");
        }
        let now = start + 100.0 * h;
        for past in [1.5, h, h / 2.0] {
            assert_eq!(fmi::fmi2DoStep(c, now - past, h, 1), fmi2Error, "{past} s in the past");
        }
        let mut t = 0.0;
        assert_eq!(fmi::fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert!((t - now).abs() < 1e-6, "{t}");
        fmi::fmi2FreeInstance(c);
    }
}

#[test]
fn a_non_finite_output_is_an_error_naming_it() {
    let _g = SERIAL.lock().unwrap();
    unsafe {
        // at initialization: y = gain x0 overflows
        let c = instantiate("init");
        assert_eq!(set(c, "x0", 1e200), fmi2OK);
        assert_eq!(set(c, "gain", 1e200), fmi2OK);
        assert_eq!(fmi::fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi::fmi2ExitInitializationMode(c), fmi2Error);
        let message = last_log();
        assert!(message.contains("output 'y' is inf"), "{message}");
        assert_eq!(set(c, "gain", 1.0), fmi2OK);
        assert_eq!(fmi::fmi2ExitInitializationMode(c), fmi2OK);
        fmi::fmi2FreeInstance(c);

        // in a step: the tunable gain makes y overflow
        let c = initialized("step");
        assert_eq!(set(c, "gain", 1e308), fmi2OK);
        assert_eq!(set(c, "u", 10.0), fmi2OK);
        assert_eq!(fmi::fmi2DoStep(c, 0.0, 0.1, 1), fmi2Error);
        let message = last_log();
        assert!(message.contains("output 'y' is inf"), "{message}");
        fmi::fmi2FreeInstance(c);

        // through direct feedthrough: z = 2 u
        let c = initialized("feedthrough");
        assert_eq!(set(c, "u", 1e308), fmi2OK);
        let mut z = [0.0];
        assert_eq!(fmi::fmi2GetReal(c, &vr("z"), 1, z.as_mut_ptr()), fmi2Error);
        let message = last_log();
        assert!(message.contains("output 'z' is inf"), "{message}");
        assert_eq!(set(c, "u", 1.0), fmi2OK);
        assert_eq!(get(c, "z"), 2.0);
        fmi::fmi2FreeInstance(c);
    }
}

#[test]
fn getters_and_status_functions_follow_the_state_table() {
    let _g = SERIAL.lock().unwrap();
    let c = instantiate("table");
    unsafe {
        let (mut b, mut t, mut s, mut i) = ([0; 1], 0.0, fmi2OK, 0);
        let mut text: fmi2String = std::ptr::null();
        let status_calls = |c| {
            let (mut t, mut s, mut b) = (0.0, fmi2OK, 0);
            [
                fmi::fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t),
                fmi::fmi2GetStatus(c, fmi2DoStepStatus, &mut s),
                fmi::fmi2GetBooleanStatus(c, fmi2Terminated, &mut b),
            ]
        };
        // Instantiated: no getter, even of nothing
        assert_eq!(fmi::fmi2GetBoolean(c, std::ptr::null(), 0, b.as_mut_ptr()), fmi2Error);
        assert_eq!(fmi::fmi2GetReal(c, std::ptr::null(), 0, &mut t), fmi2Error);
        assert_eq!(status_calls(c), [fmi2Error; 3]);
        assert_eq!(fmi::fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i), fmi2Error);
        assert_eq!(fmi::fmi2GetStringStatus(c, fmi2DoStepStatus, &mut text), fmi2Error);
        assert_eq!(fmi::fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi::fmi2GetBoolean(c, std::ptr::null(), 0, b.as_mut_ptr()), fmi2OK);
        assert_eq!(status_calls(c), [fmi2Error; 3]);
        assert_eq!(fmi::fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(status_calls(c), [fmi2OK; 3]);
        assert_eq!(fmi::fmi2GetStatus(c, fmi2DoStepStatus, std::ptr::null_mut()), fmi2Error);
        assert_eq!(fmi::fmi2GetStatus(c, fmi2PendingStatus, &mut s), fmi2Discard);
        // Error: getters for debugging, no status, no terminate
        assert_eq!(set(c, "u", 1e301), fmi2OK); // the test model panics on it
        assert_eq!(fmi::fmi2DoStep(c, 0.0, 0.1, 1), fmi2Error);
        assert_eq!(fmi::fmi2GetReal(c, &vr("y"), 1, &mut t), fmi2OK);
        assert_eq!(status_calls(c), [fmi2Error; 3]);
        assert_eq!(fmi::fmi2Terminate(c), fmi2Error);
        assert_eq!(fmi::fmi2Reset(c), fmi2OK);
        assert_eq!(status_calls(c), [fmi2Error; 3]);
        fmi::fmi2FreeInstance(c);
    }
}

/// A serialized state of a fresh instance after one step.
fn serialized(c: fmi2Component) -> Vec<c_char> {
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(c, &mut state), fmi2OK);
        let mut size = 0usize;
        assert_eq!(fmi::fmi2SerializedFMUstateSize(c, state, &mut size), fmi2OK);
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(fmi::fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size), fmi2OK);
        assert_eq!(fmi::fmi2FreeFMUstate(c, &mut state), fmi2OK);
        bytes
    }
}

#[test]
fn serialized_states_with_a_wrong_version_length_or_checksum_are_refused() {
    let _g = SERIAL.lock().unwrap();
    let c = initialized("serial");
    unsafe {
        assert_eq!(fmi::fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
        let good = serialized(c);
        let deserialize = |bytes: &[c_char]| {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            let status = fmi::fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut state);
            if status == fmi2OK {
                assert_eq!(fmi::fmi2FreeFMUstate(c, &mut state), fmi2OK);
            }
            (status, last_log())
        };
        assert_eq!(deserialize(&good).0, fmi2OK);
        // into a state of the instance: reused in place; into anything else: refused
        let mut reused: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(c, &mut reused), fmi2OK);
        let before = reused;
        assert_eq!(fmi::fmi2DeSerializeFMUstate(c, good.as_ptr(), good.len(), &mut reused), fmi2OK);
        assert_eq!(reused, before);
        assert_eq!(fmi::fmi2FreeFMUstate(c, &mut reused), fmi2OK);
        let mut forged = [0u64; 8];
        let mut forged_state = forged.as_mut_ptr() as fmi2FMUstate;
        assert_eq!(fmi::fmi2DeSerializeFMUstate(c, good.as_ptr(), good.len(), &mut forged_state), fmi2Error);
        assert_eq!(forged, [0; 8]);
        let mut cases: Vec<(Vec<c_char>, &str)> = Vec::new();
        for bit in [0, 7] {
            for at in [good.len() - 1, good.len() / 2, 16] {
                let mut flipped = good.clone();
                flipped[at] ^= 1 << bit;
                cases.push((flipped, "checksum"));
            }
        }
        let mut trailing = good.clone();
        trailing.push(0);
        cases.push((trailing, "the header says"));
        cases.push((good[..good.len() - 1].to_vec(), "the header says"));
        cases.push((good[..10].to_vec(), "header"));
        let mut version = good.clone();
        version[0] = 2;
        cases.push((version, "format version 2"));
        for (bytes, why) in cases {
            let (status, message) = deserialize(&bytes);
            assert_eq!(status, fmi2Error, "{why}");
            assert!(message.contains(why), "{message}");
        }
        fmi::fmi2FreeInstance(c);
    }
}
