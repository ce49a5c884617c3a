// A run recorded in process: what relact's MCAP reader and RunReplay rebuild at a time is what
// the kernel had at that tick (facts and joint positions, to the bit).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/InputError.h"
#include "core/Kernel.h"
#include "core/KernelRecorder.h"
#include "record/McapReader.h"
#include "record/McapWriter.h"
#include "record/RunRecorder.h"
#include "record/RunReplay.h"

namespace fs = std::filesystem;
using namespace relact::internal;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "relact-record-XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

struct TickSnapshot {
  double time;
  std::vector<std::string> facts;
  Eigen::VectorXd q;
};

}  // namespace

TEST_SUITE("record") {
  TEST_CASE("replaying a recording gives the facts and joints the kernel had at those ticks") {
    TempDir dir;
    std::string file = (dir.path / "run.mcap").string();
    std::vector<TickSnapshot> snapshots;
    {
      KernelOptions options;
      options.outputDir = dir.path.string();
      options.logStream = nullptr;
      Kernel kernel(options);
      KernelRecorder recorder(kernel, file, options.outputDir);
      kernel.load(loadScenario(std::string(SOURCE_DIR) + "/configs/experiment/normal.yaml"));
      const std::set<std::uint64_t> sampled{1, 2, 57, 200, 333};
      for (int i = 0; i < 800 && !kernel.isTrue("(conv runTrajectory)"); ++i) {
        kernel.tick();
        if (sampled.count(kernel.ticks()))
          snapshots.push_back({kernel.time(), kernel.facts(), kernel.world()->robot()->state().q});
      }
      REQUIRE(kernel.isTrue("(conv runTrajectory)"));
      snapshots.push_back({kernel.time(), kernel.facts(), kernel.world()->robot()->state().q});
      kernel.shutdown();
      recorder.finish();
    }
    McapReader reader(file);
    CHECK_FALSE(reader.truncated());
    RunReplay replay(reader);
    REQUIRE(snapshots.size() == 6);
    for (const TickSnapshot& s : snapshots) {
      CAPTURE(s.time);
      ReplayState r = replay.at(s.time);
      CHECK(r.facts == s.facts);
      REQUIRE(r.q.size() == static_cast<std::size_t>(s.q.size()));
      CHECK(r.jointTime == doctest::Approx(s.time));
      for (Eigen::Index j = 0; j < s.q.size(); ++j) CHECK(r.q[j] == s.q[j]);  // exact: %.17g
    }
    CHECK(replay.at(0.0).facts != snapshots.back().facts);
    CHECK(replay.endTime() == doctest::Approx(snapshots.back().time));
  }

  TEST_CASE("McapWriter and McapReader: channels, attachments, time order, a file cut short") {
    TempDir dir;
    std::string file = (dir.path / "small.mcap").string();
    {
      McapWriter w(file, "test");
      auto schema = w.addSchema("S", "jsonschema", "{}");
      auto a = w.addChannel("/a", schema, "json");
      auto b = w.addChannel("/b", schema, "json");
      w.addAttachment("meshes/x.stl", "model/stl", std::string("solid\0x", 7), 0);
      w.write(a, 2000, "{\"n\":2}");
      w.write(b, 1000, "{\"n\":1}");
      w.flushChunk();
      w.write(a, 3000, "{\"n\":3}");
      w.close();
    }
    McapReader full(file);
    CHECK_FALSE(full.truncated());
    REQUIRE(full.messages().size() == 3);
    CHECK(full.topic(full.messages()[0]) == "/b");
    CHECK(full.messages()[0].data == "{\"n\":1}");
    CHECK(full.messages()[2].logTimeNs == 3000);
    REQUIRE(full.attachments().size() == 1);
    CHECK(full.attachments()[0].data == std::string("solid\0x", 7));

    // What a killed writer leaves: everything up to the first chunk and half of the second.
    std::string bytes;
    {
      std::ifstream in(file, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::string cut = (dir.path / "cut.mcap").string();
    std::size_t secondChunk = bytes.rfind(std::string("{\"n\":3}")) - 10;
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, secondChunk);
    McapReader partial(cut);
    CHECK(partial.truncated());
    CHECK(partial.messages().size() == 2);
  }

  TEST_CASE("McapReader: a file that is not MCAP is an InputError naming it") {
    TempDir dir;
    std::string file = (dir.path / "notes.mcap").string();
    std::ofstream(file) << "hello\n";
    try {
      McapReader reader(file);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(file) != std::string::npos);
      CHECK(std::string(e.what()).find("not an MCAP file") != std::string::npos);
    }
    CHECK_THROWS_AS(McapReader((dir.path / "missing.mcap").string()), InputError);
  }
}
