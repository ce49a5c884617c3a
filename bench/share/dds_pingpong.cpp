// Cyclone DDS's own round trip for the sample relact shares (FactSample, the same size as a
// ping fact), between two processes on loopback: the baseline for share_bench.
// Usage: dds_pingpong COUNT   (forks the echoing process; prints one line of JSON)
#include <dds/dds.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "share/FactSample.h"

using relact::internal::FactSample;
using relact::internal::kFactSampleDescriptor;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Endpoints {
  dds_entity_t participant, reader, writer, waitset;
};

/// Reads `in`, writes `out`; the same QoS as the fact bridge but volatile (a plain sample).
Endpoints open(const char* in, const char* out) {
  Endpoints e{};
  e.participant = dds_create_participant(7, nullptr, nullptr);
  if (e.participant < 0) {
    std::fprintf(stderr, "dds_pingpong: %s\n", dds_strretcode(e.participant));
    std::exit(2);
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const char* partition = std::getenv("RELACT_SHARE_PARTITION");
  if (partition) dds_qset_partition1(qos, partition);
  dds_entity_t inTopic = dds_create_topic(e.participant, &kFactSampleDescriptor, in, nullptr, nullptr);
  dds_entity_t outTopic = dds_create_topic(e.participant, &kFactSampleDescriptor, out, nullptr, nullptr);
  e.reader = dds_create_reader(e.participant, inTopic, qos, nullptr);
  e.writer = dds_create_writer(e.participant, outTopic, qos, nullptr);
  dds_delete_qos(qos);
  e.waitset = dds_create_waitset(e.participant);
  dds_entity_t readable = dds_create_readcondition(e.reader, DDS_ANY_STATE);
  dds_waitset_attach(e.waitset, readable, 0);
  // Wait until both directions are matched, so that no sample is sent into the void.
  dds_set_status_mask(e.writer, DDS_PUBLICATION_MATCHED_STATUS);
  dds_publication_matched_status_t matched{};
  while (dds_get_publication_matched_status(e.writer, &matched) == 0 && matched.current_count == 0)
    dds_sleepfor(DDS_MSECS(5));
  return e;
}

enum class Taken { Sample, Quit, Nothing };

/// Blocks until one sample arrives; Nothing after 5 s.
Taken takeOne(const Endpoints& e) {
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info[1];
    dds_return_t n = dds_take(e.reader, samples, info, 1, 1);
    if (n > 0) {
      bool valid = info[0].valid_data;
      bool quit = valid && std::string(static_cast<FactSample*>(samples[0])->tuple) == "(quit)";
      dds_return_loan(e.reader, samples, n);
      if (valid) return quit ? Taken::Quit : Taken::Sample;
      continue;
    }
    if (dds_waitset_wait(e.waitset, nullptr, 0, DDS_SECS(5)) <= 0) return Taken::Nothing;
  }
}

void echo() {
  Endpoints e = open("relact_bench_ping", "relact_bench_pong");
  std::string origin = "echo", tuple = "(pong)", text = "(pong){ seq=0 t0=1234567.123456789 }";
  FactSample sample{origin.data(), tuple.data(), text.data()};
  while (takeOne(e) == Taken::Sample) dds_write(e.writer, &sample);
  dds_delete(e.participant);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  int count = argc > 1 ? std::atoi(argv[1]) : 1000;
  pid_t child = fork();
  if (child == 0) {
    echo();
    return 0;
  }
  Endpoints e = open("relact_bench_pong", "relact_bench_ping");
  // The same strings as share_bench's ping fact: the same sample size on the wire.
  std::string origin = "bench-a", tuple = "(ping)", text = "(ping){ seq=0 t0=1234567.123456789 }";
  FactSample sample{origin.data(), tuple.data(), text.data()};
  std::vector<double> rtt;
  for (int i = 0; i < count + 50; ++i) {
    double t0 = now();
    dds_write(e.writer, &sample);
    if (takeOne(e) != Taken::Sample) {
      std::fprintf(stderr, "dds_pingpong: no pong within 5 s\n");
      break;
    }
    if (i >= 50) rtt.push_back(now() - t0);  // the first 50 warm up
  }
  std::string quit = "(quit)";
  FactSample last{origin.data(), quit.data(), text.data()};
  dds_write(e.writer, &last);
  dds_delete(e.participant);
  int status = 0;
  waitpid(child, &status, 0);
  if (rtt.empty()) return 1;
  std::printf("{\"samples\": %zu, \"rtt_p50_us\": %.1f, \"rtt_p99_us\": %.1f}\n", rtt.size(),
              percentile(rtt, 0.5) * 1e6, percentile(rtt, 0.99) * 1e6);
  return 0;
}
