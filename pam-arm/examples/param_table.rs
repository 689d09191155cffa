//! Prints the parameter table of README.md from `PlantParameters::table()`.
fn main() {
    println!("| name | default | unit | min | max | source | fittable | tunable | description |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for p in pam_arm::PlantParameters::table().specs() {
        println!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |",
            p.name,
            p.default,
            p.unit,
            p.min,
            p.max,
            p.source,
            if p.fittable { "yes" } else { "no" },
            if p.is_tunable() { "yes" } else { "no" },
            p.description
        );
    }
}
