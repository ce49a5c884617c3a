#include "LoopbackCyclone.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace relact::test {

const std::string& useLoopbackCyclone() {
  static const std::string partition = [] {
    auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    std::string tag = "relact-test-" + std::to_string(getpid()) + "-" + std::to_string(now);
    std::string file = (std::filesystem::temp_directory_path() / (tag + ".xml")).string();
    std::ofstream(file)
        << "<CycloneDDS><Domain Id=\"any\"><General>"
           "<Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
           "<AllowMulticast>false</AllowMulticast></General>"
           "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
           "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
           "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
           "</Domain></CycloneDDS>\n";
    setenv("CYCLONEDDS_URI", ("file://" + file).c_str(), 1);
    setenv("RELACT_SHARE_PARTITION", tag.c_str(), 1);
    return tag;
  }();
  return partition;
}

}  // namespace relact::test
