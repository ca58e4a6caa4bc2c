// OpenRgbdDataset() / LoadRgbdFrame(): the three layouts of rgbd_dataset.h.

#include "engine/io/rgbd_dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace classmate::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& what) { throw RgbdDatasetError(what); }

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  if (!in) Fail(path.string() + ": cannot be read");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

bool Blank(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

std::string Where(const fs::path& path, std::size_t line) {
  return path.string() + ":" + std::to_string(line + 1);
}

Eigen::Isometry3d FromTq(const double* v) {  // tx ty tz qx qy qz qw
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (!(q.norm() > 0.5)) Fail("quaternion of norm " + std::to_string(q.norm()));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return t;
}

// Numeric stems in numeric order ("2" before "10"), others after, by name.
bool StemLess(const std::string& a, const std::string& b) {
  const bool na = !a.empty() && std::all_of(a.begin(), a.end(), ::isdigit);
  const bool nb = !b.empty() && std::all_of(b.begin(), b.end(), ::isdigit);
  if (na && nb) return a.size() != b.size() ? a.size() < b.size() : a < b;
  if (na != nb) return na;
  return a < b;
}

std::map<std::string, fs::path, decltype(&StemLess)> Images(const fs::path& dir) {
  std::map<std::string, fs::path, decltype(&StemLess)> out(&StemLess);
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg"))
      out[e.path().stem().string()] = e.path();
  }
  return out;
}

// ---- TUM ----

std::vector<std::pair<double, std::string>> StampList(const fs::path& path) {
  std::vector<std::pair<double, std::string>> out;
  const std::vector<std::string> lines = Lines(path);
  for (std::size_t n = 0; n < lines.size(); ++n) {
    if (Blank(lines[n])) continue;
    std::istringstream s(lines[n]);
    double stamp = 0.0;
    std::string file;
    if (!(s >> stamp >> file)) Fail(Where(path, n) + ": expected 'timestamp filename'");
    out.emplace_back(stamp, file);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<Eigen::Isometry3d> Interpolate(
    const std::vector<std::pair<double, Eigen::Isometry3d>>& poses, double t) {
  auto hi = std::lower_bound(poses.begin(), poses.end(), t,
                             [](const auto& p, double s) { return p.first < s; });
  if (hi == poses.end() || hi == poses.begin()) {
    if (hi != poses.end() && std::abs(hi->first - t) < 1e-6) return hi->second;
    return std::nullopt;
  }
  const auto lo = hi - 1;
  if (hi->first - lo->first > 0.1) return std::nullopt;  // a gap in the motion capture
  const double a = (t - lo->first) / (hi->first - lo->first);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(lo->second.linear())
                     .slerp(a, Eigen::Quaterniond(hi->second.linear()))
                     .toRotationMatrix();
  out.translation() = (1 - a) * lo->second.translation() + a * hi->second.translation();
  return out;
}

void ReadTum(const fs::path& root, RgbdDataset* d) {
  d->layout = "tum";
  d->depth_scale = 5000.0;
  // TUM's calibrated intrinsics per camera; the ROS default otherwise.
  const std::string name = root.filename().string();
  if (name.find("freiburg1") != std::string::npos)
    d->intrinsics = {640, 480, 517.3, 516.5, 318.6, 255.3};
  else if (name.find("freiburg2") != std::string::npos)
    d->intrinsics = {640, 480, 520.9, 521.0, 325.1, 249.7};
  else if (name.find("freiburg3") != std::string::npos)
    d->intrinsics = {640, 480, 535.4, 539.2, 320.1, 247.6};
  else
    d->intrinsics = {640, 480, 525.0, 525.0, 319.5, 239.5};

  if (!fs::exists(root / "rgb.txt")) {                       // the flat form: N.png + N_depth.png
    d->intrinsics = {640, 480, 520.9, 521.0, 325.1, 249.7};  // ../shared/data/rgbd's TUM pair
    for (const auto& [stem, path] : Images(root)) {
      if (stem.size() > 6 && stem.compare(stem.size() - 6, 6, "_depth") == 0) continue;
      const fs::path depth = root / (stem + "_depth.png");
      if (!fs::exists(depth)) {
        d->warnings.push_back(path.string() + ": no " + depth.filename().string() + "; skipped");
        continue;
      }
      d->frames.push_back(
          {static_cast<double>(d->frames.size()), path.string(), depth.string(), std::nullopt});
    }
    return;
  }
  const auto rgb = StampList(root / "rgb.txt");
  const auto depth = StampList(root / "depth.txt");
  std::vector<std::pair<double, Eigen::Isometry3d>> truth;
  if (fs::exists(root / "groundtruth.txt")) {
    const fs::path path = root / "groundtruth.txt";
    const std::vector<std::string> lines = Lines(path);
    for (std::size_t n = 0; n < lines.size(); ++n) {
      if (Blank(lines[n])) continue;
      std::istringstream s(lines[n]);
      double v[8];
      for (double& x : v)
        if (!(s >> x)) Fail(Where(path, n) + ": expected 'timestamp tx ty tz qx qy qz qw'");
      try {
        truth.emplace_back(v[0], FromTq(v + 1));
      } catch (const RgbdDatasetError& e) {
        Fail(Where(path, n) + ": " + e.what());
      }
    }
    std::sort(truth.begin(), truth.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  // Each depth image with the colour image nearest in time (TUM's associate.py, 20 ms).
  for (const auto& [stamp, file] : depth) {
    auto it = std::lower_bound(rgb.begin(), rgb.end(), std::make_pair(stamp, std::string()));
    const std::pair<double, std::string>* best = nullptr;
    if (it != rgb.end()) best = &*it;
    if (it != rgb.begin() && (best == nullptr || stamp - (it - 1)->first < best->first - stamp))
      best = &*(it - 1);
    if (best == nullptr || std::abs(best->first - stamp) > 0.02) continue;
    d->frames.push_back({stamp, (root / best->second).string(), (root / file).string(),
                         truth.empty() ? std::nullopt : Interpolate(truth, stamp)});
  }
}

// ---- Redwood (Open3D) ----

void ReadOpen3dCamera(const fs::path& path, RgbdDataset* d) {
  try {
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& m = j.at("intrinsic_matrix");  // column major
    if (!m.is_array() || m.size() != 9) Fail("intrinsic_matrix must hold 9 numbers");
    d->intrinsics = {j.at("width").get<int>(), j.at("height").get<int>(), m[0].get<double>(),
                     m[4].get<double>(),       m[6].get<double>(),        m[7].get<double>()};
  } catch (const nlohmann::json::exception& e) {
    Fail(path.string() + ": not an Open3D camera file: " + e.what());
  } catch (const RgbdDatasetError& e) {
    Fail(path.string() + ": " + e.what());
  }
}

std::map<int, Eigen::Isometry3d> ReadOpen3dLog(const fs::path& path) {
  std::map<int, Eigen::Isometry3d> out;
  const std::vector<std::string> lines = Lines(path);
  std::size_t n = 0;
  auto next = [&]() -> const std::string* {
    while (n < lines.size() && Blank(lines[n])) ++n;
    return n < lines.size() ? &lines[n++] : nullptr;
  };
  while (const std::string* head = next()) {
    std::istringstream h(*head);
    int i = 0, j = 0, count = 0;
    if (!(h >> i >> j >> count)) Fail(Where(path, n - 1) + ": expected 'id id count'");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      const std::string* row = next();
      if (row == nullptr)
        Fail(path.string() + ": ends inside the matrix of frame " + std::to_string(i));
      std::istringstream s(*row);
      for (int c = 0; c < 4; ++c)
        if (!(s >> m(r, c))) Fail(Where(path, n - 1) + ": expected 4 numbers");
    }
    Eigen::Isometry3d t;
    t.matrix() = m;
    out[i] = t;
  }
  return out;
}

void ReadRedwood(const fs::path& root, RgbdDataset* d) {
  d->layout = "redwood";
  d->depth_scale = 1000.0;
  d->intrinsics = {640, 480, 525.0, 525.0, 319.5, 239.5};  // PrimeSense defaults (Open3D's)
  for (const fs::directory_entry& e : fs::directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".json" &&
        (name.rfind("camera", 0) == 0 || name.rfind("intrinsic", 0) == 0))
      ReadOpen3dCamera(e.path(), d);
  }
  std::vector<std::pair<std::string, std::string>> pairs;  // color, depth
  if (fs::exists(root / "rgbd.match")) {
    const fs::path path = root / "rgbd.match";
    const std::vector<std::string> lines = Lines(path);
    for (std::size_t n = 0; n < lines.size(); ++n) {
      if (Blank(lines[n])) continue;
      std::istringstream s(lines[n]);
      std::string depth, color;
      if (!(s >> depth >> color)) Fail(Where(path, n) + ": expected 'depth/x.png color/x.jpg'");
      pairs.emplace_back((root / color).string(), (root / depth).string());
    }
  } else {
    const auto depth = Images(root / "depth");
    for (const auto& [stem, path] : Images(root / "color")) {
      const auto it = depth.find(stem);
      if (it == depth.end())
        d->warnings.push_back(path.string() + ": no depth image; skipped");
      else
        pairs.emplace_back(path.string(), it->second.string());
    }
  }
  std::map<int, Eigen::Isometry3d> poses;
  if (fs::exists(root / "trajectory.log")) poses = ReadOpen3dLog(root / "trajectory.log");
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto it = poses.find(static_cast<int>(k));
    d->frames.push_back(
        {static_cast<double>(k), pairs[k].first, pairs[k].second,
         it == poses.end() ? std::nullopt : std::optional<Eigen::Isometry3d>(it->second)});
  }
}

// ---- ICL-NUIM ----

void ReadIcl(const fs::path& root, RgbdDataset* d) {
  d->layout = "icl-nuim";
  d->depth_scale = 5000.0;
  d->intrinsics = {640, 480, 481.2, -480.0, 319.5, 239.5};
  std::vector<Eigen::Isometry3d> poses;
  const fs::path path = root / "pose.txt";
  const std::vector<std::string> lines = Lines(path);
  for (std::size_t n = 0; n < lines.size(); ++n) {
    if (Blank(lines[n])) continue;
    std::istringstream s(lines[n]);
    double v[7];
    for (double& x : v)
      if (!(s >> x)) Fail(Where(path, n) + ": expected 'tx ty tz qx qy qz qw'");
    try {
      poses.push_back(FromTq(v));
    } catch (const RgbdDatasetError& e) {
      Fail(Where(path, n) + ": " + e.what());
    }
  }
  const auto depth = Images(root / "depth");
  for (const auto& [stem, color] : Images(root / "color")) {
    const auto it = depth.find(stem);
    if (it == depth.end()) {
      d->warnings.push_back(color.string() + ": no depth image; skipped");
      continue;
    }
    const std::size_t k = d->frames.size();
    d->frames.push_back(
        {static_cast<double>(k), color.string(), it->second.string(),
         k < poses.size() ? std::optional<Eigen::Isometry3d>(poses[k]) : std::nullopt});
  }
  if (poses.size() != d->frames.size())
    d->warnings.push_back(path.string() + ": " + std::to_string(poses.size()) + " poses for " +
                          std::to_string(d->frames.size()) + " frames; poses are taken in order");
}

}  // namespace

RgbdDataset OpenRgbdDataset(const std::string& dir) {
  const fs::path root(dir);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) Fail(dir + ": not a folder");
  RgbdDataset d;
  d.root = dir;
  const bool split = fs::is_directory(root / "color") && fs::is_directory(root / "depth");
  if (fs::exists(root / "rgb.txt") || fs::exists(root / "depth.txt"))
    ReadTum(root, &d);
  else if (split && fs::exists(root / "pose.txt"))
    ReadIcl(root, &d);
  else if (split)
    ReadRedwood(root, &d);
  else {
    ReadTum(root, &d);  // the flat pair form, if any
    if (d.frames.empty())
      Fail(dir +
           ": no RGB-D layout found (TUM: rgb.txt + depth.txt or N.png + N_depth.png; Redwood: "
           "color/ + depth/; "
           "ICL-NUIM: color/ + depth/ + pose.txt)");
  }
  if (d.frames.empty()) Fail(dir + ": the " + d.layout + " layout lists no frame with both images");
  return d;
}

RgbdFrame LoadRgbdFrame(const RgbdDataset& dataset, std::size_t index) {
  if (index >= dataset.frames.size())
    Fail("frame " + std::to_string(index) + " is beyond the dataset's end");
  const RgbdDatasetFrame& f = dataset.frames[index];
  const cv::Mat color = cv::imread(f.color_path, cv::IMREAD_COLOR);
  if (color.empty()) Fail(f.color_path + ": not a readable image");
  const cv::Mat depth = cv::imread(f.depth_path, cv::IMREAD_ANYDEPTH);
  if (depth.empty()) Fail(f.depth_path + ": not a readable image");
  if (depth.type() != CV_16UC1)
    Fail(f.depth_path + ": depth must be a 16-bit single-channel image");
  const int w = dataset.intrinsics.width, h = dataset.intrinsics.height;
  if (color.cols != w || color.rows != h || depth.cols != w || depth.rows != h)
    Fail(f.color_path + ": images are " + std::to_string(color.cols) + "x" +
         std::to_string(color.rows) + " / " + std::to_string(depth.cols) + "x" +
         std::to_string(depth.rows) + ", the camera " + std::to_string(w) + "x" +
         std::to_string(h));
  RgbdFrame frame;
  frame.stamp = f.stamp;
  frame.intrinsics = dataset.intrinsics;
  frame.depth_scale = dataset.depth_scale;
  cv::Mat rgb;
  cv::cvtColor(color, rgb, cv::COLOR_BGR2RGB);
  frame.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  frame.depth.resize(static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r)
    std::copy_n(depth.ptr<std::uint16_t>(r), w,
                frame.depth.data() + static_cast<std::size_t>(r) * w);
  return frame;
}

}  // namespace classmate::io
