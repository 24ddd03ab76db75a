#include <filesystem>
#include <fstream>
#include <system_error>

#include "apps/commands.hpp"

namespace aw::apps {

void prepare_out_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw CLI::ValidationError("--out", "'" + dir.string() + "' is not a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw CLI::ValidationError("--out",
                               "cannot make the folder '" + dir.string() + "': " + ec.message());
  }
  const std::filesystem::path probe = dir / ".aeroworks.probe";
  const bool writable = std::ofstream(probe).good();
  std::filesystem::remove(probe, ec);
  if (!writable) {
    throw CLI::ValidationError("--out", "cannot write in the folder '" + dir.string() + "'");
  }
}

}  // namespace aw::apps
