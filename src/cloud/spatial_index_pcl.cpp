// The PCL back-ends of SpatialIndex: pcl::KdTreeFLANN and pcl::octree::OctreePointCloudSearch.
// Both answer a radius query with an index list; we re-apply within_radius() (PCL is queried with
// a hair larger radius) so that every back-end reports exactly the same set, then group the
// neighbours by slot into SoA scratch blocks for the sink.
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/octree/octree_search.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>

#include "cloud/spatial_index.hpp"

namespace pcavr::cloud {

namespace {

class PclIndexBase : public SpatialIndex {
 public:
  IndexBuildStats build(const std::vector<Eigen::Vector3f>& p_m, const std::vector<std::uint8_t>& slot) override {
    IndexBuildStats st;
    cloud_.reset(new pcl::PointCloud<pcl::PointXYZ>);
    cloud_->reserve(p_m.size());
    orig_.clear();
    slot_.clear();
    n_slots_ = 1;
    for (std::size_t i = 0; i < p_m.size(); ++i) {
      const Eigen::Vector3f& p = p_m[i];
      const std::uint8_t s = slot.empty() ? 0 : slot[i];
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
        ++st.dropped;
        continue;
      }
      if (s == kNoSlot || s >= kMaxSlots) continue;
      cloud_->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      orig_.push_back(static_cast<std::uint32_t>(i));
      slot_.push_back(s);
      n_slots_ = std::max<int>(n_slots_, s + 1);
    }
    st.points = cloud_->size();
    const std::size_t n = cloud_->size();
    gx_.resize(n);
    gy_.resize(n);
    gz_.resize(n);
    gi_.resize(n);
    k_idx_.reserve(n);
    k_d2_.reserve(n);
    if (n > 0) rebuild();
    return st;
  }

  void radius_query(const Eigen::Vector3f& q, float r, std::uint32_t mask, NeighbourSink& sink) const override {
    if (cloud_ == nullptr || cloud_->empty() || !(r >= 0) || !std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
      return;
    k_idx_.clear();
    k_d2_.clear();
    search(pcl::PointXYZ(q.x(), q.y(), q.z()), static_cast<double>(r) * 1.0001 + 1e-6);
    const float r2 = r * r;
    // Group by slot (counting sort into the scratch arrays) after the exact filter.
    int count[kMaxSlots + 1] = {};
    for (const int i : k_idx_) {
      const pcl::PointXYZ& p = (*cloud_)[static_cast<std::size_t>(i)];
      if ((mask >> slot_[static_cast<std::size_t>(i)] & 1u) && within_radius(p.x, p.y, p.z, q, r2)) ++count[slot_[static_cast<std::size_t>(i)] + 1];
    }
    for (int s = 0; s < n_slots_; ++s) count[s + 1] += count[s];
    int begin[kMaxSlots + 1];
    for (int s = 0; s <= n_slots_; ++s) begin[s] = count[s];
    for (const int i : k_idx_) {
      const pcl::PointXYZ& p = (*cloud_)[static_cast<std::size_t>(i)];
      if (!(mask >> slot_[static_cast<std::size_t>(i)] & 1u) || !within_radius(p.x, p.y, p.z, q, r2)) continue;
      const int at = count[slot_[static_cast<std::size_t>(i)]]++;
      gx_[at] = p.x;
      gy_[at] = p.y;
      gz_[at] = p.z;
      gi_[at] = orig_[static_cast<std::size_t>(i)];
    }
    for (int s = 0; s < n_slots_; ++s)
      if (begin[s + 1] > begin[s])
        sink.block(static_cast<std::uint8_t>(s), &gx_[begin[s]], &gy_[begin[s]], &gz_[begin[s]], &gi_[begin[s]],
                   static_cast<std::size_t>(begin[s + 1] - begin[s]));
  }

  std::size_t size() const override { return cloud_ ? cloud_->size() : 0; }

 protected:
  virtual void rebuild() = 0;
  virtual void search(const pcl::PointXYZ& q, double r) const = 0;

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud_;
  mutable pcl::Indices k_idx_;
  mutable std::vector<float> k_d2_;

 private:
  std::vector<std::uint32_t> orig_;
  std::vector<std::uint8_t> slot_;
  int n_slots_ = 1;
  mutable std::vector<float> gx_, gy_, gz_;
  mutable std::vector<std::uint32_t> gi_;
};

class PclKdtreeIndex final : public PclIndexBase {
 public:
  PclKdtreeIndex() : tree_(false) {}  // unsorted results: sorting is not needed and costs time
  IndexBackend backend() const override { return IndexBackend::kPclKdtree; }

 private:
  void rebuild() override { tree_.setInputCloud(cloud_); }
  void search(const pcl::PointXYZ& q, double r) const override { tree_.radiusSearch(q, r, k_idx_, k_d2_); }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

class PclOctreeIndex final : public PclIndexBase {
 public:
  explicit PclOctreeIndex(double resolution_m) : resolution_m_(resolution_m) {}
  IndexBackend backend() const override { return IndexBackend::kPclOctree; }

 private:
  void rebuild() override {
    tree_ = std::make_unique<pcl::octree::OctreePointCloudSearch<pcl::PointXYZ>>(resolution_m_);
    tree_->setInputCloud(cloud_);
    tree_->addPointsFromInputCloud();
  }
  void search(const pcl::PointXYZ& q, double r) const override { tree_->radiusSearch(q, r, k_idx_, k_d2_); }
  double resolution_m_;
  std::unique_ptr<pcl::octree::OctreePointCloudSearch<pcl::PointXYZ>> tree_;
};

}  // namespace

std::unique_ptr<SpatialIndex> make_pcl_kdtree_index() { return std::make_unique<PclKdtreeIndex>(); }
std::unique_ptr<SpatialIndex> make_pcl_octree_index(double resolution_m) { return std::make_unique<PclOctreeIndex>(resolution_m); }

}  // namespace pcavr::cloud
