//! The `.dcpx` slave description (DCP.md §4), the subset this project needs: root attributes,
//! `OpMode`, `TimeRes`, `Heartbeat`, `TransportProtocols/UDP_IPv4` (and TCP_IPv4),
//! `CapabilityFlags` and `Variables` with scalar `Input`/`Output`/`Parameter`/
//! `StructuralParameter`. Elements outside the subset (`UnitDefinitions`, `TypeDefinitions`,
//! `VendorAnnotations`, `Log`, `Dimensions`, `Dependencies`) are skipped when reading and never
//! written. Elements are written in the xs:sequence order DCPLib's schema requires.

use std::net::SocketAddr;

use serde::{Deserialize, Serialize};

use crate::pdu::Uuid;
use crate::slave::{SlaveSetup, Variable};
use crate::types::OpMode;

/// Reading, writing or validating a `.dcpx` failed.
#[derive(Debug, thiserror::Error)]
pub enum DcpxError {
    /// Not well-formed or not of the schema subset.
    #[error("reading .dcpx: {0}")]
    Read(#[from] quick_xml::DeError),
    /// Serialization failed.
    #[error("writing .dcpx: {0}")]
    Write(#[from] quick_xml::SeError),
    /// Schema-level rule broken.
    #[error("invalid .dcpx: {0}")]
    Invalid(String),
}

/// Whether a field that may be missing is left out when writing: `None`, or no elements.
trait Skip {
    fn skip(&self) -> bool;
}

impl<T> Skip for Option<T> {
    fn skip(&self) -> bool {
        self.is_none()
    }
}

impl<T> Skip for Vec<T> {
    fn skip(&self) -> bool {
        self.is_empty()
    }
}

/// A struct of the `.dcpx` schema, each field with how it maps to XML: `req` a required
/// attribute or child; `opt` one that may be missing (an `Option` or a `Vec` of repeated
/// children), not written when `None` or empty; `dflt` a child that may be missing (then
/// `Default`), always written. Names starting with `@` are attributes.
macro_rules! xml_struct {
    (@fields [$(#[$m:meta])*] $name:ident [$($out:tt)*]) => {
        $(#[$m])*
        pub struct $name { $($out)* }
    };
    (@fields $meta:tt $name:ident [$($out:tt)*]
        $(#[$doc:meta])* req $xml:literal $field:ident: $t:ty, $($rest:tt)*) => {
        xml_struct!(@fields $meta $name [$($out)*
            $(#[$doc])* #[serde(rename = $xml)] pub $field: $t,
        ] $($rest)*);
    };
    (@fields $meta:tt $name:ident [$($out:tt)*]
        $(#[$doc:meta])* opt $xml:literal $field:ident: $t:ty, $($rest:tt)*) => {
        xml_struct!(@fields $meta $name [$($out)*
            $(#[$doc])* #[serde(rename = $xml, default, skip_serializing_if = "Skip::skip")]
            pub $field: $t,
        ] $($rest)*);
    };
    (@fields $meta:tt $name:ident [$($out:tt)*]
        $(#[$doc:meta])* dflt $xml:literal $field:ident: $t:ty, $($rest:tt)*) => {
        xml_struct!(@fields $meta $name [$($out)*
            $(#[$doc])* #[serde(rename = $xml, default)] pub $field: $t,
        ] $($rest)*);
    };
    ($(#[$m:meta])* pub struct $name:ident { $($fields:tt)* }) => {
        xml_struct!(@fields [$(#[$m])*] $name [] $($fields)*);
    };
}

xml_struct! {
    /// Root element `dcpSlaveDescription`.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[serde(rename = "dcpSlaveDescription")]
    pub struct DcpSlaveDescription {
        /// `dcpMajorVersion` (1).
        req "@dcpMajorVersion" dcp_major_version: u8,
        /// `dcpMinorVersion` (0).
        req "@dcpMinorVersion" dcp_minor_version: u8,
        /// `dcpSlaveName`.
        req "@dcpSlaveName" dcp_slave_name: String,
        /// `uuid`, 8-4-4-4-12 hex.
        req "@uuid" uuid: String,
        /// `description`.
        opt "@description" description: Option<String>,
        /// `author`.
        opt "@author" author: Option<String>,
        /// `version`.
        opt "@version" version: Option<String>,
        /// `copyright`.
        opt "@copyright" copyright: Option<String>,
        /// `license`.
        opt "@license" license: Option<String>,
        /// `generationTool`.
        opt "@generationTool" generation_tool: Option<String>,
        /// `generationDateAndTime`.
        opt "@generationDateAndTime" generation_date_and_time: Option<String>,
        /// `variableNamingConvention`: `flat` or `structured`.
        opt "@variableNamingConvention" variable_naming_convention: Option<String>,
        /// `OpMode`.
        req "OpMode" op_mode: OpModes,
        /// `TimeRes`.
        req "TimeRes" time_res: TimeRes,
        /// `Heartbeat`.
        opt "Heartbeat" heartbeat: Option<Heartbeat>,
        /// `TransportProtocols`.
        req "TransportProtocols" transport_protocols: TransportProtocols,
        /// `CapabilityFlags`.
        dflt "CapabilityFlags" capability_flags: CapabilityFlags,
        /// `Variables`.
        req "Variables" variables: Variables,
    }
}

/// An element without content of the subset (`<SoftRealTime/>`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Empty {}

xml_struct! {
    /// `OpMode`: at least one of its children.
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct OpModes {
        /// `HardRealTime`.
        opt "HardRealTime" hard_real_time: Option<Empty>,
        /// `SoftRealTime`.
        opt "SoftRealTime" soft_real_time: Option<Empty>,
        /// `NonRealTime`.
        opt "NonRealTime" non_real_time: Option<Steps>,
    }
}

xml_struct! {
    /// Step attributes of `NonRealTime` and `Output`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Steps {
        /// `defaultSteps` (1).
        opt "@defaultSteps" default_steps: Option<u32>,
        /// `fixedSteps` (true).
        opt "@fixedSteps" fixed_steps: Option<bool>,
        /// `minSteps`.
        opt "@minSteps" min_steps: Option<u32>,
        /// `maxSteps`.
        opt "@maxSteps" max_steps: Option<u32>,
    }
}

xml_struct! {
    /// `TimeRes`.
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct TimeRes {
        /// `Resolution` elements.
        opt "Resolution" resolution: Vec<Resolution>,
        /// `ResolutionRange` elements.
        opt "ResolutionRange" resolution_range: Vec<ResolutionRange>,
    }
}

xml_struct! {
    /// `Resolution`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Resolution {
        /// `numerator` (default 1).
        opt "@numerator" numerator: Option<u32>,
        /// `denominator` (default 1000).
        opt "@denominator" denominator: Option<u32>,
        /// `fixed` (default true).
        opt "@fixed" fixed: Option<bool>,
        /// `recommended`.
        opt "@recommended" recommended: Option<bool>,
    }
}

impl Resolution {
    /// (numerator, denominator) with the schema defaults applied.
    pub fn value(&self) -> (u32, u32) {
        (
            self.numerator.unwrap_or(1),
            self.denominator.unwrap_or(1000),
        )
    }
}

xml_struct! {
    /// `ResolutionRange`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct ResolutionRange {
        /// `numeratorFrom`.
        opt "@numeratorFrom" numerator_from: Option<u32>,
        /// `numeratorTo`.
        opt "@numeratorTo" numerator_to: Option<u32>,
        /// `denominator`.
        opt "@denominator" denominator: Option<u32>,
    }
}

xml_struct! {
    /// `Heartbeat`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Heartbeat {
        /// `MaximumPeriodicInterval`.
        req "MaximumPeriodicInterval" maximum_periodic_interval: Fraction,
    }
}

xml_struct! {
    /// A numerator/denominator pair in seconds.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Fraction {
        /// `numerator`.
        req "@numerator" numerator: u32,
        /// `denominator`.
        req "@denominator" denominator: u32,
    }
}

xml_struct! {
    /// `TransportProtocols`.
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct TransportProtocols {
        /// `UDP_IPv4`.
        opt "UDP_IPv4" udp_ipv4: Option<Ipv4Transport>,
        /// `TCP_IPv4`.
        opt "TCP_IPv4" tcp_ipv4: Option<Ipv4Transport>,
    }
}

xml_struct! {
    /// `UDP_IPv4` / `TCP_IPv4`.
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct Ipv4Transport {
        /// `maxPduSize` (65507 for UDP).
        opt "@maxPduSize" max_pdu_size: Option<u32>,
        /// `Control`.
        opt "Control" control: Option<Endpoint>,
        /// `DAT_input_output`: the ports allowed in CFG_source_network_information.
        opt "DAT_input_output" dat_input_output: Option<DataPorts>,
        /// `DAT_parameter`.
        opt "DAT_parameter" dat_parameter: Option<DataPorts>,
    }
}

xml_struct! {
    /// `Control`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Endpoint {
        /// `host`.
        opt "@host" host: Option<String>,
        /// `port`.
        opt "@port" port: Option<u16>,
    }
}

xml_struct! {
    /// `DAT_input_output` / `DAT_parameter`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct DataPorts {
        /// `host`.
        opt "@host" host: Option<String>,
        /// `AvailablePortRange` elements.
        opt "AvailablePortRange" available_port_range: Vec<PortRange>,
        /// `AvailablePort` elements.
        opt "AvailablePort" available_port: Vec<Port>,
    }
}

impl DataPorts {
    /// Whether `port` is one of the available ports.
    pub fn allows(&self, port: u16) -> bool {
        self.available_port.iter().any(|p| p.port == port)
            || self
                .available_port_range
                .iter()
                .any(|r| (r.from..=r.to).contains(&port))
    }
}

xml_struct! {
    /// `AvailablePortRange`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct PortRange {
        /// `from`.
        req "@from" from: u16,
        /// `to`.
        req "@to" to: u16,
    }
}

xml_struct! {
    /// `AvailablePort`.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Port {
        /// `port`.
        req "@port" port: u16,
    }
}

xml_struct! {
    /// `CapabilityFlags` (all default to false).
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct CapabilityFlags {
        /// `canAcceptConfigPdus`.
        opt "@canAcceptConfigPdus" can_accept_config_pdus: Option<bool>,
        /// `canHandleReset`.
        opt "@canHandleReset" can_handle_reset: Option<bool>,
        /// `canHandleVariableSteps`.
        opt "@canHandleVariableSteps" can_handle_variable_steps: Option<bool>,
        /// `canMonitorHeartbeat`.
        opt "@canMonitorHeartbeat" can_monitor_heartbeat: Option<bool>,
        /// `canProvideLogOnRequest`.
        opt "@canProvideLogOnRequest" can_provide_log_on_request: Option<bool>,
        /// `canProvideLogOnNotification`.
        opt "@canProvideLogOnNotification" can_provide_log_on_notification: Option<bool>,
    }
}

xml_struct! {
    /// `Variables`.
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct Variables {
        /// `Variable` elements (at least one).
        dflt "Variable" variable: Vec<VariableDescription>,
    }
}

xml_struct! {
    /// `Variable`.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct VariableDescription {
        /// `name`.
        req "@name" name: String,
        /// `valueReference`.
        req "@valueReference" value_reference: u64,
        /// `description`.
        opt "@description" description: Option<String>,
        /// `variability`.
        opt "@variability" variability: Option<String>,
        /// `declaredType`.
        opt "@declaredType" declared_type: Option<String>,
        /// `maxConsecMissedPdus`.
        opt "@maxConsecMissedPdus" max_consec_missed_pdus: Option<u32>,
        /// The one child: `Input`, `Output`, `Parameter` or `StructuralParameter`.
        req "$value" causality: Causality,
    }
}

/// The child of `Variable`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Causality {
    /// `Input` (`start` required).
    Input(Scalar),
    /// `Output`.
    Output(OutputElement),
    /// `Parameter` (`start` required).
    Parameter(Scalar),
    /// `StructuralParameter` (Uint8–Uint64, `start` required).
    StructuralParameter(Scalar),
}

xml_struct! {
    /// An `Input`/`Parameter` body: one type element.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct Scalar {
        /// The type element.
        req "$value" value: TypedValue,
    }
}

xml_struct! {
    /// An `Output` body.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct OutputElement {
        /// `defaultSteps`.
        opt "@defaultSteps" default_steps: Option<u32>,
        /// `fixedSteps`.
        opt "@fixedSteps" fixed_steps: Option<bool>,
        /// `minSteps`.
        opt "@minSteps" min_steps: Option<u32>,
        /// `maxSteps`.
        opt "@maxSteps" max_steps: Option<u32>,
        /// `initialization`.
        opt "@initialization" initialization: Option<bool>,
        /// The type element.
        req "$value" value: TypedValue,
    }
}

/// Type elements (`Int8`…`Float64`, `String`, `Binary`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)]
pub enum TypedValue {
    Int8(Start),
    Int16(Start),
    Int32(Start),
    Int64(Start),
    Uint8(Start),
    Uint16(Start),
    Uint32(Start),
    Uint64(Start),
    Float32(Start),
    Float64(Start),
    String(Start),
    Binary(Start),
}

impl TypedValue {
    /// The `start` attribute, whatever the type.
    pub fn start(&self) -> Option<&str> {
        use TypedValue::*;
        match self {
            Int8(s) | Int16(s) | Int32(s) | Int64(s) | Uint8(s) | Uint16(s) | Uint32(s)
            | Uint64(s) | Float32(s) | Float64(s) | String(s) | Binary(s) => s.start.as_deref(),
        }
    }
}

xml_struct! {
    /// The `start` attribute of a type element.
    #[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Start {
        /// `start` (kept as text: its type is the element's).
        opt "@start" start: Option<String>,
    }
}

impl DcpSlaveDescription {
    /// Parses and validates a `.dcpx`.
    pub fn from_xml(xml: &str) -> Result<DcpSlaveDescription, DcpxError> {
        let description: DcpSlaveDescription = quick_xml::de::from_str(xml)?;
        description.validate()?;
        Ok(description)
    }

    /// Writes the `.dcpx` (with XML declaration, indented).
    pub fn to_xml(&self) -> Result<String, DcpxError> {
        self.validate()?;
        let mut body = String::new();
        let mut serializer = quick_xml::se::Serializer::new(&mut body);
        serializer.indent(' ', 4);
        self.serialize(serializer)?;
        Ok(format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
        ))
    }

    /// The rules of DCP.md §4 that the types alone do not enforce.
    pub fn validate(&self) -> Result<(), DcpxError> {
        let invalid = |m: String| Err(DcpxError::Invalid(m));
        if self.dcp_major_version != 1 || self.dcp_minor_version != 0 {
            return invalid(format!(
                "DCP version {}.{}, expected 1.0",
                self.dcp_major_version, self.dcp_minor_version
            ));
        }
        if Uuid::parse(&self.uuid).is_none() {
            return invalid(format!("uuid {:?} is not 8-4-4-4-12 hex", self.uuid));
        }
        let m = &self.op_mode;
        if m.hard_real_time.is_none() && m.soft_real_time.is_none() && m.non_real_time.is_none() {
            return invalid("OpMode needs HardRealTime, SoftRealTime or NonRealTime".into());
        }
        if self.time_res.resolution.is_empty() && self.time_res.resolution_range.is_empty() {
            return invalid("TimeRes needs Resolution or ResolutionRange".into());
        }
        if self.variables.variable.is_empty() {
            return invalid("Variables needs at least one Variable".into());
        }
        let mut seen = std::collections::BTreeSet::new();
        for v in &self.variables.variable {
            if !seen.insert(v.value_reference) {
                return invalid(format!("valueReference {} used twice", v.value_reference));
            }
            let needs_start = match &v.causality {
                Causality::Input(s)
                | Causality::Parameter(s)
                | Causality::StructuralParameter(s) => Some(&s.value),
                Causality::Output(_) => None,
            };
            if needs_start.is_some_and(|t| t.start().is_none()) {
                return invalid(format!("variable {} needs a start value", v.name));
            }
        }
        Ok(())
    }

    /// The slave's UUID.
    pub fn slave_uuid(&self) -> Option<Uuid> {
        Uuid::parse(&self.uuid)
    }

    /// `UDP_IPv4/Control` as a socket address.
    pub fn udp_control_address(&self) -> Option<SocketAddr> {
        let control = self
            .transport_protocols
            .udp_ipv4
            .as_ref()?
            .control
            .as_ref()?;
        format!("{}:{}", control.host.as_deref()?, control.port?)
            .parse()
            .ok()
    }

    /// The value reference of the variable called `name`.
    pub fn value_reference(&self, name: &str) -> Option<u64> {
        self.variables
            .variable
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
    }

    /// Whether the slave offers `mode`.
    pub fn supports(&self, mode: OpMode) -> bool {
        match mode {
            OpMode::HRT => self.op_mode.hard_real_time.is_some(),
            OpMode::SRT => self.op_mode.soft_real_time.is_some(),
            OpMode::NRT => self.op_mode.non_real_time.is_some(),
        }
    }
}

fn float64(start: Option<f64>) -> TypedValue {
    TypedValue::Float64(Start {
        start: start.map(|s| format!("{s:?}")),
    })
}

/// `Variable` of a slave variable with its causality element.
fn variable(v: &Variable, causality: Causality) -> VariableDescription {
    VariableDescription {
        name: v.name.clone(),
        value_reference: v.value_reference,
        description: v.description.clone(),
        variability: None,
        declared_type: None,
        max_consec_missed_pdus: None,
        causality,
    }
}

/// The inputs (with their start values), then the outputs (with the steps range).
fn variables(setup: &SlaveSetup) -> Vec<VariableDescription> {
    let steps = setup.steps;
    let inputs = setup.inputs.iter().map(|v| {
        let value = float64(Some(v.start));
        variable(v, Causality::Input(Scalar { value }))
    });
    let outputs = setup.outputs.iter().map(|v| {
        let output = OutputElement {
            default_steps: Some(steps.default),
            fixed_steps: Some(steps.fixed),
            min_steps: Some(steps.min),
            max_steps: Some(steps.max),
            initialization: None,
            value: float64(None),
        };
        variable(v, Causality::Output(output))
    });
    inputs.chain(outputs).collect()
}

/// UDP_IPv4 with the control endpoint; inputs arrive on it or on the extra input ports.
fn udp_transport(setup: &SlaveSetup, control: SocketAddr) -> TransportProtocols {
    let mut ports = vec![Port {
        port: control.port(),
    }];
    ports.extend(setup.extra_input_ports.iter().map(|&port| Port { port }));
    TransportProtocols {
        udp_ipv4: Some(Ipv4Transport {
            max_pdu_size: Some(65507),
            control: Some(Endpoint {
                host: Some(control.ip().to_string()),
                port: Some(control.port()),
            }),
            dat_input_output: Some(DataPorts {
                host: Some(control.ip().to_string()),
                available_port_range: Vec::new(),
                available_port: ports,
            }),
            dat_parameter: None,
        }),
        tcp_ipv4: None,
    }
}

/// The description of a slave with this setup listening on `control`.
pub(crate) fn describe(setup: &SlaveSetup, control: SocketAddr) -> DcpSlaveDescription {
    let steps = setup.steps;
    let nrt_steps = Steps {
        default_steps: Some(steps.default),
        fixed_steps: Some(steps.fixed),
        min_steps: Some(steps.min),
        max_steps: Some(steps.max),
    };
    let structured = setup
        .inputs
        .iter()
        .chain(&setup.outputs)
        .any(|v| v.name.contains(['.', '[']));
    DcpSlaveDescription {
        dcp_major_version: 1,
        dcp_minor_version: 0,
        dcp_slave_name: setup.name.clone(),
        uuid: setup.uuid.to_string(),
        description: None,
        author: None,
        version: None,
        copyright: None,
        license: None,
        generation_tool: Some(format!("dcp (Rust) {}", env!("CARGO_PKG_VERSION"))),
        generation_date_and_time: None,
        variable_naming_convention: Some(if structured { "structured" } else { "flat" }.into()),
        op_mode: OpModes {
            hard_real_time: None,
            soft_real_time: setup.op_modes.contains(&OpMode::SRT).then(Empty::default),
            non_real_time: setup.op_modes.contains(&OpMode::NRT).then_some(nrt_steps),
        },
        time_res: TimeRes {
            resolution: vec![Resolution {
                numerator: Some(setup.time_resolution.0),
                denominator: Some(setup.time_resolution.1),
                fixed: Some(setup.fixed_resolution),
                recommended: None,
            }],
            resolution_range: Vec::new(),
        },
        heartbeat: setup.watchdog.map(|w| Heartbeat {
            maximum_periodic_interval: Fraction {
                numerator: w.as_millis().max(1) as u32,
                denominator: 1000,
            },
        }),
        transport_protocols: udp_transport(setup, control),
        capability_flags: CapabilityFlags {
            can_accept_config_pdus: Some(true),
            can_handle_reset: Some(true),
            can_handle_variable_steps: Some(!steps.fixed),
            can_monitor_heartbeat: Some(setup.watchdog.is_some()),
            can_provide_log_on_request: Some(false),
            can_provide_log_on_notification: Some(false),
        },
        variables: Variables {
            variable: variables(setup),
        },
    }
}

#[cfg(test)]
mod tests;
