// aw_dds_peer: a second process for the DDS tests. Publishes the known samples of
// sample_values.hpp on the chosen topics at a fixed rate, prints "ready" once its writers
// exist, and exits after --duration-s (or runs until killed with --duration-s 0).
//   --bad nan|stick|stale  publish ControlInput / MotionInput samples that must be rejected
//   --bad malformed        ... or that cannot be deserialized: a boolean (pause) sent as 2
//   --secure-dir D --identity N  join a secured domain with identity N from directory D
//   --throttle X           the throttle of its ControlInput samples (tells writers apart)
//   --roll-stick X         ControlInput of a cockpit in flight: roll stick X, pitch stick,
//                          pedals, flaps and brakes 0 (throttle as above)
//   --pause-from-s A --pause-until-s B   ControlInput.pause set from A to B seconds after
//                          the start (with --roll-stick)
//   --surge-mps2 X         MotionInput of an outside simulator accelerating forward:
//                          specific force (X, 0, -g), no rotation, not paused
//   --echo                 instead: republish every sample heard in the partition P on
//                          the partition P/echo, unchanged
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <thread>

#include "common/units.hpp"
#include "comms/dds/endpoint.hpp"
#include "tests/comms/dds/sample_values.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;

namespace {

struct Options {
  int domain = 0;
  std::string partition = "aeroworks";
  std::string config;
  std::string topics = "all";
  double rate_hz = 50.0;
  double duration_s = 5.0;
  std::string bad = "none";
  int strength = 0;
  std::string secure_dir;
  std::string identity;
  double throttle = -1;  // < 0: the value of sample_values.hpp
  double roll_stick = std::numeric_limits<double>::quiet_NaN();  // NaN: sample_values.hpp
  double surge_mps2 = std::numeric_limits<double>::quiet_NaN();  // NaN: sample_values.hpp
  double pause_from_s = std::numeric_limits<double>::infinity();
  double pause_until_s = std::numeric_limits<double>::infinity();
  bool echo = false;
};

bool wants(const Options& o, const char* topic) {
  return o.topics == "all" || o.topics.find(topic) != std::string::npos;
}

void spoil(AeroWorks_ControlInput& c, const std::string& bad) {
  if (bad == "nan") c.roll_stick = std::numeric_limits<double>::quiet_NaN();
  if (bad == "stick") c.pitch_stick = 1.5;
  if (bad == "stale") c.stamp_ns -= 2'000'000'000;
  if (bad == "malformed") {
    // CDR has a boolean as one byte, 0 or 1; a reader refuses the sample at any other.
    const unsigned char two = 2;
    std::memcpy(&c.pause, &two, 1);
  }
}
void spoil(AeroWorks_MotionInput& m, const std::string& bad) {
  if (bad == "nan") m.f_head_body_mps2[1] = std::numeric_limits<double>::quiet_NaN();
  if (bad == "stick") m.omega_head_body_radps[2] = 50.0;
  if (bad == "stale") m.stamp_ns -= 2'000'000'000;
  if (bad == "malformed") {
    const unsigned char two = 2;
    std::memcpy(&m.pause, &two, 1);
  }
}

dds::DdsConfig make_config(const Options& o) {
  dds::DdsConfig config;
  config.domain_id = static_cast<dds_domainid_t>(o.domain);
  config.partition = o.partition;
  if (!o.config.empty()) config.cyclone_config = o.config;
  if (!o.secure_dir.empty()) config.security = dds::security_files_in(o.secure_dir, o.identity);
  return config;
}

// Forwards what one reader takes to one writer.
template <class T>
struct Relay {
  Relay(const dds::Participant& in, const dds::Participant& out) : reader(in), writer(out) {}
  void forward() const {
    for (const auto& r : reader.take()) {
      if (r.valid_data) writer.write(r.value);
    }
  }
  dds::Reader<T> reader;
  dds::Writer<T> writer;
};

int echo(const Options& o) {
  const dds::DdsConfig in_config = make_config(o);
  dds::DdsConfig out_config = in_config;
  out_config.partition += "/echo";
  const dds::Participant in(in_config);
  const dds::Participant out(out_config);
  const Relay<AeroWorks_AircraftState> aircraft(in, out);
  const Relay<AeroWorks_MotionCue> cue(in, out);
  const Relay<AeroWorks_PlatformState> platform(in, out);
  const Relay<AeroWorks_SimStatus> status(in, out);
  const Relay<AeroWorks_ControlInput> control(in, out);
  const Relay<AeroWorks_MotionInput> motion(in, out);
  std::puts("ready");
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  while (o.duration_s <= 0 ||
         std::chrono::steady_clock::now() - start < std::chrono::duration<double>(o.duration_s)) {
    aircraft.forward();
    cue.forward();
    platform.forward();
    status.forward();
    control.forward();
    motion.forward();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return 0;
}

int run(const Options& o) {
  if (o.echo) return echo(o);
  const dds::Participant participant(make_config(o));

  std::optional<dds::Writer<AeroWorks_AircraftState>> aircraft;
  std::optional<dds::Writer<AeroWorks_MotionCue>> cue;
  std::optional<dds::Writer<AeroWorks_PlatformState>> platform;
  std::optional<dds::Writer<AeroWorks_SimStatus>> status;
  std::optional<dds::Writer<AeroWorks_ControlInput>> control;
  std::optional<dds::Writer<AeroWorks_MotionInput>> motion;
  if (wants(o, "aircraft")) aircraft.emplace(participant);
  if (wants(o, "cue")) cue.emplace(participant);
  if (wants(o, "platform")) platform.emplace(participant);
  if (wants(o, "status")) status.emplace(participant);
  if (wants(o, "control")) control.emplace(participant, o.strength);
  if (wants(o, "motion")) motion.emplace(participant, o.strength);
  std::puts("ready");
  std::fflush(stdout);

  using clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
  const auto start = clock::now();
  auto next = start;
  for (long k = 0;
       o.duration_s <= 0 || clock::now() - start < std::chrono::duration<double>(o.duration_s);
       ++k) {
    const double kd = static_cast<double>(k);
    if (aircraft) aircraft->write(t::aircraft_state(kd));
    if (cue) cue->write(t::motion_cue(kd));
    if (platform) platform->write(t::platform_state(kd));
    if (status) status->write(t::sim_status(kd));
    if (control) {
      auto c = t::control_input(dds_time());
      if (o.throttle >= 0) c.throttle = o.throttle;
      if (!std::isnan(o.roll_stick)) {
        c.pitch_stick = c.rudder_pedal = c.flaps_deg = c.brake_left = c.brake_right = 0.0;
        c.roll_stick = o.roll_stick;
        const double since_s = std::chrono::duration<double>(clock::now() - start).count();
        c.pause = since_s >= o.pause_from_s && since_s < o.pause_until_s;
      }
      spoil(c, o.bad);
      control->write(c);
    }
    if (motion) {
      auto m = t::motion_input(dds_time());
      if (!std::isnan(o.surge_mps2)) {
        m.f_head_body_mps2[0] = o.surge_mps2;
        m.f_head_body_mps2[1] = 0.0;
        m.f_head_body_mps2[2] = -aw::units::g0;
        for (double& w : m.omega_head_body_radps) w = 0.0;
        m.pause = false;
      }
      spoil(m, o.bad);
      motion->write(m);
    }
    next += period;
    std::this_thread::sleep_until(next);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publishes known samples of the AeroWorks DDS topics (a test peer)"};
  Options o;
  app.add_option("--domain", o.domain);
  app.add_option("--partition", o.partition);
  app.add_option("--config", o.config, "Cyclone configuration (default: as aeroworks)");
  app.add_option("--topics", o.topics,
                 "all, or any of aircraft,cue,platform,status,control,motion");
  app.add_option("--rate-hz", o.rate_hz)->check(CLI::Range(0.1, 10000.0));
  app.add_option("--duration-s", o.duration_s, "0: until killed");
  app.add_option("--bad", o.bad)
      ->check(CLI::IsMember({"none", "nan", "stick", "stale", "malformed"}));
  app.add_option("--strength", o.strength, "ownership strength of the input writers");
  app.add_option("--secure-dir", o.secure_dir);
  app.add_option("--identity", o.identity);
  app.add_option("--throttle", o.throttle);
  app.add_option("--roll-stick", o.roll_stick)->check(CLI::Range(-1.0, 1.0));
  app.add_option("--pause-from-s", o.pause_from_s);
  app.add_option("--pause-until-s", o.pause_until_s);
  app.add_option("--surge-mps2", o.surge_mps2)->check(CLI::Range(-50.0, 50.0));
  app.add_flag("--echo", o.echo);
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aw_dds_peer: %s\n", e.what());
    return 2;
  }
}
