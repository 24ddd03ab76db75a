#include "common/yaml_reader.hpp"

#include <fstream>
#include <sstream>
#include <unordered_set>

namespace aw {
namespace detail {

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

void throw_at(const std::string& file, int line, const std::string& path, const std::string& why) {
  std::ostringstream msg;
  msg << file;
  if (line > 0) msg << ':' << line;
  msg << ": ";
  if (!path.empty()) msg << path << ": ";
  msg << why;
  throw YamlError(msg.str());
}

}  // namespace detail

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

YamlMap YamlMap::load_file(const std::filesystem::path& file) {
  // A device or a pipe (/dev/zero, a FIFO) would be read without end: only files are data.
  // A path that does not exist is left to the open below, which names it.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (std::filesystem::exists(status)) {
    if (!std::filesystem::is_regular_file(status)) {
      detail::throw_at(file.string(), 0, "", "not a regular file");
    }
    if (std::filesystem::file_size(file, ec) > max_file_bytes) {
      detail::throw_at(
          file.string(), 0, "",
          "larger than " + std::to_string(max_file_bytes >> 20) + " MiB: not a data file");
    }
  }
  std::ifstream in(file);
  if (!in) detail::throw_at(file.string(), 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), file.string());
}

namespace {

// yaml-cpp keeps the first of two equal keys in a mapping and drops the other without a
// word; a data file read strictly must not say one thing twice. An alias (*name) is the
// anchored node itself, not a copy: each collection is checked once, found by where it
// stands in the text, so that a few kilobytes of aliases of aliases (a billion nodes
// when expanded) cost what their text does.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& file, const std::string& path,
                           std::unordered_set<int>& checked) {
  if ((node.IsSequence() || node.IsMap()) && !checked.insert(node.Mark().pos).second) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      refuse_duplicate_keys(node[i], file, path + "[" + std::to_string(i) + "]", checked);
    }
  } else if (node.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;  // key, line
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
      const std::string key_path = path.empty() ? key : path + "." + key;
      if (it->first.IsScalar()) {  // a non-scalar key is no key of the project's files
        for (const auto& [k, line] : seen) {
          if (k == key) {
            detail::throw_at(file, detail::line_of(it->first), key_path,
                             "duplicate key (first given on line " + std::to_string(line) + ")");
          }
        }
        seen.emplace_back(key, detail::line_of(it->first));
      }
      refuse_duplicate_keys(it->second, file, key_path, checked);
    }
  }
}

}  // namespace

YamlMap YamlMap::load_string(std::string_view text, std::string file_name) {
  auto file = std::make_shared<const std::string>(std::move(file_name));
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(std::string(text));
    if (documents.size() > 1) {
      detail::throw_at(*file, detail::line_of(documents[1]), "",
                       "more than one YAML document (a second '---'): one file, one document");
    }
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    detail::throw_at(*file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) detail::throw_at(*file, detail::line_of(root), "", "expected a mapping");
  std::unordered_set<int> checked;
  refuse_duplicate_keys(root, *file, "", checked);
  return YamlMap(root, file, "");
}

YamlMap::YamlMap(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string, std::less<>>>()) {}

bool YamlMap::has(std::string_view key) const {
  // Looking is not reading: has() leaves the key unmarked. A present key whose value is
  // null (`key:` with nothing after it) counts as absent.
  const YAML::Node n = node_[std::string(key)];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node YamlMap::child(std::string_view key) const {
  used_->emplace(key);
  const YAML::Node n = node_[std::string(key)];
  if (!n.IsDefined() || n.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  return n;
}

std::string YamlMap::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int YamlMap::line_of(std::string_view key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return detail::line_of(it->first);
  }
  return detail::line_of(node_);
}

void YamlMap::fail(std::string_view key, const std::string& why) const {
  detail::throw_at(*file_, line_of(key), key_path(key), why);
}

void YamlMap::fail(const std::string& why) const {
  detail::throw_at(*file_, detail::line_of(node_), path_, why);
}

double YamlMap::positive(std::string_view key) const {
  const double v = get<double>(key);
  if (!(v > 0.0)) fail(key, "must be positive (got " + format_number(v) + ")");
  return v;
}

double YamlMap::positive(std::string_view key, double at_most) const {
  const double v = positive(key);
  if (!(v <= at_most)) {
    fail(key, "must be at most " + format_number(at_most) + " (got " + format_number(v) + ")");
  }
  return v;
}

double YamlMap::non_negative(std::string_view key) const {
  const double v = get<double>(key);
  if (!(v >= 0.0)) fail(key, "must not be negative (got " + format_number(v) + ")");
  return v;
}

void YamlMap::fail_element(std::string_view key, std::size_t index, std::size_t count, double value,
                           double lo, double hi) const {
  fail(key, "number " + std::to_string(index + 1) + " of " + std::to_string(count) +
                " must lie in [" + format_number(lo) + ", " + format_number(hi) + "] (got " +
                format_number(value) + ")");
}

double YamlMap::in_range(std::string_view key, double lo, double hi) const {
  const double v = get<double>(key);
  if (!(v >= lo && v <= hi)) {
    fail(key, "must lie in [" + format_number(lo) + ", " + format_number(hi) + "] (got " +
                  format_number(v) + ")");
  }
  return v;
}

std::vector<double> YamlMap::numbers(std::string_view key) const {
  const YAML::Node n = child(key);
  if (!n) fail(key, "required key is missing");
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  YamlList list(n, file_, key_path(key));
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(list.number(i));
  return out;
}

YamlMap YamlMap::map(std::string_view key) const {
  const YAML::Node n = child(key);
  if (!n) fail(key, "required section is missing");
  if (!n.IsMap()) fail(key, "expected a mapping (a section of keys)");
  return YamlMap(n, file_, key_path(key));
}

std::optional<YamlMap> YamlMap::optional_map(std::string_view key) const {
  mark_read(key);
  if (!has(key)) return std::nullopt;
  return map(key);
}

void YamlMap::mark_read(std::string_view key) const {
  used_->emplace(key);
}

YamlList YamlMap::list(std::string_view key) const {
  const YAML::Node n = child(key);
  if (!n) fail(key, "required list is missing");
  if (!n.IsSequence()) fail(key, "expected a list");
  return YamlList(n, file_, key_path(key));
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void YamlMap::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& key = it->first.Scalar();
    if (!used_->contains(key)) {
      // A known key given no value was never asked for as such: say both readings.
      detail::throw_at(*file_, detail::line_of(it->first), key_path(key),
                       it->second.IsNull() ? "unknown key, or one given no value" : "unknown key");
    }
  }
}

void YamlMap::expect_only(std::initializer_list<std::string_view> known) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& key = it->first.Scalar();
    bool found = false;
    std::string list;
    for (const std::string_view k : known) {
      found = found || k == key;
      list += (list.empty() ? "" : ", ") + std::string(k);
    }
    if (!found) {
      detail::throw_at(*file_, detail::line_of(it->first), key_path(key),
                       "unknown key (expected " + list + ")");
    }
  }
}

YamlList::YamlList(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlMap YamlList::map(std::size_t index) const {
  const YAML::Node n = node_[index];
  const std::string item = path_ + "[" + std::to_string(index) + "]";
  if (!n.IsMap()) detail::throw_at(*file_, detail::line_of(n), item, "expected a mapping");
  return YamlMap(n, file_, item);
}

double YamlList::number(std::size_t index) const {
  const YAML::Node n = node_[index];
  const std::string item = path_ + "[" + std::to_string(index) + "]";
  double v = 0.0;
  if (detail::quoted(n)) {
    detail::throw_at(
        *file_, detail::line_of(n), item,
        "'" + n.Scalar() + "' is a string (in quotes, or tagged as one), not a number");
  }
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    detail::throw_at(*file_, detail::line_of(n), item, "expected a number");
  }
  if (!std::isfinite(v)) detail::throw_at(*file_, detail::line_of(n), item, "must be finite");
  return v;
}

void YamlList::fail(const std::string& why) const {
  detail::throw_at(*file_, detail::line_of(node_), path_, why);
}

}  // namespace aw
