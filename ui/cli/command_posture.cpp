// signwright posture fk | schema
#include <array>
#include <cstdio>
#include <iostream>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "command.hpp"
#include "lexicon_access.hpp"
#include "posture_input.hpp"
#include "signwright/app/avatar_choice.hpp"
#include "signwright/app/session.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/conventions_doc.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright::cli {
namespace {

std::string vec3Text(glm::vec3 v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%8.4f %8.4f %8.4f", double(v.x), double(v.y), double(v.z));
  return buffer;
}

// The avatar's joints that stand for canonical joints (named as they are), posed: world
// positions by canonical name.
struct AvatarJoints {
  std::string id, file, lacks;
  std::vector<std::pair<std::string, glm::vec3>> joints;  // in canonical order
};

std::optional<AvatarJoints> avatarJoints(CommandContext& ctx, const std::string& asked,
                                         const Posture& posture, int& exitCode) {
  auto registry = app::loadPlugins(sessionOptions(ctx));
  auto choice = app::chooseAvatar(*registry, asked);
  if (!choice) {
    exitCode = ctx.fail(kExitBadInput, "--avatar: " + choice.error().message);
    return std::nullopt;
  }
  auto body = app::makeAvatar(*registry, *choice);
  auto skeleton = body ? (*body)->skeleton() : Result<plugin::BodySkeleton>(body.error());
  if (!skeleton) {
    exitCode =
        ctx.fail(choice->file.empty() ? kExitFailed : kExitBadInput, skeleton.error().message);
    return std::nullopt;
  }
  std::vector<plugin::JointTransform> local(skeleton->joints.size());
  if (Status posed = (*body)->pose(posture, local); !posed) {
    exitCode = ctx.fail(kExitFailed, posed.error().message);
    return std::nullopt;
  }
  std::vector<int> parents;
  for (const plugin::BodyJoint& joint : skeleton->joints) parents.push_back(joint.parent);
  std::vector<glm::mat4> world(local.size());
  plugin::worldMatrices(parents, local, world);
  AvatarJoints out{choice->plugin, choice->file.string(), app::avatarLacks(**body), {}};
  for (std::string_view name : canonicalSkeleton().names()) {
    for (std::size_t j = 0; j < skeleton->joints.size(); ++j) {
      if (skeleton->joints[j].name == name) out.joints.emplace_back(name, glm::vec3(world[j][3]));
    }
  }
  if (!out.lacks.empty()) {
    ctx.err << "signwright: " << (out.file.empty() ? out.id : out.file)
            << ": the avatar lacks: " << out.lacks << '\n';
  }
  return out;
}

int runFk(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--avatar"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (args.positionals().size() > 1)
    return ctx.fail(kExitBadInput, "takes one posture file (or -)");
  std::optional<std::string> path;
  if (!args.positionals().empty()) path = args.positionals()[0];
  int exitCode = kExitOk;
  auto posture = loadPostureArgument(ctx, path, exitCode);
  if (!posture) return exitCode;

  std::array<glm::mat4, kCanonicalJointCount> world;
  fillComputedFields(*posture, world);
  const Skeleton& skeleton = canonicalSkeleton();

  if (const auto asked = args.option("--avatar")) {
    const auto avatar = avatarJoints(ctx, *asked, *posture, exitCode);
    if (!avatar) return exitCode;
    if (args.flag("--json")) {
      auto document = postureToJson(*posture);
      document["avatar"] = {{"plugin", avatar->id},
                            {"file", avatar->file.empty() ? nlohmann::ordered_json()
                                                          : nlohmann::ordered_json(avatar->file)},
                            {"lacks", avatar->lacks}};
      auto joints = nlohmann::ordered_json::object();
      for (const auto& [name, p] : avatar->joints) {
        joints[name] = {shortestDouble(p.x), shortestDouble(p.y), shortestDouble(p.z)};
      }
      document["joints"] = std::move(joints);
      ctx.out << document.dump(2) << '\n';
      return kExitOk;
    }
    ctx.out << "Avatar " << (avatar->file.empty() ? avatar->id : avatar->file)
            << ": joint world positions (m), body frame: +X signer's left, +Y up, +Z forward\n";
    for (const auto& [name, p] : avatar->joints) {
      std::string padded = name;
      padded.resize(16, ' ');
      ctx.out << "  " << padded << vec3Text(p) << '\n';
    }
    return kExitOk;
  }

  if (args.flag("--json")) {
    auto document = postureToJson(*posture);
    auto joints = nlohmann::ordered_json::object();
    for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
      const glm::vec3 p(world[j][3]);
      joints[skeleton.names()[j]] = {shortestDouble(p.x), shortestDouble(p.y), shortestDouble(p.z)};
    }
    document["joints"] = std::move(joints);
    ctx.out << document.dump(2) << '\n';
    return kExitOk;
  }
  const PostureComputed& c = posture->computed;
  ctx.out << "Body frame (m): +X signer's left, +Y up, +Z forward\n";
  ctx.out << "              x        y        z\n";
  for (Side side : {Side::Right, Side::Left}) {
    const std::size_t s = sideIndex(side);
    const char* name = side == Side::Right ? "right" : "left";
    ctx.out << name << " palm centre      " << vec3Text(c.palmCenter[s]) << '\n';
    ctx.out << name << " palm faces       " << vec3Text(c.palmOrientation[s]) << '\n';
    ctx.out << name << " fingers point    " << vec3Text(c.palmDirection[s]) << '\n';
    ctx.out << name << " elbow centre     " << vec3Text(c.elbowCenter[s]) << '\n';
  }
  ctx.out << "\nJoint world positions (m):\n";
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    std::string name = skeleton.names()[j];
    name.resize(16, ' ');
    ctx.out << "  " << name << vec3Text(glm::vec3(world[j][3])) << '\n';
  }
  return kExitOk;
}

int runSchema(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json", "--markdown"}, {});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (!args.positionals().empty()) return ctx.fail(kExitBadInput, "takes no arguments");
  if (args.flag("--markdown")) {
    ctx.out << conventionsMarkdown();
    return kExitOk;
  }
  if (args.flag("--json")) {
    auto list = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < kDofCount; ++i) {
      const DofInfo& info = dofTable()[i];
      list.push_back({{"path", dofDisplayPath(static_cast<Dof>(i))},
                      {"unit", unitSymbol(info.unit)},
                      {"min", shortestDouble(info.min)},
                      {"max", shortestDouble(info.max)},
                      {"default", shortestDouble(info.defaultValue)},
                      {"zero", info.zero},
                      {"sign", info.sign},
                      {"source", info.source}});
    }
    ctx.out << nlohmann::ordered_json{{"dofs", list}}.dump(2) << '\n';
    return kExitOk;
  }
  for (std::size_t i = 0; i < kDofCount; ++i) {
    const DofInfo& info = dofTable()[i];
    std::string path = dofDisplayPath(static_cast<Dof>(i));
    path.resize(26, ' ');
    ctx.out << path << ' ' << unitSymbol(info.unit) << "\t[" << formatFloat(info.min) << ", "
            << formatFloat(info.max) << "]\t" << info.sign << '\n';
  }
  return kExitOk;
}

const CommandRegistration posture{
    {"posture", "work with posture documents (signwright.posture/1)",
     "usage: signwright posture SUBCOMMAND ...\n\n"
     "A posture is every parameter of the body at one moment. See docs/conventions.md\n"
     "for each DOF's unit, zero position, sign and range.\n",
     nullptr}};

const CommandRegistration fk{
    {"posture fk", "forward kinematics: palm and elbow centres and every joint's position",
     "usage: signwright posture fk [FILE|-] [--json] [--avatar FILE|ID]\n\n"
     "Reads a posture document (FILE, or stdin with '-' or when stdin is not a terminal; the\n"
     "neutral posture otherwise) and prints the palm centres, palm orientations (palm normals),\n"
     "finger directions and elbow centres in the body frame, and every joint's world position.\n"
     "With --json prints the posture document with its computed fields filled in\n"
     "(rHand.palmCenter, rForearm.elbowCenter, ...) plus a 'joints' table of world positions.\n"
     "With --avatar (an avatar file .vrm/.glb/.gltf, an avatar's id or a body model plugin;\n"
     "see signwright avatars) the joints are the avatar's, posed by it, under the canonical\n"
     "names of the joints it has (an avatar file's palm centres included); what the avatar\n"
     "lacks is said on stderr, and with --json in avatar.lacks.\n"
     "A bad document or avatar file exits with status 2 and says why.\n",
     runFk}};

const CommandRegistration schema{
    {"posture schema", "list every posture DOF with unit, range and sign",
     "usage: signwright posture schema [--json | --markdown]\n\n"
     "Prints the DOF schema. --markdown prints docs/conventions.md as generated from it.\n",
     runSchema}};

}  // namespace
}  // namespace signwright::cli
