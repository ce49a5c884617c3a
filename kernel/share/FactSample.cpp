#include "share/FactSample.h"

#include <cstddef>

namespace relact::internal {
namespace {

// Marshalling program: one ADR instruction (opcode, member offset) per member, then RTS.
const uint32_t kOps[] = {
    DDS_OP_ADR | DDS_OP_TYPE_STR | DDS_OP_FLAG_KEY, offsetof(FactSample, origin),
    DDS_OP_ADR | DDS_OP_TYPE_STR | DDS_OP_FLAG_KEY, offsetof(FactSample, tuple),
    DDS_OP_ADR | DDS_OP_TYPE_STR, offsetof(FactSample, text),
    DDS_OP_RTS};

// Each key names the index of its ADR instruction in kOps and its place in the key.
const dds_key_descriptor_t kKeys[] = {{"origin", 0, 0}, {"tuple", 2, 1}};

}  // namespace

const dds_topic_descriptor_t kFactSampleDescriptor = {
    sizeof(FactSample),
    alignof(FactSample),
    DDS_TOPIC_NO_OPTIMIZE,
    2u,
    "relact::FactSample",
    kKeys,
    3u,
    kOps,
    "",
    {nullptr, 0},
    {nullptr, 0},
    0};

}  // namespace relact::internal
