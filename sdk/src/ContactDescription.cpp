// Contacts in words, for activities' error messages (World.h).
#include <algorithm>
#include <cstdio>

#include "relact/World.h"

namespace relact {

std::string describeContact(const ContactInfo& contact) {
  char depth[32];
  std::snprintf(depth, sizeof depth, "%.1f mm", 1000 * contact.depth);
  return contact.bodyA + " touches " + contact.bodyB + " (" + depth + " deep)";
}

std::string describeRobotContacts(const std::vector<ContactInfo>& contacts,
                                  const std::vector<std::string>& linkNames, std::size_t limit) {
  std::vector<const ContactInfo*> robot;
  for (const ContactInfo& c : contacts)
    if (std::find(linkNames.begin(), linkNames.end(), c.bodyA) != linkNames.end())
      robot.push_back(&c);
  std::stable_sort(robot.begin(), robot.end(),
                   [](const ContactInfo* a, const ContactInfo* b) { return a->depth > b->depth; });
  std::string out;
  for (std::size_t i = 0; i < robot.size() && i < limit; ++i)
    out += (i ? "; " : "") + describeContact(*robot[i]);
  if (robot.size() > limit) out += " and " + std::to_string(robot.size() - limit) + " more";
  return out;
}

}  // namespace relact
