// The suspension-layer viscosity (Eq. 22-23): the three-regime blend is continuous and reaches the
// water's and the soil's viscosities at the layer's edges; the Chezy viscosity is the stress
// rho_s C_f |v|^2 over the shear rate, capped where the shear rate vanishes.
#include "isph/soil/suspension.hpp"
#include <gtest/gtest.h>

namespace {

TEST(Suspension, BlendIsContinuousAndReachesBothMaterials) {
  const double mu_f = 1e-3, mu_c = 0.5, mu_s = 300.0;
  EXPECT_DOUBLE_EQ(isph::suspension_blend(0.0, mu_f, mu_c, mu_s), mu_f);
  EXPECT_DOUBLE_EQ(isph::suspension_blend(1.0, mu_f, mu_c, mu_s), mu_s);
  EXPECT_DOUBLE_EQ(isph::suspension_blend(0.4, mu_f, mu_c, mu_s), mu_c);
  EXPECT_DOUBLE_EQ(isph::suspension_blend(0.1, mu_f, mu_c, mu_s), 0.5 * (mu_f + mu_c));
  EXPECT_DOUBLE_EQ(isph::suspension_blend(0.8, mu_f, mu_c, mu_s), 0.5 * (mu_c + mu_s));
  // Continuous at the regime edges (the paper's Eq. 23 without the factor c jumps at c = 0).
  for (double edge : {0.2, 0.6})
    EXPECT_NEAR(isph::suspension_blend(edge - 1e-12, mu_f, mu_c, mu_s),
                isph::suspension_blend(edge + 1e-12, mu_f, mu_c, mu_s), 1e-9);
}

TEST(Suspension, ChezyViscosity) {
  isph::Soil s;
  s.density = 1540.0;
  s.viscosity_max = 1000.0;
  // rho_s C_f |v|^2 / |S| + mu_T: 1540 * 0.01 * 4 / 20 + 0.1 = 3.18 Pa s.
  EXPECT_NEAR(isph::chezy_viscosity(s, 0.01, 4.0, 20.0, 0.1), 3.18, 1e-12);
  EXPECT_DOUBLE_EQ(isph::chezy_viscosity(s, 0.01, 4.0, 0.0, 0.1), 1000.1); // no shear: the cap
  EXPECT_DOUBLE_EQ(isph::chezy_viscosity(s, 0.01, 4.0, 1e-6, 0.0), 1000.0);
  EXPECT_DOUBLE_EQ(isph::chezy_viscosity(s, 0.01, 0.0, 0.0, 0.1), 0.1); // at rest: no stress
}

} // namespace
