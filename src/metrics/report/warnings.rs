//! The report's findings as [`SynthWarning`]s, for the editor's problem list and the
//! command line: contacts missed, penetrations, joint-limit excess and orientations missed
//! beyond the [`tolerances`](super::tolerances).

use super::tolerances::{LIMIT_TOLERANCE, ORIENTATION_TOLERANCE, PENETRATION_TOLERANCE};
use super::{MetricsReport, targets::TargetMetrics};
use crate::avatar::Side;
use crate::synth::{SynthWarning, WarningKind};

impl MetricsReport {
    /// One warning per target whose contact or orientation fails, and per (sign, joint) and
    /// (sign, body pair) beyond tolerance, in sign order then time order.
    pub fn warnings(&self) -> Vec<SynthWarning> {
        let mut out: Vec<SynthWarning> = Vec::new();
        for target in &self.targets {
            contact_warning(target, &mut out);
            orientation_warning(target, &mut out);
        }
        for limit in &self.limits {
            let excess = limit.peak.summary.max;
            if excess > LIMIT_TOLERANCE {
                out.push(SynthWarning {
                    sign: limit.sign,
                    span: None,
                    time: Some(limit.peak.time),
                    kind: WarningKind::JointLimit,
                    message: format!(
                        "{} goes {:.1}° beyond its range at {:.2} s ({} frames over 1°)",
                        limit.joint_name,
                        excess.to_degrees(),
                        limit.peak.time,
                        limit.peak.summary.samples_over
                    ),
                });
            }
        }
        for penetration in &self.penetrations {
            let depth = penetration.peak.summary.max;
            if depth > PENETRATION_TOLERANCE {
                out.push(SynthWarning {
                    sign: penetration.sign,
                    span: None,
                    time: Some(penetration.peak.time),
                    kind: WarningKind::Penetration,
                    message: format!(
                        "{} pass {:.1} mm into each other at {:.2} s",
                        capitalised(&penetration.pair.describe()),
                        depth * 1e3,
                        penetration.peak.time
                    ),
                });
            }
        }
        out.sort_by(|a, b| {
            a.sign
                .cmp(&b.sign)
                .then(a.time.unwrap_or(0.0).total_cmp(&b.time.unwrap_or(0.0)))
        });
        out
    }
}

fn contact_warning(target: &TargetMetrics, out: &mut Vec<SynthWarning>) {
    let Some(contact) = &target.contact else {
        return;
    };
    if contact.miss <= 0.0 {
        return;
    }
    let (low, high) = contact.kind.band();
    let state = if contact.gap < 0.0 {
        format!("{:.1} mm inside the {}", -contact.gap * 1e3, contact.part)
    } else {
        format!("{:.1} mm from the {}", contact.gap * 1e3, contact.part)
    };
    // Where the miss is the target's own (resolved off the skin), say so: the hand did what
    // it was asked, the location resolution did not.
    let aim = if contact.aimed_off_skin() {
        let side = if contact.target_gap < 0.0 {
            "inside"
        } else {
            "off"
        };
        format!(
            " (the target itself lies {:.1} mm {side} the skin)",
            contact.target_gap.abs() * 1e3
        )
    } else {
        String::new()
    };
    out.push(SynthWarning {
        sign: target.sign,
        span: None,
        time: Some(target.time),
        kind: WarningKind::ContactMissed,
        message: format!(
            "{} ({} hand) at {:.2} s: the hand is {state}; {} wants {:.0}…{:.0} mm{aim}",
            target.label,
            side_name(target.side),
            target.time,
            contact.kind.as_str(),
            low * 1e3,
            high * 1e3
        ),
    });
}

fn orientation_warning(target: &TargetMetrics, out: &mut Vec<SynthWarning>) {
    let over = |e: Option<f32>| e.filter(|&e| e > ORIENTATION_TOLERANCE);
    let mut parts = Vec::new();
    if let Some(e) = over(target.finger_error) {
        parts.push(format!("extended fingers {:.0}°", e.to_degrees()));
    }
    if let Some(e) = over(target.palm_error) {
        parts.push(format!("palm {:.0}°", e.to_degrees()));
    }
    if parts.is_empty() {
        return;
    }
    out.push(SynthWarning {
        sign: target.sign,
        span: None,
        time: Some(target.time),
        kind: WarningKind::OrientationMissed,
        message: format!(
            "{} ({} hand) at {:.2} s: {} off the notated direction (tolerance {:.1}°)",
            target.label,
            side_name(target.side),
            target.time,
            parts.join(" and "),
            ORIENTATION_TOLERANCE.to_degrees()
        ),
    });
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Left => "left",
        Side::Right => "right",
    }
}

fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_uppercase().chain(chars).collect()
    })
}
