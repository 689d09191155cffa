//! DCP 1.0 enumerations (DCP.md §2, "Enumerations"), each with `TryFrom` its wire integer.
//!
//! Each enumeration is one `wire_enum!` table of names and wire values (data: the values are
//! written out so that a wire dump can be read against them). [`PduType`] is declared with the
//! PDU layouts in [`crate::pdu`] and re-exported here.

/// The value did not match any variant of the named enumeration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("{value:#x} is not a valid {enumeration}")]
pub struct InvalidEnumValue {
    /// Name of the enumeration, e.g. `"state_id"`.
    pub enumeration: &'static str,
    /// The offending wire value.
    pub value: u16,
}

macro_rules! wire_enum {
    (
        $(#[$meta:meta])*
        $name:ident : $repr:ty, $label:literal {
            $( $(#[$vmeta:meta])* $variant:ident = $value:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        ///
        /// Variants carry the names DCP gives them.
        #[allow(missing_docs)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr($repr)]
        pub enum $name {
            $( $(#[$vmeta])* $variant = $value ),+
        }

        impl $name {
            /// Every variant, in wire-value order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The wire value.
            pub const fn value(self) -> $repr {
                self as $repr
            }

            /// The name DCP uses for this value.
            pub const fn name(self) -> &'static str {
                match self { $($name::$variant => stringify!($variant)),+ }
            }
        }

        impl TryFrom<$repr> for $name {
            type Error = $crate::types::InvalidEnumValue;
            fn try_from(value: $repr) -> Result<Self, $crate::types::InvalidEnumValue> {
                match value {
                    $( $value => Ok($name::$variant), )+
                    _ => Err($crate::types::InvalidEnumValue { enumeration: $label, value: value as u16 }),
                }
            }
        }

        impl From<$name> for $repr {
            fn from(value: $name) -> $repr {
                value as $repr
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

pub(crate) use wire_enum;

wire_enum! {
    /// State of a DCP slave (`state_id`).
    #[allow(non_camel_case_types)]
    StateId: u8, "state_id" {
        ALIVE = 0x00,
        CONFIGURATION = 0x01,
        PREPARING = 0x02,
        PREPARED = 0x03,
        CONFIGURING = 0x04,
        CONFIGURED = 0x05,
        INITIALIZING = 0x06,
        INITIALIZED = 0x07,
        SENDING_I = 0x08,
        SYNCHRONIZING = 0x09,
        SYNCHRONIZED = 0x0A,
        RUNNING = 0x0B,
        COMPUTING = 0x0C,
        COMPUTED = 0x0D,
        SENDING_D = 0x0E,
        STOPPING = 0x0F,
        STOPPED = 0x10,
        ERROR_HANDLING = 0x11,
        ERROR_RESOLVED = 0x12,
    }
}

wire_enum! {
    /// Operating mode requested in STC_register (`op_mode`).
    OpMode: u8, "op_mode" {
        /// Hard real time.
        HRT = 0,
        /// Soft real time: the slave steps on its own clock.
        SRT = 1,
        /// Non real time: the slave steps on STC_do_step (lock-step).
        NRT = 2,
    }
}

wire_enum! {
    /// Data type of a variable on the wire (`source_data_type`).
    #[allow(non_camel_case_types)]
    DataType: u8, "data type" {
        uint8 = 0,
        uint16 = 1,
        uint32 = 2,
        uint64 = 3,
        int8 = 4,
        int16 = 5,
        int32 = 6,
        int64 = 7,
        float32 = 8,
        float64 = 9,
        string = 10,
        binary = 11,
    }
}

wire_enum! {
    /// When the values of a data_id are exchanged (`scope`).
    #[allow(non_camel_case_types)]
    Scope: u8, "scope" {
        Initialization_Run_NonRealTime = 0,
        Initialization = 1,
        Run_NonRealTime = 2,
    }
}

wire_enum! {
    /// Transport protocol of a network information PDU.
    #[allow(non_camel_case_types)]
    TransportProtocol: u8, "transport_protocol" {
        UDP_IPv4 = 0,
        rfcomm_Bluetooth = 1,
        CAN_BASED = 2,
        USB = 3,
        TCP_IPv4 = 4,
    }
}

wire_enum! {
    /// Log level of CFG_logging.
    #[allow(non_camel_case_types)]
    LogLevel: u8, "log_level" {
        FATAL = 0,
        ERROR = 1,
        WARNING = 2,
        INFORMATION = 3,
        DEBUG = 4,
    }
}

wire_enum! {
    /// Log mode of CFG_logging.
    #[allow(non_camel_case_types)]
    LogMode: u8, "log_mode" {
        NO_LOGGING = 0,
        LOG_ON_REQUEST = 1,
        LOG_ON_NOTIFICATION = 2,
    }
}

wire_enum! {
    /// Error codes carried by RSP_nack and RSP_error_ack.
    ///
    /// `NOT_SUPPORTED_TRANSPORT_PROTOCOL` is 0x4004 as its neighbours say; DCPLib writes the
    /// octal literal `04004` (= 0x0804) by mistake, and that value is not copied here.
    #[allow(non_camel_case_types)]
    ErrorCode: u16, "error_code" {
        NONE = 0x0000,
        PROTOCOL_ERROR_GENERIC = 0x1001,
        PROTOCOL_ERROR_HEARTBEAT_MISSED = 0x1002,
        PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE = 0x1003,
        PROTOCOL_ERROR_PROPERTY_VIOLATED = 0x1004,
        PROTOCOL_ERROR_STATE_TRANSITION_IN_PROGRESS = 0x1005,
        INVALID_LENGTH = 0x2001,
        INVALID_LOG_CATEGORY = 0x2002,
        INVALID_LOG_LEVEL = 0x2003,
        INVALID_LOG_MODE = 0x2004,
        INVALID_MAJOR_VERSION = 0x2005,
        INVALID_MINOR_VERSION = 0x2006,
        INVALID_NETWORK_INFORMATION = 0x2007,
        INVALID_OP_MODE = 0x2008,
        INVALID_PAYLOAD = 0x2009,
        INVALID_SCOPE = 0x200A,
        INVALID_SOURCE_DATA_TYPE = 0x200B,
        INVALID_START_TIME = 0x200C,
        INVALID_STATE_ID = 0x200D,
        INVALID_STEPS = 0x200E,
        INVALID_TIME_RESOLUTION = 0x200F,
        INVALID_TRANSPORT_PROTOCOL = 0x2010,
        INVALID_UUID = 0x2011,
        INVALID_VALUE_REFERENCE = 0x2012,
        INVALID_SEQUENCE_ID = 0x2013,
        INCOMPLETE_CONFIG_GAP_INPUT_POS = 0x3001,
        INCOMPLETE_CONFIG_GAP_OUTPUT_POS = 0x3002,
        INCOMPLETE_CONFIG_GAP_TUNABLE_POS = 0x3003,
        INCOMPLETE_CONFIG_NW_INFO_INPUT = 0x3004,
        INCOMPLETE_CONFIG_NW_INFO_OUTPUT = 0x3005,
        INCOMPLETE_CONFIG_NW_INFO_TUNABLE = 0x3006,
        INCOMPLETE_CONFIG_SCOPE = 0x3007,
        INCOMPLETE_CONFIG_STEPS = 0x3008,
        INCOMPLETE_CONFIG_TIME_RESOLUTION = 0x3009,
        INCOMPLETE_CONFIGURATION = 0x300A,
        NOT_SUPPORTED_LOG_ON_NOTIFICATION = 0x4001,
        NOT_SUPPORTED_LOG_ON_REQUEST = 0x4002,
        NOT_SUPPORTED_VARIABLE_STEPS = 0x4003,
        NOT_SUPPORTED_TRANSPORT_PROTOCOL = 0x4004,
        NOT_SUPPORTED_PDU = 0x4005,
        NOT_SUPPORTED_PDU_SIZE = 0x4006,
    }
}

/// PDU type identifiers: declared with each PDU's layout in the table of [`crate::pdu`].
pub use crate::pdu::PduType;

impl PduType {
    /// STC, CFG and INF PDUs: sent by the master, carry `pdu_seq_id` and `receiver`, and are
    /// answered by exactly one RSP PDU.
    pub const fn is_control_request(self) -> bool {
        (self as u8) < 0xB0
    }

    /// RSP and NTF PDUs: sent by the slave to the master.
    pub const fn is_slave_message(self) -> bool {
        let v = self as u8;
        v >= 0xB0 && v < 0xF0
    }

    /// DAT PDUs.
    pub const fn is_data(self) -> bool {
        (self as u8) >= 0xF0
    }
}

impl DataType {
    /// Size in bytes of one value on the wire, `None` for string and binary.
    pub const fn size(self) -> Option<usize> {
        match self {
            DataType::uint8 | DataType::int8 => Some(1),
            DataType::uint16 | DataType::int16 => Some(2),
            DataType::uint32 | DataType::int32 | DataType::float32 => Some(4),
            DataType::uint64 | DataType::int64 | DataType::float64 => Some(8),
            DataType::string | DataType::binary => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_enumeration_round_trips_and_refuses_unknown_values() {
        for s in StateId::ALL {
            assert_eq!(StateId::try_from(s.value()), Ok(*s));
        }
        assert_eq!(StateId::ALL.len(), 19);
        assert!(StateId::try_from(0x13).is_err());
        for m in OpMode::ALL {
            assert_eq!(OpMode::try_from(m.value()), Ok(*m));
        }
        assert!(OpMode::try_from(3).is_err());
        assert_eq!(DataType::try_from(9), Ok(DataType::float64));
        assert!(DataType::try_from(12).is_err());
        for e in ErrorCode::ALL {
            assert_eq!(ErrorCode::try_from(e.value()), Ok(*e));
        }
        assert!(ErrorCode::try_from(0x0804).is_err());
        assert_eq!(ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL.value(), 0x4004);
        assert_eq!(ErrorCode::INVALID_SEQUENCE_ID.value(), 0x2013);
        for t in PduType::ALL {
            assert_eq!(PduType::try_from(t.value()), Ok(*t));
        }
        assert_eq!(PduType::ALL.len(), 34);
        let err = PduType::try_from(0x42).unwrap_err();
        assert_eq!(err.to_string(), "0x42 is not a valid type_id");
        assert_eq!(Scope::try_from(3).unwrap_err().enumeration, "scope");
        assert_eq!(
            TransportProtocol::try_from(4),
            Ok(TransportProtocol::TCP_IPv4)
        );
        assert_eq!(LogLevel::try_from(4), Ok(LogLevel::DEBUG));
        assert_eq!(LogMode::try_from(2), Ok(LogMode::LOG_ON_NOTIFICATION));
    }
}
