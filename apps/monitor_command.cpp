// aeroworks monitor: the reference cockpit display. Subscribes to the simulator's state
// topics (their meanings: apps/dds_publish.hpp) and prints a live line a few times a second.
#include "apps/commands.hpp"
#include "apps/csv_log.hpp"
#include "apps/monitor_line.hpp"
#include "apps/signals.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/units.hpp"
#include "comms/dds/cyclone_log.hpp"
#include "comms/dds/endpoint.hpp"
#include "comms/dds/fields.hpp"

namespace aw::apps {
namespace {

namespace dds = aw::comms::dds;
using Clock = std::chrono::steady_clock;

constexpr int exit_nothing_heard = 3;

struct MonitorOptions {
  int domain = 0;
  std::string partition = "aeroworks";
  std::string dds_config;  // empty: $CYCLONEDDS_URI, else data/dds/loopback.xml
  std::string record_csv;
  long count = 0;             // lines to print; 0: no limit
  std::string duration_text;  // as typed, with an optional unit suffix
  double duration_s = 0;      // 0: no limit
  double line_rate_hz = 4;
  std::string secure_dir;  // set: join the secured domain with this identity
  std::string identity = "observer";
};

// One CSV row per number: receive_time_s, source_unix_time_s, topic, field, value. Written
// in whole rows (CsvLog): a write that fails (a full disk, the file size limit) or a stop
// leaves a file whose every row has its five cells.
class Recorder {
 public:
  explicit Recorder(const std::string& path)
      : log_(path, {"receive_time_s", "source_unix_time_s", "topic", "field", "value"}) {}
  // Throws std::runtime_error naming the file when a write fails.
  template <class T>
  void record(std::string_view topic, const dds::Received<T>& r, double receive_time_s) {
    const double source_s = static_cast<double>(r.source_ns) * 1e-9;
    dds::for_each_field(r.value, [&](const std::string& field, double value) {
      log_.text_row(
          fmt::format("{:.6f},{:.6f},{},{},{}", receive_time_s, source_s, topic, field, value));
    });
  }
  void flush() { log_.flush(); }

 private:
  CsvLog log_;
};

// The newest sample of one topic, and how many arrived.
template <class T>
struct Latest {
  std::optional<T> value;
  long received = 0;
};

int run_monitor(const MonitorOptions& o) {
  dds::DdsConfig config;
  config.domain_id = static_cast<dds_domainid_t>(o.domain);
  config.partition = o.partition;
  if (!o.dds_config.empty())
    config.cyclone_config = "file://" + std::filesystem::absolute(o.dds_config).string();
  if (!o.secure_dir.empty()) config.security = dds::security_files_in(o.secure_dir, o.identity);
  const dds::Participant participant(config);
  // Each reader keeps what arrives between two takes: the loop wakes on the aircraft's
  // stream (or every 50 ms without one), and the other topics of a frame may land after
  // its take, beside the next frame's. 256 holds 50 ms at 1000 Hz with room to spare.
  constexpr std::int32_t depth = 256;
  const dds::Reader<AeroWorks_AircraftState> aircraft(participant, depth);
  const dds::Reader<AeroWorks_MotionCue> cue(participant, depth);
  const dds::Reader<AeroWorks_PlatformState> platform(participant, depth);
  const dds::Reader<AeroWorks_SimStatus> status(participant, depth);
  // Inputs are only recorded; the monitor never acts on them.
  std::optional<dds::Reader<AeroWorks_ControlInput>> control;
  std::optional<dds::Reader<AeroWorks_MotionInput>> motion;
  std::unique_ptr<Recorder> recorder;
  if (!o.record_csv.empty()) {
    recorder = std::make_unique<Recorder>(o.record_csv);
    control.emplace(participant, depth);
    motion.emplace(participant, depth);
  }
  fmt::print(stderr, "aeroworks monitor: domain {}, partition '{}', {}\n", o.domain, o.partition,
             config.cyclone_config);

  // SIGINT, SIGTERM and SIGHUP end the loop; the record is closed on whole rows, and the
  // process then ends by the signal (main).
  install_stop_handlers();
  std::string record_error;

  Latest<AeroWorks_AircraftState> a;
  Latest<AeroWorks_MotionCue> m;
  Latest<AeroWorks_PlatformState> p;
  Latest<AeroWorks_SimStatus> s;
  long inputs = 0;
  const auto start = Clock::now();
  const auto line_period = std::chrono::duration<double>(1.0 / o.line_rate_hz);
  auto next_line = start + std::chrono::duration_cast<Clock::duration>(line_period);
  long lines = 0;

  auto drain = [&](const auto& reader, auto& latest, std::string_view topic) {
    const double now_s = std::chrono::duration<double>(Clock::now() - start).count();
    for (const auto& r : reader.take()) {
      if (!r.valid_data) continue;
      latest.value = r.value;
      ++latest.received;
      if (!recorder) continue;
      try {
        recorder->record(topic, r, now_s);
      } catch (const std::runtime_error& e) {
        // The display goes on; the record stops, on its last whole row.
        record_error = e.what();
        fmt::print(stderr, "aeroworks monitor: --record: {}; recording stopped\n", record_error);
        recorder.reset();
      }
    }
  };

  while (!stop_requested()) {
    const auto now = Clock::now();
    if (o.duration_s > 0 && now - start >= std::chrono::duration<double>(o.duration_s)) break;
    // Sleep on the aircraft stream, the fastest one, but never past the next line (and not
    // at all when that line is already due: a negative timeout is a bad parameter to DDS).
    (void)aircraft.wait(std::clamp<Clock::duration>(next_line - now, Clock::duration::zero(),
                                                    std::chrono::milliseconds(50)));
    drain(aircraft, a, "AircraftState");
    drain(cue, m, "MotionCue");
    drain(platform, p, "PlatformState");
    drain(status, s, "SimStatus");
    if (control) {
      Latest<AeroWorks_ControlInput> c;
      drain(*control, c, "ControlInput");
      inputs += c.received;
    }
    if (motion) {
      Latest<AeroWorks_MotionInput> mi;
      drain(*motion, mi, "MotionInput");
      inputs += mi.received;
    }
    if (Clock::now() >= next_line) {
      next_line += std::chrono::duration_cast<Clock::duration>(line_period);
      const bool heard = a.received + m.received + p.received + s.received > 0;
      if (heard) {
        const bool alive =
            aircraft.liveliness().alive_writers + status.liveliness().alive_writers > 0;
        fmt::print("{}\n", monitor_line(a.value, p.value, s.value, alive));
        // A reader that went away (`monitor | head`): SIGPIPE is ignored, so the failed
        // write is the sign to stop, with the record closed as for a signal.
        if (std::fflush(stdout) != 0) break;
        if (o.count > 0 && ++lines >= o.count) break;
      }
    }
  }
  if (recorder) {
    try {
      recorder->flush();
    } catch (const std::runtime_error& e) {
      record_error = e.what();
      fmt::print(stderr, "aeroworks monitor: --record: {}\n", record_error);
    }
    recorder.reset();
  }

  const long total = a.received + m.received + p.received + s.received + inputs;
  fmt::print(stderr,
             "aeroworks monitor: received AircraftState {}, MotionCue {}, PlatformState {}, "
             "SimStatus {}, inputs {}\n",
             a.received, m.received, p.received, s.received, inputs);
  const comms::dds::CycloneLogCounts log = comms::dds::cyclone_log_counts();
  if (log.messages > log.shown) {
    fmt::print(stderr,
               "aeroworks monitor: Cyclone DDS: {} messages, {} shown ({} of them samples that "
               "could not be deserialized: malformed, and dropped)\n",
               log.messages, log.shown, log.malformed_samples);
  }
  if (total == 0) {
    fmt::print(stderr, "aeroworks monitor: nothing heard on domain {}, partition '{}'\n", o.domain,
               o.partition);
    return record_error.empty() ? exit_nothing_heard : 1;
  }
  return record_error.empty() ? 0 : 1;
}

}  // namespace

void register_monitor_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<MonitorOptions>();
  CLI::App* cmd = app.add_subcommand(
      "monitor",
      "Subscribe to the simulator's DDS topics and print a live status line (the reference "
      "cockpit display). Network: data/dds/loopback.xml unless CYCLONEDDS_URI is set.");
  cmd->add_option("--domain", options->domain, "DDS domain id")->check(CLI::Range(0, 230));
  cmd->add_option("--partition", options->partition, "DDS partition");
  cmd->add_option("--dds-config", options->dds_config,
                  "Cyclone DDS XML file (default: $CYCLONEDDS_URI, else data/dds/loopback.xml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--record", options->record_csv,
                  "record every sample of every topic to this CSV file "
                  "(columns receive_time_s,source_unix_time_s,topic,field,value)")
      ->check(non_empty_name("a file name"));
  cmd->add_option("--count", options->count, "stop after this many lines")
      ->check(CLI::Validator(
          [](std::string& text) {
            long n = 0;
            std::size_t used = 0;
            try {
              n = std::stol(text, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            return used == text.size() && n >= 1 ? std::string()
                                                 : "must be a whole number of lines, 1 or more";
          },
          "LINES>=1"));
  cmd->add_option("--duration", options->duration_text,
                  "stop after this long (seconds, or with a suffix: 500ms, 2min)")
      ->check(non_empty_name("a duration"));
  cmd->add_option("--rate", options->line_rate_hz, "lines per second")
      ->check(finite_range(0.1, 100.0));
  CLI::Option* secure_dir = cmd->add_option("--secure-dir", options->secure_dir,
                                            "join the secured domain with the certificates of "
                                            "scripts/make-dds-security in this directory")
                                ->check(non_empty_name("a folder name"));
  // Without --secure-dir an identity would be taken and ignored.
  cmd->add_option("--identity", options->identity, "identity in --secure-dir")
      ->capture_default_str()
      ->check(non_empty_name("an identity"))
      ->needs(secure_dir);
  cmd->callback([options, &exit_code] {
    if (!options->duration_text.empty()) {
      try {
        options->duration_s =
            aw::units::parse_quantity(options->duration_text, aw::units::Dimension::time);
      } catch (const std::exception& e) {
        throw CLI::ValidationError("--duration", e.what());
      }
      if (!(options->duration_s > 0)) throw CLI::ValidationError("--duration", "must be positive");
    }
    exit_code = run_monitor(*options);
  });
}

}  // namespace aw::apps
