// run_exploration: the in-process exploration runs of scripts/experiments (ssmi2d,
// gradient2d, precision3d): one procedural world, several random free starts, several
// methods, each run a closed loop of roam_experiments/exploration_loop.h. Writes one
// CSV row per recorded sample (every --record-m metres of travel) and, with
// --classes-csv, one row per class of every run's final map (Fig. 4.8b).
//
// Usage: run_exploration --classes FILE --csv FILE [options]   (--help lists them)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "roam_experiments/experiment_options.h"
#include "roam_sim/sim_classes.h"
#include "roam_sim/world_loader.h"
#include "semantic_octomap/class_palette_file.h"

namespace {

using namespace roam;
using namespace roam::experiments;

const char* kUsage = R"(run_exploration --classes FILE --csv FILE [options]
  --experiment NAME     written into every row (default "run")
  --world W             office (default) or village
  --world-size M        [m] (default 12 office, 50 village as scripts/team; at 40 m seeds 0 and 3 have no room for every object)
  --world-seed N        procedural seed (default 0)
  --door-width M        [m] office doors (default 2.0, as scripts/explore)
  --starts N            random free start poses (default 3), drawn from the world seed
  --methods LIST        comma separated: frontier,fsmi,ssmi,gradient (default frontier,fsmi,ssmi)
  --sensor S            planar: a level 90 deg 10 m fan of 64 beams (Sec. 4.5.1, 5.5.1; the
                        map is scored in the sensor's 0.2 m layer); camera: the simulated
                        RGB-D camera (87 deg, pitched 0.1 rad down, scored in the whole world)
  --camera-size WxH     camera pixels (default 80x60)
  --palette P           multi (default: the classes file) or binary (one class, Sec. 4.5.1)
  --budget-m D          [m] of travel per run (default 40)
  --collision-weight G  gradient: gamma_c of (5.12) (default Sec. 5.5's 5e-4)
  --overlap-weight G    gradient: gamma_q of (5.12) (default Sec. 5.5's 1)
  --record-m D          [m] between recorded samples (default 0.5)
  --csv FILE            the samples
  --classes-csv FILE    per run and class: predicted, true positives, precision, recall
)";

struct Args {
  std::string experiment = "run", world = "office", classes, csv, classes_csv, sensor = "planar", palette = "multi";
  double world_size = 0.0, door_width = 2.0, budget = 40.0, record = 0.5;
  double collision_weight = ViewpointObjectiveOptions().collision_weight;
  double overlap_weight = ViewpointObjectiveOptions().overlap_weight;
  uint32_t world_seed = 0;
  int starts = 3, camera_width = 80, camera_height = 60;
  std::vector<Method> methods = {Method::kFrontier, Method::kFsmi, Method::kSsmi};
};

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "run_exploration: " << error << "\n" << kUsage;
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--help") usage("help");
    if (i + 1 >= argc) usage(key + " needs a value");
    const std::string v = argv[i + 1];
    try {
      if (key == "--experiment") a.experiment = v;
      else if (key == "--world") a.world = v;
      else if (key == "--world-size") a.world_size = std::stod(v);
      else if (key == "--world-seed") a.world_seed = static_cast<uint32_t>(std::stoul(v));
      else if (key == "--door-width") a.door_width = std::stod(v);
      else if (key == "--starts") a.starts = std::stoi(v);
      else if (key == "--sensor") a.sensor = v;
      else if (key == "--palette") a.palette = v;
      else if (key == "--budget-m") a.budget = std::stod(v);
      else if (key == "--record-m") a.record = std::stod(v);
      else if (key == "--collision-weight") a.collision_weight = std::stod(v);
      else if (key == "--overlap-weight") a.overlap_weight = std::stod(v);
      else if (key == "--classes") a.classes = v;
      else if (key == "--csv") a.csv = v;
      else if (key == "--classes-csv") a.classes_csv = v;
      else if (key == "--camera-size") {
        if (std::sscanf(v.c_str(), "%dx%d", &a.camera_width, &a.camera_height) != 2) usage("--camera-size is WxH");
      } else if (key == "--methods") {
        a.methods.clear();
        std::stringstream list(v);
        for (std::string m; std::getline(list, m, ',');) a.methods.push_back(methodFromString(m));
      } else {
        usage("unknown option " + key);
      }
    } catch (const std::logic_error& e) {  // std::stod / stoi and methodFromString
      usage("bad value '" + v + "' for " + key + ": " + e.what());
    }
  }
  if (a.classes.empty() || a.csv.empty()) usage("--classes and --csv are required");
  if (a.sensor != "planar" && a.sensor != "camera") usage("--sensor must be planar or camera");
  if (a.palette != "multi" && a.palette != "binary") usage("--palette must be multi or binary");
  if (a.starts < 1 || a.methods.empty()) usage("--starts and --methods need at least one");
  if (a.world_size == 0.0) a.world_size = a.world == "office" ? 12.0 : 50.0;
  return a;
}

std::ofstream openCsv(const std::string& path, const std::string& header) {
  std::ifstream existing(path);
  const bool fresh = !existing.good() || existing.peek() == std::ifstream::traits_type::eof();
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error("cannot write " + path);
  if (fresh) out << header << "\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  try {
    const ClassPalette palette = readClassPaletteFile(a.classes);
    sim::WorldSpec spec;
    spec.world = a.world;
    spec.seed = a.world_seed;
    spec.size = a.world_size;
    spec.door_width = a.door_width;
    const sim::LoadedWorld loaded = sim::loadWorld(spec);
    const WorldClearance clearance(loaded.world, ClearanceOptions());
    ExperimentSetup setup;
    setup.sensor = a.sensor == "planar" ? ExperimentSetup::Sensor::kPlanarFan : ExperimentSetup::Sensor::kCamera;
    setup.binary = a.palette == "binary";
    setup.camera_width = a.camera_width;
    setup.camera_height = a.camera_height;
    setup.budget = a.budget;
    setup.record_every = a.record;
    // config/classes_*.yaml traversable_classes
    setup.traversable_classes = a.world == "office" ? std::vector<uint16_t>{sim::office::kFloor}
                                                    : std::vector<uint16_t>{sim::village::kAsphalt,
                                                                            sim::village::kDirtRoad,
                                                                            sim::village::kGrass};
    ExplorationLoopOptions options = experimentOptions(setup, palette, loaded.world);
    options.optimizer.objective.collision_weight = a.collision_weight;
    options.optimizer.objective.overlap_weight = a.overlap_weight;
    options.optimizer.objective.validate();
    // Starts clear of the base's inflated radius, drawn from the world's seed.
    const std::vector<PlanarPose> starts =
        clearance.randomFreePoses(a.starts, options.supervisor.exploration.path.robot_radius + 0.1, a.world_seed + 1);

    std::ofstream csv = openCsv(a.csv,
                                "experiment,world,world_seed,start,method,palette,sensor,sample,distance_m,time_s,"
                                "decisions,ground_coverage,volume_coverage,box_entropy,normalised_entropy,clearance_m,"
                                "final,done,collisions,mean_clearance_m,run_s");
    std::ofstream classes_csv;
    if (!a.classes_csv.empty())
      classes_csv = openCsv(a.classes_csv,
                            "experiment,world,world_seed,start,method,palette,class_id,class_name,predicted,"
                            "true_positives,precision,actual,recall");
    for (size_t s = 0; s < starts.size(); ++s)
      for (Method method : a.methods) {
        const auto t0 = std::chrono::steady_clock::now();
        const uint64_t seed = (static_cast<uint64_t>(a.world_seed) << 16) ^ s;
        const ExplorationRun run = runExploration(loaded.world, clearance, starts[s], method, options, seed);
        const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::string id = a.experiment + "," + a.world + "," + std::to_string(a.world_seed) + "," +
                               std::to_string(s) + "," + toString(method) + "," + a.palette;
        for (size_t i = 0; i < run.samples.size(); ++i) {
          const ExplorationSample& x = run.samples[i];
          char row[400];
          std::snprintf(row, sizeof(row), ",%s,%zu,%.3f,%.2f,%d,%.5f,%.5f,%.5f,%.5f,%.3f,%d,%d,%d,%.4f,%.2f",
                        a.sensor.c_str(), i, x.distance, x.time, x.decisions, x.metrics.ground_coverage,
                        x.metrics.volume_coverage, x.metrics.box_entropy, x.metrics.normalised_entropy, x.clearance,
                        i + 1 == run.samples.size(), run.done, run.collisions, run.mean_clearance, run_s);
          csv << id << row << "\n";
        }
        const sim::MapMetrics& last = run.samples.back().metrics;
        if (classes_csv.is_open())
          for (const sim::ClassScores& c : last.classes) {
            const int index = palette.indexOf(c.class_id);
            char row[300];
            std::snprintf(row, sizeof(row), ",%u,%s,%zu,%zu,%.5f,%zu,%.5f", c.class_id,
                          index >= 0 ? palette.at(index).name.c_str() : "?", c.predicted, c.true_positives,
                          c.precision(), c.actual, c.recall());
            classes_csv << id << row << "\n";
          }
        std::printf("%s world %u start %zu %-8s: %.1f m, coverage %.3f, box entropy %.3f, clearance %.2f m, %s, %.1f s\n",
                    a.experiment.c_str(), a.world_seed, s, toString(method).c_str(), run.samples.back().distance,
                    last.ground_coverage, last.box_entropy, run.mean_clearance, run.done ? "done" : "budget", run_s);
        std::fflush(stdout);
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_exploration: %s\n", e.what());
    return 1;
  }
  return 0;
}
