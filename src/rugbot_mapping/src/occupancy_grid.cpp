// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rugbot_common/grid_line.h"

namespace rugbot_mapping {

namespace {
float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }
}  // namespace

void GridParams::validate() const {
  if (!(resolution > 0.0)) throw std::invalid_argument("grid: resolution must be > 0");
  if (!(hit > 0.5 && hit < 1.0 && miss > 0.0 && miss < 0.5)) throw std::invalid_argument("grid: need 0.5 < hit < 1, 0 < miss < 0.5");
  if (!(clamp > 0.0)) throw std::invalid_argument("grid: clamp must be > 0");
}

OccupancyGrid::OccupancyGrid(const GridParams& params) : params_(params) {
  params_.validate();
  hit_ = logit(params_.hit);
  miss_ = logit(params_.miss);
}

void OccupancyGrid::cellOf(double x, double y, int* i, int* j) const {
  *i = static_cast<int>(std::floor((x - origin_x_) / params_.resolution));
  *j = static_cast<int>(std::floor((y - origin_y_) / params_.resolution));
}

double OccupancyGrid::probability(double x, double y) const {
  int i, j;
  cellOf(x, y, &i, &j);
  return 1.0 - 1.0 / (1.0 + std::exp(logOdds(i, j)));
}

void OccupancyGrid::grow(int i, int j) {
  if (width_ == 0) {  // the first cell: a 10 m square around it
    const int half = static_cast<int>(5.0 / params_.resolution);
    origin_x_ += (i - half) * params_.resolution;
    origin_y_ += (j - half) * params_.resolution;
    width_ = height_ = 2 * half;
    log_odds_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
    known_.assign(log_odds_.size(), 0);
    return;
  }
  // Grow by at least 5 m on the side that is short, so that growing stays rare.
  const int margin = static_cast<int>(5.0 / params_.resolution);
  const int add_left = i < 0 ? -i + margin : 0, add_bottom = j < 0 ? -j + margin : 0;
  const int add_right = i >= width_ ? i - width_ + 1 + margin : 0, add_top = j >= height_ ? j - height_ + 1 + margin : 0;
  const int w = width_ + add_left + add_right, h = height_ + add_bottom + add_top;
  std::vector<float> lo(static_cast<std::size_t>(w) * h, 0.0f);
  std::vector<uint8_t> kn(lo.size(), 0);
  for (int y = 0; y < height_; ++y) {
    std::copy_n(&log_odds_[static_cast<std::size_t>(y) * width_], width_, &lo[static_cast<std::size_t>(y + add_bottom) * w + add_left]);
    std::copy_n(&known_[static_cast<std::size_t>(y) * width_], width_, &kn[static_cast<std::size_t>(y + add_bottom) * w + add_left]);
  }
  log_odds_.swap(lo);
  known_.swap(kn);
  width_ = w;
  height_ = h;
  origin_x_ -= add_left * params_.resolution;
  origin_y_ -= add_bottom * params_.resolution;
}

void OccupancyGrid::update(int i, int j, float delta) {
  const std::size_t k = static_cast<std::size_t>(j) * width_ + i;
  const float c = static_cast<float>(params_.clamp);
  log_odds_[k] = std::clamp(log_odds_[k] + delta, -c, c);
  known_[k] = 1;
}

void OccupancyGrid::insert(const ScanPoints& scan, const Pose2D& pose) {
  int i0, j0;
  if (width_ == 0) {
    origin_x_ = pose.x;
    origin_y_ = pose.y;
  }
  // Make room for the whole scan first, so that the cells below stay valid.
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<int> ends(2 * scan.x.size());
  cellOf(pose.x, pose.y, &i0, &j0);
  if (!(i0 >= 0 && j0 >= 0 && i0 < width_ && j0 < height_)) grow(i0, j0);
  for (std::size_t k = 0; k < scan.x.size(); ++k) {
    int i, j;
    cellOf(pose.x + c * scan.x[k] - s * scan.y[k], pose.y + s * scan.x[k] + c * scan.y[k], &i, &j);
    if (!(i >= 0 && j >= 0 && i < width_ && j < height_)) {
      const double ox = origin_x_, oy = origin_y_;
      grow(i, j);
      // Earlier cells shift with the origin.
      const int di = static_cast<int>(std::lround((ox - origin_x_) / params_.resolution)),
                dj = static_cast<int>(std::lround((oy - origin_y_) / params_.resolution));
      for (std::size_t m = 0; m < k; ++m) ends[2 * m] += di, ends[2 * m + 1] += dj;
      i += di, j += dj;
    }
    ends[2 * k] = i;
    ends[2 * k + 1] = j;
  }
  cellOf(pose.x, pose.y, &i0, &j0);
  for (std::size_t k = 0; k < scan.x.size(); ++k) {
    // The sensor's cell to the endpoint's, the endpoint excluded, are free.
    const int i1 = ends[2 * k], j1 = ends[2 * k + 1];
    rugbot_common::forEachCellOnLine(i0, j0, i1, j1, [&](int x, int y) {
      update(x, y, miss_);
      return true;
    });
    if (scan.hit[k])
      update(i1, j1, hit_);
    else
      update(i1, j1, miss_);
  }
}

void OccupancyGrid::insertHits(const ScanPoints& scan, const Pose2D& pose, double free_length) {
  // Each hit and the start of its free stretch, in the map's frame, and the box around them all.
  std::vector<double> hx, hy, sx, sy;
  double x0 = pose.x, x1 = pose.x, y0 = pose.y, y1 = pose.y;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (std::size_t k = 0; k < scan.x.size(); ++k) {
    if (!scan.hit[k]) continue;
    const double r = std::sqrt(scan.x[k] * scan.x[k] + scan.y[k] * scan.y[k]);
    const double f = r > free_length ? (r - free_length) / r : 0.0;
    const double x = pose.x + c * scan.x[k] - s * scan.y[k], y = pose.y + s * scan.x[k] + c * scan.y[k];
    hx.push_back(x);
    hy.push_back(y);
    sx.push_back(pose.x + f * (x - pose.x));
    sy.push_back(pose.y + f * (y - pose.y));
    if (hx.size() == 1) x0 = x1 = x, y0 = y1 = y;
    x0 = std::min({x0, x, sx.back()}), x1 = std::max({x1, x, sx.back()});
    y0 = std::min({y0, y, sy.back()}), y1 = std::max({y1, y, sy.back()});
  }
  if (hx.empty()) return;
  if (width_ == 0) {
    origin_x_ = hx.front();
    origin_y_ = hy.front();
  }
  // Room for every cell first: the box's two corners.
  for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y1}}) {
    int i, j;
    cellOf(x, y, &i, &j);
    if (!(i >= 0 && j >= 0 && i < width_ && j < height_)) grow(i, j);
  }
  for (std::size_t k = 0; k < hx.size(); ++k) {
    int i0, j0, i1, j1;
    cellOf(sx[k], sy[k], &i0, &j0);
    cellOf(hx[k], hy[k], &i1, &j1);
    rugbot_common::forEachCellOnLine(i0, j0, i1, j1, [&](int x, int y) {
      update(x, y, miss_);
      return true;
    });
    update(i1, j1, hit_);
  }
}

void OccupancyGrid::save(const std::string& base) const {
  const std::string pgm = base + ".pgm", yaml = base + ".yaml";
  std::ofstream p(pgm, std::ios::binary);
  if (!p) throw std::runtime_error("cannot write " + pgm);
  p << "P5\n# rugbot_mapping\n" << width_ << " " << height_ << "\n255\n";
  for (int y = height_ - 1; y >= 0; --y)  // PGM rows go down, the map's y goes up
    for (int x = 0; x < width_; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * width_ + x;
      const double prob = 1.0 - 1.0 / (1.0 + std::exp(log_odds_[k]));
      p.put(static_cast<char>(!known_[k] ? 205 : (prob > 0.65 ? 0 : (prob < 0.25 ? 254 : 205))));
    }
  // map_server reads a pixel as occupied above occupied_thresh and free below free_thresh, with
  // p = (255 - pixel) / 255: unknown's 205 is p = 0.196, so free_thresh is map_saver's 0.196 (at
  // 0.25, map_server read every unknown cell as free).
  std::ofstream y(yaml);
  if (!y) throw std::runtime_error("cannot write " + yaml);
  const std::string name = pgm.substr(pgm.find_last_of('/') + 1);
  y << "image: " << name << "\nresolution: " << params_.resolution << "\norigin: [" << origin_x_ << ", " << origin_y_
    << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!p || !y) throw std::runtime_error("writing " + base + ".{pgm,yaml} failed");
}

OccupancyGrid OccupancyGrid::load(const std::string& yaml_file) {
  std::ifstream y(yaml_file);
  if (!y) throw std::runtime_error("cannot read " + yaml_file);
  std::string line, image;
  GridParams params;
  double ox = 0.0, oy = 0.0;
  int number = 0;
  while (std::getline(y, line)) {
    ++number;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 1);
    try {
      if (key == "image") image = value.substr(value.find_first_not_of(' '));
      if (key == "resolution") params.resolution = std::stod(value);
      if (key == "origin") std::sscanf(value.c_str(), " [%lf, %lf", &ox, &oy);
    } catch (const std::exception&) {
      throw std::runtime_error(yaml_file + ":" + std::to_string(number) + ": unreadable '" + line + "'");
    }
  }
  if (image.empty()) throw std::runtime_error(yaml_file + ": no image");
  const std::string dir = yaml_file.find('/') == std::string::npos ? "" : yaml_file.substr(0, yaml_file.find_last_of('/') + 1);
  std::ifstream p(image[0] == '/' ? image : dir + image, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  p >> magic;
  while (p >> std::ws && p.peek() == '#') std::getline(p, line);
  p >> w >> h >> maxval;
  p.get();
  if (!p || magic != "P5" || w <= 0 || h <= 0 || maxval != 255) throw std::runtime_error(dir + image + ": not an 8-bit PGM");
  OccupancyGrid g(params);
  g.width_ = w;
  g.height_ = h;
  g.origin_x_ = ox;
  g.origin_y_ = oy;
  g.log_odds_.assign(static_cast<std::size_t>(w) * h, 0.0f);
  g.known_.assign(g.log_odds_.size(), 0);
  for (int row = h - 1; row >= 0; --row)
    for (int x = 0; x < w; ++x) {
      const int v = p.get();
      if (v < 0) throw std::runtime_error(dir + image + ": shorter than " + std::to_string(w) + " x " + std::to_string(h));
      const std::size_t k = static_cast<std::size_t>(row) * w + x;
      if (v == 205) continue;
      g.known_[k] = 1;
      g.log_odds_[k] = v < 128 ? g.hit_ * 3 : g.miss_ * 3;
    }
  return g;
}

}  // namespace rugbot_mapping
