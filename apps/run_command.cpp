// aeroworks run: the real-time simulator. Loads a scenario, engages the platform, runs the
// frame chain of apps/simulator.hpp at the scenario's rate (paced to absolute deadlines,
// or as fast as possible with --fast), drives the Maestro with --serial, publishes the
// state on DDS with --dds, takes its controls from the sources of apps/input_sources.hpp
// (DDS ControlInput > joystick > script) or its cue from a DDS MotionInput, writes log.csv,
// plots and summary.json in --out, parks the platform at the end or on SIGINT/SIGTERM.
#include <fmt/core.h>
#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/csv_log.hpp"
#include "apps/dds_inputs.hpp"
#include "apps/dds_publish.hpp"
#include "apps/frame_pacer.hpp"
#include "apps/input_sources.hpp"
#include "apps/plots.hpp"
#include "apps/realtime.hpp"
#include "apps/run_log.hpp"
#include "apps/signals.hpp"
#include "apps/simulator.hpp"
#include "apps/status_line.hpp"
#include "aw/version.hpp"
#include "common/units.hpp"
#include "comms/dds/cyclone_log.hpp"
#include "comms/dds/participant.hpp"
#include "comms/joystick.hpp"
#include "comms/maestro_link.hpp"
#include "comms/serial_port.hpp"
#include "platform/servo_pulse.hpp"

namespace aw::apps {
namespace {

struct RunOptions {
  std::string scenario = std::string(aw::data_dir) + "/scenarios/takeoff.yaml";
  std::string aircraft, washout, platform;
  std::optional<double> duration_s, rate_hz;
  bool fast = false, quiet = false;
  bool realtime = false;
  int rt_priority = 50;
  std::string out_dir;
  std::string serial;
  // Inputs and DDS (README, "aeroworks run": inputs and DDS).
  bool dds = false;
  std::string dds_config;  // empty: $CYCLONEDDS_URI, else data/dds/loopback.xml
  int domain = 0;
  std::string partition = "aeroworks";
  bool joystick = false;
  std::string input_mapping;  // empty: data/input/default.yaml
  std::string source = "aircraft";
  std::string input_timeout_text;
  double input_timeout_s = 2.0;
};

// An `expect` limit of the scenario, checked on every logged row.
struct ExpectCheck {
  Expectation limit;
  std::size_t column = 0;
  std::optional<std::string> violation;
  std::int64_t rows = 0;  // rows it applied to (from after_s on)
};

std::optional<std::string> check(const ExpectCheck& c, double t_s, double v) {
  const Expectation& x = c.limit;
  if (t_s < x.after_s) return std::nullopt;
  const auto fail = [&](const char* what, double bound) {
    return fmt::format("{} = {:.6g} at t = {:.3f} s {} {:.6g} (expect, line {})", x.column, v, t_s,
                       what, bound, x.line);
  };
  if (!std::isfinite(v)) return fail("is not finite; bound", 0.0);
  if (x.min && v < *x.min) return fail("is below", *x.min);
  if (x.max && v > *x.max) return fail("is above", *x.max);
  if (x.max_abs && std::abs(v) > *x.max_abs) return fail("exceeds +/-", *x.max_abs);
  return std::nullopt;
}

// stalled: the link's output full, as said on stderr (see the run loop).
ComState com_of(const comms::SerialPort* port, bool stalled) {
  if (port == nullptr) return ComState::off;
  switch (port->state()) {
    case comms::LinkState::connected: return stalled ? ComState::stalled : ComState::connected;
    case comms::LinkState::disconnected: return ComState::disconnected;
    case comms::LinkState::reconnecting: return ComState::reconnecting;
  }
  return ComState::off;
}

StatusView status_of(const FrameOutput& f, ComState com, bool aircraft_flies) {
  StatusView v;
  v.t_s = f.t_s;
  v.aircraft_flies = aircraft_flies;
  v.alt_m = f.aircraft.position.alt_m;
  v.airspeed_mps = f.aircraft.airspeed_mps;
  v.roll_deg = units::to_deg(f.aircraft.euler.roll_rad);
  v.pitch_deg = units::to_deg(f.aircraft.euler.pitch_rad);
  v.heading_deg = units::to_deg(f.aircraft.euler.yaw_rad);
  v.plat_x_m = f.platform_displacement_m.x();
  v.plat_y_m = f.platform_displacement_m.y();
  v.plat_z_m = f.platform_displacement_m.z();
  v.plat_roll_deg = units::to_deg(f.command.pose.roll_rad);
  v.plat_pitch_deg = units::to_deg(f.command.pose.pitch_rad);
  v.plat_yaw_deg = units::to_deg(f.command.pose.yaw_rad);
  v.com = com;
  v.out_of_range = f.command.out_of_range;
  v.paused = f.paused;
  v.parking = f.motion == MotionState::parking;
  v.parked = f.motion == MotionState::parked;
  v.fault = f.fault;
  return v;
}

nlohmann::json timing_json(const TimingSummary& s) {
  return {{"p50_us", s.p50_s * 1e6},
          {"p99_us", s.p99_s * 1e6},
          {"max_us", s.max_s * 1e6},
          {"mean_us", s.mean_s * 1e6},
          {"samples", s.count}};
}

nlohmann::json scores_json(const cueing::CueScores& s) {
  nlohmann::json j;
  const char* f_names[3] = {"fx", "fy", "fz"};
  const char* w_names[3] = {"p", "q", "r"};
  for (int i = 0; i < 3; ++i) {
    const auto& c = s.specific_force[static_cast<std::size_t>(i)];
    j[f_names[i]] = {{"rms_error_mps2", c.rms_error},
                     {"correlation", c.correlation},
                     {"false_cues", c.false_cue_count},
                     {"false_cue_s", c.false_cue_s}};
    const auto& w = s.angular_rate[static_cast<std::size_t>(i)];
    j[w_names[i]] = {{"rms_error_radps", w.rms_error},
                     {"correlation", w.correlation},
                     {"false_cues", w.false_cue_count},
                     {"false_cue_s", w.false_cue_s}};
  }
  j["duration_s"] = s.duration_s;
  return j;
}

// The Maestro's own target limits are the servos' travel, as the platform file maps it to
// pulses: the Maestro then refuses exactly what the platform library would never command.
comms::MaestroLinkConfig maestro_config(const platform::Geometry& g) {
  double lo = 1e9, hi = -1e9;
  for (const platform::ServoChannel& c : g.servos.channels) {
    for (double a : {g.servos.min_angle_rad, g.servos.max_angle_rad}) {
      const double us = platform::pulse_us(c, a);
      lo = std::min(lo, us);
      hi = std::max(hi, us);
    }
  }
  comms::MaestroLinkConfig config;
  // Each servo on the channel the platform file gives it, on the smallest Mini Maestro
  // that has that channel (the geometry loader allows 0..23).
  int highest_channel = 0;
  for (const platform::ServoChannel& c : g.servos.channels) {
    config.channels.push_back(static_cast<std::uint8_t>(c.channel));
    highest_channel = std::max(highest_channel, c.channel);
  }
  config.model = highest_channel < 12   ? comms::MaestroModel::mini_maestro_12
                 : highest_channel < 18 ? comms::MaestroModel::mini_maestro_18
                                        : comms::MaestroModel::mini_maestro_24;
  config.min_target =
      comms::maestro::Target::quarter_us(static_cast<std::uint16_t>(std::floor(4.0 * lo)));
  config.max_target =
      comms::maestro::Target::quarter_us(static_cast<std::uint16_t>(std::ceil(4.0 * hi)));
  return config;
}

nlohmann::json counters_json(const comms::dds::InputCounters& c) {
  nlohmann::json j = {{"accepted", c.accepted}, {"rejected", c.rejected_total()}};
  for (std::size_t i = 0; i < comms::dds::input_fault_count; ++i) {
    j["rejected_by_fault"][comms::dds::to_string(static_cast<comms::dds::InputFault>(i))] =
        c.rejected[i];
  }
  return j;
}

// Standard deviation of a growing series, taken in as it grows (no allocation).
struct RunningSpread {
  std::size_t seen = 0;
  double sum = 0.0, sum_sq = 0.0;
  double take(const std::vector<double>& series) {
    for (; seen < series.size(); ++seen) {
      sum += series[seen];
      sum_sq += series[seen] * series[seen];
    }
    if (seen == 0) return 0.0;
    const double n = static_cast<double>(seen), mean = sum / n;
    return std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
  }
};

// The terminal's two streams, which a reader that goes away (a closed pipe or terminal)
// must not stop the run through: the first write that fails silences its stream for the
// rest of the run, and the platform goes on to park as it would have. Inside the frame
// loop a stream is not waited for either: a line a pipe nobody reads has no room for is
// dropped and counted, and the loop keeps its pace.
class Console {
 public:
  template <class... Args>
  void out(fmt::format_string<Args...> format, Args&&... args) {
    write(stdout, out_ok_, fmt::format(format, std::forward<Args>(args)...));
  }
  template <class... Args>
  void err(fmt::format_string<Args...> format, Args&&... args) {
    write(stderr, err_ok_, fmt::format(format, std::forward<Args>(args)...));
  }
  void set_never_waits(bool on) { never_waits_ = on; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  void write(std::FILE* f, bool& ok, const std::string& text) {
    if (!ok) return;
    if (never_waits_) {
      pollfd p{fileno(f), POLLOUT, 0};
      if (!(::poll(&p, 1, 0) == 1 && (p.revents & POLLOUT) != 0)) {
        ++dropped_;
        return;
      }
    }
    ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  }
  bool out_ok_ = true, err_ok_ = true;
  bool never_waits_ = false;
  std::uint64_t dropped_ = 0;
};

int run(const RunOptions& o) {
  if (!o.serial.empty() && o.fast) {
    throw CLI::ValidationError("--serial",
                               "real servos move in real time: --fast would send "
                               "them the whole run in a moment");
  }
  if (o.source == "dds-motion" && o.fast) {
    throw CLI::ValidationError("--source",
                               "an outside simulator's cue comes in real time: --fast "
                               "would run the whole scenario on its first samples");
  }
  Scenario scenario = load_scenario(o.scenario);
  if (!o.aircraft.empty()) scenario.aircraft = o.aircraft;
  if (!o.washout.empty()) scenario.washout = o.washout;
  if (!o.platform.empty()) scenario.platform = o.platform;
  if (o.duration_s) scenario.duration_s = *o.duration_s;
  if (o.rate_hz) scenario.rate_hz = *o.rate_hz;
  const std::filesystem::path out_dir =
      o.out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(o.scenario).stem()
                        : std::filesystem::path(o.out_dir);
  prepare_out_folder(out_dir);

  // Everything that can be wrong in the files fails here, before the first frame.
  Simulator sim(load_run_setup(scenario));
  const Scenario& sc = sim.setup().scenario;
  const double dt = sim.dt_s();

  std::unique_ptr<comms::SerialPort> port;
  std::unique_ptr<comms::MaestroLink> maestro;
  if (!o.serial.empty()) {
    if (sim.setup().geometry.type != platform::ActuatorType::rotary_servo) {
      throw CLI::ValidationError("--serial", "the Maestro drives rotary servos; " +
                                                 sc.platform.string() + " has linear actuators");
    }
    comms::SerialConfig config;
    config.device = o.serial;
    // A link that cannot take a frame waits for room at most a quarter of a frame, in whole
    // milliseconds (none from about 250 Hz on), so the loop keeps its deadlines.
    config.write_wait =
        std::min(config.write_wait, std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::duration<double>(dt / 4.0)));
    port = std::make_unique<comms::SerialPort>(config);
    maestro = std::make_unique<comms::MaestroLink>(*port, maestro_config(sim.setup().geometry));
  }

  // DDS: the state topics out; ControlInput or, with --source dds-motion, MotionInput in.
  const bool motion_from_dds = o.source == "dds-motion";
  if (motion_from_dds && o.joystick) {
    throw CLI::ValidationError("--joystick",
                               "an outside simulator (--source dds-motion) flies "
                               "the aircraft: no joystick to read");
  }
  InputTimeouts timeouts;
  timeouts.lost_timeout_s = o.input_timeout_s;
  std::unique_ptr<comms::dds::Participant> participant;
  std::unique_ptr<DdsPublisher> publisher;
  std::unique_ptr<DdsInput<AeroWorks_ControlInput>> dds_control;
  std::unique_ptr<DdsInput<AeroWorks_MotionInput>> dds_motion;
  if (o.dds || motion_from_dds) {
    comms::dds::DdsConfig config;
    config.domain_id = static_cast<dds_domainid_t>(o.domain);
    config.partition = o.partition;
    if (!o.dds_config.empty())
      config.cyclone_config = "file://" + std::filesystem::absolute(o.dds_config).string();
    participant = std::make_unique<comms::dds::Participant>(config);
    publisher = std::make_unique<DdsPublisher>(*participant, !motion_from_dds);
    if (motion_from_dds) {
      dds_motion =
          std::make_unique<DdsInput<AeroWorks_MotionInput>>(*participant, timeouts.stale_s);
    } else {
      dds_control =
          std::make_unique<DdsInput<AeroWorks_ControlInput>>(*participant, timeouts.stale_s);
    }
  }
  std::optional<comms::InputMapping> mapping;
  std::unique_ptr<comms::Joystick> joystick;
  comms::MappingMemory mapping_memory;
  if (o.joystick) {
    mapping = comms::load_input_mapping(o.input_mapping.empty()
                                            ? std::string(aw::data_dir) + "/input/default.yaml"
                                            : o.input_mapping);
    joystick = std::make_unique<comms::Joystick>(mapping->device_name_contains);
  }

  std::vector<std::string> columns = run_log_columns();
  columns.emplace_back("input_source");  // InputSource (apps/input_sources.hpp)
  columns.emplace_back("input_health");  // LinkHealth: 0 live, 1 holding, 2 lost
  std::vector<ExpectCheck> checks;
  for (const Expectation& x : sc.expect) {
    const auto& cols = columns;  // the log's, input_source and input_health included
    const auto it = std::find(cols.begin(), cols.end(), x.column);
    if (it == cols.end()) {
      throw std::runtime_error(
          fmt::format("{}:{}: expect: no log column '{}'", sc.file, x.line, x.column));
    }
    checks.push_back({x, static_cast<std::size_t>(it - cols.begin()), std::nullopt});
  }
  // summary.json is written after the park: a place it cannot be written is said now,
  // before the log is begun, and an older run's summary never stands beside this run's log.
  const std::filesystem::path summary_path = out_dir / "summary.json";
  if (!std::ofstream(summary_path)) {
    throw std::runtime_error(summary_path.string() + ": cannot create: " + std::strerror(errno));
  }
  CsvLog log(out_dir / "log.csv", columns);

  install_stop_handlers();
  Console console;
  RealtimeScheduling scheduling;
  if (o.realtime && !o.fast) {
    scheduling = enable_realtime(o.rt_priority);
    if (!scheduling.problem.empty()) {
      console.err("aeroworks run: --realtime: {}; the rest is in force\n", scheduling.problem);
    }
  } else if (o.realtime) {
    scheduling.problem = "not applied: --fast runs no real-time frame loop";
    console.err("aeroworks run: --realtime {}\n", scheduling.problem);
  }
  FramePacer pacer(sc.rate_hz);
  pacer.set_fast(o.fast);
  const bool terminal = !o.quiet && isatty(STDOUT_FILENO);
  sim.engage();
  for (const Event& e : events_between(sc, -1.0, 0.0)) sim.apply(e);

  std::vector<double> row, compute_s;
  // The frame count, plus the parking at the end (twice over, for a park that starts over
  // after a reconnect): the timing series then grows without reallocating in the loop. At
  // most an hour's frames (29 MB at 1000 Hz) are reserved: a longer run grows it, one copy
  // per doubling, and a frame that takes it overruns.
  const double reserved_frames =
      (std::min(sc.duration_s, 3600.0) + 2.0 * MotionTiming{}.park_s) * sc.rate_hz + 1024.0;
  compute_s.reserve(static_cast<std::size_t>(reserved_frames));
  std::vector<comms::maestro::Target> targets;  // reused: no allocation in the frame loop
  targets.reserve(6);
  std::string stop_reason = "end of scenario";
  double stop_t_s = 0.0;  // when the run began to park
  std::string log_error;  // the log's first failed write; no row is written after it
  // As if connected before the first frame, so that a port that could not be opened is said.
  comms::LinkState serial_state = comms::LinkState::connected;
  nlohmann::json serial_events = nlohmann::json::array();
  bool parking = false;
  int signals_at_park = 0;  // the stop signals that had come when the park began
  double max_speed = 0.0;
  std::array<double, 6> lo{}, hi{};
  std::uint64_t frames = 0, serial_sent = 0, serial_dropped = 0;
  std::uint16_t maestro_errors_said = 0;
  bool refused_last = false;  // the last frame refused by the connected port
  bool stall_said = false;    // the link's full output, said on stderr and shown by COM
  double last_stall_s = 0.0;  // the last frame that found it full
  // The last command the servos were sent, and how many times the port had connected.
  struct SentCommand {
    platform::Pose pose;
    platform::PerLeg positions;
  };
  std::optional<SentCommand> sent;
  std::uint64_t connects_seen = 0;
  const double wall_start = monotonic_s();
  const double cpu_start = process_cpu_s();
  double next_status = 0.0;
  aircraft::ControlInputs controls = controls_at(sc, 0.0);
  std::optional<ExternalCue> external;
  if (dds_motion) external = ExternalCue{};  // at rest until the first sample
  ArbiterState arbiter;
  MotionHoldState motion_hold;
  InputSource source = dds_motion ? InputSource::dds_motion : InputSource::script;
  bool motion_heard = false;  // a MotionInput sample has come (--source dds-motion)
  LinkHealth health = LinkHealth::live;
  bool dds_pause_level = false;
  nlohmann::json input_events = nlohmann::json::array();
  std::uint64_t inputs_lost = 0, inputs_restored = 0;
  std::vector<double> publish_s;
  if (publisher) publish_s.reserve(compute_s.capacity());  // as compute_s: no growth per frame
  RunningSpread jitter;
  FrameTiming timing;
  timing.rate_hz = sc.rate_hz;
  // An event: on stderr, and listed with its time in one of summary.json's event lists
  // (note: a lost or returning source, a change of source).
  const auto record = [&](nlohmann::json& events, double t_s, const std::string& text) {
    events.push_back({{"t_s", t_s}, {"event", text}});
    console.err("{}aeroworks run: t {:.2f} s: {}\n", terminal ? "\r\x1b[K" : "", t_s, text);
  };
  const auto note = [&](double t_s, const std::string& text) { record(input_events, t_s, text); };
  // Cyclone DDS's own messages (comms/dds/cyclone_log.hpp): the first few are on stderr as
  // Cyclone wrote them; the rest are said here as counts, at most every 5 s of frame time.
  nlohmann::json dds_events = nlohmann::json::array();
  std::uint64_t dds_messages_said = 0;
  double next_dds_check = 0.0, next_dds_report = 0.0;
  const auto report_dds_log = [&](double t_s, bool last) {
    if (!participant || (!last && t_s < next_dds_check)) return;
    next_dds_check = t_s + 1.0;
    const comms::dds::CycloneLogCounts c = comms::dds::cyclone_log_counts();
    if (c.messages <= std::max(dds_messages_said, c.shown) || (!last && t_s < next_dds_report)) {
      return;
    }
    next_dds_report = t_s + 5.0;
    dds_messages_said = c.messages;
    record(dds_events, t_s,
           fmt::format("Cyclone DDS: {} messages since the start, {} shown ({} of them samples "
                       "that could not be deserialized: malformed, and dropped)",
                       c.messages, c.shown, c.malformed_samples));
  };

  console.set_never_waits(true);
  // Each frame takes the inputs and events timed since the last frame's start: those at 0
  // were applied above. After the scenario's frames, the park's.
  const std::int64_t scenario_frames = frame_count(sc.duration_s, sc.rate_hz);
  for (std::int64_t k = 0;; ++k) {
    const double t = frame_start_s(k, sc.rate_hz);
    const double t_before = k == 0 ? 0.0 : frame_start_s(k - 1, sc.rate_hz);
    if (!parking &&
        (stop_requested() || k >= scenario_frames || sim.last().frozen || !log_error.empty())) {
      stop_t_s = sim.last().t_s;
      stop_reason = stop_requested()     ? "stopped by signal"
                    : sim.last().frozen  ? sim.last().fault
                    : !log_error.empty() ? "log write failed"
                                         : stop_reason;
      sim.pause();  // the aircraft stops; the platform parks smoothly from where it is
      sim.park();
      parking = true;
      signals_at_park = stop_signal_count();
    }
    if (parking && sim.parked()) break;
    // A park takes 3 s; one restarted by a link that keeps coming back (each reconnect
    // goes on from the held targets) could take for ever. Ten times that ends the run.
    if (parking && sim.last().t_s - stop_t_s > 10.0 * MotionTiming{}.park_s) {
      console.err(
          "{}aeroworks run: t {:.2f} s: the platform did not finish parking in {:g} s; "
          "stopping (summary.json: parked false)\n",
          terminal ? "\r\x1b[K" : "", sim.last().t_s, 10.0 * MotionTiming{}.park_s);
      break;
    }
    pacer.wait_next();
    const double started = monotonic_s();
    if (!parking) {
      const aircraft::ControlInputs script = controls_at(sc, t);
      for (const Event& e : events_between(sc, t_before, t)) sim.apply(e);
      const double now_s = monotonic_s();
      const LinkHealth health_before = health;
      const InputSource source_before = source;
      LinkEvents link;
      if (dds_motion) {
        dds_motion->update(now_s);
        std::optional<ExternalCue> sample;
        if (dds_motion->last()) sample = cue_from(*dds_motion->last());
        // The outside simulator's first sample takes the platform over from rest at neutral.
        if (sample && !motion_heard) note(t, "motion from the DDS MotionInput: it drives");
        motion_heard = motion_heard || sample.has_value();
        const MotionDecision m = hold_motion(timeouts, motion_hold, sample, dds_motion->live(), dt);
        external = m.cue;
        health = m.health;
        link = m.events;
        controls = script;
      } else {
        ArbiterInputs in;
        in.script = script;
        if (dds_control) {
          dds_control->update(now_s);
          if (const auto& c = dds_control->last()) {
            in.dds.live = dds_control->live();
            in.dds.controls = controls_from(*c, script);
            if (dds_control->fresh() && c->pause != dds_pause_level) {
              in.dds.pause = c->pause ? PauseRequest::pause : PauseRequest::resume;
              dds_pause_level = c->pause;
            }
          }
        }
        if (joystick) {
          const comms::PilotCommands p =
              comms::map_controls(*mapping, joystick->poll(), mapping_memory);
          in.joystick.live = p.device_connected;
          in.joystick.controls = controls_from(p, script);
          if (p.pause_pressed) in.joystick.pause = PauseRequest::toggle;
        }
        const ArbiterDecision d = arbitrate(timeouts, arbiter, in, dt);
        controls = d.controls;
        health = d.health;
        source = d.source;
        link = d.events;
        switch (d.pause) {
          case PauseRequest::none: break;
          case PauseRequest::pause: sim.pause(); break;
          case PauseRequest::resume: sim.resume(); break;
          case PauseRequest::toggle: sim.last().paused ? sim.resume() : sim.pause(); break;
        }
      }
      if (link.lost_now) {
        sim.input_lost();
        ++inputs_lost;
      }
      if (link.restored_now) {
        sim.input_restored();
        ++inputs_restored;
      }
      if (const auto text = describe(source, health_before, health, timeouts.lost_timeout_s)) {
        note(t, *text);
      } else if (source != source_before) {
        note(t, fmt::format("controls from the {}", to_string(source)));
      }
    }
    if (maestro) {
      // The link is serviced (and reconnects) before the frame: back after a loss, the
      // servos hold the last targets that reached them, and this frame's command goes on
      // from there. Connected for the first time after the first frame, they have heard
      // nothing of this run: they are where the last one parked them, and the platform
      // rises from the park pose into the cue.
      maestro->service();
      const std::uint64_t connects = port->counters().connects;
      if (connects > connects_seen && frames > 0) {
        if (sent && connects_seen > 0) {
          sim.actuators_rest_at(sent->pose, sent->positions);
        } else if (!sent) {
          sim.actuators_rest_in_park();
        }
      } else if (refused_last) {
        // The last frame was refused by the connected port (its output full): the servos
        // hold what last got through. The limiter goes on from there within the servos'
        // limits; the supervisor's moves, a park among them, run on (restarting them at
        // every refusal would never let a park end on a link that drains too slowly).
        if (sent) {
          sim.actuators_held_at(sent->pose, sent->positions);
        } else {
          sim.actuators_held_at(sim.park_command().pose, sim.park_command().positions);
        }
      }
      connects_seen = connects;
    }
    const FrameOutput& f = sim.frame(controls, external);
    report_dds_log(f.t_s, false);
    if (maestro) {
      // A serial link that fails, is lost or comes back: said on stderr with its reason.
      if (port->state() != serial_state) {
        serial_state = port->state();
        const std::string text =
            serial_state == comms::LinkState::connected
                ? fmt::format("serial {}: connected", o.serial)
                : fmt::format("serial {}: {}; retrying", o.serial,
                              port->last_error().empty() ? "not connected" : port->last_error());
        record(serial_events, f.t_s, text);
      }
      // A link whose output stays full (the device takes nothing): said when it begins and
      // when it has drained again for a second, so a link on the edge is not said at every
      // frame; COM shows it meanwhile.
      if (port->stalled()) last_stall_s = f.t_s;
      if (port->stalled() && !stall_said) {
        stall_said = true;
        record(serial_events, f.t_s,
               fmt::format("serial {}: the device takes no data; dropping frames until it does",
                           o.serial));
      } else if (stall_said &&
                 (port->state() != comms::LinkState::connected || f.t_s - last_stall_s >= 1.0)) {
        stall_said = false;
        if (port->state() == comms::LinkState::connected) {
          record(serial_events, f.t_s, fmt::format("serial {}: takes data again", o.serial));
        }
      }
      // An error bit the Maestro reports (Get Errors) for the first time: said once.
      if (const std::uint16_t fresh = maestro->errors_seen().bits & ~maestro_errors_said) {
        maestro_errors_said |= fresh;
        record(serial_events, f.t_s,
               fmt::format("serial {}: the Maestro reports {}", o.serial,
                           fmt::join(comms::maestro::ErrorFlags{fresh}.names(), ", ")));
      }
      targets.clear();
      for (const std::uint16_t q : f.maestro_targets) {
        if (const auto target = comms::maestro::Target::try_pulse_us(q / 4.0))
          targets.push_back(*target);
      }
      const bool ok = targets.size() == f.maestro_targets.size();
      // A target that cannot be encoded is never sent: the frame is dropped and counted.
      // Nor is a frame while the link is down: it reconnects in service() alone, above. A
      // pending frame is written whole before the next one: it reaches the servos too.
      const bool connected = port->state() == comms::LinkState::connected;
      if (ok && connected && maestro->send_targets(targets) != comms::WriteResult::dropped) {
        ++serial_sent;
        sent = SentCommand{f.command.pose, f.command.positions};
        refused_last = false;
      } else {
        ++serial_dropped;
        refused_last = connected;
      }
    }
    compute_s.push_back(monotonic_s() - started);
    if (publisher) {
      const double publish_started = monotonic_s();
      timing.compute_s = compute_s.back();
      timing.jitter_s = jitter.take(pacer.wakeup_jitter_s());
      timing.frames = frames + 1;
      timing.overruns = pacer.overruns();
      // DDS's COM is the port's state (open or not), as the topics document it.
      publisher->publish(f, com_of(port.get(), false) == ComState::connected, timing);
      publish_s.push_back(monotonic_s() - publish_started);
    }
    run_log_row(f, row);
    row.push_back(static_cast<double>(source));
    row.push_back(static_cast<double>(health));
    // A log that cannot be written (a full disk) ends the run, as a fault does: the
    // platform parks, and the run fails naming the file.
    if (log_error.empty()) {
      try {
        log.row(row);
      } catch (const std::runtime_error& e) {
        log_error = e.what();
        if (!parking) note(f.t_s, fmt::format("{}: parking", log_error));
      }
    }
    for (ExpectCheck& c : checks) {
      if (f.t_s >= c.limit.after_s) ++c.rows;
      if (!c.violation) c.violation = check(c, f.t_s, row[c.column]);
    }
    for (std::size_t i = 0; i < 6; ++i) {
      max_speed = std::max(max_speed, std::abs(f.command.velocities[i]));
      const double v = i < 3 ? f.platform_displacement_m[static_cast<Eigen::Index>(i)]
                             : (i == 3   ? f.command.pose.roll_rad
                                : i == 4 ? f.command.pose.pitch_rad
                                         : f.command.pose.yaw_rad);
      lo[i] = std::min(lo[i], v);
      hi[i] = std::max(hi[i], v);
    }
    ++frames;
    if (!o.quiet && f.t_s >= next_status) {
      next_status = f.t_s + (o.fast ? 1.0 : 0.25);
      std::string line =
          o.fast
              ? format_progress(std::min(f.t_s, sc.duration_s), sc.duration_s) +
                    (parking ? "  parking" : "")
              : format_status(status_of(f, com_of(port.get(), stall_said), !dds_motion), terminal);
      if (health != LinkHealth::live) {
        line += fmt::format("  INPUT {}: {}", health == LinkHealth::holding ? "HOLD" : "LOST",
                            to_string(source));
      }
      if (terminal) {
        console.out("\r{}\x1b[K", line);
      } else {
        console.out("{}\n", line);
      }
    }
  }
  if (log_error.empty()) {
    try {
      log.flush();
    } catch (const std::runtime_error& e) {
      log_error = e.what();
    }
  }
  if (maestro) {
    // The park's last frame may still be going out: give it up to 0.2 s to finish, or
    // count it as not sent.
    const double give_up = monotonic_s() + 0.2;
    while (port->has_pending_tail() && port->state() == comms::LinkState::connected &&
           monotonic_s() < give_up) {
      port->service();
      if (port->has_pending_tail()) poll(nullptr, 0, 1);
    }
    if (port->has_pending_tail()) {
      --serial_sent;
      ++serial_dropped;
    }
  }
  const double wall_s = monotonic_s() - wall_start;
  const double cpu_s = process_cpu_s() - cpu_start;
  leave_realtime(scheduling);
  console.set_never_waits(false);
  if (!o.quiet && terminal) console.out("\n");

  // summary.json: what a reviewer of the run wants on one page.
  nlohmann::json s;
  s["aeroworks_version"] = aw::version;
  s["scenario"] = sc.file;
  s["aircraft"] = sc.aircraft.string();
  s["washout"] = sc.washout.string();
  s["platform"] = sc.platform.string();
  s["rate_hz"] = sc.rate_hz;
  s["duration_s"] = sc.duration_s;
  s["simulated_s"] = sim.last().t_s;
  s["frames"] = frames;
  s["stop_reason"] = stop_reason;
  s["parked"] = sim.parked();
  if (!log_error.empty()) s["log_error"] = log_error;
  const char* axes[6] = {"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (std::size_t i = 0; i < 6; ++i) {
    const double k = i < 3 ? 1.0 : units::to_deg(1.0);
    s["max_excursion"][axes[i]] = {{"min", lo[i] * k}, {"max", hi[i] * k}};
  }
  const platform::MotionLimiterState& lim = sim.limiter();
  s["frames_limited"] = {{"any", lim.limited_frames},
                         {"pose", lim.pose_limited_frames},
                         {"rate", lim.rate_limited_frames},
                         {"rejected", lim.rejected_frames},
                         {"abrupt_stops", lim.abrupt_stops}};
  s["max_actuator_speed"] = max_speed;
  s["max_actuator_speed_unit"] =
      sim.setup().geometry.type == platform::ActuatorType::rotary_servo ? "rad/s" : "m/s";
  s["cue_scores"] = scores_json(sim.cue_scores());
  s["washout_faults"] = sim.last().washout.fault_count;
  // Status and event lines a stdout or stderr without room could not take in the loop.
  s["console_lines_dropped"] = console.dropped();
  const auto stats = sim.integrator_stats();
  s["integrator"] = {{"steps", stats.steps},
                     {"rhs_evaluations", stats.rhs_evaluations},
                     {"jacobian_evaluations", stats.jacobian_evaluations},
                     {"jacobians_reused", stats.jacobians_reused},
                     {"jacobian_refreshes", stats.jacobian_refreshes},
                     {"restarts", stats.reinits},
                     {"method_switches", stats.method_switches}};
  s["timing"] = {{"compute", timing_json(summarize(compute_s))},
                 {"wakeup_jitter", timing_json(summarize(pacer.wakeup_jitter_s()))},
                 {"overruns", pacer.overruns()},
                 {"fast", o.fast},
                 {"wall_s", wall_s},
                 {"real_time_factor", wall_s > 0.0 ? sim.last().t_s / wall_s : 0.0},
                 // The frame loop's CPU time, all threads, and its share of one core.
                 {"cpu_s", cpu_s},
                 {"cpu_share", wall_s > 0.0 ? cpu_s / wall_s : 0.0},
                 {"scheduling",
                  {{"policy", scheduling.fifo ? "SCHED_FIFO" : "SCHED_OTHER"},
                   {"priority", scheduling.fifo ? scheduling.priority : 0},
                   {"memory_locked", scheduling.locked},
                   {"timer_slack_ns", pacer.timer_slack_ns()},
                   {"problem", scheduling.problem}}}};
  if (maestro) {
    s["serial"] = {{"device", o.serial},
                   {"frames_sent", serial_sent},
                   {"frames_dropped", serial_dropped},
                   {"disconnects", port->counters().disconnects},
                   // Times the output stayed full through a whole wait for room.
                   {"stalls", port->counters().stalls},
                   // Whether the servos heard the last frame (the park) at all.
                   {"connected_at_end", port->state() == comms::LinkState::connected},
                   // Get Errors: how many replies had a bit set, and every bit seen.
                   {"error_reports", maestro->counters().error_reports},
                   {"errors_seen", maestro->errors_seen().names()},
                   {"events", serial_events}};
  }
  nlohmann::json& inputs = s["inputs"];
  inputs["lost_timeout_s"] = timeouts.lost_timeout_s;
  inputs["lost"] = inputs_lost;
  inputs["restored"] = inputs_restored;
  inputs["events"] = input_events;
  if (dds_control) inputs["dds_control"] = counters_json(dds_control->counters());
  if (dds_motion) inputs["dds_motion"] = counters_json(dds_motion->counters());
  if (joystick) {
    inputs["joystick"] = {{"opened", joystick->counters().opened},
                          {"unplugged", joystick->counters().unplugged}};
  }
  if (publisher) {
    s["dds"] = {{"domain", o.domain},
                {"partition", o.partition},
                {"config", participant->config().cyclone_config},
                {"samples_written", publisher->samples_written()},
                {"status_written", publisher->status_written()},
                {"write_errors", publisher->write_errors()},
                {"publish", timing_json(summarize(publish_s))}};
    report_dds_log(sim.last().t_s, true);
    const comms::dds::CycloneLogCounts c = comms::dds::cyclone_log_counts();
    s["dds"]["cyclone_messages"] = c.messages;
    s["dds"]["malformed_samples"] = c.malformed_samples;
    s["dds"]["first_malformed"] = c.first_malformed;
    s["dds"]["events"] = dds_events;
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const ExpectCheck& c : checks) {
    if (c.violation) failed.push_back(*c.violation);
  }
  s["expect_failures"] = failed;
  // A check that applied to no row (its after_s beyond a shortened run) passed by default:
  // said, not counted as passed.
  nlohmann::json unchecked = nlohmann::json::array();
  for (const ExpectCheck& c : checks) {
    if (c.rows > 0) continue;
    unchecked.push_back(fmt::format(
        "{} (expect, line {}): no row was checked, after_s {:g} s; the run's last row is at "
        "{:.3f} s",
        c.limit.column, c.limit.line, c.limit.after_s, sim.last().t_s));
    console.err("aeroworks run: {}\n", unchecked.back().get<std::string>());
  }
  s["expect_unchecked"] = unchecked;
  {
    std::ofstream f(summary_path);
    f << s.dump(2) << "\n";
    f.close();
    if (!f) {
      console.err("aeroworks run: {}: write failed: {}\n", summary_path.string(),
                  std::strerror(errno));
      return 1;
    }
  }

  if (!log_error.empty()) {
    remove_plots(out_dir, "motion");  // an older run's would pass for this log's
    console.err("aeroworks run: {} (the log ends early; no plots)\n", log_error);
    return 1;
  }
  // A stop signal that comes once the park began (the park itself runs on, to the end)
  // cuts the plots: a long log's take seconds.
  std::string plot_error;
  const auto stop_plots = [&signals_at_park] { return stop_signal_count() > signals_at_park; };
  if (!draw_plots(out_dir / "log.csv", out_dir, "motion", motion_panels(), plot_error, {},
                  stop_plots)) {
    console.err("aeroworks run: no plots: {}\n", plot_error);
  }
  if (!o.quiet) {
    console.out("{}: {:.1f} s simulated in {:.2f} s ({}), {} in {}\n", sc.file, sim.last().t_s,
                wall_s, stop_reason, plot_error.empty() ? "log and plots" : "log (no plots)",
                out_dir.string());
  }
  for (const nlohmann::json& v : failed)
    console.err("aeroworks run: {}: {}\n", sc.file, v.get<std::string>());
  // A fault froze the aircraft: the scenario was not flown to its end.
  if (sim.last().frozen) {
    console.err("aeroworks run: {}: stopped by a fault at {:.3f} s: {}\n", sc.file, stop_t_s,
                sim.last().fault);
  }
  return failed.empty() && !sim.last().frozen ? 0 : 1;
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd =
      app.add_subcommand("run", "Run a scenario through the whole chain and drive the platform");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file (default: the takeoff scenario)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--aircraft", o->aircraft, "Override the scenario's aircraft file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--washout", o->washout, "Override the scenario's washout file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--platform", o->platform, "Override the scenario's platform file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--duration", o->duration_s, "Override the duration, s")
      ->check(finite_range(0.0, 86400.0));
  cmd->add_option("--rate", o->rate_hz, "Override the frame rate, Hz")
      ->check(finite_range(20.0, 1000.0));
  cmd->add_flag("--fast", o->fast, "Run as fast as possible (batch), with a progress bar");
  cmd->add_flag("--quiet", o->quiet, "No status line");
  cmd->add_flag("--realtime", o->realtime,
                "Run the frame loop under SCHED_FIFO with its memory locked (needs root or "
                "CAP_SYS_NICE and CAP_IPC_LOCK; else runs on at normal priority)");
  cmd->add_option("--rt-priority", o->rt_priority, "SCHED_FIFO priority with --realtime")
      ->check(CLI::Range(1, 99))
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir,
                  "Folder for log.csv, summary.json and plots (default out/SCENARIO)")
      ->check(non_empty_name("a folder name"));
  cmd->add_option("--serial", o->serial, "Serial device of the Pololu Maestro (e.g. /dev/ttyACM0)")
      ->check(non_empty_name("a device name"));
  cmd->add_flag("--dds", o->dds,
                "Publish AircraftState (not with --source dds-motion), MotionCue, PlatformState "
                "and SimStatus on DDS and take the controls from a DDS ControlInput writer when "
                "one is live");
  cmd->add_option("--dds-config", o->dds_config,
                  "Cyclone DDS XML file (default: $CYCLONEDDS_URI, else data/dds/loopback.xml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--domain", o->domain, "DDS domain id")->check(CLI::Range(0, 230));
  cmd->add_option("--partition", o->partition, "DDS partition")->capture_default_str();
  cmd->add_flag("--joystick", o->joystick, "Fly with a joystick (SDL2) when one is plugged in");
  cmd->add_option("--input", o->input_mapping,
                  "Joystick mapping file (default data/input/default.yaml); implies --joystick")
      ->check(CLI::ExistingFile);
  cmd->add_option("--source", o->source,
                  "Where the motion comes from: the built-in aircraft, or an outside "
                  "simulator's DDS MotionInput (implies --dds)")
      ->check(CLI::IsMember({"aircraft", "dds-motion"}))
      ->capture_default_str();
  CLI::Option* input_timeout =
      cmd->add_option("--input-timeout", o->input_timeout_text,
                      "How long a lost input is held before the platform washes out to neutral "
                      "(default 2 s; a unit suffix is allowed: 500ms)");
  cmd->callback([o, input_timeout, &exit_code] {
    if (!o->input_mapping.empty()) o->joystick = true;
    if (input_timeout->count() > 0) {
      try {
        o->input_timeout_s = units::parse_quantity(o->input_timeout_text, units::Dimension::time);
      } catch (const std::exception& e) {
        throw CLI::ValidationError("--input-timeout", e.what());
      }
      if (!(o->input_timeout_s > 0.0 && o->input_timeout_s <= 600.0))
        throw CLI::ValidationError("--input-timeout", "must be between 0 and 600 s");
    }
    exit_code = run(*o);
  });
}

}  // namespace aw::apps
