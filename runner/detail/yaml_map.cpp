#include "runner/detail/yaml_map.hpp"

#include <yaml-cpp/eventhandler.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/input_files.hpp"

namespace glab {

std::string yaml_at(const std::string& source, const YAML::Node& node) {
  return source + ":" + std::to_string(node.Mark().line + 1);
}

namespace {

const char* node_kind(const YAML::Node& n) {
  return n.IsSequence() ? "list" : n.IsMap() ? "map" : n.IsNull() ? "empty value" : "value";
}

// How deep a file may nest: the files the loaders read nest a few levels; an alias inside its own anchor (a map that
// holds itself) nests without end, and the walk below would run out of stack before it ran out of nodes.
constexpr int kMaxDepth = 64;

// The loaders read keys as text and look each up once, so every map key in the document must be a plain scalar and
// appear once in its map. `budget` bounds the nodes visited: aliases can make a small file a huge tree.
void check_keys(const YAML::Node& node, const std::string& source, long& budget, int depth = 0) {
  if (--budget < 0) throw InputError(source + ": the file expands to more than 100000 YAML nodes; rule: at most 100000");
  if (depth > kMaxDepth)
    throw InputError(yaml_at(source, node) + ": the file nests deeper than " + std::to_string(kMaxDepth) +
                     " levels (an alias inside its own anchor?); rule: at most " + std::to_string(kMaxDepth));
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& item : node) {
      if (!item.first.IsScalar())
        throw InputError(yaml_at(source, item.first) + ": a key is a " + node_kind(item.first) +
                         "; rule: keys are plain names");
      if (!seen.insert(item.first.Scalar()).second)
        throw InputError(yaml_at(source, item.first) + ": duplicate key '" + item.first.Scalar() +
                         "'; rule: each key once in a map");
      check_keys(item.second, source, budget, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_keys(item, source, budget, depth + 1);
  }
}

}  // namespace

namespace {

// Counts the documents of a YAML text, at most two, through yaml-cpp's event parser. Not YAML::LoadAll: on some
// malformed text (a lone ',', yaml-cpp issue 1040, fixed upstream after the 0.7 in Debian 12) its parser reports the
// same empty document again and again without reading on, and LoadAll loops for ever; here a document that starts
// where the one before did is that case, and malformed.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> starts;
};

std::size_t count_documents(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  while (counter.starts.size() < 2 && parser.HandleNextDocument(counter)) {
    const auto& s = counter.starts;
    if (s.size() == 2 && s[1].pos == s[0].pos)
      throw InputError(source + ":" + std::to_string(s[1].line + 1) + ": malformed YAML (no node can be read at "
                       "column " + std::to_string(s[1].column + 1) + ")");
  }
  return counter.starts.size();
}

}  // namespace

YAML::Node load_yaml(const std::string& text, const std::string& source, const std::string& what) {
  std::vector<YAML::Node> documents;
  try {
    if (count_documents(text, source) > 1)
      throw InputError(source + ": more than one YAML document; rule: one document per " + what + " file");
    documents.push_back(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML (" + e.msg + ")");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  if (!root.IsDefined() || root.IsNull()) throw InputError(source + ": the " + what + " file is empty");
  long budget = 100000;
  check_keys(root, source, budget);
  return root;
}

std::string read_text_file(const std::string& path, const std::string& what) {
  // The same checks read_input_file makes, first, for their YAML wording.
  constexpr std::uintmax_t kMaxBytes = kMaxYamlBytes;
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": the " + what + " file is not a regular file; rule: a YAML file");
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxBytes)
    throw InputError(path + ": the " + what + " file has " + std::to_string(bytes) + " bytes; rule: at most " +
                     std::to_string(kMaxBytes) + " (16 MiB)");
  return *read_input_file(path, what, kMaxBytes);
}

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('.') != std::string::npos;
}

Eigen::Matrix3d rotation_from_rpy_degrees(double roll, double pitch, double yaw) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(yaw * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d pose_from_xyz_rpy_degrees(const std::vector<double>& v) {
  GLAB_ASSERT(v.size() == 6);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << v[0], v[1], v[2];
  X.linear() = rotation_from_rpy_degrees(v[3], v[4], v[5]);
  return X;
}

StrictMap::StrictMap(const YAML::Node& node, std::string source, std::string what, std::set<std::string> allowed)
    : node_(node), source_(std::move(source)), what_(std::move(what)) {
  if (!node.IsMap()) throw InputError(yaml_at(source_, node) + ": " + what_ + " must be a map");
  for (const auto& item : node) {
    const auto key = item.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string keys;
      for (const auto& k : allowed) keys += (keys.empty() ? "" : ", ") + k;
      throw InputError(yaml_at(source_, item.first) + ": unknown key '" + key + "' in " + what_ + "; rule: one of " +
                       keys);
    }
  }
}

// An absent key has no line of its own (yaml-cpp throws on its mark): the map's line stands for it.
std::string StrictMap::at(const std::string& key) const {
  return has(key) ? yaml_at(source_, node_[key]) : yaml_at(source_, node_);
}

double StrictMap::number(const std::string& key, double fallback, double lo, double hi, const char* rule) const {
  if (!has(key)) return fallback;
  const double v = parse(node_[key], key);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream msg;
    msg << at(key) << ": key '" << key << "' = " << v << " is out of range; rule: ";
    if (rule) msg << rule;
    else msg << lo << " <= " << key << " <= " << hi;
    throw InputError(msg.str());
  }
  return v;
}

long long StrictMap::integer(const std::string& key, long long fallback, long long lo, long long hi) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  long long v = 0;
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && ptr == s.data() + s.size()) {
      if (v < lo || v > hi)
        throw InputError(at(key) + ": key '" + key + "' = " + s + " is out of range; rule: " + std::to_string(lo) +
                         " <= " + key + " <= " + std::to_string(hi));
      return v;
    }
  }
  throw InputError(at(key) + ": key '" + key + "': '" + (n.IsScalar() ? n.Scalar() : "(not a scalar)") +
                   "' is not a whole number");
}

bool StrictMap::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (n.IsScalar()) {
    if (n.Scalar() == "true") return true;
    if (n.Scalar() == "false") return false;
  }
  throw InputError(at(key) + ": key '" + key + "': rule: true or false");
}

std::string StrictMap::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  if (!node_[key].IsScalar()) throw InputError(at(key) + ": key '" + key + "': rule: a text value");
  return node_[key].Scalar();
}

Eigen::Vector3d StrictMap::vector3(const std::string& key, const Eigen::Vector3d& fallback) const {
  if (!has(key)) return fallback;
  const std::vector<double> v = numbers(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::vector<double> StrictMap::numbers(const std::string& key, std::size_t count) const {
  if (!has(key)) return {};
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() != count)
    throw InputError(at(key) + ": key '" + key + "': rule: a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(parse(n[i], key));
  return v;
}

std::vector<std::string> StrictMap::texts(const std::string& key) const {
  if (!has(key)) return {};
  const YAML::Node n = node_[key];
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) throw InputError(at(key) + ": key '" + key + "': rule: a name or a list of names");
  std::vector<std::string> v;
  for (const auto& item : n) {
    if (!item.IsScalar()) throw InputError(yaml_at(source_, item) + ": key '" + key + "': rule: a list of names");
    v.push_back(item.Scalar());
  }
  return v;
}

double StrictMap::parse(const YAML::Node& n, const std::string& key) const {
  double v = 0;
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    const char* first = s.data();
    if (!s.empty() && *first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
    if (ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v)) return v;
  }
  throw InputError(yaml_at(source_, n) + ": key '" + key + "': '" + (n.IsScalar() ? n.Scalar() : "(not a scalar)") +
                   "' is not a number");
}

}  // namespace glab
