//! The playhead of the preview: where in the animation it is, whether it plays, loops, and
//! how fast. Pure state, no egui: the transport bar and the keyboard drive it, and every
//! frame advances it by the time that passed.

/// Slowest playback speed the transport offers: a quarter of real time, slow enough to
/// follow each finger of a handshape change.
pub const MIN_SPEED: f32 = 0.25;
/// Fastest playback speed: twice real time, for skimming a sequence.
pub const MAX_SPEED: f32 = 2.0;
/// How long a looping animation holds its last frame before starting again (s): half a
/// second lets the viewer see where the sign ends before the hands jump back to rest.
pub const LOOP_HOLD: f32 = 0.5;
/// Longest frame interval the playhead advances by at once (s): after a stall (a dialog, a
/// file being read) the animation continues instead of jumping ahead, while a slow renderer
/// down to 4 frames per second still plays in real time.
pub const MAX_STEP: f32 = 0.25;

/// Play state of the preview.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transport {
    time: f32,
    playing: bool,
    looping: bool,
    speed: f32,
    /// Time spent holding the last frame before a loop restarts (s).
    held: f32,
}

impl Default for Transport {
    /// Playing and looping at real time from the start: an edited sign is seen at once.
    fn default() -> Self {
        Transport {
            time: 0.0,
            playing: true,
            looping: true,
            speed: 1.0,
            held: 0.0,
        }
    }
}

impl Transport {
    /// The playhead (s).
    pub fn time(&self) -> f32 {
        self.time
    }

    /// True while playing.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// True when playback starts again at the end.
    pub fn is_looping(&self) -> bool {
        self.looping
    }

    /// Playback speed, a multiple of real time within [`MIN_SPEED`]..=[`MAX_SPEED`].
    pub fn speed(&self) -> f32 {
        self.speed
    }

    /// Sets the playback speed (clamped to [`MIN_SPEED`]..=[`MAX_SPEED`]; NaN is ignored).
    pub fn set_speed(&mut self, speed: f32) {
        if !speed.is_nan() {
            self.speed = speed.clamp(MIN_SPEED, MAX_SPEED);
        }
    }

    /// Switches looping on or off.
    pub fn set_looping(&mut self, looping: bool) {
        self.looping = looping;
    }

    /// Play or pause. Playing from the end of an animation of `duration` seconds starts it
    /// again from the beginning.
    pub fn toggle_play(&mut self, duration: f32) {
        if self.playing {
            self.playing = false;
        } else {
            if self.time >= duration {
                self.time = 0.0;
            }
            self.held = 0.0;
            self.playing = true;
        }
    }

    /// Stops playing; the playhead stays where it is.
    pub fn pause(&mut self) {
        self.playing = false;
    }

    /// Pauses and puts the playhead at `time`, clamped to `0..=duration`.
    pub fn seek(&mut self, time: f32, duration: f32) {
        self.playing = false;
        self.held = 0.0;
        self.time = clamp_time(time, duration);
    }

    /// Puts the playhead at `time` (not negative) without changing whether it plays: a
    /// newly chosen sign starts from its beginning.
    pub fn seek_keeping_play(&mut self, time: f32) {
        self.held = 0.0;
        self.time = if time.is_nan() { 0.0 } else { time.max(0.0) };
    }

    /// Pauses and moves the playhead by `frames` frames (negative: back) from the frame
    /// nearest to it, at `fps` frames per second, within `0..=duration`.
    pub fn step(&mut self, frames: i32, fps: f32, duration: f32) {
        let frame = (self.time * fps).round() + frames as f32;
        self.seek(frame / fps, duration);
    }

    /// Keeps the playhead inside a new animation of `duration` seconds (after an edit).
    pub fn fit(&mut self, duration: f32) {
        self.time = clamp_time(self.time, duration);
    }

    /// Advances a playing playhead by `elapsed` seconds of real time (at most
    /// [`MAX_STEP`]) through an animation of `duration` seconds: at the end it stops, or,
    /// when looping, holds the last frame for [`LOOP_HOLD`] and starts again.
    pub fn advance(&mut self, elapsed: f32, duration: f32) {
        if !self.playing || elapsed.is_nan() || elapsed <= 0.0 {
            return;
        }
        let step = elapsed.min(MAX_STEP) * self.speed;
        if self.time < duration {
            self.time = (self.time + step).min(duration);
            return;
        }
        if !self.looping {
            self.time = duration;
            self.playing = false;
            return;
        }
        self.held += step;
        if self.held >= LOOP_HOLD {
            self.held = 0.0;
            self.time = 0.0;
        }
    }
}

fn clamp_time(time: f32, duration: f32) -> f32 {
    if time.is_nan() {
        0.0
    } else {
        time.clamp(0.0, duration.max(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn playing_advances_at_the_chosen_speed_and_stops_at_the_end_without_loop() {
        let mut transport = Transport::default();
        transport.set_looping(false);
        transport.set_speed(0.5);
        transport.advance(0.08, 1.0);
        assert!((transport.time() - 0.04).abs() < 1e-6);
        for _ in 0..100 {
            transport.advance(0.05, 1.0);
        }
        assert_eq!(transport.time(), 1.0);
        assert!(!transport.is_playing());
        transport.toggle_play(1.0);
        assert_eq!(transport.time(), 0.0, "play at the end starts again");
    }

    #[test]
    fn looping_holds_the_last_frame_then_restarts() {
        let mut transport = Transport::default();
        transport.advance(0.1, 0.1);
        assert_eq!(transport.time(), 0.1);
        transport.advance(LOOP_HOLD * 0.5, 0.1);
        assert_eq!(transport.time(), 0.1, "still holding");
        transport.advance(0.1, 0.1);
        for _ in 0..10 {
            transport.advance(0.1, 0.1);
            if transport.time() == 0.0 {
                break;
            }
        }
        assert_eq!(transport.time(), 0.0);
        assert!(transport.is_playing());
    }

    #[test]
    fn speed_is_clamped_and_a_stall_does_not_jump() {
        let mut transport = Transport::default();
        transport.set_speed(10.0);
        assert_eq!(transport.speed(), MAX_SPEED);
        transport.set_speed(0.0);
        assert_eq!(transport.speed(), MIN_SPEED);
        transport.set_speed(f32::NAN);
        assert_eq!(transport.speed(), MIN_SPEED);
        transport.set_speed(1.0);
        transport.advance(5.0, 10.0);
        assert!((transport.time() - MAX_STEP).abs() < 1e-6);
    }

    #[test]
    fn stepping_pauses_and_moves_by_whole_frames_within_the_animation() {
        let mut transport = Transport::default();
        transport.step(1, 25.0, 1.0);
        assert!(!transport.is_playing());
        assert!((transport.time() - 0.04).abs() < 1e-6);
        transport.step(-5, 25.0, 1.0);
        assert_eq!(transport.time(), 0.0);
        transport.seek(0.99, 1.0);
        transport.step(3, 25.0, 1.0);
        assert_eq!(transport.time(), 1.0);
        transport.seek(f32::NAN, 1.0);
        assert_eq!(transport.time(), 0.0);
    }

    #[test]
    fn a_shorter_animation_pulls_the_playhead_in() {
        let mut transport = Transport::default();
        transport.seek(2.0, 3.0);
        transport.fit(1.5);
        assert_eq!(transport.time(), 1.5);
    }
}
