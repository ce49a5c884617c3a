#pragma once
// The JSON schemas of a relact recording's channels (docs/viewer.md lists them).
#include <array>

namespace relact::internal {

struct ChannelSchema {
  const char* topic;
  const char* schemaName;
  const char* jsonSchema;
};

/// In channel order: scene, facts, activity states, joints, frames, objects, trajectories, log.
const std::array<ChannelSchema, 8>& recordingSchemas();

}  // namespace relact::internal
