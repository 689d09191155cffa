//! `pamsim ssp create|show`: write an `.ssp` from FMUs, show a system.

use super::*;

pub(super) fn command(command: SspCommand) -> Result<i32> {
    match command {
        SspCommand::Create {
            out,
            fmus,
            connect_by_name,
            connect,
            params,
            name,
            description,
            start_time,
            stop_time,
            step,
        } => {
            let default_name = out
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "system".into());
            let mut writer = SspWriter::new(name.as_deref().unwrap_or(&default_name));
            writer.description = description;
            for fmu in &fmus {
                let (component, path) = key_value(fmu)?;
                writer.add_fmu(&component, Path::new(&path))?;
            }
            for pair in &connect_by_name {
                let (a, b) = pair.split_once(':').ok_or_else(|| {
                    Error::Usage(format!("--connect-by-name `{pair}` is not A:B"))
                })?;
                let count = writer.connect_by_name(a, b)?;
                if count == 0 {
                    return Err(Error::Usage(format!(
                        "--connect-by-name {pair}: no output of one matches an input of the other"
                    )));
                }
                eprintln!("{pair}: {count} connections by name");
            }
            for connection in &connect {
                let (start, end) = connection.split_once(':').ok_or_else(|| {
                    Error::Usage(format!("--connect `{connection}` is not A.out:B.in"))
                })?;
                let split = |s: &str| {
                    s.split_once('.')
                        .map(|(c, v)| (c.to_string(), v.to_string()))
                        .ok_or_else(|| Error::Usage(format!("`{s}` is not component.variable")))
                };
                let ((a, output), (b, input)) = (split(start)?, split(end)?);
                writer.connect(&a, &output, &b, &input)?;
            }
            for parameter in &params {
                let (name, value) = key_value(parameter)?;
                writer.set_parameter(&name, &value)?;
            }
            writer.experiment = ssp::Experiment {
                start_time,
                stop_time,
                step_size: step,
            };
            writer.write(&out)?;
            println!("wrote {}", out.display());
            Ok(0)
        }
        SspCommand::Show { system } => {
            let file = SystemFile::open(&system)?;
            let system = &file.system;
            println!("system {}", system.name);
            for component in &system.components {
                println!(
                    "  component {} ({}) {} connectors",
                    component.name,
                    component.source,
                    component.connectors.len()
                );
            }
            for c in &system.connections {
                println!(
                    "  {}.{} -> {}.{}",
                    c.start_element.as_deref().unwrap_or("(system)"),
                    c.start_connector,
                    c.end_element.as_deref().unwrap_or("(system)"),
                    c.end_connector
                );
            }
            for p in &system.parameters {
                println!(
                    "  parameter {} = {} ({})",
                    p.full_name(),
                    p.value,
                    p.value_type.as_str()
                );
            }
            println!("  experiment {:?}", system.experiment);
            Ok(0)
        }
    }
}
