// libFuzzer target: a map_server map, YAML and image (core/src/map_io.cpp). An input is
//   <YAML> NUL <image bytes>
// or, with no NUL, an image alone (it starts with "P2", "P5" or the PNG signature; the YAML is a
// fixed trinary description) or a YAML alone (the image is a fixed 3x2 PGM). Real map files are
// therefore seeds as they are. The image is always read from this process's scratch folder,
// wherever the YAML's `image` points. Bad input must be an InputError; anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/map_io.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::string_view kDefaultYaml =
    "image: image\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
constexpr std::string_view kDefaultImage = "P2\n3 2\n255\n0 128 255\n255 0 10\n";

bool looksLikeImage(std::string_view bytes) {
  return bytes.starts_with("P2") || bytes.starts_with("P5") || bytes.starts_with("\x89PNG");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dmsnav::fuzz::ScratchDir dir("map");
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view yaml = kDefaultYaml;
  std::string_view image = kDefaultImage;
  if (looksLikeImage(input)) {  // first: a PNG holds NUL bytes
    image = input;
  } else if (const std::size_t nul = input.find('\0'); nul != std::string_view::npos) {
    yaml = input.substr(0, nul);
    image = input.substr(nul + 1);
  } else {
    yaml = input;
  }
  const auto yaml_file = dir.write("map.yaml", yaml);
  const auto image_file = dir.write("image", image);

  dmsnav::MapDescription description;
  try {
    description = dmsnav::loadMapDescription(yaml_file);
  } catch (const dmsnav::InputError&) {
    description = {};  // the image still gets decoded, under the defaults
  }
  description.image = image_file;
  try {
    const dmsnav::GrayImage gray = dmsnav::loadGrayImage(description.image);
    const std::size_t count = std::size_t{gray.width} * gray.height;
    if (gray.pixels.size() != count) std::abort();
    if (!gray.alpha.empty() && gray.alpha.size() != count) std::abort();
    if (!gray.rgb.empty() && gray.rgb.size() != 3 * count) std::abort();
    const dmsnav::msg::OccupancyGrid grid = dmsnav::occupancyFromImage(gray, description);
    if (grid.data.size() != count) std::abort();
    for (const int8_t cell : grid.data) {
      if (cell < -1 || cell > 100) std::abort();
    }
  } catch (const dmsnav::InputError&) {
  }
  return 0;
}
