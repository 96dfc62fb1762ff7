#include "bvh_reader.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace signwright::test {
namespace {

class Tokens {
 public:
  explicit Tokens(std::string_view text) : stream_(std::string(text)) {}
  bool next(std::string& token) { return static_cast<bool>(stream_ >> token); }
  bool expect(std::string_view wanted, std::string& error) {
    std::string token;
    if (next(token) && token == wanted) return true;
    error = "expected '" + std::string(wanted) + "', found '" + token + "'";
    return false;
  }
  bool number(double& value, std::string& error) {
    std::string token;
    if (!next(token)) {
      error = "expected a number at the end";
      return false;
    }
    std::size_t used = 0;
    try {
      value = std::stod(token, &used);
    } catch (...) {
      used = 0;
    }
    if (used != token.size()) {
      error = "expected a number, found '" + token + "'";
      return false;
    }
    return true;
  }

 private:
  std::istringstream stream_;
};

// Reads the body of a ROOT or JOINT after its name: { OFFSET CHANNELS children }.
bool readJoint(Tokens& tokens, BvhFile& file, int self, std::string& error) {
  if (!tokens.expect("{", error) || !tokens.expect("OFFSET", error)) return false;
  for (int a = 0; a < 3; ++a) {
    if (!tokens.number(file.nodes[static_cast<std::size_t>(self)].offset[a], error)) return false;
  }
  if (!tokens.expect("CHANNELS", error)) return false;
  double count = 0;
  if (!tokens.number(count, error)) return false;
  file.nodes[static_cast<std::size_t>(self)].firstChannel = file.channelCount;
  for (int c = 0; c < static_cast<int>(count); ++c) {
    std::string channel;
    tokens.next(channel);
    if (channel.size() != 9 || (channel[0] != 'X' && channel[0] != 'Y' && channel[0] != 'Z') ||
        (channel.substr(1) != "position" && channel.substr(1) != "rotation")) {
      error = "unknown channel '" + channel + "'";
      return false;
    }
    file.nodes[static_cast<std::size_t>(self)].channels.push_back(channel);
  }
  file.channelCount += static_cast<std::size_t>(count);
  std::string token;
  while (tokens.next(token)) {
    if (token == "}") return true;
    BvhNode child;
    child.parent = self;
    if (token == "JOINT") {
      tokens.next(child.name);
      file.nodes.push_back(child);
      if (!readJoint(tokens, file, static_cast<int>(file.nodes.size()) - 1, error)) return false;
    } else if (token == "End") {
      if (!tokens.expect("Site", error) || !tokens.expect("{", error) ||
          !tokens.expect("OFFSET", error))
        return false;
      child.endSite = true;
      child.name = file.nodes[static_cast<std::size_t>(self)].name + "/End Site";
      for (int a = 0; a < 3; ++a) {
        if (!tokens.number(child.offset[a], error)) return false;
      }
      if (!tokens.expect("}", error)) return false;
      file.nodes.push_back(child);
    } else {
      error =
          "unexpected '" + token + "' in joint " + file.nodes[static_cast<std::size_t>(self)].name;
      return false;
    }
  }
  error = "the hierarchy ends inside a joint";
  return false;
}

glm::dmat4 channelRotation(char axis, double degrees) {
  const double radians = degrees * std::numbers::pi / 180.0;
  const glm::dvec3 about = axis == 'X'   ? glm::dvec3(1, 0, 0)
                           : axis == 'Y' ? glm::dvec3(0, 1, 0)
                                         : glm::dvec3(0, 0, 1);
  return glm::rotate(glm::dmat4(1.0), radians, about);
}

}  // namespace

int BvhFile::find(std::string_view name) const {
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].name == name) return static_cast<int>(n);
  }
  return -1;
}

BvhFile readBvh(std::string_view text, std::string& error) {
  BvhFile file;
  error.clear();
  Tokens tokens(text);
  if (!tokens.expect("HIERARCHY", error) || !tokens.expect("ROOT", error)) return file;
  BvhNode root;
  tokens.next(root.name);
  file.nodes.push_back(root);
  if (!readJoint(tokens, file, 0, error)) return file;
  if (!tokens.expect("MOTION", error) || !tokens.expect("Frames:", error)) return file;
  double frames = 0;
  if (!tokens.number(frames, error)) return file;
  file.frameCount = static_cast<std::size_t>(frames);
  if (!tokens.expect("Frame", error) || !tokens.expect("Time:", error) ||
      !tokens.number(file.frameTime, error))
    return file;
  for (std::size_t f = 0; f < file.frameCount; ++f) {
    std::vector<double> values(file.channelCount);
    for (double& value : values) {
      if (!tokens.number(value, error)) {
        error = "frame " + std::to_string(f) + ": " + error;
        return file;
      }
    }
    file.frames.push_back(std::move(values));
  }
  std::string extra;
  if (tokens.next(extra)) error = "more values than Frames: says ('" + extra + "')";
  return file;
}

std::vector<glm::dvec3> bvhPositions(const BvhFile& file, std::size_t frame) {
  std::vector<glm::dmat4> world(file.nodes.size());
  std::vector<glm::dvec3> positions(file.nodes.size());
  const std::vector<double>& values = file.frames.at(frame);
  for (std::size_t n = 0; n < file.nodes.size(); ++n) {
    const BvhNode& node = file.nodes[n];
    glm::dvec3 translation = node.offset;
    glm::dmat4 rotation(1.0);
    for (std::size_t c = 0; c < node.channels.size(); ++c) {
      const std::string& channel = node.channels[c];
      const double value = values.at(node.firstChannel + c);
      const int axis = channel[0] - 'X';
      if (channel.substr(1) == "position") {
        translation[axis] += value;
      } else {
        rotation = rotation * channelRotation(channel[0], value);
      }
    }
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), translation) * rotation;
    world[n] = node.parent < 0 ? local : world[static_cast<std::size_t>(node.parent)] * local;
    positions[n] = glm::dvec3(world[n][3]);
  }
  return positions;
}

}  // namespace signwright::test
