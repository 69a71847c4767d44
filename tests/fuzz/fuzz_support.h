#pragma once
// Shared by the fuzz targets (tests/fuzz/*_fuzz.cpp): the input as a file where the real code
// reads a file, and the rule every target checks — bad input is an InputError (the CLI's clear
// one-line error, exit 2); any other exception is a finding, as are the crashes, hangs, leaks and
// undefined behaviour the sanitizers catch.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "doorsim/core/input_error.h"

namespace doorsim::fuzz {

/// A folder of this process's own under the system temp folder, removed at exit.
const std::filesystem::path& scratch_dir();

/// Writes the fuzzer's bytes to scratch_dir()/name (replacing it) and returns the path.
std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name);

/// Runs `f`; an InputError is the normal outcome of bad input, any other exception aborts (a
/// finding: the CLI would print "internal error" and exit 3 instead of naming the bad value).
template <class F>
void expect_only_input_errors(F&& f) {
  try {
    f();
  } catch (const InputError&) {
    // bad input, reported clearly: fine
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: an exception other than doorsim::InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace doorsim::fuzz
