use super::*;

/// y'' = -y as a first-order system: y = (cos t, -sin t).
struct Oscillator;

impl System for Oscillator {
    type Error = String;
    fn derivatives(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        dy[0] = y[1];
        dy[1] = -y[0];
        Ok(())
    }
}

/// Van der Pol with μ: stiff for μ large.
struct VanDerPol(f64);

impl System for VanDerPol {
    type Error = String;
    fn derivatives(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        dy[0] = y[1];
        dy[1] = self.0 * (1.0 - y[0] * y[0]) * y[1] - y[0];
        Ok(())
    }
}

fn settings(method: Method, tolerance: f64) -> Settings {
    Settings {
        method,
        relative_tolerance: tolerance,
        absolute_tolerance: tolerance,
        ..Settings::default()
    }
}

fn run<S: System>(
    solver: &mut Solver,
    system: &mut S,
    until: f64,
) -> Result<(), StepError<S::Error>> {
    while solver.t() < until {
        solver.step(system, until)?;
    }
    Ok(())
}

#[test]
fn both_methods_follow_the_oscillator_to_their_tolerance_and_interpolate() {
    for (method, tolerance, allowed) in [
        (Method::DormandPrince, 1e-9, 1e-7),
        (Method::Rosenbrock, 1e-7, 1e-4),
    ] {
        let mut solver = Solver::new(settings(method, tolerance), 2);
        solver
            .restart(&mut Oscillator, 0.0, &[1.0, 0.0], None)
            .unwrap();
        let mut worst: f64 = 0.0;
        let mut at = [0.0; 2];
        while solver.t() < 10.0 {
            solver.step(&mut Oscillator, 10.0).unwrap();
            let middle = 0.5 * (solver.t_previous() + solver.t());
            solver.interpolate(middle, &mut at);
            worst = worst.max((at[0] - middle.cos()).abs());
            worst = worst.max((solver.y()[0] - solver.t().cos()).abs());
        }
        assert_eq!(solver.t(), 10.0, "lands on the limit exactly");
        assert!(
            worst < allowed,
            "{method:?}: error {worst:e} above {allowed:e}"
        );
        assert!(worst > 0.0);
    }
}

#[test]
fn rosenbrock_takes_far_fewer_steps_than_dopri_on_a_stiff_van_der_pol() {
    let mut counts = Vec::new();
    for method in [Method::DormandPrince, Method::Rosenbrock] {
        let mut solver = Solver::new(settings(method, 1e-5), 2);
        let mut system = VanDerPol(1000.0);
        solver.restart(&mut system, 0.0, &[2.0, 0.0], None).unwrap();
        run(&mut solver, &mut system, 1000.0).unwrap();
        // The reduced (slow-branch) equation μ (1 - x²) x' = x puts the jump from x = 1 at
        // t = μ (3/2 - ln 2) ≈ 807, and x back at ≈ -1.86 by t = 1000 (μ ∫ (x² - 1)/x dx).
        assert!(
            solver.y()[0] > -1.9 && solver.y()[0] < -1.82,
            "{method:?}: {:?}",
            solver.y()
        );
        counts.push(solver.stats().accepted);
    }
    assert!(
        counts[1] * 20 < counts[0],
        "steps dopri/rosenbrock: {counts:?}"
    );
}

#[test]
fn refuses_bad_tolerances_naming_them() {
    let bad = Settings {
        relative_tolerance: -1.0,
        ..Settings::default()
    };
    assert_eq!(
        bad.validate(),
        Err("relative tolerance must be in (0, 1), got -1".into())
    );
    assert!(Settings::default().validate().is_ok());
}
