#pragma once
// The BVH tests' own reader: HIERARCHY (ROOT, JOINT, End Site, OFFSET, CHANNELS) and MOTION, then
// forward kinematics with each joint's channels applied in the order it declares them. Written
// for the tests from the format's description, independent of the exporter's code.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace signwright::test {

struct BvhNode {
  std::string name;  // End Sites: "<parent's name>/End Site"
  int parent = -1;
  bool endSite = false;
  glm::dvec3 offset{0.0};
  std::vector<std::string> channels;  // "Xposition", "Zrotation", ...
  std::size_t firstChannel = 0;       // index of its first value on a frame's line
};

struct BvhFile {
  std::vector<BvhNode> nodes;  // in the file's order, parents first
  std::size_t frameCount = 0;  // "Frames:"
  double frameTime = 0.0;      // "Frame Time:"
  std::size_t channelCount = 0;
  std::vector<std::vector<double>> frames;  // one line of values per frame
  int find(std::string_view name) const;    // -1 when absent
};

// Reads a BVH file's text; `error` receives what is wrong (empty when it reads).
BvhFile readBvh(std::string_view text, std::string& error);

// The position of every node at `frame` (the file's units), by forward kinematics: a node's
// transform is its parent's times T(OFFSET + position channels) times the rotation channels in
// their declared order.
std::vector<glm::dvec3> bvhPositions(const BvhFile& file, std::size_t frame);

}  // namespace signwright::test
