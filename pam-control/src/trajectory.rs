//! Reference paths: the paper's rehabilitation trajectories (Tables 7, 8), the single-axis sine of
//! section 3.1, and paths read from CSV. Every path is planned once, checked against the Table 1 joint
//! limits, and then replayed cyclically: one period of the path is one ILC trial.

use std::path::Path;

use nalgebra::Vector3;
use pam_kinematics::{JOINT_LIMITS_DEG, JOINTS, deg_to_rad, forward_kinematics};

use crate::kinematics::{IkSettings, NullSpaceObjective, solve_point};

/// Number of splits n of Tables 7 and 8 (samples per leg).
pub const SAMPLES_PER_LEG: usize = 1500;
/// Table 9 initial state of rehabilitation trajectory 1, degrees.
pub const REHABILITATION_1_INITIAL_DEG: [f64; JOINTS] = [11.0, 33.0, 17.5, 79.0];
/// Table 8 initial state of rehabilitation trajectory 2, degrees.
pub const REHABILITATION_2_INITIAL_DEG: [f64; JOINTS] = [0.0, 39.0, 0.0, 57.0];
/// Largest IK residual accepted for a Cartesian sample, m.
pub const IK_TOLERANCE_M: f64 = 1e-6;
/// Largest trajectory file accepted, bytes (64 MiB: about two million joint samples, five hours at
/// 10 ms). A bigger file, or one that is not a regular file (a FIFO, a device such as /dev/zero, a
/// directory), is refused before it is read (issue 9 item 4).
pub const MAX_TRAJECTORY_FILE_BYTES: u64 = 64 << 20;

/// A planned joint path, replayed cyclically.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct JointPath {
    pub sample_period_s: f64,
    /// Joint angles per sample, rad.
    pub samples: Vec<[f64; JOINTS]>,
}

impl JointPath {
    /// Duration of one period (one trial), s.
    pub fn period_s(&self) -> f64 {
        self.samples.len() as f64 * self.sample_period_s
    }

    /// Number of samples per period.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Sample `k`, cyclic: `at(k) == at(k + len())`.
    pub fn at(&self, k: usize) -> [f64; JOINTS] {
        self.samples[k % self.samples.len()]
    }

    /// Refuses the first sample outside the Table 1 limits, naming sample, joint and limit.
    pub fn check_joint_limits(&self) -> Result<(), PathError> {
        if self.samples.is_empty() {
            return Err(PathError::Empty);
        }
        for (sample, q) in self.samples.iter().enumerate() {
            for (joint, &angle) in q.iter().enumerate() {
                let angle_deg = angle.to_degrees();
                let (lo, hi) = JOINT_LIMITS_DEG[joint];
                // A tolerance of 1e-9° so that a path planned exactly onto a limit is accepted.
                if !angle_deg.is_finite() || angle_deg < lo - 1e-9 {
                    return Err(PathError::JointLimit {
                        sample,
                        joint: joint + 1,
                        angle_deg,
                        limit_deg: lo,
                        bound: "lower",
                    });
                }
                if angle_deg > hi + 1e-9 {
                    return Err(PathError::JointLimit {
                        sample,
                        joint: joint + 1,
                        angle_deg,
                        limit_deg: hi,
                        bound: "upper",
                    });
                }
            }
        }
        Ok(())
    }
}

/// Why a path could not be planned.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum PathError {
    #[error(
        "sample {sample}: joint {joint} at {angle_deg:.3}° is past its {bound} limit {limit_deg}° (Table 1)"
    )]
    JointLimit {
        sample: usize,
        joint: usize,
        angle_deg: f64,
        limit_deg: f64,
        bound: &'static str,
    },
    #[error(
        "sample {sample}: inverse kinematics misses the target by {residual_m:.3e} m (unreachable point?)"
    )]
    Unreachable { sample: usize, residual_m: f64 },
    #[error("{file}: line {line}: {message}")]
    Csv {
        file: String,
        line: usize,
        message: String,
    },
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    #[error("the path has no samples")]
    Empty,
    #[error("invalid path parameter: {0}")]
    Parameter(String),
}

/// Table 7: x = −0.05 + 0.16 k/n, y = 0.4, z = −0.16 (m), for the fraction s = k/n in 0..1.
pub fn rehabilitation_1_point(s: f64) -> Vector3<f64> {
    Vector3::new(-0.05 + 0.16 * s, 0.4, -0.16)
}

/// Table 8: x = 0.06 sin(2πk/n), y = 0.45, z = −0.14 − 0.06 cos(2πk/n) (m), for s = k/n in 0..1.
pub fn rehabilitation_2_point(s: f64) -> Vector3<f64> {
    let phase = 2.0 * std::f64::consts::PI * s;
    Vector3::new(0.06 * phase.sin(), 0.45, -0.14 - 0.06 * phase.cos())
}

/// Fraction along a round trip of `2 n` samples: 0 → 1 over the first n samples, 1 → 0 over the next n.
/// Sample 2n would equal sample 0, so the round trip is cyclic by construction.
pub fn round_trip_fraction(k: usize, n: usize) -> f64 {
    let k = k % (2 * n);
    if k <= n {
        k as f64 / n as f64
    } else {
        (2 * n - k) as f64 / n as f64
    }
}

/// The Cartesian targets of one period of a round trip over `point(s)`.
pub fn round_trip_targets(point: impl Fn(f64) -> Vector3<f64>, n: usize) -> Vec<Vector3<f64>> {
    (0..2 * n)
        .map(|k| point(round_trip_fraction(k, n)))
        .collect()
}

/// Plans joint angles for Cartesian targets by IK, seeded with and pulled towards `initial_rad`
/// (the null-space objective keeps q a function of the target point, so the path is cyclic whenever
/// the Cartesian path is). The result is checked against the joint limits.
pub fn plan_cartesian(
    targets: &[Vector3<f64>],
    initial_rad: [f64; JOINTS],
    sample_period_s: f64,
) -> Result<JointPath, PathError> {
    let objective = NullSpaceObjective {
        preferred_rad: initial_rad,
        limit_margin: 0.1,
        limit_weight: 3.0,
    };
    let settings = IkSettings::default();
    let mut seed = initial_rad;
    let mut samples = Vec::with_capacity(targets.len());
    for (sample, target) in targets.iter().enumerate() {
        let solution = solve_point(target, &seed, &objective, &settings);
        if solution.residual_m > IK_TOLERANCE_M || solution.q_rad.iter().any(|q| !q.is_finite()) {
            return Err(PathError::Unreachable {
                sample,
                residual_m: solution.residual_m,
            });
        }
        seed = solution.q_rad;
        samples.push(solution.q_rad);
    }
    let path = JointPath {
        sample_period_s,
        samples,
    };
    path.check_joint_limits()?;
    Ok(path)
}

/// Rehabilitation trajectory 1 (Table 7) as a round trip: the line out (k = 0..n) and back, n = 1500,
/// 2n samples per period (30 s at Ts = 0.01 s), planned from the Table 9 initial state.
pub fn rehabilitation_1(sample_period_s: f64) -> Result<JointPath, PathError> {
    let targets = round_trip_targets(rehabilitation_1_point, SAMPLES_PER_LEG);
    plan_cartesian(
        &targets,
        deg_to_rad(&REHABILITATION_1_INITIAL_DEG),
        sample_period_s,
    )
}

/// Rehabilitation trajectory 2 (Table 8), a closed circle, as a round trip: once round the circle
/// forward (k = 0..n) and once backward (the same points in reverse order), n = 1500, 2n samples per
/// period. Going back instead of round twice makes both trajectories the same kind of motion
/// (out-and-back, 30 s) and ends each trial with the same velocity as it starts (zero-crossing symmetric).
/// Planned from the Table 8 initial state.
pub fn rehabilitation_2(sample_period_s: f64) -> Result<JointPath, PathError> {
    let targets = round_trip_targets(rehabilitation_2_point, SAMPLES_PER_LEG);
    plan_cartesian(
        &targets,
        deg_to_rad(&REHABILITATION_2_INITIAL_DEG),
        sample_period_s,
    )
}

/// Number of samples of one sine period: round(1/(f Ts)). The sine is then generated with the exact
/// frequency 1/(N Ts) so that it is periodic in samples (0.066 Hz at 0.01 s: N = 1515, f = 0.066007 Hz).
pub fn sine_period_samples(frequency_hz: f64, sample_period_s: f64) -> usize {
    (1.0 / (frequency_hz * sample_period_s)).round().max(2.0) as usize
}

/// The single-axis sine of section 3.1: q_axis = offset − amplitude·cos(2πk/N), the other joints held at
/// `hold_rad`. The phase starts the sine at its minimum, at rest, so a plant settled at the first sample
/// starts without a jump in velocity. `axis` is 1-based.
pub fn sine(
    axis: usize,
    frequency_hz: f64,
    amplitude_rad: f64,
    offset_rad: f64,
    hold_rad: [f64; JOINTS],
    sample_period_s: f64,
) -> Result<JointPath, PathError> {
    if !(1..=JOINTS).contains(&axis) {
        return Err(PathError::Parameter(format!(
            "sine axis {axis} is not 1..4"
        )));
    }
    if !(frequency_hz > 0.0 && sample_period_s > 0.0) {
        return Err(PathError::Parameter(format!(
            "sine frequency {frequency_hz} Hz must be > 0"
        )));
    }
    let n = sine_period_samples(frequency_hz, sample_period_s);
    let samples = (0..n)
        .map(|k| {
            let mut q = hold_rad;
            let phase = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            q[axis - 1] = offset_rad - amplitude_rad * phase.cos();
            q
        })
        .collect();
    let path = JointPath {
        sample_period_s,
        samples,
    };
    path.check_joint_limits()?;
    Ok(path)
}

/// Parses a path from CSV text. Format:
///
/// * blank lines and lines starting with `#` are ignored;
/// * the first other line is the header and chooses the kind of path:
///   `q1_deg,q2_deg,q3_deg,q4_deg` (joint angles, degrees) or `x_m,y_m,z_m` (tip position in the
///   world frame of pam-kinematics, metres; planned by the same IK as the rehabilitation trajectories,
///   seeded with and pulled towards `ik_initial_rad`);
/// * every following line holds one sample; the rows are one period, replayed cyclically as they are
///   (write the return leg into the file if you want a round trip).
///
/// `file` names the source in error messages; line numbers are 1-based lines of the text.
pub fn parse_csv(
    text: &str,
    file: &str,
    ik_initial_rad: [f64; JOINTS],
    sample_period_s: f64,
) -> Result<JointPath, PathError> {
    let csv_error = |line: usize, message: String| PathError::Csv {
        file: file.to_owned(),
        line,
        message,
    };
    let mut header: Option<(usize, bool)> = None; // (columns, cartesian)
    let mut rows: Vec<(usize, Vec<f64>)> = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = trimmed.split(',').map(str::trim).collect();
        match header {
            None => {
                let names: Vec<String> = fields.iter().map(|f| f.to_ascii_lowercase()).collect();
                if names == ["q1_deg", "q2_deg", "q3_deg", "q4_deg"] {
                    header = Some((4, false));
                } else if names == ["x_m", "y_m", "z_m"] {
                    header = Some((3, true));
                } else {
                    // The line itself is not echoed: the file may be anything (issue 9 item 12: naming
                    // /etc/passwd printed its first line).
                    return Err(csv_error(
                        line,
                        format!(
                            "the first line that is not blank or a # comment is not a header: expected `q1_deg,q2_deg,q3_deg,q4_deg` or `x_m,y_m,z_m`, found {} comma-separated field(s)",
                            fields.len()
                        ),
                    ));
                }
            }
            Some((columns, _)) => {
                if fields.len() != columns {
                    return Err(csv_error(
                        line,
                        format!("expected {columns} columns, found {}", fields.len()),
                    ));
                }
                let mut values = Vec::with_capacity(columns);
                for (column, field) in fields.iter().enumerate() {
                    let value: f64 = field.parse().map_err(|_| {
                        csv_error(
                            line,
                            format!(
                                "column {}: `{}` is not a number",
                                column + 1,
                                excerpt(field)
                            ),
                        )
                    })?;
                    if !value.is_finite() {
                        return Err(csv_error(
                            line,
                            format!("column {}: `{field}` is not finite", column + 1),
                        ));
                    }
                    values.push(value);
                }
                if rows.len() == crate::config::MAX_TRIAL_SAMPLES {
                    return Err(csv_error(
                        line,
                        format!(
                            "more than {} samples: a trial may hold at most {} samples",
                            crate::config::MAX_TRIAL_SAMPLES,
                            crate::config::MAX_TRIAL_SAMPLES
                        ),
                    ));
                }
                rows.push((line, values));
            }
        }
    }
    let Some((_, cartesian)) = header else {
        return Err(csv_error(
            text.lines().count().max(1),
            "no header line".to_owned(),
        ));
    };
    if rows.is_empty() {
        return Err(csv_error(
            text.lines().count().max(1),
            "no data rows after the header".to_owned(),
        ));
    }
    let path = if cartesian {
        let targets: Vec<Vector3<f64>> = rows
            .iter()
            .map(|(_, v)| Vector3::new(v[0], v[1], v[2]))
            .collect();
        plan_cartesian(&targets, ik_initial_rad, sample_period_s)
    } else {
        let samples = rows
            .iter()
            .map(|(_, v)| deg_to_rad(&[v[0], v[1], v[2], v[3]]))
            .collect();
        let path = JointPath {
            sample_period_s,
            samples,
        };
        path.check_joint_limits().map(|()| path)
    };
    // Name the file line of the offending sample, not only its index.
    path.map_err(|error| match error {
        PathError::JointLimit { sample, joint, angle_deg, limit_deg, bound } => csv_error(
            rows[sample].0,
            format!("sample {sample}: joint {joint} at {angle_deg:.3}° is past its {bound} limit {limit_deg}° (Table 1)"),
        ),
        PathError::Unreachable { sample, residual_m } => csv_error(
            rows[sample].0,
            format!("sample {sample}: inverse kinematics misses the target by {residual_m:.3e} m (unreachable point?)"),
        ),
        other => other,
    })
}

/// At most 24 characters of a field, for a message.
fn excerpt(field: &str) -> String {
    if field.chars().count() > 24 {
        format!("{}...", field.chars().take(24).collect::<String>())
    } else {
        field.to_owned()
    }
}

/// What kind of file system object a non-regular file is, for a message.
fn file_kind(file_type: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if file_type.is_fifo() {
            return "a FIFO";
        }
        if file_type.is_char_device() {
            return "a character device";
        }
        if file_type.is_block_device() {
            return "a block device";
        }
        if file_type.is_socket() {
            return "a socket";
        }
    }
    if file_type.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// Reads and parses a CSV path file (see [`parse_csv`]). The file must be a regular file of at most
/// [`MAX_TRAJECTORY_FILE_BYTES`]: FIFOs and devices are refused before they are opened, so nothing
/// blocks or reads without end.
pub fn read_csv(
    path: &Path,
    ik_initial_rad: [f64; JOINTS],
    sample_period_s: f64,
) -> Result<JointPath, PathError> {
    use std::io::Read;
    let file = path.display().to_string();
    let io = |message: String| PathError::Io {
        file: file.clone(),
        message,
    };
    let check = |meta: &std::fs::Metadata| {
        if !meta.is_file() {
            return Err(io(format!(
                "is {}; a trajectory file must be a regular file",
                file_kind(meta.file_type())
            )));
        }
        if meta.len() > MAX_TRAJECTORY_FILE_BYTES {
            return Err(io(format!(
                "is {} bytes; a trajectory file may hold at most {MAX_TRAJECTORY_FILE_BYTES} bytes",
                meta.len()
            )));
        }
        Ok(())
    };
    check(&std::fs::metadata(path).map_err(|e| io(e.to_string()))?)?;
    let handle = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
    // The object opened is the one checked (not swapped for a FIFO in between).
    check(&handle.metadata().map_err(|e| io(e.to_string()))?)?;
    let mut bytes = Vec::new();
    handle
        .take(MAX_TRAJECTORY_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io(e.to_string()))?;
    if bytes.len() as u64 > MAX_TRAJECTORY_FILE_BYTES {
        return Err(io(format!(
            "grew beyond {MAX_TRAJECTORY_FILE_BYTES} bytes while it was read"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        io(format!(
            "is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })?;
    parse_csv(&text, &file, ik_initial_rad, sample_period_s)
}

/// Tip positions of a joint path (forward kinematics of every sample), m.
pub fn tip_path(path: &JointPath) -> Vec<Vector3<f64>> {
    path.samples.iter().map(forward_kinematics).collect()
}
