#pragma once
/// \file
/// Internal: the DEM's pieces of the checkpoint byte format (proppant/io/checkpoint.hpp):
/// Vec3 values and arrays as raw doubles, and the walls. Include proppant/dem/simulation.hpp
/// instead.

#include <cstdint>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/wall.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::dem::detail {

inline void put(io::BinaryOut& out, const Vec3& v) { out.write_array(v.data(), 3); }
inline void get(io::BinaryIn& in, Vec3& v) { in.read_array(v.data(), 3); }

inline void put(io::BinaryOut& out, const std::vector<Vec3>& v) {
  out << static_cast<std::uint64_t>(v.size());
  if (!v.empty()) out.write_array(v.front().data(), 3 * v.size());
}
inline void get(io::BinaryIn& in, std::vector<Vec3>& v) {
  std::uint64_t n = 0;
  in >> n;
  if (n > in.remaining() / 24) throw IoError("checkpoint " + in.where() + ": a Vec3 array runs past the end");
  v.resize(static_cast<std::size_t>(n));
  if (n > 0) in.read_array(v.front().data(), 3 * v.size());
}

/// Walls bitwise as they are (a translated polygon keeps its normal: it is not recomputed).
struct WallCheckpoint {
  static void save(io::BinaryOut& out, const PlaneWall& w) {
    put(out, w.point_);
    put(out, w.normal_);
  }
  static void save(io::BinaryOut& out, const PolygonWall& w) {
    put(out, w.vertices_);
    put(out, w.normal_);
  }
  static void load(io::BinaryIn& in, PlaneWall& w) {
    get(in, w.point_);
    get(in, w.normal_);
  }
  static PolygonWall load_polygon(io::BinaryIn& in) {
    PolygonWall w;
    get(in, w.vertices_);
    get(in, w.normal_);
    if (w.vertices_.size() < 3)
      throw IoError("checkpoint " + in.where() + ": a polygon with fewer than 3 vertices");
    return w;
  }
};

}  // namespace proppant::dem::detail
