//! Unit tests of the table, its builder and the description tags.

use super::*;

#[derive(Clone, Default)]
struct Config {
    gain: f64,
    per_axis: [f64; 2],
    on: bool,
    name: String,
}

static MODE: EnumerationType = EnumerationType {
    name: "Mode",
    description: "",
    items: &[("a", ""), ("b", ""), ("c", "")],
};

fn table() -> ParameterTable<Config> {
    let mut b = TableBuilder::new(
        Config {
            gain: 2.0,
            per_axis: [0.1, 0.2],
            ..Config::default()
        },
        2,
    );
    b.scalar(
        "gain",
        Columns::real("V", 0.0, 10.0)
            .source(Source::Paper)
            .fittable(),
        "the gain",
        |c| c.gain,
        |c, v| c.gain = v,
    )
    .per_axis(
        "axis[{axis}].x",
        Columns::real("rad", -1.0, 1.0).tunable(),
        "x of axis {axis}",
        |c, i| c.per_axis[i],
        |c, i, v| c.per_axis[i] = v,
    )
    .scalar(
        "on",
        Columns::boolean(),
        "switch",
        |c| flag(c.on),
        |c, v| c.on = v != 0.0,
    )
    .scalar(
        "mode",
        Columns::enumeration(&MODE),
        "mode",
        |_| 1.0,
        |_, _| {},
    )
    .text(
        "file",
        "a file",
        Source::Setting,
        |c| c.name.clone(),
        |c, t| c.name = t.into(),
    );
    b.build()
}

#[test]
fn rows_defaults_and_access() {
    let t = table();
    assert_eq!(t.len(), 6);
    let x2 = t.spec("axis[2].x").unwrap();
    assert_eq!((x2.default, x2.display_unit), (0.2, Some("deg")));
    assert_eq!(x2.description, "x of axis 2");
    let mut c = Config::default();
    t.set(&mut c, "axis[2].x", 0.5).unwrap();
    assert_eq!(c.per_axis, [0.0, 0.5]);
    assert_eq!(t.get(&c, "axis[2].x"), Some(0.5));
    t.set_text(&mut c, "file", "p.csv").unwrap();
    assert_eq!(t.get_text(&c, "file").as_deref(), Some("p.csv"));
    assert!(matches!(
        t.set(&mut c, "file", 1.0),
        Err(TableError::NotNumeric(_))
    ));
    assert!(matches!(
        t.set(&mut c, "nope", 1.0),
        Err(TableError::Unknown(_))
    ));
}

#[test]
fn checks_kind_and_range_and_leaves_the_value() {
    let t = table();
    let mut c = Config::default();
    let e = t.set(&mut c, "gain", 1e308).unwrap_err().to_string();
    assert_eq!(e, "parameter `gain` = 1e308 is outside [0, 10] V");
    assert_eq!(c.gain, 0.0);
    assert!(t.set(&mut c, "on", 0.5).is_err());
    assert!(t.set(&mut c, "on", 2.0).is_err());
    assert!(t.set(&mut c, "mode", 4.0).is_err());
    assert!(t.set(&mut c, "mode", 0.0).is_err());
    t.set(&mut c, "mode", 3.0).unwrap();
    assert!(t.set(&mut c, "gain", f64::NAN).is_err());
}

#[test]
fn description_tag_round_trips() {
    let t = table();
    let gain = t.spec("gain").unwrap().tagged_description();
    assert_eq!(gain, "[P; fittable] the gain");
    assert_eq!(
        parse_description_tag(&gain),
        Some((Source::Paper, true, "the gain"))
    );
    let x = t.spec("axis[1].x").unwrap().tagged_description();
    assert_eq!(
        parse_description_tag(&x),
        Some((Source::Estimate, false, "x of axis 1"))
    );
    assert_eq!(parse_description_tag("plain text"), None);
    let described: Vec<(String, String)> = t
        .specs()
        .map(|s| (s.name.to_string(), s.tagged_description()))
        .collect();
    let fittable = fittable_parameters(described.iter().map(|(n, d)| (n.as_str(), d.as_str())));
    assert_eq!(fittable, [("gain", Source::Paper)]);
    assert_eq!(parse_description_tag("[Q] text"), None);
    assert_eq!(MODE.numbered_items(), "1 = a, 2 = b, 3 = c");
}

#[test]
#[should_panic(expected = "declared twice")]
fn duplicate_names_are_a_bug() {
    let mut b = TableBuilder::new(Config::default(), 1);
    b.scalar("g", Columns::boolean(), "", |_| 0.0, |_, _| {});
    b.scalar("g", Columns::boolean(), "", |_| 0.0, |_, _| {});
}
