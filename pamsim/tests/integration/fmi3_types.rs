//! FMI 3.0 value types in the importer and the engine (issue 16, item 4) over the C test FMU
//! `tests/c/types3.c`: every numeric type in and out through the engine's f64 slots, an array
//! whose size is a structural parameter flattened to `name[i]` columns (a fixed 2x2 matrix to
//! `name[i,j]`), fed by `--input` columns, set by parameters element by element and connected
//! element-wise in an SSP; String and Binary get/set and FMU state save/restore/serialize
//! through `Instance3`.

use std::path::Path;

use cosim::algorithms::{AlgorithmKind, RunOptions};
use cosim::results::InputTable;
use cosim::run_system;
use fmi_import::Fmu3;
use ssp::SspWriter;

use crate::support::{out_dir, test_fmu};

/// Runs `path` for 10 steps of 0.01 s and returns (names, last row with time first).
fn last_row(path: &Path, options: RunOptions) -> cosim::Result<(Vec<String>, Vec<f64>)> {
    let result = run_system(
        path,
        RunOptions {
            stop_time: Some(0.1),
            step_size: Some(0.01),
            ..options
        },
    )?;
    let width = result.results.names.len() + 1;
    let last = result.results.values[result.results.values.len() - width..].to_vec();
    Ok((result.results.names, last))
}

fn value(names: &[String], row: &[f64], name: &str) -> f64 {
    let index = names
        .iter()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no column {name}: {names:?}"));
    row[index + 1]
}

/// An input table of constant columns `(name, value)`.
fn table(test: &str, columns: &[(&str, f64)]) -> InputTable {
    let path = out_dir().join(format!("types3-{test}-{}.csv", std::process::id()));
    let header: Vec<&str> = columns.iter().map(|(n, _)| *n).collect();
    let values: Vec<String> = columns.iter().map(|(_, v)| format!("{v:?}")).collect();
    let text = format!(
        "time,{}\n0,{}\n1,{}\n",
        header.join(","),
        values.join(","),
        values.join(",")
    );
    std::fs::write(&path, text).unwrap();
    InputTable::read(&path).unwrap()
}

#[test]
fn every_numeric_type_and_the_arrays_cross_the_engine() {
    let fmu = test_fmu("types3");
    let inputs = table(
        "all",
        &[
            ("types3.u[1]", 1.0),
            ("types3.u[2]", -2.0),
            ("types3.u[3]", 4.0),
            ("types3.f32_in", 0.25),
            ("types3.i8_in", -5.0),
            ("types3.u8_in", 7.0),
            ("types3.i16_in", -300.0),
            ("types3.u16_in", 60000.0),
            ("types3.i32_in", -7.0),
            ("types3.u32_in", 4e9),
            ("types3.i64_in", -123456.0),
            ("types3.u64_in", 1099511627776.0),
            ("types3.bool_in", 1.0),
            ("types3.mode", 2.0),
        ],
    );
    for algorithm in [AlgorithmKind::Jacobi, AlgorithmKind::GaussSeidel] {
        let options = RunOptions {
            algorithm,
            inputs: Some(inputs.clone()),
            ..RunOptions::default()
        };
        let (names, row) = last_row(&fmu, options).unwrap();
        for column in [
            "types3.y[1]",
            "types3.y[3]",
            "types3.m[1,2]",
            "types3.m[2,2]",
        ] {
            assert!(names.iter().any(|n| n == column), "{column} in {names:?}");
        }
        // String and Binary outputs are not numeric columns.
        assert!(
            !names
                .iter()
                .any(|n| n.contains("echo") || n.contains("blob")),
            "{names:?}"
        );
        let v = |name: &str| value(&names, &row, &format!("types3.{name}"));
        for (k, u) in [1.0, -2.0, 4.0].iter().enumerate() {
            let expected = (0..10).fold(0.0, |y, _| y + 2.0 * u * 0.01);
            assert_eq!(
                v(&format!("y[{}]", k + 1)),
                expected,
                "{algorithm:?} y[{}]",
                k + 1
            );
        }
        let expected = [
            ("f32_out", 0.5),
            ("i8_out", 5.0),
            ("u8_out", 8.0),
            ("i16_out", -600.0),
            ("u16_out", 60001.0),
            ("i32_out", -21.0),
            ("u32_out", 4000000001.0),
            ("i64_out", -123456000.0),
            ("u64_out", 1099511627777.0),
            ("bool_out", 0.0),
            ("mode_out", 2.0),
            ("steps", 10.0),
            ("m[1,1]", 21.0),
            ("m[1,2]", 22.0),
            ("m[2,1]", 31.0),
            ("m[2,2]", 32.0),
        ];
        for (name, expected) in expected {
            assert_eq!(v(name), expected, "{algorithm:?} {name}");
        }
    }
}

#[test]
fn array_elements_and_every_type_take_parameters_by_name() {
    let fmu = test_fmu("types3");
    let parameters = vec![
        ("types3.gains[2]".to_string(), "5".to_string()),
        ("types3.label".to_string(), "xyz".to_string()),
        ("types3.u[3]".to_string(), "10".to_string()),
    ];
    let options = RunOptions {
        parameters,
        ..RunOptions::default()
    };
    let (names, row) = last_row(&fmu, options).unwrap();
    let v = |name: &str| value(&names, &row, &format!("types3.{name}"));
    // y[i] = 10 steps of gains[i] * u[i] * 0.01; gains[1] and gains[3] keep their start 2.
    let y = |gain: f64, u: f64| (0..10).fold(0.0, |y, _| y + gain * u * 0.01);
    assert_eq!(v("y[1]"), y(2.0, 1.0));
    assert_eq!(v("y[2]"), y(5.0, 2.0));
    assert_eq!(v("y[3]"), y(2.0, 10.0));
}

#[test]
fn an_integer_parameter_outside_its_type_is_refused_naming_the_range() {
    let fmu = test_fmu("types3");
    let options = RunOptions {
        parameters: vec![("types3.i8_in".to_string(), "300".to_string())],
        ..RunOptions::default()
    };
    let error = last_row(&fmu, options).unwrap_err().to_string();
    assert!(
        error.contains("value 300") && error.contains("-128..=127"),
        "{error}"
    );
}

#[test]
fn a_structural_parameter_is_refused_not_passed_to_the_fmu() {
    // pamsim does not enter Configuration Mode: array sizes stay the description's.
    let fmu = test_fmu("types3");
    let options = RunOptions {
        parameters: vec![("types3.n".to_string(), "5".to_string())],
        ..RunOptions::default()
    };
    let error = last_row(&fmu, options).unwrap_err().to_string();
    assert!(
        error.contains("`n` is a structural parameter") && error.contains("Configuration Mode"),
        "{error}"
    );
}

#[test]
fn an_array_input_fed_in_part_is_refused() {
    let fmu = test_fmu("types3");
    let options = RunOptions {
        inputs: Some(table("part", &[("types3.u[2]", 1.0)])),
        ..RunOptions::default()
    };
    let error = last_row(&fmu, options).unwrap_err().to_string();
    assert!(
        error.contains("1 of the array's 3 elements are fed"),
        "{error}"
    );
}

#[test]
fn arrays_connect_element_wise_in_an_ssp() {
    let fmu = test_fmu("types3");
    let path = out_dir().join(format!("types3-chain-{}.ssp", std::process::id()));
    let mut writer = SspWriter::new("chain");
    writer.add_fmu("a", &fmu).unwrap();
    writer.add_fmu("b", &fmu).unwrap();
    for k in 1..=3 {
        writer
            .connect("a", &format!("y[{k}]"), "b", &format!("u[{k}]"))
            .unwrap();
    }
    writer.connect("a", "i8_out", "b", "i8_in").unwrap();
    writer.connect("a", "u64_out", "b", "u64_in").unwrap();
    writer.write(&path).unwrap();
    let options = RunOptions {
        algorithm: AlgorithmKind::GaussSeidel,
        ..RunOptions::default()
    };
    let (names, row) = last_row(&path, options).unwrap();
    let v = |name: &str| value(&names, &row, name);
    // Gauss-Seidel: a steps first, b's u is a's y after the same step.
    for (k, u) in [1.0, 2.0, 3.0].iter().enumerate() {
        let (mut ya, mut yb) = (0.0, 0.0);
        for _ in 0..10 {
            ya += 2.0 * u * 0.01;
            yb += 2.0 * ya * 0.01;
        }
        assert_eq!(v(&format!("a.y[{}]", k + 1)), ya);
        assert_eq!(v(&format!("b.y[{}]", k + 1)), yb, "b.y[{}]", k + 1);
        assert_eq!(
            v(&format!("b.u[{}]", k + 1)),
            ya,
            "the input column b.u[{}]",
            k + 1
        );
    }
    assert_eq!(v("b.i8_out"), 0.0);
    assert_eq!(v("b.u64_out"), 2.0);
}

#[test]
fn strings_binaries_and_the_fmu_state_through_instance3() {
    let fmu = Fmu3::open(test_fmu("types3")).unwrap();
    let mut instance = fmu.instantiate("types3", false).unwrap();
    instance.set_string(&[25], &["hello"]).unwrap();
    instance.set_binary(&[27], &[&[9, 8, 7, 6]]).unwrap();
    instance.enter_initialization_mode(None, 0.0, None).unwrap();
    instance.exit_initialization_mode().unwrap();
    let steps = |instance: &mut fmi_import::Instance3, from: usize, count: usize| {
        for k in from..from + count {
            instance.do_step(k as f64 * 0.01, 0.01, true).unwrap();
        }
    };
    steps(&mut instance, 0, 3);
    assert_eq!(
        instance.get_string(&[25, 26], 2).unwrap(),
        ["hello", "hello:3"]
    );
    assert_eq!(
        instance.get_binary(&[27, 28], 2).unwrap(),
        [vec![9, 8, 7, 6], vec![6, 7, 8, 9]]
    );
    let mut y = [0.0; 3];
    instance.get_float64(&[4], &mut y).unwrap();
    let state = instance.get_fmu_state().unwrap();
    let bytes = instance.serialize_fmu_state(&state).unwrap();
    steps(&mut instance, 3, 2);
    assert_eq!(instance.get_string(&[26], 1).unwrap(), ["hello:5"]);
    instance.set_fmu_state(&state).unwrap();
    let mut again = [0.0; 3];
    instance.get_float64(&[4], &mut again).unwrap();
    assert_eq!(again, y, "the state restores the array");
    let mut count = [0];
    instance.get_int32(&[31], &mut count).unwrap();
    assert_eq!(count, [3]);
    steps(&mut instance, 3, 4);
    let restored = instance.deserialize_fmu_state(&bytes).unwrap();
    instance.set_fmu_state(&restored).unwrap();
    instance.get_int32(&[31], &mut count).unwrap();
    assert_eq!(count, [3], "the deserialised state is the one saved");
    instance.free_fmu_state(state).unwrap();
    // A state of another instance is refused.
    let mut other = fmu.instantiate("other", false).unwrap();
    let error = other.set_fmu_state(&restored).unwrap_err().to_string();
    assert!(error.contains("not saved by this instance"), "{error}");
    // Too few values for an array: the importer passes nValues, the FMU refuses.
    let mut short = [0.0; 2];
    assert!(instance.get_float64(&[4], &mut short).is_err());
}

#[test]
fn an_fmi3_model_exchange_fmu_is_integrated_with_its_state_events() {
    use fmi_import::{MeSettings, Mode};
    let path = test_fmu("bouncingball3");
    let fmu = Fmu3::open(&path).unwrap();
    assert!(!fmu.supports(Mode::CoSimulation));
    let error = fmu
        .instantiate_as("ball", false, Mode::CoSimulation, &MeSettings::default())
        .unwrap_err()
        .to_string();
    assert!(error.contains("does not support Co-Simulation"), "{error}");
    // Instantiated as Model Exchange (its only interface) and stepped like Co-Simulation.
    let mut ball = fmu.instantiate("ball", false).unwrap();
    ball.enter_initialization_mode(None, 0.0, None).unwrap();
    ball.exit_initialization_mode().unwrap();
    let (mut lowest, mut first_rise) = (f64::INFINITY, None);
    for k in 0..300 {
        ball.do_step(k as f64 * 0.01, 0.01, true).unwrap();
        let mut hv = [0.0; 2];
        ball.get_float64(&[1, 3], &mut hv).unwrap();
        lowest = lowest.min(hv[0]);
        if hv[1] > 0.0 && first_rise.is_none() {
            first_rise = Some((k + 1) as f64 * 0.01);
        }
    }
    // The initialisation and the 11 bounces of test_pamsim_model_exchange.py's closed form.
    assert_eq!(ball.events(), 12);
    assert!(lowest >= -1e-9, "the ball stays above the floor: {lowest}");
    let bounce = (2.0f64 / 9.81).sqrt();
    let rise = first_rise.unwrap();
    assert!(
        rise > bounce && rise - bounce <= 0.01,
        "first rise at {rise}, bounce at {bounce}"
    );
    // The engine runs it too, as an FMI 3.0 component with --mode me.
    let result = run_system(
        &path,
        RunOptions {
            mode: Mode::ModelExchange,
            stop_time: Some(3.0),
            step_size: Some(0.01),
            ..RunOptions::default()
        },
    )
    .unwrap();
    assert_eq!(result.results.names, ["bouncingball3.h", "bouncingball3.v"]);
}

#[test]
fn int64_and_uint64_parameters_take_values_past_32_bits_and_ssv_names_array_elements() {
    let fmu = test_fmu("types3");
    let ssv = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p">
  <ssv:Parameters>
    <ssv:Parameter name="types3.gains[3]"><ssv:Real value="4"/></ssv:Parameter>
    <ssv:Parameter name="types3.i64_in"><ssv:Integer value="5000000000"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#;
    let options = RunOptions {
        parameter_set: ssp::read_ssv(ssv).unwrap(),
        parameters: vec![("types3.u32_in".to_string(), "4000000000".to_string())],
        ..RunOptions::default()
    };
    let (names, row) = last_row(&fmu, options).unwrap();
    let v = |name: &str| value(&names, &row, &format!("types3.{name}"));
    assert_eq!(v("i64_out"), 5e12);
    assert_eq!(v("u32_out"), 4000000001.0);
    assert_eq!(v("y[3]"), (0..10).fold(0.0, |y, _| y + 4.0 * 3.0 * 0.01));
    // Past UInt32's range: refused by the instance, naming the range.
    let options = RunOptions {
        parameters: vec![("types3.u32_in".to_string(), "5000000000".to_string())],
        ..RunOptions::default()
    };
    let error = last_row(&fmu, options).unwrap_err().to_string();
    assert!(
        error.contains("outside its type's range 0..=4294967295"),
        "{error}"
    );
}
