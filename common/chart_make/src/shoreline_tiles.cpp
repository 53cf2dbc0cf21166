#include "shoreline_tiles.hpp"

#include <gdal_priv.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <list>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "usv/process/child.hpp"

namespace usv::chart_make::detail {

namespace {

// Every digit of a double, so that a tile's edges are the whole grid's pixel edges.
std::string exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Tile {
  long long col0, col1, row0, row1;  // pixels [col0, col1) x [row0, row1) of the whole grid
  std::filesystem::path dir;         // GMT's working folder (it writes a gmt.history there)
};

struct RunningTile {
  Tile tile;
  process::Child child;
};

// Tiles of at most `side` pixels a side, the grid split evenly each way: a remainder of one
// pixel would make a tile of one column, which GDAL's netCDF driver does not read.
std::vector<Tile> plan_tiles(const FineGrid& grid, long long side, const std::filesystem::path& work_dir) {
  const long long across = (grid.columns + side - 1) / side, down = (grid.rows + side - 1) / side;
  std::vector<Tile> tiles;
  for (long long r = 0; r < down; ++r) {
    for (long long c = 0; c < across; ++c) {
      tiles.push_back({c * grid.columns / across, (c + 1) * grid.columns / across, r * grid.rows / down,
                       (r + 1) * grid.rows / down, work_dir / ("tile_" + std::to_string(tiles.size()))});
    }
  }
  return tiles;
}

process::Child start_tile(const std::filesystem::path& gmt, const FineGrid& grid, const Tile& t) {
  std::filesystem::create_directories(t.dir);
  // The outer edges are the grid's own, so one tile is exactly the grid; inner edges fall on
  // its pixel edges. "+n" gives pixel counts rather than increments, so GMT fits nothing.
  const auto x = [&](long long c) { return c == grid.columns ? grid.east : grid.west + c * grid.dlon(); };
  const auto y = [&](long long r) { return r == grid.rows ? grid.south : grid.north - r * grid.dlat(); };
  const std::string region = "-R" + exact(x(t.col0)) + "/" + exact(x(t.col1)) + "/" + exact(y(t.row1)) + "/" +
                             exact(y(t.row0));
  const std::string size = "-I" + std::to_string(t.col1 - t.col0) + "+n/" + std::to_string(t.row1 - t.row0) + "+n";
  return process::spawn({gmt.string(), "grdlandmask", region, size, "-r", "-Df", "-N0/1",
                         "-G" + (t.dir / "mask.nc").string()},
                        {process::SpawnOptions::Output::kTruncateToFile, t.dir / "gmt.log", {}, true, t.dir});
}

// Copies a finished tile's pixels into the whole grid's.
void read_tile(const FineGrid& grid, const Tile& t, std::vector<std::uint8_t>& fine) {
  const auto path = t.dir / "mask.nc";
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly)));
  if (!ds || ds->GetRasterCount() < 1) throw ChartMakeError("GDAL cannot read the mask GMT wrote: " + path.string());
  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None || gt[2] != 0.0 || gt[4] != 0.0) {
    throw ChartMakeError("the mask GMT wrote has no north-up geotransform: " + path.string());
  }
  const int w = static_cast<int>(t.col1 - t.col0), h = static_cast<int>(t.row1 - t.row0);
  if (ds->GetRasterXSize() != w || ds->GetRasterYSize() != h) {
    throw ChartMakeError("GMT wrote a mask of " + std::to_string(ds->GetRasterXSize()) + " x " +
                         std::to_string(ds->GetRasterYSize()) + " pixels where " + std::to_string(w) + " x " +
                         std::to_string(h) + " were asked for: " + path.string());
  }
  // Straight into the whole grid: a line stride of the grid's width.
  std::uint8_t* at = fine.data() + t.row0 * grid.columns + t.col0;
  if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, at, w, h, GDT_Byte, 1,
                                     static_cast<GSpacing>(grid.columns)) != CE_None) {
    throw ChartMakeError("GDAL failed to read the mask GMT wrote: " + path.string());
  }
}

}  // namespace

std::vector<std::uint8_t> rasterise_shoreline(const std::filesystem::path& gmt, const FineGrid& grid,
                                              const MaskOptions& options,
                                              const std::filesystem::path& work_dir) {
  const auto tiles = plan_tiles(grid, std::max<long long>(1, options.tile_pixels), work_dir);
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  std::vector<std::uint8_t> fine(static_cast<std::size_t>(grid.columns * grid.rows));
  GDALAllRegister();
  std::list<RunningTile> running;  // a failure below kills the rest (Child's destructor)
  std::size_t next = 0, done = 0;
  if (options.on_tile) options.on_tile(0, static_cast<int>(tiles.size()));
  while (done < tiles.size()) {
    while (running.size() < jobs && next < tiles.size()) {
      running.push_back({tiles[next], start_tile(gmt, grid, tiles[next])});
      ++next;
    }
    // Whichever run ends first; tiles of open sea end sooner than tiles of coast.
    auto finished = running.end();
    std::optional<process::ExitStatus> status;
    while (finished == running.end()) {
      if (options.stop_requested && options.stop_requested()) {
        throw ChartMakeInterrupted("interrupted: the shoreline mask was not finished");
      }
      for (auto it = running.begin(); it != running.end() && finished == running.end(); ++it) {
        if ((status = it->child.try_wait())) finished = it;
      }
      if (finished == running.end() && (status = running.front().child.wait_for(std::chrono::milliseconds(20)))) {
        finished = running.begin();
      }
    }
    if (status->shell_code() != 0) {
      throw ChartMakeError("gmt grdlandmask failed (is gmt-gshhg-full installed?): " +
                           read_text(finished->tile.dir / "gmt.log"));
    }
    read_tile(grid, finished->tile, fine);
    std::filesystem::remove_all(finished->tile.dir);  // a tile's netCDF is up to 4 bytes a pixel
    running.erase(finished);
    ++done;
    if (options.on_tile) options.on_tile(static_cast<int>(done), static_cast<int>(tiles.size()));
  }
  return fine;
}

}  // namespace usv::chart_make::detail
