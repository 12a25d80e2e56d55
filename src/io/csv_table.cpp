#include "io/csv_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "core/error.hpp"

namespace riley::io {

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view f = line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
    fields.push_back(f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Reads up to the header (the first line that is not empty); returns its line number.
std::size_t read_header(std::ifstream& in, const std::filesystem::path& path,
                        std::vector<std::string>& header) {
  if (!in) throw core::InputError(path.string(), "cannot open the file");
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  if (line_number == 0) throw core::InputError(path.string(), "the file is empty");
  for (std::string_view name : split_fields(line)) header.emplace_back(name);
  return line_number;
}

}  // namespace

std::vector<std::string> read_csv_header(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> header;
  read_header(in, path, header);
  return header;
}

CsvTable::CsvTable(const std::filesystem::path& path, std::span<const std::string> wanted,
                   std::size_t max_rows)
    : path_(path), columns_(wanted.size()) {
  std::ifstream in(path);
  const std::string where = path.string();
  std::size_t line_number = read_header(in, path, header_);
  std::string line;
  std::vector<std::size_t> index(wanted.size());
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const auto it = std::find(header_.begin(), header_.end(), wanted[k]);
    if (it == header_.end()) {
      throw core::InputError(
          fmt::format("{}:{}", where, line_number),
          fmt::format("the header has no column `{}` (expected a CSV file with a header line "
                      "naming the columns, e.g. x,y,z)",
                      wanted[k]));
    }
    index[k] = static_cast<std::size_t>(it - header_.begin());
  }
  const std::size_t needed = index.empty() ? 0 : *std::max_element(index.begin(), index.end()) + 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (rows_ == max_rows) {
      throw core::InputError(where, fmt::format("more than {} rows", max_rows));
    }
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.size() < needed) {
      throw core::InputError(fmt::format("{}:{}", where, line_number),
                             fmt::format("{} fields, the header has {}", fields.size(),
                                         header_.size()));
    }
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      const std::string_view f = fields[index[k]];
      double value = 0;
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), value);
      if (error != std::errc() || end != f.data() + f.size() || !std::isfinite(value)) {
        throw core::InputError(fmt::format("{}:{}", where, line_number),
                               fmt::format("`{}` = \"{}\" is not a finite number", wanted[k], f));
      }
      columns_[k].push_back(value);
    }
    ++rows_;
  }
}

}  // namespace riley::io
