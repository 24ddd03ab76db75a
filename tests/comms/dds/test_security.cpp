// The secured domain (data/dds/security/, scripts/make-dds-security): only a participant
// whose permissions grant it may publish ControlInput. Three writers in other processes:
// an unauthenticated one (no security), an authenticated one without the grant
// (observer) and the authorised cockpit. Only the cockpit may be heard.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "comms/dds/input_reader.hpp"
#include "tests/comms/dds/dds_test_support.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;
using namespace std::chrono_literals;

namespace {

// A fresh test CA, identities and signed documents; deleted with the object.
class TestPki {
 public:
  TestPki()
      : dir_(std::filesystem::temp_directory_path() / ("aw-dds-pki-" + std::to_string(getpid()))) {
    const std::string command =
        std::string(AW_SOURCE_DIR) + "/scripts/make-dds-security " + dir_.string() + " >/dev/null";
    ok_ = std::system(command.c_str()) == 0;
  }
  TestPki(const TestPki&) = delete;
  TestPki& operator=(const TestPki&) = delete;
  ~TestPki() { std::filesystem::remove_all(dir_); }
  bool ok() const { return ok_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  bool ok_ = false;
};

}  // namespace

TEST_CASE("on the secured domain an unauthorised ControlInput writer is not heard") {
  const TestPki pki;
  REQUIRE(pki.ok());
  dds::DdsConfig config = t::loopback_test_config("secure");
  config.security = dds::security_files_in(pki.dir(), "simulator");
  const dds::Participant simulator(config);
  dds::InputReader<AeroWorks_ControlInput> control(simulator);
  const auto received = [&] {
    (void)control.poll();
    return control.counters().accepted + control.counters().rejected_total();
  };
  const std::vector<std::string> publish = {"--topics", "control",      "--rate-hz",
                                            "40",       "--duration-s", "0"};

  SUBCASE("authenticated but not granted: the writer is refused") {
    auto argv = t::peer_command(config, publish);
    argv.insert(argv.end(), {"--secure-dir", pki.dir().string(), "--identity", "observer"});
    t::ChildProcess observer(argv);
    CHECK(observer.wait_exit(10s) == 2);
    CHECK(observer.output().find("ready") == std::string::npos);
  }

  SUBCASE("unauthenticated: published but never heard") {
    t::ChildProcess intruder(t::peer_command(config, publish));
    REQUIRE(intruder.wait_for_line("ready", 5s));
    std::this_thread::sleep_for(2s);
    CHECK(received() == 0);
    CHECK(control.reader().matched_writers() == 0);
  }

  SUBCASE("authorised cockpit: heard") {
    auto argv = t::peer_command(config, publish);
    argv.insert(argv.end(), {"--secure-dir", pki.dir().string(), "--identity", "cockpit"});
    t::ChildProcess cockpit(argv);
    REQUIRE(cockpit.wait_for_line("ready", 10s));
    CHECK(t::time_until([&] { return received() >= 5; }, 10s) < 10s);
    CHECK(control.counters().rejected_total() == 0);
  }
}

TEST_CASE("aeroworks monitor as an observer hears the simulator on the secured domain") {
  const TestPki pki;
  REQUIRE(pki.ok());
  const dds::DdsConfig config = t::loopback_test_config("secure-monitor");
  auto argv = t::peer_command(
      config, {"--topics", "aircraft,platform,status", "--rate-hz", "40", "--duration-s", "0",
               "--secure-dir", pki.dir().string(), "--identity", "simulator"});
  t::ChildProcess simulator(argv);
  REQUIRE(simulator.wait_for_line("ready", 10s));

  const std::vector<std::string> monitor = {t::build_path("apps/aeroworks"),
                                            "monitor",
                                            "--domain",
                                            std::to_string(config.domain_id),
                                            "--partition",
                                            config.partition,
                                            "--count",
                                            "2",
                                            "--duration",
                                            "15"};
  const std::vector<std::pair<std::string, std::string>> env = {
      {"CYCLONEDDS_URI", dds::loopback_config()}};
  SUBCASE("with the observer's certificate: heard") {
    auto secured = monitor;
    secured.insert(secured.end(), {"--secure-dir", pki.dir().string()});
    t::ChildProcess observer(secured, env);
    CHECK(observer.wait_exit(20s) == 0);
    CHECK(observer.output().find("COM OUT OF RANGE PAUSE") != std::string::npos);
  }
  SUBCASE("without security: nothing heard") {
    auto plain = monitor;
    plain.back() = "3";  // --duration 3
    t::ChildProcess outsider(plain, env);
    CHECK(outsider.wait_exit(10s) == 3);
  }
}
