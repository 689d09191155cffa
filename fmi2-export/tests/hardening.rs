//! Regression tests of issue 9 on the glue: the status split (Warning, Discard, Fatal with the
//! error's source), the maximum communication step, FMU states owned and freed by their instance,
//! crafted states refused, readable numbers in messages, and a fuzz of the FMU-state bytes.

use std::ffi::{CString, c_char};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicI64, Ordering};

use fmi2_export::model_description::{Causality, Variability};
use fmi2_export::sys::*;
use fmi2_export::{
    CoSimModel, Context, Interface, InterfaceBuilder, ModelError, RealAttributes, RealVar, Values,
    glue,
};
use fmi2_testkit::Recorder;
use proptest::prelude::*;

struct Vars {
    u: RealVar,
    x: RealVar,
}

static INTERFACE: OnceLock<(Interface, Vars)> = OnceLock::new();

fn build() -> (Interface, Vars) {
    let mut b = InterfaceBuilder::new(
        "hardened",
        "hardened",
        "x' = u; u > 5 warns, u > 8 discards",
    );
    let vars = Vars {
        u: b.real(
            "u",
            "input",
            Causality::Input,
            Variability::Continuous,
            Some(0.0),
            RealAttributes::default().range(-10.0, 10.0),
        ),
        x: b.real(
            "x",
            "state",
            Causality::Output,
            Variability::Continuous,
            None,
            RealAttributes::default(),
        ),
    };
    (b.build(), vars)
}

fn vars() -> &'static Vars {
    &INTERFACE.get_or_init(build).1
}

/// Models alive in this process (in instances and in saved FMU states).
static LIVE_MODELS: AtomicI64 = AtomicI64::new(0);

/// Serialized through `Plain`, so that a deserialized model is counted too.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(from = "Plain", into = "Plain")]
struct Tracked {
    x: f64,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct Plain {
    x: f64,
}

impl From<Plain> for Tracked {
    fn from(plain: Plain) -> Tracked {
        Tracked::new(plain.x)
    }
}

impl From<Tracked> for Plain {
    fn from(tracked: Tracked) -> Plain {
        Plain { x: tracked.x }
    }
}

impl Tracked {
    fn new(x: f64) -> Tracked {
        LIVE_MODELS.fetch_add(1, Ordering::SeqCst);
        Tracked { x }
    }
}

impl Clone for Tracked {
    fn clone(&self) -> Tracked {
        Tracked::new(self.x)
    }
}

impl Drop for Tracked {
    fn drop(&mut self) {
        LIVE_MODELS.fetch_sub(1, Ordering::SeqCst);
    }
}

#[derive(Debug, thiserror::Error)]
#[error("the sensor bus timed out")]
struct BusTimeout;

impl CoSimModel for Tracked {
    fn interface() -> &'static Interface {
        &INTERFACE.get_or_init(build).0
    }
    fn max_communication_step() -> f64 {
        2.0
    }
    fn initialize(values: &mut Values, _context: &Context) -> Result<Self, ModelError> {
        values.set_real(vars().x, 0.0);
        Ok(Tracked::new(0.0))
    }
    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        h: f64,
        context: &Context,
    ) -> Result<(), ModelError> {
        let u = values.real(vars().u);
        if u < -9.0 {
            return Err(ModelError::new("the bus failed").with_source(BusTimeout));
        }
        if u > 8.0 {
            return Err(ModelError::discard(format!(
                "u = {u} is too large for a step of {h}"
            )));
        }
        if u > 5.0 {
            context.warn(format!("u = {u} is above 5"));
        }
        self.x += u * h;
        values.set_real(vars().x, self.x);
        Ok(())
    }
}

type M = Tracked;

/// The tests of this file count live models, so they run one at a time.
fn serial() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

struct Fixture {
    recorder: Box<Recorder>,
    _callbacks: Box<fmi2CallbackFunctions>,
    c: fmi2Component,
}

impl Fixture {
    fn initialized() -> Fixture {
        let recorder = Recorder::new();
        let callbacks = Box::new(recorder.callbacks());
        let name = CString::new("inst").unwrap();
        let guid = CString::new(M::interface().guid()).unwrap();
        // SAFETY: valid strings; the callbacks outlive the instance.
        let c = unsafe {
            glue::instantiate::<M>(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
                None,
            )
        };
        assert!(!c.is_null(), "{}", recorder.text());
        unsafe {
            assert_eq!(
                glue::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
                fmi2Status_fmi2OK
            );
            assert_eq!(glue::enter_initialization_mode::<M>(c), fmi2Status_fmi2OK);
            assert_eq!(glue::exit_initialization_mode::<M>(c), fmi2Status_fmi2OK);
        }
        Fixture {
            recorder,
            _callbacks: callbacks,
            c,
        }
    }
    fn set_u(&self, u: f64) -> fmi2Status {
        unsafe { glue::set_real::<M>(self.c, &vars().u.0, 1, &u) }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { glue::do_step::<M>(self.c, t, h, 1) }
    }
    fn get_state(&self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { glue::get_fmu_state::<M>(self.c, &mut state) },
            fmi2Status_fmi2OK
        );
        state
    }
    fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { glue::serialized_fmu_state_size::<M>(self.c, state, &mut size) },
            fmi2Status_fmi2OK
        );
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            unsafe { glue::serialize_fmu_state::<M>(self.c, state, bytes.as_mut_ptr(), size) },
            fmi2Status_fmi2OK
        );
        bytes.into_iter().map(|b| b as u8).collect()
    }
    fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status = unsafe {
            glue::deserialize_fmu_state::<M>(
                self.c,
                bytes.as_ptr().cast::<fmi2Byte>(),
                bytes.len(),
                &mut state,
            )
        };
        (status, state)
    }
}

impl Drop for Fixture {
    fn drop(&mut self) {
        unsafe { glue::free_instance::<M>(self.c) };
    }
}

/// Issue 9 item 10: a model's warning comes back as fmi2Warning and is logged although no debug
/// category is on; a Discard is fmi2Discard (instance in StepFailed, still readable, terminable); an
/// error keeps its source in the logged message.
#[test]
fn models_report_warning_discard_and_error_with_its_source() {
    let _serial = serial();
    let f = Fixture::initialized();
    f.set_u(6.0);
    assert_eq!(f.step(0.0, 0.1), fmi2Status_fmi2Warning);
    let messages = f.recorder.messages();
    let warning = messages
        .last()
        .expect("the warning is logged without any category on");
    assert_eq!(warning.status, fmi2Status_fmi2Warning);
    assert!(
        warning.text.contains("u = 6 is above 5"),
        "{}",
        warning.text
    );

    f.set_u(9.0);
    assert_eq!(
        f.step(0.1, 0.1),
        fmi2Status_fmi2Discard,
        "{}",
        f.recorder.text()
    );
    let discard = f.recorder.messages().pop().unwrap();
    assert_eq!(discard.status, fmi2Status_fmi2Discard);
    assert_eq!(discard.category, "logStatusDiscard");
    let mut x = f64::NAN;
    assert_eq!(
        unsafe { glue::get_real::<M>(f.c, &vars().x.0, 1, &mut x) },
        fmi2Status_fmi2OK
    );
    assert!(
        (x - 0.6).abs() < 1e-12,
        "the discarded step changed nothing: {x}"
    );
    assert_eq!(unsafe { glue::terminate::<M>(f.c) }, fmi2Status_fmi2OK);

    let g = Fixture::initialized();
    g.set_u(-9.5);
    assert_eq!(g.step(0.0, 0.1), fmi2Status_fmi2Error);
    let text = g.recorder.text();
    assert!(
        text.contains("the bus failed: the sensor bus timed out"),
        "{text}"
    );
    let error = ModelError::new("outer").with_source(BusTimeout);
    assert!(std::error::Error::source(&error).is_some());
}

/// Issue 9 item 5: one fmi2DoStep longer than the model's declared maximum is refused with the
/// value and the limit, and changes nothing.
#[test]
fn a_step_longer_than_the_maximum_is_refused_with_the_limit() {
    let _serial = serial();
    let f = Fixture::initialized();
    f.set_u(1.0);
    assert_eq!(f.step(0.0, 492_883.0), fmi2Status_fmi2Error);
    let text = f.recorder.text();
    assert!(text.contains("communicationStepSize 492883 s"), "{text}");
    assert!(text.contains("maximum communication step of 2 s"), "{text}");
    let g = Fixture::initialized();
    assert_eq!(g.step(0.0, 2.0), fmi2Status_fmi2OK, "{}", g.recorder.text());
}

/// Issue 9 item 12: out-of-range values are printed readably, not as 309 digits.
#[test]
fn out_of_range_values_are_printed_readably() {
    let _serial = serial();
    let f = Fixture::initialized();
    assert_eq!(f.set_u(1e308), fmi2Status_fmi2Error);
    let text = f.recorder.text();
    assert!(
        text.contains("u = 1e308 refused: above its max 10"),
        "{text}"
    );
    assert!(!text.contains("00000000000000000000"), "{text}");
    assert_eq!(fmi2_export::readable(0.01), "0.01");
    assert_eq!(fmi2_export::readable(-2.5e-7), "-2.5e-7");
}

/// Issue 9 item 11: FMU states that are never freed are released by fmi2FreeInstance (3.9 KB per
/// cycle leaked before).
#[test]
fn fmu_states_are_released_with_their_instance() {
    let _serial = serial();
    let before = LIVE_MODELS.load(Ordering::SeqCst);
    {
        let f = Fixture::initialized();
        for _ in 0..3 {
            f.get_state();
        }
        let bytes = f.serialize(f.get_state());
        assert_eq!(f.deserialize(&bytes).0, fmi2Status_fmi2OK);
        assert!(LIVE_MODELS.load(Ordering::SeqCst) >= before + 6);
    }
    let after = LIVE_MODELS.load(Ordering::SeqCst);
    assert!(
        after == before,
        "states leaked: {before} models alive before, {after} after fmi2FreeInstance"
    );
}

/// Issue 9 item 11: a state of another instance is refused (undefined behaviour before), and so is
/// a pointer freed already.
#[test]
fn a_state_of_another_instance_is_refused() {
    let _serial = serial();
    let a = Fixture::initialized();
    let b = Fixture::initialized();
    let mut state = a.get_state();
    assert_eq!(
        unsafe { glue::set_fmu_state::<M>(b.c, state) },
        fmi2Status_fmi2Error
    );
    assert!(
        b.recorder.text().contains("not made by this instance"),
        "{}",
        b.recorder.text()
    );
    let c = Fixture::initialized();
    assert_eq!(
        unsafe { glue::free_fmu_state::<M>(c.c, &mut state) },
        fmi2Status_fmi2Error
    );
    assert_eq!(
        unsafe { glue::free_fmu_state::<M>(a.c, &mut state) },
        fmi2Status_fmi2OK
    );
    assert!(state.is_null());
}

/// The serialized layout (see src/snapshot.rs): magic 8, version 4, GUID length 4, GUID, payload
/// length 8, payload, 16 bytes of SHA-256 over everything before.
fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    use sha2::{Digest, Sha256};
    let n = bytes.len() - 16;
    let checksum = Sha256::digest(&bytes[..n]);
    bytes[n..].copy_from_slice(&checksum[..16]);
    bytes
}

fn payload_offset(bytes: &[u8]) -> usize {
    let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    16 + guid_len + 8
}

/// Issue 9 item 11: a crafted state with a valid checksum that puts the instance into
/// StepInProgress is refused (before, the instance could then not even be freed).
#[test]
fn a_crafted_state_in_step_in_progress_is_refused() {
    let _serial = serial();
    let f = Fixture::initialized();
    let bytes = f.serialize(f.get_state());
    let at = payload_offset(&bytes);
    // bincode writes the State enum as its variant index, u32: StepComplete is 2, StepInProgress 3.
    assert_eq!(u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()), 2);
    let mut crafted = bytes.clone();
    crafted[at..at + 4].copy_from_slice(&3u32.to_le_bytes());
    refused_and_the_original_restores(&f, &reseal(crafted), "StepInProgress", &bytes);
}

/// `crafted` is refused with a logged error naming `needle`; the untouched `bytes` still restore.
fn refused_and_the_original_restores(f: &Fixture, crafted: &[u8], needle: &str, bytes: &[u8]) {
    let (status, state) = f.deserialize(crafted);
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(state.is_null());
    assert!(f.recorder.text().contains(needle), "{}", f.recorder.text());
    let (status, state) = f.deserialize(bytes);
    assert_eq!(status, fmi2Status_fmi2OK);
    assert_eq!(
        unsafe { glue::set_fmu_state::<M>(f.c, state) },
        fmi2Status_fmi2OK
    );
}

/// Issue 20 finding 18: a payload with bytes after the snapshot (length and checksum made to fit)
/// was accepted; refused with a logged fmi2Error, the untouched bytes still restore.
#[test]
fn a_state_payload_with_trailing_bytes_is_refused() {
    let _serial = serial();
    let f = Fixture::initialized();
    let bytes = f.serialize(f.get_state());
    let at = payload_offset(&bytes);
    let length = u64::from_le_bytes(bytes[at - 8..at].try_into().unwrap()) as usize;
    let end = at + length;
    let mut crafted = bytes[..end].to_vec();
    crafted.extend_from_slice(&[0, 0, 0]);
    crafted.extend_from_slice(&bytes[end..]);
    crafted[at - 8..at].copy_from_slice(&(length as u64 + 3).to_le_bytes());
    refused_and_the_original_restores(&f, &reseal(crafted), "does not decode", &bytes);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(2000),
        ..ProptestConfig::default()
    })]

    /// Fuzz target "FMU-state bytes": mutated serialized states (checksum resealed, so the decoder
    /// and the state checks are reached) never crash an instance; a state that is accepted restores,
    /// and the instance can step or is refused cleanly, and is freed.
    #[test]
    fn fuzz_fmu_state_bytes(
        flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..6),
        cut in proptest::option::of(any::<prop::sample::Index>()),
        reseal_it in any::<bool>(),
    ) {
        let _serial = serial();
        let f = Fixture::initialized();
        let mut bytes = f.serialize(f.get_state());
        for (index, value) in flips {
            let i = index.index(bytes.len());
            bytes[i] ^= value;
        }
        if let Some(cut) = cut {
            let n = cut.index(bytes.len());
            bytes.truncate(n.max(17));
        }
        if reseal_it && bytes.len() > 16 {
            bytes = reseal(bytes);
        }
        let (status, state) = f.deserialize(&bytes);
        if status == fmi2Status_fmi2OK {
            let restored = unsafe { glue::set_fmu_state::<M>(f.c, state) };
            prop_assert_eq!(restored, fmi2Status_fmi2OK);
            let _ = f.step(0.0, 0.1);
        } else {
            prop_assert_eq!(status, fmi2Status_fmi2Error);
        }
    }
}
