// The own reader of OpenCV FileStorage calibrations (devices/filestorage_calibration.h): the XML
// and YAML layouts OpenCV writes, and malformed files refused by name with a one-line reason.
#include "devices/filestorage_calibration.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <string>

using namespace bath;

namespace {

struct Result {
  bool ok = false;
  Intrinsics k;
  double scale = 0.0;
  std::string error;
};

Result parse(const std::string& text) {
  Result r;
  r.ok = parseFileStorageCalibration(text, "cal.xml", 640, 480, &r.k, &r.scale, &r.error);
  return r;
}

// What OpenCV's own writer makes of a matrix and a scale, in the given format (".xml", ".yml").
std::string writtenByOpenCv(const char* format, double fx, double scale) {
  cv::FileStorage out(std::string("mem") + format, cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  cv::Mat m = (cv::Mat_<double>(3, 3) << fx, 0, 319.5, 0, fx + 1, 239.25, 0, 0, 1);
  out << "camera_matrix" << m << "depth_scale" << scale;
  return out.releaseAndGetString();
}

const char* const kYaml =
    "%YAML:1.0\n---\n"
    "image_width: 640\n"
    "K: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 520., 0., 319.5, 0., 521., 239.5, 0., 0., 1. ]\n";

}  // namespace

TEST(FileStorageCalibration, reads_the_xml_and_yaml_that_opencv_writes) {
  for (const char* format : {".xml", ".yml"}) {
    const Result r = parse(writtenByOpenCv(format, 365.125, 0.00025));
    ASSERT_TRUE(r.ok) << format << ": " << r.error;
    EXPECT_DOUBLE_EQ(r.k.fx, 365.125) << format;
    EXPECT_DOUBLE_EQ(r.k.fy, 366.125) << format;
    EXPECT_DOUBLE_EQ(r.k.cx, 319.5) << format;
    EXPECT_DOUBLE_EQ(r.k.cy, 239.25) << format;
    EXPECT_EQ(r.k.width, 640);
    EXPECT_EQ(r.k.height, 480);
    EXPECT_DOUBLE_EQ(r.scale, 0.00025) << format;
  }
}

TEST(FileStorageCalibration, yaml_with_other_keys_comments_crlf_and_data_over_several_lines) {
  const std::string text =
      "%YAML:1.0\r\n---\r\n# from the camera vendor\r\nserial: \"A1 # not a comment\"\r\n"
      "distortion: !!opencv-matrix\r\n   rows: 1\r\n   cols: 5\r\n   dt: d\r\n   data: [ 0., 0., 0., 0., 0. ]\r\n"
      "names:\r\n  - depth\r\n  - colour\r\n"
      "cameraMatrix: !!opencv-matrix  # the depth camera\r\n   rows: 3\r\n   cols: 3\r\n   dt: f\r\n"
      "   data: [ 5.2e+02, 0., 3.195e+02,\r\n       0., 521., 2.395e+02, 0., 0., 1. ]\r\n"
      "depth_scale: 1.0e-04\r\n";
  const Result r = parse(text);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.k.fx, 520.0);
  EXPECT_DOUBLE_EQ(r.k.fy, 521.0);
  EXPECT_DOUBLE_EQ(r.k.cx, 319.5);
  EXPECT_DOUBLE_EQ(r.k.cy, 239.5);
  EXPECT_DOUBLE_EQ(r.scale, 1e-4);
}

TEST(FileStorageCalibration, xml_with_comments_nested_nodes_and_the_default_depth_scale) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<!-- calibrated 2026-11-02 -->\n<opencv_storage>\n"
      "<serial>A1</serial>\n<sizes>\n  <_>640 480</_></sizes>\n"
      "<intrinsic type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>i</dt>\n"
      "  <data>\n    500 0 320 0 500 240 0 0 1</data></intrinsic>\n</opencv_storage>\n";
  const Result r = parse(text);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.k.fx, 500.0);
  EXPECT_DOUBLE_EQ(r.k.cy, 240.0);
  EXPECT_DOUBLE_EQ(r.scale, 0.001);
}

TEST(FileStorageCalibration, camera_matrix_is_preferred_over_the_other_names) {
  const std::string text = std::string(kYaml) +
                           "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                           "   data: [ 600., 0., 300., 0., 600., 200., 0., 0., 1. ]\n";
  const Result r = parse(text);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.k.fx, 600.0);
}

TEST(FileStorageCalibration, malformed_files_are_refused_with_a_named_one_line_reason) {
  const std::string good_xml = writtenByOpenCv(".xml", 365.0, 0.001);
  const std::string yaml = kYaml;
  auto replaced = [](std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
  };
  const struct {
    std::string text;
    std::string error;
  } cases[] = {
      {"", "cal.xml: not an OpenCV FileStorage calibration (expected XML <opencv_storage> or %YAML:1.0)"},
      {"{\"K\": {\"rows\": 3}}",
       "cal.xml: not an OpenCV FileStorage calibration (expected XML <opencv_storage> or %YAML:1.0)"},
      // The input that crashed OpenCV 4.6's reader (tests/data/fuzz-regressions/png-xml-*).
      {"<?xml version=", "cal.xml:1: unterminated <?...?> declaration"},
      {good_xml.substr(0, good_xml.size() / 2), "cal.xml:8: the file ends inside <data>"},
      {"<?xml version=\"1.0\"?>\n<storage>\n</storage>\n",
       "cal.xml:2: the root element is <storage>, expected <opencv_storage>"},
      {"<opencv_storage><K type_id=\"opencv-matrix\"><rows>3</cols></K></opencv_storage>",
       "cal.xml:1: </cols> closes <rows>"},
      {std::string(40, '<'), "cal.xml:1: expected an element or attribute name"},
      {"<opencv_storage></opencv_storage>", "cal.xml: no intrinsic matrix (camera_matrix, K or intrinsic)"},
      {replaced(yaml, "rows: 3", "rows: 4"), "cal.xml: the intrinsic matrix \"K\" is not a 3x3 opencv-matrix"},
      {replaced(yaml, "rows: 3", "rows: 99999999999999999999"),
       "cal.xml: the intrinsic matrix \"K\" is not a 3x3 opencv-matrix"},
      {replaced(yaml, "K: !!opencv-matrix", "K:"), "cal.xml: the intrinsic matrix \"K\" is not a 3x3 opencv-matrix"},
      {replaced(yaml, "dt: d", "dt: 3d"),
       "cal.xml: the intrinsic matrix \"K\" has element type \"3d\", expected one of u c w s i f d"},
      {replaced(yaml, " 0., 0., 1. ]", " 0., 1. ]"), "cal.xml: the intrinsic matrix \"K\" has 8 values, expected 9"},
      {replaced(yaml, " 0., 0., 1. ]", " 0., 0., 1., 1. ]"),
       "cal.xml: the intrinsic matrix \"K\" has more than 9 values, expected 9"},
      {replaced(yaml, "521.", "5\xff" "21"), "cal.xml: the intrinsic matrix \"K\": \"5?21\" is not a finite number"},
      {replaced(yaml, "521.", ".Inf"), "cal.xml: the intrinsic matrix \"K\": \".Inf\" is not a finite number"},
      {replaced(yaml, "521.", "1e999"), "cal.xml: the intrinsic matrix \"K\": \"1e999\" is not a finite number"},
      {replaced(yaml, "520.", "-520."), "cal.xml: implausible intrinsic matrix"},
      {replaced(yaml, "0., 0., 1. ]\n", "0., 0., 1.\n"), "cal.xml:8: the file ends inside a [ ] or { } list"},
      {replaced(yaml, "   rows", "\trows"), "cal.xml:5: a tab in the indentation"},
      {replaced(yaml, "   cols: 3", "   rows: 3"), "cal.xml:6: the field \"rows\" appears twice in K"},
      {replaced(yaml, "   cols: 3", "      cols: 3"), "cal.xml:6: unexpected indentation inside the opencv-matrix K"},
      {yaml + "depth_scale: -0.001\n", "cal.xml: depth_scale is not a positive number"},
      {yaml + "depth_scale: metres\n", "cal.xml: depth_scale is not a positive number"},
      {"%YAML:1.0\n  K: 1\n", "cal.xml:2: an indented line before the first key"},
      {std::string(kMaxCalibrationBytes + 1, ' '), "cal.xml: calibration file larger than 1 MiB"},
  };
  for (const auto& c : cases) {
    const Result r = parse(c.text);
    EXPECT_FALSE(r.ok) << c.error;
    EXPECT_EQ(r.error, c.error);
  }
}

TEST(FileStorageCalibration, every_cut_of_a_valid_file_is_refused_or_read_never_crashes) {
  for (const std::string& text : {writtenByOpenCv(".xml", 365.0, 0.001), writtenByOpenCv(".yml", 365.0, 0.001)}) {
    for (std::size_t n = 0; n < text.size(); ++n) {
      const Result r = parse(text.substr(0, n));
      if (r.ok) {
        EXPECT_DOUBLE_EQ(r.k.fx, 365.0) << n;
      } else {
        EXPECT_EQ(r.error.rfind("cal.xml:", 0), 0u) << r.error;
        EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
      }
    }
  }
}
