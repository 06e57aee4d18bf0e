#pragma once
/// map_server maps: the YAML description and the PGM (P2/P5, 8/16 bit) or PNG image, turned into
/// an OccupancyGrid with nav2_map_server's exact pixel rules (map_io.cpp in nav2_map_server).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav {

enum class MapMode { kTrinary, kScale, kRaw };

/// The fields of a map_server YAML file.
struct MapDescription {
  std::filesystem::path image{};  ///< resolved against the YAML file's folder
  double resolution{0.05};        ///< metres per pixel
  Pose2D origin{};                ///< pose of the lower-left pixel
  bool negate{false};
  double occupied_thresh{0.65};
  double free_thresh{0.25};
  MapMode mode{MapMode::kTrinary};
  std::filesystem::path yaml_file{};  ///< the map YAML it was read from (for messages)
  int image_line{0};                  ///< the line of its `image:` key
};

/// A decoded grey image, row 0 at the top as stored in the file.
struct GrayImage {
  uint32_t width{0};
  uint32_t height{0};
  uint32_t max_value{255};         ///< 255 or 65535
  std::vector<uint16_t> pixels{};  ///< width * height grey values
  std::vector<uint16_t> alpha{};   ///< empty when the image has no alpha channel
  /// Colour images only (PNG RGB/RGBA/palette): r, g, b per pixel; empty for grey images.
  /// map_server averages the three channels, so `pixels` is only their rounded mean here.
  std::vector<uint16_t> rgb{};
};

/// Reads a map_server YAML file. Required keys as in nav2_map_server's loadMapYaml: image,
/// resolution (> 0), origin [x, y, yaw], negate (0/1 or bool), occupied_thresh, free_thresh;
/// `mode` is optional (trinary). Unlike map_server, unknown keys are errors and the thresholds
/// must satisfy 0 <= free_thresh < occupied_thresh <= 1 (map_saver's own check). Every problem is
/// an InputError naming the file, line and key.
MapDescription loadMapDescription(const std::filesystem::path& yaml_file);
/// Reads a PGM (P2 ASCII or P5 binary, any maxval up to 65535, 16-bit big-endian) or, when built
/// with libpng, a PNG (grey, grey+alpha, RGB, RGBA, palette; 8 or 16 bit). Missing files and
/// malformed or truncated data are InputError naming the file.
GrayImage loadGrayImage(const std::filesystem::path& image_file);
/// Occupancy from an image per nav2_map_server: row order flipped so that data[0] is the
/// lower-left cell.
msg::OccupancyGrid occupancyFromImage(const GrayImage& image, const MapDescription& description);
/// loadMapDescription + loadGrayImage + occupancyFromImage, frame_id "map".
msg::OccupancyGrid loadMap(const std::filesystem::path& yaml_file);

}  // namespace dmsnav
