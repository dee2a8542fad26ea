#pragma once
// Guidance maths of paper 000 (LAFF, eq. 8-16) and paper 001 (robot-centred PFF, eq. 10-13) as
// small pure functions. Units: iso in metres, gamma in 1/m, so U_sig is dimensionless and its
// gradient is in 1/m; lambda in 1/m^2, so U'_att is in 1/m too; A_F in N*m turns both into N.
//
// Sign convention: the papers write U'_sig (eq. 11) with the gradient's minus sign and then use
// it as the repulsive force. We return the repulsive *force* direction explicitly: along +en,
// away from the surface (en points from the points to the REE), with the magnitude of eq. (11).
#include <cmath>

#include "core/math.hpp"

namespace pcavr::haptics {

// paper 000 eq. (10) / paper 001 eq. (12): modified sigmoid U_sig(iso) = 1 / (1 + e^(gamma |iso|)).
inline double sigmoid_potential(double iso_m, double gamma_per_m) {
  const double e = std::exp(std::min(700.0, gamma_per_m * std::abs(iso_m)));
  return 1.0 / (1.0 + e);
}

// paper 000 eq. (11): |dU_sig/diso| = gamma e^(gamma iso) / (1 + e^(gamma iso))^2 (1/m), written
// as gamma / (e^(-x/2) + e^(x/2))^2 so that large x neither overflows nor divides inf by inf.
inline double sigmoid_gradient_magnitude(double iso_m, double gamma_per_m) {
  const double x = std::min(700.0, gamma_per_m * std::abs(iso_m));
  const double c = std::exp(-0.5 * x) + std::exp(0.5 * x);
  return gamma_per_m / (c * c);
}

// paper 000 eq. (11): repulsive force direction and magnitude (1/m) of one local surface with
// unit normal en at iso value iso_m.
inline Vec3 sigmoid_repulsion(double iso_m, const Vec3& en, double gamma_per_m) {
  return sigmoid_gradient_magnitude(iso_m, gamma_per_m) * en;
}

// paper 000 eq. (13) / paper 001 (section 3.4.2): repulsion acts only while moving towards the
// obstacle, d . v < 0 (d is the repulsive direction); standing still or moving away gives none.
// Moving parallel to the surface within 1e-6 rad counts as not approaching, so that the rounding
// of a normal (float sums, ~1e-8 rad) cannot switch repulsion on and off.
inline bool approaching(const Vec3& d, const Vec3& v_m_per_s) { return d.dot(v_m_per_s) < -1e-6 * v_m_per_s.norm(); }

// paper 000 eq. (12): weight of the i-th predicted point, w = exp(-2 |p_REE - p_ES_i|) (metres).
inline double prediction_weight(const Vec3& p_ree_m, const Vec3& p_es_m) { return std::exp(-2.0 * (p_ree_m - p_es_m).norm()); }

// paper 000 eq. (15) / paper 001 eq. (11): U'_att = lambda (P_pole - p_REE) (1/m).
inline Vec3 attraction(const Vec3& p_pole_m, const Vec3& p_ree_m, double lambda_per_m2) {
  return lambda_per_m2 * (p_pole_m - p_ree_m);
}

// paper 000 eq. (16) / paper 001 eq. (13): guidance force A_F (U'_rep + U'_att), newtons.
inline Vec3 guidance_force(double gain_N_m, const Vec3& u_rep_per_m, const Vec3& u_att_per_m) {
  return gain_N_m * (u_rep_per_m + u_att_per_m);
}

// paper 000 eq. (17) / paper 001 eq. (8): F = K (P_proxy - P_HIP) + damping. The papers write
// "+ B V_HIP", which pumps energy into the device when the HIP moves into the surface; we damp
// the HIP velocity component into the surface (along -n), which opposes that motion.
inline Vec3 regional_force(const Vec3& p_proxy_m, const Vec3& p_hip_m, const Vec3& v_hip_m_per_s, const Vec3& n,
                           double K_N_per_m, double B_N_s_per_m) {
  const double vn = v_hip_m_per_s.dot(n);
  return K_N_per_m * (p_proxy_m - p_hip_m) - B_N_s_per_m * std::min(0.0, vn) * n;
}

}  // namespace pcavr::haptics
