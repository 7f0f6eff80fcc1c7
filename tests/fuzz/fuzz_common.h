#pragma once
// What the fuzz targets share: bad input may only ever end in a refinery::Error (the CLI's
// exit 2 with one located line). Any other exception escaping a loader would reach the CLI
// as an "internal error", so it is a finding: the target aborts and libFuzzer keeps the
// input.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "refinery/error.h"

namespace refinery::fuzz {

/// Runs `parse`; refinery::Error is the expected outcome of bad input, anything else aborts.
template <class Parse>
void expectOnlyRefineryErrors(Parse&& parse) {
  try {
    parse();
  } catch (const refinery::Error&) {
    // Bad input, reported properly.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not a refinery::Error escaped: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-exception was thrown\n");
    std::abort();
  }
}

/// A file of this process that holds `text` (the loaders read files: their messages and
/// relative paths refer to one). Relative paths in it resolve in an empty folder.
inline std::filesystem::path writeInput(const std::string& name, const std::string& text) {
  static const std::filesystem::path dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("refinery-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const auto file = dir / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  return file;
}

}  // namespace refinery::fuzz
