//! SSP writing and reading.

use ssp::{Connection, SspType, SystemFile, read_ssd_text};

use crate::algorithms::loop_system;

#[test]
fn written_ssp_reads_back_the_same_system() {
    let path = loop_system("round-trip");
    let file = SystemFile::open(&path).unwrap();
    let system = &file.system;
    // Written as an identifier (OMSimulator refuses other names), the given name kept as the
    // description.
    assert_eq!(system.name, "round_trip");
    assert_eq!(system.description.as_deref(), Some("round-trip"));
    assert_eq!(
        system
            .components
            .iter()
            .map(|c| c.name.as_str())
            .collect::<Vec<_>>(),
        vec!["integrator", "gain"]
    );
    assert_eq!(system.components[0].source, "resources/integrator.fmu");
    assert!(file.component_path(&system.components[0]).is_file());
    assert_eq!(
        system.connections[0],
        Connection {
            start_element: Some("integrator".into()),
            start_connector: "y".into(),
            end_element: Some("gain".into()),
            end_connector: "u".into()
        }
    );
    assert_eq!(system.connections.len(), 2);
    let parameters: Vec<(String, SspType, String)> = system
        .parameters
        .iter()
        .map(|p| (p.full_name(), p.value_type, p.value.clone()))
        .collect();
    assert_eq!(
        parameters,
        vec![
            ("gain.k".into(), SspType::Real, "-1".into()),
            ("integrator.x0".into(), SspType::Real, "1".into())
        ]
    );
    assert_eq!(system.experiment.stop_time, Some(1.0));
    assert_eq!(system.experiment.step_size, Some(0.1));
    // Writing the read system again gives the same SSD text.
    let again = ssp::ssd_xml(system, Some("resources/parameters.ssv"));
    let reread = read_ssd_text(&again, &|_| Ok(ssp::ssv_xml(system))).unwrap();
    assert_eq!(&reread, system);
}

#[test]
fn inline_component_bindings_with_prefix_are_read() {
    let ssd = r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="s">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="c" source="resources/c.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding prefix="c.">
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="p">
                <ssv:Parameters>
                  <ssv:Parameter name="c.gain"><ssv:Real value="2.5"/></ssv:Parameter>
                  <ssv:Parameter name="c.mode"><ssv:Integer value="3"/></ssv:Parameter>
                  <ssv:Parameter name="other.x"><ssv:Real value="9"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>"#;
    let system = read_ssd_text(ssd, &|_| unreachable!()).unwrap();
    let names: Vec<String> = system
        .parameters
        .iter()
        .map(|p| format!("{}={}", p.full_name(), p.value))
        .collect();
    assert_eq!(names, vec!["c.gain=2.5", "c.mode=3"]);
}

#[test]
fn nested_systems_and_mappings_are_refused_clearly() {
    let ssd = r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="s"><ssd:System name="s"><ssd:Elements><ssd:System name="inner"/></ssd:Elements></ssd:System></ssd:SystemStructureDescription>"#;
    let error = read_ssd_text(ssd, &|_| unreachable!()).unwrap_err();
    assert!(error.to_string().contains("nested systems"), "{error}");
}
