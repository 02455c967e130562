#pragma once
// kd-tree radius search over a contiguous array of points (nanoflann 1.4 API).
// Geometry only: this layer knows nothing of particles or physics.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <nanoflann.hpp>

namespace sph::neighbour {

/// Read-only view of n points of Dim interleaved doubles, the dataset adaptor
/// nanoflann reads without copying.
template <int Dim>
struct PointCloud {
  const double* coords = nullptr;
  std::size_t n = 0;

  std::size_t kdtree_get_point_count() const { return n; }
  double kdtree_get_pt(std::size_t i, std::size_t axis) const { return coords[Dim * i + axis]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const { return false; }
};

template <int Dim>
class KdTree {
 public:
  using Index = std::uint32_t;
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L2_Simple_Adaptor<double, PointCloud<Dim>>, PointCloud<Dim>, Dim, Index>;

  /// Build the tree over `points` (not thread-safe; queries afterwards are).
  void build(const double* points, std::size_t n) {
    cloud_ = PointCloud<Dim>{points, n};
    tree_ = std::make_unique<Tree>(Dim, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  }

  /// Indices of every point with |p - query|^2 < radius_sq, in no particular
  /// order. `scratch` is reused between calls to avoid allocation.
  void within(const double* query, double radius_sq,
              std::vector<std::pair<Index, double>>& scratch) const {
    nanoflann::SearchParams params(32, 0.0f, /*sorted=*/false);
    tree_->radiusSearch(query, radius_sq, scratch, params);
  }

  std::size_t size() const { return cloud_.n; }

 private:
  PointCloud<Dim> cloud_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace sph::neighbour
