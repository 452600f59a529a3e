// Packing generator and CSV I/O tests. References: lattice solid fractions are closed forms
// (SC pi/6, BCC pi sqrt(3)/8, FCC pi sqrt(2)/6); the random packings must hit the requested
// porosity by construction (radii scaled to the exact solid volume, tolerance 1e-9 for rounding)
// and keep every overlap below 1e-3 of the radius (the contract of PackingGenerator.hpp).
#include "dem/PackingGenerator.hpp"
#include "dem/PackingIo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace {

using dem::Box;
using dem::Lattice;

TEST(Lattice, TouchingSolidFractionsMatchClosedForms) {
  EXPECT_NEAR(dem::maxSolidFraction(Lattice::SimpleCubic), std::numbers::pi / 6.0, 1e-14);
  EXPECT_NEAR(dem::maxSolidFraction(Lattice::BodyCentredCubic), std::numbers::pi * std::sqrt(3.0) / 8.0,
              1e-14);
  EXPECT_NEAR(dem::maxSolidFraction(Lattice::FaceCentredCubic), std::numbers::pi * std::sqrt(2.0) / 6.0,
              1e-14);
}

TEST(Lattice, PackingHasRequestedSolidFractionAndCount) {
  for (Lattice l : {Lattice::SimpleCubic, Lattice::BodyCentredCubic, Lattice::FaceCentredCubic}) {
    const double a = dem::latticeCellSize(l, 1e-3, 0.4);
    const dem::Packing p = dem::latticePacking(l, {3, 4, 5}, 1e-3, a);
    EXPECT_EQ(p.size(), static_cast<std::size_t>(60 * dem::spheresPerCell(l)));
    EXPECT_NEAR(1.0 - dem::porosity(p), 0.4, 1e-12);
    EXPECT_LT(dem::maxOverlapFraction(p), 0.0);
  }
}

TEST(Lattice, TouchingFccHasZeroOverlapAcrossPeriodicFaces) {
  const double r = 1e-3;
  const double a =
      dem::latticeCellSize(Lattice::FaceCentredCubic, r, dem::maxSolidFraction(Lattice::FaceCentredCubic));
  const dem::Packing p = dem::latticePacking(Lattice::FaceCentredCubic, {3, 3, 3}, r, a);
  EXPECT_NEAR(dem::maxOverlapFraction(p), 0.0, 1e-9);
}

TEST(Lattice, RejectsOverlapAndBadSolidFraction) {
  EXPECT_THROW(dem::latticeCellSize(Lattice::SimpleCubic, 1e-3, 0.6), std::invalid_argument);
  EXPECT_THROW(dem::latticePacking(Lattice::SimpleCubic, {2, 2, 2}, 1e-3, 1.9e-3), std::invalid_argument);
  EXPECT_THROW(dem::latticePacking(Lattice::SimpleCubic, {0, 2, 2}, 1e-3, 3e-3), std::invalid_argument);
}

struct RandomCase {
  double porosity;
  double spread;
  std::array<bool, 3> periodic;
};

class RandomPackingReach : public ::testing::TestWithParam<RandomCase> {};

TEST_P(RandomPackingReach, HitsPorosityWithOverlapBelowTolerance) {
  const RandomCase c = GetParam();
  const double r = 1e-3;
  // About 500 spheres.
  const double l = std::cbrt(500 * (4.0 / 3.0) * std::numbers::pi * r * r * r / (1.0 - c.porosity));
  const Box box{{-0.5 * l, 0.0, 0.0}, {0.5 * l, l, l}};
  dem::RandomPackingReport rep;
  const dem::Packing p = dem::randomPacking(box, c.periodic, c.porosity, r, c.spread, 7, {}, &rep);
  EXPECT_NEAR(dem::porosity(p), c.porosity, 1e-9);
  EXPECT_LT(dem::maxOverlapFraction(p), 1e-3);
  EXPECT_TRUE(rep.converged);
  EXPECT_NEAR(static_cast<double>(p.size()), 500.0 / (1.0 + c.spread * c.spread), 2.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.radius[i], r * (1.0 - c.spread) * 0.97);
    EXPECT_LE(p.radius[i], r * (1.0 + c.spread) * 1.03);
    for (int k = 0; k < 3; ++k) {
      const double lo = c.periodic[k] ? 0.0 : p.radius[i] * (1.0 - 1e-9);
      EXPECT_GE(p.centre[i][k], box.lo[k] + lo);
      EXPECT_LE(p.centre[i][k], box.hi[k] - lo);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Porosities, RandomPackingReach,
    ::testing::Values(RandomCase{0.62, 0.0, {true, true, true}}, RandomCase{0.45, 0.2, {true, true, false}},
                      RandomCase{0.40, 0.0, {true, true, true}}, RandomCase{0.40, 0.0, {true, true, false}},
                      RandomCase{0.37, 0.0, {true, true, true}}, RandomCase{0.36, 0.5, {true, true, true}}));

TEST(RandomPacking, SameSeedSamePackingOtherSeedDiffers) {
  const Box box{{0, 0, 0}, {0.012, 0.012, 0.012}};
  const dem::Packing a = dem::randomPacking(box, {true, true, true}, 0.5, 1e-3, 0.1, 3);
  const dem::Packing b = dem::randomPacking(box, {true, true, true}, 0.5, 1e-3, 0.1, 3);
  const dem::Packing c = dem::randomPacking(box, {true, true, true}, 0.5, 1e-3, 0.1, 4);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.centre[5].x, b.centre[5].x);
  EXPECT_NE(a.centre[5].x, c.centre[5].x);
}

TEST(RandomPacking, ImpossibleTargetThrowsNamingTheOverlap) {
  const Box box{{0, 0, 0}, {0.01, 0.01, 0.01}};
  dem::RandomPackingOptions o;
  o.maxIterations = 3000;
  try {
    dem::randomPacking(box, {true, true, true}, 0.30, 1e-3, 0.0, 1, o);
    FAIL() << "porosity 0.30 of equal spheres is beyond random close packing";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("max overlap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dem::randomPacking(box, {true, true, true}, 1.2, 1e-3, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(dem::randomPacking(box, {true, true, true}, 0.5, -1e-3, 0.0, 1), std::invalid_argument);
}

// The periodic cell's start (cases/periodic_cell/cell.toml, issue 12): 403 equal spheres in a cube of
// 15 R at porosity 0.5 with min_gap 0.12 R. The gap is the contract (every pair apart by 0.12 R);
// without the option FIRE stops pairs at touching distance (the start that jammed the DEM-LBM cell),
// so the same seed then has pairs far closer than 0.12 R and the check fails.
TEST(RandomPacking, MinimumGapHoldsAtSolidFractionHalfAndFailsWithoutIt) {
  const double r = 1.0;
  const Box box{{0, 0, 0}, {15.0 * r, 15.0 * r, 15.0 * r}};
  dem::RandomPackingOptions gap;
  gap.minGapFraction = 0.12;
  for (std::uint64_t seed : {20190343u, 20190344u}) { // the cell's seed and its second packing's
    dem::RandomPackingReport rep;
    const dem::Packing p = dem::randomPacking(box, {true, true, true}, 0.5, r, 0.0, seed, gap, &rep);
    EXPECT_TRUE(rep.converged);
    EXPECT_EQ(p.size(), 403u);
    EXPECT_NEAR(dem::porosity(p), 0.5, 1e-9);
    // Equal spheres: maxOverlapFraction is minus the smallest gap / R.
    EXPECT_LE(dem::maxOverlapFraction(p), -0.12 * (1.0 - 1e-9)) << "seed " << seed;
    std::printf("  seed %llu: smallest gap %.4f R after %d FIRE iterations\n",
                static_cast<unsigned long long>(seed), -dem::maxOverlapFraction(p), rep.iterations);
  }
  const dem::Packing touching = dem::randomPacking(box, {true, true, true}, 0.5, r, 0.0, 20190343);
  EXPECT_GT(dem::maxOverlapFraction(touching), -0.01) << "without the gap, pairs touch to within 0.01 R";
  // A gap the inflated spheres cannot reach: 0.5 (1 + 0.2/2)^3 = 0.67 is above random close packing.
  dem::RandomPackingOptions tooWide;
  tooWide.minGapFraction = 0.2;
  tooWide.maxIterations = 3000;
  try {
    dem::randomPacking(box, {true, true, true}, 0.5, r, 0.0, 20190343, tooWide);
    FAIL() << "a gap of 0.2 R at porosity 0.5 is beyond random close packing of the inflated spheres";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short of the required gap of 0.2 mean radii"), std::string::npos)
        << e.what();
  }
}

TEST(LoosePacking, InsertionStateHasGapsAndSolidFraction) {
  const Box box{{0, 0, 0}, {0.02, 0.02, 0.02}};
  const dem::Packing p = dem::loosePacking(box, {true, true, false}, 1e-3, 0.0, 11);
  EXPECT_NEAR(1.0 - dem::porosity(p), 0.25, 1e-9);
  // Every gap at least 0.02 R: max "overlap" is at most -0.02.
  EXPECT_LE(dem::maxOverlapFraction(p), -0.02 * (1.0 - 1e-9));
}

TEST(PackingIo, CsvRoundTripIsExact) {
  const Box box{{0, 0, 0}, {0.01, 0.01, 0.01}};
  const dem::Packing p = dem::randomPacking(box, {true, true, true}, 0.6, 1e-3, 0.2, 5);
  std::stringstream ss;
  dem::writePackingCsv(ss, p);
  const dem::Packing q = dem::readPackingCsv(ss, "mem", box, {true, true, true});
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.centre[i].x, q.centre[i].x);
    EXPECT_EQ(p.centre[i].z, q.centre[i].z);
    EXPECT_EQ(p.radius[i], q.radius[i]);
  }
}

TEST(PackingIo, BadCsvNamesLineAndProblem) {
  const Box box{{0, 0, 0}, {1, 1, 1}};
  const auto message = [&](const std::string& text) {
    std::stringstream ss(text);
    try {
      dem::readPackingCsv(ss, "bed.csv", box);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("a,b,c\n1,2,3\n").find("bed.csv:1: expected the header"), std::string::npos);
  EXPECT_NE(message("x,y,z,r\n1,2,3\n").find("bed.csv:2: column 4 (r): missing"), std::string::npos);
  EXPECT_NE(message("x,y,z,r\n1,2,3,4\n1,2,q,4\n").find("bed.csv:3: column 3 (z): 'q' is not a number"),
            std::string::npos);
  EXPECT_NE(message("x,y,z,r\n1,2,3,0\n").find("bed.csv:2: column 4 (r): radius 0 is not positive"),
            std::string::npos);
  EXPECT_NE(message("x,y,z,r\n1,nan,3,1\n").find("bed.csv:2: column 2 (y): 'nan' is not finite"),
            std::string::npos);
  EXPECT_NE(message("").find("bed.csv:0: empty file"), std::string::npos);
  EXPECT_NE(message("x,y,z,r\n\n").find("no spheres after the header"), std::string::npos);
  EXPECT_NE(message(std::string("x,y,z,r\n1,2\0,3,1\n", 17))
                .find("bed.csv:2: column 4: byte 0x00: not a text file"),
            std::string::npos);
  // The control: a good file with blank lines and spaces is read, with each sphere's line.
  std::stringstream good("x, y, z, r\n\n1,2,3,0.5\n 4 , 5 , 6 , 0.25 \n");
  std::vector<int> lines;
  const dem::Packing p = dem::readPackingCsv(good, "bed.csv", box, {}, &lines);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(lines, (std::vector<int>{3, 4}));
  EXPECT_EQ(p.radius[1], 0.25);
}

} // namespace
