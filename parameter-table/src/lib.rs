//! One typed parameter table per model (issue 11 item 2).
//!
//! A model (the plant's `PlantParameters`, the controller's `ControllerConfig`) builds its
//! [`ParameterTable`] once (in a `static LazyLock`); every reader takes it from there: the model's own
//! `get`/`set`/`validate`, the FMU adapters (`pam-arm-fmi`, `fmu-controller`), the C API
//! (`pam-control-ffi`), the rig contract and `pamsim calibrate`. Nothing about a parameter is written
//! twice.
//!
//! Each row is a [`ParameterSpec`]: name, [`Kind`] (Real, Integer, Boolean, Enumeration, String), unit and
//! display unit, range, default, [`Variability`] (fixed or tunable), [`Source`] (paper, datasheet,
//! calculated, estimate, setting) and whether calibration may fit it. The FMU exports the source and the
//! fittable flag in front of the variable's description, `"[E; fittable] dead volume of ..."`, so that a
//! tool can list the fittable parameters of any of our FMUs from its modelDescription alone
//! ([`parse_description_tag`]).
//!
//! Values cross the table as `f64`: Booleans as 0/1, Integers as whole numbers, Enumerations as the
//! 1-based item number the FMU shows (not a 0-based index). Strings have their own accessors.
#![forbid(unsafe_code)]

use std::borrow::Cow;
use std::collections::HashMap;
use std::fmt;

/// The items of an Enumeration type, numbered from 1 in this order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationType {
    /// Type name in the modelDescription (`Mode`, `Trajectory`).
    pub name: &'static str,
    /// What the type is.
    pub description: &'static str,
    /// `(item name, item description)`, item number = position + 1.
    pub items: &'static [(&'static str, &'static str)],
}

impl EnumerationType {
    /// "1 = pid, 2 = lms_pid, 3 = ilc": the items with the numbers the FMU uses.
    pub fn numbered_items(&self) -> String {
        self.items
            .iter()
            .enumerate()
            .map(|(i, (name, _))| format!("{} = {name}", i + 1))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The type of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    Enumeration(&'static EnumerationType),
    String,
}

/// When a parameter may change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Only before initialization (it shapes the initial state, the geometry or the plan).
    Fixed,
    /// Also during the simulation.
    Tunable,
}

/// Where a parameter's default comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Source {
    /// \[P] the paper's tables or text.
    Paper,
    /// \[F] a datasheet, a standard or a cited source.
    Datasheet,
    /// \[C] computed (in the PHYSICS.md prototype study or from other values).
    Calculated,
    /// \[E] an estimate: the first candidate for fitting.
    Estimate,
    /// \[S] a setting the user chooses (a switch, a seed, a solver or controller setting): no physical truth.
    Setting,
}

impl Source {
    /// The one-letter tag: P, F, C, E, S.
    pub fn letter(self) -> char {
        match self {
            Source::Paper => 'P',
            Source::Datasheet => 'F',
            Source::Calculated => 'C',
            Source::Estimate => 'E',
            Source::Setting => 'S',
        }
    }

    /// The source of a tag letter.
    pub fn from_letter(letter: char) -> Option<Source> {
        Some(match letter {
            'P' => Source::Paper,
            'F' => Source::Datasheet,
            'C' => Source::Calculated,
            'E' => Source::Estimate,
            'S' => Source::Setting,
            _ => return None,
        })
    }
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}]", self.letter())
    }
}

/// One parameter as every reader sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSpec {
    /// FMI structured name, axes numbered 1..4 (`axis[2].pulley_radius`).
    pub name: Cow<'static, str>,
    pub kind: Kind,
    /// Unit symbol; "" for none.
    pub unit: &'static str,
    /// The unit people think in (deg for rad, bar for Pa), if another.
    pub display_unit: Option<&'static str>,
    /// Smallest accepted value (Enumerations: 1; Strings: unused).
    pub min: f64,
    /// Largest accepted value (Enumerations: the number of items).
    pub max: f64,
    /// The default (start) value (Strings: see [`ParameterTable::default_text`]).
    pub default: f64,
    pub variability: Variability,
    pub source: Source,
    /// Whether calibration may fit it (a physical parameter whose default is uncertain).
    pub fittable: bool,
    /// What it is (without the source tag).
    pub description: Cow<'static, str>,
}

impl ParameterSpec {
    /// The description with the source and fittable tag in front, as the FMU exports it:
    /// `[E] text` or `[E; fittable] text` ([`parse_description_tag`] reads it back).
    pub fn tagged_description(&self) -> String {
        let fittable = if self.fittable { "; fittable" } else { "" };
        format!("[{}{fittable}] {}", self.source.letter(), self.description)
    }

    /// Whether the parameter may change during the simulation.
    pub fn is_tunable(&self) -> bool {
        self.variability == Variability::Tunable
    }

    /// Checks a value against the kind and the range: finite, in [min, max], whole for Integers and
    /// Enumerations, 0 or 1 for Booleans.
    pub fn check(&self, value: f64) -> Result<(), ValueError> {
        let name = self.name.to_string();
        if !value.is_finite() {
            return Err(ValueError::NotFinite { name, value });
        }
        let (min, max) = match self.kind {
            Kind::Boolean => (0.0, 1.0),
            _ => (self.min, self.max),
        };
        if value < min || value > max {
            return Err(ValueError::OutOfRange {
                name,
                value,
                min,
                max,
                unit: self.unit,
            });
        }
        let whole = matches!(
            self.kind,
            Kind::Integer | Kind::Boolean | Kind::Enumeration(_)
        );
        if whole && value.fract() != 0.0 {
            return Err(ValueError::NotInteger { name, value });
        }
        Ok(())
    }
}

/// Reads the tag that [`ParameterSpec::tagged_description`] puts in front of a description:
/// `Some((source, fittable, rest))`, or `None` for an untagged description.
pub fn parse_description_tag(description: &str) -> Option<(Source, bool, &str)> {
    let rest = description.strip_prefix('[')?;
    let (tag, text) = rest.split_once("] ")?;
    let mut chars = tag.chars();
    let source = Source::from_letter(chars.next()?)?;
    let fittable = match chars.as_str() {
        "" => false,
        "; fittable" => true,
        _ => return None,
    };
    Some((source, fittable, text))
}

/// The fittable parameters among `(name, description)` pairs read from a modelDescription, with their
/// sources, in the order given: what `pamsim calibrate` can offer for any FMU of this project.
pub fn fittable_parameters<'a>(
    variables: impl IntoIterator<Item = (&'a str, &'a str)>,
) -> Vec<(&'a str, Source)> {
    variables
        .into_iter()
        .filter_map(
            |(name, description)| match parse_description_tag(description) {
                Some((source, true, _)) => Some((name, source)),
                _ => None,
            },
        )
        .collect()
}

/// A value a parameter cannot take.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ValueError {
    #[error("parameter `{name}` = {value} is not finite")]
    NotFinite { name: String, value: f64 },
    #[error("parameter `{name}` = {} is outside [{min}, {max}]{}", short(*value), unit_suffix(unit))]
    OutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
        unit: &'static str,
    },
    #[error("parameter `{name}` = {value} must be a whole number")]
    NotInteger { name: String, value: f64 },
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() || unit == "1" {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// A number for a message: as Rust prints it, or in scientific notation when that would be long
/// (1e308 prints as "1e308", not as 309 digits).
pub fn short(value: f64) -> String {
    let plain = format!("{value}");
    if plain.len() > 16 {
        format!("{value:e}")
    } else {
        plain
    }
}

/// How a row reads and writes its field of the model's configuration `C`.
pub enum Access<C> {
    /// A scalar field.
    Scalar {
        get: fn(&C) -> f64,
        set: fn(&mut C, f64),
    },
    /// Element `axis` (0-based) of a per-axis field.
    Axis {
        get: fn(&C, usize) -> f64,
        set: fn(&mut C, usize, f64),
        axis: usize,
    },
    /// A String field.
    Text {
        get: fn(&C) -> String,
        set: fn(&mut C, &str),
    },
}

impl<C> Clone for Access<C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C> Copy for Access<C> {}

struct Row<C> {
    spec: ParameterSpec,
    access: Access<C>,
}

/// The parameter table of one model, built once.
pub struct ParameterTable<C: 'static> {
    rows: Vec<Row<C>>,
    index: HashMap<String, usize>,
    default_texts: HashMap<String, String>,
}

impl<C> fmt::Debug for ParameterTable<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list()
            .entries(self.rows.iter().map(|r| &r.spec))
            .finish()
    }
}

impl<C: 'static> ParameterTable<C> {
    /// Every parameter, in table order.
    pub fn specs(&self) -> impl ExactSizeIterator<Item = &ParameterSpec> + '_ {
        self.rows.iter().map(|r| &r.spec)
    }

    /// Number of parameters.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True for an empty table.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The parameter named `name`.
    pub fn spec(&self, name: &str) -> Option<&ParameterSpec> {
        self.index.get(name).map(|&i| &self.rows[i].spec)
    }

    /// The numeric value of `name` in `config` (`None` for an unknown name or a String).
    pub fn get(&self, config: &C, name: &str) -> Option<f64> {
        let row = &self.rows[*self.index.get(name)?];
        Self::read(row, config)
    }

    fn read(row: &Row<C>, config: &C) -> Option<f64> {
        match row.access {
            Access::Scalar { get, .. } => Some(get(config)),
            Access::Axis { get, axis, .. } => Some(get(config, axis)),
            Access::Text { .. } => None,
        }
    }

    /// Sets `name` after checking kind and range; on error nothing changes. Cross-parameter checks are
    /// the model's.
    pub fn set(&self, config: &mut C, name: &str, value: f64) -> Result<(), TableError> {
        let row = &self.rows[*self
            .index
            .get(name)
            .ok_or_else(|| TableError::Unknown(name.to_owned()))?];
        if let Access::Text { .. } = row.access {
            return Err(TableError::NotNumeric(name.to_owned()));
        }
        row.spec.check(value)?;
        match row.access {
            Access::Scalar { set, .. } => set(config, value),
            Access::Axis { set, axis, .. } => set(config, axis, value),
            Access::Text { .. } => {}
        }
        Ok(())
    }

    /// The text of the String parameter `name`.
    pub fn get_text(&self, config: &C, name: &str) -> Option<String> {
        match self.rows[*self.index.get(name)?].access {
            Access::Text { get, .. } => Some(get(config)),
            _ => None,
        }
    }

    /// Sets the String parameter `name`.
    pub fn set_text(&self, config: &mut C, name: &str, text: &str) -> Result<(), TableError> {
        let row = &self.rows[*self
            .index
            .get(name)
            .ok_or_else(|| TableError::Unknown(name.to_owned()))?];
        match row.access {
            Access::Text { set, .. } => {
                set(config, text);
                Ok(())
            }
            _ => Err(TableError::NotText(name.to_owned())),
        }
    }

    /// The default text of a String parameter.
    pub fn default_text(&self, name: &str) -> Option<&str> {
        self.default_texts.get(name).map(String::as_str)
    }

    /// Checks every numeric value of `config` against its spec, in table order.
    pub fn check_all(&self, config: &C) -> Result<(), ValueError> {
        for row in &self.rows {
            if let Some(value) = Self::read(row, config) {
                row.spec.check(value)?;
            }
        }
        Ok(())
    }

    /// Every numeric `(spec, value)` of `config`, in table order.
    pub fn values<'a>(
        &'a self,
        config: &'a C,
    ) -> impl Iterator<Item = (&'a ParameterSpec, f64)> + 'a {
        self.rows
            .iter()
            .filter_map(move |row| Self::read(row, config).map(|v| (&row.spec, v)))
    }
}

/// A refused table operation.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TableError {
    #[error("unknown parameter `{0}`")]
    Unknown(String),
    #[error("parameter `{0}` is a String")]
    NotNumeric(String),
    #[error("parameter `{0}` is not a String")]
    NotText(String),
    #[error(transparent)]
    Value(#[from] ValueError),
}

/// The columns of one row, before the builder fills in name, default and display unit.
#[derive(Clone, Copy, Debug)]
pub struct Columns {
    pub kind: Kind,
    pub unit: &'static str,
    pub min: f64,
    pub max: f64,
    pub variability: Variability,
    pub source: Source,
    pub fittable: bool,
}

impl Columns {
    /// A Real in [min, max] with this unit.
    pub fn real(unit: &'static str, min: f64, max: f64) -> Columns {
        Columns {
            kind: Kind::Real,
            unit,
            min,
            max,
            variability: Variability::Fixed,
            source: Source::Estimate,
            fittable: false,
        }
    }
    /// An Integer in [min, max].
    pub fn integer(min: f64, max: f64) -> Columns {
        Columns {
            kind: Kind::Integer,
            ..Columns::real("", min, max)
        }
    }
    /// A Boolean (0/1).
    pub fn boolean() -> Columns {
        Columns {
            kind: Kind::Boolean,
            ..Columns::real("", 0.0, 1.0)
        }
    }
    /// An Enumeration, numbered from 1.
    pub fn enumeration(ty: &'static EnumerationType) -> Columns {
        Columns {
            kind: Kind::Enumeration(ty),
            ..Columns::real("", 1.0, ty.items.len() as f64)
        }
    }
    /// A String.
    pub fn string() -> Columns {
        Columns {
            kind: Kind::String,
            ..Columns::real("", 0.0, 0.0)
        }
    }
    /// Tunable during the simulation.
    pub fn tunable(mut self) -> Columns {
        self.variability = Variability::Tunable;
        self
    }
    /// Where the default comes from.
    pub fn source(mut self, source: Source) -> Columns {
        self.source = source;
        self
    }
    /// Calibration may fit it.
    pub fn fittable(mut self) -> Columns {
        self.fittable = true;
        self
    }
}

/// The display unit people use for a unit: deg for rad, bar for Pa.
pub fn display_unit_of(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "Pa" => Some("bar"),
        _ => None,
    }
}

/// Builds a [`ParameterTable`] row by row; defaults are read from `defaults` through the accessors.
pub struct TableBuilder<C: 'static> {
    defaults: C,
    axes: usize,
    table: ParameterTable<C>,
}

impl<C: 'static> TableBuilder<C> {
    /// A builder reading defaults from `defaults`; per-axis rows get `axes` entries.
    pub fn new(defaults: C, axes: usize) -> Self {
        TableBuilder {
            defaults,
            axes,
            table: ParameterTable {
                rows: Vec::new(),
                index: HashMap::new(),
                default_texts: HashMap::new(),
            },
        }
    }

    fn push(&mut self, name: String, row: Columns, description: String, access: Access<C>) {
        let default = match access {
            Access::Scalar { get, .. } => get(&self.defaults),
            Access::Axis { get, axis, .. } => get(&self.defaults, axis),
            Access::Text { get, .. } => {
                self.table
                    .default_texts
                    .insert(name.clone(), get(&self.defaults));
                0.0
            }
        };
        let spec = ParameterSpec {
            name: Cow::Owned(name.clone()),
            kind: row.kind,
            unit: row.unit,
            display_unit: display_unit_of(row.unit),
            min: row.min,
            max: row.max,
            default,
            variability: row.variability,
            source: row.source,
            fittable: row.fittable,
            description: Cow::Owned(description),
        };
        assert!(
            self.table
                .index
                .insert(name.clone(), self.table.rows.len())
                .is_none(),
            "parameter `{name}` is declared twice"
        );
        self.table.rows.push(Row { spec, access });
    }

    /// A scalar row.
    pub fn scalar(
        &mut self,
        name: &str,
        row: Columns,
        description: &str,
        get: fn(&C) -> f64,
        set: fn(&mut C, f64),
    ) -> &mut Self {
        self.push(
            name.into(),
            row,
            description.into(),
            Access::Scalar { get, set },
        );
        self
    }

    /// One row per axis: `{axis}` in `name` and `description` becomes 1..=axes.
    pub fn per_axis(
        &mut self,
        name: &str,
        row: Columns,
        description: &str,
        get: fn(&C, usize) -> f64,
        set: fn(&mut C, usize, f64),
    ) -> &mut Self {
        for axis in 0..self.axes {
            self.one_axis(name, row, description, get, set, axis);
        }
        self
    }

    /// The row of one axis (0-based `axis`): `{axis}` in `name` and `description` becomes axis + 1. For
    /// tables that list all rows of axis 1, then all rows of axis 2, ...
    pub fn one_axis(
        &mut self,
        name: &str,
        row: Columns,
        description: &str,
        get: fn(&C, usize) -> f64,
        set: fn(&mut C, usize, f64),
        axis: usize,
    ) -> &mut Self {
        let number = (axis + 1).to_string();
        self.push(
            name.replace("{axis}", &number),
            row,
            description.replace("{axis}", &number),
            Access::Axis { get, set, axis },
        );
        self
    }

    /// A String row.
    pub fn text(
        &mut self,
        name: &str,
        description: &str,
        source: Source,
        get: fn(&C) -> String,
        set: fn(&mut C, &str),
    ) -> &mut Self {
        self.push(
            name.into(),
            Columns::string().source(source),
            description.into(),
            Access::Text { get, set },
        );
        self
    }

    /// Changes the source of one row already declared (e.g. the one axis whose default is not the
    /// paper's).
    pub fn override_source(&mut self, name: &str, source: Source) -> &mut Self {
        let i = *self
            .table
            .index
            .get(name)
            .unwrap_or_else(|| panic!("no parameter `{name}` to override"));
        self.table.rows[i].spec.source = source;
        self
    }

    /// The finished table.
    pub fn build(self) -> ParameterTable<C> {
        self.table
    }
}

/// 0/1 of a switch.
pub fn flag(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

#[cfg(test)]
mod tests;
