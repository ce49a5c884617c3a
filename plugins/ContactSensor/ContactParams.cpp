#include "ContactParams.h"

#include <algorithm>

namespace relact::internal {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> splitNames(const std::string& list) {
  std::vector<std::string> names;
  std::string current;
  for (char c : list + " ") {
    if (c == ' ' || c == ',' || c == '\t') {
      if (!current.empty()) names.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return names;
}

/// A typo such as link="link7" would otherwise silently report every link.
void rejectUnknownKeys(const ActivityS& a) {
  for (const auto& [key, value] : a.params.values())
    if (key != "links" && key != "objects")
      throw ActivityException(a.name() + ": unknown parameter " + key + " (known: links, objects)");
}

/// The names listed in parameter `key` (all of `known` when it is absent), each one checked.
std::vector<std::string> namesParam(const ActivityS& a, const std::string& key,
                                    const std::vector<std::string>& known, const char* what) {
  if (!a.params.has(key)) return known;
  const auto list = a.params.string(key);
  if (!list)
    throw ActivityException(a.name() + ": parameter " + key +
                            " must be a string of names, e.g. " + key + "=\"" +
                            (known.empty() ? "NAME" : known.front()) + "\"");
  std::vector<std::string> names = splitNames(*list);
  if (names.empty()) throw ActivityException(a.name() + ": parameter " + key + " names nothing");
  for (const auto& name : names)
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw ActivityException(a.name() + ": parameter " + key + " names '" + name +
                              "', which is not " + what + " (" + joined(known) + ")");
  return names;
}

}  // namespace

ContactParams readContactParams(const ActivityS& a, const std::vector<std::string>& links,
                                const std::vector<std::string>& objects) {
  rejectUnknownKeys(a);
  ContactParams p;
  p.links = namesParam(a, "links", links, "a robot link");
  p.objects = namesParam(a, "objects", objects, "a world object");
  return p;
}

}  // namespace relact::internal
