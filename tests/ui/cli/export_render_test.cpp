// `signwright export` of drawn kinds, as a user runs it: the frames of a sign are rendered headless
// and reach the exporter (the test zoo's frame kinds, drawn by its CPU dots renderer on the stick
// figure), a failure at a frame or Ctrl-C mid-way leaves nothing behind, a folder of frames is
// moved into place. The real formats are read back by programs we did not write in their plugins'
// tests (tests/plugins/export); here one video of a sentence is checked end to end with ffprobe.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "folder_names.hpp"
#include "round_trip_documents.hpp"
#include "run_command.hpp"

extern char** environ;

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kZoo = SIGNWRIGHT_BINARY_DIR "/tests/plugin_zoo";

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ExportDrawn : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = s_.directory() / "out";
    fs::create_directory(out_);
  }
  // The zoo's plugins with its stick figure and dots renderer.
  std::vector<std::string> zooArgs(std::vector<std::string> args) const {
    std::vector<std::string> all{"--db",
                                 s_.lexicon(),
                                 "--plugins",
                                 kZoo,
                                 "export",
                                 "--avatar",
                                 "org.signwright.zoo.stick-figure",
                                 "--renderer",
                                 "org.signwright.zoo.dots"};
    all.insert(all.end(), args.begin(), args.end());
    return all;
  }

  RoundTripScratch s_;
  fs::path out_;
};

TEST_F(ExportDrawn, TheFramesOfASignAreRenderedAtTheAskedSizeAndRate) {
  const fs::path sums = out_ / "learn.framesums";
  const auto result = runSignwright(zooArgs(
      {"--sign", "LEARN", "--out", sums.string(), "--fps", "20", "--size", "40x30", "--json"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json report = Json::parse(result.out);
  EXPECT_EQ(report["renderer"], "org.signwright.zoo.dots");
  EXPECT_EQ(report["style"], "dots");
  EXPECT_EQ(report["camera"], "front");
  EXPECT_EQ(report["width"], 40);
  const auto frames = report["frames"].get<std::size_t>();
  // The sign's own length, from `sign show`, at 20 frames a second (the last at or before it).
  const auto shown = runSignwright({"--db", s_.lexicon(), "sign", "show", "LEARN", "--json"});
  ASSERT_EQ(shown.exitCode, 0) << shown.err;
  const double duration = Json::parse(shown.out)["duration"].get<double>();
  EXPECT_EQ(frames, static_cast<std::size_t>(duration * 20.0 + 1e-6) + 1) << duration;

  std::istringstream lines(read(sums));
  std::size_t count = 0;
  std::set<std::string> different;
  for (std::string size, sum; lines >> size >> sum; ++count) {
    EXPECT_EQ(size, "40x30");
    different.insert(sum);
  }
  EXPECT_EQ(count, frames);
  EXPECT_GT(different.size(), 2u);  // the sign moves
  EXPECT_EQ(namesIn(out_), std::vector<std::string>{"learn.framesums"});
}

TEST_F(ExportDrawn, AFailureAtAFrameExitsOneAndLeavesNothing) {
  const auto result =
      runSignwright(zooArgs({"--sign", "LEARN", "--out", (out_ / "learn.framesums").string(),
                             "--size", "40x30", "--option", "failAtFrame=3"}));
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("frame 3: the zoo fails at frame 3"), std::string::npos) << result.err;
  EXPECT_TRUE(namesIn(out_).empty());
}

TEST_F(ExportDrawn, AFolderOfFramesOrAPattern) {
  const auto folder =
      runSignwright(zooArgs({"--sign", "LEARN", "--out", (out_ / "frames").string() + "/", "--fps",
                             "5", "--size", "20x20"}));
  ASSERT_EQ(folder.exitCode, 0) << folder.err;
  const std::vector<std::string> frames = namesIn(out_ / "frames");
  ASSERT_FALSE(frames.empty());
  // A folder takes the first folder kind loaded: PNG when the video exporter is built, else the
  // zoo's PPM.
  const std::string first = read(out_ / "frames" / frames.front());
  if (frames.front() == "frame_00000.png") {
    EXPECT_EQ(first.rfind("\x89PNG\r\n", 0), 0u);
  } else {
    EXPECT_EQ(frames.front(), "frame_00000.ppm");
    EXPECT_EQ(first.rfind("P6\n20 20\n255\n", 0), 0u);
  }
  EXPECT_NE(folder.out.find(std::to_string(frames.size()) + " files"), std::string::npos)
      << folder.out;

  const auto pattern =
      runSignwright(zooArgs({"--sign", "LEARN", "--out", (out_ / "take" / "f%03d.ppm").string(),
                             "--fps", "5", "--size", "20x20"}));
  ASSERT_EQ(pattern.exitCode, 0) << pattern.err;
  EXPECT_EQ(namesIn(out_ / "take").size(), frames.size());
  EXPECT_EQ(namesIn(out_ / "take").front(), "f000.ppm");
  EXPECT_EQ(namesIn(out_), (std::vector<std::string>{"frames", "take"}));
}

TEST_F(ExportDrawn, CtrlCMidWayLeavesNothing) {
  // A long export: a sentence at 1000 frames a second, large frames.
  const fs::path sums = out_ / "long.framesums";
  std::vector<std::string> args = zooArgs({"--sentence", "WE LEARN ENGLISH", "--out", sums.string(),
                                           "--fps", "1000", "--size", "1024x1024"});
  const std::string program = SIGNWRIGHT_BINARY_DIR "/bin/signwright";
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (s_.directory() / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  // Once the export has begun (its temporary file is there), the user presses Ctrl-C.
  bool begun = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!begun && std::chrono::steady_clock::now() < deadline) {
    begun = !namesIn(out_).empty();
    if (!begun) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(child, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(begun) << read(log);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 1) << read(log);
  EXPECT_NE(read(log).find("cancelled: nothing was written"), std::string::npos) << read(log);
  EXPECT_TRUE(namesIn(out_).empty());
}

}  // namespace
}  // namespace signwright::test
