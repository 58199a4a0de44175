// Readers and writers of recorded depth: PCL ImageGrabber TIFF, PNG + FileStorage, PCD, own format.
#include "camera_test_support.h"

#include "devices/frame_sequence.h"
#include "devices/image_grabber_sequence.h"
#include "devices/lzf.h"
#include "devices/pcd_file.h"
#include "devices/pcd_sequence.h"
#include "devices/png_depth_sequence.h"
#include "devices/recording_sequence.h"
#include "devices/recording_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using namespace bath;
using bath::test::scratchDir;
using bath::test::sharedData;

namespace {

struct DepthStats {
  double valid_fraction = 0;
  double median_m = 0;
  double min_m = 0;
  double max_m = 0;
  double p05_m = 0;  // 5th percentile: the nearest surfaces
};

DepthStats statsOf(const DepthFrame& f) {
  std::vector<float> v;
  for (float z : f.depth_m)
    if (std::isfinite(z)) v.push_back(z);
  DepthStats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.valid_fraction = static_cast<double>(v.size()) / f.depth_m.size();
  s.median_m = v[v.size() / 2];
  s.min_m = v.front();
  s.max_m = v.back();
  s.p05_m = v[v.size() / 20];
  return s;
}

bool bitwiseEqual(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST(CameraReaders, image_grabber_reads_every_pcl_boxes_frame_with_its_intrinsics) {
  std::string error;
  auto seq = ImageGrabberSequence::open(sharedData("pcl_grabber_boxes"), &error);
  ASSERT_TRUE(seq) << error;
  ASSERT_EQ(seq->size(), 3u);
  for (std::size_t i = 0; i < seq->size(); ++i) {
    auto f = seq->read(i, &error);
    ASSERT_TRUE(f) << error;
    EXPECT_EQ(f->width(), 640);
    EXPECT_EQ(f->height(), 480);
    EXPECT_DOUBLE_EQ(f->intrinsics.fx, 525.0);
    EXPECT_DOUBLE_EQ(f->intrinsics.fy, 525.0);
    EXPECT_DOUBLE_EQ(f->intrinsics.cx, 320.0);
    EXPECT_DOUBLE_EQ(f->intrinsics.cy, 240.0);
    const DepthStats s = statsOf(*f);
    EXPECT_GT(s.valid_fraction, 0.5);
    EXPECT_GT(s.min_m, 0.3);
    EXPECT_LT(s.max_m, 10.0);
    EXPECT_GT(s.median_m, 0.5);
    EXPECT_LT(s.median_m, 3.0);
  }
  // The file names carry the capture times: about a quarter of a second apart.
  ASSERT_TRUE(seq->recordedTime_s(2));
  EXPECT_NEAR(*seq->recordedTime_s(1), 0.254471, 1e-4);
  EXPECT_NEAR(*seq->recordedTime_s(2), 0.518183, 1e-4);
}

TEST(CameraReaders, pcd_reader_reads_every_shared_pcd_and_recovers_kinect_v1_intrinsics) {
  // Expected range of the nearest surfaces (5th percentile of depth) in each file.
  const std::vector<std::pair<std::string, std::pair<double, double>>> files = {
      {"pcl_grabber_boxes/frame_20121214T142255.814212.pcd", {0.5, 1.5}},
      {"pcl_people/five_people.pcd", {1.0, 2.5}},
      {"pcl_people/tutorials_template_alignment_person.pcd", {0.6, 1.1}},
  };
  for (const auto& [rel, range] : files) {
    std::string error;
    auto f = readPcdDepth(sharedData(rel), &error);
    ASSERT_TRUE(f) << error;
    EXPECT_EQ(f->width(), 640) << rel;
    EXPECT_EQ(f->height(), 480) << rel;
    EXPECT_NEAR(f->intrinsics.fx, 525.0, 5.0) << rel;
    EXPECT_NEAR(f->intrinsics.fy, 525.0, 5.0) << rel;
    EXPECT_NEAR(f->intrinsics.cx, 320.0, 3.0) << rel;
    EXPECT_NEAR(f->intrinsics.cy, 240.0, 3.0) << rel;
    const DepthStats s = statsOf(*f);
    EXPECT_GT(s.valid_fraction, 0.05) << rel;
    std::cout << rel << ": 5th percentile " << s.p05_m << " m, median " << s.median_m << " m\n";
    EXPECT_GT(s.p05_m, range.first) << rel;
    EXPECT_LT(s.p05_m, range.second) << rel;
    EXPECT_LT(s.max_m, 10.0) << rel;
  }
}

TEST(CameraReaders, pcd_of_the_first_boxes_frame_matches_its_tiff) {
  std::string error;
  auto pcd = readPcdDepth(sharedData("pcl_grabber_boxes/frame_20121214T142255.814212.pcd"), &error);
  ASSERT_TRUE(pcd) << error;
  auto seq = ImageGrabberSequence::open(sharedData("pcl_grabber_boxes"), &error);
  ASSERT_TRUE(seq) << error;
  auto tiff = seq->read(0, &error);
  ASSERT_TRUE(tiff) << error;
  std::size_t both = 0, agree = 0;
  for (std::size_t i = 0; i < pcd->depth_m.size(); ++i) {
    if (!std::isfinite(pcd->depth_m[i]) || !std::isfinite(tiff->depth_m[i])) continue;
    ++both;
    if (std::abs(pcd->depth_m[i] - tiff->depth_m[i]) < 1e-4f) ++agree;
  }
  ASSERT_GT(both, 100000u);
  EXPECT_GT(static_cast<double>(agree) / both, 0.99);
}

TEST(CameraReaders, lzf_round_trips_repetitive_and_random_data) {
  std::vector<std::uint8_t> data(100000);
  std::mt19937 rng(3);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = i < 50000 ? static_cast<std::uint8_t>(i % 13) : static_cast<std::uint8_t>(rng());
  const auto packed = lzfCompress(data.data(), data.size());
  EXPECT_LT(packed.size(), data.size());
  std::vector<std::uint8_t> back;
  ASSERT_TRUE(lzfDecompress(packed.data(), packed.size(), data.size(), &back));
  EXPECT_EQ(back, data);
  // A stream cut short, or a wrong expected size, is refused rather than read past its end.
  EXPECT_FALSE(lzfDecompress(packed.data(), packed.size() / 2, data.size(), &back));
  EXPECT_FALSE(lzfDecompress(packed.data(), packed.size(), data.size() + 1, &back));
  const std::uint8_t bad_reference[] = {0x20, 0x10};  // a back-reference before the first byte
  EXPECT_FALSE(lzfDecompress(bad_reference, 2, 3, &back));
}

TEST(CameraReaders, pcd_written_in_every_encoding_reads_back_the_same_depth) {
  const auto dir = scratchDir("pcd_roundtrip");
  const DepthFrame f = bath::test::syntheticFrame(4);
  for (auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const std::string path = (dir / ("f" + std::to_string(static_cast<int>(enc)) + ".pcd")).string();
    std::string error;
    ASSERT_TRUE(writePcdDepth(path, f, enc, &error)) << error;
    auto back = readPcdDepth(path, &error);
    ASSERT_TRUE(back) << error;
    EXPECT_TRUE(bitwiseEqual(back->depth_m, f.depth_m)) << path;
    EXPECT_NEAR(back->intrinsics.fx, f.intrinsics.fx, 1e-3);
    EXPECT_NEAR(back->intrinsics.cy, f.intrinsics.cy, 1e-3);
  }
}

TEST(CameraReaders, png_sequence_with_per_frame_calibration_round_trips_to_the_millimetre) {
  const auto dir = scratchDir("png_roundtrip");
  std::string error;
  const DepthFrame a = bath::test::syntheticFrame(0), b = bath::test::syntheticFrame(1);
  ASSERT_TRUE(PngDepthSequence::writeFrame(dir.string(), "0001", a, &error)) << error;
  ASSERT_TRUE(PngDepthSequence::writeFrame(dir.string(), "0002", b, &error)) << error;
  // A colour image beside them is not taken for depth.
  std::ofstream(dir / "0001_rgb.png") << "not a depth image";
  auto seq = openSequence(dir.string(), &error);
  ASSERT_TRUE(seq) << error;
  ASSERT_EQ(seq->size(), 2u);
  auto back = seq->read(1, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_DOUBLE_EQ(back->intrinsics.fx, 365.0);
  EXPECT_DOUBLE_EQ(back->intrinsics.cx, 256.0);
  for (std::size_t i = 0; i < b.depth_m.size(); ++i) {
    if (std::isfinite(b.depth_m[i])) ASSERT_NEAR(back->depth_m[i], b.depth_m[i], 0.0005 + 1e-6) << i;
    else ASSERT_TRUE(std::isnan(back->depth_m[i])) << i;
  }
}

TEST(CameraReaders, png_sequence_reads_one_yaml_calibration_for_the_folder_under_K) {
  const auto dir = scratchDir("png_yaml");
  std::string error;
  DepthFrame f = bath::test::syntheticFrame(2, Intrinsics::kinectV1());
  ASSERT_TRUE(PngDepthSequence::writeFrame(dir.string(), "a", f, &error)) << error;
  fs::remove(dir / "a_camera.xml");
  std::ofstream(dir / "calibration.yml") << "%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                                            "   data: [ 520., 0., 319.5, 0., 521., 239.5, 0., 0., 1. ]\n";
  auto seq = openSequence(dir.string(), &error);
  ASSERT_TRUE(seq) << error;
  EXPECT_DOUBLE_EQ(seq->intrinsics().fx, 520.0);
  EXPECT_DOUBLE_EQ(seq->intrinsics().fy, 521.0);
  EXPECT_DOUBLE_EQ(seq->intrinsics().cy, 239.5);
  EXPECT_EQ(seq->intrinsics().width, 640);
}

TEST(CameraReaders, image_grabber_writer_output_reads_back_with_its_intrinsics_and_times) {
  const auto dir = scratchDir("grabber_roundtrip");
  std::string error;
  const DepthFrame f = bath::test::syntheticFrame(0, Intrinsics::kinectV1());
  ASSERT_TRUE(ImageGrabberSequence::writeFrame(dir.string(), f, 0.0, &error)) << error;
  ASSERT_TRUE(ImageGrabberSequence::writeFrame(dir.string(), f, 0.5, &error)) << error;
  auto seq = openSequence(dir.string(), &error);
  ASSERT_TRUE(seq) << error;
  ASSERT_EQ(seq->size(), 2u);
  EXPECT_NEAR(*seq->recordedTime_s(1), 0.5, 1e-6);
  auto back = seq->read(0, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_DOUBLE_EQ(back->intrinsics.fx, 525.0);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < f.depth_m.size(); ++i)
    if (std::isfinite(f.depth_m[i])) {
      ++valid;
      ASSERT_NEAR(back->depth_m[i], f.depth_m[i], 0.0005 + 1e-6);
    }
  EXPECT_GT(valid, 200000u);
}

TEST(CameraReaders, a_written_then_read_recording_is_identical) {
  const auto dir = scratchDir("own_roundtrip");
  std::string error;
  std::vector<DepthFrame> frames;
  const auto t0 = Clock::now();
  for (int i = 0; i < 4; ++i) {
    DepthFrame f = bath::test::syntheticFrame(10 + static_cast<std::uint64_t>(i));
    f.stamp = t0 + std::chrono::milliseconds(33 * i);
    auto truth = std::make_shared<FrameTruth>();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(0.01 * i, -0.02, 1.0);
    truth->object_pose = pose;
    f.truth = truth;
    frames.push_back(std::move(f));
  }
  {
    auto writer = RecordingWriter::create((dir / "rec").string(), "synthetic plane", &error);
    ASSERT_TRUE(writer) << error;
    for (const auto& f : frames) ASSERT_TRUE(writer->write(f, &error)) << error;
    ASSERT_TRUE(writer->finish(2, &error)) << error;
  }
  auto seq = RecordingSequence::open((dir / "rec").string(), &error);
  ASSERT_TRUE(seq) << error;
  EXPECT_TRUE(seq->complete());
  EXPECT_EQ(seq->droppedFrames(), 2u);
  EXPECT_EQ(seq->sourceDescription(), "synthetic plane");
  ASSERT_EQ(seq->size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    auto back = seq->read(i, &error);
    ASSERT_TRUE(back) << error;
    EXPECT_TRUE(bitwiseEqual(back->depth_m, frames[i].depth_m)) << i;
    EXPECT_EQ(back->sequence, frames[i].sequence);
    EXPECT_EQ(back->intrinsics.width, frames[i].intrinsics.width);
    EXPECT_EQ(back->intrinsics.fx, frames[i].intrinsics.fx);
    EXPECT_EQ(back->intrinsics.cy, frames[i].intrinsics.cy);
    EXPECT_NEAR(*seq->recordedTime_s(i), 0.033 * static_cast<double>(i), 1e-9);
    ASSERT_TRUE(back->truth && back->truth->object_pose);
    EXPECT_TRUE(back->truth->object_pose->isApprox(*frames[i].truth->object_pose, 1e-12));
  }
}

TEST(CameraReaders, a_missing_folder_is_reported_by_name) {
  std::string error;
  EXPECT_FALSE(openSequence("/nonexistent/recording", &error));
  EXPECT_NE(error.find("/nonexistent/recording"), std::string::npos) << error;
  const auto empty = scratchDir("empty_folder");
  EXPECT_FALSE(openSequence(empty.string(), &error));
  EXPECT_NE(error.find(empty.string()), std::string::npos) << error;
}

TEST(CameraReaders, a_truncated_tiff_is_reported_by_name) {
  const auto dir = scratchDir("truncated_tiff");
  const std::string name = "frame_20121214T142255.814212";
  fs::copy_file(sharedData("pcl_grabber_boxes/" + name + ".xml"), dir / (name + ".xml"));
  bath::test::truncatedCopy(sharedData("pcl_grabber_boxes/" + name + "_depth.tiff"), dir / (name + "_depth.tiff"), 20000);
  std::string error;
  EXPECT_FALSE(openSequence(dir.string(), &error));
  EXPECT_NE(error.find(name + "_depth.tiff"), std::string::npos) << error;
}

TEST(CameraReaders, a_truncated_png_is_reported_by_name) {
  const auto dir = scratchDir("truncated_png");
  std::string error;
  ASSERT_TRUE(PngDepthSequence::writeFrame(dir.string(), "x", bath::test::syntheticFrame(0), &error)) << error;
  const fs::path png = dir / "x_depth.png";
  const auto full = fs::file_size(png);
  bath::test::truncatedCopy(png.string(), dir / "cut.bin", full / 3);
  fs::rename(dir / "cut.bin", png);
  EXPECT_FALSE(openSequence(dir.string(), &error));
  EXPECT_NE(error.find("x_depth.png"), std::string::npos) << error;
}

TEST(CameraReaders, a_truncated_pcd_is_reported_by_name_in_every_encoding) {
  const auto dir = scratchDir("truncated_pcd");
  std::string error;
  // The real binary_compressed file cut in half.
  const auto cut = dir / "cut.pcd";
  bath::test::truncatedCopy(sharedData("pcl_people/five_people.pcd"), cut, 1000000);
  EXPECT_FALSE(readPcdDepth(cut.string(), &error));
  EXPECT_NE(error.find("cut.pcd"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  for (auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary}) {
    const auto full = dir / "full.pcd";
    ASSERT_TRUE(writePcdDepth(full.string(), bath::test::syntheticFrame(0), enc, &error)) << error;
    const auto part = dir / ("part" + std::to_string(static_cast<int>(enc)) + ".pcd");
    bath::test::truncatedCopy(full.string(), part, fs::file_size(full) / 2);
    EXPECT_FALSE(readPcdDepth(part.string(), &error));
    EXPECT_NE(error.find(part.filename().string()), std::string::npos) << error;
  }
}

TEST(CameraReaders, an_intrinsics_file_without_a_matrix_is_reported_by_name) {
  const auto dir = scratchDir("no_matrix");
  std::string error;
  ASSERT_TRUE(PngDepthSequence::writeFrame(dir.string(), "f", bath::test::syntheticFrame(0), &error)) << error;
  std::ofstream(dir / "f_camera.xml") << "<?xml version=\"1.0\"?>\n<opencv_storage>\n<distortion>0</distortion>\n</opencv_storage>\n";
  EXPECT_FALSE(openSequence(dir.string(), &error));
  EXPECT_NE(error.find("f_camera.xml"), std::string::npos) << error;
  EXPECT_NE(error.find("no intrinsic matrix"), std::string::npos) << error;
  // The ImageGrabber XML without focal lengths, likewise.
  const auto gdir = scratchDir("no_focal");
  fs::copy_file(sharedData("pcl_grabber_boxes/frame_20121214T142255.814212_depth.tiff"),
                gdir / "frame_20121214T142255.814212_depth.tiff");
  std::ofstream(gdir / "frame_20121214T142255.814212.xml") << "<?xml version=\"1.0\"?>\n<depth></depth>\n";
  EXPECT_FALSE(openSequence(gdir.string(), &error));
  EXPECT_NE(error.find("frame_20121214T142255.814212.xml"), std::string::npos) << error;
}

TEST(CameraReaders, a_frame_of_all_zeros_or_all_nan_is_refused_by_name) {
  const auto dir = scratchDir("all_zero");
  std::string error;
  DepthFrame zero = bath::test::syntheticFrame(0);
  std::fill(zero.depth_m.begin(), zero.depth_m.end(), 0.0f);
  ASSERT_TRUE(PngDepthSequence::writeFrame(dir.string(), "z", zero, &error)) << error;
  EXPECT_FALSE(openSequence(dir.string(), &error));
  EXPECT_NE(error.find("z_depth.png"), std::string::npos) << error;
  EXPECT_NE(error.find("no depth"), std::string::npos) << error;

  const auto rec = scratchDir("all_nan");
  DepthFrame nan = bath::test::syntheticFrame(0);
  std::fill(nan.depth_m.begin(), nan.depth_m.end(), DepthFrame::kNoReturn);
  {
    auto writer = RecordingWriter::create(rec.string(), "nan", &error);
    ASSERT_TRUE(writer) << error;
    ASSERT_TRUE(writer->write(nan, &error)) << error;
  }
  auto seq = openSequence(rec.string(), &error);
  ASSERT_TRUE(seq) << error;
  EXPECT_FALSE(seq->read(0, &error));
  EXPECT_NE(error.find("depth_000000.f32"), std::string::npos) << error;
}

TEST(CameraReaders, a_truncated_recording_frame_is_reported_by_name) {
  const auto dir = scratchDir("cut_recording");
  std::string error;
  {
    auto writer = RecordingWriter::create(dir.string(), "cut", &error);
    ASSERT_TRUE(writer) << error;
    ASSERT_TRUE(writer->write(bath::test::syntheticFrame(0), &error)) << error;
  }
  fs::resize_file(dir / "depth_000000.f32", 1000);
  auto seq = openSequence(dir.string(), &error);
  ASSERT_TRUE(seq) << error;
  EXPECT_FALSE(seq->read(0, &error));
  EXPECT_NE(error.find("depth_000000.f32"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
}

TEST(CameraReaders, corrupted_pcd_and_recording_files_give_errors_never_crashes) {
  const auto dir = scratchDir("corrupt");
  std::ifstream in(sharedData("pcl_grabber_boxes/frame_20121214T142255.814212.pcd"), std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(original.size(), 100000u);
  std::mt19937 rng(11);
  int refused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::string bytes = original;
    // Flip a few bytes, in the header for some trials and in the compressed data for others.
    const std::size_t span = trial % 2 ? 400 : bytes.size();
    for (int k = 0; k < 4; ++k) bytes[rng() % span] = static_cast<char>(rng());
    const auto path = dir / "c.pcd";
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::string error;
    auto f = readPcdDepth(path.string(), &error);
    if (!f) {
      ++refused;
      EXPECT_NE(error.find("c.pcd"), std::string::npos) << error;
    } else {
      EXPECT_EQ(f->depth_m.size(), static_cast<std::size_t>(f->width()) * f->height());
    }
  }
  EXPECT_GT(refused, 0);
  // A manifest with garbage lines is refused with its line number.
  const auto rec = scratchDir("corrupt_manifest");
  std::ofstream(rec / "manifest.txt") << "bathassist-recording 1\nwidth 512\nheight x\n";
  std::string error;
  EXPECT_FALSE(openSequence(rec.string(), &error));
  EXPECT_NE(error.find("manifest.txt:3"), std::string::npos) << error;
}
