// Inputs that once crashed a parser or made it exhaust memory (found by the fuzz targets in
// tests/fuzz/ or made to pin a fix), kept in tests/data/fuzz-regressions/ and named
// PARSER-what-it-does.EXT. Each must now be refused with a one-line error, quickly, without a
// sanitizer report (the asan preset runs this too).
#include "devices/image_grabber_sequence.h"
#include "devices/lzf.h"
#include "devices/pcd_file.h"
#include "devices/png_depth_sequence.h"
#include "devices/recording_sequence.h"
#include "engine/dmp_json.h"
#include "engine/routine.h"
#if BATH_HAVE_DDS
#include "devices/dds/dds_arm.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(BATH_TEST_DATA_DIR) / "fuzz-regressions";

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Text, NUL, image: the same split as tests/fuzz/fuzz_input.h.
std::pair<std::string, std::string> splitAtNul(const std::string& all) {
  const auto nul = all.find('\0');
  if (nul == std::string::npos) return {all, std::string()};
  return {all.substr(0, nul), all.substr(nul + 1)};
}

// Feeds one saved input to its parser; true when it was refused, with the reason in *error.
using Parser = std::function<bool(const std::string& bytes, std::string* error)>;

std::map<std::string, Parser> parsers() {
  std::map<std::string, Parser> p;
  p["pcd"] = [](const std::string& bytes, std::string* error) {
    return bath::parsePcdDepth(bytes, "input.pcd", error) == nullptr;
  };
  p["lzf"] = [](const std::string& bytes, std::string* error) {
    // First 4 bytes: the claimed size; then the stream (as pcd_fuzz feeds the decoder).
    if (bytes.size() < 4) return false;
    std::uint32_t expected = 0;
    std::memcpy(&expected, bytes.data(), 4);
    std::vector<std::uint8_t> out;
    const auto* in = reinterpret_cast<const std::uint8_t*>(bytes.data()) + 4;
    const bool ok = bath::lzfDecompress(in, bytes.size() - 4, expected, &out);
    if (!ok) *error = "corrupt LZF stream";
    return !ok;
  };
  // The two-file readers: the text on its own (at a real frame's size) and the whole frame, as the
  // fuzz targets feed them; both must refuse.
  p["grabber"] = [](const std::string& bytes, std::string* error) {
    const auto [xml, tiff] = splitAtNul(bytes);
    bath::Intrinsics k;
    double z_factor = 0.0;
    std::string frame_error;
    const bool xml_refused = !bath::parseGrabberXml(xml, "input.xml", 640, 480, &k, &z_factor, error);
    return xml_refused && bath::decodeGrabberFrame(tiff, "input_depth.tiff", xml, "input.xml", &frame_error) == nullptr;
  };
  p["png"] = [](const std::string& bytes, std::string* error) {
    const auto [calibration, png] = splitAtNul(bytes);
    bath::Intrinsics k;
    double scale = 0.0;
    std::string frame_error;
    const bool calibration_refused =
        !bath::parseFileStorageCalibration(calibration, "input_camera.xml", 640, 480, &k, &scale, error);
    return calibration_refused &&
           bath::decodePngDepthFrame(png, "input_depth.png", calibration, "input_camera.xml", &frame_error) == nullptr;
  };
  p["recording"] = [](const std::string& bytes, std::string* error) {
    return bath::RecordingSequence::parseManifest(bytes, "/nonexistent-recording", error) == nullptr;
  };
  p["routine"] = [](const std::string& bytes, std::string* error) {
    return !bath::parseRoutineJson(bytes, "input.json", error);
  };
  p["dmp"] = [](const std::string& bytes, std::string* error) { return !bath::dmpFromJson(bytes, error); };
#if BATH_HAVE_DDS
  p["dds_pose"] = [](const std::string& bytes, std::string* error) {
    return !bath::decodeExecutedPose(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), error);
  };
#endif
  return p;
}

std::vector<fs::path> savedInputs() {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kDir, ec))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, EverySavedInputNamesAKnownParser) {
  const auto known = parsers();
  const auto files = savedInputs();
  ASSERT_FALSE(files.empty()) << kDir << " holds no saved inputs";
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    const std::string parser = name.substr(0, name.find('-'));
#if !BATH_HAVE_DDS
    if (parser == "dds_pose") continue;
#endif
    EXPECT_TRUE(known.count(parser)) << name << ": no parser called \"" << parser << "\"";
  }
}

TEST(FuzzRegressions, EverySavedInputIsRefusedWithAOneLineErrorWithinASecond) {
  const auto known = parsers();
  int checked = 0;
  for (const auto& f : savedInputs()) {
    const std::string name = f.filename().string();
    const auto it = known.find(name.substr(0, name.find('-')));
    if (it == known.end()) continue;
    const std::string bytes = readBytes(f);
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    const bool refused = it->second(bytes, &error);
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(refused) << name << " was accepted";
    EXPECT_FALSE(error.empty()) << name << ": refused without a reason";
    EXPECT_EQ(error.find('\n'), std::string::npos) << name << ": error is not one line: " << error;
    // Sanitized Debug builds are slower, but a refusal never needs more than a glance at the header.
    EXPECT_LT(took_s, 1.0) << name << " took " << took_s << " s to refuse";
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(FuzzRegressions, PcdRefusalsSayWhatIsWrongWithTheHeader) {
  std::string error;
  EXPECT_EQ(bath::parsePcdDepth(readBytes(kDir / "pcd-header-claims-8192x8192-without-data.pcd"), "a.pcd", &error),
            nullptr);
  EXPECT_NE(error.find("a.pcd: truncated"), std::string::npos) << error;
  EXPECT_EQ(bath::parsePcdDepth(readBytes(kDir / "pcd-field-sizes-overflow-point-step.pcd"), "b.pcd", &error),
            nullptr);
  EXPECT_NE(error.find("b.pcd: implausible SIZE or COUNT"), std::string::npos) << error;
}

TEST(FuzzRegressions, CalibrationWithAHugeMatrixIsRefusedBeforeOpenCvAllocatesIt) {
  const auto [calibration, png] = splitAtNul(readBytes(kDir / "png-camera-matrix-rows-ask-for-gigabytes.bin"));
  bath::Intrinsics k;
  double scale = 0.0;
  std::string error;
  EXPECT_FALSE(bath::parseFileStorageCalibration(calibration, "c.yml", 640, 480, &k, &scale, &error));
  EXPECT_EQ(error, "c.yml: the intrinsic matrix \"K\" is not a 3x3 opencv-matrix");
}

TEST(FuzzRegressions, CalibrationCutShortInsideTheXmlDeclarationIsRefusedByTheOwnReader) {
  const auto [calibration, png] =
      splitAtNul(readBytes(kDir / "png-xml-declaration-cut-short-null-read-in-opencv.bin"));
  bath::Intrinsics k;
  double scale = 0.0;
  std::string error;
  EXPECT_FALSE(bath::parseFileStorageCalibration(calibration, "d.xml", 640, 480, &k, &scale, &error));
  EXPECT_EQ(error, "d.xml:1: unterminated <?...?> declaration");
}

TEST(FuzzRegressions, PngWithAChunkClaimingHundredsOfMegabytesIsRefusedBeforeLibpngReadsIt) {
  const auto [calibration, png] = splitAtNul(readBytes(kDir / "png-text-chunk-claims-872-MB-libpng-spins.bin"));
  std::string error;
  EXPECT_EQ(bath::decodePngDepthFrame(png, "e.png", calibration, "e.xml", &error), nullptr);
  EXPECT_EQ(error, "e.png: truncated or corrupt PNG image (a chunk runs past the end)");
}

TEST(FuzzRegressions, RecordingWithBackwardsFrameTimesNamesTheLine) {
  std::string error;
  EXPECT_EQ(bath::RecordingSequence::parseManifest(readBytes(kDir / "recording-times-overflow-int64.txt"), "/rec",
                                                   &error),
            nullptr);
  EXPECT_NE(error.find("manifest.txt:9: frame time is negative or goes backwards"), std::string::npos) << error;
}

}  // namespace
