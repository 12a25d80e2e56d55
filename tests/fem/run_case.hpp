#pragma once
// Running `riley run` on an example case from a test (tests/support/riley_cli.hpp), and reading
// its CSV outputs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/riley_cli.hpp"

namespace riley::fem::testing {

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::path(RILEY_SOURCE_DIR_FALLBACK);
}

// The rows of a CSV file as maps column → text.
inline std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> parts;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) parts.push_back(item);
    return parts;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto parts = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < parts.size(); ++i) row[header[i]] = parts[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace riley::fem::testing
