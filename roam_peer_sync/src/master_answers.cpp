#include "roam_peer_sync/master_answers.h"

namespace roam {
namespace peer_sync {
namespace {

using XmlRpc::XmlRpcValue;

void expectArray(const XmlRpcValue& v, int min_size, const std::string& what) {
  if (v.getType() != XmlRpcValue::TypeArray || v.size() < min_size)
    throw MasterApiError(what + ": expected a list of at least " + std::to_string(min_size) + " elements");
}

}  // namespace

const XmlRpcValue& answerValue(const XmlRpcValue& answer, const std::string& method) {
  expectArray(answer, 3, method + " answer");
  if (answer[0].getType() != XmlRpcValue::TypeInt) throw MasterApiError(method + " answer: status code is not an int");
  if (static_cast<int>(answer[0]) != 1) {
    const std::string message =
        answer[1].getType() == XmlRpcValue::TypeString ? static_cast<std::string>(answer[1]) : std::string("?");
    throw MasterApiError(method + " failed (code " + std::to_string(static_cast<int>(answer[0])) + "): " + message);
  }
  return answer[2];
}

TopicPublishers parsePublishers(const XmlRpcValue& system_state) {
  expectArray(system_state, 3, "getSystemState");
  const XmlRpcValue& publishers = system_state[0];
  expectArray(publishers, 0, "getSystemState publishers");
  TopicPublishers result;
  for (int i = 0; i < publishers.size(); ++i) {
    const XmlRpcValue& entry = publishers[i];
    expectArray(entry, 2, "getSystemState publisher entry");
    const std::string topic = parseString(entry[0], "getSystemState topic");
    expectArray(entry[1], 0, "getSystemState nodes of " + topic);
    std::vector<std::string>& nodes = result[topic];
    for (int j = 0; j < entry[1].size(); ++j) nodes.push_back(parseString(entry[1][j], "getSystemState node of " + topic));
  }
  return result;
}

TopicTypes parseTopicTypes(const XmlRpcValue& topic_types) {
  expectArray(topic_types, 0, "getTopicTypes");
  TopicTypes result;
  for (int i = 0; i < topic_types.size(); ++i) {
    expectArray(topic_types[i], 2, "getTopicTypes entry");
    result[parseString(topic_types[i][0], "getTopicTypes topic")] = parseString(topic_types[i][1], "getTopicTypes type");
  }
  return result;
}

std::string parseString(const XmlRpcValue& value, const std::string& what) {
  if (value.getType() != XmlRpcValue::TypeString) throw MasterApiError(what + ": expected a string");
  return static_cast<std::string>(value);
}

}  // namespace peer_sync
}  // namespace roam
