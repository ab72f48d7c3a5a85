#pragma once
/// \file
/// ParaView data collection (.pvd): an XML list of (time, file) pairs that ParaView opens as one
/// time series. Format: ParaView's PVD reader (VTKFile type="Collection", one DataSet element per
/// file with `timestep`, `part` and `file`, the file path relative to the .pvd). The file is
/// rewritten whole after each add(), via a temporary and a rename, so an interrupted run always
/// leaves a complete collection of the snapshots written so far. Units: time in s.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"

namespace proppant::io {

class PvdCollection {
 public:
  /// Entries go to `path` (parent folders created).
  explicit PvdCollection(std::filesystem::path path) : path_(std::move(path)) {
    if (path_.has_parent_path()) {
      std::error_code ec;
      std::filesystem::create_directories(path_.parent_path(), ec);
      if (ec) throw IoError("PvdCollection: cannot create folder '" + path_.parent_path().string() + "'");
    }
  }

  /// Add a data set at `time` [s]; `file` relative to the .pvd's folder; `part` tells
  /// ParaView which data sets of one time belong together (particles 0, fields 1, ...).
  void add(double time, const std::string& file, int part = 0) {
    require_finite("PvdCollection::add", "time", time);
    entries_.push_back({time, part, file});
    write();
  }

  const std::filesystem::path& path() const { return path_; }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    int part;
    std::string file;
  };
  void write() const {
    const std::filesystem::path tmp = path_.string() + ".tmp";
    {
      std::ofstream os(tmp);
      if (!os) throw IoError("PvdCollection: cannot open '" + tmp.string() + "' for writing");
      os.precision(17);
      os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
            "byte_order=\"LittleEndian\">\n"
            "  <Collection>\n";
      for (const auto& e : entries_)
        os << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part << "\" file=\""
           << e.file << "\"/>\n";
      os << "  </Collection>\n</VTKFile>\n";
      if (!os) throw IoError("PvdCollection: write to '" + tmp.string() + "' failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path_, ec);
    if (ec) throw IoError("PvdCollection: cannot rename '" + tmp.string() + "' to '" + path_.string() + "'");
  }

  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace proppant::io
