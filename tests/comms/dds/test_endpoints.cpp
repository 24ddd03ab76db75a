// The RAII layer over the Cyclone C API, in one process on loopback.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "comms/dds/endpoint.hpp"
#include "tests/comms/dds/dds_test_support.hpp"
#include "tests/comms/dds/sample_values.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;
using namespace std::chrono_literals;

TEST_CASE("check() passes results through and names the failing call") {
  CHECK(dds::check(0, "dds_write") == 0);
  CHECK(dds::check(42, "dds_create_topic") == 42);
  try {
    dds::check(DDS_RETCODE_BAD_PARAMETER, "dds_create_writer");
    FAIL("check() did not throw");
  } catch (const dds::DdsError& e) {
    CHECK(e.code() == DDS_RETCODE_BAD_PARAMETER);
    CHECK(std::string(e.what()).rfind("dds_create_writer: ", 0) == 0);
    CHECK(std::string(e.what()).find("Bad Parameter") != std::string::npos);
  }
}

TEST_CASE("the default network configuration is loopback.xml unless CYCLONEDDS_URI is set") {
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::optional<std::string> before =
      saved ? std::optional<std::string>(saved) : std::nullopt;
  unsetenv("CYCLONEDDS_URI");
  CHECK(dds::default_cyclone_config() == dds::loopback_config());
  const std::string file = dds::loopback_config().substr(std::string("file://").size());
  CHECK(std::filesystem::exists(file));
  CHECK(file.ends_with("/data/dds/loopback.xml"));
  setenv("CYCLONEDDS_URI", "", 1);  // set but empty: still the loopback default
  CHECK(dds::default_cyclone_config() == dds::loopback_config());
  setenv("CYCLONEDDS_URI", "file:///etc/site-dds.xml", 1);
  CHECK(dds::default_cyclone_config() == "file:///etc/site-dds.xml");
  if (before) {
    setenv("CYCLONEDDS_URI", before->c_str(), 1);
  } else {
    unsetenv("CYCLONEDDS_URI");
  }
}

TEST_CASE("a bad Cyclone configuration is an error naming dds_create_domain") {
  dds::DdsConfig config = t::loopback_test_config("bad-config");
  config.domain_id = 231;  // a domain of its own, so that it is created here
  config.cyclone_config = "<CycloneDDS><Domain><NoSuchElement/></Domain></CycloneDDS>";
  CHECK_THROWS_WITH_AS(dds::Participant{config}, doctest::Contains("dds_create_domain"),
                       dds::DdsError);
}

TEST_CASE("a writer and a reader of one participant exchange a sample") {
  const dds::Participant participant(t::loopback_test_config("in-process"));
  const dds::Writer<AeroWorks_AircraftState> writer(participant);
  const dds::Reader<AeroWorks_AircraftState> reader(participant);
  CHECK(writer.matched_readers() == 1);
  CHECK(reader.matched_writers() == 1);
  writer.write(t::aircraft_state(7));
  REQUIRE(reader.wait(1s));
  const auto got = reader.take();
  REQUIRE(got.size() == 1);
  CHECK(got[0].valid_data);
  CHECK(got[0].value.altitude_m == t::aircraft_state(7).altitude_m);
  CHECK(got[0].reception_ns >= got[0].source_ns);
  CHECK(reader.take().empty());
}

TEST_CASE("participants with different partitions do not hear each other") {
  dds::DdsConfig a = t::loopback_test_config("partition-a");
  dds::DdsConfig b = t::loopback_test_config("partition-b");
  const dds::Participant pa(a);
  const dds::Participant pb(b);
  const dds::Writer<AeroWorks_SimStatus> writer(pa);
  const dds::Reader<AeroWorks_SimStatus> reader(pb);
  writer.write(t::sim_status(1));
  CHECK_FALSE(reader.wait(300ms));
  CHECK(reader.matched_writers() == 0);
}

TEST_CASE("deleting the participant deletes its children, and a handle outliving it is harmless") {
  dds_entity_t writer_handle = 0;
  std::unique_ptr<dds::Writer<AeroWorks_MotionCue>> outlives;
  {
    const dds::Participant participant(t::loopback_test_config("children"));
    const dds::Writer<AeroWorks_MotionCue> writer(participant);
    outlives = std::make_unique<dds::Writer<AeroWorks_MotionCue>>(participant);
    writer_handle = outlives->get();
    CHECK(dds_get_parent(writer_handle) > 0);
  }
  CHECK(dds_get_parent(writer_handle) < 0);
  outlives.reset();  // deletes an already deleted handle: ignored
}

TEST_CASE("an Entity moves its handle and leaves the source empty") {
  const dds::Participant participant(t::loopback_test_config("move"));
  dds::Entity a(dds_create_waitset(participant.get()));
  const dds_entity_t handle = a.get();
  REQUIRE(handle > 0);
  dds::Entity b(std::move(a));
  CHECK(b.get() == handle);
  CHECK_FALSE(static_cast<bool>(a));  // NOLINT(bugprone-use-after-move): the point of the test
  dds::Entity c;
  c = std::move(b);
  CHECK(c.get() == handle);
  CHECK(dds_get_parent(handle) == participant.get());
  c.reset();
  CHECK(dds_get_parent(handle) < 0);
}
