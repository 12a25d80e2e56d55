#pragma once
// A CSV time series that grows during a run (trajectories.csv, statistics.csv, ...).
//
// Rows are collected for one output step and appended with a single write(2) on a file opened
// with O_APPEND, so the file on disk always ends with complete rows of complete output steps
// (a killed run leaves a readable file). Numbers are written in the shortest form that reads back
// exactly.
#include <filesystem>
#include <string>
#include <string_view>

namespace riley::io {

class CsvSeries {
 public:
  // Creates (or truncates) `path` and writes the header line, e.g. "t,id,x,y,z,vx,vy,vz".
  CsvSeries(std::filesystem::path path, std::string_view header);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
  CsvSeries(CsvSeries&& other) noexcept;
  CsvSeries& operator=(CsvSeries&& other) noexcept;

  // Adds fields to the pending row; end_row() closes it.
  void field(double value);
  void field(long long value);
  void field(std::string_view text);
  void end_row();
  // Appends every pending complete row to the file at once.
  void commit();

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::string pending_;
  bool row_open_ = false;
};

}  // namespace riley::io
