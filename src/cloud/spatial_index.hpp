#pragma once
// Radius queries over one frame's cloud, rebuilt for every new cloud (30 Hz), queried many times
// per 1 ms haptic tick. Three back-ends behind one interface so they can be compared on identical
// work: our own voxel hash grid ("pcavr"), PCL's KdTreeFLANN ("pcl_kdtree") and PCL's
// OctreePointCloudSearch ("pcl_octree"). PCL headers stay in spatial_index_pcl.cpp.
//
// A query reports its neighbours to a sink in blocks; every point of a block carries the same
// slot (a small integer the caller assigns per point at build time, e.g. an obstacle cluster), so
// the sink can accumulate per-slot sums in tight loops. A point is a neighbour of q for radius r
// exactly when within_radius() says so (float arithmetic, one formula for every back-end and for
// the brute-force oracle), so all back-ends report the same set.
//
// Thread-safety: build() must not run concurrently with queries. Queries on the pcavr back-end
// are const and reentrant; the PCL back-ends use internal scratch and allow one query at a time.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cloud/point_cloud.hpp"

namespace pcavr::cloud {

// Slots are 0..kMaxSlots-1; points with any other slot (kNoSlot) are not indexed.
inline constexpr std::uint8_t kNoSlot = 255;
inline constexpr int kMaxSlots = 32;

// The neighbour predicate every back-end and every oracle uses (squared distance in float).
inline bool within_radius(float px, float py, float pz, const Eigen::Vector3f& q, float r2) {
  const float dx = px - q.x(), dy = py - q.y(), dz = pz - q.z();
  return dx * dx + dy * dy + dz * dz <= r2;
}

// Receives neighbours. Blocks are SoA spans of points that share `slot`; `index` holds each
// point's position in the cloud given to build(). Points of a block are already filtered by
// within_radius().
class NeighbourSink {
 public:
  virtual ~NeighbourSink() = default;
  virtual void block(std::uint8_t slot, const float* x_m, const float* y_m, const float* z_m,
                     const std::uint32_t* index, std::size_t n) = 0;
  // A run of candidates sharing `slot`, some of which may lie beyond the query radius (squared
  // r2_m2 about q_m). The default hands those within_radius() accepts on to block() in contiguous
  // chunks; a sink that can apply the same test branch-free while it accumulates overrides this
  // (it must use exactly the set within_radius() accepts).
  virtual void candidates(std::uint8_t slot, const float* x_m, const float* y_m, const float* z_m,
                          const std::uint32_t* index, std::size_t n, const Eigen::Vector3f& q_m, float r2_m2);
};

enum class IndexBackend { kPcavr, kPclKdtree, kPclOctree };

// "pcavr", "pcl_kdtree", "pcl_octree"; parse throws InputError naming `what` for other names.
std::string backend_name(IndexBackend b);
IndexBackend parse_backend(const std::string& name, const std::string& what);

struct IndexBuildStats {
  std::size_t points = 0;       // points indexed (finite, slot != kNoSlot)
  std::size_t dropped = 0;      // non-finite points skipped
  std::size_t cells = 0;        // occupied cells (pcavr back-end)
};

class SpatialIndex {
 public:
  virtual ~SpatialIndex() = default;
  // Indexes `p_m` with one slot per point (`slot` empty: every point gets slot 0). Non-finite
  // points and points with slot >= kMaxSlots are skipped. Reuses its buffers: rebuilding for a cloud
  // of similar size does not allocate.
  virtual IndexBuildStats build(const std::vector<Eigen::Vector3f>& p_m, const std::vector<std::uint8_t>& slot) = 0;
  // Reports every indexed point with within_radius(p, q, r*r) whose slot bit is set in
  // `slot_mask` (bit s = slot s) to `sink`. Runs of masked-out slots are skipped unvisited.
  virtual void radius_query(const Eigen::Vector3f& q_m, float r_m, std::uint32_t slot_mask, NeighbourSink& sink) const = 0;
  void radius_query(const Eigen::Vector3f& q_m, float r_m, NeighbourSink& sink) const { radius_query(q_m, r_m, ~0u, sink); }
  virtual IndexBackend backend() const = 0;
  virtual std::size_t size() const = 0;
};

std::unique_ptr<SpatialIndex> make_spatial_index(IndexBackend backend, double cell_size_m = 0.05,
                                                 double octree_resolution_m = 0.02);

// Convenience for tests and oracles: original indices of the neighbours, sorted ascending.
std::vector<std::uint32_t> radius_indices(const SpatialIndex& index, const Eigen::Vector3f& q_m, float r_m);

}  // namespace pcavr::cloud
