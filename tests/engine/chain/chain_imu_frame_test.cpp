// The chain engine's IMU sensor axes (ChainImu::R_BS, compiled from the model's body-fixed
// X-Y-Z orientation angles, SPEC §1) against Simbody's own BodyRotationSequence, the
// rotation the Simbody engine gives the same sensor frame.
#include <gtest/gtest.h>

#include <SimTKcommon.h>

#include "ahtsim/engine/chain/chain_model.h"
#include "ahtsim/io/model_file.h"

namespace ahtsim {
namespace {

TEST(ChainImuFrame, SensorAxesAreTheBodyFixedXyzRotationOfTheImuFrame) {
  Model m = io::load_model("infant-4.5mo");
  ASSERT_FALSE(m.imus.empty());
  const Vec3 a{0.3, -0.7, 1.1};
  m.imus[0].frame.orientation_rad = a;
  const chain::ChainModel c = chain::compile_chain(m);
  ASSERT_GE(c.imus, 1);
  const SimTK::Rotation R(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.imu[0].R_BS(r, k), R[r][k], 1e-14) << r << "," << k;
}

}  // namespace
}  // namespace ahtsim
