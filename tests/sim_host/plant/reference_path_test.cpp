// ReferencePath::distance (the path-distance metric) against a brute-force scan of every segment of the same
// polyline, to the bit: for points along, near and far from the path in a random order and in the path's order,
// and for points that move as a robot does (a small step per query: tracking with an offset, lagging behind,
// driving far away and back, crossing the path), where the answer comes from the candidates of an earlier query;
// on the repository's paths and on one far from the origin. Neither the candidates, their own bounds nor the
// pruning by bounding boxes may ever miss the nearest segment.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "plant/reference_path.hpp"
#include "scenario/scenario_parser.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

// Every segment of the polyline, scanned for the nearest. The segments' vectors and squared lengths are worked
// out once, in plain doubles with the same operations in the same order as the path's own segment distance, so
// the scan gives its bits at a fraction of the cost per query.
class BruteForce {
 public:
  explicit BruteForce(const std::vector<Eigen::Vector2d>& pts) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const double abx = pts[i + 1].x() - pts[i].x(), aby = pts[i + 1].y() - pts[i].y();
      segs_.push_back(Segment{pts[i].x(), pts[i].y(), abx, aby, abx * abx + aby * aby});
    }
  }

  double distance(const Eigen::Vector2d& z) const {
    const double zx = z.x(), zy = z.y();
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : segs_) {
      const double f = s.len2 > 0 ? std::clamp(((zx - s.ax) * s.abx + (zy - s.ay) * s.aby) / s.len2, 0.0, 1.0) : 0.0;
      const double dx = (s.ax + f * s.abx) - zx, dy = (s.ay + f * s.aby) - zy;
      best = std::min(best, dx * dx + dy * dy);
    }
    return std::sqrt(best);
  }

 private:
  struct Segment {
    double ax, ay, abx, aby, len2;
  };
  std::vector<Segment> segs_;
};

// The scenario's path, its spline waypoints (if any) moved by shift_x_m.
void check_scenario(const char* name, double shift_x_m = 0) {
  sim::Scenario sc = sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + name + ".yaml");
  trajectory::SplineConfig<double>& spline = sc.robot.trajectory.spline;
  for (int i = 0; i < spline.count; ++i) spline.waypoints[static_cast<std::size_t>(i)].x_m += shift_x_m;
  trajectory::AnyTrajectory<double> traj;
  CHECK_TRUE(traj.init(sc.robot.trajectory).ok());
  const double t1 = sc.robot.duration_s, step = 0.005;
  const sim::ReferencePath path(traj, 0.0, t1, step);
  const long long n = std::llround(t1 / step);
  std::vector<Eigen::Vector2d> pts;
  for (long long i = 0; i <= n; ++i) pts.push_back(traj.sample(t1 * static_cast<double>(i) / static_cast<double>(n)).p.head<2>());
  CHECK_EQUAL(pts.size(), path.points());
  const BruteForce brute(pts);

  std::mt19937_64 rng(7);
  std::normal_distribution<double> near(0.0, 0.3), far(0.0, 20.0);
  std::uniform_real_distribution<double> when(0.0, t1);
  for (int i = 0; i < 3000; ++i) {
    // in the path's order with small offsets (a run), then anywhere near it, then far away
    const double t = i < 1000 ? t1 * i / 1000.0 : when(rng);
    const Eigen::Vector2d off = i < 2000 ? Eigen::Vector2d(near(rng), near(rng)) : Eigen::Vector2d(far(rng), far(rng));
    const Eigen::Vector2d z = traj.sample(t).p.head<2>() + off;
    CHECK_EQUAL(brute.distance(z), path.distance(z));
  }

  // Moving points over the first 20 s at most, 2 ms of reference time per query: tracking with a slowly turning
  // offset of up to 0.3 m, then lagging behind at 0.6 of the reference's pace 0.1 m off, then from the path out
  // to 30 m away and back, then crossing the path to and fro within 3 mm of it (where the candidates' tangent
  // bounds are the nearest to their rounding).
  const double t_moving = std::min(t1, 20.0);
  const auto moving = [&](double t, int leg) -> Eigen::Vector2d {
    const Eigen::Vector2d on = traj.sample(leg == 1 ? 0.6 * t : t).p.head<2>();
    if (leg == 0) return on + Eigen::Vector2d(0.3 * std::sin(0.7 * t), 0.2 * std::cos(1.3 * t));
    if (leg == 1) return on + Eigen::Vector2d(0.1, -0.1);
    if (leg == 3) return on + 0.003 * std::sin(9.0 * t) * Eigen::Vector2d(0.6, 0.8);
    const double out = 30.0 * std::sin(M_PI * t / t_moving);
    return on + Eigen::Vector2d(out, 0.5 * out);
  };
  for (int leg = 0; leg < 4; ++leg)
    for (double t = 0; t <= t_moving; t += 0.002) {
      const Eigen::Vector2d z = moving(t, leg);
      CHECK_EQUAL(brute.distance(z), path.distance(z));
    }

  // A non-finite point (a diverged run) answers infinity and leaves no trace on the next query.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(std::isfinite(path.distance(Eigen::Vector2d(nan, 0.0))));
  const Eigen::Vector2d z = moving(0.5 * t_moving, 0);
  CHECK_EQUAL(brute.distance(z), path.distance(z));
}

}  // namespace

TEST_GROUP(ReferencePath){};

TEST(ReferencePath, the_pruned_search_finds_the_nearest_segment_of_a_polynomial_path) { check_scenario("paper-poly"); }
TEST(ReferencePath, the_pruned_search_finds_the_nearest_segment_of_a_self_crossing_path) {
  check_scenario("paper-figure-eight");
}
TEST(ReferencePath, the_pruned_search_finds_the_nearest_segment_of_a_circle) { check_scenario("paper-circle-w1"); }
TEST(ReferencePath, the_pruned_search_finds_the_nearest_segment_of_a_spline_through_waypoints) {
  check_scenario("example-yard-loop");
}
// 2e5 m from the origin: the rounding of the nearest points is 1e4 times coarser.
TEST(ReferencePath, the_pruned_search_finds_the_nearest_segment_of_a_path_far_from_the_origin) {
  check_scenario("example-yard-loop", 2e5);
}
