//! The unit tests of `design.rs` (beside it: the module and its tests are over 700 lines together).

use super::*;

#[test]
fn a_projected_multisine_is_periodic_and_stays_in_the_range() {
    let mut m = Multisine {
        inputs: 2,
        harmonics: 3,
        period: 2.0,
        coefficients: vec![
            9.5, 3.0, -2.0, 1.0, 0.5, 2.0, 1.0, 0.2, 0.0, 0.0, 4.0, -1.0, 1.0, 0.0,
        ],
    };
    m.project([0.0, 10.0], 400);
    for v in 0..2 {
        let values: Vec<f64> = (0..2000).map(|i| m.value(v, i as f64 * 1e-3)).collect();
        let (low, high) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(*x), b.max(*x))
            });
        assert!(low >= -1e-3 && high <= 10.0 + 1e-3, "{v}: [{low}, {high}]");
        // The range is used: the oscillation was scaled down only as far as needed.
        assert!(high > 9.9 || low < 0.1, "{v}: [{low}, {high}]");
        assert!((m.value(v, 0.37) - m.value(v, 0.37 + m.period)).abs() < 1e-12);
    }
    // The offset of 9.5 V is kept; the table holds the grid.
    assert_eq!(m.coefficients[0], 9.5);
    let table = m.table(&["a.u".into(), "a.v".into()], 1.0, 0.01);
    assert_eq!(table.len(), 101);
}

#[test]
fn design_config_errors_name_the_key_and_the_limit() {
    let base = &format!(
        "{}[design]\ninputs = [\"plant.u\"]\nduration = 4.0\n",
        crate::config::tests::MINIMAL
    );
    let error_of = |text: String| {
        let config = Config::parse(&text, std::path::Path::new("/base")).unwrap();
        DesignConfig::of(&config).unwrap_err().to_string()
    };
    let config = Config::parse(base, std::path::Path::new("/base")).unwrap();
    let design = DesignConfig::of(&config).unwrap();
    assert_eq!(
        (design.period(), design.offset(0), design.harmonics),
        (4.0, 5.0, 5)
    );
    let error = error_of(format!("{base}period = 6.0\n"));
    assert!(
        error.contains("design.period") && error.contains('6'),
        "{error}"
    );
    let error = error_of(format!("{base}offset = [4.0, 5.0]\n"));
    assert!(
        error.contains("design.offset") && error.contains("one offset per input"),
        "{error}"
    );
    let error = error_of(format!(
        "{base}[[design.limits]]\nsignal = \"plant.y\"\nlower = 1.0\nupper = 0.0\n"
    ));
    assert!(
        error.contains("limits[0] (plant.y)") && error.contains("lower < upper"),
        "{error}"
    );
    let error = error_of(format!("{base}criterion = \"a\"\n"));
    assert!(
        error.contains("criterion") || error.contains("variant"),
        "{error}"
    );
    let none = Config::parse(
        &base.replace("[design]\ninputs = [\"plant.u\"]\nduration = 4.0\n", ""),
        std::path::Path::new("/base"),
    )
    .unwrap();
    assert!(
        DesignConfig::of(&none)
            .unwrap_err()
            .to_string()
            .contains("no [design] section")
    );
}
