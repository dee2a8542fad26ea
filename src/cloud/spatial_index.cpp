// The pcavr back-end: a uniform voxel hash grid (cell list). Points are counting-sorted by
// (cell, slot) into SoA arrays, so a query visits the cells overlapping its sphere and hands each
// cell's per-slot run to the sink after an exact distance filter. Build is O(n) with a small
// open-addressing table of occupied cells; no per-cell heap objects.
#include "cloud/spatial_index.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/index_pass.hpp"
#include "core/error.hpp"
#include "core/simd.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcavr::cloud {

std::string backend_name(IndexBackend b) {
  switch (b) {
    case IndexBackend::kPcavr: return "pcavr";
    case IndexBackend::kPclKdtree: return "pcl_kdtree";
    case IndexBackend::kPclOctree: return "pcl_octree";
  }
  return "?";
}

IndexBackend parse_backend(const std::string& name, const std::string& what) {
  if (name == "pcavr") return IndexBackend::kPcavr;
  if (name == "pcl_kdtree") return IndexBackend::kPclKdtree;
  if (name == "pcl_octree") return IndexBackend::kPclOctree;
  throw InputError(what + ": unknown index back-end '" + name + "' (expected pcavr, pcl_kdtree or pcl_octree)");
}

// Defined in spatial_index_pcl.cpp (keeps PCL headers out of here).
std::unique_ptr<SpatialIndex> make_pcl_kdtree_index();
std::unique_ptr<SpatialIndex> make_pcl_octree_index(double resolution_m);

void NeighbourSink::candidates(std::uint8_t slot, const float* x, const float* y, const float* z, const std::uint32_t* index,
                               std::size_t n, const Eigen::Vector3f& q, float r2) {
  // The accepted points are gathered (branch-free) into batches handed on as blocks.
  constexpr std::size_t kBatch = 128;
  float bx[kBatch], by[kBatch], bz[kBatch];
  std::uint32_t bi[kBatch];
  for (std::size_t i0 = 0; i0 < n; i0 += kBatch) {
    const std::size_t m = std::min(kBatch, n - i0);
    std::size_t k = 0;
    for (std::size_t i = i0; i < i0 + m; ++i) {
      bx[k] = x[i], by[k] = y[i], bz[k] = z[i], bi[k] = index[i];
      k += within_radius(x[i], y[i], z[i], q, r2);
    }
    if (k) block(slot, bx, by, bz, bi, k);
  }
}

namespace {

inline std::uint64_t hash_key(std::uint64_t k) { return k * 0x9E3779B97F4A7C15ull; }

// The per-point passes of the fastest build this CPU runs.
const detail::IndexPassFns& index_pass() {
  static const detail::IndexPassFns f =
      pick_kernel(detail::index_pass_baseline(), detail::index_pass_avx2(), detail::index_pass_avx512());
  return f;
}
static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are handed to the passes as packed floats");

class VoxelHashIndex final : public SpatialIndex {
 public:
  explicit VoxelHashIndex(double cell_m)
      : cell_m_(static_cast<float>(cell_m)),
        inv_cell_(1.0f / static_cast<float>(cell_m)),
        group_r2_max_(static_cast<float>((0.75 * cell_m) * (0.75 * cell_m))) {}

  IndexBuildStats build(const std::vector<Eigen::Vector3f>& p_m, const std::vector<std::uint8_t>& slot) override {
    IndexBuildStats st;
    const std::size_t n_in = p_m.size();
    const float* P = n_in ? p_m.data()->data() : nullptr;
    const std::uint8_t* S = slot.empty() ? nullptr : slot.data();
    // Pass 1: bounds of the finite points (the grid origin) and the slots in use, which fix the
    // per-cell run layout (cell-major, slot-minor).
    detail::CloudBounds bounds;
    index_pass().bounds(P, S, kMaxSlots, n_in, bounds);
    const std::size_t finite = bounds.finite;
    const Eigen::Vector3f lo(bounds.lo[0], bounds.lo[1], bounds.lo[2]), hi(bounds.hi[0], bounds.hi[1], bounds.hi[2]);
    st.dropped = n_in - finite;
    origin_ = finite ? lo : Eigen::Vector3f::Zero();
    n_slots_ = bounds.max_slot + 1;

    // Pass 2: the cell of every segment (consecutive points of one (cell, slot) run: on an
    // organised cloud, a piece of a pixel row) through an open-addressing table of occupied cells
    // (sized from the point count, grown if crowded), counting points per run.
    // A cloud of bounded extent (a work cell: about 100k cells of 2 cm) gets a dense cell table,
    // one load per lookup; a sprawling one (a raw far-range capture) the hash table. The dense
    // table is taken only while it has at most 4 cells per point (and 2^21 in all), so clearing
    // it never costs more than the points do: no part of the build grows with the bounding box.
    dense_ = false;
    if (finite) {
      std::uint64_t k, start, cont;
      index_pass().keys(hi.data(), nullptr, kMaxSlots, 1, origin_.data(), inv_cell_, &k, &start, &cont);
      nx_ = static_cast<long>(k >> 2 * detail::kKeyBits) + 1, ny_ = static_cast<long>(k >> detail::kKeyBits & kMaxCoord) + 1;
      nz_ = static_cast<long>(k & kMaxCoord) + 1;
      const double cells = static_cast<double>(nx_) * ny_ * nz_;
      dense_ = cells <= kDenseMaxCells && cells <= 4.0 * static_cast<double>(finite) + 4096.0;
    }
    if (dense_) {
      dense_cell_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_), kNone);
    } else {
      std::size_t cap = 1024;
      while (cap < finite / 8) cap <<= 1;
      reset_table(cap);
    }
    n_cells_ = 0;
    cell_key_.clear();
    run_begin_.clear();
    run_begin_.push_back(0);
    segments_.clear();
    // Besides the last cell, a small direct-mapped table of recently seen cells (it stays in L1):
    // an organised cloud's next row comes back to the cells of the row before. Cells get their
    // ids in the order they are first seen either way.
    std::uint64_t recent_key[kRecent];
    std::uint32_t recent_cell[kRecent];
    std::fill(recent_key, recent_key + kRecent, kEmptyKey);
    std::uint64_t last_key = kEmptyKey;
    std::uint32_t last_cell = kNone;
    const std::uint32_t slots_per_cell = static_cast<std::uint32_t>(n_slots_);
    // The keys come a block at a time from the vector pass (the block stays in L1), with the
    // points that start a segment (consecutive points of one run) and those that continue one:
    // a cell is looked up once per segment, not per point.
    constexpr std::size_t kBlock = 512;
    std::uint64_t keys[kBlock], starts[kBlock / 64], cont[kBlock / 64];
    for (std::size_t i0 = 0; i0 < n_in; i0 += kBlock) {
      const std::size_t nb = std::min(kBlock, n_in - i0);
      index_pass().keys(P + 3 * i0, S ? S + i0 : nullptr, kMaxSlots, nb, origin_.data(), inv_cell_, keys, starts, cont);
      for (std::size_t w = 0; w < (nb + 63) / 64; ++w) {
        for (std::uint64_t m = starts[w]; m; m &= m - 1) {
          const std::size_t a = 64 * w + static_cast<std::size_t>(__builtin_ctzll(m));
          const std::size_t b = segment_end(cont, a, nb);
          const std::uint64_t key = keys[a];
          if (key != last_key) {
            last_key = key;
            const std::size_t r = static_cast<std::size_t>(hash_key(key) >> (64 - kRecentBits));
            if (recent_key[r] == key) {
              last_cell = recent_cell[r];
            } else {
              last_cell = find_or_insert(key);
              recent_key[r] = key, recent_cell[r] = last_cell;
              if (run_begin_.size() < n_cells_ * n_slots_ + 1) run_begin_.resize(n_cells_ * n_slots_ + 1, 0);
            }
          }
          const std::uint32_t run = last_cell * slots_per_cell + (S ? S[i0 + a] : 0u);
          run_begin_[run + 1] += static_cast<std::uint32_t>(b - a);
          segments_.push_back({static_cast<std::uint32_t>(i0 + a), static_cast<std::uint32_t>(b - a), run});
        }
      }
    }
    // Pass 3: prefix sums (and each run's first group, for pass 4) and the scatter into
    // cell-sorted SoA arrays.
    const std::size_t runs = n_cells_ * static_cast<std::size_t>(n_slots_);
    run_begin_.resize(runs + 1, 0);
    group_begin_.resize(runs + 1);
    std::uint32_t groups = 0;
    for (std::size_t r = 0; r < runs; ++r) {
      group_begin_[r] = groups;
      groups += (run_begin_[r + 1] + kGroup - 1) / kGroup;
      run_begin_[r + 1] += run_begin_[r];
    }
    group_begin_[runs] = groups;
    const std::size_t n = run_begin_[runs];
    x_.resize(n);
    y_.resize(n);
    z_.resize(n);
    idx_.resize(n);
    fill_.assign(run_begin_.begin(), run_begin_.end() - 1);
    {
      float* xyz[3] = {x_.data(), y_.data(), z_.data()};
      index_pass().scatter(P, n_in, segments_.data(), segments_.size(), fill_.data(), xyz, idx_.data());
    }
    // Pass 4: the tight box of every run and of every aligned group of kGroup points in it. On a
    // surface a run's box is much thinner than its cell, so a query skips, or takes whole without
    // the per-point test, far more runs than cell bounds allow; a run the sphere cuts is visited
    // group by group (an organised cloud's group is a piece of one pixel row), so the points
    // handed on as candidates are about those near the sphere, not the whole cell's.
    // Only the boxes of non-empty runs are written: a query never reads an empty run's box, and
    // on a sprawling cloud most (cell, slot) runs are empty (frame_far_10m: 25k of 188k).
    if (box_.size() < runs) box_.resize(runs);
    for (int k = 0; k < 3; ++k) glo_[k].resize(groups), ghi_[k].resize(groups);
    {
      const float* xyz[3] = {x_.data(), y_.data(), z_.data()};
      float* lo[3] = {glo_[0].data(), glo_[1].data(), glo_[2].data()};
      float* hi[3] = {ghi_[0].data(), ghi_[1].data(), ghi_[2].data()};
      index_pass().boxes(xyz, run_begin_.data(), group_begin_.data(), runs, lo, hi, reinterpret_cast<float*>(box_.data()));
    }
    st.points = n;
    st.cells = n_cells_;
    return st;
  }

  void radius_query(const Eigen::Vector3f& q, float r, std::uint32_t mask, NeighbourSink& sink) const override {
    if (n_cells_ == 0 || !(r >= 0) || !std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z())) return;
    const float r2 = r * r;
    const float rs = r * 1.0001f + 1e-6f;  // slack against rounding; the exact test is per point
    const Eigen::Vector3f a = (q - Eigen::Vector3f::Constant(rs) - origin_) * inv_cell_;
    const Eigen::Vector3f b = (q + Eigen::Vector3f::Constant(rs) - origin_) * inv_cell_;
    // Cells wholly below the origin hold no points; clamp there and bail out if the sphere
    // misses the grid entirely or is absurdly large relative to the cells.
    if (b.x() < 0 || b.y() < 0 || b.z() < 0) return;
    const long ix0 = std::max(0L, static_cast<long>(std::floor(a.x()))), ix1 = static_cast<long>(std::floor(b.x()));
    const long iy0 = std::max(0L, static_cast<long>(std::floor(a.y()))), iy1 = static_cast<long>(std::floor(b.y()));
    const long iz0 = std::max(0L, static_cast<long>(std::floor(a.z()))), iz1 = static_cast<long>(std::floor(b.z()));
    const double box_cells = double(ix1 - ix0 + 1) * double(iy1 - iy0 + 1) * double(iz1 - iz0 + 1);
    if (ix1 > kMaxCoord || iy1 > kMaxCoord || iz1 > kMaxCoord || box_cells > 4.0 * double(n_cells_) + 64.0) {
      // Huge sphere or outside the keyable range: scanning every occupied cell is cheaper (and exact).
      for (std::size_t c = 0; c < n_cells_; ++c) visit_cell(c, q, r2, mask, sink);
      return;
    }
    const Eigen::Vector3f qg = (q - origin_) * inv_cell_;  // query in cell units
    const float rc = r * inv_cell_;
    const float rc2 = rc * rc;
    for (long ix = ix0; ix <= ix1; ++ix) {
      const float ddx = axis_gap(qg.x(), ix);
      for (long iy = iy0; iy <= iy1; ++iy) {
        const float ddy = axis_gap(qg.y(), iy);
        if (ddx * ddx + ddy * ddy > rc2 * 1.0001f + 1e-6f) continue;
        for (long iz = iz0; iz <= iz1; ++iz) {
          const float ddz = axis_gap(qg.z(), iz);
          // Cull cells whose box lies outside the sphere (with slack: the exact test is per point).
          if (ddx * ddx + ddy * ddy + ddz * ddz > rc2 * 1.0001f + 1e-6f) continue;
          const std::uint32_t c = dense_ ? find_dense(ix, iy, iz) : find(pack(ix, iy, iz));
          if (c == kNone) continue;
          // A cell whose farthest corner is inside the sphere (with margin) needs no per-point test.
          const float fx = axis_far(qg.x(), ix), fy = axis_far(qg.y(), iy), fz = axis_far(qg.z(), iz);
          visit_cell(c, q, r2, mask, sink, fx * fx + fy * fy + fz * fz < rc2 * 0.9999f - 1e-6f);
        }
      }
    }
  }

  IndexBackend backend() const override { return IndexBackend::kPcavr; }
  std::size_t size() const override { return x_.size(); }

 private:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  static constexpr long kMaxCoord = detail::kMaxCellCoord;

  // The first point after a that does not continue a's segment (bit set in cont), or n.
  static std::size_t segment_end(const std::uint64_t* cont, std::size_t a, std::size_t n) {
    for (std::size_t b = a + 1; b < n; b = (b / 64 + 1) * 64) {
      if (const std::uint64_t stop = ~cont[b / 64] >> (b % 64)) return std::min(n, b + static_cast<std::size_t>(__builtin_ctzll(stop)));
    }
    return n;
  }
  static float axis_far(float qc, long i) {
    const float lo = static_cast<float>(i);
    return std::max(std::abs(qc - lo), std::abs(lo + 1.0f - qc));
  }
  static float axis_gap(float qc, long i) {
    const float lo = static_cast<float>(i), hi = lo + 1.0f;
    return qc < lo ? lo - qc : (qc > hi ? qc - hi : 0.0f);
  }
  static std::uint64_t pack(long ix, long iy, long iz) {
    return detail::pack_cell(static_cast<std::uint64_t>(ix), static_cast<std::uint64_t>(iy), static_cast<std::uint64_t>(iz));
  }

  void reset_table(std::size_t cap) {
    table_key_.assign(cap, kEmptyKey);
    table_cell_.assign(cap, kNone);
    mask_ = cap - 1;
    shift_ = 64 - static_cast<int>(std::log2(static_cast<double>(cap)) + 0.5);
  }
  std::uint32_t find_dense(long ix, long iy, long iz) const {
    if (ix >= nx_ || iy >= ny_ || iz >= nz_) return kNone;
    return dense_cell_[static_cast<std::size_t>((ix * ny_ + iy) * nz_ + iz)];
  }
  std::uint32_t find(std::uint64_t key) const {
    std::size_t h = static_cast<std::size_t>(hash_key(key) >> shift_);
    while (true) {
      const std::uint64_t k = table_key_[h];
      if (k == key) return table_cell_[h];
      if (k == kEmptyKey) return kNone;
      h = (h + 1) & mask_;
    }
  }
  std::uint32_t find_or_insert(std::uint64_t key) {
    if (dense_) {
      std::uint32_t& c = dense_cell_[static_cast<std::size_t>(((static_cast<long>(key >> 2 * detail::kKeyBits) * ny_) + static_cast<long>(key >> detail::kKeyBits & kMaxCoord)) * nz_ +
                                                              static_cast<long>(key & kMaxCoord))];
      if (c == kNone) c = static_cast<std::uint32_t>(n_cells_++);
      return c;
    }
    std::size_t h = static_cast<std::size_t>(hash_key(key) >> shift_);
    while (true) {
      const std::uint64_t k = table_key_[h];
      if (k == key) return table_cell_[h];
      if (k == kEmptyKey) break;
      h = (h + 1) & mask_;
    }
    if (2 * (n_cells_ + 1) > table_key_.size()) {
      grow();
      return find_or_insert(key);
    }
    table_key_[h] = key;
    table_cell_[h] = static_cast<std::uint32_t>(n_cells_);
    cell_key_.push_back(key);
    return static_cast<std::uint32_t>(n_cells_++);
  }
  void grow() {
    reset_table(table_key_.size() * 2);
    for (std::size_t c = 0; c < n_cells_; ++c) {
      std::size_t h = static_cast<std::size_t>(hash_key(cell_key_[c]) >> shift_);
      while (table_key_[h] != kEmptyKey) h = (h + 1) & mask_;
      table_key_[h] = cell_key_[c];
      table_cell_[h] = static_cast<std::uint32_t>(c);
    }
  }

  void visit_cell(std::size_t c, const Eigen::Vector3f& q, float r2, std::uint32_t mask, NeighbourSink& sink,
                  bool inside = false) const {
    for (int s = 0; s < n_slots_; ++s) {
      if (!(mask >> s & 1u)) continue;
      visit_run(c * n_slots_ + s, static_cast<std::uint8_t>(s), q, r2, sink, inside);
    }
  }

  // Where a box lies against the sphere, with slack either way (the exact test stays per point).
  enum class Overlap { kMiss, kCut, kInside };
  struct Box;
  static Overlap overlap(const Box& bx, const Eigen::Vector3f& q, float r2) {
    float gap2 = 0, far2 = 0;
    for (int k = 0; k < 3; ++k) {
      const float lo = bx.lo[k] - q[k], hi = q[k] - bx.hi[k];
      const float g = std::max(0.0f, std::max(lo, hi));
      const float f = std::max(std::abs(lo), std::abs(hi));
      gap2 += g * g;
      far2 += f * f;
    }
    if (gap2 > r2 * 1.0001f + 1e-12f) return Overlap::kMiss;
    return far2 < r2 * 0.9999f - 1e-12f ? Overlap::kInside : Overlap::kCut;
  }

  void visit_run(std::size_t run, std::uint8_t s, const Eigen::Vector3f& q, float r2, NeighbourSink& sink, bool inside) const {
    const std::uint32_t b = run_begin_[run], e = run_begin_[run + 1];
    if (b == e) return;
    const Overlap o = inside ? Overlap::kInside : overlap(box_[run], q, r2);
    if (o == Overlap::kMiss) return;
    if (o == Overlap::kInside) {
      sink.block(s, &x_[b], &y_[b], &z_[b], &idx_[b], e - b);
      return;
    }
    // The sphere cuts the run: the spans of neighbouring groups it reaches are handed on as
    // candidates, the groups it misses skipped. Every span starts at a multiple of kGroup in the
    // run, so a point keeps its position modulo 16 within what the sink sees (the implicit-surface
    // kernel's lane: its sums are bit-identical to those of the whole run), and the points of
    // skipped groups are ones within_radius() rejects, which add nothing to any sink.
    const std::uint32_t g0 = group_begin_[run], g1 = group_begin_[run + 1];
    // A short run, or a sphere about the cell's size (a guidance query: most of a cut run's groups
    // are near it): the per-point test costs less than the groups'.
    if (g1 - g0 <= kWholeGroups || r2 > group_r2_max_) {
      sink.candidates(s, &x_[b], &y_[b], &z_[b], &idx_[b], e - b, q, r2);
      return;
    }
    // The groups' nearness first, a chunk at a time in one vectorised pass over their boxes
    // (SoA), then the spans of near groups. A gap of fewer than kMinGap far groups stays in its
    // span: handing on a span costs the sink more than testing a few more points.
    const float r2s = r2 * 1.0001f + 1e-12f;
    constexpr std::uint32_t kChunk = 64;
    std::uint8_t near[kChunk];
    bool has_span = false;
    std::uint32_t span_b = b, span_e = b;
    for (std::uint32_t c0 = g0; c0 < g1; c0 += kChunk) {
      const std::uint32_t m = std::min(kChunk, g1 - c0);
      const float* lx = &glo_[0][c0], *ly = &glo_[1][c0], *lz = &glo_[2][c0];
      const float* hx = &ghi_[0][c0], *hy = &ghi_[1][c0], *hz = &ghi_[2][c0];
      const float qx = q.x(), qy = q.y(), qz = q.z();
      std::uint32_t i = 0;
#if defined(__SSE2__)
      {  // four groups a step (GCC does not vectorise the scalar form: the max is a branch to it)
        const __m128 vqx = _mm_set1_ps(qx), vqy = _mm_set1_ps(qy), vqz = _mm_set1_ps(qz), vr2 = _mm_set1_ps(r2s);
        const __m128 zero = _mm_setzero_ps();
        for (; i + 4 <= m; i += 4) {
          const __m128 gx = _mm_max_ps(zero, _mm_max_ps(_mm_sub_ps(_mm_loadu_ps(lx + i), vqx), _mm_sub_ps(vqx, _mm_loadu_ps(hx + i))));
          const __m128 gy = _mm_max_ps(zero, _mm_max_ps(_mm_sub_ps(_mm_loadu_ps(ly + i), vqy), _mm_sub_ps(vqy, _mm_loadu_ps(hy + i))));
          const __m128 gz = _mm_max_ps(zero, _mm_max_ps(_mm_sub_ps(_mm_loadu_ps(lz + i), vqz), _mm_sub_ps(vqz, _mm_loadu_ps(hz + i))));
          const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy)), _mm_mul_ps(gz, gz));
          const int bits = _mm_movemask_ps(_mm_cmple_ps(d2, vr2));
          for (int k = 0; k < 4; ++k) near[i + k] = static_cast<std::uint8_t>(bits >> k & 1);
        }
      }
#endif
      for (; i < m; ++i) {
        const float gx = std::max(0.0f, std::max(lx[i] - qx, qx - hx[i]));
        const float gy = std::max(0.0f, std::max(ly[i] - qy, qy - hy[i]));
        const float gz = std::max(0.0f, std::max(lz[i] - qz, qz - hz[i]));
        near[i] = gx * gx + gy * gy + gz * gz <= r2s;
      }
      for (std::uint32_t i = 0; i < m; ++i) {
        if (!near[i]) continue;
        const std::uint32_t j = b + (c0 - g0 + i) * kGroup, je = std::min(e, j + kGroup);
        if (has_span && j - span_e < kMinGap * kGroup) {
          span_e = je;
          continue;
        }
        if (has_span) sink.candidates(s, &x_[span_b], &y_[span_b], &z_[span_b], &idx_[span_b], span_e - span_b, q, r2);
        has_span = true;
        span_b = j, span_e = je;
      }
    }
    if (has_span) sink.candidates(s, &x_[span_b], &y_[span_b], &z_[span_b], &idx_[span_b], span_e - span_b, q, r2);
  }

  // Axis-aligned bounds of one run's points, as the boxes pass writes them (lo xyz, hi xyz).
  struct Box {
    float lo[3], hi[3];
  };
  static_assert(sizeof(Box) == 6 * sizeof(float), "the boxes pass writes six floats a run");
  std::vector<Box> box_;  // at least one per run; those of empty runs are stale
  // Points per group: a multiple of the implicit-surface kernel's 16 lanes (see visit_run).
  static constexpr std::uint32_t kGroup = detail::kBoxGroup;
  // A cut run of at most this many groups is handed on whole.
  static constexpr std::uint32_t kWholeGroups = 8;
  // Fewer far groups than this between two near ones are handed on with them.
  static constexpr std::uint32_t kMinGap = 2;
  std::vector<float> glo_[3], ghi_[3];     // the box of every group, run by run (SoA)
  std::vector<std::uint32_t> group_begin_;  // first group of each run; runs + 1 entries

  static constexpr std::uint64_t kEmptyKey = ~0ull;
  static constexpr int kRecentBits = 10;
  static constexpr std::size_t kRecent = std::size_t{1} << kRecentBits;
  float cell_m_, inv_cell_;
  float group_r2_max_;  // squared radius beyond which a query takes cut runs whole: (0.75 cell)^2
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  int n_slots_ = 1;
  std::size_t n_cells_ = 0;
  std::size_t mask_ = 0;
  int shift_ = 54;
  std::vector<std::uint64_t> table_key_;
  std::vector<std::uint32_t> table_cell_;
  std::vector<std::uint64_t> cell_key_;
  static constexpr double kDenseMaxCells = 1 << 21;  // 8 MB of cell ids at most
  bool dense_ = false;
  long nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> dense_cell_;
  std::vector<detail::RunSegment> segments_;  // pass 2's segments, in point order
  std::vector<std::uint32_t> run_begin_, fill_;
  std::vector<float> x_, y_, z_;
  std::vector<std::uint32_t> idx_;
};

class CollectSink final : public NeighbourSink {
 public:
  std::vector<std::uint32_t> out;
  void block(std::uint8_t, const float*, const float*, const float*, const std::uint32_t* index, std::size_t n) override {
    out.insert(out.end(), index, index + n);
  }
};

}  // namespace

std::unique_ptr<SpatialIndex> make_spatial_index(IndexBackend backend, double cell_size_m, double octree_resolution_m) {
  if (!(cell_size_m > 0) || !(octree_resolution_m > 0)) throw InputError("spatial index: cell size and octree resolution must be > 0 m");
  switch (backend) {
    case IndexBackend::kPcavr: return std::make_unique<VoxelHashIndex>(cell_size_m);
    case IndexBackend::kPclKdtree: return make_pcl_kdtree_index();
    case IndexBackend::kPclOctree: return make_pcl_octree_index(octree_resolution_m);
  }
  return nullptr;
}

std::vector<std::uint32_t> radius_indices(const SpatialIndex& index, const Eigen::Vector3f& q_m, float r_m) {
  CollectSink sink;
  index.radius_query(q_m, r_m, sink);
  std::sort(sink.out.begin(), sink.out.end());
  return std::move(sink.out);
}

}  // namespace pcavr::cloud
