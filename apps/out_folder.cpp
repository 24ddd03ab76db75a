#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "apps/commands.hpp"

namespace aw::apps {

void prepare_out_folder(const std::filesystem::path& dir) {
  const std::string name = "'" + dir.string() + "'";
  std::error_code ec;
  if (std::filesystem::is_symlink(dir, ec) && !std::filesystem::exists(dir, ec)) {
    throw CLI::ValidationError("--out", name + " is a link to " +
                                            std::filesystem::read_symlink(dir, ec).string() +
                                            ", which does not exist");
  }
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw CLI::ValidationError("--out", name + " is not a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw CLI::ValidationError("--out", "cannot make the folder " + name + ": " + ec.message());
  }
  const std::filesystem::path probe = dir / ".aeroworks.probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw CLI::ValidationError("--out",
                               "cannot write in the folder " + name + ": " + std::strerror(errno));
  }
  ::close(fd);
  std::filesystem::remove(probe, ec);
}

}  // namespace aw::apps
