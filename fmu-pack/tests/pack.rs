use std::io::Read;

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="demo" guid="{x}">
  <CoSimulation modelIdentifier="demo" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions><Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit></UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" description="a &lt;command&gt;"><Real unit="V" start="5"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/></Outputs><InitialUnknowns><Unknown index="2"/></InitialUnknowns></ModelStructure>
</fmiModelDescription>"#;

#[test]
fn packs_the_standard_layout() {
    let dir = tempfile::tempdir().unwrap();
    let md = dir.path().join("md.xml");
    std::fs::write(&md, XML).unwrap();
    let so = dir.path().join("libdemo.so");
    std::fs::write(&so, b"\x7fELF fake").unwrap();
    let res = dir.path().join("res");
    std::fs::create_dir_all(res.join("sub")).unwrap();
    std::fs::write(res.join("sub/path.csv"), "t,q\n").unwrap();
    let out = dir.path().join("dist/demo.fmu");
    let summary = fmu_pack::pack(&fmu_pack::Package {
        model_description: md,
        binary: so,
        out: out.clone(),
        readme: vec![],
        resources: Some(res),
        fmi3_model_description: None,
    })
    .unwrap();
    assert!(
        summary.contains("demo (2 variables, 1 resource files"),
        "{summary}"
    );
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let names: Vec<String> = zip.file_names().map(String::from).collect();
    for expected in [
        "modelDescription.xml",
        "binaries/linux64/demo.so",
        "documentation/index.html",
        "resources/sub/path.csv",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} missing in {names:?}"
        );
    }
    let mut html = String::new();
    zip.by_name("documentation/index.html")
        .unwrap()
        .read_to_string(&mut html)
        .unwrap();
    assert!(html.contains("a &lt;command&gt;"), "{html}");
}

#[test]
fn refuses_an_invalid_description_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    let md = dir.path().join("md.xml");
    std::fs::write(
        &md,
        XML.replace(r#"<Outputs><Unknown index="2"/></Outputs>"#, ""),
    )
    .unwrap();
    let out = dir.path().join("demo.fmu");
    let err = fmu_pack::pack(&fmu_pack::Package {
        model_description: md,
        binary: dir.path().join("missing.so"),
        out: out.clone(),
        readme: vec![],
        resources: None,
        fmi3_model_description: None,
    })
    .unwrap_err();
    assert!(err.to_string().contains("ModelStructure/Outputs"), "{err}");
    assert!(!out.exists());
}

/// The FMI 3.0 archive of the same FMU: its description at the root, the binary under
/// `binaries/x86_64-linux/`, the documentation naming the token; another FMU's description is refused.
#[test]
fn packs_the_fmi3_layout_from_the_fmi3_description_of_the_same_table() {
    let dir = tempfile::tempdir().unwrap();
    let md = dir.path().join("md.xml");
    std::fs::write(&md, XML).unwrap();
    let fmi2 = model_description::ModelDescription::from_xml(XML).unwrap();
    let fmi3 = model_description::fmi3::from_fmi2(&fmi2, "demo");
    let md3 = dir.path().join("md3.xml");
    std::fs::write(&md3, fmi3.to_xml()).unwrap();
    let so = dir.path().join("libdemo.so");
    std::fs::write(&so, b"\x7fELF fake").unwrap();
    let package = |fmi3_description: std::path::PathBuf, out: &str| fmu_pack::Package {
        model_description: md.clone(),
        binary: so.clone(),
        out: dir.path().join(out),
        readme: vec![],
        resources: None,
        fmi3_model_description: Some(fmi3_description),
    };
    fmu_pack::pack(&package(md3.clone(), "demo3.fmu")).unwrap();
    let mut zip =
        zip::ZipArchive::new(std::fs::File::open(dir.path().join("demo3.fmu")).unwrap()).unwrap();
    let names: Vec<String> = zip.file_names().map(String::from).collect();
    assert!(
        names.contains(&"binaries/x86_64-linux/demo.so".to_string()),
        "{names:?}"
    );
    assert!(!names.iter().any(|n| n.contains("linux64")), "{names:?}");
    let mut root = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut root)
        .unwrap();
    assert_eq!(root, fmi3.to_xml());
    let mut html = String::new();
    zip.by_name("documentation/index.html")
        .unwrap()
        .read_to_string(&mut html)
        .unwrap();
    assert!(html.contains(&format!(
        "FMI 3.0 Co-Simulation, instantiationToken <code>{}",
        fmi3.instantiation_token
    )));
    let other = dir.path().join("other3.xml");
    std::fs::write(
        &other,
        model_description::fmi3::from_fmi2(&fmi2, "other").to_xml(),
    )
    .unwrap();
    let err = fmu_pack::pack(&package(other, "other.fmu")).unwrap_err();
    assert!(
        err.to_string()
            .contains("modelIdentifier is Some(\"other\")"),
        "{err}"
    );
}
