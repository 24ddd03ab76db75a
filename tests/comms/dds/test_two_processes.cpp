// Two real processes on loopback: this test process and aw_dds_peer.
#include <doctest/doctest.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <tuple>

#include "comms/dds/endpoint.hpp"
#include "comms/dds/input_reader.hpp"
#include "tests/comms/dds/dds_test_support.hpp"
#include "tests/comms/dds/sample_values.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;
using namespace std::chrono_literals;

namespace {

template <class T>
std::optional<T> first_valid(const dds::Reader<T>& reader) {
  for (const auto& r : reader.take()) {
    if (r.valid_data) return r.value;
  }
  return std::nullopt;
}

// For structs made only of doubles there is no padding: equal bytes are equal values.
template <class T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// A reader of every topic, keeping the first valid sample of each.
struct AllTopics {
  explicit AllTopics(const dds::Participant& participant)
      : aircraft(participant),
        cue(participant),
        platform(participant),
        status(participant),
        control(participant),
        motion(participant) {}

  // Takes what has arrived; true once every topic has given a sample.
  bool poll() {
    if (!a) a = first_valid(aircraft);
    if (!m) m = first_valid(cue);
    if (!p) p = first_valid(platform);
    if (!s) s = first_valid(status);
    if (!c) c = first_valid(control);
    if (!mi) mi = first_valid(motion);
    return a && m && p && s && c && mi;
  }

  const dds::Reader<AeroWorks_AircraftState> aircraft;
  const dds::Reader<AeroWorks_MotionCue> cue;
  const dds::Reader<AeroWorks_PlatformState> platform;
  const dds::Reader<AeroWorks_SimStatus> status;
  const dds::Reader<AeroWorks_ControlInput> control;
  const dds::Reader<AeroWorks_MotionInput> motion;
  std::optional<AeroWorks_AircraftState> a;
  std::optional<AeroWorks_MotionCue> m;
  std::optional<AeroWorks_PlatformState> p;
  std::optional<AeroWorks_SimStatus> s;
  std::optional<AeroWorks_ControlInput> c;
  std::optional<AeroWorks_MotionInput> mi;
};

}  // namespace

TEST_CASE("every topic published by another process arrives intact on loopback") {
  const dds::DdsConfig config = t::loopback_test_config("every-topic");
  const dds::Participant participant(config);
  AllTopics in(participant);

  t::ChildProcess peer(t::peer_command(config, {"--topics", "all", "--rate-hz", "50"}));
  REQUIRE(peer.wait_for_line("ready", 5s));

  REQUIRE(t::time_until([&] { return in.poll(); }, 5s) < 5s);
  const auto& [a, m, p, s, c, mi] = std::tie(in.a, in.m, in.p, in.s, in.c, in.mi);

  CHECK(same_bytes(*a, t::aircraft_state(a->time_s)));
  CHECK(same_bytes(*m, t::motion_cue(m->time_s)));

  const AeroWorks_PlatformState pe = t::platform_state(p->time_s);
  CHECK(std::memcmp(p->leg_length_m, pe.leg_length_m, sizeof pe.leg_length_m) == 0);
  CHECK(std::memcmp(p->servo_angle_rad, pe.servo_angle_rad, sizeof pe.servo_angle_rad) == 0);
  CHECK(std::memcmp(p->position_w_m, pe.position_w_m, sizeof pe.position_w_m) == 0);
  CHECK(std::memcmp(p->attitude_w_rad, pe.attitude_w_rad, sizeof pe.attitude_w_rad) == 0);
  for (int i = 0; i < 6; ++i) CHECK(p->maestro_target_qus[i] == pe.maestro_target_qus[i]);
  CHECK(p->pose_limited == pe.pose_limited);
  CHECK(p->out_of_range == pe.out_of_range);
  CHECK(p->com_connected == pe.com_connected);

  const AeroWorks_SimStatus se = t::sim_status(s->time_s);
  CHECK(s->mode == AeroWorks_SIM_PAUSED);
  CHECK(s->com_connected == se.com_connected);
  CHECK(s->out_of_range == se.out_of_range);
  CHECK(s->frame_rate_hz == se.frame_rate_hz);
  CHECK(s->frame_compute_s == se.frame_compute_s);
  CHECK(s->frame_jitter_s == se.frame_jitter_s);
  CHECK(s->frames == se.frames);
  CHECK(s->overruns == se.overruns);
  CHECK(std::string(s->fault_text) == se.fault_text);

  const AeroWorks_ControlInput ce = t::control_input(c->stamp_ns);
  CHECK(c->pitch_stick == ce.pitch_stick);
  CHECK(c->roll_stick == ce.roll_stick);
  CHECK(c->rudder_pedal == ce.rudder_pedal);
  CHECK(c->throttle == ce.throttle);
  CHECK(c->flaps_deg == ce.flaps_deg);
  CHECK(c->brake_left == ce.brake_left);
  CHECK(c->brake_right == ce.brake_right);
  CHECK(c->pause == ce.pause);
  // The stamp is the peer's wall clock: the same clock as ours, a moment ago.
  CHECK(std::llabs(dds_time() - c->stamp_ns) < 2'000'000'000);

  const AeroWorks_MotionInput me = t::motion_input(mi->stamp_ns);
  CHECK(same_bytes(mi->f_head_body_mps2, me.f_head_body_mps2));
  CHECK(same_bytes(mi->omega_head_body_radps, me.omega_head_body_radps));
  CHECK(mi->pause == me.pause);
}

TEST_CASE("every topic sent to another process comes back unchanged") {
  const dds::DdsConfig config = t::loopback_test_config("echo");
  dds::DdsConfig echo_config = config;
  echo_config.partition += "/echo";
  t::ChildProcess peer(t::peer_command(config, {"--echo", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));

  const dds::Participant out(config);
  const dds::Writer<AeroWorks_AircraftState> aircraft_out(out);
  const dds::Writer<AeroWorks_MotionCue> cue_out(out);
  const dds::Writer<AeroWorks_PlatformState> platform_out(out);
  const dds::Writer<AeroWorks_SimStatus> status_out(out);
  const dds::Writer<AeroWorks_ControlInput> control_out(out);
  const dds::Writer<AeroWorks_MotionInput> motion_out(out);
  const dds::Participant back(echo_config);
  AllTopics in(back);
  // Until discovery completes, best-effort samples have nobody to go to: keep sending.
  double k = 0;
  const std::int64_t stamp = dds_time();
  const auto took = t::time_until(
      [&] {
        aircraft_out.write(t::aircraft_state(k));
        cue_out.write(t::motion_cue(k));
        platform_out.write(t::platform_state(k));
        status_out.write(t::sim_status(k));
        control_out.write(t::control_input(stamp + static_cast<std::int64_t>(k)));
        motion_out.write(t::motion_input(stamp + static_cast<std::int64_t>(k)));
        k += 1;
        std::this_thread::sleep_for(10ms);
        return in.poll();
      },
      5s);
  REQUIRE(took < 5s);
  const auto& [a, m, p, s, c, mi] = std::tie(in.a, in.m, in.p, in.s, in.c, in.mi);
  CHECK(same_bytes(*a, t::aircraft_state(a->time_s)));
  CHECK(same_bytes(*m, t::motion_cue(m->time_s)));
  const AeroWorks_PlatformState pe = t::platform_state(p->time_s);
  CHECK(std::memcmp(p->leg_length_m, pe.leg_length_m, sizeof pe.leg_length_m) == 0);
  CHECK(std::memcmp(p->maestro_target_qus, pe.maestro_target_qus, sizeof pe.maestro_target_qus) ==
        0);
  CHECK(s->frames == t::sim_status(s->time_s).frames);
  CHECK(std::string(s->fault_text) == t::sim_status(s->time_s).fault_text);
  CHECK(c->stamp_ns >= stamp);
  CHECK(c->stamp_ns < stamp + static_cast<std::int64_t>(k));
  CHECK(c->roll_stick == t::control_input(0).roll_stick);
  CHECK(same_bytes(mi->f_head_body_mps2, t::motion_input(0).f_head_body_mps2));
}

TEST_CASE(
    "of two live ControlInput writers only the stronger is heard, and the weaker takes over") {
  const dds::DdsConfig config = t::loopback_test_config("ownership");
  const dds::Participant participant(config);
  dds::InputReader<AeroWorks_ControlInput> control(participant);
  const auto writer = [&](const char* strength, const char* throttle) {
    return t::peer_command(config, {"--topics", "control", "--rate-hz", "50", "--duration-s", "0",
                                    "--strength", strength, "--throttle", throttle});
  };
  t::ChildProcess weak(writer("1", "0.1"));
  t::ChildProcess strong(writer("5", "0.5"));
  REQUIRE(weak.wait_for_line("ready", 5s));
  REQUIRE(strong.wait_for_line("ready", 5s));
  REQUIRE(t::time_until([&] { return control.reader().liveliness().alive_writers == 2; }, 5s) < 5s);

  // Once both are known, every sample passed on is the strong writer's.
  std::this_thread::sleep_for(300ms);
  (void)control.poll();
  int strong_heard = 0, weak_heard = 0;
  (void)t::time_until(
      [&] {
        if (const auto c = control.poll()) (c->throttle == 0.5 ? strong_heard : weak_heard)++;
        return false;
      },
      1s);
  CHECK(strong_heard > 10);
  CHECK(weak_heard == 0);

  strong.signal(SIGKILL);
  const auto took = t::time_until(
      [&] {
        const auto c = control.poll();
        return c && c->throttle == 0.1;
      },
      3s);
  MESSAGE("the weaker writer was heard " << took.count() << " s after the stronger was killed");
  CHECK(took.count() < 0.6);
}

TEST_CASE("a publisher killed with SIGKILL is reported not alive within its lease") {
  const dds::DdsConfig config = t::loopback_test_config("sigkill");
  const dds::Participant participant(config);
  dds::InputReader<AeroWorks_ControlInput> control(participant);
  const dds::Reader<AeroWorks_AircraftState> aircraft(participant);

  t::ChildProcess peer(t::peer_command(
      config, {"--topics", "control,aircraft", "--rate-hz", "50", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  std::optional<AeroWorks_ControlInput> heard;
  REQUIRE(t::time_until(
              [&] {
                if (auto c = control.poll()) heard = c;
                return heard && control.writer_alive() && aircraft.liveliness().alive_writers == 1;
              },
              5s) < 5s);

  peer.signal(SIGKILL);
  const auto input_gone = t::time_until([&] { return !control.writer_alive(); }, 3s);
  const auto state_gone =
      t::time_until([&] { return aircraft.liveliness().alive_writers == 0; }, 3s);
  MESSAGE("ControlInput writer not alive after " << input_gone.count() << " s (lease 0.3 s)");
  // The lease plus one lease-check period: never the 10 s of Cyclone's default lease.
  CHECK(input_gone.count() <= 0.5);
  CHECK(input_gone.count() >= 0.1);  // not before its lease could have expired
  CHECK(input_gone.count() + state_gone.count() <= 0.8);
  CHECK(peer.wait_exit(1s) == 128 + SIGKILL);
}

TEST_CASE("a late joiner receives the current SimStatus at once, and no volatile state") {
  const dds::DdsConfig config = t::loopback_test_config("late-joiner");
  // One publication, then nothing for 10 s: whatever the joiner gets is that sample.
  t::ChildProcess peer(t::peer_command(
      config, {"--topics", "status,aircraft", "--rate-hz", "0.1", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  std::this_thread::sleep_for(500ms);

  const dds::Participant participant(config);
  const dds::Reader<AeroWorks_SimStatus> status(participant);
  const dds::Reader<AeroWorks_AircraftState> aircraft(participant);
  std::optional<AeroWorks_SimStatus> s;
  std::optional<AeroWorks_AircraftState> a;
  const auto took = t::time_until(
      [&] {
        if (!s) s = first_valid(status);
        if (!a) a = first_valid(aircraft);
        return s.has_value();
      },
      3s);
  REQUIRE(took < 3s);
  CHECK(s->time_s == 0.0);
  CHECK(s->mode == AeroWorks_SIM_PAUSED);
  CHECK(s->frames == 1000);
  // AircraftState is volatile: the frame published before we joined is gone.
  std::this_thread::sleep_for(300ms);
  if (!a) a = first_valid(aircraft);
  CHECK_FALSE(a.has_value());
}

TEST_CASE("malformed input samples from another process are rejected and counted") {
  struct Case {
    const char* bad;
    dds::InputFault fault;
  };
  for (const Case k :
       {Case{"nan", dds::InputFault::not_finite}, Case{"stick", dds::InputFault::out_of_range},
        Case{"stale", dds::InputFault::stale}}) {
    CAPTURE(k.bad);
    const dds::DdsConfig config = t::loopback_test_config(std::string("bad-") + k.bad);
    const dds::Participant participant(config);
    dds::InputReader<AeroWorks_ControlInput> control(participant);
    dds::InputReader<AeroWorks_MotionInput> motion(participant);
    t::ChildProcess peer(t::peer_command(config, {"--topics", "control,motion", "--bad", k.bad,
                                                  "--rate-hz", "40", "--duration-s", "0"}));
    REQUIRE(peer.wait_for_line("ready", 5s));

    int passed_on = 0;
    (void)t::time_until(
        [&] {
          if (control.poll()) ++passed_on;
          if (motion.poll()) ++passed_on;
          return control.counters().rejected_total() >= 10 &&
                 motion.counters().rejected_total() >= 10;
        },
        3s);
    CHECK(passed_on == 0);
    CHECK(control.counters().accepted == 0);
    CHECK(motion.counters().accepted == 0);
    CHECK(control.counters().rejected_for(k.fault) >= 10);
    CHECK(motion.counters().rejected_for(k.fault) >= 10);
    CHECK(control.counters().rejected_total() == control.counters().rejected_for(k.fault));
  }
}

TEST_CASE("well-formed input samples from another process are passed on") {
  const dds::DdsConfig config = t::loopback_test_config("good-input");
  const dds::Participant participant(config);
  dds::InputReader<AeroWorks_ControlInput> control(participant);
  t::ChildProcess peer(
      t::peer_command(config, {"--topics", "control", "--rate-hz", "40", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  std::optional<AeroWorks_ControlInput> c;
  REQUIRE(t::time_until(
              [&] {
                if (auto got = control.poll()) c = got;
                return control.counters().accepted >= 5;
              },
              3s) < 3s);
  CHECK(control.counters().rejected_total() == 0);
  CHECK(c->throttle == 0.75);
}

TEST_CASE("an input writer slower than the 100 ms deadline is reported as missing it") {
  const dds::DdsConfig config = t::loopback_test_config("deadline");
  const dds::Participant participant(config);
  dds::InputReader<AeroWorks_ControlInput> control(participant);
  // 2 Hz: 500 ms between samples, so about four 100 ms deadline periods pass empty.
  t::ChildProcess peer(
      t::peer_command(config, {"--topics", "control", "--rate-hz", "2", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  REQUIRE(t::time_until([&] { return control.poll().has_value(); }, 5s) < 5s);
  const std::uint32_t before = control.reader().deadlines_missed();
  std::this_thread::sleep_for(1200ms);
  (void)control.poll();
  const std::uint32_t missed = control.reader().deadlines_missed() - before;
  MESSAGE(missed << " deadlines missed in 1.2 s at 2 Hz");
  CHECK(missed >= 4);
  CHECK(missed <= 12);            // at most one per 100 ms period
  CHECK(control.writer_alive());  // slow is not dead: its liveliness is automatic
}
