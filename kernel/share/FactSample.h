#pragma once
// The DDS type of a shared fact: one instance per (origin, tuple), so that KEEP_LAST 1 keeps the
// newest parameters of each fact and a dispose removes exactly that fact. Described to Cyclone by
// a hand-written topic descriptor (Debian's cyclonedds-dev ships no IDL compiler).
//
//   @final struct FactSample { @key string origin; @key string tuple; string text; };
#include <dds/dds.h>

namespace relact::internal {

struct FactSample {
  char* origin;  ///< the kernel's share name
  char* tuple;   ///< "(pose objA)": the fact without parameters or value
  char* text;    ///< the whole fact: "(pose objA){ pos=[0.6, 0.25, 0.055] }"
};

extern const dds_topic_descriptor_t kFactSampleDescriptor;

}  // namespace relact::internal
