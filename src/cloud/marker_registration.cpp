#include "cloud/marker_registration.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

namespace pcavr::cloud {

namespace {

double bilinear(const cv::Mat& g, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= g.cols || y0 + 1 >= g.rows) return std::nan("");
  const double ax = x - x0, ay = y - y0;
  const float* r0 = g.ptr<float>(y0);
  const float* r1 = g.ptr<float>(y0 + 1);
  return (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) + ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
}

// Refines the four corners of a dark square by fitting a straight line to each side through
// sub-pixel edge points (half-level crossings along the side's normal) and
// intersecting adjacent lines: a side's many edge points fix it far better than one corner.
bool refine_corners_by_edges(const cv::Mat& gray_f, std::vector<cv::Point2d>& c) {
  struct Line {
    Eigen::Vector2d p, d;
  };
  Line lines[4];
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a(c[k].x, c[k].y), b(c[(k + 1) % 4].x, c[(k + 1) % 4].y);
    const double len = (b - a).norm();
    if (len < 8) return false;
    const Eigen::Vector2d d = (b - a) / len, n(-d.y(), d.x());
    std::vector<Eigen::Vector2d> pts;
    const int samples = static_cast<int>(len * 2);
    for (int s = 0; s <= samples; ++s) {
      const double t = 0.15 + 0.7 * s / samples;
      const Eigen::Vector2d q = a + t * (b - a);
      constexpr int kN = 25;  // profile from -3 to +3 px, 0.25 px steps
      double prof[kN];
      bool ok = true;
      for (int j = 0; j < kN; ++j) {
        const Eigen::Vector2d r = q + (-3.0 + 0.25 * j) * n;
        prof[j] = bilinear(gray_f, r.x(), r.y());
        ok &= std::isfinite(prof[j]);
      }
      if (!ok) continue;
      // The edge is where the profile crosses halfway between the outside (white) and inside
      // (black) levels: unbiased for any symmetric blur, and for a sharp step between two
      // pixels too (the gradient maximum of an interpolated step is not).
      const double outside = (prof[0] + prof[1] + prof[2]) / 3, inside = (prof[kN - 1] + prof[kN - 2] + prof[kN - 3]) / 3;
      if (outside - inside < 20) continue;
      const double level = 0.5 * (outside + inside);
      double best = -1, best_dist = 1e9;
      for (int j = 0; j + 1 < kN; ++j) {
        if (prof[j] >= level && prof[j + 1] < level) {
          const double x = j + (prof[j] - level) / (prof[j] - prof[j + 1]);
          if (std::abs(x - 12) < best_dist) {
            best_dist = std::abs(x - 12);
            best = x;
          }
        }
      }
      if (best < 0) continue;
      pts.push_back(q + (-3.0 + 0.25 * best) * n);
    }
    if (pts.size() < 6) return false;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    lines[k] = {mean, es.eigenvectors().col(1)};
  }
  // Corner k is the intersection of side k-1 (corner k-1 -> k) and side k (corner k -> k+1).
  for (int k = 0; k < 4; ++k) {
    const Line& l1 = lines[(k + 3) % 4];
    const Line& l2 = lines[k];
    Eigen::Matrix2d A;
    A << l1.d, -l2.d;
    if (std::abs(A.determinant()) < 1e-6) return false;
    const Eigen::Vector2d st = A.inverse() * (l2.p - l1.p);
    const Eigen::Vector2d x = l1.p + st.x() * l1.d;
    if ((x - Eigen::Vector2d(c[k].x, c[k].y)).norm() > 2.0) return false;
    c[k] = cv::Point2d(x.x(), x.y());
  }
  return true;
}

}  // namespace

std::optional<MarkerDetection> detect_marker(const RgbImage& rgb, const Intrinsics& K, const MarkerSpec& spec) {
  if (rgb.rgb.size() != static_cast<std::size_t>(rgb.width) * rgb.height * 3 || rgb.width == 0) return std::nullopt;
  cv::Mat img(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.rgb.data())), gray;
  cv::cvtColor(img, gray, cv::COLOR_RGB2GRAY);
  const auto dict = cv::aruco::getPredefinedDictionary(static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(spec.dictionary));
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  params->cornerRefinementWinSize = 4;
  params->cornerRefinementMaxIterations = 100;
  params->cornerRefinementMinAccuracy = 0.001;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dict, corners, ids, params);
  int found = -1;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == spec.id) found = static_cast<int>(k);
  if (found < 0) return std::nullopt;

  const double h = 0.5 * spec.side_m;
  const std::vector<cv::Point3d> obj{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2d> img_pts;
  for (const auto& c : corners[found]) img_pts.emplace_back(c.x, c.y);
  {
    cv::Mat gray_f;
    gray.convertTo(gray_f, CV_32F);
    for (int it = 0; it < 3; ++it) refine_corners_by_edges(gray_f, img_pts);
  }
  const cv::Matx33d Km(K.fx_px, 0, K.cx_px, 0, K.fy_px, K.cy_px, 0, 0, 1);
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(obj, img_pts, Km, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE)) return std::nullopt;
  cv::solvePnPRefineLM(obj, img_pts, Km, cv::noArray(), rvec, tvec);

  cv::Mat Rcv;
  cv::Rodrigues(rvec, Rcv);
  Eigen::Matrix3d R;
  cv::cv2eigen(Rcv, R);
  MarkerDetection det;
  det.T_cam_marker.linear() = R;
  det.T_cam_marker.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  std::vector<cv::Point2d> proj;
  cv::projectPoints(obj, rvec, tvec, Km, cv::noArray(), proj);
  double ss = 0;
  for (int k = 0; k < 4; ++k) {
    det.corners_px[k] = Eigen::Vector2d(img_pts[k].x, img_pts[k].y);
    ss += std::pow(proj[k].x - img_pts[k].x, 2) + std::pow(proj[k].y - img_pts[k].y, 2);
  }
  det.reprojection_rms_px = std::sqrt(ss / 4);
  return det;
}

// The depth plane is fitted over the marker square scaled by this factor about its centre: 1.25
// covers 0.125 m of the 0.140 m white plate (a 0.100 m marker), staying 7.5 mm off its edges.
constexpr double kPlaneRegionScale = 1.25;

bool refine_marker_with_depth(MarkerDetection& det, const DepthImage& depth, const Intrinsics& K, const MarkerSpec& spec) {
  // Depth points inside the shrunk marker quad.
  std::vector<cv::Point2f> quad;
  Eigen::Vector2d c0 = Eigen::Vector2d::Zero();
  for (const auto& c : det.corners_px) c0 += 0.25 * c;
  for (const auto& c : det.corners_px) {
    const Eigen::Vector2d q = c0 + kPlaneRegionScale * (c - c0);
    quad.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
  }
  const cv::Rect box = cv::boundingRect(quad) & cv::Rect(0, 0, depth.width, depth.height);
  std::vector<Eigen::Vector3d> pts;
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (cv::pointPolygonTest(quad, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), false) <= 0) continue;
      const float z = depth.at(u, v);
      if (!(std::isfinite(z) && z > 0)) continue;
      pts.emplace_back((u - K.cx_px) / K.fx_px * z, (v - K.cy_px) / K.fy_px * z, z);
    }
  if (pts.size() < 50) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d n = es.eigenvectors().col(0);     // plane normal, camera frame
  if (n.dot(mean) > 0) n = -n;                      // facing the camera, like the marker's z
  // The marker face lies on the plane; corners' rays meet it at the corners' 3-D positions.
  std::array<Eigen::Vector3d, 4> P;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d ray((det.corners_px[k].x() - K.cx_px) / K.fx_px, (det.corners_px[k].y() - K.cy_px) / K.fy_px, 1.0);
    const double s = n.dot(mean) / n.dot(ray);
    if (!(s > 0)) return false;
    P[k] = s * ray;
  }
  // Orthonormal basis of the plane with the detected x axis projected onto it.
  const Eigen::Matrix3d R0 = det.T_cam_marker.linear();
  Eigen::Vector3d ex = R0.col(0) - R0.col(0).dot(n) * n;
  ex.normalize();
  const Eigen::Vector3d ey = n.cross(ex);
  // 2-D Procrustes: model corners (marker frame x, y) onto the plane points.
  const double h = 0.5 * spec.side_m;
  const Eigen::Vector2d model[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : P) centre += 0.25 * p;
  Eigen::Vector2d obs[4];
  double sxx = 0, sxy = 0;
  for (int k = 0; k < 4; ++k) {
    obs[k] = Eigen::Vector2d((P[k] - centre).dot(ex), (P[k] - centre).dot(ey));
    sxx += model[k].dot(obs[k]);
    sxy += model[k].x() * obs[k].y() - model[k].y() * obs[k].x();
  }
  const double yaw = std::atan2(sxy, sxx);
  const Eigen::Vector3d x_axis = std::cos(yaw) * ex + std::sin(yaw) * ey;
  Eigen::Matrix3d R;
  R.col(0) = x_axis;
  R.col(2) = n;
  R.col(1) = n.cross(x_axis);
  det.T_cam_marker.linear() = R;
  det.T_cam_marker.translation() = centre;
  return true;
}

Eigen::Isometry3d register_camera(const Eigen::Isometry3d& T_cam_marker, const Eigen::Isometry3d& T_base_marker) {
  // paper 000 eq. (1): (R2, T2) camera -> marker, (R1, T1) marker -> base.
  const Eigen::Isometry3d T_marker_cam = T_cam_marker.inverse();
  return T_base_marker * T_marker_cam;
}

PoseError pose_error(const Eigen::Isometry3d& T_est, const Eigen::Isometry3d& T_true) {
  PoseError e;
  e.translation_mm = 1e3 * (T_est.translation() - T_true.translation()).norm();
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(T_true.linear().transpose() * T_est.linear()));
  e.rotation_deg = std::abs(aa.angle()) * 180.0 / M_PI;
  return e;
}

}  // namespace pcavr::cloud
