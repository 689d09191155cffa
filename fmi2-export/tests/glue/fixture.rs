//! The model and fixture of the glue tests: an integrator `x' = gain * u` with one variable of each
//! kind, and an instance driven through the same generic functions the export macro calls.

use std::ffi::CString;
use std::sync::OnceLock;

use fmi2_export::model_description::{Causality, Variability};
use fmi2_export::sys::*;
use fmi2_export::{
    BoolVar, CoSimModel, Context, IntVar, Interface, InterfaceBuilder, ModelError, RealAttributes,
    RealVar, StrVar, Values, glue,
};
use fmi2_testkit::Recorder;

pub struct Vars {
    pub u: RealVar,
    pub x: RealVar,
    pub gain: RealVar,
    pub x0: RealVar,
    pub panic_at: RealVar,
    pub mode: IntVar,
    pub count: IntVar,
    pub flag: BoolVar,
    pub label: StrVar,
}

pub static INTERFACE: OnceLock<(Interface, Vars)> = OnceLock::new();

pub fn build() -> (Interface, Vars) {
    let mut b = InterfaceBuilder::new("integrator", "integrator", "x' = gain * u");
    b.enumeration(
        "Mode",
        "how to integrate",
        &[("euler", "explicit Euler"), ("hold", "hold x")],
    );
    use Causality::*;
    use Variability::*;
    let vars = Vars {
        u: b.real(
            "u",
            "input",
            Input,
            Continuous,
            Some(0.0),
            RealAttributes::unit("V").range(-10.0, 10.0),
        ),
        x: b.real(
            "x",
            "state",
            Output,
            Continuous,
            None,
            RealAttributes::unit("V"),
        ),
        gain: b.real(
            "gain",
            "tunable gain",
            Parameter,
            Tunable,
            Some(1.0),
            RealAttributes::default().range(0.0, 5.0),
        ),
        x0: b.real(
            "x0",
            "initial x",
            Parameter,
            Fixed,
            Some(0.0),
            RealAttributes::unit("V"),
        ),
        panic_at: b.real(
            "panic_at",
            "panic in doStep when x exceeds this",
            Parameter,
            Fixed,
            Some(1e9),
            RealAttributes::default(),
        ),
        mode: b.enumeration_variable("mode", "integration mode", Parameter, Fixed, "Mode", 1),
        count: b.integer("count", "steps taken", Output, Discrete, Some(0), None),
        flag: b.boolean("flag", "a flag", Parameter, Fixed, Some(false)),
        label: b.string("label", "a label", Parameter, Fixed, Some("none")),
    };
    (b.build(), vars)
}

pub fn vars() -> &'static Vars {
    &INTERFACE.get_or_init(build).1
}

#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Integrator {
    pub x: f64,
    pub gain: f64,
    pub hold: bool,
    pub panic_at: f64,
    pub count: i32,
}

impl CoSimModel for Integrator {
    fn interface() -> &'static Interface {
        &INTERFACE.get_or_init(build).0
    }
    fn initialize(values: &mut Values, _context: &Context) -> Result<Self, ModelError> {
        let v = vars();
        let model = Integrator {
            x: values.real(v.x0),
            gain: values.real(v.gain),
            hold: values.integer(v.mode) == 2,
            panic_at: values.real(v.panic_at),
            count: 0,
        };
        values.set_real(v.x, model.x);
        Ok(model)
    }
    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        h: f64,
        context: &Context,
    ) -> Result<(), ModelError> {
        let v = vars();
        if !self.hold {
            self.x += self.gain * values.real(v.u) * h;
        }
        if self.x > self.panic_at {
            panic!("x = {} passed panic_at", self.x);
        }
        self.count += 1;
        context.log("logEvents", format!("step {} done", self.count));
        values.set_real(v.x, self.x);
        values.set_integer(v.count, self.count);
        Ok(())
    }
    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        self.gain = values.real(vars().gain);
        Ok(())
    }
}

pub type M = Integrator;

pub struct Fixture {
    pub recorder: Box<Recorder>,
    pub callbacks: Box<fmi2CallbackFunctions>,
    pub c: fmi2Component,
}

pub fn instantiate_with(
    guid: &str,
    fmu_type: fmi2Type,
) -> (Box<Recorder>, Box<fmi2CallbackFunctions>, fmi2Component) {
    let recorder = Recorder::new();
    let callbacks = Box::new(recorder.callbacks());
    let name = CString::new("inst").unwrap();
    let guid = CString::new(guid).unwrap();
    let resources = CString::new("file:///tmp/res%20dir").unwrap();
    // SAFETY: valid strings and callbacks that outlive the instance.
    let c = unsafe {
        glue::instantiate::<M>(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            resources.as_ptr(),
            &*callbacks,
            0,
            0,
            None,
        )
    };
    (recorder, callbacks, c)
}

impl Fixture {
    pub fn new() -> Fixture {
        let (recorder, callbacks, c) =
            instantiate_with(M::interface().guid(), fmi2Type_fmi2CoSimulation);
        assert!(!c.is_null(), "{}", recorder.text());
        Fixture {
            recorder,
            callbacks,
            c,
        }
    }
    pub fn initialized() -> Fixture {
        let f = Fixture::new();
        unsafe {
            assert_eq!(
                glue::setup_experiment::<M>(f.c, 0, 0.0, 0.0, 1, 10.0),
                fmi2Status_fmi2OK
            );
            assert_eq!(glue::enter_initialization_mode::<M>(f.c), fmi2Status_fmi2OK);
            assert_eq!(glue::exit_initialization_mode::<M>(f.c), fmi2Status_fmi2OK);
        }
        f
    }
    pub fn set_real(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { glue::set_real::<M>(self.c, &vr, 1, &v) }
    }
    pub fn get_real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { glue::get_real::<M>(self.c, &vr, 1, &mut v) },
            fmi2Status_fmi2OK,
            "{}",
            self.recorder.text()
        );
        v
    }
    /// The log so far contains `text` (the log is the message otherwise).
    pub fn assert_logged(&self, text: &str) {
        let log = self.recorder.text();
        assert!(log.contains(text), "{text:?} not in the log: {log}");
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { glue::do_step::<M>(self.c, t, h, 1) }
    }
}

impl Drop for Fixture {
    fn drop(&mut self) {
        unsafe { glue::free_instance::<M>(self.c) };
        let _ = &self.callbacks;
    }
}
