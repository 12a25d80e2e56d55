#pragma once
// A read position in the bytes of a .msh file, for the gmsh reader. Numbers are read as ASCII
// tokens or as raw little-endian binary values, depending on the file type; every failure
// throws core::InputError naming the file and the line (ASCII) or the byte offset (binary).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace riley::mesh {

class MshCursor {
 public:
  MshCursor(std::string_view bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

  void set_binary(bool binary) { binary_ = binary; }
  bool binary() const { return binary_; }
  void set_section(std::string_view section) { section_ = section; }
  bool at_end();  // only whitespace left

  // "file:line" (ASCII) or "file ($Section, byte N)" (binary) at the current position.
  std::string where() const;
  [[noreturn]] void fail(const std::string& message) const;

  // ASCII: the next whitespace-separated token (fails at the end of the file).
  std::string_view token(const char* what);
  // The next line (without '\n'), after skipping leading blank space.
  std::string_view line();
  // A double-quoted string (ASCII, also in binary files: $PhysicalNames is always text).
  std::string quoted(const char* what);

  // Numbers in the file's encoding: binary "int" (4 bytes), "size_t" (8 bytes), double.
  long long read_int(const char* what);
  long long read_size(const char* what);
  double read_double(const char* what);

  // After a section header in a binary file: skips exactly the one newline before the payload
  // (skipping all blank space could eat payload bytes such as 0x0a or 0x20).
  void skip_newline();
  // Skips to the line after "$End<section>" (used for sections the reader does not need).
  void skip_section(std::string_view section);
  // Expects "$End<section>" as the next token (after the binary payload, a newline is skipped).
  void expect_end(std::string_view section);

 private:
  void skip_space();
  template <typename T>
  T raw(const char* what) {
    if (pos_ + sizeof(T) > bytes_.size())
      fail(std::string("unexpected end of file reading ") + what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  std::string_view bytes_;
  std::string file_;
  std::string section_;
  std::size_t pos_ = 0;
  bool binary_ = false;
};

}  // namespace riley::mesh
