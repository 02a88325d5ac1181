// bench_viewpoints: the gradient SE(3) viewpoint optimiser (Alg. 4) along the simulated
// street drive of bench_information (street_drive.h, 0.2 m). After every second frame
// from frame 8 on, the robot (on the ground below its camera) plans the frontier path
// (Alg. 3 with the "frontier" objective: Sec. 5.5's baseline and initial trajectory),
// resamples it to T = 5 poses and runs Alg. 4 with the Sec. 5.5 parameters. Prints:
//   gradient_rel_error    |closed-form gradient (5.15) - central differences of (5.12)| /
//                         |differences| over all poses and 6 axes, at the initial poses
//   alg4_ms               one Alg. 4 run (free distance, planar map, information, ascent)
//                         on an empty information cache, Exp-2D, mean over the steps
//   alg4_incremental_ms   the same with one optimiser for the whole drive whose cache
//                         each new frame invalidates within its reach (the steady state)
//   alg4_exp3d_ms         as alg4_ms with 3-D rays in the octree (Exp-3D)
//   clearance_frontier_m  mean distance to the nearest obstacle along the frontier paths
//   clearance_gradient_m  the same along A* paths from the robot through the optimised
//                         viewpoints (Table 5.1)
//   clearance_poses_*_m   mean obstacle distance of the initial and the optimised poses
//   clearance_best_m      the largest obstacle distance of any free cell (what the map allows)
//   information_ratio     interpolated information of the optimised over the initial poses
// and whether the targets (alg4_ms <= 50, clearance_gradient >= 2 clearance_frontier)
// are met. Usage: bench_viewpoints [gamma_c gamma_q]   (default Sec. 5.5's 5e-4 1)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ssmi_planner/exploration_planner.h"
#include "ssmi_planner/viewpoint_optimizer.h"
#include "street_drive.h"

namespace {

using namespace roam;
using namespace roam::synthetic;

constexpr int kT = 5;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

GridProjectionOptions band() {
  GridProjectionOptions b;
  b.traversable_classes = {street::kRoad, street::kSidewalk};
  return b;
}

ViewpointOptimizerOptions optimizerOptions(ViewpointMode mode, double gamma_c, double gamma_q) {
  ViewpointOptimizerOptions o;
  o.information.mode = mode;
  o.information.band = band();
  o.objective.collision_weight = gamma_c;
  o.objective.overlap_weight = gamma_q;
  return o;
}

double gradientError(ViewpointOptimizer& optimizer, const std::vector<Eigen::Isometry3d>& poses) {
  const TrajectoryEvaluation e = optimizer.evaluate(poses);
  const double h = 1e-5;
  double error = 0.0, norm = 0.0;
  for (size_t t = 0; t < poses.size(); ++t)
    for (int i = 0; i < 6; ++i) {
      std::vector<Eigen::Isometry3d> plus = poses, minus = poses;
      plus[t] = poses[t] * se3::expSE3(se3::Vector6d::Unit(i) * h);
      minus[t] = poses[t] * se3::expSE3(se3::Vector6d::Unit(i) * -h);
      const double numeric = (optimizer.evaluate(plus, false).value - optimizer.evaluate(minus, false).value) / (2 * h);
      error += std::pow(e.poses[t].gradient(i) - numeric, 2);
      norm += numeric * numeric;
    }
  return std::sqrt(error / norm);
}

/// Mean obstacle distance over the cells of a path.
double clearance(const FreeDistance& obstacles, const std::vector<Eigen::Vector2i>& cells) {
  double sum = 0.0;
  for (const Eigen::Vector2i& c : cells) sum += obstacles.at(c.x(), c.y());
  return cells.empty() ? 0.0 : sum / cells.size();
}

std::vector<Eigen::Vector2i> cellsOf(const OccupancyGrid2D& grid, const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<Eigen::Vector2i> cells;
  for (const Eigen::Isometry3d& X : poses) {
    int x, y;
    if (grid.cellOf(X.translation().x(), X.translation().y(), x, y)) cells.emplace_back(x, y);
  }
  return cells;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 1 && argc != 3) {
    std::fprintf(stderr, "usage: bench_viewpoints [gamma_c gamma_q]\n");
    return 2;
  }
  const double gamma_c = argc == 3 ? std::atof(argv[1]) : ViewpointObjectiveOptions().collision_weight;
  const double gamma_q = argc == 3 ? std::atof(argv[2]) : ViewpointObjectiveOptions().overlap_weight;
  StreetDrive drive(0.2);
  ViewpointOptimizer incremental(optimizerOptions(ViewpointMode::kExp2d, gamma_c, gamma_q));
  const SensorPattern unused = SensorPattern::lidar(1, M_PI / 2, 1, 0.0, 0.0, 10.0);  // "frontier" scores sizes
  ExplorationOptions exploration;
  exploration.objective = ExplorationObjective::kFrontier;
  double error_max = 0.0, cold_ms = 0.0, incremental_ms = 0.0, exp3d_ms = 0.0, iterations = 0.0, exp3d_iterations = 0.0;
  double frontier_clearance = 0.0, gradient_clearance = 0.0, information_gain = 0.0;
  double initial_pose_clearance = 0.0, optimised_pose_clearance = 0.0, best_clearance = 0.0;
  int steps = 0;
  std::fprintf(stderr, "frame  f_initial  f_final  iterations  cold_ms  incremental_ms  exp3d_ms  clearance_frontier  clearance_gradient\n");
  while (drive.frames() < 20) {
    incremental.invalidate(drive.next());
    if (drive.frames() < 8 || drive.frames() % 2) continue;
    const SemanticOcTree& tree = drive.tree();
    const OccupancyGrid2D grid = projectToGrid(tree, band());
    const point3d camera = StreetDrive::pose(drive.frames() - 1).position;
    const Eigen::Vector2d robot(camera.x(), camera.y());
    const ExplorationPlan plan = planExploration(tree, grid, robot, unused, exploration);
    if (plan.best < 0) continue;
    const std::vector<Eigen::Vector2d>& path = plan.candidates[plan.best].path;
    const std::vector<Eigen::Isometry3d> initial = resamplePath(path, kT);

    ViewpointOptimizer cold(optimizerOptions(ViewpointMode::kExp2d, gamma_c, gamma_q));
    double t0 = now();
    const ViewpointOptimization result = cold.optimize(tree, grid, initial);
    const double cold_step_ms = (now() - t0) * 1e3;
    t0 = now();
    incremental.optimize(tree, grid, initial);
    const double incremental_step_ms = (now() - t0) * 1e3;
    ViewpointOptimizer exp3d(optimizerOptions(ViewpointMode::kExp3d, gamma_c, gamma_q));
    t0 = now();
    const ViewpointOptimization result3d = exp3d.optimize(tree, grid, initial);
    const double exp3d_step_ms = (now() - t0) * 1e3;

    error_max = std::max(error_max, gradientError(cold, initial));
    // Clearance along what the robot would drive: the frontier path itself, and A*
    // from the robot through the optimised viewpoints in turn.
    const FreeDistance obstacles = FreeDistance::planar(grid, DistanceTo::kOccupied);
    const GridPathPlanner planner(grid, exploration.path);
    std::vector<Eigen::Vector2i> frontier_cells, gradient_cells;
    for (const Eigen::Vector2d& p : path) {
      int x, y;
      if (grid.cellOf(p.x(), p.y(), x, y)) frontier_cells.emplace_back(x, y);
    }
    Eigen::Vector2i from = frontier_cells.front();
    for (const Eigen::Vector2i& cell : cellsOf(grid, result.poses)) {
      const std::vector<Eigen::Vector2i> leg = planner.plan(from, cell);
      if (leg.empty()) continue;  // an unreachable viewpoint is skipped
      gradient_cells.insert(gradient_cells.end(), leg.begin() + (gradient_cells.empty() ? 0 : 1), leg.end());
      from = leg.back();
    }
    const double cf = clearance(obstacles, frontier_cells), cg = clearance(obstacles, gradient_cells);
    std::fprintf(stderr, "%5d  %9.2f  %7.2f  %10d  %7.1f  %14.1f  %8.1f  %18.2f  %18.2f\n", drive.frames(),
                 result.objective.front(), result.objective.back(), result.iterations, cold_step_ms,
                 incremental_step_ms, exp3d_step_ms, cf, cg);
    cold_ms += cold_step_ms;
    incremental_ms += incremental_step_ms;
    exp3d_ms += exp3d_step_ms;
    iterations += result.iterations;
    exp3d_iterations += result3d.iterations;
    frontier_clearance += cf;
    gradient_clearance += cg;
    initial_pose_clearance += clearance(obstacles, cellsOf(grid, initial));
    optimised_pose_clearance += clearance(obstacles, cellsOf(grid, result.poses));
    double best = 0.0;
    for (int y = 0; y < grid.height; ++y)
      for (int x = 0; x < grid.width; ++x)
        if (grid.at(x, y) == OccupancyGrid2D::kFree) best = std::max(best, obstacles.at(x, y));
    best_clearance += best;
    information_gain += result.evaluation.information / cold.evaluate(initial, false).information;
    ++steps;
  }
  if (steps == 0) {
    std::printf("no planning step found a frontier path\n");
    return 1;
  }
  cold_ms /= steps;
  incremental_ms /= steps;
  exp3d_ms /= steps;
  frontier_clearance /= steps;
  gradient_clearance /= steps;
  std::printf("steps: %d\n", steps);
  std::printf("gradient_rel_error: %.2e\n", error_max);
  std::printf("alg4_ms: %.1f\nalg4_incremental_ms: %.1f\nalg4_exp3d_ms: %.1f\n", cold_ms, incremental_ms, exp3d_ms);
  std::printf("iterations: %.1f\niterations_exp3d: %.1f\n", iterations / steps, exp3d_iterations / steps);
  std::printf("information_ratio: %.3f\n", information_gain / steps);
  std::printf("gamma_c: %g\ngamma_q: %g\n", gamma_c, gamma_q);
  std::printf("clearance_frontier_m: %.2f\nclearance_gradient_m: %.2f\n", frontier_clearance, gradient_clearance);
  std::printf("clearance_poses_initial_m: %.2f\nclearance_poses_optimised_m: %.2f\nclearance_best_m: %.2f\n",
              initial_pose_clearance / steps, optimised_pose_clearance / steps, best_clearance / steps);
  const bool time_ok = cold_ms <= 50.0, clearance_ok = gradient_clearance >= 2.0 * frontier_clearance,
             gradient_ok = error_max < 1e-3;
  std::printf("target gradient_rel_error < 1e-3: %s\n", gradient_ok ? "met" : "missed");
  std::printf("target alg4_ms <= 50: %s\n", time_ok ? "met" : "missed");
  std::printf("target clearance_gradient >= 2 clearance_frontier: %s\n", clearance_ok ? "met" : "missed");
  std::printf("all_targets: %s\n", time_ok && clearance_ok && gradient_ok ? "met" : "missed");
  return 0;
}
