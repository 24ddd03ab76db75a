#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "apps/motion_supervisor.hpp"

using namespace aw::apps;
using aw::platform::Pose;

namespace {

Pose lowered() {
  Pose p;
  p.p_w_m.z() = 0.05;  // 5 cm below neutral (z down)
  return p;
}

double distance(const Pose& a, const Pose& b) {
  return (a.p_w_m - b.p_w_m).norm() + std::abs(a.roll_rad - b.roll_rad) +
         std::abs(a.pitch_rad - b.pitch_rad) + std::abs(a.yaw_rad - b.yaw_rad);
}

// Steps the supervisor `frames` times on `cue` from the pose `start`: where it ends, and
// its largest step from one frame to the next.
struct Path {
  Pose last;
  double max_step = 0.0;
};
Path walk(MotionSupervisor& m, const Pose& cue, double dt, int frames, const Pose& start) {
  Path path{start};
  for (int i = 0; i < frames; ++i) {
    const Pose p = m.step(cue, dt);
    path.max_step = std::max(path.max_step, distance(p, path.last));
    path.last = p;
  }
  return path;
}

}  // namespace

TEST_CASE("engage rises from park to the cue without a jump, then follows the cue") {
  MotionSupervisor m(lowered(), {3.0, 3.0, 2.0});
  const double dt = 0.025;
  Pose cue;
  cue.pitch_rad = 0.02;
  CHECK(distance(m.step(cue, dt), lowered()) == 0.0);  // parked: ignores the cue
  m.engage();
  const Path rise = walk(m, cue, dt, 200, lowered());
  CHECK(m.state() == MotionState::running);
  CHECK(distance(rise.last, cue) < 1e-12);
  // Heave first out of the park: its 5 cm over the first 1.5 s, the pitch's 0.02 rad over
  // the 3 s, each at the smooth-step's peak speed of 1.875 times the mean.
  CHECK(rise.max_step < 1.875 * (0.05 / 1.5 + 0.02 / 3.0) * dt * 1.01);
  double z_at_half = 0.0, pitch_at_half = 0.0;
  MotionSupervisor again(lowered(), {3.0, 3.0, 2.0});
  again.engage();
  for (int i = 0; i < 60; ++i) {
    const Pose p = again.step(cue, dt);
    z_at_half = p.p_w_m.z();
    pitch_at_half = p.pitch_rad;
  }
  CHECK(std::abs(z_at_half) < 1e-12);                                    // risen at half time
  CHECK(pitch_at_half == doctest::Approx(0.01).epsilon(1e-9).scale(0));  // half-way tilted
}

TEST_CASE("a rise into an accelerating cue starts from rest and takes the cue up with s(4u)") {
  // The cue stands still until the engage, then accelerates in surge at a = 0.1 m/s^2:
  // x(t) = a t^2 / 2. The rise is P = B + (1 - s)(A - B0 + (v0 - vB0) g) - (1 - s(4u)) R,
  // with the park pose A and the cue at rest then (v0 = vB0 = 0, B0 = 0 in surge), so
  // in surge P = s(4u) a t^2 / 2: no acceleration at first (s and its first two
  // derivatives are zero at u = 0), the cue itself from a quarter of the rise on. Taking
  // the cue whole from the start, P = a t^2 / 2 + (1 - s)(A - B0), the platform
  // accelerated at a from the first frame.
  const double dt = 0.025, a = 0.1, T = 3.0;
  MotionSupervisor m(lowered(), {T, 3.0, 2.0});
  const Pose rest;
  for (int i = 0; i < 4; ++i) m.step(rest, dt);  // parked, the cue seen at rest
  m.engage();
  std::vector<double> x{0.0};
  const auto cue_at = [&](int k) {
    Pose c;
    c.p_w_m.x() = 0.5 * a * (k * dt) * (k * dt);
    return c;
  };
  for (int k = 1; k <= 120; ++k) {
    const Pose p = m.step(cue_at(k), dt);
    x.push_back(p.p_w_m.x());
    const double u = std::min(4.0 * k * dt / T, 1.0);
    const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    CHECK(p.p_w_m.x() == doctest::Approx(s * cue_at(k).p_w_m.x()).epsilon(1e-9).scale(0));
  }
  const auto accel = [&](std::size_t k) { return (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (dt * dt); };
  for (std::size_t k = 1; k <= 3; ++k) CHECK(std::abs(accel(k)) < 0.1 * a);
  CHECK(x.back() == doctest::Approx(cue_at(120).p_w_m.x()).epsilon(1e-12).scale(0));
  // On the cue at its own velocity, and on it from there (120 dt round to under 3 s).
  CHECK(m.step(cue_at(121), dt).p_w_m.x() == doctest::Approx(cue_at(121).p_w_m.x()));
  CHECK(m.state() == MotionState::running);
  CHECK(m.step(cue_at(122), dt).p_w_m.x() == cue_at(122).p_w_m.x());
}

TEST_CASE("a rise into a cue that turns back does not overshoot its swing") {
  // A surge cue X sin(w t), engaged at a zero crossing, at its full speed X w: the straight
  // line the cue was on leaves its swing after a radian. Rising from park over 3 s at
  // w = 2 rad/s, the platform's surge stays within 2 % of X (1.017 X: the offset's own
  // brake term); the line taken in over the whole rise carried it to 1.295 X.
  const double dt = 0.025, X = 0.02, w = 2.0;
  MotionSupervisor m(lowered(), {3.0, 3.0, 2.0});
  const auto cue_at = [&](int k) {
    Pose c;
    c.p_w_m.x() = X * std::sin(w * k * dt);
    return c;
  };
  m.step(cue_at(-1), dt);  // parked: the cue seen moving
  m.step(cue_at(0), dt);
  m.engage();
  double peak = 0.0;
  for (int k = 1; k <= 125; ++k) peak = std::max(peak, std::abs(m.step(cue_at(k), dt).p_w_m.x()));
  CHECK(m.state() == MotionState::running);
  CHECK(peak < 1.02 * X);
  CHECK(peak > X);  // it does reach the cue's swing
}

TEST_CASE("heave goes first out of the park pose and last into it") {
  // A park from a pose tilted at the workspace's edge: the tilt fades over the 3 s, the
  // heave waits for half of it, so the platform is not lowered while it is still tilted.
  const double dt = 0.025;
  MotionSupervisor m(lowered(), {0.5, 3.0, 2.0});
  m.engage();
  Pose cue;
  cue.roll_rad = 0.1;
  for (int i = 0; i < 40; ++i) m.step(cue, dt);
  REQUIRE(m.state() == MotionState::running);
  m.park();
  Pose p;
  for (int i = 0; i < 60; ++i) {
    p = m.step(cue, dt);
    CHECK(std::abs(p.p_w_m.z()) < 1e-12);  // still at the cue's heave
  }
  CHECK(p.roll_rad == doctest::Approx(0.05).epsilon(1e-9).scale(0));
  for (int i = 0; i < 61; ++i) p = m.step(cue, dt);  // 120 dt round to under 3 s
  CHECK(m.parked());
  CHECK(distance(p, lowered()) < 1e-12);
}

TEST_CASE("a move from rest to rest starts and ends without a step of acceleration") {
  // A wash-out from a cue at rest 4 cm aft to neutral over 2 s, at 32 Hz (a frame time
  // that adds up to 2 s exactly). A cubic smooth-step would start and end at its peak
  // acceleration, 6 * 0.04 / 4 = 60 mm/s^2; the quintic's is 60 u (1 - u) (1 - 2u) * 0.04
  // / 4, which grows from zero: a frame (u = 1/64) from either end it is 0.9375 * 0.04 / 4,
  // 16 % of its peak (the second difference over two frames reads it 5 % low).
  const double dt = 1.0 / 32.0;
  MotionSupervisor m(lowered(), {0.5, 3.0, 2.0});
  m.engage();
  Pose cue;
  cue.p_w_m.x() = 0.04;
  for (int i = 0; i < 40; ++i) m.step(cue, dt);
  REQUIRE(m.state() == MotionState::running);
  std::vector<double> x{m.step(cue, dt).p_w_m.x()};
  m.input_lost();
  for (int i = 0; i < 64 + 3; ++i) x.push_back(m.step(cue, dt).p_w_m.x());
  REQUIRE(x.size() == 68);  // where it began, 64 frames of the wash-out, three at neutral
  const auto accel = [&](std::size_t k) { return (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (dt * dt); };
  const double peak = 10.0 / std::sqrt(3.0) * 0.04 / 4.0;  // at u = (3 -+ sqrt 3) / 6
  double largest = 0.0;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) largest = std::max(largest, std::abs(accel(k)));
  CHECK(largest == doctest::Approx(peak).epsilon(0.01).scale(0));
  const double one_frame_in = 60.0 / 64.0 * 0.04 / 4.0;
  CHECK(std::abs(accel(1)) == doctest::Approx(one_frame_in).epsilon(0.06).scale(0));
  CHECK(std::abs(accel(63)) == doctest::Approx(one_frame_in).epsilon(0.06).scale(0));
  CHECK(std::abs(accel(64)) < 0.03 * peak);  // arriving at neutral
  CHECK(accel(66) == 0.0);                   // at neutral, at rest
}

TEST_CASE("pause holds the pose and resume continues from it") {
  MotionSupervisor m(lowered(), {0.1, 0.1, 0.1});
  m.engage();
  Pose cue;
  cue.roll_rad = 0.1;
  for (int i = 0; i < 10; ++i) m.step(cue, 0.025);
  REQUIRE(m.state() == MotionState::running);
  m.pause();
  Pose moved = cue;
  moved.roll_rad = 0.3;  // a paused washout would not move; the supervisor holds anyway
  CHECK(m.step(moved, 0.025).roll_rad == 0.1);
  m.resume();
  CHECK(m.step(cue, 0.025).roll_rad == 0.1);
}

TEST_CASE("a lost input washes out to neutral and stays, and park ends parked") {
  MotionSupervisor m(lowered(), {0.1, 0.5, 1.0});
  m.engage();
  Pose cue;
  cue.p_w_m.x() = 0.02;
  for (int i = 0; i < 10; ++i) m.step(cue, 0.025);
  m.input_lost();
  CHECK(m.state() == MotionState::washing_out);
  Pose p;
  for (int i = 0; i < 60; ++i) p = m.step(cue, 0.025);
  CHECK(distance(p, Pose{}) < 1e-12);
  m.park();
  for (int i = 0; i < 30; ++i) p = m.step(cue, 0.025);
  CHECK(m.parked());
  CHECK(distance(p, lowered()) < 1e-12);
}

TEST_CASE("an input lost while engaging washes out from the blend, whichever engage it is") {
  MotionSupervisor m(lowered(), {1.0, 1.0, 0.5});
  Pose cue;
  cue.roll_rad = 0.05;
  const auto lose_midway = [&] {
    for (int i = 0; i < 20; ++i) m.step(cue, 0.025);  // half of the 1 s blend
    REQUIRE(m.state() == MotionState::engaging);
    m.input_lost();
    CHECK(m.state() == MotionState::washing_out);
    Pose p;
    for (int i = 0; i < 40; ++i) p = m.step(cue, 0.025);  // the cue stays where it was
    CHECK(m.state() == MotionState::washing_out);
    CHECK(distance(p, Pose{}) < 1e-12);  // neutral, not the cue
  };
  m.engage();  // the first rise from park
  lose_midway();
  m.input_restored();  // the blend back into the cue
  lose_midway();
}

TEST_CASE("a pause while engaging brakes the rise to a hold, and the resume finishes it") {
  const double dt = 0.025;
  MotionSupervisor m(lowered(), {1.0, 1.0, 0.5, 0.5});
  Pose cue;
  cue.pitch_rad = 0.04;
  m.engage();
  Pose p, before;
  for (int i = 0; i < 5; ++i) {  // an eighth of the 1 s rise
    before = p;
    p = m.step(cue, dt);
  }
  double v = (p.p_w_m.z() - before.p_w_m.z()) / dt;
  const double v0 = std::abs(v);
  REQUIRE(v0 > 0.03);  // rising at about 10 cm/s (heave first: over half the rise)
  m.pause();           // the simulator freezes the washout: the cue no longer moves
  double max_dv = 0.0;
  for (int i = 0; i < 40; ++i) {
    before = p;
    p = m.step(cue, dt);
    const double nv = (p.p_w_m.z() - before.p_w_m.z()) / dt;
    max_dv = std::max(max_dv, std::abs(nv - v));
    v = nv;
  }
  CHECK(m.state() == MotionState::paused);
  CHECK(max_dv <= 2.0 * v0 / 0.5 * dt * (1.0 + 1e-9));  // the pause's brake, 2 v0 / T
  // Held short of the cue, part-way up from the park pose (5 cm below neutral), at rest.
  CHECK(p.p_w_m.z() > 0.01);
  CHECK(p.p_w_m.z() < 0.05);
  CHECK(distance(m.step(cue, dt), p) == 0.0);
  // The resume finishes the rise into the cue over the engage time, smoothly.
  m.resume();
  CHECK(m.state() == MotionState::engaging);
  const Path rest = walk(m, cue, dt, 40, p);
  CHECK(m.state() == MotionState::running);
  CHECK(distance(rest.last, cue) < 1e-12);
  CHECK(rest.max_step < 1.875 * (2.0 * 0.05 + 0.04) / 1.0 * dt);  // heave over half of it
}

TEST_CASE("restart_from: each state goes on from where the platform really is, without a jump") {
  const double dt = 0.025;
  Pose cue;
  cue.roll_rad = 0.1;
  Pose held;  // where the actuators stopped, 0.05 rad short of the cue
  held.roll_rad = 0.05;
  const auto running = [&] {
    MotionSupervisor m(lowered(), {0.1, 3.0, 2.0});
    m.engage();
    for (int i = 0; i < 10; ++i) m.step(cue, dt);
    REQUIRE(m.state() == MotionState::running);
    return m;
  };

  // Following the cue: a blend from the held pose back into it, over the engage time.
  MotionSupervisor follow = running();
  follow.restart_from(held);
  CHECK(follow.state() == MotionState::engaging);
  const Path back = walk(follow, cue, dt, 40, held);
  CHECK(follow.state() == MotionState::running);
  CHECK(distance(back.last, cue) < 1e-12);
  // The smooth-step's peak speed over 0.1 s from 0.05 rad, per frame.
  CHECK(back.max_step <= 1.875 * 0.05 / 0.1 * dt * 1.01);

  // Paused: held where the platform is, not where it was asked to be; the resume then
  // blends from there into the cue, which the frozen washout still holds at 0.1 rad.
  MotionSupervisor paused = running();
  paused.pause();
  paused.restart_from(held);
  CHECK(paused.step(cue, dt).roll_rad == 0.05);
  CHECK(paused.state() == MotionState::paused);
  paused.resume();
  CHECK(paused.state() == MotionState::engaging);
  const Path resumed = walk(paused, cue, dt, 40, held);
  CHECK(resumed.max_step <= 1.875 * 0.05 / 0.1 * dt * 1.01);
  CHECK(distance(resumed.last, cue) < 1e-12);
  // A plain pause and resume still follows the cue at once: nothing to blend from.
  MotionSupervisor plain = running();
  plain.pause();
  plain.resume();
  CHECK(plain.state() == MotionState::running);

  // Parked (a park event ran its course): the park starts over from the held pose.
  MotionSupervisor parked = running();
  parked.park();
  walk(parked, cue, dt, 130, cue);
  REQUIRE(parked.parked());
  parked.restart_from(held);
  CHECK(parked.state() == MotionState::parking);
  CHECK(distance(parked.step(cue, dt), held) < 0.05 * 0.01);

  // Parking: the park starts over from the held pose and takes its full time.
  MotionSupervisor parking = running();
  parking.park();
  for (int i = 0; i < 40; ++i) parking.step(cue, dt);  // 1 s of the 3 s park
  parking.restart_from(held);
  CHECK(distance(parking.step(cue, dt), held) < 0.05 * 0.01);
  for (int i = 0; i < 109; ++i) parking.step(cue, dt);
  CHECK(parking.state() == MotionState::parking);  // 3 s from the restart, not from the park
  for (int i = 0; i < 20; ++i) parking.step(cue, dt);
  CHECK(parking.parked());
}

namespace {

// Follows a cue moving at `speed` (m/s in x, rad/s in roll) for 2 s, starts a transition
// with `begin`, and walks it to its end: the largest change of velocity from one frame to
// the next over the whole path, and how far past the point where it began the path goes.
struct Corner {
  double max_dv = 0.0;          // m/s (x) + rad/s (roll), frame to frame
  double overshoot = 0.0;       // beyond the start, in the direction it moved
  double speed_at_start = 0.0;  // over the first frame of the transition
  Pose last;
};
template <class Begin>
Corner moving_start(MotionSupervisor& m, double speed, double dt, int frames, Begin begin) {
  m.engage();
  Pose cue;
  for (int i = 0; i < 120; ++i) m.step(cue, dt);  // risen to the cue at rest
  REQUIRE(m.state() == MotionState::running);
  Corner c;
  Pose previous = m.step(cue, dt), current = previous;
  for (int i = 0; i < 80; ++i) {  // 2 s at `speed`
    cue.p_w_m.x() += speed * dt;
    cue.roll_rad += speed * dt;
    previous = current;
    current = m.step(cue, dt);
  }
  begin(m);
  const double start_x = current.p_w_m.x();
  double v_x = (current.p_w_m.x() - previous.p_w_m.x()) / dt;
  double v_roll = (current.roll_rad - previous.roll_rad) / dt;
  for (int i = 0; i < frames; ++i) {
    const Pose next = m.step(cue, dt);  // the cue goes on where it was; it is not followed
    const double nv_x = (next.p_w_m.x() - current.p_w_m.x()) / dt;
    const double nv_roll = (next.roll_rad - current.roll_rad) / dt;
    if (i == 0) c.speed_at_start = nv_x;
    c.max_dv = std::max(c.max_dv, std::abs(nv_x - v_x) + std::abs(nv_roll - v_roll));
    c.overshoot = std::max(c.overshoot, next.p_w_m.x() - start_x);
    v_x = nv_x;
    v_roll = nv_roll;
    current = next;
  }
  c.last = current;
  return c;
}

}  // namespace

TEST_CASE("a park or a wash-out begun while the platform moves takes over its velocity") {
  const double dt = 0.025, speed = 0.1;  // 0.1 m/s and 0.1 rad/s
  const MotionTiming timing{1.0, 3.0, 2.0};
  // P = (1 - s)(A + v0 g) + s B gives, per axis, |P''| <= v0 |g''| + 2 |s'| v0 |g'| +
  // |s''| |B - A - v0 g| with |g''| <= 2k/T, |g'| <= 1, |s'| <= 1.5/T, |s''| <= 6/T^2 and
  // |B - A - v0 g| <= d + 0.057 T v0: the distance d to go is 0.2 (m in x, rad in roll,
  // after 2 s at 0.1). A frame's change of velocity is at most that times dt on each of
  // the two axes; stopping dead would be 0.1 on each.
  const auto max_change = [&](double T) {
    const double d = 0.2;
    const double a =
        speed * 2.0 * brake_power / T + 3.0 * speed / T + 6.0 * (d + 0.0567 * T * speed) / (T * T);
    return 2.0 * a * dt;
  };
  SUBCASE("park") {
    MotionSupervisor m(lowered(), timing);
    const Corner c = moving_start(m, speed, dt, 130, [](MotionSupervisor& s) { s.park(); });
    CHECK(m.parked());
    CHECK(distance(c.last, lowered()) < 1e-12);
    CHECK(c.speed_at_start > 0.5 * speed);  // moving on, not stopped dead
    CHECK(c.max_dv <= max_change(3.0));
    // It carries on past where the park began (the park pose lies the other way), by at
    // most 0.0567 T v0.
    CHECK(c.overshoot > 0.0);
    CHECK(c.overshoot <= 0.0567 * 3.0 * speed);
  }
  SUBCASE("wash-out") {
    MotionSupervisor m(lowered(), timing);
    const Corner c = moving_start(m, speed, dt, 90, [](MotionSupervisor& s) { s.input_lost(); });
    CHECK(m.state() == MotionState::washing_out);
    CHECK(distance(c.last, Pose{}) < 1e-12);
    CHECK(c.speed_at_start > 0.5 * speed);
    CHECK(c.max_dv <= max_change(2.0));
    CHECK(c.overshoot > 0.0);
    CHECK(c.overshoot <= 0.0567 * 2.0 * speed);
  }
}

namespace {

// Steps `frames` frames from `start` (moving at `v` in x) with the cue moving on at
// `cue_speed` in x and roll: where it ends, and the largest change of its x velocity from
// one frame to the next.
struct Track {
  Pose at;
  double v = 0.0;
  double max_dv = 0.0;
};
Track track(MotionSupervisor& m, Pose& cue, double cue_speed, double dt, int frames, Track start) {
  Track t = start;
  for (int i = 0; i < frames; ++i) {
    cue.p_w_m.x() += cue_speed * dt;
    cue.roll_rad += cue_speed * dt;
    const Pose next = m.step(cue, dt);
    const double v = (next.p_w_m.x() - t.at.p_w_m.x()) / dt;
    t.max_dv = std::max(t.max_dv, std::abs(v - t.v));
    t.v = v;
    t.at = next;
  }
  return t;
}

}  // namespace

TEST_CASE("a pause while the platform moves brakes it to a hold, and the resume blends back") {
  const double dt = 0.025, speed = 0.1, T = 0.5;  // pause_s
  MotionSupervisor m(lowered(), {1.0, 3.0, 2.0, T});
  m.engage();
  Pose cue;
  for (int i = 0; i < 60; ++i) m.step(cue, dt);
  REQUIRE(m.state() == MotionState::running);
  Pose previous = m.step(cue, dt), current = previous;
  for (int i = 0; i < 40; ++i) {  // 1 s at 0.1 m/s and 0.1 rad/s
    cue.p_w_m.x() += speed * dt;
    cue.roll_rad += speed * dt;
    previous = current;
    current = m.step(cue, dt);
  }
  const Pose at_pause = current;
  double v = (current.p_w_m.x() - previous.p_w_m.x()) / dt;
  REQUIRE(v == doctest::Approx(speed).scale(0));
  m.pause();  // the washout freezes: the cue stays where it is
  // P = A + v0 T (1 - (1 - u)^3) / 3: |P''| <= 2 v0 / T, a frame's change of velocity at
  // most 2 v0 dt / T (a tenth of v0 here; stopping dead is all of it).
  const Track braked = track(m, cue, 0.0, dt, 40, {current, v});
  CHECK(m.state() == MotionState::paused);
  CHECK(braked.max_dv <= 2.0 * speed / T * dt * (1.0 + 1e-9));
  current = braked.at;
  // At rest T / 3 v0 past where the pause came, on both axes, and held there.
  Pose hold = at_pause;
  hold.p_w_m.x() += speed * T / 3.0;
  hold.roll_rad += speed * T / 3.0;
  CHECK(distance(current, hold) < 1e-12);
  CHECK(distance(m.step(cue, dt), current) == 0.0);  // held there
  // The resume: from rest at the hold back into the cue, which moves on, over T.
  m.resume();
  CHECK(m.state() == MotionState::engaging);
  const Track back = track(m, cue, speed, dt, 20, {current, 0.0});
  CHECK(m.state() == MotionState::running);
  CHECK(distance(back.at, cue) < 1e-12);
  // From P = B + (1 - s)(e0 + dv g), k = 2: |P''| <= 2k |dv| / T + 2 (1.5 / T) |dv| +
  // (6 / T^2)(|e0| + 0.148 T |dv|), with the hold's offset e0 = v0 T / 3 and dv = -v0 (at
  // rest, to catch the cue that moves on at v0): 9.9 v0 / T. Following at once would be a
  // change of all of v0 in one frame.
  CHECK(back.max_dv <= 9.9 * speed / T * dt);
}

TEST_CASE("a pause at rest holds exactly where it came, and its resume follows at once") {
  MotionSupervisor m(lowered(), {0.1, 0.1, 0.1, 0.5});
  m.engage();
  Pose cue;
  cue.pitch_rad = 0.05;
  for (int i = 0; i < 20; ++i) m.step(cue, 0.025);
  REQUIRE(m.state() == MotionState::running);
  m.pause();
  for (int i = 0; i < 30; ++i) CHECK(m.step(cue, 0.025).pitch_rad == 0.05);
  m.resume();
  CHECK(m.state() == MotionState::running);
  cue.pitch_rad = 0.06;
  CHECK(m.step(cue, 0.025).pitch_rad == 0.06);
}

TEST_CASE("a park starts from the pose the platform was commanded, not the request") {
  // The limiter holds the platform at x = 2 cm (the workspace's edge, say) while the
  // request runs on at 0.1 m/s: the park starts there, at rest, not at the request's
  // place and speed.
  const double dt = 0.025;
  MotionSupervisor m(lowered(), {0.5, 3.0, 2.0});
  m.engage();
  Pose cue;
  for (int i = 0; i < 40; ++i) m.commanded(m.step(cue, dt), dt);
  REQUIRE(m.state() == MotionState::running);
  Pose held;
  held.p_w_m.x() = 0.02;
  for (int i = 0; i < 20; ++i) {
    cue.p_w_m.x() = 0.02 + 0.1 * dt * i;
    m.step(cue, dt);
    m.commanded(held, dt);
  }
  m.park();
  const Pose first = m.step(cue, dt);
  // The smooth-step's first frame from rest moves 10 (dt/T)^3 of the way: 11 nm of the 2 cm.
  CHECK(std::abs(first.p_w_m.x() - held.p_w_m.x()) < 1e-5);
  // Without commanded() the supervisor's own last pose (the request) stands for it.
  MotionSupervisor own(lowered(), {0.5, 3.0, 2.0});
  own.engage();
  Pose c2;
  for (int i = 0; i < 40; ++i) own.step(c2, dt);
  for (int i = 0; i < 20; ++i) {
    c2.p_w_m.x() = 0.02 + 0.1 * dt * i;
    own.step(c2, dt);
  }
  own.park();
  CHECK(own.step(c2, dt).p_w_m.x() > c2.p_w_m.x());  // on at the request's 0.1 m/s
}
