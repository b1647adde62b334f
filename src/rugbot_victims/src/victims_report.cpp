// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/victims_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace rugbot_victims {

namespace fs = std::filesystem;

namespace {
/** Robot cameras are small (160 x 120 here): enlarged without smoothing to at least 480 wide, for reading. */
cv::Mat forReading(const cv::Mat& image) {
  if (image.cols >= 480) return image;
  const int k = (480 + image.cols - 1) / image.cols;
  cv::Mat big;
  cv::resize(image, big, cv::Size(image.cols * k, image.rows * k), 0, 0, cv::INTER_NEAREST);
  return big;
}
}  // namespace

VictimsReport::VictimsReport(const std::string& directory, const std::string& map_frame)
    : directory_(directory), map_frame_(map_frame) {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec || !fs::is_directory(directory_))
    throw std::runtime_error("cannot create the victims report directory " + directory_ + ": " + ec.message());
}

void VictimsReport::write(const std::vector<Victim>& victims) const {
  static const char* kStates[] = {"pending", "confirmed", "discarded"};
  const fs::path file = fs::path(directory_) / "victims.md", tmp = fs::path(directory_) / ".victims.md.tmp";
  {
    std::ofstream out(tmp);
    out << "# Victims\n\nPositions in the `" << map_frame_ << "` frame [m]; evidence per sensor in [0, 1]; times in s.\n\n";
    out << "| # | state | x | y | z | motion | thermal | CO2 | detections | temperature [deg C] | first seen | last seen | images |\n";
    out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    char row[512];
    for (const Victim& v : victims) {
      std::string images;
      for (const auto& [id, name] : images_)
        if (id == v.id) images += (images.empty() ? "" : ", ") + ("[" + name + "](" + name + ")");
      std::snprintf(row, sizeof(row), "| %u | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %u | %s | %.1f | %.1f | ", v.id,
                    kStates[static_cast<int>(v.state)], v.x, v.y, v.z, v.evidence[0], v.evidence[1], v.evidence[2],
                    v.detections, std::isnan(v.temperature) ? "-" : std::to_string(v.temperature).substr(0, 4).c_str(),
                    v.first_seen, v.last_seen);
      out << row << images << " |\n";
    }
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

std::string VictimsReport::saveCamera(std::uint32_t id, const cv::Mat& image) {
  const std::string name = "victim_" + std::to_string(id) + "_camera.png";
  if (image.empty() || !cv::imwrite((fs::path(directory_) / name).string(), forReading(image))) return "";
  images_.emplace_back(id, name);
  return name;
}

std::string VictimsReport::saveThermal(std::uint32_t id, const cv::Mat& celsius) {
  if (celsius.empty() || celsius.type() != CV_32FC1) return "";
  cv::Mat grey, colour;
  celsius.convertTo(grey, CV_8U, 255.0 / 30.0, -15.0 * 255.0 / 30.0);  // 15 deg C -> 0, 45 -> 255
  cv::applyColorMap(grey, colour, cv::COLORMAP_INFERNO);
  const std::string name = "victim_" + std::to_string(id) + "_thermal.png";
  if (!cv::imwrite((fs::path(directory_) / name).string(), forReading(colour))) return "";
  images_.emplace_back(id, name);
  return name;
}

}  // namespace rugbot_victims
