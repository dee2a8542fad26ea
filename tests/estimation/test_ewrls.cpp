#include "estimation/ewrls.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/yaml.hpp"
#include "synthetic.hpp"

namespace pcavr::estimation {
namespace {

const Vec3 kTheta{1.2, 15.0, 300.0};  // m (kg), b (N s/m), k (N/m)

TEST(Ewrls, RecoversNoiseFreeParametersWithin1e6Relative) {
  EwrlsSettings s;
  s.lambda = 0.98;
  Ewrls est(s);
  test::SyntheticSource src(100.0, 0.0, 1);
  for (int i = 0; i < 2000; ++i) {
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  for (int j = 0; j < 3; ++j) EXPECT_LT(test::rel_err(est.theta()[j], kTheta[j]), 1e-6) << "parameter " << j;
}

TEST(Ewrls, ConstantDisplacementFor60sKeepsCovarianceBoundedAndPositiveDefinite) {
  EwrlsSettings s;
  s.lambda = 0.9;  // strongest forgetting the paper uses: fastest wind-up without the guard
  Ewrls est(s);
  test::SyntheticSource src(1000.0, 0.0, 2);
  for (int i = 0; i < 1000; ++i) {  // 1 s of exciting motion first
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  const Vec3 phi_rest = mds_regressor(0.01, 0.0, 0.0);  // tool resting still at 10 mm
  for (int i = 0; i < 60000; ++i) {
    est.update(phi_rest, kTheta.dot(phi_rest) + ((i % 2) ? 0.01 : -0.01));
    if (i % 5000 == 0 || i == 59999) {
      const Mat3& P = est.state().P;
      ASSERT_TRUE(P.allFinite());
      ASSERT_TRUE(est.theta().allFinite());
      ASSERT_LE(P.trace(), s.trace_max * (1 + 1e-12));
      ASSERT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * P.trace());
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(P);
      ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0);
    }
  }
  EXPECT_GT(est.state().guard_steps, 50000);  // the guard did act
  // The still tool determines k·x exactly; the estimate must still predict the resting force.
  EXPECT_NEAR(est.theta().dot(phi_rest), kTheta.dot(phi_rest), 0.05);
}

TEST(Ewrls, WithoutGuardTheSameInputWindsUp) {
  // Oracle for the test above: with the bound lifted (to its largest allowed value), P does blow
  // up on this input, eleven orders of magnitude past the default bound.
  EwrlsSettings s;
  s.lambda = 0.9;
  s.trace_max = 1e15;
  Ewrls est(s);
  const Vec3 phi_rest = mds_regressor(0.01, 0.0, 0.0);
  for (int i = 0; i < 2000; ++i) est.update(phi_rest, 3.0);
  EXPECT_GT(est.state().P.trace(), 1e14);
}

TEST(Ewrls, LambdaOutsideZeroOneGivesInputErrorNamingKey) {
  for (double bad : {0.0, -0.5, 1.01}) {
    EwrlsSettings s;
    s.lambda = bad;
    try {
      Ewrls est(s);
      ADD_FAILURE() << "no error for lambda " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ewrls.lambda"), std::string::npos) << e.what();
    }
  }
  EwrlsSettings s;
  const YamlNode n = YamlNode::parse("lambda: 1.5\n", "est.yaml");
  try {
    config::load_into(n, s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("est.yaml:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lambda"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace pcavr::estimation
