//! How one field of a PDU goes on the wire: the [`Field`] trait for every field type the PDU
//! table of `pdu.rs` uses, and the [`Reader`] that names the field a short datagram ends in.

use std::net::Ipv4Addr;

use super::{DecodeError, NetworkInfo, Uuid, minimum_size};
use crate::types::{
    DataType, ErrorCode, InvalidEnumValue, LogLevel, LogMode, OpMode, PduType, Scope, StateId,
    TransportProtocol,
};

/// The bytes of one datagram being decoded as a `pdu`.
pub(super) struct Reader<'a> {
    pub(super) buf: &'a [u8],
    pub(super) pos: usize,
    pub(super) pdu: PduType,
}

impl<'a> Reader<'a> {
    /// The next `n` bytes, or `Truncated` naming `field`.
    pub(super) fn take(&mut self, field: &'static str, n: usize) -> Result<&'a [u8], DecodeError> {
        if self.buf.len() < self.pos + n {
            return Err(DecodeError::Truncated {
                pdu: self.pdu,
                field,
                expected: minimum_size(self.pdu).max(self.pos + n),
                actual: self.buf.len(),
            });
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// The next `N` bytes as an array.
    fn array<const N: usize>(&mut self, field: &'static str) -> Result<[u8; N], DecodeError> {
        Ok(self
            .take(field, N)?
            .try_into()
            .expect("take returns N bytes"))
    }

    fn invalid(&self, field: &'static str, source: InvalidEnumValue) -> DecodeError {
        DecodeError::InvalidValue {
            pdu: self.pdu,
            field,
            source,
        }
    }
}

/// A field type of the PDU table: its wire size, how it is written and how it is read back.
pub(super) trait Field: Sized {
    /// Bytes on the wire (0 for a trailing byte string).
    const SIZE: usize;
    /// Whether the field takes the rest of the datagram (the PDU then has a variable size).
    const TAKES_REST: bool = false;
    /// Appends the wire bytes.
    fn put(&self, out: &mut Vec<u8>);
    /// Reads the field called `field`.
    fn take(r: &mut Reader<'_>, field: &'static str) -> Result<Self, DecodeError>;
    /// A valid value drawn from `rng`, for the table-driven tests.
    #[cfg(test)]
    fn sample(rng: &mut crate::transport::SplitMix64) -> Self;
}

macro_rules! integer_fields {
    ($($t:ty),*) => {$(
        impl Field for $t {
            const SIZE: usize = std::mem::size_of::<$t>();
            fn put(&self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_le_bytes());
            }
            fn take(r: &mut Reader<'_>, field: &'static str) -> Result<Self, DecodeError> {
                Ok(<$t>::from_le_bytes(r.array(field)?))
            }
            #[cfg(test)]
            fn sample(rng: &mut crate::transport::SplitMix64) -> Self {
                rng.next_u64() as $t
            }
        }
    )*};
}

integer_fields!(u8, u16, u32, u64, i64);

/// Enumerations: their wire integer, checked against the enumeration when read.
macro_rules! enumeration_fields {
    ($($t:ty : $repr:ty),*) => {$(
        impl Field for $t {
            const SIZE: usize = std::mem::size_of::<$repr>();
            fn put(&self, out: &mut Vec<u8>) {
                self.value().put(out);
            }
            fn take(r: &mut Reader<'_>, field: &'static str) -> Result<Self, DecodeError> {
                let v = <$repr>::take(r, field)?;
                <$t>::try_from(v).map_err(|source| r.invalid(field, source))
            }
            #[cfg(test)]
            fn sample(rng: &mut crate::transport::SplitMix64) -> Self {
                <$t>::ALL[rng.next_u64() as usize % <$t>::ALL.len()]
            }
        }
    )*};
}

enumeration_fields!(
    StateId: u8,
    OpMode: u8,
    DataType: u8,
    Scope: u8,
    LogLevel: u8,
    LogMode: u8,
    ErrorCode: u16
);

impl Field for Uuid {
    const SIZE: usize = 16;
    fn put(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.0);
    }
    fn take(r: &mut Reader<'_>, field: &'static str) -> Result<Self, DecodeError> {
        Ok(Uuid(r.array(field)?))
    }
    #[cfg(test)]
    fn sample(rng: &mut crate::transport::SplitMix64) -> Self {
        Uuid::from_seed(rng.next_u64())
    }
}

/// `transport_protocol`, `port`, `ip_address`; only the IPv4 transports have this layout.
impl Field for NetworkInfo {
    const SIZE: usize = 7;
    fn put(&self, out: &mut Vec<u8>) {
        self.transport_protocol.value().put(out);
        self.port.put(out);
        u32::from(self.ip_address).put(out);
    }
    fn take(r: &mut Reader<'_>, _field: &'static str) -> Result<Self, DecodeError> {
        let field = "transport_protocol";
        let transport_protocol = TransportProtocol::try_from(u8::take(r, field)?)
            .map_err(|source| r.invalid(field, source))?;
        if !matches!(
            transport_protocol,
            TransportProtocol::UDP_IPv4 | TransportProtocol::TCP_IPv4
        ) {
            let source = InvalidEnumValue {
                enumeration: "IPv4 transport_protocol",
                value: transport_protocol.value().into(),
            };
            return Err(r.invalid(field, source));
        }
        Ok(NetworkInfo {
            transport_protocol,
            port: u16::take(r, "port")?,
            ip_address: Ipv4Addr::from(u32::take(r, "ip_address")?),
        })
    }
    #[cfg(test)]
    fn sample(rng: &mut crate::transport::SplitMix64) -> Self {
        let ip = Ipv4Addr::from(u32::sample(rng));
        let mut network = NetworkInfo::udp(ip, u16::sample(rng));
        if rng.next_u64() % 2 == 1 {
            network.transport_protocol = TransportProtocol::TCP_IPv4;
        }
        network
    }
}

/// A trailing byte string: the rest of the datagram.
impl Field for Vec<u8> {
    const SIZE: usize = 0;
    const TAKES_REST: bool = true;
    fn put(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(self);
    }
    fn take(r: &mut Reader<'_>, _field: &'static str) -> Result<Self, DecodeError> {
        let s = r.buf[r.pos..].to_vec();
        r.pos = r.buf.len();
        Ok(s)
    }
    #[cfg(test)]
    fn sample(rng: &mut crate::transport::SplitMix64) -> Self {
        let n = rng.next_u64() % 3 * 8;
        (0..n).map(|_| u8::sample(rng)).collect()
    }
}
