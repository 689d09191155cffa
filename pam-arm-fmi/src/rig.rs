//! The rig contract: what `pam_arm_rig.fmu` (the DCP master, crate `fmu-rig`) and the rig behind it
//! (`pamsim rig`, crate `rig-emulator`, or the real arm's target) must agree on, written once.
//!
//! * identity: the DCP slave name and the UUID of the emulated rig's `.dcpx` (a real rig has its own);
//! * transport: the default UDP control port and address;
//! * time: the DCP time resolution (1 ms);
//! * valves: the closed-centre command and the accepted range, V;
//! * the data exchange: the plant's inputs (`valve[1..4].u`) in, every plant output out, in the order
//!   of the plant's variable table, with the FMU value references as DCP value references
//!   ([`exchange`]).

use std::sync::OnceLock;

use fmu_interface::model_description::Causality;
use fmu_interface::{Interface, InterfaceBuilder};

use crate::{PlantVariables, declare_plant_variables};

/// `dcpSlaveName` of the rig (emulated or real).
pub const SLAVE_NAME: &str = "pam_arm_rig";
/// UUID of the emulated rig's DCP slave description (a real rig has its own, from its `.dcpx`).
pub const DEFAULT_UUID: &str = "5a1c0e1e-7a3d-4c2b-9f4e-0a6d2b8c9e11";
/// Default control port of the rig.
pub const DEFAULT_PORT: u16 = 28950;
/// Default control address of the rig: the emulator's default port on loopback.
pub const DEFAULT_ADDRESS: &str = "127.0.0.1:28950";
/// DCP time resolution of the link, s, as numerator/denominator (1 kHz, the loop rate of a myRIO
/// FPGA/RT target).
pub const RESOLUTION: (u32, u32) = (1, 1000);
/// Valve command of the closed centre: no flow in or out of either muscle, V.
pub const VALVE_CENTRE_V: f64 = 5.0;
/// The valve's input range, V: commands outside are refused by both ends of the link.
pub const VALVE_RANGE_V: (f64, f64) = (0.0, 10.0);

/// The rig's data exchange, from the plant's variable table.
#[derive(Debug)]
pub struct Exchange {
    /// `(name, value reference)` of every input (`valve[1..4].u`), in table order.
    pub inputs: Vec<(String, u32)>,
    /// `(name, value reference)` of every plant output, in table order.
    pub outputs: Vec<(String, u32)>,
    /// The plant's interface alone (what the exchange is taken from).
    pub interface: Interface,
    /// Its variable handles.
    pub variables: PlantVariables,
}

/// The exchange list, built once from [`declare_plant_variables`]. The rig FMU declares the same
/// variables first, so its value references of these variables are the same.
pub fn exchange() -> &'static Exchange {
    static EXCHANGE: OnceLock<Exchange> = OnceLock::new();
    EXCHANGE.get_or_init(|| {
        let mut b = InterfaceBuilder::new(SLAVE_NAME, "plant variables of the rig", "");
        let variables = declare_plant_variables(&mut b);
        let interface = b.build();
        let of = |causality: Causality| {
            interface
                .variables()
                .iter()
                .filter(|v| v.causality == causality)
                .map(|v| (v.name.clone(), v.value_reference))
                .collect::<Vec<_>>()
        };
        Exchange {
            inputs: of(Causality::Input),
            outputs: of(Causality::Output),
            interface,
            variables,
        }
    })
}

/// Whether a valve command is one the rig accepts: finite and inside [`VALVE_RANGE_V`].
pub fn valve_command_ok(u: f64) -> bool {
    u.is_finite() && (VALVE_RANGE_V.0..=VALVE_RANGE_V.1).contains(&u)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exchange_is_four_valves_in_and_the_plant_outputs_out() {
        let e = exchange();
        let names: Vec<&str> = e.inputs.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["valve[1].u", "valve[2].u", "valve[3].u", "valve[4].u"]
        );
        assert!(e.outputs.iter().any(|(n, _)| n == "sensor[4].angle"));
        assert!(e.outputs.iter().all(|(n, _)| !n.starts_with("rig.")));
        assert_eq!(
            DEFAULT_ADDRESS
                .parse::<std::net::SocketAddr>()
                .unwrap()
                .port(),
            DEFAULT_PORT
        );
        assert!(valve_command_ok(VALVE_CENTRE_V) && !valve_command_ok(10.5));
        assert!(!valve_command_ok(f64::NAN));
    }
}
