#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <random>

#include "cloud/spatial_index.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::cloud {
namespace {

const IndexBackend kAll[] = {IndexBackend::kPcavr, IndexBackend::kPclKdtree, IndexBackend::kPclOctree};

std::vector<std::uint32_t> brute_force(const std::vector<Eigen::Vector3f>& p, const std::vector<std::uint8_t>& slot,
                                       const Eigen::Vector3f& q, float r, std::uint32_t mask = ~0u) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p[i].allFinite()) continue;
    const std::uint8_t s = slot.empty() ? 0 : slot[i];
    if (s >= kMaxSlots || !(mask >> s & 1u)) continue;
    if (within_radius(p[i].x(), p[i].y(), p[i].z(), q, r * r)) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

class Collect : public NeighbourSink {
 public:
  std::vector<std::uint32_t> idx;
  bool slots_consistent = true;
  std::vector<std::uint8_t> expected_slot;
  void block(std::uint8_t slot, const float* x, const float*, const float*, const std::uint32_t* index, std::size_t n) override {
    for (std::size_t i = 0; i < n; ++i) {
      idx.push_back(index[i]);
      if (!expected_slot.empty() && expected_slot[index[i]] != slot) slots_consistent = false;
      (void)x;
    }
  }
};

TEST(SpatialIndex, RadiusQueriesMatchBruteForceExactlyOnEveryBackend) {
  auto c = testing::kinect_table_cloud(160, 120, true, 3);
  std::vector<std::uint8_t> slot(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) slot[i] = static_cast<std::uint8_t>(c.label[i]);
  Rng rng = make_rng(5);
  std::uniform_real_distribution<float> ux(-0.35f, 0.35f), uy(-0.25f, 0.35f), uz(-0.02f, 0.25f), ur(0.001f, 0.08f);
  std::vector<std::pair<Eigen::Vector3f, float>> queries;
  for (int k = 0; k < 300; ++k) queries.push_back({Eigen::Vector3f(ux(rng), uy(rng), uz(rng)), ur(rng)});
  // Queries centred exactly on points, too.
  for (int k = 0; k < 50; ++k) queries.push_back({c.p_m[static_cast<std::size_t>(k) * 97], 0.01f});
  for (const IndexBackend b : kAll) {
    auto index = make_spatial_index(b, 0.02, 0.02);
    const auto st = index->build(c.p_m, slot);
    EXPECT_EQ(st.points, c.size());
    std::size_t total = 0;
    for (const auto& [q, r] : queries) {
      const auto expect = brute_force(c.p_m, slot, q, r);
      ASSERT_EQ(radius_indices(*index, q, r), expect) << backend_name(b) << " q " << q.transpose() << " r " << r;
      total += expect.size();
    }
    EXPECT_GT(total, 2000u);   // the queries do find points
  }
}

TEST(SpatialIndex, BlocksCarryTheSlotOfTheirPointsAndMaskedSlotsAreSkipped) {
  auto c = testing::kinect_table_cloud(160, 120, false, 3);
  std::vector<std::uint8_t> slot(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) slot[i] = static_cast<std::uint8_t>(c.label[i]);
  const Eigen::Vector3f q(0.1f, -0.05f, 0.05f);
  const std::uint32_t mask = (1u << 2) | (1u << 0);
  for (const IndexBackend b : kAll) {
    auto index = make_spatial_index(b);
    index->build(c.p_m, slot);
    Collect sink;
    sink.expected_slot = slot;
    index->radius_query(q, 0.1f, mask, sink);
    std::sort(sink.idx.begin(), sink.idx.end());
    EXPECT_TRUE(sink.slots_consistent) << backend_name(b);
    EXPECT_EQ(sink.idx, brute_force(c.p_m, slot, q, 0.1f, mask)) << backend_name(b);
    EXPECT_FALSE(sink.idx.empty());
  }
}

TEST(SpatialIndex, NonFinitePointsAreSkippedAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<Eigen::Vector3f> p = {{0, 0, 0}, {nan, 0, 0}, {0.001f, 0, 0}, {0, inf, 0}, {0, 0, 0.002f}};
  for (const IndexBackend b : kAll) {
    auto index = make_spatial_index(b);
    const auto st = index->build(p, {});
    EXPECT_EQ(st.points, 3u) << backend_name(b);
    EXPECT_EQ(st.dropped, 2u) << backend_name(b);
    EXPECT_EQ(radius_indices(*index, Eigen::Vector3f(0, 0, 0), 0.01f), (std::vector<std::uint32_t>{0, 2, 4})) << backend_name(b);
    // A non-finite query finds nothing and does not crash.
    EXPECT_TRUE(radius_indices(*index, Eigen::Vector3f(nan, 0, 0), 0.01f).empty());
  }
}

TEST(SpatialIndex, EmptySingleAndCoincidentClouds) {
  for (const IndexBackend b : kAll) {
    auto index = make_spatial_index(b);
    index->build({}, {});
    EXPECT_TRUE(radius_indices(*index, Eigen::Vector3f(0, 0, 0), 1.0f).empty());
    index->build({{1, 2, 3}}, {});
    EXPECT_EQ(radius_indices(*index, Eigen::Vector3f(1, 2, 3), 0.0f).size(), 1u) << backend_name(b);
    std::vector<Eigen::Vector3f> same(50, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
    index->build(same, {});
    EXPECT_EQ(radius_indices(*index, Eigen::Vector3f(0.5f, 0.5f, 0.5f), 0.001f).size(), 50u) << backend_name(b);
  }
}

TEST(SpatialIndex, RebuildReplacesThePreviousCloud) {
  for (const IndexBackend b : kAll) {
    auto index = make_spatial_index(b);
    index->build({{0, 0, 0}, {0.01f, 0, 0}}, {});
    index->build({{5, 5, 5}}, {});
    EXPECT_TRUE(radius_indices(*index, Eigen::Vector3f(0, 0, 0), 0.1f).empty()) << backend_name(b);
    EXPECT_EQ(radius_indices(*index, Eigen::Vector3f(5, 5, 5), 0.1f).size(), 1u) << backend_name(b);
  }
}

TEST(SpatialIndex, HugeRadiusFindsEverything) {
  auto c = testing::plane_cloud(0.01, 0.5);
  auto index = make_spatial_index(IndexBackend::kPcavr, 0.005);
  index->build(c.p_m, {});
  EXPECT_EQ(radius_indices(*index, Eigen::Vector3f(0, 0, 0), 100.0f).size(), c.size());
}

// What keeps every implicit-surface sum bit-identical while a query skips the groups of a run its
// sphere misses: each span handed to the sink starts at a multiple of 16 points into its run (the
// kernel's lane of a point is its position modulo 16 in what it is given) and is consecutive in
// the run. The run layout is rebuilt here from its definition: cells of the grid from the finite
// points' minimum, points of one (cell, slot) in cloud order.
TEST(SpatialIndex, EverySpanStartsAtAMultipleOf16PointsIntoItsRun) {
  auto c = testing::kinect_table_cloud(320, 240, true, 7);
  std::vector<std::uint8_t> slot(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) slot[i] = static_cast<std::uint8_t>(c.label[i]);
  const float cell = 0.1f, inv = 1.0f / cell;  // cells of ~1,000 points: runs long enough to be cut
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (const auto& p : c.p_m)
    if (p.allFinite()) lo = lo.cwiseMin(p);
  std::map<std::tuple<long, long, long, int>, std::uint32_t> count;  // points of each run so far
  std::vector<std::pair<std::tuple<long, long, long, int>, std::uint32_t>> run_rank(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.p_m[i].allFinite()) continue;
    const Eigen::Vector3f g = (c.p_m[i] - lo) * inv;
    const auto key = std::make_tuple(static_cast<long>(g.x()), static_cast<long>(g.y()), static_cast<long>(g.z()), int{slot[i]});
    run_rank[i] = {key, count[key]++};
  }
  class Spans : public NeighbourSink {
   public:
    explicit Spans(const decltype(run_rank)& rr) : rr_(rr) {}
    void block(std::uint8_t, const float*, const float*, const float*, const std::uint32_t* index, std::size_t n) override {
      check(index, n);
      found.insert(found.end(), index, index + n);
    }
    void candidates(std::uint8_t, const float* x, const float* y, const float* z, const std::uint32_t* index, std::size_t n,
                    const Eigen::Vector3f& q, float r2) override {
      check(index, n);
      for (std::size_t i = 0; i < n; ++i)
        if (within_radius(x[i], y[i], z[i], q, r2)) found.push_back(index[i]);
    }
    void check(const std::uint32_t* index, std::size_t n) {
      mid_run += rr_[index[0]].second > 0;
      misaligned += rr_[index[0]].second % 16 != 0;
      for (std::size_t i = 1; i < n; ++i)
        broken += rr_[index[i]].first != rr_[index[0]].first || rr_[index[i]].second != rr_[index[0]].second + i;
    }
    std::vector<std::uint32_t> found;
    int mid_run = 0, misaligned = 0, broken = 0;

   private:
    const decltype(run_rank)& rr_;
  };
  auto index = make_spatial_index(IndexBackend::kPcavr, cell);
  index->build(c.p_m, slot);
  Rng rng = make_rng(11);
  std::uniform_real_distribution<float> ux(-0.35f, 0.35f), uy(-0.25f, 0.35f), uz(-0.02f, 0.15f), ur(0.005f, 0.06f);
  int mid_run = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3f q(ux(rng), uy(rng), uz(rng));
    const float r = ur(rng);
    Spans sink(run_rank);
    index->radius_query(q, r, sink);
    std::sort(sink.found.begin(), sink.found.end());
    ASSERT_EQ(sink.found, brute_force(c.p_m, slot, q, r)) << "q " << q.transpose() << " r " << r;
    EXPECT_EQ(sink.misaligned, 0) << "q " << q.transpose() << " r " << r;
    EXPECT_EQ(sink.broken, 0) << "q " << q.transpose() << " r " << r;
    mid_run += sink.mid_run;
  }
  EXPECT_GT(mid_run, 100) << mid_run;  // the queries do skip groups: spans begin inside runs
}

TEST(SpatialIndex, UnknownBackendNameIsAnInputError) {
  EXPECT_THROW(parse_backend("flann", "index.backend"), InputError);
  EXPECT_EQ(parse_backend("pcl_octree", "x"), IndexBackend::kPclOctree);
  EXPECT_THROW(make_spatial_index(IndexBackend::kPcavr, 0.0), InputError);
}

}  // namespace
}  // namespace pcavr::cloud
