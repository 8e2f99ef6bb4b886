//! Metrics of the torso's motion: speed, path, attitude and vertical oscillation.
//!
//! All functions expect a validated, non-empty trace ([`Trace::validate`]); on an empty one they return NaN
//! (or `None`). "Along" and "lateral" are coordinates in the start-heading frame ([`Trace::start_frame`]).

use crate::stats::{detrend_linear, mean, moving_average, std_pop};
use crate::trace::Trace;

/// Mean forward speed over the whole episode, start from rest included [m/s].
pub fn mean_speed_mps(trace: &Trace) -> f64 {
    mean(&column(trace, |r| r.speed))
}

/// |mean speed − v_target| [m/s].
pub fn speed_error_mps(trace: &Trace) -> f64 {
    (mean_speed_mps(trace) - trace.v_target).abs()
}

/// First time [s] at which the speed enters v_target ± `band` and then stays inside for `hold_s`; `None` if it
/// never does (including when the episode ends before `hold_s` has passed). The speed is first smoothed with a
/// centred moving average `smoothing_s` wide (0 = raw). A hold is satisfied when the samples from the entry up to
/// at least `hold_s − dt/2` later are all inside.
pub fn time_to_target_s(trace: &Trace, band: f64, hold_s: f64, smoothing_s: f64) -> Option<f64> {
    let window = (smoothing_s / trace.dt).round() as usize;
    let speed = moving_average(&column(trace, |r| r.speed), window);
    let mut entry: Option<f64> = None;
    for (row, v) in trace.rows.iter().zip(speed) {
        if (v - trace.v_target).abs() <= band {
            let start = *entry.get_or_insert(row.t);
            if row.t - start >= hold_s - 0.5 * trace.dt {
                return Some(start);
            }
        } else {
            entry = None;
        }
    }
    None
}

/// Largest |lateral offset| of the torso from the start line [m].
pub fn lateral_deviation_max_m(trace: &Trace) -> f64 {
    let Some(frame) = trace.start_frame() else { return f64::NAN };
    trace.rows.iter().map(|r| frame.to_local([r.pos[0], r.pos[1]])[1].abs()).fold(0.0, f64::max)
}

/// Net progress of the torso along the start heading, last row minus first [m]. (Not the path length: the
/// stepping sway would inflate that, and this is what the mean speed integrates to.)
pub fn distance_m(trace: &Trace) -> f64 {
    match (trace.start_frame(), trace.rows.last()) {
        (Some(frame), Some(last)) => frame.to_local([last.pos[0], last.pos[1]])[0],
        _ => f64::NAN,
    }
}

/// Along-heading distance from the start at which the torso first strays more than `lateral_m` from the start
/// line [m], `None` if it never does. The paper reports this as where the pit (x ≈ 22 cm) or hill (x ≈ 30 cm)
/// was "detected".
pub fn evasion_onset_m(trace: &Trace, lateral_m: f64) -> Option<f64> {
    let frame = trace.start_frame()?;
    trace
        .rows
        .iter()
        .map(|r| frame.to_local([r.pos[0], r.pos[1]]))
        .find(|p| p[1].abs() > lateral_m)
        .map(|p| p[0])
}

/// Standard deviation of the roll angle about its mean [rad] (population form, see [`crate::stats`]).
pub fn roll_std_rad(trace: &Trace) -> f64 {
    std_pop(&column(trace, |r| r.rpy[0]))
}

/// Standard deviation of the pitch angle about its mean [rad].
pub fn pitch_std_rad(trace: &Trace) -> f64 {
    std_pop(&column(trace, |r| r.rpy[1]))
}

/// Standard deviation of the torso's height above the ground under it, `z − ground_z`, about its least-squares
/// line in time [mm].
///
/// Height above ground rather than world z: on the pit and hill maps the world z follows the terrain's large
/// shape (metres of relief), which is not oscillation of the body; the linear trend then removes a slow sinking
/// or rising of the posture. The cost: relief smaller than the leg span directly under the torso point shows up
/// in it although the body, carried by six feet, does not follow it.
pub fn vertical_std_mm(trace: &Trace) -> f64 {
    let t = column(trace, |r| r.t);
    let h = column(trace, |r| r.pos[2] - r.ground_z);
    1000.0 * std_pop(&detrend_linear(&t, &h))
}

/// Standard deviation of the torso's vertical acceleration about its mean [m/s²].
pub fn vertical_acc_std_mps2(trace: &Trace) -> f64 {
    std_pop(&column(trace, |r| r.vert_acc))
}

/// 1 if the episode ended in a fall, else 0.
pub fn falls(trace: &Trace) -> u32 {
    u32::from(trace.fell)
}

fn column(trace: &Trace, f: impl Fn(&crate::trace::TraceRow) -> f64) -> Vec<f64> {
    trace.rows.iter().map(f).collect()
}
