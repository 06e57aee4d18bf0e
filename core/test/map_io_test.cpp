#include "dmsnav/core/map_io.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dmsnav/core/error.hpp"

namespace dmsnav {
namespace {

namespace fs = std::filesystem;

/// A scratch folder per test, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("dmsnav_map_io_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream out(path_ / name, std::ios::binary);
    out << bytes;
    return path_ / name;
  }

 private:
  fs::path path_;
};

std::string yamlFor(const std::string& image, const std::string& extra = {}) {
  return "image: " + image +
         "\nresolution: 0.1\norigin: [1.5, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
         "free_thresh: 0.196\n" +
         extra;
}

/// A 3 x 2 P5 image: top row black, grey, white; bottom row white, mid-grey, black.
std::string smallP5() {
  std::string s = "P5\n# comment\n3 2\n255\n";
  for (int v : {0, 128, 255, 255, 200, 0}) s.push_back(static_cast<char>(v));
  return s;
}

// --- An independent reading of the external maps: its own header parser and integer-only
// thresholds, so a bug in map_io cannot cancel out in the comparison.
struct RawPgm {
  int width{0};
  int height{0};
  int max_value{0};
  std::vector<int> pixels;
};

RawPgm readRawP5(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string magic;
  in >> magic;
  RawPgm out;
  std::vector<int> header;
  while (header.size() < 3) {
    in >> std::ws;
    if (in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
      continue;
    }
    int v = 0;
    in >> v;
    header.push_back(v);
  }
  in.get();  // the single whitespace before the raster
  out.width = header[0];
  out.height = header[1];
  out.max_value = header[2];
  std::vector<char> raster(static_cast<std::size_t>(out.width * out.height));
  in.read(raster.data(), static_cast<std::streamsize>(raster.size()));
  for (char c : raster) out.pixels.push_back(static_cast<unsigned char>(c));
  return out;
}

struct Counts {
  int64_t occupied{0};
  int64_t free{0};
  int64_t unknown{0};
};

TEST(MapIo, ExternalMapsMatchAnIndependentCountOfTheImage) {
  const fs::path dir = fs::path(DMSNAV_SHARED_DIR) / "external" / "maps";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no external maps at " << dir;
  int maps = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const MapDescription d = loadMapDescription(entry.path());
    const msg::OccupancyGrid grid = loadMap(entry.path());
    const RawPgm raw = readRawP5(d.image);
    ASSERT_EQ(raw.max_value, 255);
    EXPECT_EQ(grid.info.width, static_cast<uint32_t>(raw.width));
    EXPECT_EQ(grid.info.height, static_cast<uint32_t>(raw.height));
    EXPECT_FLOAT_EQ(grid.info.resolution, static_cast<float>(d.resolution));
    EXPECT_DOUBLE_EQ(grid.info.origin.position.x, d.origin.x);
    EXPECT_DOUBLE_EQ(grid.info.origin.position.y, d.origin.y);
    // Trinary: occupied when (255 - v) / 255 > occ_thresh, i.e. 255 - v > 255 * occ_thresh.
    Counts expected;
    for (int v : raw.pixels) {
      const double darkness = 255.0 - v;
      if (darkness > 255.0 * d.occupied_thresh) {
        ++expected.occupied;
      } else if (darkness < 255.0 * d.free_thresh) {
        ++expected.free;
      } else {
        ++expected.unknown;
      }
    }
    Counts got;
    for (int8_t c : grid.data) {
      if (c == 100) ++got.occupied;
      if (c == 0) ++got.free;
      if (c == -1) ++got.unknown;
    }
    EXPECT_EQ(got.occupied, expected.occupied);
    EXPECT_EQ(got.free, expected.free);
    EXPECT_EQ(got.unknown, expected.unknown);
    EXPECT_GT(got.occupied, 0);
    // Row flip: grid cell (0, 0) is the image's bottom-left pixel.
    const int bottom_left = raw.pixels[static_cast<std::size_t>((raw.height - 1) * raw.width)];
    const int8_t cell = grid.data[0];
    EXPECT_EQ(cell == 100, 255.0 - bottom_left > 255.0 * d.occupied_thresh);
    ++maps;
  }
  EXPECT_GE(maps, 3);
}

TEST(MapIo, TrinaryFlipsRowsAndThresholds) {
  TempDir tmp("trinary");
  tmp.write("m.pgm", smallP5());
  const auto grid = loadMap(tmp.write("m.yaml", yamlFor("m.pgm")));
  ASSERT_EQ(grid.info.width, 3u);
  ASSERT_EQ(grid.info.height, 2u);
  EXPECT_EQ(grid.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(grid.info.origin.position.x, 1.5);
  // data[0..2] is the bottom image row (255, 200, 0): occ 0, 0.216 (unknown), 1.
  EXPECT_EQ(grid.data, (std::vector<int8_t>{0, -1, 100, 100, -1, 0}));
}

TEST(MapIo, NegateSwapsBlackAndWhite) {
  TempDir tmp("negate");
  tmp.write("m.pgm", smallP5());
  std::string y = yamlFor("m.pgm");
  y.replace(y.find("negate: 0"), 9, "negate: true");
  const auto grid = loadMap(tmp.write("m.yaml", y));
  EXPECT_EQ(grid.data, (std::vector<int8_t>{100, 100, 0, 0, -1, 100}));
}

TEST(MapIo, ScaleAndRawModes) {
  TempDir tmp("modes");
  tmp.write("m.pgm", smallP5());
  const auto scale = loadMap(tmp.write("s.yaml", yamlFor("m.pgm", "mode: scale\n")));
  // 200: occ = 55/255 = 0.2157 -> rint((0.2157 - 0.196) / (0.65 - 0.196) * 100) = 4.
  // 128: occ = 0.498 -> rint(66.5...) = 67.
  EXPECT_EQ(scale.data, (std::vector<int8_t>{0, 4, 100, 100, 67, 0}));
  const auto raw = loadMap(tmp.write("r.yaml", yamlFor("m.pgm", "mode: raw\n")));
  // Raw: the 0..255 value itself when it is in 0..100, else unknown.
  EXPECT_EQ(raw.data, (std::vector<int8_t>{-1, -1, 0, 0, -1, -1}));
}

TEST(MapIo, AsciiAnd16BitPgmDecode) {
  TempDir tmp("formats");
  const GrayImage p2 = loadGrayImage(tmp.write("a.pgm", "P2\n2 2\n# c\n15\n0 15\n7 3\n"));
  EXPECT_EQ(p2.max_value, 15u);
  EXPECT_EQ(p2.pixels, (std::vector<uint16_t>{0, 15, 7, 3}));
  std::string p5 = "P5 2 1 65535\n";
  for (int b : {0xFF, 0xFE, 0x01, 0x00}) p5.push_back(static_cast<char>(b));
  const GrayImage wide = loadGrayImage(tmp.write("w.pgm", p5));
  EXPECT_EQ(wide.max_value, 65535u);
  EXPECT_EQ(wide.pixels, (std::vector<uint16_t>{0xFFFE, 0x0100}));
  // 16-bit shade is value / 65535: 0xFFFE is white (free), 0x0100 black (occupied).
  tmp.write("m.yaml", yamlFor("w.pgm"));
  EXPECT_EQ(loadMap(tmp.write("m.yaml", yamlFor("w.pgm"))).data, (std::vector<int8_t>{0, 100}));
}

TEST(MapIo, AlphaIsAveragedInTrinaryAndUnknownInScale) {
  // map_server: trinary averages (r, g, b, alpha); scale makes any non-opaque pixel unknown.
  GrayImage image;
  image.width = 2;
  image.height = 1;
  image.pixels = {0, 0};
  image.alpha = {255, 0};
  MapDescription d;
  d.free_thresh = 0.196;
  // Opaque black: mean (0,0,0,255) = 63.75 -> occ 0.75 > 0.65 occupied; transparent black:
  // mean 0 -> occ 1 occupied.
  EXPECT_EQ(occupancyFromImage(image, d).data, (std::vector<int8_t>{100, 100}));
  image.pixels = {255, 255};
  // Opaque white: occ 0 free; transparent white: mean 191.25 -> occ 0.25 unknown.
  EXPECT_EQ(occupancyFromImage(image, d).data, (std::vector<int8_t>{0, -1}));
  d.mode = MapMode::kScale;
  EXPECT_EQ(occupancyFromImage(image, d).data, (std::vector<int8_t>{0, -1}));
  image.pixels = {0, 0};
  EXPECT_EQ(occupancyFromImage(image, d).data, (std::vector<int8_t>{100, -1}));
}

// --- A minimal PNG writer (stored deflate blocks), so the PNG path is tested without tools.
uint32_t crc32(const std::string& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string bigEndian32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
  return bigEndian32(static_cast<uint32_t>(data.size())) + type + data +
         bigEndian32(crc32(type + data));
}

/// `rows` are raw scanlines (without the filter byte); colour_type 0 grey, 2 RGB, 6 RGBA.
std::string makePng(uint32_t width, const std::vector<std::string>& rows, int colour_type) {
  std::string raw;
  for (const std::string& row : rows) raw += '\0' + row;  // filter type 0 per row
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  const auto len = static_cast<uint16_t>(raw.size());
  std::string zlib = "\x78\x01";
  zlib += '\x01';  // final stored block
  zlib += {static_cast<char>(len & 0xFF), static_cast<char>(len >> 8),
           static_cast<char>(~len & 0xFF), static_cast<char>((~len >> 8) & 0xFF)};
  zlib += raw + bigEndian32((b << 16) | a);
  std::string ihdr = bigEndian32(width) + bigEndian32(static_cast<uint32_t>(rows.size()));
  ihdr += {8, static_cast<char>(colour_type), 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) + pngChunk("IDAT", zlib) +
         pngChunk("IEND", "");
}

TEST(MapIo, PngColourAndAlphaFollowMapServer) {
  TempDir tmp("png");
  // Row 0 (top): opaque black, transparent white; row 1: opaque red, opaque white.
  const std::string top = std::string("\0\0\0\xff", 4) + std::string("\xff\xff\xff\0", 4);
  const std::string bottom = std::string("\xff\0\0\xff", 4) + "\xff\xff\xff\xff";
  tmp.write("m.png", makePng(2, {top, bottom}, 6));
  GrayImage image;
  try {
    image = loadGrayImage(tmp.path() / "m.png");
  } catch (const InputError& e) {
    if (std::string(e.what()).find("no PNG support") != std::string::npos) {
      GTEST_SKIP() << "built without libpng";
    }
    throw;
  }
  ASSERT_EQ(image.width, 2u);
  ASSERT_EQ(image.height, 2u);
  EXPECT_EQ(image.alpha, (std::vector<uint16_t>{255, 0, 255, 255}));
  EXPECT_EQ(image.rgb.size(), 12u);
  const auto grid = loadMap(tmp.write("m.yaml", yamlFor("m.png")));
  // Trinary averages alpha in. Bottom row first: opaque red (255, 0, 0, 255) mean 127.5 -> occ
  // 0.5 unknown; opaque white free. Top: opaque black (mean 63.75, occ 0.75) occupied;
  // transparent white (mean 191.25, occ 0.25) unknown.
  EXPECT_EQ(grid.data, (std::vector<int8_t>{-1, 0, 100, -1}));
  // Scale ignores alpha in the shade: red is occ 0.667 -> occupied; transparent is unknown.
  EXPECT_EQ(loadMap(tmp.write("s.yaml", yamlFor("m.png", "mode: scale\n"))).data,
            (std::vector<int8_t>{100, 0, 100, -1}));
  tmp.write("g.png", makePng(3, {std::string("\0\x80\xff", 3)}, 0));
  EXPECT_EQ(loadMap(tmp.write("g.yaml", yamlFor("g.png"))).data, (std::vector<int8_t>{100, -1, 0}));
}

void expectInputError(const fs::path& yaml, const std::string& needle) {
  try {
    loadMap(yaml);
    FAIL() << "expected an InputError for " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(MapIo, MissingImageIsAnInputError) {
  TempDir tmp("missing");
  expectInputError(tmp.write("m.yaml", yamlFor("nope.pgm")), "nope.pgm");
  expectInputError(tmp.path() / "absent.yaml", "no such file");
}

TEST(MapIo, AnImageThatIsAFolderADeviceOrMissingSaysWhichAndNamesTheYamlLine) {
  TempDir tmp("image_kinds");
  fs::create_directories(tmp.path() / "dir.pgm");
  const fs::path dir_yaml = tmp.write("d.yaml", yamlFor("dir.pgm"));
  expectInputError(dir_yaml, dir_yaml.string() + ":1: image (" + (tmp.path() / "dir.pgm").string() +
                                 "): expected an existing, readable image file, got a folder");
  expectInputError(tmp.write("n.yaml", yamlFor("/dev/null")),
                   "n.yaml:1: image (/dev/null): expected an existing, readable image file, got a "
                   "device (/dev/null)");
  expectInputError(tmp.write("m.yaml", yamlFor("nope.pgm")), "got no such file");
}

TEST(MapIo, ABadPgmIsNamedWithTheMapYamlsImageLine) {
  TempDir tmp("pgm_line");
  tmp.write("bad.pgm", "P5\n3 2\n255\n\x01");
  const fs::path yaml = tmp.write("m.yaml", "# a map\n" + yamlFor("bad.pgm"));
  expectInputError(yaml, yaml.string() + ":2: image (" + (tmp.path() / "bad.pgm").string() +
                             "): expected 6 raster bytes");
}

TEST(MapIo, BadYamlKeysAreInputErrorsWithLine) {
  TempDir tmp("keys");
  tmp.write("m.pgm", smallP5());
  expectInputError(tmp.write("a.yaml", yamlFor("m.pgm", "colour: red\n")), "a.yaml:7: colour");
  std::string no_res = yamlFor("m.pgm");
  no_res.replace(no_res.find("resolution: 0.1\n"), 16, "");
  expectInputError(tmp.write("b.yaml", no_res), "resolution");
  expectInputError(tmp.write("c.yaml", yamlFor("m.pgm", "mode: fancy\n")), "mode");
  std::string bad_origin = yamlFor("m.pgm");
  bad_origin.replace(bad_origin.find("[1.5, -2.0, 0.0]"), 16, "[1.5, -2.0]");
  expectInputError(tmp.write("d.yaml", bad_origin), "origin");
  std::string bad_negate = yamlFor("m.pgm");
  bad_negate.replace(bad_negate.find("negate: 0"), 9, "negate: 2");
  expectInputError(tmp.write("e.yaml", bad_negate), "negate");
}

TEST(MapIo, BadThresholdsAreInputErrors) {
  TempDir tmp("thresholds");
  tmp.write("m.pgm", smallP5());
  std::string swapped = yamlFor("m.pgm");
  swapped.replace(swapped.find("free_thresh: 0.196"), 18, "free_thresh: 0.7");
  expectInputError(tmp.write("a.yaml", swapped), "free_thresh");
  std::string too_big = yamlFor("m.pgm");
  too_big.replace(too_big.find("occupied_thresh: 0.65"), 21, "occupied_thresh: 1.5");
  expectInputError(tmp.write("b.yaml", too_big), "occupied_thresh");
  std::string nan = yamlFor("m.pgm");
  nan.replace(nan.find("resolution: 0.1"), 15, "resolution: .nan");
  expectInputError(tmp.write("c.yaml", nan), "resolution");
}

TEST(MapIo, MalformedPgmIsAnInputError) {
  TempDir tmp("malformed");
  const std::vector<std::string> bad = {
      "P5\n3 2\n255\n\x01\x02",  // truncated raster
      "P5\n-3 2\n255\n",         // negative width
      "P5\n3 2\n70000\n",        // maxval too large
      "P2\n2 1\n10\n3 11\n",     // value above maxval
      "P2\n2 1\n10\n3\n",        // too few values
      "P7\n2 1\n255\n",          // not a PGM
      "",                        // empty
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const fs::path image = tmp.write("b" + std::to_string(i) + ".pgm", bad[i]);
    EXPECT_THROW(loadGrayImage(image), InputError) << "case " << i;
  }
}

// Found by core_map_fuzz (docs/fuzzing.md): a header's size is a claim the data must back
// before it is allocated. A 68-byte PNG claiming 100000 x 100000 pixels took 10 GB and 50 s
// before it was refused; a 26-byte ASCII PGM claiming 16384 x 16384 took 512 MB.
TEST(MapIo, AHeaderCannotClaimMorePixelsThanTheFileHolds) {
  TempDir tmp("claims");
  const auto expectRefused = [&](const std::string& name, const std::string& bytes,
                                 const std::string& expected, const std::string& found) {
    try {
      loadGrayImage(tmp.write(name, bytes));
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.expected().find(expected), std::string::npos) << name << ": " << e.what();
      EXPECT_NE(e.found().find(found), std::string::npos) << name << ": " << e.what();
    }
  };
  expectRefused("ascii.pgm", "P2 16384 16384 255\n0 0 0\n", "268435456 ASCII pixel values",
                "room for at most 3 in 7 bytes");
  expectRefused("raw.pgm", std::string("P5 16384 16384 65535\n\0\0", 23), "536870912 raster bytes",
                "2 (truncated)");
  // The PNG's rows, and its one stored deflate block, are those of a 1 x 1 grey image.
  const std::string one_pixel = makePng(1, {std::string(1, '\x80')}, 0);
  const auto withSize = [&](uint32_t width, uint32_t height) {
    std::string ihdr = bigEndian32(width) + bigEndian32(height);
    ihdr += {8, 0, 0, 0, 0};
    std::string png = one_pixel;
    png.replace(8, 25, pngChunk("IHDR", ihdr));  // signature, then the 25-byte IHDR chunk
    return png;
  };
  try {
    loadGrayImage(tmp.write("one.png", one_pixel));
  } catch (const InputError& e) {
    if (std::string(e.what()).find("no PNG support") != std::string::npos) {
      GTEST_SKIP() << "built without libpng";
    }
    throw;
  }
  expectRefused("wide.png", withSize(20000, 20000), "an image of at most 2^28 pixels", "");
  expectRefused("tall.png", withSize(1, 1000000), "PNG image data for 1 x 1000000 pixels",
                "a file of 70 bytes (truncated)");
}

}  // namespace
}  // namespace dmsnav
