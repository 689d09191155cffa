use super::*;

/// The minimal example of DCP.md §4, accepted by DCPLib.
const MINIMAL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<dcpSlaveDescription dcpMajorVersion="1" dcpMinorVersion="0" dcpSlaveName="minimal2x2"
                     uuid="db06d8da-118d-4b0d-a60f-699a090f0677">
    <OpMode>
        <NonRealTime/>
    </OpMode>
    <TimeRes>
        <Resolution numerator="1" denominator="100"/>
    </TimeRes>
    <TransportProtocols>
        <UDP_IPv4>
            <Control host="127.0.0.1" port="8091"/>
            <DAT_input_output>
                <AvailablePortRange from="2048" to="65535"/>
            </DAT_input_output>
        </UDP_IPv4>
    </TransportProtocols>
    <CapabilityFlags/>
    <Variables>
        <Variable name="u1" valueReference="1"><Input><Float64 start="0"/></Input></Variable>
        <Variable name="u2" valueReference="2"><Input><Float64 start="0"/></Input></Variable>
        <Variable name="y1" valueReference="3"><Output><Float64/></Output></Variable>
        <Variable name="y2" valueReference="4"><Output><Float64/></Output></Variable>
    </Variables>
</dcpSlaveDescription>
"#;

#[test]
fn reads_the_minimal_example() {
    let d = DcpSlaveDescription::from_xml(MINIMAL).unwrap();
    assert_eq!(d.dcp_slave_name, "minimal2x2");
    assert_eq!(
        d.slave_uuid().unwrap().to_string(),
        "db06d8da-118d-4b0d-a60f-699a090f0677"
    );
    assert!(d.supports(OpMode::NRT) && !d.supports(OpMode::SRT));
    assert_eq!(d.op_mode.non_real_time, Some(Steps::default()));
    assert_eq!(d.time_res.resolution[0].value(), (1, 100));
    assert_eq!(
        d.udp_control_address(),
        Some("127.0.0.1:8091".parse().unwrap())
    );
    let dat = d
        .transport_protocols
        .udp_ipv4
        .as_ref()
        .unwrap()
        .dat_input_output
        .as_ref()
        .unwrap();
    assert!(dat.allows(8090) && !dat.allows(1024));
    assert_eq!(d.variables.variable.len(), 4);
    assert_eq!(d.value_reference("y2"), Some(4));
    assert!(
        matches!(&d.variables.variable[0].causality, Causality::Input(s) if s.value.start() == Some("0"))
    );
    assert!(
        matches!(&d.variables.variable[2].causality, Causality::Output(o) if o.value == TypedValue::Float64(Start::default()))
    );
    // Round trip of a file someone else wrote.
    let again = DcpSlaveDescription::from_xml(&d.to_xml().unwrap()).unwrap();
    assert_eq!(again, d);
}

#[test]
fn a_slave_writes_its_own_description_and_reads_it_back() {
    let mut setup = SlaveSetup::new(
        "pam_arm_rig_emulator",
        Uuid::from_seed(11),
        (1..=4)
            .map(|i| Variable::new(format!("valve[{i}].u"), i))
            .collect(),
        (1..=4)
            .map(|i| Variable::new(format!("joint[{i}].angle"), 100 + i))
            .collect(),
    );
    setup.inputs[0].start = 5.0;
    setup.inputs[1].description = Some("valve voltage".into());
    let control: SocketAddr = "127.0.0.1:40100".parse().unwrap();
    let d = describe(&setup, control);
    let xml = d.to_xml().unwrap();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<dcpSlaveDescription"));
    assert!(xml.contains(r#"<Float64 start="5.0"/>"#), "{xml}");
    assert!(
        xml.contains(r#"<Control host="127.0.0.1" port="40100"/>"#),
        "{xml}"
    );
    // xs:sequence order: OpMode, TimeRes, Heartbeat, TransportProtocols, CapabilityFlags, Variables.
    let order = [
        "<OpMode",
        "<TimeRes",
        "<Heartbeat",
        "<TransportProtocols",
        "<CapabilityFlags",
        "<Variables",
    ];
    let positions: Vec<usize> = order.iter().map(|tag| xml.find(tag).unwrap()).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{xml}");
    let back = DcpSlaveDescription::from_xml(&xml).unwrap();
    assert_eq!(back, d);
    assert_eq!(back.udp_control_address(), Some(control));
    assert_eq!(back.value_reference("joint[3].angle"), Some(103));
    assert_eq!(
        back.variable_naming_convention.as_deref(),
        Some("structured")
    );
}

#[test]
fn invalid_descriptions_are_refused() {
    let bad_uuid = MINIMAL.replace("db06d8da-118d", "db06d8da118d-");
    assert!(matches!(
        DcpSlaveDescription::from_xml(&bad_uuid),
        Err(DcpxError::Invalid(_))
    ));
    let no_start = MINIMAL.replace(
        r#"<Float64 start="0"/></Input></Variable>
        <Variable name="u2""#,
        r#"<Float64/></Input></Variable>
        <Variable name="u2""#,
    );
    assert!(matches!(
        DcpSlaveDescription::from_xml(&no_start),
        Err(DcpxError::Invalid(_))
    ));
    let version = MINIMAL.replace(r#"dcpMajorVersion="1""#, r#"dcpMajorVersion="2""#);
    assert!(DcpSlaveDescription::from_xml(&version).is_err());
    assert!(DcpSlaveDescription::from_xml("<dcpSlaveDescription").is_err());
    let duplicate_vr = MINIMAL.replace(r#"valueReference="4""#, r#"valueReference="3""#);
    assert!(DcpSlaveDescription::from_xml(&duplicate_vr).is_err());
}
