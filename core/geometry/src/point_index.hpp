#pragma once
// k-nearest and radius queries over a fixed point set: CGAL's kd-tree with the point's
// index carried along. Queries may run in parallel once built.
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <tuple>
#include <utility>
#include <vector>

#include "solvo/vec3.hpp"

namespace solvo::geometry::detail {

class PointIndex {
  using K = CGAL::Simple_cartesian<double>;
  using Entry = std::tuple<K::Point_3, int>;
  using Traits = CGAL::Search_traits_adapter<Entry, CGAL::Nth_of_tuple_property_map<0, Entry>,
                                             CGAL::Search_traits_3<K>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = Search::Tree;

 public:
  explicit PointIndex(const std::vector<Vec3>& x, const std::vector<int>* subset = nullptr) {
    std::vector<Entry> entries;
    if (subset) {
      for (int i : *subset) entries.emplace_back(K::Point_3(x[i].x, x[i].y, x[i].z), i);
    } else {
      for (std::size_t i = 0; i < x.size(); ++i)
        entries.emplace_back(K::Point_3(x[i].x, x[i].y, x[i].z), int(i));
    }
    tree_.insert(entries.begin(), entries.end());
    tree_.build();
  }
  bool empty() const { return tree_.empty(); }

  /// The k nearest points to p as (index, squared distance), nearest first.
  std::vector<std::pair<int, double>> nearest(const Vec3& p, int k) const {
    Search search(tree_, K::Point_3(p.x, p.y, p.z), unsigned(k), 0, true,
                  Search::Distance(CGAL::Nth_of_tuple_property_map<0, Entry>()));
    std::vector<std::pair<int, double>> out;
    for (const auto& [entry, d2] : search) out.emplace_back(std::get<1>(entry), d2);
    return out;
  }

  /// Every point within r of p.
  std::vector<int> within(const Vec3& p, double r) const {
    std::vector<Entry> found;
    CGAL::Fuzzy_sphere<Traits> sphere(K::Point_3(p.x, p.y, p.z), r, 0.0, tree_.traits());
    tree_.search(std::back_inserter(found), sphere);
    std::vector<int> out;
    out.reserve(found.size());
    for (const auto& e : found) out.push_back(std::get<1>(e));
    return out;
  }

 private:
  Tree tree_;
};

}  // namespace solvo::geometry::detail
