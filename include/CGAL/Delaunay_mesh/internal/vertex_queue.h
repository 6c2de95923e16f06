// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The priority queue of the simplification (Liu et al. 2015, Algorithm 3): vertices keyed on their
// error eps_v, least first. A binary heap (std::push_heap / std::pop_heap) of stamped entries: a
// change of key pushes a new entry and makes the old one stale, an erase only marks it; stale
// entries are dropped when they reach the top, and the heap is rebuilt from the live keys when
// they are fewer than half of its entries. Every operation is O(log n) amortized, with no
// decrease-key and no per-node allocation; memory stays below 2 entries (16 bytes each) per
// vertex in the queue. Ties are broken by vertex index, so the order is deterministic.
//
// Chosen over CGAL's Modifiable_priority_queue (pairing heap) on measured times: the user manual,
// section "Measurements behind the design choices".

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_VERTEX_QUEUE_H
#define CGAL_DELAUNAY_MESH_INTERNAL_VERTEX_QUEUE_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// A min-queue of the indices 0..n-1, keyed on a double.
class Vertex_queue
{
  struct Entry
  {
    double key;
    std::uint32_t index;
    std::uint32_t stamp;
  };
  struct Later // the heap's order: greater key (then greater index) first out of the way
  {
    bool operator()(const Entry& a, const Entry& b) const
    {
      return a.key > b.key || (a.key == b.key && a.index > b.index);
    }
  };

public:
  explicit Vertex_queue(std::size_t n) : stamp_(n, 0), in_(n, false) {}

  bool empty()
  {
    drop_stale();
    return heap_.empty();
  }
  bool contains(std::size_t i) const { return in_[i]; }

  /// Inserts `i` with `key`, or changes its key.
  void push(std::size_t i, double key)
  {
    ++stamp_[i];
    if(!in_[i])
      ++live_; // else its new entry replaces its old one
    in_[i] = true;
    heap_.push_back(Entry{key, std::uint32_t(i), stamp_[i]});
    std::push_heap(heap_.begin(), heap_.end(), Later());
    if(heap_.size() > 1024 && heap_.size() > 2 * live_)
      rebuild();
  }
  void erase(std::size_t i)
  {
    if(!in_[i])
      return;
    ++stamp_[i];
    in_[i] = false;
    --live_;
  }
  /// The index of least key (the queue must not be empty).
  std::size_t top()
  {
    drop_stale();
    return heap_.front().index;
  }
  double top_key()
  {
    drop_stale();
    return heap_.front().key;
  }
  void pop()
  {
    drop_stale();
    const std::size_t i = heap_.front().index;
    std::pop_heap(heap_.begin(), heap_.end(), Later());
    heap_.pop_back();
    ++stamp_[i];
    in_[i] = false;
    --live_;
  }

private:
  bool is_stale(const Entry& e) const { return !in_[e.index] || e.stamp != stamp_[e.index]; }

  void drop_stale()
  {
    while(!heap_.empty() && is_stale(heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), Later());
      heap_.pop_back();
    }
  }

  void rebuild()
  {
    heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [this](const Entry& e) { return is_stale(e); }),
                heap_.end());
    std::make_heap(heap_.begin(), heap_.end(), Later());
  }

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> stamp_;
  std::vector<bool> in_;
  std::size_t live_ = 0;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_VERTEX_QUEUE_H
