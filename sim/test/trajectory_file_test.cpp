#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "dmsnav/core/error.hpp"
#include "dmsnav/sim/simulation.hpp"

namespace dmsnav::sim {
namespace {

namespace fs = std::filesystem;

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("dmsnav_traj_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(TrajectoryFile, TimeIsFrameOverFrameStepOverFrameRate) {
  const fs::path f = writeFile("ok.txt",
                               "# frame id x y\n"
                               "0\t1.0\t1.0\t2.0\n"
                               "0\t2.0\t5.0\t5.0\n"
                               "20\t1.0\t2.0\t2.0\n\n"
                               "10\t1.0\t1.5\t2.0\n");
  const auto samples = loadTrajectoryFile(f.string(), 1, 2.5);
  ASSERT_EQ(samples.size(), 3u);  // sorted by frame
  EXPECT_DOUBLE_EQ(samples[0].t, 0.0);
  EXPECT_DOUBLE_EQ(samples[1].t, 0.4);  // frame 10 is sample 1: 1 / 2.5 Hz
  EXPECT_DOUBLE_EQ(samples[2].t, 0.8);
  EXPECT_EQ(samples[1].position, (Vec2{1.5, 2.0}));
  fs::remove(f);
}

void expectError(const std::string& text, int line, const std::string& needle, int id = 1) {
  const fs::path f = writeFile("bad.txt", text);
  try {
    loadTrajectoryFile(f.string(), id, 2.5);
    FAIL() << "expected an InputError for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), f.string());
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  fs::remove(f);
}

TEST(TrajectoryFile, MalformedRowsNameFileAndLine) {
  expectError("0 1 1.0 2.0\n10 1 abc 2.0\n", 2, "x");
  expectError("0 1 1.0 2.0\n10 1 1.0\n", 2, "4 columns");
  expectError("0 1 1.0 2.0\n10.5 1 1.0 2.0\n", 2, "frame");
  expectError("0 1 1.0 2.0\n10 1 nan 2.0\n", 2, "x");
  expectError("0 1.5 1.0 2.0\n", 1, "id");
  expectError("0 1 1.0 2.0\n0 1 1.0 2.5\n", 2, "again");
  expectError("0 1 1.0 2.0\n", 0, "id", 9);  // no such pedestrian
  EXPECT_THROW(loadTrajectoryFile("/nonexistent/file.txt", 1, 2.5), InputError);
}

/// Median speed over all pedestrians of a file, from consecutive samples.
double medianSpeed(const fs::path& file) {
  std::map<int, int> ids;
  std::ifstream in(file);
  double frame = 0, id = 0, x = 0, y = 0;
  while (in >> frame >> id >> x >> y) ids[static_cast<int>(id)]++;
  std::vector<double> speeds;
  int used = 0;
  for (const auto& [pid, rows] : ids) {
    if (rows < 2) continue;
    if (++used > 40) break;  // enough tracks for a median; each call re-reads the file
    const auto s = loadTrajectoryFile(file.string(), pid, 2.5);
    for (std::size_t i = 1; i < s.size(); ++i) {
      const double dt = s[i].t - s[i - 1].t;
      if (dt > 0.41) continue;  // a gap in the track
      speeds.push_back(distance(s[i].position, s[i - 1].position) / dt);
    }
  }
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(speeds.size() / 2),
                   speeds.end());
  return speeds[speeds.size() / 2];
}

TEST(TrajectoryFile, RealEthUcyFilesGiveWalkingSpeeds) {
  const fs::path dir = fs::path(DMSNAV_SHARED_DIR) / "external" / "pedestrians";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no pedestrian data at " << dir;
  for (const char* name : {"biwi_hotel.txt", "crowds_zara01.txt"}) {
    const double v = medianSpeed(dir / name);
    EXPECT_GT(v, 0.5) << name;
    EXPECT_LT(v, 1.8) << name;
  }
}

}  // namespace
}  // namespace dmsnav::sim
