#include "cloud/hole_fill.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "core/error.hpp"

namespace pcavr::cloud {
namespace {

// The slope of a hole's side is taken over up to this many readings beyond the side: one pixel
// is too noisy (sigma_z ~ 3.5 mm at 1.5 m), many reach past the next edge.
constexpr int kSlopePx = 3;

bool has_reading(float z) { return std::isfinite(z) && z > 0; }

// What the rows and columns through each pixel propose for it (indexed like the image).
struct Candidates {
  std::vector<float> weight;      // sum of the interpolations' weights (1 / span)
  std::vector<float> weighted_z;  // sum of weight * interpolated depth
  std::vector<float> far_z;       // the farthest depth any line proposed (0: none)
  std::vector<float> near_z;      // the nearest side of any depth edge a line crosses here (0: none)
  std::vector<std::uint8_t> edge;  // 1: some line through the pixel crosses a depth edge
  // All "none" for n pixels. Only hole pixels are ever proposed for, and the fill visits every
  // hole pixel once, so it puts each back to "none" there: a thread's next image of the same
  // size starts clean without filling its 5 MB again.
  void reset(std::size_t n) {
    if (weight.size() == n) return;
    weight.assign(n, 0.0f);
    weighted_z.assign(n, 0.0f);
    far_z.assign(n, 0.0f);
    near_z.assign(n, 0.0f);
    edge.assign(n, 0);
  }
  void clear(std::size_t p) {
    weight[p] = weighted_z[p] = far_z[p] = near_z[p] = 0.0f;
    edge[p] = 0;
  }
  bool any(std::size_t p) const { return edge[p] || weight[p] > 0; }
};

// One row or column of the image: pixel i is z[first + i * stride].
struct Line {
  const float* z;
  std::size_t first;
  std::ptrdiff_t stride;
  int n;
  std::size_t index(int i) const { return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(first) + i * stride); }
  float at(int i) const { return z[index(i)]; }
};

// d(1/z)/di (1/(m px)) of the surface continuing outward from side pixel `side` (step -1 or +1
// away from the hole), from the farthest reading within kSlopePx; 0 when there is none. Inverse
// depth, because on a plane it is affine in the pixel coordinates: continuing it has no
// curvature error, however slanted the plane.
float side_slope(const Line& line, int side, int step) {
  for (int j = kSlopePx; j >= 1; --j) {
    const int i = side + step * j;
    if (i < 0 || i >= line.n || !has_reading(line.at(i))) continue;
    return (1.0f / line.at(side) - 1.0f / line.at(i)) / static_cast<float>(-step * j);
  }
  return 0.0f;
}

// The depth reached by continuing inverse depth w0 with slope dw over `span` pixels (0 when the
// continuation passes beyond infinity: no surface there).
float continued_depth(float w0, float dw, float span) {
  const float w = w0 + dw * span;
  return w > 0 ? 1.0f / w : 0.0f;
}

// Whether readings a < b on both sides of a hole lie on one surface: each side's slope,
// continued across the hole, must arrive within edge_jump_m of the other side. Both must agree,
// so one side's slope spoilt by a mixed pixel at the edge cannot make an edge look continuous.
bool is_depth_edge(const Line& line, int a, int b, float edge_jump_m) {
  const float za = line.at(a), zb = line.at(b), span = static_cast<float>(b - a);
  const float from_a = continued_depth(1.0f / za, side_slope(line, a, -1), span);
  const float from_b = continued_depth(1.0f / zb, side_slope(line, b, +1), -span);
  return !(std::abs(zb - from_a) <= edge_jump_m && std::abs(za - from_b) <= edge_jump_m);
}

// The hole pixels strictly between readings a and b: across a depth edge, the farther side's
// depth; on one surface, the inverse-depth interpolation (exact on a plane: 1/z is affine in
// the pixel coordinates), weighted by 1 / span so the shorter line counts more.
void add_run(const Line& line, int a, int b, float edge_jump_m, Candidates& c) {
  const float za = line.at(a), zb = line.at(b), span = static_cast<float>(b - a);
  const bool edge = is_depth_edge(line, a, b, edge_jump_m);
  for (int i = a + 1; i < b; ++i) {
    const std::size_t p = line.index(i);
    if (edge) {
      c.edge[p] = 1;
      c.far_z[p] = std::max(c.far_z[p], std::max(za, zb));
      const float near = std::min(za, zb);
      c.near_z[p] = c.near_z[p] > 0 ? std::min(c.near_z[p], near) : near;
      continue;
    }
    const float t = static_cast<float>(i - a) / span;
    const float z = 1.0f / ((1.0f - t) / za + t / zb);
    c.weight[p] += 1.0f / span;
    c.weighted_z[p] += z / span;
    c.far_z[p] = std::max(c.far_z[p], z);
  }
}

// Every hole on the line with a reading on both sides and at most max_hole_px pixels.
void scan_line(const Line& line, int max_hole_px, float edge_jump_m, Candidates& c) {
  int last = -1;  // the last pixel with a reading
  for (int i = 0; i < line.n; ++i) {
    if (!has_reading(line.at(i))) continue;
    const int hole_px = i - last - 1;
    if (last >= 0 && hole_px > 0 && hole_px <= max_hole_px) add_run(line, last, i, edge_jump_m, c);
    last = i;
  }
}

// scan_line of every column, walked row by row (the image's order: a column read down its
// pixels missed the cache at every one), each column's last reading carried from row to row.
// The same runs: a pixel gets its column's proposal after its row's, as before, so the same sums.
void scan_columns(const DepthImage& d, int max_hole_px, float edge_jump_m, Candidates& c) {
  const int W = d.width;
  std::vector<int> last(static_cast<std::size_t>(W), -1);  // per column, the last row with a reading
  for (int v = 0; v < d.height; ++v) {
    const float* row = d.z_m.data() + static_cast<std::size_t>(v) * W;
    for (int u = 0; u < W; ++u) {
      if (!has_reading(row[u])) continue;
      const int hole_px = v - last[u] - 1;
      if (last[u] >= 0 && hole_px > 0 && hole_px <= max_hole_px)
        add_run({d.z_m.data(), static_cast<std::size_t>(u), W, d.height}, last[u], v, edge_jump_m, c);
      last[u] = v;
    }
  }
}

void collect_candidates(const DepthImage& d, const HoleFillSettings& s, Candidates& c) {
  c.reset(d.z_m.size());
  const float jump = static_cast<float>(s.edge_jump_m);
  for (int v = 0; v < d.height; ++v)
    scan_line({d.z_m.data(), static_cast<std::size_t>(v) * d.width, 1, d.width}, s.max_hole_px, jump, c);
  scan_columns(d, s.max_hole_px, jump, c);
}

// The far-side fill of hole pixel p: the farthest proposal if any line through it crosses an
// edge (never the near side, never a bridge), else the weighted interpolation; 0 when no line
// proposed anything.
float far_side_depth(const Candidates& c, std::size_t p) {
  if (c.edge[p]) return c.far_z[p];
  return c.weight[p] > 0 ? c.weighted_z[p] / c.weight[p] : 0.0f;
}

// cv::inpaint over every hole (a hole left out of the mask would be read as depth 0).
std::vector<float> inpainted(const DepthImage& d, const cv::Mat& hole_mask, const HoleFillSettings& s) {
  cv::Mat src(d.height, d.width, CV_32F);
  for (std::size_t p = 0; p < d.z_m.size(); ++p) src.ptr<float>()[p] = has_reading(d.z_m[p]) ? d.z_m[p] : 0.0f;
  cv::Mat dst;
  const int flag = s.inpaint_algorithm == InpaintAlgorithm::kNs ? cv::INPAINT_NS : cv::INPAINT_TELEA;
  cv::inpaint(src, hole_mask, dst, s.inpaint_radius_px, flag);
  return std::vector<float>(dst.ptr<float>(), dst.ptr<float>() + d.z_m.size());
}

}  // namespace

HoleFillCounts fill_holes(DepthImage& depth, const HoleFillSettings& s, std::vector<std::uint8_t>* filled,
                          std::vector<float>* seen_z, bool count_regions) {
  const std::size_t n = static_cast<std::size_t>(std::max(depth.width, 0)) * static_cast<std::size_t>(std::max(depth.height, 0));
  if (depth.width <= 0 || depth.height <= 0 || depth.z_m.size() != n)
    throw InputError("fill_holes: depth image of " + std::to_string(depth.z_m.size()) + " values for " +
                     std::to_string(depth.width) + " x " + std::to_string(depth.height) + " pixels");
  if (filled) filled->assign(n, 0);
  if (seen_z) {
    seen_z->resize(n);
    for (std::size_t p = 0; p < n; ++p) (*seen_z)[p] = has_reading(depth.z_m[p]) ? depth.z_m[p] : 0.0f;
  }
  HoleFillCounts counts;
  cv::Mat hole_mask(depth.height, depth.width, CV_8U);
  for (std::size_t p = 0; p < n; ++p) {
    const bool hole = !has_reading(depth.z_m[p]);
    hole_mask.ptr<std::uint8_t>()[p] = hole ? 255 : 0;
    counts.hole_px += hole;
  }
  cv::Mat labels;
  if (count_regions)
    counts.holes = counts.hole_px ? static_cast<std::size_t>(cv::connectedComponents(hole_mask, labels, 4, CV_32S) - 1) : 0;
  if (s.method == HoleFillMethod::kOff || counts.hole_px == 0) {
    counts.unfilled_px = counts.hole_px;
    return counts;
  }
  // Both methods fill the same pixels (those with a small enough hole on a row or column), so
  // their errors compare like for like.
  const std::vector<float> painted =
      s.method == HoleFillMethod::kInpaint ? inpainted(depth, hole_mask, s) : std::vector<float>{};
  thread_local Candidates c;  // all "none" between calls (see Candidates::reset); nothing below throws
  collect_candidates(depth, s, c);
  for (std::size_t p = 0; p < n; ++p) {
    if (!hole_mask.ptr<std::uint8_t>()[p]) continue;
    float z = 0;
    if (c.any(p)) z = s.method == HoleFillMethod::kInpaint ? painted[p] : far_side_depth(c, p);
    if (!has_reading(z)) z = 0;
    depth.z_m[p] = z;
    const bool done = z > 0;
    counts.filled_px += done;
    if (filled && done) (*filled)[p] = 1;
    // What the camera proved along this ray: the fill where it continues one surface; across a
    // depth edge only up to the nearer side (the true surface may lie anywhere from the near
    // side to the far one: a grazing face, a side the dropout hides).
    if (seen_z) (*seen_z)[p] = !done ? 0.0f : c.edge[p] ? std::min(z, c.near_z[p]) : z;
    c.clear(p);
  }
  counts.unfilled_px = counts.hole_px - counts.filled_px;
  return counts;
}

}  // namespace pcavr::cloud
