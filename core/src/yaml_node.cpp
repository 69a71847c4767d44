#include "doorsim/core/yaml_node.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "doorsim/core/input_error.h"

namespace doorsim {
namespace {
std::string fmt_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

YamlNode YamlNode::load_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), file.string());
}

YamlNode YamlNode::parse(const std::string& text, const std::string& file_label) {
  try {
    return YamlNode(YAML::Load(text), file_label, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file_label, "", "",
                     "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

std::string YamlNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map");
  if (!has(key)) throw InputError(file_, child_path(key), "", "missing required key");
  return YamlNode(node_[key], file_, child_path(key));
}

std::size_t YamlNode::size() const {
  if (!node_.IsSequence()) fail("expected a sequence");
  return node_.size();
}

YamlNode YamlNode::at(std::size_t index) const {
  if (!node_.IsSequence()) fail("expected a sequence");
  return YamlNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

void YamlNode::allow_only(std::initializer_list<const char*> keys) const {
  allow_only(std::vector<std::string>(keys.begin(), keys.end()));
}

void YamlNode::allow_only(const std::vector<std::string>& keys) const {
  if (node_.IsNull()) return;
  if (!node_.IsMap()) fail("expected a map");
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const auto& k : keys) known = known || (k == key);
    if (!known) {
      std::string list;
      for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
      throw InputError(file_, child_path(key), "", "unknown key (allowed: " + list + ")");
    }
  }
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail("expected a map");
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("expected names as keys (a key is a list or a map)");
    out.push_back(kv.first.Scalar());
  }
  return out;
}

double YamlNode::as_number(double lo, double hi) const {
  double v = 0.0;
  if (!node_.IsScalar()) fail("expected a number");
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number");
  }
  if (!std::isfinite(v)) fail("expected a finite number");
  if (v < lo || v > hi) {
    fail("out of range [" + fmt_number(lo) + ", " + fmt_number(hi) + "]");
  }
  return v;
}

double YamlNode::number(const std::string& key, double lo, double hi) const {
  return (*this)[key].as_number(lo, hi);
}

double YamlNode::number_or(const std::string& key, double fallback, double lo, double hi) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

int YamlNode::integer_or(const std::string& key, int fallback, int lo, int hi) const {
  if (!has(key)) return fallback;
  const YamlNode child = (*this)[key];
  const double v = child.as_number(lo, hi);
  if (std::floor(v) != v) child.fail("expected an integer");
  return static_cast<int>(v);
}

bool YamlNode::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YamlNode child = (*this)[key];
  try {
    return child.node_.as<bool>();
  } catch (const YAML::Exception&) {
    child.fail("expected true or false");
  }
}

std::string YamlNode::string(const std::string& key) const {
  const YamlNode child = (*this)[key];
  if (!child.node_.IsScalar()) child.fail("expected a string");
  return child.node_.Scalar();
}

std::string YamlNode::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string YamlNode::choice_or(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& choices) const {
  if (!has(key)) return fallback;
  const std::string v = string(key);
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  (*this)[key].fail("expected one of " + list);
}

std::vector<double> YamlNode::numbers_or(const std::string& key,
                                         const std::vector<double>& fallback, double lo,
                                         double hi) const {
  if (!has(key)) return fallback;
  const YamlNode child = (*this)[key];
  if (!child.is_sequence() || child.size() != fallback.size()) {
    child.fail("expected a list of " + std::to_string(fallback.size()) + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < child.size(); ++i) out.push_back(child.at(i).as_number(lo, hi));
  return out;
}

std::string YamlNode::value_text() const {
  if (!node_.IsDefined() || node_.IsNull()) return "<null>";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsMap()) return "<map>";
  if (node_.IsSequence()) return "<sequence>";
  return "<?>";
}

void YamlNode::fail(const std::string& problem) const {
  throw InputError(file_, path_.empty() ? "<document>" : path_, value_text(), problem);
}

void YamlNode::fail_key(const std::string& key, const std::string& problem) const {
  if (has(key)) (*this)[key].fail(problem);
  throw InputError(file_, child_path(key), "", problem);
}

}  // namespace doorsim
