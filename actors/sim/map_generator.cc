#include "actors/sim/map_generator.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>
#include <vector>

namespace lsnav::actors::sim {
namespace {

// The shipped maps' 1.2 m corridors and doors, and a 1 m passage from a room to the hall.
constexpr double kCorridorWidth = 1.2;
constexpr double kDoorWidth = 1.2;
constexpr double kDoorPassage = 1.0;
constexpr double kPillarSide = 0.4;
// Boxes keep this far from each other and from walls, so no box closes a way through.
constexpr double kBoxGap = 0.5;

struct Box {
  double x0, y0, x1, y1;
  bool Near(const Box& o, double gap) const {
    return x0 < o.x1 + gap && o.x0 < x1 + gap && y0 < o.y1 + gap && o.y0 < y1 + gap;
  }
};

using Gaps = std::vector<std::pair<double, double>>;

class Builder {
 public:
  explicit Builder(proto::Map* map) : map_(map) {}

  void Segment(const std::string& name, double ax, double ay, double bx, double by) {
    auto* s = Wall(name)->mutable_segment();
    s->mutable_a()->set_x(ax);
    s->mutable_a()->set_y(ay);
    s->mutable_b()->set_x(bx);
    s->mutable_b()->set_y(by);
  }
  // A wall along x at height y from x0 to x1, open over each [from, to) gap (sorted).
  void WallAlongX(const std::string& name, double y, double x0, double x1, const Gaps& gaps) {
    WallAlong(gaps, x0, x1, [&](double a, double b) { Segment(name, a, y, b, y); });
  }
  // The same along y at abscissa x.
  void WallAlongY(const std::string& name, double x, double y0, double y1, const Gaps& gaps) {
    WallAlong(gaps, y0, y1, [&](double a, double b) { Segment(name, x, a, x, b); });
  }
  void Solid(const std::string& name, const Box& b) { Fill(Wall(name)->mutable_rectangle(), b); }
  void Region(const std::string& name, proto::RegionKind kind, const Box& b) {
    auto* region = map_->add_regions();
    region->set_name(name);
    region->set_kind(kind);
    Fill(region->mutable_rectangle(), b);
  }
  void Scenario(const std::string& name, double x, double y, double theta, double gx, double gy) {
    auto* s = map_->add_scenarios();
    s->set_name(name);
    s->mutable_start()->set_x(x);
    s->mutable_start()->set_y(y);
    s->mutable_start()->set_theta(theta);
    s->mutable_goal()->set_x(gx);
    s->mutable_goal()->set_y(gy);
  }

 private:
  // The pieces of [from, to) between the gaps, each drawn by `piece`.
  template <typename Piece>
  static void WallAlong(const Gaps& gaps, double from, double to, Piece piece) {
    for (const auto& [gap_from, gap_to] : gaps) {
      piece(from, gap_from);
      from = gap_to;
    }
    piece(from, to);
  }
  proto::Wall* Wall(const std::string& name) {
    auto* wall = map_->add_walls();
    wall->set_name(name);
    return wall;
  }
  static void Fill(proto::Rectangle* r, const Box& b) {
    r->mutable_min()->set_x(b.x0);
    r->mutable_min()->set_y(b.y0);
    r->mutable_max()->set_x(b.x1);
    r->mutable_max()->set_y(b.y1);
  }
  proto::Map* map_;
};

// Reflects the map in the x axis, so that the hall lies on the other side.
void Mirror(proto::Map* map) {
  auto flip = [](proto::Point* p) { p->set_y(-p->y()); };
  auto flip_box = [](proto::Rectangle* r) {
    const double low = -r->max().y();
    r->mutable_max()->set_y(-r->min().y());
    r->mutable_min()->set_y(low);
  };
  flip_box(map->mutable_bounds());
  for (auto& wall : *map->mutable_walls()) {
    if (wall.has_segment()) {
      flip(wall.mutable_segment()->mutable_a());
      flip(wall.mutable_segment()->mutable_b());
    } else if (wall.has_rectangle()) {
      flip_box(wall.mutable_rectangle());
    }
  }
  for (auto& region : *map->mutable_regions()) flip_box(region.mutable_rectangle());
  for (auto& s : *map->mutable_scenarios()) {
    s.mutable_start()->set_y(-s.start().y());
    s.mutable_start()->set_theta(-s.start().theta());
    s.mutable_goal()->set_y(-s.goal().y());
  }
}

}  // namespace

proto::Map MapGenerator::RoomsAndCorridor(uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  proto::Map map;
  map.set_name(kPrefix + std::to_string(seed));
  Builder b(&map);

  // Room A at the origin, room B east of it beyond the corridor; the hall north of both.
  const double wa = uniform(3.5, 5.5), ha = uniform(3.5, 5.5);
  const double wb = uniform(3.5, 5.5), hb = uniform(3.5, 5.5);
  const double length = uniform(7, 13);
  const double xb = wa + length, width = xb + wb;
  const double half = kCorridorWidth / 2;
  const double yc = uniform(0.3 + half, std::min(ha, hb) - 0.3 - half);
  const double door_a = uniform(0.4, wa - kDoorWidth - 0.4);
  const double door_b = xb + uniform(0.4, wb - kDoorWidth - 0.4);
  const double hall_y = std::max(ha, hb) + kDoorPassage;
  const double hall_top = hall_y + uniform(2.5, 3.5);

  const Gaps mouth = {{yc - half, yc + half}};
  b.WallAlongX("room A south", 0, 0, wa, {});
  b.WallAlongX("room A north", ha, 0, wa, {{door_a, door_a + kDoorWidth}});
  b.WallAlongY("room A west", 0, 0, ha, {});
  b.WallAlongY("room A east", wa, 0, ha, mouth);
  b.WallAlongX("room B south", 0, xb, width, {});
  b.WallAlongX("room B north", hb, xb, width, {{door_b, door_b + kDoorWidth}});
  b.WallAlongY("room B west", xb, 0, hb, mouth);
  b.WallAlongY("room B east", width, 0, hb, {});
  b.WallAlongX("corridor south", yc - half, wa, xb, {});
  b.WallAlongX("corridor north", yc + half, wa, xb, {});
  b.WallAlongY("door A west", door_a, ha, hall_y, {});
  b.WallAlongY("door A east", door_a + kDoorWidth, ha, hall_y, {});
  b.WallAlongY("door B west", door_b, hb, hall_y, {});
  b.WallAlongY("door B east", door_b + kDoorWidth, hb, hall_y, {});
  b.WallAlongX("hall south", hall_y, 0, width, {{door_a, door_a + kDoorWidth}, {door_b, door_b + kDoorWidth}});
  b.WallAlongX("hall north", hall_top, 0, width, {});
  b.WallAlongY("hall west", 0, hall_y, hall_top, {});
  b.WallAlongY("hall east", width, hall_y, hall_top, {});

  // The hall's features: a row of pillars down its middle and bumps on its far wall.
  const double mid = (hall_y + hall_top) / 2;
  int n = 0;
  for (double x = uniform(1.5, 3); x < width - 1.5; x += uniform(3, 4)) {
    const double y = mid + uniform(-0.3, 0.3) - kPillarSide / 2;
    b.Solid("hall pillar " + std::to_string(++n), {x, y, x + kPillarSide, y + kPillarSide});
  }
  n = 0;
  for (double x = uniform(0.8, 2); x < width - 1; x += uniform(2.5, 3.5)) {
    b.Solid("hall bump " + std::to_string(++n), {x, hall_top - 0.3, x + 0.6, hall_top});
  }

  // Two or three boxes per room, off the line to the corridor's mouth and the door's
  // approach, so that both ways out stay open.
  auto furnish = [&](const std::string& room, double x0, double w, double h, double door) {
    std::vector<Box> placed;
    const Box lane{x0 - 1, yc - half - 0.3, x0 + w + 1, yc + half + 0.3};
    const Box approach{door - 0.3, h - 1.5, door + kDoorWidth + 0.3, h + 1};
    const int count = std::uniform_int_distribution<int>(2, 3)(rng);
    for (int attempt = 0; attempt < 200 && static_cast<int>(placed.size()) < count; ++attempt) {
      const double sx = uniform(0.3, 0.6), sy = uniform(0.3, 0.6);
      const double x = uniform(x0 + kBoxGap, x0 + w - kBoxGap - sx), y = uniform(kBoxGap, h - kBoxGap - sy);
      const Box box{x, y, x + sx, y + sy};
      if (box.Near(lane, 0) || box.Near(approach, 0)) continue;
      if (std::any_of(placed.begin(), placed.end(), [&](const Box& o) { return box.Near(o, kBoxGap); })) continue;
      placed.push_back(box);
      b.Solid(room + " box " + std::to_string(placed.size()), box);
    }
  };
  furnish("A", 0, wa, ha, door_a);
  furnish("B", xb, wb, hb, door_b);

  b.Region("corridor", proto::UNSAFE, {wa, yc - half, xb, yc + half});
  for (const auto kind : {proto::SPAWN, proto::GOAL}) {
    const std::string suffix = kind == proto::GOAL ? " goals" : "";
    b.Region("room A" + suffix, kind, {0, 0, wa, ha});
    b.Region("room B" + suffix, kind, {xb, 0, width, hb});
    b.Region("hall" + suffix, kind, {0, hall_y, width, hall_top});
  }
  // As `corridor`'s: at each mouth facing the corridor, and farther back in the room.
  b.Scenario("east", wa - 0.7, yc, 0, xb + 1, yc);
  b.Scenario("west", xb + 0.7, yc, M_PI, wa - 1, yc);
  b.Scenario("east_far", std::max(0.5, wa - 2.5), yc, 0, xb + std::min(2.0, wb - 0.6), yc);
  b.Scenario("west_far", std::min(width - 0.5, xb + 2.5), yc, M_PI, wa - std::min(2.0, wa - 0.6), yc);

  auto* bounds = map.mutable_bounds();
  bounds->mutable_min()->set_x(-0.5);
  bounds->mutable_min()->set_y(-0.5);
  bounds->mutable_max()->set_x(width + 0.5);
  bounds->mutable_max()->set_y(hall_top + 0.5);
  if (std::bernoulli_distribution(0.5)(rng)) Mirror(&map);
  return map;
}

std::optional<uint64_t> MapGenerator::SeedOf(const std::string& name, std::string* error) {
  const std::string prefix = kPrefix;
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string digits = name.substr(prefix.size());
  uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    *error = "map '" + name + "': a generated map is named " + prefix + "<seed>, with a seed of 0 to 2^64-1";
    return std::nullopt;
  }
  return seed;
}

}  // namespace lsnav::actors::sim
