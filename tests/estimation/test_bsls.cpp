#include "estimation/bsls.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "synthetic.hpp"

namespace pcavr::estimation {
namespace {

const Vec3 kTheta{1.2, 15.0, 300.0};

TEST(Bsls, RecoversNoiseFreeParametersWithin1e6Relative) {
  BslsSettings s;
  s.window = 100;
  Bsls est(s);
  test::SyntheticSource src(100.0, 0.0, 1);
  for (int i = 0; i < 300; ++i) {
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  for (int j = 0; j < 3; ++j) EXPECT_LT(test::rel_err(est.theta()[j], kTheta[j]), 1e-6) << "parameter " << j;
}

TEST(Bsls, EqualsBatchLeastSquaresOverTheLastNSamples) {
  // Oracle: a dense QR least-squares solve over exactly the last N samples.
  BslsSettings s;
  s.window = 40;
  s.ridge = 0;
  Bsls est(s);
  test::SyntheticSource src(200.0, 0.3, 5);
  std::vector<test::SyntheticSample> all;
  for (int i = 0; i < 173; ++i) {
    Vec3 theta = kTheta;
    if (i > 90) theta[2] = 3000;  // a change inside the history
    all.push_back(src.next(theta));
    est.update(all.back().phi, all.back().y_N);
  }
  Eigen::MatrixXd A(s.window, 3);
  Eigen::VectorXd y(s.window);
  for (int r = 0; r < s.window; ++r) {
    const auto& smp = all[all.size() - s.window + r];
    A.row(r) = smp.phi.transpose();
    y[r] = smp.y_N;
  }
  const Vec3 ref = A.colPivHouseholderQr().solve(y);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(est.theta()[j], ref[j], 1e-6 * std::abs(ref[j]) + 1e-9);
}

TEST(Bsls, ConstantDisplacementHoldsFiniteEstimate) {
  BslsSettings s;
  s.window = 20;  // short window: the 60 s run stays fast under the sanitizers
  Bsls est(s);
  test::SyntheticSource src(1000.0, 0.0, 2);
  for (int i = 0; i < 500; ++i) {
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  const Vec3 phi_rest = mds_regressor(0.01, 0.0, 0.0);
  for (int i = 0; i < 60000; ++i) est.update(phi_rest, kTheta.dot(phi_rest) + ((i % 2) ? 0.01 : -0.01));
  EXPECT_TRUE(est.theta().allFinite());
  EXPECT_GT(est.state().held_solves, 50000);  // rank-deficient window: estimate held
  EXPECT_NEAR(est.theta().dot(phi_rest), kTheta.dot(phi_rest), 0.05);
}

TEST(Bsls, WindowBelowThreeGivesInputErrorNamingKey) {
  BslsSettings s;
  s.window = 2;
  try {
    Bsls est(s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bsls.window"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcavr::estimation
