#pragma once
// doorsim::InputError: the one exception type for bad input of any kind (missing file, bad YAML,
// unknown key, value out of range, truncated PCD, model file from another configuration).
// Its message is one line naming the file, the key and the value; the CLI prints it and exits 2.
#include <stdexcept>
#include <string>

namespace doorsim {

class InputError : public std::runtime_error {
 public:
  /// "FILE: KEY = VALUE: PROBLEM" (KEY and VALUE are left out when empty).
  InputError(const std::string& file, const std::string& key, const std::string& value,
             const std::string& problem);
  /// A message already in the one-line form.
  explicit InputError(const std::string& message);
};

}  // namespace doorsim
