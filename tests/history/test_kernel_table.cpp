// Kernel tables F.1 (I1) and F.2 (I2t) of thesis Appendix F and the van Hinsberg et al. (2011) set.
#include <gtest/gtest.h>

#include <cmath>

#include "history/kernel_error.hpp"
#include "history/kernel_table.hpp"

namespace riley::history {
namespace {

TEST(KernelTable, NamesAndSizes) {
  // The thesis' tables come first; the kernel-fit tables shipped with Riley follow them.
  const std::vector<std::string> names = kernel_table_names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "I1");
  EXPECT_EQ(names[1], "I2t");
  EXPECT_EQ(names[2], "van_hinsberg_2011");
  for (const char* name : {"I1", "I2t"}) {
    for (int m = 1; m <= 10; ++m) {
      const KernelTable table = kernel_table(name, m);
      EXPECT_EQ(table.name, name);
      ASSERT_EQ(table.size(), static_cast<std::size_t>(m));
      ASSERT_EQ(table.t_normalized.size(), static_cast<std::size_t>(m));
      for (int i = 0; i < m; ++i) {
        // Box constraints of Eq. (3.42), except a_1 > 1 for the I1 m = 1 set (App. F says so).
        EXPECT_GT(table.a[i], 0.0);
        if (!(m == 1 && std::string(name) == "I1")) {
          EXPECT_LE(table.a[i], 1.0);
        }
        if (i > 0) {
          EXPECT_GT(table.t_normalized[i], 2.0 * table.t_normalized[i - 1]);
        }
      }
    }
    EXPECT_THROW(kernel_table(name, 0), std::invalid_argument);
    EXPECT_THROW(kernel_table(name, 11), std::invalid_argument);
  }
  EXPECT_THROW(kernel_table("I2", 3), std::invalid_argument);
  EXPECT_GT(kernel_table("I1", 1).a[0], 1.0);
}

// The thesis text lists nine t̃ for this "10-member set"; the missing one is 10.
TEST(KernelTable, VanHinsberg2011) {
  const KernelTable table = kernel_table("van_hinsberg_2011", 10);
  const double expected_t[] = {0.1, 0.3, 1, 3, 10, 40, 190, 1000, 6500, 50000};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(table.t_normalized[i], expected_t[i]);
  EXPECT_DOUBLE_EQ(table.a[0], 0.23477481312586);
  EXPECT_DOUBLE_EQ(table.a[9], 0.63661146557001);
  EXPECT_THROW(kernel_table("van_hinsberg_2011", 9), std::invalid_argument);
}

// Spot checks of the transcription (first and last entries of selected rows of F.1 and F.2).
TEST(KernelTable, Transcription) {
  EXPECT_DOUBLE_EQ(kernel_table("I1", 1).t_normalized[0], 1.581186674);
  EXPECT_DOUBLE_EQ(kernel_table("I1", 5).a[4], 0.7701813938);
  EXPECT_DOUBLE_EQ(kernel_table("I1", 10).t_normalized[9], 348322.670028861);
  EXPECT_DOUBLE_EQ(kernel_table("I2t", 1).a[0], 0.9384724434);
  EXPECT_DOUBLE_EQ(kernel_table("I2t", 7).t_normalized[6], 4254.1243411105);
  EXPECT_DOUBLE_EQ(kernel_table("I2t", 10).a[9], 0.7652665389);
}

// The I_1 bound of every table decreases with m (Fig. 3.6), down to below 1e-2 at m = 10; the
// I1 sets are (near-)optimal for I_1, so they make |e_K(1)| vanish (< 3e-7).
TEST(KernelTable, BoundDecreasesWithM) {
  for (const char* name : {"I1", "I2t"}) {
    double previous = 1.0;
    for (int m = 1; m <= 10; ++m) {
      const I1Bound bound = i1_bound(kernel_table(name, m));
      EXPECT_LT(bound.value, previous) << name << " m = " << m;
      previous = bound.value;
    }
    EXPECT_LT(previous, 1e-2) << name;
  }
  for (int m = 1; m <= 10; ++m) {
    EXPECT_LT(i1_bound(kernel_table("I1", m)).at_window, 3e-7) << "m = " << m;
  }
  // The thesis: the van Hinsberg set is close to, but above, the optimized m = 10 sets.
  const double van_hinsberg = i1_bound(kernel_table("van_hinsberg_2011", 10)).value;
  EXPECT_GT(van_hinsberg, i1_bound(kernel_table("I1", 10)).value);
  EXPECT_LT(van_hinsberg, 2.0 * i1_bound(kernel_table("I1", 10)).value);
}

// I_1 levels of Fig. 3.6 (the figure has no numbers in the text): the thesis author's optimization
// script (public Python, lists "best_as_L1 / error_bounds_L1") gives I_1 of intermediate
// I_1-optimized sets, evaluated there by numerical quadrature. Our I_1 of those very parameters
// reproduces them to ≤ 2.5e-7 relative (their quadrature; ours is checked to 1e-12 in
// KernelError.I1BoundMatchesQuadrature), hence the 1e-6 tolerance. The final Table F.1 sets are at
// or below those levels for m = 1 … 4; for m = 7 the table's I_1 = 0.01894 is 8.6 % above the
// author's intermediate m = 7 set (0.01743): Table F.1 m = 7 is not the best set the author had.
TEST(KernelTable, BoundMatchesTheAuthorsValues) {
  struct Set {
    std::vector<double> a, t;
    double bound;
  };
  const Set sets[] = {
      {{1.055699152}, {1.656571537}, 0.593414984},
      {{0.595936548, 0.765862627}, {0.758737731, 8.130844515}, 0.274615576},
      {{0.457076294, 0.52049493, 0.730234918},
       {0.523735503, 3.463557465, 35.209010652},
       0.141643164},
      {{0.378123792, 0.420250984, 0.515234662, 0.747882647},
       {0.377168054, 1.883663548, 12.085534613, 127.522988007},
       0.077836293},
      {{0.28596607, 0.296473585, 0.323588913, 0.360741831, 0.417056856, 0.514260513, 0.746597256},
       {0.222165932, 0.730394698, 2.617417995, 10.658764953, 52.200869695, 340.581473772,
        3862.218173227},
       0.017434941},
  };
  for (const Set& set : sets) {
    const KernelTable table{"author", set.a, set.t};
    EXPECT_NEAR(i1_bound(table).value, set.bound, 1e-6 * set.bound) << "m = " << set.a.size();
    const int m = static_cast<int>(set.a.size());
    const double final_table = i1_bound(kernel_table("I1", m)).value;
    if (m <= 4) {
      EXPECT_LE(final_table, set.bound) << "m = " << m;
    } else {
      EXPECT_NEAR(final_table / set.bound, 1.086, 0.001) << "m = " << m;  // the exception above
    }
  }
}

}  // namespace
}  // namespace riley::history
