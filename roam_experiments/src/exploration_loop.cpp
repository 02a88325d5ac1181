#include "roam_experiments/exploration_loop.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "ssmi_planner/initial_trajectory.h"

namespace roam {
namespace experiments {

Method methodFromString(const std::string& name) {
  if (name == "frontier") return Method::kFrontier;
  if (name == "fsmi") return Method::kFsmi;
  if (name == "ssmi") return Method::kSsmi;
  if (name == "gradient") return Method::kGradient;
  throw std::invalid_argument("method must be frontier, fsmi, ssmi or gradient, got '" + name + "'");
}

std::string toString(Method method) {
  switch (method) {
    case Method::kFrontier: return "frontier";
    case Method::kFsmi: return "fsmi";
    case Method::kSsmi: return "ssmi";
    case Method::kGradient: return "gradient";
  }
  return "?";
}

namespace {

/// splitmix64: a frame's noise seed from the run's seed and the frame number.
uint64_t frameSeed(uint64_t seed, uint64_t frame) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ull * (frame + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

ExplorationObjective plannerObjective(Method method) {
  switch (method) {
    case Method::kSsmi: return ExplorationObjective::kSsmi;
    case Method::kFsmi: return ExplorationObjective::kFsmi;
    case Method::kFrontier:
    case Method::kGradient: return ExplorationObjective::kFrontier;  // Sec. 5.5: the initial trajectory
  }
  return ExplorationObjective::kFrontier;
}

void validate(const ExplorationLoopOptions& o) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string("exploration loop: ") + name + " must be positive");
  };
  positive(o.budget, "budget");
  positive(o.step, "step");
  positive(o.turn_step, "turn_step");
  positive(o.speed, "speed");
  positive(o.turn_speed, "turn_speed");
  positive(o.wait_period, "wait_period");
  positive(o.check_every, "check_every");
  positive(o.record_every, "record_every");
  if (o.max_decisions < 1) throw std::invalid_argument("exploration loop: max_decisions must be at least 1");
  if (o.num_poses < 1) throw std::invalid_argument("exploration loop: num_poses must be at least 1");
}

/// One run's state; runExploration drives it.
class Loop {
 public:
  Loop(const sim::World& world, const WorldClearance& clearance, const PlanarPose& start, Method method,
       const ExplorationLoopOptions& options, uint64_t seed)
      : world_(world),
        clearance_(clearance),
        options_(options),
        seed_(seed),
        tree_(options.map),
        integrator_(options.insertion),
        supervisor_(supervisorOptions(options, method)),
        pose_(start) {
    if (method == Method::kGradient) {
      ViewpointOptimizerOptions o = options.optimizer;
      o.information.band = options.projection;
      optimizer_ = std::make_unique<ViewpointOptimizer>(o);
    }
  }

  ExplorationRun run() {
    scan();
    record();
    while (distance_ < options_.budget && decisions_ < options_.max_decisions) {
      const OccupancyGrid2D grid = projected();
      const ExplorationDecision decision =
          supervisor_.decide(tree_, grid, pose_, options_.planner_pattern, time_);
      ++decisions_;
      if (decision.kind == ExplorationDecision::Kind::kDone) {
        run_.done = true;
        break;
      }
      if (decision.kind == ExplorationDecision::Kind::kWait) {  // the robot stands and keeps mapping
        time_ += options_.wait_period;
        scan();
        continue;
      }
      const bool optimise = optimizer_ && decision.kind == ExplorationDecision::Kind::kFollowPath;
      follow(optimise ? optimisedPath(decision.path, grid) : decision.path);
    }
    if (run_.samples.back().distance < distance_ || run_.samples.back().decisions < decisions_) record();
    run_.mean_clearance = clearance_count_ ? clearance_sum_ / clearance_count_ : clearance_.at(pose_.position());
    return run_;
  }

 private:
  static ExplorationSupervisorOptions supervisorOptions(const ExplorationLoopOptions& options, Method method) {
    ExplorationSupervisorOptions o = options.supervisor;
    o.exploration.objective = plannerObjective(method);
    o.exploration.base_T_sensor = options.sensor.base_T_camera;
    return o;
  }

  void scan() {
    const Scan s = simulateScan(world_, options_.sensor, pose_, frameSeed(seed_, frames_++));
    integrator_.integrate(tree_, s.cloud, octomap::point3d(s.origin.x(), s.origin.y(), s.origin.z()));
  }

  void record() {
    ExplorationSample sample;
    sample.distance = distance_;
    sample.time = time_;
    sample.decisions = decisions_;
    sample.clearance = clearance_.at(pose_.position());
    sample.metrics = sim::evaluateMap(tree_, world_, options_.metrics);
    run_.samples.push_back(sample);
  }

  /// The planner's grid: the projected map with the obstacles the base ran into.
  OccupancyGrid2D projected() const {
    return RobotTrail::withObstacles(projectToGrid(tree_, options_.projection), contacts_);
  }

  /// roam/ViewpointOptimizer's step: Alg. 4 from T poses along the frontier path, then
  /// A* through the optimised viewpoints; the frontier path where that gives nothing.
  std::vector<PlanarPose> optimisedPath(const std::vector<PlanarPose>& frontier, const OccupancyGrid2D& projected) {
    if (pathLength(frontier) < options_.min_path_length) return frontier;
    std::vector<Eigen::Vector2d> positions;
    for (const PlanarPose& p : frontier) positions.push_back(p.position());
    const OccupancyGrid2D grid = gridWithPlannerKnowledge(projected, supervisor_.trail(), frontier);
    optimizer_->invalidateAll();  // the map changed since the last plan
    const ViewpointOptimization result = optimizer_->optimize(tree_, grid, resamplePath(positions, options_.num_poses));
    const ViewpointPath path = pathThroughViewpoints(grid, frontier.front(), result.poses, options_.viewpoint_path);
    return path.poses.empty() ? frontier : path.poses;
  }

  /// Turns on the spot to `yaw`, scanning every turn_step.
  void turnTo(double yaw) {
    const double delta = wrapAngle(yaw - pose_.yaw);
    const int n = static_cast<int>(std::ceil(std::fabs(delta) / options_.turn_step - 1e-9));
    for (int k = 0; k < n; ++k) {
      pose_.yaw = wrapAngle(pose_.yaw + delta / n);
      time_ += std::fabs(delta) / n / options_.turn_speed;
      scan();
    }
  }

  /// Drives the path pose by pose (turn, then straight steps of at most `step`); stops
  /// early at the budget, where the world blocks the footprint (a contact for the
  /// planner, as roam/PathFollower's stall), or when the goal was seen on the way.
  void follow(const std::vector<PlanarPose>& path) {
    const double footprint = options_.supervisor.footprint_radius;
    double since_check = 0.0;
    for (const PlanarPose& target : path) {
      const Eigen::Vector2d d = target.position() - pose_.position();
      double remaining = d.norm();
      if (remaining > 1e-9) {
        const Eigen::Vector2d direction = d / remaining;
        turnTo(std::atan2(direction.y(), direction.x()));
        while (remaining > 1e-9) {
          const double s = std::min({options_.step, remaining, options_.budget - distance_});
          const Eigen::Vector2d next = pose_.position() + s * direction;
          const double c = clearance_.at(next);
          if (c < footprint) {
            contacts_.push_back(next);
            ++run_.collisions;
            return;
          }
          pose_.x = next.x();
          pose_.y = next.y();
          remaining -= s;
          distance_ += s;
          time_ += s / options_.speed;
          clearance_sum_ += c;
          ++clearance_count_;
          supervisor_.trail().add(next);
          scan();
          if (distance_ >= next_record_) {
            record();
            next_record_ += options_.record_every;
          }
          if (distance_ >= options_.budget) return;
          since_check += s;
          if (since_check >= options_.check_every) {
            since_check = 0.0;
            if (supervisor_.goalExplored(supervisor_.trail().applyTo(projected()))) return;
          }
        }
      }
      turnTo(target.yaw);
    }
  }

  const sim::World& world_;
  const WorldClearance& clearance_;
  const ExplorationLoopOptions& options_;
  const uint64_t seed_;
  SemanticOcTree tree_;
  LabelledCloudIntegrator integrator_;
  ExplorationSupervisor supervisor_;
  std::unique_ptr<ViewpointOptimizer> optimizer_;
  PlanarPose pose_;
  std::vector<Eigen::Vector2d> contacts_;
  uint64_t frames_ = 0;
  double distance_ = 0.0, time_ = 0.0;
  int decisions_ = 0;
  double next_record_ = options_.record_every;
  double clearance_sum_ = 0.0;
  long clearance_count_ = 0;
  ExplorationRun run_;
};

}  // namespace

ExplorationRun runExploration(const sim::World& world, const WorldClearance& clearance, const PlanarPose& start,
                              Method method, const ExplorationLoopOptions& options, uint64_t seed) {
  validate(options);
  return Loop(world, clearance, start, method, options, seed).run();
}

}  // namespace experiments
}  // namespace roam
