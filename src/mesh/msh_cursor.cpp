#include "mesh/msh_cursor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "core/error.hpp"

namespace riley::mesh {

bool MshCursor::at_end() {
  skip_space();
  return pos_ >= bytes_.size();
}

std::string MshCursor::where() const {
  if (binary_ && !section_.empty()) {
    return fmt::format("{} (${}, byte {})", file_, section_, pos_);
  }
  const std::size_t end = std::min(pos_, bytes_.size());
  const auto line =
      1 + std::count(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(end), '\n');
  return fmt::format("{}:{}", file_, line);
}

void MshCursor::fail(const std::string& message) const {
  throw core::InputError(where(), message);
}

void MshCursor::skip_space() {
  while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
}

std::string_view MshCursor::token(const char* what) {
  skip_space();
  if (pos_ >= bytes_.size()) fail(std::string("unexpected end of file reading ") + what);
  const std::size_t start = pos_;
  while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
  return bytes_.substr(start, pos_ - start);
}

std::string_view MshCursor::line() {
  while (pos_ < bytes_.size() && (bytes_[pos_] == ' ' || bytes_[pos_] == '\t' ||
                                  bytes_[pos_] == '\r' || bytes_[pos_] == '\n')) {
    ++pos_;
  }
  const std::size_t start = pos_;
  while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
  std::string_view text = bytes_.substr(start, pos_ - start);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

std::string MshCursor::quoted(const char* what) {
  skip_space();
  if (pos_ >= bytes_.size() || bytes_[pos_] != '"') fail(fmt::format("expected a quoted {}", what));
  const std::size_t close = bytes_.find('"', pos_ + 1);
  if (close == std::string_view::npos) fail(fmt::format("unterminated quoted {}", what));
  std::string text(bytes_.substr(pos_ + 1, close - pos_ - 1));
  pos_ = close + 1;
  return text;
}

long long MshCursor::read_int(const char* what) {
  if (binary_) return raw<std::int32_t>(what);
  const std::string_view t = token(what);
  long long value = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (error != std::errc() || end != t.data() + t.size()) {
    fail(fmt::format("expected an integer ({}), found '{}'", what, t));
  }
  return value;
}

long long MshCursor::read_size(const char* what) {
  if (binary_) {
    const auto value = raw<std::uint64_t>(what);
    if (value > static_cast<std::uint64_t>(INT64_MAX)) fail(fmt::format("{} is too large", what));
    return static_cast<long long>(value);
  }
  const long long value = read_int(what);
  if (value < 0) fail(fmt::format("{} must not be negative, found {}", what, value));
  return value;
}

double MshCursor::read_double(const char* what) {
  if (binary_) return raw<double>(what);
  const std::string_view t = token(what);
  double value = 0.0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (error != std::errc() || end != t.data() + t.size()) {
    fail(fmt::format("expected a number ({}), found '{}'", what, t));
  }
  return value;
}

void MshCursor::skip_newline() {
  if (pos_ < bytes_.size() && bytes_[pos_] == '\r') ++pos_;
  if (pos_ < bytes_.size() && bytes_[pos_] == '\n') ++pos_;
}

void MshCursor::skip_section(std::string_view section) {
  const std::string end_tag = fmt::format("$End{}", section);
  std::size_t at = pos_;
  while (true) {
    at = bytes_.find(end_tag, at);
    if (at == std::string_view::npos)
      fail(fmt::format("missing {} (the section never ends)", end_tag));
    if (at == 0 || bytes_[at - 1] == '\n') break;
    ++at;
  }
  pos_ = at + end_tag.size();
}

void MshCursor::expect_end(std::string_view section) {
  const bool was_binary = binary_;
  binary_ = false;
  const std::string end_tag = fmt::format("$End{}", section);
  const std::string_view t = token(end_tag.c_str());
  if (t != end_tag) {
    fail(fmt::format("expected {} but found '{}' (wrong counts in the ${} section?)", end_tag,
                     t.substr(0, 40), section));
  }
  binary_ = was_binary;
}

}  // namespace riley::mesh
