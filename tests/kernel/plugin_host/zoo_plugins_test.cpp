// The zoo's valid plugins, one per interface, loaded from their shared libraries and used through
// the interfaces the way the editor will.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/plugin/importer.hpp"
#include "signwright/kernel/plugin/input_device.hpp"
#include "signwright/kernel/plugin/notation_system.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "zoo_test_support.hpp"

namespace signwright::plugin::test {
namespace {

using nlohmann::ordered_json;

class ZooPlugin : public ::testing::Test {
 protected:
  void SetUp() override { registry = zooRegistry(); }
  std::unique_ptr<PluginRegistry> registry;
};

TEST_F(ZooPlugin, BodyModelMapsThePostureOntoItsJoints) {
  auto model = registry->create<BodyModel>("org.signwright.zoo.stick-figure");
  ASSERT_TRUE(model.ok()) << model.error().message;
  auto skeleton = (*model)->skeleton();
  ASSERT_TRUE(skeleton.ok()) << skeleton.error().message;
  ASSERT_EQ(skeleton->joints.size(), 4u);
  EXPECT_EQ(skeleton->joints[2].name, "rElbow");
  EXPECT_EQ(skeleton->joints[2].parent, 1);

  Posture posture = Posture::neutral();
  posture[Dof::rForearm_bendA] = 90.0f;
  std::vector<JointTransform> local((*model)->jointCount());
  ASSERT_TRUE((*model)->pose(posture, local).ok());
  // A 90 degree elbow flexion swings the forearm (0, -0.26, 0) forward to +Z.
  const glm::vec3 forearm = local[2].rotation * local[3].translation;
  EXPECT_NEAR(forearm.x, 0.0f, 1e-6f);
  EXPECT_NEAR(forearm.y, 0.0f, 1e-6f);
  EXPECT_NEAR(forearm.z, 0.26f, 1e-6f);

  std::vector<JointTransform> tooFew(2);
  EXPECT_EQ((*model)->pose(posture, tooFew).error().message,
            "pose: room for 2 joint transforms; the body model has 4 joints");
}

TEST_F(ZooPlugin, BodyModelHasLevelsOfDetailMorphTargetsAndVariants) {
  auto model = registry->instance<BodyModel>("org.signwright.zoo.stick-figure");
  ASSERT_TRUE(model.ok()) << model.error().message;
  BodyModel& body = **model;
  ASSERT_EQ(body.levelOfDetailCount(), 2u);
  auto fine = body.levelOfDetail(0);
  auto coarse = body.levelOfDetail(1);
  ASSERT_TRUE(fine.ok()) << fine.error().message;
  ASSERT_TRUE(coarse.ok()) << coarse.error().message;
  EXPECT_GT(fine->meshes[0].indices.size(), coarse->meshes[0].indices.size());
  EXPECT_EQ(body.levelOfDetail(2).error().message,
            "level of detail 2 does not exist (the body model has 2)");

  ASSERT_EQ(body.morphTargetNames(), std::vector<std::string>{"smile"});
  Posture happy = Posture::neutral();
  happy[Field::head_facialID] = 4;
  happy[Dof::head_facialDegree] = 0.75f;
  float weight = -1.0f;
  ASSERT_TRUE(body.morphWeights(happy, std::span<float>(&weight, 1)).ok());
  EXPECT_FLOAT_EQ(weight, 0.75f);
  // Its facial choices: every kernel value, but it shows only neutral ones and its smile.
  auto choices = body.facialChoices();
  ASSERT_TRUE(choices.ok()) << choices.error().message;
  for (const FacialChoice& choice : *choices) {
    const bool smile = choice.part == FacialPart::Expression && choice.value == 4;
    EXPECT_EQ(choice.shown, choice.value == 0 || smile) << choice.name;
    if (smile) {
      EXPECT_EQ(choice.name, "smile");
    }
  }

  const float adultTrunk = body.skeleton()->joints[1].rest.translation.y;
  EXPECT_EQ(body.selectVariant("giant").error().message,
            "variant 'giant' is not one of 'adult', 'child'");
  ASSERT_TRUE(body.selectVariant("child").ok());
  EXPECT_EQ(body.selectedVariant(), "child");
  EXPECT_FLOAT_EQ(body.skeleton()->joints[1].rest.translation.y, adultTrunk * 0.6f);
  ASSERT_TRUE(body.selectVariant("adult").ok());
}

TEST_F(ZooPlugin, RendererDrawsABodyModelFromAnotherPlugin) {
  auto renderer = registry->create<Renderer>("org.signwright.zoo.dots");
  auto model = registry->create<BodyModel>("org.signwright.zoo.stick-figure");
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  ASSERT_TRUE(model.ok()) << model.error().message;
  Posture posture = Posture::neutral();
  Scene scene;
  scene.bodyModel = model->get();
  scene.posture = &posture;
  scene.backgroundColour = {0.0f, 0.0f, 1.0f, 1.0f};
  scene.style = "inverse";
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  auto image = (*renderer)->drawImage(scene, 64, 48);
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->rgba.size(), 64u * 48u * 4u);
  auto pixel = [&](int x, int y) {
    const std::size_t p = (static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)) * 4;
    return std::array<int, 4>{image->rgba[p], image->rgba[p + 1], image->rgba[p + 2],
                              image->rgba[p + 3]};
  };
  EXPECT_EQ(pixel(0, 0), (std::array<int, 4>{0, 0, 255, 255}));        // background
  EXPECT_EQ(pixel(32, 24), (std::array<int, 4>{255, 255, 255, 255}));  // the root at the origin

  // Bending the elbow moves the wrist's dot: the images differ.
  posture[Dof::rForearm_bendA] = 120.0f;
  scene.camera.position = {3.0f, 0.0f, 0.0f};  // from the side, where the bend shows
  auto bent = (*renderer)->drawImage(scene, 64, 48);
  posture[Dof::rForearm_bendA] = 0.0f;
  auto straight = (*renderer)->drawImage(scene, 64, 48);
  ASSERT_TRUE(straight.ok() && bent.ok());
  EXPECT_NE(straight->rgba, bent->rgba);

  // The interface checks the scene before the plugin sees it.
  scene.style = "watercolour";
  EXPECT_EQ((*renderer)->drawImage(scene, 64, 48).error().message,
            "scene.style: 'watercolour' is not one of 'dots', 'inverse'");
  scene.style.clear();
  EXPECT_EQ((*renderer)->draw(scene, {0, 0, 0, 64, 48}).error().message,
            "the zoo renderer has no OpenGL code: it draws offscreen only (drawImage)");
}

TEST_F(ZooPlugin, NotationParsesValidatesFormatsAndTranscribes) {
  auto notation = registry->instance<NotationSystem>("org.signwright.zoo.flex");
  ASSERT_TRUE(notation.ok()) << notation.error().message;
  const NotationSystem& flex = **notation;
  EXPECT_EQ(flex.info().id, "zoo-flex");

  auto document = flex.parse("I4 M4 R4 P4");
  ASSERT_TRUE(document.ok()) << document.error().message;
  EXPECT_EQ((*document)["format"], "signwright.notation.zoo-flex/1");
  EXPECT_EQ((*document)["fingers"]["thumb"], 0);
  EXPECT_EQ((*document)["fingers"]["ring"], 4);
  EXPECT_EQ(flex.format(*document).value(), "T0 I4 M4 R4 P4");

  const auto issues = flex.validate("T0 X2 I9 T1");
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].offset, 3u);
  EXPECT_EQ(issues[0].reason, "'X' is not a finger (T I M R P)");
  EXPECT_EQ(issues[1].offset, 7u);
  EXPECT_EQ(issues[1].reason, "a finger letter takes one level from 0 to 4");
  EXPECT_EQ(issues[2].offset, 9u);
  EXPECT_EQ(issues[2].reason, "thumb appears twice");
  EXPECT_EQ(flex.parse("T0 X2").error().message, "offset 3: 'X' is not a finger (T I M R P)");
  EXPECT_EQ(flex.parse("I\xC3").error().message, "offset 1: not valid UTF-8");

  Posture posture = Posture::neutral();
  posture[Dof::rHand_index_pipFE] = dofInfo(Dof::rHand_index_pipFE).max;
  posture[Dof::rHand_middle_pipFE] = dofInfo(Dof::rHand_middle_pipFE).max / 2;
  EXPECT_EQ(flex.transcribe(posture).value(), "T0 I4 M2 R0 P0");

  // Seeding and transcribing the seeded sign come back to the same text.
  auto sign = flex.seed("T2 I4 M4 R1 P0");
  ASSERT_TRUE(sign.ok()) << sign.error().message;
  EXPECT_EQ((*sign)["format"], "signwright.sign/1");
  EXPECT_EQ(flex.transcribe(*sign).value(), "T2 I4 M4 R1 P0");
  EXPECT_EQ(flex.transcribe(ordered_json{{"format", "signwright.gesture/1"}}).error().message,
            "format: expected a sign description (\"signwright.sign/<n>\"), got "
            "\"signwright.gesture/1\"");

  const auto symbols = flex.symbols();
  ASSERT_EQ(symbols.size(), 10u);
  EXPECT_EQ(symbols[1].text, "I");
  EXPECT_EQ(symbols[1].group, "finger");
}

TEST_F(ZooPlugin, AnExceptionInsideAPluginComesBackAsAnError) {
  auto notation = registry->instance<NotationSystem>("org.signwright.zoo.flex");
  ASSERT_TRUE(notation.ok());
  ordered_json document = (*notation)->parse("T0").value();
  document["fingers"]["index"] = "four";  // nlohmann throws type_error inside the plugin
  auto text = (*notation)->format(document);
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error().message.rfind("format: [json.exception.type_error.302]", 0), 0u)
      << text.error().message;
}

TEST_F(ZooPlugin, ConfigurationReachesTheFactory) {
  auto left = registry->create<NotationSystem>("org.signwright.zoo.flex", {{"hand", "left"}});
  ASSERT_TRUE(left.ok()) << left.error().message;
  Posture posture = Posture::neutral();
  posture[Dof::lHand_index_pipFE] = dofInfo(Dof::lHand_index_pipFE).max;
  EXPECT_EQ((*left)->transcribe(posture).value(), "T0 I4 M0 R0 P0");

  EXPECT_EQ(registry->create<NotationSystem>("org.signwright.zoo.flex", {{"hand", "middle"}})
                .error()
                .message,
            "plugin 'org.signwright.zoo.flex': configuration.hand: 'middle' is neither 'right' nor "
            "'left'");
  EXPECT_EQ(
      registry->create<NotationSystem>("org.signwright.zoo.flex", {{"hand", 3}}).error().message,
      "configuration.hand: expected a string like its default, found a number");
  EXPECT_EQ(registry->create<NotationSystem>("org.signwright.zoo.flex", {{"foot", "left"}})
                .error()
                .message,
            "configuration.foot: unknown key (known: 'hand')");
}

TEST_F(ZooPlugin, InputDeviceStreamsNumberedTimestampedSamples) {
  auto glove = registry->create<InputDevice>("org.signwright.zoo.simulated-glove");
  ASSERT_TRUE(glove.ok()) << glove.error().message;
  InputDevice& device = **glove;
  const auto events = device.pollHotplug();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, HotplugKind::Arrived);
  EXPECT_TRUE(device.pollHotplug().empty());

  const auto found = device.enumerate();
  ASSERT_EQ(found.size(), 1u);
  std::array<DeviceSample, 8> samples{};
  EXPECT_EQ(device.read(samples).error().message, "read: no device is open");
  EXPECT_EQ(device.open("sim-left").error().message,
            "no device 'sim-left' (the zoo glove offers 'sim-right')");
  ASSERT_TRUE(device.open(found[0].id).ok());
  EXPECT_EQ(device.device().channels, (std::vector<std::string>{"index", "middle"}));
  EXPECT_EQ(device.open(found[0].id).error().message,
            "open: 'sim-right' is already open; close it first");

  std::uint64_t expectedSequence = 0;
  std::int64_t previousTime = 0;
  for (int round = 0; round < 3; ++round) {
    auto count = device.read(samples);
    ASSERT_TRUE(count.ok()) << count.error().message;
    ASSERT_EQ(*count, samples.size());
    for (const DeviceSample& sample : samples) {
      EXPECT_EQ(sample.sequence, expectedSequence++);
      EXPECT_EQ(sample.channelCount, 2u);
      if (sample.sequence > 0) {
        EXPECT_EQ(sample.timestamp - previousTime, 1'000'000);
      }
      previousTime = sample.timestamp;
    }
  }

  // Calibrate on two recorded poses, then a sample at the fist reading maps to full flexion.
  const auto poses = device.calibrationPoses();
  ASSERT_EQ(poses.size(), 2u);
  DeviceSample flat{}, fist{};
  flat.channelCount = fist.channelCount = 2;
  flat.values[0] = 100.0f, flat.values[1] = 200.0f;
  fist.values[0] = 900.0f, fist.values[1] = 800.0f;
  const std::vector<CalibrationRecording> recordings{{"flat", {flat, flat}}, {"fist", {fist}}};
  auto calibration = device.calibrate(recordings);
  ASSERT_TRUE(calibration.ok()) << calibration.error().message;
  EXPECT_EQ((*calibration)["index"]["flat"], 100.0);
  Posture posture = Posture::neutral();
  ASSERT_TRUE(device.toPosture(fist, posture).ok());
  EXPECT_FLOAT_EQ(posture[Dof::rHand_index_pipFE], dofInfo(Dof::rHand_index_pipFE).max);
  ASSERT_TRUE(device.toPosture(flat, posture).ok());
  EXPECT_FLOAT_EQ(posture[Dof::rHand_middle_pipFE], 0.0f);
  const std::vector<CalibrationRecording> wrongPose{{"wave", {flat}}};
  EXPECT_EQ(device.calibrate(wrongPose).error().message,
            "calibrate: recordings[0].pose: 'wave' is not a calibration pose");

  ASSERT_TRUE(device.close().ok());
  EXPECT_FALSE(device.isOpen());
  EXPECT_EQ(device.close().error().message, "close: no device is open");
}

TEST_F(ZooPlugin, ExporterAndImporterRoundTripAPosture) {
  auto exporter = registry->instance<Exporter>("org.signwright.zoo.csv-exporter");
  auto importer = registry->instance<Importer>("org.signwright.zoo.csv-importer");
  ASSERT_TRUE(exporter.ok()) << exporter.error().message;
  ASSERT_TRUE(importer.ok()) << importer.error().message;
  Posture posture = Posture::neutral();
  posture[Dof::rHand_index_pipFE] = 42.5f;
  posture[Dof::center_y] = 0.1f;
  posture[Field::head_facialID] = 4;
  // The exporter writes a clip into a file; the importer reads the file's bytes back.
  ExportClip clip;
  clip.postures = {posture};
  clip.cameras = {Camera{}};
  auto stickFigure = registry->instance<BodyModel>("org.signwright.zoo.stick-figure");
  ASSERT_TRUE(stickFigure.ok()) << stickFigure.error().message;
  clip.bodyModel = stickFigure->get();
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("sw-zoo-" + std::to_string(::getpid()) + ".csv");
  ASSERT_TRUE((*exporter)->writeMotion(clip, "csv", file, silentExportMonitor()).ok());
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(file);
  EXPECT_EQ(bytes, "dof,value\ncenter[1],0.1\nrHand.index.pipFE,42.5\nhead.facialID,4\n");

  const auto kinds = (*importer)->fileKinds();
  ASSERT_TRUE(fileKindForPath(kinds, "/tmp/HELLO.CSV").has_value());
  auto document = (*importer)->read(bytes, "csv");
  ASSERT_TRUE(document.ok()) << document.error().message;
  auto back = postureFromJson(*document);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->sameValues(posture));

  EXPECT_EQ((*importer)->read("dof,value\nrHand.index.pipFX,3\n").error().message,
            "line 2: 'rHand.index.pipFX' is not a posture DOF or field");
  EXPECT_EQ((*exporter)->writeMotion(clip, "bvh", file, silentExportMonitor()).error().message,
            "export kind 'bvh' is not one of 'csv', 'framesums', 'ppm'");
  EXPECT_EQ((*exporter)->openFrames(clip, "csv", file).error().message,
            "export kind 'csv' takes postures (writeMotion)");
  clip.postures.clear();
  clip.cameras.clear();
  clip.fps = 0;
  EXPECT_EQ((*exporter)->writeMotion(clip, "csv", file, silentExportMonitor()).error().message,
            "fps: not in (0, 1000]\npostures: none");
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST_F(ZooPlugin, ProvidedNamesFindThePlugin) {
  auto notation = registry->instance<NotationSystem>("org.signwright.notation.zoo-flex");
  ASSERT_TRUE(notation.ok()) << notation.error().message;
  EXPECT_EQ((*notation)->info().id, "zoo-flex");
}

TEST_F(ZooPlugin, AskingForTheWrongKindOrARefusedPluginFailsClearly) {
  EXPECT_EQ(registry->instance<Renderer>("org.signwright.zoo.flex").error().message,
            "plugin 'org.signwright.zoo.flex' is a notation-system, not a renderer");
  EXPECT_EQ(registry->create<NotationSystem>("org.signwright.zoo.wrong-abi").error().message,
            "plugin 'org.signwright.zoo.wrong-abi' is not loaded (wrong-abi: built for plugin ABI "
            "version " +
                std::to_string(kPluginAbiVersion + 1) +
                "; this Signwright loads plugin ABI version " + std::to_string(kPluginAbiVersion) +
                ")");
  EXPECT_EQ(registry->create<NotationSystem>("org.signwright.zoo.nothing").error().message,
            "no plugin 'org.signwright.zoo.nothing' was found");
  EXPECT_EQ(registry->loaded(PluginKind::NotationSystem),
            (std::vector<std::string>{"org.signwright.zoo.flex", "org.signwright.zoo.twin"}));
}

}  // namespace
}  // namespace signwright::plugin::test
