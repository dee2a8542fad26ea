#include "estimation/affrls.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/yaml.hpp"
#include "synthetic.hpp"

namespace pcavr::estimation {
namespace {

const Vec3 kTheta{1.2, 15.0, 300.0};

TEST(Affrls, RecoversNoiseFreeParametersWithin1e6Relative) {
  AffrlsSettings s;
  Affrls est(s);
  test::SyntheticSource src(100.0, 0.0, 1);
  for (int i = 0; i < 2000; ++i) {
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  for (int j = 0; j < 3; ++j) EXPECT_LT(test::rel_err(est.theta()[j], kTheta[j]), 1e-6) << "parameter " << j;
}

// First time after `t_change` from which k̂ stays within 5% of `k_true` until the end.
template <class Est>
double convergence_time_s(Est& est, double noise_N, double t_change, double k_after, double* lambda_min = nullptr) {
  test::SyntheticSource src(100.0, noise_N, 11);
  double t_in = -1;
  for (int i = 0; i < 1000; ++i) {
    Vec3 theta = kTheta;
    const double t = i / 100.0;
    if (t >= t_change) theta[2] = k_after;
    const auto smp = src.next(theta);
    est.update(smp.phi, smp.y_N);
    if constexpr (std::is_same_v<Est, Affrls>) {
      if (lambda_min && t >= t_change) *lambda_min = std::min(*lambda_min, est.state().lambda);
    }
    if (t < t_change) continue;
    const bool in = test::rel_err(est.theta()[2], k_after) < 0.05;
    if (in && t_in < 0) t_in = t - t_change;
    if (!in) t_in = -1;
  }
  return t_in < 0 ? 1e9 : t_in;
}

TEST(Affrls, StepInStiffnessIsDetectedAndReconvergesFasterThanEwrls098) {
  AffrlsSettings as;
  as.variance_floor_N2 = 0.05 * 0.05;
  Affrls aff(as);
  EwrlsSettings es;
  es.lambda = 0.98;
  Ewrls ew(es);
  double lambda_min = 1;
  const double t_aff = convergence_time_s(aff, 0.05, 5.0, 3000.0, &lambda_min);
  const double t_ew = convergence_time_s(ew, 0.05, 5.0, 3000.0);
  EXPECT_DOUBLE_EQ(lambda_min, as.lambda_reset);  // the change was detected: λ reset to 0.9
  EXPECT_GE(aff.state().change_events, 1);
  EXPECT_LT(t_aff, 5.0);
  EXPECT_LT(t_aff, t_ew) << "affRLS " << t_aff << " s, EWRLS(0.98) " << t_ew << " s";
  EXPECT_DOUBLE_EQ(aff.state().lambda, as.lambda_max);  // and settled back at 0.98
}

TEST(Affrls, NoFalseDetectionsOnStationaryNoisyData) {
  AffrlsSettings s;
  s.variance_floor_N2 = 0.05 * 0.05;
  Affrls est(s);
  test::SyntheticSource src(100.0, 0.05, 3);
  for (int i = 0; i < 1000; ++i) {
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  const long before = est.state().detections;
  for (int i = 0; i < 3000; ++i) {
    const auto smp = src.next(kTheta);
    est.update(smp.phi, smp.y_N);
  }
  EXPECT_LE(est.state().detections - before, 30);  // <= 1% of stationary updates
}

TEST(Affrls, ConstantDisplacementFor60sKeepsCovarianceBoundedAndPositiveDefinite) {
  AffrlsSettings s;
  Affrls est(s);
  const Vec3 phi_rest = mds_regressor(0.01, 0.0, 0.0);
  for (int i = 0; i < 60000; ++i) {
    est.update(phi_rest, kTheta.dot(phi_rest) + ((i % 2) ? 0.01 : -0.01));
    if (i % 5000 == 0 || i == 59999) {
      const Mat3& P = est.state().rls.P;
      ASSERT_TRUE(P.allFinite());
      ASSERT_TRUE(est.theta().allFinite());
      ASSERT_LE(P.trace(), std::max(s.rls.trace_max, 3 * s.rls.initial_covariance) * (1 + 1e-12));
      ASSERT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * P.trace());
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(P);
      ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0);
    }
  }
}

TEST(Affrls, BadSettingsGiveInputErrorsNamingTheKey) {
  struct Case {
    const char* yaml;
    const char* key;
  } cases[] = {{"window: 1\n", "window"}, {"lambda_reset: 0\n", "lambda_reset"}, {"lambda_max: 1.2\n", "lambda_max"},
               {"rls: {lambda: -0.1}\n", "lambda"}};
  for (const auto& c : cases) {
    AffrlsSettings s;
    try {
      config::load_into(YamlNode::parse(c.yaml, "aff.yaml"), s);
      ADD_FAILURE() << "no error for " << c.yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("aff.yaml"), std::string::npos) << e.what();
    }
  }
  AffrlsSettings s;
  s.window = 1;
  EXPECT_THROW(Affrls{s}, InputError);
}

}  // namespace
}  // namespace pcavr::estimation
