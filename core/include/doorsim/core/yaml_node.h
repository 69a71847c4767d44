#pragma once
// YamlNode: a yaml-cpp node that remembers the file it came from and its key path
// ("fixtures[2].height"), so every error it raises is an InputError naming file, key and value.
// Maps are read strictly: `allow_only` rejects unknown keys, numbers are range-checked.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace doorsim {

class YamlNode {
 public:
  /// Parses a YAML file; a missing or unreadable file or a syntax error is an InputError.
  static YamlNode load_file(const std::filesystem::path& file);
  /// Parses YAML text; `file_label` names it in errors.
  static YamlNode parse(const std::string& text, const std::string& file_label);

  YamlNode(YAML::Node node, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& raw() const { return node_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;

  /// The child at `key`; missing is an InputError.
  YamlNode operator[](const std::string& key) const;
  /// Sequence access; the node must be a sequence.
  std::size_t size() const;
  YamlNode at(std::size_t index) const;

  /// Fails unless this node is a map whose keys are all in `keys`.
  void allow_only(std::initializer_list<const char*> keys) const;
  void allow_only(const std::vector<std::string>& keys) const;

  /// This node as a string; anything but a scalar (a list, a map, nothing) is an InputError.
  std::string as_string() const;
  /// A map's keys in file order; a key that is not a scalar (`[a, b]: 1`) is an InputError.
  std::vector<std::string> keys() const;
  /// This node as a number in [lo, hi].
  double as_number(double lo, double hi) const;
  /// Required / optional numeric children, range-checked.
  double number(const std::string& key, double lo, double hi) const;
  double number_or(const std::string& key, double fallback, double lo, double hi) const;
  int integer_or(const std::string& key, int fallback, int lo, int hi) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  /// A string child restricted to `choices`.
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  /// A sequence of exactly `count` numbers, each in [lo, hi].
  std::vector<double> numbers_or(const std::string& key, const std::vector<double>& fallback,
                                 double lo, double hi) const;

  /// The node's text for messages: the scalar, or "<map>", "<sequence>", "<null>".
  std::string value_text() const;
  [[noreturn]] void fail(const std::string& problem) const;
  [[noreturn]] void fail_key(const std::string& key, const std::string& problem) const;

 private:
  std::string child_path(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace doorsim
