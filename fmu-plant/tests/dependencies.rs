//! The `<Derivatives>` dependencies the plant declares (FMI 2.0; FMI 3.0 ContinuousStateDerivative
//! carries the same lists) never claim fewer dependencies than exist: at random states and valve
//! commands, with the Bouc-Wen hysteresis on and off, every entry of the finite-difference Jacobian
//! ∂ẋ/∂(x, u) that is not exactly zero lies in the declared list of its row. (An input a derivative
//! does not read leaves it bit-identical, so "not exactly zero" is the test, with no threshold.)

use fmi2_export::CoSimModel;
use fmi2_export::model_description::VariableType;
use pam_arm::{AXES, CONTINUOUS_STATES, Plant, PlantParameters};

/// The declared lists, as positions: j < 26 the continuous state j, 26 + i the valve command i.
fn declared() -> Vec<Vec<usize>> {
    let md = pam_arm_fmi::PlantModel::interface().model_description();
    let vars = &md.model_variables;
    // State j is the variable the derivative attribute of the j-th <Derivatives> entry names.
    let states: Vec<u32> = (md.model_structure.derivatives.iter())
        .map(|u| match &vars[u.index as usize - 1].value {
            VariableType::Real(r) => r.derivative.expect("a state derivative"),
            _ => panic!("a Real"),
        })
        .collect();
    let position = |index: u32| -> usize {
        if let Some(j) = states.iter().position(|&s| s == index) {
            return j;
        }
        let name = &vars[index as usize - 1].name;
        let axis: usize = (name
            .strip_prefix("valve[")
            .and_then(|r| r.strip_suffix("].u")))
        .unwrap_or_else(|| panic!("{name} is neither a state nor a valve command"))
        .parse()
        .unwrap();
        CONTINUOUS_STATES + axis - 1
    };
    (md.model_structure.derivatives.iter())
        .map(|u| {
            let on = u.dependencies.as_ref().expect("dependencies are declared");
            let mut on: Vec<usize> = on.iter().map(|&index| position(index)).collect();
            on.sort_unstable();
            on
        })
        .collect()
}

/// xorshift64*: a fixed sequence of uniform numbers in [0, 1).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn between(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.next()
    }
}

/// A random state inside the joint range (occasionally past a stop) and random commands.
fn random_point(
    random: &mut Random,
    p: &PlantParameters,
) -> ([f64; CONTINUOUS_STATES], [f64; AXES]) {
    let mut x = [0.0; CONTINUOUS_STATES];
    for i in 0..AXES {
        let (low, high) = (p.angle_min_rad[i], p.angle_max_rad[i]);
        x[i] = random.between(low - 0.01, high + 0.01);
        x[4 + i] = random.between(-1.0, 1.0);
    }
    for pressure in &mut x[8..15] {
        *pressure = random.between(1.5e5, 6.5e5);
    }
    for spool_or_hysteresis in &mut x[15..] {
        *spool_or_hysteresis = random.between(-0.9, 0.9);
    }
    let u = std::array::from_fn(|_| random.between(0.0, 10.0));
    (x, u)
}

#[test]
fn no_nonzero_jacobian_entry_lies_outside_the_declared_dependencies() {
    let declared = declared();
    assert_eq!(declared.len(), CONTINUOUS_STATES);
    let mut random = Random(0x9E37_79B9_7F4A_7C15);
    let nominal = Plant::state_nominals();
    let mut checked = 0;
    for hysteresis in [false, true] {
        let p = PlantParameters {
            hysteresis,
            ..PlantParameters::default()
        };
        let mut plant = Plant::new(p.clone()).unwrap();
        for _ in 0..20 {
            let (x, u) = random_point(&mut random, &p);
            plant.set_continuous_states(&x).unwrap();
            let base = plant.state_derivatives(u);
            for j in 0..CONTINUOUS_STATES + AXES {
                let (mut xj, mut uj) = (x, u);
                if j < CONTINUOUS_STATES {
                    xj[j] += 1e-6 * nominal[j];
                } else {
                    uj[j - CONTINUOUS_STATES] += 1e-6;
                }
                plant.set_continuous_states(&xj).unwrap();
                let moved = plant.state_derivatives(uj);
                for k in 0..CONTINUOUS_STATES {
                    if moved[k] != base[k] {
                        assert!(
                            declared[k].contains(&j),
                            "derivative {k} ({}) reads known {j}, which its dependencies leave out: {:?}",
                            pam_arm::STATE_NAMES[k],
                            declared[k]
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    // The test saw the coupling (not a vacuous pass): many entries changed.
    assert!(checked > 1000, "only {checked} nonzero entries");
}

#[test]
fn the_declared_lists_are_not_everything() {
    // The declaration says something: the spool lag reads 2 knowns, an angle's derivative 1.
    let declared = declared();
    assert_eq!(declared[0], vec![4]);
    assert_eq!(declared[15], vec![15, CONTINUOUS_STATES]);
    assert!(
        declared
            .iter()
            .all(|on| on.len() < CONTINUOUS_STATES + AXES)
    );
}
