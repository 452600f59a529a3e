// dempnm::boundaryPoreDragForce (dempnm/BoundaryPoreDrag.hpp), the drag PnmFluidModel gives the
// particles of large boundary pores, against the validation reference it was moved out of
// (reference/rong, Rong, Dong & Yu 2013). The model's function must equal the reference bit for bit
// (same operations, same order), so moving the physics into dempnm changes no result.
#include "dempnm/BoundaryPoreDrag.hpp"
#include "reference/rong/rong.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

TEST(PnmBoundaryPoreDrag, EqualsTheRongReferenceBitForBit) {
  const double mus[] = {1.8e-5, 1e-3, 0.0424, 0.446};
  const double rhos[] = {1.25, 1000.0};
  const double ds[] = {9.6e-5, 2.5e-3, 0.01};
  const double ws[] = {1e-6, 3.7e-4, 0.012, 0.9, 25.0, -0.3};
  int n = 0;
  for (double eps = 0.05; eps <= 1.0; eps += 0.05)
    for (double mu : mus)
      for (double rho : rhos)
        for (double d : ds)
          for (double w : ws) {
            const double model = dempnm::boundaryPoreDragForce(eps, w, d, mu, rho);
            const double ref = reference::rong::dragForce(eps, w, d, mu, rho);
            ASSERT_EQ(model, ref) << "eps " << eps << " w " << w << " d " << d << " mu " << mu << " rho "
                                  << rho;
            ++n;
          }
  EXPECT_EQ(n, 19 * 4 * 2 * 3 * 6);
  // eps = 1 exactly (the loop above stops short of it by round-off).
  EXPECT_EQ(dempnm::boundaryPoreDragForce(1.0, 0.1, 1e-3, 1e-3, 1000.0),
            reference::rong::dragForce(1.0, 0.1, 1e-3, 1e-3, 1000.0));
}

TEST(PnmBoundaryPoreDrag, RejectsWhatTheReferenceRejects) {
  EXPECT_THROW(dempnm::boundaryPoreDragForce(0.0, 0.1, 1e-3, 1e-3, 1000.0), std::invalid_argument);
  EXPECT_THROW(dempnm::boundaryPoreDragForce(1.2, 0.1, 1e-3, 1e-3, 1000.0), std::invalid_argument);
  EXPECT_THROW(dempnm::boundaryPoreDragForce(0.5, 0.0, 1e-3, 1e-3, 1000.0), std::invalid_argument);
  EXPECT_THROW(reference::rong::dragForce(0.5, 0.0, 1e-3, 1e-3, 1000.0), std::invalid_argument);
}
