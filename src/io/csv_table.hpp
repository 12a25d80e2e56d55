#pragma once
// A table of numbers read from a CSV file with a header line (e.g. particles.csv of a coupled
// run, trajectories.csv of a dem run, or a hand-written list of positions): the named columns
// that a reader asks for, as doubles. Other columns may hold text; they are not parsed.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace riley::io {

// The names of the header line of a CSV file (throws core::InputError if it cannot be read).
std::vector<std::string> read_csv_header(const std::filesystem::path& path);

class CsvTable {
 public:
  // Reads `path`; the values of the columns `wanted` (names of the header, each required) in
  // file order. Throws core::InputError naming the file and line: a missing file or column, a
  // row with too few fields, a field that is not a finite number. At most `max_rows` rows are
  // read (more is an error, before they are stored).
  CsvTable(const std::filesystem::path& path, std::span<const std::string> wanted,
           std::size_t max_rows);

  std::size_t rows() const { return rows_; }
  // Column k (in the order of `wanted`).
  const std::vector<double>& column(std::size_t k) const { return columns_[k]; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::vector<std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace riley::io
