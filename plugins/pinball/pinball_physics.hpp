#pragma once
// Konidaris & Barto's (2009) Pinball, decision by decision as Konidaris's Java original does it (PinBall.step,
// Ball, PolygonObstacle, Target in package PinBallDomain; a copy lives in schrum2/MM-NEAT, src/PinBallDomain/). Where
// the ports differ (dotRL's Pinball.cs, rlpy's Pinball.py) the Java is the default and the port's behaviour a switch
// (README.md). This is the scalar reference, one ball at a time (`decide`); batches run pinball_kernel.hpp, which
// vectorises everything but the collision response — the lanes a conservative vector filter flags as possibly touching
// an edge take `bounce` below, lane by lane — and gives the same bits for every lane (tests/test_pinball.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pinball {

struct Vec {
  double x = 0.0, y = 0.0;
};

inline Vec operator-(Vec a, Vec b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec operator+(Vec a, Vec b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec operator*(Vec a, double t) {
  return {a.x * t, a.y * t};
}
inline double dot(Vec a, Vec b) {
  return a.x * b.x + a.y * b.y;
}
// The Java Point.angleBetween: atan2(x, y) − atan2(p.x, p.y), plus 2π when negative (its arguments are (x, y)).
inline double angle_between(Vec a, Vec p) {
  double t = std::atan2(a.x, a.y) - std::atan2(p.x, p.y);
  if (t < 0) t += 2.0 * std::numbers::pi;
  return t;
}

struct Polygon {
  std::vector<Vec> points;                                    // closed implicitly
  double min_x = 1.0, min_y = 1.0, max_x = 0.0, max_y = 0.0;  // PolygonObstacle.computeBounds starts from these
};

struct Table {
  double ball_radius = 0.0;
  Vec target;
  double target_radius = 0.0;
  std::vector<Vec> starts;
  std::vector<Polygon> polygons;
};

// Parses a table in the Java original's format (one keyword per line, other lines ignored); throws
// std::invalid_argument naming `source` and the line.
inline Table parse_table(const std::string& text, const std::string& source) {
  Table t;
  bool ball = false, target = false;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    if (key != "ball" && key != "target" && key != "start" && key != "polygon") continue;  // other lines: ignored
    // "source:line: what"
    auto at = [&](const std::string& what) {
      std::string m = source;
      m += ':';
      m += std::to_string(line_no);
      m += ": ";
      m += what;
      return m;
    };
    std::vector<double> v;
    std::string word;
    while (words >> word) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size() || !std::isfinite(x)) throw std::invalid_argument(at("'" + word + "' is not a number"));
      v.push_back(x);
    }
    auto need = [&](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(at(key + " " + what));
    };
    if (key == "ball") {
      need(v.size() == 1 && v[0] > 0 && v[0] < 0.5, "takes one radius in (0, 0.5)");
      t.ball_radius = v[0];
      ball = true;
    } else if (key == "target") {
      need(v.size() == 3 && v[2] > 0, "takes x, y and a positive radius");
      t.target = {v[0], v[1]};
      t.target_radius = v[2];
      target = true;
    } else if (key == "start") {
      need(!v.empty() && v.size() % 2 == 0, "takes pairs x y");
      for (std::size_t i = 0; i < v.size(); i += 2) t.starts.push_back({v[i], v[i + 1]});
    } else if (key == "polygon") {
      need(v.size() >= 6 && v.size() % 2 == 0, "takes at least three points x y");
      Polygon poly;
      for (std::size_t i = 0; i < v.size(); i += 2) {
        poly.points.push_back({v[i], v[i + 1]});
        poly.min_x = std::min(poly.min_x, v[i]);
        poly.max_x = std::max(poly.max_x, v[i]);
        poly.min_y = std::min(poly.min_y, v[i + 1]);
        poly.max_y = std::max(poly.max_y, v[i + 1]);
      }
      t.polygons.push_back(std::move(poly));
    }
  }
  if (!ball) throw std::invalid_argument(source + ": no 'ball' line (the ball's radius)");
  if (!target) throw std::invalid_argument(source + ": no 'target' line (x, y, radius)");
  if (t.starts.empty()) throw std::invalid_argument(source + ": no 'start' line");
  return t;
}

struct Ball {
  Vec p, v;
};

struct Physics {
  int substeps = 20;           // Java 20; dotRL 19
  double velocity_clip = 1.0;  // Java and dotRL 1; rlpy 2
  bool bounds_stop = true;     // Java and dotRL: a ball put back into the square stops; rlpy keeps its velocity
  double thrust = 0.2;         // Ball.addImpulse: ±1 / 5
  double drag = 0.995;         // Ball.DRAG, once per decision after the sub-steps
};

// Actions: 0 = +x, 1 = +y, 2 = −x, 3 = −y, 4 = none (PinBall.ACC_X, ACC_Y, DEC_X, DEC_Y, NONE).
inline constexpr int kActions = 5;
inline constexpr double kGoalReward = 10000.0, kThrustReward = -5.0, kNoneReward = -1.0;

// PolygonObstacle.lineIntersect: the ball within its radius of the segment p1–p2 (closest point on the segment) and
// not already moving away from it (the angle between the way to that point and the velocity at most π/1.99).
inline bool line_intersect(const Ball& b, double radius, Vec p1, Vec p2) {
  const Vec dir = p2 - p1;
  double t = dot(b.p - p1, dir) / dot(dir, dir);
  if (t < 0.0) t = 0.0;
  if (t > 1.0) t = 1.0;
  const Vec closest = p1 + dir * t;
  const Vec d = b.p - closest;
  if (!(dot(d, d) <= radius * radius)) return false;
  double thet = angle_between(closest - b.p, b.v);
  if (thet > std::numbers::pi) thet = 2.0 * std::numbers::pi - thet;
  return !(thet > std::numbers::pi / 1.99);
}

// PolygonObstacle.collision and collisionEffect: whether the ball hits the polygon, and its velocity after: at a
// corner (two or more edges hit at once) straight back; off one edge, the Java's angle construction, which is the
// mirror image of v in the edge line.
inline bool collide(const Polygon& poly, const Ball& b, double radius, Vec& effect) {
  if (b.p.x - radius > poly.max_x || b.p.y - radius > poly.max_y || b.p.x + radius < poly.min_x ||
      b.p.y + radius < poly.min_y)
    return false;
  const std::size_t n = poly.points.size();
  int edge = -1;
  bool corner = false;
  for (std::size_t j = 0; j < n; ++j)
    if (line_intersect(b, radius, poly.points[j], poly.points[(j + 1) % n])) {
      if (edge >= 0)
        corner = true;
      else
        edge = static_cast<int>(j);
    }
  if (edge < 0) return false;
  if (corner) {
    effect = {-b.v.x, -b.v.y};
    return true;
  }
  const Vec a = poly.points[static_cast<std::size_t>(edge)];
  const Vec c = poly.points[(static_cast<std::size_t>(edge) + 1) % n];
  Vec edge_dir = a - c;
  if (edge_dir.x < 0) edge_dir = c - a;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double theta = angle_between(b.v, edge_dir) - std::numbers::pi;
  if (theta < 0) theta += two_pi;
  theta += angle_between(Vec{-1.0, 0.0}, edge_dir);
  if (theta > two_pi) theta -= two_pi;
  const double speed = std::sqrt(dot(b.v, b.v));
  effect = {speed * std::cos(theta), speed * std::sin(theta)};
  return true;
}

struct Decision {
  double reward = 0.0;
  bool goal = false;
};

// The pieces of PinBall.step, shared by `decide` (the scalar reference) and the lockstep kernel's per-lane fallback
// (pinball_kernel.hpp), so both run the same operations.

// Sub-step 0: the thrust of `action` (Ball.addImpulse), then each component clipped to ±velocity_clip.
inline void push(const Physics& ph, Ball& b, int action) {
  const double xc = action == 0 ? 1.0 : action == 2 ? -1.0 : 0.0;
  const double yc = action == 1 ? 1.0 : action == 3 ? -1.0 : 0.0;
  b.v.x += xc * ph.thrust;
  b.v.y += yc * ph.thrust;
  b.v.x = std::min(std::max(b.v.x, -ph.velocity_clip), ph.velocity_clip);
  b.v.y = std::min(std::max(b.v.y, -ph.velocity_clip), ph.velocity_clip);
}

// Ball.step: radius / 20 per sub-step, whatever the sub-step count.
inline void move(Ball& b, double r) {
  b.p.x += b.v.x * r / 20.0;
  b.p.y += b.v.y * r / 20.0;
}

// A sub-step's obstacles, in file order: with one polygon hit v becomes its effect (and on the `last` sub-step the
// ball moves once more), with two or more v = −v. Returns the number of polygons hit; with none, nothing changes.
inline int bounce(const Table& t, Ball& b, bool last) {
  const double r = t.ball_radius;
  int collisions = 0;
  Vec sum;
  for (const Polygon& poly : t.polygons) {
    Vec effect;
    if (collide(poly, b, r, effect)) {
      sum = sum + effect;
      ++collisions;
    }
  }
  if (collisions == 1) {
    b.v = sum;
    if (last) move(b, r);
  } else if (collisions > 1) {
    b.v = {-b.v.x, -b.v.y};
  }
  return collisions;
}

// Target.collision: the centre strictly within the target's radius.
inline bool in_target(const Table& t, const Ball& b) {
  const Vec d = b.p - t.target;
  return std::sqrt(dot(d, d)) < t.target_radius;
}

// After the sub-steps of a decision that missed the target: drag, then PinBall.checkBounds (a centre outside the unit
// square is put back and, in the Java, stopped).
inline void finish(const Physics& ph, Ball& b) {
  b.v = b.v * ph.drag;
  auto put = [&](double& coord, double value) {
    coord = value;
    if (ph.bounds_stop) b.v = {0.0, 0.0};
  };
  if (b.p.x > 1.0)
    put(b.p.x, 0.95);
  else if (b.p.x < 0.0)
    put(b.p.x, 0.05);
  if (b.p.y > 1.0)
    put(b.p.y, 0.95);
  else if (b.p.y < 0.0)
    put(b.p.y, 0.05);
}

// PinBall.step: one decision (the scalar reference).
inline Decision decide(const Table& t, const Physics& ph, Ball& b, int action) {
  for (int j = 0; j < ph.substeps; ++j) {
    if (j == 0) push(ph, b, action);
    move(b, t.ball_radius);
    bounce(t, b, j == ph.substeps - 1);
    if (in_target(t, b)) return {kGoalReward, true};  // no drag, no bounds
  }
  finish(ph, b);
  return {action == 4 ? kNoneReward : kThrustReward, false};
}

// Whether a ball of the table's radius at `p` is in free space: inside the square, its centre in no polygon (even-odd
// rule) and no edge within its radius.
inline bool is_free(const Table& t, Vec p) {
  const double r = t.ball_radius;
  if (p.x < r || p.x > 1.0 - r || p.y < r || p.y > 1.0 - r) return false;
  for (const Polygon& poly : t.polygons) {
    const std::size_t n = poly.points.size();
    bool inside = false;
    for (std::size_t j = 0; j < n; ++j) {
      const Vec a = poly.points[j], b = poly.points[(j + 1) % n];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)) inside = !inside;
      const Vec dir = b - a;
      double s = dot(p - a, dir) / dot(dir, dir);
      s = std::min(std::max(s, 0.0), 1.0);
      const Vec d = p - (a + dir * s);
      if (dot(d, d) <= r * r) return false;
    }
    if (inside) return false;
  }
  return true;
}

}  // namespace pinball
