#include "doorsim/core/input_error.h"

namespace doorsim {
namespace {
std::string compose(const std::string& file, const std::string& key, const std::string& value,
                    const std::string& problem) {
  std::string msg = file.empty() ? std::string("<input>") : file;
  if (!key.empty()) {
    msg += ": " + key;
    if (!value.empty()) msg += " = " + value;
  } else if (!value.empty()) {
    msg += ": " + value;
  }
  msg += ": " + problem;
  // Keep it one line whatever the value held.
  for (char& c : msg) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return msg;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& key, const std::string& value,
                       const std::string& problem)
    : std::runtime_error(compose(file, key, value, problem)) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

}  // namespace doorsim
