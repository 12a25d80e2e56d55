#include "io/csv_writer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace riley::io {

namespace {
void write_all(int fd, std::string_view data, const std::filesystem::path& path) {
  while (!data.empty()) {
    const ssize_t written = ::write(fd, data.data(), data.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(
          fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
    }
    data.remove_prefix(static_cast<std::size_t>(written));
  }
}
}  // namespace

CsvSeries::CsvSeries(std::filesystem::path path, std::string_view header) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error(
        fmt::format("cannot create {}: {}", path_.string(), std::strerror(errno)));
  }
  write_all(fd_, std::string(header) + "\n", path_);
}

CsvSeries::~CsvSeries() {
  if (fd_ >= 0) {
    try {
      commit();
    } catch (...) {
    }
    ::close(fd_);
  }
}

CsvSeries::CsvSeries(CsvSeries&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      pending_(std::move(other.pending_)),
      row_open_(other.row_open_) {}

CsvSeries& CsvSeries::operator=(CsvSeries&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    pending_ = std::move(other.pending_);
    row_open_ = other.row_open_;
  }
  return *this;
}

void CsvSeries::field(double value) {
  if (row_open_) pending_ += ',';
  fmt::format_to(std::back_inserter(pending_), "{}", value);
  row_open_ = true;
}

void CsvSeries::field(long long value) {
  if (row_open_) pending_ += ',';
  fmt::format_to(std::back_inserter(pending_), "{}", value);
  row_open_ = true;
}

void CsvSeries::field(std::string_view text) {
  if (row_open_) pending_ += ',';
  pending_ += text;
  row_open_ = true;
}

void CsvSeries::end_row() {
  pending_ += '\n';
  row_open_ = false;
}

void CsvSeries::commit() {
  if (fd_ < 0 || pending_.empty()) return;
  // Only complete rows go out; an open row stays pending.
  const std::size_t last_newline = pending_.rfind('\n');
  if (last_newline == std::string::npos) return;
  write_all(fd_, std::string_view(pending_).substr(0, last_newline + 1), path_);
  pending_.erase(0, last_newline + 1);
}

}  // namespace riley::io
