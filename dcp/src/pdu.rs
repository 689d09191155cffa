//! Every PDU of DCP.md §2 as one enum, with `encode` and `decode`, all from one table
//! ([`pdu_table!`](self), one block per PDU family) of each PDU's fields in wire order.
//!
//! One PDU per datagram, little-endian, packed. Fixed-size PDUs must have exactly their size;
//! variable-size PDUs at least their fixed part. Enumerated fields are checked while decoding,
//! so a decoded [`Pdu`] always holds valid values.

use std::fmt;
use std::net::Ipv4Addr;

use crate::types::{
    DataType, ErrorCode, InvalidEnumValue, LogLevel, LogMode, OpMode, Scope, StateId,
    TransportProtocol,
};

mod wire;

use wire::{Field, Reader};

/// A slave UUID, stored in the byte order of its text form (`b5279485-…` is `b5 27 94 85 …`).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Uuid(pub [u8; 16]);

impl Uuid {
    /// Parses the 36-character 8-4-4-4-12 hexadecimal form.
    pub fn parse(text: &str) -> Option<Uuid> {
        let groups: Vec<&str> = text.split('-').collect();
        let lengths = [8, 4, 4, 4, 12];
        if text.len() != 36
            || groups.len() != 5
            || groups.iter().zip(lengths).any(|(g, n)| g.len() != n)
        {
            return None;
        }
        let hex: String = groups.concat();
        let mut bytes = [0u8; 16];
        for (i, byte) in bytes.iter_mut().enumerate() {
            *byte = u8::from_str_radix(hex.get(2 * i..2 * i + 2)?, 16).ok()?;
        }
        Some(Uuid(bytes))
    }

    /// A deterministic UUID (version 4 layout) derived from a seed; for tests and emulators.
    pub fn from_seed(seed: u64) -> Uuid {
        let mut rng = crate::transport::SplitMix64::new(seed);
        let mut bytes = [0u8; 16];
        bytes[..8].copy_from_slice(&rng.next_u64().to_le_bytes());
        bytes[8..].copy_from_slice(&rng.next_u64().to_le_bytes());
        bytes[6] = (bytes[6] & 0x0f) | 0x40;
        bytes[8] = (bytes[8] & 0x3f) | 0x80;
        Uuid(bytes)
    }
}

impl fmt::Display for Uuid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, b) in self.0.iter().enumerate() {
            if matches!(i, 4 | 6 | 8 | 10) {
                f.write_str("-")?;
            }
            write!(f, "{b:02x}")?;
        }
        Ok(())
    }
}

impl fmt::Debug for Uuid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Uuid({self})")
    }
}

/// Transport part of CFG_target/source/param_network_information for the IPv4 transports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NetworkInfo {
    /// UDP_IPv4 or TCP_IPv4 (the only transports whose layout DCP.md gives).
    pub transport_protocol: TransportProtocol,
    /// Port.
    pub port: u16,
    /// IPv4 address, on the wire as the host-order u32 stored little-endian.
    pub ip_address: Ipv4Addr,
}

impl NetworkInfo {
    /// UDP_IPv4 at `ip:port`.
    pub fn udp(ip: Ipv4Addr, port: u16) -> NetworkInfo {
        NetworkInfo {
            transport_protocol: TransportProtocol::UDP_IPv4,
            port,
            ip_address: ip,
        }
    }
}

/// Why a datagram is not a valid PDU.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// A zero-length datagram.
    #[error("empty datagram")]
    Empty,
    /// The first byte is not a DCP type_id.
    #[error("unknown PDU type_id {type_id:#04x} ({actual} bytes)")]
    UnknownType {
        /// The first byte.
        type_id: u8,
        /// Datagram length.
        actual: usize,
    },
    /// The datagram ends inside `field`.
    #[error("{pdu}: truncated at field {field}: expected {expected} bytes, got {actual}")]
    Truncated {
        /// PDU type.
        pdu: PduType,
        /// First field that does not fit.
        field: &'static str,
        /// Size (or minimum size) of this PDU type.
        expected: usize,
        /// Datagram length.
        actual: usize,
    },
    /// A fixed-size PDU with trailing bytes.
    #[error("{pdu}: oversized: expected {expected} bytes, got {actual}")]
    Oversized {
        /// PDU type.
        pdu: PduType,
        /// Size of this PDU type.
        expected: usize,
        /// Datagram length.
        actual: usize,
    },
    /// An enumerated field holds a value outside its enumeration.
    #[error("{pdu}: field {field}: {source}")]
    InvalidValue {
        /// PDU type.
        pdu: PduType,
        /// Field name.
        field: &'static str,
        /// The enumeration error.
        source: InvalidEnumValue,
    },
    /// A payload of fixed-size values whose length is not a multiple of the value size.
    #[error(
        "{pdu}: field {field}: {actual} bytes is not a whole number of {element_size}-byte values (expected {expected})"
    )]
    PayloadLength {
        /// PDU type.
        pdu: PduType,
        /// Field name.
        field: &'static str,
        /// Size of one value.
        element_size: usize,
        /// Expected payload length when known, else the next whole multiple.
        expected: usize,
        /// Actual payload length.
        actual: usize,
    },
}

impl DecodeError {
    /// The error code a slave answers this decode failure with (DCP.md §2 check order:
    /// length, then field values).
    pub fn error_code(&self) -> ErrorCode {
        match self {
            DecodeError::Empty | DecodeError::UnknownType { .. } => ErrorCode::NOT_SUPPORTED_PDU,
            DecodeError::Truncated { .. } | DecodeError::Oversized { .. } => {
                ErrorCode::INVALID_LENGTH
            }
            DecodeError::PayloadLength { .. } => ErrorCode::INVALID_PAYLOAD,
            DecodeError::InvalidValue { field, .. } => match *field {
                "state_id" => ErrorCode::INVALID_STATE_ID,
                "op_mode" => ErrorCode::INVALID_OP_MODE,
                "source_data_type" => ErrorCode::INVALID_SOURCE_DATA_TYPE,
                "transport_protocol" => ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL,
                "scope" => ErrorCode::INVALID_SCOPE,
                "log_level" => ErrorCode::INVALID_LOG_LEVEL,
                "log_mode" => ErrorCode::INVALID_LOG_MODE,
                _ => ErrorCode::INVALID_PAYLOAD,
            },
        }
    }
}
/// Declares every PDU once: its variant, `type_id` name and value, and its fields in wire order
/// (the family's header first). From this come [`PduType`], [`Pdu`], [`fixed_size`],
/// [`minimum_size`], [`Pdu::pdu_type`], [`Pdu::encode`], [`Pdu::decode`] and the test samples.
macro_rules! pdu_table {
    // One family: its header goes in front of the fields of each of its PDUs.
    (@flat [$($done:tt)*]
        $family:ident $header:tt {
            $( $(#[$doc:meta])* $variant:ident = $ty:ident $id:literal { $($body:tt)* } ),* $(,)?
        }
        $($rest:tt)*
    ) => {
        pdu_table! { @flat [$($done)* $( $(#[$doc])* $variant = $ty $id $header { $($body)* } )*] $($rest)* }
    };
    (@flat [$(
        $(#[$doc:meta])* $variant:ident = $ty:ident $id:literal
            ($($h:ident : $ht:ty),*) { $($f:ident : $ft:ty),* $(,)? }
    )*]) => {
        crate::types::wire_enum! {
            /// PDU type identifiers (`type_id`, DCP.md §2).
            #[allow(non_camel_case_types)]
            PduType: u8, "type_id" { $($ty = $id),* }
        }

        /// A DCP protocol data unit. Field names are those of DCP.md §2.
        #[derive(Debug, Clone, PartialEq)]
        #[allow(missing_docs)]
        pub enum Pdu {
            $( $(#[$doc])* $variant { $($h: $ht,)* $($f: $ft,)* }, )*
        }

        /// Size of fixed-size PDUs; `None` for the variable-size ones.
        pub const fn fixed_size(pdu: PduType) -> Option<usize> {
            let variable = match pdu {
                $( PduType::$ty => false $(|| <$ht as Field>::TAKES_REST)* $(|| <$ft as Field>::TAKES_REST)*, )*
            };
            if variable { None } else { Some(minimum_size(pdu)) }
        }

        /// Minimum size of a PDU type (its fixed part).
        pub const fn minimum_size(pdu: PduType) -> usize {
            match pdu {
                $( PduType::$ty => 1 $(+ <$ht as Field>::SIZE)* $(+ <$ft as Field>::SIZE)*, )*
            }
        }

        impl Pdu {
            /// The PDU's type_id.
            pub fn pdu_type(&self) -> PduType {
                match self {
                    $( Pdu::$variant { .. } => PduType::$ty, )*
                }
            }

            fn put_fields(&self, out: &mut Vec<u8>) {
                match self {
                    $( Pdu::$variant { $($h,)* $($f,)* } => { $($h.put(out);)* $($f.put(out);)* } )*
                }
            }

            fn take_fields(r: &mut Reader<'_>) -> Result<Pdu, DecodeError> {
                Ok(match r.pdu {
                    $( PduType::$ty => Pdu::$variant {
                        $($h: <$ht as Field>::take(r, stringify!($h))?,)*
                        $($f: <$ft as Field>::take(r, stringify!($f))?,)*
                    }, )*
                })
            }

            /// A PDU of type `pdu` with every field drawn from `rng`.
            #[cfg(test)]
            fn sample(pdu: PduType, rng: &mut crate::transport::SplitMix64) -> Pdu {
                match pdu {
                    $( PduType::$ty => Pdu::$variant {
                        $($h: <$ht as Field>::sample(rng),)*
                        $($f: <$ft as Field>::sample(rng),)*
                    }, )*
                }
            }
        }
    };
    ($($families:tt)*) => {
        pdu_table! { @flat [] $($families)* }
    };
}

pdu_table! {
    // State changes requested by the master; `state_id` is the state the master expects.
    STC (pdu_seq_id: u16, receiver: u8) {
        StcRegister = STC_register 0x01 {
            state_id: StateId,
            slave_uuid: Uuid,
            op_mode: OpMode,
            major_version: u8,
            minor_version: u8,
        },
        StcDeregister = STC_deregister 0x02 { state_id: StateId },
        StcPrepare = STC_prepare 0x03 { state_id: StateId },
        StcConfigure = STC_configure 0x04 { state_id: StateId },
        StcInitialize = STC_initialize 0x05 { state_id: StateId },
        /// `start_time`: Unix seconds, 0 = now.
        StcRun = STC_run 0x06 { state_id: StateId, start_time: i64 },
        StcDoStep = STC_do_step 0x07 { state_id: StateId, steps: u32 },
        StcSendOutputs = STC_send_outputs 0x08 { state_id: StateId },
        StcStop = STC_stop 0x09 { state_id: StateId },
        StcReset = STC_reset 0x0A { state_id: StateId },
    }
    // Configuration requests.
    CFG (pdu_seq_id: u16, receiver: u8) {
        CfgTimeRes = CFG_time_res 0x20 { numerator: u32, denominator: u32 },
        /// On the wire `steps` comes before `data_id`.
        CfgSteps = CFG_steps 0x21 { steps: u32, data_id: u16 },
        CfgInput = CFG_input 0x22 {
            data_id: u16,
            pos: u16,
            target_vr: u64,
            source_data_type: DataType,
        },
        CfgOutput = CFG_output 0x23 { data_id: u16, pos: u16, source_vr: u64 },
        CfgClear = CFG_clear 0x24 {},
        CfgTargetNetworkInformation = CFG_target_network_information 0x25 {
            data_id: u16,
            network: NetworkInfo,
        },
        CfgSourceNetworkInformation = CFG_source_network_information 0x26 {
            data_id: u16,
            network: NetworkInfo,
        },
        CfgParameter = CFG_parameter 0x27 {
            parameter_vr: u64,
            source_data_type: DataType,
            value: Vec<u8>,
        },
        CfgTunableParameter = CFG_tunable_parameter 0x28 {
            param_id: u16,
            pos: u16,
            parameter_vr: u64,
            source_data_type: DataType,
        },
        CfgParamNetworkInformation = CFG_param_network_information 0x29 {
            param_id: u16,
            network: NetworkInfo,
        },
        CfgLogging = CFG_logging 0x2A { log_category: u8, log_level: LogLevel, log_mode: LogMode },
        CfgScope = CFG_scope 0x2B { data_id: u16, scope: Scope },
    }
    // Information requests.
    INF (pdu_seq_id: u16, receiver: u8) {
        InfState = INF_state 0x80 {},
        InfError = INF_error 0x81 {},
        InfLog = INF_log 0x82 { log_category: u8, log_max_num: u8 },
    }
    // Responses: `resp_seq_id` echoes the request's `pdu_seq_id`.
    RSP (resp_seq_id: u16, sender: u8) {
        RspAck = RSP_ack 0xB0 {},
        RspNack = RSP_nack 0xB1 { exp_seq_id: u16, error_code: ErrorCode },
        RspStateAck = RSP_state_ack 0xB2 { state_id: StateId },
        RspErrorAck = RSP_error_ack 0xB3 { error_code: ErrorCode },
        /// `entries`: the raw log entries (time int64, template_id u8, arguments), complete.
        RspLogAck = RSP_log_ack 0xB4 { entries: Vec<u8> },
    }
    // Notifications from the slave.
    NTF (sender: u8) {
        NtfStateChanged = NTF_state_changed 0xE0 { state_id: StateId },
        NtfLog = NTF_log 0xE1 { time: i64, template_id: u8, args: Vec<u8> },
    }
    // Data; `pdu_seq_id` counts per data_id / param_id.
    DAT (pdu_seq_id: u16) {
        /// `payload`: the values of the data_id in pos order; see [`Pdu::dat_f64`] and [`f64_values`].
        DatInputOutput = DAT_input_output 0xF0 { data_id: u16, payload: Vec<u8> },
        DatParameter = DAT_parameter 0xF1 { param_id: u16, payload: Vec<u8> },
    }
}

impl Pdu {
    /// `pdu_seq_id` of a request or DAT PDU, `resp_seq_id` of a response; `None` for NTF.
    pub fn seq_id(&self) -> Option<u16> {
        let raw = self.encode();
        match self {
            Pdu::NtfStateChanged { .. } | Pdu::NtfLog { .. } => None,
            _ => Some(u16::from_le_bytes([raw[1], raw[2]])),
        }
    }

    /// A DAT_input_output carrying float64 values in pos order.
    pub fn dat_f64(pdu_seq_id: u16, data_id: u16, values: &[f64]) -> Pdu {
        let mut payload = Vec::with_capacity(values.len() * 8);
        for v in values {
            payload.extend_from_slice(&v.to_le_bytes());
        }
        Pdu::DatInputOutput {
            pdu_seq_id,
            data_id,
            payload,
        }
    }

    /// The wire bytes.
    pub fn encode(&self) -> Vec<u8> {
        let pdu = self.pdu_type();
        let mut out = Vec::with_capacity(minimum_size(pdu));
        out.push(pdu.value());
        self.put_fields(&mut out);
        out
    }

    /// Parses one datagram. Refuses unknown types, truncated and oversized datagrams and
    /// out-of-range enumerated fields.
    pub fn decode(buf: &[u8]) -> Result<Pdu, DecodeError> {
        let &type_id = buf.first().ok_or(DecodeError::Empty)?;
        let pdu = PduType::try_from(type_id).map_err(|_| DecodeError::UnknownType {
            type_id,
            actual: buf.len(),
        })?;
        if let Some(size) = fixed_size(pdu)
            && buf.len() > size
        {
            return Err(DecodeError::Oversized {
                pdu,
                expected: size,
                actual: buf.len(),
            });
        }
        let mut r = Reader { buf, pos: 1, pdu };
        let decoded = Pdu::take_fields(&mut r)?;
        debug_assert_eq!(r.pos, buf.len(), "fixed-size PDUs consume every byte");
        Ok(decoded)
    }
}

/// The float64 values of a DAT payload, in pos order. `expected_count` (when known) must match.
pub fn f64_values(payload: &[u8], expected_count: Option<usize>) -> Result<Vec<f64>, DecodeError> {
    let whole = payload.len().is_multiple_of(8);
    let matches_count = expected_count.is_none_or(|n| n * 8 == payload.len());
    if !whole || !matches_count {
        return Err(DecodeError::PayloadLength {
            pdu: PduType::DAT_input_output,
            field: "values",
            element_size: 8,
            expected: expected_count.map_or(payload.len().div_ceil(8) * 8, |n| n * 8),
            actual: payload.len(),
        });
    }
    Ok(payload
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect())
}

/// Hex dump with spaces, as in DCP.md.
pub fn hex(bytes: &[u8]) -> String {
    bytes
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect::<Vec<_>>()
        .join(" ")
}
#[cfg(test)]
mod tests;
