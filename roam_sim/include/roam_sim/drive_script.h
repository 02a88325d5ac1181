#ifndef ROAM_SIM_DRIVE_SCRIPT_H
#define ROAM_SIM_DRIVE_SCRIPT_H

// A scripted path for a differential-drive base: a list of constant velocity commands,
// each held for a while. scripts/record_bag drives a simulated robot with it
// (rosrun roam drive_script) to record the fixture bags.

#include <string>
#include <vector>

namespace roam {
namespace sim {

/// Hold (linear, angular) for `seconds`.
struct DriveSegment {
  double linear = 0.0;   ///< [m/s] forward
  double angular = 0.0;  ///< [rad/s] counter-clockwise
  double seconds = 0.0;
};

/// Velocity command at a time into the script.
struct DriveCommand {
  double linear = 0.0;   ///< [m/s]
  double angular = 0.0;  ///< [rad/s]
};

class DriveScript {
 public:
  /// Script text: one segment per line, "linear angular seconds"; `#` starts a comment,
  /// blank lines are ignored. Throws std::runtime_error naming the line when a line is
  /// malformed, a number not finite, seconds not positive, or there is no segment.
  static DriveScript parse(const std::string& text);
  /// A file of that format; throws std::runtime_error when it cannot be read.
  static DriveScript fromFile(const std::string& path);
  /// Built-in scripts (see builtinNames()):
  ///   turn_in_place  one full turn on the spot at 0.6 rad/s;
  ///   square         a 1 m square to the left (0.5 m/s straight, 90 degree turns on the
  ///                  spot at 1 rad/s), ending where it started (14.3 s).
  /// Throws std::invalid_argument for another name.
  static DriveScript builtin(const std::string& name);
  static std::vector<std::string> builtinNames();
  /// builtin(name_or_path) for a built-in name, fromFile(name_or_path) otherwise.
  static DriveScript named(const std::string& name_or_path);

  const std::vector<DriveSegment>& segments() const { return segments_; }
  /// Sum of the segments' durations [s].
  double duration() const;
  /// The command at `t` seconds after the start: segment i covers [start_i, start_i +
  /// seconds_i), and from duration() on the script starts again. Zero for t < 0.
  DriveCommand at(double t) const;

 private:
  explicit DriveScript(std::vector<DriveSegment> segments) : segments_(std::move(segments)) {}
  std::vector<DriveSegment> segments_;
};

}  // namespace sim
}  // namespace roam

#endif
