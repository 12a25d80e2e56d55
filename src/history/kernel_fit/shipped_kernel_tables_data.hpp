#pragma once
// The embedded text of data/kernel_tables/*.toml (generated source, see CMakeLists.txt).
#include <vector>

namespace riley::history {

struct ShippedKernelTableText {
  const char* cost;  // file prefix: "i1", "i2t", …
  int exponentials;  // m
  const char* file;  // e.g. "i1_m05.toml"
  const char* text;  // the TOML
};

const std::vector<ShippedKernelTableText>& shipped_kernel_table_texts();

}  // namespace riley::history
