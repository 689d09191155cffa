//! The variable table on its own, without an exporter: value references, start values, the
//! generated description, the parameter-table glue and the model's errors.

use fmu_interface::model_description::{BaseType, Causality, Variability};
use fmu_interface::parameters::{ParameterVar, declare_table, numeric_value, text_value};
use fmu_interface::{InterfaceBuilder, ModelError, ModelStatus, RealAttributes};
use parameter_table::{Columns, EnumerationType, Source, TableBuilder};

#[derive(Clone, Default)]
struct Config {
    gain: f64,
    repeats: u8,
    mode: f64,
    label: String,
}

static MODE: EnumerationType = EnumerationType {
    name: "Mode",
    description: "how it runs",
    items: &[("slow", "slowly"), ("fast", "quickly")],
};

#[test]
fn value_references_count_per_base_type_in_table_order() {
    let mut b = InterfaceBuilder::new("m", "m", "a model");
    let u = b.real(
        "u",
        "input",
        Causality::Input,
        Variability::Continuous,
        Some(1.5),
        RealAttributes::unit("V"),
    );
    let n = b.integer(
        "n",
        "count",
        Causality::Output,
        Variability::Discrete,
        Some(3),
        None,
    );
    let y = b.real(
        "y",
        "output",
        Causality::Output,
        Variability::Continuous,
        None,
        RealAttributes::unit("V").range(-1.0, 1.0),
    );
    let on = b.boolean(
        "on",
        "switch",
        Causality::Parameter,
        Variability::Fixed,
        Some(true),
    );
    let interface = b.build();
    assert_eq!((u.0, y.0, n.0, on.0), (0, 1, 0, 0));
    assert_eq!(interface.count(BaseType::Real), 2);
    assert_eq!(interface.variable(BaseType::Real, 1).unwrap().name, "y");
    assert_eq!(interface.variable(BaseType::Integer, 0).unwrap().name, "n");
    assert!(interface.variable(BaseType::Real, 2).is_none());
    let start = interface.start_values();
    assert_eq!((start.real(u), start.real(y)), (1.5, 0.0));
    assert_eq!((start.integer(n), start.boolean(on)), (3, true));
    let xml = interface.model_description().to_xml();
    assert!(xml.contains(r#"<Unit name="V">"#), "{xml}");
    assert!(!interface.guid().is_empty());
    assert!(!interface.instantiation_token().is_empty());
}

#[test]
#[should_panic(expected = "variable u is declared twice")]
fn a_name_declared_twice_is_refused() {
    let mut b = InterfaceBuilder::new("m", "m", "a model");
    for _ in 0..2 {
        b.real(
            "u",
            "input",
            Causality::Input,
            Variability::Continuous,
            Some(0.0),
            RealAttributes::default(),
        );
    }
}

#[test]
fn a_parameter_table_becomes_one_variable_per_row() {
    let mut t = TableBuilder::new(
        Config {
            gain: 2.0,
            mode: 2.0,
            label: "first".into(),
            ..Config::default()
        },
        1,
    );
    t.scalar(
        "gain",
        Columns::real("V", 0.0, 10.0).source(Source::Paper),
        "the gain",
        |c| c.gain,
        |c, v| c.gain = v,
    )
    .scalar(
        "repeats",
        Columns::integer(0.0, 9.0),
        "how often",
        |c| f64::from(c.repeats),
        |c, v| c.repeats = v as u8,
    )
    .scalar(
        "mode",
        Columns::enumeration(&MODE),
        "the mode",
        |c| c.mode,
        |c, v| c.mode = v,
    )
    .text(
        "label",
        "a name",
        Source::Setting,
        |c| c.label.clone(),
        |c, s| c.label = s.into(),
    );
    let table = t.build();
    let mut b = InterfaceBuilder::new("m", "m", "a model");
    let vars = declare_table(&mut b, &table);
    let interface = b.build();
    let names: Vec<&str> = vars.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["gain", "repeats", "mode", "label"]);
    assert!(matches!(vars[1].1, ParameterVar::Integer(_)));
    assert!(matches!(vars[2].1, ParameterVar::Enumeration(_)));
    assert_eq!(interface.enumeration_items("Mode").len(), 2);
    let start = interface.start_values();
    let numbers: Vec<Option<f64>> = vars.iter().map(|(_, v)| numeric_value(start, *v)).collect();
    assert_eq!(numbers, [Some(2.0), Some(0.0), Some(2.0), None]);
    assert_eq!(text_value(start, vars[3].1), Some("first"));
    assert_eq!(text_value(start, vars[0].1), None);
}

#[test]
fn a_model_error_keeps_its_status_and_its_causes() {
    let io = std::io::Error::other("disk gone");
    let e = ModelError::discard("step refused").with_source(io);
    assert_eq!(e.status(), ModelStatus::Discard);
    assert_eq!(e.message(), "step refused");
    assert_eq!(e.full_message(), "step refused: disk gone");
    let same = ModelError::from_error(std::io::Error::other("disk gone"));
    assert_eq!(same.full_message(), "disk gone");
    assert_eq!(ModelError::fatal("x").status(), ModelStatus::Fatal);
}
