#include "engine/world/room_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "engine/world/world_loader.h"

namespace classmate::world {
namespace {

constexpr double kPi = 3.14159265358979323846;

// splitmix64: the same numbers from the same seed on every platform.
class Draw {
 public:
  explicit Draw(std::uint64_t seed)
      : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0);
  }
  int Int(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
};

struct Disc {
  double x, y, r;
};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string Colour(Draw& d, int lo, int hi) {
  return "[" + std::to_string(d.Int(lo, hi)) + ", " + std::to_string(d.Int(lo, hi)) + ", " +
         std::to_string(d.Int(lo, hi)) + "]";
}

// A saturated colour: one channel high, one low, one anywhere.
std::string Bright(Draw& d) {
  int c[3] = {d.Int(180, 255), d.Int(0, 80), d.Int(0, 255)};
  for (int i = 2; i > 0; --i) std::swap(c[i], c[d.Int(0, i)]);
  return "[" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
         "]";
}

class Room {
 public:
  Room(std::uint64_t seed, const RoomOptions& o) : d_(seed), o_(o) {
    w_ = d_.Uniform(o.min_side, o.max_side);
    h_ = d_.Uniform(o.min_side * 0.8, std::min(o.max_side, w_));
  }

  std::string Yaml(std::uint64_t seed) {
    std::ostringstream y;
    y << "version: 1\nname: generated room " << seed << "\n";
    y << "floor: [[0, 0], [" << Num(w_) << ", 0], [" << Num(w_) << ", " << Num(h_) << "], [0, "
      << Num(h_) << "]]\n";
    y << "lighting: {direction: [" << Num(d_.Uniform(-1, 1)) << ", " << Num(d_.Uniform(-1, 1))
      << ", " << Num(d_.Uniform(0.5, 1.5)) << "], ambient: " << Num(d_.Uniform(0.35, 0.75))
      << ", diffuse: " << Num(d_.Uniform(0.25, 0.7)) << "}\n";
    Walls(y);
    y << "objects:\n";
    Storage(y);
    Tables(y);
    Chairs(y);
    Floor(y);
    Posters(y);
    Children(y);
    Disc start{0, 0, 0};
    for (const double margin : {0.5, 0.3, 0.15, 0.05, 0.0}) {
      if ((start = FreeSpot(0.3, margin, /*take=*/false)).r > 0) break;
    }
    y << "robot:\n  start: [" << Num(start.x) << ", " << Num(start.y) << ", "
      << Num(d_.Uniform(-180, 180)) << "]\n";
    return y.str();
  }

 private:
  void Walls(std::ostringstream& y) {
    const std::string colour = Colour(d_, 150, 245);
    y << "walls:\n";
    // One wall may hold a window (glass) or a dark wardrobe front.
    const int special = d_.Int(0, 5);  // 0..3: that wall, else none
    const double corners[5][2] = {{0, 0}, {w_, 0}, {w_, h_}, {0, h_}, {0, 0}};
    for (int i = 0; i < 4; ++i) {
      const double ax = corners[i][0], ay = corners[i][1], bx = corners[i + 1][0],
                   by = corners[i + 1][1];
      if (i != special) {
        y << "  - {points: [[" << Num(ax) << ", " << Num(ay) << "], [" << Num(bx) << ", " << Num(by)
          << "]], height: 2.6, color: " << colour << "}\n";
        continue;
      }
      const double s0 = d_.Uniform(0.2, 0.5), s1 = s0 + d_.Uniform(0.15, 0.4);
      auto at = [&](double s) {
        return "[" + Num(ax + s * (bx - ax)) + ", " + Num(ay + s * (by - ay)) + "]";
      };
      const char* material = d_.Chance(0.6) ? "glass" : "dark";
      y << "  - {points: [" << at(0) << ", " << at(s0) << "], height: 2.6, color: " << colour
        << "}\n";
      y << "  - {points: [" << at(s0) << ", " << at(s1) << "], material: " << material << "}\n";
      y << "  - {points: [" << at(s1) << ", " << at(1) << "], height: 2.6, color: " << colour
        << "}\n";
    }
  }

  // Shelves and cubbies with their backs to a wall.
  void Storage(std::ostringstream& y) {
    const int n = d_.Int(o_.min_storage, o_.max_storage);
    for (int i = 0; i < n; ++i) {
      const double length = d_.Uniform(0.8, 2.0), depth = d_.Uniform(0.3, 0.45);
      const double height = d_.Uniform(0.6, 1.5);
      for (int attempt = 0; attempt < 30; ++attempt) {
        const int wall = d_.Int(0, 3);
        const bool along_x = wall % 2 == 0;
        const double side = along_x ? w_ : h_;
        if (side < length + 0.4) continue;
        const double s = d_.Uniform(0.2 + 0.5 * length, side - 0.2 - 0.5 * length);
        const double off = 0.05 + 0.5 * depth + 0.01;
        double x = 0, yy = 0;
        if (wall == 0) {
          x = s;
          yy = off;
        }
        if (wall == 2) {
          x = s;
          yy = h_ - off;
        }
        if (wall == 1) {
          x = w_ - off;
          yy = s;
        }
        if (wall == 3) {
          x = off;
          yy = s;
        }
        const Disc disc{x, yy, 0.5 * length};
        bool clear = true;  // against the wall by design: only the others count
        for (const Disc& o : taken_)
          clear = clear && std::hypot(o.x - x, o.y - yy) > o.r + disc.r + 0.05;
        if (!clear) continue;
        taken_.push_back(disc);
        ++n_storage_;
        const double sx = along_x ? length : depth, sy = along_x ? depth : length;
        y << "  - {type: box, class: " << (d_.Chance(0.5) ? "shelf" : "cubby") << ", pose: ["
          << Num(x) << ", " << Num(yy) << ", 0], size: [" << Num(sx) << ", " << Num(sy) << ", "
          << Num(height) << "], color: " << Colour(d_, 60, 240) << "}\n";
        break;
      }
    }
  }

  void Tables(std::ostringstream& y) {
    const int n = d_.Int(o_.min_tables, o_.max_tables);
    for (int i = 0; i < n; ++i) {
      const double length = d_.Uniform(0.7, 1.8), width = d_.Uniform(0.5, 0.9);
      const Disc disc = FreeSpot(0.5 * std::hypot(length, width), 0.5);
      if (disc.r <= 0) continue;
      const double yaw = d_.Chance(0.6) ? 90.0 * d_.Int(0, 1) : d_.Uniform(-90, 90);
      y << "  - {type: table, pose: [" << Num(disc.x) << ", " << Num(disc.y) << ", " << Num(yaw)
        << "], size: [" << Num(length) << ", " << Num(width)
        << "], height: " << Num(d_.Uniform(0.45, 0.7)) << ", color: " << Colour(d_, 90, 240)
        << ", leg_color: " << Colour(d_, 60, 200) << "}\n";
      tables_.push_back({disc.x, disc.y, yaw * kPi / 180.0, length, width});
    }
  }

  void Chairs(std::ostringstream& y) {
    const int n = d_.Int(o_.min_chairs, o_.max_chairs);
    const std::string colour = d_.Chance(0.5) ? Colour(d_, 40, 240) : "";
    for (int i = 0; i < n; ++i) {
      const double size = d_.Uniform(0.28, 0.42);
      Disc disc{0, 0, 0};
      double yaw = d_.Uniform(-180, 180);
      if (!tables_.empty() && d_.Chance(0.6)) {  // at a table's side, facing it
        const TableAt& t =
            tables_[static_cast<std::size_t>(d_.Int(0, static_cast<int>(tables_.size()) - 1))];
        const double side = d_.Chance(0.5) ? 1.0 : -1.0;
        const double along = d_.Uniform(-0.35, 0.35) * t.length;
        const double out = 0.5 * t.width + 0.5 * size + d_.Uniform(0.0, 0.25);
        const double c = std::cos(t.yaw), s = std::sin(t.yaw);
        const double lx = along, ly = side * out;
        disc = {t.x + c * lx - s * ly, t.y + s * lx + c * ly, 0.5 * size * std::sqrt(2.0)};
        // The back along -x: facing the table means its +x points at the table.
        yaw = (t.yaw + (side > 0 ? -0.5 * kPi : 0.5 * kPi)) * 180.0 / kPi + d_.Uniform(-20, 20);
        if (!Inside(disc, 0.1)) continue;
        bool clear = true;
        for (std::size_t k = 0; k < n_storage_; ++k) {
          const Disc& o = taken_[k];
          clear = clear && std::hypot(o.x - disc.x, o.y - disc.y) > o.r + disc.r;
        }
        for (const Disc& o : chairs_)
          clear = clear && std::hypot(o.x - disc.x, o.y - disc.y) > o.r + disc.r;
        if (!clear) continue;
      } else {
        disc = FreeSpot(0.5 * size * std::sqrt(2.0), 0.3);
        if (disc.r <= 0) continue;
      }
      chairs_.push_back(disc);
      taken_.push_back(disc);
      y << "  - {type: chair, pose: [" << Num(disc.x) << ", " << Num(disc.y) << ", " << Num(yaw)
        << "], size: [" << Num(size) << ", " << Num(size)
        << "], seat_height: " << Num(d_.Uniform(0.25, 0.38))
        << ", back_height: " << Num(d_.Uniform(0.5, 0.75))
        << ", color: " << (colour.empty() ? Colour(d_, 40, 240) : colour) << "}\n";
    }
  }

  // Toys, mats, books and the odd bin or plant pot (a thing that is none of
  // the detector's classes).
  void Floor(std::ostringstream& y) {
    const int toys = d_.Int(o_.min_toys, o_.max_toys);
    for (int i = 0; i < toys; ++i) {
      const bool cylinder = d_.Chance(0.4);
      const double a = d_.Uniform(0.06, 0.25), b = d_.Uniform(0.06, 0.25),
                   h = d_.Uniform(0.05, 0.4);
      const Disc disc = FreeSpot(cylinder ? a : 0.5 * std::hypot(2 * a, 2 * b), 0.15);
      if (disc.r <= 0) continue;
      if (cylinder) {
        y << "  - {type: cylinder, class: toy, pose: [" << Num(disc.x) << ", " << Num(disc.y)
          << "], radius: " << Num(a) << ", height: " << Num(h) << ", color: " << Bright(d_)
          << "}\n";
      } else {
        y << "  - {type: box, class: toy, pose: [" << Num(disc.x) << ", " << Num(disc.y) << ", "
          << Num(d_.Uniform(-90, 90)) << "], size: [" << Num(2 * a) << ", " << Num(2 * b) << ", "
          << Num(h) << "], color: " << Bright(d_) << "}\n";
      }
    }
    for (int i = d_.Int(0, 2); i > 0; --i) {
      const double sx = d_.Uniform(0.8, 2.0), sy = d_.Uniform(0.6, 1.5);
      const Disc disc = FreeSpot(0.5 * std::hypot(sx, sy), 0.0, /*take=*/false);
      if (disc.r <= 0) continue;
      y << "  - {type: box, class: mat, pose: [" << Num(disc.x) << ", " << Num(disc.y)
        << ", 0], size: [" << Num(sx) << ", " << Num(sy)
        << ", 0.02], color: " << Colour(d_, 60, 230) << "}\n";
    }
    for (int i = d_.Int(0, 3); i > 0; --i) {
      const Disc disc = FreeSpot(0.2, 0.1, /*take=*/false);
      if (disc.r <= 0) continue;
      y << "  - {type: box, class: book, pose: [" << Num(disc.x) << ", " << Num(disc.y) << ", "
        << Num(d_.Uniform(-90, 90)) << "], size: [0.25, 0.2, 0.03], color: " << Bright(d_) << "}\n";
    }
    for (int i = d_.Int(0, 2); i > 0; --i) {
      const double r = d_.Uniform(0.12, 0.25);
      const Disc disc = FreeSpot(r, 0.2);
      if (disc.r <= 0) continue;
      y << "  - {type: cylinder, class: other, pose: [" << Num(disc.x) << ", " << Num(disc.y)
        << "], radius: " << Num(r) << ", height: " << Num(d_.Uniform(0.3, 1.0))
        << (d_.Chance(0.3) ? ", material: dark" : "") << ", color: " << Colour(d_, 40, 200)
        << "}\n";
    }
  }

  void Posters(std::ostringstream& y) {
    y << "posters:\n";
    for (int i = d_.Int(1, 5); i > 0; --i) {
      const int wall = d_.Int(0, 3);
      const double side = wall % 2 == 0 ? w_ : h_;
      const double s = d_.Uniform(0.8, side - 0.8);
      const double pw = d_.Uniform(0.5, 1.2), ph = d_.Uniform(0.4, 0.9);
      double x = s, yy = 0.05, yaw = 90;
      if (wall == 1) {
        x = w_ - 0.05;
        yy = s;
        yaw = 180;
      }
      if (wall == 2) {
        x = s;
        yy = h_ - 0.05;
        yaw = -90;
      }
      if (wall == 3) {
        x = 0.05;
        yy = s;
        yaw = 0;
      }
      y << "  - {pose: [" << Num(x) << ", " << Num(yy) << ", " << Num(yaw) << "], size: ["
        << Num(pw) << ", " << Num(ph) << "], z: " << Num(d_.Uniform(0.7, 1.3))
        << ", pattern: " << d_.Int(1, 1000000) << "}\n";
    }
  }

  void Children(std::ostringstream& y) {
    y << "children:\n";
    for (int i = d_.Int(o_.min_children, o_.max_children); i > 0; --i) {
      const double r = d_.Uniform(0.12, 0.25);
      const Disc disc = FreeSpot(r, 0.15);
      if (disc.r <= 0) continue;
      y << "  - {radius: " << Num(r) << ", height: " << Num(d_.Uniform(0.75, 1.3)) << ", speed: ["
        << Num(d_.Uniform(0.2, 0.5)) << ", " << Num(d_.Uniform(0.6, 1.4)) << "], waypoints: [["
        << Num(disc.x) << ", " << Num(disc.y)
        << "]], color: " << (d_.Chance(0.5) ? Bright(d_) : Colour(d_, 20, 250)) << "}\n";
    }
  }

  bool Inside(const Disc& d, double margin) const {
    return d.x - d.r > 0.05 + margin && d.y - d.r > 0.05 + margin &&
           d.x + d.r < w_ - 0.05 - margin && d.y + d.r < h_ - 0.05 - margin;
  }
  bool Fits(const Disc& d, double margin) const {
    if (!Inside(d, 0.0)) return false;
    for (const Disc& o : taken_) {
      if (std::hypot(o.x - d.x, o.y - d.y) < o.r + d.r + margin) return false;
    }
    return true;
  }
  // A spot of radius r, `margin` from everything taken; r = 0 when none is found.
  Disc FreeSpot(double r, double margin, bool take = true) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const Disc d{d_.Uniform(r + 0.1, w_ - r - 0.1), d_.Uniform(r + 0.1, h_ - r - 0.1), r};
      if (!Fits(d, margin)) continue;
      if (take) taken_.push_back(d);
      return d;
    }
    return {0, 0, 0};
  }

  struct TableAt {
    double x, y, yaw, length, width;
  };
  Draw d_;
  RoomOptions o_;
  double w_ = 0, h_ = 0;
  std::vector<Disc> taken_;  // storage first (n_storage_ of them), then the rest
  std::size_t n_storage_ = 0;
  std::vector<Disc> chairs_;
  std::vector<TableAt> tables_;
};

}  // namespace

std::string GenerateRoomYaml(std::uint64_t seed, const RoomOptions& options) {
  return Room(seed, options).Yaml(seed);
}

World GenerateRoom(std::uint64_t seed, const RoomOptions& options) {
  return ParseWorld(GenerateRoomYaml(seed, options), "generated:" + std::to_string(seed));
}

}  // namespace classmate::world
