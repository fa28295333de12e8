#include "sequence.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ladderflow::sim {

namespace {

double rad(double deg) { return deg * M_PI / 180.0; }

// The look away's angle at `time_s`: half-cosine turns so that the head
// starts and stops turning smoothly, with the hold between them.
double away_yaw_deg(const SequenceSpec& q, double time_s) {
  const double s = time_s - q.away_start_s, turn = q.away_turn_s, hold = q.away_hold_s;
  if (q.away_deg == 0 || s <= 0 || s >= 2 * turn + hold) return 0.0;
  if (s < turn) return q.away_deg * 0.5 * (1 - std::cos(M_PI * s / turn));
  if (s <= turn + hold) return q.away_deg;
  return q.away_deg * 0.5 * (1 + std::cos(M_PI * (s - turn - hold) / turn));
}

double wave(double amplitude, double hz, double time_s) {
  return amplitude == 0 ? 0.0 : amplitude * std::sin(2 * M_PI * hz * time_s);
}

}  // namespace

SensorSpec sequence_sensor(const Scene& scene, double time_s) {
  SensorSpec s = scene.sensor;
  if (!scene.sequence) return s;
  const SequenceSpec& q = *scene.sequence;
  const double duration = (q.frames - 1) / q.rate_hz;
  // Share of the way to the last frame's end position and yaw.
  const double along = duration > 0 ? time_s / duration : 0.0;
  // `+ 0.0` turns -0 into 0, so the truth never prints a negative zero.
  if (q.walk_to_end) {
    s.x_m = scene.sensor.x_m + q.end_x_m * along + 0.0;
    s.y_m = scene.sensor.y_m + q.end_y_m * along + 0.0;
  } else if (q.speed_m_s > 0) {
    const double heading = rad(q.heading_deg.value_or(scene.sensor.yaw_deg));
    s.x_m = scene.sensor.x_m + q.speed_m_s * time_s * std::cos(heading) + 0.0;
    s.y_m = scene.sensor.y_m + q.speed_m_s * time_s * std::sin(heading) + 0.0;
  }
  const double turn = q.end_yaw_deg ? (*q.end_yaw_deg - scene.sensor.yaw_deg) * along : q.yaw_rate_deg_s * time_s;
  s.yaw_deg = scene.sensor.yaw_deg + turn + away_yaw_deg(q, time_s);
  s.pitch_deg = scene.sensor.pitch_deg + wave(q.sway_pitch_deg, q.sway_pitch_hz, time_s);
  s.roll_deg = scene.sensor.roll_deg + wave(q.sway_roll_deg, q.sway_roll_hz, time_s);
  s.height_m = scene.sensor.height_m + wave(q.bob_m, q.bob_hz, time_s);
  return s;
}

Scene sequence_frame(const Scene& scene, int frame) {
  if (!scene.sequence) throw std::logic_error("sequence_frame: the scene has no sequence");
  const SequenceSpec& q = *scene.sequence;
  if (frame < 0 || frame >= q.frames) throw std::out_of_range("sequence_frame: no frame " + std::to_string(frame));
  Scene out = scene;
  out.sensor = sequence_sensor(scene, frame / q.rate_hz);
  out.seed = frame_seed(scene.seed, frame);
  out.name = frame_name(scene.name, frame, q.frames);
  out.sequence.reset();
  return out;
}

std::string frame_name(const std::string& sequence_name, int frame, int frames) {
  int digits = 3;
  for (int last = frames - 1; last >= 1000; last /= 10) ++digits;
  char text[32];
  std::snprintf(text, sizeof(text), "_f%0*d", digits, frame);
  return sequence_name + text;
}

std::uint64_t frame_seed(std::uint64_t scene_seed, int frame) {
  if (frame == 0) return scene_seed;
  // SplitMix64's finaliser: neighbouring scene seeds (the random sets
  // number theirs in a row) and neighbouring frames get unrelated streams,
  // where seed + frame would replay one scene's noise in the next.
  std::uint64_t z = scene_seed + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(frame);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace ladderflow::sim
