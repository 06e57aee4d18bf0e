#include "dmsnav/core/map_io.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/file_check.hpp"
#include "dmsnav/core/yaml.hpp"

#if defined(DMSNAV_HAVE_PNG)
#include <png.h>

#include <csetjmp>
#include <cstdio>
#endif

namespace dmsnav {
namespace {

// --- YAML ----------------------------------------------------------------------------------

MapMode parseMode(const YamlNode& node) {
  const std::string mode = node.asEnum({"trinary", "scale", "raw"});
  if (mode == "scale") return MapMode::kScale;
  if (mode == "raw") return MapMode::kRaw;
  return MapMode::kTrinary;
}

// map_server reads negate as an int and falls back to bool; anything but 0/1/true/false is an
// error here rather than "nonzero means true".
bool parseNegate(const YamlNode& node) {
  if (node.isScalar()) {
    const std::string& text = node.raw().Scalar();
    if (text == "0") return false;
    if (text == "1") return true;
  }
  return node.asBool();
}

void checkThresholds(const YamlNode& root, const MapDescription& d) {
  if (d.free_thresh >= d.occupied_thresh) {
    root["free_thresh"].fail("free_thresh smaller than occupied_thresh (" +
                             root["occupied_thresh"].raw().Scalar() + ")");
  }
}

// --- PGM -----------------------------------------------------------------------------------

[[noreturn]] void imageFail(const std::filesystem::path& file, const std::string& expected,
                            const std::string& found = {}) {
  throw InputError(file.string(), 0, "image", expected, found);
}

std::string readAll(const std::filesystem::path& file) {
  if (const auto problem = regularFileProblem(file)) {
    imageFail(file, "an existing, readable image file", *problem);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) imageFail(file, "a readable image file", "cannot open it");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A cursor over PGM text: whitespace and `#` comments between header tokens are skipped.
struct PgmCursor {
  const std::string& bytes;
  std::size_t pos{0};

  void skipSpaceAndComments() {
    while (pos < bytes.size()) {
      const unsigned char c = static_cast<unsigned char>(bytes[pos]);
      if (c == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      } else if (std::isspace(c)) {
        ++pos;
      } else {
        return;
      }
    }
  }
  /// The next unsigned decimal integer, or -1 when there is none.
  int64_t number() {
    skipSpaceAndComments();
    int64_t v = 0;
    std::size_t digits = 0;
    while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos]))) {
      v = v * 10 + (bytes[pos] - '0');
      ++pos;
      if (++digits > 9) return -1;
    }
    return digits == 0 ? -1 : v;
  }
};

GrayImage decodePgm(const std::filesystem::path& file, const std::string& bytes) {
  const bool ascii = bytes[1] == '2';
  PgmCursor cur{bytes, 2};
  const int64_t width = cur.number();
  const int64_t height = cur.number();
  const int64_t max_value = cur.number();
  if (width <= 0 || height <= 0) imageFail(file, "a PGM header with a positive width and height");
  if (max_value <= 0 || max_value > 65535) imageFail(file, "a PGM maxval in [1, 65535]");
  if (width * height > (int64_t{1} << 28)) imageFail(file, "an image of at most 2^28 pixels");
  GrayImage image;
  image.width = static_cast<uint32_t>(width);
  image.height = static_cast<uint32_t>(height);
  image.max_value = static_cast<uint32_t>(max_value);
  const std::size_t count = static_cast<std::size_t>(width * height);
  // The header's size is only a claim: the data must be there before anything that size is
  // allocated (a 20-byte header would otherwise cost 512 MB). An ASCII value takes a digit and a
  // separator; P5 takes exactly one whitespace byte after maxval, then the raster.
  const std::size_t rest = bytes.size() - cur.pos;
  const std::size_t bytes_per = max_value > 255 ? 2 : 1;
  if (ascii && count > rest / 2) {
    imageFail(file, std::to_string(count) + " ASCII pixel values",
              "room for at most " + std::to_string(rest / 2) + " in " + std::to_string(rest) +
                  " bytes (truncated)");
  }
  if (!ascii) {
    if (rest == 0 || !std::isspace(static_cast<unsigned char>(bytes[cur.pos]))) {
      imageFail(file, "whitespace after the PGM maxval");
    }
    ++cur.pos;
    if (rest - 1 < count * bytes_per) {
      imageFail(file, std::to_string(count * bytes_per) + " raster bytes",
                std::to_string(rest - 1) + " (truncated)");
    }
  }
  image.pixels.resize(count);
  if (ascii) {
    for (std::size_t i = 0; i < count; ++i) {
      const int64_t v = cur.number();
      if (v < 0) imageFail(file, std::to_string(count) + " ASCII pixel values", std::to_string(i));
      if (v > max_value) imageFail(file, "pixel values <= maxval", std::to_string(v));
      image.pixels[i] = static_cast<uint16_t>(v);
    }
    return image;
  }
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data() + cur.pos);
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned v =
        bytes_per == 2 ? (unsigned{raw[2 * i]} << 8U) | unsigned{raw[2 * i + 1]} : unsigned{raw[i]};
    if (v > static_cast<unsigned>(max_value)) {
      imageFail(file, "pixel values <= maxval", std::to_string(v));
    }
    image.pixels[i] = static_cast<uint16_t>(v);
  }
  return image;
}

// --- PNG -----------------------------------------------------------------------------------

#if defined(DMSNAV_HAVE_PNG)
struct PngFile {
  std::FILE* fp{nullptr};
  png_structp png{nullptr};
  png_infop info{nullptr};
  ~PngFile() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
    if (fp != nullptr) std::fclose(fp);
  }
};

// libpng reports errors by longjmp; the caller turns the flag into an InputError after the
// jump so that no C++ object is skipped by it.
bool readPngRows(PngFile& f, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(f.png))) return false;  // NOLINT(cert-err52-cpp): libpng's error model
  png_read_image(f.png, rows.data());
  return true;
}

// `stream_row_bytes`: a row as stored in the compressed stream, before the expansion below.
bool readPngInfo(PngFile& f, std::size_t& stream_row_bytes) {
  if (setjmp(png_jmpbuf(f.png))) return false;  // NOLINT(cert-err52-cpp)
  png_init_io(f.png, f.fp);
  png_read_info(f.png, f.info);
  stream_row_bytes = png_get_rowbytes(f.png, f.info);
  // Expand palette, low-bit grey and tRNS to plain 8/16-bit channels, as GraphicsMagick does.
  png_set_expand(f.png);
  png_read_update_info(f.png, f.info);
  return true;
}

GrayImage decodePng(const std::filesystem::path& file) {
  PngFile f;
  f.fp = std::fopen(file.c_str(), "rb");
  if (f.fp == nullptr) imageFail(file, "a readable PNG file", "cannot open it");
  // libpng's default handlers print to stderr ("libpng error: ..."): ours only jump, and the
  // InputError below is the one message.
  f.png = png_create_read_struct(
      PNG_LIBPNG_VER_STRING, nullptr, [](png_structp png, png_const_charp) { png_longjmp(png, 1); },
      [](png_structp, png_const_charp) {});
  if (f.png == nullptr) imageFail(file, "a PNG reader", "out of memory");
  f.info = png_create_info_struct(f.png);
  std::size_t stream_row_bytes = 0;
  if (f.info == nullptr || !readPngInfo(f, stream_row_bytes)) imageFail(file, "a valid PNG header");
  const uint32_t width = png_get_image_width(f.png, f.info);
  const uint32_t height = png_get_image_height(f.png, f.info);
  // As for PGM, the header's size is only a claim until the data is read, and libpng allows
  // 10^6 x 10^6 pixels: a 68-byte file would make us allocate 10 GB. The PGM limit holds here
  // too, and deflate (PNG's only compression) expands at most 1032:1, so the rows cannot be
  // larger than 1032 times the whole file.
  if (uint64_t{width} * height > (uint64_t{1} << 28)) {
    imageFail(file, "an image of at most 2^28 pixels");
  }
  std::error_code size_error;
  const uintmax_t file_size = std::filesystem::file_size(file, size_error);
  constexpr uint64_t kDeflateMaxRatio = 1032;
  if (size_error || uint64_t{height} * stream_row_bytes > kDeflateMaxRatio * file_size) {
    imageFail(
        file,
        "PNG image data for " + std::to_string(width) + " x " + std::to_string(height) + " pixels",
        "a file of " + std::to_string(file_size) + " bytes (truncated)");
  }
  const int depth = png_get_bit_depth(f.png, f.info);
  const int channels = png_get_channels(f.png, f.info);
  const std::size_t row_bytes = png_get_rowbytes(f.png, f.info);
  std::vector<unsigned char> buffer(row_bytes * height);
  std::vector<png_bytep> rows(height);
  for (uint32_t y = 0; y < height; ++y) rows[y] = buffer.data() + y * row_bytes;
  if (!readPngRows(f, rows)) imageFail(file, "valid PNG image data");

  GrayImage image;
  image.width = width;
  image.height = height;
  image.max_value = depth == 16 ? 65535 : 255;
  const bool has_alpha = channels == 2 || channels == 4;
  const bool colour = channels >= 3;
  const std::size_t count = std::size_t{width} * height;
  image.pixels.resize(count);
  if (has_alpha) image.alpha.resize(count);
  if (colour) image.rgb.resize(3 * count);
  const auto sample = [&](std::size_t i, int c) -> uint16_t {
    const std::size_t idx = i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c);
    if (depth == 16) return static_cast<uint16_t>((buffer[2 * idx] << 8) | buffer[2 * idx + 1]);
    return buffer[idx];
  };
  for (std::size_t i = 0; i < count; ++i) {
    if (colour) {
      const uint16_t r = sample(i, 0), g = sample(i, 1), b = sample(i, 2);
      image.rgb[3 * i] = r;
      image.rgb[3 * i + 1] = g;
      image.rgb[3 * i + 2] = b;
      image.pixels[i] = static_cast<uint16_t>(std::lround((r + g + b) / 3.0));
    } else {
      image.pixels[i] = sample(i, 0);
    }
    if (has_alpha) image.alpha[i] = sample(i, colour ? 3 : 1);
  }
  return image;
}
#endif

// --- occupancy ------------------------------------------------------------------------------

// nav2_util/occ_grid_values.hpp
constexpr int8_t kOccupied = 100;
constexpr int8_t kFree = 0;
constexpr int8_t kUnknown = -1;

/// map_server's "how bright is the pixel": the mean of R, G, B and, in trinary mode only, alpha
/// (GraphicsMagick's opacity inverted), on 0..1.
double pixelShade(const GrayImage& image, std::size_t i, MapMode mode) {
  double sum = 0.0;
  double n = 3.0;
  if (image.rgb.empty()) {
    sum = 3.0 * image.pixels[i];
  } else {
    sum = static_cast<double>(image.rgb[3 * i]) + image.rgb[3 * i + 1] + image.rgb[3 * i + 2];
  }
  if (mode == MapMode::kTrinary && !image.alpha.empty()) {
    sum += image.alpha[i];
    n = 4.0;
  }
  return sum / n / static_cast<double>(image.max_value);
}

int8_t cellValue(const GrayImage& image, std::size_t i, const MapDescription& d) {
  const double shade = pixelShade(image, i, d.mode);
  const double occ = d.negate ? shade : 1.0 - shade;
  switch (d.mode) {
    case MapMode::kTrinary:
      if (d.occupied_thresh < occ) return kOccupied;
      if (occ < d.free_thresh) return kFree;
      return kUnknown;
    case MapMode::kScale:
      if (!image.alpha.empty() && image.alpha[i] != image.max_value) return kUnknown;
      if (d.occupied_thresh < occ) return kOccupied;
      if (occ < d.free_thresh) return kFree;
      return static_cast<int8_t>(
          std::rint((occ - d.free_thresh) / (d.occupied_thresh - d.free_thresh) * 100.0));
    case MapMode::kRaw: {
      // Raw ignores negate and the thresholds: the 0..255 brightness is the value (map_server).
      const double value = std::round(shade * 255.0);
      return (value >= kFree && value <= kOccupied) ? static_cast<int8_t>(value) : kUnknown;
    }
  }
  return kUnknown;
}

}  // namespace

MapDescription loadMapDescription(const std::filesystem::path& yaml_file) {
  const YamlNode root = loadYamlFile(yaml_file);
  if (!root.isMap()) root.fail("a map_server YAML mapping (image, resolution, origin, ...)");
  root.expectKeys(
      {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  MapDescription d;
  const std::string image = root["image"].asString();
  if (image.empty()) root["image"].fail("an image file name");
  const std::filesystem::path image_path(image);
  d.image = image_path.is_absolute() ? image_path : yaml_file.parent_path() / image_path;
  d.yaml_file = yaml_file;
  d.image_line = root.keyLine("image");
  d.resolution = root["resolution"].asDoubleIn(1e-6, 1e6, "m/pixel");
  const std::vector<double> origin = root["origin"].asDoubles(3);
  d.origin = Pose2D{origin[0], origin[1], origin[2]};
  d.negate = parseNegate(root["negate"]);
  d.occupied_thresh = root["occupied_thresh"].asDoubleIn(0.0, 1.0);
  d.free_thresh = root["free_thresh"].asDoubleIn(0.0, 1.0);
  checkThresholds(root, d);
  if (auto mode = root.get("mode")) d.mode = parseMode(*mode);
  return d;
}

GrayImage loadGrayImage(const std::filesystem::path& image_file) {
  const std::string bytes = readAll(image_file);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5')) {
    return decodePgm(image_file, bytes);
  }
  if (bytes.size() >= 8 && bytes.compare(1, 3, "PNG") == 0) {
#if defined(DMSNAV_HAVE_PNG)
    return decodePng(image_file);
#else
    imageFail(image_file, "a PGM image (this build has no PNG support)", "a PNG file");
#endif
  }
  imageFail(image_file, "a PGM (P2/P5) or PNG image", "unknown format");
}

msg::OccupancyGrid occupancyFromImage(const GrayImage& image, const MapDescription& description) {
  DMSNAV_ASSERT(image.pixels.size() == std::size_t{image.width} * image.height);
  msg::OccupancyGrid grid;
  grid.header.frame_id = "map";
  grid.info.resolution = static_cast<float>(description.resolution);
  grid.info.width = image.width;
  grid.info.height = image.height;
  grid.info.origin = msg::toPose(description.origin);
  grid.data.resize(image.pixels.size());
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      // Image row 0 is the top; grid row 0 is the bottom (map_server flips).
      const std::size_t src = std::size_t{y} * image.width + x;
      const std::size_t dst = std::size_t{image.height - y - 1} * image.width + x;
      grid.data[dst] = cellValue(image, src, description);
    }
  }
  return grid;
}

msg::OccupancyGrid loadMap(const std::filesystem::path& yaml_file) {
  const MapDescription description = loadMapDescription(yaml_file);
  GrayImage image;
  try {
    image = loadGrayImage(description.image);
  } catch (const InputError& e) {
    // A bad image is found through the map YAML's `image:` line: name both.
    throw InputError(yaml_file.string(), description.image_line, "image (" + e.file() + ")",
                     e.expected(), e.found());
  }
  return occupancyFromImage(image, description);
}

}  // namespace dmsnav
