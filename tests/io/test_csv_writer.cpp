#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/csv_writer.hpp"

namespace fs = std::filesystem;

TEST(CsvSeries, OnlyCommittedCompleteRowsReachTheFile) {
  const fs::path file =
      fs::temp_directory_path() / ("riley_csv_" + std::to_string(getpid()) + ".csv");
  auto read = [&] {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  {
    riley::io::CsvSeries csv(file, "t,id,x");
    EXPECT_EQ(read(), "t,id,x\n");
    csv.field(0.1);
    csv.field(7LL);
    csv.field(-2.5e-7);
    csv.end_row();
    csv.field(0.2);  // an open row is not written by commit()
    csv.commit();
    EXPECT_EQ(read(), "t,id,x\n0.1,7,-2.5e-07\n");
  }
  fs::remove(file);
}
