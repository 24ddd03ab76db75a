// Cyclone DDS return codes: negative values are failures, zero and positive values are
// results (a handle, a count). check() turns a failure into a DdsError that names the call
// and carries dds_strretcode's text, e.g. "dds_create_writer: Not allowed by security".
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace aw::comms::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& call, dds_return_t code);
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Returns rc when it is not negative, throws DdsError naming `call` otherwise.
dds_return_t check(dds_return_t rc, const char* call);

}  // namespace aw::comms::dds
