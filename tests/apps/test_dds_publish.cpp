// FrameOutput -> DDS samples (apps/dds_publish.hpp): each field where the IDL says it is,
// in the IDL's units and order, and no allocation while filling.
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <numbers>
#include <string>

#include "apps/dds_publish.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Counts every allocation of this test program: the replaceable global operator new in
// all its plain, array and nothrow forms, with the matching deletes, so that every block
// is freed by the allocator that made it (the sanitizers check the pairs).
namespace {
void* counted_malloc(std::size_t size) noexcept {
  ++allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* counted_or_throw(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t size) {
  return counted_or_throw(size);
}
void* operator new[](std::size_t size) {
  return counted_or_throw(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

using namespace aw::apps;

namespace {

FrameOutput sample_frame() {
  FrameOutput f;
  f.t_s = 12.5;
  f.aircraft.position.alt_m = 1234.5;
  f.aircraft.airspeed_mps = 51.25;
  f.aircraft.euler = {0.125, -0.25, 1.5};
  // w, x, y, z = 0.7, 0.1, -0.5, 0.5 (a unit quaternion): four different parts, so any
  // swapped order shows.
  f.aircraft.q_nb = Eigen::Quaterniond(0.7, 0.1, -0.5, 0.5);
  f.aircraft.load_factor = 1.75;
  f.servo_angles_deg = {30, -30, 45, -45, 60, 0};
  f.maestro_targets = {6000, 6100, 5900, 6200, 5800, 6000};
  f.command.pose.p_w_m = {0.01, -0.02, -0.11};
  f.command.out_of_range = true;
  f.motion = MotionState::running;
  return f;
}

}  // namespace

TEST_CASE("samples carry the IDL's order and units") {
  const FrameOutput f = sample_frame();
  AeroWorks_AircraftState a{};
  fill_aircraft_state(f, a);
  CHECK(a.time_s == 12.5);
  CHECK(a.altitude_m == 1234.5);
  CHECK(a.airspeed_mps == 51.25);
  CHECK(a.euler_rad[0] == 0.125);  // [roll, pitch, yaw]
  CHECK(a.euler_rad[2] == 1.5);
  // [w, x, y, z], whatever Eigen's storage order (x, y, z, w).
  CHECK(a.quaternion_nb[0] == 0.7);
  CHECK(a.quaternion_nb[1] == 0.1);
  CHECK(a.quaternion_nb[2] == -0.5);
  CHECK(a.quaternion_nb[3] == 0.5);
  CHECK(a.load_factor_z == 1.75);

  AeroWorks_PlatformState p{};
  fill_platform_state(f, true, p);
  CHECK(p.servo_angle_rad[0] == doctest::Approx(std::numbers::pi / 6));
  CHECK(p.servo_angle_rad[3] == doctest::Approx(-std::numbers::pi / 4));
  CHECK(p.maestro_target_qus[3] == 6200);
  CHECK(p.position_w_m[2] == -0.11);  // absolute in W, z down
  CHECK(p.out_of_range);
  CHECK(p.com_connected);
}

TEST_CASE("SimStatus mode: a fault outranks parking and parked, which outrank paused") {
  FrameOutput f = sample_frame();
  CHECK(sim_mode_of(f) == AeroWorks_SIM_RUNNING);
  f.paused = true;
  CHECK(sim_mode_of(f) == AeroWorks_SIM_PAUSED);
  f.motion = MotionState::parking;  // the park pauses the aircraft; the platform still moves
  CHECK(sim_mode_of(f) == AeroWorks_SIM_PARKING);
  CHECK(std::string(to_string(AeroWorks_SIM_PARKING)) == "parking");
  f.motion = MotionState::parked;
  CHECK(sim_mode_of(f) == AeroWorks_SIM_PARKED);
  f.frozen = true;
  CHECK(sim_mode_of(f) == AeroWorks_SIM_FAULT);
  CHECK(std::string(to_string(AeroWorks_SIM_FAULT)) == "fault");
}

TEST_CASE("a long fault text is cut to the IDL's 80 characters and terminated") {
  FrameOutput f = sample_frame();
  f.frozen = true;
  f.fault = std::string(200, 'x');
  AeroWorks_SimStatus s;
  std::memset(&s, 'y', sizeof s);  // no terminator of its own
  fill_sim_status(f, false, FrameTiming{}, s);
  CHECK(std::strlen(s.fault_text) == 80);
  CHECK(s.mode == AeroWorks_SIM_FAULT);
}

TEST_CASE("filling the four samples allocates nothing") {
  const FrameOutput f = sample_frame();
  AeroWorks_AircraftState a{};
  AeroWorks_MotionCue m{};
  AeroWorks_PlatformState p{};
  AeroWorks_SimStatus s{};
  const FrameTiming timing{40.0, 1e-5, 1e-4, 100, 0};
  const long before = allocations.load();
  for (int k = 0; k < 100; ++k) {
    fill_aircraft_state(f, a);
    fill_motion_cue(f, m);
    fill_platform_state(f, false, p);
    fill_sim_status(f, false, timing, s);
  }
  CHECK(allocations.load() == before);
  CHECK(s.frames == 100);
  // The counter does see an allocation (so the check above can fail).
  const std::string heap(100, 'x');
  CHECK(allocations.load() > before);
}
