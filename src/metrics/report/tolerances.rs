//! Pass/fail thresholds of the report and of the warnings it raises, each from
//! `avatars-animation.md` §5 unless said otherwise.

/// A hand part within this distance (m) of its target passes the location check (§5 item 4).
pub const LOCATION_TOLERANCE: f32 = 0.010;
/// Touch passes for a skin gap of −3 mm … +5 mm (§5 item 5).
pub const TOUCH_BAND: (f32, f32) = (-0.003, 0.005);
/// "Close" passes for a gap of 5 mm … 30 mm (§5 item 5).
pub const CLOSE_BAND: (f32, f32) = (0.005, 0.030);
/// A target whose wanted gap is at most this (m) is a touch; the avatar's touch gap is 0.
pub const TOUCH_MAX_WANTED: f32 = TOUCH_BAND.1;
/// A target whose wanted gap is at most this (m) but more than a touch is "close"; beyond
/// it the target has no contact to check (the avatar's "unspecified" gap is 97 mm).
pub const CLOSE_MAX_WANTED: f32 = CLOSE_BAND.1;
/// A target whose position lies farther than this (m) from the skin is a place in signing
/// space, not a contact, whatever its wanted gap: the far end of the "close" band.
pub const CONTACT_TARGET_MAX_GAP: f32 = CLOSE_BAND.1;
/// Palm and extended-finger directions within this angle of the notated ones pass: half of
/// HamNoSys's 45° quantisation (§5 item 6).
pub const ORIENTATION_TOLERANCE: f32 = 22.5 * std::f32::consts::PI / 180.0;
/// Joint-limit excess above this is a warning: the §5 item 8 CI gate, max e ≤ 2°.
pub const LIMIT_TOLERANCE: f32 = 2.0 * std::f32::consts::PI / 180.0;
/// Frames whose joint-limit excess is above this are counted (§5 item 8 reports e > 1°).
pub const LIMIT_COUNT_THRESHOLD: f32 = 1.0 * std::f32::consts::PI / 180.0;
/// Penetration deeper than this (m) is a warning, and frames above it are counted (§5 item 9).
pub const PENETRATION_TOLERANCE: f32 = 0.005;
/// A hand's contact with the head, torso or other hand within this time (s) of one of its
/// notated touch/close moments is scripted and judged by the contact check instead
/// (§5 item 9): one posture change, 0.3 s (SignON realizer default, §3.7), covers the
/// approach and the departure.
pub const SCRIPTED_CONTACT_WINDOW: f32 = 0.3;
/// A hand path whose excursion within a sign or movement is below this (m) is a hold or
/// ambient sway: its jerk is noise divided by a tiny amplitude, so no LDLJ is reported
/// (a finger's breadth, my choice).
pub const MIN_SMOOTHNESS_EXCURSION: f32 = 0.01;
