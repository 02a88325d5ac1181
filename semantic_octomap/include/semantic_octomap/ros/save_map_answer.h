#ifndef SEMANTIC_OCTOMAP_ROS_SAVE_MAP_ANSWER_H
#define SEMANTIC_OCTOMAP_ROS_SAVE_MAP_ANSWER_H

#include <roam/SaveMap.h>

#include <cstddef>
#include <functional>
#include <string>

namespace roam {

/// The answer of a roam/SaveMap service (the mapper's ~save_map, the consensus node's
/// ~save_team_map): `save` writes the map `what` names ("", "of the team map") to
/// `path` and returns its leaves, or throws std::runtime_error, whose text becomes the
/// answer's message. Logged as INFO or ERROR under `logger` (a nodelet's getName()),
/// prefixed with `service`. Always true: a failure is an answer, not a broken service.
bool answerSaveMap(const std::string& logger, const std::string& service, const std::string& what,
                   const std::string& path, const std::function<size_t(const std::string&)>& save,
                   roam::SaveMap::Response& res);

}  // namespace roam

#endif
