// ROS messages as the bytes on the wire, for the fuzz targets that take a whole message
// (ros::serialization only: no roscore, no roscpp transport).
#ifndef ROAM_FUZZ_ROS_BYTES_H
#define ROAM_FUZZ_ROS_BYTES_H

#include <ros/serialization.h>

#include <cstdint>
#include <vector>

namespace roam::fuzz {

/// ros::serialization::IStream that checks an array's length prefix against the bytes
/// left before it allocates the array. ros::serialization resizes a vector to the
/// length a message declares (up to 2^32 elements, whatever the message's size) and
/// only then notices the overrun: roscpp does so before any ROAM callback runs, so
/// that is not ROAM's to fuzz, and it would drown the targets in out-of-memory reports.
/// Every element of the messages fuzzed here takes at least one byte (no empty
/// messages, no vector<bool>), so a longer prefix is an overrun anyway.
struct BoundedIStream : ros::serialization::IStream {
  using IStream::IStream;
  template <class T>
  void next(T& t) {
    deserialize(*this, t);  // ros::serialization's (found through the base class), or the one below
  }
};

template <class T, class Allocator>
void deserialize(BoundedIStream& stream, std::vector<T, Allocator>& v) {
  uint32_t length;
  stream.next(length);
  if (length > stream.getLength()) ros::serialization::throwStreamOverrun();
  v.resize(length);
  for (T& element : v) stream.next(element);
}

/// `message` from `size` bytes; false when they end before it does (StreamOverrunException).
template <class M>
bool fromBytes(const uint8_t* data, size_t size, M& message) {
  BoundedIStream stream(const_cast<uint8_t*>(data), static_cast<uint32_t>(size));
  try {
    ros::serialization::Serializer<M>::read(stream, message);
  } catch (const ros::serialization::StreamOverrunException&) {
    return false;
  }
  return true;
}

template <class M>
std::vector<uint8_t> toBytes(const M& message) {
  std::vector<uint8_t> bytes(ros::serialization::serializationLength(message));
  ros::serialization::OStream stream(bytes.data(), static_cast<uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, message);
  return bytes;
}

}  // namespace roam::fuzz

#endif
